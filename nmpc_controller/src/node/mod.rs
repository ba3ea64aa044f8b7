//! The `nmpc_controller` node: the goal logic of `reach_pose` and `compute_path_to_pose` as
//! plain state machines and functions (no DDS, unit-tested), and the thin ROS 2 adapter around them.
//!
//! # On the wire (names relative to the node's namespace, remappable with `-r`)
//!
//! | kind | name | type | notes |
//! | --- | --- | --- | --- |
//! | sub | `odom` (`odom_topic`) | nav_msgs/Odometry | best effort; NaN/inf samples rejected; freshness, and the pose when TF lacks `global_frame` <- `robot_base_frame` |
//! | sub | `/tf`, `/tf_static` | tf2_msgs/TFMessage | the robot pose (`global_frame` <- `robot_base_frame`, re-read every control step), goals' and obstacles' frames |
//! | sub | `obstacles` | omninav_msgs/ObstacleArray | best effort; ignored after `obstacle_timeout`; transformed from its header frame into `global_frame` |
//! | pub | `cmd_vel` | geometry_msgs/Twist (TwistStamped: `enable_stamped_cmd_vel`) | every `dt` while a goal runs; zero at every end |
//! | pub | `local_plan` | nav_msgs/Path | the predicted horizon, every `dt` |
//! | pub | `plan` | nav_msgs/Path | transient local; each compute_path_to_pose result |
//! | action | `reach_pose` | omninav_msgs/action/ReachPose | one goal at a time, a new one preempts |
//! | action | `compute_path_to_pose` | nav2_msgs/action/ComputePathToPose (Kilted) | `planner_id` "", "nmpc", "rollout", "horizon", "route" |
//!
//! ReachPose ends SUCCEEDED inside the tolerance; ABORTED with INFEASIBLE (9201), STALLED (9202),
//! ODOM_STALE (9203), SOLVER_FAILED (9204), TF_ERROR (9205), INVALID_GOAL (9206), or UNKNOWN
//! (9200, "preempted by a new goal"); CANCELED on cancel. ComputePathToPose uses Nav2's codes:
//! UNKNOWN 200 (NaN input), INVALID_PLANNER 201, TF_ERROR 202 (foreign frame, no odometry yet),
//! GOAL_OUTSIDE_MAP 204 (`route`: goal beyond its `max_goal_distance_m`), START_OCCUPIED 205,
//! GOAL_OCCUPIED 206, TIMEOUT 207, NO_VALID_PATH 208 (also `route` beyond `max_poses`); the
//! route's bounds: [`crate::route::RouteSettings`]. Parameters: see [`NmpcNodeParams`].
//!
//! Frames (Nav2's names): goals, starts and reference paths in any frame TF knows are checked
//! (NaN/inf, zero quaternion, beyond [`ros_node::tf::MAX_GOAL_COORDINATE_M`]: INVALID_GOAL /
//! UNKNOWN naming the field; a finite non-unit quaternion is normalized) and transformed into
//! `global_frame` when received; a frame TF cannot transform ends TF_ERROR naming it.

pub mod config;
pub mod controller;
pub mod executor;
pub mod planner;
pub mod ros;

pub use config::NmpcNodeParams;
pub use controller::{ControlOutcome, ControlStep, Controller, FailureKind, NmpcController};
pub use executor::{ExecutorSettings, Feedback, GoalEnd, ReachGoal, ReachPoseError, ReachPoseExecutor, Tick};
pub use planner::{plan_path, Plan, PlanError, PlanSettings, Planner};
pub use ros::{NmpcControllerNode, NodeError};
