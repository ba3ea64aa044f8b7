//! The general per-wheel kinematic model of an omni-directional base (the paper's Eqs. 1-9, in
//! the Campion/Siegwart form for Swedish wheels) and its mecanum specialisation (Table 1), which
//! reproduces the closed forms of [`crate::kinematics`].
//!
//! # The model
//!
//! Wheel `i` is described, in the body frame (x forward, y left), by
//! - `l_i` (`arm_m`): distance from the base centre to the wheel's contact point,
//! - `alpha_i` (`alpha_rad`): polar angle of that point (`p_i = l_i [cos alpha_i, sin alpha_i]`),
//! - `beta_i` (`beta_rad`): angle of the wheel with respect to the line from the centre; the
//!   direction in which a positive wheel spin drives the contact point is
//!   `d_i = [sin(alpha_i + beta_i), -cos(alpha_i + beta_i)]`,
//! - `gamma_i` (`gamma_rad`): angle of the (contact) roller's axis from `d_i`: the wheel
//!   constrains the hub velocity only along `a_i = [sin(alpha_i + beta_i + gamma_i),
//!   -cos(alpha_i + beta_i + gamma_i)]` and slips freely across it (`gamma_i = 0`: an omni
//!   wheel, rollers at 90° to the wheel plane; mecanum wheels have `|gamma_i| = 45°`),
//! - `r_i` (`radius_m`): wheel radius.
//!
//! The rolling constraint of wheel `i` for the body twist `xi = [vx, vy, wz]` is
//!
//! ```text
//! [sin(alpha+beta+gamma), -cos(alpha+beta+gamma), -l cos(beta+gamma)] . xi = r cos(gamma) w_i
//! ```
//!
//! (the hub velocity `v + wz x p_i` projected on `a_i` equals the wheel's own contribution
//! `r w_i d_i . a_i`). Stacking the wheels gives the inverse kinematics `w = M xi`; the forward
//! kinematics is the least-squares left inverse `xi = (M'M)^-1 M' w`, exact whenever `w` is in
//! the range of `M` (wheels that do not fight each other).
//!
//! # Table 1 (mecanum, our wheel order FL, FR, RL, RR)
//!
//! Contact points at `(+-lx, +-ly)`, so `l = sqrt(lx^2 + ly^2)`, `alpha = atan2(+-ly, +-lx)`;
//! every wheel drives along +x, `beta = pi/2 - alpha`; the roller angle is
//! `gamma = -pi/4` for FL and RR, `+pi/4` for FR and RL (the contact roller of FL runs along
//! [1, -1]: seen from above through the wheel, the top rollers look like `/`). This gives exactly
//! [`MecanumGeometry::inverse`] and [`MecanumGeometry::forward`] (tested in `tests/`).

use crate::kinematics::{BodyTwist, MecanumGeometry};
use std::f64::consts::FRAC_PI_4;
use thiserror::Error;

/// One wheel of the general model (see the module docs for the angles).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelParams {
    /// Polar angle alpha_i of the contact point (rad).
    pub alpha_rad: f64,
    /// Wheel angle beta_i relative to the line from the centre (rad).
    pub beta_rad: f64,
    /// Roller angle gamma_i from the drive direction (rad); |gamma| < pi/2.
    pub gamma_rad: f64,
    /// Arm l_i: distance of the contact point from the centre (m).
    pub arm_m: f64,
    /// Wheel radius r_i (m).
    pub radius_m: f64,
}

impl WheelParams {
    /// The row of the inverse kinematics: `w_i = row . [vx, vy, wz]`.
    pub fn inverse_row(&self) -> [f64; 3] {
        let s = self.alpha_rad + self.beta_rad + self.gamma_rad;
        let k = self.radius_m * self.gamma_rad.cos();
        [
            s.sin() / k,
            -s.cos() / k,
            -self.arm_m * (self.beta_rad + self.gamma_rad).cos() / k,
        ]
    }
}

/// A set of wheels that cannot describe a base.
#[derive(Debug, Error, PartialEq)]
pub enum GeneralModelError {
    /// Fewer than 3 wheels, or wheels whose constraints do not span all three twist directions.
    #[error("the wheels do not determine the body twist (rank < 3)")]
    RankDeficient,
    /// A parameter is not finite, a radius or arm is not positive, or |gamma| >= pi/2.
    #[error("wheel {wheel}: {what}")]
    BadWheel {
        /// Index of the wheel.
        wheel: usize,
        /// What is wrong.
        what: &'static str,
    },
    /// The number of wheel speeds does not match the number of wheels.
    #[error("expected {expected} wheel speeds, got {got}")]
    WrongLength {
        /// Number of wheels.
        expected: usize,
        /// Number given.
        got: usize,
    },
}

/// The general model: wheels and the precomputed inverse and forward matrices.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneralModel {
    wheels: Vec<WheelParams>,
    inverse: Vec<[f64; 3]>,
    /// 3 x n left inverse `(M'M)^-1 M'`, row-major.
    forward: [Vec<f64>; 3],
}

