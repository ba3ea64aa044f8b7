//! Kinematic simulator core (no ROS): integrates wheel commands with the forward kinematics in the
//! map frame, keeps an odometry frame that sits in the map with an offset and an optional drift
//! (and, for tests, a localization error that a relocalization removes at a given time), and
//! ray-casts simulated lasers against the circles and wall segments of a scenario at exactly the
//! configured scan rate.
//!
//! # Conventions
//!
//! Ground truth lives in the **map** frame (x, y in m, yaw in rad, counter-clockwise):
//! [`SimCore::pose`] is `base_link` in `map`, and the scenario's coordinates are map coordinates.
//! The **odometry** frame sits in the map at `D(t) = (x0 + vx t, y0 + vy t, yaw0 + wz t)` (the
//! [`FrameSettings`] offset and drift); odometry is `odom -> base_link = D(t)^-1 ∘ pose`,
//! continuous while the robot moves. The published `map -> odom` ([`SimCore::map_to_odom`]) is
//! `E ∘ D(t)`, where the localization error `E` is the identity unless a [`Relocalization`] is set:
//! then `E` is its `error_before` until `at_s` and the identity from then on, so `map -> base_link`
//! through the published tree is `E ∘ pose` (the pose a localizer believes) and jumps to the truth
//! at `at_s`. A laser's mounting pose is `base_link -> laser frame`. Beams are
//! numbered from `angle_min = -fov/2` to `angle_max = +fov/2` in the laser frame, `n` beams,
//! `angle_increment = fov / (n - 1)` (as sensor_msgs/LaserScan: `angle_max = angle_min + (n-1) inc`).
//!
//! Ranges follow REP-117: a beam with no hit below `range_max_m` is `+inf`; a hit closer than
//! `range_min_m` (including a laser inside an obstacle) is `-inf`. Gaussian noise (seeded, so a
//! run is reproducible) is added to hits before that classification.
//!
//! # Scan timing
//!
//! [`SimCore::advance`] integrates a physics step and casts every laser at each time of the scan
//! schedule `origin + k / scan_rate_hz` inside the step (splitting the step there: the pose of a
//! scan is the exact pose at its time), so the scans come at exactly the configured rate whatever
//! the physics step, each with its own stamp; a scan is returned by the step that covers its time,
//! so it is at most one step late.

use crate::geometry::wrap_angle;
use crate::kinematics::{saturate_uniform, BodyTwist, MecanumGeometry, WheelSpeeds};
use rand::rngs::StdRng;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use thiserror::Error;

pub use crate::geometry::Pose2D;

/// A circular obstacle in the world frame.
#[derive(Debug, Clone, PartialEq)]
pub struct CircleObstacle {
    /// Name used to move or remove it at run time (`scenario_3`, or the name a test gave).
    pub id: String,
    /// Centre x (m).
    pub x_m: f64,
    /// Centre y (m).
    pub y_m: f64,
    /// Radius (m).
    pub radius_m: f64,
}

/// A wall segment in the world frame, seen only by the lasers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WallSegment {
    /// First end (m).
    pub a: (f64, f64),
    /// Second end (m).
    pub b: (f64, f64),
}

/// One simulated laser.
#[derive(Debug, Clone, PartialEq)]
pub struct LaserSettings {
    /// Frame id of the laser (`laser_front`).
    pub frame_id: String,
    /// Mounting pose `base_link -> laser` (m, m, rad).
    pub mount: Pose2D,
    /// Number of beams, >= 2.
    pub beams: usize,
    /// Field of view (rad), in (0, 2 pi].
    pub fov_rad: f64,
    /// Minimum range (m), >= 0.
    pub range_min_m: f64,
    /// Maximum range (m), > range_min_m.
    pub range_max_m: f64,
    /// Standard deviation of the gaussian range noise (m), >= 0; 0 = exact ranges.
    pub noise_std_m: f64,
    /// Seed of the noise generator.
    pub seed: u64,
}

impl LaserSettings {
    /// The default front laser: 1080 beams over 270 degrees, 0.05..10 m, no noise, at (+0.35, 0).
    pub fn front() -> Self {
        Self {
            frame_id: "laser_front".into(),
            mount: Pose2D::new(0.35, 0.0, 0.0),
            beams: 1080,
            fov_rad: 270f64.to_radians(),
            range_min_m: 0.05,
            range_max_m: 10.0,
            noise_std_m: 0.0,
            seed: 1,
        }
    }

    /// The default rear laser: as the front one, at (-0.35, 0) facing backwards.
    pub fn rear() -> Self {
        Self {
            frame_id: "laser_rear".into(),
            mount: Pose2D::new(-0.35, 0.0, std::f64::consts::PI),
            seed: 2,
            ..Self::front()
        }
    }

    /// The first beam's angle in the laser frame (rad).
    pub fn angle_min_rad(&self) -> f64 {
        -self.fov_rad / 2.0
    }

    /// The angle between beams (rad).
    pub fn angle_increment_rad(&self) -> f64 {
        self.fov_rad / (self.beams.max(2) - 1) as f64
    }

    /// Checks every field; the error names the field (prefixed with `prefix`) and the range.
    pub fn validate(&self, prefix: &str) -> Result<(), SimError> {
        let bad = |field: &str, message: String| {
            Err(SimError::Invalid {
                field: format!("{prefix}{field}"),
                message,
            })
        };
        if self.frame_id.is_empty() {
            return bad("frame_id", "must not be empty".into());
        }
        if !self.mount.is_finite() {
            return bad("mount", format!("must be finite (got {:?})", self.mount));
        }
        if self.beams < 2 || self.beams > 100_000 {
            return bad("beams", format!("must be in [2, 100000] (got {})", self.beams));
        }
        if !(self.fov_rad.is_finite() && self.fov_rad > 0.0 && self.fov_rad <= 2.0 * std::f64::consts::PI) {
            return bad("fov_rad", format!("must be in (0, 2 pi] (got {})", self.fov_rad));
        }
        if !(self.range_min_m.is_finite() && self.range_min_m >= 0.0) {
            return bad(
                "range_min_m",
                format!("must be finite and >= 0 (got {})", self.range_min_m),
            );
        }
        if !(self.range_max_m.is_finite() && self.range_max_m > self.range_min_m) {
            return bad(
                "range_max_m",
                format!(
                    "must be finite and > range_min_m = {} (got {})",
                    self.range_min_m, self.range_max_m
                ),
            );
        }
        if !(self.noise_std_m.is_finite() && self.noise_std_m >= 0.0) {
            return bad(
                "noise_std_m",
                format!("must be finite and >= 0 (got {})", self.noise_std_m),
            );
        }
        Ok(())
    }
}

