//! `WasEntryUpdated`: SUCCESS if the blackboard entry `entry` was written since this node last
//! looked, else FAILURE.

use crate::ports::{PortDirection, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `WasEntryUpdated` (also used by `SkipUnlessUpdated` and `WaitValueUpdate`).
pub const PORTS: &[PortSpec] = &[PortSpec::untyped(PortDirection::Input, "entry")
    .required()
    .describe("Entry to check")];

/// Compares the sequence id of the entry behind port `entry` with the last one seen. `None`: no
/// such entry.
pub(crate) fn entry_changed(ctx: &mut TickContext<'_>, last_seen: &mut u64) -> Option<bool> {
    let id = match ctx.port_entry("entry") {
        Some(id) => id,
        None => {
            // `entry="key"` (without braces) names the key, as in BT.CPP.
            let key = match ctx.input_value("entry") {
                Some(crate::value::Value::Str(s)) => s.clone(),
                _ => return None,
            };
            ctx.blackboard().resolve(ctx.scope(), &key)?
        }
    };
    let current = ctx.blackboard().entry(id).sequence_id;
    if current == 0 {
        return None;
    }
    let changed = current != *last_seen;
    *last_seen = current;
    Some(changed)
}

/// `WasEntryUpdated` state.
#[derive(Debug, Default)]
pub struct WasEntryUpdated {
    seen: u64,
}

impl TreeNode for WasEntryUpdated {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        Ok(match entry_changed(ctx, &mut self.seen) {
            Some(true) => NodeStatus::Success,
            _ => NodeStatus::Failure,
        })
    }
}

/// Registers `WasEntryUpdated`.
pub fn register(f: &mut Factory) {
    f.register_node("WasEntryUpdated", NodeKind::Action, PORTS, |_| {
        Ok(Box::new(WasEntryUpdated::default()))
    });
    crate::nodes::actions::script::mark_sync(f, "WasEntryUpdated");
}
