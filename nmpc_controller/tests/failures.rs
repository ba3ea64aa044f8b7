//! Typed failures and safe commands: invalid settings name their field, bad inputs and
//! infeasible problems come back as `StepStatus::Fallback` with the shifted previous plan, then
//! zero; settings can be retuned at run time.

mod common;

use common::{geometry, scenario};
use mecanum_base::MecanumGeometry;
use nmpc_controller::{
    plant_step, wrap_angle, Circle, Nmpc, NmpcSettings, Obstacles, SettingsError, SolveError, SqpMode, StepStatus,
};

fn paper_geometry() -> MecanumGeometry {
    MecanumGeometry::PAPER
}

fn field_of(e: SettingsError) -> String {
    match e {
        SettingsError::OutOfRange { field, .. } => field,
        other => panic!("unexpected {other:?}"),
    }
}

#[test]
fn invalid_settings_name_the_field_and_range() {
    let d = NmpcSettings::default();
    let cases: Vec<(NmpcSettings, &str)> = vec![
        (
            NmpcSettings {
                horizon: 0,
                ..d.clone()
            },
            "horizon",
        ),
        (NmpcSettings { dt_s: 0.0, ..d.clone() }, "dt_s"),
        (
            NmpcSettings {
                dt_s: f64::NAN,
                ..d.clone()
            },
            "dt_s",
        ),
        (
            NmpcSettings {
                q: [1.0, -1.0, 1.0],
                ..d.clone()
            },
            "q[1]",
        ),
        (
            NmpcSettings {
                r: [1.0, 1.0, 0.0, 1.0],
                ..d.clone()
            },
            "r[2]",
        ),
        (
            NmpcSettings {
                p: [1.0, 1.0, f64::INFINITY],
                ..d.clone()
            },
            "p[2]",
        ),
        (
            NmpcSettings {
                u_min_rad_s: 1.0,
                u_max_rad_s: 4.0,
                ..d.clone()
            },
            "u_min_rad_s",
        ),
        (
            NmpcSettings {
                u_min_rad_s: 0.0,
                u_max_rad_s: 0.0,
                ..d.clone()
            },
            "u_min_rad_s",
        ),
        (
            NmpcSettings {
                robot_radius_m: -0.1,
                ..d.clone()
            },
            "robot_radius_m",
        ),
        (
            NmpcSettings {
                safety_radius_m: -1.0,
                ..d.clone()
            },
            "safety_radius_m",
        ),
        (
            NmpcSettings {
                max_sqp_iterations: 0,
                ..d.clone()
            },
            "max_sqp_iterations",
        ),
        (
            NmpcSettings {
                sqp_tolerance: 0.0,
                ..d.clone()
            },
            "sqp_tolerance",
        ),
        (
            NmpcSettings {
                obstacle_slots_per_stage: 0,
                ..d.clone()
            },
            "obstacle_slots_per_stage",
        ),
        (
            NmpcSettings {
                sqp_kkt_tolerance: -1e-3,
                ..d.clone()
            },
            "sqp_kkt_tolerance",
        ),
        (
            NmpcSettings {
                obstacle_margin_m: -0.01,
                ..d.clone()
            },
            "obstacle_margin_m",
        ),
        (
            NmpcSettings {
                obstacle_margin_m: f64::NAN,
                ..d.clone()
            },
            "obstacle_margin_m",
        ),
    ];
    for (s, field) in cases {
        let err = s.validate().expect_err(field);
        let msg = err.to_string();
        assert!(msg.contains("allowed"), "{msg}");
        assert_eq!(field_of(err), field);
        let err = Nmpc::new(s, paper_geometry()).err().expect("new rejects");
        assert!(err.to_string().contains(field), "{err}");
    }
}

