//! The obstacle layer core (no ROS): laser scans -> obstacle circles of the safety radius R, as in
//! the paper's section 3.1, plus clustering, a bound, merging of known obstacles, decay and clear.
//!
//! # Pipeline of one scan
//!
//! 1. Every beam `k` at angle `angle_min + k * angle_increment` with range `r` is **valid** when
//!    `r` is finite and `range_min <= r <= range_max` (REP-117: `+inf` = no return, `-inf` = too
//!    close, NaN = invalid; none of them is an obstacle; out-of-range finite values are discarded
//!    as sensor_msgs/LaserScan says).
//! 2. The point is brought to the world frame with `robot ∘ mount` and kept when it is within
//!    `d_max_m` of the robot's base origin.
//! 3. **Clustering (greedy cover along the scan order)**: consecutive kept points join the current
//!    cluster while the axis-aligned bounding box of the cluster has half-diagonal `<= R`; the
//!    cluster's circle is centred at the box centre with radius `R`.
//!    **Guarantee**: every kept point lies within `R` of its cluster's centre (any point of a box
//!    is within its half-diagonal of the box centre), up to floating-point rounding (1e-9 m).
//!    A straight wall gives one circle per `2R / sqrt(1 + (slope)^2)`-ish of its length
//!    (`2R` along an axis, `sqrt(2) R` at 45 degrees) instead of one per beam.
//! 4. **Merging known obstacles**: a cluster whose every point is inside a known circle (within
//!    `merge_tolerance_m`) is dropped: the known circle already covers it.
//! 5. **Memory**: detections of the same laser that this scan re-observes (their centre's bearing
//!    is inside the field of view and the beam there reached `distance - R` or had no return)
//!    are replaced by the new ones; the others are kept until they are `decay_s` old (so a
//!    rotation does not instantly forget what left the field of view). Memory is capped at
//!    `max_memory` detections (oldest evicted).
//!
//! # Publishing
//!
//! [`ObstacleLayer::obstacles`] returns the known circles (always, not counted in the bound)
//! followed by the live scan circles within `d_max_m + R` of the robot, nearest first, at most
//! `max_circles` of them; `truncated` says when the bound dropped some.

use crate::geometry::{Circle, Pose2D};
use thiserror::Error;

/// Settings of the obstacle layer (all lengths in m, times in s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LayerSettings {
    /// Points farther than this from the robot are ignored (m), > 0. The paper's `d_max`.
    pub d_max_m: f64,
    /// Safety radius R of each published scan circle (m), > 0.
    pub safety_radius_m: f64,
    /// At most this many scan circles are published, in [1, 10000].
    pub max_circles: usize,
    /// A detection not renewed for this long is forgotten (s), > 0.
    pub decay_s: f64,
    /// A cluster with fewer points is noise and dropped, in [1, 1000].
    pub min_points_per_circle: usize,
    /// A cluster within a known circle up to this distance is merged into it (m), >= 0.
    pub merge_tolerance_m: f64,
    /// At most this many detections kept in memory, >= max_circles.
    pub max_memory: usize,
}

impl Default for LayerSettings {
    fn default() -> Self {
        Self {
            d_max_m: 3.0,
            safety_radius_m: 0.2,
            max_circles: 64,
            decay_s: 2.0,
            min_points_per_circle: 1,
            merge_tolerance_m: 0.05,
            max_memory: 512,
        }
    }
}

