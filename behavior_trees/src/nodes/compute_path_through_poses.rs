//! `ComputePathThroughPoses` (Nav2's ID, ports and error codes): asks the planner's
//! `compute_path_through_poses` action server (nav2_msgs/action/ComputePathThroughPoses, Kilted
//! layout) for one path from the robot (or `start`) through `goals` in order, and writes it to
//! `path`. `use_start` is set when `start` is given, as Nav2 does. The Kilted goal's `goals` is a
//! `nav_msgs/Goals`; its header is taken from the first pose (our goal list carries none). An
//! empty `goals` fails at once with `NO_VIAPOINTS_GIVEN` (309), what the server would answer. A
//! changed `goals` while running is sent again. No server: `TIMEOUT` (307).
//!
//! Usage in XML:
//! ```xml
//! <ComputePathThroughPoses goals="{goals}" path="{path}" planner_id="{selected_planner}"
//!                          error_code_id="{compute_path_error_code}" error_msg="{compute_path_error_msg}"/>
//! ```

use bt_runtime::ports::{input_port, output_port};
use bt_runtime::{NodeStatus, PortSpec, TickContext, TickError};
use interfaces::nav2_msgs::{
    ComputePathThroughPoses as Action, ComputePathThroughPosesGoal, ComputePathThroughPosesResult as Res,
};

use crate::action_node::{set_output_if_bound, ActionLeaf, LeafError};
use crate::leaf_inputs::{port_error, result_error};
use crate::types::{GoalsPort, PathPort, PosePort};

/// XML ID.
pub const ID: &str = "ComputePathThroughPoses";

/// The leaf.
#[derive(Debug, Default)]
pub struct ComputePathThroughPoses;

impl ActionLeaf for ComputePathThroughPoses {
    type Action = Action;
    const ID: &'static str = ID;
    const DEFAULT_SERVER_NAME: &'static str = "compute_path_through_poses";
    const TIMEOUT_CODE: u16 = Res::TIMEOUT;
    const UNKNOWN_CODE: u16 = Res::UNKNOWN;

    fn own_ports() -> Vec<PortSpec> {
        vec![
            input_port::<GoalsPort>("goals").describe("Destinations to plan through"),
            input_port::<PosePort>("start").describe("Start pose of the path if overriding current robot pose"),
            input_port::<String>("planner_id")
                .default_value("")
                .describe("Mapped name to the planner plugin type to use"),
            output_port::<PathPort>("path").describe("Path created by ComputePathThroughPoses node"),
        ]
    }

    fn goal_from_ports(&mut self, ctx: &TickContext<'_>) -> Result<ComputePathThroughPosesGoal, LeafError> {
        let bad = port_error(Res::UNKNOWN);
        let goals = ctx.try_input::<GoalsPort>("goals").map_err(&bad)?.unwrap_or_default();
        if goals.0.is_empty() {
            return Err(LeafError {
                code: Res::NO_VIAPOINTS_GIVEN,
                msg: format!("{}: no poses to plan through (port `goals` unset or empty)", ctx.path()),
            });
        }
        let start = ctx.try_input::<PosePort>("start").map_err(&bad)?;
        Ok(ComputePathThroughPosesGoal {
            goals: goals.into_msg(),
            use_start: start.is_some(),
            start: start.map(|s| s.0).unwrap_or_default(),
            planner_id: ctx.try_input::<String>("planner_id").map_err(&bad)?.unwrap_or_default(),
        })
    }

    fn result_error(r: &Res) -> LeafError {
        result_error(r.error_code, &r.error_msg)
    }

    fn on_success(&mut self, ctx: &mut TickContext<'_>, r: &Res) -> Result<NodeStatus, TickError> {
        set_output_if_bound(ctx, "path", PathPort(r.path.clone()))?;
        Ok(NodeStatus::Success)
    }
}
