//! Test nodes shared by the integration tests: `TestAction` / `TestCondition` play a scripted
//! list of statuses and count their ticks and halts.

#![allow(dead_code, reason = "each test binary uses part of the shared helpers")]

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use bt_runtime::ports::{input_port, PortSpec};
use bt_runtime::{Factory, NodeKind, NodeStatus, Stateful, StatefulAction, TickContext, TickError, TreeNode};

/// Per-instance-name counters.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Counters {
    pub ticks: u32,
    pub halts: u32,
}

pub type Shared = Arc<Mutex<HashMap<String, Counters>>>;

pub const PORTS: &[PortSpec] = &[input_port::<String>("results")
    .default_value("S")
    .describe("statuses returned on successive ticks, e.g. `R,R,S`; the last one repeats")];

fn parse_results(s: &str) -> Vec<NodeStatus> {
    s.split(',')
        .map(|p| match p.trim() {
            "S" | "SUCCESS" => NodeStatus::Success,
            "F" | "FAILURE" => NodeStatus::Failure,
            "R" | "RUNNING" => NodeStatus::Running,
            "K" | "SKIPPED" => NodeStatus::Skipped,
            other => panic!("bad result `{other}`"),
        })
        .collect()
}

struct Script {
    name: String,
    results: Option<Vec<NodeStatus>>,
    next: usize,
    shared: Shared,
}

impl Script {
    fn step(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        if self.results.is_none() {
            let r: String = ctx.get_input("results")?;
            self.results = Some(parse_results(&r));
        }
        let r = self.results.as_ref().unwrap();
        let s = r[self.next.min(r.len() - 1)];
        self.next += 1;
        self.shared.lock().unwrap().entry(self.name.clone()).or_default().ticks += 1;
        Ok(s)
    }
}

struct TestAction(Script);

impl StatefulAction for TestAction {
    fn on_start(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.0.step(ctx)
    }
    fn on_running(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.0.step(ctx)
    }
    fn on_halted(&mut self, _ctx: &mut TickContext<'_>) {
        self.0
            .shared
            .lock()
            .unwrap()
            .entry(self.0.name.clone())
            .or_default()
            .halts += 1;
    }
}

struct TestCondition(Script);

impl TreeNode for TestCondition {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.0.step(ctx)
    }
}

/// Registers `TestAction` (stateful) and `TestCondition` (sync) sharing `shared`.
pub fn register(f: &mut Factory, shared: &Shared) {
    let s1 = shared.clone();
    f.register_node("TestAction", NodeKind::Action, PORTS, move |info| {
        let script = Script {
            name: info.name.to_string(),
            results: None,
            next: 0,
            shared: s1.clone(),
        };
        Ok(Box::new(Stateful(TestAction(script))))
    });
    f.register_sync_action("ReturnRunning", &[], |_| Ok(NodeStatus::Running));
    let s2 = shared.clone();
    f.register_node("TestCondition", NodeKind::Condition, PORTS, move |info| {
        let script = Script {
            name: info.name.to_string(),
            results: None,
            next: 0,
            shared: s2.clone(),
        };
        Ok(Box::new(TestCondition(script)))
    });
}
