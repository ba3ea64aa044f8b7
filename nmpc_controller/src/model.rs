//! The prediction model of the OCP (Eqs. 16-22): world-frame kinematics of the mecanum base, its
//! discretisation (forward Euler or RK4) with Jacobians for the SQP, the wrapped yaw error and the
//! stage/terminal costs. The closed-loop runner integrates its plant with [`plant_step`], the very
//! same function the controller predicts with.

// Small fixed-size matrix code reads best with explicit indices.
#![allow(
    clippy::needless_range_loop,
    reason = "small fixed-size matrix code reads best with explicit indices"
)]

use crate::settings::{Integrator, NmpcSettings};
use mecanum_base::MecanumGeometry;
#[cfg(test)]
use std::f64::consts::PI;

pub use mecanum_base::geometry::wrap_angle;

/// The tracking error `x - goal` with the yaw component wrapped to `[-pi, pi]`.
pub fn state_error(state: &[f64; 3], goal: &[f64; 3]) -> [f64; 3] {
    [state[0] - goal[0], state[1] - goal[1], wrap_angle(state[2] - goal[2])]
}

/// Continuous-time model `d/dt [x, y, theta] = Rz(theta) J u`: the body twist `J u` from the
/// mecanum forward kinematics ([`MecanumGeometry::forward_matrix`]) rotated into the world frame.
/// `state` = [x (m), y (m), theta (rad)], `u` = wheel speeds FL, FR, RL, RR (rad/s).
pub fn dynamics(geometry: &MecanumGeometry, state: &[f64; 3], u: &[f64; 4]) -> [f64; 3] {
    let j = geometry.forward_matrix();
    let body = body_twist(&j, u);
    let (s, c) = state[2].sin_cos();
    [c * body[0] - s * body[1], s * body[0] + c * body[1], body[2]]
}

fn body_twist(j: &[[f64; 4]; 3], u: &[f64; 4]) -> [f64; 3] {
    let mut b = [0.0; 3];
    for (row, out) in j.iter().zip(b.iter_mut()) {
        *out = row.iter().zip(u).map(|(a, w)| a * w).sum();
    }
    b
}

/// One discrete step of the prediction model: forward Euler `x + dt f(x, u)` (the paper's CasADi
/// formulation) or classic RK4 with `u` held constant over the step.
pub fn plant_step(
    geometry: &MecanumGeometry,
    integrator: Integrator,
    dt_s: f64,
    state: &[f64; 3],
    u: &[f64; 4],
) -> [f64; 3] {
    discrete_step_jac(&geometry.forward_matrix(), integrator, dt_s, state, u).0
}

/// Jacobian of the discrete step: `a` = d next / d state (3x3), `b` = d next / d u (3x4).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct StepJacobian {
    pub a: [[f64; 3]; 3],
    pub b: [[f64; 4]; 3],
}

/// Continuous dynamics and its Jacobian w.r.t. (state, u) as a 3x7 matrix.
fn f_and_jac(j: &[[f64; 4]; 3], state: &[f64; 3], u: &[f64; 4]) -> ([f64; 3], [[f64; 7]; 3]) {
    let body = body_twist(j, u);
    let (s, c) = state[2].sin_cos();
    let f = [c * body[0] - s * body[1], s * body[0] + c * body[1], body[2]];
    let mut d = [[0.0; 7]; 3];
    // d/dtheta
    d[0][2] = -s * body[0] - c * body[1];
    d[1][2] = c * body[0] - s * body[1];
    for i in 0..4 {
        d[0][3 + i] = c * j[0][i] - s * j[1][i];
        d[1][3 + i] = s * j[0][i] + c * j[1][i];
        d[2][3 + i] = j[2][i];
    }
    (f, d)
}

fn mat_mul_37_77(a: &[[f64; 7]; 3], b: &[[f64; 7]; 7]) -> [[f64; 7]; 3] {
    let mut out = [[0.0; 7]; 3];
    for r in 0..3 {
        for c in 0..7 {
            out[r][c] = (0..7).map(|k| a[r][k] * b[k][c]).sum();
        }
    }
    out
}

