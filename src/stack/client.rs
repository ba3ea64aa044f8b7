//! A user's client of the stack over DDS (its own node and participant, sim time): sends
//! NavigateToPose / NavigateThroughPoses goals, follows their feedback, cancels them, moves
//! obstacles in the simulator, and records what the stack did ([`RunLog`]) for reports and tests.

use super::recorder::{CmdSample, ControlSample, OdomSample, RunLog, WheelSample};
use super::StackError;
use futures::StreamExt;
use interfaces::geometry_msgs::{PoseStamped, Twist};
use interfaces::nav2_msgs::{
    NavigateThroughPoses, NavigateThroughPosesFeedback, NavigateThroughPosesGoal, NavigateToPose,
    NavigateToPoseFeedback, NavigateToPoseGoal,
};
use interfaces::nav_msgs::{Goals, Odometry, Path};
use interfaces::omninav_msgs::{Obstacle, ObstacleArray, ReachPose};
use interfaces::sensor_msgs::{JointState, LaserScan};
use interfaces::std_msgs::Header;
use interfaces::{quaternion_to_yaw, GoalId, GoalStatusEnum, RosAction};
use params::{NoParams, ParamValue};
use ros_node::{qos, GoalClient, NodeConfig, NodeRuntime, Publisher, RosClock};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, Instant};
use tokio::task::JoinHandle;

/// How a navigation goal ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NavStatus {
    /// Reached.
    Succeeded,
    /// Failed (see the error code).
    Aborted,
    /// Canceled by the client.
    Canceled,
    /// Any other final status the server reported.
    Unknown,
}

impl NavStatus {
    /// `SUCCEEDED`, `ABORTED`, `CANCELED`, `UNKNOWN` (as send_goal.py prints them).
    pub fn as_str(self) -> &'static str {
        match self {
            NavStatus::Succeeded => "SUCCEEDED",
            NavStatus::Aborted => "ABORTED",
            NavStatus::Canceled => "CANCELED",
            NavStatus::Unknown => "UNKNOWN",
        }
    }

    fn from_goal_status(s: GoalStatusEnum) -> Self {
        match s {
            GoalStatusEnum::Succeeded => NavStatus::Succeeded,
            GoalStatusEnum::Aborted => NavStatus::Aborted,
            GoalStatusEnum::Canceled => NavStatus::Canceled,
            _ => NavStatus::Unknown,
        }
    }
}

impl std::fmt::Display for NavStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One feedback message, in the fields both Nav2 actions share.
#[derive(Debug, Clone, Copy)]
pub struct Progress {
    /// Distance left (m).
    pub distance_remaining_m: f64,
    /// Recoveries so far.
    pub recoveries: i16,
    /// Navigation time (s).
    pub navigation_time_s: f64,
    /// Estimated time remaining (s).
    pub eta_s: f64,
    /// Robot pose [x, y, yaw].
    pub pose: [f64; 3],
    /// Poses left (NavigateThroughPoses only; 0 otherwise).
    pub poses_remaining: i16,
}

impl From<&NavigateToPoseFeedback> for Progress {
    fn from(f: &NavigateToPoseFeedback) -> Self {
        let (x, y, yaw) = f.current_pose.pose.xy_yaw();
        Progress {
            distance_remaining_m: f64::from(f.distance_remaining),
            recoveries: f.number_of_recoveries,
            navigation_time_s: f.navigation_time.to_secs_f64(),
            eta_s: f.estimated_time_remaining.to_secs_f64(),
            pose: [x, y, yaw],
            poses_remaining: 0,
        }
    }
}

impl From<&NavigateThroughPosesFeedback> for Progress {
    fn from(f: &NavigateThroughPosesFeedback) -> Self {
        let (x, y, yaw) = f.current_pose.pose.xy_yaw();
        Progress {
            distance_remaining_m: f64::from(f.distance_remaining),
            recoveries: f.number_of_recoveries,
            navigation_time_s: f.navigation_time.to_secs_f64(),
            eta_s: f.estimated_time_remaining.to_secs_f64(),
            pose: [x, y, yaw],
            poses_remaining: f.number_of_poses_remaining,
        }
    }
}

