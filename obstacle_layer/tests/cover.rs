//! Property tests of the obstacle layer's promises: every return within d_max of the base is
//! covered by a published circle (within R + 1e-9 m of its centre, or inside a known circle it was
//! merged into, within merge_tolerance_m) unless the bound was hit, for any beam count, field of
//! view up to a full turn, either sign of increment and any laser pose; whatever order scans of a
//! laser arrive in, the newest one's returns stay covered; NaN, inf and ranges outside
//! [range_min, range_max) never become obstacles.

use obstacle_layer::{Circle, LayerError, LayerSettings, ObstacleLayer, Pose2D, ScanPlacement, ScanView};
use proptest::prelude::*;
use std::f64::consts::TAU;

const RANGE_MIN_M: f64 = 0.05;
const RANGE_MAX_M: f64 = 10.0;

fn range_strategy() -> impl Strategy<Value = f32> {
    prop_oneof![
        6 => 0.0f32..12.0,
        1 => Just(RANGE_MAX_M as f32),
        1 => Just(f32::NAN),
        1 => Just(f32::INFINITY),
        1 => Just(f32::NEG_INFINITY),
    ]
}

/// Walls are runs of similar ranges: make ranges piecewise smooth so clusters form.
fn scan_strategy() -> impl Strategy<Value = Vec<f32>> {
    prop::collection::vec((range_strategy(), 1usize..80, -0.02f32..0.02), 1..40).prop_map(|runs| {
        let mut out = Vec::new();
        for (r, len, slope) in runs {
            for i in 0..len {
                out.push(if r.is_finite() { r + slope * i as f32 } else { r });
            }
        }
        out.truncate(1080);
        out
    })
}

/// A scan's geometry for `n` beams: (angle_min, angle_increment), the beams spanning a field of
/// view of up to a full turn, clockwise or counter-clockwise.
fn geometry_strategy() -> impl Strategy<Value = (f64, f64, bool)> {
    (-4.0f64..4.0, 0.05f64..=1.0, any::<bool>())
}

fn geometry(n: usize, (a0, fov_turns, clockwise): (f64, f64, bool)) -> (f64, f64) {
    let inc = fov_turns * TAU / n.max(1) as f64;
    (a0, if clockwise { -inc } else { inc })
}

fn pose_strategy() -> impl Strategy<Value = Pose2D> {
    (-5.0f64..5.0, -5.0f64..5.0, -4.0f64..4.0).prop_map(|(x, y, t)| Pose2D::new(x, y, t))
}

fn view<'a>(frame: &'a str, stamp_s: f64, a0: f64, inc: f64, ranges: &'a [f32]) -> ScanView<'a> {
    ScanView {
        frame_id: frame,
        stamp_s,
        angle_min_rad: a0,
        angle_increment_rad: inc,
        range_min_m: RANGE_MIN_M,
        range_max_m: RANGE_MAX_M,
        ranges_m: ranges,
    }
}

/// The global points of the returns within d_max of the base, computed plainly.
fn points(ranges: &[f32], a0: f64, inc: f64, at: ScanPlacement, d_max_m: f64) -> Vec<(f64, f64)> {
    let (lw, base) = (at.sensor, at.base);
    ranges
        .iter()
        .enumerate()
        .filter_map(|(k, r)| {
            let r = *r as f64;
            if !(RANGE_MIN_M..RANGE_MAX_M).contains(&r) {
                return None;
            }
            let a = lw.yaw_rad + a0 + inc * k as f64;
            let (x, y) = (lw.x_m + r * a.cos(), lw.y_m + r * a.sin());
            ((x - base.x_m).hypot(y - base.y_m) <= d_max_m).then_some((x, y))
        })
        .collect()
}

fn covered(circles: &[Circle], known: usize, p: (f64, f64), s: &LayerSettings) -> bool {
    circles.iter().enumerate().any(|(i, c)| {
        let tol = if i < known { s.merge_tolerance_m } else { 0.0 };
        c.distance_to(p.0, p.1) <= c.radius_m + tol + 1e-9
    })
}

