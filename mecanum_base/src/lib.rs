//! Mecanum base: kinematics (no ROS), the base controller and simulator cores (no ROS), and the
//! `base_controller` and `mecanum_sim` nodes (feature `node`).

pub mod base_core;
pub mod general_model;
pub mod kinematics;
pub mod sim_core;

pub use kinematics::{saturate_uniform, BodyTwist, MecanumGeometry, WheelSpeeds};
