//! The NMPC controller: one multiple-shooting OCP (Eqs. 16-22) solved by SQP over a kept-alive
//! Clarabel QP, with warm start by shifting, typed failures and a safe fallback command.

// Small fixed-size matrix code reads best with explicit indices.
#![allow(
    clippy::needless_range_loop,
    reason = "small fixed-size matrix code reads best with explicit indices"
)]

use crate::model::{discrete_step_jac, stage_cost, terminal_cost, wrap_angle};
use crate::obstacles::{keep_outs, tangent_half_plane, Inflation, KeepOut, Obstacles};
use crate::qp::{Layout, Qp, QpOptions, QpOutcome, A_PATTERN};
use crate::settings::{NmpcSettings, SettingsError, SqpMode};
use mecanum_base::MecanumGeometry;
use std::f64::consts::PI;
use std::time::Instant;
use thiserror::Error;

/// A goal on an obstacle's boundary up to this overlap (m) is still a goal: poses taken from a
/// rollout that slid along a circle sit there to rounding (-4e-5 m seen), and the NMPC stops
/// on the boundary, well inside any position tolerance.
pub const GOAL_OVERLAP_TOLERANCE_M: f64 = 1e-3;

/// Why a control step did not produce a fresh plan.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SolveError {
    /// A QP of the SQP was (primal) infeasible: no input sequence keeps every predicted state
    /// clear of the (linearised) obstacles within the wheel limits, e.g. the start is in collision.
    #[error("QP infeasible: no admissible input keeps the predicted states clear of the obstacles")]
    Infeasible,
    /// A QP hit Clarabel's iteration limit (`qp_max_iterations`).
    #[error("QP iteration limit reached")]
    IterationLimit,
    /// The QP solver failed numerically or returned non-finite values.
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// The state, goal or obstacles contain NaN/inf or a negative radius; names the element.
    #[error("invalid input: {0}")]
    InvalidInput(String),
    /// The goal position violates an obstacle constraint by more than
    /// `GOAL_OVERLAP_TOLERANCE_M` (it can never be reached).
    #[error("goal lies inside an obstacle (clearance {clearance_m:.3} m)")]
    GoalInObstacle {
        /// Signed distance (m) of the goal to the nearest keep-out disc (< 0).
        clearance_m: f64,
    },
}

/// Outcome of one control step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepStatus {
    /// The SQP finished: one QP in real-time-iteration mode, or converged to `sqp_tolerance`.
    Solved,
    /// Converged mode hit `max_sqp_iterations`; the command comes from the last QP iterate,
    /// which satisfies the wheel limits and the (conservative) linearised obstacle constraints.
    NotConverged,
    /// No fresh plan: the command is the shifted previous plan while it lasts, then zero.
    Fallback(SolveError),
}

impl StepStatus {
    /// True unless this is a fallback.
    pub fn has_plan(&self) -> bool {
        !matches!(self, StepStatus::Fallback(_))
    }
    /// The error of a fallback.
    pub fn error(&self) -> Option<&SolveError> {
        match self {
            StepStatus::Fallback(e) => Some(e),
            _ => None,
        }
    }
}

/// What [`Nmpc::step`] returns.
#[derive(Debug, Clone, PartialEq)]
pub struct StepResult {
    /// Wheel speeds to apply now, FL, FR, RL, RR (rad/s), always within [u_min, u_max].
    pub command_rad_s: [f64; 4],
    /// Solved, not converged, or fallback with the reason.
    pub status: StepStatus,
    /// QPs solved in this step (0 when the input was rejected).
    pub sqp_iterations: usize,
    /// Interior-point iterations summed over those QPs.
    pub qp_iterations: u32,
    /// OCP objective (Eq. 16, yaw error wrapped) of the returned plan; NaN on fallback.
    pub cost: f64,
    /// Max |change of any variable| in the last SQP iteration (inf before the first).
    pub step_norm: f64,
    /// Obstacles (circles + points) left after the reach filter.
    pub obstacles_considered: usize,
    /// Wall time of this call (s).
    pub solve_time_s: f64,
}