fn unbounded(r_safe: f64, d_max: f64) -> LayerSettings {
    LayerSettings {
        safety_radius_m: r_safe,
        d_max_m: d_max,
        max_circles: 10_000,
        max_memory: 10_000,
        ..Default::default()
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn every_point_of_a_scan_pair_is_covered(
        front in scan_strategy(),
        rear in scan_strategy(),
        gf in geometry_strategy(),
        gr in geometry_strategy(),
        robot in pose_strategy(),
        mount_front in (-1.0f64..1.0, -1.0f64..1.0, -4.0f64..4.0),
        r_safe in 0.05f64..0.6,
        d_max in 0.5f64..8.0,
        known_on in any::<bool>(),
    ) {
        let s = unbounded(r_safe, d_max);
        let mut layer = ObstacleLayer::new(s).expect("valid");
        let mf = Pose2D::new(mount_front.0, mount_front.1, mount_front.2);
        let mr = Pose2D::new(-0.35, 0.0, std::f64::consts::PI);
        if known_on {
            layer.set_known(&[[robot.x_m + 1.0, robot.y_m, 0.8]]).expect("valid");
        }
        let scans = [("front", &front, gf, mf), ("rear", &rear, gr, mr)];
        for (frame, ranges, g, mount) in scans {
            let (a0, inc) = geometry(ranges.len(), g);
            let at = ScanPlacement { sensor: robot.compose(&mount), base: robot };
            layer.process_scan(&view(frame, 1.0, a0, inc, ranges), at).expect("valid scan");
        }
        let set = layer.obstacles(1.0, robot);
        prop_assert!(!set.truncated);
        for (_, ranges, g, mount) in scans {
            let (a0, inc) = geometry(ranges.len(), g);
            let at = ScanPlacement { sensor: robot.compose(&mount), base: robot };
            for p in points(ranges, a0, inc, at, d_max) {
                prop_assert!(covered(&set.circles, set.known, p, &s), "point {:?} not covered", p);
            }
        }
        // every scan circle has radius R
        prop_assert!(set.circles[set.known..].iter().all(|c| c.radius_m == r_safe));
    }

    #[test]
    fn whatever_the_arrival_order_the_newest_scan_stays_covered(
        robot in pose_strategy(),
        scans in prop::collection::vec((scan_strategy(), (-0.3f64..0.3, -0.3f64..0.3, -0.3f64..0.3)), 2..6)
            .prop_flat_map(|v| {
                let n = v.len();
                (Just(v), Just((0..n).collect::<Vec<_>>()).prop_shuffle())
            }),
        g in geometry_strategy(),
        r_safe in 0.05f64..0.6,
    ) {
        // the robot moves a little between scans, so they see the same places
        let (scans, order) = scans;
        let scans: Vec<(Vec<f32>, Pose2D)> = scans
            .into_iter()
            .map(|(r, (dx, dy, dt))| (r, robot.compose(&Pose2D::new(dx, dy, dt))))
            .collect();
        let s = unbounded(r_safe, 4.0);
        let mut layer = ObstacleLayer::new(s).expect("valid");
        // scan i is stamped 0.05 i s: all within reorder_tolerance_s of each other
        for &i in &order {
            let (ranges, pose) = &scans[i];
            let (a0, inc) = geometry(ranges.len(), g);
            let at = ScanPlacement { sensor: *pose, base: *pose };
            layer.process_scan(&view("l", 0.05 * i as f64, a0, inc, ranges), at).expect("within tolerance");
        }
        let newest = scans.len() - 1;
        let (ranges, pose) = &scans[newest];
        let set = layer.obstacles(0.05 * newest as f64, *pose);
        let (a0, inc) = geometry(ranges.len(), g);
        for p in points(ranges, a0, inc, ScanPlacement { sensor: *pose, base: *pose }, 4.0) {
            prop_assert!(covered(&set.circles, set.known, p, &s), "point {:?} of the newest scan not covered", p);
        }
    }

    #[test]
    fn a_scan_beyond_the_reorder_tolerance_changes_nothing(
        first in scan_strategy(),
        late in scan_strategy(),
        robot in pose_strategy(),
        tolerance in 0.0f64..1.0,
        extra in 0.001f64..5.0,
    ) {
        let s = LayerSettings { reorder_tolerance_s: tolerance, ..unbounded(0.2, 3.0) };
        let mut layer = ObstacleLayer::new(s).expect("valid");
        let at = ScanPlacement { sensor: robot, base: robot };
        layer.process_scan(&view("l", 10.0, -2.0, 0.004, &first), at).expect("first");
        let before = layer.obstacles(10.0, robot);
        let e = layer.process_scan(&view("l", 10.0 - tolerance - extra, -2.0, 0.004, &late), at);
        let is_late = matches!(e, Err(LayerError::LateScan { .. }));
        prop_assert!(is_late, "{:?}", e);
        prop_assert_eq!(layer.obstacles(10.0, robot), before);
    }

    #[test]
    fn bounded_output_is_the_nearest(front in scan_strategy(), robot in pose_strategy(), bound in 1usize..8) {
        let s = LayerSettings { max_circles: bound, ..Default::default() };
        let mut layer = ObstacleLayer::new(s).expect("valid");
        let at = ScanPlacement { sensor: robot, base: robot };
        let v = view("front", 0.0, -2.0, 0.004, &front);
        let st = layer.process_scan(&v, at).expect("valid");
        let set = layer.obstacles(0.0, robot);
        prop_assert!(set.circles.len() <= bound);
        prop_assert_eq!(set.truncated, st.circles > bound);
        if set.truncated {
            // nothing dropped is nearer than the farthest kept
            let far = set.circles.iter().map(|c| c.distance_to(robot.x_m, robot.y_m)).fold(0.0, f64::max);
            let mut all = ObstacleLayer::new(LayerSettings::default()).expect("valid");
            all.process_scan(&v, at).expect("valid");
            let every = all.obstacles(0.0, robot);
            let nearer = every.circles.iter().filter(|c| c.distance_to(robot.x_m, robot.y_m) < far - 1e-12).count();
            prop_assert!(nearer < bound);
        }
    }

    #[test]
    fn invalid_beams_never_become_obstacles(
        n in 1usize..1080,
        g in geometry_strategy(),
        robot in pose_strategy(),
        pick in 0usize..6,
    ) {
        let bad = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 0.01, RANGE_MAX_M as f32, 10.5][pick];
        let ranges = vec![bad; n];
        let mut layer = ObstacleLayer::new(LayerSettings { d_max_m: 20.0, ..Default::default() }).expect("valid");
        let (a0, inc) = geometry(n, g);
        let at = ScanPlacement { sensor: robot, base: robot };
        let st = layer.process_scan(&view("front", 0.0, a0, inc, &ranges), at).expect("valid");
        prop_assert_eq!(st.invalid, n);
        prop_assert!(layer.obstacles(0.0, robot).circles.is_empty());
    }
}
