//! `GoalReached` (Nav2's condition, ID and ports): SUCCESS when the robot is within the
//! navigator's `goal_reached_tol` (m, default 0.25; planar distance) of `goal`, else FAILURE. The
//! robot pose is `robot_base_frame` (empty: the navigator's) in the goal's frame (empty: the
//! navigator's `global_frame`), through [`crate::NavState::robot_pose_in`]; no pose: FAILURE.
//!
//! Usage in XML (stop replanning once there):
//! ```xml
//! <Fallback>
//!   <GoalReached goal="{goal}"/>
//!   <ComputePathToPose goal="{goal}" path="{path}"/>
//! </Fallback>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeStatus, PortSpec, TickContext, TickError};

use crate::frames::frame_ports;
use crate::types::{planar_distance, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "GoalReached";

/// Ports (Nav2's).
pub const PORTS: &[PortSpec] = &[
    input_port::<PosePort>("goal").describe("Destination"),
    input_port::<String>("robot_base_frame").describe("Robot base frame (empty: the navigator's robot_base_frame)"),
];

/// Registers `GoalReached`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    f.register_condition(
        ID,
        PORTS,
        move |ctx: &mut TickContext<'_>| -> Result<NodeStatus, TickError> {
            let goal = ctx.get_input::<PosePort>("goal")?.0;
            let (_, base) = frame_ports(ctx)?;
            let tol = state.tree_node_params().goal_reached_tol_m;
            match state.robot_pose_in(&goal.header.frame_id, &base) {
                Ok(robot) if planar_distance(&robot, &goal) <= tol => Ok(NodeStatus::Success),
                Ok(_) => Ok(NodeStatus::Failure),
                Err(e) => {
                    tracing::debug!("{}: current robot pose is not available: {e}", ctx.path());
                    Ok(NodeStatus::Failure)
                }
            }
        },
    );
}
