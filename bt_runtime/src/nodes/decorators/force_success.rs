//! `ForceSuccess`: a completed child becomes SUCCESS; RUNNING and SKIPPED pass through.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `ForceSuccess`.
#[derive(Debug, Default)]
pub struct ForceSuccess;

impl TreeNode for ForceSuccess {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        ctx.set_running();
        let s = ctx.tick_child(0)?;
        if s.is_completed() {
            ctx.halt_child(0);
            return Ok(NodeStatus::Success);
        }
        Ok(s)
    }
}

/// Registers `ForceSuccess`.
pub fn register(f: &mut Factory) {
    f.register_node("ForceSuccess", NodeKind::Decorator, &[], |_| Ok(Box::new(ForceSuccess)));
}
