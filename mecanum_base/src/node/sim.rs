//! The `mecanum_sim` node: a kinematic simulator of the base ([`SimCore`]) on the wire. It
//! follows `wheel_commands` (JointState velocities), publishes `odom`, `/tf` map->odom and
//! odom->base_link, `/tf_static` base_link->laser frames, `scan_front`/`scan_rear` (each scan at
//! exactly its time of the `scan_rate_hz` schedule, stamped with it) and, in sim-time mode,
//! `/clock` (optionally faster than real time). Obstacles are added/moved at run time through the
//! `obstacles` parameter or the `~/set_obstacles` topic.

use super::{check_joint_names, NodeError, Throttle};
use crate::kinematics::MecanumGeometry;
use crate::sim_core::{FrameEdge, FrameSettings, LaserSettings, Pose2D, SimCore, SimScan, SimSettings, World};
use futures::StreamExt;
use interfaces::builtin_interfaces::Time;
use interfaces::geometry_msgs::{Pose, PoseWithCovariance, TransformStamped, Twist, TwistWithCovariance};
use interfaces::nav_msgs::Odometry;
use interfaces::omninav_msgs::ObstacleArray;
use interfaces::rosgraph_msgs::Clock;
use interfaces::sensor_msgs::{JointState, LaserScan};
use interfaces::std_msgs::Header;
use interfaces::tf2_msgs::TFMessage;
use params::{NodeParams, ParamError, ParamSpec, Params};
use ros_node::{qos, Node, NodeRuntime};
use std::path::Path;
use std::time::{Duration, Instant};

/// Parameters of `mecanum_sim`.
#[derive(Debug, Clone, PartialEq)]
pub struct MecanumSimParams {
    /// `scenario`: scenario file (start, robot, obstacles, walls); empty = empty world (read-only).
    pub scenario: String,
    /// `start_pose`: [x m, y m, yaw rad]; empty = the scenario's start or the origin (read-only).
    pub start_pose: Vec<f64>,
    /// `wheel_radius_m`, used without a scenario (read-only), default 0.1.
    pub wheel_radius_m: f64,
    /// `half_wheelbase_m`, used without a scenario (read-only), default 0.3.
    pub half_wheelbase_m: f64,
    /// `half_track_m`, used without a scenario (read-only), default 0.2.
    pub half_track_m: f64,
    /// `max_wheel_speed_rad_s`: physical wheel limit without a scenario (read-only), default 4.
    pub max_wheel_speed_rad_s: f64,
    /// `rate_hz`: integration and odom/tf rate (Hz, of sim time), [1, 1000], default 50.
    pub rate_hz: f64,
    /// `scan_rate_hz`: laser rate (Hz, of sim time), [0.1, 200], default 20.
    pub scan_rate_hz: f64,
    /// `beams`: beams per laser (read-only), [2, 100000], default 1080.
    pub beams: usize,
    /// `fov_rad`: field of view of each laser (rad, read-only), default 270 deg.
    pub fov_rad: f64,
    /// `range_min_m` (read-only), default 0.05.
    pub range_min_m: f64,
    /// `range_max_m` (read-only), default 10.
    pub range_max_m: f64,
    /// `noise_std_m`: gaussian range noise (m, read-only), default 0.
    pub noise_std_m: f64,
    /// `seed`: noise seed (read-only), default 1 (the rear laser uses seed + 1).
    pub seed: i64,
    /// `front_laser_frame` (read-only), default `laser_front`.
    pub front_laser_frame: String,
    /// `front_laser_pose`: base_link -> front laser [x m, y m, yaw rad] (read-only).
    pub front_laser_pose: Vec<f64>,
    /// `rear_laser_frame` (read-only), default `laser_rear`.
    pub rear_laser_frame: String,
    /// `rear_laser_pose`: base_link -> rear laser [x m, y m, yaw rad] (read-only).
    pub rear_laser_pose: Vec<f64>,
    /// `map_frame`: frame of the ground truth and the scenario (read-only), default `map`.
    pub map_frame: String,
    /// `publish_map_to_odom`: publish `map_frame -> odom_frame` on `/tf` (read-only; off when a
    /// localizer publishes it), default true.
    pub publish_map_to_odom: bool,
    /// `map_to_odom`: where `odom_frame` starts in `map_frame` [x m, y m, yaw rad] (read-only),
    /// default the identity.
    pub map_to_odom: Vec<f64>,
    /// `map_to_odom_drift`: drift of `odom_frame` in `map_frame` [x m/s, y m/s, yaw rad/s]
    /// (read-only), default none.
    pub map_to_odom_drift: Vec<f64>,
    /// `odom_frame` (read-only), default `odom`.
    pub odom_frame: String,
    /// `base_frame` (read-only), default `base_link`.
    pub base_frame: String,
    /// `joint_names`: wheel joints FL, FR, RL, RR as in wheel_commands.
    pub joint_names: Vec<String>,
    /// `wheel_cmd_timeout_s`: wheels stop when no command came for this long (s of sim time), default 0.5.
    pub wheel_cmd_timeout_s: f64,
    /// `publish_clock`: run in sim time and publish `/clock` (read-only), default false.
    pub publish_clock: bool,
    /// `real_time_factor`: sim seconds per wall second when publish_clock, [0.01, 100], default 1.
    pub real_time_factor: f64,
    /// `obstacles`: run-time circles, flat [x, y, r, x, y, r, ...] (m); settable at run time.
    pub obstacles: Vec<f64>,
}

