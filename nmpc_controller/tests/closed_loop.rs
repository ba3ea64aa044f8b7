//! Closed-loop behaviour on the paper's scenarios: sim1 reaches its goal within the limits at
//! N = 10 and 20 (both SQP modes); the corridor, given all 49 circles, stalls at the inner corner
//! between obstacles 1 and 3 as the paper's own solver did, and along the global route it gets
//! there at the wheel limit. Clearances are over the executed path (segments between samples).

mod common;

use common::{closed_loop, closed_loop_along, scenario};
use nmpc_controller::route::{plan_route, RouteSettings};
use nmpc_controller::{Integrator, NmpcSettings, PathReference, SqpMode};

fn assert_reaches(horizon: usize, mode: SqpMode, integrator: Integrator) {
    let s = scenario("paper_sim1.yaml");
    let mut settings = NmpcSettings::from_scenario(&s);
    settings.horizon = horizon;
    settings.mode = mode;
    settings.integrator = integrator;
    let run = closed_loop(&s, settings);
    assert!(
        run.reached,
        "N={horizon} {mode:?}: not reached, last {:?}",
        run.states.last()
    );
    assert!(
        run.min_clearance_m >= -1e-6,
        "N={horizon} {mode:?}: clearance {}",
        run.min_clearance_m
    );
    assert!(
        run.max_abs_u <= 4.0 + 1e-6,
        "N={horizon} {mode:?}: |u| {}",
        run.max_abs_u
    );
    assert_eq!(run.fallbacks, 0, "N={horizon} {mode:?}");
}

#[test]
fn sim1_reaches_goal_n10_converged() {
    assert_reaches(10, SqpMode::Converged, Integrator::Euler);
}

#[test]
fn sim1_reaches_goal_n20_converged() {
    assert_reaches(20, SqpMode::Converged, Integrator::Euler);
}

#[test]
fn sim1_reaches_goal_n20_real_time_iteration() {
    assert_reaches(20, SqpMode::RealTimeIteration, Integrator::Euler);
}

#[test]
fn sim1_reaches_goal_n20_rk4() {
    assert_reaches(20, SqpMode::Converged, Integrator::Rk4);
}

#[test]
fn corridor_stalls_between_obstacles_1_and_3() {
    let s = scenario("paper_corridor.yaml");
    let settings = NmpcSettings::from_scenario(&s);
    assert_eq!(settings.horizon, 35);
    let run = closed_loop(&s, settings.clone());
    assert!(!run.reached);
    assert!(run.stalled, "expected a stall, last {:?}", run.states.last());
    assert!(run.min_clearance_m >= -1e-6, "clearance {}", run.min_clearance_m);
    assert!(run.max_abs_u <= 4.0 + 1e-6);
    // The stall point is in the pocket where obstacles 1 and 3 overlap: close to both surfaces.
    let last = run.states.last().expect("states");
    for (i, o) in [(1, s.obstacles[0]), (3, s.obstacles[2])] {
        let gap = (last[0] - o[0]).hypot(last[1] - o[1]) - o[2] - settings.robot_radius_m;
        assert!(gap < 0.25, "stall {last:?} is {gap} m from obstacle {i}");
    }
}

#[test]
fn obstacle_curvature_changes_iterations_not_the_solution() {
    let s = scenario("paper_sim1.yaml");
    let g = common::geometry(&s);
    let obstacles = nmpc_controller::Obstacles::from_scenario(&s);
    let mut plans = Vec::new();
    for curvature in [false, true] {
        let settings = NmpcSettings {
            obstacle_curvature: curvature,
            sqp_tolerance: 1e-7,
            sqp_kkt_tolerance: 0.0,
            max_sqp_iterations: 200,
            ..NmpcSettings::from_scenario(&s)
        };
        let mut nmpc = nmpc_controller::Nmpc::new(settings, g).expect("valid");
        let r = nmpc.step(s.start, s.goal, &obstacles);
        assert_eq!(r.status, nmpc_controller::StepStatus::Solved, "curvature {curvature}");
        plans.push((nmpc.predicted_inputs().to_vec(), r.sqp_iterations, r.cost));
    }
    let (a, b) = (&plans[0], &plans[1]);
    for (ua, ub) in a.0.iter().zip(&b.0) {
        for i in 0..4 {
            assert!((ua[i] - ub[i]).abs() < 1e-4, "{ua:?} vs {ub:?}");
        }
    }
    assert!((a.2 - b.2).abs() <= 1e-6 * a.2, "cost {} vs {}", a.2, b.2);
    assert!(
        b.1 < a.1,
        "curvature should need fewer SQP iterations: {} vs {}",
        b.1,
        a.1
    );
}

/// The global route of a scenario as a reference path (start yaw to goal yaw).
fn route_of(s: &params::scenario::Scenario) -> PathReference {
    let rs = RouteSettings {
        robot_radius_m: s.robot.radius,
        ..RouteSettings::default()
    };
    let r = plan_route([s.start[0], s.start[1]], [s.goal[0], s.goal[1]], &s.all_circles(), &rs).expect("route");
    PathReference::from_waypoints(&r.waypoints, s.start[2], s.goal[2]).expect("path")
}

#[test]
fn corridor_along_the_route_gets_there_at_the_wheel_limit() {
    let s = scenario("paper_corridor.yaml");
    let settings = NmpcSettings::from_scenario(&s);
    let route = route_of(&s);
    let run = closed_loop_along(&s, settings.clone(), Some(&route));
    let t = (run.states.len() - 1) as f64 * settings.dt_s;
    assert!(run.reached, "not reached, last {:?}", run.states.last());
    // Simulated time (deterministic): the route at the wheel-limited speed and then the goal
    // approach, against 72-77 s with the lookahead pose as the target.
    assert!(t <= 30.0, "{t} s for a {:.2} m route", route.length_m());
    assert!(
        run.max_abs_u >= 3.99 && run.max_abs_u <= 4.0 + 1e-6,
        "|u| {}",
        run.max_abs_u
    );
    assert!(run.min_clearance_m >= 0.0, "clearance {}", run.min_clearance_m);
    assert_eq!(run.fallbacks, 0);
}

#[test]
fn sim1_keeps_clear_between_the_samples() {
    // Without the continuous-time guard the chord between two samples on the circle cuts into it.
    let s = scenario("paper_sim1.yaml");
    let settings = NmpcSettings::from_scenario(&s);
    let guarded = closed_loop(&s, settings.clone());
    let sampled = closed_loop(
        &s,
        NmpcSettings {
            continuous_time_clearance: false,
            ..settings.clone()
        },
    );
    assert!(guarded.reached && sampled.reached);
    assert!(guarded.min_clearance_m >= 0.0, "guarded: {}", guarded.min_clearance_m);
    assert!(
        sampled.min_clearance_m < 0.0,
        "samples only: {}",
        sampled.min_clearance_m
    );
    // A margin on the known circles is kept on top.
    let margin = closed_loop(
        &s,
        NmpcSettings {
            obstacle_margin_m: 0.05,
            ..settings
        },
    );
    assert!(margin.reached);
    assert!(margin.min_clearance_m >= 0.05, "margin: {}", margin.min_clearance_m);
}
