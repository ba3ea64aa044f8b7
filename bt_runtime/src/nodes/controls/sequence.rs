//! `Sequence`: ticks children in order; a RUNNING child is resumed (not re-ticked from the start);
//! FAILURE resets all children and restarts from the first next time.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `Sequence` state.
#[derive(Debug, Default)]
pub struct Sequence {
    current: usize,
    skipped: usize,
}

impl TreeNode for Sequence {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let n = ctx.child_count();
        if !ctx.status().is_active() {
            self.skipped = 0;
        }
        ctx.set_running();
        while self.current < n {
            match ctx.tick_child(self.current)? {
                NodeStatus::Running => return Ok(NodeStatus::Running),
                NodeStatus::Failure => {
                    ctx.halt_children();
                    self.current = 0;
                    return Ok(NodeStatus::Failure);
                }
                NodeStatus::Success => self.current += 1,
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
            NodeStatus::Success
        })
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.current = 0;
        self.skipped = 0;
    }
}

/// Registers `Sequence`.
pub fn register(f: &mut Factory) {
    f.register_node("Sequence", NodeKind::Control, &[], |_| {
        Ok(Box::new(Sequence::default()))
    });
}
