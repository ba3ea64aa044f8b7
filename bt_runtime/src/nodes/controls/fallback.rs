//! `Fallback`: ticks children in order until one succeeds; a RUNNING child is resumed; SUCCESS
//! resets all children.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `Fallback` state.
#[derive(Debug, Default)]
pub struct Fallback {
    current: usize,
    skipped: usize,
}

impl TreeNode for Fallback {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let n = ctx.child_count();
        if !ctx.status().is_active() {
            self.skipped = 0;
        }
        ctx.set_running();
        while self.current < n {
            match ctx.tick_child(self.current)? {
                NodeStatus::Running => return Ok(NodeStatus::Running),
                NodeStatus::Success => {
                    ctx.halt_children();
                    self.current = 0;
                    return Ok(NodeStatus::Success);
                }
                NodeStatus::Failure => self.current += 1,
                NodeStatus::Skipped => {
                    self.current += 1;
                    self.skipped += 1;
                }
                NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
            }
        }
        let all_skipped = self.skipped == n;
        ctx.halt_children();
        self.current = 0;
        self.skipped = 0;
        Ok(if all_skipped {
            NodeStatus::Skipped
        } else {
            NodeStatus::Failure
        })
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.current = 0;
        self.skipped = 0;
    }
}

/// Registers `Fallback`.
pub fn register(f: &mut Factory) {
    f.register_node("Fallback", NodeKind::Control, &[], |_| {
        Ok(Box::new(Fallback::default()))
    });
}