/// The end of one goal.
#[derive(Debug, Clone)]
pub struct NavOutcome {
    /// Final status.
    pub status: NavStatus,
    /// The result's error code (0 = none).
    pub error_code: u16,
    /// The result's error message.
    pub error_msg: String,
    /// Largest `number_of_recoveries` seen in feedback.
    pub recoveries: i16,
    /// Feedback messages received.
    pub feedback_count: usize,
    /// Sim time when the goal was accepted (s).
    pub accepted_s: f64,
    /// Sim time when the result arrived (s).
    pub ended_s: f64,
    /// Wall time from acceptance to result (s).
    pub wall_s: f64,
}

/// A sent goal.
#[derive(Debug, Clone, Copy)]
pub struct SentGoal {
    /// Its id.
    pub id: GoalId,
    /// Sim time of acceptance (s).
    pub accepted_s: f64,
    /// Wall time of acceptance.
    pub accepted_wall: Instant,
}

/// The client node.
pub struct NavClient {
    tasks: Vec<JoinHandle<()>>,
    to_pose: GoalClient<NavigateToPose>,
    through: GoalClient<NavigateThroughPoses>,
    set_obstacles: Publisher<ObstacleArray>,
    log: Arc<Mutex<RunLog>>,
    clock: RosClock,
    frame: String,
    rt: NodeRuntime,
}

impl std::fmt::Debug for NavClient {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NavClient").field("node", &self.rt).finish()
    }
}