impl Default for MecanumSimParams {
    fn default() -> Self {
        let f = LaserSettings::front();
        let r = LaserSettings::rear();
        Self {
            scenario: String::new(),
            start_pose: Vec::new(),
            wheel_radius_m: MecanumGeometry::PAPER.wheel_radius_m,
            half_wheelbase_m: MecanumGeometry::PAPER.half_wheelbase_m,
            half_track_m: MecanumGeometry::PAPER.half_track_m,
            max_wheel_speed_rad_s: 4.0,
            rate_hz: 50.0,
            scan_rate_hz: 20.0,
            beams: f.beams,
            fov_rad: f.fov_rad,
            range_min_m: f.range_min_m,
            range_max_m: f.range_max_m,
            noise_std_m: 0.0,
            seed: 1,
            front_laser_frame: f.frame_id,
            front_laser_pose: vec![f.mount.x_m, f.mount.y_m, f.mount.yaw_rad],
            rear_laser_frame: r.frame_id,
            rear_laser_pose: vec![r.mount.x_m, r.mount.y_m, r.mount.yaw_rad],
            map_frame: "map".into(),
            publish_map_to_odom: true,
            map_to_odom: vec![0.0; 3],
            map_to_odom_drift: vec![0.0; 3],
            odom_frame: "odom".into(),
            base_frame: "base_link".into(),
            joint_names: super::default_joint_names(),
            wheel_cmd_timeout_s: 0.5,
            publish_clock: false,
            real_time_factor: 1.0,
            obstacles: Vec::new(),
        }
    }
}

