//! `SequenceWithMemory` (v3 `SequenceStar`): like `Sequence`, but a FAILURE does not restart from the
//! first child: the failed child is ticked again next time (earlier successes are remembered).

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `SequenceWithMemory` state.
#[derive(Debug, Default)]
pub struct SequenceWithMemory {
    current: usize,
    skipped: usize,
}

impl TreeNode for SequenceWithMemory {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let n = ctx.child_count();
        if !ctx.status().is_active() {
            self.skipped = 0;
        }
        ctx.set_running();
        while self.current < n {
            let prev = ctx.child_status(self.current);
            match ctx.tick_child(self.current)? {
                NodeStatus::Running => return Ok(NodeStatus::Running),
                NodeStatus::Failure => {
                    ctx.halt_children_from(self.current);
                    return Ok(NodeStatus::Failure);
                }
                NodeStatus::Success => {
                    self.current += 1;
                    // BT.CPP 4 yields between children that completed in one tick.
                    if prev == NodeStatus::Idle && self.current < n {
                        ctx.emit_wake_up_signal();
                        return Ok(NodeStatus::Running);
                    }
                }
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
    // BT.CPP 4 keeps the index when halted (its halt() only resets the children).
}

/// Registers `SequenceWithMemory`.
pub fn register(f: &mut Factory) {
    f.register_node("SequenceWithMemory", NodeKind::Control, &[], |_| {
        Ok(Box::new(SequenceWithMemory::default()))
    });
}
