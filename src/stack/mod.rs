//! The whole omninav stack in one process: the simulator, obstacle layer, base controller,
//! nmpc_controller and bt_navigator, each a node with its own DDS participant (loopback only
//! unless told otherwise), configured from one scenario file, on simulated time that may run
//! faster than real time. Used by `omninav demo`, `omninav launch` and the integration tests.
//!
//! ```no_run
//! # async fn demo() -> Result<(), omninav::stack::StackError> {
//! use omninav::stack::{NodeKind, Stack, StackOptions};
//! let mut stack = Stack::start(StackOptions::new("scenarios/paper_sim1.yaml", 90).real_time_factor(4.0))?;
//! stack.stop_node(NodeKind::NmpcController).await; // a dead server
//! stack.start_node(NodeKind::NmpcController)?; // back
//! stack.shutdown().await;
//! # Ok(()) }
//! ```
//!
//! Wiring (all names relative, root namespace): `mecanum_sim` publishes `odom`, `/tf` (identity
//! `map -> odom`, `odom -> base_link`), `/tf_static`, `scan_front`, `scan_rear` and `/clock`;
//! `obstacle_layer` turns scans placed by TF into
//! `obstacles` (the scenario's `obstacles` are its known circles, its walls are seen by the
//! lasers only); `nmpc_controller` serves `compute_path_to_pose` and `reach_pose` and publishes
//! `cmd_vel`; `base_controller` turns `cmd_vel` into `wheel_commands` (saturated at the
//! scenario's wheel limit) for the simulator; `bt_navigator` serves `navigate_to_pose` and
//! `navigate_through_poses`. Every node but the simulator runs with `use_sim_time`.

pub mod client;
pub mod procstat;
pub mod recorder;

use behavior_trees::Navigator;
use mecanum_base::node::{BaseController, MecanumSim};
use nmpc_controller::node::NmpcControllerNode;
use obstacle_layer::node::ObstacleLayerNode;
use params::scenario::{Scenario, ScenarioError};
use params::ParamValue;
use ros_node::{Node, NodeConfig, NodeHandle};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Duration;
use thiserror::Error;

/// The nodes of the stack.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum NodeKind {
    /// `mecanum_sim`: the plant, lasers and `/clock`.
    Simulator,
    /// `obstacle_layer`: scans -> obstacle circles.
    ObstacleLayer,
    /// `base_controller`: cmd_vel -> wheel commands.
    BaseController,
    /// `nmpc_controller`: compute_path_to_pose and reach_pose.
    NmpcController,
    /// `bt_navigator`: navigate_to_pose and navigate_through_poses.
    BtNavigator,
}

impl NodeKind {
    /// Every node, in start order.
    pub const ALL: [NodeKind; 5] = [
        NodeKind::Simulator,
        NodeKind::ObstacleLayer,
        NodeKind::BaseController,
        NodeKind::NmpcController,
        NodeKind::BtNavigator,
    ];

    /// The ROS node name (also the section name in a parameter file).
    pub fn node_name(self) -> &'static str {
        match self {
            NodeKind::Simulator => "mecanum_sim",
            NodeKind::ObstacleLayer => "obstacle_layer",
            NodeKind::BaseController => "base_controller",
            NodeKind::NmpcController => "nmpc_controller",
            NodeKind::BtNavigator => "bt_navigator",
        }
    }
}

impl std::fmt::Display for NodeKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.node_name())
    }
}

/// Why the stack could not start or a node failed.
#[derive(Debug, Error)]
pub enum StackError {
    /// The scenario file is unusable.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A node could not start (DDS, names, a refused parameter) or stopped with an error.
    #[error("{node}: {reason}")]
    Node {
        /// The node.
        node: NodeKind,
        /// Its error.
        reason: String,
    },
    /// A bad option (names it).
    #[error("{option}: {reason}")]
    Option {
        /// The option.
        option: &'static str,
        /// What is wrong and what is allowed.
        reason: String,
    },
    /// Something did not become ready in time.
    #[error("timed out after {after:?} waiting for {what}")]
    Timeout {
        /// What we waited for.
        what: String,
        /// How long.
        after: Duration,
    },
    /// A client call failed.
    #[error("{0}")]
    Client(String),
}