impl NodeParams for MecanumSimParams {
    fn specs() -> Vec<ParamSpec<Self>> {
        vec![
            Self::param(
                "scenario",
                "scenario file; empty = empty world",
                |p| &p.scenario,
                |p| &mut p.scenario,
            )
            .read_only(),
            Self::param(
                "start_pose",
                "start [x m, y m, yaw rad]; empty = scenario start or origin",
                |p| &p.start_pose,
                |p| &mut p.start_pose,
            )
            .range(-1e6, 1e6)
            .read_only(),
            Self::param(
                "wheel_radius_m",
                "wheel radius without a scenario (m)",
                |p| &p.wheel_radius_m,
                |p| &mut p.wheel_radius_m,
            )
            .range(0.001, 10.0)
            .read_only(),
            Self::param(
                "half_wheelbase_m",
                "half wheel-base lx without a scenario (m)",
                |p| &p.half_wheelbase_m,
                |p| &mut p.half_wheelbase_m,
            )
            .range(0.001, 10.0)
            .read_only(),
            Self::param(
                "half_track_m",
                "half track ly without a scenario (m)",
                |p| &p.half_track_m,
                |p| &mut p.half_track_m,
            )
            .range(0.001, 10.0)
            .read_only(),
            Self::param(
                "max_wheel_speed_rad_s",
                "physical wheel-speed limit without a scenario (rad/s)",
                |p| &p.max_wheel_speed_rad_s,
                |p| &mut p.max_wheel_speed_rad_s,
            )
            .range(0.001, 1000.0)
            .read_only(),
            Self::param(
                "rate_hz",
                "integration and odom/tf rate (Hz of sim time)",
                |p| &p.rate_hz,
                |p| &mut p.rate_hz,
            )
            .range(1.0, 1000.0),
            Self::param(
                "scan_rate_hz",
                "laser scan rate (Hz of sim time)",
                |p| &p.scan_rate_hz,
                |p| &mut p.scan_rate_hz,
            )
            .range(0.1, 200.0),
            Self::param("beams", "beams per laser", |p| &p.beams, |p| &mut p.beams)
                .range(2.0, 100_000.0)
                .read_only(),
            Self::param(
                "fov_rad",
                "field of view of each laser (rad)",
                |p| &p.fov_rad,
                |p| &mut p.fov_rad,
            )
            .range(0.01, std::f64::consts::TAU)
            .read_only(),
            Self::param(
                "range_min_m",
                "laser minimum range (m)",
                |p| &p.range_min_m,
                |p| &mut p.range_min_m,
            )
            .range(0.0, 1000.0)
            .read_only(),
            Self::param(
                "range_max_m",
                "laser maximum range (m)",
                |p| &p.range_max_m,
                |p| &mut p.range_max_m,
            )
            .range(0.01, 1000.0)
            .read_only(),
            Self::param(
                "noise_std_m",
                "gaussian range noise, std dev (m)",
                |p| &p.noise_std_m,
                |p| &mut p.noise_std_m,
            )
            .range(0.0, 10.0)
            .read_only(),
            Self::param(
                "seed",
                "noise seed (rear laser: seed + 1)",
                |p| &p.seed,
                |p| &mut p.seed,
            )
            .read_only(),
            Self::param(
                "front_laser_frame",
                "front laser frame id",
                |p| &p.front_laser_frame,
                |p| &mut p.front_laser_frame,
            )
            .read_only(),
            Self::param(
                "front_laser_pose",
                "base_link -> front laser [x m, y m, yaw rad]",
                |p| &p.front_laser_pose,
                |p| &mut p.front_laser_pose,
            )
            .range(-100.0, 100.0)
            .read_only(),
            Self::param(
                "rear_laser_frame",
                "rear laser frame id",
                |p| &p.rear_laser_frame,
                |p| &mut p.rear_laser_frame,
            )
            .read_only(),
            Self::param(
                "rear_laser_pose",
                "base_link -> rear laser [x m, y m, yaw rad]",
                |p| &p.rear_laser_pose,
                |p| &mut p.rear_laser_pose,
            )
            .range(-100.0, 100.0)
            .read_only(),
            Self::param(
                "map_frame",
                "frame of the ground truth and of the scenario",
                |p| &p.map_frame,
                |p| &mut p.map_frame,
            )
            .read_only(),
            Self::param(
                "publish_map_to_odom",
                "publish map_frame -> odom_frame on /tf (off when a localizer does)",
                |p| &p.publish_map_to_odom,
                |p| &mut p.publish_map_to_odom,
            )
            .read_only(),
            Self::param(
                "map_to_odom",
                "odom_frame in map_frame at time 0 [x m, y m, yaw rad]",
                |p| &p.map_to_odom,
                |p| &mut p.map_to_odom,
            )
            .range(-1e6, 1e6)
            .read_only(),
            Self::param(
                "map_to_odom_drift",
                "drift of odom_frame in map_frame [x m/s, y m/s, yaw rad/s]",
                |p| &p.map_to_odom_drift,
                |p| &mut p.map_to_odom_drift,
            )
            .range(-100.0, 100.0)
            .read_only(),
            Self::param(
                "odom_frame",
                "odometry frame id",
                |p| &p.odom_frame,
                |p| &mut p.odom_frame,
            )
            .read_only(),
            Self::param(
                "base_frame",
                "robot base frame id",
                |p| &p.base_frame,
                |p| &mut p.base_frame,
            )
            .read_only(),
            Self::param(
                "joint_names",
                "wheel joint names FL, FR, RL, RR in wheel_commands",
                |p| &p.joint_names,
                |p| &mut p.joint_names,
            ),
            Self::param(
                "wheel_cmd_timeout_s",
                "stop the wheels when no wheel command came for this long (s of sim time)",
                |p| &p.wheel_cmd_timeout_s,
                |p| &mut p.wheel_cmd_timeout_s,
            )
            .range(0.01, 60.0),
            Self::param(
                "publish_clock",
                "run in simulated time and publish /clock",
                |p| &p.publish_clock,
                |p| &mut p.publish_clock,
            )
            .read_only(),
            Self::param(
                "real_time_factor",
                "sim seconds per wall second when publish_clock",
                |p| &p.real_time_factor,
                |p| &mut p.real_time_factor,
            )
            .range(0.01, 100.0),
            Self::param(
                "obstacles",
                "run-time circles, flat [x m, y m, r m, ...]; settable while running",
                |p| &p.obstacles,
                |p| &mut p.obstacles,
            )
            .range(-1e6, 1e6),
        ]
    }

