//! The ROS 2 nodes of the base (feature `node`): thin adapters between DDS and the cores.
//!
//! Each node is a [`ros_node::Node`]: a binary runs it with `ros_node::main`, tests and
//! `omninav demo` start several in one process with [`ros_node::spawn`], each with its own DDS
//! participant:
//!
//! ```no_run
//! # async fn demo() -> Result<(), Box<dyn std::error::Error>> {
//! use mecanum_base::node::BaseController;
//! use ros_node::NodeConfig;
//! let node = ros_node::spawn::<BaseController>(NodeConfig::new("base_controller", 30))?;
//! node.stop(std::time::Duration::from_secs(5)).await?;
//! # Ok(()) }
//! ```

mod base_controller;
mod sim;

pub use base_controller::{BaseController, BaseControllerParams};
pub use sim::{MecanumSim, MecanumSimParams};

use thiserror::Error;

/// Why a node stopped with an error.
#[derive(Debug, Error)]
pub enum NodeError {
    /// The runtime could not create an endpoint.
    #[error(transparent)]
    Runtime(#[from] ros_node::RuntimeError),
    /// The parameters do not make a valid core (names the field).
    #[error("invalid settings: {0}")]
    Settings(String),
    /// Reading a file (scenario) failed.
    #[error("{0}")]
    Scenario(#[from] params::scenario::ScenarioError),
}

/// Default wheel joint names, in the order FL, FR, RL, RR.
pub fn default_joint_names() -> Vec<String> {
    [
        "wheel_front_left_joint",
        "wheel_front_right_joint",
        "wheel_rear_left_joint",
        "wheel_rear_right_joint",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

pub(crate) fn check_joint_names(key: &str, names: &[String]) -> Result<(), params::ParamError> {
    if names.len() != 4 || names.iter().any(|n| n.is_empty()) {
        return Err(params::ParamError::invalid(
            key,
            format!("must be 4 non-empty names in the order FL, FR, RL, RR (got {names:?})"),
        ));
    }
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            return Err(params::ParamError::invalid(key, format!("duplicate joint name `{n}`")));
        }
    }
    Ok(())
}

/// Warns at most once per `period_s` for one key (log throttling).
#[derive(Debug, Default)]
pub(crate) struct Throttle {
    last: std::collections::HashMap<String, std::time::Instant>,
}

impl Throttle {
    pub(crate) fn ready(&mut self, key: &str, period_s: f64) -> bool {
        let now = std::time::Instant::now();
        match self.last.get(key) {
            Some(t) if now.duration_since(*t).as_secs_f64() < period_s => false,
            _ => {
                self.last.insert(key.to_string(), now);
                true
            }
        }
    }
}

#[cfg(test)]
mod dds_tests;

#[cfg(test)]
mod peer_tests;
