//! `Parallel`: ticks every not-yet-completed child each tick; SUCCESS when `success_count`
//! children succeeded, FAILURE when `failure_count` failed (or success became impossible);
//! negative counts mean "all but N-1" (`-1` = all). Completing halts the remaining children.

use crate::ports::{input_port, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `Parallel`.
pub const PORTS: &[PortSpec] = &[
    input_port::<i32>("success_count")
        .default_value("-1")
        .describe("number of children that must succeed for the node to succeed (-1: all)"),
    input_port::<i32>("failure_count")
        .default_value("1")
        .describe("number of children that must fail for the node to fail (-1: all)"),
];

/// `Parallel` state.
#[derive(Debug, Default)]
pub struct Parallel {
    /// Which children completed (sized once to the child count: no allocation per tick).
    completed: Vec<bool>,
    completed_count: usize,
    successes: usize,
    failures: usize,
}

fn threshold(t: i32, n: usize) -> usize {
    if t < 0 {
        usize::try_from((n as i64 + i64::from(t) + 1).max(0)).unwrap_or(0)
    } else {
        usize::try_from(t).unwrap_or(0)
    }
}

impl Parallel {
    fn clear(&mut self) {
        self.completed.iter_mut().for_each(|c| *c = false);
        self.completed_count = 0;
        self.successes = 0;
        self.failures = 0;
    }
}

impl TreeNode for Parallel {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let success_t: i32 = ctx.get_input("success_count")?;
        let failure_t: i32 = ctx.get_input("failure_count")?;
        let n = ctx.child_count();
        if self.completed.len() != n {
            self.completed = vec![false; n];
            self.completed_count = 0;
        }
        let need_success = threshold(success_t, n);
        let need_failure = threshold(failure_t, n);
        if n < need_success {
            return Err(ctx.error("number of children is less than success_count: it can never succeed"));
        }
        if n < need_failure {
            return Err(ctx.error("number of children is less than failure_count: it can never fail"));
        }
        ctx.set_running();
        let mut skipped = 0;
        for i in 0..n {
            if !self.completed[i] {
                match ctx.tick_child(i)? {
                    NodeStatus::Skipped => skipped += 1,
                    NodeStatus::Success => {
                        self.completed[i] = true;
                        self.completed_count += 1;
                        self.successes += 1;
                    }
                    NodeStatus::Failure => {
                        self.completed[i] = true;
                        self.completed_count += 1;
                        self.failures += 1;
                    }
                    NodeStatus::Running => {}
                    NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
                }
            }
            if self.successes >= need_success || (success_t < 0 && self.successes + skipped >= need_success) {
                self.clear();
                ctx.halt_children();
                return Ok(NodeStatus::Success);
            }
            if n - self.failures < need_success || self.failures == need_failure {
                self.clear();
                ctx.halt_children();
                return Ok(NodeStatus::Failure);
            }
        }
        Ok(if skipped == n {
            NodeStatus::Skipped
        } else {
            NodeStatus::Running
        })
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.clear();
    }
}

/// Registers `Parallel`.
pub fn register(f: &mut Factory) {
    f.register_node("Parallel", NodeKind::Control, PORTS, |_| {
        Ok(Box::new(Parallel::default()))
    });
}
