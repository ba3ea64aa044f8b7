//! `GoalUpdate` (the paper's Figure 5): copies the navigator's current goal (updated in place by a
//! preempting NavigateToPose) into `goal` / `goals`; SUCCESS when a goal is active, else FAILURE.

use bt_runtime::ports::output_port;
use bt_runtime::{Factory, NodeStatus, PortSpec, TickContext, TickError};

use crate::action_node::set_output_if_bound;
use crate::types::{GoalsPort, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "GoalUpdate";

/// Ports.
pub const PORTS: &[PortSpec] = &[
    output_port::<PosePort>("goal").describe("The navigator's current goal"),
    output_port::<GoalsPort>("goals").describe("The navigator's current goal poses"),
];

/// Registers `GoalUpdate` (a synchronous action).
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    f.register_sync_action(
        ID,
        PORTS,
        move |ctx: &mut TickContext<'_>| -> Result<NodeStatus, TickError> {
            let (goal, goals) = {
                let d = state.lock();
                (d.goal.clone(), d.goals.clone())
            };
            let Some(g) = goal else { return Ok(NodeStatus::Failure) };
            set_output_if_bound(ctx, "goal", PosePort(g))?;
            set_output_if_bound(ctx, "goals", GoalsPort(goals))?;
            Ok(NodeStatus::Success)
        },
    );
}