/// Discrete step and its Jacobian (forward-mode through the integrator stages).
pub(crate) fn discrete_step_jac(
    j: &[[f64; 4]; 3],
    integrator: Integrator,
    dt: f64,
    x: &[f64; 3],
    u: &[f64; 4],
) -> ([f64; 3], StepJacobian) {
    // Sensitivity of the stage point w.r.t. (x, u): a 7x7 matrix whose top 3 rows are d(point)/d(x,u)
    // and bottom 4 rows d(u)/d(x,u) = [0 I].
    let seed = |dx: &[[f64; 7]; 3]| -> [[f64; 7]; 7] {
        let mut m = [[0.0; 7]; 7];
        m[..3].copy_from_slice(dx);
        for i in 0..4 {
            m[3 + i][3 + i] = 1.0;
        }
        m
    };
    let mut ident = [[0.0; 7]; 3];
    for (i, row) in ident.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    let (next, d) = match integrator {
        Integrator::Euler => {
            let (f, df) = f_and_jac(j, x, u);
            let mut next = *x;
            let mut d = ident;
            for r in 0..3 {
                next[r] += dt * f[r];
                for c in 0..7 {
                    d[r][c] += dt * df[r][c];
                }
            }
            (next, d)
        }
        Integrator::Rk4 => {
            let stage = |p: &[f64; 3], dp: &[[f64; 7]; 3]| {
                let (f, df) = f_and_jac(j, p, u);
                (f, mat_mul_37_77(&df, &seed(dp)))
            };
            let advance = |h: f64, k: &[f64; 3], dk: &[[f64; 7]; 3]| {
                let mut p = *x;
                let mut dp = ident;
                for r in 0..3 {
                    p[r] += h * k[r];
                    for c in 0..7 {
                        dp[r][c] += h * dk[r][c];
                    }
                }
                (p, dp)
            };
            let (k1, dk1) = stage(x, &ident);
            let (p2, dp2) = advance(dt / 2.0, &k1, &dk1);
            let (k2, dk2) = stage(&p2, &dp2);
            let (p3, dp3) = advance(dt / 2.0, &k2, &dk2);
            let (k3, dk3) = stage(&p3, &dp3);
            let (p4, dp4) = advance(dt, &k3, &dk3);
            let (k4, dk4) = stage(&p4, &dp4);
            let mut next = *x;
            let mut d = ident;
            for r in 0..3 {
                next[r] += dt / 6.0 * (k1[r] + 2.0 * k2[r] + 2.0 * k3[r] + k4[r]);
                for c in 0..7 {
                    d[r][c] += dt / 6.0 * (dk1[r][c] + 2.0 * dk2[r][c] + 2.0 * dk3[r][c] + dk4[r][c]);
                }
            }
            (next, d)
        }
    };
    let mut jac = StepJacobian::default();
    for r in 0..3 {
        jac.a[r].copy_from_slice(&d[r][..3]);
        jac.b[r].copy_from_slice(&d[r][3..]);
    }
    (next, jac)
}

/// Stage cost `e'Qe + u'Ru` with `e = state - goal` and the yaw error wrapped to `[-pi, pi]`
/// (Eq. 16). This is what the closed-loop cost sums, one term per applied control step.
pub fn stage_cost(settings: &NmpcSettings, state: &[f64; 3], goal: &[f64; 3], u: &[f64; 4]) -> f64 {
    let e = state_error(state, goal);
    let se: f64 = (0..3).map(|i| settings.q[i] * e[i] * e[i]).sum();
    let su: f64 = (0..4).map(|i| settings.r[i] * u[i] * u[i]).sum();
    se + su
}

/// Terminal cost `e_N' P e_N`, yaw error wrapped.
pub fn terminal_cost(settings: &NmpcSettings, state: &[f64; 3], goal: &[f64; 3]) -> f64 {
    let e = state_error(state, goal);
    (0..3).map(|i| settings.p[i] * e[i] * e[i]).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_is_in_range_and_keeps_sign_of_pi() {
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
        assert!((wrap_angle(-3.0 * PI / 2.0) - PI / 2.0).abs() < 1e-12);
        assert_eq!(wrap_angle(PI), PI);
        assert!((wrap_angle(-PI) + PI).abs() < 1e-12);
        assert!((wrap_angle(7.0 * 2.0 * PI + 0.1) - 0.1).abs() < 1e-9);
    }

    #[test]
    fn jacobians_match_finite_differences() {
        let g = MecanumGeometry::new(0.1, 0.3, 0.2).expect("valid");
        let j = g.forward_matrix();
        let x = [0.3, -0.2, 0.7];
        let u = [1.0, -2.0, 3.0, 0.5];
        for integ in [Integrator::Euler, Integrator::Rk4] {
            let (_, jac) = discrete_step_jac(&j, integ, 0.2, &x, &u);
            let h = 1e-6;
            for c in 0..7 {
                let (mut xp, mut up) = (x, u);
                let (mut xm, mut um) = (x, u);
                if c < 3 {
                    xp[c] += h;
                    xm[c] -= h;
                } else {
                    up[c - 3] += h;
                    um[c - 3] -= h;
                }
                let fp = discrete_step_jac(&j, integ, 0.2, &xp, &up).0;
                let fm = discrete_step_jac(&j, integ, 0.2, &xm, &um).0;
                for r in 0..3 {
                    let fd = (fp[r] - fm[r]) / (2.0 * h);
                    let an = if c < 3 { jac.a[r][c] } else { jac.b[r][c - 3] };
                    assert!((fd - an).abs() < 1e-6, "{integ:?} r{r} c{c}: fd {fd} an {an}");
                }
            }
        }
    }
}