    fn validate(&self) -> Result<(), ParamError> {
        check_joint_names("joint_names", &self.joint_names)?;
        if !(self.start_pose.is_empty() || self.start_pose.len() == 3) {
            return Err(ParamError::invalid("start_pose", "must be empty or [x, y, yaw]"));
        }
        for (key, v) in [
            ("front_laser_pose", &self.front_laser_pose),
            ("rear_laser_pose", &self.rear_laser_pose),
            ("map_to_odom", &self.map_to_odom),
            ("map_to_odom_drift", &self.map_to_odom_drift),
        ] {
            if v.len() != 3 {
                return Err(ParamError::invalid(
                    key,
                    format!("must be [x, y, yaw] (got {} values)", v.len()),
                ));
            }
        }
        if self.range_min_m >= self.range_max_m {
            return Err(ParamError::invalid(
                "range_min_m",
                format!("must be < range_max_m = {}", self.range_max_m),
            ));
        }
        if self.front_laser_frame.is_empty()
            || self.rear_laser_frame.is_empty()
            || self.front_laser_frame == self.rear_laser_frame
        {
            return Err(ParamError::invalid(
                "front_laser_frame",
                "laser frames must be non-empty and different",
            ));
        }
        if let Err(crate::sim_core::SimError::Invalid { field, message }) = self.frames().validate(&self.lasers()) {
            let key = match field.trim_start_matches("frames.") {
                k @ ("map_frame" | "odom_frame" | "base_frame" | "map_to_odom") => k.to_string(),
                k if k.starts_with("drift_") => "map_to_odom_drift".to_string(),
                k => k.to_string(),
            };
            return Err(ParamError::invalid(&key, message));
        }
        if !self.obstacles.len().is_multiple_of(3) {
            return Err(ParamError::invalid(
                "obstacles",
                format!("must be triples [x, y, r] (got {} values)", self.obstacles.len()),
            ));
        }
        if let Some(i) = self.obstacles.chunks(3).position(|c| c[2] < 0.0) {
            return Err(ParamError::invalid(
                "obstacles",
                format!("radius of circle {i} must be >= 0"),
            ));
        }
        Ok(())
    }
}

impl MecanumSimParams {
    /// The two lasers.
    pub fn lasers(&self) -> Vec<LaserSettings> {
        let mk = |frame: &str, pose: &[f64], seed: u64| LaserSettings {
            frame_id: frame.to_string(),
            mount: Pose2D::new(pose[0], pose[1], pose[2]),
            beams: self.beams,
            fov_rad: self.fov_rad,
            range_min_m: self.range_min_m,
            range_max_m: self.range_max_m,
            noise_std_m: self.noise_std_m,
            seed,
        };
        let seed = self.seed as u64;
        vec![
            mk(&self.front_laser_frame, &self.front_laser_pose, seed),
            mk(&self.rear_laser_frame, &self.rear_laser_pose, seed.wrapping_add(1)),
        ]
    }

