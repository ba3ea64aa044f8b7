//! `ReachPose` (ours, the paper's action leaf): drives the robot to `goal` through the
//! `reach_pose` action server (omninav_msgs/action/ReachPose, the receding-horizon NMPC).

use bt_runtime::ports::{input_port, output_port};
use bt_runtime::{NodeStatus, PortSpec, TickContext, TickError};
use interfaces::omninav_msgs::{ReachPose as Action, ReachPoseFeedback, ReachPoseGoal, ReachPoseResult};

use crate::action_node::{set_output_if_bound, ActionLeaf, LeafError};
use crate::types::{PathPort, PosePort};

/// XML ID.
pub const ID: &str = "ReachPose";

/// Written to `error_code_id` when the `reach_pose` server is absent, does not acknowledge in
/// time or is lost while running: ReachPose.action's `TIMEOUT` (9207).
pub const REACH_POSE_TIMEOUT: u16 = ReachPoseResult::TIMEOUT;

/// The leaf; also keeps the last feedback's distance for the `distance_remaining` output.
#[derive(Debug, Default)]
pub struct ReachPose;

impl ActionLeaf for ReachPose {
    type Action = Action;
    const ID: &'static str = ID;
    const DEFAULT_SERVER_NAME: &'static str = "reach_pose";
    const TIMEOUT_CODE: u16 = REACH_POSE_TIMEOUT;
    const UNKNOWN_CODE: u16 = ReachPoseResult::UNKNOWN;

    fn own_ports() -> Vec<PortSpec> {
        vec![
            input_port::<PosePort>("goal").required().describe("Pose to reach"),
            input_port::<PathPort>("path").describe("Optional reference path (e.g. from ComputePathToPose)"),
            input_port::<f64>("xy_tolerance")
                .default_value("0.0")
                .describe("Position tolerance (m); 0 = server default"),
            input_port::<f64>("yaw_tolerance")
                .default_value("0.0")
                .describe("Yaw tolerance (rad); 0 = server default"),
            output_port::<PosePort>("final_pose").describe("Pose when the goal ended"),
            output_port::<f64>("distance_remaining").describe("Distance left (m), from the feedback"),
        ]
    }

    fn goal_from_ports(&mut self, ctx: &TickContext<'_>) -> Result<ReachPoseGoal, LeafError> {
        let bad = |e: TickError| LeafError {
            code: ReachPoseResult::INVALID_GOAL,
            msg: e.to_string(),
        };
        let pose = ctx.get_input::<PosePort>("goal").map_err(bad)?.0;
        let path = ctx
            .try_input::<PathPort>("path")
            .map_err(bad)?
            .map(|p| p.0)
            .unwrap_or_default();
        let xy_tolerance = ctx.try_input::<f64>("xy_tolerance").map_err(bad)?.unwrap_or(0.0);
        let yaw_tolerance = ctx.try_input::<f64>("yaw_tolerance").map_err(bad)?.unwrap_or(0.0);
        Ok(ReachPoseGoal {
            pose,
            xy_tolerance,
            yaw_tolerance,
            path,
        })
    }

    fn result_error(r: &ReachPoseResult) -> LeafError {
        LeafError {
            code: r.error_code,
            msg: r.error_msg.clone(),
        }
    }

    fn on_success(&mut self, ctx: &mut TickContext<'_>, r: &ReachPoseResult) -> Result<NodeStatus, TickError> {
        set_output_if_bound(ctx, "final_pose", PosePort(r.final_pose.clone()))?;
        set_output_if_bound(ctx, "distance_remaining", 0.0)?;
        Ok(NodeStatus::Success)
    }

    fn on_feedback(&mut self, ctx: &mut TickContext<'_>, fb: &ReachPoseFeedback) {
        let _ = set_output_if_bound(ctx, "distance_remaining", f64::from(fb.distance_remaining));
    }
}
