//! The paper's feasibility check behind `compute_path_to_pose`, without DDS: "is a safe,
//! collision-free trajectory from start to goal possible?". Three planners, chosen by the goal's
//! `planner_id`: a closed-loop rollout of the NMPC on its own model (the default), the open-loop
//! prediction over one horizon, or the visibility-graph route around the inflated circles.
//! Failures carry Nav2's ComputePathToPose error codes.

use super::controller::{overlapping_circle, polyline_collision, pose_error, ControlOutcome, Controller};
use crate::route::{plan_route, RouteError, RouteSettings};
use mecanum_base::wrap_angle;
use std::time::Instant;
use thiserror::Error;

/// Which planner a `planner_id` selects.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Planner {
    /// `""`, `"nmpc"` or `"rollout"`: run the NMPC closed loop on its model until the goal
    /// tolerance, a failure, a stall, the simulated-time limit or the wall-time budget.
    Rollout,
    /// `"horizon"`: one NMPC solve from the start; the path is its predicted horizon.
    Horizon,
    /// `"route"`: shortest route around the inflated circles (visibility graph), with the yaw
    /// interpolated from the start's to the goal's along it.
    Route,
}

impl Planner {
    /// The planner for a `planner_id`; INVALID_PLANNER for any other id.
    pub fn from_id(id: &str) -> Result<Self, PlanError> {
        match id {
            "" | "nmpc" | "rollout" => Ok(Self::Rollout),
            "horizon" => Ok(Self::Horizon),
            "route" => Ok(Self::Route),
            other => Err(PlanError::InvalidPlanner(other.to_string())),
        }
    }
}

/// Settings of the feasibility check.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanSettings {
    /// Wall-time budget of one request (s): TIMEOUT beyond it. Allowed: finite, > 0.
    pub time_budget_s: f64,
    /// Rollout: simulated time allowed to reach the goal (s): NO_VALID_PATH beyond it.
    /// Allowed: finite, > 0.
    pub max_sim_time_s: f64,
    /// Rollout: goal position tolerance (m). Allowed: finite, > 0.
    pub xy_tolerance_m: f64,
    /// Rollout: goal yaw tolerance (rad). Allowed: finite, > 0.
    pub yaw_tolerance_rad: f64,
    /// Rollout: NO_VALID_PATH when the distance to the goal did not shrink by
    /// `stall_min_progress_m` for this much simulated time (s) (the NMPC's local minima).
    pub stall_time_s: f64,
    /// Rollout: see `stall_time_s` (m).
    pub stall_min_progress_m: f64,
    /// Rollout: consecutive failed solves that end the rollout with NO_VALID_PATH.
    pub max_consecutive_failures: u32,
    /// A path may dip this much into a keep-out disc between samples (m) (the OCP constrains
    /// the sampled states only). Allowed: finite, >= 0.
    pub collision_tolerance_m: f64,
    /// Route: extra margin kept from the circles on top of the footprint (m).
    pub route_margin_m: f64,
    /// Route: spacing of the poses of the returned path (m). Allowed: finite, > 0.
    pub route_spacing_m: f64,
}

impl Default for PlanSettings {
    fn default() -> Self {
        Self {
            time_budget_s: 5.0,
            max_sim_time_s: 60.0,
            xy_tolerance_m: 0.05,
            yaw_tolerance_rad: 0.05,
            stall_time_s: 5.0,
            stall_min_progress_m: 0.02,
            max_consecutive_failures: 5,
            collision_tolerance_m: 0.02,
            route_margin_m: 0.1,
            route_spacing_m: 0.1,
        }
    }
}

