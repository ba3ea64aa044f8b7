//! The `nmpc_controller` ROS 2 node: a thin adapter that feeds odometry and obstacles into the
//! ReachPose executor, steps it at the sampling time, publishes `cmd_vel` / `local_plan`, and
//! serves the `reach_pose` and `compute_path_to_pose` actions (results are sent from spawned
//! tasks: ros2-client's `send_result_response` waits for the client's result request). A
//! canceled compute_path_to_pose stops its rollout at the next control step and ends CANCELED.

use super::config::{CheckedSettings, NmpcNodeParams};
use super::controller::{ControlOutcome, ControlStep, Controller, FailureKind, NmpcController};
use super::executor::{Feedback, GoalEnd, ReachGoal, ReachPoseError, ReachPoseExecutor, Tick};
use super::planner::{plan_path, PlanError, Planner};
use crate::Nmpc;
use futures::StreamExt;
use interfaces::builtin_interfaces::Duration as RosDuration;
use interfaces::geometry_msgs::{PoseStamped, Twist, TwistStamped};
use interfaces::nav2_msgs::{
    ComputePathToPose, ComputePathToPoseFeedback, ComputePathToPoseGoal, ComputePathToPoseResult,
};
use interfaces::nav_msgs::{Odometry, Path};
use interfaces::omninav_msgs::{Obstacle, ObstacleArray, ReachPose, ReachPoseFeedback, ReachPoseGoal, ReachPoseResult};
use interfaces::std_msgs::Header;
use interfaces::{quaternion_to_yaw, GoalId};
use mecanum_base::MecanumGeometry;
use params::{qos, NodeConfig, NodeRuntime, ParamError, Params, RosClock, RuntimeError, Shutdown};
use ros2_client::action::{AsyncActionServer, ExecutingGoalHandle, GoalEndStatus};
use ros2_client::Publisher;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Duration;
use thiserror::Error;
use tokio::sync::{mpsc, oneshot};