impl LayerSettings {
    /// Checks every field; the error names it and the allowed range.
    pub fn validate(&self) -> Result<(), LayerError> {
        let bad = |field: &'static str, message: String| Err(LayerError::Invalid { field, message });
        if !(self.d_max_m.is_finite() && self.d_max_m > 0.0) {
            return bad("d_max_m", format!("must be finite and > 0 (got {})", self.d_max_m));
        }
        if !(self.safety_radius_m.is_finite() && self.safety_radius_m > 0.0) {
            return bad(
                "safety_radius_m",
                format!("must be finite and > 0 (got {})", self.safety_radius_m),
            );
        }
        if !(1..=10_000).contains(&self.max_circles) {
            return bad(
                "max_circles",
                format!("must be in [1, 10000] (got {})", self.max_circles),
            );
        }
        if !(self.decay_s.is_finite() && self.decay_s > 0.0) {
            return bad("decay_s", format!("must be finite and > 0 (got {})", self.decay_s));
        }
        if !(1..=1000).contains(&self.min_points_per_circle) {
            return bad(
                "min_points_per_circle",
                format!("must be in [1, 1000] (got {})", self.min_points_per_circle),
            );
        }
        if !(self.merge_tolerance_m.is_finite() && self.merge_tolerance_m >= 0.0) {
            return bad(
                "merge_tolerance_m",
                format!("must be finite and >= 0 (got {})", self.merge_tolerance_m),
            );
        }
        if self.max_memory < self.max_circles || self.max_memory > 1_000_000 {
            return bad(
                "max_memory",
                format!(
                    "must be in [max_circles = {}, 1000000] (got {})",
                    self.max_circles, self.max_memory
                ),
            );
        }
        Ok(())
    }
}

/// What the layer refused.
#[derive(Debug, Error, PartialEq)]
pub enum LayerError {
    /// A setting out of range.
    #[error("obstacle layer setting `{field}`: {message}")]
    Invalid {
        /// The field.
        field: &'static str,
        /// What is wrong, with the allowed range.
        message: String,
    },
    /// A scan in a frame with no known mounting pose: dropped.
    #[error("scan in unknown frame `{0}` (no mounting pose known): dropped")]
    UnknownFrame(String),
    /// A scan whose header fields are unusable: dropped.
    #[error("scan in `{frame}` dropped: {field} = {value} ({why})")]
    BadScan {
        /// The laser frame.
        frame: String,
        /// The LaserScan field.
        field: &'static str,
        /// Its value.
        value: f64,
        /// What is wrong.
        why: &'static str,
    },
    /// A robot pose, mount or stamp with a NaN or infinite value: not used.
    #[error("non-finite {what}: {value:?}")]
    NonFinite {
        /// What it was.
        what: &'static str,
        /// The values.
        value: Vec<f64>,
    },
    /// A known obstacle with a negative or non-finite radius or centre.
    #[error("known obstacle {index}: {message}")]
    BadKnown {
        /// Its index in the list given.
        index: usize,
        /// What is wrong.
        message: String,
    },
}

/// A laser scan as the layer reads it (the fields of sensor_msgs/LaserScan it needs).
#[derive(Debug, Clone, Copy)]
pub struct ScanView<'a> {
    /// Laser frame (header.frame_id).
    pub frame_id: &'a str,
    /// Receive or header time (s), on the clock given to [`ObstacleLayer::obstacles`].
    pub stamp_s: f64,
    /// First beam angle (rad).
    pub angle_min_rad: f64,
    /// Angle between beams (rad), non-zero (may be negative).
    pub angle_increment_rad: f64,
    /// Minimum valid range (m).
    pub range_min_m: f64,
    /// Maximum valid range (m).
    pub range_max_m: f64,
    /// Ranges (m).
    pub ranges_m: &'a [f32],
}

/// Counters of one processed scan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ScanStats {
    /// Beams in the scan.
    pub beams: usize,
    /// Beams with no obstacle: NaN, +-inf or outside [range_min, range_max].
    pub invalid: usize,
    /// Valid beams farther than d_max from the robot.
    pub beyond_d_max: usize,
    /// Points kept.
    pub kept: usize,
    /// Clusters (circles) made.
    pub circles: usize,
    /// Clusters merged into a known obstacle.
    pub merged: usize,
    /// Clusters with fewer than `min_points_per_circle` points.
    pub too_small: usize,
    /// Old detections of this laser replaced because this scan saw their place again.
    pub replaced: usize,
}