impl NavClient {
    /// A client node `name` on `domain` (inside a tokio runtime), following `/clock`, recording
    /// odom, wheel_commands, cmd_vel, scan_front, obstacles, plan and the NMPC's ReachPose feedback.
    pub fn new(name: &str, domain: u16, localhost_only: bool) -> Result<NavClient, StackError> {
        let mut cfg = NodeConfig::new(name, domain).param("use_sim_time", ParamValue::Boolean(true));
        cfg.localhost_only = localhost_only;
        cfg.enable_rosout = false;
        let rt_err = |e| StackError::Client(format!("client node: {e}"));
        let (mut rt, _) = NodeRuntime::new::<NoParams>(cfg).map_err(rt_err)?;
        let to_pose = GoalClient::new(&mut rt, "navigate_to_pose").map_err(rt_err)?;
        let through = GoalClient::new(&mut rt, "navigate_through_poses").map_err(rt_err)?;
        let set_obstacles = rt
            .publisher::<ObstacleArray>("/mecanum_sim/set_obstacles", qos::reliable(10))
            .map_err(rt_err)?;
        let odom = rt.subscription::<Odometry>("odom", qos::reliable(10)).map_err(rt_err)?;
        let wheels = rt
            .subscription::<JointState>("wheel_commands", qos::reliable(10))
            .map_err(rt_err)?;
        let cmd_vel = rt.subscription::<Twist>("cmd_vel", qos::default()).map_err(rt_err)?;
        let scans = rt
            .subscription::<LaserScan>("scan_front", qos::sensor_data())
            .map_err(rt_err)?;
        let obstacles = rt
            .subscription::<ObstacleArray>("obstacles", qos::reliable(10))
            .map_err(rt_err)?;
        let plan = rt.subscription::<Path>("plan", qos::latched()).map_err(rt_err)?;
        // Only the feedback topic of this client is used (every goal's feedback, the NMPC's solve times).
        let reach = GoalClient::<ReachPose>::new(&mut rt, "reach_pose").map_err(rt_err)?;
        let clock = rt.clock();
        let log = Arc::new(Mutex::new(RunLog::default()));
        let mut tasks = Vec::new();
        {
            let log = log.clone();
            tasks.push(tokio::spawn(async move {
                let mut s = std::pin::pin!(odom.async_stream());
                while let Some(m) = s.next().await {
                    let Ok((o, _)) = m else { continue };
                    let p = &o.pose.pose;
                    let t = &o.twist.twist;
                    lock(&log).odom.push(OdomSample {
                        t_s: o.header.stamp.to_secs_f64(),
                        pose: [p.position.x, p.position.y, quaternion_to_yaw(&p.orientation)],
                        twist: [t.linear.x, t.linear.y, t.angular.z],
                    });
                }
            }));
        }
        {
            let log = log.clone();
            tasks.push(tokio::spawn(async move {
                let mut s = std::pin::pin!(wheels.async_stream());
                while let Some(m) = s.next().await {
                    let Ok((j, _)) = m else { continue };
                    if let Ok(speeds_rad_s) = <[f64; 4]>::try_from(&j.velocity[..]) {
                        lock(&log).wheels.push(WheelSample {
                            t_s: j.header.stamp.to_secs_f64(),
                            speeds_rad_s,
                        });
                    }
                }
            }));
        }
        {
            let (log, clock) = (log.clone(), clock.clone());
            tasks.push(tokio::spawn(async move {
                let mut s = std::pin::pin!(cmd_vel.async_stream());
                while let Some(m) = s.next().await {
                    let Ok((t, _)) = m else { continue };
                    lock(&log).cmd_vel.push(CmdSample {
                        t_s: clock.now_s(),
                        wall: Instant::now(),
                        twist: [t.linear.x, t.linear.y, t.angular.z],
                    });
                }
            }));
        }
        {
            let log = log.clone();
            tasks.push(tokio::spawn(async move {
                let mut s = std::pin::pin!(scans.async_stream());
                while let Some(m) = s.next().await {
                    if m.is_ok() {
                        lock(&log).scans.push(Instant::now());
                    }
                }
            }));
        }
        {
            let log = log.clone();
            tasks.push(tokio::spawn(async move {
                let mut s = std::pin::pin!(obstacles.async_stream());
                while let Some(m) = s.next().await {
                    if m.is_ok() {
                        lock(&log).obstacles.push(Instant::now());
                    }
                }
            }));
        }
        {
            let (log, clock) = (log.clone(), clock.clone());
            tasks.push(tokio::spawn(async move {
                let mut s = std::pin::pin!(plan.async_stream());
                while let Some(m) = s.next().await {
                    if let Ok((p, _)) = m {
                        lock(&log).plans.push((clock.now_s(), p.poses.len()));
                    }
                }
            }));
        }
        {
            let log = log.clone();
            tasks.push(tokio::spawn(async move {
                let mut s = std::pin::pin!(reach.raw().feedback_subscription().async_stream());
                while let Some(m) = s.next().await {
                    let Ok((fb, _)) = m else { continue };
                    let f = fb.feedback;
                    let (x, y, yaw) = f.current_pose.pose.xy_yaw();
                    lock(&log).control.push(ControlSample {
                        t_s: f.current_pose.header.stamp.to_secs_f64(),
                        pose: [x, y, yaw],
                        solve_time_s: f64::from(f.solve_time),
                        iterations: f.solver_iterations,
                        distance_remaining_m: f64::from(f.distance_remaining),
                    });
                }
            }));
        }
        Ok(NavClient {
            tasks,
            to_pose,
            through,
            set_obstacles,
            log,
            clock,
            frame: "odom".into(),
            rt,
        })
    }

