//! `omninav demo`: the whole stack in this process (simulator, obstacle layer, base controller,
//! nmpc_controller, bt_navigator; one DDS participant each, loopback only), on simulated time
//! run faster than real time; then a user's client sends NavigateToPose for the scenario's goal
//! over DDS, shows its progress, prints the result and the summary of `omninav sim` (plus
//! `status` and `recoveries`), writes it as JSON and plots the run.
//!
//! Exit code: 0 when the goal SUCCEEDED, 1 when it ended otherwise (ABORTED, CANCELED) or no
//! result came in time, 2 on an error (bad scenario, tree or option; a node failing to start).

use super::plot;
use super::sim_report::{self, SolveStats, StallDetector, StepRecord, Summary};
use anyhow::Context;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use mecanum_base::MecanumGeometry;
use nmpc_controller::{stage_cost, NmpcSettings};
use omninav::stack::client::{NavClient, NavOutcome, NavStatus};
use omninav::stack::recorder::{percentile, RunLog};
use omninav::stack::{procstat, Stack, StackOptions};
use params::scenario::Scenario;
use ros_node::pick_domain_id;
use serde::Serialize;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Duration;

/// Arguments of `omninav demo`.
#[derive(clap::Args, Debug)]
pub struct DemoArgs {
    /// Scenario file (default: scenarios/paper_sim1.yaml).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Behavior tree for the goal (default: the navigator's, behavior_trees/trees/navigate_w_global_route.xml).
    #[arg(long)]
    pub tree: Option<PathBuf>,
    /// Write `{"summary": {...}, "stack": {...}, "steps": [...]}` to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Draw the trajectory, velocities and wheel speeds to this SVG file.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Simulated seconds per wall second, (0, 100].
    #[arg(long, default_value_t = 4.0)]
    pub real_time_factor: f64,
    /// Wall-time limit for the goal (s); default: the scenario's max_time / real-time factor + 30.
    #[arg(long)]
    pub timeout: Option<f64>,
    /// Give the stack the scenario's obstacle circles as known obstacles (obstacle_layer's
    /// `known_obstacles`). Default: none; the stack sees every obstacle with the lasers only.
    #[arg(long)]
    pub known_obstacles: bool,
}

/// The demo's summary: the keys of `omninav sim` plus the navigation outcome.
#[derive(Debug, Serialize)]
struct DemoSummary<'a> {
    #[serde(flatten)]
    sim: &'a Summary,
    /// SUCCEEDED / ABORTED / CANCELED.
    status: &'static str,
    /// Recoveries the navigator reported.
    recoveries: i16,
    /// The result's error code (0 = none).
    error_code: u16,
    /// The result's error message.
    error_msg: &'a str,
}

/// What the stack cost and how fast it reacted.
#[derive(Debug, Serialize)]
struct StackFigures {
    domain_id: u16,
    real_time_factor: f64,
    wall_time_s: f64,
    nmpc_steps: usize,
    scan_to_cmd_vel_ms: Quantiles,
    scan_to_obstacles_ms: Quantiles,
    cpu_cores_mean: Option<f64>,
    peak_rss_mib: Option<f64>,
    threads: Option<u64>,
}

#[derive(Debug, Serialize)]
struct Quantiles {
    n: usize,
    p50: Option<f64>,
    p95: Option<f64>,
    p99: Option<f64>,
    max: Option<f64>,
}

impl Quantiles {
    fn of_s(v: &[f64]) -> Self {
        let ms: Vec<f64> = v.iter().map(|s| s * 1e3).collect();
        Quantiles {
            n: ms.len(),
            p50: percentile(&ms, 0.5),
            p95: percentile(&ms, 0.95),
            p99: percentile(&ms, 0.99),
            max: percentile(&ms, 1.0),
        }
    }
}

#[derive(Serialize)]
struct DemoReport<'a> {
    summary: DemoSummary<'a>,
    stack: &'a StackFigures,
    steps: &'a [StepRecord],
}

/// Warnings of our nodes on stderr; rustdds and ros2-client are silenced (their shutdown of a
/// loopback-only participant logs errors that mean nothing). `RUST_LOG` overrides.
pub fn quiet_tracing() {
    let _ = tracing_subscriber::fmt()
        .with_env_filter(omninav::stack::quiet_log_filter())
        .with_writer(std::io::stderr)
        .try_init();
}

/// The scenario file used without `--scenario`.
pub fn default_scenario() -> PathBuf {
    let local = PathBuf::from("scenarios/paper_sim1.yaml");
    if local.is_file() {
        local
    } else {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper_sim1.yaml")
    }
}

