//! The NMPC's settings: one flat documented struct with defaults (the paper's sim1 set-up) and
//! `validate()`, whose error names the field and its allowed range.

use thiserror::Error;

/// How one prediction step is discretised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Integrator {
    /// Forward Euler `x + dt f(x, u)`, as the paper's CasADi formulation (the default).
    #[default]
    Euler,
    /// Classic 4th-order Runge-Kutta with the input held over the step.
    Rk4,
}

/// How many SQP iterations one control step runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SqpMode {
    /// Real-time iteration: exactly one QP per control step, linearised at the shifted previous
    /// solution. Fastest; the plan converges over successive control steps.
    RealTimeIteration,
    /// Iterate QPs (full steps) until the largest change of any variable is below
    /// `sqp_tolerance` or `max_sqp_iterations` is reached. The default, and what the offline
    /// runner (`omninav sim`) and the CasADi comparison use: it solves the same OCP IPOPT solves.
    #[default]
    Converged,
}

/// A setting outside its allowed range.
#[derive(Debug, PartialEq, Error)]
pub enum SettingsError {
    /// The named field is out of range.
    #[error("setting `{field}` = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// The field's name as in [`NmpcSettings`] (`q[2]`, `dt_s`, ...).
        field: String,
        /// The value given, printed.
        value: String,
        /// The allowed range in words.
        allowed: &'static str,
    },
    /// The robot geometry is invalid.
    #[error("geometry: {0}")]
    Geometry(#[from] mecanum_base::kinematics::GeometryError),
}

/// Settings of [`crate::Nmpc`]. Defaults are the paper's sim1 set-up (Eq. 23/24, dt = 0.2 s,
/// N = 20, footprint radius 0.2 m).
#[derive(Debug, Clone, PartialEq)]
pub struct NmpcSettings {
    /// Prediction horizon N (steps). Allowed: 1..=2000.
    pub horizon: usize,
    /// Sampling time of the prediction and of the controller (s). Allowed: finite, > 0.
    pub dt_s: f64,
    /// Diagonal state weight Q for [x, y, theta] in the stage cost. Allowed: finite, >= 0.
    pub q: [f64; 3],
    /// Diagonal input weight R for the four wheel speeds. Allowed: finite, > 0.
    pub r: [f64; 4],
    /// Diagonal terminal weight P for [x, y, theta]. Allowed: finite, >= 0.
    pub p: [f64; 3],
    /// Lower wheel-speed bound (rad/s). Allowed: finite, <= 0 (zero is the safe command), < `u_max_rad_s`.
    pub u_min_rad_s: f64,
    /// Upper wheel-speed bound (rad/s). Allowed: finite, >= 0.
    pub u_max_rad_s: f64,
    /// Footprint radius of the robot (m): circles must stay `robot_radius_m + radius` away from
    /// the base centre. Allowed: finite, >= 0.
    pub robot_radius_m: f64,
    /// Safety radius R (m): laser points must stay this far from the base centre (Eq. 14).
    /// Allowed: finite, >= 0.
    pub safety_radius_m: f64,
    /// Extra clearance (m) kept from known circles on top of `robot_radius_m + radius` (a real
    /// base does not move exactly as the model). Allowed: finite, >= 0.
    pub obstacle_margin_m: f64,
    /// Keep clear in continuous time, not only at the samples every `dt_s`: every keep-out
    /// radius `d` is grown to `sqrt(d^2 + (v dt / 2)^2) + e`, `v = max_speed_m_s`, so that the
    /// straight segment between two admissible samples stays `d` away (the chord bound,
    /// ~(v dt)^2 / (8 d)), and `e` bounds how far a base turning at constant twist strays from
    /// that segment within a step: `w_max v dt^2 / 2` against the Euler model, `/ 8` against
    /// RK4, `w_max v <= (r u)^2 / (4 (lx + ly))`. Default on (sim1: +0.7 mm + 1.6 mm).
    pub continuous_time_clearance: bool,
    /// Discretisation of the prediction model.
    pub integrator: Integrator,
    /// One QP per control step, or iterate to tolerance.
    pub mode: SqpMode,
    /// Largest number of QPs per control step in [`SqpMode::Converged`]. Allowed: 1..=1000.
    pub max_sqp_iterations: usize,
    /// Converged mode stops when max |change of any variable| (m, rad, rad/s) over one SQP
    /// iteration <= this. Default 1e-2: on sim1 N = 20 its closed-loop cost is within 0.02 % of
    /// the one at 1e-4, with fewer QPs. Allowed: finite, > 0.
    pub sqp_tolerance: f64,
    /// Converged mode also stops, without solving the confirming QP, when the new iterate is a
    /// KKT point of the OCP to this (its dynamics defect and the estimated size of the next
    /// step, from the Lagrangian's gradient with the QP's multipliers; m, rad, rad/s). Default
    /// 1e-3: on sim1 N = 20, 1.39 QPs per step instead of 1.99 at the same closed-loop cost
    /// (1e-2 saved more QPs but cost 4.7e-4 more). 0 = off. Allowed: finite, >= 0.
    pub sqp_kkt_tolerance: f64,
    /// Obstacle constraint rows per predicted state: the K obstacles (circles or points) nearest
    /// to that state are constrained; the QP's sparsity pattern stays fixed. Allowed: 1..=1000.
    pub obstacle_slots_per_stage: usize,
    /// Extra distance (m) beyond `max wheel speed * r * N * dt` within which an obstacle still counts
    /// as reachable over the horizon. Allowed: finite, >= 0.
    pub reach_margin_m: f64,
    /// Interior-point iteration limit of each QP (Clarabel `max_iter`). Allowed: 1..=10000.
    pub qp_max_iterations: u32,
    /// Clarabel's gap and feasibility tolerances for each QP. Allowed: finite, in [1e-12, 1e-2].
    pub qp_tolerance: f64,
    /// Clarabel's iterative refinement of each KKT solve. Off by default: on these banded,
    /// well-scaled QPs it roughly doubles the solve time for no measurable change of the plan.
    pub qp_iterative_refinement: bool,
    /// Add the curvature of the active obstacle constraints (their multipliers from the previous
    /// QP times the Hessian of the distance, kept positive definite) to the SQP Hessian. Same
    /// OCP and same solutions; fewer SQP iterations near obstacles than plain Gauss-Newton.
    pub obstacle_curvature: bool,
    /// Add the curvature of the dynamics (their multipliers from the previous QP times the
    /// second derivatives of the Euler step in (theta, u), kept positive definite) to the SQP
    /// Hessian. Same OCP and solutions; far fewer SQP iterations where the robot turns while
    /// driving (the corridor: Gauss-Newton crept 8-15 QPs per step there).
    pub dynamics_curvature: bool,
}

