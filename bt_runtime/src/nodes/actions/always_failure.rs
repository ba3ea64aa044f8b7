//! `AlwaysFailure`: returns FAILURE.

use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `AlwaysFailure`.
#[derive(Debug, Default)]
pub struct AlwaysFailure;

impl TreeNode for AlwaysFailure {
    fn tick(&mut self, _ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        Ok(NodeStatus::Failure)
    }
}

/// Registers `AlwaysFailure`.
pub fn register(f: &mut Factory) {
    f.register_node("AlwaysFailure", NodeKind::Action, &[], |_| Ok(Box::new(AlwaysFailure)));
    crate::nodes::actions::script::mark_sync(f, "AlwaysFailure");
}
