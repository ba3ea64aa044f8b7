//! `PathLongerOnApproach` (Nav2's decorator, ID, ports and defaults): ticks its child only when a
//! new `path` to the same end point is more than `length_factor` times longer than the previous
//! one while the previous one was shorter than `prox_len` m (the robot is near the goal and the
//! replanned path makes a long detour, e.g. around a person standing on the goal); otherwise it
//! returns SUCCESS. A path to another end point (a new goal), or the first path, only re-arms it.
//! The child's SUCCESS or FAILURE is returned once and the child reset; while it runs, RUNNING.
//!
//! Usage in XML (wait instead of detouring near the goal):
//! ```xml
//! <PathLongerOnApproach path="{path}" prox_len="3.0" length_factor="2.0">
//!   <Wait wait_duration="5.0"/>
//! </PathLongerOnApproach>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};
use interfaces::nav_msgs::Path;

use crate::types::{path_length, PathPort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "PathLongerOnApproach";

/// Ports (Nav2's).
pub const PORTS: &[PortSpec] = &[
    input_port::<PathPort>("path").describe("Planned Path"),
    input_port::<f64>("prox_len")
        .default_value("3.0")
        .describe("Proximity length (m) for the path to be longer on approach"),
    input_port::<f64>("length_factor")
        .default_value("2.0")
        .describe("Length multiplication factor to check if the path is significantly longer"),
];

/// The node.
#[derive(Debug)]
pub struct PathLongerOnApproach {
    old_path: Path,
    first_time: bool,
}

/// A new path to the same end point (a replan, not a new goal), of another pose count.
fn is_path_updated(new: &Path, old: &Path) -> bool {
    match (new.poses.last(), old.poses.last()) {
        (Some(n), Some(o)) => new.poses.len() != old.poses.len() && n.pose.position == o.pose.position,
        _ => false,
    }
}

impl TreeNode for PathLongerOnApproach {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let new_path = ctx.try_input::<PathPort>("path")?.map(|p| p.0).unwrap_or_default();
        let prox_len: f64 = ctx.get_input("prox_len")?;
        let length_factor: f64 = ctx.get_input("length_factor")?;
        if !self.first_time {
            let same_end = match (self.old_path.poses.last(), new_path.poses.last()) {
                (Some(o), Some(n)) => o.pose == n.pose,
                _ => false,
            };
            if !same_end {
                self.first_time = true;
            }
        }
        ctx.set_running();
        let old_len = path_length(&self.old_path.poses);
        if is_path_updated(&new_path, &self.old_path)
            && old_len < prox_len
            && path_length(&new_path.poses) > length_factor * old_len
            && !self.first_time
        {
            let s = ctx.tick_child(0)?;
            match s {
                NodeStatus::Running | NodeStatus::Skipped => return Ok(s),
                _ => {
                    self.old_path = new_path;
                    ctx.halt_child(0);
                    return Ok(s);
                }
            }
        }
        self.old_path = new_path;
        self.first_time = false;
        Ok(NodeStatus::Success)
    }
}

/// Registers `PathLongerOnApproach`.
pub fn register(f: &mut Factory, _cx: &NavContext) {
    f.register_node(ID, NodeKind::Decorator, PORTS, |_| {
        Ok(Box::new(PathLongerOnApproach {
            old_path: Path::default(),
            first_time: true,
        }))
    });
}
