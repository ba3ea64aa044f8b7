//! `GoalUpdate` (the paper's Figure 5): SUCCESS when the blackboard has a goal (`goal`), else
//! FAILURE. The navigator's goal session writes the goal there when a goal starts and when a
//! new NavigateToPose goal preempts in place, so the tree reads the current goal without a copy.
//!
//! Usage in XML:
//! ```xml
//! <GoalUpdate goal="{goal}"/>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeStatus, PortSpec, TickContext, TickError};

use crate::types::{GoalsPort, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "GoalUpdate";

/// Ports.
pub const PORTS: &[PortSpec] = &[
    input_port::<PosePort>("goal")
        .default_value("{goal}")
        .describe("The navigator's current goal"),
    input_port::<GoalsPort>("goals")
        .default_value("{goals}")
        .describe("The navigator's current goal poses"),
];

/// Registers `GoalUpdate` (a synchronous action).
pub fn register(f: &mut Factory, _cx: &NavContext) {
    f.register_sync_action(
        ID,
        PORTS,
        move |ctx: &mut TickContext<'_>| -> Result<NodeStatus, TickError> {
            Ok(match ctx.try_input::<PosePort>("goal")? {
                Some(_) => NodeStatus::Success,
                None => NodeStatus::Failure,
            })
        },
    );
}
