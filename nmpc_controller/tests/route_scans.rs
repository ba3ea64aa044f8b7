//! The route planner on what the lasers see (issue 10, item 4): the paper's sim1 and corridor and
//! seeded random circle fields, scanned by mecanum_base's simulator and clustered by
//! obstacle_layer's core exactly as the stack wires them (default lasers and layer settings, no
//! known obstacles). From the start the lasers see only part of the world: the route is planned
//! on what is seen, the robot walks 0.1 m along it, scans again and re-plans. Checked: the first
//! route is sane, the walk reaches the goal, everything driven keeps the footprint clear of the
//! TRUE obstacles, and its length against the true shortest path (the exact planner on the true
//! obstacles with no margin, itself checked against an independent grid search).
//!
//! `cargo test -p nmpc_controller --test route_scans -- --nocapture` prints the figures.

mod route_support;

use nmpc_controller::route::{plan_route, RouteSettings};
use obstacle_layer::LayerSettings;
use route_support::{
    dist, grid_shortest, random_field, replanning_walk, sampled_route, LaserView, Rng, TrueWorld, Walk, P2,
};

const STEP_M: f64 = 0.1;
const SPEED_M_S: f64 = 0.4;
/// Nav2's default replanning rate (navigate_w_replanning_and_recovery.xml: 1 Hz).
const REPLAN_PERIOD_S: f64 = 1.0;

fn scenario(name: &str) -> params::scenario::Scenario {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios")
        .join(name);
    params::scenario::Scenario::load(&path).expect("scenario")
}

/// The true shortest path keeping `robot_radius_m` from every true surface (m).
fn true_shortest(world: &TrueWorld, start: P2, goal: P2, robot_radius_m: f64) -> f64 {
    let s = RouteSettings {
        robot_radius_m,
        margin_m: 0.0,
        merge_gap_m: 0.0,
        arc_tolerance_m: 1e-5,
        max_circles: 5000,
        time_budget_s: 30.0,
        ..RouteSettings::default()
    };
    plan_route(start, goal, &world.as_circles(), &s)
        .expect("the true world has a route")
        .length_m
}

/// Checks and prints one walk; returns (first route / shortest, driven / shortest).
fn check_walk(name: &str, world: &TrueWorld, walk: &Walk, shortest_m: f64, rr: f64) -> (f64, f64) {
    assert!(
        walk.reached,
        "{name}: the walk did not reach the goal: {:?}",
        walk.failures
    );
    let clearance = world.polyline_clearance(&walk.driven) - rr;
    assert!(
        clearance >= 0.0,
        "{name}: the driven path touches a true obstacle ({clearance:.4} m)"
    );
    // The first route: its first metre is clear of the true obstacles (what it goes through
    // beyond may not have been seen yet).
    let first_m: Vec<P2> = (0..=20)
        .map(|k| route_support::point_along(&walk.first.waypoints, k as f64 * 0.05))
        .collect();
    let first_clear = world.polyline_clearance(&first_m) - rr;
    assert!(
        first_clear >= 0.0,
        "{name}: the first route's first metre hits ({first_clear:.4} m)"
    );
    let first = walk.first.length_m / shortest_m;
    let driven = walk.driven_m() / shortest_m;
    // Re-plans converge: from some step on, every plan predicts the length finally driven
    // within 3 %, well before the goal.
    let steps = walk.driven.len() - 1;
    let settled = walk.settled_at(0.03);
    println!(
        "{name}: shortest {shortest_m:.3} m; first route {:.3} m ({first:.3}x); driven {:.3} m ({driven:.3}x) in {} \
         steps, {} re-plans ({} failed), settled after step {settled}; min clearance {clearance:.3} m; up to {} \
         circles",
        walk.first.length_m,
        walk.driven_m(),
        steps,
        walk.predicted_total_m.len() - 1,
        walk.failures.len(),
        walk.max_circles,
    );
    assert!(
        settled * 4 <= steps * 3,
        "{name}: re-plans settle only after step {settled} of {steps}"
    );
    assert!(walk.failures.is_empty(), "{name}: {:?}", walk.failures);
    (first, driven)
}