/// The obstacles to publish.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ObstacleSet {
    /// Known circles first (`known` of them), then scan circles nearest first.
    pub circles: Vec<Circle>,
    /// Per circle: a stable id (known: its index; scan: unique while the detection lives,
    /// from [`FIRST_SCAN_ID`] up).
    pub ids: Vec<u32>,
    /// Per circle: when a scan last produced it (known: when the list was set), on the clock of
    /// the stamps given.
    pub last_seen_s: Vec<f64>,
    /// How many leading entries are known obstacles.
    pub known: usize,
    /// True when `max_circles` dropped some scan circles.
    pub truncated: bool,
    /// Live scan circles before the bound.
    pub live: usize,
}

#[derive(Debug, Clone)]
struct Laser {
    frame_id: String,
    mount: Pose2D,
    // (angle_min, increment, n) bits -> cos/sin of each beam angle in the laser frame
    trig_key: (u64, u64, usize),
    trig: Vec<(f64, f64)>,
}

#[derive(Debug, Clone, Copy)]
struct Detection {
    circle: Circle,
    stamp_s: f64,
    laser: usize,
    id: u32,
}

/// Ids of scan circles start here (known obstacles use their index below it).
pub const FIRST_SCAN_ID: u32 = 1_000_000;

/// The obstacle layer: laser mounts, known obstacles, the memory of detections.
#[derive(Debug, Clone)]
pub struct ObstacleLayer {
    settings: LayerSettings,
    lasers: Vec<Laser>,
    known: Vec<Circle>,
    known_set_s: f64,
    memory: Vec<Detection>,
    scratch: Vec<(f64, f64)>,
    next_id: u32,
}

impl ObstacleLayer {
    /// A layer with validated settings and no laser yet.
    pub fn new(settings: LayerSettings) -> Result<Self, LayerError> {
        settings.validate()?;
        Ok(Self {
            settings,
            lasers: Vec::new(),
            known: Vec::new(),
            known_set_s: 0.0,
            memory: Vec::new(),
            scratch: Vec::with_capacity(2048),
            next_id: FIRST_SCAN_ID,
        })
    }

    /// The settings.
    pub fn settings(&self) -> &LayerSettings {
        &self.settings
    }

    /// Replaces the settings (a parameter set); on error the old ones stay.
    pub fn set_settings(&mut self, settings: LayerSettings) -> Result<(), LayerError> {
        settings.validate()?;
        self.settings = settings;
        Ok(())
    }

    /// Declares (or moves) the laser `frame_id` mounted at `mount` (`base_link -> laser`).
    pub fn set_mount(&mut self, frame_id: &str, mount: Pose2D) -> Result<(), LayerError> {
        if !mount.is_finite() {
            return Err(LayerError::NonFinite {
                what: "laser mount",
                value: vec![mount.x_m, mount.y_m, mount.yaw_rad],
            });
        }
        match self.lasers.iter_mut().find(|l| l.frame_id == frame_id) {
            Some(l) => l.mount = mount,
            None => self.lasers.push(Laser {
                frame_id: frame_id.to_string(),
                mount,
                trig_key: (0, 0, 0),
                trig: Vec::new(),
            }),
        }
        Ok(())
    }

    /// The mounting pose of a laser, when known.
    pub fn mount(&self, frame_id: &str) -> Option<Pose2D> {
        self.lasers.iter().find(|l| l.frame_id == frame_id).map(|l| l.mount)
    }

    /// Replaces the known obstacles `[x, y, radius]` (m); on error nothing changes.
    pub fn set_known(&mut self, known: &[[f64; 3]]) -> Result<(), LayerError> {
        for (index, c) in known.iter().enumerate() {
            if !c.iter().all(|v| v.is_finite()) || c[2] < 0.0 {
                return Err(LayerError::BadKnown {
                    index,
                    message: format!("must be finite with radius >= 0 (got {c:?})"),
                });
            }
        }
        self.known = known.iter().map(|c| Circle::new(c[0], c[1], c[2])).collect();
        Ok(())
    }

