//! nav2_msgs in the **Kilted** layout (Nav2 1.4, branch `kilted`): the actions NavigateToPose,
//! NavigateThroughPoses, ComputePathToPose, ComputePathThroughPoses, FollowPath and the behavior
//! server's Spin, BackUp, DriveOnHeading and Wait; the services ClearEntireCostmap and
//! IsPathValid. NavigateToPose, ComputePathToPose and FollowPath are the same in Jazzy; these are
//! not: NavigateThroughPoses and ComputePathThroughPoses (Jazzy: `geometry_msgs/PoseStamped[]`,
//! no waypoint statuses), Spin/BackUp/DriveOnHeading (Jazzy: no `disable_collision_checks`), Wait
//! (Jazzy: no error codes) and IsPathValid (Jazzy: no `max_cost`, `consider_unknown_as_obstacle`).

use crate::builtin_interfaces::Duration;
use crate::geometry_msgs::{Point, PoseStamped};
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

ros_msg! {
    /// ComputePathThroughPoses goal (Kilted: `nav_msgs/Goals goals`).
    #[derive(Default)]
    pub struct ComputePathThroughPosesGoal("nav2_msgs", "ComputePathThroughPoses_Goal") {
        /// The poses to pass through, in order.
        pub goals: Goals,
        /// Start, used only when `use_start`.
        pub start: PoseStamped,
        /// Planner plugin id; empty = the default.
        pub planner_id: String,
        /// Use `start` instead of the current pose.
        pub use_start: bool,
    }
}

ros_msg! {
    /// ComputePathThroughPoses result.
    #[derive(Default)]
    pub struct ComputePathThroughPosesResult("nav2_msgs", "ComputePathThroughPoses_Result") {
        /// The path.
        pub path: Path,
        /// Time the planner took.
        pub planning_time: Duration,
        /// 0 = success, else `ComputePathThroughPosesResult::*`.
        pub error_code: u16,
        /// Error text.
        pub error_msg: String,
    }
}

impl ComputePathThroughPosesResult {
    /// Success.
    pub const NONE: u16 = 0;
    /// Unknown failure.
    pub const UNKNOWN: u16 = 300;
    /// Unknown planner id.
    pub const INVALID_PLANNER: u16 = 301;
    /// Transform failure.
    pub const TF_ERROR: u16 = 302;
    /// Start outside the map.
    pub const START_OUTSIDE_MAP: u16 = 303;
    /// A goal outside the map.
    pub const GOAL_OUTSIDE_MAP: u16 = 304;
    /// Start in an obstacle.
    pub const START_OCCUPIED: u16 = 305;
    /// A goal in an obstacle.
    pub const GOAL_OCCUPIED: u16 = 306;
    /// Timeout.
    pub const TIMEOUT: u16 = 307;
    /// No collision-free path.
    pub const NO_VALID_PATH: u16 = 308;
    /// No poses in the goal.
    pub const NO_VIAPOINTS_GIVEN: u16 = 309;
}

ros_msg! {
    /// ComputePathThroughPoses feedback (empty in the `.action`; rosidl's placeholder member).
    #[derive(Default)]
    pub struct ComputePathThroughPosesFeedback("nav2_msgs", "ComputePathThroughPoses_Feedback") {
        /// rosidl's placeholder member.
        pub structure_needs_at_least_one_member: u8,
    }
}

ros_action!(
    /// nav2_msgs/action/ComputePathThroughPoses (Kilted layout).
    ComputePathThroughPoses, "nav2_msgs", "ComputePathThroughPoses",
    ComputePathThroughPosesGoal, ComputePathThroughPosesResult, ComputePathThroughPosesFeedback
);

ros_msg! {
    /// FollowPath goal.
    #[derive(Default)]
    pub struct FollowPathGoal("nav2_msgs", "FollowPath_Goal") {
        /// The path to follow.
        pub path: Path,
        /// Controller plugin id; empty = the server's only one.
        pub controller_id: String,
        /// Goal checker plugin id; empty = the server's only one.
        pub goal_checker_id: String,
        /// Progress checker plugin id; empty = the server's only one.
        pub progress_checker_id: String,
    }
}

ros_msg! {
    /// FollowPath result.
    #[derive(Default)]
    pub struct FollowPathResult("nav2_msgs", "FollowPath_Result") {
        /// `std_msgs/Empty result` of the `.action`.
        pub result: Empty,
        /// 0 = success, else `FollowPathResult::*`.
        pub error_code: u16,
        /// Error text.
        pub error_msg: String,
    }
}

