//! The ReachPose goal as a state machine without DDS: fed odometry samples and stepped at the
//! sampling time, it runs the controller towards the goal, or along the goal's reference path
//! (the global route) from the robot's progress on it ([`Controller::control_along`]: the NMPC
//! tracks the path at the wheel limit, [`crate::PathReference`]), succeeds inside the tolerance, and aborts with a ReachPose error code when the OCP turns
//! infeasible, the robot stalls, odometry goes stale or the solver fails repeatedly. Every end
//! (success, abort, cancel, preemption) commands zero.

use super::controller::pose_error as state_error;
use super::controller::{AlongPath, ControlOutcome, Controller, FailureKind};
use crate::path_reference::PathReference;
use mecanum_base::wrap_angle;
use thiserror::Error;

/// ReachPose result codes (omninav_msgs/action/ReachPose.action).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReachPoseError {
    /// UNKNOWN = 9200.
    Unknown,
    /// INFEASIBLE = 9201: the OCP has no collision-free solution from here.
    Infeasible,
    /// STALLED = 9202: no progress for the stall time.
    Stalled,
    /// ODOM_STALE = 9203: no odometry for the staleness timeout.
    OdomStale,
    /// SOLVER_FAILED = 9204: the solver failed `max_consecutive_failures` times in a row.
    SolverFailed,
    /// TF_ERROR = 9205: the goal's frame is not the controller's frame.
    TfError,
    /// INVALID_GOAL = 9206: NaN/inf in the goal or a negative tolerance.
    InvalidGoal,
}

impl ReachPoseError {
    /// The `error_code` of the ReachPose result.
    pub fn code(self) -> u16 {
        match self {
            Self::Unknown => 9200,
            Self::Infeasible => 9201,
            Self::Stalled => 9202,
            Self::OdomStale => 9203,
            Self::SolverFailed => 9204,
            Self::TfError => 9205,
            Self::InvalidGoal => 9206,
        }
    }
}

/// Settings of the executor.
#[derive(Debug, Clone, PartialEq)]
pub struct ExecutorSettings {
    /// Default position tolerance (m), used when a goal says 0. Allowed: finite, > 0.
    pub xy_tolerance_m: f64,
    /// Default yaw tolerance (rad), used when a goal says 0. Allowed: finite, > 0.
    pub yaw_tolerance_rad: f64,
    /// Abort STALLED after this long without progress (s). Allowed: finite, > 0.
    pub stall_time_s: f64,
    /// Progress means the distance to the goal shrank by at least this much (m). Allowed: finite, >= 0.
    pub stall_min_progress_m: f64,
    /// ... or the yaw error shrank by at least this much (rad). Allowed: finite, >= 0.
    pub stall_min_progress_rad: f64,
    /// Abort ODOM_STALE when the newest odometry is older than this (s). Allowed: finite, > 0.
    pub odom_timeout_s: f64,
    /// Abort after this many consecutive failed solves (INFEASIBLE if the last was infeasible,
    /// else SOLVER_FAILED). Allowed: >= 1.
    pub max_consecutive_failures: u32,
    /// Along a reference path, a controller without a tracking mode drives to the path pose
    /// this far beyond the robot's progress (m); the NMPC tracks the path itself. Allowed:
    /// finite, > 0.
    pub path_lookahead_m: f64,
    /// Along a reference path, the NMPC's reference moves at this fraction of the speed the wheel
    /// limits allow (1 = at the limit). Allowed: finite, in (0, 1].
    pub path_speed_fraction: f64,
}

/// The robot's progress along the path is searched this far (m) beyond the previous progress:
/// far more than one control step moves it, little enough not to jump to a later part of a
/// path that passes close by.
pub const PATH_PROJECTION_WINDOW_M: f64 = 1.0;

impl Default for ExecutorSettings {
    fn default() -> Self {
        Self {
            xy_tolerance_m: 0.05,
            yaw_tolerance_rad: 0.05,
            stall_time_s: 5.0,
            stall_min_progress_m: 0.02,
            stall_min_progress_rad: 0.02,
            odom_timeout_s: 0.5,
            max_consecutive_failures: 5,
            path_lookahead_m: 0.6,
            path_speed_fraction: 1.0,
        }
    }
}

/// An executor setting out of range.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("executor setting `{field}` = {value}: allowed {allowed}")]
pub struct ExecutorSettingsError {
    /// The field.
    pub field: &'static str,
    /// The value given.
    pub value: f64,
    /// The allowed range.
    pub allowed: &'static str,
}

