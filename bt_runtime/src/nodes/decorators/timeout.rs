//! `Timeout`: ticks the child; if it is still RUNNING `msec` after the first tick, the child is
//! halted and the node returns FAILURE (checked at each tick with the injected clock).

use std::time::Duration;

use crate::ports::{input_port, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `Timeout`.
pub const PORTS: &[PortSpec] = &[input_port::<u32>("msec")
    .required()
    .describe("After a certain amount of time, halt() the child if it is still running.")];

/// `Timeout` state.
#[derive(Debug, Default)]
pub struct Timeout {
    started: Option<Duration>,
}

impl TreeNode for Timeout {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let msec: u32 = ctx.get_input("msec")?;
        let now = ctx.now();
        let start = match self.started {
            Some(s) => s,
            None => {
                ctx.set_running();
                self.started = Some(now);
                now
            }
        };
        if msec > 0
            && now.saturating_sub(start) >= Duration::from_millis(u64::from(msec))
            && ctx.child_status(0) == NodeStatus::Running
        {
            ctx.halt_child(0);
            self.started = None;
            return Ok(NodeStatus::Failure);
        }
        let s = ctx.tick_child(0)?;
        if s.is_completed() {
            self.started = None;
            ctx.halt_child(0);
        }
        Ok(s)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.started = None;
    }
}

/// Registers `Timeout`.
pub fn register(f: &mut Factory) {
    f.register_node("Timeout", NodeKind::Decorator, PORTS, |_| {
        Ok(Box::new(Timeout::default()))
    });
}
