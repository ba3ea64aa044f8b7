//! Kinematic simulator core (no ROS): integrates wheel commands with the forward kinematics in the
//! world frame and ray-casts simulated lasers against the circles and wall segments of a scenario.
//!
//! # Conventions
//!
//! World frame = the `odom` frame of the node (x, y in m, yaw in rad, counter-clockwise). Poses
//! are `base_link` in the world. A laser's mounting pose is `base_link -> laser frame`. Beams are
//! numbered from `angle_min = -fov/2` to `angle_max = +fov/2` in the laser frame, `n` beams,
//! `angle_increment = fov / (n - 1)` (as sensor_msgs/LaserScan: `angle_max = angle_min + (n-1) inc`).
//!
//! Ranges follow REP-117: a beam with no hit up to `range_max_m` is `+inf`; a hit closer than
//! `range_min_m` (including a laser inside an obstacle) is `-inf`. Gaussian noise (seeded, so a
//! run is reproducible) is added to hits before that classification.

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

/// The kinematic simulator: pose, last wheel command, world, lasers.
#[derive(Debug)]
pub struct SimCore {
    settings: SimSettings,
    pose: Pose2D,
    wheels: WheelSpeeds,
    time_s: f64,
    /// The scene; tests and the node edit it at run time.
    pub world: World,
    rngs: Vec<StdRng>,
}

impl SimCore {
    /// A simulator at `start` with the given world; validates the settings.
    pub fn new(settings: SimSettings, start: Pose2D, world: World) -> Result<Self, SimError> {
        settings.validate()?;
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

    /// The pose of `base_link` in the world.
    pub fn pose(&self) -> Pose2D {
        self.pose
    }

    /// Teleports the base (tests, resets).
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

    /// Advances by `dt_s` with the current wheel speeds, integrating the body twist exactly
    /// (constant twist over the step: the SE(2) exponential).
    pub fn step(&mut self, dt_s: f64) -> Result<(), SimError> {
        if !(dt_s.is_finite() && dt_s >= 0.0) {
            return Err(SimError::BadStep(dt_s));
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
        self.time_s += dt_s;
        Ok(())
    }

    /// The world pose of laser `i`.
    pub fn laser_pose(&self, i: usize) -> Result<Pose2D, SimError> {
        let l = self.settings.lasers.get(i).ok_or(SimError::NoSuchLaser(i))?;
        Ok(self.pose.compose(&l.mount))
    }

    /// Ray-casts laser `i` at the current pose.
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
                    } else if t > l.range_max_m {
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