/// Why no path was returned, with Nav2's ComputePathToPose error codes.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlanError {
    /// INVALID_PLANNER = 201.
    #[error("unknown planner_id `{0}`: use \"\", \"nmpc\", \"rollout\", \"horizon\" or \"route\"")]
    InvalidPlanner(String),
    /// TF_ERROR = 202: a pose is in a frame the controller does not use.
    #[error("{0}")]
    TfError(String),
    /// START_OCCUPIED = 205: the footprint at the start overlaps obstacle `0` (index).
    #[error("start overlaps obstacle {0} (centre {1:?})")]
    StartOccupied(usize, [f64; 3]),
    /// GOAL_OCCUPIED = 206: the footprint at the goal overlaps obstacle `0` (index).
    #[error("goal overlaps obstacle {0} (centre {1:?})")]
    GoalOccupied(usize, [f64; 3]),
    /// TIMEOUT = 207: the wall-time budget ran out.
    #[error("planning took longer than {0} s")]
    Timeout(f64),
    /// NO_VALID_PATH = 208: infeasible, stalled, collided or too slow in simulated time.
    #[error("no valid path: {0}")]
    NoValidPath(String),
    /// UNKNOWN = 200: NaN/inf in the request, or anything else.
    #[error("{0}")]
    Unknown(String),
    /// The route planner's error, with its own code ([`RouteError::code`]).
    #[error(transparent)]
    Route(#[from] RouteError),
}

impl PlanError {
    /// The ComputePathToPose result `error_code`.
    pub fn code(&self) -> u16 {
        match self {
            Self::Unknown(_) => 200,
            Self::InvalidPlanner(_) => 201,
            Self::TfError(_) => 202,
            Self::StartOccupied(..) => 205,
            Self::GoalOccupied(..) => 206,
            Self::Timeout(_) => 207,
            Self::NoValidPath(_) => 208,
            Self::Route(e) => e.code(),
        }
    }
}

/// A collision-free path from the start towards the goal.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// Poses [x (m), y (m), yaw (rad)] from the start (first).
    pub poses: Vec<[f64; 3]>,
    /// Whether the last pose is within the tolerance of the goal (false for `horizon` when the
    /// horizon ends short of it).
    pub reaches_goal: bool,
    /// NMPC solves made (0 for `route`).
    pub solves: usize,
    /// Solve times of those solves (s).
    pub solve_times_s: Vec<f64>,
}