/// The NMPC: keeps the QP solver, the plan (warm start) and the fallback state between steps.
pub struct Nmpc {
    settings: NmpcSettings,
    geometry: MecanumGeometry,
    jmat: [[f64; 4]; 3],
    qp: Qp,
    xs: Vec<[f64; 3]>,
    us: Vec<[f64; 4]>,
    has_plan: bool,
    /// Inputs of the plan still valid for the fallback (decremented at every shift).
    plan_valid: usize,
    candidates: Vec<KeepOut>,
    scratch: Vec<(f64, usize)>,
    /// The obstacle in each slot of the last linearisation, index `(k - 1) * slots + s`.
    slot_obs: Vec<Option<KeepOut>>,
    /// Multipliers of the obstacle rows from the last QP with their obstacles (same indexing),
    /// for the curvature term of the SQP Hessian.
    duals: Vec<Option<(KeepOut, f64)>>,
    /// Linear cost term without curvature corrections.
    q_base: Vec<f64>,
    /// Reference states r_0..r_N of the current step (all = the goal for [`Nmpc::step`]).
    x_ref: Vec<[f64; 3]>,
    /// Reference inputs v_0..v_{N-1} of the current step (zero for [`Nmpc::step`]).
    u_ref: Vec<[f64; 4]>,
    /// The plan before the current step's SQP, restored when a QP fails.
    backup_xs: Vec<[f64; 3]>,
    backup_us: Vec<[f64; 4]>,
    /// QP solvers rebuilt for a new obstacle-slot count (see [`Nmpc::qp_rebuilds`]).
    rebuilds: usize,
    /// The obstacle slots and the multipliers (all rows) of the last QP, for the KKT test.
    prev_slot_obs: Vec<Option<KeepOut>>,
    y: Vec<f64>,
    /// Largest |F(x_k, u_k) - x_{k+1}| of the plan at the last linearisation.
    defect: f64,
    /// Multipliers of the dynamics rows from the last QP (shifted with the plan).
    y_dyn: Vec<[f64; 3]>,
    residual: Vec<f64>,
}

/// A QP solver for the settings with `slots` obstacle rows per predicted state.
fn build_qp(settings: &NmpcSettings, geometry: &MecanumGeometry, slots: usize) -> Result<Qp, SettingsError> {
    let layout = Layout::new(settings.horizon, slots);
    let (mut a, b) = Qp::pattern_values(&layout, settings.u_min_rad_s, settings.u_max_rad_s);
    // Nominal B blocks (theta = 0, u = 0) so equilibration sees representative magnitudes.
    let (_, jac) = discrete_step_jac(
        &geometry.forward_matrix(),
        settings.integrator,
        settings.dt_s,
        &[0.0; 3],
        &[0.0; 4],
    );
    for k in 0..layout.n {
        fill_dyn_entries(&mut a, k, &jac);
    }
    let q = vec![0.0; layout.nv];
    let p = hessian_diag(settings, &layout);
    let opts = QpOptions {
        max_iter: settings.qp_max_iterations,
        tol: settings.qp_tolerance,
        iterative_refinement: settings.qp_iterative_refinement,
    };
    Qp::build(layout, a, b, q, p, opts).map_err(|e| SettingsError::OutOfRange {
        field: "qp (solver set-up)".into(),
        value: e,
        allowed: "a QP Clarabel accepts",
    })
}

fn fill_dyn_entries(a: &mut [f64], k: usize, jac: &crate::model::StepJacobian) {
    let e = Qp::dyn_entry(k);
    for i in 0..3 {
        a[e + i] = 1.0;
    }
    for (n, (i, j)) in A_PATTERN.iter().enumerate() {
        a[e + 3 + n] = -jac.a[*i][*j];
    }
    for i in 0..3 {
        for j in 0..4 {
            a[e + 8 + 4 * i + j] = -jac.b[i][j];
        }
    }
}

fn hessian_diag(s: &NmpcSettings, l: &Layout) -> Vec<f64> {
    let mut p = vec![0.0; l.nv];
    for k in 0..l.n {
        for i in 0..3 {
            p[l.xcol(k) + i] = 2.0 * s.q[i];
        }
        for i in 0..4 {
            p[l.ucol(k) + i] = 2.0 * s.r[i];
        }
    }
    for i in 0..3 {
        p[l.xcol(l.n) + i] = 2.0 * s.p[i];
    }
    p
}

impl Nmpc {
    /// A controller for this geometry; validates the settings and the geometry and builds the
    /// QP solver once.
    pub fn new(settings: NmpcSettings, geometry: MecanumGeometry) -> Result<Self, SettingsError> {
        settings.validate()?;
        geometry.validate()?;
        let qp = build_qp(&settings, &geometry, settings.obstacle_slots_per_stage)?;
        let n = settings.horizon;
        Ok(Self {
            jmat: geometry.forward_matrix(),
            settings,
            geometry,
            qp,
            xs: vec![[0.0; 3]; n + 1],
            us: vec![[0.0; 4]; n],
            has_plan: false,
            plan_valid: 0,
            candidates: Vec::new(),
            scratch: Vec::new(),
            slot_obs: Vec::new(),
            duals: Vec::new(),
            q_base: Vec::new(),
            x_ref: vec![[0.0; 3]; n + 1],
            u_ref: vec![[0.0; 4]; n],
            backup_xs: Vec::new(),
            backup_us: Vec::new(),
            rebuilds: 0,
            prev_slot_obs: Vec::new(),
            y: Vec::new(),
            defect: f64::INFINITY,
            y_dyn: Vec::new(),
            residual: Vec::new(),
        })
    }

