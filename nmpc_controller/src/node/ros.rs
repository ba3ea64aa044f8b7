//! The `nmpc_controller` ROS 2 node: a thin adapter that feeds odometry and obstacles into the
//! ReachPose executor, steps it at the sampling time, publishes `cmd_vel` / `local_plan`, and
//! serves the `reach_pose` and `compute_path_to_pose` actions through `ros_node`'s action server
//! (results never wait for the client). ReachPose runs one goal at a time (a new one preempts);
//! compute_path_to_pose plans each goal on a blocking thread, and a canceled one stops its
//! rollout at the next control step and ends CANCELED. The `route` planner plans on the obstacle
//! memory (every circle of `obstacles` seen within `obstacle_memory_time`, fed with the robot
//! pose of `odom`); `~/clear_entirely_obstacle_memory` (nav2_msgs/srv/ClearEntireCostmap, the
//! trees call it beside the obstacle layer's clear) forgets it.
//!
//! What survives a rebuilt DDS participant lives in [`NmpcControllerNode`] (the executor, both
//! NMPC solvers, the obstacle memory); endpoints and the goals of one participant live in `run`.

use super::config::{CheckedSettings, NmpcNodeParams};
use super::controller::{ControlOutcome, ControlStep, Controller, FailureKind, NmpcController};
use super::executor::{Feedback, GoalEnd, ReachGoal, ReachPoseError, ReachPoseExecutor, Tick};
use super::planner::{plan_path, PlanError, Planner};
use crate::route::ObstacleMemory;
use crate::Nmpc;
use futures::StreamExt;
use interfaces::builtin_interfaces::Duration as RosDuration;
use interfaces::geometry_msgs::{PoseStamped, Twist};
use interfaces::nav2_msgs::{
    ClearEntireCostmap, ClearEntireCostmapResponse, ComputePathToPose, ComputePathToPoseGoal, ComputePathToPoseResult,
};
use interfaces::nav_msgs::{Odometry, Path};
use interfaces::omninav_msgs::{Obstacle, ObstacleArray, ReachPose, ReachPoseFeedback, ReachPoseGoal, ReachPoseResult};
use interfaces::std_msgs::Header;
use interfaces::{quaternion_to_yaw, GoalId};
use mecanum_base::MecanumGeometry;
use params::{ParamError, Params};
use ros_node::tf_buffer::{ServedAction, TfBufferSettings, TfError, Time};
use ros_node::{
    checked_goal_pose, qos, ActionServer, CmdVelPublisher, GoalEnd as EndStatus, GoalHandle, Node, NodeRuntime,
    Publisher, RosClock, RuntimeError, ServerEvent, Subscription, TfHandle, TfListener,
};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use thiserror::Error;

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

/// A compute_path_to_pose goal being planned (or waiting for the planner).
struct PlanGoal {
    id: GoalId,
    /// Set by an accepted cancel; read by the planning thread between control steps.
    cancel: Arc<AtomicBool>,
}

struct Core {
    executor: ReachPoseExecutor,
    controller: NmpcController,
    params: NmpcNodeParams,
    known: Vec<[f64; 3]>,
    /// The latest ObstacleArray's circles, each with whether it was sensed (SOURCE_SCAN).
    detected: Vec<([f64; 3], bool)>,
    detected_at_s: f64,
    /// What the `route` planner plans on: the circles seen recently (sensed ones grown as for
    /// the NMPC), the known ones of `obstacles` among them.
    memory: ObstacleMemory,
    /// The running reach_pose goal.
    active: Option<GoalHandle<ReachPose>>,
    /// The newest odometry pose and its frame (the pose when TF has no global_frame <-
    /// robot_base_frame: it is then composed with TF global_frame <- that frame).
    last_odom: Option<(String, [f64; 3])>,
    /// The last reason the robot pose was unavailable (logged when it changes).
    pose_warned: Option<String>,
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

    /// What the `route` planner plans on: the `known_obstacles` parameter's circles and the
    /// remembered ones.
    fn route_circles(&self) -> Vec<[f64; 3]> {
        let mut c = self.known.clone();
        c.extend(self.memory.circles());
        c
    }
}

