//! Runs the conformance suite: every `tests/conformance/*.yaml` case is a BT.CPP 4 tree plus the
//! expected root status, node statuses, tick/halt counters and blackboard after each tick.

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

mod common;

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

use bt_runtime::{Factory, ManualClock, NodeStatus};
use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Case {
    /// What BT.CPP behaviour this pins down.
    description: String,
    /// Halting rule(s) of the crate docs covered (H1..H7), if any.
    #[serde(default)]
    rules: Vec<String>,
    /// The XML.
    tree: String,
    /// Registered script enums.
    #[serde(default)]
    enums: BTreeMap<String, i64>,
    /// Steps, one tick each.
    ticks: Vec<Step>,
}

#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct Step {
    /// Advance the manual clock before the tick.
    #[serde(default)]
    advance_ms: u64,
    /// Write root blackboard entries before the tick.
    #[serde(default)]
    set: BTreeMap<String, serde_yaml_ng::Value>,
    /// Halt the tree instead of ticking.
    #[serde(default)]
    halt: bool,
    /// Expected root status returned by the tick.
    root: Option<String>,
    /// Expected tick error (substring).
    error: Option<String>,
    /// Expected statuses of named nodes after the tick.
    #[serde(default)]
    status: BTreeMap<String, String>,
    /// Expected cumulative tick counts of test nodes.
    #[serde(default)]
    ticked: BTreeMap<String, u32>,
    /// Expected cumulative halt counts of test actions.
    #[serde(default)]
    halted: BTreeMap<String, u32>,
    /// Expected root blackboard entries (as text) after the tick.
    #[serde(default)]
    blackboard: BTreeMap<String, String>,
    /// Root blackboard keys that must be absent.
    #[serde(default)]
    absent: Vec<String>,
}

fn run_case(path: &Path) -> Result<(), String> {
    let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    let case: Case = serde_yaml_ng::from_str(&text).map_err(|e| format!("bad case file: {e}"))?;
    let _ = (&case.description, &case.rules);
    let shared = common::Shared::default();
    let mut f = Factory::new();
    common::register(&mut f, &shared);
    for (k, v) in &case.enums {
        f.register_enum(k, *v);
    }
    let clock = ManualClock::new();
    f.set_clock(Arc::new(clock.clone()));
    let mut tree = f
        .create_tree_from_text(&case.tree, None)
        .map_err(|e| format!("load failed:\n{e}"))?;
    for (i, step) in case.ticks.iter().enumerate() {
        let at = format!("tick {}", i + 1);
        clock.advance_ms(step.advance_ms);
        for (k, v) in &step.set {
            match v {
                serde_yaml_ng::Value::Bool(b) => tree.set(k, *b),
                serde_yaml_ng::Value::Number(n) if n.is_i64() => tree.set(k, n.as_i64().unwrap_or_default()),
                serde_yaml_ng::Value::Number(n) => tree.set(k, n.as_f64().unwrap_or_default()),
                serde_yaml_ng::Value::String(s) => tree.set(k, s.clone()),
                other => return Err(format!("{at}: unsupported set value {other:?}")),
            }
        }
        if step.halt {
            tree.halt();
        } else {
            match (tree.tick_once(), &step.error) {
                (Ok(s), None) => {
                    if let Some(want) = &step.root {
                        if s.as_str() != want {
                            return Err(format!("{at}: root returned {s}, expected {want}"));
                        }
                    }
                }
                (Ok(s), Some(e)) => return Err(format!("{at}: expected error `{e}`, got {s}")),
                (Err(err), Some(e)) => {
                    if !err.to_string().contains(e.as_str()) {
                        return Err(format!("{at}: error `{err}` does not contain `{e}`"));
                    }
                }
                (Err(err), None) => return Err(format!("{at}: unexpected error {err}")),
            }
        }
        for (name, want) in &step.status {
            let got = tree
                .find(name)
                .map(|n| n.status)
                .ok_or_else(|| format!("{at}: no node named `{name}`"))?;
            if got.as_str() != want {
                return Err(format!("{at}: `{name}` is {got}, expected {want}"));
            }
        }
        let counters = shared.lock().unwrap().clone();
        for (name, want) in &step.ticked {
            let got = counters.get(name).map_or(0, |c| c.ticks);
            if got != *want {
                return Err(format!("{at}: `{name}` ticked {got} times, expected {want}"));
            }
        }
        for (name, want) in &step.halted {
            let got = counters.get(name).map_or(0, |c| c.halts);
            if got != *want {
                return Err(format!("{at}: `{name}` halted {got} times, expected {want}"));
            }
        }
        let bb: BTreeMap<String, String> = tree.blackboard().text_entries(0).into_iter().collect();
        for (k, want) in &step.blackboard {
            match bb.get(k) {
                Some(v) if v == want => {}
                other => return Err(format!("{at}: blackboard `{k}` is {other:?}, expected {want:?}")),
            }
        }
        for k in &step.absent {
            if bb.contains_key(k) {
                return Err(format!("{at}: blackboard `{k}` should be absent, is {:?}", bb[k]));
            }
        }
    }
    let _ = NodeStatus::Idle;
    Ok(())
}

#[test]
fn conformance_suite() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/conformance");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .collect();
    files.sort();
    assert!(files.len() >= 40, "only {} cases", files.len());
    let mut failures = Vec::new();
    for f in &files {
        if let Err(e) = run_case(f) {
            failures.push(format!("{}: {e}", f.file_name().unwrap().to_string_lossy()));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        files.len(),
        failures.join("\n")
    );
}
