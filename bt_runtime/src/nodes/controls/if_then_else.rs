//! `IfThenElse`: 2 or 3 children; the first is the condition (ticked until it completes, it is not
//! re-evaluated while the branch runs); SUCCESS ticks the second, FAILURE the third (or returns
//! FAILURE with two children).

use crate::model::NodeModel;
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `IfThenElse` state.
#[derive(Debug, Default)]
pub struct IfThenElse {
    branch: usize,
}

impl TreeNode for IfThenElse {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let n = ctx.child_count();
        if n != 2 && n != 3 {
            return Err(ctx.error("IfThenElse must have 2 or 3 children"));
        }
        ctx.set_running();
        if self.branch == 0 {
            match ctx.tick_child(0)? {
                NodeStatus::Running => return Ok(NodeStatus::Running),
                NodeStatus::Success => self.branch = 1,
                NodeStatus::Failure if n == 3 => self.branch = 2,
                NodeStatus::Failure => return Ok(NodeStatus::Failure),
                NodeStatus::Skipped => return Ok(NodeStatus::Skipped),
                NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
            }
        }
        let s = ctx.tick_child(self.branch)?;
        if s == NodeStatus::Running {
            return Ok(NodeStatus::Running);
        }
        ctx.halt_children();
        self.branch = 0;
        Ok(s)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.branch = 0;
    }
}

/// Registers `IfThenElse`.
pub fn register(f: &mut Factory) {
    let m = NodeModel::from_specs("IfThenElse", NodeKind::Control, &[]).with_children(2, Some(3));
    f.register_model(m, |_| Ok(Box::new(IfThenElse::default())));
}
