//! Closed-loop runs of the paper scenarios with the NMPC alone, printing outcome and solve-time
//! figures (median / p95 / max ms per control step). Run in release:
//! `cargo run --release -p nmpc_controller --example solve_times [-- rti|converged [sim1:20 corridor:35 ...]]`
//! (default: sim1:10 sim1:20 corridor:20 corridor:35).
//! Knobs for experiments (environment): `NMPC_SLOTS`, `NMPC_QPTOL`, `NMPC_SQPTOL` override
//! `obstacle_slots_per_stage`, `qp_tolerance`, `sqp_tolerance`; `NMPC_CURV=0|1` sets `obstacle_curvature`; `NMPC_TRACE=1` prints every step.

use mecanum_base::MecanumGeometry;
use nmpc_controller::{plant_step, stage_cost, state_error, Nmpc, NmpcSettings, Obstacles, SqpMode, StepStatus};
use params::scenario::Scenario;
use std::path::Path;
use std::time::Instant;

struct Outcome {
    reached: bool,
    stalled: bool,
    steps: usize,
    final_pos_err: f64,
    final_yaw_err: f64,
    min_clearance: f64,
    max_u: f64,
    cost: f64,
    solve_ms: Vec<f64>,
    fallbacks: usize,
    not_converged: usize,
    sqp_its: usize,
    qp_its: u64,
    final_state: [f64; 3],
    rebuilds: usize,
}

fn run(scenario: &Scenario, horizon: usize, mode: SqpMode) -> Outcome {
    let g = MecanumGeometry::new(scenario.robot.r, scenario.robot.lx, scenario.robot.ly).expect("geometry");
    let mut s = NmpcSettings::from_scenario(scenario);
    s.horizon = horizon;
    s.mode = mode;
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<f64>().ok());
    if let Some(v) = env("NMPC_SLOTS") {
        s.obstacle_slots_per_stage = v as usize;
    }
    if let Some(v) = env("NMPC_QPTOL") {
        s.qp_tolerance = v;
    }
    if let Some(v) = env("NMPC_SQPTOL") {
        s.sqp_tolerance = v;
    }
    if let Some(v) = env("NMPC_CURV") {
        s.obstacle_curvature = v != 0.0;
    }
    let mut nmpc = Nmpc::new(s.clone(), g).expect("settings");
    let obstacles = Obstacles::from_scenario(scenario);
    let mut x = scenario.start;
    let goal = scenario.goal;
    let max_steps = (scenario.max_time / s.dt_s).round() as usize;
    let mut o = Outcome {
        reached: false,
        stalled: false,
        steps: 0,
        final_pos_err: 0.0,
        final_yaw_err: 0.0,
        min_clearance: f64::INFINITY,
        max_u: 0.0,
        cost: 0.0,
        solve_ms: Vec::new(),
        fallbacks: 0,
        not_converged: 0,
        sqp_its: 0,
        qp_its: 0,
        final_state: [0.0; 3],
        rebuilds: 0,
    };
    let stall_window = (5.0 / s.dt_s).round() as usize;
    let mut best_hist: Vec<f64> = Vec::new();
    let clearance = |x: &[f64; 3]| {
        obstacles
            .circles
            .iter()
            .map(|c| (x[0] - c.x_m).hypot(x[1] - c.y_m) - c.radius_m - s.robot_radius_m)
            .fold(f64::INFINITY, f64::min)
    };
    o.min_clearance = clearance(&x);
    for _ in 0..max_steps {
        let e = state_error(&x, &goal);
        let pos = e[0].hypot(e[1]);
        if pos <= scenario.tolerance.xy && e[2].abs() <= scenario.tolerance.yaw {
            o.reached = true;
            break;
        }
        let best = best_hist.last().copied().unwrap_or(f64::INFINITY).min(pos);
        best_hist.push(best);
        if best_hist.len() > stall_window && best_hist[best_hist.len() - 1 - stall_window] - best < 0.01 {
            o.stalled = true;
            break;
        }
        let t = Instant::now();
        let r = nmpc.step(x, goal, &obstacles);
        o.solve_ms.push(t.elapsed().as_secs_f64() * 1e3);
        o.sqp_its += r.sqp_iterations;
        o.qp_its += u64::from(r.qp_iterations);
        if std::env::var("NMPC_TRACE").is_ok() {
            eprintln!(
                "step {} sqp {} qp {} norm {:.2e} x {:.3?}",
                o.steps, r.sqp_iterations, r.qp_iterations, r.step_norm, x
            );
        }
        match r.status {
            StepStatus::Fallback(e) => {
                o.fallbacks += 1;
                if o.fallbacks < 5 {
                    eprintln!("fallback at step {}: {e}", o.steps);
                }
            }
            StepStatus::NotConverged => o.not_converged += 1,
            StepStatus::Solved => {}
        }
        o.cost += stage_cost(&s, &x, &goal, &r.command_rad_s);
        o.max_u = r.command_rad_s.iter().fold(o.max_u, |m, v| m.max(v.abs()));
        x = plant_step(&g, s.integrator, s.dt_s, &x, &r.command_rad_s);
        o.min_clearance = o.min_clearance.min(clearance(&x));
        o.steps += 1;
    }
    o.final_state = x;
    o.rebuilds = nmpc.qp_rebuilds();
    let e = state_error(&x, &goal);
    o.final_pos_err = e[0].hypot(e[1]);
    o.final_yaw_err = e[2];
    o
}

