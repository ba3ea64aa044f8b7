//! Unit tests of the route planner: optimality against closed forms, the keep-out on every
//! segment, merged shapes, the ends, the bounds. (Random fields against a sampled visibility
//! graph and laser scans: tests/route_scans.rs.)

use super::geometry::seg_dist2;
use super::*;

/// Smallest `distance(segment, centre) - r` over every segment and circle (m).
fn clearance(route: &Route, circles: &[[f64; 3]]) -> f64 {
    route
        .waypoints
        .windows(2)
        .flat_map(|w| {
            circles
                .iter()
                .map(move |c| seg_dist2(w[0], w[1], [c[0], c[1]]).sqrt() - c[2])
        })
        .fold(f64::INFINITY, f64::min)
}

fn keep(s: &RouteSettings) -> f64 {
    s.robot_radius_m + s.margin_m
}

/// Shortest path around one disc of radius `k` between two points at distance `d` from its
/// centre on opposite sides (tangent, arc, tangent).
fn around_one(d: f64, k: f64) -> f64 {
    let tangent = (d * d - k * k).sqrt();
    let arc = k * (std::f64::consts::PI - 2.0 * (k / d).acos());
    2.0 * tangent + arc
}

#[test]
fn free_space_is_a_straight_line() {
    let r = plan_route([0.0, 0.0], [3.0, 4.0], &[], &RouteSettings::default()).expect("route");
    assert_eq!(r.waypoints, vec![[0.0, 0.0], [3.0, 4.0]]);
    assert!((r.length_m - 5.0).abs() < 1e-12);
    let same = plan_route([1.0, 1.0], [1.0, 1.0], &[], &RouteSettings::default()).expect("route");
    assert_eq!(same.waypoints, vec![[1.0, 1.0], [1.0, 1.0]]);
}

#[test]
fn goes_around_a_circle_on_the_exact_shortest_path() {
    let s = RouteSettings::default();
    let circles = [[1.0, 0.0, 0.5]];
    let r = plan_route([-1.0, 0.0], [3.0, 0.0], &circles, &s).expect("route");
    assert!(
        clearance(&r, &circles) >= keep(&s) - 1e-9,
        "{}",
        clearance(&r, &circles)
    );
    // The exact optimum around the disc grown by the arc tolerance; the polyline's chords are a
    // little shorter than its arc.
    let optimum = around_one(2.0, 0.5 + keep(&s) + s.arc_tolerance_m);
    assert!(
        r.length_m <= optimum + 1e-9 && r.length_m > optimum - 1e-3,
        "{} vs {optimum}",
        r.length_m
    );
}

#[test]
fn a_wall_of_scan_circles_is_passed_at_its_end() {
    // The laser's view of a wall: r = 0.2 circles 0.4 apart from y = -1.4 to y = 1.4.
    let s = RouteSettings::default();
    let wall: Vec<[f64; 3]> = (0..8).map(|k| [1.0, -1.4 + 0.4 * k as f64, 0.2]).collect();
    let r = plan_route([0.0, 0.0], [2.0, 0.0], &wall, &s).expect("route");
    assert!(clearance(&r, &wall) >= keep(&s) - 1e-9);
    assert_eq!(r.stats.shapes, 1);
    // Around an end: over y = 1.4 + 0.7 (or under -1.4 - 0.7), tangent to the end circle.
    let ymax = r.waypoints.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
    assert!(ymax > 1.4 + 0.2 + keep(&s) - 1e-6, "{ymax}");
    // The shortest way round: two tangents to the end disc and its arc between them.
    let k = 0.2 + keep(&s) + s.arc_tolerance_m;
    let c: [f64; 2] = [1.0, 1.4];
    let d = (1.0f64 + 1.4 * 1.4).sqrt();
    let t = (d * d - k * k).sqrt();
    // angle at the centre between the two tangent points
    let to_start = (-c[1]).atan2(-c[0]);
    let to_goal = (-c[1]).atan2(1.0);
    let between = (to_goal - to_start).abs();
    let arc = k * (std::f64::consts::TAU - between - 2.0 * (k / d).acos());
    let optimum = 2.0 * t + arc;
    // 14 chords on the 1.25 m arc are 1.7 mm shorter than it.
    assert!(
        r.length_m <= optimum + 1e-9 && r.length_m > optimum - 3e-3,
        "{} vs {optimum}",
        r.length_m
    );
}

#[test]
fn a_narrow_gap_is_closed_a_wide_one_is_used() {
    let s = RouteSettings::default();
    // keep-outs of 0.502 (with the arc tolerance): centres 1.034 apart leave a 0.03 m gap.
    let pair = [[1.0, -0.517, 0.2], [1.0, 0.517, 0.2]];
    let r = plan_route([0.0, 0.0], [2.0, 0.0], &pair, &s).expect("route");
    assert!(r.waypoints.len() > 2, "went through the gap: {:?}", r.waypoints);
    assert_eq!(r.stats.bridges, 1);
    let open = RouteSettings {
        merge_gap_m: 0.0,
        ..s.clone()
    };
    let r = plan_route([0.0, 0.0], [2.0, 0.0], &pair, &open).expect("route");
    assert_eq!(r.waypoints, vec![[0.0, 0.0], [2.0, 0.0]]);
}

