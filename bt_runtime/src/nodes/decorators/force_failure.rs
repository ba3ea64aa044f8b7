//! `ForceFailure`: a completed child becomes FAILURE; RUNNING and SKIPPED pass through.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `ForceFailure`.
#[derive(Debug, Default)]
pub struct ForceFailure;

impl TreeNode for ForceFailure {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        ctx.set_running();
        let s = ctx.tick_child(0)?;
        if s.is_completed() {
            ctx.halt_child(0);
            return Ok(NodeStatus::Failure);
        }
        Ok(s)
    }
}

/// Registers `ForceFailure`.
pub fn register(f: &mut Factory) {
    f.register_node("ForceFailure", NodeKind::Decorator, &[], |_| Ok(Box::new(ForceFailure)));
}
