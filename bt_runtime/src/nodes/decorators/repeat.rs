//! `Repeat`: ticks a succeeding child up to `num_cycles` times (-1: forever); the child's FAILURE
//! is FAILURE; RUNNING pauses the loop. Between two cycles of a child that completed in one tick
//! it yields RUNNING with a wake-up signal, as BT.CPP 4: [`crate::Tree::tick_once`] ticks again
//! at once (so a reactive parent re-checks its conditions) and an endless loop runs across
//! ticks, never inside one.
//!
//! Usage in XML:
//! ```xml
//! <Repeat num_cycles="3"><Script code="n += 1"/></Repeat>
//! ```

use crate::ports::{input_port, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `Repeat`.
pub const PORTS: &[PortSpec] = &[input_port::<i32>("num_cycles")
    .required()
    .describe("Repeat a successful child up to N times. Use -1 to create an infinite loop.")];

/// `Repeat` state.
#[derive(Debug, Default)]
pub struct Repeat {
    count: i32,
}

impl TreeNode for Repeat {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let n: i32 = ctx.get_input("num_cycles")?;
        let mut do_loop = self.count < n || n == -1;
        ctx.set_running();
        while do_loop {
            let prev = ctx.child_status(0);
            match ctx.tick_child(0)? {
                NodeStatus::Success => {
                    self.count += 1;
                    do_loop = self.count < n || n == -1;
                    ctx.halt_child(0);
                    if prev == NodeStatus::Idle && do_loop {
                        ctx.emit_wake_up_signal();
                        return Ok(NodeStatus::Running);
                    }
                }
                NodeStatus::Failure => {
                    self.count = 0;
                    ctx.halt_child(0);
                    return Ok(NodeStatus::Failure);
                }
                NodeStatus::Running => return Ok(NodeStatus::Running),
                NodeStatus::Skipped => {
                    ctx.halt_child(0);
                    return Ok(NodeStatus::Skipped);
                }
                NodeStatus::Idle => return Err(ctx.error("the child returned IDLE")),
            }
        }
        self.count = 0;
        Ok(NodeStatus::Success)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.count = 0;
    }
}

/// Registers `Repeat`.
pub fn register(f: &mut Factory) {
    f.register_node("Repeat", NodeKind::Decorator, PORTS, |_| {
        Ok(Box::new(Repeat::default()))
    });
}
