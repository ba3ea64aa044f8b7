//! Mecanum kinematics (no ROS): body twist <-> the four wheel speeds, and direction-preserving
//! wheel-speed saturation.
//!
//! # Conventions
//!
//! Body frame: x forward, y left, z up (REP-103). Wheels in this order, seen from above:
//!
//! ```text
//!        front (+x)
//!   [0] FL  ///  \\\  FR [1]
//!            |    |
//!   [2] RL  \\\  ///  RR [3]
//!        rear
//! ```
//!
//! Each wheel's centre is at (±lx, ±ly) from the base centre. Positive wheel speed (rad/s) is the
//! rotation that drives that wheel's contact point towards +x (forward). The rollers of FL and
//! RR are at +45° and those of FR and RL at -45° ("X" seen from above, the usual layout); the
//! roller touching the ground is the mirror image of the visible top one, so the axis of FL's
//! contact roller runs along [1, -1] (FR, RL: [1, 1]; RR: [1, -1]), and each wheel constrains
//! only the hub velocity along that axis. [`crate::general_model`] derives these closed forms
//! from the general per-wheel model (the paper's Eqs. 1-9 with Table 1).
//!
//! With `k = lx + ly` and wheel radius `r`:
//!
//! ```text
//! inverse:  w_fl = (vx - vy - k wz) / r      forward:  vx = r/4   ( w_fl + w_fr + w_rl + w_rr)
//!           w_fr = (vx + vy + k wz) / r                vy = r/4   (-w_fl + w_fr + w_rl - w_rr)
//!           w_rl = (vx + vy - k wz) / r                wz = r/(4k)(-w_fl + w_fr - w_rl + w_rr)
//!           w_rr = (vx - vy + k wz) / r
//! ```
//!
//! This is the paper's Eq. 12 (inverse) with the sign that makes `forward(inverse(v)) == v`; the
//! printed Eq. 13 is the negative of that inverse's left inverse (their product is -I).

use thiserror::Error;

/// A planar body twist: velocities in the base frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyTwist {
    /// Forward velocity (m/s).
    pub vx_m_s: f64,
    /// Leftward velocity (m/s).
    pub vy_m_s: f64,
    /// Yaw rate (rad/s), counter-clockwise positive.
    pub wz_rad_s: f64,
}

/// The four wheel speeds (rad/s) in the order FL, FR, RL, RR.
pub type WheelSpeeds = [f64; 4];

/// A geometry that cannot describe a mecanum base.
#[derive(Debug, Error, PartialEq)]
pub enum GeometryError {
    /// A length that must be positive and finite is not.
    #[error("{field} must be finite and > 0 (got {value})")]
    NonPositive {
        /// The field's name.
        field: &'static str,
        /// The value given.
        value: f64,
    },
}

/// Geometry of a mecanum base.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MecanumGeometry {
    /// Wheel radius `r` (m).
    pub wheel_radius_m: f64,
    /// Half wheel-base `lx`: distance from the centre to the wheel axles along x (m).
    pub half_wheelbase_m: f64,
    /// Half track `ly`: distance from the centre to the wheel planes along y (m).
    pub half_track_m: f64,
}

impl MecanumGeometry {
    /// The robot of the paper (Bernardo et al. 2023): r = 0.1 m, lx = 0.3 m, ly = 0.2 m; the
    /// default of every node and example.
    pub const PAPER: MecanumGeometry = MecanumGeometry {
        wheel_radius_m: 0.1,
        half_wheelbase_m: 0.3,
        half_track_m: 0.2,
    };

    /// Makes a geometry, checking every length is finite and positive.
    pub fn new(wheel_radius_m: f64, half_wheelbase_m: f64, half_track_m: f64) -> Result<Self, GeometryError> {
        let g = Self {
            wheel_radius_m,
            half_wheelbase_m,
            half_track_m,
        };
        g.validate()?;
        Ok(g)
    }

    /// Checks every length is finite and positive.
    pub fn validate(&self) -> Result<(), GeometryError> {
        for (field, value) in [
            ("wheel_radius_m", self.wheel_radius_m),
            ("half_wheelbase_m", self.half_wheelbase_m),
            ("half_track_m", self.half_track_m),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(GeometryError::NonPositive { field, value });
            }
        }
        Ok(())
    }

    /// `lx + ly` (m), the lever arm of the yaw rate.
    pub fn lever_m(&self) -> f64 {
        self.half_wheelbase_m + self.half_track_m
    }

    /// Inverse kinematics: wheel speeds (rad/s) that realise a body twist.
    pub fn inverse(&self, v: BodyTwist) -> WheelSpeeds {
        let k = self.lever_m();
        let r = self.wheel_radius_m;
        [
            (v.vx_m_s - v.vy_m_s - k * v.wz_rad_s) / r,
            (v.vx_m_s + v.vy_m_s + k * v.wz_rad_s) / r,
            (v.vx_m_s + v.vy_m_s - k * v.wz_rad_s) / r,
            (v.vx_m_s - v.vy_m_s + k * v.wz_rad_s) / r,
        ]
    }

    /// Forward kinematics: the body twist produced by four wheel speeds (rad/s). Its null space
    /// is `[1, 1, -1, -1]` (front wheels forward, rear wheels backward, equally): wheels spinning
    /// that way fight each other and the base stays still. `inverse` never produces it.
    pub fn forward(&self, w: &WheelSpeeds) -> BodyTwist {
        let k = self.lever_m();
        let r = self.wheel_radius_m;
        BodyTwist {
            vx_m_s: r / 4.0 * (w[0] + w[1] + w[2] + w[3]),
            vy_m_s: r / 4.0 * (-w[0] + w[1] + w[2] - w[3]),
            wz_rad_s: r / (4.0 * k) * (-w[0] + w[1] - w[2] + w[3]),
        }
    }

    /// The wheel speeds a base told only the twist of `w` runs: `inverse(forward(w))`, i.e. `w`
    /// without its null-space part (`[1, 1, -1, -1]`, wheels fighting each other). A twist
    /// interface (`cmd_vel`) cannot carry that part, so these, not `w`, are what the wheels get.
    pub fn twist_wheels(&self, w: &WheelSpeeds) -> WheelSpeeds {
        self.inverse(self.forward(w))
    }

    /// The 3x4 forward matrix `J` with `[vx, vy, wz] = J w`, row-major.
    pub fn forward_matrix(&self) -> [[f64; 4]; 3] {
        let k = self.lever_m();
        let a = self.wheel_radius_m / 4.0;
        let b = self.wheel_radius_m / (4.0 * k);
        [[a, a, a, a], [-a, a, a, -a], [-b, b, -b, b]]
    }
}

