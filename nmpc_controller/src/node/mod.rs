//! The `nmpc_controller` node: the goal logic of `reach_pose` and `compute_path_to_pose` as
//! plain state machines and functions (no DDS, unit-tested), and the thin ROS 2 adapter around them.

pub mod config;
pub mod controller;
pub mod executor;
pub mod planner;
pub mod ros;

pub use config::NmpcNodeParams;
pub use controller::{ControlOutcome, ControlStep, Controller, FailureKind, NmpcController};
pub use executor::{ExecutorSettings, Feedback, GoalEnd, ReachGoal, ReachPoseError, ReachPoseExecutor, Tick};
pub use planner::{plan_path, Plan, PlanError, PlanSettings, Planner};
pub use ros::{run_nmpc_controller, serve, NodeError};
