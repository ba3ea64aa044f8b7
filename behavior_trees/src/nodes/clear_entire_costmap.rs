//! `ClearEntireCostmap` (Nav2's ID and ports `service_name`, `server_timeout`): calls the obstacle
//! layer's clear service (nav2_msgs/srv/ClearEntireCostmap) so detections are forgotten. RUNNING
//! while waiting for the response (the call runs on tokio through `ros_node`'s
//! [`ServiceClient::call`](ros_node::ServiceClient::call), re-sent while unanswered since a
//! request written before discovery is lost), SUCCESS on the response, FAILURE after
//! `server_timeout`. Counts one recovery (`number_recoveries`), as Nav2's does.

use std::sync::Arc;

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, Stateful, StatefulAction, TickContext, TickError};
use interfaces::nav2_msgs::{ClearEntireCostmap as Service, ClearEntireCostmapRequest};
use tokio::sync::oneshot;

use crate::action_node::server_timeout;
use crate::nodes::increment_recoveries;
use crate::ros::RosLink;
use crate::types::Millis;
use crate::NavContext;
use ros_node::ServiceClient;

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

/// A call in flight: its outcome channel and its task.
type Pending = (oneshot::Receiver<Result<(), String>>, tokio::task::JoinHandle<()>);

/// The node.
pub struct ClearEntireCostmap {
    ros: Option<RosLink>,
    client: Option<(String, Arc<ServiceClient<Service>>)>,
    pending: Option<Pending>,
}

impl ClearEntireCostmap {
    fn start(&mut self, ctx: &TickContext<'_>) -> Result<(), String> {
        let name = ctx
            .try_input::<String>("service_name")
            .map_err(|e| e.to_string())?
            .unwrap_or(DEFAULT_SERVICE.into());
        let timeout = server_timeout(ctx).map_err(|e| e.to_string())?;
        let ros = self.ros.clone().ok_or("no ROS link (tree built for checking only)")?;
        let client = match &self.client {
            Some((n, c)) if *n == name => c.clone(),
            _ => {
                let c = ros.service_client::<Service>(&name).map_err(|e| e.to_string())?;
                self.client = Some((name.clone(), c.clone()));
                c
            }
        };
        let (tx, rx) = oneshot::channel();
        let task = ros.handle().spawn(async move {
            let r = client.call(ClearEntireCostmapRequest::default(), timeout).await;
            let _ = tx.send(r.map(|_| ()).map_err(|e| e.to_string()));
        });
        self.pending = Some((rx, task));
        Ok(())
    }

    fn poll(&mut self, ctx: &TickContext<'_>) -> NodeStatus {
        let Some((rx, _)) = self.pending.as_mut() else {
            return NodeStatus::Failure;
        };
        match rx.try_recv() {
            Err(oneshot::error::TryRecvError::Empty) => NodeStatus::Running,
            Ok(Ok(())) => {
                self.pending = None;
                NodeStatus::Success
            }
            Ok(Err(msg)) => {
                tracing::warn!("{}: {msg}", ctx.path());
                self.pending = None;
                NodeStatus::Failure
            }
            Err(oneshot::error::TryRecvError::Closed) => {
                self.pending = None;
                NodeStatus::Failure
            }
        }
    }
}

impl StatefulAction for ClearEntireCostmap {
    fn on_start(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        increment_recoveries(ctx);
        if let Err(msg) = self.start(ctx) {
            tracing::warn!("{}: {msg}", ctx.path());
            return Ok(NodeStatus::Failure);
        }
        ctx.set_running();
        Ok(self.poll(ctx))
    }
    fn on_running(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        Ok(self.poll(ctx))
    }
    fn on_halted(&mut self, _ctx: &mut TickContext<'_>) {
        if let Some((_, task)) = self.pending.take() {
            task.abort();
        }
    }
}

/// Registers `ClearEntireCostmap`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let ros = cx.ros.clone();
    f.register_node(ID, NodeKind::Action, PORTS, move |_| {
        Ok(Box::new(Stateful(ClearEntireCostmap {
            ros: ros.clone(),
            client: None,
            pending: None,
        })))
    });
}