impl Default for NmpcSettings {
    fn default() -> Self {
        Self {
            horizon: 20,
            dt_s: 0.2,
            q: [200.0, 200.0, 1000.0],
            r: [10.0; 4],
            p: [200.0, 200.0, 1000.0],
            u_min_rad_s: -4.0,
            u_max_rad_s: 4.0,
            robot_radius_m: 0.2,
            safety_radius_m: 0.3,
            obstacle_margin_m: 0.0,
            continuous_time_clearance: true,
            integrator: Integrator::Euler,
            mode: SqpMode::Converged,
            max_sqp_iterations: 20,
            sqp_tolerance: 1e-2,
            sqp_kkt_tolerance: 1e-3,
            obstacle_slots_per_stage: 4,
            reach_margin_m: 0.1,
            qp_max_iterations: 100,
            qp_tolerance: 1e-6,
            qp_iterative_refinement: false,
            obstacle_curvature: true,
            dynamics_curvature: true,
        }
    }
}

fn bad(field: impl Into<String>, value: impl std::fmt::Display, allowed: &'static str) -> SettingsError {
    SettingsError::OutOfRange {
        field: field.into(),
        value: value.to_string(),
        allowed,
    }
}

impl NmpcSettings {
    /// Checks every field's range; the error names the first bad field and its allowed range.
    pub fn validate(&self) -> Result<(), SettingsError> {
        if !(1..=2000).contains(&self.horizon) {
            return Err(bad("horizon", self.horizon, "1..=2000"));
        }
        if !(self.dt_s.is_finite() && self.dt_s > 0.0) {
            return Err(bad("dt_s", self.dt_s, "finite and > 0"));
        }
        for (name, w) in [("q", &self.q[..]), ("p", &self.p[..])] {
            for (i, v) in w.iter().enumerate() {
                if !(v.is_finite() && *v >= 0.0) {
                    return Err(bad(format!("{name}[{i}]"), v, "finite and >= 0"));
                }
            }
        }
        for (i, v) in self.r.iter().enumerate() {
            if !(v.is_finite() && *v > 0.0) {
                return Err(bad(format!("r[{i}]"), v, "finite and > 0"));
            }
        }
        if !(self.u_min_rad_s.is_finite() && self.u_min_rad_s <= 0.0) {
            return Err(bad("u_min_rad_s", self.u_min_rad_s, "finite, <= 0 and < u_max_rad_s"));
        }
        if !(self.u_max_rad_s.is_finite() && self.u_max_rad_s >= 0.0) {
            return Err(bad("u_max_rad_s", self.u_max_rad_s, "finite, >= 0 and > u_min_rad_s"));
        }
        if self.u_min_rad_s >= self.u_max_rad_s {
            return Err(bad("u_min_rad_s", self.u_min_rad_s, "finite, <= 0 and < u_max_rad_s"));
        }
        for (name, v) in [
            ("robot_radius_m", self.robot_radius_m),
            ("safety_radius_m", self.safety_radius_m),
            ("reach_margin_m", self.reach_margin_m),
            ("obstacle_margin_m", self.obstacle_margin_m),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(name, v, "finite and >= 0"));
            }
        }
        if !(1..=1000).contains(&self.max_sqp_iterations) {
            return Err(bad("max_sqp_iterations", self.max_sqp_iterations, "1..=1000"));
        }
        if !(self.sqp_tolerance.is_finite() && self.sqp_tolerance > 0.0) {
            return Err(bad("sqp_tolerance", self.sqp_tolerance, "finite and > 0"));
        }
        if !(self.sqp_kkt_tolerance.is_finite() && self.sqp_kkt_tolerance >= 0.0) {
            return Err(bad("sqp_kkt_tolerance", self.sqp_kkt_tolerance, "finite and >= 0"));
        }
        if !(1..=1000).contains(&self.obstacle_slots_per_stage) {
            return Err(bad(
                "obstacle_slots_per_stage",
                self.obstacle_slots_per_stage,
                "1..=1000",
            ));
        }
        if !(1..=10000).contains(&self.qp_max_iterations) {
            return Err(bad("qp_max_iterations", self.qp_max_iterations, "1..=10000"));
        }
        if !(self.qp_tolerance.is_finite() && (1e-12..=1e-2).contains(&self.qp_tolerance)) {
            return Err(bad("qp_tolerance", self.qp_tolerance, "finite, in [1e-12, 1e-2]"));
        }
        Ok(())
    }

    /// The settings a scenario file describes (horizon, dt, weights, wheel limits, footprint
    /// radius); the other fields keep their defaults. Call [`NmpcSettings::validate`] (or
    /// [`crate::Nmpc::new`]) on the result. (Feature `scenario`.)
    #[cfg(feature = "scenario")]
    pub fn from_scenario(s: &params::scenario::Scenario) -> Self {
        Self {
            horizon: s.controller.n,
            dt_s: s.controller.dt,
            q: s.controller.q,
            r: s.controller.r,
            p: s.controller.p,
            u_min_rad_s: s.robot.u_min,
            u_max_rad_s: s.robot.u_max,
            robot_radius_m: s.robot.radius,
            ..Self::default()
        }
    }

    /// The largest speed (m/s) of the base centre the wheel limits allow: `r * max|u|`
    /// (|vx| + |vy| <= r max|u| follows from the inverse kinematics).
    pub fn max_speed_m_s(&self, geometry: &mecanum_base::MecanumGeometry) -> f64 {
        geometry.wheel_radius_m * self.u_min_rad_s.abs().max(self.u_max_rad_s.abs())
    }

    /// How far the keep-out discs are grown (see `obstacle_margin_m`, `continuous_time_clearance`).
    pub(crate) fn inflation(&self, geometry: &mecanum_base::MecanumGeometry) -> crate::obstacles::Inflation {
        if !self.continuous_time_clearance {
            return crate::obstacles::Inflation {
                circle_margin_m: self.obstacle_margin_m,
                ..crate::obstacles::Inflation::NONE
            };
        }
        let v = self.max_speed_m_s(geometry);
        let k = geometry.half_wheelbase_m + geometry.half_track_m;
        // max |v| |w| subject to |v| + k |w| <= v_max.
        let turn_speed = v * v / (4.0 * k);
        let per_step = match self.integrator {
            Integrator::Euler => 0.5,
            Integrator::Rk4 => 0.125,
        };
        crate::obstacles::Inflation {
            circle_margin_m: self.obstacle_margin_m,
            step_m: v * self.dt_s,
            arc_m: per_step * turn_speed * self.dt_s * self.dt_s,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_valid() {
        NmpcSettings::default().validate().expect("defaults valid");
    }
}
