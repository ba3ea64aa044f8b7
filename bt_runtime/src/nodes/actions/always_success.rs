//! `AlwaysSuccess`: returns SUCCESS.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `AlwaysSuccess`.
#[derive(Debug, Default)]
pub struct AlwaysSuccess;

impl TreeNode for AlwaysSuccess {
    fn tick(&mut self, _ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        Ok(NodeStatus::Success)
    }
}

/// Registers `AlwaysSuccess`.
pub fn register(f: &mut Factory) {
    f.register_node("AlwaysSuccess", NodeKind::Action, &[], |_| Ok(Box::new(AlwaysSuccess)));
    crate::nodes::actions::script::mark_sync(f, "AlwaysSuccess");
}