impl FollowPathResult {
    /// Success.
    pub const NONE: u16 = 0;
    /// Unknown failure.
    pub const UNKNOWN: u16 = 100;
    /// Unknown controller id.
    pub const INVALID_CONTROLLER: u16 = 101;
    /// Transform failure.
    pub const TF_ERROR: u16 = 102;
    /// The path is empty or unusable.
    pub const INVALID_PATH: u16 = 103;
    /// The controller ran out of patience.
    pub const PATIENCE_EXCEEDED: u16 = 104;
    /// The progress checker saw no progress.
    pub const FAILED_TO_MAKE_PROGRESS: u16 = 105;
    /// No valid command could be computed.
    pub const NO_VALID_CONTROL: u16 = 106;
    /// The controller timed out (also what the BT leaf writes when the server does not answer).
    pub const CONTROLLER_TIMED_OUT: u16 = 107;
}

ros_msg! {
    /// FollowPath feedback.
    #[derive(Default)]
    pub struct FollowPathFeedback("nav2_msgs", "FollowPath_Feedback") {
        /// Distance left along the path (m).
        pub distance_to_goal: f32,
        /// Current speed (m/s).
        pub speed: f32,
    }
}

ros_action!(
    /// nav2_msgs/action/FollowPath.
    FollowPath, "nav2_msgs", "FollowPath", FollowPathGoal, FollowPathResult, FollowPathFeedback
);

ros_msg! {
    /// Spin goal (Kilted).
    #[derive(Default)]
    pub struct SpinGoal("nav2_msgs", "Spin_Goal") {
        /// Angle to turn (rad; the sign gives the direction).
        pub target_yaw: f32,
        /// Time allowed before the behavior gives up.
        pub time_allowance: Duration,
        /// Turn without checking for collisions.
        pub disable_collision_checks: bool,
    }
}

ros_msg! {
    /// Spin result.
    #[derive(Default)]
    pub struct SpinResult("nav2_msgs", "Spin_Result") {
        /// Time the behavior ran.
        pub total_elapsed_time: Duration,
        /// 0 = success, else `SpinResult::*`.
        pub error_code: u16,
        /// Error text.
        pub error_msg: String,
    }
}

impl SpinResult {
    /// Success.
    pub const NONE: u16 = 0;
    /// Unknown failure.
    pub const UNKNOWN: u16 = 700;
    /// Timeout (also the BT leaf's code when the server does not answer).
    pub const TIMEOUT: u16 = 701;
    /// Transform failure.
    pub const TF_ERROR: u16 = 702;
    /// A collision ahead.
    pub const COLLISION_AHEAD: u16 = 703;
}

ros_msg! {
    /// Spin feedback.
    #[derive(Default)]
    pub struct SpinFeedback("nav2_msgs", "Spin_Feedback") {
        /// Angle turned so far (rad).
        pub angular_distance_traveled: f32,
    }
}

ros_action!(
    /// nav2_msgs/action/Spin (Kilted layout).
    Spin, "nav2_msgs", "Spin", SpinGoal, SpinResult, SpinFeedback
);

ros_msg! {
    /// BackUp goal (Kilted).
    #[derive(Default)]
    pub struct BackUpGoal("nav2_msgs", "BackUp_Goal") {
        /// `x`: distance to back up (m); Nav2's leaf leaves `y`, `z` zero.
        pub target: Point,
        /// Speed (m/s).
        pub speed: f32,
        /// Time allowed before the behavior gives up.
        pub time_allowance: Duration,
        /// Move without checking for collisions.
        pub disable_collision_checks: bool,
    }
}

ros_msg! {
    /// BackUp result.
    #[derive(Default)]
    pub struct BackUpResult("nav2_msgs", "BackUp_Result") {
        /// Time the behavior ran.
        pub total_elapsed_time: Duration,
        /// 0 = success, else `BackUpResult::*`.
        pub error_code: u16,
        /// Error text.
        pub error_msg: String,
    }
}

impl BackUpResult {
    /// Success.
    pub const NONE: u16 = 0;
    /// Unknown failure.
    pub const UNKNOWN: u16 = 710;
    /// Timeout (also the BT leaf's code when the server does not answer).
    pub const TIMEOUT: u16 = 711;
    /// Transform failure.
    pub const TF_ERROR: u16 = 712;
    /// Bad distance or speed.
    pub const INVALID_INPUT: u16 = 713;
    /// A collision ahead.
    pub const COLLISION_AHEAD: u16 = 714;
}

ros_msg! {
    /// BackUp feedback.
    #[derive(Default)]
    pub struct BackUpFeedback("nav2_msgs", "BackUp_Feedback") {
        /// Distance covered so far (m).
        pub distance_traveled: f32,
    }
}

ros_action!(
    /// nav2_msgs/action/BackUp (Kilted layout).
    BackUp, "nav2_msgs", "BackUp", BackUpGoal, BackUpResult, BackUpFeedback
);