    /// As [`ObstacleLayer::set_known`], recording `now_s` as their `last_seen_s`.
    pub fn set_known_at(&mut self, known: &[[f64; 3]], now_s: f64) -> Result<(), LayerError> {
        self.set_known(known)?;
        self.known_set_s = now_s;
        Ok(())
    }

    /// The known obstacles.
    pub fn known(&self) -> &[Circle] {
        &self.known
    }

    /// Forgets every scan detection (the clear service); known obstacles stay.
    pub fn clear_scan_obstacles(&mut self) -> usize {
        let n = self.memory.len();
        self.memory.clear();
        n
    }

    /// Scan detections in memory (live or not yet pruned).
    pub fn memory_len(&self) -> usize {
        self.memory.len()
    }

    /// Processes one scan taken with the robot (`base_link`) at `robot` in the world frame.
    pub fn process_scan(&mut self, scan: &ScanView<'_>, robot: Pose2D) -> Result<ScanStats, LayerError> {
        if !robot.is_finite() {
            return Err(LayerError::NonFinite {
                what: "robot pose",
                value: vec![robot.x_m, robot.y_m, robot.yaw_rad],
            });
        }
        let bad = |field, value: f64, why| {
            Err(LayerError::BadScan {
                frame: scan.frame_id.to_string(),
                field,
                value,
                why,
            })
        };
        if !scan.stamp_s.is_finite() {
            return bad("header.stamp", scan.stamp_s, "not finite");
        }
        if !scan.angle_min_rad.is_finite() {
            return bad("angle_min", scan.angle_min_rad, "not finite");
        }
        if !(scan.angle_increment_rad.is_finite() && scan.angle_increment_rad != 0.0) {
            return bad(
                "angle_increment",
                scan.angle_increment_rad,
                "must be finite and non-zero",
            );
        }
        if !(scan.range_min_m.is_finite() && scan.range_min_m >= 0.0) {
            return bad("range_min", scan.range_min_m, "must be finite and >= 0");
        }
        if !(scan.range_max_m.is_finite() && scan.range_max_m >= scan.range_min_m) {
            return bad("range_max", scan.range_max_m, "must be finite and >= range_min");
        }
        let li = self
            .lasers
            .iter()
            .position(|l| l.frame_id == scan.frame_id)
            .ok_or_else(|| LayerError::UnknownFrame(scan.frame_id.to_string()))?;
        let s = self.settings;
        let r_safe = s.safety_radius_m;
        let laser = &mut self.lasers[li];
        let n = scan.ranges_m.len();
        let key = (scan.angle_min_rad.to_bits(), scan.angle_increment_rad.to_bits(), n);
        if laser.trig_key != key {
            laser.trig.clear();
            laser
                .trig
                .extend((0..n).map(|k| (scan.angle_min_rad + scan.angle_increment_rad * k as f64).sin_cos()));
            laser.trig_key = key;
        }
        let lw = robot.compose(&laser.mount);
        let (ls, lc) = lw.yaw_rad.sin_cos();
        let mut stats = ScanStats {
            beams: n,
            ..Default::default()
        };

        // 5 (first part): replace this laser's detections that the scan sees again.
        let before = self.memory.len();
        let trig = &laser.trig;
        self.memory.retain(|d| {
            if d.laser != li {
                return true;
            }
            !observed(scan, trig, &lw, d.circle, r_safe)
        });
        stats.replaced = before - self.memory.len();

        // 1-2: valid points in the world frame within d_max.
        let d2max = s.d_max_m * s.d_max_m;
        self.scratch.clear();
        for (r, (sa, ca)) in scan.ranges_m.iter().zip(trig.iter()) {
            let r = *r as f64;
            if !(r.is_finite() && r >= scan.range_min_m && r <= scan.range_max_m) {
                stats.invalid += 1;
                continue;
            }
            let (px, py) = (r * ca, r * sa);
            let wx = lw.x_m + lc * px - ls * py;
            let wy = lw.y_m + ls * px + lc * py;
            let (dx, dy) = (wx - robot.x_m, wy - robot.y_m);
            if dx * dx + dy * dy > d2max {
                stats.beyond_d_max += 1;
                continue;
            }
            self.scratch.push((wx, wy));
        }
        stats.kept = self.scratch.len();

        // 3-4: greedy cover in scan order, merge into known circles.
        let four_r2 = 4.0 * r_safe * r_safe;
        let mut start = 0;
        let pts = &self.scratch;
        let mut bb = [0.0f64; 4];
        let next_id = &mut self.next_id;
        let mut close = |from: usize, to: usize, bb: [f64; 4], memory: &mut Vec<Detection>, stats: &mut ScanStats| {
            if to - from < s.min_points_per_circle {
                stats.too_small += 1;
                return;
            }
            let c = Circle::new((bb[0] + bb[1]) / 2.0, (bb[2] + bb[3]) / 2.0, r_safe);
            if self_merged(&self.known, &pts[from..to], c, s.merge_tolerance_m) {
                stats.merged += 1;
                return;
            }
            stats.circles += 1;
            memory.push(Detection {
                circle: c,
                stamp_s: scan.stamp_s,
                laser: li,
                id: *next_id,
            });
            *next_id = if *next_id == u32::MAX {
                FIRST_SCAN_ID
            } else {
                *next_id + 1
            };
        };
        for (i, &(x, y)) in pts.iter().enumerate() {
            if i == start {
                bb = [x, x, y, y];
                continue;
            }
            let nb = [bb[0].min(x), bb[1].max(x), bb[2].min(y), bb[3].max(y)];
            let (w, h) = (nb[1] - nb[0], nb[3] - nb[2]);
            if w * w + h * h <= four_r2 {
                bb = nb;
            } else {
                close(start, i, bb, &mut self.memory, &mut stats);
                start = i;
                bb = [x, x, y, y];
            }
        }
        if start < pts.len() {
            close(start, pts.len(), bb, &mut self.memory, &mut stats);
        }
        if self.memory.len() > s.max_memory {
            // oldest first out
            self.memory.sort_by(|a, b| a.stamp_s.total_cmp(&b.stamp_s));
            let extra = self.memory.len() - s.max_memory;
            self.memory.drain(..extra);
        }
        Ok(stats)
    }

