//! Nav2's `RoundRobin`: ticks one child at a time, continuing from where it left off; SUCCESS on
//! the first success (the next tick starts with the following child), FAILURE when all failed.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `RoundRobin` state.
#[derive(Debug, Default)]
pub struct RoundRobin {
    current: usize,
    failed: usize,
}

impl TreeNode for RoundRobin {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let n = ctx.child_count();
        ctx.set_running();
        let mut skipped = 0;
        while self.failed + skipped < n {
            let s = ctx.tick_child(self.current)?;
            if s != NodeStatus::Running {
                self.current = (self.current + 1) % n;
            }
            match s {
                NodeStatus::Success => {
                    self.failed = 0;
                    ctx.halt_children();
                    return Ok(NodeStatus::Success);
                }
                NodeStatus::Failure => self.failed += 1,
                NodeStatus::Skipped => skipped += 1,
                NodeStatus::Running => return Ok(NodeStatus::Running),
                NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
            }
        }
        let all_skipped = skipped == n;
        ctx.halt_children();
        self.current = 0;
        self.failed = 0;
        Ok(if all_skipped {
            NodeStatus::Skipped
        } else {
            NodeStatus::Failure
        })
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.current = 0;
        self.failed = 0;
    }
}

/// Registers `RoundRobin`.
pub fn register(f: &mut Factory) {
    f.register_node("RoundRobin", NodeKind::Control, &[], |_| {
        Ok(Box::new(RoundRobin::default()))
    });
}