impl ExecutorSettings {
    /// Checks every field's range.
    pub fn validate(&self) -> Result<(), ExecutorSettingsError> {
        let pos = |field, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(ExecutorSettingsError {
                    field,
                    value,
                    allowed: "finite, > 0",
                })
            }
        };
        let nonneg = |field, value: f64| {
            if value.is_finite() && value >= 0.0 {
                Ok(())
            } else {
                Err(ExecutorSettingsError {
                    field,
                    value,
                    allowed: "finite, >= 0",
                })
            }
        };
        pos("xy_tolerance_m", self.xy_tolerance_m)?;
        pos("yaw_tolerance_rad", self.yaw_tolerance_rad)?;
        pos("stall_time_s", self.stall_time_s)?;
        nonneg("stall_min_progress_m", self.stall_min_progress_m)?;
        nonneg("stall_min_progress_rad", self.stall_min_progress_rad)?;
        pos("odom_timeout_s", self.odom_timeout_s)?;
        pos("path_lookahead_m", self.path_lookahead_m)?;
        if !(self.path_speed_fraction.is_finite() && self.path_speed_fraction > 0.0 && self.path_speed_fraction <= 1.0)
        {
            return Err(ExecutorSettingsError {
                field: "path_speed_fraction",
                value: self.path_speed_fraction,
                allowed: "finite, in (0, 1]",
            });
        }
        if self.max_consecutive_failures < 1 {
            return Err(ExecutorSettingsError {
                field: "max_consecutive_failures",
                value: self.max_consecutive_failures as f64,
                allowed: ">= 1",
            });
        }
        Ok(())
    }
}

/// A rejected odometry sample.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum OdomError {
    /// A coordinate or the time is NaN or infinite.
    #[error("odometry rejected: {0} is not finite")]
    NotFinite(&'static str),
}

/// One ReachPose goal in the controller's frame.
#[derive(Debug, Clone, PartialEq)]
pub struct ReachGoal {
    /// Target [x (m), y (m), yaw (rad)].
    pub pose: [f64; 3],
    /// Position tolerance (m); 0 = the executor's default.
    pub xy_tolerance_m: f64,
    /// Yaw tolerance (rad); 0 = the executor's default.
    pub yaw_tolerance_rad: f64,
    /// Optional reference path [x, y, yaw]; empty = drive to `pose` directly.
    pub path: Vec<[f64; 3]>,
}

impl ReachGoal {
    /// A goal at `pose` with the default tolerances and no path.
    pub fn at(pose: [f64; 3]) -> Self {
        Self {
            pose,
            xy_tolerance_m: 0.0,
            yaw_tolerance_rad: 0.0,
            path: Vec::new(),
        }
    }
}

/// Feedback of one control step.
#[derive(Debug, Clone, PartialEq)]
pub struct Feedback {
    /// The pose the step started from [x, y, yaw].
    pub current_pose: [f64; 3],
    /// Distance to the goal position (m).
    pub distance_remaining_m: f64,
    /// Absolute wrapped yaw error to the goal (rad).
    pub yaw_remaining_rad: f64,
    /// Wall time of the solve (s).
    pub solve_time_s: f64,
    /// SQP iterations of the solve.
    pub iterations: u32,
    /// Whether the solve succeeded (else the command is the controller's fallback).
    pub solved: bool,
    /// The pose the controller steered to this step: the goal, or along a reference path the
    /// path pose at the robot's progress.
    pub target: [f64; 3],
    /// Along a reference path, the robot's progress on it (arc length, m); 0 without a path.
    pub path_progress_m: f64,
}

/// How a goal ended.
#[derive(Debug, Clone, PartialEq)]
pub enum GoalEnd {
    /// Inside the tolerance.
    Succeeded,
    /// Aborted with a code and a message.
    Aborted(ReachPoseError, String),
    /// Canceled by the client, or preempted by a new goal.
    Canceled,
}

/// The outcome of one executor step.
#[derive(Debug, Clone, PartialEq)]
pub enum Tick {
    /// No goal is active: the executor commands nothing.
    Idle,
    /// Waiting for the first odometry of this goal: command zero.
    WaitingForOdometry,
    /// Drive with these wheel speeds (rad/s) until the next step.
    Drive {
        /// The command.
        wheels_rad_s: [f64; 4],
        /// Progress.
        feedback: Feedback,
    },
    /// The goal ended: command zero now.
    Done {
        /// Why.
        end: GoalEnd,
        /// The newest pose (the start pose of the goal when none came).
        final_pose: Option<[f64; 3]>,
    },
}