#[test]
fn set_settings_keeps_old_on_error_and_retunes_live() {
    let mut nmpc = Nmpc::new(NmpcSettings::default(), paper_geometry()).expect("valid");
    let bad = NmpcSettings {
        horizon: 0,
        ..NmpcSettings::default()
    };
    assert!(nmpc.set_settings(bad).is_err());
    assert_eq!(nmpc.settings(), &NmpcSettings::default());

    let obstacles = Obstacles::from_circles(&[[1.0, 0.0, 1.0]]);
    let goal = [2.52, 0.79, 0.0];
    let r = nmpc.step([0.23, -1.37, 0.0], goal, &obstacles);
    assert_eq!(r.status, StepStatus::Solved);
    // Retune weights (same pattern, updated in place) and then the horizon (rebuild).
    let mut s = NmpcSettings {
        q: [100.0, 100.0, 10.0],
        u_max_rad_s: 2.0,
        ..NmpcSettings::default()
    };
    nmpc.set_settings(s.clone()).expect("weights");
    let r = nmpc.step([0.25, -1.35, 0.0], goal, &obstacles);
    assert!(r.status.has_plan());
    assert!(r.command_rad_s.iter().all(|u| *u <= 2.0));
    s.horizon = 10;
    nmpc.set_settings(s.clone()).expect("horizon");
    let r = nmpc.step([0.27, -1.33, 0.0], goal, &obstacles);
    assert!(r.status.has_plan());
    assert_eq!(nmpc.predicted_states().len(), 11);
    assert_eq!(nmpc.predicted_inputs().len(), 10);
    s.horizon = 30;
    nmpc.set_settings(s).expect("horizon");
    let r = nmpc.step([0.29, -1.31, 0.0], goal, &obstacles);
    assert!(r.status.has_plan());
    assert_eq!(nmpc.predicted_states().len(), 31);
}

/// Drives a few good steps, then returns the controller, state and the plan's inputs.
fn warmed_up() -> (Nmpc, [f64; 3], Vec<[f64; 4]>) {
    let g = paper_geometry();
    let s = NmpcSettings::default();
    let mut nmpc = Nmpc::new(s.clone(), g).expect("valid");
    let obstacles = Obstacles::from_circles(&[[1.0, 0.0, 1.0]]);
    let mut x = [0.23, -1.37, 0.0];
    for _ in 0..3 {
        let r = nmpc.step(x, [2.52, 0.79, 0.0], &obstacles);
        assert!(r.status.has_plan());
        x = plant_step(&g, s.integrator, s.dt_s, &x, &r.command_rad_s);
    }
    let plan = nmpc.predicted_inputs().to_vec();
    (nmpc, x, plan)
}

#[test]
fn nan_state_is_rejected_with_the_shifted_plan_then_zero() {
    let (mut nmpc, _, plan) = warmed_up();
    let n = plan.len();
    let obstacles = Obstacles::default();
    for k in 1..=n + 2 {
        let r = nmpc.step([f64::NAN, 0.0, 0.0], [2.52, 0.79, 0.0], &obstacles);
        match &r.status {
            StepStatus::Fallback(SolveError::InvalidInput(m)) => assert!(m.contains("state[0]"), "{m}"),
            other => panic!("step {k}: {other:?}"),
        }
        let expect = plan.get(k).copied().unwrap_or([0.0; 4]);
        assert_eq!(r.command_rad_s, expect, "fallback step {k}");
        assert!(r.cost.is_nan());
    }
}

