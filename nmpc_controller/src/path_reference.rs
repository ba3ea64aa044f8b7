//! A reference path (e.g. the global route) as a time-parameterised reference for
//! [`crate::Nmpc::step_tracking`]: from the robot's progress `s0` along the path, stage k's
//! reference pose is the path pose at arc length `s_k`, `s_{k+1} = s_k + v(s_k) dt`, with `v`
//! the fastest speed the wheel limits allow along the path there (yaw interpolated along the
//! path), and stage k's reference input is the wheel command that drives the prediction model
//! from `r_k` to `r_{k+1}` in one step. The reference is thus dynamically consistent: tracking it
//! exactly costs nothing, so the NMPC follows the path at the wheel limit and deviates (slows,
//! swerves) only where an obstacle constraint or the end of the path demands it. At the end the
//! reference stops on the last pose (the goal) with zero input.
//!
//! Speed limit: the base twist (vx, vy, wz) (body frame) needs wheel speeds up to
//! `(|vx| + |vy| + (lx + ly) |wz|) / r`; moving at speed `v` along a path direction `psi` with
//! heading `theta` turning at `dtheta/ds` gives `v <= f r u / (|cos(psi - theta)| +
//! |sin(psi - theta)| + (lx + ly) |dtheta/ds|)`, `u = min(-u_min, u_max)`, `f` the speed fraction.

use crate::model::wrap_angle;
use crate::settings::NmpcSettings;
use mecanum_base::kinematics::BodyTwist;
use mecanum_base::MecanumGeometry;
use thiserror::Error;

/// Why a path cannot be used as a reference.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PathReferenceError {
    /// No pose at all.
    #[error("the reference path is empty")]
    Empty,
    /// A pose has a NaN or infinite coordinate.
    #[error("reference path pose {index} is not finite: {pose:?}")]
    NotFinite {
        /// Index of the pose.
        index: usize,
        /// The pose.
        pose: [f64; 3],
    },
    /// The speed fraction is outside (0, 1].
    #[error("speed fraction {0}: allowed finite, in (0, 1]")]
    SpeedFraction(f64),
}

/// A polyline of poses [x (m), y (m), yaw (rad)] with arc lengths; yaw is made continuous along it.
#[derive(Debug, Clone, PartialEq)]
pub struct PathReference {
    poses: Vec<[f64; 3]>,
    /// Arc length at each pose (m), from 0.
    s: Vec<f64>,
}

/// The reference of one horizon: N + 1 states r_0..r_N, N inputs v_0..v_{N-1} and the arc
/// length of each state (m).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct HorizonReference {
    /// r_0..r_N.
    pub states: Vec<[f64; 3]>,
    /// v_0..v_{N-1} (rad/s).
    pub inputs: Vec<[f64; 4]>,
    /// Arc length of each r_k (m).
    pub arc_m: Vec<f64>,
}

impl PathReference {
    /// The path through `poses` (consecutive duplicates of a position are merged; the last
    /// pose's yaw is kept). Errors on an empty path or a non-finite pose.
    pub fn new(poses: &[[f64; 3]]) -> Result<Self, PathReferenceError> {
        if let Some(index) = poses.iter().position(|p| !p.iter().all(|v| v.is_finite())) {
            return Err(PathReferenceError::NotFinite {
                index,
                pose: poses[index],
            });
        }
        let mut out: Vec<[f64; 3]> = Vec::with_capacity(poses.len());
        let mut s = Vec::with_capacity(poses.len());
        for p in poses {
            match out.last_mut() {
                None => {
                    out.push(*p);
                    s.push(0.0);
                }
                Some(last) => {
                    let d = (p[0] - last[0]).hypot(p[1] - last[1]);
                    let yaw = last[2] + wrap_angle(p[2] - last[2]);
                    if d < 1e-9 {
                        last[2] = yaw;
                    } else {
                        let prev_s = *s.last().unwrap_or(&0.0);
                        out.push([p[0], p[1], yaw]);
                        s.push(prev_s + d);
                    }
                }
            }
        }
        if out.is_empty() {
            return Err(PathReferenceError::Empty);
        }
        Ok(Self { poses: out, s })
    }

