//! The obstacle layer core (no ROS): laser scans -> obstacle circles of the safety radius R, as in
//! the paper's section 3.1, plus clustering, a bound, merging of known obstacles, decay and clear.
//!
//! # Where a scan is placed
//!
//! The layer assumes no mount and no robot geometry: every scan comes with a [`ScanPlacement`],
//! the laser's pose (`header.frame_id`) and the robot base's pose in the global frame **at the
//! scan's stamp**, which the caller looks up (the node: TF `global_frame -> header.frame_id` and
//! `global_frame -> robot_base_frame` at `header.stamp`). A scan the caller cannot place is not
//! given to the layer at all. Any number of lasers (up to `max_lasers`), each with its own
//! bookkeeping keyed by its frame.
//!
//! # Pipeline of one scan
//!
//! 0. **Refused scans** change nothing and return a typed [`LayerError`]: a non-finite placement
//!    or stamp, an unusable header field (named), more than `max_beams` beams, beams spanning more
//!    than one turn, one laser more than `max_lasers`, or a scan older than the newest processed
//!    scan of its laser by more than `reorder_tolerance_s` ([`LayerError::LateScan`]).
//! 1. Beam `k < ranges.len()` is at angle `angle_min + k * angle_increment` in the laser frame
//!    (any beam count, either sign of increment, any field of view up to a full turn; `angle_max`
//!    is not needed, as for laser_geometry). It is a **return** (a point of an obstacle) when
//!    [`is_return`]: finite and `range_min <= r < range_max` (REP-117: `r >= range_max` and `+inf`
//!    are no return, `r < range_min` and `-inf` too close, NaN invalid; none of those is an
//!    obstacle). Intensities are not used.
//! 2. The point is brought to the global frame with the laser's pose and kept when it is within
//!    `d_max_m` of the robot base's origin.
//! 3. **Clustering (greedy cover along the scan order)**: consecutive kept points join the current
//!    cluster while the axis-aligned bounding box of the cluster has half-diagonal `<= R`; the
//!    cluster's circle is centred at the box centre with radius `R`.
//!    **Guarantee**: every kept point lies within `R` of its cluster's centre (any point of a box
//!    is within its half-diagonal of the box centre), up to floating-point rounding (1e-9 m).
//!    A straight wall gives one circle per `2R / sqrt(1 + (slope)^2)`-ish of its length
//!    (`2R` along an axis, `sqrt(2) R` at 45 degrees) instead of one per beam.
//! 4. **Merging known obstacles**: a cluster whose every point is inside a known circle (within
//!    `merge_tolerance_m`) is dropped: the known circle already covers it.
//! 5. **Memory**: detections of the same laser, stamped no later than this scan, that the scan
//!    re-observes (their centre's bearing is within half a beam of a beam, across the wrap of a
//!    full turn, and that beam is a return reaching `distance - R` or a no-return) are replaced by
//!    the new ones; the others are kept until they are `decay_s` old **by their stamps** (so a
//!    rotation does not instantly forget what left the field of view, and a late scan neither
//!    replaces newer detections nor lives longer than its stamp allows). A late scan's own
//!    detections stand until the next scan of that laser re-observes their place. Memory is
//!    capped at `max_memory` detections (oldest stamp evicted).
//!
//! # Publishing
//!
//! [`ObstacleLayer::obstacles`] returns the known circles (always, not counted in the bound)
//! followed by the live scan circles within `d_max_m + R` of the robot, nearest first, at most
//! `max_circles` of them; `truncated` says when the bound dropped some.