/// Simulator settings.
#[derive(Debug, Clone, PartialEq)]
pub struct SimSettings {
    /// Base geometry.
    pub geometry: MecanumGeometry,
    /// Physical wheel-speed limit (rad/s), > 0: commands above it are scaled down uniformly.
    pub max_wheel_speed_rad_s: f64,
    /// The lasers (by default front and rear).
    pub lasers: Vec<LaserSettings>,
}

impl Default for SimSettings {
    fn default() -> Self {
        Self {
            geometry: MecanumGeometry::PAPER,
            max_wheel_speed_rad_s: 4.0,
            lasers: vec![LaserSettings::front(), LaserSettings::rear()],
        }
    }
}

impl SimSettings {
    /// Checks every field; the error names it and the allowed range.
    pub fn validate(&self) -> Result<(), SimError> {
        self.geometry.validate().map_err(|e| SimError::Invalid {
            field: "geometry".into(),
            message: e.to_string(),
        })?;
        if !(self.max_wheel_speed_rad_s.is_finite() && self.max_wheel_speed_rad_s > 0.0) {
            return Err(SimError::Invalid {
                field: "max_wheel_speed_rad_s".into(),
                message: format!("must be finite and > 0 (got {})", self.max_wheel_speed_rad_s),
            });
        }
        for (i, l) in self.lasers.iter().enumerate() {
            l.validate(&format!("lasers[{i}]."))?;
            if self.lasers[..i].iter().any(|o| o.frame_id == l.frame_id) {
                return Err(SimError::Invalid {
                    field: format!("lasers[{i}].frame_id"),
                    message: format!("duplicate frame id `{}`", l.frame_id),
                });
            }
        }
        Ok(())
    }
}

/// What the simulator refused.
#[derive(Debug, Error, PartialEq)]
pub enum SimError {
    /// A setting out of range.
    #[error("sim setting `{field}`: {message}")]
    Invalid {
        /// The field.
        field: String,
        /// What is wrong, with the allowed range.
        message: String,
    },
    /// A wheel command, pose or obstacle with a NaN or infinite value; nothing was changed.
    #[error("non-finite {what}: {value:?}")]
    NonFinite {
        /// What it was.
        what: &'static str,
        /// The values given.
        value: Vec<f64>,
    },
    /// A negative obstacle radius.
    #[error("obstacle `{id}`: radius must be >= 0 (got {radius_m})")]
    BadRadius {
        /// The obstacle.
        id: String,
        /// The radius given.
        radius_m: f64,
    },
    /// No laser with that index.
    #[error("no laser number {0}")]
    NoSuchLaser(usize),
    /// A time step that is not finite and >= 0.
    #[error("time step must be finite and >= 0 (got {0})")]
    BadStep(f64),
}

/// One simulated scan, in the layout of sensor_msgs/LaserScan.
#[derive(Debug, Clone, PartialEq)]
pub struct SimScan {
    /// Laser frame.
    pub frame_id: String,
    /// First beam angle (rad).
    pub angle_min_rad: f64,
    /// Last beam angle (rad).
    pub angle_max_rad: f64,
    /// Angle between beams (rad).
    pub angle_increment_rad: f64,
    /// Minimum range (m).
    pub range_min_m: f64,
    /// Maximum range (m).
    pub range_max_m: f64,
    /// Ranges (m), REP-117 (`+inf` no return, `-inf` too close).
    pub ranges_m: Vec<f32>,
}

/// The scene the lasers see.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct World {
    /// Circles (the scenario's `obstacles`, plus run-time ones).
    pub circles: Vec<CircleObstacle>,
    /// Wall segments.
    pub walls: Vec<WallSegment>,
}

impl World {
    /// The scenario's obstacles (`scenario_0`, `scenario_1`, ...) and walls.
    #[cfg(feature = "scenario")]
    pub fn from_scenario(s: &params::Scenario) -> Self {
        Self {
            circles: s
                .obstacles
                .iter()
                .enumerate()
                .map(|(i, c)| CircleObstacle {
                    id: format!("scenario_{i}"),
                    x_m: c[0],
                    y_m: c[1],
                    radius_m: c[2],
                })
                .collect(),
            walls: s
                .walls
                .iter()
                .map(|w| WallSegment {
                    a: (w[0], w[1]),
                    b: (w[2], w[3]),
                })
                .collect(),
        }
    }

    /// Adds the obstacle `id`, or moves/resizes it when it exists.
    pub fn set_circle(&mut self, id: &str, x_m: f64, y_m: f64, radius_m: f64) -> Result<(), SimError> {
        if !(x_m.is_finite() && y_m.is_finite() && radius_m.is_finite()) {
            return Err(SimError::NonFinite {
                what: "obstacle",
                value: vec![x_m, y_m, radius_m],
            });
        }
        if radius_m < 0.0 {
            return Err(SimError::BadRadius {
                id: id.into(),
                radius_m,
            });
        }
        match self.circles.iter_mut().find(|c| c.id == id) {
            Some(c) => {
                c.x_m = x_m;
                c.y_m = y_m;
                c.radius_m = radius_m;
            }
            None => self.circles.push(CircleObstacle {
                id: id.into(),
                x_m,
                y_m,
                radius_m,
            }),
        }
        Ok(())
    }

    /// Removes the obstacle `id`; false when there was none.
    pub fn remove_circle(&mut self, id: &str) -> bool {
        let n = self.circles.len();
        self.circles.retain(|c| c.id != id);
        self.circles.len() != n
    }

