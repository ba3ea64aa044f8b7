//! The public API as other crates use it: custom sync actions, conditions, stateful and
//! future-based async actions with ports, user port types, observers, XML export.

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

use std::future::Future;
use std::pin::Pin;
use std::sync::{Arc, Mutex};
use std::task::{Context, Poll};

use bt_runtime::ports::{input_port, output_port, PortSpec};
use bt_runtime::{
    AsyncAction, Factory, NodeStatus, PortValue, Started, StatefulAction, TickContext, TickError, TransitionRecorder,
};

#[derive(Debug, Clone, PartialEq)]
struct Pose2D {
    x_m: f64,
    y_m: f64,
}

impl PortValue for Pose2D {
    const TYPE_NAME: &'static str = "Pose2D";
    fn from_port_str(s: &str) -> Result<Self, String> {
        let (x, y) = s.split_once(';').ok_or("expected `x;y`")?;
        Ok(Pose2D {
            x_m: x.trim().parse().map_err(|e| format!("x: {e}"))?,
            y_m: y.trim().parse().map_err(|e| format!("y: {e}"))?,
        })
    }
}

/// A future completed from outside (stands in for a ROS action result).
#[derive(Clone, Default)]
struct Slot(Arc<Mutex<Option<f64>>>);

struct SlotFuture(Slot);

impl Future for SlotFuture {
    type Output = f64;
    fn poll(self: Pin<&mut Self>, _cx: &mut Context<'_>) -> Poll<f64> {
        match *self.0 .0.lock().unwrap() {
            Some(v) => Poll::Ready(v),
            None => Poll::Pending,
        }
    }
}

struct MoveTo {
    result: Slot,
    halted: Arc<Mutex<u32>>,
}

impl AsyncAction for MoveTo {
    type Output = f64;
    fn start(&mut self, ctx: &mut TickContext<'_>) -> Result<Started<f64>, TickError> {
        let goal: Pose2D = ctx.get_input("goal")?;
        if goal.x_m < 0.0 {
            return Ok(Started::Done(NodeStatus::Failure));
        }
        Ok(Started::Future(Box::pin(SlotFuture(self.result.clone()))))
    }
    fn finish(&mut self, ctx: &mut TickContext<'_>, distance_m: f64) -> Result<NodeStatus, TickError> {
        ctx.set_output("distance_m", distance_m)?;
        Ok(NodeStatus::Success)
    }
    fn on_halted(&mut self) {
        *self.halted.lock().unwrap() += 1;
    }
}

const MOVE_PORTS: &[PortSpec] = &[input_port::<Pose2D>("goal"), output_port::<f64>("distance_m")];
const BATTERY_PORTS: &[PortSpec] = &[input_port::<f64>("min").default_value("0.2")];

fn factory(result: &Slot, halted: &Arc<Mutex<u32>>) -> Factory {
    let mut f = Factory::new();
    let (r, h) = (result.clone(), halted.clone());
    f.register_async_action("MoveTo", MOVE_PORTS, move || MoveTo {
        result: r.clone(),
        halted: h.clone(),
    });
    f.register_condition("BatteryOk", BATTERY_PORTS, |ctx| {
        let min: f64 = ctx.get_input("min")?;
        let level = ctx.blackboard().get::<f64>(ctx.scope(), "battery").unwrap_or(1.0);
        Ok(if level >= min {
            NodeStatus::Success
        } else {
            NodeStatus::Failure
        })
    });
    f
}

const TREE: &str = r#"<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <ReactiveSequence>
      <BatteryOk min="0.3"/>
      <MoveTo goal="1.5;2" distance_m="{d}"/>
    </ReactiveSequence>
  </BehaviorTree>
</root>"#;

#[test]
fn async_action_is_polled_without_blocking_and_writes_outputs() {
    let (result, halted) = (Slot::default(), Arc::new(Mutex::new(0)));
    let f = factory(&result, &halted);
    let mut tree = f.create_tree_from_text(TREE, None).unwrap();
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Running);
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Running);
    *result.0.lock().unwrap() = Some(2.5);
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Success);
    assert_eq!(tree.get::<f64>("d"), Some(2.5));
    assert_eq!(*halted.lock().unwrap(), 0);
}

#[test]
fn async_action_is_halted_by_a_failing_condition() {
    let (result, halted) = (Slot::default(), Arc::new(Mutex::new(0)));
    let f = factory(&result, &halted);
    let mut tree = f.create_tree_from_text(TREE, None).unwrap();
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Running);
    tree.set("battery", 0.1);
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Failure);
    assert_eq!(*halted.lock().unwrap(), 1);
    assert_eq!(tree.find("MoveTo").unwrap().status, NodeStatus::Idle);
}

#[test]
fn user_type_literals_are_checked_at_load() {
    let (result, halted) = (Slot::default(), Arc::new(Mutex::new(0)));
    let f = factory(&result, &halted);
    let err = f
        .create_tree_from_text(&TREE.replace("1.5;2", "1.5"), None)
        .unwrap_err();
    assert_eq!(err.errors.len(), 1);
    assert!(
        err.errors[0]
            .to_string()
            .contains("<string>:5:21: bad value `1.5` for port `goal` of `MoveTo` (type Pose2D): expected `x;y`"),
        "{err}"
    );
}

struct Counter {
    left: u32,
}