#[test]
fn bad_tracking_references_are_rejected_with_the_shifted_plan() {
    let (mut nmpc, x, plan) = warmed_up();
    let n = plan.len();
    let obstacles = Obstacles::from_circles(&[[1.0, 0.0, 1.0]]);
    let states = vec![[2.52, 0.79, 0.0]; n + 1];
    let inputs = vec![[0.0; 4]; n];
    let mut nan_state = states.clone();
    nan_state[3][1] = f64::NAN;
    let mut inf_input = inputs.clone();
    inf_input[2][0] = f64::INFINITY;
    type Case<'a> = (&'a [[f64; 3]], &'a [[f64; 4]], &'a str);
    let cases: [Case; 4] = [
        (&states[..n], &inputs, "the horizon needs"),
        (&states, &inputs[..1], "the horizon needs"),
        (&nan_state, &inputs, "reference state 3"),
        (&states, &inf_input, "reference input 2"),
    ];
    for (k, (st, inp, what)) in cases.into_iter().enumerate() {
        let r = nmpc.step_tracking(x, st, inp, &obstacles);
        match &r.status {
            StepStatus::Fallback(SolveError::InvalidInput(m)) => assert!(m.contains(what), "{m}"),
            other => panic!("case {k}: {other:?}"),
        }
        assert_eq!(r.command_rad_s, plan[k + 1], "case {k}: the shifted plan");
    }
    // Every reference at the goal with zero inputs is the goal step itself.
    let mut a = Nmpc::new(NmpcSettings::default(), paper_geometry()).expect("valid");
    let mut b = Nmpc::new(NmpcSettings::default(), paper_geometry()).expect("valid");
    let ra = a.step(x, [2.52, 0.79, 0.0], &obstacles);
    let rb = b.step_tracking(x, &states, &inputs, &obstacles);
    assert_eq!(ra.command_rad_s, rb.command_rad_s);
    assert_eq!(ra.cost, rb.cost);
}

#[test]
fn cold_start_failure_commands_zero() {
    let mut nmpc = Nmpc::new(NmpcSettings::default(), paper_geometry()).expect("valid");
    let r = nmpc.step([0.0, f64::INFINITY, 0.0], [1.0, 0.0, 0.0], &Obstacles::default());
    assert!(matches!(r.status, StepStatus::Fallback(SolveError::InvalidInput(_))));
    assert_eq!(r.command_rad_s, [0.0; 4]);
    let r = nmpc.step([0.0, 0.0, 0.0], [1.0, f64::NAN, 0.0], &Obstacles::default());
    assert!(matches!(&r.status, StepStatus::Fallback(SolveError::InvalidInput(m)) if m.contains("goal[1]")));
    let bad = Obstacles {
        circles: vec![Circle {
            x_m: 1.0,
            y_m: 1.0,
            radius_m: -0.5,
        }],
        points: vec![],
    };
    let r = nmpc.step([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], &bad);
    assert!(matches!(&r.status, StepStatus::Fallback(SolveError::InvalidInput(m)) if m.contains("circles[0]")));
}