/// Plans from `start` to `goal` around `circles` `[x, y, radius]` (m) with `planner`. The
/// controller is reset first and left with the rollout's last plan: use one that does not drive
/// the robot.
pub fn plan_path(
    controller: &mut dyn Controller,
    planner: Planner,
    start: [f64; 3],
    goal: [f64; 3],
    circles: &[[f64; 3]],
    settings: &PlanSettings,
) -> Result<Plan, PlanError> {
    let t0 = Instant::now();
    if !start.iter().all(|v| v.is_finite()) {
        return Err(PlanError::Unknown(format!("start {start:?} is not finite")));
    }
    if !goal.iter().all(|v| v.is_finite()) {
        return Err(PlanError::Unknown(format!("goal {goal:?} is not finite")));
    }
    if let Some(i) = circles
        .iter()
        .position(|c| !c.iter().all(|v| v.is_finite()) || c[2] < 0.0)
    {
        return Err(PlanError::Unknown(format!(
            "obstacle {i} {:?} is not finite or has a negative radius",
            circles[i]
        )));
    }
    let rr = controller.robot_radius_m();
    // The route planner checks the ends itself (with a start tolerance, the depth named).
    if planner != Planner::Route {
        if let Some(i) = overlapping_circle([start[0], start[1]], circles, rr) {
            return Err(PlanError::StartOccupied(i, circles[i]));
        }
        if let Some(i) = overlapping_circle([goal[0], goal[1]], circles, rr) {
            return Err(PlanError::GoalOccupied(i, circles[i]));
        }
    }
    let check = |poses: &[[f64; 3]]| -> Result<(), PlanError> {
        match polyline_collision(poses, circles, rr, settings.collision_tolerance_m) {
            Some((k, i)) => Err(PlanError::NoValidPath(format!(
                "the trajectory's segment {k} at ({:.3}, {:.3}) touches obstacle {i}",
                poses[k][0], poses[k][1]
            ))),
            None => Ok(()),
        }
    };
    match planner {
        Planner::Route => {
            let rs = RouteSettings {
                robot_radius_m: rr,
                margin_m: settings.route_margin_m,
                spacing_m: settings.route_spacing_m,
                time_budget_s: settings.time_budget_s,
                ..RouteSettings::default()
            };
            let route = plan_route([start[0], start[1]], [goal[0], goal[1]], circles, &rs)?;
            Ok(Plan {
                poses: route.poses(start[2], goal[2], &rs)?,
                reaches_goal: true,
                solves: 0,
                solve_times_s: Vec::new(),
            })
        }
        Planner::Horizon => {
            controller.reset();
            let step = controller.control(&start, &goal, circles);
            if let ControlOutcome::Failed(_, why) = step.outcome {
                return Err(PlanError::NoValidPath(why));
            }
            let poses = controller.prediction();
            check(&poses)?;
            let reaches_goal = poses.last().is_some_and(|p| within(p, &goal, settings));
            Ok(Plan {
                poses,
                reaches_goal,
                solves: 1,
                solve_times_s: vec![step.solve_time_s],
            })
        }
        Planner::Rollout => {
            controller.reset();
            let dt = controller.dt_s();
            let mut state = start;
            let mut poses = vec![start];
            let mut times = Vec::new();
            let mut failures = 0;
            let (mut best_m, mut last_progress_s) = (f64::INFINITY, 0.0);
            let mut t = 0.0;
            loop {
                if within(&state, &goal, settings) {
                    check(&poses)?;
                    let solves = times.len();
                    return Ok(Plan {
                        poses,
                        reaches_goal: true,
                        solves,
                        solve_times_s: times,
                    });
                }
                if t0.elapsed().as_secs_f64() > settings.time_budget_s {
                    return Err(PlanError::Timeout(settings.time_budget_s));
                }
                if t > settings.max_sim_time_s {
                    return Err(PlanError::NoValidPath(format!(
                        "the goal is not reached within {} s of simulated time",
                        settings.max_sim_time_s
                    )));
                }
                let d = pose_error(&state, &goal);
                let dist = d[0].hypot(d[1]);
                if dist < best_m - settings.stall_min_progress_m {
                    best_m = dist;
                    last_progress_s = t;
                }
                // Near the goal only the yaw may still be turning: no stall there.
                if t - last_progress_s > settings.stall_time_s && dist > settings.xy_tolerance_m {
                    return Err(PlanError::NoValidPath(format!(
                        "the NMPC stalls at ({:.3}, {:.3}), {dist:.3} m from the goal",
                        state[0], state[1]
                    )));
                }
                let step = controller.control(&state, &goal, circles);
                times.push(step.solve_time_s);
                match step.outcome {
                    ControlOutcome::Solved => failures = 0,
                    ControlOutcome::Failed(_, why) => {
                        failures += 1;
                        if failures >= settings.max_consecutive_failures {
                            return Err(PlanError::NoValidPath(format!(
                                "{failures} consecutive failed solves at ({:.3}, {:.3}): {why}",
                                state[0], state[1]
                            )));
                        }
                    }
                }
                state = controller.model_step(&state, &step.wheels_rad_s);
                state[2] = wrap_angle(state[2]);
                poses.push(state);
                t += dt;
            }
        }
    }
}

fn within(p: &[f64; 3], goal: &[f64; 3], s: &PlanSettings) -> bool {
    let e = pose_error(p, goal);
    e[0].hypot(e[1]) <= s.xy_tolerance_m && e[2].abs() <= s.yaw_tolerance_rad
}

#[cfg(test)]
mod tests {
    use super::super::controller::NmpcController;
    use super::*;
    use crate::{Nmpc, NmpcSettings};
    use mecanum_base::MecanumGeometry;

    fn nmpc(horizon: usize) -> NmpcController {
        let g = MecanumGeometry::PAPER;
        let s = NmpcSettings {
            horizon,
            ..NmpcSettings::default()
        };
        NmpcController::new(Nmpc::new(s, g).expect("nmpc"))
    }

    const SIM1_START: [f64; 3] = [0.23, -1.37, 0.0];
    const SIM1_GOAL: [f64; 3] = [2.52, 0.79, 0.0];
    const SIM1_OBSTACLE: [[f64; 3]; 1] = [[1.0, 0.0, 1.0]];

