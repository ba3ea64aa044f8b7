//! The node's ROS parameters as one typed struct (served by `params`' parameter services and
//! tunable while running with `ros2 param set`), and their translation into the NMPC, executor
//! and planner settings. A value that any of those would refuse is refused at the parameter, with
//! the parameter's name and the allowed range.

use super::executor::{ExecutorSettings, ExecutorSettingsError};
use super::planner::PlanSettings;
use crate::route::MemorySettings;
use crate::settings::{NmpcSettings, SettingsError, SqpMode};
use mecanum_base::MecanumGeometry;
use params::{NodeParams, ParamError, ParamSpec};

/// Parameters of the `nmpc_controller` node. Defaults: the paper's sim1 set-up.
#[derive(Debug, Clone, PartialEq)]
pub struct NmpcNodeParams {
    /// `Q`: diagonal state weight [x, y, yaw].
    pub q: Vec<f64>,
    /// `R`: diagonal input weight, one per wheel (FL, FR, RL, RR).
    pub r: Vec<f64>,
    /// `P`: diagonal terminal weight [x, y, yaw].
    pub p: Vec<f64>,
    /// `N`: horizon (steps).
    pub horizon: usize,
    /// `dt`: sampling time of the prediction and of the control loop (s).
    pub dt_s: f64,
    /// `u_min`: lower wheel-speed limit (rad/s).
    pub u_min_rad_s: f64,
    /// `u_max`: upper wheel-speed limit (rad/s).
    pub u_max_rad_s: f64,
    /// `wheel_radius` (m).
    pub wheel_radius_m: f64,
    /// `lx`: half wheel-base (m).
    pub lx_m: f64,
    /// `ly`: half track (m).
    pub ly_m: f64,
    /// `robot_radius`: footprint radius (m).
    pub robot_radius_m: f64,
    /// `safety_radius`: the footprint radius the NMPC keeps from sensed obstacles (m): the robot
    /// centre stays `safety_radius + r` from a scan circle of radius `r` (its points lie within
    /// `r` of its centre, so at least `safety_radius` from every laser point: the paper's Eq. 14).
    /// Known circles are kept `robot_radius + r` away. Default 0.2 (= `robot_radius`).
    pub safety_radius_m: f64,
    /// `sqp_mode`: `converged` or `rti` (one QP per step).
    pub sqp_mode: String,
    /// `max_sqp_iterations` per control step in `converged` mode.
    pub max_sqp_iterations: usize,
    /// `xy_goal_tolerance` (m).
    pub xy_goal_tolerance_m: f64,
    /// `yaw_goal_tolerance` (rad).
    pub yaw_goal_tolerance_rad: f64,
    /// `stall_time`: abort STALLED after this long without progress (s).
    pub stall_time_s: f64,
    /// `stall_min_progress`: what counts as progress (m; the same number in rad for the yaw).
    pub stall_min_progress_m: f64,
    /// `odom_timeout`: abort ODOM_STALE when odometry is older (s).
    pub odom_timeout_s: f64,
    /// `max_consecutive_failures` of the solver before aborting.
    pub max_consecutive_failures: u32,
    /// `path_lookahead`: along a ReachPose reference path, a controller without a tracking mode
    /// drives to the path pose this far beyond the robot's progress (m); the NMPC tracks the
    /// path at the wheel limit.
    pub path_lookahead_m: f64,
    /// `known_obstacles`: circles known beforehand, flat `[x, y, radius, x, y, radius, ...]` (m).
    pub known_obstacles: Vec<f64>,
    /// `obstacle_timeout`: ignore an `obstacles` message older than this (s).
    pub obstacle_timeout_s: f64,
    /// `global_frame` (Nav2's name): the frame the NMPC, its obstacles, goals and plans live in.
    /// Default `odom`, as Nav2's controller_server: odometry's frame is continuous (REP-105), so
    /// a localization's correction (a `map -> odom` jump) never jumps the NMPC's state. Goals in
    /// any frame TF knows (`map`) are transformed into it when received; set it to `map` to
    /// plan and track in the map frame (the pose is then re-read from TF every control step,
    /// so a relocalization moves the robot's estimate, not the goal).
    pub global_frame: String,
    /// `robot_base_frame` (Nav2's name): the robot's frame; its pose is TF `global_frame` <-
    /// `robot_base_frame` (odometry's child frame, e.g. `base_footprint`, when the driver
    /// publishes no `base_link`). Default `base_link`. Also the header frame of stamped `cmd_vel`.
    pub robot_base_frame: String,
    /// `odom_topic` (Nav2's name): the nav_msgs/Odometry topic. Default `odom`. Gives the
    /// freshness (`odom_timeout`) and, when TF has no `global_frame` <- `robot_base_frame`, the
    /// pose (through TF `global_frame` <- the message's frame).
    pub odom_topic: String,
    /// `transform_tolerance` (Nav2's name): how old (s) a transform may be and still be used.
    pub transform_tolerance_s: f64,
    /// `planner_time_budget`: wall-time budget of one compute_path_to_pose (s).
    pub planner_time_budget_s: f64,
    /// `planner_max_sim_time`: simulated time a rollout may take to reach the goal (s).
    pub planner_max_sim_time_s: f64,
    /// `route_margin`: the route planner's margin beyond the footprint (m).
    pub route_margin_m: f64,
    /// `obstacle_memory_time`: the `route` planner plans on every circle seen within this long
    /// (s), not only on the latest `obstacles` message (see [`crate::route::ObstacleMemory`]);
    /// `~/clear_entirely_obstacle_memory` forgets them. A change empties the memory.
    pub obstacle_memory_time_s: f64,
    /// `result_max_poses`: at most this many poses in a ComputePathToPose result, evenly
    /// decimated, first and last kept (0 = all). The `plan` topic always carries all of them.
    /// Workaround: rustdds 0.15.1 service replies above ~1.4 KB (about 15 poses) do not reach
    /// Fast DDS clients (and trip a rustdds debug assertion).
    pub result_max_poses: usize,
    /// `enable_stamped_cmd_vel` (Nav2's name): publish `cmd_vel` as geometry_msgs/TwistStamped
    /// (header frame `robot_base_frame`, stamp = the node clock) instead of Twist. Read at
    /// start-up only (read-only: the topic's type cannot change while running). Default false;
    /// every node that publishes or reads cmd_vel has this parameter: set it alike on all.
    pub enable_stamped_cmd_vel: bool,
}