/// Why the node could not start or stopped.
#[derive(Debug, Error)]
pub enum NodeError {
    /// Node runtime (DDS, names, parameters at start-up).
    #[error(transparent)]
    Runtime(#[from] RuntimeError),
    /// A parameter combination the NMPC refuses.
    #[error(transparent)]
    Param(#[from] ParamError),
}

type ReachServer = AsyncActionServer<ReachPoseGoal, ReachPoseResult, ReachPoseFeedback>;
type PlanServer = AsyncActionServer<ComputePathToPoseGoal, ComputePathToPoseResult, ComputePathToPoseFeedback>;

/// Header frame of a stamped `cmd_vel` (the node has no robot base frame parameter; REP-105's name).
const CMD_VEL_FRAME: &str = "base_link";

/// The `cmd_vel` publisher, of the type `enable_stamped_cmd_vel` chose at start-up.
enum CmdVel {
    Plain(Publisher<Twist>),
    Stamped(Publisher<TwistStamped>),
}

/// How long a finished goal's result waits for the client's result request before it is dropped.
const RESULT_WAIT: Duration = Duration::from_secs(60);

enum GoalEvent {
    Feedback(ReachPoseFeedback),
    End(GoalEndStatus, ReachPoseResult),
}

struct ActiveGoal {
    id: GoalId,
    events: mpsc::UnboundedSender<GoalEvent>,
}

/// A compute_path_to_pose goal being planned (or waiting for the planner).
struct PlanGoal {
    id: GoalId,
    /// Set by an accepted cancel; read by the planning thread between control steps.
    cancel: Arc<AtomicBool>,
    /// Fired once the cancel response is sent, so the goal is CANCELING before it ends CANCELED.
    answered: Option<oneshot::Sender<()>>,
}

/// How long a canceled plan waits for its cancel response to go out before ending anyway.
const CANCEL_ANSWER_WAIT: Duration = Duration::from_secs(5);

struct Core {
    executor: ReachPoseExecutor,
    controller: NmpcController,
    params: NmpcNodeParams,
    known: Vec<[f64; 3]>,
    /// The latest ObstacleArray's circles, each with whether it was sensed (SOURCE_SCAN).
    detected: Vec<([f64; 3], bool)>,
    detected_at_s: f64,
    active: Option<ActiveGoal>,
    odom_frame_warned: bool,
}

impl Core {
    /// Known circles plus the detected ones while they are fresh.
    fn circles(&self, now_s: f64) -> Vec<[f64; 3]> {
        let mut c = self.known.clone();
        if now_s - self.detected_at_s <= self.params.obstacle_timeout_s {
            let p = &self.params;
            c.extend(
                self.detected
                    .iter()
                    .map(|&(circle, sensed)| if sensed { p.sensed_circle(circle) } else { circle }),
            );
        }
        c
    }
}

struct Shared {
    core: Mutex<Core>,
    planner: Mutex<NmpcController>,
    plan_goals: Mutex<Vec<PlanGoal>>,
    cmd_vel: CmdVel,
    local_plan: Publisher<Path>,
    plan: Publisher<Path>,
    clock: RosClock,
    frame: String,
}

impl Shared {
    fn core(&self) -> MutexGuard<'_, Core> {
        self.core.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn plan_goals(&self) -> MutexGuard<'_, Vec<PlanGoal>> {
        self.plan_goals.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn publish_twist(&self, t: Twist) {
        // Display only: the error carries the whole message (see the notes on ros2-client).
        let sent = match &self.cmd_vel {
            CmdVel::Plain(p) => p.publish(t).map_err(|e| e.to_string()),
            CmdVel::Stamped(p) => p
                .publish(TwistStamped {
                    header: Header::new(self.clock.now(), CMD_VEL_FRAME),
                    twist: t,
                })
                .map_err(|e| e.to_string()),
        };
        if let Err(e) = sent {
            tracing::warn!("cmd_vel not published: {e}");
        }
    }

    fn publish_zero(&self) {
        self.publish_twist(Twist::default());
    }

    fn path_msg(&self, poses: &[[f64; 3]]) -> Path {
        let stamp = self.clock.now();
        Path {
            header: Header::new(stamp, self.frame.as_str()),
            poses: poses
                .iter()
                .map(|p| PoseStamped::from_xy_yaw(&self.frame, stamp, p[0], p[1], p[2]))
                .collect(),
        }
    }

    fn pose_msg(&self, p: Option<[f64; 3]>) -> PoseStamped {
        match p {
            Some(p) => PoseStamped::from_xy_yaw(&self.frame, self.clock.now(), p[0], p[1], p[2]),
            None => PoseStamped {
                header: Header::new(self.clock.now(), self.frame.as_str()),
                ..Default::default()
            },
        }
    }
}

/// Starts the node from `config` (its own DDS participant) and serves until `shutdown` triggers.
/// For tests and `omninav demo`: `run_nmpc_controller(NodeConfig::new("nmpc_controller", domain), shutdown)`.
pub async fn run_nmpc_controller(config: NodeConfig, shutdown: Shutdown) -> Result<(), NodeError> {
    let (rt, params) = NodeRuntime::new::<NmpcNodeParams>(config)?;
    serve(rt, params, shutdown).await
}

/// Serves the node on an existing runtime until `shutdown` (or the runtime's own shutdown,
/// SIGINT/SIGTERM for a binary) triggers. Commands zero on the way out.
pub async fn serve(mut rt: NodeRuntime, params: Params<NmpcNodeParams>, shutdown: Shutdown) -> Result<(), NodeError> {
    let p = params.get();
    let checked = p.checked()?;
    let controller = NmpcController::new(new_nmpc(&checked)?);
    let planner = NmpcController::new(new_nmpc(&checked)?);
    let executor = ReachPoseExecutor::new(checked.executor).map_err(|e| NmpcNodeParams::executor_error(&e))?;
    // The type is fixed for the node's life: `enable_stamped_cmd_vel` is read-only after start-up.
    let cmd_vel = if p.enable_stamped_cmd_vel {
        CmdVel::Stamped(rt.publisher::<TwistStamped>("cmd_vel", qos::default())?)
    } else {
        CmdVel::Plain(rt.publisher::<Twist>("cmd_vel", qos::default())?)
    };
    let local_plan = rt.publisher::<Path>("local_plan", qos::reliable(1))?;
    let plan = rt.publisher::<Path>("plan", qos::latched())?;
    let odom = rt.subscription::<Odometry>("odom", qos::sensor_data())?;
    let obstacles = rt.subscription::<ObstacleArray>("obstacles", qos::sensor_data())?;
    let reach: Arc<ReachServer> = Arc::new(rt.action_server::<ReachPose>("reach_pose")?);
    let compute: Arc<PlanServer> = Arc::new(rt.action_server::<ComputePathToPose>("compute_path_to_pose")?);
    let shared = Arc::new(Shared {
        core: Mutex::new(Core {
            executor,
            controller,
            known: p.known_circles(),
            params: p.clone(),
            detected: Vec::new(),
            detected_at_s: f64::NEG_INFINITY,
            active: None,
            odom_frame_warned: false,
        }),
        planner: Mutex::new(planner),
        plan_goals: Mutex::new(Vec::new()),
        cmd_vel,
        local_plan,
        plan,
        clock: rt.clock(),
        frame: p.global_frame.clone(),
    });
    tracing::info!(
        "nmpc_controller up: N = {}, dt = {} s, frame {}, {} known obstacles, cmd_vel {}",
        p.horizon,
        p.dt_s,
        p.global_frame,
        p.known_obstacles.len() / 3,
        if p.enable_stamped_cmd_vel {
            "TwistStamped"
        } else {
            "Twist"
        }
    );

    let rt_shutdown = rt.shutdown();
    let stop = async {
        tokio::select! {
            _ = shutdown.wait() => {},
            _ = rt_shutdown.wait() => {},
        }
    };
    tokio::select! {
        _ = stop => {},
        _ = odom_loop(&shared, &odom) => {},
        _ = obstacle_loop(&shared, &obstacles) => {},
        _ = param_loop(&shared, &params) => {},
        _ = control_loop(&shared) => {},
        _ = reach_goal_loop(&shared, &reach) => {},
        _ = reach_cancel_loop(&shared, &reach) => {},
        _ = plan_goal_loop(&shared, &compute) => {},
        _ = plan_cancel_loop(&shared, &compute) => {},
    }
    // Stop the planning threads (they would run on to their budget), leave the robot standing,
    // end the running goal.
    for g in shared.plan_goals().iter() {
        g.cancel.store(true, Ordering::SeqCst);
    }
    let active = {
        let mut core = shared.core();
        core.executor.cancel();
        core.active.take()
    };
    shared.publish_zero();
    if let Some(a) = active {
        let _ = a.events.send(GoalEvent::End(
            GoalEndStatus::Aborted,
            ReachPoseResult {
                error_code: ReachPoseResult::UNKNOWN,
                error_msg: "nmpc_controller shutting down".into(),
                ..Default::default()
            },
        ));
        // Give the goal task a moment to deliver the result.
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    drop(rt);
    Ok(())
}

fn new_nmpc(c: &CheckedSettings) -> Result<Nmpc, ParamError> {
    Nmpc::new(c.nmpc.clone(), c.geometry).map_err(|e| ParamError::invalid("nmpc", e.to_string()))
}

async fn odom_loop(shared: &Shared, sub: &ros2_client::Subscription<Odometry>) {
    let mut stream = std::pin::pin!(sub.async_stream());
    while let Some(r) = stream.next().await {
        let msg = match r {
            Ok((m, _)) => m,
            Err(e) => {
                tracing::warn!("odom read error: {e}");
                continue;
            }
        };
        let pose = [
            msg.pose.pose.position.x,
            msg.pose.pose.position.y,
            quaternion_to_yaw(&msg.pose.pose.orientation),
        ];
        let now = shared.clock.now_s();
        let mut core = shared.core();
        if !msg.header.frame_id.is_empty() && msg.header.frame_id != shared.frame && !core.odom_frame_warned {
            core.odom_frame_warned = true;
            tracing::warn!(
                "odom is in frame `{}`, the controller's global_frame is `{}`: using it as is",
                msg.header.frame_id,
                shared.frame
            );
        }
        if let Err(e) = core.executor.on_odometry(now, pose) {
            tracing::warn!("{e}");
        }
    }
}

async fn obstacle_loop(shared: &Shared, sub: &ros2_client::Subscription<ObstacleArray>) {
    let mut stream = std::pin::pin!(sub.async_stream());
    while let Some(r) = stream.next().await {
        let msg = match r {
            Ok((m, _)) => m,
            Err(e) => {
                tracing::warn!("obstacles read error: {e}");
                continue;
            }
        };
        if !msg.header.frame_id.is_empty() && msg.header.frame_id != shared.frame {
            tracing::warn!(
                "obstacles in frame `{}` dropped: expected `{}`",
                msg.header.frame_id,
                shared.frame
            );
            continue;
        }
        let circles: Vec<([f64; 3], bool)> = msg
            .obstacles
            .iter()
            .map(|o| ([o.x, o.y, o.radius], o.source == Obstacle::SOURCE_SCAN))
            .collect();
        if let Some((c, _)) = circles
            .iter()
            .find(|(c, _)| !c.iter().all(|v| v.is_finite()) || c[2] < 0.0)
        {
            tracing::warn!("obstacles dropped: circle {c:?} is not finite or has a negative radius");
            continue;
        }
        let now = shared.clock.now_s();
        let mut core = shared.core();
        core.detected = circles;
        core.detected_at_s = now;
    }
}

/// Applies accepted parameter changes. `Params` already refused every set whose NMPC settings,
/// geometry or executor settings their consumers would refuse (`NmpcNodeParams::validate` runs
/// the same checks), so an error here is a gap in that check: logged as a bug, and the part that
/// refused keeps its previous settings.
async fn param_loop(shared: &Shared, params: &Params<NmpcNodeParams>) {
    let mut rx = params.subscribe();
    while rx.changed().await.is_ok() {
        let p = params.get();
        let c = match p.checked() {
            Ok(c) => c,
            Err(e) => {
                tracing::error!("bug: stored parameters fail their own check, not applied: {e}");
                continue;
            }
        };
        // A new geometry needs a new solver; anything else is updated in the kept one.
        let apply = |ctl: &mut NmpcController| -> Result<(), String> {
            if *ctl.nmpc.geometry() != c.geometry {
                *ctl = NmpcController::new(new_nmpc(&c).map_err(|e| e.to_string())?);
                Ok(())
            } else {
                ctl.nmpc.set_settings(c.nmpc.clone()).map_err(|e| e.to_string())
            }
        };
        {
            let mut core = shared.core();
            if let Err(e) = apply(&mut core.controller) {
                tracing::error!("bug: validated parameters refused by the NMPC: {e}");
            }
            if let Err(e) = core.executor.set_settings(c.executor.clone()) {
                tracing::error!("bug: validated parameters refused by the executor: {e}");
            }
            core.known = p.known_circles();
            core.params = p.clone();
            let mut planner = shared.planner.lock().unwrap_or_else(|e| e.into_inner());
            if let Err(e) = apply(&mut planner) {
                tracing::error!("bug: validated parameters refused by the planner's NMPC: {e}");
            }
        }
        tracing::info!("parameters updated (version {})", params.version());
    }
    std::future::pending::<()>().await;
}

fn feedback_msg(shared: &Shared, f: &Feedback) -> ReachPoseFeedback {
    ReachPoseFeedback {
        current_pose: shared.pose_msg(Some(f.current_pose)),
        distance_remaining: f.distance_remaining_m as f32,
        yaw_remaining: f.yaw_remaining_rad as f32,
        solve_time: f.solve_time_s as f32,
        solver_iterations: f.iterations,
    }
}

fn end_result(shared: &Shared, end: &GoalEnd, final_pose: Option<[f64; 3]>) -> (GoalEndStatus, ReachPoseResult) {
    let final_pose = shared.pose_msg(final_pose);
    match end {
        GoalEnd::Succeeded => (
            GoalEndStatus::Succeeded,
            ReachPoseResult {
                error_code: 0,
                error_msg: String::new(),
                final_pose,
            },
        ),
        GoalEnd::Aborted(code, msg) => (
            GoalEndStatus::Aborted,
            ReachPoseResult {
                error_code: code.code(),
                error_msg: msg.clone(),
                final_pose,
            },
        ),
        GoalEnd::Canceled => (
            GoalEndStatus::Canceled,
            ReachPoseResult {
                error_code: 0,
                error_msg: "canceled".into(),
                final_pose,
            },
        ),
    }
}

/// Steps the executor every `dt` of the node's clock.
async fn control_loop(shared: &Shared) {
    let mut next_ns = shared.clock.now_nanos();
    loop {
        shared.clock.sleep_until_nanos(next_ns).await;
        let now_ns = shared.clock.now_nanos();
        let now = now_ns as f64 * 1e-9;
        let dt_ns;
        {
            let mut core = shared.core();
            dt_ns = (core.params.dt_s * 1e9) as i64;
            let circles = core.circles(now);
            let Core {
                executor, controller, ..
            } = &mut *core;
            let tick = executor.step(now, controller, &circles);
            match tick {
                Tick::Idle => {}
                Tick::WaitingForOdometry => shared.publish_zero(),
                Tick::Drive { wheels_rad_s, feedback } => {
                    let b = controller.geometry().forward(&wheels_rad_s);
                    shared.publish_twist(Twist::planar(b.vx_m_s, b.vy_m_s, b.wz_rad_s));
                    let prediction = controller.prediction();
                    if let Err(e) = shared.local_plan.publish(shared.path_msg(&prediction)) {
                        tracing::debug!("local_plan not published: {e}");
                    }
                    if let Some(a) = &core.active {
                        let _ = a.events.send(GoalEvent::Feedback(feedback_msg(shared, &feedback)));
                    }
                }
                Tick::Done { end, final_pose } => {
                    shared.publish_zero();
                    tracing::info!("reach_pose ended: {end:?}");
                    if let Some(a) = core.active.take() {
                        let (status, result) = end_result(shared, &end, final_pose);
                        let _ = a.events.send(GoalEvent::End(status, result));
                    }
                }
            }
        }
        // Next tick on the period grid; re-phase when late by more than a period.
        next_ns += dt_ns.max(1_000_000);
        if shared.clock.now_nanos() - next_ns > dt_ns {
            next_ns = shared.clock.now_nanos();
        }
    }
}

/// Feedback and the result of one goal; the result waits (bounded) for the client's request.
async fn goal_task(
    server: Arc<ReachServer>,
    handle: ExecutingGoalHandle<ReachPoseGoal>,
    mut rx: mpsc::UnboundedReceiver<GoalEvent>,
) {
    let (status, result) = loop {
        match rx.recv().await {
            Some(GoalEvent::Feedback(f)) => {
                if let Err(e) = server.publish_feedback(handle.clone(), f).await {
                    tracing::debug!("feedback not published: {e:?}");
                }
            }
            Some(GoalEvent::End(s, r)) => break (s, r),
            None => {
                break (
                    GoalEndStatus::Aborted,
                    ReachPoseResult {
                        error_code: ReachPoseResult::UNKNOWN,
                        error_msg: "goal dropped".into(),
                        ..Default::default()
                    },
                )
            }
        }
    };
    send_result(&server, handle, status, result).await;
}

/// `send_result_response` with bounded waits: retried in short slices because a concurrent call
/// for another goal may have taken our result request into ros2-client's buffer.
async fn send_result<G, R, F>(
    server: &AsyncActionServer<G, R, F>,
    handle: ExecutingGoalHandle<G>,
    status: GoalEndStatus,
    result: R,
) where
    G: ros2_client::Message + Clone + 'static,
    R: ros2_client::Message + Clone + 'static,
    F: ros2_client::Message,
{
    let slice = Duration::from_millis(250);
    let attempts = (RESULT_WAIT.as_millis() / slice.as_millis()).max(1);
    for _ in 0..attempts {
        match tokio::time::timeout(
            slice,
            server.send_result_response(handle.clone(), status, result.clone()),
        )
        .await
        {
            Ok(Ok(())) => return,
            Ok(Err(e)) => {
                tracing::warn!("result of goal {:?} not sent: {e:?}", handle.goal_id());
                return;
            }
            Err(_) => continue,
        }
    }
    tracing::warn!(
        "no result request for goal {:?} within {:?}: result dropped",
        handle.goal_id(),
        RESULT_WAIT
    );
}

fn aborted(code: u16, msg: impl Into<String>) -> GoalEvent {
    GoalEvent::End(
        GoalEndStatus::Aborted,
        ReachPoseResult {
            error_code: code,
            error_msg: msg.into(),
            ..Default::default()
        },
    )
}

/// The goal's pose and path in the controller's frame, or TF_ERROR.
fn goal_in_frame(goal: &ReachPoseGoal, frame: &str) -> Result<ReachGoal, (ReachPoseError, String)> {
    let in_frame = |f: &str| f.is_empty() || f == frame;
    if !in_frame(&goal.pose.header.frame_id) {
        return Err((
            ReachPoseError::TfError,
            format!(
                "goal frame `{}` is not the controller's frame `{frame}`",
                goal.pose.header.frame_id
            ),
        ));
    }
    if !goal.path.poses.is_empty() && !in_frame(&goal.path.header.frame_id) {
        return Err((
            ReachPoseError::TfError,
            format!("path frame `{}` is not `{frame}`", goal.path.header.frame_id),
        ));
    }
    let xyyaw = |p: &PoseStamped| {
        let (x, y, yaw) = p.pose.xy_yaw();
        [x, y, yaw]
    };
    Ok(ReachGoal {
        pose: xyyaw(&goal.pose),
        xy_tolerance_m: goal.xy_tolerance,
        yaw_tolerance_rad: goal.yaw_tolerance,
        path: goal.path.poses.iter().map(xyyaw).collect(),
    })
}

async fn reach_goal_loop(shared: &Shared, server: &Arc<ReachServer>) {
    loop {
        let handle = match server.receive_new_goal().await {
            Ok(h) => h,
            Err(e) => {
                tracing::warn!("reach_pose goal read error: {e}");
                continue;
            }
        };
        let Some(goal) = server.get_new_goal(handle.clone()) else {
            continue;
        };
        let accepted = match server.accept_goal(handle).await {
            Ok(a) => a,
            Err(e) => {
                tracing::warn!("reach_pose goal not accepted: {e:?}");
                continue;
            }
        };
        let exec = match server.start_executing_goal(accepted).await {
            Ok(x) => x,
            Err(e) => {
                tracing::warn!("reach_pose goal not started: {e:?}");
                continue;
            }
        };
        let (tx, rx) = mpsc::unbounded_channel();
        let goal_id = exec.goal_id();
        tokio::spawn(goal_task(Arc::clone(server), exec, rx));
        let now = shared.clock.now_s();
        let mut core = shared.core();
        if let Some(old) = core.active.take() {
            core.executor.cancel();
            // Nav2 aborts the goal a new one preempts.
            let _ = old
                .events
                .send(aborted(ReachPoseResult::UNKNOWN, "preempted by a new goal"));
        }
        match goal_in_frame(&goal, &shared.frame) {
            Err((code, msg)) => {
                drop(core);
                shared.publish_zero();
                let _ = tx.send(aborted(code.code(), msg));
            }
            Ok(g) => {
                tracing::info!("reach_pose goal {goal_id:?}: {:?}", g.pose);
                let Core {
                    executor, controller, ..
                } = &mut *core;
                let (_, started) = executor.start(now, g, controller);
                match started {
                    Ok(()) => {
                        core.active = Some(ActiveGoal {
                            id: goal_id,
                            events: tx,
                        })
                    }
                    Err((code, msg)) => {
                        drop(core);
                        shared.publish_zero();
                        let _ = tx.send(aborted(code.code(), msg));
                    }
                }
            }
        }
    }
}

async fn reach_cancel_loop(shared: &Shared, server: &ReachServer) {
    loop {
        let cancel = match server.receive_cancel_request().await {
            Ok(c) => c,
            Err(e) => {
                tracing::warn!("reach_pose cancel read error: {e}");
                continue;
            }
        };
        let (canceled, pose) = {
            let mut core = shared.core();
            match core.active.as_ref().map(|a| a.id) {
                Some(id) if cancel.contains_goal(&id) => {
                    core.executor.cancel();
                    shared.publish_zero();
                    (core.active.take(), core.executor.odometry().map(|o| o.1))
                }
                _ => (None, None),
            }
        };
        let ids: Vec<GoalId> = canceled.iter().map(|a| a.id).collect();
        // Answer the cancel before the result: the goal must be CANCELING when it ends.
        if let Err(e) = server.respond_to_cancel_requests(&cancel, ids.into_iter()).await {
            tracing::warn!("cancel response not sent: {e}");
        }
        if let Some(a) = canceled {
            tracing::info!("reach_pose goal {:?} canceled", a.id);
            let (status, result) = end_result(shared, &GoalEnd::Canceled, pose);
            let _ = a.events.send(GoalEvent::End(status, result));
        }
    }
}

async fn plan_goal_loop(shared: &Arc<Shared>, server: &Arc<PlanServer>) {
    loop {
        let handle = match server.receive_new_goal().await {
            Ok(h) => h,
            Err(e) => {
                tracing::warn!("compute_path_to_pose goal read error: {e}");
                continue;
            }
        };
        let Some(goal) = server.get_new_goal(handle.clone()) else {
            continue;
        };
        let exec = match server.accept_goal(handle).await {
            Ok(a) => match server.start_executing_goal(a).await {
                Ok(x) => x,
                Err(e) => {
                    tracing::warn!("compute_path_to_pose goal not started: {e:?}");
                    continue;
                }
            },
            Err(e) => {
                tracing::warn!("compute_path_to_pose goal not accepted: {e:?}");
                continue;
            }
        };
        let id = exec.goal_id();
        let cancel = Arc::new(AtomicBool::new(false));
        let (answered_tx, answered) = oneshot::channel();
        shared.plan_goals().push(PlanGoal {
            id,
            cancel: Arc::clone(&cancel),
            answered: Some(answered_tx),
        });
        let shared = Arc::clone(shared);
        let server = Arc::clone(server);
        tokio::spawn(async move {
            let t0 = std::time::Instant::now();
            let outcome = compute_path(&shared, goal, Arc::clone(&cancel)).await;
            // Leave the list before reading the flag: a cancel either finds the goal listed (and
            // sets the flag under the same lock) or is refused because the goal is ending.
            let canceled = {
                let mut goals = shared.plan_goals();
                goals.retain(|g| g.id != id);
                cancel.load(Ordering::SeqCst)
            };
            if canceled {
                // Err: the cancel loop dropped the sender without answering; end anyway.
                let _ = tokio::time::timeout(CANCEL_ANSWER_WAIT, answered).await;
            }
            let planning_time = RosDuration::from_secs_f64(t0.elapsed().as_secs_f64());
            let (status, result) = plan_result(&shared, outcome, canceled, planning_time);
            send_result(&server, exec, status, result).await;
        });
    }
}

/// The end status and result of a compute_path_to_pose goal; publishes a successful path on `plan`.
fn plan_result(
    shared: &Shared,
    outcome: Result<Vec<[f64; 3]>, PlanError>,
    canceled: bool,
    planning_time: RosDuration,
) -> (GoalEndStatus, ComputePathToPoseResult) {
    let empty = || Path {
        header: Header::new(shared.clock.now(), shared.frame.as_str()),
        poses: Vec::new(),
    };
    if canceled {
        // As Nav2's planner server: an empty result (error code NONE), status CANCELED.
        tracing::info!("compute_path_to_pose canceled");
        return (
            GoalEndStatus::Canceled,
            ComputePathToPoseResult {
                path: empty(),
                planning_time,
                error_code: ComputePathToPoseResult::NONE,
                error_msg: "canceled".into(),
            },
        );
    }
    match outcome {
        Ok(poses) => {
            let full = shared.path_msg(&poses);
            let path = Path {
                header: full.header.clone(),
                poses: shared.core().params.decimate(&full.poses),
            };
            if let Err(e) = shared.plan.publish(full) {
                tracing::debug!("plan not published: {e}");
            }
            (
                GoalEndStatus::Succeeded,
                ComputePathToPoseResult {
                    path,
                    planning_time,
                    error_code: ComputePathToPoseResult::NONE,
                    error_msg: String::new(),
                },
            )
        }
        Err(e) => {
            tracing::info!("compute_path_to_pose failed ({}): {e}", e.code());
            (
                GoalEndStatus::Aborted,
                ComputePathToPoseResult {
                    path: empty(),
                    planning_time,
                    error_code: e.code(),
                    error_msg: e.to_string(),
                },
            )
        }
    }
}

async fn compute_path(
    shared: &Arc<Shared>,
    goal: ComputePathToPoseGoal,
    cancel: Arc<AtomicBool>,
) -> Result<Vec<[f64; 3]>, PlanError> {
    let planner = Planner::from_id(&goal.planner_id)?;
    let frame = &shared.frame;
    let in_frame = |f: &str| f.is_empty() || f == frame;
    if !in_frame(&goal.goal.header.frame_id) {
        return Err(PlanError::TfError(format!(
            "goal frame `{}` is not `{frame}`",
            goal.goal.header.frame_id
        )));
    }
    let (gx, gy, gyaw) = goal.goal.pose.xy_yaw();
    let (start, circles, settings) = {
        let core = shared.core();
        let start = if goal.use_start {
            if !in_frame(&goal.start.header.frame_id) {
                return Err(PlanError::TfError(format!(
                    "start frame `{}` is not `{frame}`",
                    goal.start.header.frame_id
                )));
            }
            let (x, y, yaw) = goal.start.pose.xy_yaw();
            [x, y, yaw]
        } else {
            match core.executor.odometry() {
                Some((_, pose)) => pose,
                None => {
                    return Err(PlanError::TfError(
                        "no odometry received yet: the start pose is unknown".into(),
                    ))
                }
            }
        };
        (start, core.circles(shared.clock.now_s()), core.params.plan_settings())
    };
    let shared = Arc::clone(shared);
    tokio::task::spawn_blocking(move || {
        let mut c = shared.planner.lock().unwrap_or_else(|e| e.into_inner());
        // Canceled while waiting for the planner: do not start (the result is CANCELED anyway).
        if cancel.load(Ordering::SeqCst) {
            return Err(PlanError::Unknown("canceled before planning started".into()));
        }
        let mut c = Interruptible {
            inner: &mut *c,
            cancel: &cancel,
        };
        plan_path(&mut c, planner, start, [gx, gy, gyaw], &circles, &settings).map(|p| p.poses)
    })
    .await
    .map_err(|e| PlanError::Unknown(format!("planner task failed: {e}")))?
}

/// Accepts cancels of the goals being planned (as Nav2's planner server does): flags them so their
/// rollout stops at the next step, answers, then lets each goal end CANCELED. Refuses the rest.
async fn plan_cancel_loop(shared: &Shared, server: &PlanServer) {
    loop {
        let cancel = match server.receive_cancel_request().await {
            Ok(c) => c,
            Err(e) => {
                tracing::warn!("compute_path_to_pose cancel read error: {e}");
                continue;
            }
        };
        let (ids, answered): (Vec<GoalId>, Vec<oneshot::Sender<()>>) = {
            let mut goals = shared.plan_goals();
            let mut ids = Vec::new();
            let mut answered = Vec::new();
            for g in goals.iter_mut().filter(|g| cancel.contains_goal(&g.id)) {
                g.cancel.store(true, Ordering::SeqCst);
                ids.push(g.id);
                answered.extend(g.answered.take());
            }
            (ids, answered)
        };
        if !ids.is_empty() {
            tracing::info!("compute_path_to_pose: canceling {ids:?}");
        }
        if let Err(e) = server.respond_to_cancel_requests(&cancel, ids.into_iter()).await {
            tracing::warn!("cancel response not sent: {e}");
        }
        for a in answered {
            let _ = a.send(());
        }
    }
}

/// A controller that fails every step at once after a cancel, so that `plan_path`'s rollout
/// ends within its next `max_consecutive_failures` (cheap) steps instead of running to the goal.
struct Interruptible<'a> {
    inner: &'a mut dyn Controller,
    cancel: &'a AtomicBool,
}

impl Controller for Interruptible<'_> {
    fn control(&mut self, state: &[f64; 3], goal: &[f64; 3], circles: &[[f64; 3]]) -> ControlStep {
        if self.cancel.load(Ordering::SeqCst) {
            return ControlStep {
                wheels_rad_s: [0.0; 4],
                outcome: ControlOutcome::Failed(FailureKind::Other, "canceled".into()),
                solve_time_s: 0.0,
                iterations: 0,
            };
        }
        self.inner.control(state, goal, circles)
    }

    fn prediction(&self) -> Vec<[f64; 3]> {
        self.inner.prediction()
    }

    fn reset(&mut self) {
        self.inner.reset()
    }

    fn model_step(&self, state: &[f64; 3], wheels_rad_s: &[f64; 4]) -> [f64; 3] {
        self.inner.model_step(state, wheels_rad_s)
    }

    fn dt_s(&self) -> f64 {
        self.inner.dt_s()
    }

    fn robot_radius_m(&self) -> f64 {
        self.inner.robot_radius_m()
    }

    fn geometry(&self) -> MecanumGeometry {
        self.inner.geometry()
    }
}
