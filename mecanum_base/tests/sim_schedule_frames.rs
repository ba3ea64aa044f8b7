//! Property tests (proptest) of the simulator core's scan schedule and frames: for any scan rate
//! and physics step, scan k is cast at exactly `k / rate` (none missed, none twice, each in the
//! step that covers it) and splitting steps at scan times leaves the trajectory unchanged; for any
//! `map -> odom` offset and drift and any motion, the published tree composes to the ground truth
//! (`map -> odom ∘ odom -> base == pose`) and a relocalization moves only `map -> odom`.

use mecanum_base::sim_core::{FrameSettings, Pose2D, Relocalization, SimCore, SimSettings, World};
use mecanum_base::BodyTwist;
use proptest::prelude::*;

/// A simulator moving at `v`, with 3-beam lasers (the tests are about timing and frames).
fn sim(v: BodyTwist) -> SimCore {
    let mut settings = SimSettings::default();
    for l in &mut settings.lasers {
        l.beams = 3;
    }
    let mut s = SimCore::new(settings, Pose2D::default(), World::default()).expect("valid");
    let g = s.settings().geometry;
    s.set_wheel_command(g.inverse(v)).expect("finite");
    s
}

fn twist() -> impl Strategy<Value = BodyTwist> {
    (-0.5f64..0.5, -0.5f64..0.5, -1.0f64..1.0).prop_map(|(vx_m_s, vy_m_s, wz_rad_s)| BodyTwist {
        vx_m_s,
        vy_m_s,
        wz_rad_s,
    })
}

fn pose(lim: f64) -> impl Strategy<Value = Pose2D> {
    (-lim..lim, -lim..lim, -3.0f64..3.0).prop_map(|(x, y, t)| Pose2D::new(x, y, t))
}

fn near(a: Pose2D, b: Pose2D, tol: f64) -> bool {
    let dyaw = (a.yaw_rad - b.yaw_rad).sin().abs();
    (a.x_m - b.x_m).abs() < tol && (a.y_m - b.y_m).abs() < tol && dyaw < tol && (a.yaw_rad - b.yaw_rad).cos() > 0.0
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn scan_k_is_at_k_over_the_rate(
        rate_hz in 0.5f64..400.0,
        dts in prop::collection::vec(0.001f64..0.1, 1..200),
        v in twist(),
    ) {
        let mut s = sim(v);
        s.set_scan_rate(rate_hz).expect("valid");
        let mut stamps = Vec::new();
        for dt in &dts {
            let t0 = s.time_s();
            for sc in s.advance(*dt).expect("step") {
                prop_assert!(sc.stamp_s >= t0 && sc.stamp_s < s.time_s());
                if sc.laser == 0 {
                    stamps.push(sc.stamp_s);
                }
            }
        }
        let end = s.time_s();
        for (k, t) in stamps.iter().enumerate() {
            prop_assert!((t - k as f64 / rate_hz).abs() < 1e-9, "scan {} at {}", k, t);
        }
        // none missing before the end
        let next = stamps.len() as f64 / rate_hz;
        prop_assert!(next >= end - 1e-9, "scan {} at {} not cast by {}", stamps.len(), next, end);
        // the trajectory is the one of one step over the whole time
        let mut whole = sim(v);
        whole.step(end).expect("step");
        prop_assert!(near(s.pose(), whole.pose(), 1e-9), "{:?} vs {:?}", s.pose(), whole.pose());
    }

    #[test]
    fn the_published_tree_composes_to_the_truth(
        offset in pose(50.0),
        drift in (-0.05f64..0.05, -0.05f64..0.05, -0.01f64..0.01),
        error in pose(1.0),
        at_s in 0.0f64..2.0,
        v in twist(),
        steps in 1usize..150,
    ) {
        let mut s = sim(v);
        s.set_frames(FrameSettings {
            map_to_odom: offset,
            drift_x_m_s: drift.0,
            drift_y_m_s: drift.1,
            drift_yaw_rad_s: drift.2,
            relocalization: Some(Relocalization { at_s, error_before: error }),
            ..Default::default()
        })
        .expect("valid");
        let mut last_odom = s.odom_pose();
        for _ in 0..steps {
            s.advance(0.02).expect("step");
            let believed = s.map_to_odom().compose(&s.odom_pose());
            let want = if s.time_s() < at_s { error.compose(&s.pose()) } else { s.pose() };
            prop_assert!(near(believed, want, 1e-9), "{:?} vs {:?}", believed, want);
            // odometry moves by the motion and the drift of one step, whatever the relocalization
            let o = s.odom_pose();
            let moved = (o.x_m - last_odom.x_m).hypot(o.y_m - last_odom.y_m);
            let bound = 0.02 * (0.71 + 0.08 + 0.01 * (offset.x_m.hypot(offset.y_m) + 10.0));
            prop_assert!(moved <= bound, "odometry jumped {} m", moved);
            last_odom = o;
        }
    }
}
