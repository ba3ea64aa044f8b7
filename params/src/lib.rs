//! Node configuration without DDS: `--ros-args` parsing, Nav2-style YAML parameter files, ROS
//! names and remaps, typed validated parameters ([`Params`], with their own [`ParamValue`]), and
//! the scenario files. The DDS side (node runtime, parameter services) is the `ros_node` crate.
//!
//! ```
//! use params::{NodeParams, ParamSpec, ParamValue, Params};
//! #[derive(Debug, Clone, Default)]
//! struct Gains { kp: f64 }
//! impl NodeParams for Gains {
//!     fn specs() -> Vec<ParamSpec<Self>> {
//!         vec![Self::param("kp", "proportional gain (1)", |p| &p.kp, |p| &mut p.kp).range(0.0, 10.0)]
//!     }
//! }
//! let p = Params::<Gains>::with_overrides(&[("kp".into(), ParamValue::Double(2.0), "-p".into())]).unwrap();
//! assert_eq!(p.get().kp, 2.0);
//! assert!(p.set("kp", &ParamValue::Double(20.0)).is_err()); // out of range: the old value stays
//! assert_eq!(p.get().kp, 2.0);
//! ```

#![warn(missing_docs)]

pub mod args;
pub mod input;
pub mod names;
pub mod scenario;
pub mod typed;
pub mod value;
pub mod yaml;

pub use args::{ArgsError, LogLevel, ParamSource, RosArgs};
pub use names::{NameError, NameResolver, RemapRule};
pub use scenario::Scenario;
pub use typed::{NoParams, NodeParams, ParamError, ParamKind, ParamSpec, Params};
pub use value::{ParamType, ParamValue};
pub use yaml::YamlError;

use thiserror::Error;

/// Why a node's configuration is refused (command line, parameter files, names, values).
#[derive(Debug, Error)]
pub enum ConfigError {
    /// Bad command line.
    #[error(transparent)]
    Args(#[from] ArgsError),
    /// Bad parameter file or value.
    #[error(transparent)]
    Yaml(#[from] YamlError),
    /// A parameter refused.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// A bad node, topic or service name.
    #[error(transparent)]
    Name(#[from] NameError),
}

/// One parameter override: name, value and where it was given (for error messages).
pub type Override = (String, ParamValue, String);

/// The parameter overrides of node `name` in `namespace`, in application order: the matching
/// sections of each file and the matching `-p` values in command-line order (`sources`), then
/// `extra` (in-process start, tests).
pub fn collect_overrides(
    name: &str,
    namespace: &str,
    sources: &[ParamSource],
    extra: &[(String, ParamValue)],
) -> Result<Vec<Override>, ConfigError> {
    let resolver = NameResolver::new(name, namespace, Vec::new())?;
    let fqn = resolver.fully_qualified_node_name();
    let mut out = Vec::new();
    for src in sources {
        match src {
            ParamSource::File(path) => {
                for section in yaml::load_params_file(path)? {
                    if yaml::pattern_matches(&section.pattern, &fqn) {
                        let origin = format!("{} (section `{}`)", path.display(), section.pattern);
                        out.extend(section.params.into_iter().map(|(n, v)| (n, v, origin.clone())));
                    }
                }
            }
            ParamSource::Value { node, name: key, value } => {
                if node.as_deref().is_none_or(|n| n == name || n == fqn) {
                    out.push((key.clone(), value.clone(), format!("-p {key}:=...")));
                }
            }
        }
    }
    out.extend(
        extra
            .iter()
            .map(|(n, v)| (n.clone(), v.clone(), "NodeConfig::params".to_string())),
    );
    Ok(out)
}
