//! omninav_msgs (the ROS package at the repository root): Obstacle, ObstacleArray and the ReachPose action.

use crate::builtin_interfaces::Time;
use crate::geometry_msgs::PoseStamped;
use crate::nav_msgs::Path;
use crate::std_msgs::Header;

ros_msg! {
    /// omninav_msgs/Obstacle: a circle in the frame of the enclosing array.
    #[derive(Default)]
    pub struct Obstacle("omninav_msgs", "Obstacle") {
        /// Centre x (m).
        pub x: f64,
        /// Centre y (m).
        pub y: f64,
        /// Radius including the safety radius (m).
        pub radius: f64,
        /// `Obstacle::SOURCE_SCAN` or `Obstacle::SOURCE_KNOWN`.
        pub source: u8,
        /// Stable id while tracked; unique within one array.
        pub id: u32,
        /// When a scan last confirmed it.
        pub last_seen: Time,
    }
}

impl Obstacle {
    /// Detected from the scans.
    pub const SOURCE_SCAN: u8 = 0;
    /// Known beforehand (parameter list or topic).
    pub const SOURCE_KNOWN: u8 = 1;
}

ros_msg! {
    /// omninav_msgs/ObstacleArray.
    #[derive(Default)]
    pub struct ObstacleArray("omninav_msgs", "ObstacleArray") {
        /// Frame and stamp.
        pub header: Header,
        /// The circles.
        pub obstacles: Vec<Obstacle>,
    }
}

ros_msg! {
    /// ReachPose goal.
    #[derive(Default)]
    pub struct ReachPoseGoal("omninav_msgs", "ReachPose_Goal") {
        /// Target pose.
        pub pose: PoseStamped,
        /// Position tolerance (m); 0 = server default.
        pub xy_tolerance: f64,
        /// Yaw tolerance (rad); 0 = server default.
        pub yaw_tolerance: f64,
        /// Optional reference path; empty = none.
        pub path: Path,
    }
}

ros_msg! {
    /// ReachPose result.
    #[derive(Default)]
    pub struct ReachPoseResult("omninav_msgs", "ReachPose_Result") {
        /// 0 = success, else `ReachPoseResult::*`.
        pub error_code: u16,
        /// Error text.
        pub error_msg: String,
        /// Pose when the goal ended.
        pub final_pose: PoseStamped,
    }
}

impl ReachPoseResult {
    /// Success.
    pub const NONE: u16 = 0;
    /// Unknown failure.
    pub const UNKNOWN: u16 = 9200;
    /// No collision-free solution.
    pub const INFEASIBLE: u16 = 9201;
    /// No progress.
    pub const STALLED: u16 = 9202;
    /// Odometry too old.
    pub const ODOM_STALE: u16 = 9203;
    /// Solver failed repeatedly.
    pub const SOLVER_FAILED: u16 = 9204;
    /// Goal frame unusable.
    pub const TF_ERROR: u16 = 9205;
    /// NaN/inf in the goal or negative tolerance.
    pub const INVALID_GOAL: u16 = 9206;
    /// Client side (the BT leaf): the server was absent, did not acknowledge, or was lost.
    pub const TIMEOUT: u16 = 9207;
}

ros_msg! {
    /// ReachPose feedback.
    #[derive(Default)]
    pub struct ReachPoseFeedback("omninav_msgs", "ReachPose_Feedback") {
        /// Where the robot is.
        pub current_pose: PoseStamped,
        /// Distance left (m).
        pub distance_remaining: f32,
        /// Absolute yaw error (rad).
        pub yaw_remaining: f32,
        /// Last solve time (s).
        pub solve_time: f32,
        /// SQP iterations of the last solve.
        pub solver_iterations: u32,
    }
}

ros_action!(
    /// omninav_msgs/action/ReachPose.
    ReachPose, "omninav_msgs", "ReachPose", ReachPoseGoal, ReachPoseResult, ReachPoseFeedback
);
