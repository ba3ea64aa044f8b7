//! `Sleep`: a stateful action RUNNING for `msec` (measured on the injected clock), then SUCCESS.

use std::time::Duration;

use crate::action::{Stateful, StatefulAction};
use crate::ports::{input_port, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError};

/// Ports of `Sleep`.
pub const PORTS: &[PortSpec] = &[input_port::<u32>("msec").required()];

/// `Sleep` state.
#[derive(Debug, Default)]
pub struct Sleep {
    until: Option<Duration>,
}

impl StatefulAction for Sleep {
    fn on_start(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let msec: u32 = ctx.get_input("msec")?;
        if msec == 0 {
            return Ok(NodeStatus::Success);
        }
        ctx.set_running();
        self.until = Some(ctx.now() + Duration::from_millis(u64::from(msec)));
        Ok(NodeStatus::Running)
    }
    fn on_running(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        match self.until {
            Some(t) if ctx.now() < t => Ok(NodeStatus::Running),
            _ => {
                self.until = None;
                Ok(NodeStatus::Success)
            }
        }
    }
    fn on_halted(&mut self, _ctx: &mut TickContext<'_>) {
        self.until = None;
    }
}

/// Registers `Sleep`.
pub fn register(f: &mut Factory) {
    f.register_node("Sleep", NodeKind::Action, PORTS, |_| {
        Ok(Box::new(Stateful(Sleep::default())))
    });
}
