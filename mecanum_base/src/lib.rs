//! Mecanum base: kinematics (no ROS), and the `base_controller` and `mecanum_sim` nodes.

pub mod kinematics;

pub use kinematics::{saturate_uniform, BodyTwist, MecanumGeometry, WheelSpeeds};