    /// Waits until the navigator's action servers are matched, odometry and obstacles flow and
    /// the NMPC's servers are discovered, at most `timeout`.
    pub async fn wait_ready(&self, timeout: Duration) -> Result<(), StackError> {
        let deadline = Instant::now() + timeout;
        let left = || deadline.saturating_duration_since(Instant::now());
        let to = |what: &str| StackError::Timeout {
            what: what.to_string(),
            after: timeout,
        };
        self.to_pose
            .wait_for_server(&self.rt, left())
            .await
            .map_err(|_| to("navigate_to_pose"))?;
        self.through
            .wait_for_server(&self.rt, left())
            .await
            .map_err(|_| to("navigate_through_poses"))?;
        loop {
            let (odom, obstacles, cmds) = {
                let l = lock(&self.log);
                (l.odom.len(), l.obstacles.len(), l.wheels.len())
            };
            // Odometry, obstacles and the base controller's output all flowing; /clock is live.
            if odom > 5 && obstacles > 2 && cmds > 2 && self.clock.sim_nanos().is_some() {
                break;
            }
            if Instant::now() >= deadline {
                return Err(to(&format!(
                    "odom ({odom} msgs), obstacles ({obstacles}), wheel_commands ({cmds}) and /clock"
                )));
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        // The navigator's own clients (compute_path_to_pose, reach_pose) match in the same
        // discovery round as ours did; give the slowest a moment.
        tokio::time::sleep(Duration::from_millis(300).min(left())).await;
        Ok(())
    }

    fn stamped(&self, p: [f64; 3]) -> PoseStamped {
        PoseStamped::from_xy_yaw(&self.frame, self.clock.now(), p[0], p[1], p[2])
    }

    /// Sends a NavigateToPose goal (`behavior_tree` empty = the navigator's default), resent
    /// until acknowledged; returns once accepted.
    pub async fn send_pose(
        &self,
        pose: [f64; 3],
        behavior_tree: &str,
        timeout: Duration,
    ) -> Result<SentGoal, StackError> {
        let goal = NavigateToPoseGoal {
            pose: self.stamped(pose),
            behavior_tree: behavior_tree.to_string(),
        };
        let id = self.to_pose.send_goal(goal, timeout).await.map_err(client_err)?;
        Ok(self.accepted(id))
    }

    /// Sends a NavigateThroughPoses goal, resent until acknowledged; returns once accepted.
    pub async fn send_poses(
        &self,
        poses: &[[f64; 3]],
        behavior_tree: &str,
        timeout: Duration,
    ) -> Result<SentGoal, StackError> {
        let goal = NavigateThroughPosesGoal {
            poses: Goals {
                header: Header::new(self.clock.now(), self.frame.as_str()),
                goals: poses.iter().map(|p| self.stamped(*p)).collect(),
            },
            behavior_tree: behavior_tree.to_string(),
        };
        let id = self.through.send_goal(goal, timeout).await.map_err(client_err)?;
        Ok(self.accepted(id))
    }

    fn accepted(&self, id: GoalId) -> SentGoal {
        SentGoal {
            id,
            accepted_s: self.clock.now_s(),
            accepted_wall: Instant::now(),
        }
    }

    /// Follows a NavigateToPose goal until its result (at most `timeout` of wall time), calling
    /// `on_feedback` for each feedback message.
    pub async fn pose_result(
        &self,
        goal: &SentGoal,
        timeout: Duration,
        on_feedback: impl FnMut(&Progress),
    ) -> Result<NavOutcome, StackError> {
        let (status, r, n, rec) = follow::<NavigateToPose>(&self.to_pose, goal.id, timeout, on_feedback).await?;
        Ok(self.outcome(goal, status, r.error_code, r.error_msg, n, rec))
    }

    /// Follows a NavigateThroughPoses goal until its result.
    pub async fn poses_result(
        &self,
        goal: &SentGoal,
        timeout: Duration,
        on_feedback: impl FnMut(&Progress),
    ) -> Result<NavOutcome, StackError> {
        let (status, r, n, rec) = follow::<NavigateThroughPoses>(&self.through, goal.id, timeout, on_feedback).await?;
        Ok(self.outcome(goal, status, r.error_code, r.error_msg, n, rec))
    }

    fn outcome(
        &self,
        goal: &SentGoal,
        status: GoalStatusEnum,
        error_code: u16,
        error_msg: String,
        feedback_count: usize,
        recoveries: i16,
    ) -> NavOutcome {
        NavOutcome {
            status: NavStatus::from_goal_status(status),
            error_code,
            error_msg,
            recoveries,
            feedback_count,
            accepted_s: goal.accepted_s,
            ended_s: self.clock.now_s(),
            wall_s: goal.accepted_wall.elapsed().as_secs_f64(),
        }
    }

    /// Asks the navigator to cancel a NavigateToPose goal; returns once the cancel is answered.
    pub async fn cancel_pose(&self, goal: &SentGoal, timeout: Duration) -> Result<(), StackError> {
        let resp = self.to_pose.cancel(goal.id, timeout).await.map_err(client_err)?;
        if resp.goals_canceling.is_empty() {
            return Err(StackError::Client(format!(
                "cancel refused (return code {:?})",
                resp.return_code
            )));
        }
        Ok(())
    }

    /// Adds or moves the simulator's obstacle `id` (radius <= 0 removes it); the lasers see it at once.
    pub async fn set_obstacle(&self, id: u32, x: f64, y: f64, radius: f64) -> Result<(), StackError> {
        self.rt
            .wait_for_subscriber(&self.set_obstacles, Duration::from_secs(5))
            .await
            .map_err(|e| StackError::Client(format!("set_obstacles: {e}")))?;
        let msg = ObstacleArray {
            header: Header::new(self.clock.now(), self.frame.as_str()),
            obstacles: vec![Obstacle {
                x,
                y,
                radius,
                id,
                ..Default::default()
            }],
        };
        self.set_obstacles
            .async_publish(msg)
            .await
            .map_err(|e| StackError::Client(format!("set_obstacles: {e}")))
    }

    /// A copy of everything recorded so far.
    pub fn log(&self) -> RunLog {
        lock(&self.log).clone()
    }

    /// Forgets what was recorded (e.g. between goals).
    pub fn clear_log(&self) {
        *lock(&self.log) = RunLog::default();
    }

    /// Sim time now (s).
    pub fn now_s(&self) -> f64 {
        self.clock.now_s()
    }

    /// Sleeps `d` of simulated time.
    pub async fn sleep_sim(&self, d: Duration) {
        self.clock.sleep(d).await
    }

    /// The client's node runtime.
    pub fn runtime(&self) -> &NodeRuntime {
        &self.rt
    }
}

impl Drop for NavClient {
    fn drop(&mut self) {
        for t in &self.tasks {
            t.abort();
        }
    }
}

fn lock(log: &Mutex<RunLog>) -> MutexGuard<'_, RunLog> {
    log.lock().unwrap_or_else(|e| e.into_inner())
}

fn client_err(e: ros_node::ActionError) -> StackError {
    match e {
        ros_node::ActionError::Timeout { action, what, after } => StackError::Timeout {
            what: format!("{action} {what}"),
            after,
        },
        other => StackError::Client(other.to_string()),
    }
}

/// Result of action `A`'s goal `id` with its feedback; returns status, result, feedback count, max recoveries.
async fn follow<A>(
    client: &GoalClient<A>,
    id: GoalId,
    timeout: Duration,
    mut on_feedback: impl FnMut(&Progress),
) -> Result<(GoalStatusEnum, A::Result, usize, i16), StackError>
where
    A: RosAction,
    for<'a> Progress: From<&'a A::Feedback>,
{
    let mut count = 0usize;
    let mut recoveries = 0i16;
    let (status, result) = client
        .result(id, Some(timeout), |f| {
            let p = Progress::from(&f);
            count += 1;
            recoveries = recoveries.max(p.recoveries);
            on_feedback(&p);
        })
        .await
        .map_err(client_err)?;
    Ok((status, result, count, recoveries))
}
