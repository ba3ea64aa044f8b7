//! `ReactiveSequence`: every tick restarts from the first child; when a child is RUNNING all the
//! other children are halted (so a later running child is halted when an earlier one fails).

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `ReactiveSequence` (stateless between ticks).
#[derive(Debug, Default)]
pub struct ReactiveSequence;

impl TreeNode for ReactiveSequence {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let n = ctx.child_count();
        let mut all_skipped = true;
        ctx.set_running();
        for i in 0..n {
            let s = ctx.tick_child(i)?;
            all_skipped &= s == NodeStatus::Skipped;
            match s {
                NodeStatus::Running => {
                    for j in (0..n).filter(|&j| j != i) {
                        ctx.halt_child(j);
                    }
                    return Ok(NodeStatus::Running);
                }
                NodeStatus::Failure => {
                    ctx.halt_children();
                    return Ok(NodeStatus::Failure);
                }
                NodeStatus::Success => {}
                NodeStatus::Skipped => ctx.halt_child(i),
                NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
            }
        }
        ctx.halt_children();
        Ok(if all_skipped {
            NodeStatus::Skipped
        } else {
            NodeStatus::Success
        })
    }
}

/// Registers `ReactiveSequence`.
pub fn register(f: &mut Factory) {
    f.register_node("ReactiveSequence", NodeKind::Control, &[], |_| {
        Ok(Box::new(ReactiveSequence))
    });
}
