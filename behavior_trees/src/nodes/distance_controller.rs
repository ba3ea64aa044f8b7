//! `DistanceController` (Nav2's decorator, ID and ports): ticks its child on activation, then
//! again only after the robot moved `distance` m (straight line, planar) from where the child last
//! succeeded, and on every tick while the child runs; in between it returns RUNNING. The robot
//! pose is `robot_base_frame` in `global_frame` ([`crate::NavState::robot_pose_in`]; empty ports
//! mean the navigator's `global_frame` / `robot_base_frame`). No pose: FAILURE, as Nav2.
//!
//! Usage in XML (replan every metre travelled):
//! ```xml
//! <DistanceController distance="1.0">
//!   <ComputePathToPose goal="{goal}" path="{path}"/>
//! </DistanceController>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};
use interfaces::geometry_msgs::PoseStamped;

use crate::frames::frame_ports;
use crate::state::NavState;
use crate::types::planar_distance;
use crate::NavContext;

/// XML ID.
pub const ID: &str = "DistanceController";

/// Ports (Nav2's).
pub const PORTS: &[PortSpec] = &[
    input_port::<f64>("distance")
        .default_value("1.0")
        .describe("Distance (m)"),
    input_port::<String>("global_frame").describe("Global frame (empty: the navigator's global_frame)"),
    input_port::<String>("robot_base_frame").describe("Robot base frame (empty: the navigator's robot_base_frame)"),
];

/// The node.
#[derive(Debug)]
pub struct DistanceController {
    state: NavState,
    start: Option<PoseStamped>,
    first_time: bool,
}

impl DistanceController {
    fn robot_pose(&self, ctx: &TickContext<'_>) -> Result<Option<PoseStamped>, TickError> {
        let (global, base) = frame_ports(ctx)?;
        match self.state.robot_pose_in(&global, &base) {
            Ok(p) => Ok(Some(p)),
            Err(e) => {
                tracing::debug!("{}: current robot pose is not available: {e}", ctx.path());
                Ok(None)
            }
        }
    }
}

impl TreeNode for DistanceController {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let distance: f64 = ctx.get_input("distance")?;
        if !distance.is_finite() {
            return Err(ctx.error(format!("distance must be a finite number of metres, got {distance}")));
        }
        if !ctx.status().is_active() {
            let Some(p) = self.robot_pose(ctx)? else {
                return Ok(NodeStatus::Failure);
            };
            self.start = Some(p);
            self.first_time = true;
        }
        ctx.set_running();
        let Some(current) = self.robot_pose(ctx)? else {
            return Ok(NodeStatus::Failure);
        };
        let travelled = self.start.as_ref().map_or(0.0, |s| planar_distance(s, &current));
        if self.first_time || ctx.child_status(0) == NodeStatus::Running || travelled >= distance {
            self.first_time = false;
            return Ok(match ctx.tick_child(0)? {
                s @ (NodeStatus::Running | NodeStatus::Skipped) => s,
                NodeStatus::Success => match self.robot_pose(ctx)? {
                    Some(p) => {
                        self.start = Some(p);
                        NodeStatus::Success
                    }
                    None => NodeStatus::Failure,
                },
                _ => NodeStatus::Failure,
            });
        }
        Ok(ctx.status())
    }
}

/// Registers `DistanceController`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    f.register_node(ID, NodeKind::Decorator, PORTS, move |_| {
        Ok(Box::new(DistanceController {
            state: state.clone(),
            start: None,
            first_time: false,
        }))
    });
}
