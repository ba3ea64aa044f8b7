//! `ParallelAll`: ticks every child until all completed; then FAILURE if at least `max_failures`
//! failed, else SUCCESS.

use crate::ports::{input_port, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `ParallelAll`.
pub const PORTS: &[PortSpec] = &[input_port::<i32>("max_failures")
    .default_value("1")
    .describe("if the number of failed children is >= this, return FAILURE (-1: all)")];

/// `ParallelAll` state.
#[derive(Debug, Default)]
pub struct ParallelAll {
    /// Which children completed (sized once to the child count: no allocation per tick).
    completed: Vec<bool>,
    completed_count: usize,
    failures: usize,
}

impl TreeNode for ParallelAll {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let max_failures: i32 = ctx.get_input("max_failures")?;
        let n = ctx.child_count();
        if self.completed.len() != n {
            self.completed = vec![false; n];
            self.completed_count = 0;
        }
        let threshold = if max_failures < 0 {
            usize::try_from((n as i64 + i64::from(max_failures) + 1).max(0)).unwrap_or(0)
        } else {
            usize::try_from(max_failures).unwrap_or(0)
        };
        if n < threshold {
            return Err(ctx.error("number of children is less than max_failures: it can never fail"));
        }
        ctx.set_running();
        let mut skipped = 0;
        for i in 0..n {
            if self.completed[i] {
                continue;
            }
            match ctx.tick_child(i)? {
                NodeStatus::Success => {
                    self.completed[i] = true;
                    self.completed_count += 1;
                }
                NodeStatus::Failure => {
                    self.completed[i] = true;
                    self.completed_count += 1;
                    self.failures += 1;
                }
                NodeStatus::Running => {}
                NodeStatus::Skipped => skipped += 1,
                NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
            }
        }
        if skipped == n {
            return Ok(NodeStatus::Skipped);
        }
        if skipped + self.completed_count >= n {
            ctx.halt_children();
            self.completed.iter_mut().for_each(|c| *c = false);
            self.completed_count = 0;
            let s = if self.failures >= threshold {
                NodeStatus::Failure
            } else {
                NodeStatus::Success
            };
            self.failures = 0;
            return Ok(s);
        }
        Ok(NodeStatus::Running)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.completed.iter_mut().for_each(|c| *c = false);
        self.completed_count = 0;
        self.failures = 0;
    }
}

/// Registers `ParallelAll`.
pub fn register(f: &mut Factory) {
    f.register_node("ParallelAll", NodeKind::Control, PORTS, |_| {
        Ok(Box::new(ParallelAll::default()))
    });
}
