//! `ReactiveFallback`: every tick restarts from the first child; a RUNNING child halts all the
//! others; the first SUCCESS resets all children. The same walk as `ReactiveSequence` with SUCCESS
//! and FAILURE swapped.

use super::reactive_sequence::tick_reactive;
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `ReactiveFallback` (stateless between ticks).
#[derive(Debug, Default)]
pub struct ReactiveFallback;

impl TreeNode for ReactiveFallback {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        tick_reactive(ctx, NodeStatus::Success)
    }
}

/// Registers `ReactiveFallback`.
pub fn register(f: &mut Factory) {
    f.register_node("ReactiveFallback", NodeKind::Control, &[], |_| {
        Ok(Box::new(ReactiveFallback))
    });
}