    /// The frames: names, and `map -> odom` with its drift.
    pub fn frames(&self) -> FrameSettings {
        let at = |v: &[f64], i: usize| v.get(i).copied().unwrap_or(0.0);
        FrameSettings {
            map_frame: self.map_frame.clone(),
            odom_frame: self.odom_frame.clone(),
            base_frame: self.base_frame.clone(),
            map_to_odom: Pose2D::new(
                at(&self.map_to_odom, 0),
                at(&self.map_to_odom, 1),
                at(&self.map_to_odom, 2),
            ),
            drift_x_m_s: at(&self.map_to_odom_drift, 0),
            drift_y_m_s: at(&self.map_to_odom_drift, 1),
            drift_yaw_rad_s: at(&self.map_to_odom_drift, 2),
            relocalization: None,
        }
    }

    /// The simulator these parameters describe (loads the scenario file when given).
    pub fn build_core(&self) -> Result<SimCore, NodeError> {
        let settings_err = |e: crate::sim_core::SimError| NodeError::Settings(e.to_string());
        let mut core = if self.scenario.is_empty() {
            let settings = SimSettings {
                geometry: MecanumGeometry {
                    wheel_radius_m: self.wheel_radius_m,
                    half_wheelbase_m: self.half_wheelbase_m,
                    half_track_m: self.half_track_m,
                },
                max_wheel_speed_rad_s: self.max_wheel_speed_rad_s,
                lasers: self.lasers(),
            };
            SimCore::new(settings, Pose2D::default(), World::default()).map_err(settings_err)?
        } else {
            let sc = params::Scenario::load(Path::new(&self.scenario))?;
            SimCore::from_scenario(&sc, self.lasers()).map_err(settings_err)?
        };
        if let [x, y, yaw] = self.start_pose[..] {
            core.set_pose(Pose2D::new(x, y, yaw)).map_err(settings_err)?;
        }
        core.set_frames(self.frames()).map_err(settings_err)?;
        core.set_scan_rate(self.scan_rate_hz).map_err(settings_err)?;
        sync_param_obstacles(&mut core, &self.obstacles, 0);
        Ok(core)
    }
}

/// Makes the run-time obstacles `param_0..` equal to `flat`; returns how many there are now.
fn sync_param_obstacles(core: &mut SimCore, flat: &[f64], had: usize) -> usize {
    let n = flat.len() / 3;
    for (i, c) in flat.chunks_exact(3).enumerate() {
        if let Err(e) = core.world.set_circle(&format!("param_{i}"), c[0], c[1], c[2]) {
            tracing::warn!("obstacles[{i}]: {e}");
        }
    }
    for i in n..had {
        core.world.remove_circle(&format!("param_{i}"));
    }
    n
}

/// A frame edge as a planar TransformStamped at `stamp`.
fn to_transform(e: &FrameEdge<'_>, stamp: Time) -> TransformStamped {
    TransformStamped::planar(stamp, e.parent, e.child, e.pose.x_m, e.pose.y_m, e.pose.yaw_rad)
}

fn to_laser_scan(s: SimScan, stamp: Time, scan_time_s: f64) -> LaserScan {
    LaserScan {
        header: Header::new(stamp, s.frame_id),
        angle_min: s.angle_min_rad as f32,
        angle_max: s.angle_max_rad as f32,
        angle_increment: s.angle_increment_rad as f32,
        time_increment: 0.0,
        scan_time: scan_time_s as f32,
        range_min: s.range_min_m as f32,
        range_max: s.range_max_m as f32,
        ranges: s.ranges_m,
        intensities: Vec::new(),
    }
}

