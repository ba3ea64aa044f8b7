//! `omninav launch`: starts the same nodes as `omninav demo` (simulator, obstacle layer, base
//! controller, nmpc_controller, bt_navigator) in this process, each with its own DDS
//! participant on `ROS_DOMAIN_ID` (default 0), bound to loopback, and serves goals from outside
//! (`navigate_to_pose`, `navigate_through_poses`, `goal_pose`: a real ROS 2 user) until Ctrl-C
//! or SIGTERM. Prints `ready` on stdout once the navigator's servers and the data flow are up.

use anyhow::Context;
use omninav::stack::client::NavClient;
use omninav::stack::{Stack, StackOptions};
use params::scenario::Scenario;
use std::io::Write;
use std::path::PathBuf;
use std::time::Duration;

/// Arguments of `omninav launch`.
#[derive(clap::Args, Debug)]
pub struct LaunchArgs {
    /// Nav2-style parameter file (`node_name: ros__parameters: {...}` sections) for the nodes
    /// `mecanum_sim`, `obstacle_layer`, `base_controller`, `nmpc_controller`, `bt_navigator`;
    /// applied after the scenario's values.
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Scenario file (default: scenarios/paper_sim1.yaml).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Behavior tree for NavigateToPose goals without `behavior_tree`.
    #[arg(long)]
    pub tree: Option<PathBuf>,
    /// Simulated seconds per wall second, (0, 100].
    #[arg(long, default_value_t = 1.0)]
    pub real_time_factor: f64,
}

/// Runs until Ctrl-C / SIGTERM; exit 0 then, 2 on a start-up error or a node failing.
pub fn run(args: LaunchArgs) -> anyhow::Result<u8> {
    let scenario_path = args.scenario.clone().unwrap_or_else(super::demo::default_scenario);
    let scenario = Scenario::load(&scenario_path)?;
    if let Some(p) = &args.params {
        anyhow::ensure!(p.is_file(), "--params: {}: no such file", p.display());
    }
    let domain = match std::env::var("ROS_DOMAIN_ID") {
        Ok(v) if !v.trim().is_empty() => match v.trim().parse::<u16>() {
            Ok(d) if d <= 232 => d,
            _ => anyhow::bail!("ROS_DOMAIN_ID={v:?}: must be an integer in [0, 232]"),
        },
        _ => 0,
    };
    ros_node::init_tracing(None, &[]);
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .context("starting the tokio runtime")?;
    runtime.block_on(async move {
        let mut options = StackOptions::new(&scenario_path, domain).real_time_factor(args.real_time_factor);
        options.nav_to_pose_tree = args.tree.clone();
        options.params_files.extend(args.params.clone());
        let mut stack = Stack::start(options)?;
        {
            // A hidden probe node checks the stack is up, then leaves the graph.
            let probe = NavClient::new("_omninav_launch_probe", domain, true)?;
            if let Err(e) = probe.wait_ready(Duration::from_secs(30)).await {
                stack.check().await?;
                return Err(e.into());
            }
        }
        tracing::info!(
            "omninav launch: {} on domain {domain} (loopback), sim time x{}; Ctrl-C to stop",
            scenario.name,
            args.real_time_factor
        );
        println!("ready domain={domain} scenario={}", scenario.name);
        let _ = std::io::stdout().flush();
        let mut term = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate())
            .context("installing the SIGTERM handler")?;
        let mut watch = tokio::time::interval(Duration::from_millis(500));
        let failed = loop {
            tokio::select! {
                _ = tokio::signal::ctrl_c() => break None,
                _ = term.recv() => break None,
                _ = watch.tick() => if let Err(e) = stack.check().await { break Some(e) },
            }
        };
        stack.shutdown().await;
        match failed {
            None => Ok(0),
            Some(e) => Err(e.into()),
        }
    })
}