#[derive(Debug, Clone)]
struct Active {
    goal: ReachGoal,
    xy_tol_m: f64,
    yaw_tol_rad: f64,
    started_s: f64,
    best_xy_m: f64,
    best_yaw_rad: f64,
    last_progress_s: f64,
    failures: u32,
    /// The goal's path (ending on the goal pose), if it has one.
    path: Option<PathReference>,
    /// Progress along `path` (arc length, m), never decreasing.
    path_s: f64,
    best_path_s: f64,
}

/// The ReachPose state machine. One goal at a time: [`ReachPoseExecutor::start`] preempts.
#[derive(Debug, Clone)]
pub struct ReachPoseExecutor {
    settings: ExecutorSettings,
    odom: Option<(f64, [f64; 3])>,
    active: Option<Active>,
}

impl ReachPoseExecutor {
    /// A new idle executor.
    pub fn new(settings: ExecutorSettings) -> Result<Self, ExecutorSettingsError> {
        settings.validate()?;
        Ok(Self {
            settings,
            odom: None,
            active: None,
        })
    }

    /// The settings in use.
    pub fn settings(&self) -> &ExecutorSettings {
        &self.settings
    }

    /// Replaces the settings (checked first; the old ones stay on error). Applies at the next step.
    pub fn set_settings(&mut self, settings: ExecutorSettings) -> Result<(), ExecutorSettingsError> {
        settings.validate()?;
        self.settings = settings;
        Ok(())
    }

    /// Records an odometry pose [x, y, yaw] received at `now_s` (the node's clock). A NaN or
    /// infinite sample is rejected and changes nothing.
    pub fn on_odometry(&mut self, now_s: f64, pose: [f64; 3]) -> Result<(), OdomError> {
        if !now_s.is_finite() {
            return Err(OdomError::NotFinite("time"));
        }
        for (name, v) in ["x", "y", "yaw"].into_iter().zip(pose) {
            if !v.is_finite() {
                return Err(OdomError::NotFinite(name));
            }
        }
        self.odom = Some((now_s, [pose[0], pose[1], wrap_angle(pose[2])]));
        Ok(())
    }

    /// The newest odometry pose and its receipt time, if any.
    pub fn odometry(&self) -> Option<(f64, [f64; 3])> {
        self.odom
    }

    /// Whether a goal is running.
    pub fn is_active(&self) -> bool {
        self.active.is_some()
    }

    /// The running goal, if any.
    pub fn goal(&self) -> Option<&ReachGoal> {
        self.active.as_ref().map(|a| &a.goal)
    }

    /// Starts `goal` at `now_s`, replacing (preempting) any running goal, whose end is returned
    /// as [`GoalEnd::Canceled`]. An invalid goal (non-finite numbers, negative tolerance) is not
    /// started: `Err` carries INVALID_GOAL and the reason, and the previous goal is still preempted.
    pub fn start(
        &mut self,
        now_s: f64,
        goal: ReachGoal,
        controller: &mut dyn Controller,
    ) -> (Option<GoalEnd>, Result<(), (ReachPoseError, String)>) {
        let preempted = self.active.take().map(|_| GoalEnd::Canceled);
        if let Err(why) = validate_goal(&goal) {
            return (preempted, Err((ReachPoseError::InvalidGoal, why)));
        }
        let path = if goal.path.is_empty() {
            None
        } else {
            let mut poses = goal.path.clone();
            if poses
                .last()
                .is_some_and(|p| (p[0] - goal.pose[0]).hypot(p[1] - goal.pose[1]) > 1e-9)
            {
                poses.push(goal.pose);
            } else if let Some(last) = poses.last_mut() {
                last[2] = goal.pose[2];
            }
            match PathReference::new(&poses) {
                Ok(p) => Some(p),
                Err(e) => return (preempted, Err((ReachPoseError::InvalidGoal, e.to_string()))),
            }
        };
        controller.reset();
        let xy_tol_m = if goal.xy_tolerance_m > 0.0 {
            goal.xy_tolerance_m
        } else {
            self.settings.xy_tolerance_m
        };
        let yaw_tol_rad = if goal.yaw_tolerance_rad > 0.0 {
            goal.yaw_tolerance_rad
        } else {
            self.settings.yaw_tolerance_rad
        };
        self.active = Some(Active {
            goal,
            xy_tol_m,
            yaw_tol_rad,
            started_s: now_s,
            best_xy_m: f64::INFINITY,
            best_yaw_rad: f64::INFINITY,
            last_progress_s: now_s,
            failures: 0,
            path,
            path_s: 0.0,
            best_path_s: 0.0,
        });
        (preempted, Ok(()))
    }

