//! `omninav sim`: the NMPC in closed loop on a scenario, offline (no ROS).
//!
//! The plant is the controller's own prediction model ([`nmpc_controller::plant_step`],
//! forward Euler, the scenario's `dt`), started at the scenario's `start`. Every control step:
//! stop if the goal tolerance is met (reached) or if the run is stalled (see
//! [`sim_report::StallDetector`]: the best "distance to goal + |yaw error|" has not dropped by
//! 1 cm over the last 5 s), or when `max_time` of simulated time is used up; otherwise solve
//! (timed), apply the first wheel-speed command, add its stage cost, integrate. The controller
//! runs in its default mode, converged SQP (`SqpMode::Converged`), with every circle of the
//! scenario (`obstacles` and `wall_circles`) as known obstacles. With `--route` it plans the
//! global route around them first (`nmpc_controller::route`, as `compute_path_to_pose` with
//! planner_id "route") and tracks it at the wheel limit (`Nmpc::step_tracking` with
//! `PathReference::horizon`, as ReachPose along a path); the closed-loop cost stays the goal's.
//!
//! Exit code: 0 when the goal was reached, 1 when it was not (stalled or out of time), 2 on an
//! error (bad scenario or argument: the message names the field; a start or goal whose footprint
//! overlaps a circle is a bad scenario too).

use super::plot;
use super::sim_report::{self, Report, SolveStats, StallDetector, StepRecord, Summary};
use anyhow::Context;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use mecanum_base::MecanumGeometry;
use nmpc_controller::{
    plant_step, point_segment_distance, stage_cost, HorizonReference, Nmpc, NmpcSettings, Obstacles, PathReference,
    SolveError, StepStatus,
};
use params::scenario::Scenario;
use std::collections::BTreeMap;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `omninav sim`.
#[derive(clap::Args, Debug)]
pub struct SimArgs {
    /// Scenario file (the schema of `scenarios/README.md`).
    #[arg(long)]
    pub scenario: PathBuf,
    /// Prediction horizon N (steps), instead of the scenario's `controller.N`.
    #[arg(long)]
    pub horizon: Option<usize>,
    /// Write `{"summary": {...}, "steps": [...]}` to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Draw the trajectory, velocities and wheel speeds to this SVG file.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Simulated time allowed (s), instead of the scenario's `max_time`.
    #[arg(long)]
    pub max_time: Option<f64>,
    /// Follow the global route (planned around the circles) instead of driving to the goal directly.
    #[arg(long)]
    pub route: bool,
}

/// The outcome of one closed-loop run.
pub struct RunResult {
    /// The summary (the `--json` keys).
    pub summary: Summary,
    /// Every control step.
    pub steps: Vec<StepRecord>,
    /// The state after the last step.
    pub final_state: [f64; 3],
    /// Steps whose solve did not succeed, by status (the command applied was the controller's
    /// safe fallback).
    pub failed_steps: BTreeMap<String, usize>,
}