    /// A controller set up as the scenario file says (settings via
    /// [`NmpcSettings::from_scenario`], geometry from `robot`). (Feature `scenario`.)
    #[cfg(feature = "scenario")]
    pub fn from_scenario(s: &params::scenario::Scenario) -> Result<Self, SettingsError> {
        let g = MecanumGeometry::new(s.robot.r, s.robot.lx, s.robot.ly)?;
        Self::new(NmpcSettings::from_scenario(s), g)
    }

    /// How often the QP solver was rebuilt because the number of obstacles in reach fell below
    /// or rose towards `obstacle_slots_per_stage` (the QP has min(K, obstacles in reach) slots).
    pub fn qp_rebuilds(&self) -> usize {
        self.rebuilds
    }

    /// The settings in use.
    pub fn settings(&self) -> &NmpcSettings {
        &self.settings
    }

    /// The geometry in use.
    pub fn geometry(&self) -> &MecanumGeometry {
        &self.geometry
    }

    /// Replaces the settings at run time. Weights and limits are updated in the kept solver;
    /// a change of horizon, integrator-independent pattern (`obstacle_slots_per_stage`) or QP
    /// solver settings rebuilds the solver once (the plan is truncated or extended, not lost).
    /// On error the old settings stay in force.
    pub fn set_settings(&mut self, s: NmpcSettings) -> Result<(), SettingsError> {
        s.validate()?;
        let rebuild = s.horizon != self.settings.horizon
            || s.obstacle_slots_per_stage != self.settings.obstacle_slots_per_stage
            || s.qp_max_iterations != self.settings.qp_max_iterations
            || s.qp_tolerance != self.settings.qp_tolerance
            || s.qp_iterative_refinement != self.settings.qp_iterative_refinement;
        if rebuild {
            let qp = build_qp(&s, &self.geometry, s.obstacle_slots_per_stage)?;
            self.qp = qp;
            let n = s.horizon;
            let old_n = self.settings.horizon;
            if n < old_n {
                self.xs.truncate(n + 1);
                self.us.truncate(n);
            } else {
                for k in old_n..n {
                    let u = self.us[k - 1];
                    let next = discrete_step_jac(&self.jmat, s.integrator, s.dt_s, &self.xs[k], &u).0;
                    self.us.push(u);
                    self.xs.push(next);
                }
            }
            self.plan_valid = self.plan_valid.min(n);
            self.x_ref.resize(n + 1, [0.0; 3]);
            self.u_ref.resize(n, [0.0; 4]);
        } else {
            self.qp.p_diag = hessian_diag(&s, &self.qp.layout);
            self.qp.push_p().map_err(|e| SettingsError::OutOfRange {
                field: "q/r/p".into(),
                value: e,
                allowed: "weights Clarabel accepts",
            })?;
            self.qp.set_bounds(s.u_min_rad_s, s.u_max_rad_s);
        }
        self.settings = s;
        Ok(())
    }

    /// Forgets the plan (no warm start, no fallback plan) as for a new goal from scratch.
    pub fn reset(&mut self) {
        self.has_plan = false;
        self.plan_valid = 0;
        self.duals.clear();
        self.y_dyn.clear();
    }

    /// Predicted states x_0..x_N of the current plan (N + 1 of them). Yaw is continuous along the
    /// plan (not wrapped), within pi of the measured yaw at x_0.
    pub fn predicted_states(&self) -> &[[f64; 3]] {
        &self.xs
    }

    /// Planned inputs u_0..u_{N-1} (rad/s).
    pub fn predicted_inputs(&self) -> &[[f64; 4]] {
        &self.us
    }

    fn shift_plan(&mut self) {
        if !self.has_plan {
            return;
        }
        let n = self.settings.horizon;
        let last_u = self.us[n - 1];
        self.us.rotate_left(1);
        self.us[n - 1] = last_u;
        self.xs.rotate_left(1);
        self.xs[n] = discrete_step_jac(
            &self.jmat,
            self.settings.integrator,
            self.settings.dt_s,
            &self.xs[n - 1],
            &last_u,
        )
        .0;
        self.plan_valid = self.plan_valid.saturating_sub(1);
        if self.y_dyn.len() == n {
            self.y_dyn.rotate_left(1);
        } else {
            self.y_dyn.clear();
        }
        let slots = self.qp.layout.slots;
        if self.duals.len() == n * slots {
            self.duals.rotate_left(slots);
            self.duals[(n - 1) * slots..].iter_mut().for_each(|d| *d = None);
        } else {
            self.duals.clear();
        }
    }

