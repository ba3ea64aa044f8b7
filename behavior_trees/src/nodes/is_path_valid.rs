//! `IsPathValid` (Nav2's condition, ID, ports and defaults): asks the planner's `is_path_valid`
//! service (nav2_msgs/srv/IsPathValid, Kilted layout) whether `path` is still free (no pose costs
//! more than `max_cost`, unknown space an obstacle with `consider_unknown_as_obstacle`): SUCCESS
//! when valid, FAILURE when not, when `path` is unset, or when the service does not answer within
//! `server_timeout` (port, else the blackboard's `server_timeout`).
//!
//! Nav2's blocks its tick until the answer; ours never blocks: the call runs on tokio (re-sent
//! while unanswered) and the node returns RUNNING until the answer or the timeout. Halting it
//! abandons the call.
//!
//! Usage in XML (replan when the path becomes blocked):
//! ```xml
//! <Fallback>
//!   <IsPathValid path="{path}" max_cost="253"/>
//!   <ComputePathToPose goal="{goal}" path="{path}"/>
//! </Fallback>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};
use interfaces::nav2_msgs::{IsPathValid as Service, IsPathValidRequest};

use crate::action_node::server_timeout;
use crate::service_call::ServiceCaller;
use crate::types::{Millis, PathPort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "IsPathValid";

/// The service Nav2's node calls (not a port in Nav2).
pub const SERVICE: &str = "is_path_valid";

/// Ports (Nav2's).
pub const PORTS: &[PortSpec] = &[
    input_port::<PathPort>("path").describe("Path to Check"),
    input_port::<Millis>("server_timeout")
        .describe("Time (ms) to wait for the answer; default: the blackboard's server_timeout"),
    input_port::<u32>("max_cost")
        .default_value("253")
        .describe("Maximum cost of the path"),
    input_port::<bool>("consider_unknown_as_obstacle")
        .default_value("false")
        .describe("Whether to consider unknown cost as obstacle"),
];

/// The node.
pub struct IsPathValid {
    call: ServiceCaller<Service>,
}

impl IsPathValid {
    fn start(&mut self, ctx: &TickContext<'_>) -> Result<NodeStatus, TickError> {
        let Some(path) = ctx.try_input::<PathPort>("path")? else {
            tracing::debug!("{}: no path to check", ctx.path());
            return Ok(NodeStatus::Failure);
        };
        let max_cost: u32 = ctx.get_input("max_cost")?;
        let Ok(max_cost) = u8::try_from(max_cost) else {
            return Err(ctx.error(format!("max_cost must be a costmap cost in [0, 255], got {max_cost}")));
        };
        let request = IsPathValidRequest {
            path: path.0,
            max_cost,
            consider_unknown_as_obstacle: ctx.get_input("consider_unknown_as_obstacle")?,
        };
        let timeout = server_timeout(ctx)?;
        if let Err(e) = self.call.start(SERVICE, request, timeout) {
            tracing::warn!("{}: {e}", ctx.path());
            return Ok(NodeStatus::Failure);
        }
        Ok(NodeStatus::Running)
    }
}

impl TreeNode for IsPathValid {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        if !self.call.is_pending() {
            if self.start(ctx)? == NodeStatus::Failure {
                return Ok(NodeStatus::Failure);
            }
            ctx.set_running();
        }
        Ok(match self.call.poll() {
            None => NodeStatus::Running,
            Some(Ok(resp)) if resp.is_valid => NodeStatus::Success,
            Some(Ok(resp)) => {
                tracing::debug!("{}: path invalid at poses {:?}", ctx.path(), resp.invalid_pose_indices);
                NodeStatus::Failure
            }
            Some(Err(e)) => {
                tracing::warn!("{}: {e}", ctx.path());
                NodeStatus::Failure
            }
        })
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.call.abort();
    }
}

/// Registers `IsPathValid`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let ros = cx.ros.clone();
    f.register_node(ID, NodeKind::Condition, PORTS, move |_| {
        Ok(Box::new(IsPathValid {
            call: ServiceCaller::new(ros.clone()),
        }))
    });
}
