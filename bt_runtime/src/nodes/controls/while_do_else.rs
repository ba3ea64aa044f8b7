//! `WhileDoElse`: 2 or 3 children; a reactive if: the condition is ticked every tick; SUCCESS ticks
//! the second child (halting the third), FAILURE the third (halting the second).

use crate::model::NodeModel;
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// `WhileDoElse` (stateless).
#[derive(Debug, Default)]
pub struct WhileDoElse;

impl TreeNode for WhileDoElse {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let n = ctx.child_count();
        if n != 2 && n != 3 {
            return Err(ctx.error("WhileDoElse must have 2 or 3 children"));
        }
        ctx.set_running();
        let s = match ctx.tick_child(0)? {
            NodeStatus::Running => return Ok(NodeStatus::Running),
            NodeStatus::Success => {
                if n == 3 {
                    ctx.halt_child(2);
                }
                ctx.tick_child(1)?
            }
            NodeStatus::Failure => {
                if n == 3 {
                    ctx.halt_child(1);
                    ctx.tick_child(2)?
                } else {
                    NodeStatus::Failure
                }
            }
            NodeStatus::Skipped => return Ok(NodeStatus::Skipped),
            NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
        };
        if s == NodeStatus::Running {
            return Ok(NodeStatus::Running);
        }
        ctx.halt_children();
        Ok(s)
    }
}

/// Registers `WhileDoElse`.
pub fn register(f: &mut Factory) {
    let m = NodeModel::from_specs("WhileDoElse", NodeKind::Control, &[]).with_children(2, Some(3));
    f.register_model(m, |_| Ok(Box::new(WhileDoElse)));
}
