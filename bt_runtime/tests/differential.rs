//! The differential suite: every `tests/differential/<case>.xml` was run on BehaviorTree.CPP 4.10.0
//! by `tests/differential/driver/bt_diff_driver.cpp`, which recorded in `<case>.json` the result
//! of each step (tick options, halts), every node status change, the final blackboards of every
//! (Sub)tree and the tick/halt counters of the test nodes. This test runs the same XML and steps
//! on bt_runtime, with the same test nodes, and compares everything (error messages excepted: an
//! error must happen at the same step). `DIFF_FILTER=<substring>` runs some cases only;
//! `DIFF_VERBOSE=1` prints every mismatch in full.

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use bt_runtime::ports::{input_port, output_port, PortSpec};
use bt_runtime::value::Value;
use bt_runtime::{
    Factory, ManualClock, NodeKind, NodeStatus, PortValue, Stateful, StatefulAction, TickContext, TickError, Tree,
    TreeNode, TreeObserver,
};
use serde_json::{json, Value as Json};

type Counters = Arc<Mutex<BTreeMap<String, (u32, u32)>>>;

const RESULTS: &[PortSpec] = &[input_port::<String>("results").default_value("S")];

fn parse_results(s: &str) -> Result<Vec<NodeStatus>, String> {
    let v = s
        .split(',')
        .map(|p| match p {
            "S" => Ok(NodeStatus::Success),
            "F" => Ok(NodeStatus::Failure),
            "R" => Ok(NodeStatus::Running),
            "K" => Ok(NodeStatus::Skipped),
            other => Err(format!("bad result [{other}]")),
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(if v.is_empty() { vec![NodeStatus::Success] } else { v })
}

/// The driver's `Player`: plays `results` one per tick (the last repeats), kept across halts.
struct Player {
    results: Vec<NodeStatus>,
    next: usize,
    counters: Counters,
}

impl Player {
    fn step(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        if self.results.is_empty() {
            let r: String = ctx.try_input("results")?.unwrap_or_else(|| "S".into());
            self.results = parse_results(&r).map_err(|m| ctx.error(m))?;
        }
        let s = self.results[self.next.min(self.results.len() - 1)];
        self.next += 1;
        self.counters
            .lock()
            .unwrap()
            .entry(ctx.path().to_string())
            .or_default()
            .0 += 1;
        Ok(s)
    }
}

struct TestAction {
    player: Player,
    wake: bool,
}

impl TestAction {
    fn play(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let s = self.player.step(ctx)?;
        if self.wake && s == NodeStatus::Running {
            ctx.emit_wake_up_signal();
        }
        Ok(s)
    }
}

impl StatefulAction for TestAction {
    fn on_start(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.play(ctx)
    }
    fn on_running(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.play(ctx)
    }
    fn on_halted(&mut self, ctx: &mut TickContext<'_>) {
        self.player
            .counters
            .lock()
            .unwrap()
            .entry(ctx.path().to_string())
            .or_default()
            .1 += 1;
    }
}

struct TestCondition(Player);

impl TreeNode for TestCondition {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.0.step(ctx)
    }
}

fn register_copy<T: PortValue>(f: &mut Factory, id: &str) {
    let ports: &'static [PortSpec] = Box::leak(Box::new([input_port::<T>("in"), output_port::<T>("out")]));
    f.register_sync_action(id, ports, |ctx| {
        let v: T = ctx.get_input("in")?;
        if ctx.port_entry("out").is_some() {
            ctx.set_output("out", v)?;
        }
        Ok(NodeStatus::Success)
    });
}

/// The driver's `registerTestNodes`.
fn factory(counters: &Counters) -> Factory {
    let mut f = Factory::new();
    for (id, wake) in [("TestAction", false), ("WakeAction", true)] {
        let c = counters.clone();
        f.register_node(id, NodeKind::Action, RESULTS, move |_| {
            let player = Player {
                results: Vec::new(),
                next: 0,
                counters: c.clone(),
            };
            Ok(Box::new(Stateful(TestAction { player, wake })))
        });
    }
    let c = counters.clone();
    f.register_node("TestCondition", NodeKind::Condition, RESULTS, move |_| {
        Ok(Box::new(TestCondition(Player {
            results: Vec::new(),
            next: 0,
            counters: c.clone(),
        })))
    });
    register_copy::<i32>(&mut f, "CopyInt");
    register_copy::<u32>(&mut f, "CopyUInt");
    register_copy::<i64>(&mut f, "CopyInt64");
    register_copy::<f64>(&mut f, "CopyDouble");
    register_copy::<bool>(&mut f, "CopyBool");
    register_copy::<String>(&mut f, "CopyString");
    register_copy::<NodeStatus>(&mut f, "CopyStatus");
    f.register_enums(&[("RED", 1), ("GREEN", 2), ("BLUE", 3)]);
    f
}

#[derive(Default)]
struct Recorder {
    step: Arc<Mutex<usize>>,
    out: Arc<Mutex<Vec<Json>>>,
}

impl TreeObserver for Recorder {
    fn on_transition(&mut self, _ts: Duration, _uid: u16, path: &str, prev: NodeStatus, new: NodeStatus) {
        let step = *self.step.lock().unwrap();
        self.out
            .lock()
            .unwrap()
            .push(json!([step, path, prev.as_str(), new.as_str()]));
    }
}

fn entry_json(v: &Value) -> Json {
    match v {
        Value::Empty => json!({"t": "empty"}),
        Value::Bool(b) => json!({"t": "bool", "v": b.to_string()}),
        Value::Int(i) => json!({"t": "int", "v": i.to_string()}),
        Value::Double(d) => json!({"t": "double", "v": d.to_string()}),
        Value::Str(s) => json!({"t": "string", "v": s}),
        Value::Any(a) if a.type_name() == NodeStatus::TYPE_NAME => json!({"t": "status", "v": a.to_text()}),
        Value::Any(a) => json!({"t": "other", "v": a.type_name()}),
    }
}

fn blackboards(t: &Tree) -> Json {
    let bb = t.blackboard();
    let mut out = serde_json::Map::new();
    for s in 0..bb.scope_count() {
        let mut entries = serde_json::Map::new();
        for (k, e) in bb.scope_entries(s) {
            entries.insert(k.to_string(), entry_json(&e.value));
        }
        out.insert(bb.scope(s).path.clone(), Json::Object(entries));
    }
    Json::Object(out)
}

/// Runs one case on bt_runtime; the result has the driver's shape.
fn run(xml: &str, steps: &str, sleep_ms: u64, preset: &[String]) -> Json {
    let counters = Counters::default();
    let mut f = factory(&counters);
    let clock = ManualClock::new();
    f.set_clock(Arc::new(clock.clone()));
    let mut t = match f.create_tree_from_text(xml, None) {
        Ok(t) => t,
        Err(e) => return json!({ "load_error": e.to_string() }),
    };
    for p in preset {
        let (key, rest) = p.split_once('=').expect("key=type:value");
        let (ty, val) = rest.split_once(':').expect("type:value");
        match ty {
            "int" => t.set(key, val.parse::<i32>().expect("int")),
            "double" => t.set(key, val.parse::<f64>().expect("double")),
            "bool" => t.set(key, val == "true"),
            _ => t.set(key, val.to_string()),
        }
    }
    let rec = Recorder::default();
    let (step, transitions) = (rec.step.clone(), rec.out.clone());
    t.add_observer(Box::new(rec));
    let mut results = Vec::new();
    for (i, op) in steps.chars().enumerate() {
        *step.lock().unwrap() = i;
        let r = match op {
            'o' => t.tick_once().map(Some),
            'x' => t.tick_exactly_once().map(Some),
            'w' => (|| {
                // BT.CPP's tickWhileRunning: between RUNNING ticks it sleeps `sleep_ms` unless a
                // wake-up signal is pending; here the manual clock stands for the sleep.
                for _ in 0..100_000 {
                    let s = t.tick_once()?;
                    if s != NodeStatus::Running {
                        return Ok(Some(s));
                    }
                    if !t.take_wake_up() {
                        clock.advance_ms(sleep_ms);
                    }
                }
                Ok(Some(NodeStatus::Running))
            })(),
            'h' => {
                t.halt();
                Ok(None)
            }
            other => panic!("bad step {other}"),
        };
        match r {
            Ok(Some(s)) => results.push(json!({"op": op.to_string(), "status": s.as_str()})),
            Ok(None) => results.push(json!({"op": op.to_string()})),
            Err(e) => {
                results.push(json!({"op": op.to_string(), "error": e.to_string()}));
                break;
            }
        }
    }
    let counters: serde_json::Map<String, Json> = counters
        .lock()
        .unwrap()
        .iter()
        .map(|(k, (a, b))| (k.clone(), json!([a, b])))
        .collect();
    let transitions = transitions.lock().unwrap().clone();
    json!({
        "steps": results,
        "transitions": transitions,
        "blackboards": blackboards(&t),
        "counters": counters,
    })
}

/// Same value: equal JSON, doubles compared as numbers, `other` values by kind only, and error
/// messages not compared.
fn same_entry(a: &Json, b: &Json) -> bool {
    if a["t"] != b["t"] {
        return false;
    }
    match a["t"].as_str() {
        Some("double") => {
            let p = |j: &Json| j["v"].as_str().and_then(|s| s.parse::<f64>().ok());
            match (p(a), p(b)) {
                (Some(x), Some(y)) => x == y || (x.is_nan() && y.is_nan()),
                _ => false,
            }
        }
        Some("other") => true,
        _ => a["v"] == b["v"],
    }
}

/// Deliberate differences, each with its reason; the case must still differ exactly so.
const DELIBERATE: &[(&str, &str)] = &[
    (
        "subtree_at_key_port",
        "a SubTree port remapped to `{@key}` reaches the root's `key`, as BT.CPP documents; BT.CPP \
         4.10 creates a parent-scope entry literally named `@key` (crate docs, differences)",
    ),
    (
        "port_status_from_string_entry",
        "SetBlackboard of a status name into a BT::NodeStatus entry stores the status; BT.CPP 4.10 \
         throws a type mismatch between its parsed value and the entry (its parsed Any keeps the \
         type BT::Any)",
    ),
];

/// bt_runtime refuses at load, with a located error, a tree that BT.CPP loads and then fails on
/// its first tick (a required port left out, a literal its type cannot read): both refuse the
/// tree, bt_runtime earlier.
fn refused_earlier(expected: &Json, got: &Json) -> bool {
    got.get("load_error").is_some()
        && expected["steps"]
            .as_array()
            .and_then(|s| s.first())
            .is_some_and(|s| s.get("error").is_some())
}

fn compare(expected: &Json, got: &Json, timed: bool) -> Vec<String> {
    let mut diffs = Vec::new();
    if refused_earlier(expected, got) {
        return diffs;
    }
    match (expected.get("load_error"), got.get("load_error")) {
        (Some(_), Some(_)) => return diffs,
        (Some(e), None) => {
            diffs.push(format!("BT.CPP refuses to load ({e}); bt_runtime loads it"));
            return diffs;
        }
        (None, Some(g)) => {
            diffs.push(format!("bt_runtime refuses to load: {g}"));
            return diffs;
        }
        (None, None) => {}
    }
    let norm_steps = |j: &Json| -> Vec<Json> {
        j["steps"]
            .as_array()
            .cloned()
            .unwrap_or_default()
            .into_iter()
            .map(|mut s| {
                if s.get("error").is_some() {
                    s["error"] = json!("<error>");
                }
                s
            })
            .collect()
    };
    let (es, gs) = (norm_steps(expected), norm_steps(got));
    if es != gs {
        diffs.push(format!(
            "steps: BT.CPP {} / bt_runtime {}",
            Json::Array(es),
            Json::Array(gs)
        ));
        if let Some(e) = got["steps"]
            .as_array()
            .and_then(|s| s.last())
            .and_then(|s| s.get("error"))
        {
            diffs.push(format!("bt_runtime error: {e}"));
        }
        if let Some(e) = expected["steps"]
            .as_array()
            .and_then(|s| s.last())
            .and_then(|s| s.get("error"))
        {
            diffs.push(format!("BT.CPP error: {e}"));
        }
    }
    if expected["transitions"] != got["transitions"] {
        let (e, g) = (
            expected["transitions"].as_array().cloned().unwrap_or_default(),
            got["transitions"].as_array().cloned().unwrap_or_default(),
        );
        let first = e
            .iter()
            .zip(g.iter())
            .position(|(a, b)| a != b)
            .unwrap_or(e.len().min(g.len()));
        diffs.push(format!(
            "transitions differ from #{first}: BT.CPP {} / bt_runtime {} (BT.CPP {} in all, bt_runtime {})",
            Json::Array(e[first..(first + 6).min(e.len())].to_vec()),
            Json::Array(g[first..(first + 6).min(g.len())].to_vec()),
            e.len(),
            g.len()
        ));
    }
    let (eb, gb) = (
        expected["blackboards"].as_object().cloned().unwrap_or_default(),
        got["blackboards"].as_object().cloned().unwrap_or_default(),
    );
    let scopes: std::collections::BTreeSet<&String> = eb.keys().chain(gb.keys()).collect();
    for s in scopes {
        let (e, g) = (
            eb.get(s).and_then(Json::as_object).cloned().unwrap_or_default(),
            gb.get(s).and_then(Json::as_object).cloned().unwrap_or_default(),
        );
        if !eb.contains_key(s) || !gb.contains_key(s) {
            diffs.push(format!(
                "blackboard scope `{s}`: BT.CPP {} / bt_runtime {}",
                eb.contains_key(s),
                gb.contains_key(s)
            ));
            continue;
        }
        let keys: std::collections::BTreeSet<&String> = e.keys().chain(g.keys()).collect();
        for k in keys {
            let (ev, gv) = (e.get(k), g.get(k));
            let same = match (ev, gv) {
                (Some(a), Some(b)) => same_entry(a, b),
                _ => false,
            };
            if !same {
                diffs.push(format!(
                    "blackboard `{s}` `{k}`: BT.CPP {} / bt_runtime {}",
                    ev.map_or("absent".into(), Json::to_string),
                    gv.map_or("absent".into(), Json::to_string)
                ));
            }
        }
    }
    // With real timers (`w` steps), how many RUNNING ticks BT.CPP makes before a timer fires
    // depends on its sleeps: tick counts are not compared there, halts are.
    let counters = |j: &Json| -> Json {
        if !timed {
            return j["counters"].clone();
        }
        let m = j["counters"].as_object().cloned().unwrap_or_default();
        Json::Object(m.into_iter().map(|(k, v)| (k, v[1].clone())).collect())
    };
    if counters(expected) != counters(got) {
        diffs.push(format!(
            "counters [ticks, halts]: BT.CPP {} / bt_runtime {}",
            expected["counters"], got["counters"]
        ));
    }
    diffs
}

fn cases_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/differential")
}

