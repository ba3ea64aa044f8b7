//! `ReactiveFallback`: every tick restarts from the first child; a RUNNING child halts all the
//! others; the first SUCCESS resets all children.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `ReactiveFallback` (stateless between ticks).
#[derive(Debug, Default)]
pub struct ReactiveFallback;

impl TreeNode for ReactiveFallback {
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
                NodeStatus::Failure => {}
                NodeStatus::Success => {
                    ctx.halt_children();
                    return Ok(NodeStatus::Success);
                }
                NodeStatus::Skipped => ctx.halt_child(i),
                NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
            }
        }
        ctx.halt_children();
        Ok(if all_skipped {
            NodeStatus::Skipped
        } else {
            NodeStatus::Failure
        })
    }
}

/// Registers `ReactiveFallback`.
pub fn register(f: &mut Factory) {
    f.register_node("ReactiveFallback", NodeKind::Control, &[], |_| {
        Ok(Box::new(ReactiveFallback))
    });
}