/// The node's state: kept across runs.
struct State {
    core: Mutex<Core>,
    planner: Mutex<NmpcController>,
    plan_goals: Mutex<Vec<PlanGoal>>,
}

impl State {
    fn core(&self) -> MutexGuard<'_, Core> {
        self.core.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn planner(&self) -> MutexGuard<'_, NmpcController> {
        self.planner.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn plan_goals(&self) -> MutexGuard<'_, Vec<PlanGoal>> {
        self.plan_goals.lock().unwrap_or_else(|e| e.into_inner())
    }
}

/// The `nmpc_controller` node (see the module docs of [`super`]).
pub struct NmpcControllerNode {
    state: Arc<State>,
}

impl std::fmt::Debug for NmpcControllerNode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NmpcControllerNode").finish_non_exhaustive()
    }
}

/// One run's publishers and clock, beside the state.
struct Shared {
    state: Arc<State>,
    cmd_vel: CmdVelPublisher,
    local_plan: Publisher<Path>,
    plan: Publisher<Path>,
    clock: RosClock,
    frame: String,
    /// The node's TF buffer (filled by the run's [`TfListener`]).
    tf: TfHandle,
}

impl Shared {
    fn tolerance_s(&self) -> f64 {
        self.state.core().params.transform_tolerance_s
    }

    /// The robot pose `[x, y, yaw]` in `global_frame` (Nav2's `getCurrentPose`): TF
    /// `global_frame` <- `robot_base_frame`; without that chain, the odometry pose `last_odom`
    /// taken through TF `global_frame` <- its frame (a driver that publishes no TF).
    fn robot_pose(
        &self,
        base: &str,
        tolerance_s: f64,
        last_odom: Option<&(String, [f64; 3])>,
    ) -> Result<[f64; 3], String> {
        let direct = match self.tf.lookup(&self.frame, base, Time::LATEST, tolerance_s) {
            Ok(t) => {
                let (x, y, yaw) = t.xy_yaw();
                return Ok([x, y, yaw]);
            }
            Err(e) => e,
        };
        let Some((frame, p)) = last_odom else {
            return Err(format!("no robot pose: {direct}"));
        };
        if frame.is_empty() || *frame == self.frame {
            return Ok(*p);
        }
        match self.tf.lookup(&self.frame, frame, Time::LATEST, tolerance_s) {
            Ok(t) => {
                let (tx, ty, tyaw) = t.xy_yaw();
                let (s, c) = tyaw.sin_cos();
                Ok([tx + c * p[0] - s * p[1], ty + s * p[0] + c * p[1], tyaw + p[2]])
            }
            Err(e) => Err(format!("no robot pose: {direct}; odometry is in `{frame}`: {e}")),
        }
    }

