//! `LoopPoses` (ours, in the style of BT.CPP 4's `LoopDouble`/`LoopString`): a decorator that
//! iterates the poses of `path` (a global route) or of `goals` (NavigateThroughPoses), writes each
//! to `value` and ticks its child once per pose: the way to reach a route through intermediate
//! poses. Poses within `skip_within` (m) of the robot when they come up are skipped (the route's
//! first pose is the start). Child FAILURE stops the loop with FAILURE; after the last pose it
//! returns SUCCESS (`if_empty` when there was nothing to do). `remaining` counts the poses not
//! yet handed out, `index` is the position of `value` in the list (skipped poses counted): the
//! navigator reads it (bound to `{waypoint_index}`) for NavigateThroughPoses' waypoint statuses.
//! Halting resets it: the next run starts again from the first pose.

use std::collections::VecDeque;

use bt_runtime::ports::{input_port, output_port};
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};
use interfaces::geometry_msgs::PoseStamped;

use crate::action_node::set_output_if_bound;
use crate::state::NavState;
use crate::types::{planar_distance, GoalsPort, PathPort, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "LoopPoses";

/// Ports.
pub const PORTS: &[PortSpec] = &[
    input_port::<PathPort>("path").describe("Poses to visit (a route); used when set"),
    input_port::<GoalsPort>("goals").describe("Poses to visit when `path` is not set"),
    input_port::<f64>("skip_within")
        .default_value("0.0")
        .describe("Skip poses closer than this to the robot (m)"),
    input_port::<NodeStatus>("if_empty")
        .default_value("SUCCESS")
        .describe("Status when there is no pose at all"),
    output_port::<PosePort>("value").describe("The current pose"),
    output_port::<i32>("remaining").describe("Poses not yet handed out"),
    output_port::<i32>("index").describe("Position of the current pose in the list (0-based, skipped poses counted)"),
];

/// The node.
#[derive(Debug)]
pub struct LoopPoses {
    state: NavState,
    queue: VecDeque<PoseStamped>,
    child_running: bool,
    /// Poses taken from the queue so far (handed out or skipped): the next one's index.
    taken: usize,
}

impl LoopPoses {
    fn load(&mut self, ctx: &TickContext<'_>) -> Result<(), TickError> {
        self.queue = match ctx.try_input::<PathPort>("path")? {
            Some(p) => p.0.poses.into(),
            None => ctx
                .try_input::<GoalsPort>("goals")?
                .map(|g| g.0)
                .unwrap_or_default()
                .into(),
        };
        self.taken = 0;
        Ok(())
    }
}

impl TreeNode for LoopPoses {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        if ctx.status() == NodeStatus::Idle {
            self.child_running = false;
            self.load(ctx)?;
            if self.queue.is_empty() {
                return ctx.get_input::<NodeStatus>("if_empty");
            }
            ctx.set_running();
        }
        if !self.child_running {
            let skip = ctx.try_input::<f64>("skip_within")?.unwrap_or(0.0);
            let robot = self.state.robot_pose();
            // Never skip the last pose: it is the destination.
            while self.queue.len() > 1 {
                match (&robot, self.queue.front()) {
                    (Some(r), Some(p)) if planar_distance(r, p) < skip => {
                        self.queue.pop_front();
                        self.taken += 1;
                    }
                    _ => break,
                }
            }
            let Some(next) = self.queue.pop_front() else {
                return Ok(NodeStatus::Success);
            };
            let index = self.taken;
            self.taken += 1;
            ctx.set_output("value", PosePort(next))?;
            set_output_if_bound(ctx, "remaining", i32::try_from(self.queue.len()).unwrap_or(i32::MAX))?;
            set_output_if_bound(ctx, "index", i32::try_from(index).unwrap_or(i32::MAX))?;
        }
        let s = ctx.tick_child(0)?;
        self.child_running = s == NodeStatus::Running;
        match s {
            NodeStatus::Failure => {
                ctx.halt_child(0);
                Ok(NodeStatus::Failure)
            }
            NodeStatus::Success | NodeStatus::Skipped => {
                ctx.halt_child(0);
                if self.queue.is_empty() {
                    Ok(NodeStatus::Success)
                } else {
                    Ok(NodeStatus::Running)
                }
            }
            _ => Ok(NodeStatus::Running),
        }
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.child_running = false;
        self.queue.clear();
    }
}

/// Registers `LoopPoses`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    f.register_node(ID, NodeKind::Decorator, PORTS, move |_| {
        Ok(Box::new(LoopPoses {
            state: state.clone(),
            queue: VecDeque::new(),
            child_running: false,
            taken: 0,
        }))
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::GoalsPort;

    fn pose(x: f64) -> PoseStamped {
        PoseStamped::from_xy_yaw("odom", Default::default(), x, 0.0, 0.0)
    }

    /// `index` is the position in the list of the pose handed out, skipped poses counted.
    #[test]
    fn index_counts_skipped_poses() {
        let cx = NavContext::offline();
        cx.state.set_robot_pose(pose(0.0));
        let f = crate::factory(&cx);
        let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="T">
            <LoopPoses goals="{goals}" value="{goal}" index="{i}" skip_within="0.5">
              <Script code="seen := seen * 10 + i + 1"/>
            </LoopPoses></BehaviorTree></root>"#;
        let mut tree = f.create_tree_from_text(xml, None).unwrap();
        // Poses 0 and 1 lie within 0.5 m of the robot: both skipped.
        tree.set("goals", GoalsPort(vec![pose(0.1), pose(0.2), pose(3.0), pose(4.0)]));
        tree.set("seen", 0.0f64);
        let mut status = NodeStatus::Running;
        for _ in 0..10 {
            status = tree.tick_once().unwrap();
            if status != NodeStatus::Running {
                break;
            }
        }
        assert_eq!(status, NodeStatus::Success);
        // Digits of `seen` are index + 1 of each pose handed out, in order: 2 and 3.
        assert_eq!(tree.get::<f64>("seen"), Some(34.0));
    }
}
