//! Tests of `omninav sim` through the binary: the JSON report's keys and the paper's promises
//! (sim1 reached within limits, the corridor stalls honestly), exit codes, named field errors.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("omninav-sim-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).expect("scratch dir");
    d
}

fn sim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_omninav"))
        .arg("sim")
        .args(args)
        .current_dir(root())
        .output()
        .expect("runs omninav")
}

fn read_json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).expect("json written")).expect("valid json")
}

const SUMMARY_KEYS: [&str; 10] = [
    "reached",
    "stalled",
    "steps",
    "time_to_goal_s",
    "final_position_error_m",
    "final_yaw_error_rad",
    "min_clearance_m",
    "max_abs_wheel_speed_rad_s",
    "solve_ms",
    "closed_loop_cost",
];

#[test]
fn sim1_reaches_goal_within_limits_and_reports_exact_keys() {
    let dir = scratch("sim1");
    let json = dir.join("sim1.json");
    let svg = dir.join("sim1.svg");
    let out = sim(&[
        "--scenario",
        "scenarios/paper_sim1.yaml",
        "--horizon",
        "10",
        "--json",
        json.to_str().expect("utf8"),
        "--plot",
        svg.to_str().expect("utf8"),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("reached") && stdout.contains("true"), "{stdout}");

    let doc = read_json(&json);
    let top: Vec<&str> = doc.as_object().expect("object").keys().map(String::as_str).collect();
    assert_eq!(top.len(), 2, "{top:?}");
    let s = doc["summary"].as_object().expect("summary object");
    let mut keys: Vec<&str> = s.keys().map(String::as_str).collect();
    keys.sort_unstable();
    let mut want = SUMMARY_KEYS.to_vec();
    want.sort_unstable();
    assert_eq!(keys, want);
    let mut solve_keys: Vec<&str> = s["solve_ms"]
        .as_object()
        .expect("solve_ms")
        .keys()
        .map(String::as_str)
        .collect();
    solve_keys.sort_unstable();
    assert_eq!(solve_keys, ["max", "median", "p95"]);

    assert_eq!(s["reached"], Value::Bool(true));
    assert_eq!(s["stalled"], Value::Bool(false));
    let pos = s["final_position_error_m"].as_f64().expect("number");
    let yaw = s["final_yaw_error_rad"].as_f64().expect("number");
    assert!(
        pos <= 0.05 && yaw <= 0.05,
        "tolerance of the scenario: {pos} m, {yaw} rad"
    );
    assert!(s["min_clearance_m"].as_f64().expect("number") >= -1e-6);
    assert!(s["max_abs_wheel_speed_rad_s"].as_f64().expect("number") <= 4.0 + 1e-6);
    assert!(s["closed_loop_cost"].as_f64().expect("number") > 0.0);

    let steps = doc["steps"].as_array().expect("steps array");
    let n = s["steps"].as_u64().expect("count") as usize;
    assert_eq!(steps.len(), n);
    let t_goal = s["time_to_goal_s"].as_f64().expect("reached, so a number");
    assert!((t_goal - 0.2 * n as f64).abs() < 1e-9);
    let first = &steps[0];
    let state: Vec<f64> = first["state"]
        .as_array()
        .expect("state")
        .iter()
        .filter_map(Value::as_f64)
        .collect();
    assert_eq!(state, [0.23, -1.37, 0.0], "the first state is the scenario's start");
    assert_eq!(first["t"].as_f64(), Some(0.0));
    for st in steps {
        let u = st["u"].as_array().expect("u");
        assert_eq!(u.len(), 4);
        assert!(u.iter().all(|w| w.as_f64().expect("number").abs() <= 4.0 + 1e-6));
        assert!(st["solve_ms"].as_f64().expect("number") >= 0.0);
    }
    // The largest |u| in the steps is the summary's.
    let max_u = steps
        .iter()
        .flat_map(|st| st["u"].as_array().expect("u").iter().filter_map(Value::as_f64))
        .fold(0.0_f64, |m, w| m.max(w.abs()));
    assert_eq!(Some(max_u), s["max_abs_wheel_speed_rad_s"].as_f64());

    let svg_text = std::fs::read_to_string(&svg).expect("svg written");
    assert!(
        svg_text.starts_with("<svg") && svg_text.contains("trajectory"),
        "an SVG with the trajectory panel"
    );
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn corridor_stalls_at_the_inner_corner_and_exits_1() {
    let dir = scratch("corridor");
    let json = dir.join("corridor.json");
    let out = sim(&[
        "--scenario",
        "scenarios/paper_corridor.yaml",
        "--horizon",
        "20",
        "--json",
        json.to_str().expect("utf8"),
    ]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s = &read_json(&json)["summary"];
    assert_eq!(s["reached"], Value::Bool(false));
    assert_eq!(s["stalled"], Value::Bool(true));
    assert_eq!(s["time_to_goal_s"], Value::Null);
    assert!(s["min_clearance_m"].as_f64().expect("number") >= -1e-6);
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn out_of_time_is_exit_1_not_reached_not_stalled() {
    let dir = scratch("short");
    let json = dir.join("short.json");
    let out = sim(&[
        "--scenario",
        "scenarios/paper_sim1.yaml",
        "--horizon",
        "10",
        "--max-time",
        "1",
        "--json",
        json.to_str().expect("utf8"),
    ]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s = &read_json(&json)["summary"];
    assert_eq!(s["reached"], Value::Bool(false));
    assert_eq!(s["stalled"], Value::Bool(false));
    assert_eq!(s["steps"].as_u64(), Some(5));
    assert_eq!(s["time_to_goal_s"], Value::Null);
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn scenario_missing_a_field_exits_2_naming_it() {
    let dir = scratch("bad");
    let text = std::fs::read_to_string(root().join("scenarios/paper_sim1.yaml")).expect("read");
    for (field, edited) in [
        (
            "goal",
            text.lines()
                .filter(|l| !l.starts_with("goal:"))
                .collect::<Vec<_>>()
                .join("\n"),
        ),
        (
            "radius",
            text.lines()
                .filter(|l| !l.trim_start().starts_with("radius:"))
                .collect::<Vec<_>>()
                .join("\n"),
        ),
        ("controller.dt", text.replace("dt: 0.2", "dt: 0.0")),
        // The goal inside the obstacle can never be reached: a bad scenario, not a stall.
        ("goal", text.replace("goal: [2.52, 0.79, 0.0]", "goal: [1.0, 0.5, 0.0]")),
    ] {
        let path = dir.join(format!("{field}-{}.yaml", edited.len()));
        std::fs::write(&path, edited).expect("write");
        let out = sim(&["--scenario", path.to_str().expect("utf8")]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{field}: {stderr}");
        assert!(stderr.contains(field), "the error names `{field}`: {stderr}");
        assert!(out.stdout.is_empty(), "no summary for a bad scenario");
    }
    let out = sim(&["--scenario", "scenarios/no_such_file.yaml"]);
    assert_eq!(out.status.code(), Some(2));
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn bad_arguments_exit_2_naming_the_flag() {
    for (flag, value) in [("--horizon", "0"), ("--max-time", "-1"), ("--max-time", "nan")] {
        let arg = format!("{flag}={value}");
        let out = sim(&["--scenario", "scenarios/paper_sim1.yaml", &arg]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{flag}: {stderr}");
        assert!(stderr.contains(flag), "{stderr}");
    }
}