    /// Distance (m) along the ray from `(ox, oy)` with unit direction `(dx, dy)` to the first
    /// surface, or `None` when nothing is hit. A ray starting inside a circle hits at 0.
    pub fn cast(&self, ox: f64, oy: f64, dx: f64, dy: f64) -> Option<f64> {
        let mut best = f64::INFINITY;
        for c in &self.circles {
            if let Some(t) = ray_circle(ox, oy, dx, dy, c.x_m, c.y_m, c.radius_m) {
                best = best.min(t);
            }
        }
        for w in &self.walls {
            if let Some(t) = ray_segment(ox, oy, dx, dy, w) {
                best = best.min(t);
            }
        }
        best.is_finite().then_some(best)
    }
}

/// Ray-circle distance; 0 when the origin is inside or on the circle.
pub fn ray_circle(ox: f64, oy: f64, dx: f64, dy: f64, cx: f64, cy: f64, r: f64) -> Option<f64> {
    let fx = ox - cx;
    let fy = oy - cy;
    let c = fx * fx + fy * fy - r * r;
    if c <= 0.0 {
        return Some(0.0);
    }
    let b = fx * dx + fy * dy;
    if b >= 0.0 {
        return None; // outside and pointing away
    }
    let disc = b * b - c;
    if disc < 0.0 {
        return None;
    }
    Some(-b - disc.sqrt())
}

/// Ray-segment distance; a ray parallel to the segment does not hit it.
pub fn ray_segment(ox: f64, oy: f64, dx: f64, dy: f64, w: &WallSegment) -> Option<f64> {
    let ex = w.b.0 - w.a.0;
    let ey = w.b.1 - w.a.1;
    let denom = dx * ey - dy * ex;
    if denom.abs() < 1e-12 {
        return None;
    }
    let px = w.a.0 - ox;
    let py = w.a.1 - oy;
    let t = (px * ey - py * ex) / denom;
    let s = (px * dy - py * dx) / denom;
    (t >= 0.0 && (-1e-12..=1.0 + 1e-12).contains(&s)).then_some(t)
}

/// Default scan rate of a new simulator (Hz of sim time), as the `mecanum_sim` node's default.
pub const DEFAULT_SCAN_RATE_HZ: f64 = 20.0;

/// Highest scan rate accepted (Hz of sim time).
pub const MAX_SCAN_RATE_HZ: f64 = 1000.0;

/// A relocalization for tests: the localizer is wrong by `error_before` until `at_s`, then right.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Relocalization {
    /// Sim time of the jump of `map -> odom` (s), finite and >= 0.
    pub at_s: f64,
    /// The localization error before the jump (in `map`): the published `map -> odom` is
    /// `error_before ∘ D(t)`, so the believed base pose is `error_before ∘ pose`. Finite.
    pub error_before: Pose2D,
}

/// The frames the simulator publishes and where its odometry frame sits in the map.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameSettings {
    /// The map frame, where the ground truth lives, default `map`.
    pub map_frame: String,
    /// The odometry frame, default `odom`.
    pub odom_frame: String,
    /// The robot base frame (parent of the laser frames), default `base_link`.
    pub base_frame: String,
    /// `map -> odom` at sim time 0 (m, m, rad), finite; default the identity.
    pub map_to_odom: Pose2D,
    /// Drift of `map -> odom` along map x (m/s), finite; default 0.
    pub drift_x_m_s: f64,
    /// Drift of `map -> odom` along map y (m/s), finite; default 0.
    pub drift_y_m_s: f64,
    /// Drift of the yaw of `map -> odom` (rad/s), finite; default 0.
    pub drift_yaw_rad_s: f64,
    /// An optional jump of the published `map -> odom` (tests); default none.
    pub relocalization: Option<Relocalization>,
}

impl Default for FrameSettings {
    fn default() -> Self {
        Self {
            map_frame: "map".into(),
            odom_frame: "odom".into(),
            base_frame: "base_link".into(),
            map_to_odom: Pose2D::default(),
            drift_x_m_s: 0.0,
            drift_y_m_s: 0.0,
            drift_yaw_rad_s: 0.0,
            relocalization: None,
        }
    }
}

impl FrameSettings {
    /// Checks every field, and that the frame names differ from each other and from the laser
    /// frames; the error names the field (prefix `frames.`) and the allowed range.
    pub fn validate(&self, lasers: &[LaserSettings]) -> Result<(), SimError> {
        let bad = |field: &str, message: String| {
            Err(SimError::Invalid {
                field: format!("frames.{field}"),
                message,
            })
        };
        let names = [
            ("map_frame", &self.map_frame),
            ("odom_frame", &self.odom_frame),
            ("base_frame", &self.base_frame),
        ];
        for (i, (field, name)) in names.iter().enumerate() {
            if name.is_empty() {
                return bad(field, "must not be empty".into());
            }
            if let Some((other, _)) = names[..i].iter().find(|(_, n)| n == name) {
                return bad(field, format!("`{name}` is the {other} too"));
            }
            if lasers.iter().any(|l| &l.frame_id == *name) {
                return bad(field, format!("`{name}` is the frame of a laser too"));
            }
        }
        if !self.map_to_odom.is_finite() {
            return bad("map_to_odom", format!("must be finite (got {:?})", self.map_to_odom));
        }
        for (field, v) in [
            ("drift_x_m_s", self.drift_x_m_s),
            ("drift_y_m_s", self.drift_y_m_s),
            ("drift_yaw_rad_s", self.drift_yaw_rad_s),
        ] {
            if !v.is_finite() {
                return bad(field, format!("must be finite (got {v})"));
            }
        }
        if let Some(r) = &self.relocalization {
            if !(r.at_s.is_finite() && r.at_s >= 0.0) {
                return bad(
                    "relocalization.at_s",
                    format!("must be finite and >= 0 (got {})", r.at_s),
                );
            }
            if !r.error_before.is_finite() {
                return bad(
                    "relocalization.error_before",
                    format!("must be finite (got {:?})", r.error_before),
                );
            }
        }
        Ok(())
    }

