//! `SkipUnlessUpdated`: ticks the child only if the entry `entry` was written since the last
//! check (and keeps ticking it while it runs); otherwise SKIPPED.

use crate::nodes::actions::was_entry_updated::{entry_changed, PORTS};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Shared logic of `SkipUnlessUpdated` and `WaitValueUpdate` (BT.CPP's `EntryUpdatedDecorator`).
#[derive(Debug)]
pub struct EntryUpdatedDecorator {
    seen: u64,
    running: bool,
    if_not_updated: NodeStatus,
}

impl EntryUpdatedDecorator {
    /// Returns `if_not_updated` when the entry did not change.
    pub fn new(if_not_updated: NodeStatus) -> Self {
        EntryUpdatedDecorator {
            seen: 0,
            running: false,
            if_not_updated,
        }
    }
}

impl TreeNode for EntryUpdatedDecorator {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        if !self.running && entry_changed(ctx, &mut self.seen) != Some(true) {
            return Ok(self.if_not_updated);
        }
        let s = ctx.tick_child(0)?;
        self.running = s == NodeStatus::Running;
        Ok(s)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.running = false;
    }
}

/// Registers `SkipUnlessUpdated`.
pub fn register(f: &mut Factory) {
    f.register_node("SkipUnlessUpdated", NodeKind::Decorator, PORTS, |_| {
        Ok(Box::new(EntryUpdatedDecorator::new(NodeStatus::Skipped)))
    });
}
