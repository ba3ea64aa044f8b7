//! `GoalUpdated` (Nav2's condition): SUCCESS when the blackboard `goal` or `goals` changed since
//! the previous tick. The first tick after a reset only remembers them and returns FAILURE,
//! exactly as Nav2's `GoalUpdatedCondition`.

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};

use crate::types::{GoalsPort, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "GoalUpdated";

/// Ports (Nav2's defaults `{goal}` / `{goals}`).
pub const PORTS: &[PortSpec] = &[
    input_port::<PosePort>("goal")
        .default_value("{goal}")
        .describe("Destination"),
    input_port::<GoalsPort>("goals")
        .default_value("{goals}")
        .describe("Destinations"),
];

/// The node.
#[derive(Debug, Default)]
pub struct GoalUpdated {
    goal: Option<PosePort>,
    goals: Option<GoalsPort>,
}

impl TreeNode for GoalUpdated {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let goal = ctx.try_input::<PosePort>("goal")?;
        let goals = ctx.try_input::<GoalsPort>("goals")?;
        if ctx.status() == NodeStatus::Idle {
            self.goal = goal;
            self.goals = goals;
            return Ok(NodeStatus::Failure);
        }
        if goal != self.goal || goals != self.goals {
            self.goal = goal;
            self.goals = goals;
            return Ok(NodeStatus::Success);
        }
        Ok(NodeStatus::Failure)
    }
}

/// Registers `GoalUpdated`.
pub fn register(f: &mut Factory, _cx: &NavContext) {
    f.register_node(ID, NodeKind::Condition, PORTS, |_| Ok(Box::new(GoalUpdated::default())));
}