    /// Cancels the running goal: the caller commands zero at once. Returns whether one ran.
    pub fn cancel(&mut self) -> bool {
        self.active.take().is_some()
    }

    /// One control step at `now_s` around `circles` `[x, y, radius]` (m).
    pub fn step(&mut self, now_s: f64, controller: &mut dyn Controller, circles: &[[f64; 3]]) -> Tick {
        let Some(active) = self.active.as_mut() else {
            return Tick::Idle;
        };
        let settings = &self.settings;
        // Odometry: an old sample (from before the goal) counts from its receipt time.
        let (stamp_s, pose) = match self.odom {
            Some(o) => o,
            None => {
                if now_s - active.started_s > settings.odom_timeout_s {
                    self.active = None;
                    return Tick::Done {
                        end: GoalEnd::Aborted(
                            ReachPoseError::OdomStale,
                            format!("no odometry within {} s of the goal", settings.odom_timeout_s),
                        ),
                        final_pose: None,
                    };
                }
                return Tick::WaitingForOdometry;
            }
        };
        let age_s = now_s - stamp_s;
        if age_s > settings.odom_timeout_s {
            self.active = None;
            return Tick::Done {
                end: GoalEnd::Aborted(
                    ReachPoseError::OdomStale,
                    format!("odometry is {age_s:.3} s old (timeout {} s)", settings.odom_timeout_s),
                ),
                final_pose: Some(pose),
            };
        }
        let err = state_error(&pose, &active.goal.pose);
        let dist_m = err[0].hypot(err[1]);
        let yaw_rad = err[2].abs();
        if dist_m <= active.xy_tol_m && yaw_rad <= active.yaw_tol_rad {
            self.active = None;
            return Tick::Done {
                end: GoalEnd::Succeeded,
                final_pose: Some(pose),
            };
        }
        // Progress: the best distance or yaw error so far improved by a margin.
        if dist_m < active.best_xy_m - settings.stall_min_progress_m {
            active.best_xy_m = dist_m;
            active.last_progress_s = now_s;
        }
        if yaw_rad < active.best_yaw_rad - settings.stall_min_progress_rad {
            active.best_yaw_rad = yaw_rad;
            active.last_progress_s = now_s;
        }
        // Along a path, getting further along it is progress too (a route may first lead away
        // from the goal).
        if let Some(path) = &active.path {
            active.path_s = path.project([pose[0], pose[1]], active.path_s, PATH_PROJECTION_WINDOW_M);
            if active.path_s > active.best_path_s + settings.stall_min_progress_m {
                active.best_path_s = active.path_s;
                active.last_progress_s = now_s;
            }
        }
        if now_s - active.last_progress_s > settings.stall_time_s {
            let msg = format!(
                "no progress for {:.1} s at ({:.3}, {:.3}); {:.3} m and {:.3} rad from the goal",
                now_s - active.last_progress_s,
                pose[0],
                pose[1],
                dist_m,
                yaw_rad
            );
            self.active = None;
            return Tick::Done {
                end: GoalEnd::Aborted(ReachPoseError::Stalled, msg),
                final_pose: Some(pose),
            };
        }
        let (target, step) = match &active.path {
            Some(path) => {
                let along = AlongPath {
                    progress_m: active.path_s,
                    lookahead_m: settings.path_lookahead_m,
                    speed_fraction: settings.path_speed_fraction,
                };
                (
                    path.pose_at(active.path_s),
                    controller.control_along(&pose, path, &along, circles),
                )
            }
            None => (active.goal.pose, controller.control(&pose, &active.goal.pose, circles)),
        };
        match &step.outcome {
            ControlOutcome::Solved => active.failures = 0,
            ControlOutcome::Failed(kind, why) => {
                active.failures += 1;
                let end = match kind {
                    FailureKind::GoalInObstacle => Some((
                        ReachPoseError::Infeasible,
                        format!("the goal is inside an obstacle: {why}"),
                    )),
                    _ if active.failures >= settings.max_consecutive_failures => {
                        let code = if *kind == FailureKind::Infeasible {
                            ReachPoseError::Infeasible
                        } else {
                            ReachPoseError::SolverFailed
                        };
                        Some((
                            code,
                            format!("{} consecutive failed solves, the last: {why}", active.failures),
                        ))
                    }
                    _ => None,
                };
                if let Some((code, msg)) = end {
                    self.active = None;
                    return Tick::Done {
                        end: GoalEnd::Aborted(code, msg),
                        final_pose: Some(pose),
                    };
                }
            }
        }
        let wheels_rad_s = if step.wheels_rad_s.iter().all(|w| w.is_finite()) {
            step.wheels_rad_s
        } else {
            [0.0; 4]
        };
        Tick::Drive {
            wheels_rad_s,
            feedback: Feedback {
                current_pose: pose,
                distance_remaining_m: dist_m,
                yaw_remaining_rad: yaw_rad,
                solve_time_s: step.solve_time_s,
                iterations: step.iterations,
                solved: step.outcome == ControlOutcome::Solved,
                target,
                path_progress_m: active.path_s,
            },
        }
    }
}

