//! `Sequence`: ticks children in order; a RUNNING child is resumed (not re-ticked from the start);
//! FAILURE resets all children and restarts from the first next time. The walk itself
//! (`InOrder`) is shared with `Fallback`, which is the same walk with SUCCESS and FAILURE swapped.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// The state and tick of `Sequence` and `Fallback`.
#[derive(Debug, Default)]
pub(crate) struct InOrder {
    current: usize,
    skipped: usize,
}

impl InOrder {
    /// Ticks from the current child on. A child returning `stop_on` (FAILURE for `Sequence`,
    /// SUCCESS for `Fallback`) resets all children and is returned; the other completed status
    /// moves on. After the last child: SKIPPED if every child was skipped, else the status that
    /// is not `stop_on`.
    pub(crate) fn tick(&mut self, ctx: &mut TickContext<'_>, stop_on: NodeStatus) -> Result<NodeStatus, TickError> {
        let n = ctx.child_count();
        if !ctx.status().is_active() {
            self.skipped = 0;
        }
        ctx.set_running();
        while self.current < n {
            match ctx.tick_child(self.current)? {
                NodeStatus::Running => return Ok(NodeStatus::Running),
                s @ (NodeStatus::Success | NodeStatus::Failure) if s == stop_on => {
                    ctx.halt_children();
                    self.current = 0;
                    return Ok(stop_on);
                }
                NodeStatus::Success | NodeStatus::Failure => self.current += 1,
                NodeStatus::Skipped => {
                    self.current += 1;
                    self.skipped += 1;
                }
                NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
            }
        }
        let all_skipped = self.skipped == n;
        ctx.halt_children();
        self.halt();
        Ok(super::walk_finished(all_skipped, stop_on))
    }

    /// Back to the first child.
    pub(crate) fn halt(&mut self) {
        self.current = 0;
        self.skipped = 0;
    }
}

/// `Sequence` state.
#[derive(Debug, Default)]
pub struct Sequence(InOrder);

impl TreeNode for Sequence {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.0.tick(ctx, NodeStatus::Failure)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.0.halt();
    }
}

/// Registers `Sequence`.
pub fn register(f: &mut Factory) {
    f.register_node("Sequence", NodeKind::Control, &[], |_| {
        Ok(Box::new(Sequence::default()))
    });
}
