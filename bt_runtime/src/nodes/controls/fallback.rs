//! `Fallback` and `AsyncFallback`: ticks children in order until one succeeds; a RUNNING child is
//! resumed; SUCCESS resets all children. The same walk as `Sequence` with SUCCESS and FAILURE
//! swapped; `AsyncFallback` yields RUNNING (with a wake-up signal) after each child that failed
//! in one tick.
//!
//! Usage in XML:
//! ```xml
//! <Fallback><IsDocked/><Dock/></Fallback>
//! ```

use super::sequence::InOrder;
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `Fallback` state.
#[derive(Debug, Default)]
pub struct Fallback(InOrder);

impl TreeNode for Fallback {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.0.tick(ctx, NodeStatus::Success)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.0.halt();
    }
}

/// Registers `Fallback` and `AsyncFallback` (yields RUNNING with a wake-up signal between
/// children).
pub fn register(f: &mut Factory) {
    f.register_node("Fallback", NodeKind::Control, &[], |_| {
        Ok(Box::new(Fallback::default()))
    });
    f.register_node("AsyncFallback", NodeKind::Control, &[], |_| {
        Ok(Box::new(Fallback(InOrder::asynchronous())))
    });
}
