//! `TimeExpired` (Nav2's condition, ID and port): FAILURE on the first tick of a run (it starts a
//! timer), then FAILURE until `seconds` have passed on the tree's clock, then SUCCESS once and the
//! timer restarts. A run is a stretch of consecutive tree ticks that tick the node
//! ([`crate::tick_run::TickRun`]; Nav2 restarts when the node's status is IDLE, which BT.CPP 4's
//! parents set after every completed tick, so there it could never expire).
//!
//! Usage in XML (replan every 5 s):
//! ```xml
//! <Fallback>
//!   <Inverter><TimeExpired seconds="5.0"/></Inverter>
//!   <ComputePathToPose goal="{goal}" path="{path}"/>
//! </Fallback>
//! ```

use std::time::Duration;

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};

use crate::tick_run::TickRun;
use crate::NavContext;

/// XML ID.
pub const ID: &str = "TimeExpired";

/// Ports (Nav2's).
pub const PORTS: &[PortSpec] = &[input_port::<f64>("seconds").default_value("1.0").describe("Seconds")];

/// The node.
#[derive(Debug, Default)]
pub struct TimeExpired {
    run: TickRun,
    start: Duration,
}

impl TreeNode for TimeExpired {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let period: f64 = ctx.get_input("seconds")?;
        if !period.is_finite() {
            return Err(ctx.error(format!("seconds must be a finite number, got {period}")));
        }
        if !self.run.continues(ctx) {
            self.start = ctx.now();
            return Ok(NodeStatus::Failure);
        }
        if ctx.now().saturating_sub(self.start).as_secs_f64() < period {
            return Ok(NodeStatus::Failure);
        }
        self.start = ctx.now();
        Ok(NodeStatus::Success)
    }
}

/// Registers `TimeExpired`.
pub fn register(f: &mut Factory, _cx: &NavContext) {
    f.register_node(ID, NodeKind::Condition, PORTS, |_| Ok(Box::new(TimeExpired::default())));
}
