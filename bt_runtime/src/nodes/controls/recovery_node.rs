//! Nav2's `RecoveryNode`: two children, an action and its recovery. The action's SUCCESS is
//! SUCCESS; on FAILURE the recovery runs and, if it succeeds, the action is retried, up to
//! `number_of_retries` times; a failing recovery is FAILURE.

use crate::model::NodeModel;
use crate::ports::{input_port, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `RecoveryNode`.
pub const PORTS: &[PortSpec] = &[input_port::<i32>("number_of_retries")
    .default_value("1")
    .describe("number of retries")];

/// `RecoveryNode` state.
#[derive(Debug, Default)]
pub struct RecoveryNode {
    current: usize,
    retries: i32,
}

impl RecoveryNode {
    fn reset(&mut self, ctx: &mut TickContext<'_>) {
        ctx.halt_children();
        self.current = 0;
        self.retries = 0;
    }
}

impl TreeNode for RecoveryNode {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let max: i32 = ctx.get_input("number_of_retries")?;
        if ctx.child_count() != 2 {
            return Err(ctx.error("RecoveryNode must have exactly 2 children"));
        }
        ctx.set_running();
        while self.current < 2 && self.retries <= max {
            let s = ctx.tick_child(self.current)?;
            if self.current == 0 {
                match s {
                    NodeStatus::Skipped => {
                        self.reset(ctx);
                        return Ok(NodeStatus::Skipped);
                    }
                    NodeStatus::Success => {
                        self.reset(ctx);
                        return Ok(NodeStatus::Success);
                    }
                    NodeStatus::Running => return Ok(NodeStatus::Running),
                    NodeStatus::Failure => {
                        if self.retries < max {
                            ctx.halt_child(0);
                            self.current = 1;
                        } else {
                            self.reset(ctx);
                            return Ok(NodeStatus::Failure);
                        }
                    }
                    NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
                }
            } else {
                match s {
                    NodeStatus::Skipped => {
                        self.current = 0;
                        ctx.halt_child(1);
                        return Ok(NodeStatus::Failure);
                    }
                    NodeStatus::Running => return Ok(NodeStatus::Running),
                    NodeStatus::Success => {
                        ctx.halt_child(1);
                        self.retries += 1;
                        self.current = 0;
                    }
                    NodeStatus::Failure => {
                        self.reset(ctx);
                        return Ok(NodeStatus::Failure);
                    }
                    NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
                }
            }
        }
        self.reset(ctx);
        Ok(NodeStatus::Failure)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.current = 0;
        self.retries = 0;
    }
}

/// Registers `RecoveryNode`.
pub fn register(f: &mut Factory) {
    let m = NodeModel::from_specs("RecoveryNode", NodeKind::Control, PORTS).with_children(2, Some(2));
    f.register_model(m, |_| Ok(Box::new(RecoveryNode::default())));
}
