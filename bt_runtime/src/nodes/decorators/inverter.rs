//! `Inverter`: SUCCESS <-> FAILURE; RUNNING and SKIPPED pass through.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `Inverter`.
#[derive(Debug, Default)]
pub struct Inverter;

impl TreeNode for Inverter {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        ctx.set_running();
        match ctx.tick_child(0)? {
            NodeStatus::Success => {
                ctx.halt_child(0);
                Ok(NodeStatus::Failure)
            }
            NodeStatus::Failure => {
                ctx.halt_child(0);
                Ok(NodeStatus::Success)
            }
            s @ (NodeStatus::Running | NodeStatus::Skipped) => Ok(s),
            NodeStatus::Idle => Err(ctx.error("the child returned IDLE")),
        }
    }
}

/// Registers `Inverter`.
pub fn register(f: &mut Factory) {
    f.register_node("Inverter", NodeKind::Decorator, &[], |_| Ok(Box::new(Inverter)));
}