/// Maps a JointState onto FL FR RL RR using `joint_names` (or the order, when it has no names).
fn wheel_speeds(msg: &JointState, joint_names: &[String]) -> Result<[f64; 4], String> {
    if msg.name.is_empty() {
        return <[f64; 4]>::try_from(&msg.velocity[..])
            .map_err(|_| format!("no joint names and {} velocities (need 4)", msg.velocity.len()));
    }
    if msg.name.len() != msg.velocity.len() {
        return Err(format!(
            "{} names but {} velocities",
            msg.name.len(),
            msg.velocity.len()
        ));
    }
    let mut out = [0.0; 4];
    for (k, j) in joint_names.iter().enumerate() {
        let i = msg
            .name
            .iter()
            .position(|n| n == j)
            .ok_or_else(|| format!("joint `{j}` missing"))?;
        out[k] = msg.velocity[i];
    }
    Ok(out)
}

/// The `mecanum_sim` node: the simulated world (robot pose, time, obstacles) outlives one participant.
#[derive(Debug)]
pub struct MecanumSim {
    core: SimCore,
}

impl Node for MecanumSim {
    const NAME: &'static str = "mecanum_sim";
    const INTERFACES: &'static str = "sub  wheel_commands    sensor_msgs/JointState, reliable 10
        sub  ~/set_obstacles  omninav_msgs/ObstacleArray (add/move circles; radius <= 0 removes), reliable 10
        pub  odom             nav_msgs/Odometry (pose in odom_frame, twist in base_frame), reliable 10
        pub  /tf              tf2_msgs/TFMessage: map_frame -> odom_frame (publish_map_to_odom), odom_frame -> base_frame
        pub  /tf_static       tf2_msgs/TFMessage: base_frame -> front/rear laser frames, transient local
        pub  scan_front       sensor_msgs/LaserScan at scan_rate_hz, best effort 5
        pub  scan_rear        sensor_msgs/LaserScan at scan_rate_hz, best effort 5
        pub  /clock           rosgraph_msgs/Clock (publish_clock only)";
    type Params = MecanumSimParams;
    type Error = NodeError;

    fn configure(params: &Params<MecanumSimParams>) -> Result<Self, NodeError> {
        Ok(MecanumSim {
            core: params.get().build_core()?,
        })
    }

    fn run(
        &mut self,
        rt: NodeRuntime,
        params: Params<MecanumSimParams>,
    ) -> impl std::future::Future<Output = Result<(), NodeError>> + Send + '_ {
        run_mecanum_sim(&mut self.core, rt, params)
    }
}

