//! `GlobalUpdatedGoal` (Nav2's condition, ID and ports): SUCCESS on its very first tick (it
//! remembers `goal` / `goals`), then SUCCESS on each tick where `goal` or `goals` differ from the
//! previous tick's, else FAILURE. Unlike `GoalUpdated`, its memory is never reset: it is "global"
//! to the tree's life, so a branch entered again still sees a goal changed while it was away.
//!
//! Usage in XML (replan only for a new goal or an invalid path):
//! ```xml
//! <ReactiveSequence>
//!   <Inverter><GlobalUpdatedGoal/></Inverter>
//!   <IsPathValid path="{path}"/>
//! </ReactiveSequence>
//! ```

use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};

use crate::types::{GoalsPort, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "GlobalUpdatedGoal";

/// Ports (Nav2's, the same as `GoalUpdated`'s: `goal` / `goals`, bound by default to the
/// blackboard keys of those names, Nav2's getInputOrBlackboard).
pub const PORTS: &[PortSpec] = crate::nodes::goal_updated::PORTS;

/// The node.
#[derive(Debug, Default)]
pub struct GlobalUpdatedGoal {
    seen: Option<(Option<PosePort>, Option<GoalsPort>)>,
}

impl TreeNode for GlobalUpdatedGoal {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let now = (ctx.try_input::<PosePort>("goal")?, ctx.try_input::<GoalsPort>("goals")?);
        let changed = self.seen.as_ref() != Some(&now);
        self.seen = Some(now);
        Ok(if changed {
            NodeStatus::Success
        } else {
            NodeStatus::Failure
        })
    }
}

/// Registers `GlobalUpdatedGoal`.
pub fn register(f: &mut Factory, _cx: &NavContext) {
    f.register_node(ID, NodeKind::Condition, PORTS, |_| {
        Ok(Box::new(GlobalUpdatedGoal::default()))
    });
}