#[test]
fn bt_runtime_answers_as_behaviortree_cpp_4_10() {
    let filter = std::env::var("DIFF_FILTER").unwrap_or_default();
    let verbose = std::env::var("DIFF_VERBOSE").is_ok();
    let mut names: Vec<PathBuf> = std::fs::read_dir(cases_dir())
        .expect("tests/differential exists")
        .map(|e| e.expect("dir entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    names.sort();
    let mut failed = Vec::new();
    let mut ran = 0;
    for json_path in &names {
        let name = json_path.file_stem().unwrap().to_string_lossy().to_string();
        if !name.contains(&filter) {
            continue;
        }
        ran += 1;
        let doc: Json = serde_json::from_str(&std::fs::read_to_string(json_path).unwrap())
            .unwrap_or_else(|e| panic!("{name}.json: {e}"));
        let xml = std::fs::read_to_string(json_path.with_extension("xml")).unwrap();
        let preset: Vec<String> = doc["preset"]
            .as_array()
            .map(|a| a.iter().filter_map(|v| v.as_str().map(str::to_string)).collect())
            .unwrap_or_default();
        let got = run(
            &xml,
            doc["steps"].as_str().expect("steps"),
            doc["sleep_ms"].as_u64().unwrap_or(0),
            &preset,
        );
        let steps = doc["steps"].as_str().expect("steps");
        let diffs = compare(&doc["expected"], &got, steps.contains('w'));
        let deliberate = DELIBERATE.iter().any(|(n, _)| *n == name);
        if deliberate {
            assert!(
                !diffs.is_empty(),
                "{name} is listed as a deliberate difference but agrees"
            );
            continue;
        }
        if !diffs.is_empty() {
            if verbose {
                eprintln!("--- {name}\n  {}", diffs.join("\n  "));
            }
            failed.push((name, diffs));
        }
    }
    if filter.is_empty() {
        assert!(ran >= 150, "only {ran} differential cases");
    }
    let summary: Vec<String> = failed
        .iter()
        .map(|(n, d)| format!("{n}: {}", d.first().map_or("", String::as_str)))
        .collect();
    assert!(
        failed.is_empty(),
        "{} of {ran} cases differ from BT.CPP 4.10:\n{}",
        failed.len(),
        summary.join("\n")
    );
    println!("{ran} differential cases agree with BT.CPP 4.10");
}
