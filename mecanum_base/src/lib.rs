//! Mecanum base: kinematics (no ROS), the base controller and simulator cores (no ROS), and the
//! `base_controller` and `mecanum_sim` nodes (feature `node`, on by default).

#![warn(missing_docs)]

pub mod base_core;
pub mod general_model;
pub mod geometry;
pub mod kinematics;
#[cfg(feature = "node")]
pub mod node;
pub mod sim_core;

pub use geometry::{point_segment_distance, wrap_angle, Pose2D};
pub use kinematics::{saturate_uniform, saturate_uniform_box, BodyTwist, MecanumGeometry, WheelSpeeds};
