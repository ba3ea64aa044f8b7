//! `WaitValueUpdate`: RUNNING until the entry `entry` is written, then ticks the child.

use crate::nodes::actions::was_entry_updated::PORTS;
use crate::nodes::decorators::skip_unless_updated::EntryUpdatedDecorator;
use crate::{Factory, NodeKind, NodeStatus};

/// Registers `WaitValueUpdate`.
pub fn register(f: &mut Factory) {
    f.register_node("WaitValueUpdate", NodeKind::Decorator, PORTS, |_| {
        Ok(Box::new(EntryUpdatedDecorator::new(NodeStatus::Running)))
    });
}