use crate::geometry::{Circle, Pose2D};
use std::f64::consts::TAU;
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
    /// A detection whose scan stamp is this much older than now is forgotten (s), > 0.
    pub decay_s: f64,
    /// A cluster with fewer points is noise and dropped, in [1, 1000].
    pub min_points_per_circle: usize,
    /// A cluster within a known circle up to this distance is merged into it (m), >= 0.
    pub merge_tolerance_m: f64,
    /// At most this many detections kept in memory, >= max_circles.
    pub max_memory: usize,
    /// A scan stamped more than this before the newest processed scan of its laser is dropped
    /// (s), in [0, 3600]; within it a scan that arrives late or out of order is used by its stamp.
    pub reorder_tolerance_s: f64,
    /// A scan with more beams is refused before anything is allocated for it, in [1, 1000000].
    pub max_beams: usize,
    /// At most this many lasers (frames) are tracked; a scan from one more is refused, in [1, 1024].
    pub max_lasers: usize,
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
            reorder_tolerance_s: 0.5,
            max_beams: 20_000,
            max_lasers: 16,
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
        if !(0.0..=3600.0).contains(&self.reorder_tolerance_s) {
            return bad(
                "reorder_tolerance_s",
                format!("must be in [0, 3600] (got {})", self.reorder_tolerance_s),
            );
        }
        if !(1..=1_000_000).contains(&self.max_beams) {
            return bad("max_beams", format!("must be in [1, 1000000] (got {})", self.max_beams));
        }
        if !(1..=1024).contains(&self.max_lasers) {
            return bad("max_lasers", format!("must be in [1, 1024] (got {})", self.max_lasers));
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
    /// A scan with more beams than the `max_beams` setting: dropped.
    #[error("scan in `{frame}` dropped: {beams} beams, more than max_beams = {max_beams}")]
    TooManyBeams {
        /// The laser frame.
        frame: String,
        /// Beams in the scan.
        beams: usize,
        /// The setting.
        max_beams: usize,
    },
    /// A scan from one laser more than the `max_lasers` setting: dropped.
    #[error("scan in `{frame}` dropped: {max_lasers} lasers are tracked already (max_lasers)")]
    TooManyLasers {
        /// The laser frame.
        frame: String,
        /// The setting.
        max_lasers: usize,
    },
    /// A scan stamped more than `reorder_tolerance_s` before the newest processed scan of its
    /// laser: dropped.
    #[error(
        "scan in `{frame}` dropped: stamped {stamp_s} s, {} s before the newest processed one \
         ({newest_s} s), more than reorder_tolerance_s = {tolerance_s}", newest_s - stamp_s
    )]
    LateScan {
        /// The laser frame.
        frame: String,
        /// The scan's stamp (s).
        stamp_s: f64,
        /// The newest processed stamp of that laser (s).
        newest_s: f64,
        /// The setting (s).
        tolerance_s: f64,
    },
    /// A placement pose or stamp with a NaN or infinite value: not used.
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

/// A laser scan as the layer reads it (the fields of sensor_msgs/LaserScan it needs; `angle_max`,
/// `time_increment`, `scan_time` and `intensities` are not used).
#[derive(Debug, Clone, Copy)]
pub struct ScanView<'a> {
    /// Laser frame (`header.frame_id`): the key of the laser's bookkeeping.
    pub frame_id: &'a str,
    /// `header.stamp` (s), on the clock of the `now_s` given to [`ObstacleLayer::obstacles`].
    pub stamp_s: f64,
    /// First beam angle (rad).
    pub angle_min_rad: f64,
    /// Angle between beams (rad), non-zero (negative: clockwise beams).
    pub angle_increment_rad: f64,
    /// Minimum valid range (m).
    pub range_min_m: f64,
    /// Maximum range (m): a range at or beyond it is no return.
    pub range_max_m: f64,
    /// Ranges (m).
    pub ranges_m: &'a [f32],
}

/// Where a scan was taken: poses in the global frame at the scan's stamp, given by the caller.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ScanPlacement {
    /// The laser frame (`header.frame_id`) in the global frame (TF `global_frame ->
    /// header.frame_id` at `header.stamp`).
    pub sensor: Pose2D,
    /// The robot base in the global frame (TF `global_frame -> robot_base_frame` at
    /// `header.stamp`): `d_max_m` is measured from its origin.
    pub base: Pose2D,
}

/// REP-117: true when the range `r` (m) is a return, a point on an obstacle: finite and
/// `range_min <= r < range_max`. `+inf` and `r >= range_max` are no return, `-inf` and
/// `r < range_min` too close, NaN invalid.
pub fn is_return(range_m: f64, range_min_m: f64, range_max_m: f64) -> bool {
    range_m >= range_min_m && range_m < range_max_m
}

/// REP-117: true when the range `r` (m) says "no return up to range_max": `+inf` or a finite
/// `r >= range_max`.
pub fn is_no_return(range_m: f64, range_max_m: f64) -> bool {
    range_m >= range_max_m
}

/// Counters of one processed scan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ScanStats {
    /// Beams in the scan.
    pub beams: usize,
    /// Beams that are not a return: NaN, +-inf or outside [range_min, range_max).
    pub invalid: usize,
    /// Returns farther than d_max from the robot.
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
    /// Per circle: the stamp of the scan that last produced it (known: when the list was set).
    pub last_seen_s: Vec<f64>,
    /// How many leading entries are known obstacles.
    pub known: usize,
    /// True when `max_circles` dropped some scan circles.
    pub truncated: bool,
    /// Live scan circles before the bound.
    pub live: usize,
}