#[test]
fn goal_inside_obstacle_is_typed() {
    let (mut nmpc, x, plan) = warmed_up();
    // Goal 0.1 m outside the circle surface: inside the footprint-inflated circle.
    let obstacles = Obstacles::from_circles(&[[1.0, 0.0, 1.0]]);
    let r = nmpc.step(x, [2.1, 0.0, 0.0], &obstacles);
    match r.status {
        StepStatus::Fallback(SolveError::GoalInObstacle { clearance_m }) => {
            assert!((clearance_m + 0.1).abs() < 1e-9, "{clearance_m}")
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(r.command_rad_s, plan[1]);
    // Laser points count too (safety radius).
    let pts = Obstacles {
        circles: vec![],
        points: vec![[3.0, 3.0]],
    };
    let r = nmpc.step(x, [3.1, 3.0, 0.0], &pts);
    assert!(matches!(
        r.status,
        StepStatus::Fallback(SolveError::GoalInObstacle { .. })
    ));
}

#[test]
fn start_deep_inside_an_obstacle_is_infeasible_not_a_panic() {
    let mut nmpc = Nmpc::new(NmpcSettings::default(), paper_geometry()).expect("valid");
    // 0.5 m deep: one step of at most 0.4 m/s * 0.2 s cannot get out.
    let obstacles = Obstacles::from_circles(&[[0.0, 0.0, 1.0]]);
    let r = nmpc.step([0.5, 0.0, 0.0], [3.0, 0.0, 0.0], &obstacles);
    assert_eq!(r.status, StepStatus::Fallback(SolveError::Infeasible));
    assert_eq!(r.command_rad_s, [0.0; 4]);
    // The controller keeps working afterwards.
    let r = nmpc.step([1.5, 0.0, 0.0], [3.0, 0.0, 0.0], &obstacles);
    assert_eq!(r.status, StepStatus::Solved);
}

#[test]
fn yaw_turns_the_short_way_across_pi() {
    let g = paper_geometry();
    for mode in [SqpMode::Converged, SqpMode::RealTimeIteration] {
        let s = NmpcSettings {
            mode,
            ..NmpcSettings::default()
        };
        let mut nmpc = Nmpc::new(s.clone(), g).expect("valid");
        // From +3.0 rad to -3.0 rad: the short way is +0.283 rad through pi, not -6 rad.
        let mut x = [0.0, 0.0, 3.0];
        let goal = [0.0, 0.0, -3.0];
        let mut travelled = 0.0;
        for _ in 0..100 {
            let r = nmpc.step(x, goal, &Obstacles::default());
            assert!(r.status.has_plan());
            let next = plant_step(&g, s.integrator, s.dt_s, &x, &r.command_rad_s);
            travelled += (next[2] - x[2]).abs();
            // Keep the measured yaw wrapped, as odometry reports it.
            x = [next[0], next[1], wrap_angle(next[2])];
        }
        assert!(wrap_angle(x[2] - goal[2]).abs() < 0.01, "{mode:?}: {x:?}");
        assert!(travelled < 0.4, "{mode:?}: turned {travelled} rad");
    }
}

#[test]
fn laser_points_keep_the_safety_radius_in_every_predicted_state() {
    let g = paper_geometry();
    let s = NmpcSettings {
        safety_radius_m: 0.4,
        ..NmpcSettings::default()
    };
    let mut nmpc = Nmpc::new(s.clone(), g).expect("valid");
    // A short wall of points across the straight path (goal off-centre: a symmetric trap would
    // stall this local controller, which is the behaviour tree's business).
    let points: Vec<[f64; 2]> = (0..5).map(|i| [1.0, -0.2 + 0.1 * i as f64]).collect();
    let obstacles = Obstacles {
        circles: vec![],
        points: points.clone(),
    };
    let mut x = [0.0, 0.0, 0.0];
    for _ in 0..60 {
        let r = nmpc.step(x, [2.0, 0.5, 0.0], &obstacles);
        assert!(r.status.has_plan(), "{:?}", r.status);
        for p in nmpc.predicted_states() {
            for l in &points {
                assert!((p[0] - l[0]).hypot(p[1] - l[1]) >= 0.4 - 1e-6, "{p:?} near {l:?}");
            }
        }
        x = plant_step(&g, s.integrator, s.dt_s, &x, &r.command_rad_s);
    }
    assert!(x[0] > 1.0, "went past the points: {x:?}");
}

#[test]
fn scenario_constructor_matches_file() {
    let s = scenario("paper_sim1.yaml");
    let nmpc = Nmpc::from_scenario(&s).expect("valid");
    assert_eq!(nmpc.settings().horizon, 20);
    assert_eq!(nmpc.settings().q, [200.0, 200.0, 1000.0]);
    assert_eq!(nmpc.geometry(), &geometry(&s));
}

#[test]
fn horizon_one_and_iteration_limit_are_handled() {
    let g = paper_geometry();
    let obstacles = Obstacles::from_circles(&[[1.0, 0.0, 1.0]]);
    let s = NmpcSettings {
        horizon: 1,
        ..NmpcSettings::default()
    };
    let mut nmpc = Nmpc::new(s, g).expect("valid");
    let r = nmpc.step([0.23, -1.37, 0.0], [2.52, 0.79, 0.0], &obstacles);
    assert!(r.status.has_plan(), "{:?}", r.status);
    assert_eq!(nmpc.predicted_states().len(), 2);
    // Converged mode with a single allowed iteration from a cold start cannot meet the tolerance.
    let s = NmpcSettings {
        max_sqp_iterations: 1,
        ..NmpcSettings::default()
    };
    let mut nmpc = Nmpc::new(s, g).expect("valid");
    let r = nmpc.step([0.23, -1.37, 0.0], [2.52, 0.79, 0.0], &obstacles);
    assert_eq!(r.status, StepStatus::NotConverged);
    assert_eq!(r.sqp_iterations, 1);
    assert!(r.step_norm > 1e-3);
    assert!(r.command_rad_s.iter().all(|u| u.abs() <= 4.0));
}