impl GeneralModel {
    /// Builds the model, checking every wheel and that the twist is determined (rank 3).
    pub fn new(wheels: Vec<WheelParams>) -> Result<Self, GeneralModelError> {
        for (i, w) in wheels.iter().enumerate() {
            let all = [w.alpha_rad, w.beta_rad, w.gamma_rad, w.arm_m, w.radius_m];
            if all.iter().any(|v| !v.is_finite()) {
                return Err(GeneralModelError::BadWheel {
                    wheel: i,
                    what: "parameter not finite",
                });
            }
            if w.radius_m <= 0.0 || w.arm_m < 0.0 {
                return Err(GeneralModelError::BadWheel {
                    wheel: i,
                    what: "radius must be > 0 and arm >= 0",
                });
            }
            if w.gamma_rad.cos() < 1e-9 {
                return Err(GeneralModelError::BadWheel {
                    wheel: i,
                    what: "|gamma| must be < pi/2",
                });
            }
        }
        if wheels.len() < 3 {
            return Err(GeneralModelError::RankDeficient);
        }
        let inverse: Vec<[f64; 3]> = wheels.iter().map(WheelParams::inverse_row).collect();
        // Normal matrix M'M (3x3, symmetric) and its inverse.
        let mut n = [[0.0; 3]; 3];
        for row in &inverse {
            for a in 0..3 {
                for b in 0..3 {
                    n[a][b] += row[a] * row[b];
                }
            }
        }
        let ninv = invert3(&n).ok_or(GeneralModelError::RankDeficient)?;
        let forward: [Vec<f64>; 3] = std::array::from_fn(|a| {
            inverse
                .iter()
                .map(|m| (0..3).map(|b| ninv[a][b] * m[b]).sum())
                .collect()
        });
        Ok(Self {
            wheels,
            inverse,
            forward,
        })
    }

    /// Table 1: the mecanum base of [`MecanumGeometry`] in the wheel order FL, FR, RL, RR.
    pub fn mecanum(g: &MecanumGeometry) -> Result<Self, GeneralModelError> {
        let (lx, ly) = (g.half_wheelbase_m, g.half_track_m);
        let wheel = |x: f64, y: f64, gamma: f64| {
            let alpha = y.atan2(x);
            WheelParams {
                alpha_rad: alpha,
                beta_rad: std::f64::consts::FRAC_PI_2 - alpha,
                gamma_rad: gamma,
                arm_m: x.hypot(y),
                radius_m: g.wheel_radius_m,
            }
        };
        Self::new(vec![
            wheel(lx, ly, -FRAC_PI_4),
            wheel(lx, -ly, FRAC_PI_4),
            wheel(-lx, ly, FRAC_PI_4),
            wheel(-lx, -ly, -FRAC_PI_4),
        ])
    }

    /// The wheels.
    pub fn wheels(&self) -> &[WheelParams] {
        &self.wheels
    }

    /// The n x 3 inverse matrix `M` (`w = M xi`), one row per wheel.
    pub fn inverse_matrix(&self) -> &[[f64; 3]] {
        &self.inverse
    }

    /// The 3 x n forward matrix `(M'M)^-1 M'`, row-major (one `Vec` per twist component).
    pub fn forward_matrix(&self) -> &[Vec<f64>; 3] {
        &self.forward
    }

    /// Inverse kinematics: the wheel speeds (rad/s) realising a body twist.
    pub fn inverse(&self, v: BodyTwist) -> Vec<f64> {
        let xi = [v.vx_m_s, v.vy_m_s, v.wz_rad_s];
        self.inverse
            .iter()
            .map(|row| row.iter().zip(&xi).map(|(a, b)| a * b).sum())
            .collect()
    }

    /// Forward kinematics (least squares over the wheels' rolling constraints).
    pub fn forward(&self, w: &[f64]) -> Result<BodyTwist, GeneralModelError> {
        if w.len() != self.wheels.len() {
            return Err(GeneralModelError::WrongLength {
                expected: self.wheels.len(),
                got: w.len(),
            });
        }
        let f = &self.forward;
        let dot = |row: &Vec<f64>| row.iter().zip(w).map(|(a, b)| a * b).sum::<f64>();
        Ok(BodyTwist {
            vx_m_s: dot(&f[0]),
            vy_m_s: dot(&f[1]),
            wz_rad_s: dot(&f[2]),
        })
    }
}

fn invert3(m: &[[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let c = |r: usize, s: usize| {
        let (r1, r2) = ((r + 1) % 3, (r + 2) % 3);
        let (s1, s2) = ((s + 1) % 3, (s + 2) % 3);
        m[r1][s1] * m[r2][s2] - m[r1][s2] * m[r2][s1]
    };
    let det = m[0][0] * c(0, 0) + m[0][1] * c(0, 1) + m[0][2] * c(0, 2);
    let scale = m.iter().flatten().fold(0.0_f64, |a, v| a.max(v.abs()));
    if !det.is_finite() || det.abs() <= 1e-12 * scale.powi(3) {
        return None;
    }
    let mut out = [[0.0; 3]; 3];
    for (r, row) in out.iter_mut().enumerate() {
        for (s, v) in row.iter_mut().enumerate() {
            *v = c(s, r) / det;
        }
    }
    Some(out)
}