    fn fallback(&self, err: SolveError, t0: Instant, sqp_iterations: usize, qp_iterations: u32) -> StepResult {
        let command = if self.has_plan && self.plan_valid > 0 {
            self.clamp(self.us[0])
        } else {
            [0.0; 4]
        };
        StepResult {
            command_rad_s: command,
            status: StepStatus::Fallback(err),
            sqp_iterations,
            qp_iterations,
            cost: f64::NAN,
            step_norm: f64::INFINITY,
            obstacles_considered: self.candidates.len(),
            solve_time_s: t0.elapsed().as_secs_f64(),
        }
    }

    fn clamp(&self, u: [f64; 4]) -> [f64; 4] {
        u.map(|v| v.clamp(self.settings.u_min_rad_s, self.settings.u_max_rad_s))
    }

    /// One control step: call once per `dt_s` with the measured state [x (m), y (m), theta (rad)],
    /// the goal pose and the obstacles (world frame). Never panics; failures come back as
    /// [`StepStatus::Fallback`] with a safe command.
    pub fn step(&mut self, state: [f64; 3], goal: [f64; 3], obstacles: &Obstacles) -> StepResult {
        let t0 = Instant::now();
        if let Some(i) = goal.iter().position(|v| !v.is_finite()) {
            self.shift_plan();
            self.candidates.clear();
            return self.fallback(SolveError::InvalidInput(format!("goal[{i}] = {}", goal[i])), t0, 0, 0);
        }
        self.x_ref.iter_mut().for_each(|r| *r = goal);
        self.u_ref.iter_mut().for_each(|u| *u = [0.0; 4]);
        self.solve_step(t0, state, obstacles)
    }

    /// One control step tracking a time-parameterised reference instead of a fixed goal: the
    /// stage cost is `(x_k - r_k)'Q(x_k - r_k) + (u_k - v_k)'R(u_k - v_k)`, the terminal cost
    /// `(x_N - r_N)'P(x_N - r_N)` (yaw errors wrapped), with `reference_states` = r_0..r_N
    /// (N + 1 poses; r_0 only enters the reported cost) and `reference_inputs` = v_0..v_{N-1}
    /// (wheel speeds, rad/s). A reference whose inputs drive its states (e.g.
    /// [`crate::PathReference::horizon`]) is followed at its own speed; with every r_k = goal and
    /// v_k = 0 this is [`Nmpc::step`]. The last reference pose is checked like a goal
    /// ([`SolveError::GoalInObstacle`]); wrong lengths or non-finite values are
    /// [`SolveError::InvalidInput`].
    pub fn step_tracking(
        &mut self,
        state: [f64; 3],
        reference_states: &[[f64; 3]],
        reference_inputs: &[[f64; 4]],
        obstacles: &Obstacles,
    ) -> StepResult {
        let t0 = Instant::now();
        let n = self.settings.horizon;
        let reject = |msg: String| SolveError::InvalidInput(msg);
        let err = if reference_states.len() != n + 1 || reference_inputs.len() != n {
            Some(reject(format!(
                "reference: {} states and {} inputs given, the horizon needs {} and {n}",
                reference_states.len(),
                reference_inputs.len(),
                n + 1
            )))
        } else if let Some(k) = reference_states.iter().position(|r| !r.iter().all(|v| v.is_finite())) {
            Some(reject(format!("reference state {k} = {:?}", reference_states[k])))
        } else {
            reference_inputs
                .iter()
                .position(|u| !u.iter().all(|v| v.is_finite()))
                .map(|k| reject(format!("reference input {k} = {:?}", reference_inputs[k])))
        };
        if let Some(e) = err {
            self.shift_plan();
            self.candidates.clear();
            return self.fallback(e, t0, 0, 0);
        }
        self.x_ref.copy_from_slice(reference_states);
        self.u_ref.copy_from_slice(reference_inputs);
        self.solve_step(t0, state, obstacles)
    }

