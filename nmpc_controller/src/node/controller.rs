//! The seam between the node's goal logic and the NMPC: a small trait the ReachPose executor and
//! the feasibility planner drive, so both are unit-tested with scripted controllers and run the
//! real [`crate::Nmpc`] in the node.

use crate::path_reference::{HorizonReference, PathReference};
use mecanum_base::{point_segment_distance, MecanumGeometry};

/// Why one control step produced no optimal command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FailureKind {
    /// The OCP has no collision-free solution from this state.
    Infeasible,
    /// The goal itself lies inside an obstacle: no amount of retrying helps.
    GoalInObstacle,
    /// Anything else (iteration limit, numerical trouble, invalid input to the solver).
    Other,
}

/// Whether a control step was solved.
#[derive(Debug, Clone, PartialEq)]
pub enum ControlOutcome {
    /// The OCP was solved; the command is its first input.
    Solved,
    /// The solver failed; the command is the controller's fallback (e.g. the shifted previous
    /// plan or zero) and the text says why.
    Failed(FailureKind, String),
}

/// The result of one control step.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlStep {
    /// Wheel speeds FL, FR, RL, RR to apply now (rad/s).
    pub wheels_rad_s: [f64; 4],
    /// Solved or failed.
    pub outcome: ControlOutcome,
    /// Wall time of the solve (s).
    pub solve_time_s: f64,
    /// SQP iterations of the solve.
    pub iterations: u32,
}

/// How [`Controller::control_along`] follows a reference path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlongPath {
    /// The robot's progress on the path (arc length, m).
    pub progress_m: f64,
    /// A controller without a tracking mode drives to the path pose this far beyond the
    /// progress (m).
    pub lookahead_m: f64,
    /// A tracking controller's reference moves at this fraction of the wheel-limited speed.
    pub speed_fraction: f64,
}

/// A receding-horizon controller of the base.
pub trait Controller {
    /// One control step from `state` = [x (m), y (m), yaw (rad)] towards `goal` (same layout)
    /// around the circles `[x, y, radius]` (m), world frame.
    fn control(&mut self, state: &[f64; 3], goal: &[f64; 3], circles: &[[f64; 3]]) -> ControlStep;
    /// One control step along the reference path `path` (ending on the goal). The default
    /// drives to the path pose `along.lookahead_m` beyond the progress; [`NmpcController`]
    /// tracks the path at the wheel limit ([`PathReference::horizon`]).
    fn control_along(
        &mut self,
        state: &[f64; 3],
        path: &PathReference,
        along: &AlongPath,
        circles: &[[f64; 3]],
    ) -> ControlStep {
        let target = path.pose_at(along.progress_m + along.lookahead_m);
        self.control(state, &target, circles)
    }
    /// The states predicted by the last step, from the current state over the horizon.
    fn prediction(&self) -> Vec<[f64; 3]>;
    /// Forgets the warm start (a new goal or a jump of the state).
    fn reset(&mut self);
    /// One step of the prediction model over the sampling time: the plant a rollout integrates.
    fn model_step(&self, state: &[f64; 3], wheels_rad_s: &[f64; 4]) -> [f64; 3];
    /// The sampling time (s).
    fn dt_s(&self) -> f64;
    /// The footprint radius (m) circles are kept from.
    fn robot_radius_m(&self) -> f64;
    /// The base geometry (for the twist of a wheel command).
    fn geometry(&self) -> MecanumGeometry;
}

/// Index of the first circle `[x, y, radius]` that the footprint of radius `robot_radius_m` at
/// `p` overlaps (strictly), if any.
pub fn overlapping_circle(p: [f64; 2], circles: &[[f64; 3]], robot_radius_m: f64) -> Option<usize> {
    circles
        .iter()
        .position(|c| (p[0] - c[0]).hypot(p[1] - c[1]) < c[2] + robot_radius_m)
}

