//! Property tests of the obstacle layer's promises: every valid in-range scan point is covered by
//! a published circle (within R + 1e-9 m of its centre, or inside a known circle it was merged
//! into, within merge_tolerance_m) unless the bound was hit; NaN/inf beams never become obstacles.

use obstacle_layer::{Circle, LayerSettings, ObstacleLayer, Pose2D, ScanView};
use proptest::prelude::*;

fn range_strategy() -> impl Strategy<Value = f32> {
    prop_oneof![
        6 => 0.0f32..12.0,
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

fn pose_strategy() -> impl Strategy<Value = Pose2D> {
    (-5.0f64..5.0, -5.0f64..5.0, -4.0f64..4.0).prop_map(|(x, y, t)| Pose2D::new(x, y, t))
}

/// The world points of the valid beams within d_max, computed plainly.
fn points(ranges: &[f32], a0: f64, inc: f64, mount: Pose2D, robot: Pose2D, s: &LayerSettings) -> Vec<(f64, f64)> {
    let lw = robot.compose(&mount);
    ranges
        .iter()
        .enumerate()
        .filter_map(|(k, r)| {
            let r = *r as f64;
            if !(r.is_finite() && (0.05..=10.0).contains(&r)) {
                return None;
            }
            let a = lw.yaw_rad + a0 + inc * k as f64;
            let (x, y) = (lw.x_m + r * a.cos(), lw.y_m + r * a.sin());
            ((x - robot.x_m).hypot(y - robot.y_m) <= s.d_max_m).then_some((x, y))
        })
        .collect()
}

fn covered(circles: &[Circle], known: usize, p: (f64, f64), s: &LayerSettings) -> bool {
    circles.iter().enumerate().any(|(i, c)| {
        let tol = if i < known { s.merge_tolerance_m } else { 0.0 };
        c.distance_to(p.0, p.1) <= c.radius_m + tol + 1e-9
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn every_point_of_a_scan_pair_is_covered(
        front in scan_strategy(),
        rear in scan_strategy(),
        robot in pose_strategy(),
        r_safe in 0.05f64..0.6,
        d_max in 0.5f64..8.0,
        known_on in any::<bool>(),
    ) {
        let s = LayerSettings { safety_radius_m: r_safe, d_max_m: d_max, max_circles: 10_000, max_memory: 10_000,
            ..Default::default() };
        let mut layer = ObstacleLayer::new(s).expect("valid");
        let mf = Pose2D::new(0.35, 0.0, 0.0);
        let mr = Pose2D::new(-0.35, 0.0, std::f64::consts::PI);
        layer.set_mount("front", mf).expect("finite");
        layer.set_mount("rear", mr).expect("finite");
        if known_on {
            layer.set_known(&[[robot.x_m + 1.0, robot.y_m, 0.8]]).expect("valid");
        }
        let inc = 270f64.to_radians() / 1079.0;
        let a0 = -135f64.to_radians();
        for (frame, ranges) in [("front", &front), ("rear", &rear)] {
            let v = ScanView { frame_id: frame, stamp_s: 1.0, angle_min_rad: a0, angle_increment_rad: inc,
                range_min_m: 0.05, range_max_m: 10.0, ranges_m: ranges };
            layer.process_scan(&v, robot).expect("valid scan");
        }
        let set = layer.obstacles(1.0, robot);
        prop_assert!(!set.truncated);
        for (ranges, mount) in [(&front, mf), (&rear, mr)] {
            for p in points(ranges, a0, inc, mount, robot, &s) {
                prop_assert!(covered(&set.circles, set.known, p, &s), "point {:?} not covered", p);
            }
        }
        // every scan circle has radius R
        prop_assert!(set.circles[set.known..].iter().all(|c| c.radius_m == r_safe));
    }

    #[test]
    fn bounded_output_is_the_nearest(front in scan_strategy(), robot in pose_strategy(), bound in 1usize..8) {
        let s = LayerSettings { max_circles: bound, ..Default::default() };
        let mut layer = ObstacleLayer::new(s).expect("valid");
        layer.set_mount("front", Pose2D::default()).expect("finite");
        let v = ScanView { frame_id: "front", stamp_s: 0.0, angle_min_rad: -2.0, angle_increment_rad: 0.004,
            range_min_m: 0.05, range_max_m: 10.0, ranges_m: &front };
        let st = layer.process_scan(&v, robot).expect("valid");
        let set = layer.obstacles(0.0, robot);
        prop_assert!(set.circles.len() <= bound);
        prop_assert_eq!(set.truncated, st.circles > bound);
        if set.truncated {
            // nothing dropped is nearer than the farthest kept
            let far = set.circles.iter().map(|c| c.distance_to(robot.x_m, robot.y_m)).fold(0.0, f64::max);
            let mut all = ObstacleLayer::new(LayerSettings::default()).expect("valid");
            all.set_mount("front", Pose2D::default()).expect("finite");
            all.process_scan(&v, robot).expect("valid");
            let every = all.obstacles(0.0, robot);
            let nearer = every.circles.iter().filter(|c| c.distance_to(robot.x_m, robot.y_m) < far - 1e-12).count();
            prop_assert!(nearer < bound);
        }
    }

    #[test]
    fn invalid_beams_never_become_obstacles(n in 1usize..1080, robot in pose_strategy(), pick in 0usize..4) {
        let bad = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 0.01][pick];
        let ranges = vec![bad; n];
        let mut layer = ObstacleLayer::new(LayerSettings::default()).expect("valid");
        layer.set_mount("front", Pose2D::default()).expect("finite");
        let v = ScanView { frame_id: "front", stamp_s: 0.0, angle_min_rad: -2.0, angle_increment_rad: 0.004,
            range_min_m: 0.05, range_max_m: 10.0, ranges_m: &ranges };
        let st = layer.process_scan(&v, robot).expect("valid");
        prop_assert_eq!(st.invalid, n);
        prop_assert!(layer.obstacles(0.0, robot).circles.is_empty());
    }
}