impl StatefulAction for Counter {
    fn on_start(&mut self, _ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.left = 2;
        Ok(NodeStatus::Running)
    }
    fn on_running(&mut self, _ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.left -= 1;
        Ok(if self.left == 0 {
            NodeStatus::Success
        } else {
            NodeStatus::Running
        })
    }
    fn on_halted(&mut self, _ctx: &mut TickContext<'_>) {}
}

#[test]
fn observers_see_every_transition_in_order() {
    let mut f = Factory::new();
    f.register_stateful_action("Count", &[], || Counter { left: 0 });
    let mut tree = f
        .create_tree_from_text(r#"<root BTCPP_format="4"><BehaviorTree ID="M"><Sequence><Count name="c"/><AlwaysSuccess/></Sequence></BehaviorTree></root>"#, None)
        .unwrap();
    let rec = TransitionRecorder::new();
    tree.add_observer(Box::new(rec.clone()));
    let statuses = tree.tick_while_running(10).unwrap();
    assert_eq!(
        statuses,
        [NodeStatus::Running, NodeStatus::Running, NodeStatus::Success]
    );
    let t: Vec<String> = rec
        .take()
        .iter()
        .map(|t| format!("{}:{}:{}->{}", t.uid, t.path, t.prev, t.new))
        .collect();
    assert_eq!(
        t,
        [
            "1:Sequence::1:IDLE->RUNNING",
            "2:c:IDLE->RUNNING",
            "2:c:RUNNING->SUCCESS",
            "3:AlwaysSuccess::3:IDLE->SUCCESS",
            "2:c:SUCCESS->IDLE",
            "3:AlwaysSuccess::3:SUCCESS->IDLE",
            "1:Sequence::1:RUNNING->SUCCESS",
            "1:Sequence::1:SUCCESS->IDLE",
        ]
    );
    let nodes: Vec<(u16, Option<u16>, Vec<u16>)> =
        tree.nodes().map(|n| (n.uid, n.parent_uid, n.children_uids)).collect();
    assert_eq!(
        nodes,
        [(1, None, vec![2, 3]), (2, Some(1), vec![]), (3, Some(1), vec![])]
    );
}

#[test]
fn tree_exports_xml_with_uids_and_subtrees() {
    let f = Factory::new();
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><Sequence><SubTree ID="Sub" x="{y}"/></Sequence></BehaviorTree>
  <BehaviorTree ID="Sub"><Script code="x := 1"/></BehaviorTree>
</root>"#;
    let tree = f.create_tree_from_text(xml, None).unwrap();
    let out = tree.to_xml(true);
    assert!(
        out.contains(r#"<SubTree ID="Sub" name="Sub" x="{y}" _uid="2" _fullpath="Sub::2"/>"#),
        "{out}"
    );
    assert!(out.contains(r#"<BehaviorTree ID="Sub" _fullpath="Sub::2">"#), "{out}");
    assert!(
        out.contains(r#"<Script name="Script" code="x := 1" _uid="3" _fullpath="Sub::2/Script::3"/>"#),
        "{out}"
    );
    assert!(out.contains(r#"<Action ID="Script">"#), "{out}");
    // The export loads again.
    let again = f.create_tree_from_text(&tree.to_xml(false), None).unwrap();
    assert_eq!(again.node_count(), tree.node_count());
}

#[test]
fn tree_export_of_a_subtree_used_twice_loads_again_and_lists_instances_depth_first() {
    let f = Factory::new();
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><Sequence><SubTree ID="A"/><SubTree ID="B"/></Sequence></BehaviorTree>
  <BehaviorTree ID="A"><Sequence><SubTree ID="B"/><AlwaysSuccess/></Sequence></BehaviorTree>
  <BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree>
</root>"#;
    let tree = f.create_tree_from_text(xml, None).unwrap();
    let again = f.create_tree_from_text(&tree.to_xml(false), None).unwrap();
    assert_eq!(again.node_count(), tree.node_count());
    // Instances in BT.CPP's order (depth-first), the same as the .btlog header's.
    let instances = |doc: &str| -> Vec<String> {
        doc.match_indices("<BehaviorTree ID=")
            .map(|(at, _)| doc[at..].split('>').next().unwrap().to_owned())
            .collect()
    };
    let with_metadata = instances(&tree.to_xml(true));
    assert_eq!(
        with_metadata,
        [
            r#"<BehaviorTree ID="Main" _fullpath="""#,
            r#"<BehaviorTree ID="A" _fullpath="A::2""#,
            r#"<BehaviorTree ID="B" _fullpath="A::2/B::4""#,
            r#"<BehaviorTree ID="B" _fullpath="B::7""#,
        ]
    );
    assert_eq!(
        with_metadata,
        instances(&bt_runtime::loggers::tree_xml(&tree, Some(&f)))
    );
}

#[test]
fn registry_exports_a_model_that_loads_back() {
    let f = Factory::new();
    let xml = f.tree_nodes_model_xml(true);
    let p = bt_runtime::Project::load_str(&xml, "model.xml");
    assert!(!p.has_errors(), "{:?}", p.diagnostics);
    assert_eq!(p.declared_models.len(), f.models().count());
    let sw = p.declared_models.iter().find(|m| m.id == "Switch3").unwrap();
    assert_eq!(sw.ports.len(), 4);
}