/// The stack's robot and the route settings for it.
fn settings(rr: f64) -> RouteSettings {
    RouteSettings {
        robot_radius_m: rr,
        ..RouteSettings::default()
    }
}

/// Plans and walks a scenario on its laser view; returns (first route / shortest, driven /
/// shortest) and the first route's number of merged shapes.
fn scenario_walk(file: &str, layer: LayerSettings, grid_box: [P2; 2], max_steps: usize) -> (f64, f64, usize) {
    let sc = scenario(file);
    let world = TrueWorld::from_scenario(&sc);
    let rr = sc.robot.radius;
    let (start, goal) = ([sc.start[0], sc.start[1]], [sc.goal[0], sc.goal[1]]);
    let shortest = true_shortest(&world, start, goal, rr);
    let grid = grid_shortest(&world, start, goal, rr, 0.02, grid_box[0], grid_box[1]).expect("grid route");
    assert!(
        grid >= shortest - 0.02 && grid <= shortest * 1.03,
        "{file}: grid {grid} vs exact {shortest}"
    );
    println!("{file}: true shortest {shortest:.3} m (exact), {grid:.3} m (2 cm grid, 16-connected)");
    let mut view = LaserView::new(&world, layer);
    let walk = replanning_walk(
        &mut view,
        sc.start,
        goal,
        &settings(rr),
        STEP_M,
        SPEED_M_S,
        REPLAN_PERIOD_S,
        max_steps,
    )
    .expect("first route");
    let (first, driven) = check_walk(file, &world, &walk, shortest, rr);
    (first, driven, walk.first.stats.shapes)
}

#[test]
fn sim1_from_scans_reaches_the_goal_around_the_real_obstacle() {
    // The r = 1 obstacle seen as a chain of r = 0.2 scan circles ...
    let sc = scenario("paper_sim1.yaml");
    let mut view = LaserView::new(&TrueWorld::from_scenario(&sc), LayerSettings::default());
    let seen = view.circles_at(sc.start, 0.0);
    assert!(seen.len() >= 5, "{seen:?}");
    // ... is routed around as one shape.
    let (first, driven, shapes) = scenario_walk(
        "paper_sim1.yaml",
        LayerSettings::default(),
        [[-1.5, -3.0], [4.0, 2.5]],
        200,
    );
    assert_eq!(shapes, 1, "one obstacle seen as one shape");
    assert!(first < 1.2 && driven < 1.2, "{first} {driven}");
}

#[test]
fn corridor_goal_is_inside_the_default_scan_cover() {
    // The corridor's goal is 0.303 m from the third obstacle's surface. The layer's default
    // scan circles (R = 0.2, centred on the surface) keep the footprint 0.4 m from their
    // centres: seen from nearby, the goal is occupied. (R = 0.1 is used below.)
    let sc = scenario("paper_corridor.yaml");
    let mut view = LaserView::new(&TrueWorld::from_scenario(&sc), LayerSettings::default());
    let seen = view.circles_at([5.4, 4.2, 1.57], 0.0);
    let e = plan_route([5.4, 4.2], [sc.goal[0], sc.goal[1]], &seen, &settings(sc.robot.radius)).expect_err("occupied");
    assert_eq!(e.code(), 206, "{e}");
}

#[test]
fn corridor_from_scans_reaches_the_goal() {
    // With R = 0.2 the scan circles over-approximate the surfaces by up to 0.2 m: the passage
    // under the first obstacle and the one east of the third close, and the goal is occupied
    // (above). R = 0.1 (more circles: up to 128) leaves them open.
    let layer = LayerSettings {
        safety_radius_m: 0.1,
        max_circles: 128,
        ..LayerSettings::default()
    };
    let (first, driven, _) = scenario_walk("paper_corridor.yaml", layer, [[-1.0, -0.5], [6.0, 6.0]], 300);
    // The first route takes the left channel, a dead end the lasers see only from 3 m closer.
    assert!(first < 1.0 && driven < 1.5, "{first} {driven}");
}

