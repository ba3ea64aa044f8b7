//! `ReactiveSequence`: every tick restarts from the first child; when a child is RUNNING all the
//! other children are halted (so a later running child is halted when an earlier one fails).
//! The walk (`tick_reactive`) is shared with `ReactiveFallback`: the same with SUCCESS and
//! FAILURE swapped.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `ReactiveSequence` (stateless between ticks).
#[derive(Debug, Default)]
pub struct ReactiveSequence;

impl TreeNode for ReactiveSequence {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        tick_reactive(ctx, NodeStatus::Failure)
    }
}

/// Ticks every child from the first. A RUNNING child halts all the others; a child returning
/// `stop_on` (FAILURE for `ReactiveSequence`, SUCCESS for `ReactiveFallback`) resets all children
/// and is returned; the other completed status moves on. After the last child: SKIPPED if every
/// child was skipped, else the status that is not `stop_on`.
pub(crate) fn tick_reactive(ctx: &mut TickContext<'_>, stop_on: NodeStatus) -> Result<NodeStatus, TickError> {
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
            NodeStatus::Success | NodeStatus::Failure if s == stop_on => {
                ctx.halt_children();
                return Ok(stop_on);
            }
            NodeStatus::Success | NodeStatus::Failure => {}
            NodeStatus::Skipped => ctx.halt_child(i),
            NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
        }
    }
    ctx.halt_children();
    Ok(super::walk_finished(all_skipped, stop_on))
}

/// Registers `ReactiveSequence`.
pub fn register(f: &mut Factory) {
    f.register_node("ReactiveSequence", NodeKind::Control, &[], |_| {
        Ok(Box::new(ReactiveSequence))
    });
}