/// Runs the subcommand; returns the exit code (0 SUCCEEDED, 1 otherwise).
pub fn run(args: DemoArgs) -> anyhow::Result<u8> {
    let scenario_path = args.scenario.clone().unwrap_or_else(default_scenario);
    let scenario = Scenario::load(&scenario_path)?;
    anyhow::ensure!(
        args.real_time_factor > 0.0 && args.real_time_factor <= 100.0,
        "--real-time-factor: must be in (0, 100] (got {})",
        args.real_time_factor
    );
    if let Some(t) = &args.tree {
        anyhow::ensure!(t.is_file(), "--tree: {}: no such file", t.display());
    }
    let timeout_s = args.timeout.unwrap_or(scenario.max_time / args.real_time_factor + 30.0);
    anyhow::ensure!(
        timeout_s.is_finite() && timeout_s > 0.0,
        "--timeout: must be > 0 (got {timeout_s})"
    );
    quiet_tracing();
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("starting the tokio runtime")?;
    runtime.block_on(demo(args, scenario_path, scenario, Duration::from_secs_f64(timeout_s)))
}

async fn demo(args: DemoArgs, scenario_path: PathBuf, scenario: Scenario, timeout: Duration) -> anyhow::Result<u8> {
    let domain = pick_domain_id()?;
    let proc0 = procstat::sample();
    let mut options = StackOptions::new(&scenario_path, domain).real_time_factor(args.real_time_factor);
    options.nav_to_pose_tree = args.tree.clone();
    options.known_obstacles = args.known_obstacles;
    let mut stack = Stack::start(options)?;
    let client = NavClient::new("omninav_demo", domain, true)?;
    eprintln!(
        "omninav demo: {} on DDS domain {domain} (loopback), sim time x{}, obstacles {}",
        scenario.name,
        args.real_time_factor,
        if args.known_obstacles {
            "known and from the lasers"
        } else {
            "from the lasers only"
        }
    );
    if let Err(e) = client.wait_ready(Duration::from_secs(30)).await {
        stack.check().await?;
        return Err(e.into());
    }
    let goal = client
        .send_pose(scenario.goal, "", Duration::from_secs(10))
        .await
        .context("sending NavigateToPose")?;
    eprintln!(
        "goal ({:.2}, {:.2}, {:.2}) accepted at t = {:.2} s (sim)",
        scenario.goal[0], scenario.goal[1], scenario.goal[2], goal.accepted_s
    );
    let bar = if std::io::stderr().is_terminal() {
        ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template("{spinner} {prefix} {msg}").unwrap_or_else(|_| ProgressStyle::default_spinner()),
    );
    bar.set_prefix(scenario.name.clone());
    let mut last_print = -1.0f64;
    let non_tty = !std::io::stderr().is_terminal();
    let outcome = client
        .pose_result(&goal, timeout, |p| {
            let msg = format!(
                "distance remaining {:.2} m, recoveries {}, navigation time {:.1} s, pose ({:.2}, {:.2}, {:.2})",
                p.distance_remaining_m, p.recoveries, p.navigation_time_s, p.pose[0], p.pose[1], p.pose[2]
            );
            bar.set_message(msg.clone());
            bar.tick();
            // Without a terminal: one line per simulated second.
            if non_tty && p.navigation_time_s - last_print >= 1.0 {
                last_print = p.navigation_time_s;
                eprintln!("{msg}");
            }
        })
        .await;
    bar.finish_and_clear();
    let proc1 = procstat::sample();
    let log = client.log();
    stack.check().await?;
    drop(client);
    stack.shutdown().await;
    let outcome =
        outcome.map_err(|e| anyhow::anyhow!("{e} (the stack may be overloaded: try a lower --real-time-factor)"))?;

    println!(
        "result: {} error_code={} error_msg='{}' recoveries={} time={:.2} s (sim), {:.2} s (wall)",
        outcome.status,
        outcome.error_code,
        outcome.error_msg,
        outcome.recoveries,
        outcome.ended_s - outcome.accepted_s,
        outcome.wall_s
    );
    let geometry = MecanumGeometry::new(scenario.robot.r, scenario.robot.lx, scenario.robot.ly)
        .with_context(|| format!("{}: robot", scenario_path.display()))?;
    let (summary, steps, final_state) = summarize(&scenario, &log, &outcome);
    print!(
        "{}",
        sim_report::table(&scenario.name, scenario.controller.n, &summary, &[])
    );
    let figures = StackFigures {
        domain_id: domain,
        real_time_factor: args.real_time_factor,
        wall_time_s: outcome.wall_s,
        nmpc_steps: log.control.len(),
        scan_to_cmd_vel_ms: Quantiles::of_s(&log.scan_to_cmd_vel_latencies_s()),
        scan_to_obstacles_ms: Quantiles::of_s(&log.scan_to_obstacles_latencies_s()),
        cpu_cores_mean: proc0.zip(proc1).map(|(a, b)| procstat::cpu_cores(&a, &b)),
        peak_rss_mib: proc1.map(|p| p.hwm_kib as f64 / 1024.0),
        threads: proc1.map(|p| p.threads),
    };
    let q = |v: Option<f64>| v.map_or_else(|| "-".into(), |v| format!("{v:.2}"));
    println!("status                       {}", outcome.status);
    println!("recoveries                   {}", outcome.recoveries);
    println!(
        "scan -> cmd_vel ms p50 / p95  {} / {} (n = {})",
        q(figures.scan_to_cmd_vel_ms.p50),
        q(figures.scan_to_cmd_vel_ms.p95),
        figures.scan_to_cmd_vel_ms.n
    );
    println!(
        "stack CPU (cores) / peak RSS  {} / {} MiB, {} threads",
        q(figures.cpu_cores_mean),
        q(figures.peak_rss_mib),
        figures.threads.map_or_else(|| "-".into(), |t| t.to_string())
    );

    if let Some(path) = &args.json {
        let report = DemoReport {
            summary: DemoSummary {
                sim: &summary,
                status: outcome.status.as_str(),
                recoveries: outcome.recoveries,
                error_code: outcome.error_code,
                error_msg: &outcome.error_msg,
            },
            stack: &figures,
            steps: &steps,
        };
        let text = serde_json::to_string_pretty(&report).context("serialising the report")?;
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))?;
    }
    if let Some(path) = &args.plot {
        let outcome_text = match outcome.status {
            NavStatus::Succeeded => format!("SUCCEEDED in {:.1} s over DDS", outcome.ended_s - outcome.accepted_s),
            s => format!("{s} (error {}) over DDS", outcome.error_code),
        };
        plot::write_svg(
            path,
            &plot::PlotInput {
                scenario: &scenario,
                horizon: scenario.controller.n,
                steps: &steps,
                final_state,
                geometry,
                outcome: outcome_text,
            },
        )?;
    }
    Ok(if outcome.status == NavStatus::Succeeded { 0 } else { 1 })
}