    /// `pose` checked (finite, a quaternion, not absurdly far; normalized) and in `global_frame`
    /// as `[x, y, yaw]`; `field` names it in errors.
    fn goal_xy_yaw(&self, pose: &PoseStamped, field: &str) -> Result<[f64; 3], GoalRefused> {
        let pose = checked_goal_pose(pose, field).map_err(|e| GoalRefused::Invalid(e.to_string()))?;
        let t = self
            .tf
            .transform_pose(&pose, &self.frame, self.tolerance_s())
            .map_err(|e| GoalRefused::Tf(field.to_string(), e))?;
        let (x, y, yaw) = t.pose.xy_yaw();
        Ok([x, y, yaw])
    }
    fn publish_zero(&self) {
        self.cmd_vel.publish_zero();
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

impl Node for NmpcControllerNode {
    const NAME: &'static str = "nmpc_controller";
    type Params = NmpcNodeParams;
    type Error = NodeError;

    fn configure(params: &Params<NmpcNodeParams>) -> Result<Self, NodeError> {
        let p = params.get();
        let checked = p.checked()?;
        let controller = NmpcController::new(new_nmpc(&checked)?);
        let planner = NmpcController::new(new_nmpc(&checked)?);
        let executor = ReachPoseExecutor::new(checked.executor).map_err(|e| NmpcNodeParams::executor_error(&e))?;
        let memory = ObstacleMemory::new(p.memory_settings())
            .map_err(|e| ParamError::invalid("obstacle_memory_time", e.to_string()))?;
        Ok(NmpcControllerNode {
            state: Arc::new(State {
                core: Mutex::new(Core {
                    executor,
                    controller,
                    known: p.known_circles(),
                    params: p,
                    detected: Vec::new(),
                    detected_at_s: f64::NEG_INFINITY,
                    memory,
                    active: None,
                    last_odom: None,
                    pose_warned: None,
                }),
                planner: Mutex::new(planner),
                plan_goals: Mutex::new(Vec::new()),
            }),
        })
    }

    fn run(
        &mut self,
        rt: NodeRuntime,
        params: Params<NmpcNodeParams>,
    ) -> impl std::future::Future<Output = Result<(), NodeError>> + Send + '_ {
        serve(Arc::clone(&self.state), rt, params)
    }
}

/// Serves until the runtime's shutdown (SIGINT/SIGTERM for a binary) triggers; commands zero on
/// the way out and ends the running goal.
async fn serve(state: Arc<State>, mut rt: NodeRuntime, params: Params<NmpcNodeParams>) -> Result<(), NodeError> {
    let p = params.get();
    // The type is fixed for the node's life: `enable_stamped_cmd_vel` is read-only after start-up.
    let cmd_vel = CmdVelPublisher::new(&mut rt, "cmd_vel", p.enable_stamped_cmd_vel, &p.robot_base_frame)?;
    let local_plan = rt.publisher::<Path>("local_plan", qos::reliable(1))?;
    let plan = rt.publisher::<Path>("plan", qos::latched())?;
    let odom = rt.subscription::<Odometry>(&p.odom_topic, qos::sensor_data())?;
    let tf = TfListener::new(&mut rt, TfBufferSettings::default())?;
    let obstacles = rt.subscription::<ObstacleArray>("obstacles", qos::sensor_data())?;
    let mut reach = rt.action_server::<ReachPose>("reach_pose")?;
    let mut compute = rt.action_server::<ComputePathToPose>("compute_path_to_pose")?;
    let clear = rt.service_server::<ClearEntireCostmap>("~/clear_entirely_obstacle_memory")?;
    tracing::info!(
        "nmpc_controller up: N = {}, dt = {} s, frame {} (robot {}), {} known obstacles, cmd_vel {}",
        p.horizon,
        p.dt_s,
        p.global_frame,
        p.robot_base_frame,
        p.known_obstacles.len() / 3,
        cmd_vel.type_name()
    );
    let shared = Arc::new(Shared {
        state,
        cmd_vel,
        local_plan,
        plan,
        clock: rt.clock(),
        frame: p.global_frame.clone(),
        tf: tf.handle(),
    });

    let shutdown = rt.shutdown();
    tokio::select! {
        _ = shutdown.wait() => {},
        _ = odom_loop(&shared, &odom) => {},
        _ = obstacle_loop(&shared, &obstacles) => {},
        _ = param_loop(&shared, &params) => {},
        _ = control_loop(&shared) => {},
        _ = reach_loop(&shared, &mut reach) => {},
        _ = plan_loop(&shared, &mut compute) => {},
        _ = clear_loop(&shared, &clear) => {},
    }
    // Stop the planning threads (they would run on to their budget), leave the robot standing,
    // end the running goal.
    for g in shared.state.plan_goals().iter() {
        g.cancel.store(true, Ordering::SeqCst);
    }
    let active = {
        let mut core = shared.state.core();
        core.executor.cancel();
        core.active.take()
    };
    shared.publish_zero();
    if let Some(a) = active {
        a.finish(
            EndStatus::Aborted,
            aborted_result(ReachPoseResult::UNKNOWN, "nmpc_controller shutting down"),
        );
    }
    reach.close().await;
    compute.close().await;
    drop(tf);
    drop(rt);
    Ok(())
}

fn new_nmpc(c: &CheckedSettings) -> Result<Nmpc, ParamError> {
    Nmpc::new(c.nmpc.clone(), c.geometry).map_err(|e| ParamError::invalid("nmpc", e.to_string()))
}

async fn odom_loop(shared: &Shared, sub: &Subscription<Odometry>) {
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
        if let Some(v) = pose.iter().find(|v| !v.is_finite()) {
            tracing::warn!("odometry rejected: pose component {v} is not finite");
            continue;
        }
        let now = shared.clock.now_s();
        let mut core = shared.state.core();
        core.last_odom = Some((msg.header.frame_id.clone(), pose));
        refresh_pose(shared, &mut core, Some(now));
    }
}