    /// The SQP of one control step towards `self.x_ref` / `self.u_ref`.
    fn solve_step(&mut self, t0: Instant, state: [f64; 3], obstacles: &Obstacles) -> StepResult {
        self.shift_plan();
        self.candidates.clear();
        if let Some(i) = state.iter().position(|v| !v.is_finite()) {
            return self.fallback(SolveError::InvalidInput(format!("state[{i}] = {}", state[i])), t0, 0, 0);
        }
        if let Err(e) = obstacles.validate() {
            return self.fallback(SolveError::InvalidInput(e), t0, 0, 0);
        }
        let s = &self.settings;
        let n = s.horizon;
        let goal = self.x_ref[n];
        // Goal feasibility and the reach filter.
        let reach = s.max_speed_m_s(&self.geometry) * n as f64 * s.dt_s + s.reach_margin_m;
        // The goal is checked against the nominal discs: the robot rests there, and the grown
        // ones only stop it on their boundary, within any position tolerance.
        let goal_clearance = keep_outs(obstacles, s.robot_radius_m, s.safety_radius_m, Inflation::NONE)
            .map(|k| k.gap([goal[0], goal[1]]))
            .fold(f64::INFINITY, f64::min);
        for k in keep_outs(
            obstacles,
            s.robot_radius_m,
            s.safety_radius_m,
            s.inflation(&self.geometry),
        ) {
            if k.gap([state[0], state[1]]) <= reach {
                self.candidates.push(k);
            }
        }
        if goal_clearance < -GOAL_OVERLAP_TOLERANCE_M {
            return self.fallback(
                SolveError::GoalInObstacle {
                    clearance_m: goal_clearance,
                },
                t0,
                0,
                0,
            );
        }
        // Slots no obstacle can fill are dead rows of every IPM iteration: size the QP to
        // min(K, obstacles in reach) (at least 1), rebuilding the solver when that changes.
        let slots = s.obstacle_slots_per_stage.min(self.candidates.len().max(1));
        if slots != self.qp.layout.slots {
            match build_qp(s, &self.geometry, slots) {
                Ok(qp) => {
                    self.qp = qp;
                    self.duals.clear();
                    self.rebuilds += 1;
                }
                Err(e) => return self.fallback(SolveError::Numerical(e.to_string()), t0, 0, 0),
            }
        }
        // Warm start: the shifted plan, or the state held with zero input.
        if !self.has_plan {
            self.xs.iter_mut().for_each(|x| *x = state);
            self.us.iter_mut().for_each(|u| *u = [0.0; 4]);
        } else {
            let offset = 2.0 * PI * ((state[2] - self.xs[0][2]) / (2.0 * PI)).round();
            if offset != 0.0 {
                self.xs.iter_mut().for_each(|x| x[2] += offset);
            }
        }
        self.xs[0] = state;
        self.backup_xs.clone_from(&self.xs);
        self.backup_us.clone_from(&self.us);
        // Reference yaws unwrapped along the chain from the measured yaw: each yaw error is
        // wrapped to [-pi, pi] about the previous one, so the robot turns the short way.
        let mut prev = state[2];
        for r in self.x_ref.iter_mut() {
            r[2] = prev + wrap_angle(r[2] - prev);
            prev = r[2];
        }
        self.fill_cost();
        self.qp.b[..3].copy_from_slice(&state);

        let max_it = match self.settings.mode {
            SqpMode::RealTimeIteration => 1,
            SqpMode::Converged => self.settings.max_sqp_iterations,
        };
        let mut qp_iterations = 0;
        let mut step_norm = f64::INFINITY;
        let mut converged = false;
        let mut it = 0;
        let mut linearised = self.linearise();
        while it < max_it {
            it += 1;
            let outcome = match linearised {
                Ok(()) => self.qp.solve(),
                Err(m) => QpOutcome::Numerical(m),
            };
            match outcome {
                QpOutcome::Solved { iterations } => qp_iterations += iterations,
                other => {
                    let err = match other {
                        QpOutcome::Infeasible => SolveError::Infeasible,
                        QpOutcome::IterationLimit => SolveError::IterationLimit,
                        QpOutcome::Numerical(m) => SolveError::Numerical(m),
                        QpOutcome::Solved { .. } => SolveError::Numerical("unreachable".into()),
                    };
                    self.xs.clone_from(&self.backup_xs);
                    self.us.clone_from(&self.backup_us);
                    self.duals.clear();
                    return self.fallback(err, t0, it, qp_iterations);
                }
            }
            step_norm = self.read_solution();
            self.read_duals();
            if self.settings.mode == SqpMode::RealTimeIteration || step_norm <= self.settings.sqp_tolerance {
                converged = true;
                break;
            }
            // Linearise at the new iterate (the next QP needs it) and stop without that QP when
            // the iterate already is a KKT point of the OCP to the tolerance.
            self.prev_slot_obs.clone_from(&self.slot_obs);
            self.y.clear();
            self.y.extend_from_slice(self.qp.z());
            linearised = self.linearise();
            if linearised.is_ok()
                && self.settings.sqp_kkt_tolerance > 0.0
                && self.kkt_estimate() <= self.settings.sqp_kkt_tolerance
            {
                converged = true;
                break;
            }
        }
        self.has_plan = true;
        self.plan_valid = n;
        let cost = self.plan_cost();
        StepResult {
            command_rad_s: self.clamp(self.us[0]),
            status: if converged {
                StepStatus::Solved
            } else {
                StepStatus::NotConverged
            },
            sqp_iterations: it,
            qp_iterations,
            cost,
            step_norm,
            obstacles_considered: self.candidates.len(),
            solve_time_s: t0.elapsed().as_secs_f64(),
        }
    }

