//! `KeepRunningUntilFailure`: the child's SUCCESS becomes RUNNING (it is ticked again next time);
//! FAILURE ends it.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `KeepRunningUntilFailure`.
#[derive(Debug, Default)]
pub struct KeepRunningUntilFailure;

impl TreeNode for KeepRunningUntilFailure {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        ctx.set_running();
        match ctx.tick_child(0)? {
            NodeStatus::Failure => {
                ctx.halt_child(0);
                Ok(NodeStatus::Failure)
            }
            NodeStatus::Success => {
                ctx.halt_child(0);
                Ok(NodeStatus::Running)
            }
            NodeStatus::Running => Ok(NodeStatus::Running),
            _ => Ok(ctx.status()),
        }
    }
}

/// Registers `KeepRunningUntilFailure`.
pub fn register(f: &mut Factory) {
    f.register_node("KeepRunningUntilFailure", NodeKind::Decorator, &[], |_| {
        Ok(Box::new(KeepRunningUntilFailure))
    });
}
