//! `UnsetBlackboard`: removes the value of entry `key`; SUCCESS.

use crate::ports::{input_port, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `UnsetBlackboard`.
pub const PORTS: &[PortSpec] = &[input_port::<String>("key")
    .required()
    .describe("Key of the entry to remove")];

/// `UnsetBlackboard`.
#[derive(Debug, Default)]
pub struct UnsetBlackboard;

impl TreeNode for UnsetBlackboard {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let key: String = ctx.get_input("key")?;
        let scope = ctx.scope();
        ctx.blackboard_mut().unset(scope, &key);
        Ok(NodeStatus::Success)
    }
}

/// Registers `UnsetBlackboard`.
pub fn register(f: &mut Factory) {
    f.register_node("UnsetBlackboard", NodeKind::Action, PORTS, |_| {
        Ok(Box::new(UnsetBlackboard))
    });
    crate::nodes::actions::script::mark_sync(f, "UnsetBlackboard");
}