impl Default for NmpcNodeParams {
    fn default() -> Self {
        let s = NmpcSettings::default();
        let e = ExecutorSettings::default();
        let pl = PlanSettings::default();
        Self {
            q: s.q.to_vec(),
            r: s.r.to_vec(),
            p: s.p.to_vec(),
            horizon: s.horizon,
            dt_s: s.dt_s,
            u_min_rad_s: s.u_min_rad_s,
            u_max_rad_s: s.u_max_rad_s,
            wheel_radius_m: MecanumGeometry::PAPER.wheel_radius_m,
            lx_m: MecanumGeometry::PAPER.half_wheelbase_m,
            ly_m: MecanumGeometry::PAPER.half_track_m,
            robot_radius_m: s.robot_radius_m,
            safety_radius_m: s.robot_radius_m,
            sqp_mode: "converged".into(),
            max_sqp_iterations: s.max_sqp_iterations,
            xy_goal_tolerance_m: e.xy_tolerance_m,
            yaw_goal_tolerance_rad: e.yaw_tolerance_rad,
            stall_time_s: e.stall_time_s,
            stall_min_progress_m: e.stall_min_progress_m,
            odom_timeout_s: e.odom_timeout_s,
            max_consecutive_failures: e.max_consecutive_failures,
            path_lookahead_m: e.path_lookahead_m,
            known_obstacles: Vec::new(),
            obstacle_timeout_s: 2.0,
            global_frame: "odom".into(),
            odom_topic: "odom".into(),
            transform_tolerance_s: 0.1,
            planner_time_budget_s: pl.time_budget_s,
            planner_max_sim_time_s: pl.max_sim_time_s,
            route_margin_m: pl.route_margin_m,
            obstacle_memory_time_s: MemorySettings::default().keep_s,
            result_max_poses: 0,
            enable_stamped_cmd_vel: false,
            robot_base_frame: "base_link".into(),
        }
    }
}