    /// The linear cost term of the references: -2 Q r_k (P at k = N) and -2 R v_k.
    fn fill_cost(&mut self) {
        let s = &self.settings;
        let l = &self.qp.layout;
        self.q_base.clear();
        self.q_base.resize(l.nv, 0.0);
        for k in 0..=l.n {
            let w = if k < l.n { &s.q } else { &s.p };
            for i in 0..3 {
                self.q_base[l.xcol(k) + i] = -2.0 * w[i] * self.x_ref[k][i];
            }
            if k < l.n {
                for i in 0..4 {
                    self.q_base[l.ucol(k) + i] = -2.0 * s.r[i] * self.u_ref[k][i];
                }
            }
        }
    }

    /// The OCP objective of the current plan against the references (yaw errors wrapped).
    fn plan_cost(&self) -> f64 {
        let s = &self.settings;
        let n = s.horizon;
        let mut cost = terminal_cost(s, &self.xs[n], &self.x_ref[n]);
        for k in 0..n {
            let du: [f64; 4] = std::array::from_fn(|i| self.us[k][i] - self.u_ref[k][i]);
            cost += stage_cost(s, &self.xs[k], &self.x_ref[k], &du);
        }
        cost
    }

    /// Stores the multipliers of the obstacle rows of the last QP with their obstacles.
    fn read_duals(&mut self) {
        let l = &self.qp.layout;
        let z = self.qp.z();
        self.y_dyn.clear();
        self.y_dyn.extend((0..l.n).map(|k| {
            let r = l.row_dyn(k);
            let y = [z[r], z[r + 1], z[r + 2]];
            if y.iter().all(|v| v.is_finite()) {
                y
            } else {
                [0.0; 3]
            }
        }));
        self.duals.clear();
        self.duals.resize(l.n * l.slots, None);
        for k in 1..=l.n {
            for sl in 0..l.slots {
                let i = (k - 1) * l.slots + sl;
                if let Some(ko) = self.slot_obs.get(i).copied().flatten() {
                    let lambda = z[l.row_obs(k, sl)];
                    if lambda.is_finite() && lambda > 1e-9 {
                        self.duals[i] = Some((ko, lambda));
                    }
                }
            }
        }
    }

    /// The curvature term of the Lagrangian's (x, y) Hessian block at state k from the stored
    /// multipliers, `-sum lambda (I - n n') / rho`, shifted so that the block stays positive
    /// definite (>= a tenth of its base weight). Returns [xx, xy, yy].
    fn curvature(&self, k: usize, p_bar: [f64; 2], base: [f64; 2]) -> [f64; 3] {
        let slots = self.qp.layout.slots;
        let mut c = [0.0; 3];
        if !self.settings.obstacle_curvature || self.duals.len() != self.qp.layout.n * slots || k == 0 {
            return c;
        }
        for (ko, lambda) in self.duals[(k - 1) * slots..k * slots].iter().flatten() {
            let d = [p_bar[0] - ko.centre[0], p_bar[1] - ko.centre[1]];
            let rho = d[0].hypot(d[1]);
            if rho < 1e-6 {
                continue;
            }
            let n = [d[0] / rho, d[1] / rho];
            let w = lambda / rho;
            c[0] -= w * (1.0 - n[0] * n[0]);
            c[1] += w * n[0] * n[1];
            c[2] -= w * (1.0 - n[1] * n[1]);
        }
        let (a, b, cc) = (base[0] + c[0], c[1], base[1] + c[2]);
        let mu = 0.5 * (a + cc) - (0.25 * (a - cc) * (a - cc) + b * b).sqrt();
        let floor = 0.1 * base[0].min(base[1]);
        if mu < floor {
            c[0] += floor - mu;
            c[2] += floor - mu;
        }
        c
    }