    /// Where the odometry frame truly is in the map at sim time `t_s`: `D(t)`.
    pub fn odom_in_map(&self, t_s: f64) -> Pose2D {
        Pose2D::new(
            self.map_to_odom.x_m + self.drift_x_m_s * t_s,
            self.map_to_odom.y_m + self.drift_y_m_s * t_s,
            wrap_angle(self.map_to_odom.yaw_rad + self.drift_yaw_rad_s * t_s),
        )
    }

    /// The `map -> odom` published at sim time `t_s`: `E ∘ D(t)`.
    pub fn map_to_odom_at(&self, t_s: f64) -> Pose2D {
        let d = self.odom_in_map(t_s);
        match &self.relocalization {
            Some(r) if t_s < r.at_s => r.error_before.compose(&d),
            _ => d,
        }
    }
}

/// One edge of the frame tree the simulator publishes: `child` in `parent`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameEdge<'a> {
    /// Parent frame.
    pub parent: &'a str,
    /// Child frame.
    pub child: &'a str,
    /// The child's pose in the parent (m, m, rad).
    pub pose: Pose2D,
}

/// One laser's scan, cast at a time of the scan schedule.
#[derive(Debug, Clone, PartialEq)]
pub struct TimedScan {
    /// Index of the laser in [`SimSettings::lasers`].
    pub laser: usize,
    /// Sim time of the scan (s): exactly a time of the schedule.
    pub stamp_s: f64,
    /// The scan.
    pub scan: SimScan,
}

/// `p^-1`: the parent frame seen from `p`'s frame.
fn inverse(p: &Pose2D) -> Pose2D {
    let (s, c) = p.yaw_rad.sin_cos();
    Pose2D::new(-c * p.x_m - s * p.y_m, s * p.x_m - c * p.y_m, wrap_angle(-p.yaw_rad))
}

/// The kinematic simulator: ground-truth pose, last wheel command, world, lasers, frames and the
/// scan schedule.
#[derive(Debug)]
pub struct SimCore {
    settings: SimSettings,
    pose: Pose2D,
    wheels: WheelSpeeds,
    time_s: f64,
    /// The scene; tests and the node edit it at run time.
    pub world: World,
    rngs: Vec<StdRng>,
    frames: FrameSettings,
    scan_period_s: f64,
    scan_origin_s: f64,
    next_scan: u64,
}

impl SimCore {
    /// A simulator with its base at `start` (in `map`) in the given world, the default
    /// [`FrameSettings`] and scans at [`DEFAULT_SCAN_RATE_HZ`] from time 0; validates the settings.
    pub fn new(settings: SimSettings, start: Pose2D, world: World) -> Result<Self, SimError> {
        settings.validate()?;
        let frames = FrameSettings::default();
        frames.validate(&settings.lasers)?;
        if !start.is_finite() {
            return Err(SimError::NonFinite {
                what: "start pose",
                value: vec![start.x_m, start.y_m, start.yaw_rad],
            });
        }
        let rngs = settings.lasers.iter().map(|l| StdRng::seed_from_u64(l.seed)).collect();
        Ok(Self {
            settings,
            pose: start,
            wheels: [0.0; 4],
            time_s: 0.0,
            world,
            rngs,
            frames,
            scan_period_s: 1.0 / DEFAULT_SCAN_RATE_HZ,
            scan_origin_s: 0.0,
            next_scan: 0,
        })
    }

    /// A simulator on a scenario: its geometry, wheel limit, start pose, obstacles and walls; the
    /// lasers come from `lasers`.
    #[cfg(feature = "scenario")]
    pub fn from_scenario(s: &params::Scenario, lasers: Vec<LaserSettings>) -> Result<Self, SimError> {
        let geometry = MecanumGeometry::new(s.robot.r, s.robot.lx, s.robot.ly).map_err(|e| SimError::Invalid {
            field: "robot".into(),
            message: e.to_string(),
        })?;
        let settings = SimSettings {
            geometry,
            max_wheel_speed_rad_s: s.robot.u_max.abs().max(s.robot.u_min.abs()),
            lasers,
        };
        Self::new(
            settings,
            Pose2D::new(s.start[0], s.start[1], s.start[2]),
            World::from_scenario(s),
        )
    }

    /// The settings.
    pub fn settings(&self) -> &SimSettings {
        &self.settings
    }

    /// The ground truth: the pose of the base in the map frame.
    pub fn pose(&self) -> Pose2D {
        self.pose
    }

    /// Teleports the base (ground truth, in the map frame; tests, resets).
    pub fn set_pose(&mut self, pose: Pose2D) -> Result<(), SimError> {
        if !pose.is_finite() {
            return Err(SimError::NonFinite {
                what: "pose",
                value: vec![pose.x_m, pose.y_m, pose.yaw_rad],
            });
        }
        self.pose = pose;
        Ok(())
    }

    /// Simulated time (s) since the start.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// The wheel speeds being applied (rad/s), after the physical limit.
    pub fn wheels(&self) -> WheelSpeeds {
        self.wheels
    }

    /// The body twist the current wheel speeds produce.
    pub fn body_twist(&self) -> BodyTwist {
        self.settings.geometry.forward(&self.wheels)
    }

    /// Sets the wheel speeds (rad/s, FL FR RL RR); scaled down uniformly to the physical limit.
    /// A NaN or infinite speed is refused and the previous command kept. Returns the scale applied.
    pub fn set_wheel_command(&mut self, w: WheelSpeeds) -> Result<f64, SimError> {
        if w.iter().any(|x| !x.is_finite()) {
            return Err(SimError::NonFinite {
                what: "wheel command",
                value: w.to_vec(),
            });
        }
        let (w, s) = saturate_uniform(w, self.settings.max_wheel_speed_rad_s);
        self.wheels = w;
        Ok(s)
    }

    /// The frames and the odometry frame's placement.
    pub fn frames(&self) -> &FrameSettings {
        &self.frames
    }

    /// Replaces the frames (names, `map -> odom` offset and drift, relocalization); on error
    /// (named field) the old ones stay.
    pub fn set_frames(&mut self, frames: FrameSettings) -> Result<(), SimError> {
        frames.validate(&self.settings.lasers)?;
        self.frames = frames;
        Ok(())
    }