/// The first circle that the footprint swept along the polyline `states` overlaps by more than
/// `tolerance_m` (the solver's constraint tolerance), if any.
pub fn polyline_collision(
    states: &[[f64; 3]],
    circles: &[[f64; 3]],
    robot_radius_m: f64,
    tolerance_m: f64,
) -> Option<(usize, usize)> {
    let pts: Vec<[f64; 2]> = states.iter().map(|s| [s[0], s[1]]).collect();
    if pts.len() == 1 {
        return circles
            .iter()
            .position(|c| (pts[0][0] - c[0]).hypot(pts[0][1] - c[1]) < c[2] + robot_radius_m - tolerance_m)
            .map(|c| (0, c));
    }
    for (k, w) in pts.windows(2).enumerate() {
        for (i, c) in circles.iter().enumerate() {
            if point_segment_distance([c[0], c[1]], w[0], w[1]) < c[2] + robot_radius_m - tolerance_m {
                return Some((k, i));
            }
        }
    }
    None
}

use mecanum_base::wrap_angle;

/// `state - goal` with the yaw wrapped.
pub fn pose_error(state: &[f64; 3], goal: &[f64; 3]) -> [f64; 3] {
    [state[0] - goal[0], state[1] - goal[1], wrap_angle(state[2] - goal[2])]
}

/// One forward-Euler step of the base's world-frame kinematics under wheel speeds `u` (rad/s).
pub fn euler_step(geometry: &MecanumGeometry, dt_s: f64, state: &[f64; 3], u: &[f64; 4]) -> [f64; 3] {
    let b = geometry.forward(u);
    let (s, c) = state[2].sin_cos();
    [
        state[0] + dt_s * (c * b.vx_m_s - s * b.vy_m_s),
        state[1] + dt_s * (s * b.vx_m_s + c * b.vy_m_s),
        wrap_angle(state[2] + dt_s * b.wz_rad_s),
    ]
}

/// [`crate::Nmpc`] as a [`Controller`]: circles become [`crate::Obstacles`], `Solved` and
/// `NotConverged` (which still has a feasible plan) count as solved, fallbacks as failures.
pub struct NmpcController {
    /// The NMPC, kept alive between steps (warm start, one QP solver).
    pub nmpc: crate::Nmpc,
    obstacles: crate::Obstacles,
    reference: HorizonReference,
}

impl NmpcController {
    /// Wraps an NMPC.
    pub fn new(nmpc: crate::Nmpc) -> Self {
        Self {
            nmpc,
            obstacles: crate::Obstacles::default(),
            reference: HorizonReference::default(),
        }
    }

    fn set_circles(&mut self, circles: &[[f64; 3]]) {
        self.obstacles.circles.clear();
        self.obstacles.circles.extend(circles.iter().map(|c| crate::Circle {
            x_m: c[0],
            y_m: c[1],
            radius_m: c[2],
        }));
    }

    /// The control step of an NMPC result.
    fn finish(&self, r: crate::StepResult) -> ControlStep {
        let outcome = match &r.status {
            crate::StepStatus::Solved | crate::StepStatus::NotConverged => ControlOutcome::Solved,
            crate::StepStatus::Fallback(e) => {
                let kind = match e {
                    crate::SolveError::Infeasible => FailureKind::Infeasible,
                    crate::SolveError::GoalInObstacle { .. } => FailureKind::GoalInObstacle,
                    _ => FailureKind::Other,
                };
                ControlOutcome::Failed(kind, e.to_string())
            }
        };
        // The NMPC may use the wheels' null-space part to go further inside the box; cmd_vel
        // carries only the twist, and the base controller runs inverse(twist), which can then
        // leave the box (sim1: 4.02 rad/s against 4). Send the twist-realizable part, scaled by
        // one factor into the box, so the limits hold on the wheels, not only in the plan.
        let s = self.nmpc.settings();
        let (wheels_rad_s, _) = mecanum_base::saturate_uniform_box(
            self.nmpc.geometry().twist_wheels(&r.command_rad_s),
            s.u_min_rad_s,
            s.u_max_rad_s,
        );
        ControlStep {
            wheels_rad_s,
            outcome,
            solve_time_s: r.solve_time_s,
            iterations: u32::try_from(r.sqp_iterations).unwrap_or(u32::MAX),
        }
    }
}

