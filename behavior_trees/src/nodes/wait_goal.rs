//! `WaitGoal` (the paper's Figure 5): RUNNING until the navigator has an active goal, then writes
//! it to `goal` (and all poses of a NavigateThroughPoses goal to `goals`) and returns SUCCESS.

use bt_runtime::ports::output_port;
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};

use crate::action_node::set_output_if_bound;
use crate::state::NavState;
use crate::types::{GoalsPort, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "WaitGoal";

/// Ports.
pub fn ports() -> &'static [PortSpec] {
    const P: &[PortSpec] = &[
        output_port::<PosePort>("goal").describe("The active goal"),
        output_port::<GoalsPort>("goals").describe("All poses of a NavigateThroughPoses goal"),
    ];
    P
}

/// The node.
#[derive(Debug)]
pub struct WaitGoal {
    state: NavState,
}

impl TreeNode for WaitGoal {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let (goal, goals) = {
            let d = self.state.lock();
            (d.goal.clone(), d.goals.clone())
        };
        match goal {
            None => Ok(NodeStatus::Running),
            Some(g) => {
                set_output_if_bound(ctx, "goal", PosePort(g))?;
                set_output_if_bound(ctx, "goals", GoalsPort(goals))?;
                Ok(NodeStatus::Success)
            }
        }
    }
}

/// Registers `WaitGoal`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    f.register_node(ID, NodeKind::Action, ports(), move |_| {
        Ok(Box::new(WaitGoal { state: state.clone() }))
    });
}