#[test]
fn enclosed_goal_has_no_route() {
    let ring: Vec<[f64; 3]> = (0..24)
        .map(|k| {
            let a = k as f64 * std::f64::consts::PI / 12.0;
            [2.0 * a.cos(), 2.0 * a.sin(), 0.3]
        })
        .collect();
    let err = plan_route([5.0, 0.0], [0.0, 0.0], &ring, &RouteSettings::default()).expect_err("enclosed");
    assert!(matches!(err, RouteError::NoRoute { circles: 24, shapes: 1 }), "{err}");
    assert_eq!(err.code(), 208);
}

#[test]
fn occupied_ends_are_named_with_the_depth() {
    let circles = [[0.0, 0.0, 1.0]];
    let s = RouteSettings::default();
    let e = plan_route([0.5, 0.0], [5.0, 0.0], &circles, &s).expect_err("start inside");
    match e {
        RouteError::StartOccupied { index, depth_m, .. } => {
            assert_eq!(index, 0);
            assert!((depth_m - 0.7).abs() < 1e-12);
        }
        other => panic!("{other}"),
    }
    assert_eq!(e.code(), 205);
    assert!(e.to_string().contains("0.7000 m inside"), "{e}");
    let e = plan_route([5.0, 0.0], [1.1, 0.0], &circles, &s).expect_err("goal inside");
    assert!(
        matches!(e, RouteError::GoalOccupied { index: 0, depth_m, .. } if (depth_m - 0.1).abs() < 1e-12),
        "{e}"
    );
    assert_eq!(e.code(), 206);
    let e = plan_route([f64::NAN, 0.0], [5.0, 0.0], &circles, &s).expect_err("nan");
    assert_eq!(e.code(), 200);
    assert!(e.to_string().contains("start[0]"), "{e}");
    let e = plan_route([0.0, 0.0], [5.0, 0.0], &[[3.0, 0.0, -1.0]], &s).expect_err("radius");
    assert!(e.to_string().contains("obstacle 0"), "{e}");
}

#[test]
fn a_start_a_hair_inside_leaves_without_getting_closer() {
    // Stopped 0.1 mm inside the footprint keep-out after a cancel (issue 11).
    let circles = [[0.0, 0.0, 1.0], [0.0, 2.6, 0.2]];
    let s = RouteSettings::default();
    let d0 = 1.2 - 1e-4;
    let start = [d0, 0.0];
    let r = plan_route(start, [-3.0, 0.5], &circles, &s).expect("leaves");
    assert_eq!(r.waypoints[0], start);
    let closest = r
        .waypoints
        .windows(2)
        .map(|w| seg_dist2(w[0], w[1], [0.0, 0.0]).sqrt())
        .fold(f64::INFINITY, f64::min);
    assert!(closest >= d0 - s.arc_tolerance_m - 1e-6, "{closest} < {d0}");
    // the other circle keeps its full keep-out
    let other = r
        .waypoints
        .windows(2)
        .map(|w| seg_dist2(w[0], w[1], [0.0, 2.6]).sqrt())
        .fold(f64::INFINITY, f64::min);
    assert!(other >= 0.2 + keep(&s) - 1e-9, "{other}");
    // 3 cm inside is beyond the 2 cm tolerance
    let e = plan_route([1.17, 0.0], [-3.0, 0.5], &circles, &s).expect_err("too deep");
    assert!(matches!(e, RouteError::StartOccupied { index: 0, .. }), "{e}");
}

#[test]
fn start_in_the_margin_band_can_leave() {
    let circles = [[0.0, 0.0, 1.0]];
    let s = RouteSettings::default();
    // 1.25 from the centre: outside footprint contact (1.2) but inside the margin (1.3).
    let r = plan_route([1.25, 0.0], [-4.0, 0.0], &circles, &s).expect("route");
    assert_eq!(r.waypoints.first(), Some(&[1.25, 0.0]));
    assert_eq!(r.waypoints.last(), Some(&[-4.0, 0.0]));
    assert!(clearance(&r, &circles) >= 0.25 - s.arc_tolerance_m - 1e-6);
    // A goal in the margin band is reached too.
    let r = plan_route([-4.0, 0.0], [1.25, 0.0], &circles, &s).expect("route");
    assert_eq!(r.waypoints.last(), Some(&[1.25, 0.0]));
}

