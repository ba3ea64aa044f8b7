//! The one implementation behind Nav2's five selector nodes (`PlannerSelector`,
//! `ControllerSelector`, `GoalCheckerSelector`, `ProgressCheckerSelector`, `SmootherSelector`,
//! each in its own file with its ports): a synchronous action that writes the plugin name last
//! received on `topic_name` (std_msgs/String, reliable, transient local, depth 1, as Nav2
//! subscribes) to its output, or its default before any message. SUCCESS, or FAILURE while
//! nothing was received and the default is empty. The topic is (re)subscribed on activation
//! when its name changed; a received name stays selected until the next one.

use bt_runtime::ports::{input_port, output_port};
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};
use interfaces::std_msgs::StringMsg;

use crate::action_node::set_output_if_bound;
use crate::topic_reader::LatestOnTopic;
use crate::NavContext;

/// What distinguishes one selector from another: its XML ID and port names.
#[derive(Debug, Clone, Copy)]
pub struct SelectorSpec {
    /// XML ID.
    pub id: &'static str,
    /// Input port of the default plugin name (`default_planner`).
    pub default_port: &'static str,
    /// Default of `topic_name` (`planner_selector`).
    pub default_topic: &'static str,
    /// Output port of the selected name (`selected_planner`).
    pub output_port: &'static str,
}

impl SelectorSpec {
    /// The ports: `topic_name`, the default and the output (leaked once; call at registration).
    pub fn ports(&self) -> &'static [PortSpec] {
        let v = vec![
            input_port::<String>(self.default_port)
                .describe("the default plugin to use if there is not any external topic message received"),
            input_port::<String>("topic_name")
                .default_value(self.default_topic)
                .describe("the input topic name to select the plugin"),
            output_port::<String>(self.output_port).describe("Selected plugin by subscription"),
        ];
        Box::leak(v.into_boxed_slice())
    }

    /// Registers the selector.
    pub fn register(self, f: &mut Factory, cx: &NavContext) {
        let ros = cx.ros.clone();
        f.register_node(self.id, NodeKind::Action, self.ports(), move |_| {
            Ok(Box::new(Selector {
                spec: self,
                topic: LatestOnTopic::new(ros.clone()),
                selected: String::new(),
            }))
        });
    }
}

/// One selector instance.
pub struct Selector {
    spec: SelectorSpec,
    topic: LatestOnTopic<StringMsg>,
    selected: String,
}

impl TreeNode for Selector {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        if !ctx.status().is_active() {
            let topic: String = ctx.get_input("topic_name")?;
            self.topic
                .ensure(&topic, ros_node::qos::latched())
                .map_err(|e| ctx.error(format!("subscribing to {topic}: {e}")))?;
        }
        if let Some(m) = self.topic.take_newest() {
            self.selected = m.data;
        }
        if self.selected.is_empty() {
            let default = ctx.try_input::<String>(self.spec.default_port)?.unwrap_or_default();
            if default.is_empty() {
                return Ok(NodeStatus::Failure);
            }
            self.selected = default;
        }
        set_output_if_bound(ctx, self.spec.output_port, self.selected.clone())?;
        Ok(NodeStatus::Success)
    }
}