impl Controller for NmpcController {
    fn control(&mut self, state: &[f64; 3], goal: &[f64; 3], circles: &[[f64; 3]]) -> ControlStep {
        self.set_circles(circles);
        let r = self.nmpc.step(*state, *goal, &self.obstacles);
        self.finish(r)
    }
    fn control_along(
        &mut self,
        state: &[f64; 3],
        path: &PathReference,
        along: &AlongPath,
        circles: &[[f64; 3]],
    ) -> ControlStep {
        self.set_circles(circles);
        let r = match path.horizon(
            along.progress_m,
            self.nmpc.settings(),
            self.nmpc.geometry(),
            along.speed_fraction,
            &mut self.reference,
        ) {
            Ok(()) => self
                .nmpc
                .step_tracking(*state, &self.reference.states, &self.reference.inputs, &self.obstacles),
            // A speed fraction the executor's validate() lets through is in range; should it not
            // be, drive to the end of the path as a plain goal.
            Err(_) => self.nmpc.step(*state, path.end(), &self.obstacles),
        };
        self.finish(r)
    }
    fn prediction(&self) -> Vec<[f64; 3]> {
        self.nmpc.predicted_states().to_vec()
    }
    fn reset(&mut self) {
        self.nmpc.reset();
    }
    fn model_step(&self, state: &[f64; 3], wheels_rad_s: &[f64; 4]) -> [f64; 3] {
        let s = self.nmpc.settings();
        crate::plant_step(self.nmpc.geometry(), s.integrator, s.dt_s, state, wheels_rad_s)
    }
    fn dt_s(&self) -> f64 {
        self.nmpc.settings().dt_s
    }
    fn robot_radius_m(&self) -> f64 {
        self.nmpc.settings().robot_radius_m
    }
    fn geometry(&self) -> MecanumGeometry {
        *self.nmpc.geometry()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_are_twist_realizable_inside_the_box() {
        // The paper's sim1: the robot runs at the wheel limit past the obstacle, where the raw
        // NMPC command carries a null-space part.
        let g = MecanumGeometry::PAPER;
        let settings = crate::NmpcSettings::default();
        let (lo, hi) = (settings.u_min_rad_s, settings.u_max_rad_s);
        let mut c = NmpcController::new(crate::Nmpc::new(settings, g).expect("nmpc"));
        let circles = [[1.0, 0.0, 1.0]];
        let mut state = [0.23, -1.37, 0.0];
        let mut at_limit = 0;
        for _ in 0..60 {
            let step = c.control(&state, &[2.52, 0.79, 0.0], &circles);
            let w = step.wheels_rad_s;
            let t = g.twist_wheels(&w);
            for i in 0..4 {
                assert!((w[i] - t[i]).abs() < 1e-9, "null-space part left in {w:?}");
                assert!(w[i] >= lo - 1e-9 && w[i] <= hi + 1e-9, "{w:?} outside [{lo}, {hi}]");
            }
            at_limit += usize::from(w.iter().any(|x| x.abs() > hi - 1e-3));
            state = c.model_step(&state, &w);
        }
        assert!(at_limit > 5, "the run drives at the wheel limit ({at_limit} steps)");
    }

    #[test]
    fn along_a_path_it_runs_at_the_wheel_limit_and_stops_on_the_end() {
        let g = MecanumGeometry::new(0.1, 0.3, 0.2).expect("geometry");
        let settings = crate::NmpcSettings::default();
        let mut c = NmpcController::new(crate::Nmpc::new(settings, g).expect("nmpc"));
        let path = PathReference::from_waypoints(&[[0.0, 0.0], [2.0, 0.0]], 0.0, 0.0).expect("path");
        let (mut state, mut progress_m) = ([0.0, 0.0, 0.0], 0.0);
        let mut peak: f64 = 0.0;
        for k in 0..60 {
            progress_m = path.project([state[0], state[1]], progress_m, 1.0);
            let along = AlongPath {
                progress_m,
                lookahead_m: 0.6,
                speed_fraction: 1.0,
            };
            let step = c.control_along(&state, &path, &along, &[]);
            assert_eq!(step.outcome, ControlOutcome::Solved, "step {k}");
            peak = step.wheels_rad_s.iter().fold(peak, |m, w| m.max(w.abs()));
            state = c.model_step(&state, &step.wheels_rad_s);
            if k == 9 {
                // 2 s at 0.4 m/s (the wheel limit along body x), less a few mm of start-up.
                assert!(state[0] > 0.78 && state[0] <= 0.8 + 1e-9, "{state:?} after 2 s");
            }
        }
        assert!(peak > 3.99, "peak wheel speed {peak}");
        assert!((state[0] - 2.0).abs() < 0.01 && state[1].abs() < 0.01, "{state:?}");
    }
}
