//! `ClearEntireCostmap` (Nav2's ID and ports `service_name`, `server_timeout`): calls the obstacle
//! layer's clear service (nav2_msgs/srv/ClearEntireCostmap) so detections are forgotten. RUNNING
//! while waiting for the response (a [`ServiceCaller`]: on tokio, re-sent while unanswered, since
//! a request written before discovery is lost), SUCCESS on the response,
//! FAILURE after `server_timeout`. Counts one recovery (`number_recoveries`), as Nav2's does.

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, Stateful, StatefulAction, TickContext, TickError};
use interfaces::nav2_msgs::{ClearEntireCostmap as Service, ClearEntireCostmapRequest};

use crate::action_node::server_timeout;
use crate::nodes::increment_recoveries;
use crate::service_call::ServiceCaller;
use crate::types::Millis;
use crate::NavContext;

/// XML ID.
pub const ID: &str = "ClearEntireCostmap";

/// Default `service_name`: the obstacle layer's clear service.
pub const DEFAULT_SERVICE: &str = "obstacle_layer/clear_entirely_obstacle_layer";

/// Ports (Nav2's).
pub const PORTS: &[PortSpec] = &[
    input_port::<String>("service_name")
        .default_value(DEFAULT_SERVICE)
        .describe("Clear service"),
    input_port::<Millis>("server_timeout")
        .default_value("{server_timeout}")
        .describe("Time (ms) to wait for the service response, discovery included"),
];

/// The node.
pub struct ClearEntireCostmap {
    call: ServiceCaller<Service>,
}

impl ClearEntireCostmap {
    fn poll(&mut self, ctx: &TickContext<'_>) -> NodeStatus {
        match self.call.poll() {
            None if self.call.is_pending() => NodeStatus::Running,
            None => NodeStatus::Failure,
            Some(Ok(_)) => NodeStatus::Success,
            Some(Err(e)) => {
                tracing::warn!("{}: {e}", ctx.path());
                NodeStatus::Failure
            }
        }
    }
}

impl StatefulAction for ClearEntireCostmap {
    fn on_start(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        increment_recoveries(ctx);
        let name = ctx
            .try_input::<String>("service_name")?
            .unwrap_or(DEFAULT_SERVICE.into());
        let timeout = server_timeout(ctx)?;
        if let Err(e) = self.call.start(&name, ClearEntireCostmapRequest::default(), timeout) {
            tracing::warn!("{}: {e}", ctx.path());
            return Ok(NodeStatus::Failure);
        }
        ctx.set_running();
        Ok(self.poll(ctx))
    }
    fn on_running(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        Ok(self.poll(ctx))
    }
    fn on_halted(&mut self, _ctx: &mut TickContext<'_>) {
        self.call.abort();
    }
}

/// Registers `ClearEntireCostmap`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let ros = cx.ros.clone();
    f.register_node(ID, NodeKind::Action, PORTS, move |_| {
        Ok(Box::new(Stateful(ClearEntireCostmap {
            call: ServiceCaller::new(ros.clone()),
        })))
    });
}
