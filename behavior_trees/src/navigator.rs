//! The `bt_navigator` node (Nav2's BT navigator, in Rust): action servers `navigate_to_pose` and
//! `navigate_through_poses`, the `goal_pose` topic (RViz's goal tool; each message is sent to our
//! own `navigate_to_pose` as an action goal, as Nav2 does, so it has feedback, status and cancel
//! like any goal), a behavior tree ticked every `bt_loop_duration`, Nav2's feedback (with
//! NavigateThroughPoses' `waypoint_statuses`, followed from the tree's `{waypoint_index}`), cancel
//! (halt, zero `cmd_vel`, CANCELED), preemption in place (the blackboard `goal` is updated,
//! `GoalUpdated` fires), and the failing leaf's error code in the result (the lowest non-zero
//! `<prefix>_error_code`, as Nav2 Jazzy).
//!
//! Start it in-process with [`spawn_bt_navigator`] (tests, `omninav demo`) or from a command
//! line with [`run_from_args`] (the `bt_navigator` binary).
//!
//! One loop task owns the tree; goal, cancel and topic tasks only forward messages to it, and
//! results are sent from spawned tasks (ros2-client's `send_result_response` waits for the
//! client's result request), so the loop never blocks.

use std::collections::HashMap;
use std::path::{Path as FsPath, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use bt_runtime::loggers::{Groot2Error, Groot2Publisher, Groot2Settings};
use bt_runtime::{Clock, Factory, NodeStatus, ObserverId, Tree};
use futures::{FutureExt, StreamExt};
use interfaces::builtin_interfaces::Duration as RosDuration;
use interfaces::geometry_msgs::{PoseStamped, Twist, TwistStamped};
use interfaces::nav2_msgs::{
    NavigateThroughPoses, NavigateThroughPosesFeedback, NavigateThroughPosesResult, NavigateToPose,
    NavigateToPoseFeedback, NavigateToPoseGoal, NavigateToPoseResult, WaypointStatus,
};
use interfaces::nav_msgs::Odometry;
use interfaces::omninav_msgs::ObstacleArray;
use interfaces::{GoalId, RosAction};
use params::{
    qos, NoParams, NodeConfig, NodeParams, NodeRuntime, ParamError, ParamSpec, Params, RosClock, RuntimeError, Shutdown,
};
use ros2_client::action::{AsyncActionServer, ExecutingGoalHandle, GoalEndStatus};
use ros2_client::Publisher;
use thiserror::Error;
use tokio::sync::mpsc;

use crate::nodes::NUMBER_RECOVERIES;
use crate::ros::ActionClientOf;
use crate::types::{planar_distance, GoalsPort, Millis, PathPort, PosePort};
use crate::{register_nodes, trees_dir, NavContext, NavState, RosLink};

/// The zero-velocity publisher, of the type `enable_stamped_cmd_vel` chose at start-up.
enum ZeroCmdVel {
    Plain(Publisher<Twist>),
    Stamped(Publisher<TwistStamped>, params::RosClock, String),
}

impl ZeroCmdVel {
    fn publish_zero(&self) {
        let sent = match self {
            ZeroCmdVel::Plain(p) => p.publish(Twist::default()).is_ok(),
            ZeroCmdVel::Stamped(p, clock, frame) => p
                .publish(TwistStamped {
                    header: interfaces::std_msgs::Header::new(clock.now(), frame.clone()),
                    twist: Twist::default(),
                })
                .is_ok(),
        };
        if !sent {
            tracing::warn!("zero cmd_vel not published");
        }
    }
}

/// Why the navigator could not start.
#[derive(Debug, Error)]
pub enum NavigatorError {
    /// Node runtime (DDS, parameters, names).
    #[error(transparent)]
    Runtime(#[from] RuntimeError),
    /// Parameters.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// Groot2 monitoring (`enable_groot_monitoring`) could not bind `groot_server_port` (or +1).
    #[error("groot_server_port: {0}")]
    Groot2(#[from] Groot2Error),
    /// `tree_nodes_model_file` could not be written.
    #[error("tree_nodes_model_file: cannot write `{path}`: {reason}")]
    TreeNodesModel {
        /// The file as given.
        path: String,
        /// The OS reason.
        reason: String,
    },
}

/// A tree file as given, or, for a bare file name that does not exist as given, the shipped tree
/// of that name in [`trees_dir`].
fn resolve_tree(requested: &str) -> PathBuf {
    let r = FsPath::new(requested.trim());
    if !r.exists() && r.components().count() == 1 && trees_dir().join(r).exists() {
        trees_dir().join(r)
    } else {
        r.to_path_buf()
    }
}

/// The navigator's parameters (Nav2's names where Nav2 has them). Times in ms as Nav2.
#[derive(Debug, Clone, PartialEq)]
pub struct NavigatorParams {
    /// Tree file for NavigateToPose goals with an empty `behavior_tree` (default: the shipped
    /// `trees/navigate_paper.xml`).
    pub default_nav_to_pose_bt_xml: String,
    /// Tree file for NavigateThroughPoses goals with an empty `behavior_tree` (default: the
    /// shipped `trees/navigate_through_poses_paper.xml`).
    pub default_nav_through_poses_bt_xml: String,
    /// Folder for one Groot2-replayable `.btlog` (BT.CPP FileLogger2) per navigation run,
    /// named `<tree>_<start ns>.btlog`; empty (the default) writes none.
    pub btlog_dir: String,
    /// File that receives, at start-up, the TreeNodesModel XML of every node we register (what
    /// the `tree_nodes_model` binary prints) for Groot2's node palette; empty (the default): none.
    pub tree_nodes_model_file: String,
    /// Serve Groot2's live monitoring (BT.CPP's Groot2Publisher) of the tree being run (Nav2's name).
    pub enable_groot_monitoring: bool,
    /// Groot2 server port (REP), [1, 65534]; the PUB socket takes the next port (Nav2's name, default 1667).
    pub groot_server_port: i64,
    /// Tick period (ms), [1, 1000]; Nav2's default 10.
    pub bt_loop_duration: i64,
    /// Default `server_timeout` of the action leaves (ms, discovery included), [1, 60000].
    /// Nav2's default is 20 ms; ours 1000 because it also covers DDS discovery (~0.13 s).
    pub default_server_timeout: i64,
    /// Robot frame (for the record; poses come from `odom_topic`).
    pub robot_base_frame: String,
    /// Frame of goals, feedback poses and obstacles (our stack has no map: `odom`).
    pub global_frame: String,
    /// Odometry topic (nav_msgs/Odometry) giving the robot pose in `global_frame`.
    pub odom_topic: String,
    /// Obstacle circles topic (omninav_msgs/ObstacleArray) read by `PoseIsFeasible`.
    pub obstacles_topic: String,
    /// Velocity topic on which cancel / failure commands zero (geometry_msgs/Twist).
    pub cmd_vel_topic: String,
    /// `enable_stamped_cmd_vel` (Nav2's name): the zero commands are geometry_msgs/TwistStamped
    /// (frame `robot_base_frame`), to match an nmpc_controller / base_controller set to stamped.
    /// Read-only after start-up. Default false.
    pub enable_stamped_cmd_vel: bool,
    /// Most poses a NavigateThroughPoses goal may carry (the paper: five), [1, 100].
    pub max_poses: i64,
    /// Blackboard keys `<prefix>_error_code` / `<prefix>_error_msg` reset at each goal and read
    /// for the result (Nav2's `error_code_name_prefixes`).
    pub error_code_name_prefixes: Vec<String>,
    /// Blackboard key of the goal pose (Nav2's `goal_blackboard_id`).
    pub goal_blackboard_id: String,
    /// Blackboard key of the goal poses (Nav2's `goals_blackboard_id`).
    pub goals_blackboard_id: String,
    /// Blackboard key of the planned path used for `distance_remaining` (Nav2's `path_blackboard_id`).
    pub path_blackboard_id: String,
}

impl Default for NavigatorParams {
    fn default() -> Self {
        NavigatorParams {
            default_nav_to_pose_bt_xml: trees_dir().join("navigate_paper.xml").display().to_string(),
            default_nav_through_poses_bt_xml: trees_dir()
                .join("navigate_through_poses_paper.xml")
                .display()
                .to_string(),
            btlog_dir: String::new(),
            tree_nodes_model_file: String::new(),
            enable_groot_monitoring: false,
            groot_server_port: 1667,
            bt_loop_duration: 10,
            default_server_timeout: 1000,
            robot_base_frame: "base_link".into(),
            global_frame: "odom".into(),
            odom_topic: "odom".into(),
            obstacles_topic: "obstacles".into(),
            cmd_vel_topic: "cmd_vel".into(),
            enable_stamped_cmd_vel: false,
            max_poses: 5,
            error_code_name_prefixes: vec!["compute_path".into(), "reach_pose".into()],
            goal_blackboard_id: "goal".into(),
            goals_blackboard_id: "goals".into(),
            path_blackboard_id: "path".into(),
        }
    }
}

impl NodeParams for NavigatorParams {
    fn specs() -> Vec<ParamSpec<Self>> {
        vec![
            Self::param(
                "default_nav_to_pose_bt_xml",
                "tree file for NavigateToPose goals without behavior_tree",
                |p| &p.default_nav_to_pose_bt_xml,
                |p| &mut p.default_nav_to_pose_bt_xml,
            ),
            Self::param(
                "default_nav_through_poses_bt_xml",
                "tree file for NavigateThroughPoses goals without behavior_tree",
                |p| &p.default_nav_through_poses_bt_xml,
                |p| &mut p.default_nav_through_poses_bt_xml,
            ),
            Self::param(
                "btlog_dir",
                "folder for a Groot2-replayable .btlog of each run (empty: none)",
                |p| &p.btlog_dir,
                |p| &mut p.btlog_dir,
            ),
            Self::param(
                "tree_nodes_model_file",
                "file for the TreeNodesModel XML of our nodes, written at start-up (empty: none)",
                |p| &p.tree_nodes_model_file,
                |p| &mut p.tree_nodes_model_file,
            )
            .read_only(),
            Self::param(
                "enable_groot_monitoring",
                "serve Groot2 live monitoring on groot_server_port",
                |p| &p.enable_groot_monitoring,
                |p| &mut p.enable_groot_monitoring,
            )
            .read_only(),
            Self::param(
                "groot_server_port",
                "Groot2 REP port (PUB: port + 1)",
                |p| &p.groot_server_port,
                |p| &mut p.groot_server_port,
            )
            .range(1.0, 65534.0)
            .read_only(),
            Self::param(
                "bt_loop_duration",
                "tick period (ms)",
                |p| &p.bt_loop_duration,
                |p| &mut p.bt_loop_duration,
            )
            .range(1.0, 1000.0),
            Self::param(
                "default_server_timeout",
                "default server_timeout of the action leaves (ms, discovery included)",
                |p| &p.default_server_timeout,
                |p| &mut p.default_server_timeout,
            )
            .range(1.0, 60000.0),
            Self::param(
                "robot_base_frame",
                "robot frame",
                |p| &p.robot_base_frame,
                |p| &mut p.robot_base_frame,
            )
            .read_only(),
            Self::param(
                "global_frame",
                "frame of goals and poses",
                |p| &p.global_frame,
                |p| &mut p.global_frame,
            )
            .read_only(),
            Self::param("odom_topic", "odometry topic", |p| &p.odom_topic, |p| &mut p.odom_topic).read_only(),
            Self::param(
                "obstacles_topic",
                "obstacle circles topic",
                |p| &p.obstacles_topic,
                |p| &mut p.obstacles_topic,
            )
            .read_only(),
            Self::param(
                "cmd_vel_topic",
                "velocity topic for zero commands",
                |p| &p.cmd_vel_topic,
                |p| &mut p.cmd_vel_topic,
            )
            .read_only(),
            Self::param(
                "enable_stamped_cmd_vel",
                "zero commands as TwistStamped instead of Twist",
                |p| &p.enable_stamped_cmd_vel,
                |p| &mut p.enable_stamped_cmd_vel,
            )
            .read_only(),
            Self::param(
                "max_poses",
                "most poses of a NavigateThroughPoses goal",
                |p| &p.max_poses,
                |p| &mut p.max_poses,
            )
            .range(1.0, 100.0),
            Self::param(
                "error_code_name_prefixes",
                "blackboard <prefix>_error_code keys for the result",
                |p| &p.error_code_name_prefixes,
                |p| &mut p.error_code_name_prefixes,
            ),
            Self::param(
                "goal_blackboard_id",
                "blackboard key of the goal",
                |p| &p.goal_blackboard_id,
                |p| &mut p.goal_blackboard_id,
            )
            .read_only(),
            Self::param(
                "goals_blackboard_id",
                "blackboard key of the goals",
                |p| &p.goals_blackboard_id,
                |p| &mut p.goals_blackboard_id,
            )
            .read_only(),
            Self::param(
                "path_blackboard_id",
                "blackboard key of the path",
                |p| &p.path_blackboard_id,
                |p| &mut p.path_blackboard_id,
            )
            .read_only(),
        ]
    }

    fn validate(&self) -> Result<(), ParamError> {
        for (name, v) in [
            ("default_nav_to_pose_bt_xml", &self.default_nav_to_pose_bt_xml),
            (
                "default_nav_through_poses_bt_xml",
                &self.default_nav_through_poses_bt_xml,
            ),
            ("goal_blackboard_id", &self.goal_blackboard_id),
            ("goals_blackboard_id", &self.goals_blackboard_id),
            ("path_blackboard_id", &self.path_blackboard_id),
            ("odom_topic", &self.odom_topic),
            ("obstacles_topic", &self.obstacles_topic),
            ("cmd_vel_topic", &self.cmd_vel_topic),
        ] {
            if v.trim().is_empty() {
                return Err(ParamError::invalid(name, "must not be empty"));
            }
        }
        if !self.btlog_dir.is_empty() && !FsPath::new(&self.btlog_dir).is_dir() {
            return Err(ParamError::invalid(
                "btlog_dir",
                format!("`{}` is not an existing folder (empty: no .btlog)", self.btlog_dir),
            ));
        }
        // A default tree that does not exist is a start-up error (and a refused set), not a
        // failure of the first goal.
        for (name, v) in [
            ("default_nav_to_pose_bt_xml", &self.default_nav_to_pose_bt_xml),
            (
                "default_nav_through_poses_bt_xml",
                &self.default_nav_through_poses_bt_xml,
            ),
        ] {
            if !resolve_tree(v).is_file() {
                return Err(ParamError::invalid(
                    name,
                    format!("tree file `{v}` does not exist (nor in {})", trees_dir().display()),
                ));
            }
        }
        Ok(())
    }
}

/// The tree clock following the node's clock (sim time when `use_sim_time`).
struct TreeClock(RosClock);

impl Clock for TreeClock {
    fn now(&self) -> Duration {
        Duration::from_nanos(u64::try_from(self.0.now_nanos()).unwrap_or(0))
    }
}

type ToPoseServer = AsyncActionServer<
    <NavigateToPose as RosAction>::Goal,
    <NavigateToPose as RosAction>::Result,
    <NavigateToPose as RosAction>::Feedback,
>;
type ThroughServer = AsyncActionServer<
    <NavigateThroughPoses as RosAction>::Goal,
    <NavigateThroughPoses as RosAction>::Result,
    <NavigateThroughPoses as RosAction>::Feedback,
>;
type ToPoseHandle = ExecutingGoalHandle<<NavigateToPose as RosAction>::Goal>;
type ThroughHandle = ExecutingGoalHandle<<NavigateThroughPoses as RosAction>::Goal>;

/// Who asked for the goal (a `goal_pose` message arrives as our own NavigateToPose goal).
#[derive(Clone)]
enum Origin {
    ToPose(ToPoseHandle),
    Through(ThroughHandle),
}

impl Origin {
    fn goal_id(&self) -> GoalId {
        match self {
            Origin::ToPose(h) => h.goal_id(),
            Origin::Through(h) => h.goal_id(),
        }
    }
    fn is_through(&self) -> bool {
        matches!(self, Origin::Through(_))
    }
}

/// A message to the loop.
enum Msg {
    Goal {
        origin: Origin,
        poses: Vec<PoseStamped>,
        behavior_tree: String,
    },
    Cancel(ros2_client::action::CancelHandle, bool),
}

/// The goal being navigated.
struct Active {
    origin: Origin,
    tree_file: PathBuf,
    poses: Vec<PoseStamped>,
    /// Per-pose outcome (NavigateThroughPoses' feedback and result).
    waypoints: Waypoints,
    start_ns: i64,
    last_feedback: Option<Instant>,
    /// The run's `.btlog` writer, attached to the tree while the run lasts.
    btlog: Option<bt_runtime::ObserverId>,
}

/// Root blackboard key to which the NavigateThroughPoses trees bind LoopPoses' `index`: the
/// position in the goal's list of the pose being navigated to (-1 before the first).
const WAYPOINT_INDEX: &str = "waypoint_index";

/// Per-waypoint outcome of a NavigateThroughPoses goal (nav2_msgs/WaypointStatus, Kilted): every
/// pose PENDING at the start; when the tree's [`WAYPOINT_INDEX`] moves to a later pose, the one it
/// left is COMPLETED (LoopPoses moves on only when its child succeeded) and the pending ones before
/// the new pose are SKIPPED (within `skip_within` of the robot); the end in [`Waypoints::finish`].
#[derive(Debug, Clone, PartialEq)]
struct Waypoints {
    statuses: Vec<WaypointStatus>,
    /// The pose being navigated to.
    current: Option<usize>,
}

impl Waypoints {
    fn new(poses: &[PoseStamped]) -> Self {
        let statuses = poses
            .iter()
            .enumerate()
            .map(|(i, p)| WaypointStatus {
                waypoint_status: WaypointStatus::PENDING,
                waypoint_index: u32::try_from(i).unwrap_or(u32::MAX),
                waypoint_pose: p.clone(),
                ..Default::default()
            })
            .collect();
        Waypoints {
            statuses,
            current: None,
        }
    }

    /// The tree navigates to pose `index` now (as read from [`WAYPOINT_INDEX`]; out of range or
    /// none yet: no change).
    fn advance(&mut self, index: Option<usize>) {
        let Some(new) = index.filter(|i| *i < self.statuses.len()) else {
            return;
        };
        if let Some(left) = self.current.filter(|c| *c < new) {
            self.statuses[left].waypoint_status = WaypointStatus::COMPLETED;
        }
        for s in &mut self.statuses[..new] {
            if s.waypoint_status == WaypointStatus::PENDING {
                s.waypoint_status = WaypointStatus::SKIPPED;
            }
        }
        self.current = Some(new);
    }

    /// The statuses for the result: on success every pose not SKIPPED is COMPLETED; on a failure
    /// (non-zero code) the pose being navigated to (none yet: the first pending one) is FAILED with
    /// the code and message, the poses passed stay COMPLETED and the rest PENDING, as on cancel.
    fn finish(&self, end: &End) -> Vec<WaypointStatus> {
        let mut out = self.statuses.clone();
        match end {
            End::Succeeded => {
                for s in out.iter_mut().filter(|s| s.waypoint_status != WaypointStatus::SKIPPED) {
                    s.waypoint_status = WaypointStatus::COMPLETED;
                }
            }
            End::Aborted(code, msg) if *code != 0 => {
                let failed = self
                    .current
                    .or_else(|| out.iter().position(|s| s.waypoint_status == WaypointStatus::PENDING));
                if let Some(s) = failed.and_then(|i| out.get_mut(i)) {
                    s.waypoint_status = WaypointStatus::FAILED;
                    s.error_code = *code;
                    s.error_msg = msg.clone();
                }
            }
            End::Aborted(..) | End::Canceled => {}
        }
        out
    }
}

/// How a goal ended.
#[derive(Debug, Clone, PartialEq)]
enum End {
    Succeeded,
    Aborted(u16, String),
    Canceled,
}

/// A running navigator started with [`spawn_bt_navigator`].
pub struct NavigatorHandle {
    shutdown: Shutdown,
    state: NavState,
    task: tokio::task::JoinHandle<()>,
}

impl std::fmt::Debug for NavigatorHandle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NavigatorHandle").field("state", &self.state).finish()
    }
}

impl NavigatorHandle {
    /// The navigator's shared state (robot pose, obstacles, goal) as its nodes see it.
    pub fn state(&self) -> &NavState {
        &self.state
    }
    /// Stops the navigator (halting any goal) and waits for its loop to end.
    pub async fn shutdown(self) {
        self.shutdown.trigger();
        let _ = self.task.await;
    }
    /// True once the loop ended.
    pub fn is_finished(&self) -> bool {
        self.task.is_finished()
    }
}

/// Starts a navigator in the current tokio runtime from `config` (its own DDS Context; loopback
/// when `config.localhost_only`). Parameters come from `config` (defaults of [`NavigatorParams`]
/// otherwise). Returns once every endpoint exists; navigation runs on a spawned task.
pub fn spawn_bt_navigator(config: NodeConfig) -> Result<NavigatorHandle, NavigatorError> {
    let (rt, params) = NodeRuntime::new::<NavigatorParams>(config)?;
    start(rt, params)
}

/// The `bt_navigator` binary: `--ros-args` from `args` (program name first), runs until
/// SIGINT/SIGTERM.
pub async fn run_from_args(args: impl IntoIterator<Item = String>) -> Result<(), NavigatorError> {
    let (rt, params, _user) = NodeRuntime::from_args::<NavigatorParams>("bt_navigator", args)?;
    let shutdown = rt.shutdown();
    let nav = start(rt, params)?;
    shutdown.wait().await;
    nav.shutdown().await;
    Ok(())
}

/// Starts the navigator on an existing runtime (the binary's path; also usable by launchers).
pub fn start(mut rt: NodeRuntime, params: Params<NavigatorParams>) -> Result<NavigatorHandle, NavigatorError> {
    let p = params.get();
    write_tree_nodes_model(&p)?;
    let groot = GrootMonitor::bind(&p, rt.config().localhost_only)?;
    let to_pose: Arc<ToPoseServer> = Arc::new(rt.action_server::<NavigateToPose>("navigate_to_pose")?);
    let through: Arc<ThroughServer> = Arc::new(rt.action_server::<NavigateThroughPoses>("navigate_through_poses")?);
    let goal_sub = rt.subscription::<PoseStamped>("goal_pose", qos::default())?;
    // Nav2's bt_navigator sends itself a NavigateToPose goal for each goal_pose: so do we.
    let goal_pose_client = GoalPoseClient::new(&rt)?;
    let odom_sub = rt.subscription::<Odometry>(&p.odom_topic, qos::sensor_data())?;
    let obstacles_sub = rt.subscription::<ObstacleArray>(&p.obstacles_topic, qos::sensor_data())?;
    let clock = rt.clock();
    let cmd_vel = Arc::new(if p.enable_stamped_cmd_vel {
        ZeroCmdVel::Stamped(
            rt.publisher::<TwistStamped>(&p.cmd_vel_topic, qos::default())?,
            clock.clone(),
            p.robot_base_frame.clone(),
        )
    } else {
        ZeroCmdVel::Plain(rt.publisher::<Twist>(&p.cmd_vel_topic, qos::default())?)
    });
    let shutdown = rt.shutdown();
    let handle = tokio::runtime::Handle::current();
    let ros = RosLink::new(rt, handle.clone());
    let state = NavState::new();
    {
        let cmd_vel = cmd_vel.clone();
        state.set_stop_hook(Arc::new(move || cmd_vel.publish_zero()));
    }
    let (tx, rx) = mpsc::unbounded_channel();
    let mut tasks = Vec::new();

    // Goal and cancel receivers: accept and forward; the loop decides.
    {
        let (server, txc) = (to_pose.clone(), tx.clone());
        tasks.push(handle.spawn(async move {
            loop {
                let Ok(new) = server.receive_new_goal().await else {
                    continue;
                };
                let Some(goal) = server.get_new_goal(new.clone()) else {
                    continue;
                };
                let Ok(acc) = server.accept_goal(new).await else {
                    continue;
                };
                let Ok(exec) = server.start_executing_goal(acc).await else {
                    continue;
                };
                let _ = txc.send(Msg::Goal {
                    origin: Origin::ToPose(exec),
                    poses: vec![goal.pose],
                    behavior_tree: goal.behavior_tree,
                });
            }
        }));
        let (server, txc) = (to_pose.clone(), tx.clone());
        tasks.push(handle.spawn(async move {
            loop {
                if let Ok(c) = server.receive_cancel_request().await {
                    let _ = txc.send(Msg::Cancel(c, false));
                }
            }
        }));
    }
    {
        let (server, txc) = (through.clone(), tx.clone());
        let max_poses = params.clone();
        tasks.push(handle.spawn(async move {
            loop {
                let Ok(new) = server.receive_new_goal().await else { continue };
                let Some(goal) = server.get_new_goal(new.clone()) else { continue };
                let max = usize::try_from(max_poses.read().max_poses).unwrap_or(5);
                if goal.poses.goals.is_empty() || goal.poses.goals.len() > max {
                    tracing::warn!(
                        "navigate_through_poses: rejecting a goal with {} poses (1..={max} allowed, parameter max_poses)",
                        goal.poses.goals.len()
                    );
                    let _ = server.reject_goal(new).await;
                    continue;
                }
                let Ok(acc) = server.accept_goal(new).await else { continue };
                let Ok(exec) = server.start_executing_goal(acc).await else { continue };
                let _ = txc.send(Msg::Goal {
                    origin: Origin::Through(exec),
                    poses: goal.poses.goals,
                    behavior_tree: goal.behavior_tree,
                });
            }
        }));
        let (server, txc) = (through.clone(), tx.clone());
        tasks.push(handle.spawn(async move {
            loop {
                if let Ok(c) = server.receive_cancel_request().await {
                    let _ = txc.send(Msg::Cancel(c, true));
                }
            }
        }));
    }
    // goal_pose: a NavigateToPose goal (default tree) to our own server, as Nav2's, so the run
    // has feedback and status and `ros2 action` can cancel it. Sent from this task, never the loop.
    {
        tasks.push(handle.spawn(async move {
            let stream = goal_sub.async_stream();
            futures::pin_mut!(stream);
            while let Some(m) = stream.next().await {
                match m {
                    Ok((pose, _)) => goal_pose_client.send(pose).await,
                    Err(e) => tracing::warn!("goal_pose: {e}"),
                }
            }
        }));
    }
    {
        let state = state.clone();
        let frame = p.global_frame.clone();
        tasks.push(handle.spawn(async move {
            let stream = odom_sub.async_stream();
            futures::pin_mut!(stream);
            while let Some(m) = stream.next().await {
                let Ok((odom, _)) = m else { continue };
                let pose = odom.pose.pose;
                let v = odom.twist.twist.linear;
                let finite = [
                    pose.position.x,
                    pose.position.y,
                    pose.orientation.z,
                    pose.orientation.w,
                    v.x,
                    v.y,
                ]
                .iter()
                .all(|x| x.is_finite());
                if !finite {
                    tracing::warn!("odometry with NaN/inf dropped");
                    continue;
                }
                let mut d = state.lock();
                let frame_id = if odom.header.frame_id.is_empty() {
                    frame.clone()
                } else {
                    odom.header.frame_id
                };
                d.robot_pose = Some(PoseStamped {
                    header: interfaces::std_msgs::Header::new(odom.header.stamp, frame_id),
                    pose,
                });
                d.robot_speed_m_s = v.x.hypot(v.y);
            }
        }));
    }
    {
        let state = state.clone();
        tasks.push(handle.spawn(async move {
            let stream = obstacles_sub.async_stream();
            futures::pin_mut!(stream);
            while let Some(m) = stream.next().await {
                if let Ok((o, _)) = m {
                    state.set_obstacles(o);
                }
            }
        }));
    }

    let cx = NavContext {
        ros: Some(ros.clone()),
        state: state.clone(),
    };
    let mut factory = Factory::new();
    register_nodes(&mut factory, &cx);
    factory.set_clock(Arc::new(TreeClock(clock.clone())));
    let nav = Loop {
        params,
        factory,
        trees: HashMap::new(),
        groot,
        active: None,
        state: state.clone(),
        clock,
        to_pose,
        through,
        cmd_vel,
        _ros: ros,
    };
    let sd = shutdown.clone();
    let task = handle.spawn(async move {
        nav.run(rx, sd).await;
        for t in tasks {
            t.abort();
        }
    });
    Ok(NavigatorHandle { shutdown, state, task })
}

/// Writes [`crate::tree_nodes_model_xml`] (no built-ins, as the `tree_nodes_model` binary) to
/// `tree_nodes_model_file` when it is set.
fn write_tree_nodes_model(p: &NavigatorParams) -> Result<(), NavigatorError> {
    let path = &p.tree_nodes_model_file;
    if path.is_empty() {
        return Ok(());
    }
    std::fs::write(path, crate::tree_nodes_model_xml(false)).map_err(|e| NavigatorError::TreeNodesModel {
        path: path.clone(),
        reason: e.to_string(),
    })?;
    tracing::info!("TreeNodesModel of our nodes written to {path}");
    Ok(())
}

/// Groot2 live monitoring (`enable_groot_monitoring`): the publisher, bound once at start, and the
/// tree whose statuses it serves (the one the last goal runs; Nav2 re-attaches at each tree load).
#[derive(Debug)]
struct GrootMonitor {
    publisher: Groot2Publisher,
    watching: Option<(PathBuf, ObserverId)>,
}

impl GrootMonitor {
    /// Binds `groot_server_port` and the next port when enabled: on loopback when the node is
    /// loopback-only, else on every interface (BT.CPP's `tcp://*`, for a Groot2 on another machine).
    fn bind(p: &NavigatorParams, localhost_only: bool) -> Result<Option<Self>, Groot2Error> {
        if !p.enable_groot_monitoring {
            return Ok(None);
        }
        let settings = Groot2Settings {
            server_port: u16::try_from(p.groot_server_port).unwrap_or(0),
            bind_address: if localhost_only {
                std::net::Ipv4Addr::LOCALHOST.into()
            } else {
                std::net::Ipv4Addr::UNSPECIFIED.into()
            },
            ..Groot2Settings::default()
        };
        let publisher = Groot2Publisher::bind(settings)?;
        tracing::info!(
            "Groot2 monitoring on port {} (PUB {})",
            p.groot_server_port,
            p.groot_server_port + 1
        );
        Ok(Some(GrootMonitor {
            publisher,
            watching: None,
        }))
    }

    /// Serves the tree of `file` (a new tree id, so Groot2 fetches it) unless it already does;
    /// the previously served tree loses its observer.
    fn watch(&mut self, trees: &mut HashMap<PathBuf, Tree>, file: &FsPath, factory: &Factory) {
        if self.watching.as_ref().is_some_and(|(f, _)| f == file) {
            return;
        }
        if let Some((old, id)) = self.watching.take() {
            if let Some(t) = trees.get_mut(&old) {
                drop(t.remove_observer(id));
            }
        }
        if let Some(tree) = trees.get_mut(file) {
            let id = self.publisher.attach_to(tree, Some(factory));
            self.watching = Some((file.to_path_buf(), id));
        }
    }
}

struct Loop {
    params: Params<NavigatorParams>,
    factory: Factory,
    trees: HashMap<PathBuf, Tree>,
    groot: Option<GrootMonitor>,
    active: Option<Active>,
    state: NavState,
    clock: RosClock,
    to_pose: Arc<ToPoseServer>,
    through: Arc<ThroughServer>,
    cmd_vel: Arc<ZeroCmdVel>,
    _ros: RosLink,
}

impl Loop {
    async fn run(mut self, mut rx: mpsc::UnboundedReceiver<Msg>, shutdown: Shutdown) {
        let period = Duration::from_millis(u64::try_from(self.params.read().bt_loop_duration).unwrap_or(10));
        let mut interval = tokio::time::interval(period);
        interval.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
        let mut current_period = period;
        loop {
            tokio::select! {
                _ = shutdown.wait() => {
                    if self.active.is_some() {
                        self.finish(End::Aborted(NavigateToPoseResult::UNKNOWN, "bt_navigator shutting down".into()));
                    }
                    return;
                }
                m = rx.recv() => match m {
                    None => return,
                    Some(Msg::Goal { origin, poses, behavior_tree }) => self.on_goal(origin, poses, behavior_tree),
                    Some(Msg::Cancel(c, through)) => self.on_cancel(c, through).await,
                },
                _ = interval.tick() => {
                    self.tick();
                    // bt_loop_duration is tunable while running.
                    let p = Duration::from_millis(u64::try_from(self.params.read().bt_loop_duration).unwrap_or(10));
                    if p != current_period {
                        current_period = p;
                        interval = tokio::time::interval(p);
                        interval.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
                    }
                }
            }
        }
    }

    fn tree_file(&self, origin: &Origin, requested: &str) -> PathBuf {
        let p = self.params.read();
        if requested.trim().is_empty() {
            resolve_tree(if origin.is_through() {
                &p.default_nav_through_poses_bt_xml
            } else {
                &p.default_nav_to_pose_bt_xml
            })
        } else {
            resolve_tree(requested)
        }
    }

    fn load_code(origin: &Origin) -> u16 {
        if origin.is_through() {
            NavigateThroughPosesResult::FAILED_TO_LOAD_BEHAVIOR_TREE
        } else {
            NavigateToPoseResult::FAILED_TO_LOAD_BEHAVIOR_TREE
        }
    }

    fn on_goal(&mut self, origin: Origin, poses: Vec<PoseStamped>, behavior_tree: String) {
        let file = self.tree_file(&origin, &behavior_tree);
        if let Some(a) = &self.active {
            let same_kind = a.origin.is_through() == origin.is_through();
            if same_kind && a.tree_file != file {
                // Nav2: preemption with another tree is refused; the new goal is aborted.
                let msg = format!(
                    "preemption with another behavior tree ({}) refused: cancel the current goal first",
                    file.display()
                );
                tracing::warn!("{msg}");
                self.send_end(
                    &origin,
                    End::Aborted(Self::load_code(&origin), msg),
                    &Waypoints::new(&poses),
                );
                return;
            }
            if same_kind && !origin.is_through() {
                // Preemption in place: the old goal is aborted (as Nav2's action server does),
                // the blackboard goal changes and GoalUpdated fires.
                let old = std::mem::replace(&mut self.active.as_mut().expect("active").origin, origin);
                let active = self.active.as_mut().expect("active");
                active.poses.clone_from(&poses);
                let old_waypoints = std::mem::replace(&mut active.waypoints, Waypoints::new(&poses));
                self.send_end(&old, End::Aborted(0, "preempted by a new goal".into()), &old_waypoints);
                let key = self.params.read().goal_blackboard_id.clone();
                if let Some(tree) = self.trees.get_mut(&file) {
                    tree.set(&key, PosePort(poses[0].clone()));
                }
                self.state.set_goal(Some(poses[0].clone()), Vec::new());
                tracing::info!("goal preempted in place: {:?}", poses[0].pose.xy_yaw());
                return;
            }
            // Another kind of goal, or new poses for NavigateThroughPoses: restart the tree.
            let end = End::Aborted(0, "preempted by a new goal".into());
            self.finish(end);
        }
        // Load (or reuse) the tree.
        if !self.trees.contains_key(&file) {
            if !file.exists() {
                let msg = format!("behavior tree file {} does not exist", file.display());
                tracing::warn!("{msg}");
                self.send_end(
                    &origin,
                    End::Aborted(Self::load_code(&origin), msg),
                    &Waypoints::new(&poses),
                );
                return;
            }
            match self.factory.create_tree_from_file(&file, None) {
                Ok(t) => {
                    self.trees.insert(file.clone(), t);
                }
                Err(e) => {
                    let msg = format!("behavior tree {} failed to load:\n{e}", file.display());
                    tracing::warn!("{msg}");
                    self.send_end(
                        &origin,
                        End::Aborted(Self::load_code(&origin), msg),
                        &Waypoints::new(&poses),
                    );
                    return;
                }
            }
        }
        if let Some(g) = &mut self.groot {
            g.watch(&mut self.trees, &file, &self.factory);
        }
        let p = self.params.get();
        let Some(tree) = self.trees.get_mut(&file) else { return };
        tree.halt();
        tree.set(&p.goal_blackboard_id, PosePort(poses[0].clone()));
        tree.set(
            &p.goals_blackboard_id,
            GoalsPort(if origin.is_through() { poses.clone() } else { Vec::new() }),
        );
        tree.set(
            "server_timeout",
            Millis::from_ms(u64::try_from(p.default_server_timeout).unwrap_or(1000)),
        );
        tree.set(NUMBER_RECOVERIES, 0i32);
        for prefix in &p.error_code_name_prefixes {
            tree.set(&format!("{prefix}_error_code"), 0u16);
            tree.set(&format!("{prefix}_error_msg"), String::new());
        }
        tree.set(WAYPOINT_INDEX, -1i32);
        self.state.set_goal(
            Some(poses[0].clone()),
            if origin.is_through() { poses.clone() } else { Vec::new() },
        );
        let start_ns = self.clock.now_nanos();
        let btlog = if p.btlog_dir.is_empty() {
            None
        } else {
            let stem = file.file_stem().and_then(|s| s.to_str()).unwrap_or("tree");
            let path = FsPath::new(&p.btlog_dir).join(format!("{stem}_{start_ns}.btlog"));
            match bt_runtime::loggers::FileLogger2::for_tree(&path, tree, Some(&self.factory)) {
                Ok(logger) => Some(tree.add_observer(Box::new(logger))),
                Err(e) => {
                    tracing::warn!("no .btlog for this run ({}): {e}", path.display());
                    None
                }
            }
        };
        tracing::info!("navigating to {} pose(s) with {}", poses.len(), file.display());
        self.active = Some(Active {
            origin,
            tree_file: file,
            waypoints: Waypoints::new(&poses),
            poses,
            start_ns,
            last_feedback: None,
            btlog,
        });
    }

    async fn on_cancel(&mut self, c: ros2_client::action::CancelHandle, through: bool) {
        let active_id = self
            .active
            .as_ref()
            .filter(|a| a.origin.is_through() == through)
            .map(|a| a.origin.goal_id());
        let accept: Vec<GoalId> = c.goals().filter(|g| Some(*g) == active_id).collect();
        let r = if through {
            self.through
                .respond_to_cancel_requests(&c, accept.iter().copied())
                .await
        } else {
            self.to_pose
                .respond_to_cancel_requests(&c, accept.iter().copied())
                .await
        };
        if let Err(e) = r {
            tracing::warn!("cancel response: {e:?}");
        }
        if !accept.is_empty() {
            tracing::info!("goal canceled");
            self.finish(End::Canceled);
        }
    }

    /// Ends the active goal: halts the tree (cancels the leaves' goals), commands zero velocity
    /// unless it succeeded, and answers the client.
    fn finish(&mut self, end: End) {
        let Some(a) = self.active.take() else { return };
        if let Some(tree) = self.trees.get_mut(&a.tree_file) {
            tree.halt();
            // Dropping the logger flushes and closes the run's .btlog.
            if let Some(id) = a.btlog {
                drop(tree.remove_observer(id));
            }
        }
        if end != End::Succeeded {
            self.cmd_vel.publish_zero();
        }
        self.state.set_goal(None, Vec::new());
        self.send_end(&a.origin, end, &a.waypoints);
    }

    fn send_end(&self, origin: &Origin, end: End, waypoints: &Waypoints) {
        let (status, code, msg) = match &end {
            End::Succeeded => (GoalEndStatus::Succeeded, 0, String::new()),
            End::Aborted(c, m) => (GoalEndStatus::Aborted, *c, m.clone()),
            End::Canceled => (GoalEndStatus::Canceled, 0, String::new()),
        };
        tracing::info!("goal ended: {status:?} {code} {msg}");
        // Results go out from their own task: send_result_response waits for the result request.
        const RESULT_WAIT: Duration = Duration::from_secs(30);
        match origin {
            Origin::ToPose(h) => {
                let (s, h) = (self.to_pose.clone(), h.clone());
                let r = NavigateToPoseResult {
                    error_code: code,
                    error_msg: msg,
                };
                tokio::spawn(async move {
                    let _ = tokio::time::timeout(RESULT_WAIT, s.send_result_response(h, status, r)).await;
                });
            }
            Origin::Through(h) => {
                let (s, h) = (self.through.clone(), h.clone());
                let r = NavigateThroughPosesResult {
                    error_code: code,
                    error_msg: msg,
                    waypoint_statuses: waypoints.finish(&end),
                };
                tokio::spawn(async move {
                    let _ = tokio::time::timeout(RESULT_WAIT, s.send_result_response(h, status, r)).await;
                });
            }
        }
    }

    /// The lowest non-zero `<prefix>_error_code` and its message (Nav2 Jazzy's rule).
    fn failing_code(&self, tree: &Tree) -> Option<(u16, String)> {
        let p = self.params.read();
        p.error_code_name_prefixes
            .iter()
            .filter_map(|prefix| {
                let code: u16 = tree.get(&format!("{prefix}_error_code"))?;
                let msg: String = tree.get(&format!("{prefix}_error_msg")).unwrap_or_default();
                (code != 0).then_some((code, msg))
            })
            .min_by_key(|(c, _)| *c)
    }

    fn tick(&mut self) {
        let Some(a) = &self.active else { return };
        let file = a.tree_file.clone();
        let through = a.origin.is_through();
        let Some(tree) = self.trees.get_mut(&file) else { return };
        let status = tree.tick_once();
        if through {
            let index = tree.get::<i32>(WAYPOINT_INDEX).and_then(|i| usize::try_from(i).ok());
            if let Some(a) = self.active.as_mut() {
                a.waypoints.advance(index);
            }
        }
        match status {
            Ok(NodeStatus::Running) => self.feedback(),
            Ok(NodeStatus::Success) => self.finish(End::Succeeded),
            Ok(_) => {
                let (code, msg) = self
                    .trees
                    .get(&file)
                    .and_then(|t| self.failing_code(t))
                    .unwrap_or_else(|| {
                        let c = if through {
                            NavigateThroughPosesResult::UNKNOWN
                        } else {
                            NavigateToPoseResult::UNKNOWN
                        };
                        (c, "the behavior tree failed".into())
                    });
                self.finish(End::Aborted(code, msg));
            }
            Err(e) => {
                let c = if through {
                    NavigateThroughPosesResult::UNKNOWN
                } else {
                    NavigateToPoseResult::UNKNOWN
                };
                self.finish(End::Aborted(c, format!("behavior tree error: {e}")));
            }
        }
    }

    fn feedback(&mut self) {
        const FEEDBACK_PERIOD: Duration = Duration::from_millis(50);
        let Some(a) = self.active.as_mut() else { return };
        if a.last_feedback.is_some_and(|t| t.elapsed() < FEEDBACK_PERIOD) {
            return;
        }
        a.last_feedback = Some(Instant::now());
        let Some(tree) = self.trees.get(&a.tree_file) else {
            return;
        };
        let p = self.params.read();
        let (robot, speed) = {
            let d = self.state.lock();
            (d.robot_pose.clone(), d.robot_speed_m_s)
        };
        let goal: Option<PosePort> = tree.get(&p.goal_blackboard_id);
        let path: Option<PathPort> = tree.get(&p.path_blackboard_id);
        let current = robot.clone().unwrap_or_default();
        let mut distance = match (&robot, &goal) {
            (Some(r), Some(g)) => path_remaining(r, &g.0, path.as_ref().map(|p| &p.0.poses[..])),
            _ => 0.0,
        };
        let mut poses_remaining = 1usize;
        if a.origin.is_through() {
            // The tree's waypoint index; for a tree that writes none, the goal's place in the list.
            let current = a
                .waypoints
                .current
                .or_else(|| goal.as_ref().and_then(|g| a.poses.iter().position(|q| *q == g.0)));
            if let Some(i) = current {
                poses_remaining = a.poses.len() - i;
                distance += a.poses[i..]
                    .windows(2)
                    .map(|w| planar_distance(&w[0], &w[1]))
                    .sum::<f64>();
            }
        }
        let eta = if speed > 0.01 { distance / speed } else { 0.0 };
        let nav_time = RosDuration::from_nanos(self.clock.now_nanos() - a.start_ns);
        let recoveries = i16::try_from(tree.get::<i32>(NUMBER_RECOVERIES).unwrap_or(0)).unwrap_or(i16::MAX);
        match &a.origin {
            Origin::ToPose(h) => {
                let fb = NavigateToPoseFeedback {
                    current_pose: current,
                    navigation_time: nav_time,
                    estimated_time_remaining: RosDuration::from_secs_f64(eta),
                    number_of_recoveries: recoveries,
                    distance_remaining: distance as f32,
                };
                let (s, h) = (self.to_pose.clone(), h.clone());
                tokio::spawn(async move {
                    let _ = s.publish_feedback(h, fb).await;
                });
            }
            Origin::Through(h) => {
                let fb = NavigateThroughPosesFeedback {
                    current_pose: current,
                    navigation_time: nav_time,
                    estimated_time_remaining: RosDuration::from_secs_f64(eta),
                    number_of_recoveries: recoveries,
                    distance_remaining: distance as f32,
                    number_of_poses_remaining: i16::try_from(poses_remaining).unwrap_or(i16::MAX),
                    waypoint_statuses: a.waypoints.statuses.clone(),
                };
                let (s, h) = (self.through.clone(), h.clone());
                tokio::spawn(async move {
                    let _ = s.publish_feedback(h, fb).await;
                });
            }
        }
    }
}

/// How long a `goal_pose` message waits for our own `navigate_to_pose` to match and accept it.
const GOAL_POSE_SEND_TIMEOUT: Duration = Duration::from_secs(5);

/// The navigator's own NavigateToPose client for `goal_pose` messages, on a node of its own,
/// `<name>_goal_pose_client` in the navigator's namespace and domain (as Nav2's navigator has a
/// client node): two nodes on one DDS participant do not reach each other on loopback.
struct GoalPoseClient {
    rt: NodeRuntime,
    client: ActionClientOf<NavigateToPose>,
}

impl GoalPoseClient {
    fn new(nav: &NodeRuntime) -> Result<Self, NavigatorError> {
        let action = nav.resolve("navigate_to_pose")?;
        let mut config = nav.config().clone();
        config.name = format!("{}_goal_pose_client", nav.name());
        // The parameters are the navigator's, and the action name is already resolved.
        config.param_sources.clear();
        config.params.clear();
        config.remaps.clear();
        let (mut rt, _) = NodeRuntime::new::<NoParams>(config)?;
        let client = rt.action_client::<NavigateToPose>(&action)?;
        Ok(GoalPoseClient { rt, client })
    }

    /// Sends `pose` with the default tree to `navigate_to_pose`: from there it is a goal like any
    /// client's (feedback, status, cancel, preemption in place). Waits, in 10 ms polls
    /// (ros2-client's graph waits can miss events), for the server's status and feedback
    /// publishers and its goal service to match, then for the acceptance, at most
    /// [`GOAL_POSE_SEND_TIMEOUT`]. Requests no result: nobody reads it, and a ros2-client client
    /// must not have two result requests outstanding.
    async fn send(&self, pose: PoseStamped) {
        let deadline = Instant::now() + GOAL_POSE_SEND_TIMEOUT;
        let node = self.rt.node();
        let matched = || {
            self.client.status_subscription().get_publisher_count(node) > 0
                && self.client.feedback_subscription().get_publisher_count(node) > 0
                && self
                    .client
                    .goal_client()
                    .wait_for_service(node)
                    .now_or_never()
                    .is_some()
        };
        let (x, y, _) = pose.pose.xy_yaw();
        while !matched() {
            if Instant::now() >= deadline {
                tracing::warn!("goal_pose ({x:.2}, {y:.2}) dropped: navigate_to_pose not matched within {GOAL_POSE_SEND_TIMEOUT:?}");
                return;
            }
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
        let goal = NavigateToPoseGoal {
            pose,
            behavior_tree: String::new(),
        };
        let left = deadline.saturating_duration_since(Instant::now());
        match tokio::time::timeout(left, self.client.async_send_goal(goal)).await {
            Ok(Ok((id, r))) if r.accepted => {
                tracing::info!("goal_pose ({x:.2}, {y:.2}) sent as navigate_to_pose goal {id:?}")
            }
            Ok(Ok(_)) => tracing::warn!("goal_pose ({x:.2}, {y:.2}): navigate_to_pose rejected the goal"),
            Ok(Err(e)) => tracing::warn!("goal_pose ({x:.2}, {y:.2}) not sent: {e:?}"),
            Err(_) => tracing::warn!(
                "goal_pose ({x:.2}, {y:.2}): no answer from navigate_to_pose within {GOAL_POSE_SEND_TIMEOUT:?}"
            ),
        }
    }
}

/// Distance left (m): along `path` from its pose nearest to the robot when the path ends at the
/// goal, else straight to the goal.
fn path_remaining(robot: &PoseStamped, goal: &PoseStamped, path: Option<&[PoseStamped]>) -> f64 {
    let straight = planar_distance(robot, goal);
    let Some(poses) = path.filter(|p| p.len() >= 2) else {
        return straight;
    };
    let Some(last) = poses.last() else { return straight };
    if planar_distance(last, goal) > 0.5 {
        return straight; // the path is for another goal
    }
    let nearest = poses
        .iter()
        .enumerate()
        .min_by(|a, b| planar_distance(robot, a.1).total_cmp(&planar_distance(robot, b.1)))
        .map_or(0, |(i, _)| i);
    planar_distance(robot, &poses[nearest])
        + poses[nearest..]
            .windows(2)
            .map(|w| planar_distance(&w[0], &w[1]))
            .sum::<f64>()
}

#[cfg(test)]
mod tests {
    use super::*;
    use params::Params;

    fn pose(x: f64, y: f64) -> PoseStamped {
        PoseStamped::from_xy_yaw("odom", Default::default(), x, y, 0.0)
    }

    #[test]
    fn groot_monitoring_follows_the_tree_of_each_goal() {
        let none = NavigatorParams::default();
        assert!(!none.enable_groot_monitoring && none.groot_server_port == 1667);
        assert!(GrootMonitor::bind(&none, true).unwrap().is_none());
        let p = NavigatorParams {
            enable_groot_monitoring: true,
            groot_server_port: 47362,
            ..NavigatorParams::default()
        };
        let mut g = GrootMonitor::bind(&p, true).unwrap().expect("enabled");
        let e = NavigatorError::from(GrootMonitor::bind(&p, true).unwrap_err()).to_string();
        assert!(e.contains("groot_server_port") && e.contains("47362"), "{e}");

        let factory = crate::factory(&crate::NavContext::offline());
        let (a, b) = (
            trees_dir().join("navigate_paper.xml"),
            trees_dir().join("navigate_w_global_route.xml"),
        );
        let mut trees = HashMap::new();
        for f in [&a, &b] {
            trees.insert(f.clone(), factory.create_tree_from_file(f, None).unwrap());
        }
        g.watch(&mut trees, &a, &factory);
        let (_, id_a) = g.watching.clone().unwrap();
        g.watch(&mut trees, &a, &factory); // the same tree again: still attached, not twice
        assert_eq!(g.watching.as_ref().map(|w| w.1), Some(id_a));
        g.watch(&mut trees, &b, &factory);
        assert_eq!(g.watching.as_ref().map(|w| &w.0), Some(&b));
        let tree_a = trees.get_mut(&a).unwrap();
        assert!(
            tree_a.remove_observer(id_a).is_none(),
            "the first tree lost its observer"
        );
        let (_, id_b) = g.watching.clone().unwrap();
        assert!(trees.get_mut(&b).unwrap().remove_observer(id_b).is_some());
    }

    #[test]
    fn tree_nodes_model_file_gets_the_binarys_model_or_an_error_naming_it() {
        let none = NavigatorParams::default();
        assert!(none.tree_nodes_model_file.is_empty());
        write_tree_nodes_model(&none).unwrap();
        let file = std::env::temp_dir().join(format!("omninav_tree_nodes_model_{}.xml", std::process::id()));
        let p = NavigatorParams {
            tree_nodes_model_file: file.display().to_string(),
            ..NavigatorParams::default()
        };
        write_tree_nodes_model(&p).unwrap();
        let xml = std::fs::read_to_string(&file).unwrap();
        std::fs::remove_file(&file).unwrap();
        assert_eq!(xml, crate::tree_nodes_model_xml(false));
        for id in ["ComputePathToPose", "ReachPose", "LoopPoses", "PoseIsFeasible"] {
            assert!(xml.contains(&format!("ID=\"{id}\"")), "{id} missing:\n{xml}");
        }
        let bad = NavigatorParams {
            tree_nodes_model_file: "/nonexistent/dir/nodes.xml".into(),
            ..NavigatorParams::default()
        };
        let e = write_tree_nodes_model(&bad).unwrap_err().to_string();
        assert!(
            e.contains("tree_nodes_model_file") && e.contains("/nonexistent/dir/nodes.xml"),
            "{e}"
        );
    }

    #[test]
    fn waypoints_passed_are_completed_jumped_skipped_and_the_failing_one_failed() {
        let poses: Vec<_> = (0..5).map(|i| pose(f64::from(i), 0.0)).collect();
        let status = |w: &[WaypointStatus]| w.iter().map(|s| s.waypoint_status).collect::<Vec<_>>();
        let (p, c, s, f) = (
            WaypointStatus::PENDING,
            WaypointStatus::COMPLETED,
            WaypointStatus::SKIPPED,
            WaypointStatus::FAILED,
        );
        let mut w = Waypoints::new(&poses);
        assert_eq!(status(&w.statuses), [p; 5]);
        assert_eq!(w.statuses[3].waypoint_index, 3);
        assert_eq!(w.statuses[3].waypoint_pose, poses[3]);
        w.advance(None); // the tree has not handed out a pose yet
        w.advance(Some(1)); // pose 0 was within skip_within
        w.advance(Some(1));
        w.advance(Some(3)); // 1 reached, 2 jumped over
        assert_eq!(status(&w.statuses), [s, c, s, p, p]);
        w.advance(Some(9)); // out of range: ignored
        assert_eq!(w.current, Some(3));

        let failed = w.finish(&End::Aborted(9202, "stalled".into()));
        assert_eq!(status(&failed), [s, c, s, f, p]);
        assert_eq!((failed[3].error_code, failed[3].error_msg.as_str()), (9202, "stalled"));
        assert!(failed
            .iter()
            .filter(|x| x.waypoint_index != 3)
            .all(|x| x.error_code == 0));
        assert_eq!(status(&w.finish(&End::Canceled)), [s, c, s, p, p]);
        assert_eq!(status(&w.finish(&End::Aborted(0, "preempted".into()))), [s, c, s, p, p]);
        assert_eq!(status(&w.finish(&End::Succeeded)), [s, c, s, c, c]);
        // A global recovery restarts the loop at an earlier pose: what was passed stays passed.
        w.advance(Some(0));
        w.advance(Some(4));
        assert_eq!(status(&w.statuses), [c, c, s, s, p]);
        // A tree failing before any pose: the first pending pose is the one that failed.
        let early = Waypoints::new(&poses).finish(&End::Aborted(9101, "load".into()));
        assert_eq!(status(&early), [f, p, p, p, p]);
    }

    #[test]
    fn defaults_validate_and_point_at_shipped_trees() {
        let p = Params::<NavigatorParams>::defaults().unwrap().get();
        assert!(FsPath::new(&p.default_nav_to_pose_bt_xml).exists());
        assert!(FsPath::new(&p.default_nav_through_poses_bt_xml).exists());
        assert_eq!(p.bt_loop_duration, 10);
    }

    #[test]
    fn a_missing_default_tree_is_a_start_up_error_naming_it() {
        let e = Params::<NavigatorParams>::with_overrides(&[(
            "default_nav_to_pose_bt_xml".into(),
            params::ParameterValue::String("/nonexistent/tree.xml".into()),
            "test".into(),
        )])
        .unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("default_nav_to_pose_bt_xml") && text.contains("/nonexistent/tree.xml"),
            "{text}"
        );
        // A bare name of a shipped tree resolves against trees_dir().
        let ok = Params::<NavigatorParams>::with_overrides(&[(
            "default_nav_to_pose_bt_xml".into(),
            params::ParameterValue::String("navigate_w_global_route.xml".into()),
            "test".into(),
        )]);
        assert!(ok.is_ok());
    }

    #[test]
    fn bad_parameters_name_the_key_and_range() {
        let e = Params::<NavigatorParams>::with_overrides(&[(
            "bt_loop_duration".into(),
            params::ParameterValue::Integer(0),
            "test".into(),
        )])
        .unwrap_err();
        assert!(
            e.to_string().contains("bt_loop_duration") && e.to_string().contains("[1, 1000]"),
            "{e}"
        );
    }

    #[test]
    fn distance_follows_the_path_when_it_leads_to_the_goal() {
        let path = [pose(0.0, 0.0), pose(0.0, 1.0), pose(1.0, 1.0)];
        assert!((path_remaining(&pose(0.0, 0.0), &pose(1.0, 1.0), Some(&path)) - 2.0).abs() < 1e-9);
        // a path for another goal is ignored
        assert!((path_remaining(&pose(0.0, 0.0), &pose(3.0, 4.0), Some(&path)) - 5.0).abs() < 1e-9);
    }
}