/// Runs `mecanum_sim` on `rt` until `rt.shutdown()` fires.
///
/// Topics: subscribes `wheel_commands` (JointState, reliable 10) and `~/set_obstacles`
/// (omninav_msgs/ObstacleArray: each entry adds or moves the circle `topic_<id>`; radius <= 0
/// removes it); publishes `odom` (nav_msgs/Odometry, pose in `odom_frame`, twist in
/// `base_frame`; reliable 10), `/tf` (map->odom when `publish_map_to_odom`, odom->base_link),
/// `/tf_static` (base_link->laser frames, transient local), `scan_front`/`scan_rear` (LaserScan,
/// best effort 5, each stamped with its own time of the scan schedule) and, when
/// `publish_clock`, `/clock` (rosgraph_msgs/Clock) with sim time starting at 0.
async fn run_mecanum_sim(
    core: &mut SimCore,
    mut rt: NodeRuntime,
    params: Params<MecanumSimParams>,
) -> Result<(), NodeError> {
    let mut p = params.get();
    let mut n_param_obstacles = p.obstacles.len() / 3;
    let odom_pub = rt.publisher::<Odometry>("odom", qos::reliable(10))?;
    let tf_pub = rt.publisher::<TFMessage>("/tf", qos::tf())?;
    let tf_static_pub = rt.publisher::<TFMessage>("/tf_static", qos::tf_static())?;
    let scan_pubs = [
        rt.publisher::<LaserScan>("scan_front", qos::sensor_data())?,
        rt.publisher::<LaserScan>("scan_rear", qos::sensor_data())?,
    ];
    let clock_pub = if p.publish_clock {
        Some(rt.publisher::<Clock>("/clock", qos::clock_publisher())?)
    } else {
        None
    };
    let wheel_sub = rt.subscription::<JointState>("wheel_commands", qos::reliable(10))?;
    let obstacle_sub = rt.subscription::<ObstacleArray>("~/set_obstacles", qos::reliable(10))?;
    let shutdown = rt.shutdown();
    let mut throttle = Throttle::default();

    let stamp = |core: &SimCore, sim_time: bool| {
        if sim_time {
            Time::from_secs_f64(core.time_s())
        } else {
            Time::now_system()
        }
    };
    // static transforms, once (transient local: late joiners get them)
    let t0 = stamp(core, p.publish_clock);
    let statics = core.static_transforms().iter().map(|e| to_transform(e, t0)).collect();
    if let Err(e) = tf_static_pub.async_publish(TFMessage { transforms: statics }).await {
        tracing::warn!("/tf_static: {e}");
    }

    let mut wheel_stream = std::pin::pin!(wheel_sub.async_stream());
    let mut obstacle_stream = std::pin::pin!(obstacle_sub.async_stream());
    let wall_period = |p: &MecanumSimParams| {
        let dt = 1.0 / p.rate_hz;
        Duration::from_secs_f64(if p.publish_clock { dt / p.real_time_factor } else { dt })
    };
    let mut ticker = tokio::time::interval(wall_period(&p));
    ticker.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    let mut last_wheel_cmd_s: Option<f64> = None;
    let mut last_wall = Instant::now();
    let mut version = params.version();
    tracing::info!(
        "mecanum_sim: {} circles, {} walls, start {:?}, {}",
        core.world.circles.len(),
        core.world.walls.len(),
        core.pose(),
        if p.publish_clock {
            format!("sim time x{}", p.real_time_factor)
        } else {
            "wall time".to_string()
        }
    );

    loop {
        tokio::select! {
            _ = shutdown.wait() => break,
            msg = wheel_stream.next() => {
                match msg {
                    None => break,
                    Some(Err(e)) => if throttle.ready("wheel read", 5.0) { tracing::warn!("wheel_commands: {e}") },
                    Some(Ok((m, _))) => match wheel_speeds(&m, &p.joint_names) {
                        Err(e) => if throttle.ready("wheel names", 5.0) { tracing::warn!("wheel_commands dropped: {e}") },
                        Ok(w) => match core.set_wheel_command(w) {
                            Ok(_) => last_wheel_cmd_s = Some(core.time_s()),
                            Err(e) => tracing::warn!("wheel_commands dropped: {e}"),
                        },
                    },
                }
                continue;
            }
            msg = obstacle_stream.next() => {
                match msg {
                    None => break,
                    Some(Err(e)) => tracing::warn!("set_obstacles: {e}"),
                    Some(Ok((m, _))) => for o in &m.obstacles {
                        let id = format!("topic_{}", o.id);
                        if o.radius > 0.0 || o.radius.is_nan() {
                            match core.world.set_circle(&id, o.x, o.y, o.radius) {
                                Ok(()) => tracing::info!("obstacle {id} at ({}, {}) r {}", o.x, o.y, o.radius),
                                Err(e) => tracing::warn!("set_obstacles: {e}"),
                            }
                        } else if core.world.remove_circle(&id) {
                            tracing::info!("obstacle {id} removed");
                        }
                    },
                }
                continue;
            }
            _ = ticker.tick() => {}
        }

        if params.version() != version {
            version = params.version();
            let np = params.get();
            if np.obstacles != p.obstacles {
                n_param_obstacles = sync_param_obstacles(core, &np.obstacles, n_param_obstacles);
            }
            if np.scan_rate_hz != p.scan_rate_hz {
                if let Err(e) = core.set_scan_rate(np.scan_rate_hz) {
                    tracing::warn!("scan_rate_hz not applied: {e}");
                }
            }
            if wall_period(&np) != wall_period(&p) {
                ticker = tokio::time::interval(wall_period(&np));
                ticker.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
            }
            p = np;
        }

        // integrate
        let now_wall = Instant::now();
        let dt = if p.publish_clock {
            1.0 / p.rate_hz
        } else {
            now_wall.duration_since(last_wall).as_secs_f64().min(0.5)
        };
        last_wall = now_wall;
        if last_wheel_cmd_s.is_some_and(|t| core.time_s() - t > p.wheel_cmd_timeout_s) {
            let _ = core.set_wheel_command([0.0; 4]);
            last_wheel_cmd_s = None;
            tracing::info!("no wheel command for {} s: wheels stopped", p.wheel_cmd_timeout_s);
        }
        let scans = match core.advance(dt) {
            Ok(scans) => scans,
            Err(e) => {
                tracing::warn!("step: {e}");
                Vec::new()
            }
        };
        let t = stamp(core, p.publish_clock);
        // A scan's stamp is its own time of the schedule (at most one step before `t`).
        let scan_stamp = |stamp_s: f64| {
            if p.publish_clock {
                Time::from_secs_f64(stamp_s)
            } else {
                Time::from_secs_f64((t.to_secs_f64() - (core.time_s() - stamp_s)).max(0.0))
            }
        };
        if let Some(c) = &clock_pub {
            let _ = c.async_publish(Clock { clock: t }).await;
        }
        let pose = core.odom_pose();
        let v = core.body_twist();
        let odom = Odometry {
            header: Header::new(t, p.odom_frame.clone()),
            child_frame_id: p.base_frame.clone(),
            pose: PoseWithCovariance {
                pose: Pose::from_xy_yaw(pose.x_m, pose.y_m, pose.yaw_rad),
                ..Default::default()
            },
            twist: TwistWithCovariance {
                twist: Twist::planar(v.vx_m_s, v.vy_m_s, v.wz_rad_s),
                ..Default::default()
            },
        };
        if let Err(e) = odom_pub.async_publish(odom).await {
            if throttle.ready("odom", 5.0) {
                tracing::warn!("odom: {e}");
            }
        }
        let [map_to_odom, odom_to_base] = core.transforms();
        let mut transforms = vec![to_transform(&odom_to_base, t)];
        if p.publish_map_to_odom {
            transforms.push(to_transform(&map_to_odom, t));
        }
        let _ = tf_pub.async_publish(TFMessage { transforms }).await;

        let scan_time_s = 1.0 / core.scan_rate_hz();
        for s in scans {
            let Some(publisher) = scan_pubs.get(s.laser) else {
                continue;
            };
            let msg = to_laser_scan(s.scan, scan_stamp(s.stamp_s), scan_time_s);
            if let Err(e) = publisher.async_publish(msg).await {
                if throttle.ready("scan", 5.0) {
                    tracing::warn!("scan: {e}");
                }
            }
        }
    }
    tracing::info!("mecanum_sim: shut down");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joint_names_map_by_name_or_order() {
        let names = super::super::default_joint_names();
        let m = JointState {
            name: vec![names[3].clone(), names[0].clone(), names[2].clone(), names[1].clone()],
            velocity: vec![4.0, 1.0, 3.0, 2.0],
            ..Default::default()
        };
        assert_eq!(wheel_speeds(&m, &names), Ok([1.0, 2.0, 3.0, 4.0]));
        let unnamed = JointState {
            velocity: vec![1.0, 2.0, 3.0, 4.0],
            ..Default::default()
        };
        assert_eq!(wheel_speeds(&unnamed, &names), Ok([1.0, 2.0, 3.0, 4.0]));
        let short = JointState {
            name: vec![names[0].clone()],
            velocity: vec![1.0],
            ..Default::default()
        };
        assert!(wheel_speeds(&short, &names).is_err());
    }

    #[test]
    fn bad_parameters_name_the_key() {
        let p = params::Params::<MecanumSimParams>::with_overrides(&[(
            "obstacles".into(),
            params::ParamValue::DoubleArray(vec![1.0, 2.0]),
            "-p".into(),
        )])
        .expect_err("bad");
        assert!(p.to_string().contains("obstacles"), "{p}");
    }
}