/// How to start the stack. [`StackOptions::new`] gives loopback only, real time, the shipped trees.
#[derive(Debug, Clone)]
pub struct StackOptions {
    /// The scenario file (robot, controller, start, known obstacles, walls, tolerance).
    pub scenario: PathBuf,
    /// DDS domain (ROS_DOMAIN_ID) of every node.
    pub domain_id: u16,
    /// Bind discovery and data to 127.0.0.1 only.
    pub localhost_only: bool,
    /// Simulated seconds per wall second, (0, 100]; 1 = real time.
    pub real_time_factor: f64,
    /// Tree for NavigateToPose goals without `behavior_tree` (None: the navigator's default, the paper's tree with the route fallback).
    pub nav_to_pose_tree: Option<PathBuf>,
    /// Tree for NavigateThroughPoses goals without `behavior_tree` (None: the navigator's default).
    pub nav_through_poses_tree: Option<PathBuf>,
    /// Nav2-style parameter files (sections select nodes by name: `nmpc_controller:`, `/**:`),
    /// applied after the scenario's values and before `overrides`.
    pub params_files: Vec<PathBuf>,
    /// Per-node parameter overrides applied last.
    pub overrides: Vec<(NodeKind, String, ParamValue)>,
    /// Hand the scenario's obstacle circles to obstacle_layer as `known_obstacles` (true, the
    /// default of [`StackOptions::new`]); false: the stack sees obstacles from the lasers only,
    /// as on a robot without a map.
    pub known_obstacles: bool,
}

impl StackOptions {
    /// Loopback only, real time, default trees, no overrides.
    pub fn new(scenario: impl Into<PathBuf>, domain_id: u16) -> Self {
        StackOptions {
            scenario: scenario.into(),
            domain_id,
            localhost_only: true,
            real_time_factor: 1.0,
            nav_to_pose_tree: None,
            nav_through_poses_tree: None,
            params_files: Vec::new(),
            overrides: Vec::new(),
            known_obstacles: true,
        }
    }

    /// Whether obstacle_layer gets the scenario's circles as `known_obstacles` (see the field).
    pub fn known_obstacles(mut self, known: bool) -> Self {
        self.known_obstacles = known;
        self
    }

    /// Sets the simulated seconds per wall second.
    pub fn real_time_factor(mut self, f: f64) -> Self {
        self.real_time_factor = f;
        self
    }

    /// Sets the NavigateToPose tree.
    pub fn tree(mut self, path: impl Into<PathBuf>) -> Self {
        self.nav_to_pose_tree = Some(path.into());
        self
    }

    /// Adds a parameter override for one node.
    pub fn param(mut self, node: NodeKind, name: &str, value: ParamValue) -> Self {
        self.overrides.push((node, name.to_string(), value));
        self
    }
}

/// The log filter of the in-process stack: `RUST_LOG` when set, else warnings of our nodes with
/// rustdds and ros2-client silenced (their shutdown of a loopback-only participant logs errors
/// that mean nothing). Shared by `omninav demo` and the integration tests.
pub fn quiet_log_filter() -> tracing_subscriber::EnvFilter {
    let spec = std::env::var("RUST_LOG")
        .ok()
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "warn,rustdds=off,ros2_client=off".into());
    tracing_subscriber::EnvFilter::new(spec)
}

/// Radius of obstacle_layer's scan circles in the stack (m): see [`scenario_params`].
pub const SCAN_CIRCLE_RADIUS_M: f64 = 0.1;

/// The parameters the launcher itself decides (the scenario given on the command line, its
/// clock and sim time); applied after the parameter files.
pub const LAUNCH_KEYS: &[&str] = &["scenario", "publish_clock", "real_time_factor", "use_sim_time"];

