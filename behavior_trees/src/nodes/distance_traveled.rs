//! `DistanceTraveled` (Nav2's condition, ID and ports): FAILURE on the first tick of a run (it
//! remembers the robot pose), then FAILURE until the robot is `distance` m (planar, straight
//! line) from the remembered pose, then SUCCESS once and the pose is remembered again. The pose
//! is `robot_base_frame` in `global_frame` (empty ports: the navigator's parameters) through
//! [`crate::NavState::robot_pose_in`]; no pose: FAILURE. Runs as `TimeExpired`'s
//! ([`crate::tick_run::TickRun`]).
//!
//! Usage in XML (replan every 2 m):
//! ```xml
//! <Fallback>
//!   <Inverter><DistanceTraveled distance="2.0"/></Inverter>
//!   <ComputePathToPose goal="{goal}" path="{path}"/>
//! </Fallback>
//! ```

use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};
use interfaces::geometry_msgs::PoseStamped;

use crate::frames::frame_ports;
use crate::state::NavState;
use crate::tick_run::TickRun;
use crate::types::planar_distance;
use crate::NavContext;

/// XML ID.
pub const ID: &str = "DistanceTraveled";

/// Ports (Nav2's: the same as `DistanceController`'s).
pub const PORTS: &[PortSpec] = crate::nodes::distance_controller::PORTS;

/// The node.
#[derive(Debug)]
pub struct DistanceTraveled {
    state: NavState,
    run: TickRun,
    start: Option<PoseStamped>,
}

impl TreeNode for DistanceTraveled {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let distance: f64 = ctx.get_input("distance")?;
        if !distance.is_finite() {
            return Err(ctx.error(format!("distance must be a finite number of metres, got {distance}")));
        }
        let (global, base) = frame_ports(ctx)?;
        let pose = self.state.robot_pose_in(&global, &base);
        if let Err(e) = &pose {
            tracing::debug!("{}: current robot pose is not available: {e}", ctx.path());
        }
        if !self.run.continues(ctx) {
            self.start = pose.ok();
            return Ok(NodeStatus::Failure);
        }
        let Ok(current) = pose else {
            return Ok(NodeStatus::Failure);
        };
        let Some(start) = &self.start else {
            // The run started without a pose: start measuring from the first one.
            self.start = Some(current);
            return Ok(NodeStatus::Failure);
        };
        if planar_distance(start, &current) < distance {
            return Ok(NodeStatus::Failure);
        }
        self.start = Some(current);
        Ok(NodeStatus::Success)
    }
}

/// Registers `DistanceTraveled`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    f.register_node(ID, NodeKind::Condition, PORTS, move |_| {
        Ok(Box::new(DistanceTraveled {
            state: state.clone(),
            run: TickRun::default(),
            start: None,
        }))
    });
}