/// Scales all four wheel speeds by one factor so that none exceeds `max_abs_rad_s`, which keeps
/// the direction of motion (a per-wheel clamp would bend it). Returns the speeds and the factor
/// applied (1 when nothing was saturated). A non-finite or non-positive limit gives zero speeds.
pub fn saturate_uniform(w: WheelSpeeds, max_abs_rad_s: f64) -> (WheelSpeeds, f64) {
    if !(max_abs_rad_s.is_finite() && max_abs_rad_s > 0.0) {
        return ([0.0; 4], 0.0);
    }
    saturate_uniform_box(w, -max_abs_rad_s, max_abs_rad_s)
}

/// As [`saturate_uniform`] for a box `[min_rad_s, max_rad_s]` that contains zero (the NMPC's
/// `u_min`/`u_max` need not be symmetric): the largest factor in [0, 1] that brings every wheel
/// inside (in (0, 1] when `min < 0 < max`; a wheel on the wrong side of a zero bound gives 0).
/// A box without zero, a NaN bound or a non-finite wheel gives zero speeds and factor 0.
pub fn saturate_uniform_box(w: WheelSpeeds, min_rad_s: f64, max_rad_s: f64) -> (WheelSpeeds, f64) {
    if !(min_rad_s <= 0.0 && max_rad_s >= 0.0) || w.iter().any(|x| !x.is_finite()) {
        return ([0.0; 4], 0.0);
    }
    let s = w.iter().fold(1.0_f64, |s, &x| {
        if x > max_rad_s {
            s.min(max_rad_s / x)
        } else if x < min_rad_s {
            s.min(min_rad_s / x)
        } else {
            s
        }
    });
    if s >= 1.0 {
        return (w, 1.0);
    }
    (w.map(|x| x * s), s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twist_wheels_drop_the_null_space_part_and_keep_the_twist() {
        let g = MecanumGeometry::PAPER;
        let w = [1.31, 4.0, 4.0, 1.35];
        let t = g.twist_wheels(&w);
        let (a, b) = (g.forward(&w), g.forward(&t));
        assert!((a.vx_m_s - b.vx_m_s).abs() < 1e-12 && (a.vy_m_s - b.vy_m_s).abs() < 1e-12);
        assert!((a.wz_rad_s - b.wz_rad_s).abs() < 1e-12);
        // [1, 1, -1, -1] . t == 0, and the box w was in no longer holds t.
        assert!((t[0] + t[1] - t[2] - t[3]).abs() < 1e-12);
        assert!(t.iter().any(|x| x.abs() > 4.0), "{t:?}");
    }

    #[test]
    fn saturate_uniform_box_scales_into_an_asymmetric_box() {
        let (w, s) = saturate_uniform_box([6.0, -1.0, 2.0, -3.0], -2.0, 4.0);
        // 6 -> 4 needs 2/3, -3 -> -2 needs 2/3 as well; the smaller factor wins.
        assert!((s - 2.0 / 3.0).abs() < 1e-12);
        assert!(w.iter().all(|x| (-2.0 - 1e-12..=4.0 + 1e-12).contains(x)), "{w:?}");
        assert_eq!(
            saturate_uniform_box([1.0, -1.0, 0.5, 0.0], -2.0, 4.0),
            ([1.0, -1.0, 0.5, 0.0], 1.0)
        );
        assert_eq!(saturate_uniform_box([1.0; 4], 0.5, 4.0).1, 0.0, "a box without zero");
        assert_eq!(saturate_uniform_box([f64::NAN; 4], -1.0, 1.0).1, 0.0);
    }

    #[test]
    fn round_trip_on_paper_geometry() {
        let g = MecanumGeometry::PAPER;
        let v = BodyTwist {
            vx_m_s: 0.3,
            vy_m_s: -0.2,
            wz_rad_s: 0.7,
        };
        let back = g.forward(&g.inverse(v));
        assert!((back.vx_m_s - v.vx_m_s).abs() < 1e-12);
        assert!((back.vy_m_s - v.vy_m_s).abs() < 1e-12);
        assert!((back.wz_rad_s - v.wz_rad_s).abs() < 1e-12);
    }

    #[test]
    fn saturation_keeps_direction() {
        let (w, s) = saturate_uniform([8.0, -2.0, 4.0, 1.0], 4.0);
        assert_eq!(s, 0.5);
        assert_eq!(w, [4.0, -1.0, 2.0, 0.5]);
    }
}