/// The settings the node builds from its parameters, each checked as its consumer checks it.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckedSettings {
    /// For `Nmpc::new` / `Nmpc::set_settings` (passed [`NmpcSettings::validate`]).
    pub nmpc: NmpcSettings,
    /// For `Nmpc::new` (passed [`MecanumGeometry::validate`]).
    pub geometry: MecanumGeometry,
    /// For `ReachPoseExecutor::new` / `set_settings` (passed [`ExecutorSettings::validate`]).
    pub executor: ExecutorSettings,
}

/// The parameter name of an [`ExecutorSettings`] field, for errors.
fn param_of_executor_setting(field: &str) -> &'static str {
    match field {
        "xy_tolerance_m" => "xy_goal_tolerance",
        "yaw_tolerance_rad" => "yaw_goal_tolerance",
        "stall_time_s" => "stall_time",
        "stall_min_progress_m" | "stall_min_progress_rad" => "stall_min_progress",
        "odom_timeout_s" => "odom_timeout",
        "max_consecutive_failures" => "max_consecutive_failures",
        "path_lookahead_m" => "path_lookahead",
        _ => "executor",
    }
}

/// The parameter name of an [`NmpcSettings`] field, for errors.
fn param_of_setting(field: &str) -> &'static str {
    match field.split('[').next().unwrap_or(field) {
        "horizon" => "N",
        "dt_s" => "dt",
        "q" => "Q",
        "r" => "R",
        "p" => "P",
        "u_min_rad_s" => "u_min",
        "u_max_rad_s" => "u_max",
        "robot_radius_m" => "robot_radius",
        "safety_radius_m" => "safety_radius",
        "max_sqp_iterations" => "max_sqp_iterations",
        _ => "nmpc",
    }
}

fn fixed<const K: usize>(name: &str, v: &[f64]) -> Result<[f64; K], ParamError> {
    <[f64; K]>::try_from(v)
        .map_err(|_| ParamError::invalid(name, format!("needs exactly {K} numbers, got {}", v.len())))
}

impl NmpcNodeParams {
    /// The NMPC settings these parameters describe (unchecked beyond the array lengths).
    pub fn nmpc_settings(&self) -> Result<NmpcSettings, ParamError> {
        let mode = match self.sqp_mode.as_str() {
            "converged" => SqpMode::Converged,
            "rti" => SqpMode::RealTimeIteration,
            other => {
                return Err(ParamError::invalid(
                    "sqp_mode",
                    format!("`{other}`: allowed `converged` or `rti`"),
                ))
            }
        };
        Ok(NmpcSettings {
            horizon: self.horizon,
            dt_s: self.dt_s,
            q: fixed::<3>("Q", &self.q)?,
            r: fixed::<4>("R", &self.r)?,
            p: fixed::<3>("P", &self.p)?,
            u_min_rad_s: self.u_min_rad_s,
            u_max_rad_s: self.u_max_rad_s,
            robot_radius_m: self.robot_radius_m,
            safety_radius_m: self.safety_radius_m,
            mode,
            max_sqp_iterations: self.max_sqp_iterations,
            ..NmpcSettings::default()
        })
    }

    /// The base geometry.
    pub fn geometry(&self) -> Result<MecanumGeometry, ParamError> {
        MecanumGeometry::new(self.wheel_radius_m, self.lx_m, self.ly_m).map_err(|e| {
            let name = match &e {
                mecanum_base::kinematics::GeometryError::NonPositive { field, .. } => match *field {
                    "wheel_radius_m" => "wheel_radius",
                    "half_wheelbase_m" => "lx",
                    _ => "ly",
                },
            };
            ParamError::invalid(name, e.to_string())
        })
    }

    /// The NMPC settings, geometry and executor settings, each validated exactly as `Nmpc::new`,
    /// `Nmpc::set_settings`, `ReachPoseExecutor::new` and `set_settings` validate them (the Clarabel
    /// set-up itself is not run), so a parameter set that passes here is one they accept. The
    /// error names the parameter and the allowed range. Part of [`NodeParams::validate`].
    pub fn checked(&self) -> Result<CheckedSettings, ParamError> {
        let nmpc = self.nmpc_settings()?;
        nmpc.validate().map_err(|e| match &e {
            SettingsError::OutOfRange { field, .. } => ParamError::invalid(param_of_setting(field), e.to_string()),
            SettingsError::Geometry(_) => ParamError::invalid("wheel_radius", e.to_string()),
        })?;
        let geometry = self.geometry()?;
        let executor = self.executor_settings();
        executor.validate().map_err(|e| Self::executor_error(&e))?;
        Ok(CheckedSettings {
            nmpc,
            geometry,
            executor,
        })
    }

