//! `Sequence` and `AsyncSequence`: ticks children in order; a RUNNING child is resumed (not
//! re-ticked from the start); FAILURE resets all children and restarts from the first next time.
//! The walk itself (`InOrder`) is shared with `Fallback`, which is the same walk with SUCCESS
//! and FAILURE swapped. `AsyncSequence` yields RUNNING (with a wake-up signal) after each child
//! that completed in one tick.
//!
//! Usage in XML:
//! ```xml
//! <Sequence><IsBatteryOk/><GoTo goal="{goal}"/></Sequence>
//! <AsyncSequence><Step1/><Step2/></AsyncSequence>
//! ```

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// The state and tick of `Sequence` and `Fallback`.
#[derive(Debug, Default)]
pub(crate) struct InOrder {
    current: usize,
    skipped: usize,
    /// `AsyncSequence` / `AsyncFallback`: after a child that completed in one tick, yield RUNNING
    /// with a wake-up signal before the next child (BT.CPP's `asynch_`).
    pub(crate) asynch: bool,
}

impl InOrder {
    /// The walk of `AsyncSequence` / `AsyncFallback`.
    pub(crate) fn asynchronous() -> Self {
        InOrder {
            asynch: true,
            ..InOrder::default()
        }
    }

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
            let prev = ctx.child_status(self.current);
            match ctx.tick_child(self.current)? {
                NodeStatus::Running => return Ok(NodeStatus::Running),
                s @ (NodeStatus::Success | NodeStatus::Failure) if s == stop_on => {
                    ctx.halt_children();
                    self.current = 0;
                    return Ok(stop_on);
                }
                NodeStatus::Success | NodeStatus::Failure => {
                    self.current += 1;
                    if self.asynch && prev == NodeStatus::Idle && self.current < n {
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
pub struct Sequence(pub(crate) InOrder);

impl TreeNode for Sequence {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.0.tick(ctx, NodeStatus::Failure)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.0.halt();
    }
}

/// Registers `Sequence` and `AsyncSequence` (a `Sequence` that yields RUNNING with a wake-up
/// signal between children, so a reactive parent re-checks its conditions).
pub fn register(f: &mut Factory) {
    f.register_node("Sequence", NodeKind::Control, &[], |_| {
        Ok(Box::new(Sequence::default()))
    });
    f.register_node("AsyncSequence", NodeKind::Control, &[], |_| {
        Ok(Box::new(Sequence(InOrder::asynchronous())))
    });
}
