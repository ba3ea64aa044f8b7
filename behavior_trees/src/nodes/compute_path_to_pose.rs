//! `ComputePathToPose` (Nav2's ID and ports): asks the `compute_path_to_pose` action server
//! (nav2_msgs/action/ComputePathToPose; ours is the NMPC's feasibility check, planner_id "route"
//! a global route) for a path from the robot (or `start`) to `goal`, and writes it to `path`.

use bt_runtime::ports::{input_port, output_port};
use bt_runtime::{NodeStatus, PortSpec, TickContext, TickError};
use interfaces::nav2_msgs::{ComputePathToPose as Action, ComputePathToPoseGoal, ComputePathToPoseResult};

use crate::action_node::{set_output_if_bound, ActionLeaf, LeafError};
use crate::types::{PathPort, PosePort};

/// XML ID.
pub const ID: &str = "ComputePathToPose";

/// The leaf.
#[derive(Debug, Default)]
pub struct ComputePathToPose;

impl ActionLeaf for ComputePathToPose {
    type Action = Action;
    const ID: &'static str = ID;
    const DEFAULT_SERVER_NAME: &'static str = "compute_path_to_pose";
    const TIMEOUT_CODE: u16 = ComputePathToPoseResult::TIMEOUT;
    const UNKNOWN_CODE: u16 = ComputePathToPoseResult::UNKNOWN;

    fn own_ports() -> Vec<PortSpec> {
        vec![
            input_port::<PosePort>("goal")
                .required()
                .describe("Destination to plan to"),
            input_port::<PosePort>("start").describe("Start pose of the path; the robot's pose when not set"),
            input_port::<bool>("use_start").describe("Use `start` (default: true when `start` is set)"),
            input_port::<String>("planner_id")
                .default_value("")
                .describe("Planner to use (\"route\": global route)"),
            output_port::<PathPort>("path").describe("Path created by the planner"),
        ]
    }

    fn goal_from_ports(&mut self, ctx: &TickContext<'_>) -> Result<ComputePathToPoseGoal, LeafError> {
        let bad = |e: TickError| LeafError {
            code: Self::UNKNOWN_CODE,
            msg: e.to_string(),
        };
        let goal = ctx.get_input::<PosePort>("goal").map_err(bad)?.0;
        let start = ctx.try_input::<PosePort>("start").map_err(bad)?;
        let use_start = ctx
            .try_input::<bool>("use_start")
            .map_err(bad)?
            .unwrap_or(start.is_some());
        let planner_id = ctx.try_input::<String>("planner_id").map_err(bad)?.unwrap_or_default();
        Ok(ComputePathToPoseGoal {
            goal,
            start: start.map(|s| s.0).unwrap_or_default(),
            planner_id,
            use_start,
        })
    }

    fn result_error(r: &ComputePathToPoseResult) -> LeafError {
        LeafError {
            code: r.error_code,
            msg: r.error_msg.clone(),
        }
    }

    fn on_success(&mut self, ctx: &mut TickContext<'_>, r: &ComputePathToPoseResult) -> Result<NodeStatus, TickError> {
        set_output_if_bound(ctx, "path", PathPort(r.path.clone()))?;
        Ok(NodeStatus::Success)
    }
}