    /// An executor's refusal as the refusal of the parameter behind the field.
    pub fn executor_error(e: &ExecutorSettingsError) -> ParamError {
        ParamError::invalid(param_of_executor_setting(e.field), e.to_string())
    }

    /// The executor settings.
    pub fn executor_settings(&self) -> ExecutorSettings {
        ExecutorSettings {
            xy_tolerance_m: self.xy_goal_tolerance_m,
            yaw_tolerance_rad: self.yaw_goal_tolerance_rad,
            stall_time_s: self.stall_time_s,
            stall_min_progress_m: self.stall_min_progress_m,
            stall_min_progress_rad: self.stall_min_progress_m,
            odom_timeout_s: self.odom_timeout_s,
            max_consecutive_failures: self.max_consecutive_failures,
            path_lookahead_m: self.path_lookahead_m,
            ..ExecutorSettings::default()
        }
    }

    /// The planner settings.
    pub fn plan_settings(&self) -> PlanSettings {
        PlanSettings {
            time_budget_s: self.planner_time_budget_s,
            max_sim_time_s: self.planner_max_sim_time_s,
            xy_tolerance_m: self.xy_goal_tolerance_m,
            yaw_tolerance_rad: self.yaw_goal_tolerance_rad,
            stall_time_s: self.stall_time_s,
            stall_min_progress_m: self.stall_min_progress_m,
            max_consecutive_failures: self.max_consecutive_failures,
            route_margin_m: self.route_margin_m,
            ..PlanSettings::default()
        }
    }

    /// `poses` cut to at most `result_max_poses` (evenly spaced indices, first and last kept).
    pub fn decimate<T: Clone>(&self, poses: &[T]) -> Vec<T> {
        let m = self.result_max_poses;
        if m == 0 || poses.len() <= m {
            return poses.to_vec();
        }
        if m == 1 {
            return poses.last().cloned().into_iter().collect();
        }
        let last = poses.len() - 1;
        (0..m)
            .map(|k| poses[(k * last + (m - 1) / 2) / (m - 1)].clone())
            .collect()
    }

    /// A sensed (scan) circle as the NMPC gets it: grown by `safety_radius - robot_radius` (never
    /// below radius 0), so that the NMPC's `robot_radius + radius` keep-out becomes
    /// `safety_radius + radius`.
    pub fn sensed_circle(&self, c: [f64; 3]) -> [f64; 3] {
        [c[0], c[1], (c[2] + self.safety_radius_m - self.robot_radius_m).max(0.0)]
    }

    /// The settings of the route planner's obstacle memory.
    pub fn memory_settings(&self) -> MemorySettings {
        MemorySettings {
            keep_s: self.obstacle_memory_time_s,
            ..MemorySettings::default()
        }
    }

