//! `GoalUpdater` (Nav2's decorator, ID and ports): passes `input_goal` / `input_goals` to
//! `output_goal` / `output_goals`, unless a newer goal arrived on the navigator's
//! `goal_updater_topic` (geometry_msgs/PoseStamped, default `goal_update`) or `goals_updater_topic`
//! (nav_msgs/Goals, default `goals_update`): then the received one is written, as long as its
//! stamp is not older than the input's (a received message with a zero stamp is ignored, as Nav2
//! does). Then it ticks its child and returns the child's status. The topics are subscribed
//! (reliable, volatile, depth 10: ROS's default QoS) on activation; what arrived is drained on
//! every tick, the newest kept, and a received goal stays in force until a newer one arrives.
//! The input goal list carries no header of its own: its stamp is its first pose's.
//!
//! Usage in XML (follow a moving target):
//! ```xml
//! <GoalUpdater input_goal="{goal}" output_goal="{updated_goal}">
//!   <ComputePathToPose goal="{updated_goal}" path="{path}"/>
//! </GoalUpdater>
//! ```

use bt_runtime::ports::{input_port, output_port};
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};
use interfaces::builtin_interfaces::Time;
use interfaces::geometry_msgs::PoseStamped;
use interfaces::nav_msgs::Goals;

use crate::action_node::set_output_if_bound;
use crate::state::NavState;
use crate::topic_reader::LatestOnTopic;
use crate::types::{GoalsPort, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "GoalUpdater";

/// Ports (Nav2's).
pub const PORTS: &[PortSpec] = &[
    input_port::<PosePort>("input_goal").describe("Original Goal"),
    input_port::<GoalsPort>("input_goals").describe("Original Goals"),
    output_port::<PosePort>("output_goal").describe("Received Goal by subscription"),
    output_port::<GoalsPort>("output_goals").describe("Received Goals by subscription"),
];

/// The node.
pub struct GoalUpdater {
    state: NavState,
    goal_sub: LatestOnTopic<PoseStamped>,
    goals_sub: LatestOnTopic<Goals>,
    last_goal: Option<PoseStamped>,
    last_goals: Option<Goals>,
}

/// Which of `input` (stamped `input_stamp`) and the received message (stamped `received_stamp`)
/// to write: the received one unless its stamp is zero or older than the input's.
fn use_received(received_stamp: &Time, input_stamp: &Time) -> bool {
    let r = received_stamp.to_nanos();
    r != 0 && r >= input_stamp.to_nanos()
}

impl TreeNode for GoalUpdater {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        if !ctx.status().is_active() {
            let p = self.state.tree_node_params();
            let qos = ros_node::qos::reliable(10);
            for r in [
                self.goal_sub.ensure(&p.goal_updater_topic, qos.clone()),
                self.goals_sub.ensure(&p.goals_updater_topic, qos),
            ] {
                r.map_err(|e| ctx.error(format!("subscribing to the goal update topics: {e}")))?;
            }
        }
        ctx.set_running();
        if let Some(g) = self.goal_sub.take_newest() {
            self.last_goal = Some(g);
        }
        if let Some(g) = self.goals_sub.take_newest() {
            self.last_goals = Some(g);
        }
        let goal = ctx.try_input::<PosePort>("input_goal")?;
        let goals = ctx.try_input::<GoalsPort>("input_goals")?;

        let input_stamp = goal.as_ref().map(|g| g.0.header.stamp).unwrap_or_default();
        let out_goal = match &self.last_goal {
            Some(r) if use_received(&r.header.stamp, &input_stamp) => Some(PosePort(r.clone())),
            Some(r) => {
                tracing::debug!(
                    "{}: received goal stamped {:.3} s ignored (zero, or older than the current goal)",
                    ctx.path(),
                    r.header.stamp.to_secs_f64()
                );
                goal
            }
            None => goal,
        };
        if let Some(g) = out_goal {
            set_output_if_bound(ctx, "output_goal", g)?;
        }

        let input_stamp = goals
            .as_ref()
            .and_then(|g| g.0.first())
            .map(|p| p.header.stamp)
            .unwrap_or_default();
        let out_goals = match &self.last_goals {
            Some(r) if !r.goals.is_empty() && use_received(&r.header.stamp, &input_stamp) => {
                Some(GoalsPort(r.goals.clone()))
            }
            _ => goals,
        };
        if let Some(g) = out_goals {
            set_output_if_bound(ctx, "output_goals", g)?;
        }
        ctx.tick_child(0)
    }
}

/// Registers `GoalUpdater`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    let ros = cx.ros.clone();
    f.register_node(ID, NodeKind::Decorator, PORTS, move |_| {
        Ok(Box::new(GoalUpdater {
            state: state.clone(),
            goal_sub: LatestOnTopic::new(ros.clone()),
            goals_sub: LatestOnTopic::new(ros.clone()),
            last_goal: None,
            last_goals: None,
        }))
    });
}