fn validate_goal(goal: &ReachGoal) -> Result<(), String> {
    if !goal.pose.iter().all(|v| v.is_finite()) {
        return Err(format!("goal pose {:?} is not finite", goal.pose));
    }
    for (name, v) in [
        ("xy_tolerance", goal.xy_tolerance_m),
        ("yaw_tolerance", goal.yaw_tolerance_rad),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(format!("{name} = {v}: allowed finite, >= 0 (0 = the server's default)"));
        }
    }
    if let Some(i) = goal.path.iter().position(|p| !p.iter().all(|v| v.is_finite())) {
        return Err(format!("path pose {i} is not finite"));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::super::controller::ControlStep;
    use super::*;
    use mecanum_base::MecanumGeometry;

    /// Drives straight at the target at a fixed speed, or fails as scripted.
    struct Scripted {
        geometry: MecanumGeometry,
        speed_m_s: f64,
        fail: Option<FailureKind>,
        resets: u32,
        targets: Vec<[f64; 3]>,
    }

    impl Scripted {
        fn new() -> Self {
            Self {
                geometry: MecanumGeometry::PAPER,
                speed_m_s: 0.3,
                fail: None,
                resets: 0,
                targets: Vec::new(),
            }
        }
    }

    impl Controller for Scripted {
        fn control(&mut self, state: &[f64; 3], goal: &[f64; 3], _circles: &[[f64; 3]]) -> ControlStep {
            self.targets.push(*goal);
            if let Some(kind) = self.fail {
                return ControlStep {
                    wheels_rad_s: [0.0; 4],
                    outcome: ControlOutcome::Failed(kind, "scripted".into()),
                    solve_time_s: 0.001,
                    iterations: 1,
                };
            }
            let e = state_error(goal, state);
            let d = e[0].hypot(e[1]).max(1e-9);
            let v = self.speed_m_s.min(d / 0.1);
            // World velocity -> body velocity.
            let (s, c) = state[2].sin_cos();
            let (vxw, vyw) = (v * e[0] / d, v * e[1] / d);
            let twist = mecanum_base::kinematics::BodyTwist {
                vx_m_s: c * vxw + s * vyw,
                vy_m_s: -s * vxw + c * vyw,
                wz_rad_s: (e[2] / 0.1).clamp(-1.0, 1.0),
            };
            ControlStep {
                wheels_rad_s: self.geometry.inverse(twist),
                outcome: ControlOutcome::Solved,
                solve_time_s: 0.002,
                iterations: 2,
            }
        }
        fn prediction(&self) -> Vec<[f64; 3]> {
            Vec::new()
        }
        fn reset(&mut self) {
            self.resets += 1;
        }
        fn model_step(&self, state: &[f64; 3], u: &[f64; 4]) -> [f64; 3] {
            super::super::controller::euler_step(&self.geometry, self.dt_s(), state, u)
        }
        fn dt_s(&self) -> f64 {
            0.1
        }
        fn robot_radius_m(&self) -> f64 {
            0.2
        }
        fn geometry(&self) -> MecanumGeometry {
            self.geometry
        }
    }

    fn exec() -> ReachPoseExecutor {
        ReachPoseExecutor::new(ExecutorSettings::default()).expect("settings")
    }

    /// Closed loop: step, integrate, feed odometry, until the goal ends or `max_steps`.
    fn run(ex: &mut ReachPoseExecutor, c: &mut Scripted, mut pose: [f64; 3], t0: f64, max_steps: usize) -> (Tick, f64) {
        let mut t = t0;
        for _ in 0..max_steps {
            ex.on_odometry(t, pose).expect("finite");
            match ex.step(t, c, &[]) {
                Tick::Drive { wheels_rad_s, .. } => pose = c.model_step(&pose, &wheels_rad_s),
                other => return (other, t),
            }
            t += c.dt_s();
        }
        (Tick::Idle, t)
    }

    #[test]
    fn reaches_the_goal_then_stops() {
        let (mut ex, mut c) = (exec(), Scripted::new());
        let (prev, started) = ex.start(0.0, ReachGoal::at([1.0, 0.5, 0.3]), &mut c);
        assert_eq!(prev, None);
        assert!(started.is_ok());
        assert_eq!(c.resets, 1);
        let (tick, _) = run(&mut ex, &mut c, [0.0, 0.0, 0.0], 0.0, 200);
        match tick {
            Tick::Done {
                end: GoalEnd::Succeeded,
                final_pose: Some(p),
            } => {
                assert!((p[0] - 1.0).hypot(p[1] - 0.5) <= 0.05);
                assert!((p[2] - 0.3).abs() <= 0.05);
            }
            other => panic!("expected success, got {other:?}"),
        }
        assert!(!ex.is_active());
        assert_eq!(ex.step(100.0, &mut c, &[]), Tick::Idle);
    }

    #[test]
    fn goal_tolerance_overrides_the_default() {
        let (mut ex, mut c) = (exec(), Scripted::new());
        let goal = ReachGoal {
            xy_tolerance_m: 0.5,
            yaw_tolerance_rad: 0.5,
            ..ReachGoal::at([0.4, 0.0, 0.2])
        };
        let _ = ex.start(0.0, goal, &mut c);
        ex.on_odometry(0.0, [0.0, 0.0, 0.0]).expect("finite");
        assert!(matches!(
            ex.step(0.0, &mut c, &[]),
            Tick::Done {
                end: GoalEnd::Succeeded,
                ..
            }
        ));
    }

    #[test]
    fn non_finite_odometry_is_rejected_and_not_used() {
        let (mut ex, mut c) = (exec(), Scripted::new());
        ex.on_odometry(0.0, [0.0, 0.0, 0.0]).expect("finite");
        assert_eq!(
            ex.on_odometry(0.1, [f64::NAN, 0.0, 0.0]),
            Err(OdomError::NotFinite("x"))
        );
        assert_eq!(
            ex.on_odometry(0.1, [0.0, 0.0, f64::INFINITY]),
            Err(OdomError::NotFinite("yaw"))
        );
        assert_eq!(ex.odometry(), Some((0.0, [0.0, 0.0, 0.0])));
        let _ = ex.start(0.1, ReachGoal::at([1.0, 0.0, 0.0]), &mut c);
        match ex.step(0.2, &mut c, &[]) {
            Tick::Drive { feedback, .. } => assert_eq!(feedback.current_pose, [0.0, 0.0, 0.0]),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn stale_odometry_aborts() {
        let (mut ex, mut c) = (exec(), Scripted::new());
        let _ = ex.start(0.0, ReachGoal::at([1.0, 0.0, 0.0]), &mut c);
        ex.on_odometry(0.0, [0.0, 0.0, 0.0]).expect("finite");
        assert!(matches!(ex.step(0.4, &mut c, &[]), Tick::Drive { .. }));
        match ex.step(0.6, &mut c, &[]) {
            Tick::Done {
                end: GoalEnd::Aborted(ReachPoseError::OdomStale, _),
                final_pose,
            } => {
                assert_eq!(final_pose, Some([0.0, 0.0, 0.0]))
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn no_odometry_at_all_waits_then_aborts() {
        let (mut ex, mut c) = (exec(), Scripted::new());
        let _ = ex.start(10.0, ReachGoal::at([1.0, 0.0, 0.0]), &mut c);
        assert_eq!(ex.step(10.3, &mut c, &[]), Tick::WaitingForOdometry);
        assert!(matches!(
            ex.step(10.6, &mut c, &[]),
            Tick::Done {
                end: GoalEnd::Aborted(ReachPoseError::OdomStale, _),
                final_pose: None
            }
        ));
    }

    #[test]
    fn stall_aborts_after_the_stall_time() {
        let (mut ex, mut c) = (exec(), Scripted::new());
        c.speed_m_s = 0.0; // solves, but never moves
        let _ = ex.start(0.0, ReachGoal::at([1.0, 0.0, 0.0]), &mut c);
        let (tick, t) = run(&mut ex, &mut c, [0.0, 0.0, 0.0], 0.0, 200);
        assert!(
            matches!(
                tick,
                Tick::Done {
                    end: GoalEnd::Aborted(ReachPoseError::Stalled, _),
                    ..
                }
            ),
            "{tick:?}"
        );
        assert!(t > 5.0 && t < 5.3, "stalled at {t}");
    }

    #[test]
    fn slow_progress_is_not_a_stall() {
        let (mut ex, mut c) = (exec(), Scripted::new());
        c.speed_m_s = 0.03; // 3 mm per step: 2 cm in well under the stall time
        let _ = ex.start(0.0, ReachGoal::at([0.5, 0.0, 0.0]), &mut c);
        let (tick, _) = run(&mut ex, &mut c, [0.0, 0.0, 0.0], 0.0, 400);
        assert!(
            matches!(
                tick,
                Tick::Done {
                    end: GoalEnd::Succeeded,
                    ..
                }
            ),
            "{tick:?}"
        );
    }

    #[test]
    fn repeated_failures_abort_with_the_kind_of_the_last() {
        for (kind, code) in [
            (FailureKind::Other, ReachPoseError::SolverFailed),
            (FailureKind::Infeasible, ReachPoseError::Infeasible),
        ] {
            let (mut ex, mut c) = (exec(), Scripted::new());
            c.fail = Some(kind);
            let _ = ex.start(0.0, ReachGoal::at([1.0, 0.0, 0.0]), &mut c);
            let mut ticks = Vec::new();
            for k in 0..10 {
                let t = k as f64 * 0.1;
                ex.on_odometry(t, [0.0, 0.0, 0.0]).expect("finite");
                let tick = ex.step(t, &mut c, &[]);
                let done = matches!(tick, Tick::Done { .. });
                ticks.push(tick);
                if done {
                    break;
                }
            }
            assert_eq!(ticks.len(), 5, "aborts at the 5th consecutive failure");
            assert!(ticks[..4]
                .iter()
                .all(|t| matches!(t, Tick::Drive { feedback, .. } if !feedback.solved)));
            assert!(matches!(&ticks[4], Tick::Done { end: GoalEnd::Aborted(c, _), .. } if *c == code));
        }
    }

    #[test]
    fn a_success_resets_the_failure_count() {
        let (mut ex, mut c) = (exec(), Scripted::new());
        let _ = ex.start(0.0, ReachGoal::at([5.0, 0.0, 0.0]), &mut c);
        let mut pose = [0.0, 0.0, 0.0];
        for k in 0..40 {
            let t = k as f64 * 0.1;
            c.fail = if k % 5 == 4 { None } else { Some(FailureKind::Other) };
            ex.on_odometry(t, pose).expect("finite");
            match ex.step(t, &mut c, &[]) {
                Tick::Drive { wheels_rad_s, .. } => pose = c.model_step(&pose, &wheels_rad_s),
                other => panic!("step {k}: {other:?}"),
            }
        }
    }

    #[test]
    fn goal_in_obstacle_aborts_at_once() {
        let (mut ex, mut c) = (exec(), Scripted::new());
        c.fail = Some(FailureKind::GoalInObstacle);
        let _ = ex.start(0.0, ReachGoal::at([1.0, 0.0, 0.0]), &mut c);
        ex.on_odometry(0.0, [0.0, 0.0, 0.0]).expect("finite");
        assert!(matches!(
            ex.step(0.0, &mut c, &[]),
            Tick::Done {
                end: GoalEnd::Aborted(ReachPoseError::Infeasible, _),
                ..
            }
        ));
    }

    #[test]
    fn invalid_goals_are_refused_with_the_reason() {
        let (mut ex, mut c) = (exec(), Scripted::new());
        for goal in [
            ReachGoal::at([f64::NAN, 0.0, 0.0]),
            ReachGoal {
                xy_tolerance_m: -0.1,
                ..ReachGoal::at([1.0, 0.0, 0.0])
            },
            ReachGoal {
                path: vec![[0.0, f64::INFINITY, 0.0]],
                ..ReachGoal::at([1.0, 0.0, 0.0])
            },
        ] {
            let (_, r) = ex.start(0.0, goal, &mut c);
            assert!(matches!(r, Err((ReachPoseError::InvalidGoal, _))), "{r:?}");
            assert!(!ex.is_active());
        }
    }

    #[test]
    fn a_new_goal_preempts_and_cancel_stops() {
        let (mut ex, mut c) = (exec(), Scripted::new());
        let _ = ex.start(0.0, ReachGoal::at([1.0, 0.0, 0.0]), &mut c);
        let (prev, r) = ex.start(0.1, ReachGoal::at([0.0, 1.0, 0.0]), &mut c);
        assert_eq!(prev, Some(GoalEnd::Canceled));
        assert!(r.is_ok());
        assert_eq!(ex.goal().map(|g| g.pose), Some([0.0, 1.0, 0.0]));
        assert!(ex.cancel());
        assert!(!ex.cancel());
        ex.on_odometry(0.2, [0.0, 0.0, 0.0]).expect("finite");
        assert_eq!(ex.step(0.2, &mut c, &[]), Tick::Idle);
    }

    #[test]
    fn follows_the_reference_path_then_the_goal() {
        let (mut ex, mut c) = (exec(), Scripted::new());
        let path: Vec<[f64; 3]> = (1..=20)
            .map(|k| [0.0, 0.1 * k as f64, 0.0])
            .chain([[1.0, 2.0, 0.0]])
            .collect();
        let goal = ReachGoal {
            path,
            ..ReachGoal::at([1.0, 2.0, 0.0])
        };
        let _ = ex.start(0.0, goal, &mut c);
        let (tick, _) = run(&mut ex, &mut c, [0.0, 0.0, 0.0], 0.0, 400);
        assert!(
            matches!(
                tick,
                Tick::Done {
                    end: GoalEnd::Succeeded,
                    ..
                }
            ),
            "{tick:?}"
        );
        // It went up the y axis first: the first targets are path poses on x = 0, the lookahead
        // (0.6 m) beyond the robot's progress (the path starts at y = 0.1).
        assert!(
            (c.targets[0][1] - 0.7).abs() < 1e-9 && c.targets[0][0] == 0.0,
            "{:?}",
            c.targets[0]
        );
        assert!(c.targets.iter().take(5).all(|t| t[0] == 0.0));
        assert_eq!(c.targets.last(), Some(&[1.0, 2.0, 0.0]));
    }

    #[test]
    fn progress_along_a_path_leading_away_from_the_goal_is_not_a_stall() {
        // 3 m away from the goal and back: 10 s of the distance to the goal not shrinking.
        let (mut ex, mut c) = (exec(), Scripted::new());
        let mut path: Vec<[f64; 3]> = (0..=30).map(|k| [0.1 * k as f64, 0.0, 0.0]).collect();
        path.extend((0..=30).map(|k| [3.0 - 0.1 * k as f64, 1.0, 0.0]));
        let goal = ReachGoal {
            path,
            ..ReachGoal::at([0.0, 1.0, 0.0])
        };
        let _ = ex.start(0.0, goal, &mut c);
        let (tick, t) = run(&mut ex, &mut c, [0.0, 0.0, 0.0], 0.0, 1000);
        assert!(
            matches!(
                tick,
                Tick::Done {
                    end: GoalEnd::Succeeded,
                    ..
                }
            ),
            "{tick:?}"
        );
        assert!(t > 15.0, "went the whole way round: {t} s");
    }

    #[test]
    fn settings_are_validated_and_kept_on_error() {
        let mut ex = exec();
        let bad = ExecutorSettings {
            stall_time_s: -1.0,
            ..ExecutorSettings::default()
        };
        let e = ex.set_settings(bad).expect_err("negative stall time");
        assert_eq!(e.field, "stall_time_s");
        assert_eq!(ex.settings(), &ExecutorSettings::default());
        assert!(ExecutorSettings {
            max_consecutive_failures: 0,
            ..ExecutorSettings::default()
        }
        .validate()
        .is_err());
        for f in [0.0, 1.5, f64::NAN] {
            let e = ExecutorSettings {
                path_speed_fraction: f,
                ..ExecutorSettings::default()
            }
            .validate()
            .expect_err("speed fraction out of range");
            assert_eq!(e.field, "path_speed_fraction");
        }
    }
}
