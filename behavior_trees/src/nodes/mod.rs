//! Our BT node library, one node per file named after its XML ID, ports declared beside it.
//!
//! | ID | kind | what |
//! | --- | --- | --- |
//! | `ComputePathToPose` | action | Nav2's: path (or global route, `planner_id="route"`) from the planner server |
//! | `ReachPose` | action | ours: drive to `goal` with the NMPC (`reach_pose` server) |
//! | `WaitGoal` | action | paper: RUNNING until the navigator wrote `goal` on the blackboard |
//! | `GoalUpdate` | action | paper: SUCCESS when the navigator's current goal is on the blackboard |
//! | `GoalUpdated` | condition | Nav2's: SUCCESS when `goal`/`goals` changed since the last tick |
//! | `PoseIsFeasible` | condition | paper: goal and path ahead still clear of the current obstacle circles |
//! | `GlobalRecoveryAction` | action | paper: stop, forget the path, count a recovery |
//! | `ClearEntireCostmap` | action | Nav2's: call the obstacle layer's clear service |
//! | `Wait` | action | Nav2's: wait `wait_duration` s (timed locally) |
//! | `LoopPoses` | decorator | ours: tick the child once per pose of a route (`path`) or of `goals` |
//!
//! Recovery nodes (`Wait`, `ClearEntireCostmap`, `GlobalRecoveryAction`) count themselves in the
//! root blackboard's `number_recoveries` (int), which the navigator reports as feedback.

pub mod clear_entire_costmap;
pub mod compute_path_to_pose;
pub mod global_recovery_action;
pub mod goal_update;
pub mod goal_updated;
pub mod loop_poses;
pub mod pose_is_feasible;
pub mod reach_pose;
pub mod wait;
pub mod wait_goal;

use bt_runtime::{Factory, TickContext};

use crate::action_node::{ports_of, ActionLeaf, RosActionNode};
use crate::NavContext;

/// Registers one action leaf type.
pub fn register_action_leaf<L: ActionLeaf>(f: &mut Factory, cx: &NavContext) {
    let ros = cx.ros.clone();
    f.register_stateful_action(L::ID, ports_of::<L>(), move || RosActionNode::<L>::new(ros.clone()));
}

/// Registers every node of the library.
pub fn register_all(f: &mut Factory, cx: &NavContext) {
    register_action_leaf::<compute_path_to_pose::ComputePathToPose>(f, cx);
    register_action_leaf::<reach_pose::ReachPose>(f, cx);
    wait_goal::register(f, cx);
    goal_update::register(f, cx);
    goal_updated::register(f, cx);
    pose_is_feasible::register(f, cx);
    global_recovery_action::register(f, cx);
    clear_entire_costmap::register(f, cx);
    wait::register(f, cx);
    loop_poses::register(f, cx);
}

/// Root blackboard key counting recoveries (Nav2's `number_recoveries`).
pub const NUMBER_RECOVERIES: &str = "number_recoveries";

/// Adds one to the root blackboard's `number_recoveries`.
pub fn increment_recoveries(ctx: &mut TickContext<'_>) {
    let n = ctx.blackboard().get::<i32>(0, NUMBER_RECOVERIES).unwrap_or(0);
    let now = ctx.now();
    ctx.blackboard_mut().set(0, NUMBER_RECOVERIES, n.saturating_add(1), now);
}