/// The `omninav sim` summary of a run through the stack: one step per NMPC control step
/// (ReachPose feedback: the pose it started from, its solve time; the wheel command the
/// simulator received next), clearance and wheel speeds over every odometry / wheel message
/// after the goal was accepted, the cost with the scenario's weights.
fn summarize(scenario: &Scenario, log: &RunLog, outcome: &NavOutcome) -> (Summary, Vec<StepRecord>, [f64; 3]) {
    let t0 = outcome.accepted_s;
    let goal = scenario.goal;
    let settings = NmpcSettings::from_scenario(scenario);
    let steps: Vec<StepRecord> = log
        .control
        .iter()
        .filter(|c| c.t_s >= t0 - 1e-6)
        .map(|c| {
            let u = log
                .wheels
                .iter()
                .find(|w| w.t_s >= c.t_s)
                .map_or([0.0; 4], |w| w.speeds_rad_s);
            StepRecord {
                t: c.t_s - t0,
                state: c.pose,
                u,
                solve_ms: c.solve_time_s * 1e3,
            }
        })
        .collect();
    let final_state = log.last_pose().unwrap_or(scenario.start);
    let (pos_err, yaw_err) = sim_report::goal_error(&final_state, &goal);
    let circles = scenario.all_circles();
    let min_clearance = log
        .odom
        .iter()
        .filter(|o| o.t_s >= t0)
        .filter_map(|o| sim_report::clearance(&o.pose, scenario.robot.radius, &circles))
        .min_by(f64::total_cmp);
    let reached = outcome.status == NavStatus::Succeeded;
    let mut stall = StallDetector::new(settings.dt_s);
    let mut stalled_now = false;
    for s in &steps {
        let (p, y) = sim_report::goal_error(&s.state, &goal);
        stalled_now = stall.update(p, y);
    }
    let times: Vec<f64> = steps.iter().map(|s| s.solve_ms).collect();
    let cost = steps
        .iter()
        .fold(0.0, |acc, s| acc + stage_cost(&settings, &s.state, &goal, &s.u));
    let summary = Summary {
        reached,
        stalled: !reached && stalled_now,
        steps: steps.len(),
        time_to_goal_s: reached.then_some(outcome.ended_s - outcome.accepted_s),
        final_position_error_m: pos_err,
        final_yaw_error_rad: yaw_err.abs(),
        min_clearance_m: min_clearance,
        max_abs_wheel_speed_rad_s: log.max_abs_wheel_speed_since(t0),
        solve_ms: SolveStats::of(&times),
        closed_loop_cost: cost,
    };
    (summary, steps, final_state)
}
