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
//! | `LoopPoses` | decorator | ours: tick the child once per pose of a route (`path`) or of `goals` |
//!
//! Nav2's catalogue (IDs, ports, defaults and error codes as Nav2 Kilted's; `RateController`,
//! `PipelineSequence`, `RecoveryNode`, `RoundRobin`, `SingleTrigger` are bt_runtime built-ins):
//!
//! | ID | kind | what |
//! | --- | --- | --- |
//! | `FollowPath` | action | `follow_path` server: track `path` |
//! | `ComputePathThroughPoses` | action | `compute_path_through_poses` server: one path through `goals` |
//! | `Spin` / `BackUp` / `DriveOnHeading` / `Wait` | action | behavior server's `spin` / `backup` / `drive_on_heading` / `wait` |
//! | `NavigateToPose` / `NavigateThroughPoses` | action | another navigator's actions |
//! | `TruncatePath` | action | drop the poses within `distance` of the path's end |
//! | `TruncatePathLocal` | action | the path window around the robot |
//! | `RemovePassedGoals` | action | drop the goals within `radius` of the robot, mark them COMPLETED |
//! | `GetPoseFromPath` | action | pose `index` of `path` |
//! | `PlannerSelector`, `ControllerSelector`, `GoalCheckerSelector`, `ProgressCheckerSelector`, `SmootherSelector` | action | plugin name from a topic, else the default |
//! | `DistanceController` | decorator | tick the child every `distance` m travelled |
//! | `SpeedController` | decorator | tick the child at a rate scaled by the robot's speed |
//! | `GoalUpdater` | decorator | goal from the `goal_update` / `goals_update` topics when newer |
//! | `PathLongerOnApproach` | decorator | tick the child when a replanned path near the goal is much longer |
//! | `GoalReached` | condition | robot within `goal_reached_tol` of `goal` |
//! | `GlobalUpdatedGoal` | condition | `goal`/`goals` changed since the previous tick (never reset) |
//! | `IsStuck` | condition | deceleration beyond -10 m/s² |
//! | `TransformAvailable` | condition | the TF source connects `parent` and `child` |
//! | `IsPathValid` | condition | `is_path_valid` service says `path` is free (RUNNING while asking) |
//! | `TimeExpired` | condition | `seconds` passed since the run started / last fired |
//! | `DistanceTraveled` | condition | robot `distance` m from where the run started / last fired |
//! | `AreErrorCodesPresent`, `WouldAControllerRecoveryHelp`, `WouldAPlannerRecoveryHelp` | condition | `error_code` in a list |
//!
//! Blackboard keys the nodes read implicitly (besides their port bindings): `server_timeout`
//! (ms; every action leaf, `ClearEntireCostmap`, `IsPathValid`), `number_recoveries` (root, read
//! and incremented by `Spin` with `is_recovery`, `BackUp`, `Wait`, `ClearEntireCostmap`,
//! `GlobalRecoveryAction`), `goal` / `goals` (default bindings of `GoalUpdated`,
//! `GlobalUpdatedGoal`, `SpeedController`). The navigator's parameters they read come through
//! [`crate::NavState::tree_node_params`].
//!
//! Recovery nodes count themselves in the root blackboard's `number_recoveries` (int), which the
//! navigator reports as feedback.

pub mod are_error_codes_present;
pub mod back_up;
pub mod clear_entire_costmap;
pub mod compute_path_through_poses;
pub mod compute_path_to_pose;
pub mod controller_selector;
pub mod distance_controller;
pub mod distance_traveled;
pub mod drive_on_heading;
pub mod follow_path;
pub mod get_pose_from_path;
pub mod global_recovery_action;
pub mod global_updated_goal;
pub mod goal_checker_selector;
pub mod goal_reached;
pub mod goal_update;
pub mod goal_updated;
pub mod goal_updater;
pub mod is_path_valid;
pub mod is_stuck;
pub mod loop_poses;
pub mod navigate_through_poses;
pub mod navigate_to_pose;
pub mod path_longer_on_approach;
pub mod planner_selector;
pub mod pose_is_feasible;
pub mod progress_checker_selector;
pub mod reach_pose;
pub mod remove_passed_goals;
pub mod smoother_selector;
pub mod speed_controller;
pub mod spin;
pub mod time_expired;
pub mod transform_available;
pub mod truncate_path;
pub mod truncate_path_local;
pub mod wait;
pub mod wait_goal;
pub mod would_a_controller_recovery_help;
pub mod would_a_planner_recovery_help;