    /// `known_obstacles` as circles `[x, y, radius]`.
    pub fn known_circles(&self) -> Vec<[f64; 3]> {
        self.known_obstacles
            .chunks_exact(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect()
    }
}

impl NodeParams for NmpcNodeParams {
    fn specs() -> Vec<ParamSpec<Self>> {
        vec![
            Self::param(
                "Q",
                "diagonal state weight [x, y, yaw] (3 numbers, >= 0)",
                |p| &p.q,
                |p| &mut p.q,
            )
            .range(0.0, 1e9),
            Self::param(
                "R",
                "diagonal wheel-speed weight FL, FR, RL, RR (4 numbers, > 0)",
                |p| &p.r,
                |p| &mut p.r,
            )
            .range(0.0, 1e9),
            Self::param(
                "P",
                "diagonal terminal weight [x, y, yaw] (3 numbers, >= 0)",
                |p| &p.p,
                |p| &mut p.p,
            )
            .range(0.0, 1e9),
            Self::param("N", "prediction horizon (steps)", |p| &p.horizon, |p| &mut p.horizon).range(1.0, 500.0),
            Self::param(
                "dt",
                "sampling time of prediction and control loop (s)",
                |p| &p.dt_s,
                |p| &mut p.dt_s,
            )
            .range(0.001, 10.0),
            Self::param(
                "u_min",
                "lower wheel-speed limit (rad/s), <= 0",
                |p| &p.u_min_rad_s,
                |p| &mut p.u_min_rad_s,
            )
            .range(-1000.0, 0.0),
            Self::param(
                "u_max",
                "upper wheel-speed limit (rad/s), >= 0",
                |p| &p.u_max_rad_s,
                |p| &mut p.u_max_rad_s,
            )
            .range(0.0, 1000.0),
            Self::param(
                "wheel_radius",
                "wheel radius (m)",
                |p| &p.wheel_radius_m,
                |p| &mut p.wheel_radius_m,
            )
            .range(1e-4, 10.0),
            Self::param("lx", "half wheel-base (m)", |p| &p.lx_m, |p| &mut p.lx_m).range(1e-4, 10.0),
            Self::param("ly", "half track (m)", |p| &p.ly_m, |p| &mut p.ly_m).range(1e-4, 10.0),
            Self::param(
                "robot_radius",
                "footprint radius (m)",
                |p| &p.robot_radius_m,
                |p| &mut p.robot_radius_m,
            )
            .range(0.0, 10.0),
            Self::param(
                "safety_radius",
                "footprint radius kept from sensed (scan) obstacles (m)",
                |p| &p.safety_radius_m,
                |p| &mut p.safety_radius_m,
            )
            .range(0.0, 10.0),
            Self::param(
                "sqp_mode",
                "`converged` (iterate SQP) or `rti` (one QP per step)",
                |p| &p.sqp_mode,
                |p| &mut p.sqp_mode,
            ),
            Self::param(
                "max_sqp_iterations",
                "SQP iterations per control step in converged mode",
                |p| &p.max_sqp_iterations,
                |p| &mut p.max_sqp_iterations,
            )
            .range(1.0, 1000.0),
            Self::param(
                "xy_goal_tolerance",
                "goal position tolerance (m)",
                |p| &p.xy_goal_tolerance_m,
                |p| &mut p.xy_goal_tolerance_m,
            )
            .range(1e-4, 10.0),
            Self::param(
                "yaw_goal_tolerance",
                "goal yaw tolerance (rad)",
                |p| &p.yaw_goal_tolerance_rad,
                |p| &mut p.yaw_goal_tolerance_rad,
            )
            .range(1e-4, 3.15),
            Self::param(
                "stall_time",
                "abort STALLED after no progress for (s)",
                |p| &p.stall_time_s,
                |p| &mut p.stall_time_s,
            )
            .range(0.01, 3600.0),
            Self::param(
                "stall_min_progress",
                "progress that resets the stall timer (m, and rad for the yaw)",
                |p| &p.stall_min_progress_m,
                |p| &mut p.stall_min_progress_m,
            )
            .range(0.0, 10.0),
            Self::param(
                "odom_timeout",
                "abort ODOM_STALE when odometry is older than (s)",
                |p| &p.odom_timeout_s,
                |p| &mut p.odom_timeout_s,
            )
            .range(0.001, 3600.0),
            Self::param(
                "max_consecutive_failures",
                "failed solves in a row before aborting",
                |p| &p.max_consecutive_failures,
                |p| &mut p.max_consecutive_failures,
            )
            .range(1.0, 10000.0),
            Self::param(
                "path_lookahead",
                "along a reference path, track the pose this far ahead (m)",
                |p| &p.path_lookahead_m,
                |p| &mut p.path_lookahead_m,
            )
            .range(1e-3, 100.0),
            Self::param(
                "known_obstacles",
                "known circles, flat [x, y, radius, ...] (m)",
                |p| &p.known_obstacles,
                |p| &mut p.known_obstacles,
            ),
            Self::param(
                "obstacle_timeout",
                "ignore an obstacles message older than (s)",
                |p| &p.obstacle_timeout_s,
                |p| &mut p.obstacle_timeout_s,
            )
            .range(0.001, 3600.0),
            Self::param(
                "global_frame",
                "frame of the NMPC, its obstacles, goals and plans (goals in other frames are transformed by TF)",
                |p| &p.global_frame,
                |p| &mut p.global_frame,
            )
            .read_only(),
            Self::param(
                "odom_topic",
                "nav_msgs/Odometry topic (freshness; the pose when TF has no global_frame <- robot_base_frame)",
                |p| &p.odom_topic,
                |p| &mut p.odom_topic,
            )
            .read_only(),
            Self::param(
                "transform_tolerance",
                "how old a transform may be and still be used (s)",
                |p| &p.transform_tolerance_s,
                |p| &mut p.transform_tolerance_s,
            )
            .range(0.0, 60.0),
            Self::param(
                "planner_time_budget",
                "wall-time budget of one compute_path_to_pose (s)",
                |p| &p.planner_time_budget_s,
                |p| &mut p.planner_time_budget_s,
            )
            .range(0.001, 600.0),
            Self::param(
                "planner_max_sim_time",
                "simulated time a rollout may take to reach the goal (s)",
                |p| &p.planner_max_sim_time_s,
                |p| &mut p.planner_max_sim_time_s,
            )
            .range(0.01, 3600.0),
            Self::param(
                "route_margin",
                "route planner margin beyond the footprint (m)",
                |p| &p.route_margin_m,
                |p| &mut p.route_margin_m,
            )
            .range(0.0, 10.0),
            Self::param(
                "obstacle_memory_time",
                "the route planner plans on the circles seen within this long (s)",
                |p| &p.obstacle_memory_time_s,
                |p| &mut p.obstacle_memory_time_s,
            )
            .range(0.01, 3600.0),
            Self::param(
                "result_max_poses",
                "at most this many poses in a compute_path_to_pose result, 0 = all (the plan topic has all)",
                |p| &p.result_max_poses,
                |p| &mut p.result_max_poses,
            )
            .range(0.0, 1e6),
            Self::param(
                "enable_stamped_cmd_vel",
                "publish cmd_vel as geometry_msgs/TwistStamped instead of Twist (Nav2's name; set alike on every node)",
                |p| &p.enable_stamped_cmd_vel,
                |p| &mut p.enable_stamped_cmd_vel,
            )
            .read_only(),
            Self::param(
                "robot_base_frame",
                "the robot's TF frame (its pose: global_frame <- robot_base_frame); header frame of stamped cmd_vel",
                |p| &p.robot_base_frame,
                |p| &mut p.robot_base_frame,
            )
            .read_only(),
        ]
    }

