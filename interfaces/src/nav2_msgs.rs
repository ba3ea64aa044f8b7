//! nav2_msgs actions NavigateToPose, NavigateThroughPoses, ComputePathToPose and the ClearEntireCostmap
//! service, in the **Kilted** layout (Nav2 1.4, branch `kilted`). NavigateToPose and
//! ComputePathToPose are the same in Jazzy; NavigateThroughPoses is not (Jazzy's goal is
//! `geometry_msgs/PoseStamped[] poses` and it has no waypoint statuses).

use crate::builtin_interfaces::Duration;
use crate::geometry_msgs::PoseStamped;
use crate::nav_msgs::{Goals, Path};
use crate::std_msgs::Empty;

ros_msg! {
    /// NavigateToPose goal.
    #[derive(Default)]
    pub struct NavigateToPoseGoal("nav2_msgs", "NavigateToPose_Goal") {
        /// Target pose.
        pub pose: PoseStamped,
        /// Behavior tree file or ID; empty = the navigator's default.
        pub behavior_tree: String,
    }
}

ros_msg! {
    /// NavigateToPose result (error codes: `NavigateToPoseResult::*`).
    #[derive(Default)]
    pub struct NavigateToPoseResult("nav2_msgs", "NavigateToPose_Result") {
        /// Nav2 error code (0 = none).
        pub error_code: u16,
        /// Error text.
        pub error_msg: String,
    }
}

impl NavigateToPoseResult {
    /// Success.
    pub const NONE: u16 = 0;
    /// Unknown failure.
    pub const UNKNOWN: u16 = 9000;
    /// The behavior tree could not be loaded.
    pub const FAILED_TO_LOAD_BEHAVIOR_TREE: u16 = 9001;
    /// Transform failure.
    pub const TF_ERROR: u16 = 9002;
    /// Timeout.
    pub const TIMEOUT: u16 = 9003;
}

ros_msg! {
    /// NavigateToPose feedback.
    #[derive(Default)]
    pub struct NavigateToPoseFeedback("nav2_msgs", "NavigateToPose_Feedback") {
        /// Where the robot is.
        pub current_pose: PoseStamped,
        /// Time since the goal started.
        pub navigation_time: Duration,
        /// Estimate of the time left.
        pub estimated_time_remaining: Duration,
        /// Recoveries so far.
        pub number_of_recoveries: i16,
        /// Distance left (m).
        pub distance_remaining: f32,
    }
}

ros_action!(
    /// nav2_msgs/action/NavigateToPose.
    NavigateToPose, "nav2_msgs", "NavigateToPose", NavigateToPoseGoal, NavigateToPoseResult, NavigateToPoseFeedback
);

ros_msg! {
    /// nav2_msgs/WaypointStatus (Kilted).
    #[derive(Default)]
    pub struct WaypointStatus("nav2_msgs", "WaypointStatus") {
        /// One of `WaypointStatus::{PENDING, COMPLETED, SKIPPED, FAILED}`.
        pub waypoint_status: u8,
        /// Index in the goal list.
        pub waypoint_index: u32,
        /// The waypoint.
        pub waypoint_pose: PoseStamped,
        /// Error code when failed.
        pub error_code: u16,
        /// Error text when failed.
        pub error_msg: String,
    }
}

impl WaypointStatus {
    /// Not processed yet or in progress.
    pub const PENDING: u8 = 0;
    /// Reached.
    pub const COMPLETED: u8 = 1;
    /// Skipped.
    pub const SKIPPED: u8 = 2;
    /// Failed.
    pub const FAILED: u8 = 3;
}

ros_msg! {
    /// NavigateThroughPoses goal (Kilted: `nav_msgs/Goals poses`).
    #[derive(Default)]
    pub struct NavigateThroughPosesGoal("nav2_msgs", "NavigateThroughPoses_Goal") {
        /// The poses, in order.
        pub poses: Goals,
        /// Behavior tree file or ID; empty = default.
        pub behavior_tree: String,
    }
}

ros_msg! {
    /// NavigateThroughPoses result.
    #[derive(Default)]
    pub struct NavigateThroughPosesResult("nav2_msgs", "NavigateThroughPoses_Result") {
        /// 0 = success, else `NavigateThroughPosesResult::*`.
        pub error_code: u16,
        /// Error text.
        pub error_msg: String,
        /// Per-waypoint outcome.
        pub waypoint_statuses: Vec<WaypointStatus>,
    }
}

impl NavigateThroughPosesResult {
    /// Success.
    pub const NONE: u16 = 0;
    /// Unknown failure.
    pub const UNKNOWN: u16 = 9100;
    /// The behavior tree could not be loaded.
    pub const FAILED_TO_LOAD_BEHAVIOR_TREE: u16 = 9101;
    /// Transform failure.
    pub const TF_ERROR: u16 = 9102;
    /// Timeout.
    pub const TIMEOUT: u16 = 9103;
}