ros_msg! {
    /// DriveOnHeading goal (Kilted).
    #[derive(Default)]
    pub struct DriveOnHeadingGoal("nav2_msgs", "DriveOnHeading_Goal") {
        /// `x`: distance to drive along the current heading (m); Nav2's leaf leaves `y`, `z` zero.
        pub target: Point,
        /// Speed (m/s).
        pub speed: f32,
        /// Time allowed before the behavior gives up.
        pub time_allowance: Duration,
        /// Move without checking for collisions.
        pub disable_collision_checks: bool,
    }
}

ros_msg! {
    /// DriveOnHeading result.
    #[derive(Default)]
    pub struct DriveOnHeadingResult("nav2_msgs", "DriveOnHeading_Result") {
        /// Time the behavior ran.
        pub total_elapsed_time: Duration,
        /// 0 = success, else `DriveOnHeadingResult::*`.
        pub error_code: u16,
        /// Error text.
        pub error_msg: String,
    }
}

impl DriveOnHeadingResult {
    /// Success.
    pub const NONE: u16 = 0;
    /// Unknown failure.
    pub const UNKNOWN: u16 = 720;
    /// Timeout (also the BT leaf's code when the server does not answer).
    pub const TIMEOUT: u16 = 721;
    /// Transform failure.
    pub const TF_ERROR: u16 = 722;
    /// A collision ahead.
    pub const COLLISION_AHEAD: u16 = 723;
    /// Bad distance or speed.
    pub const INVALID_INPUT: u16 = 724;
}

ros_msg! {
    /// DriveOnHeading feedback.
    #[derive(Default)]
    pub struct DriveOnHeadingFeedback("nav2_msgs", "DriveOnHeading_Feedback") {
        /// Distance covered so far (m).
        pub distance_traveled: f32,
    }
}

ros_action!(
    /// nav2_msgs/action/DriveOnHeading (Kilted layout).
    DriveOnHeading, "nav2_msgs", "DriveOnHeading", DriveOnHeadingGoal, DriveOnHeadingResult, DriveOnHeadingFeedback
);

ros_msg! {
    /// Wait goal.
    #[derive(Default)]
    pub struct WaitGoal("nav2_msgs", "Wait_Goal") {
        /// How long to wait.
        pub time: Duration,
    }
}

ros_msg! {
    /// Wait result (Kilted: with error codes).
    #[derive(Default)]
    pub struct WaitResult("nav2_msgs", "Wait_Result") {
        /// Time the behavior ran.
        pub total_elapsed_time: Duration,
        /// 0 = success, else `WaitResult::*`.
        pub error_code: u16,
        /// Error text.
        pub error_msg: String,
    }
}

impl WaitResult {
    /// Success.
    pub const NONE: u16 = 0;
    /// Unknown failure.
    pub const UNKNOWN: u16 = 740;
    /// Timeout (also the BT leaf's code when the server does not answer).
    pub const TIMEOUT: u16 = 741;
}

ros_msg! {
    /// Wait feedback.
    #[derive(Default)]
    pub struct WaitFeedback("nav2_msgs", "Wait_Feedback") {
        /// Time left.
        pub time_left: Duration,
    }
}

ros_action!(
    /// nav2_msgs/action/Wait (Kilted layout).
    Wait, "nav2_msgs", "Wait", WaitGoal, WaitResult, WaitFeedback
);

ros_msg! {
    /// IsPathValid request (Kilted).
    pub struct IsPathValidRequest("nav2_msgs", "IsPathValid_Request") {
        /// The path to check.
        pub path: Path,
        /// Highest cost a pose may have and still be valid (the `.srv`'s default 254).
        pub max_cost: u8,
        /// Treat unknown cells as obstacles.
        pub consider_unknown_as_obstacle: bool,
    }
}

impl Default for IsPathValidRequest {
    /// The `.srv`'s defaults: `max_cost` 254, `consider_unknown_as_obstacle` false.
    fn default() -> Self {
        IsPathValidRequest {
            path: Path::default(),
            max_cost: 254,
            consider_unknown_as_obstacle: false,
        }
    }
}

ros_msg! {
    /// IsPathValid response.
    #[derive(Default)]
    pub struct IsPathValidResponse("nav2_msgs", "IsPathValid_Response") {
        /// True when every pose of the path is free.
        pub is_valid: bool,
        /// Indices of the poses in collision.
        pub invalid_pose_indices: Vec<i32>,
    }
}

/// nav2_msgs/srv/IsPathValid (the planner server's path check).
#[derive(Debug, Clone, Copy, Default)]
pub struct IsPathValid;

impl crate::RosService for IsPathValid {
    type Request = IsPathValidRequest;
    type Response = IsPathValidResponse;
    const PACKAGE: &'static str = "nav2_msgs";
    const NAME: &'static str = "IsPathValid";
}