/// Feeds the executor the robot pose from TF (see [`Shared::robot_pose`]); `received_s`: an
/// odometry message arrived then (its freshness counts), else the pose is refreshed keeping the
/// last odometry's receipt time (a control step: a `map -> odom` jump is seen at once).
fn refresh_pose(shared: &Shared, core: &mut Core, received_s: Option<f64>) {
    let base = core.params.robot_base_frame.clone();
    let tolerance_s = core.params.transform_tolerance_s;
    let stamp_s = match (received_s, core.executor.odometry()) {
        (Some(t), _) => t,
        (None, Some((t, _))) => t,
        (None, None) => return,
    };
    match shared.robot_pose(&base, tolerance_s, core.last_odom.as_ref()) {
        Ok(pose) => {
            core.pose_warned = None;
            if let Err(e) = core.executor.on_odometry(stamp_s, pose) {
                tracing::warn!("{e}");
            }
        }
        Err(why) => {
            if core.pose_warned.as_deref() != Some(why.as_str()) {
                tracing::warn!("{why}");
                core.pose_warned = Some(why);
            }
        }
    }
}

async fn obstacle_loop(shared: &Shared, sub: &Subscription<ObstacleArray>) {
    let mut stream = std::pin::pin!(sub.async_stream());
    while let Some(r) = stream.next().await {
        let msg = match r {
            Ok((m, _)) => m,
            Err(e) => {
                tracing::warn!("obstacles read error: {e}");
                continue;
            }
        };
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
        // Into global_frame with the latest transform (circles are still in their frame,
        // obstacle_layer's odom, between two messages).
        let from = msg.header.frame_id.as_str();
        let circles = if from.is_empty() || from == shared.frame {
            circles
        } else {
            match shared
                .tf
                .lookup(&shared.frame, from, Time::LATEST, shared.tolerance_s())
            {
                Ok(t) => {
                    let (tx, ty, tyaw) = t.xy_yaw();
                    let (s, c) = tyaw.sin_cos();
                    circles
                        .into_iter()
                        .map(|(o, sensed)| ([tx + c * o[0] - s * o[1], ty + s * o[0] + c * o[1], o[2]], sensed))
                        .collect()
                }
                Err(e) => {
                    tracing::warn!("obstacles in frame `{from}` dropped: {e}");
                    continue;
                }
            }
        };
        let now = shared.clock.now_s();
        let mut core = shared.state.core();
        // Remembered as the NMPC sees them; without a robot pose yet, nothing is remembered
        // (the memory forgets what the robot stands on, so it needs the pose).
        if let Some((_, robot)) = core.executor.odometry() {
            let seen: Vec<[f64; 3]> = circles
                .iter()
                .map(|&(c, sensed)| if sensed { core.params.sensed_circle(c) } else { c })
                .collect();
            let rr = core.params.robot_radius_m;
            if let Err(e) = core.memory.update(now, [robot[0], robot[1]], rr, &seen) {
                tracing::warn!("obstacle memory not updated: {e}");
            }
        }
        core.detected = circles;
        core.detected_at_s = now;
    }
}

