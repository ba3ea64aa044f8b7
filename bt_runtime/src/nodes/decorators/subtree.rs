//! `SubTree`: instantiates another `<BehaviorTree>` with its own blackboard (remapped through the
//! attributes, `_autoremap`); as a node it just forwards its child's status.

use crate::{NodeStatus, TickContext, TickError, TreeNode};

/// The SubTree node (created by the loader, not registered by ID).
#[derive(Debug, Default)]
pub struct SubTreeNode;

impl TreeNode for SubTreeNode {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        if ctx.status() == NodeStatus::Idle {
            ctx.set_running();
        }
        let s = ctx.tick_child(0)?;
        if s.is_completed() {
            ctx.halt_child(0);
        }
        Ok(s)
    }
}