    /// The obstacles to publish at `now_s` with the robot at `robot`: prunes detections older
    /// than `decay_s` (or from the future by more than `decay_s`, e.g. a sim-time reset).
    pub fn obstacles(&mut self, now_s: f64, robot: Pose2D) -> ObstacleSet {
        let decay = self.settings.decay_s;
        self.memory.retain(|d| (now_s - d.stamp_s).abs() <= decay);
        let reach = self.settings.d_max_m + self.settings.safety_radius_m;
        let mut live: Vec<(f64, Detection)> = self
            .memory
            .iter()
            .map(|d| (d.circle.distance_to(robot.x_m, robot.y_m), *d))
            .filter(|(dist, _)| *dist <= reach)
            .collect();
        let n_live = live.len();
        let truncated = n_live > self.settings.max_circles;
        if truncated {
            live.select_nth_unstable_by(self.settings.max_circles - 1, |a, b| a.0.total_cmp(&b.0));
            live.truncate(self.settings.max_circles);
        }
        live.sort_by(|a, b| a.0.total_cmp(&b.0));
        let n = self.known.len() + live.len();
        let mut circles = Vec::with_capacity(n);
        let mut ids = Vec::with_capacity(n);
        let mut last_seen_s = Vec::with_capacity(n);
        circles.extend_from_slice(&self.known);
        ids.extend(0..self.known.len() as u32);
        last_seen_s.extend(std::iter::repeat_n(self.known_set_s, self.known.len()));
        for (_, d) in live {
            circles.push(d.circle);
            ids.push(d.id);
            last_seen_s.push(d.stamp_s);
        }
        ObstacleSet {
            circles,
            ids,
            last_seen_s,
            known: self.known.len(),
            truncated,
            live: n_live,
        }
    }
}

