//! Groot2 live monitoring of the tree a goal runs (`enable_groot_monitoring`).

use std::collections::HashMap;
use std::path::{Path as FsPath, PathBuf};

use bt_runtime::loggers::{Groot2Error, Groot2Publisher, Groot2Settings};
use bt_runtime::{Factory, ObserverId, Tree};

use super::params::NavigatorParams;

/// Groot2 live monitoring (`enable_groot_monitoring`): the publisher, bound once at start, and the
/// tree whose statuses it serves (the one the last goal runs; Nav2 re-attaches at each tree load).
#[derive(Debug)]
pub struct GrootMonitor {
    publisher: Groot2Publisher,
    watching: Option<(PathBuf, ObserverId)>,
}

impl GrootMonitor {
    /// Binds `groot_server_port` and the next port when enabled: on loopback when the node is
    /// loopback-only, else on every interface (BT.CPP's `tcp://*`, for a Groot2 on another machine).
    pub fn bind(p: &NavigatorParams, localhost_only: bool) -> Result<Option<Self>, Groot2Error> {
        if !p.enable_groot_monitoring {
            return Ok(None);
        }
        let settings = Groot2Settings {
            server_port: u16::try_from(p.groot_server_port).unwrap_or(0),
            bind_address: if localhost_only {
                std::net::Ipv4Addr::LOCALHOST.into()
            } else {
                std::net::Ipv4Addr::UNSPECIFIED.into()
            },
            ..Groot2Settings::default()
        };
        let publisher = Groot2Publisher::bind(settings)?;
        tracing::info!(
            "Groot2 monitoring on port {} (PUB {})",
            p.groot_server_port,
            p.groot_server_port + 1
        );
        Ok(Some(GrootMonitor {
            publisher,
            watching: None,
        }))
    }

    /// Serves the tree of `file` (a new tree id, so Groot2 fetches it) unless it already does;
    /// the previously served tree loses its observer.
    pub fn watch(&mut self, trees: &mut HashMap<PathBuf, Tree>, file: &FsPath, factory: &Factory) {
        if self.watching.as_ref().is_some_and(|(f, _)| f == file) {
            return;
        }
        if let Some((old, id)) = self.watching.take() {
            if let Some(t) = trees.get_mut(&old) {
                drop(t.remove_observer(id));
            }
        }
        if let Some(tree) = trees.get_mut(file) {
            let id = self.publisher.attach_to(tree, Some(factory));
            self.watching = Some((file.to_path_buf(), id));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::navigator::NavigatorError;
    use crate::trees_dir;

    #[test]
    fn groot_monitoring_follows_the_tree_of_each_goal() {
        let none = NavigatorParams::default();
        assert!(!none.enable_groot_monitoring && none.groot_server_port == 1667);
        assert!(GrootMonitor::bind(&none, true).unwrap().is_none());
        let p = NavigatorParams {
            enable_groot_monitoring: true,
            groot_server_port: 47362,
            ..NavigatorParams::default()
        };
        let mut g = GrootMonitor::bind(&p, true).unwrap().expect("enabled");
        let e = NavigatorError::from(GrootMonitor::bind(&p, true).unwrap_err()).to_string();
        assert!(e.contains("groot_server_port") && e.contains("47362"), "{e}");

        let factory = crate::factory(&crate::NavContext::offline());
        let (a, b) = (
            trees_dir().join("navigate_paper.xml"),
            trees_dir().join("navigate_w_global_route.xml"),
        );
        let mut trees = HashMap::new();
        for f in [&a, &b] {
            trees.insert(f.clone(), factory.create_tree_from_file(f, None).unwrap());
        }
        g.watch(&mut trees, &a, &factory);
        let (_, id_a) = g.watching.clone().unwrap();
        g.watch(&mut trees, &a, &factory); // the same tree again: still attached, not twice
        assert_eq!(g.watching.as_ref().map(|w| w.1), Some(id_a));
        g.watch(&mut trees, &b, &factory);
        assert_eq!(g.watching.as_ref().map(|w| &w.0), Some(&b));
        let tree_a = trees.get_mut(&a).unwrap();
        assert!(
            tree_a.remove_observer(id_a).is_none(),
            "the first tree lost its observer"
        );
        let (_, id_b) = g.watching.clone().unwrap();
        assert!(trees.get_mut(&b).unwrap().remove_observer(id_b).is_some());
    }
}
