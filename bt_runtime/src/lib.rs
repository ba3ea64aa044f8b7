//! A BehaviorTree.CPP v4-compatible behavior tree engine in plain Rust (no ROS).
pub mod script;