use bt_runtime::{Factory, NodeStatus, StatefulAction, TickContext, TickError};

use crate::action_node::{ports_of, ActionLeaf, RosActionNode};
use crate::NavContext;

/// Registers one action leaf type.
pub fn register_action_leaf<L: ActionLeaf>(f: &mut Factory, cx: &NavContext) {
    let ros = cx.ros.clone();
    f.register_stateful_action(L::ID, ports_of::<L>(), move || RosActionNode::<L>::new(ros.clone()));
}

/// When a recovery leaf counts itself in `number_recoveries`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CountsAsRecovery {
    /// On every start (Nav2's `BackUp`, `Wait`).
    Always,
    /// On every start while its `is_recovery` port is true (Nav2's `Spin`).
    IfIsRecovery,
}

/// An action leaf that counts one recovery when it starts, before sending its goal (Nav2's
/// `increment_recovery_count()` in `on_tick`).
pub struct RecoveryLeaf<A> {
    inner: A,
    counts: CountsAsRecovery,
}

impl<A: StatefulAction> StatefulAction for RecoveryLeaf<A> {
    fn on_start(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let count = match self.counts {
            CountsAsRecovery::Always => true,
            CountsAsRecovery::IfIsRecovery => ctx.try_input::<bool>("is_recovery")?.unwrap_or(true),
        };
        if count {
            increment_recoveries(ctx);
        }
        self.inner.on_start(ctx)
    }
    fn on_running(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.inner.on_running(ctx)
    }
    fn on_halted(&mut self, ctx: &mut TickContext<'_>) {
        self.inner.on_halted(ctx);
    }
}

/// Registers an action leaf type that counts itself as a recovery.
pub fn register_recovery_leaf<L: ActionLeaf>(f: &mut Factory, cx: &NavContext, counts: CountsAsRecovery) {
    let ros = cx.ros.clone();
    f.register_stateful_action(L::ID, ports_of::<L>(), move || RecoveryLeaf {
        inner: RosActionNode::<L>::new(ros.clone()),
        counts,
    });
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
    loop_poses::register(f, cx);

    // Nav2's catalogue.
    register_action_leaf::<follow_path::FollowPath>(f, cx);
    register_action_leaf::<compute_path_through_poses::ComputePathThroughPoses>(f, cx);
    register_action_leaf::<drive_on_heading::DriveOnHeading>(f, cx);
    register_action_leaf::<navigate_to_pose::NavigateToPose>(f, cx);
    register_action_leaf::<navigate_through_poses::NavigateThroughPoses>(f, cx);
    register_recovery_leaf::<spin::Spin>(f, cx, CountsAsRecovery::IfIsRecovery);
    register_recovery_leaf::<back_up::BackUp>(f, cx, CountsAsRecovery::Always);
    register_recovery_leaf::<wait::Wait>(f, cx, CountsAsRecovery::Always);
    for spec in [
        planner_selector::SPEC,
        controller_selector::SPEC,
        goal_checker_selector::SPEC,
        progress_checker_selector::SPEC,
        smoother_selector::SPEC,
    ] {
        spec.register(f, cx);
    }
    let regs: &[fn(&mut Factory, &NavContext)] = &[
        truncate_path::register,
        truncate_path_local::register,
        remove_passed_goals::register,
        get_pose_from_path::register,
        distance_controller::register,
        speed_controller::register,
        goal_updater::register,
        path_longer_on_approach::register,
        goal_reached::register,
        global_updated_goal::register,
        is_stuck::register,
        transform_available::register,
        is_path_valid::register,
        time_expired::register,
        distance_traveled::register,
        are_error_codes_present::register,
        would_a_controller_recovery_help::register,
        would_a_planner_recovery_help::register,
    ];
    for r in regs {
        r(f, cx);
    }
}

/// Root blackboard key counting recoveries (Nav2's `number_recoveries`).
pub const NUMBER_RECOVERIES: &str = "number_recoveries";

/// Adds one to the root blackboard's `number_recoveries`.
pub fn increment_recoveries(ctx: &mut TickContext<'_>) {
    let n = ctx.blackboard().get::<i32>(0, NUMBER_RECOVERIES).unwrap_or(0);
    let now = ctx.now();
    ctx.blackboard_mut().set(0, NUMBER_RECOVERIES, n.saturating_add(1), now);
}