    fn validate(&self) -> Result<(), ParamError> {
        self.checked()?;
        if !self.known_obstacles.len().is_multiple_of(3) {
            return Err(ParamError::invalid(
                "known_obstacles",
                format!(
                    "needs triples [x, y, radius, ...], got {} numbers",
                    self.known_obstacles.len()
                ),
            ));
        }
        if let Some(c) = self.known_circles().iter().find(|c| c[2] < 0.0) {
            return Err(ParamError::invalid(
                "known_obstacles",
                format!("radius {} < 0 in {c:?}", c[2]),
            ));
        }
        for (key, v) in [
            ("global_frame", &self.global_frame),
            ("robot_base_frame", &self.robot_base_frame),
            ("odom_topic", &self.odom_topic),
        ] {
            if v.is_empty() {
                return Err(ParamError::invalid(key, "must not be empty"));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use params::{ParamValue, Params};

    #[test]
    fn defaults_are_valid_and_match_the_settings() {
        let p = Params::<NmpcNodeParams>::defaults().expect("defaults");
        let v = p.get();
        // All as the core's defaults, except the node's safety radius: robot_radius by default, so
        // sensed circles are kept as far as known ones (the core's 0.3 applies to laser points,
        // which the node never passes).
        let core = NmpcSettings::default();
        assert_eq!(
            v.nmpc_settings().expect("settings"),
            NmpcSettings {
                safety_radius_m: core.robot_radius_m,
                ..core
            }
        );
        assert_eq!(v.executor_settings(), ExecutorSettings::default());
        assert!(p.names().contains(&"Q") && p.names().contains(&"N"));
    }

    #[test]
    fn bad_sets_are_refused_with_the_key_and_keep_the_old_value() {
        let p = Params::<NmpcNodeParams>::defaults().expect("defaults");
        p.set("Q", &ParamValue::DoubleArray(vec![1.0, 2.0, 3.0]))
            .expect("valid Q");
        assert_eq!(p.get().q, vec![1.0, 2.0, 3.0]);
        let e = p
            .set("Q", &ParamValue::DoubleArray(vec![1.0, 2.0]))
            .expect_err("two numbers");
        assert!(
            e.to_string().contains("`Q`") && e.to_string().contains("exactly 3"),
            "{e}"
        );
        let e = p.set("R", &ParamValue::DoubleArray(vec![0.0; 4])).expect_err("zero R");
        assert!(e.to_string().contains("`R`"), "{e}");
        let e = p.set("N", &ParamValue::Integer(0)).expect_err("N = 0");
        assert!(
            e.to_string().contains("`N`") && e.to_string().contains("[1, 500]"),
            "{e}"
        );
        let e = p.set("u_min", &ParamValue::Double(1.0)).expect_err("positive u_min");
        assert!(e.to_string().contains("u_min"), "{e}");
        let e = p
            .set("known_obstacles", &ParamValue::DoubleArray(vec![1.0, 2.0]))
            .expect_err("not triples");
        assert!(e.to_string().contains("known_obstacles"), "{e}");
        let e = p
            .set("sqp_mode", &ParamValue::String("fast".into()))
            .expect_err("unknown mode");
        assert!(e.to_string().contains("rti"), "{e}");
        assert_eq!(p.get().q, vec![1.0, 2.0, 3.0]);
        assert_eq!(p.get().horizon, 20);
        p.set("known_obstacles", &ParamValue::DoubleArray(vec![1.0, 0.0, 0.5]))
            .expect("one circle");
        assert_eq!(p.get().known_circles(), vec![[1.0, 0.0, 0.5]]);
    }

    #[test]
    fn sensed_circles_are_kept_safety_radius_away_and_known_ones_robot_radius() {
        let mut p = NmpcNodeParams::default();
        assert_eq!(
            p.sensed_circle([1.0, 2.0, 0.2]),
            [1.0, 2.0, 0.2],
            "default: as known circles"
        );
        p.safety_radius_m = p.robot_radius_m + 0.15;
        let c = p.sensed_circle([1.0, 2.0, 0.2]);
        // The NMPC keeps robot_radius + radius: that is safety_radius + the layer's radius.
        assert!(
            (p.robot_radius_m + c[2] - (p.safety_radius_m + 0.2)).abs() < 1e-12,
            "{c:?}"
        );
        p.safety_radius_m = 0.0;
        p.robot_radius_m = 0.5;
        assert_eq!(p.sensed_circle([0.0, 0.0, 0.2])[2], 0.0, "never a negative radius");
    }

    #[test]
    fn validate_refuses_what_the_executor_refuses_naming_the_parameter() {
        // Values the executor refuses. validate() used to check only the NMPC settings and the
        // geometry, so these passed it (only the spec ranges stood in the way, and startup's
        // ReachPoseExecutor::new named `stall_time` whatever the field).
        type Spoil = fn(&mut NmpcNodeParams);
        let cases: [(&str, Spoil); 6] = [
            ("xy_goal_tolerance", |p| p.xy_goal_tolerance_m = 0.0),
            ("yaw_goal_tolerance", |p| p.yaw_goal_tolerance_rad = f64::NAN),
            ("stall_min_progress", |p| p.stall_min_progress_m = -0.1),
            ("odom_timeout", |p| p.odom_timeout_s = 0.0),
            ("max_consecutive_failures", |p| p.max_consecutive_failures = 0),
            ("path_lookahead", |p| p.path_lookahead_m = f64::INFINITY),
        ];
        for (key, spoil) in cases {
            let mut p = NmpcNodeParams::default();
            spoil(&mut p);
            assert!(
                p.executor_settings().validate().is_err(),
                "{key}: the executor refuses it"
            );
            let e = p.validate().expect_err(key);
            assert!(e.to_string().contains(&format!("`{key}`")), "{key}: {e}");
            assert!(e.to_string().contains("allowed"), "{key}: {e}");
        }
        let e = NmpcNodeParams {
            u_min_rad_s: 0.0,
            u_max_rad_s: 0.0,
            ..Default::default()
        }
        .validate()
        .expect_err("u_min = u_max");
        assert!(
            e.to_string().contains("`u_min`") && e.to_string().contains("< u_max"),
            "{e}"
        );
    }

    #[test]
    fn every_set_the_parameters_accept_the_nmpc_and_executor_accept() {
        // Every single and pair of extreme values: a set that passes the parameter check must be
        // taken by Nmpc::new, Nmpc::set_settings and the executor (param_loop applies it blind).
        let (d, i, a) = (ParamValue::Double, ParamValue::Integer, ParamValue::DoubleArray);
        let grid: Vec<(&str, Vec<ParamValue>)> = vec![
            ("N", vec![i(1), i(2), i(500)]),
            ("dt", vec![d(0.001), d(10.0)]),
            ("u_min", vec![d(0.0), d(-1e-300), d(-1000.0)]),
            ("u_max", vec![d(0.0), d(1e-300), d(1000.0)]),
            ("wheel_radius", vec![d(1e-4), d(10.0)]),
            ("lx", vec![d(1e-4), d(10.0)]),
            ("ly", vec![d(1e-4), d(10.0)]),
            ("Q", vec![a(vec![0.0; 3]), a(vec![1e9; 3])]),
            ("P", vec![a(vec![0.0; 3]), a(vec![1e9; 3])]),
            ("R", vec![a(vec![5e-324; 4]), a(vec![1e9; 4])]),
            ("max_sqp_iterations", vec![i(1), i(1000)]),
            ("robot_radius", vec![d(0.0), d(10.0)]),
            ("safety_radius", vec![d(0.0), d(10.0)]),
            ("sqp_mode", vec![ParamValue::String("rti".into())]),
            ("xy_goal_tolerance", vec![d(1e-4)]),
            ("stall_min_progress", vec![d(0.0)]),
            ("max_consecutive_failures", vec![i(1)]),
        ];
        let defaults = NmpcNodeParams::default();
        let (mut accepted, mut refused) = (0, 0);
        for x in 0..grid.len() {
            for y in x..grid.len() {
                for vx in &grid[x].1 {
                    for vy in &grid[y].1 {
                        let items = [(grid[x].0.to_string(), vx.clone()), (grid[y].0.to_string(), vy.clone())];
                        let p = Params::<NmpcNodeParams>::defaults().expect("defaults");
                        if p.set_many(&items).is_err() {
                            refused += 1;
                            continue;
                        }
                        accepted += 1;
                        let c = p.get().checked().expect("checked");
                        crate::Nmpc::new(c.nmpc.clone(), c.geometry).unwrap_or_else(|e| panic!("{items:?}: new: {e}"));
                        let mut live = crate::Nmpc::new(
                            defaults.nmpc_settings().expect("settings"),
                            defaults.geometry().expect("geometry"),
                        )
                        .expect("default nmpc");
                        live.set_settings(c.nmpc)
                            .unwrap_or_else(|e| panic!("{items:?}: set: {e}"));
                        super::super::executor::ReachPoseExecutor::new(c.executor)
                            .unwrap_or_else(|e| panic!("{items:?}: executor: {e}"));
                    }
                }
            }
        }
        // u_min = u_max = 0 (and the like) are refused, most sets pass.
        assert!(
            refused > 0 && accepted > 10 * refused,
            "{accepted} accepted, {refused} refused"
        );
    }

    #[test]
    fn decimation_keeps_the_ends() {
        let mut p = NmpcNodeParams::default();
        let poses: Vec<usize> = (0..100).collect();
        assert_eq!(p.decimate(&poses), poses);
        p.result_max_poses = 15;
        let d = p.decimate(&poses);
        assert_eq!(d.len(), 15);
        assert_eq!((d[0], d[14]), (0, 99));
        assert!(d.windows(2).all(|w| w[1] > w[0]));
        p.result_max_poses = 2;
        assert_eq!(p.decimate(&poses), vec![0, 99]);
        p.result_max_poses = 1;
        assert_eq!(p.decimate(&poses), vec![99]);
    }
}
