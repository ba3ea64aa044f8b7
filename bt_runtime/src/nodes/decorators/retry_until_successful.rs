//! `RetryUntilSuccessful`: re-ticks a failing child up to `num_attempts` times (-1: forever); the
//! child's SUCCESS is SUCCESS. Between two attempts of a child that failed in one tick it yields
//! RUNNING with a wake-up signal, as BT.CPP 4 (see `Repeat`), so an endless retry runs across
//! ticks, never inside one.
//!
//! Usage in XML:
//! ```xml
//! <RetryUntilSuccessful num_attempts="3"><Action/></RetryUntilSuccessful>
//! ```

use crate::ports::{input_port, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `RetryUntilSuccessful`.
pub const PORTS: &[PortSpec] = &[input_port::<i32>("num_attempts")
    .required()
    .describe("Execute again a failing child up to N times. Use -1 to create an infinite loop.")];

/// `RetryUntilSuccessful` state.
#[derive(Debug, Default)]
pub struct RetryUntilSuccessful {
    tries: i32,
}

impl TreeNode for RetryUntilSuccessful {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let mut max: i32 = ctx.get_input("num_attempts")?;
        let mut do_loop = self.tries < max || max == -1;
        ctx.set_running();
        while do_loop {
            let prev = ctx.child_status(0);
            match ctx.tick_child(0)? {
                NodeStatus::Success => {
                    self.tries = 0;
                    ctx.halt_child(0);
                    return Ok(NodeStatus::Success);
                }
                NodeStatus::Failure => {
                    self.tries += 1;
                    max = ctx.get_input("num_attempts")?;
                    do_loop = self.tries < max || max == -1;
                    ctx.halt_child(0);
                    if prev == NodeStatus::Idle && do_loop {
                        ctx.emit_wake_up_signal();
                        return Ok(NodeStatus::Running);
                    }
                }
                NodeStatus::Running => return Ok(NodeStatus::Running),
                NodeStatus::Skipped => {
                    ctx.halt_child(0);
                    return Ok(NodeStatus::Skipped);
                }
                NodeStatus::Idle => return Err(ctx.error("the child returned IDLE")),
            }
        }
        self.tries = 0;
        Ok(NodeStatus::Failure)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.tries = 0;
    }
}

/// Registers `RetryUntilSuccessful`.
pub fn register(f: &mut Factory) {
    f.register_node("RetryUntilSuccessful", NodeKind::Decorator, PORTS, |_| {
        Ok(Box::new(RetryUntilSuccessful::default()))
    });
}