    #[test]
    fn planner_ids() {
        assert_eq!(Planner::from_id(""), Ok(Planner::Rollout));
        assert_eq!(Planner::from_id("nmpc"), Ok(Planner::Rollout));
        assert_eq!(Planner::from_id("horizon"), Ok(Planner::Horizon));
        assert_eq!(Planner::from_id("route"), Ok(Planner::Route));
        let e = Planner::from_id("GridBased").expect_err("nav2's id is not ours");
        assert_eq!(e.code(), 201);
    }

    #[test]
    fn rollout_reaches_the_sim1_goal_clear_of_the_obstacle() {
        let mut c = nmpc(20);
        let s = PlanSettings::default();
        let plan = plan_path(&mut c, Planner::Rollout, SIM1_START, SIM1_GOAL, &SIM1_OBSTACLE, &s).expect("feasible");
        assert!(plan.reaches_goal);
        assert_eq!(plan.poses[0], SIM1_START);
        let last = plan.poses.last().expect("poses");
        assert!((last[0] - SIM1_GOAL[0]).hypot(last[1] - SIM1_GOAL[1]) <= s.xy_tolerance_m);
        assert_eq!(
            polyline_collision(&plan.poses, &SIM1_OBSTACLE, 0.2, s.collision_tolerance_m),
            None
        );
        assert_eq!(plan.solves, plan.poses.len() - 1);
    }

    #[test]
    fn occupied_goal_and_start_have_their_codes() {
        let mut c = nmpc(10);
        let s = PlanSettings::default();
        for planner in [Planner::Rollout, Planner::Horizon, Planner::Route] {
            let e = plan_path(&mut c, planner, SIM1_START, [1.1, 0.2, 0.0], &SIM1_OBSTACLE, &s).expect_err("occupied");
            assert_eq!(e.code(), 206, "{planner:?}: {e}");
            let e = plan_path(&mut c, planner, [1.0, -1.1, 0.0], SIM1_GOAL, &SIM1_OBSTACLE, &s).expect_err("occupied");
            assert_eq!(e.code(), 205, "{planner:?}: {e}");
        }
        let e = plan_path(&mut c, Planner::Route, [f64::NAN, 0.0, 0.0], SIM1_GOAL, &[], &s).expect_err("nan");
        assert_eq!(e.code(), 200);
    }

    #[test]
    fn horizon_returns_the_prediction() {
        let mut c = nmpc(10);
        let s = PlanSettings::default();
        let plan = plan_path(&mut c, Planner::Horizon, SIM1_START, SIM1_GOAL, &SIM1_OBSTACLE, &s).expect("solves");
        assert_eq!(plan.poses.len(), 11);
        assert_eq!(plan.solves, 1);
        // 10 steps of 0.2 s at <= 0.4 m/s cannot cover the 3.1 m to the goal.
        assert!(!plan.reaches_goal);
    }

    #[test]
    fn rollout_stalls_in_the_corridor_and_route_gets_through() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/paper_corridor.yaml");
        let sc = params::scenario::Scenario::load(&path).expect("corridor");
        let circles = sc.all_circles();
        let s = PlanSettings::default();
        let mut c = nmpc(20);
        let e = plan_path(&mut c, Planner::Rollout, sc.start, sc.goal, &circles, &s).expect_err("local minimum");
        assert!(matches!(e, PlanError::NoValidPath(_) | PlanError::Timeout(_)), "{e}");
        let plan = plan_path(&mut c, Planner::Route, sc.start, sc.goal, &circles, &s).expect("route");
        assert!(plan.reaches_goal);
        assert_eq!(plan.poses.first(), Some(&sc.start));
        assert_eq!(plan.poses.last(), Some(&sc.goal));
        assert_eq!(polyline_collision(&plan.poses, &circles, sc.robot.radius, 0.0), None);
        assert!(plan
            .poses
            .windows(2)
            .all(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]) <= s.route_spacing_m + 1e-9));
    }

    #[test]
    fn zero_budget_times_out() {
        let mut c = nmpc(10);
        let s = PlanSettings {
            time_budget_s: 1e-9,
            ..PlanSettings::default()
        };
        // The first solve alone takes longer than a nanosecond.
        let e = plan_path(&mut c, Planner::Rollout, SIM1_START, SIM1_GOAL, &SIM1_OBSTACLE, &s).expect_err("budget");
        assert_eq!(e.code(), 207);
    }
}