fn pct(v: &[f64], p: f64) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    if s.is_empty() {
        return f64::NAN;
    }
    s[((s.len() - 1) as f64 * p).round() as usize]
}

fn main() {
    let mode = match std::env::args().nth(1).as_deref() {
        Some("rti") => SqpMode::RealTimeIteration,
        _ => SqpMode::Converged,
    };
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios");
    let sim1 = Scenario::load(&dir.join("paper_sim1.yaml")).expect("sim1");
    let corridor = Scenario::load(&dir.join("paper_corridor.yaml")).expect("corridor");
    let mut cases: Vec<(String, usize)> = std::env::args()
        .skip(2)
        .filter_map(|a| {
            let (name, n) = a.split_once(':')?;
            Some((name.to_string(), n.parse().ok()?))
        })
        .collect();
    if cases.is_empty() {
        cases = vec![
            ("sim1".into(), 10),
            ("sim1".into(), 20),
            ("corridor".into(), 20),
            ("corridor".into(), 35),
        ];
    }
    println!("mode {mode:?}");
    println!("(final states printed after the table)");
    let mut finals = Vec::new();
    println!("scenario        N  reached stalled steps  pos_err  yaw_err  min_clear  max|u|   cost      sqp/step ipm/qp fb nc rb  median_ms p95_ms max_ms");
    for (name, n) in &cases {
        let (name, n) = (name.as_str(), *n);
        let sc = if name == "sim1" { &sim1 } else { &corridor };
        let o = run(sc, n, mode);
        println!(
            "{name:<14} {n:>2}  {:<7} {:<7} {:>5}  {:>7.4}  {:>7.4}  {:>9.6}  {:>6.4}  {:>9.1}  {:>6.2}  {:>6.2} {:>2} {:>2} {:>2}  {:>9.3} {:>6.3} {:>6.3}",
            o.reached,
            o.stalled,
            o.steps,
            o.final_pos_err,
            o.final_yaw_err,
            o.min_clearance,
            o.max_u,
            o.cost,
            o.sqp_its as f64 / o.steps.max(1) as f64,
            o.qp_its as f64 / o.sqp_its.max(1) as f64,
            o.fallbacks,
            o.not_converged,
            o.rebuilds,
            pct(&o.solve_ms, 0.5),
            pct(&o.solve_ms, 0.95),
            pct(&o.solve_ms, 1.0),
        );
        finals.push(format!("{name} N={n}: final state {:.3?}", o.final_state));
    }
    for f in finals {
        println!("{f}");
    }
}