/// True when the scan re-observes the place of `c`: its centre's bearing is inside the field of
/// view, and the beam there reached `distance - R` or had no return (+inf) while `distance - R`
/// is within range_max. NaN, -inf and shorter beams (an occluder in front) keep it.
fn observed(scan: &ScanView<'_>, trig: &[(f64, f64)], laser_world: &Pose2D, c: Circle, r_safe: f64) -> bool {
    let n = trig.len();
    if n == 0 {
        return false;
    }
    let (s, co) = laser_world.yaw_rad.sin_cos();
    let (dx, dy) = (c.x_m - laser_world.x_m, c.y_m - laser_world.y_m);
    let (lx, ly) = (co * dx + s * dy, -s * dx + co * dy);
    let dist = lx.hypot(ly);
    let bearing = ly.atan2(lx);
    // beam index of that bearing, allowing for a fov given in any 2 pi window
    let two_pi = 2.0 * std::f64::consts::PI;
    let rel = (bearing - scan.angle_min_rad) / scan.angle_increment_rad;
    let period = two_pi / scan.angle_increment_rad.abs();
    let rel = rel.rem_euclid(period);
    let k = rel.round();
    if k < 0.0 || k as usize >= n {
        return false;
    }
    let near = (dist - r_safe).max(0.0);
    if near > scan.range_max_m {
        return false;
    }
    let r = scan.ranges_m[k as usize] as f64;
    if r == f64::INFINITY {
        return true;
    }
    r.is_finite() && r >= near
}