#[test]
fn random_fields_from_scans_reach_the_goal() {
    let rr = 0.2;
    // A route keeping 0.6 m from every surface exists: room for the footprint, the scan
    // circles' over-approximation (R = 0.2), the margin and the merge gap.
    let mut ratios = Vec::new();
    for seed in 1..=10u64 {
        let (world, start, goal) = random_field(seed, 14, 8.0, 2.5, 0.6);
        let shortest = true_shortest(&world, start, goal, rr);
        let mut view = LaserView::new(&world, LayerSettings::default());
        let walk = replanning_walk(
            &mut view,
            [start[0], start[1], 0.0],
            goal,
            &settings(rr),
            STEP_M,
            SPEED_M_S,
            REPLAN_PERIOD_S,
            300,
        )
        .expect("first route");
        let (first, driven) = check_walk(&format!("field {seed}"), &world, &walk, shortest, rr);
        ratios.push((first, driven));
    }
    let worst = ratios.iter().fold(0.0f64, |a, r| a.max(r.1));
    let mean = ratios.iter().map(|r| r.1).sum::<f64>() / ratios.len() as f64;
    println!("random fields: driven / shortest mean {mean:.3}, worst {worst:.3}");
    assert!(worst < 1.6, "{worst}");
}

#[test]
fn exact_route_is_never_longer_than_the_sampled_graph_and_keeps_the_keep_out() {
    let s = RouteSettings {
        merge_gap_m: 0.0,
        ..RouteSettings::default()
    };
    let keep = s.robot_radius_m + s.margin_m;
    let mut rng = Rng(0x5eed_1234_abcd);
    let (mut solved, mut worst) = (0, 0.0f64);
    for _ in 0..40 {
        let n = 3 + (rng.next() * 12.0) as usize;
        let circles: Vec<[f64; 3]> = (0..n)
            .map(|_| [rng.range(1.0, 7.0), rng.range(-2.5, 2.5), rng.range(0.05, 0.7)])
            .collect();
        let (start, goal) = ([0.0, rng.range(-1.0, 1.0)], [8.0, rng.range(-1.0, 1.0)]);
        let discs: Vec<(P2, f64)> = circles
            .iter()
            .map(|c| ([c[0], c[1]], c[2] + keep + s.arc_tolerance_m))
            .collect();
        if discs.iter().any(|&(c, r)| dist(c, start) <= r || dist(c, goal) <= r) {
            continue;
        }
        let world = TrueWorld {
            circles: circles.clone(),
            walls: Vec::new(),
        };
        let exact = plan_route(start, goal, &circles, &s);
        if let Ok(r) = &exact {
            let c = world.polyline_clearance(&r.waypoints);
            assert!(c >= keep - 1e-9, "clearance {c} < {keep}");
        }
        match (exact, sampled_route(start, goal, &discs, 48)) {
            (Ok(r), Some(b)) => {
                solved += 1;
                assert!(r.length_m <= b + 1e-9, "exact {} > sampled {b}", r.length_m);
                worst = worst.max(b / r.length_m);
            }
            (Ok(_), None) => {}
            (Err(e), Some(b)) => panic!("no exact route ({e}) but a sampled one of {b} m: {circles:?}"),
            (Err(e), None) => assert_eq!(e.code(), 208),
        }
    }
    println!("sampled (48 per disc) / exact: up to {worst:.4} over {solved} fields");
    assert!(solved >= 20, "{solved}");
    // 48 samples per disc cost ~0.2 % per corner; more means the exact route missed a shortcut.
    assert!(worst < 1.03, "{worst}");
}
