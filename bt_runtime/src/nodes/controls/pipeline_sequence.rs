//! Nav2's `PipelineSequence`: re-ticks every child that already succeeded or is running, up to
//! the furthest child reached, so earlier stages keep running while later ones start; SUCCESS
//! when the last child succeeds, FAILURE (halting all) when any fails.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `PipelineSequence` state.
#[derive(Debug, Default)]
pub struct PipelineSequence {
    last_child_ticked: usize,
}

impl TreeNode for PipelineSequence {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        ctx.set_running();
        for i in 0..ctx.child_count() {
            match ctx.tick_child(i)? {
                NodeStatus::Failure => {
                    ctx.halt_children();
                    self.last_child_ticked = 0;
                    return Ok(NodeStatus::Failure);
                }
                NodeStatus::Success | NodeStatus::Skipped => {}
                NodeStatus::Running => {
                    if i >= self.last_child_ticked {
                        self.last_child_ticked = i;
                        return Ok(NodeStatus::Running);
                    }
                }
                NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
            }
        }
        ctx.halt_children();
        self.last_child_ticked = 0;
        Ok(NodeStatus::Success)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.last_child_ticked = 0;
    }
}

/// Registers `PipelineSequence`.
pub fn register(f: &mut Factory) {
    f.register_node("PipelineSequence", NodeKind::Control, &[], |_| {
        Ok(Box::new(PipelineSequence::default()))
    });
}