/// `~/clear_entirely_obstacle_memory`: forgets every remembered circle (the latest `obstacles`
/// message stays, for the NMPC; the next one refills the memory with what is seen now).
async fn clear_loop(shared: &Shared, server: &ros_node::ServiceServer<ClearEntireCostmap>) {
    let mut requests = std::pin::pin!(server.requests());
    while let Some((id, _)) = requests.next().await {
        let n = {
            let mut core = shared.state.core();
            let n = core.memory.len();
            core.memory.clear();
            n
        };
        tracing::info!("clear_entirely_obstacle_memory: {n} circles forgotten");
        server.reply(id, ClearEntireCostmapResponse::default());
    }
}

/// Applies accepted parameter changes. `Params` already refused every set whose NMPC settings,
/// geometry or executor settings their consumers would refuse (`NmpcNodeParams::validate` runs
/// the same checks), so an error here is a gap in that check: logged as a bug, and the part that
/// refused keeps its previous settings.
async fn param_loop(shared: &Shared, params: &Params<NmpcNodeParams>) {
    let mut seen = params.version();
    loop {
        seen = params.changed(seen).await;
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
            let mut core = shared.state.core();
            if let Err(e) = apply(&mut core.controller) {
                tracing::error!("bug: validated parameters refused by the NMPC: {e}");
            }
            if let Err(e) = core.executor.set_settings(c.executor.clone()) {
                tracing::error!("bug: validated parameters refused by the executor: {e}");
            }
            core.known = p.known_circles();
            if p.obstacle_memory_time_s != core.params.obstacle_memory_time_s {
                match ObstacleMemory::new(p.memory_settings()) {
                    Ok(m) => core.memory = m,
                    Err(e) => tracing::error!("bug: validated obstacle_memory_time refused: {e}"),
                }
            }
            core.params = p.clone();
            let mut planner = shared.state.planner();
            if let Err(e) = apply(&mut planner) {
                tracing::error!("bug: validated parameters refused by the planner's NMPC: {e}");
            }
        }
        tracing::info!("parameters updated (version {seen})");
    }
}

fn aborted_result(code: u16, msg: impl Into<String>) -> ReachPoseResult {
    ReachPoseResult {
        error_code: code,
        error_msg: msg.into(),
        ..Default::default()
    }
}

async fn reach_loop(shared: &Shared, server: &mut ActionServer<ReachPose>) {
    while let Some(event) = server.next().await {
        match event {
            ServerEvent::Goal(handle, goal) => on_reach_goal(shared, handle, &goal),
            ServerEvent::Cancel(id) => on_reach_cancel(shared, id),
        }
    }
}

/// A new goal preempts the running one (aborted UNKNOWN, as Nav2's action servers do).
fn on_reach_goal(shared: &Shared, handle: GoalHandle<ReachPose>, goal: &ReachPoseGoal) {
    let now = shared.clock.now_s();
    let mut core = shared.state.core();
    if let Some(old) = core.active.take() {
        core.executor.cancel();
        old.finish(
            EndStatus::Aborted,
            aborted_result(ReachPoseResult::UNKNOWN, "preempted by a new goal"),
        );
    }
    let refuse = |core: MutexGuard<'_, Core>, handle: GoalHandle<ReachPose>, code: ReachPoseError, msg: String| {
        drop(core);
        shared.publish_zero();
        handle.finish(EndStatus::Aborted, aborted_result(code.code(), msg));
    };
    // TF and the checks take the core lock themselves: release it around them.
    drop(core);
    let checked = goal_in_frame(shared, goal);
    let core = shared.state.core();
    match checked {
        Err(e) => {
            let code = match e {
                GoalRefused::Invalid(_) => ReachPoseError::InvalidGoal,
                GoalRefused::Tf(..) => ReachPoseError::TfError,
            };
            refuse(core, handle, code, e.to_string())
        }
        Ok(g) => {
            tracing::info!("reach_pose goal {:?}: {:?}", handle.id(), g.pose);
            let mut core = core;
            let Core {
                executor, controller, ..
            } = &mut *core;
            let (_, started) = executor.start(now, g, controller);
            match started {
                Ok(()) => core.active = Some(handle),
                Err((code, msg)) => refuse(core, handle, code, msg),
            }
        }
    }
}