/// The bookkeeping of one laser (one frame).
#[derive(Debug, Clone)]
struct Laser {
    frame_id: String,
    /// The newest stamp processed (s); `None` after a clock reset.
    newest_s: Option<f64>,
    // (angle_min, increment, n) bits -> sin/cos of each beam angle in the laser frame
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

/// The obstacle layer: the lasers seen so far, known obstacles, the memory of detections.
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

    /// Replaces the settings (a parameter set); on error the old ones stay. Lasers tracked
    /// already stay tracked when `max_lasers` is lowered below their number.
    pub fn set_settings(&mut self, settings: LayerSettings) -> Result<(), LayerError> {
        settings.validate()?;
        self.settings = settings;
        Ok(())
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

    /// Forgets every scan detection (the clear service); known obstacles and the lasers' newest
    /// stamps stay.
    pub fn clear_scan_obstacles(&mut self) -> usize {
        let n = self.memory.len();
        self.memory.clear();
        n
    }

    /// Scan detections in memory (live or not yet pruned).
    pub fn memory_len(&self) -> usize {
        self.memory.len()
    }

    /// The frames of the lasers tracked, in the order first seen.
    pub fn laser_frames(&self) -> impl Iterator<Item = &str> {
        self.lasers.iter().map(|l| l.frame_id.as_str())
    }

    /// The newest stamp processed for the laser `frame_id` (s), when it has one.
    pub fn newest_stamp_s(&self, frame_id: &str) -> Option<f64> {
        self.lasers
            .iter()
            .find(|l| l.frame_id == frame_id)
            .and_then(|l| l.newest_s)
    }

    /// Processes one scan taken with the laser and the robot base `at` the given poses in the
    /// global frame (at the scan's stamp). On error nothing changes.
    pub fn process_scan(&mut self, scan: &ScanView<'_>, at: ScanPlacement) -> Result<ScanStats, LayerError> {
        for (what, p) in [("sensor pose", at.sensor), ("base pose", at.base)] {
            if !p.is_finite() {
                return Err(LayerError::NonFinite {
                    what,
                    value: vec![p.x_m, p.y_m, p.yaw_rad],
                });
            }
        }
        let li = self.check_scan(scan)?;
        let s = self.settings;
        let r_safe = s.safety_radius_m;
        let li = match li {
            Some(li) => li,
            None => {
                self.lasers.push(Laser {
                    frame_id: scan.frame_id.to_string(),
                    newest_s: None,
                    trig_key: (0, 0, 0),
                    trig: Vec::new(),
                });
                self.lasers.len() - 1
            }
        };
        let laser = &mut self.lasers[li];
        laser.newest_s = Some(laser.newest_s.map_or(scan.stamp_s, |t| t.max(scan.stamp_s)));
        let n = scan.ranges_m.len();
        let key = (scan.angle_min_rad.to_bits(), scan.angle_increment_rad.to_bits(), n);
        if laser.trig_key != key {
            laser.trig.clear();
            laser
                .trig
                .extend((0..n).map(|k| (scan.angle_min_rad + scan.angle_increment_rad * k as f64).sin_cos()));
            laser.trig_key = key;
        }
        let lw = at.sensor;
        let robot = at.base;
        let (ls, lc) = lw.yaw_rad.sin_cos();
        let mut stats = ScanStats {
            beams: n,
            ..Default::default()
        };

        // 5 (first part): replace this laser's detections, not newer than the scan, that it sees again.
        let before = self.memory.len();
        self.memory.retain(|d| {
            if d.laser != li || d.stamp_s > scan.stamp_s {
                return true;
            }
            !observed(scan, &lw, d.circle, r_safe)
        });
        stats.replaced = before - self.memory.len();

        // 1-2: returns in the global frame within d_max of the base.
        let d2max = s.d_max_m * s.d_max_m;
        self.scratch.clear();
        for (r, (sa, ca)) in scan.ranges_m.iter().zip(laser.trig.iter()) {
            let r = *r as f64;
            if !is_return(r, scan.range_min_m, scan.range_max_m) {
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

    /// Checks a scan's stamp and header against the settings and its laser's newest stamp;
    /// returns its laser's index, `None` for a laser not seen yet (and room for it).
    fn check_scan(&self, scan: &ScanView<'_>) -> Result<Option<usize>, LayerError> {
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
        if !(scan.range_max_m.is_finite() && scan.range_max_m > scan.range_min_m) {
            return bad("range_max", scan.range_max_m, "must be finite and > range_min");
        }
        let n = scan.ranges_m.len();
        if n > self.settings.max_beams {
            return Err(LayerError::TooManyBeams {
                frame: scan.frame_id.to_string(),
                beams: n,
                max_beams: self.settings.max_beams,
            });
        }
        // one beam of overlap is allowed: a full turn given with its first angle repeated last
        let span = n.saturating_sub(1) as f64 * scan.angle_increment_rad.abs();
        if span > TAU + scan.angle_increment_rad.abs() {
            return bad(
                "angle_increment",
                scan.angle_increment_rad,
                "the beams span more than one turn",
            );
        }
        match self.lasers.iter().position(|l| l.frame_id == scan.frame_id) {
            Some(li) => {
                let tolerance_s = self.settings.reorder_tolerance_s;
                match self.lasers[li].newest_s {
                    Some(newest_s) if scan.stamp_s < newest_s - tolerance_s => Err(LayerError::LateScan {
                        frame: scan.frame_id.to_string(),
                        stamp_s: scan.stamp_s,
                        newest_s,
                        tolerance_s,
                    }),
                    _ => Ok(Some(li)),
                }
            }
            None if self.lasers.len() >= self.settings.max_lasers => Err(LayerError::TooManyLasers {
                frame: scan.frame_id.to_string(),
                max_lasers: self.settings.max_lasers,
            }),
            None => Ok(None),
        }
    }

    /// The obstacles to publish at `now_s` with the robot at `robot`: prunes detections whose
    /// stamp is more than `decay_s` before `now_s` (or after it, e.g. a sim-time reset). A laser
    /// whose newest stamp is more than `decay_s` after `now_s` starts over (the clock went back),
    /// so its next scans are not refused as late.
    pub fn obstacles(&mut self, now_s: f64, robot: Pose2D) -> ObstacleSet {
        let decay = self.settings.decay_s;
        self.memory.retain(|d| (now_s - d.stamp_s).abs() <= decay);
        for l in &mut self.lasers {
            if l.newest_s.is_some_and(|t| t - now_s > decay) {
                l.newest_s = None;
            }
        }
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

/// The beam whose angle is within half a beam of `bearing_rad` (laser frame), across the wrap of a
/// full turn; `None` outside the field of view.
fn beam_index(bearing_rad: f64, angle_min_rad: f64, angle_increment_rad: f64, n: usize) -> Option<usize> {
    if n == 0 {
        return None;
    }
    // beams per turn, and the bearing's position in beams from the first one, in [0, period)
    let period = TAU / angle_increment_rad.abs();
    let rel = ((bearing_rad - angle_min_rad) / angle_increment_rad).rem_euclid(period);
    let k = rel.round();
    if k < n as f64 {
        Some(k as usize)
    } else if rel - period >= -0.5 {
        // less than half a beam before the first beam
        Some(0)
    } else {
        None
    }
}

/// True when the scan, taken by the laser at `laser_world`, re-observes the place of `c`: the
/// beam at its centre's bearing is a return reaching `distance - R` or a no-return, while
/// `distance - R` is short of range_max. NaN, too-close and shorter returns (an occluder in front)
/// keep it.
fn observed(scan: &ScanView<'_>, laser_world: &Pose2D, c: Circle, r_safe: f64) -> bool {
    let (s, co) = laser_world.yaw_rad.sin_cos();
    let (dx, dy) = (c.x_m - laser_world.x_m, c.y_m - laser_world.y_m);
    let (lx, ly) = (co * dx + s * dy, -s * dx + co * dy);
    let Some(k) = beam_index(
        ly.atan2(lx),
        scan.angle_min_rad,
        scan.angle_increment_rad,
        scan.ranges_m.len(),
    ) else {
        return false;
    };
    let near = (lx.hypot(ly) - r_safe).max(0.0);
    if near >= scan.range_max_m {
        return false;
    }
    let r = scan.ranges_m[k] as f64;
    is_no_return(r, scan.range_max_m) || (is_return(r, scan.range_min_m, scan.range_max_m) && r >= near)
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
        ObstacleLayer::new(LayerSettings::default()).expect("valid")
    }

    /// Laser and base both at `p`.
    fn at(p: Pose2D) -> ScanPlacement {
        ScanPlacement { sensor: p, base: p }
    }

    fn origin() -> ScanPlacement {
        at(Pose2D::default())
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

    /// `sv` with other ranges and stamp.
    fn again<'a>(sv: ScanView<'a>, ranges: &'a [f32], stamp_s: f64) -> ScanView<'a> {
        ScanView {
            ranges_m: ranges,
            stamp_s,
            ..sv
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
        let st = l.process_scan(&scan(&r, 0.0), origin()).expect("ok");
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
        // NaN, +inf, -inf, below range_min, beyond range_max, exactly range_max: no obstacle
        let r = [
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            0.01,
            11.0,
            10.0,
            1.0,
            f32::NAN,
        ];
        let st = l.process_scan(&scan(&r, 0.0), origin()).expect("ok");
        assert_eq!(st.invalid, 7);
        assert_eq!(st.kept, 1);
        assert_eq!(l.obstacles(0.0, Pose2D::default()).circles.len(), 1);
    }

    #[test]
    fn the_range_bounds_are_half_open() {
        assert!(is_return(0.05, 0.05, 3.0), "range_min is a return");
        assert!(!is_return(0.049, 0.05, 3.0));
        assert!(is_return(2.999, 0.05, 3.0));
        assert!(!is_return(3.0, 0.05, 3.0), "range_max is no return (REP-117)");
        assert!(is_no_return(3.0, 3.0) && is_no_return(f64::INFINITY, 3.0));
        for v in [f64::NAN, f64::NEG_INFINITY] {
            assert!(!is_return(v, 0.05, 3.0) && !is_no_return(v, 3.0));
        }
        // a laser whose range_max lies within d_max: a range_max reading adds nothing and clears
        // the place, as +inf does
        let mut l = layer();
        let mut sv = scan(&[2.0; 181], 0.0);
        sv.range_max_m = 2.5;
        l.process_scan(&sv, origin()).expect("ok");
        assert!(!l.obstacles(0.0, Pose2D::default()).circles.is_empty());
        let maxed = [2.5f32; 181];
        let st = l.process_scan(&again(sv, &maxed, 0.1), origin()).expect("ok");
        assert_eq!((st.kept, st.invalid), (0, 181));
        assert!(st.replaced > 0);
        assert!(l.obstacles(0.1, Pose2D::default()).circles.is_empty());
    }

    #[test]
    fn points_beyond_d_max_are_ignored() {
        let mut l = layer();
        let st = l.process_scan(&scan(&wall(3.5, 181), 0.0), origin()).expect("ok");
        assert_eq!(st.kept, 0);
        assert_eq!(st.beyond_d_max + st.invalid, 181);
    }

    #[test]
    fn the_sensor_pose_places_points_and_d_max_is_from_the_base() {
        let mut l = layer();
        // a robot at (1, 2) facing -y, its laser 0.5 m ahead looking to the robot's left: the laser
        // is at (1, 1.5) facing +x, and its beam straight ahead at 1 m hits (2, 1.5)
        let base = Pose2D::new(1.0, 2.0, -PI / 2.0);
        let sensor = base.compose(&Pose2D::new(0.5, 0.0, PI / 2.0));
        let r = [1.0f32];
        let sv = ScanView {
            angle_min_rad: 0.0,
            angle_increment_rad: 0.01,
            ..scan(&r, 0.0)
        };
        l.process_scan(&sv, ScanPlacement { sensor, base }).expect("ok");
        let set = l.obstacles(0.0, base);
        assert_eq!(set.circles.len(), 1);
        assert!(set.circles[0].distance_to(2.0, 1.5) < 1e-9, "{:?}", set.circles[0]);
        // a laser 2 m ahead of the base: a point 2.5 m ahead of it is 4.5 m from the base, beyond
        // d_max = 3, though within 3 m of the laser
        let mut l = layer();
        let r = [2.5f32];
        let sv = ScanView {
            angle_min_rad: 0.0,
            angle_increment_rad: 0.01,
            ..scan(&r, 0.0)
        };
        let st = l
            .process_scan(
                &sv,
                ScanPlacement {
                    sensor: Pose2D::new(2.0, 0.0, 0.0),
                    base: Pose2D::default(),
                },
            )
            .expect("ok");
        assert_eq!((st.kept, st.beyond_d_max), (0, 1));
    }

    #[test]
    fn negative_increments_place_beams_clockwise() {
        let mut l = layer();
        // three beams from +90 degrees clockwise to -90: left, ahead, right; only the last returns
        let r = [f32::INFINITY, f32::INFINITY, 1.5];
        let sv = ScanView {
            angle_min_rad: PI / 2.0,
            angle_increment_rad: -PI / 2.0,
            ..scan(&r, 0.0)
        };
        l.process_scan(&sv, origin()).expect("ok");
        let set = l.obstacles(0.0, Pose2D::default());
        assert_eq!(set.circles.len(), 1);
        assert!(set.circles[0].distance_to(0.0, -1.5) < 1e-9, "{:?}", set.circles[0]);
        // the next scan sees the place free: the detection is replaced
        let free = [f32::INFINITY; 3];
        let st = l.process_scan(&again(sv, &free, 0.1), origin()).expect("ok");
        assert_eq!(st.replaced, 1);
    }

    #[test]
    fn beam_index_covers_a_full_turn_and_its_wrap() {
        let deg = |d: f64| d.to_radians();
        // 360 beams of 1 degree from -180: beam k at -180 + k degrees
        assert_eq!(beam_index(deg(-180.0), deg(-180.0), deg(1.0), 360), Some(0));
        assert_eq!(beam_index(deg(0.3), deg(-180.0), deg(1.0), 360), Some(180));
        assert_eq!(beam_index(deg(179.3), deg(-180.0), deg(1.0), 360), Some(359));
        // between the last beam (179) and the first (-180 = 180): the nearer one
        assert_eq!(beam_index(deg(179.6), deg(-180.0), deg(1.0), 360), Some(0));
        assert_eq!(beam_index(deg(540.0), deg(-180.0), deg(1.0), 360), Some(0));
        // clockwise: beam k at 90 - k degrees
        assert_eq!(beam_index(deg(-89.8), deg(90.0), deg(-1.0), 181), Some(180));
        assert_eq!(beam_index(deg(90.4), deg(90.0), deg(-1.0), 181), Some(0));
        assert_eq!(beam_index(deg(-90.6), deg(90.0), deg(-1.0), 181), None);
        // a 180-degree scan does not see behind; half a beam either side of it is still its own
        assert_eq!(beam_index(deg(180.0), deg(-90.0), deg(1.0), 181), None);
        assert_eq!(beam_index(deg(-90.4), deg(-90.0), deg(1.0), 181), Some(0));
        assert_eq!(beam_index(deg(90.4), deg(-90.0), deg(1.0), 181), Some(180));
        assert_eq!(beam_index(0.0, 0.0, 1.0, 0), None);
    }

    #[test]
    fn a_full_turn_re_observes_across_its_wrap() {
        let mut l = layer();
        let inc = 1f64.to_radians();
        // 360 beams from -180 degrees; only the first beam (straight behind) returns, at 1 m
        let mut r = vec![f32::INFINITY; 360];
        r[0] = 1.0;
        let sv = ScanView {
            angle_min_rad: -PI,
            angle_increment_rad: inc,
            ..scan(&r, 0.0)
        };
        l.process_scan(&sv, origin()).expect("ok");
        assert_eq!(l.obstacles(0.0, Pose2D::default()).circles.len(), 1);
        // the next turn starts 0.4 degrees later: the detection at 180 degrees is 0.6 degrees past
        // the last beam and 0.4 before the first; the free first beam clears it
        let free = vec![f32::INFINITY; 360];
        let st = l
            .process_scan(
                &again(
                    ScanView {
                        angle_min_rad: -PI + 0.4 * inc,
                        ..sv
                    },
                    &free,
                    0.1,
                ),
                origin(),
            )
            .expect("ok");
        assert_eq!(st.replaced, 1);
        assert!(l.obstacles(0.1, Pose2D::default()).circles.is_empty());
    }

    #[test]
    fn bad_scans_and_placements_are_rejected_and_change_nothing() {
        let mut l = layer();
        let r = [1.0f32; 4];
        let mut sv = scan(&r, 0.0);
        sv.angle_increment_rad = f64::NAN;
        let e = l.process_scan(&sv, origin()).expect_err("bad");
        assert!(e.to_string().contains("angle_increment"), "{e}");
        let mut sv = scan(&r, 0.0);
        sv.range_max_m = sv.range_min_m;
        let e = l.process_scan(&sv, origin()).expect_err("bad");
        assert!(e.to_string().contains("range_max"), "{e}");
        assert!(l.process_scan(&scan(&r, f64::INFINITY), origin()).is_err());
        let nan = Pose2D::new(f64::NAN, 0.0, 0.0);
        for placement in [
            ScanPlacement {
                sensor: nan,
                base: Pose2D::default(),
            },
            ScanPlacement {
                sensor: Pose2D::default(),
                base: nan,
            },
        ] {
            assert!(matches!(
                l.process_scan(&scan(&r, 0.0), placement),
                Err(LayerError::NonFinite { .. })
            ));
        }
        // 400 beams of 1 degree overlap themselves
        let many = [1.0f32; 400];
        let sv = ScanView {
            angle_increment_rad: 1f64.to_radians(),
            ..scan(&many, 0.0)
        };
        let e = l.process_scan(&sv, origin()).expect_err("more than a turn");
        assert!(e.to_string().contains("more than one turn"), "{e}");
        // a full turn with its first angle repeated last is fine
        let turn = [1.0f32; 361];
        let sv = ScanView {
            angle_increment_rad: 1f64.to_radians(),
            ..scan(&turn, 0.0)
        };
        assert!(l.process_scan(&sv, origin()).is_ok());
        l.clear_scan_obstacles();
        assert_eq!(l.laser_frames().count(), 1, "only the accepted scan made a laser");
    }

    #[test]
    fn a_peer_cannot_make_it_allocate_beyond_the_limits() {
        let mut l = ObstacleLayer::new(LayerSettings {
            max_beams: 100,
            max_lasers: 2,
            ..Default::default()
        })
        .expect("valid");
        let big = vec![1.0f32; 101];
        let e = l.process_scan(&scan(&big, 0.0), origin()).expect_err("too many");
        assert_eq!(
            e,
            LayerError::TooManyBeams {
                frame: "front".into(),
                beams: 101,
                max_beams: 100
            }
        );
        assert!(e.to_string().contains("max_beams = 100"), "{e}");
        assert_eq!(l.laser_frames().count(), 0);
        let ok = vec![1.0f32; 100];
        for frame in ["a", "b"] {
            let sv = ScanView {
                frame_id: frame,
                ..scan(&ok, 0.0)
            };
            l.process_scan(&sv, origin()).expect("room");
        }
        let n = l.memory_len();
        let sv = ScanView {
            frame_id: "c",
            ..scan(&ok, 0.0)
        };
        let e = l.process_scan(&sv, origin()).expect_err("third laser");
        assert!(e.to_string().contains("max_lasers"), "{e}");
        assert_eq!(l.memory_len(), n);
        assert_eq!(l.laser_frames().collect::<Vec<_>>(), ["a", "b"]);
        let sv = ScanView {
            frame_id: "a",
            ..scan(&ok, 0.1)
        };
        assert!(l.process_scan(&sv, origin()).is_ok(), "known lasers go on");
    }

    #[test]
    fn each_laser_keeps_its_own_memory() {
        let mut l = layer();
        let r = wall(1.0, 361);
        l.process_scan(&scan(&r, 0.0), origin()).expect("ok");
        let n = l.obstacles(0.0, Pose2D::default()).circles.len();
        // a second laser at the same place sees nothing there: it does not clear the first's
        let empty = vec![f32::INFINITY; 361];
        let sv = ScanView {
            frame_id: "other",
            ..scan(&empty, 0.1)
        };
        let st = l.process_scan(&sv, origin()).expect("ok");
        assert_eq!(st.replaced, 0);
        assert_eq!(l.obstacles(0.1, Pose2D::default()).circles.len(), n);
        assert_eq!(l.newest_stamp_s("front"), Some(0.0));
        assert_eq!(l.newest_stamp_s("other"), Some(0.1));
        assert_eq!(l.newest_stamp_s("nobody"), None);
    }

    #[test]
    fn late_scans_are_used_by_their_stamp_or_dropped() {
        let mut l = layer();
        let r = wall(1.0, 361);
        let empty = vec![f32::INFINITY; 361];
        l.process_scan(&scan(&r, 10.0), origin()).expect("ok");
        let n = l.obstacles(10.0, Pose2D::default()).circles.len();
        // an older scan (within reorder_tolerance_s = 0.5) that saw the place free does not
        // replace the newer detections
        let st = l
            .process_scan(&scan(&empty, 9.7), origin())
            .expect("within the tolerance");
        assert_eq!(st.replaced, 0);
        assert_eq!(l.obstacles(10.0, Pose2D::default()).circles.len(), n);
        assert_eq!(l.newest_stamp_s("front"), Some(10.0));
        // one older than the tolerance is dropped with its reason, and changes nothing
        let e = l.process_scan(&scan(&r, 9.4), origin()).expect_err("late");
        assert!(
            matches!(e, LayerError::LateScan { stamp_s, newest_s, tolerance_s, .. }
                if stamp_s == 9.4 && newest_s == 10.0 && tolerance_s == 0.5),
            "{e:?}"
        );
        assert!(e.to_string().contains("reorder_tolerance_s"), "{e}");
        assert_eq!(l.memory_len(), n);
        // a late scan's detections decay by its stamp, not by when it came
        let near_wall = wall(0.5, 361);
        l.process_scan(&scan(&near_wall, 9.6), origin()).expect("ok");
        let set = l.obstacles(11.5, Pose2D::default());
        assert!(set.last_seen_s.contains(&9.6) && set.last_seen_s.contains(&10.0));
        let set = l.obstacles(11.7, Pose2D::default());
        assert!(!set.last_seen_s.contains(&9.6), "9.6 + decay 2 < 11.7");
        assert_eq!(set.circles.len(), n);
        // the next newer scan re-observes every place, late detections included
        l.process_scan(&scan(&near_wall, 9.65), origin()).expect("ok");
        let st = l.process_scan(&scan(&empty, 10.1), origin()).expect("ok");
        assert!(st.replaced > n);
        assert!(l.obstacles(10.1, Pose2D::default()).circles.is_empty());
    }

    #[test]
    fn a_clock_reset_starts_a_laser_over() {
        let mut l = layer();
        let r = wall(1.0, 361);
        l.process_scan(&scan(&r, 100.0), origin()).expect("ok");
        assert!(l.process_scan(&scan(&r, 1.0), origin()).is_err(), "late");
        // the clock went back to 1 s: old detections go, and the laser starts over
        assert!(l.obstacles(1.0, Pose2D::default()).circles.is_empty());
        assert_eq!(l.newest_stamp_s("front"), None);
        l.process_scan(&scan(&r, 1.05), origin()).expect("starts over");
        assert!(!l.obstacles(1.05, Pose2D::default()).circles.is_empty());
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
        let st = l.process_scan(&scan(&r, 0.0), origin()).expect("ok");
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
        l.process_scan(&scan(&wall(1.0, 361), 10.0), origin()).expect("ok");
        assert!(!l.obstacles(11.9, Pose2D::default()).circles.is_empty());
        assert!(l.obstacles(12.1, Pose2D::default()).circles.is_empty(), "decayed");
        l.process_scan(&scan(&wall(1.0, 361), 20.0), origin()).expect("ok");
        assert!(l.clear_scan_obstacles() > 0);
        assert!(l.obstacles(20.0, Pose2D::default()).circles.is_empty());
    }

    #[test]
    fn a_re_observed_place_is_replaced_not_duplicated() {
        let mut l = layer();
        let r = wall(1.0, 361);
        l.process_scan(&scan(&r, 0.0), origin()).expect("ok");
        let n1 = l.obstacles(0.0, Pose2D::default()).circles.len();
        let st = l.process_scan(&scan(&r, 0.1), origin()).expect("ok");
        assert_eq!(st.replaced, n1);
        assert_eq!(l.obstacles(0.1, Pose2D::default()).circles.len(), n1);
        // the wall vanishes (no return): its circles are cleared at once, not after decay
        let empty = vec![f32::INFINITY; 361];
        l.process_scan(&scan(&empty, 0.2), origin()).expect("ok");
        assert!(l.obstacles(0.2, Pose2D::default()).circles.is_empty());
    }

    #[test]
    fn out_of_view_detections_are_kept_until_decay() {
        let mut l = layer();
        l.process_scan(&scan(&wall(1.0, 361), 0.0), origin()).expect("ok");
        let n1 = l.obstacles(0.0, Pose2D::default()).circles.len();
        // the robot turned around: the wall is behind the 180-degree laser now
        let turned = Pose2D::new(0.0, 0.0, PI);
        let empty = vec![f32::INFINITY; 361];
        l.process_scan(&scan(&empty, 0.5), at(turned)).expect("ok");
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
        l.process_scan(&scan(&wall(1.0, 1080), 0.0), origin()).expect("ok");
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
        for (settings, field) in [
            (
                LayerSettings {
                    max_memory: 1,
                    ..Default::default()
                },
                "max_memory",
            ),
            (
                LayerSettings {
                    reorder_tolerance_s: -0.1,
                    ..Default::default()
                },
                "reorder_tolerance_s",
            ),
            (
                LayerSettings {
                    max_beams: 0,
                    ..Default::default()
                },
                "max_beams",
            ),
            (
                LayerSettings {
                    max_lasers: 0,
                    ..Default::default()
                },
                "max_lasers",
            ),
        ] {
            let e = settings.validate().expect_err("bad");
            assert!(e.to_string().contains(field), "{e}");
        }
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
