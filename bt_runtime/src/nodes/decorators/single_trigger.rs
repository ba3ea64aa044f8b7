//! Nav2's `SingleTrigger`: ticks its child until it completes once per activation; while the node
//! stays active after that it returns FAILURE. It re-arms when it becomes IDLE again.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `SingleTrigger` state.
#[derive(Debug)]
pub struct SingleTrigger {
    first_time: bool,
}

impl Default for SingleTrigger {
    fn default() -> Self {
        SingleTrigger { first_time: true }
    }
}

impl TreeNode for SingleTrigger {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        if !ctx.status().is_active() {
            self.first_time = true;
        }
        ctx.set_running();
        if self.first_time {
            let s = ctx.tick_child(0)?;
            if s.is_completed() {
                self.first_time = false;
            }
            return Ok(s);
        }
        Ok(NodeStatus::Failure)
    }
}

/// Registers `SingleTrigger`.
pub fn register(f: &mut Factory) {
    f.register_node("SingleTrigger", NodeKind::Decorator, &[], |_| {
        Ok(Box::new(SingleTrigger::default()))
    });
}
