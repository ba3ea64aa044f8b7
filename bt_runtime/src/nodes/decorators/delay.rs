//! `Delay`: RUNNING for `delay_msec` after its first tick, then ticks the child (in the same tick
//! the delay expires) until the child completes.

use std::time::Duration;

use crate::ports::{input_port, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `Delay`.
pub const PORTS: &[PortSpec] = &[input_port::<u32>("delay_msec")
    .required()
    .describe("Tick the child after a few milliseconds")];

/// `Delay` state.
#[derive(Debug, Default)]
pub struct Delay {
    started: Option<Duration>,
}

impl TreeNode for Delay {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let msec: u32 = ctx.get_input("delay_msec")?;
        let now = ctx.now();
        let start = match self.started {
            Some(s) => s,
            None => {
                ctx.set_running();
                self.started = Some(now);
                now
            }
        };
        if now.saturating_sub(start) < Duration::from_millis(u64::from(msec)) {
            return Ok(NodeStatus::Running);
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

/// Registers `Delay`.
pub fn register(f: &mut Factory) {
    f.register_node("Delay", NodeKind::Decorator, PORTS, |_| Ok(Box::new(Delay::default())));
}