    /// The `map -> odom` published now: the odometry frame in the map, with the localization
    /// error of a [`Relocalization`] before its time.
    pub fn map_to_odom(&self) -> Pose2D {
        self.frames.map_to_odom_at(self.time_s)
    }

    /// Odometry: the base in the odometry frame now (`D(t)^-1 ∘ pose`), what the odometry topic
    /// and `odom -> base_link` carry. Continuous in time (the relocalization does not move it).
    pub fn odom_pose(&self) -> Pose2D {
        inverse(&self.frames.odom_in_map(self.time_s)).compose(&self.pose)
    }

    /// The moving edges of the frame tree now: `map -> odom` ([`SimCore::map_to_odom`]) and
    /// `odom -> base` ([`SimCore::odom_pose`]).
    pub fn transforms(&self) -> [FrameEdge<'_>; 2] {
        let f = &self.frames;
        [
            FrameEdge {
                parent: &f.map_frame,
                child: &f.odom_frame,
                pose: self.map_to_odom(),
            },
            FrameEdge {
                parent: &f.odom_frame,
                child: &f.base_frame,
                pose: self.odom_pose(),
            },
        ]
    }

    /// The static edges: `base -> laser frame` for every laser, at its mount.
    pub fn static_transforms(&self) -> Vec<FrameEdge<'_>> {
        self.settings
            .lasers
            .iter()
            .map(|l| FrameEdge {
                parent: &self.frames.base_frame,
                child: &l.frame_id,
                pose: l.mount,
            })
            .collect()
    }

    /// The scan rate (Hz of sim time).
    pub fn scan_rate_hz(&self) -> f64 {
        1.0 / self.scan_period_s
    }

    /// Scans every laser at `rate_hz` (Hz of sim time), in (0, [`MAX_SCAN_RATE_HZ`]], the first
    /// at the current time; on error (naming `scan_rate_hz`) the schedule is unchanged.
    pub fn set_scan_rate(&mut self, rate_hz: f64) -> Result<(), SimError> {
        if !(rate_hz.is_finite() && rate_hz > 0.0 && rate_hz <= MAX_SCAN_RATE_HZ) {
            return Err(SimError::Invalid {
                field: "scan_rate_hz".into(),
                message: format!("must be in (0, {MAX_SCAN_RATE_HZ}] Hz (got {rate_hz})"),
            });
        }
        self.scan_period_s = 1.0 / rate_hz;
        self.scan_origin_s = self.time_s;
        self.next_scan = 0;
        Ok(())
    }

    /// Advances by `dt_s` as [`SimCore::step`] does, and casts every laser at each scheduled scan
    /// time in `[time, time + dt)` (integrating up to that time first), returning the scans in
    /// time order, lasers in their order. Scheduled times before the current time (the simulator
    /// was advanced with `step`) are skipped.
    pub fn advance(&mut self, dt_s: f64) -> Result<Vec<TimedScan>, SimError> {
        if !(dt_s.is_finite() && dt_s >= 0.0) {
            return Err(SimError::BadStep(dt_s));
        }
        let (t0, t1) = (self.time_s, self.time_s + dt_s);
        let period = self.scan_period_s;
        if self.scan_time(self.next_scan) < t0 - 1e-9 * period {
            self.next_scan = ((t0 - self.scan_origin_s) / period - 1e-9).ceil().max(0.0) as u64;
        }
        let mut out = Vec::new();
        loop {
            let t = self.scan_time(self.next_scan);
            if t >= t1 {
                break;
            }
            self.integrate(t - self.time_s);
            self.time_s = t.max(self.time_s);
            for laser in 0..self.settings.lasers.len() {
                out.push(TimedScan {
                    laser,
                    stamp_s: t,
                    scan: self.scan(laser)?,
                });
            }
            self.next_scan += 1;
        }
        self.integrate(t1 - self.time_s);
        self.time_s = t1;
        Ok(out)
    }

    /// The time of scan `k` of the schedule (s).
    fn scan_time(&self, k: u64) -> f64 {
        self.scan_origin_s + k as f64 * self.scan_period_s
    }

    /// Advances by `dt_s` with the current wheel speeds, integrating the body twist exactly
    /// (constant twist over the step: the SE(2) exponential). Casts no scan (see
    /// [`SimCore::advance`]).
    pub fn step(&mut self, dt_s: f64) -> Result<(), SimError> {
        if !(dt_s.is_finite() && dt_s >= 0.0) {
            return Err(SimError::BadStep(dt_s));
        }
        self.integrate(dt_s);
        self.time_s += dt_s;
        Ok(())
    }

    /// Moves the base by the current twist over `dt_s` (nothing unless finite and > 0).
    fn integrate(&mut self, dt_s: f64) {
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return;
        }
        let v = self.body_twist();
        let th = v.wz_rad_s * dt_s;
        // body-frame displacement of a constant twist over dt
        let (dx, dy) = if th.abs() < 1e-9 {
            (v.vx_m_s * dt_s, v.vy_m_s * dt_s)
        } else {
            let (s, c) = th.sin_cos();
            let a = s / v.wz_rad_s;
            let b = (1.0 - c) / v.wz_rad_s;
            (a * v.vx_m_s - b * v.vy_m_s, b * v.vx_m_s + a * v.vy_m_s)
        };
        self.pose = self.pose.compose(&Pose2D::new(dx, dy, th));
    }

    /// The ground-truth pose of laser `i` in the map frame.
    pub fn laser_pose(&self, i: usize) -> Result<Pose2D, SimError> {
        let l = self.settings.lasers.get(i).ok_or(SimError::NoSuchLaser(i))?;
        Ok(self.pose.compose(&l.mount))
    }

    /// Ray-casts laser `i` at the current (ground-truth) pose.
    pub fn scan(&mut self, i: usize) -> Result<SimScan, SimError> {
        let origin = self.laser_pose(i)?;
        let l = &self.settings.lasers[i];
        let rng = &mut self.rngs[i];
        let noise = if l.noise_std_m > 0.0 {
            Normal::new(0.0, l.noise_std_m).ok()
        } else {
            None
        };
        let a0 = l.angle_min_rad();
        let inc = l.angle_increment_rad();
        let mut ranges = Vec::with_capacity(l.beams);
        for k in 0..l.beams {
            let (dy, dx) = (origin.yaw_rad + a0 + inc * k as f64).sin_cos();
            let r = match self.world.cast(origin.x_m, origin.y_m, dx, dy) {
                None => f64::INFINITY,
                Some(t) => {
                    let t = t + noise.map_or(0.0, |n| n.sample(rng));
                    if t < l.range_min_m {
                        f64::NEG_INFINITY
                    } else if t >= l.range_max_m {
                        f64::INFINITY
                    } else {
                        t
                    }
                }
            };
            ranges.push(r as f32);
        }
        Ok(SimScan {
            frame_id: l.frame_id.clone(),
            angle_min_rad: a0,
            angle_max_rad: a0 + inc * (l.beams - 1) as f64,
            angle_increment_rad: inc,
            range_min_m: l.range_min_m,
            range_max_m: l.range_max_m,
            ranges_m: ranges,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn sim(world: World) -> SimCore {
        SimCore::new(SimSettings::default(), Pose2D::default(), world).expect("valid")
    }

    #[test]
    fn straight_line_integrates_forward_kinematics() {
        let mut s = sim(World::default());
        let g = s.settings().geometry;
        s.set_wheel_command(g.inverse(BodyTwist {
            vx_m_s: 0.2,
            vy_m_s: -0.1,
            wz_rad_s: 0.0,
        }))
        .expect("finite");
        for _ in 0..100 {
            s.step(0.01).expect("step");
        }
        assert!((s.pose().x_m - 0.2).abs() < 1e-9);
        assert!((s.pose().y_m + 0.1).abs() < 1e-9);
    }

    #[test]
    fn rotation_with_forward_speed_follows_a_circle() {
        // vx = 0.2, wz = 0.4 -> circle of radius 0.5 about (0, 0.5); after pi/wz s at (0, 1.0).
        let mut s = sim(World::default());
        let g = s.settings().geometry;
        s.set_wheel_command(g.inverse(BodyTwist {
            vx_m_s: 0.2,
            vy_m_s: 0.0,
            wz_rad_s: 0.4,
        }))
        .expect("finite");
        let t = PI / 0.4;
        for _ in 0..10 {
            s.step(t / 10.0).expect("step");
        }
        let p = s.pose();
        assert!(p.x_m.abs() < 1e-9 && (p.y_m - 1.0).abs() < 1e-9, "{p:?}");
        assert!((p.yaw_rad.abs() - PI).abs() < 1e-9);
    }

    #[test]
    fn nan_command_is_refused_and_old_kept() {
        let mut s = sim(World::default());
        s.set_wheel_command([1.0; 4]).expect("finite");
        assert!(s.set_wheel_command([f64::NAN, 0.0, 0.0, 0.0]).is_err());
        assert_eq!(s.wheels(), [1.0; 4]);
    }

    #[test]
    fn wheel_limit_scales_uniformly() {
        let mut s = sim(World::default());
        let scale = s.set_wheel_command([8.0, 4.0, -2.0, 0.0]).expect("finite");
        assert_eq!(scale, 0.5);
        assert_eq!(s.wheels(), [4.0, 2.0, -1.0, 0.0]);
    }

    #[test]
    fn beam_range_matches_analytic_circle_distance() {
        let mut w = World::default();
        w.set_circle("c", 3.0, 0.0, 0.5).expect("ok");
        let mut s = sim(w);
        let scan = s.scan(0).expect("laser 0");
        // front laser at x = 0.35 looking along +x: the middle beams hit x = 2.5
        let mid = scan.ranges_m.len() / 2;
        let a = scan.angle_min_rad + scan.angle_increment_rad * mid as f64;
        // analytic: ray from (0.35, 0) at angle a to the circle (3, 0, 0.5)
        let expect = ray_circle(0.35, 0.0, a.cos(), a.sin(), 3.0, 0.0, 0.5).expect("hit");
        assert!((scan.ranges_m[mid] as f64 - expect).abs() < 1e-5);
        assert!((expect - 2.15).abs() < 0.01);
        // a beam pointing sideways sees nothing
        assert_eq!(scan.ranges_m[0], f32::INFINITY);
        // the rear laser looks backwards and sees nothing
        assert!(s.scan(1).expect("laser 1").ranges_m.iter().all(|r| *r == f32::INFINITY));
    }

    #[test]
    fn walls_and_too_close_follow_rep117() {
        let mut w = World::default();
        w.walls.push(WallSegment {
            a: (2.0, -5.0),
            b: (2.0, 5.0),
        });
        w.set_circle("inside", 0.35, 0.0, 0.01).expect("ok");
        let mut s = sim(w);
        let scan = s.scan(0).expect("laser 0");
        assert!(
            scan.ranges_m.iter().all(|r| *r == f32::NEG_INFINITY),
            "laser inside a circle"
        );
        assert!(s.world.remove_circle("inside"));
        let scan = s.scan(0).expect("laser 0");
        let mid = scan.ranges_m.len() / 2;
        let a = scan.angle_min_rad + scan.angle_increment_rad * mid as f64;
        assert!((scan.ranges_m[mid] as f64 - 1.65 / a.cos()).abs() < 1e-5);
    }

    #[test]
    fn noise_is_seeded_and_has_the_given_spread() {
        let mut w = World::default();
        w.walls.push(WallSegment {
            a: (3.35, -100.0),
            b: (3.35, 100.0),
        });
        let mut settings = SimSettings::default();
        settings.lasers[0].noise_std_m = 0.02;
        let mut a = SimCore::new(settings.clone(), Pose2D::default(), w.clone()).expect("ok");
        let mut b = SimCore::new(settings, Pose2D::default(), w).expect("ok");
        let sa = a.scan(0).expect("scan");
        assert_eq!(sa, b.scan(0).expect("scan"));
        // residuals against the exact wall distance, over the beams within +-45 degrees
        let res: Vec<f64> = sa
            .ranges_m
            .iter()
            .enumerate()
            .filter_map(|(k, r)| {
                let ang = sa.angle_min_rad + sa.angle_increment_rad * k as f64;
                (ang.abs() < PI / 4.0).then(|| *r as f64 - 3.0 / ang.cos())
            })
            .collect();
        let n = res.len() as f64;
        let mean = res.iter().sum::<f64>() / n;
        let std = (res.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt();
        assert!(mean.abs() < 0.005, "mean {mean}");
        assert!((std - 0.02).abs() < 0.004, "std {std}");
    }

    #[test]
    fn run_time_obstacle_appears_and_moves() {
        let mut s = sim(World::default());
        assert!(s.scan(0).expect("scan").ranges_m.iter().all(|r| r.is_infinite()));
        s.world.set_circle("box", 2.0, 0.0, 0.25).expect("ok");
        let mid = 540;
        let r1 = s.scan(0).expect("scan").ranges_m[mid];
        s.world.set_circle("box", 3.0, 0.0, 0.25).expect("ok");
        let r2 = s.scan(0).expect("scan").ranges_m[mid];
        assert!((r2 - r1 - 1.0).abs() < 1e-3, "{r1} {r2}");
        assert_eq!(s.world.circles.len(), 1);
        assert!(s.world.set_circle("bad", f64::NAN, 0.0, 1.0).is_err());
        assert!(s.world.set_circle("bad", 0.0, 0.0, -1.0).is_err());
    }

    #[test]
    fn bad_settings_name_the_field() {
        let mut settings = SimSettings::default();
        settings.lasers[1].range_max_m = 0.0;
        let e = SimCore::new(settings, Pose2D::default(), World::default()).expect_err("bad");
        assert!(e.to_string().contains("lasers[1].range_max_m"), "{e}");
    }

    fn moving(vx_m_s: f64, wz_rad_s: f64) -> SimCore {
        let mut s = sim(World::default());
        let g = s.settings().geometry;
        s.set_wheel_command(g.inverse(BodyTwist {
            vx_m_s,
            vy_m_s: 0.0,
            wz_rad_s,
        }))
        .expect("finite");
        s
    }

    fn close(a: Pose2D, b: Pose2D, tol: f64) -> bool {
        (a.x_m - b.x_m).abs() < tol && (a.y_m - b.y_m).abs() < tol && wrap_angle(a.yaw_rad - b.yaw_rad).abs() < tol
    }

    #[test]
    fn scans_come_at_exactly_the_configured_rate() {
        // physics at 50 Hz; 20 Hz used to come out as 16.7 Hz (every third tick)
        for rate_hz in [20.0, 7.0, 25.0, 100.0, 33.0, 60.0] {
            let mut s = sim(World::default());
            s.set_scan_rate(rate_hz).expect("valid");
            let mut stamps = Vec::new();
            for _ in 0..500 {
                let t0 = s.time_s();
                let scans = s.advance(0.02).expect("step");
                for sc in &scans {
                    assert!(
                        sc.stamp_s >= t0 && sc.stamp_s < s.time_s(),
                        "{} in [{t0}, {})",
                        sc.stamp_s,
                        s.time_s()
                    );
                }
                let front: Vec<f64> = scans.iter().filter(|sc| sc.laser == 0).map(|sc| sc.stamp_s).collect();
                let rear: Vec<f64> = scans.iter().filter(|sc| sc.laser == 1).map(|sc| sc.stamp_s).collect();
                assert_eq!(front, rear, "both lasers at every scan time");
                stamps.extend(front);
            }
            // scan k at exactly k / rate, none missing up to the end of the 10 s
            for (k, t) in stamps.iter().enumerate() {
                assert!((t - k as f64 / rate_hz).abs() < 1e-9, "{rate_hz} Hz: scan {k} at {t}");
            }
            let last = stamps.last().copied().expect("scans");
            assert!(last < s.time_s() && s.time_s() - last <= 1.0 / rate_hz + 1e-9);
            let measured_hz = (stamps.len() - 1) as f64 / last;
            assert!((measured_hz - rate_hz).abs() < 1e-6, "{measured_hz} Hz for {rate_hz}");
        }
    }

    #[test]
    fn a_scan_sees_the_pose_at_its_own_time() {
        let mut w = World::default();
        w.walls.push(WallSegment {
            a: (3.0, -5.0),
            b: (3.0, 5.0),
        });
        let mut a = moving(0.5, 0.3);
        a.world = w.clone();
        // 0.05 s lies between the 50 Hz ticks 0.04 and 0.06
        let mut at_005 = Vec::new();
        for _ in 0..3 {
            at_005.extend(a.advance(0.02).expect("step").into_iter().filter(|s| s.stamp_s == 0.05));
        }
        assert_eq!(at_005.len(), 2);
        let mut b = moving(0.5, 0.3);
        b.world = w;
        b.step(0.05).expect("step");
        assert_eq!(at_005[0].scan, b.scan(0).expect("scan"));
        assert_eq!(at_005[1].scan, b.scan(1).expect("scan"));
        // splitting the step there does not change the trajectory
        let mut c = moving(0.5, 0.3);
        c.step(0.06).expect("step");
        assert!(close(a.pose(), c.pose(), 1e-12), "{:?} {:?}", a.pose(), c.pose());
    }

    #[test]
    fn the_scan_schedule_refuses_bad_rates_and_skips_what_step_passed() {
        let mut s = sim(World::default());
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY, 1001.0] {
            let e = s.set_scan_rate(bad).expect_err("bad rate");
            assert!(e.to_string().contains("scan_rate_hz"), "{e}");
        }
        assert_eq!(s.scan_rate_hz(), DEFAULT_SCAN_RATE_HZ);
        // step casts nothing; advance then resumes at the next time of the schedule
        s.step(0.33).expect("step");
        let scans = s.advance(0.1).expect("step");
        let stamps: Vec<f64> = scans.iter().filter(|sc| sc.laser == 0).map(|sc| sc.stamp_s).collect();
        assert_eq!(stamps.len(), 2);
        assert!(
            (stamps[0] - 0.35).abs() < 1e-12 && (stamps[1] - 0.4).abs() < 1e-12,
            "{stamps:?}"
        );
        // a new rate starts at the current time
        s.set_scan_rate(4.0).expect("valid");
        let t = s.time_s();
        let scans = s.advance(0.6).expect("step");
        let stamps: Vec<f64> = scans.iter().filter(|sc| sc.laser == 0).map(|sc| sc.stamp_s).collect();
        assert_eq!(stamps, vec![t, t + 0.25, t + 0.5]);
        assert!(s.advance(f64::NAN).is_err());
    }

    #[test]
    fn odometry_is_the_truth_seen_from_the_drifting_odom_frame() {
        let mut s = moving(0.4, 0.2);
        let frames = FrameSettings {
            map_to_odom: Pose2D::new(1.0, -2.0, 0.5),
            drift_x_m_s: 0.01,
            drift_y_m_s: -0.02,
            drift_yaw_rad_s: 0.001,
            ..Default::default()
        };
        s.set_frames(frames.clone()).expect("valid");
        let mut last_odom = s.odom_pose();
        for _ in 0..200 {
            s.advance(0.02).expect("step");
            let t = s.time_s();
            let want = Pose2D::new(1.0 + 0.01 * t, -2.0 - 0.02 * t, 0.5 + 0.001 * t);
            assert!(close(s.map_to_odom(), want, 1e-12));
            assert!(close(s.map_to_odom().compose(&s.odom_pose()), s.pose(), 1e-12));
            let o = s.odom_pose();
            assert!(
                (o.x_m - last_odom.x_m).hypot(o.y_m - last_odom.y_m) < 0.02,
                "continuous"
            );
            last_odom = o;
        }
        // the published tree: map -> odom -> base -> laser is the laser's true pose
        let [m_o, o_b] = s.transforms();
        assert_eq!(
            (m_o.parent, m_o.child, o_b.parent, o_b.child),
            ("map", "odom", "odom", "base_link")
        );
        let statics = s.static_transforms();
        assert_eq!(statics.len(), 2);
        for (i, e) in statics.iter().enumerate() {
            assert_eq!(
                (e.parent, e.child),
                ("base_link", s.settings().lasers[i].frame_id.as_str())
            );
            let chain = m_o.pose.compose(&o_b.pose).compose(&e.pose);
            assert!(close(chain, s.laser_pose(i).expect("laser"), 1e-12));
        }
        // the default frames leave odometry equal to the truth
        let d = moving(0.4, 0.2);
        assert_eq!(d.odom_pose(), d.pose());
    }

    #[test]
    fn a_relocalization_jumps_map_to_odom_not_odometry() {
        let mut s = moving(0.5, 0.0);
        let error = Pose2D::new(0.3, -0.2, 0.1);
        s.set_frames(FrameSettings {
            map_to_odom: Pose2D::new(0.5, 0.5, 0.0),
            relocalization: Some(Relocalization {
                at_s: 1.0,
                error_before: error,
            }),
            ..Default::default()
        })
        .expect("valid");
        let mut last = (s.map_to_odom(), s.odom_pose());
        let mut jumps = 0;
        for _ in 0..100 {
            s.advance(0.02).expect("step");
            let believed = s.map_to_odom().compose(&s.odom_pose());
            if s.time_s() < 1.0 {
                assert!(close(believed, error.compose(&s.pose()), 1e-12));
            } else {
                assert!(close(believed, s.pose(), 1e-12));
            }
            let (m, o) = (s.map_to_odom(), s.odom_pose());
            assert!((o.x_m - last.1.x_m).abs() < 0.011 && (o.y_m - last.1.y_m).abs() < 1e-12);
            if !close(m, last.0, 1e-9) {
                jumps += 1;
                assert!(
                    close(m, inverse(&error).compose(&last.0), 1e-12),
                    "the jump removes the error"
                );
            }
            last = (m, o);
        }
        assert_eq!(jumps, 1);
    }

    #[test]
    fn bad_frames_name_the_field_and_keep_the_old() {
        let mut s = sim(World::default());
        let cases = [
            (
                FrameSettings {
                    odom_frame: String::new(),
                    ..Default::default()
                },
                "frames.odom_frame",
            ),
            (
                FrameSettings {
                    base_frame: "odom".into(),
                    ..Default::default()
                },
                "frames.base_frame",
            ),
            (
                FrameSettings {
                    base_frame: "laser_front".into(),
                    ..Default::default()
                },
                "frames.base_frame",
            ),
            (
                FrameSettings {
                    drift_yaw_rad_s: f64::NAN,
                    ..Default::default()
                },
                "frames.drift_yaw_rad_s",
            ),
            (
                FrameSettings {
                    map_to_odom: Pose2D::new(f64::INFINITY, 0.0, 0.0),
                    ..Default::default()
                },
                "frames.map_to_odom",
            ),
            (
                FrameSettings {
                    relocalization: Some(Relocalization {
                        at_s: -1.0,
                        error_before: Pose2D::default(),
                    }),
                    ..Default::default()
                },
                "frames.relocalization.at_s",
            ),
        ];
        for (frames, field) in cases {
            let e = s.set_frames(frames).expect_err("bad");
            assert!(e.to_string().contains(field), "{e} (want {field})");
        }
        assert_eq!(s.frames(), &FrameSettings::default());
    }

    #[test]
    fn inverse_undoes_compose() {
        let p = Pose2D::new(1.5, -0.7, 2.9);
        assert!(close(inverse(&p).compose(&p), Pose2D::default(), 1e-12));
        assert!(close(p.compose(&inverse(&p)), Pose2D::default(), 1e-12));
    }

    #[cfg(feature = "scenario")]
    #[test]
    fn scenario_loads_into_the_simulator() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/paper_corridor.yaml");
        let sc = params::Scenario::load(&path).expect("loads");
        let mut s = SimCore::from_scenario(&sc, vec![LaserSettings::front(), LaserSettings::rear()]).expect("ok");
        assert_eq!(s.world.walls.len(), 4);
        assert_eq!(s.world.circles.len(), 3);
        // inside a closed rectangle every beam of both lasers returns something
        for i in 0..2 {
            let scan = s.scan(i).expect("scan");
            assert!(scan.ranges_m.iter().all(|r| r.is_finite()), "laser {i}");
        }
    }
}
