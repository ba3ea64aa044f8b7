//! Nav2's `RateController`: ticks the child at most `hz` times per second (always on the first
//! tick, and every tick while the child runs); between periods it returns its own last status.

use std::time::Duration;

use crate::ports::{input_port, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `RateController`.
pub const PORTS: &[PortSpec] = &[input_port::<f64>("hz").default_value("10.0").describe("Rate")];

/// `RateController` state.
#[derive(Debug, Default)]
pub struct RateController {
    start: Duration,
    first_time: bool,
}

impl TreeNode for RateController {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let hz: f64 = ctx.get_input("hz")?;
        if !(hz > 0.0 && hz.is_finite()) {
            return Err(ctx.error(format!("hz must be a positive number, got {hz}")));
        }
        let period_s = 1.0 / hz;
        if ctx.status() == NodeStatus::Idle {
            self.start = ctx.now();
            self.first_time = true;
        }
        ctx.set_running();
        let elapsed_s = ctx.now().saturating_sub(self.start).as_secs_f64();
        if self.first_time || ctx.child_status(0) == NodeStatus::Running || elapsed_s >= period_s {
            self.first_time = false;
            return Ok(match ctx.tick_child(0)? {
                NodeStatus::Running => NodeStatus::Running,
                NodeStatus::Success => {
                    ctx.reset_child_status(0);
                    self.start = ctx.now();
                    NodeStatus::Success
                }
                NodeStatus::Skipped => NodeStatus::Skipped,
                _ => {
                    ctx.reset_child_status(0);
                    NodeStatus::Failure
                }
            });
        }
        Ok(ctx.status())
    }
}

/// Registers `RateController`.
pub fn register(f: &mut Factory) {
    f.register_node("RateController", NodeKind::Decorator, PORTS, |_| {
        Ok(Box::new(RateController::default()))
    });
}
