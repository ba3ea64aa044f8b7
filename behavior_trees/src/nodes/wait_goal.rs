//! `WaitGoal` (the paper's Figure 5): RUNNING until the blackboard has a goal (`goal`, which the
//! navigator writes before the first tick of a goal and when a new one preempts in place), then
//! SUCCESS. The goal has one owner, the navigator's goal session: this node only waits for it.
//!
//! Usage in XML (the ports default to Nav2's keys):
//! ```xml
//! <WaitGoal goal="{goal}"/>
//! <WaitGoal goal="{goal}" goals="{goals}"/>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};

use crate::types::{GoalsPort, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "WaitGoal";

/// Ports.
pub const PORTS: &[PortSpec] = &[
    input_port::<PosePort>("goal")
        .default_value("{goal}")
        .describe("The goal the navigator wrote"),
    input_port::<GoalsPort>("goals")
        .default_value("{goals}")
        .describe("All poses of a NavigateThroughPoses goal (not waited for)"),
];

/// The node.
#[derive(Debug, Default)]
pub struct WaitGoal;

impl TreeNode for WaitGoal {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        match ctx.try_input::<PosePort>("goal")? {
            None => Ok(NodeStatus::Running),
            Some(_) => Ok(NodeStatus::Success),
        }
    }
}

/// Registers `WaitGoal`.
pub fn register(f: &mut Factory, _cx: &NavContext) {
    f.register_node(ID, NodeKind::Action, PORTS, move |_| Ok(Box::new(WaitGoal)));
}