ros_msg! {
    /// NavigateThroughPoses feedback.
    #[derive(Default)]
    pub struct NavigateThroughPosesFeedback("nav2_msgs", "NavigateThroughPoses_Feedback") {
        /// Where the robot is.
        pub current_pose: PoseStamped,
        /// Time since the goal started.
        pub navigation_time: Duration,
        /// Estimate of the time left.
        pub estimated_time_remaining: Duration,
        /// Recoveries so far.
        pub number_of_recoveries: i16,
        /// Distance left (m).
        pub distance_remaining: f32,
        /// Poses left.
        pub number_of_poses_remaining: i16,
        /// Per-waypoint state.
        pub waypoint_statuses: Vec<WaypointStatus>,
    }
}

ros_action!(
    /// nav2_msgs/action/NavigateThroughPoses (Kilted layout).
    NavigateThroughPoses, "nav2_msgs", "NavigateThroughPoses",
    NavigateThroughPosesGoal, NavigateThroughPosesResult, NavigateThroughPosesFeedback
);

ros_msg! {
    /// ComputePathToPose goal.
    #[derive(Default)]
    pub struct ComputePathToPoseGoal("nav2_msgs", "ComputePathToPose_Goal") {
        /// Target.
        pub goal: PoseStamped,
        /// Start, used only when `use_start`.
        pub start: PoseStamped,
        /// Planner plugin id; empty = the default.
        pub planner_id: String,
        /// Use `start` instead of the current pose.
        pub use_start: bool,
    }
}

ros_msg! {
    /// ComputePathToPose result.
    #[derive(Default)]
    pub struct ComputePathToPoseResult("nav2_msgs", "ComputePathToPose_Result") {
        /// The path.
        pub path: Path,
        /// Time the planner took.
        pub planning_time: Duration,
        /// 0 = success, else `ComputePathToPoseResult::*`.
        pub error_code: u16,
        /// Error text.
        pub error_msg: String,
    }
}

impl ComputePathToPoseResult {
    /// Success.
    pub const NONE: u16 = 0;
    /// Unknown failure.
    pub const UNKNOWN: u16 = 200;
    /// Unknown planner id.
    pub const INVALID_PLANNER: u16 = 201;
    /// Transform failure.
    pub const TF_ERROR: u16 = 202;
    /// Start outside the map.
    pub const START_OUTSIDE_MAP: u16 = 203;
    /// Goal outside the map.
    pub const GOAL_OUTSIDE_MAP: u16 = 204;
    /// Start in an obstacle.
    pub const START_OCCUPIED: u16 = 205;
    /// Goal in an obstacle.
    pub const GOAL_OCCUPIED: u16 = 206;
    /// Timeout.
    pub const TIMEOUT: u16 = 207;
    /// No collision-free path.
    pub const NO_VALID_PATH: u16 = 208;
}

ros_msg! {
    /// ComputePathToPose feedback (empty in the `.action`; rosidl's placeholder member).
    #[derive(Default)]
    pub struct ComputePathToPoseFeedback("nav2_msgs", "ComputePathToPose_Feedback") {
        /// rosidl's placeholder member.
        pub structure_needs_at_least_one_member: u8,
    }
}

ros_action!(
    /// nav2_msgs/action/ComputePathToPose.
    ComputePathToPose, "nav2_msgs", "ComputePathToPose",
    ComputePathToPoseGoal, ComputePathToPoseResult, ComputePathToPoseFeedback
);

ros_msg! {
    /// ClearEntireCostmap request (`std_msgs/Empty request`).
    #[derive(Default)]
    pub struct ClearEntireCostmapRequest("nav2_msgs", "ClearEntireCostmap_Request") {
        /// No content.
        pub request: Empty,
    }
}

ros_msg! {
    /// ClearEntireCostmap response (`std_msgs/Empty response`).
    #[derive(Default)]
    pub struct ClearEntireCostmapResponse("nav2_msgs", "ClearEntireCostmap_Response") {
        /// No content.
        pub response: Empty,
    }
}

/// nav2_msgs/srv/ClearEntireCostmap (the obstacle layer's clear service, in Nav2's style).
#[derive(Debug, Clone, Copy, Default)]
pub struct ClearEntireCostmap;

impl crate::RosService for ClearEntireCostmap {
    type Request = ClearEntireCostmapRequest;
    type Response = ClearEntireCostmapResponse;
    const PACKAGE: &'static str = "nav2_msgs";
    const NAME: &'static str = "ClearEntireCostmap";
}