#[test]
fn corridor_route_clears_every_circle() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/paper_corridor.yaml");
    let sc = params::scenario::Scenario::load(&path).expect("corridor scenario");
    let circles = sc.all_circles();
    let s = RouteSettings {
        robot_radius_m: sc.robot.radius,
        ..RouteSettings::default()
    };
    let start = [sc.start[0], sc.start[1]];
    let goal = [sc.goal[0], sc.goal[1]];
    let r = plan_route(start, goal, &circles, &s).expect("corridor has a route");
    assert_eq!(r.waypoints.first(), Some(&start));
    assert_eq!(r.waypoints.last(), Some(&goal));
    assert!(r.waypoints.len() > 2);
    assert!(clearance(&r, &circles) >= keep(&s) - 1e-9, "{:?}", r.waypoints);
    let polyline: f64 = r.waypoints.windows(2).map(|w| dist(w[0], w[1])).sum();
    assert!((polyline - r.length_m).abs() < 1e-9);
}

#[test]
fn poses_are_spaced_and_turn_the_short_way() {
    let s = RouteSettings::default();
    let r = plan_route([0.0, 0.0], [2.0, 0.0], &[[1.0, 0.0, 0.3]], &s).expect("route");
    let poses = r.poses(3.0, -3.0, &s).expect("poses");
    assert_eq!(poses[0][..2], [0.0, 0.0]);
    assert_eq!(*poses.last().expect("poses"), [2.0, 0.0, -3.0]);
    assert!(poses
        .windows(2)
        .all(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]) <= s.spacing_m + 1e-9));
    // from 3 to -3 rad the short way goes through pi
    assert!(poses.iter().all(|p| p[2].abs() >= 3.0 - 1e-9), "{poses:?}");
}

#[test]
fn bounds_are_checked_before_the_work() {
    let s = RouteSettings::default();
    let e = plan_route([0.0, 0.0], [1e9, 0.0], &[], &s).expect_err("far");
    assert!(matches!(e, RouteError::GoalTooFar { .. }), "{e}");
    assert_eq!(e.code(), 204);
    assert!(e.to_string().contains("max_goal_distance_m = 1000"), "{e}");
    // Within the distance bound but beyond the poses bound.
    let few = RouteSettings {
        max_poses: 50,
        ..s.clone()
    };
    let e = plan_route([0.0, 0.0], [10.0, 0.0], &[], &few).expect_err("poses");
    assert!(e.to_string().contains("max_poses = 50"), "{e}");
    assert_eq!(e.code(), 208);
    let many: Vec<[f64; 3]> = (0..501).map(|k| [k as f64, 5.0, 0.1]).collect();
    let e = plan_route([0.0, 0.0], [1.0, 0.0], &many, &s).expect_err("circles");
    assert!(e.to_string().contains("max_circles = 500"), "{e}");
    let hurry = RouteSettings {
        time_budget_s: 1e-9,
        ..s.clone()
    };
    let e = plan_route([0.0, 0.0], [10.0, 0.0], &many[..500], &hurry).expect_err("time");
    assert!(matches!(e, RouteError::Timeout { .. }), "{e}");
    assert_eq!(e.code(), 207);
    let bad = RouteSettings {
        spacing_m: 0.0,
        ..s.clone()
    };
    let e = plan_route([0.0, 0.0], [1.0, 0.0], &[], &bad).expect_err("settings");
    assert!(e.to_string().contains("spacing_m"), "{e}");
}

#[test]
fn replanning_keeps_the_previous_route_unless_it_is_blocked() {
    let s = RouteSettings::default();
    let (start, goal) = ([0.0, 0.0], [4.0, 0.0]);
    // A disc straight ahead: both ways round are equally long; the planner picks one.
    let first = plan_route(start, goal, &[[2.0, 0.0, 0.5]], &s).expect("route");
    let side = first.waypoints[1][1].signum();
    // Seen again 3 cm towards that side (a re-clustered scan circle): the other way is now
    // shorter, but the previous route still clears it by the footprint and half the margin.
    let moved = [[2.0, 0.03 * side, 0.5]];
    let fresh = plan_route(start, goal, &moved, &s).expect("route");
    assert_eq!(fresh.waypoints[1][1].signum(), -side);
    let kept = replan_route(Some(&first), start, goal, &moved, &s).expect("route");
    assert_eq!(kept.waypoints, first.waypoints);
    // Grown onto the previous route: re-planned.
    let grown = [[2.0, 0.0, 0.9]];
    let r = replan_route(Some(&first), start, goal, &grown, &s).expect("route");
    assert_eq!(r, plan_route(start, goal, &grown, &s).expect("route"));
    // Half-way along, the rest of the previous route is kept from where the robot is.
    let mid = first.waypoints[first.waypoints.len() / 2];
    let r = replan_route(Some(&first), mid, goal, &moved, &s).expect("route");
    assert_eq!(r.waypoints[0], mid);
    assert!(r.length_m < first.length_m * 0.7);
    // A route to another goal is not reused.
    let r = replan_route(Some(&first), start, [4.0, 1.5], &moved, &s).expect("route");
    assert_eq!(r, plan_route(start, [4.0, 1.5], &moved, &s).expect("route"));
}
