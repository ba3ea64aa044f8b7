//! `RunOnce`: ticks the child until it completes once; afterwards SKIPPED (`then_skip`, default)
//! or the remembered status.

use crate::ports::{input_port, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `RunOnce`.
pub const PORTS: &[PortSpec] = &[input_port::<bool>("then_skip").default_value("true").describe(
    "If true, skip after the first execution, otherwise return the same NodeStatus returned once by the child.",
)];

/// `RunOnce` state.
#[derive(Debug, Default)]
pub struct RunOnce {
    done: Option<NodeStatus>,
}

impl TreeNode for RunOnce {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let skip = ctx.try_input::<bool>("then_skip")?.unwrap_or(true);
        if let Some(s) = self.done {
            return Ok(if skip { NodeStatus::Skipped } else { s });
        }
        ctx.set_running();
        let s = ctx.tick_child(0)?;
        if s.is_completed() {
            self.done = Some(s);
            ctx.halt_child(0);
        }
        Ok(s)
    }
}

/// Registers `RunOnce`.
pub fn register(f: &mut Factory) {
    f.register_node("RunOnce", NodeKind::Decorator, PORTS, |_| {
        Ok(Box::new(RunOnce::default()))
    });
}