/// Runs the subcommand; returns the process exit code (0 reached, 1 not reached).
pub fn run(args: SimArgs) -> anyhow::Result<u8> {
    let mut scenario = Scenario::load(&args.scenario)?;
    if let Some(n) = args.horizon {
        anyhow::ensure!(n >= 1, "--horizon: must be >= 1 (got {n})");
        scenario.controller.n = n;
    }
    if let Some(t) = args.max_time {
        anyhow::ensure!(t.is_finite() && t > 0.0, "--max-time: must be finite and > 0 (got {t})");
        scenario.max_time = t;
    }
    check_poses_clear(&scenario).map_err(|msg| anyhow::anyhow!("{}: {msg}", args.scenario.display()))?;
    let geometry = MecanumGeometry::new(scenario.robot.r, scenario.robot.lx, scenario.robot.ly)
        .with_context(|| format!("{}: robot", args.scenario.display()))?;
    let settings = NmpcSettings::from_scenario(&scenario);

    let max_steps = (scenario.max_time / scenario.controller.dt + 1e-9).floor() as u64;
    let bar = if std::io::stderr().is_terminal() {
        ProgressBar::with_draw_target(Some(max_steps), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} steps {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    bar.set_prefix(format!("{} N={}", scenario.name, scenario.controller.n));

    let route = if args.route {
        let rs = nmpc_controller::route::RouteSettings {
            robot_radius_m: scenario.robot.radius,
            ..Default::default()
        };
        let start = [scenario.start[0], scenario.start[1]];
        let goal = [scenario.goal[0], scenario.goal[1]];
        let r = nmpc_controller::route::plan_route(start, goal, &scenario.all_circles(), &rs)
            .with_context(|| format!("{}: --route", args.scenario.display()))?;
        Some(PathReference::from_waypoints(
            &r.waypoints,
            scenario.start[2],
            scenario.goal[2],
        )?)
    } else {
        None
    };
    let result = simulate(&scenario, geometry, settings, route.as_ref(), &bar)?;
    bar.finish_and_clear();

    let summary = &result.summary;
    let failed: Vec<(String, usize)> = result.failed_steps.iter().map(|(k, v)| (k.clone(), *v)).collect();
    print!(
        "{}",
        sim_report::table(&scenario.name, scenario.controller.n, summary, &failed)
    );

    if let Some(path) = &args.json {
        let report = Report {
            summary,
            steps: &result.steps,
        };
        let text = serde_json::to_string_pretty(&report).context("serialising the report")?;
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))?;
    }
    if let Some(path) = &args.plot {
        let outcome = match (summary.reached, summary.stalled, summary.time_to_goal_s) {
            (true, _, Some(t)) => format!("reached in {t:.1} s"),
            (false, true, _) => format!("stalled, stopped at t = {:.1} s", steps_time(&result, &scenario)),
            _ => format!("not reached in {:.1} s", steps_time(&result, &scenario)),
        };
        plot::write_svg(
            path,
            &plot::PlotInput {
                scenario: &scenario,
                horizon: scenario.controller.n,
                steps: &result.steps,
                final_state: result.final_state,
                geometry,
                outcome,
            },
        )?;
    }
    Ok(if summary.reached { 0 } else { 1 })
}

/// A start or goal pose whose footprint overlaps a circle is a bad scenario (the goal can never
/// be reached, the start is already a collision): the message names the field and the circle.
fn check_poses_clear(s: &Scenario) -> Result<(), String> {
    for (field, pose) in [("start", s.start), ("goal", s.goal)] {
        let named = s
            .obstacles
            .iter()
            .enumerate()
            .map(|(i, c)| (format!("obstacles[{i}]"), c))
            .chain(
                s.wall_circles
                    .iter()
                    .enumerate()
                    .map(|(i, c)| (format!("wall_circles[{i}]"), c)),
            );
        for (name, c) in named {
            let gap = (pose[0] - c[0]).hypot(pose[1] - c[1]) - s.robot.radius - c[2];
            if gap < 0.0 {
                return Err(format!(
                    "field `{field}`: the robot's footprint (robot.radius = {}) overlaps {name} by {:.3} m",
                    s.robot.radius, -gap
                ));
            }
        }
    }
    Ok(())
}

fn steps_time(result: &RunResult, scenario: &Scenario) -> f64 {
    result.steps.len() as f64 * scenario.controller.dt
}