fn self_merged(known: &[Circle], pts: &[(f64, f64)], c: Circle, tol: f64) -> bool {
    known.iter().any(|k| {
        let reach = k.radius_m + tol;
        // cheap reject: the cluster's circle does not even touch the known one
        c.distance_to(k.x_m, k.y_m) <= reach + c.radius_m
            && pts
                .iter()
                .all(|&(x, y)| (x - k.x_m) * (x - k.x_m) + (y - k.y_m) * (y - k.y_m) <= reach * reach)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn layer() -> ObstacleLayer {
        let mut l = ObstacleLayer::new(LayerSettings::default()).expect("valid");
        l.set_mount("front", Pose2D::new(0.0, 0.0, 0.0)).expect("finite");
        l
    }

    fn scan<'a>(ranges: &'a [f32], stamp_s: f64) -> ScanView<'a> {
        ScanView {
            frame_id: "front",
            stamp_s,
            angle_min_rad: -PI / 2.0,
            angle_increment_rad: PI / (ranges.len() - 1) as f64,
            range_min_m: 0.05,
            range_max_m: 10.0,
            ranges_m: ranges,
        }
    }

    /// Ranges of a wall x = d seen from the origin over -90..90 degrees.
    fn wall(d: f64, n: usize) -> Vec<f32> {
        (0..n)
            .map(|k| {
                let a = -PI / 2.0 + PI * k as f64 / (n - 1) as f64;
                if a.cos() > 1e-6 {
                    (d / a.cos()) as f32
                } else {
                    f32::INFINITY
                }
            })
            .collect()
    }

    #[test]
    fn a_wall_is_few_circles_that_cover_it() {
        let mut l = layer();
        let r = wall(1.0, 1080);
        let st = l.process_scan(&scan(&r, 0.0), Pose2D::default()).expect("ok");
        let set = l.obstacles(0.0, Pose2D::default());
        // the wall within d_max = 3: y in [-2.83, 2.83], 5.66 m; circles every ~2R = 0.4 m
        assert!(st.kept > 500, "{st:?}");
        assert!(
            set.circles.len() <= 20 && set.circles.len() >= 14,
            "{}",
            set.circles.len()
        );
        // every beam's point is within R of a centre (the guarantee) ...
        for (k, rk) in r.iter().enumerate() {
            let a = -PI / 2.0 + PI * k as f64 / 1079.0;
            let (x, y) = (*rk as f64 * a.cos(), *rk as f64 * a.sin());
            if rk.is_finite() && x.hypot(y) <= 3.0 {
                assert!(
                    set.circles.iter().any(|c| c.distance_to(x, y) <= 0.2 + 1e-9),
                    "beam {k}"
                );
            }
        }
        // ... and the continuous wall within R + half the largest gap between beams (< 0.02 m here)
        for y in (-280..=280).map(|i| i as f64 / 100.0) {
            assert!(
                set.circles.iter().any(|c| c.distance_to(1.0, y) <= 0.2 + 0.01),
                "y = {y}"
            );
        }
    }

    #[test]
    fn rep117_values_are_not_obstacles() {
        let mut l = layer();
        let r = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 0.01, 11.0, 1.0, f32::NAN];
        let st = l.process_scan(&scan(&r, 0.0), Pose2D::default()).expect("ok");
        assert_eq!(st.invalid, 6);
        assert_eq!(st.kept, 1);
        assert_eq!(l.obstacles(0.0, Pose2D::default()).circles.len(), 1);
    }

    #[test]
    fn points_beyond_d_max_are_ignored() {
        let mut l = layer();
        let st = l
            .process_scan(&scan(&wall(3.5, 181), 0.0), Pose2D::default())
            .expect("ok");
        assert_eq!(st.kept, 0);
        assert_eq!(st.beyond_d_max + st.invalid, 181);
    }

    #[test]
    fn robot_pose_and_mount_place_points_in_the_world() {
        let mut l = layer();
        l.set_mount("front", Pose2D::new(0.5, 0.0, PI / 2.0)).expect("finite");
        // one beam straight ahead of a laser that looks left of a robot at (1, 2) facing -y
        let r = [1.0f32];
        let sv = ScanView {
            angle_min_rad: 0.0,
            angle_increment_rad: 0.01,
            ..scan(&r, 0.0)
        };
        let robot = Pose2D::new(1.0, 2.0, -PI / 2.0);
        l.process_scan(&sv, robot).expect("ok");
        let set = l.obstacles(0.0, robot);
        // laser at (1, 1.5) facing +x (yaw 0): the point is at (2, 1.5)
        assert_eq!(set.circles.len(), 1);
        assert!(set.circles[0].distance_to(2.0, 1.5) < 1e-9, "{:?}", set.circles[0]);
    }

    #[test]
    fn unknown_frame_and_bad_header_are_rejected() {
        let mut l = layer();
        let r = [1.0f32; 4];
        let mut sv = scan(&r, 0.0);
        sv.frame_id = "mystery";
        assert_eq!(
            l.process_scan(&sv, Pose2D::default()),
            Err(LayerError::UnknownFrame("mystery".into()))
        );
        let mut sv = scan(&r, 0.0);
        sv.angle_increment_rad = f64::NAN;
        let e = l.process_scan(&sv, Pose2D::default()).expect_err("bad");
        assert!(e.to_string().contains("angle_increment"), "{e}");
        assert!(l.process_scan(&scan(&r, 0.0), Pose2D::new(f64::NAN, 0.0, 0.0)).is_err());
        assert_eq!(l.memory_len(), 0);
    }

    #[test]
    fn known_obstacles_merge_and_stay() {
        let mut l = layer();
        l.set_known(&[[2.0, 0.0, 1.0]]).expect("valid");
        // the known circle's surface seen from the origin: ray-cast it
        let n = 361;
        let r: Vec<f32> = (0..n)
            .map(|k| {
                let a = -PI / 2.0 + PI * k as f64 / (n - 1) as f64;
                // ray-circle from the origin
                let b = -2.0 * a.cos();
                let c = 4.0 - 1.0;
                let disc = b * b - c;
                if disc >= 0.0 && b < 0.0 {
                    (-b - disc.sqrt()) as f32
                } else {
                    f32::INFINITY
                }
            })
            .collect();
        let st = l.process_scan(&scan(&r, 0.0), Pose2D::default()).expect("ok");
        assert!(st.merged > 0 && st.circles == 0, "{st:?}");
        let set = l.obstacles(0.0, Pose2D::default());
        assert_eq!(set.known, 1);
        assert_eq!(set.circles, vec![Circle::new(2.0, 0.0, 1.0)]);
        assert!(l.set_known(&[[0.0, 0.0, -1.0]]).is_err());
        assert_eq!(l.known().len(), 1, "bad list refused, old kept");
    }

    #[test]
    fn detections_decay_and_clear() {
        let mut l = layer();
        l.process_scan(&scan(&wall(1.0, 361), 10.0), Pose2D::default())
            .expect("ok");
        assert!(!l.obstacles(11.9, Pose2D::default()).circles.is_empty());
        assert!(l.obstacles(12.1, Pose2D::default()).circles.is_empty(), "decayed");
        l.process_scan(&scan(&wall(1.0, 361), 20.0), Pose2D::default())
            .expect("ok");
        assert!(l.clear_scan_obstacles() > 0);
        assert!(l.obstacles(20.0, Pose2D::default()).circles.is_empty());
    }

    #[test]
    fn a_re_observed_place_is_replaced_not_duplicated() {
        let mut l = layer();
        let r = wall(1.0, 361);
        l.process_scan(&scan(&r, 0.0), Pose2D::default()).expect("ok");
        let n1 = l.obstacles(0.0, Pose2D::default()).circles.len();
        let st = l.process_scan(&scan(&r, 0.1), Pose2D::default()).expect("ok");
        assert_eq!(st.replaced, n1);
        assert_eq!(l.obstacles(0.1, Pose2D::default()).circles.len(), n1);
        // the wall vanishes (no return): its circles are cleared at once, not after decay
        let empty = vec![f32::INFINITY; 361];
        l.process_scan(&scan(&empty, 0.2), Pose2D::default()).expect("ok");
        assert!(l.obstacles(0.2, Pose2D::default()).circles.is_empty());
    }

    #[test]
    fn out_of_view_detections_are_kept_until_decay() {
        let mut l = layer();
        l.process_scan(&scan(&wall(1.0, 361), 0.0), Pose2D::default())
            .expect("ok");
        let n1 = l.obstacles(0.0, Pose2D::default()).circles.len();
        // the robot turned around: the wall is behind the 180-degree laser now
        let turned = Pose2D::new(0.0, 0.0, PI);
        let empty = vec![f32::INFINITY; 361];
        l.process_scan(&scan(&empty, 0.5), turned).expect("ok");
        assert_eq!(l.obstacles(0.5, turned).circles.len(), n1);
        assert!(l.obstacles(2.1, turned).circles.is_empty());
    }

    #[test]
    fn the_bound_keeps_the_nearest() {
        let mut l = ObstacleLayer::new(LayerSettings {
            max_circles: 3,
            ..Default::default()
        })
        .expect("valid");
        l.set_mount("front", Pose2D::default()).expect("finite");
        l.process_scan(&scan(&wall(1.0, 1080), 0.0), Pose2D::default())
            .expect("ok");
        let set = l.obstacles(0.0, Pose2D::default());
        assert!(set.truncated && set.live > 3);
        assert_eq!(set.circles.len(), 3);
        assert!(
            set.circles.iter().all(|c| c.distance_to(0.0, 0.0) < 1.25),
            "{:?}",
            set.circles
        );
    }

    #[test]
    fn settings_name_the_bad_field() {
        let e = LayerSettings {
            max_memory: 1,
            ..Default::default()
        }
        .validate()
        .expect_err("bad");
        assert!(e.to_string().contains("max_memory"), "{e}");
        let mut l = layer();
        assert!(l
            .set_settings(LayerSettings {
                d_max_m: -1.0,
                ..Default::default()
            })
            .is_err());
        assert_eq!(l.settings().d_max_m, 3.0);
    }
}
