//! Shared closed-loop helper for the integration tests: the NMPC driving the same model as plant.
#![allow(dead_code, reason = "shared test helpers: each test binary uses some of them")]

use mecanum_base::MecanumGeometry;
use nmpc_controller::{
    plant_step, point_segment_distance, state_error, HorizonReference, Nmpc, NmpcSettings, Obstacles, PathReference,
    StepStatus,
};
use params::scenario::Scenario;
use std::path::Path;

pub fn scenario(name: &str) -> Scenario {
    Scenario::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios").join(name)).expect("scenario loads")
}

pub fn geometry(s: &Scenario) -> MecanumGeometry {
    MecanumGeometry::new(s.robot.r, s.robot.lx, s.robot.ly).expect("geometry")
}

pub struct Run {
    pub reached: bool,
    pub stalled: bool,
    pub states: Vec<[f64; 3]>,
    pub min_clearance_m: f64,
    pub max_abs_u: f64,
    pub fallbacks: usize,
}

/// Closed loop until reached, stalled (best distance not down by 1 cm over 5 s) or max_time.
pub fn closed_loop(s: &Scenario, settings: NmpcSettings) -> Run {
    closed_loop_along(s, settings, None)
}

/// [`closed_loop`], tracking `route` at the wheel limit when given. `min_clearance_m` is over
/// the executed path: the straight segments between the samples (the Euler plant).
pub fn closed_loop_along(s: &Scenario, settings: NmpcSettings, route: Option<&PathReference>) -> Run {
    let g = geometry(s);
    let mut nmpc = Nmpc::new(settings.clone(), g).expect("valid settings");
    let obstacles = Obstacles::from_scenario(s);
    let clearance = |a: &[f64; 3], b: &[f64; 3]| {
        obstacles
            .circles
            .iter()
            .map(|c| {
                point_segment_distance([c.x_m, c.y_m], [a[0], a[1]], [b[0], b[1]])
                    - c.radius_m
                    - settings.robot_radius_m
            })
            .fold(f64::INFINITY, f64::min)
    };
    let (mut progress_m, mut reference) = (0.0, HorizonReference::default());
    let mut x = s.start;
    let mut run = Run {
        reached: false,
        stalled: false,
        states: vec![x],
        min_clearance_m: clearance(&x, &x),
        max_abs_u: 0.0,
        fallbacks: 0,
    };
    let window = (5.0 / settings.dt_s).round() as usize;
    let mut best_hist = Vec::new();
    for _ in 0..(s.max_time / settings.dt_s).round() as usize {
        let e = state_error(&x, &s.goal);
        let d = e[0].hypot(e[1]);
        if d <= s.tolerance.xy && e[2].abs() <= s.tolerance.yaw {
            run.reached = true;
            break;
        }
        let best = best_hist.last().copied().unwrap_or(f64::INFINITY).min(d + e[2].abs());
        best_hist.push(best);
        if best_hist.len() > window && best_hist[best_hist.len() - 1 - window] - best < 0.01 {
            run.stalled = true;
            break;
        }
        let r = match route {
            Some(path) => {
                progress_m = path.project([x[0], x[1]], progress_m, 1.0);
                path.horizon(progress_m, &settings, &g, 1.0, &mut reference)
                    .expect("speed fraction in range");
                nmpc.step_tracking(x, &reference.states, &reference.inputs, &obstacles)
            }
            None => nmpc.step(x, s.goal, &obstacles),
        };
        if let StepStatus::Fallback(_) = r.status {
            run.fallbacks += 1;
        }
        run.max_abs_u = r.command_rad_s.iter().fold(run.max_abs_u, |m, v| m.max(v.abs()));
        let next = plant_step(&g, settings.integrator, settings.dt_s, &x, &r.command_rad_s);
        run.min_clearance_m = run.min_clearance_m.min(clearance(&x, &next));
        x = next;
        run.states.push(x);
    }
    run
}