/// The closed loop: the NMPC against the plant from `start` until reached, stalled or
/// `max_time`, to the goal directly or along `route`. `bar` shows progress (pass
/// `ProgressBar::hidden()` for none).
pub fn simulate(
    scenario: &Scenario,
    geometry: MecanumGeometry,
    settings: NmpcSettings,
    route: Option<&PathReference>,
    bar: &ProgressBar,
) -> anyhow::Result<RunResult> {
    let dt = settings.dt_s;
    let integrator = settings.integrator;
    let obstacles = Obstacles::from_scenario(scenario);
    let circles = scenario.all_circles();
    let goal = scenario.goal;
    let mut nmpc = Nmpc::new(settings.clone(), geometry).context("controller settings")?;

    let max_steps = (scenario.max_time / dt + 1e-9).floor() as usize;
    let mut state = scenario.start;
    let mut steps: Vec<StepRecord> = Vec::with_capacity(max_steps.min(100_000));
    let mut failed_steps = BTreeMap::new();
    let mut stall = StallDetector::new(dt);
    let mut min_clearance = sim_report::clearance(&state, scenario.robot.radius, &circles);
    let mut cost = 0.0;
    let mut max_abs_u = 0.0_f64;
    let (mut reached, mut stalled) = (false, false);
    let (mut progress_m, mut reference) = (0.0, HorizonReference::default());

    loop {
        let (pos_err, yaw_err) = sim_report::goal_error(&state, &goal);
        if pos_err <= scenario.tolerance.xy && yaw_err.abs() <= scenario.tolerance.yaw {
            reached = true;
            break;
        }
        if stall.update(pos_err, yaw_err) {
            stalled = true;
            break;
        }
        if steps.len() >= max_steps {
            break;
        }
        let t0 = Instant::now();
        let out = match route {
            Some(path) => {
                progress_m = path.project([state[0], state[1]], progress_m, 1.0);
                path.horizon(progress_m, &settings, &geometry, 1.0, &mut reference)?;
                nmpc.step_tracking(state, &reference.states, &reference.inputs, &obstacles)
            }
            None => nmpc.step(state, goal, &obstacles),
        };
        let solve_ms = t0.elapsed().as_secs_f64() * 1e3;
        match &out.status {
            StepStatus::Solved => {}
            StepStatus::NotConverged => *failed_steps.entry("not converged".to_string()).or_insert(0) += 1,
            StepStatus::Fallback(e @ (SolveError::InvalidInput(_) | SolveError::GoalInObstacle { .. })) => {
                anyhow::bail!(
                    "the controller rejected the scenario at t = {:.2} s: {e}",
                    steps.len() as f64 * dt
                )
            }
            StepStatus::Fallback(e) => *failed_steps.entry(format!("fallback ({e})")).or_insert(0) += 1,
        }
        let u = out.command_rad_s;
        anyhow::ensure!(
            u.iter().all(|w| w.is_finite()),
            "the controller returned a non-finite command {u:?} at t = {:.2} s",
            steps.len() as f64 * dt
        );
        steps.push(StepRecord {
            t: steps.len() as f64 * dt,
            state,
            u,
            solve_ms,
        });
        cost += stage_cost(&settings, &state, &goal, &u);
        max_abs_u = u.iter().fold(max_abs_u, |m, w| m.max(w.abs()));
        let next = plant_step(&geometry, integrator, dt, &state, &u);
        // The executed path between two samples is the straight segment (the Euler plant).
        if let Some(c) = circles
            .iter()
            .map(|c| {
                point_segment_distance([c[0], c[1]], [state[0], state[1]], [next[0], next[1]])
                    - scenario.robot.radius
                    - c[2]
            })
            .min_by(f64::total_cmp)
        {
            min_clearance = Some(min_clearance.map_or(c, |m: f64| m.min(c)));
        }
        state = next;
        bar.inc(1);
        bar.set_message(format!("|p - goal| = {pos_err:.3} m, {solve_ms:.2} ms"));
    }

    let (pos_err, yaw_err) = sim_report::goal_error(&state, &goal);
    let times: Vec<f64> = steps.iter().map(|s| s.solve_ms).collect();
    let summary = Summary {
        reached,
        stalled,
        steps: steps.len(),
        time_to_goal_s: reached.then_some(steps.len() as f64 * dt),
        final_position_error_m: pos_err,
        final_yaw_error_rad: yaw_err.abs(),
        min_clearance_m: min_clearance,
        max_abs_wheel_speed_rad_s: max_abs_u,
        solve_ms: SolveStats::of(&times),
        closed_loop_cost: cost,
    };
    Ok(RunResult {
        summary,
        steps,
        final_state: state,
        failed_steps,
    })
}