/// The cancel is already answered (the goal is CANCELING): stop at once, end CANCELED.
fn on_reach_cancel(shared: &Shared, id: GoalId) {
    let (canceled, pose) = {
        let mut core = shared.state.core();
        if core.active.as_ref().is_some_and(|a| a.id() == id) {
            core.executor.cancel();
            shared.publish_zero();
            (core.active.take(), core.executor.odometry().map(|o| o.1))
        } else {
            (None, None)
        }
    };
    if let Some(a) = canceled {
        tracing::info!("reach_pose goal {:?} canceled", a.id());
        let (status, result) = end_result(shared, &GoalEnd::Canceled, pose);
        a.finish(status, result);
    }
}

async fn plan_loop(shared: &Arc<Shared>, server: &mut ActionServer<ComputePathToPose>) {
    while let Some(event) = server.next().await {
        match event {
            ServerEvent::Goal(handle, goal) => {
                let cancel = Arc::new(AtomicBool::new(false));
                let id = handle.id();
                shared.state.plan_goals().push(PlanGoal {
                    id,
                    cancel: Arc::clone(&cancel),
                });
                let shared = Arc::clone(shared);
                tokio::spawn(async move {
                    let t0 = std::time::Instant::now();
                    let outcome = compute_path(&shared, goal, Arc::clone(&cancel)).await;
                    // Leave the list before reading the flag: a cancel either finds the goal
                    // listed (and sets the flag under the same lock) or comes after its end.
                    let canceled = {
                        let mut goals = shared.state.plan_goals();
                        goals.retain(|g| g.id != id);
                        cancel.load(Ordering::SeqCst)
                    };
                    let planning_time = RosDuration::from_secs_f64(t0.elapsed().as_secs_f64());
                    let (status, result) = plan_result(&shared, outcome, canceled, planning_time);
                    handle.finish(status, result);
                });
            }
            // As Nav2's planner server: the goal being planned stops at its next control step.
            ServerEvent::Cancel(id) => {
                for g in shared.state.plan_goals().iter().filter(|g| g.id == id) {
                    tracing::info!("compute_path_to_pose: canceling {id:?}");
                    g.cancel.store(true, Ordering::SeqCst);
                }
            }
        }
    }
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

fn end_result(shared: &Shared, end: &GoalEnd, final_pose: Option<[f64; 3]>) -> (EndStatus, ReachPoseResult) {
    let final_pose = shared.pose_msg(final_pose);
    match end {
        GoalEnd::Succeeded => (
            EndStatus::Succeeded,
            ReachPoseResult {
                error_code: 0,
                error_msg: String::new(),
                final_pose,
            },
        ),
        GoalEnd::Aborted(code, msg) => (
            EndStatus::Aborted,
            ReachPoseResult {
                error_code: code.code(),
                error_msg: msg.clone(),
                final_pose,
            },
        ),
        GoalEnd::Canceled => (
            EndStatus::Canceled,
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
            let mut core = shared.state.core();
            dt_ns = (core.params.dt_s * 1e9) as i64;
            if core.executor.is_active() {
                refresh_pose(shared, &mut core, None);
            }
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
                    shared.cmd_vel.publish(Twist::planar(b.vx_m_s, b.vy_m_s, b.wz_rad_s));
                    let prediction = controller.prediction();
                    if let Err(e) = shared.local_plan.publish(shared.path_msg(&prediction)) {
                        tracing::debug!("local_plan not published: {e}");
                    }
                    if let Some(a) = &core.active {
                        a.feedback(feedback_msg(shared, &feedback));
                    }
                }
                Tick::Done { end, final_pose } => {
                    shared.publish_zero();
                    tracing::info!("reach_pose ended: {end:?}");
                    if let Some(a) = core.active.take() {
                        let (status, result) = end_result(shared, &end, final_pose);
                        a.finish(status, result);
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

/// Why a goal is refused on receipt: INVALID_GOAL / UNKNOWN, or TF_ERROR.
#[derive(Debug, Error)]
enum GoalRefused {
    /// A NaN/inf number, a zero quaternion, a pose beyond any map (the message names the field).
    #[error("{0}")]
    Invalid(String),
    /// The pose's frame cannot be transformed into global_frame.
    #[error("{0}: {1}")]
    Tf(String, TfError),
}

impl GoalRefused {
    /// The ComputePathToPose error: UNKNOWN (200, Nav2 has no invalid-goal code) or TF_ERROR.
    fn into_plan_error(self) -> PlanError {
        match self {
            GoalRefused::Invalid(m) => PlanError::Unknown(m),
            GoalRefused::Tf(field, e) => {
                debug_assert_eq!(e.error_code(ServedAction::ComputePathToPose), 202);
                PlanError::TfError(format!("{field}: {e}"))
            }
        }
    }
}

/// The goal's pose and path, checked and transformed into the controller's frame (a path
/// whose poses have empty frames takes the path header's frame).
fn goal_in_frame(shared: &Shared, goal: &ReachPoseGoal) -> Result<ReachGoal, GoalRefused> {
    let pose = shared.goal_xy_yaw(&goal.pose, "pose")?;
    let path = goal
        .path
        .poses
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let mut p = p.clone();
            if p.header.frame_id.is_empty() {
                p.header.frame_id.clone_from(&goal.path.header.frame_id);
            }
            shared.goal_xy_yaw(&p, &format!("path.poses[{i}].pose"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(ReachGoal {
        pose,
        xy_tolerance_m: goal.xy_tolerance,
        yaw_tolerance_rad: goal.yaw_tolerance,
        path,
    })
}

/// The end status and result of a compute_path_to_pose goal; publishes a successful path on `plan`.
fn plan_result(
    shared: &Shared,
    outcome: Result<Vec<[f64; 3]>, PlanError>,
    canceled: bool,
    planning_time: RosDuration,
) -> (EndStatus, ComputePathToPoseResult) {
    let empty = || Path {
        header: Header::new(shared.clock.now(), shared.frame.as_str()),
        poses: Vec::new(),
    };
    if canceled {
        // As Nav2's planner server: an empty result (error code NONE), status CANCELED.
        tracing::info!("compute_path_to_pose canceled");
        return (
            EndStatus::Canceled,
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
                poses: shared.state.core().params.decimate(&full.poses),
            };
            if let Err(e) = shared.plan.publish(full) {
                tracing::debug!("plan not published: {e}");
            }
            (
                EndStatus::Succeeded,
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
                EndStatus::Aborted,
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
    shared: &Shared,
    goal: ComputePathToPoseGoal,
    cancel: Arc<AtomicBool>,
) -> Result<Vec<[f64; 3]>, PlanError> {
    let planner = Planner::from_id(&goal.planner_id)?;
    let [gx, gy, gyaw] = shared
        .goal_xy_yaw(&goal.goal, "goal.pose")
        .map_err(GoalRefused::into_plan_error)?;
    let start = if goal.use_start {
        Some(
            shared
                .goal_xy_yaw(&goal.start, "start.pose")
                .map_err(GoalRefused::into_plan_error)?,
        )
    } else {
        None
    };
    let (start, circles, settings) = {
        let core = shared.state.core();
        let start = match start {
            Some(s) => s,
            None => {
                if core.executor.odometry().is_none() {
                    return Err(PlanError::TfError(
                        "no odometry received yet: the start pose is unknown".into(),
                    ));
                }
                let (base, tol) = (&core.params.robot_base_frame, core.params.transform_tolerance_s);
                shared
                    .robot_pose(base, tol, core.last_odom.as_ref())
                    .map_err(PlanError::TfError)?
            }
        };
        let circles = if planner == Planner::Route {
            core.route_circles()
        } else {
            core.circles(shared.clock.now_s())
        };
        (start, circles, core.params.plan_settings())
    };
    let state = Arc::clone(&shared.state);
    tokio::task::spawn_blocking(move || {
        let mut c = state.planner();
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