    /// The dynamics' curvature in the Lagrangian's (theta_k, u_k) Hessian block from the stored
    /// multipliers y_k of `x_{k+1} - F(x_k, u_k) = 0`: `-sum_i y_k,i d2 F_i` of the Euler step
    /// (also used, as an approximation, with RK4), scaled down until the block with the cost's
    /// own weights stays positive definite. Returns [tt, tu_0..tu_3].
    fn dynamics_curvature(&self, k: usize, x: &[f64; 3], u: &[f64; 4]) -> [f64; 5] {
        let s = &self.settings;
        // x_0 is fixed: its block does not matter, and there is no weight to keep it definite.
        if !s.dynamics_curvature || k == 0 || self.y_dyn.len() != s.horizon {
            return [0.0; 5];
        }
        let y = self.y_dyn[k];
        let j = &self.jmat;
        let b: [f64; 2] = std::array::from_fn(|r| (0..4).map(|i| j[r][i] * u[i]).sum());
        let (sn, cs) = x[2].sin_cos();
        let dt = s.dt_s;
        let mut h = [0.0; 5];
        h[0] = dt * (y[0] * (cs * b[0] - sn * b[1]) + y[1] * (sn * b[0] + cs * b[1]));
        for i in 0..4 {
            h[1 + i] = dt * (y[0] * (sn * j[0][i] + cs * j[1][i]) - y[1] * (cs * j[0][i] - sn * j[1][i]));
        }
        // [a h'; h D], D = diag(2R): positive definite iff a > 0 and h' D^-1 h < a. Keep
        // a >= half the base weight and h' D^-1 h <= 0.9 a.
        let base = 2.0 * s.q[2];
        let mut alpha = 1.0;
        for _ in 0..12 {
            let a = base + alpha * h[0];
            let sigma: f64 = (0..4).map(|i| (alpha * h[1 + i]).powi(2) / (2.0 * s.r[i])).sum();
            if a >= 0.5 * base && sigma <= 0.9 * a {
                return h.map(|v| alpha * v);
            }
            alpha *= 0.5;
        }
        [0.0; 5]
    }

    /// Linearises dynamics and obstacle constraints at the current plan (xs, us).
    fn linearise(&mut self) -> Result<(), String> {
        let s = &self.settings;
        let n = s.horizon;
        let layout = self.qp.layout.clone();
        let mut defect: f64 = 0.0;
        for k in 0..n {
            let (next, jac) = discrete_step_jac(&self.jmat, s.integrator, s.dt_s, &self.xs[k], &self.us[k]);
            for i in 0..3 {
                defect = defect.max((next[i] - self.xs[k + 1][i]).abs());
            }
            fill_dyn_entries(&mut self.qp.a_vals, k, &jac);
            let r0 = layout.row_dyn(k);
            for i in 0..3 {
                let ax: f64 = (0..3).map(|j| jac.a[i][j] * self.xs[k][j]).sum();
                let bu: f64 = (0..4).map(|j| jac.b[i][j] * self.us[k][j]).sum();
                self.qp.b[r0 + i] = next[i] - ax - bu;
            }
        }
        self.defect = defect;
        let slots = layout.slots;
        let x0 = self.xs[0];
        self.slot_obs.clear();
        self.slot_obs.resize(n * slots, None);
        self.qp.q.copy_from_slice(&self.q_base);
        let mut curved = false;
        for k in 0..n {
            let (x, u) = (self.xs[k], self.us[k]);
            let h = self.dynamics_curvature(k, &x, &u);
            if h != [0.0; 5] || self.qp.p_tu[k] != [0.0; 5] {
                curved = true;
            }
            self.qp.p_tu[k] = h;
            // Centred at the linearisation point, as the obstacle term below.
            let (tc, uc) = (layout.xcol(k) + 2, layout.ucol(k));
            self.qp.q[tc] -= h[0] * x[2] + (0..4).map(|i| h[1 + i] * u[i]).sum::<f64>();
            for i in 0..4 {
                self.qp.q[uc + i] -= h[1 + i] * x[2];
            }
        }
        for k in 1..=n {
            let p_bar = [self.xs[k][0], self.xs[k][1]];
            let w = if k < n { self.settings.q } else { self.settings.p };
            let c = self.curvature(k, p_bar, [2.0 * w[0], 2.0 * w[1]]);
            if c != [0.0; 3] || self.qp.p_xy[k] != [0.0; 3] {
                curved = true;
            }
            self.qp.p_xy[k] = c;
            // The correction is centred at the linearisation point: 1/2 (p - p_bar)' C (p - p_bar).
            self.qp.q[layout.xcol(k)] -= c[0] * p_bar[0] + c[1] * p_bar[1];
            self.qp.q[layout.xcol(k) + 1] -= c[1] * p_bar[0] + c[2] * p_bar[1];
            self.scratch.clear();
            self.scratch
                .extend(self.candidates.iter().enumerate().map(|(i, c)| (c.gap(p_bar), i)));
            if self.scratch.len() > slots {
                self.scratch
                    .select_nth_unstable_by(slots - 1, |a, b| a.0.total_cmp(&b.0));
                self.scratch.truncate(slots);
            }
            for sl in 0..slots {
                let e = Qp::obs_entry(&layout, k, sl);
                let row = layout.row_obs(k, sl);
                if let Some(&(_, i)) = self.scratch.get(sl) {
                    let c = &self.candidates[i];
                    self.slot_obs[(k - 1) * slots + sl] = Some(*c);
                    let (nrm, rhs) = tangent_half_plane(c, p_bar, [x0[0] - c.centre[0], x0[1] - c.centre[1]]);
                    self.qp.a_vals[e] = -nrm[0];
                    self.qp.a_vals[e + 1] = -nrm[1];
                    self.qp.b[row] = -rhs;
                } else {
                    self.qp.a_vals[e] = 0.0;
                    self.qp.a_vals[e + 1] = 0.0;
                    self.qp.b[row] = 1.0;
                }
            }
        }
        if curved {
            self.qp.push_p()?;
        }
        Ok(())
    }