/// The scenario's values as parameters of `node` (before files and overrides); the scenario's
/// obstacle circles go to obstacle_layer as `known_obstacles` only when `known_obstacles`.
pub fn scenario_params(
    node: NodeKind,
    sc: &Scenario,
    scenario_path: &Path,
    rtf: f64,
    known_obstacles: bool,
) -> Vec<(String, ParamValue)> {
    use ParamValue::{Boolean, Double, DoubleArray, Integer};
    let flat = |c: &[[f64; 3]]| DoubleArray(c.iter().flatten().copied().collect());
    let r = &sc.robot;
    let v: Vec<(&str, ParamValue)> = match node {
        NodeKind::Simulator => vec![
            ("scenario", ParamValue::String(scenario_path.display().to_string())),
            ("publish_clock", Boolean(true)),
            ("real_time_factor", Double(rtf)),
        ],
        NodeKind::ObstacleLayer => vec![
            ("use_sim_time", Boolean(true)),
            (
                "known_obstacles",
                flat(if known_obstacles { &sc.obstacles[..] } else { &[] }),
            ),
            ("robot_radius", Double(r.radius)),
            // Scan circles of 0.1 m instead of the layer's default 0.2: the route planner keeps
            // radius + robot radius + margin from each centre, and with 0.2 m circles that closes
            // the paper corridor's 0.9 m passages (the NMPC still keeps its robot radius from
            // every laser point, as each point lies within the circle).
            ("safety_radius_m", Double(SCAN_CIRCLE_RADIUS_M)),
        ],
        NodeKind::BaseController => vec![
            ("use_sim_time", Boolean(true)),
            ("wheel_radius_m", Double(r.r)),
            ("half_wheelbase_m", Double(r.lx)),
            ("half_track_m", Double(r.ly)),
            ("max_wheel_speed_rad_s", Double(r.u_max.abs().min(r.u_min.abs()))),
        ],
        NodeKind::NmpcController => {
            let c = &sc.controller;
            vec![
                ("use_sim_time", Boolean(true)),
                ("Q", DoubleArray(c.q.to_vec())),
                ("R", DoubleArray(c.r.to_vec())),
                ("P", DoubleArray(c.p.to_vec())),
                ("N", Integer(c.n as i64)),
                ("dt", Double(c.dt)),
                ("u_min", Double(r.u_min)),
                ("u_max", Double(r.u_max)),
                ("wheel_radius", Double(r.r)),
                ("lx", Double(r.lx)),
                ("ly", Double(r.ly)),
                ("robot_radius", Double(r.radius)),
                ("xy_goal_tolerance", Double(sc.tolerance.xy)),
                ("yaw_goal_tolerance", Double(sc.tolerance.yaw)),
            ]
        }
        NodeKind::BtNavigator => vec![("use_sim_time", Boolean(true))],
    };
    v.into_iter().map(|(k, p)| (k.to_string(), p)).collect()
}

/// The running stack.
pub struct Stack {
    options: StackOptions,
    scenario: Scenario,
    scenario_path: PathBuf,
    nodes: BTreeMap<NodeKind, NodeHandle>,
}

impl std::fmt::Debug for Stack {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Stack")
            .field("scenario", &self.scenario.name)
            .field("domain", &self.options.domain_id)
            .field("running", &self.nodes.keys().collect::<Vec<_>>())
            .finish()
    }
}

impl Stack {
    /// Starts every node (inside a tokio runtime). Returns once every node's endpoints exist;
    /// discovery between them takes a few tenths of a second more (see [`client::NavClient::wait_ready`]).
    pub fn start(options: StackOptions) -> Result<Stack, StackError> {
        if !(options.real_time_factor > 0.0 && options.real_time_factor <= 100.0) {
            return Err(StackError::Option {
                option: "real_time_factor",
                reason: format!("must be in (0, 100] (got {})", options.real_time_factor),
            });
        }
        if options.domain_id > 232 {
            return Err(StackError::Option {
                option: "domain_id",
                reason: format!("must be in [0, 232] (got {})", options.domain_id),
            });
        }
        for (opt, tree) in [
            ("tree", &options.nav_to_pose_tree),
            ("through-poses tree", &options.nav_through_poses_tree),
        ] {
            if let Some(t) = tree.as_ref().filter(|t| !t.is_file()) {
                return Err(StackError::Option {
                    option: opt,
                    reason: format!("{}: no such file", t.display()),
                });
            }
        }
        let scenario_path = std::fs::canonicalize(&options.scenario).unwrap_or_else(|_| options.scenario.clone());
        let scenario = Scenario::load(&scenario_path)?;
        let mut stack = Stack {
            options,
            scenario,
            scenario_path,
            nodes: BTreeMap::new(),
        };
        for kind in NodeKind::ALL {
            if let Err(e) = stack.start_node(kind) {
                stack.abort_all();
                return Err(e);
            }
        }
        Ok(stack)
    }

    /// The scenario the stack runs.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The options it was started with.
    pub fn options(&self) -> &StackOptions {
        &self.options
    }

    /// The DDS domain.
    pub fn domain_id(&self) -> u16 {
        self.options.domain_id
    }

