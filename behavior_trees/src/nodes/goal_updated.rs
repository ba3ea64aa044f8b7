//! `GoalUpdated` (Nav2's condition): SUCCESS when the blackboard `goal` or `goals` changed since
//! the previous tick. The first tick of a run only remembers them and returns FAILURE, as Nav2's
//! `GoalUpdatedCondition` does.
//!
//! What starts a run differs from Nav2 on purpose ([`crate::tick_run::TickRun`]): Nav2
//! re-remembers whenever the node's status is IDLE, but BT.CPP 4's decorators (`Inverter`,
//! `ForceFailure`) and reactive controls reset a completed child to IDLE on every tick, so beside
//! a RUNNING sibling (`ReactiveSequence` with `Inverter` + `GoalUpdated` + `ReachPose`, the
//! paper's tree) that version could never return SUCCESS. Here a node that was not ticked on the
//! previous tree tick (the branch was just entered, or a new navigation started) starts a new run.

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};

use crate::tick_run::TickRun;
use crate::types::{GoalsPort, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "GoalUpdated";

/// Ports (Nav2's defaults `{goal}` / `{goals}`).
pub const PORTS: &[PortSpec] = &[
    input_port::<PosePort>("goal")
        .default_value("{goal}")
        .describe("Destination"),
    input_port::<GoalsPort>("goals")
        .default_value("{goals}")
        .describe("Destinations"),
];

/// The node.
#[derive(Debug, Default)]
pub struct GoalUpdated {
    goal: Option<PosePort>,
    goals: Option<GoalsPort>,
    run: TickRun,
}

impl TreeNode for GoalUpdated {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let goal = ctx.try_input::<PosePort>("goal")?;
        let goals = ctx.try_input::<GoalsPort>("goals")?;
        if !self.run.continues(ctx) {
            self.goal = goal;
            self.goals = goals;
            return Ok(NodeStatus::Failure);
        }
        if goal != self.goal || goals != self.goals {
            self.goal = goal;
            self.goals = goals;
            return Ok(NodeStatus::Success);
        }
        Ok(NodeStatus::Failure)
    }
}

/// Registers `GoalUpdated`.
pub fn register(f: &mut Factory, _cx: &NavContext) {
    f.register_node(ID, NodeKind::Condition, PORTS, |_| Ok(Box::new(GoalUpdated::default())));
}

#[cfg(test)]
mod tests {
    use super::*;
    use interfaces::geometry_msgs::PoseStamped;

    fn goal(x: f64) -> PosePort {
        PosePort(PoseStamped::from_xy_yaw("odom", Default::default(), x, 0.0, 0.0))
    }

    /// The paper's pattern: GoalUpdated under an Inverter beside a RUNNING node in a
    /// ReactiveSequence (both reset it to IDLE on every tick).
    fn tree() -> bt_runtime::Tree {
        let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="T">
            <ReactiveSequence>
              <Inverter><GoalUpdated goal="{goal}"/></Inverter>
              <Sleep msec="100000"/>
            </ReactiveSequence>
          </BehaviorTree></root>"#;
        crate::factory(&NavContext::offline())
            .create_tree_from_text(xml, None)
            .expect("tree")
    }

    #[test]
    fn a_changed_goal_interrupts_the_running_sibling() {
        let mut t = tree();
        t.set("goal", goal(1.0));
        for _ in 0..3 {
            assert_eq!(t.tick_once().expect("tick"), NodeStatus::Running);
        }
        t.set("goal", goal(2.0));
        assert_eq!(t.tick_once().expect("tick"), NodeStatus::Failure, "the goal changed");
    }

    #[test]
    fn a_branch_entered_again_remembers_the_goal_instead_of_firing() {
        let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="T">
            <ReactiveSequence>
              <ScriptCondition code="enter == true"/>
              <Inverter><GoalUpdated goal="{goal}"/></Inverter>
              <Sleep msec="100000"/>
            </ReactiveSequence>
          </BehaviorTree></root>"#;
        let mut t = crate::factory(&NavContext::offline())
            .create_tree_from_text(xml, None)
            .expect("tree");
        t.set("enter", true);
        t.set("goal", goal(1.0));
        assert_eq!(t.tick_once().expect("tick"), NodeStatus::Running);
        // A tick that does not reach GoalUpdated, a new goal, then the branch again: a new run.
        t.set("enter", false);
        assert_eq!(t.tick_once().expect("tick"), NodeStatus::Failure);
        t.set("goal", goal(5.0));
        t.set("enter", true);
        assert_eq!(
            t.tick_once().expect("tick"),
            NodeStatus::Running,
            "remembers, does not fire"
        );
        assert_eq!(t.tick_once().expect("tick"), NodeStatus::Running);
        t.set("goal", goal(6.0));
        assert_eq!(
            t.tick_once().expect("tick"),
            NodeStatus::Failure,
            "fires within the run"
        );
    }
}