    /// Poses along `waypoints` with the yaw interpolated linearly in arc length from `yaw_start`
    /// to `yaw_end` the short way (as the route planner's paths).
    pub fn from_waypoints(waypoints: &[[f64; 2]], yaw_start: f64, yaw_end: f64) -> Result<Self, PathReferenceError> {
        let mut along = vec![0.0];
        for w in waypoints.windows(2) {
            let last = *along.last().unwrap_or(&0.0);
            along.push(last + (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]));
        }
        let total = *along.last().unwrap_or(&0.0);
        let dyaw = wrap_angle(yaw_end - yaw_start);
        let poses: Vec<[f64; 3]> = waypoints
            .iter()
            .zip(&along)
            .map(|(p, s)| {
                let f = if total > 0.0 { s / total } else { 1.0 };
                [p[0], p[1], yaw_start + dyaw * f]
            })
            .collect();
        Self::new(&poses)
    }

    /// Length of the path (m).
    pub fn length_m(&self) -> f64 {
        *self.s.last().unwrap_or(&0.0)
    }

    /// The last pose (the goal of the path).
    pub fn end(&self) -> [f64; 3] {
        self.poses[self.poses.len() - 1]
    }

    /// Index of the segment holding arc length `s` (the last segment for `s` at or past the end).
    fn segment(&self, s: f64) -> usize {
        let n = self.poses.len();
        if n < 2 {
            return 0;
        }
        // s is increasing: the last i with s[i] <= s, at most n - 2.
        self.s.partition_point(|&v| v <= s).saturating_sub(1).min(n - 2)
    }

    /// The pose at arc length `s` (clamped to the path), yaw interpolated.
    pub fn pose_at(&self, s: f64) -> [f64; 3] {
        if self.poses.len() == 1 || s <= 0.0 {
            return self.poses[0];
        }
        if s >= self.length_m() {
            return self.end();
        }
        let i = self.segment(s);
        let (a, b) = (self.poses[i], self.poses[i + 1]);
        let f = (s - self.s[i]) / (self.s[i + 1] - self.s[i]);
        [
            a[0] + f * (b[0] - a[0]),
            a[1] + f * (b[1] - a[1]),
            a[2] + f * (b[2] - a[2]),
        ]
    }

    /// Arc length of the point of the path nearest to `p` among arc lengths in
    /// `[from_s, from_s + window_m]` (progress never goes back).
    pub fn project(&self, p: [f64; 2], from_s: f64, window_m: f64) -> f64 {
        let from_s = from_s.clamp(0.0, self.length_m());
        if self.poses.len() < 2 {
            return 0.0;
        }
        let to_s = (from_s + window_m.max(0.0)).min(self.length_m());
        let (mut best_s, mut best_d) = (from_s, f64::INFINITY);
        for i in self.segment(from_s)..self.poses.len() - 1 {
            if self.s[i] > to_s {
                break;
            }
            let (a, b) = (self.poses[i], self.poses[i + 1]);
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let len = self.s[i + 1] - self.s[i];
            let t = (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (len * len)).clamp(0.0, 1.0);
            let s = (self.s[i] + t * len).clamp(from_s, to_s);
            let q = self.pose_at(s);
            let d = (q[0] - p[0]).hypot(q[1] - p[1]);
            if d < best_d {
                (best_s, best_d) = (s, d);
            }
        }
        best_s
    }

    /// The fastest speed (m/s) the wheel limits allow along the segment holding `s`.
    fn speed_limit(&self, s: f64, wheel_limit_rad_s: f64, geometry: &MecanumGeometry) -> f64 {
        if self.poses.len() < 2 {
            return 0.0;
        }
        let i = self.segment(s);
        let (a, b) = (self.poses[i], self.poses[i + 1]);
        let len = self.s[i + 1] - self.s[i];
        let psi = (b[1] - a[1]).atan2(b[0] - a[0]);
        let theta = self.pose_at(s)[2];
        let turn = (b[2] - a[2]).abs() / len;
        let k = geometry.half_wheelbase_m + geometry.half_track_m;
        let per_speed = (psi - theta).cos().abs() + (psi - theta).sin().abs() + k * turn;
        geometry.wheel_radius_m * wheel_limit_rad_s / per_speed
    }

    /// The reference of one horizon from arc length `s0`: see the module docs. `speed_fraction`
    /// in (0, 1] scales the wheel-limited speed.
    pub fn horizon(
        &self,
        s0: f64,
        settings: &NmpcSettings,
        geometry: &MecanumGeometry,
        speed_fraction: f64,
        out: &mut HorizonReference,
    ) -> Result<(), PathReferenceError> {
        if !(speed_fraction.is_finite() && speed_fraction > 0.0 && speed_fraction <= 1.0) {
            return Err(PathReferenceError::SpeedFraction(speed_fraction));
        }
        let n = settings.horizon;
        let dt = settings.dt_s;
        let limit = (-settings.u_min_rad_s).min(settings.u_max_rad_s) * speed_fraction;
        let total = self.length_m();
        out.states.clear();
        out.inputs.clear();
        out.arc_m.clear();
        let mut s = s0.clamp(0.0, total);
        out.states.push(self.pose_at(s));
        out.arc_m.push(s);
        for _ in 0..n {
            // The slower of the speed limits where the step starts and where it would end.
            let v0 = self.speed_limit(s, limit, geometry);
            let v = v0.min(self.speed_limit((s + v0 * dt).min(total), limit, geometry));
            s = (s + v * dt).min(total);
            out.states.push(self.pose_at(s));
            out.arc_m.push(s);
        }
        for k in 0..n {
            let (a, b) = (out.states[k], out.states[k + 1]);
            // The body twist of the Euler step a -> b (the model's rotation at a's yaw).
            let (sn, cs) = a[2].sin_cos();
            let (wx, wy) = ((b[0] - a[0]) / dt, (b[1] - a[1]) / dt);
            let twist = BodyTwist {
                vx_m_s: cs * wx + sn * wy,
                vy_m_s: -sn * wx + cs * wy,
                wz_rad_s: (b[2] - a[2]) / dt,
            };
            let u = geometry.inverse(twist);
            out.inputs
                .push(u.map(|w| w.clamp(settings.u_min_rad_s, settings.u_max_rad_s)));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::plant_step;

    fn geometry() -> MecanumGeometry {
        MecanumGeometry::new(0.1, 0.3, 0.2).expect("geometry")
    }

    #[test]
    fn rejects_empty_and_non_finite_paths() {
        assert_eq!(PathReference::new(&[]), Err(PathReferenceError::Empty));
        assert!(matches!(
            PathReference::new(&[[0.0, 0.0, 0.0], [f64::NAN, 1.0, 0.0]]),
            Err(PathReferenceError::NotFinite { index: 1, .. })
        ));
    }

    #[test]
    fn straight_path_runs_at_the_wheel_limit_and_stops_at_the_end() {
        let p = PathReference::from_waypoints(&[[0.0, 0.0], [2.0, 0.0]], 0.0, 0.0).expect("path");
        let s = NmpcSettings::default();
        let g = geometry();
        let mut h = HorizonReference::default();
        p.horizon(0.0, &s, &g, 1.0, &mut h).expect("horizon");
        assert_eq!(h.states.len(), s.horizon + 1);
        assert_eq!(h.inputs.len(), s.horizon);
        // 0.4 m/s along body x: every wheel at 4 rad/s, 8 cm per 0.2 s step.
        assert!((h.states[1][0] - 0.08).abs() < 1e-12, "{:?}", h.states[1]);
        assert!(h.inputs[0].iter().all(|w| (w - 4.0).abs() < 1e-9), "{:?}", h.inputs[0]);
        // Near the end the reference stops on the last pose with zero input.
        p.horizon(1.9, &s, &g, 1.0, &mut h).expect("horizon");
        assert_eq!(h.states[s.horizon], [2.0, 0.0, 0.0]);
        assert!(h.inputs[s.horizon - 1].iter().all(|w| w.abs() < 1e-12));
    }

    #[test]
    fn the_reference_inputs_drive_the_model_through_the_reference_states() {
        // An L-shaped path turning the heading by 90 degrees: diagonal body motion and rotation
        // lower the speed, and the inputs still reproduce the states under the Euler model.
        let p = PathReference::from_waypoints(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], 0.0, 1.5).expect("path");
        let s = NmpcSettings::default();
        let g = geometry();
        let mut h = HorizonReference::default();
        p.horizon(0.3, &s, &g, 1.0, &mut h).expect("horizon");
        for k in 0..s.horizon {
            let next = plant_step(&g, s.integrator, s.dt_s, &h.states[k], &h.inputs[k]);
            for i in 0..3 {
                assert!(
                    (next[i] - h.states[k + 1][i]).abs() < 1e-9,
                    "k {k}: {next:?} vs {:?}",
                    h.states[k + 1]
                );
            }
            let peak = h.inputs[k].iter().fold(0.0f64, |m, w| m.max(w.abs()));
            assert!(peak <= 4.0 + 1e-9, "k {k}: {:?}", h.inputs[k]);
        }
        // Along the first leg some wheel runs close to the limit (the bound holds at the step's
        // start; the heading turns within it).
        let peak0 = h.inputs[0].iter().fold(0.0f64, |m, w| m.max(w.abs()));
        assert!(peak0 > 3.9, "{:?}", h.inputs[0]);
    }

    #[test]
    fn projection_never_goes_back_and_stays_in_the_window() {
        // A U-turn: the point near the start of the path is also near its end.
        let p =
            PathReference::from_waypoints(&[[0.0, 0.0], [2.0, 0.0], [2.0, 0.2], [0.0, 0.2]], 0.0, 0.0).expect("path");
        assert!((p.project([0.5, 0.05], 0.0, 1.0) - 0.5).abs() < 1e-12);
        // From progress 2.5 m (on the way back) the same point projects onto the return leg.
        let s = p.project([0.5, 0.15], 2.5, 10.0);
        assert!((s - (2.2 + 1.5)).abs() < 1e-12, "{s}");
        // Never behind the given progress.
        assert!(p.project([0.0, 0.0], 1.0, 0.5) >= 1.0);
    }
}
