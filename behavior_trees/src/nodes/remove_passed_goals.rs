//! `RemovePassedGoals` (Nav2's action, ID, ports and default): writes to `output_goals` the
//! `input_goals` without the leading goals within `radius` m (planar) of the robot, always
//! keeping the last one; each removed goal is marked `COMPLETED` in the waypoint statuses
//! (`input_waypoint_statuses` -> `output_waypoint_statuses`: the first PENDING status whose pose
//! equals the goal; none: FAILURE, as Nav2). The robot pose is `robot_base_frame` (empty: the
//! navigator's) in the first goal's frame ([`crate::NavState::robot_pose_in`]); none: FAILURE.
//! Empty or unset goals are written unchanged. Otherwise SUCCESS.
//!
//! Usage in XML:
//! ```xml
//! <RemovePassedGoals input_goals="{goals}" output_goals="{goals}" radius="0.7"
//!                    input_waypoint_statuses="{waypoint_statuses}" output_waypoint_statuses="{waypoint_statuses}"/>
//! ```

use bt_runtime::ports::{input_port, output_port};
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};
use interfaces::nav2_msgs::WaypointStatus;

use crate::action_node::set_output_if_bound;
use crate::frames::frame_ports;
use crate::state::NavState;
use crate::types::{planar_distance, GoalsPort, WaypointStatusesPort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "RemovePassedGoals";

/// Ports (Nav2's).
pub const PORTS: &[PortSpec] = &[
    input_port::<GoalsPort>("input_goals").describe("Original goals to remove viapoints from"),
    output_port::<GoalsPort>("output_goals").describe("Goals with passed viapoints removed"),
    input_port::<f64>("radius")
        .default_value("0.5")
        .describe("radius to goal for it to be considered for removal (m)"),
    input_port::<String>("robot_base_frame").describe("Robot base frame (empty: the navigator's robot_base_frame)"),
    input_port::<WaypointStatusesPort>("input_waypoint_statuses")
        .describe("Original waypoint_statuses to mark waypoint status from"),
    output_port::<WaypointStatusesPort>("output_waypoint_statuses")
        .describe("Waypoint_statuses with passed waypoints marked"),
];

/// The node.
#[derive(Debug)]
pub struct RemovePassedGoals {
    state: NavState,
    warned_no_statuses: bool,
}

impl TreeNode for RemovePassedGoals {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let radius: f64 = ctx.get_input("radius")?;
        if !radius.is_finite() {
            return Err(ctx.error(format!("radius must be a finite number of metres, got {radius}")));
        }
        let mut goals = ctx.try_input::<GoalsPort>("input_goals")?.unwrap_or_default();
        if goals.0.is_empty() {
            set_output_if_bound(ctx, "output_goals", goals)?;
            return Ok(NodeStatus::Success);
        }
        let (_, base) = frame_ports(ctx)?;
        let robot = match self.state.robot_pose_in(&goals.0[0].header.frame_id, &base) {
            Ok(p) => p,
            Err(e) => {
                tracing::debug!("{}: current robot pose is not available: {e}", ctx.path());
                return Ok(NodeStatus::Failure);
            }
        };
        let statuses = ctx.try_input::<WaypointStatusesPort>("input_waypoint_statuses")?;
        if statuses.is_none() && !self.warned_no_statuses {
            self.warned_no_statuses = true;
            tracing::warn!("{}: missing [input_waypoint_statuses] port input", ctx.path());
        }
        let has_statuses = statuses.is_some();
        let mut statuses = statuses.unwrap_or_default();
        while goals.0.len() > 1 && planar_distance(&goals.0[0], &robot) <= radius {
            if has_statuses {
                let first = &goals.0[0];
                let Some(s) = statuses
                    .0
                    .iter_mut()
                    .find(|s| s.waypoint_status == WaypointStatus::PENDING && s.waypoint_pose == *first)
                else {
                    tracing::warn!("{}: no PENDING waypoint status matches a passed goal", ctx.path());
                    return Ok(NodeStatus::Failure);
                };
                s.waypoint_status = WaypointStatus::COMPLETED;
            }
            goals.0.remove(0);
        }
        set_output_if_bound(ctx, "output_goals", goals)?;
        // Nav2 writes an empty list when none came in, which makes the next tick fail to match
        // any passed goal; without statuses in, none go out.
        if has_statuses {
            set_output_if_bound(ctx, "output_waypoint_statuses", statuses)?;
        }
        Ok(NodeStatus::Success)
    }
}

/// Registers `RemovePassedGoals`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    f.register_node(ID, NodeKind::Action, PORTS, move |_| {
        Ok(Box::new(RemovePassedGoals {
            state: state.clone(),
            warned_no_statuses: false,
        }))
    });
}