    /// How far the plan (just linearised) is from a KKT point of the OCP, in the units of the
    /// SQP step: the largest of the dynamics defect and, per variable, |r_j| / H_jj, with `r`
    /// the gradient of the OCP's Lagrangian at the plan with the last QP's multipliers (cost
    /// gradient + constraint Jacobian at the plan' x multipliers) and `H` the cost Hessian's
    /// diagonal (at least 2 min R): the size of the next SQP step, estimated without its QP. At
    /// the OCP's solution the last QP returns the plan itself and both parts are zero.
    fn kkt_estimate(&mut self) -> f64 {
        let l = &self.qp.layout;
        let z = &self.y;
        let mut r = std::mem::take(&mut self.residual);
        r.clear();
        r.resize(l.nv, 0.0);
        for k in 0..=l.n {
            for i in 0..3 {
                let c = l.xcol(k) + i;
                r[c] = self.qp.p_diag[c] * self.xs[k][i] + self.q_base[c];
            }
            if k < l.n {
                for i in 0..4 {
                    let c = l.ucol(k) + i;
                    r[c] = self.qp.p_diag[c] * self.us[k][i] + self.q_base[c];
                }
            }
        }
        self.qp.add_a_transpose_times(z, &mut r);
        // Obstacle rows whose slot now holds another obstacle: the multiplier belongs to the old
        // one, whose row at the plan is its own tangent normal.
        let slots = l.slots;
        if self.prev_slot_obs.len() == self.slot_obs.len() {
            for k in 1..=l.n {
                let p = [self.xs[k][0], self.xs[k][1]];
                for sl in 0..slots {
                    let i = (k - 1) * slots + sl;
                    if self.prev_slot_obs[i] == self.slot_obs[i] {
                        continue;
                    }
                    let w = z[l.row_obs(k, sl)];
                    let e = Qp::obs_entry(l, k, sl);
                    r[l.xcol(k)] -= self.qp.a_vals[e] * w;
                    r[l.xcol(k) + 1] -= self.qp.a_vals[e + 1] * w;
                    if let Some(old) = self.prev_slot_obs[i] {
                        let (nrm, _) = tangent_half_plane(&old, p, [1.0, 0.0]);
                        r[l.xcol(k)] -= nrm[0] * w;
                        r[l.xcol(k) + 1] -= nrm[1] * w;
                    }
                }
            }
        }
        let floor = 2.0 * self.settings.r.iter().fold(f64::INFINITY, |m, v| m.min(*v));
        let mut est = self.defect;
        // x_0 is fixed by its equality rows: its gradient component is that row's multiplier.
        for (c, rc) in r.iter().enumerate().skip(3) {
            est = est.max(rc.abs() / self.qp.p_diag[c].max(floor));
        }
        self.residual = r;
        est
    }

    /// Copies the QP solution into the plan; returns max |change|.
    fn read_solution(&mut self) -> f64 {
        let l = &self.qp.layout;
        let z = self.qp.x();
        let mut d: f64 = 0.0;
        for k in 0..=l.n {
            for i in 0..3 {
                let v = z[l.xcol(k) + i];
                d = d.max((v - self.xs[k][i]).abs());
                self.xs[k][i] = v;
            }
            if k < l.n {
                for i in 0..4 {
                    let v = z[l.ucol(k) + i];
                    d = d.max((v - self.us[k][i]).abs());
                    self.us[k][i] = v;
                }
            }
        }
        d
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn nmpc_is_send() {
        fn assert_send<T: Send>() {}
        assert_send::<super::Nmpc>();
    }
}