    /// The configuration `kind` is started with: the scenario's values, the parameter files, the overrides.
    pub fn node_config(&self, kind: NodeKind) -> Result<NodeConfig, StackError> {
        let mut cfg = NodeConfig::new(kind.node_name(), self.options.domain_id);
        cfg.localhost_only = self.options.localhost_only;
        let from_scenario = scenario_params(
            kind,
            &self.scenario,
            &self.scenario_path,
            self.options.real_time_factor,
            self.options.known_obstacles,
        );
        cfg.params = from_scenario.clone();
        if kind == NodeKind::BtNavigator {
            if let Some(t) = &self.options.nav_to_pose_tree {
                cfg.params
                    .push(("default_nav_to_pose_bt_xml".into(), ParamValue::String(abs(t))));
            }
            if let Some(t) = &self.options.nav_through_poses_tree {
                cfg.params
                    .push(("default_nav_through_poses_bt_xml".into(), ParamValue::String(abs(t))));
            }
            // The shipped trees name the clear service `obstacle_layer/clear_entirely`; the layer
            // serves Nav2's `/obstacle_layer/clear_entirely_obstacle_layer`.
            cfg = cfg.remap(
                "/obstacle_layer/clear_entirely",
                "/obstacle_layer/clear_entirely_obstacle_layer",
            );
        }
        // The files' sections for this node go after the scenario's values (NodeConfig would
        // apply `param_sources` before `params`, i.e. under the scenario), then the overrides.
        let fqn = format!("/{}", kind.node_name());
        for f in &self.options.params_files {
            let sections = params::yaml::load_params_file(f).map_err(|e| StackError::Option {
                option: "params",
                reason: e.to_string(),
            })?;
            for section in sections {
                if params::yaml::pattern_matches(&section.pattern, &fqn) {
                    cfg.params.extend(section.params);
                }
            }
        }
        // What the command line names wins over the files: the scenario it runs and the sim
        // time it needs (a params file's `scenario: ""` or `use_sim_time: false` must not stop
        // `omninav launch --params FILE --scenario S`).
        cfg.params.extend(
            from_scenario
                .into_iter()
                .filter(|(name, _)| LAUNCH_KEYS.contains(&name.as_str())),
        );
        for (k, name, value) in &self.options.overrides {
            if *k == kind {
                cfg.params.push((name.clone(), value.clone()));
            }
        }
        Ok(cfg)
    }

    /// Starts one node (again, after [`Stack::stop_node`]); an already running node is left alone.
    pub fn start_node(&mut self, kind: NodeKind) -> Result<(), StackError> {
        if self.nodes.get(&kind).is_some_and(|r| !r.is_finished()) {
            return Ok(());
        }
        let cfg = self.node_config(kind)?;
        let handle = match kind {
            NodeKind::Simulator => spawn::<MecanumSim>(kind, cfg),
            NodeKind::BaseController => spawn::<BaseController>(kind, cfg),
            NodeKind::ObstacleLayer => spawn::<ObstacleLayerNode>(kind, cfg),
            NodeKind::NmpcController => spawn::<NmpcControllerNode>(kind, cfg),
            NodeKind::BtNavigator => spawn::<Navigator>(kind, cfg),
        }?;
        self.nodes.insert(kind, handle);
        Ok(())
    }

    /// Stops one node and waits (at most 5 s) until it has left (its participant is dropped).
    pub async fn stop_node(&mut self, kind: NodeKind) {
        if let Some(h) = self.nodes.remove(&kind) {
            if let Err(e) = h.stop(Duration::from_secs(5)).await {
                tracing::warn!("{e}");
            }
        }
    }

    /// Whether `kind` is running.
    pub fn is_running(&self, kind: NodeKind) -> bool {
        self.nodes.get(&kind).is_some_and(|r| !r.is_finished())
    }

    /// The first node that stopped on its own (with its error, if it had one).
    pub async fn check(&mut self) -> Result<(), StackError> {
        let finished: Vec<NodeKind> = self
            .nodes
            .iter()
            .filter(|(_, r)| r.is_finished())
            .map(|(k, _)| *k)
            .collect();
        if let Some((kind, r)) = finished.into_iter().find_map(|k| self.nodes.remove(&k).map(|r| (k, r))) {
            let reason = match r.join().await {
                Ok(()) => "ended".to_string(),
                Err(e) => e.reason,
            };
            return Err(StackError::Node { node: kind, reason });
        }
        Ok(())
    }

    /// Stops every node (navigator first, simulator last).
    pub async fn shutdown(mut self) {
        for kind in NodeKind::ALL.iter().rev() {
            self.stop_node(*kind).await;
        }
    }

    fn abort_all(&mut self) {
        for (_, r) in std::mem::take(&mut self.nodes) {
            r.abort();
        }
    }
}

impl Drop for Stack {
    fn drop(&mut self) {
        self.abort_all();
    }
}

fn abs(p: &Path) -> String {
    std::fs::canonicalize(p)
        .unwrap_or_else(|_| p.to_path_buf())
        .display()
        .to_string()
}

/// Starts node `N` as `kind` of the stack: the one arm every node goes through.
fn spawn<N: Node>(kind: NodeKind, cfg: NodeConfig) -> Result<NodeHandle, StackError> {
    ros_node::spawn::<N>(cfg).map_err(|e| StackError::Node {
        node: kind,
        reason: e.to_string(),
    })
}
