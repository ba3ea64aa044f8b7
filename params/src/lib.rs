//! Node configuration: `--ros-args` parsing, Nav2-style YAML parameter files, typed validated
//! parameters, ROS parameter services and the shared node runtime; also the scenario files.

pub mod scenario;

pub use scenario::Scenario;
