//! The default stack with obstacles from the lasers only (issue 10 item 4, issue 11 item 1):
//! obstacle_layer gets no `known_obstacles`, bt_navigator runs its default tree (the paper's
//! tree with the global-route fallback), and the paper's corridor, where the NMPC alone stalls
//! at the inner corner, is reached without touching a true obstacle. Accelerated sim time.

use integration_tests::{describe, min_clearance, pose_error, scenario, serial, Harness, NavStatus};
use omninav::stack::StackOptions;
use params::scenario::Scenario;

/// The plant (50 Hz integration) and the NMPC (Euler at dt) differ by a little; as in
/// navigation.rs.
const CLEARANCE_SLACK_M: f64 = -0.005;

#[test]
#[ignore = "fails 3 runs of 4 (21:04 UTC on h/route2): after the first route (into the left \
            passage, unseen from the start) is cut by newly seen circles, ReachPose ends INFEASIBLE \
            (QP infeasible) at once on every replan at about (-0.17, 1.24); passes when the robot \
            does not end up there (42.4 s). Run with --ignored."]
fn corridor_is_reached_through_the_default_tree_with_obstacles_from_the_lasers_only() {
    serial(|| async {
        let path = scenario("paper_corridor");
        let sc = Scenario::load(&path).expect("scenario");
        let options = StackOptions::new(&path, 141)
            .real_time_factor(10.0)
            .known_obstacles(false);
        assert!(options.nav_to_pose_tree.is_none(), "the navigator's default tree");
        let h = Harness::start(options).await;
        let out = h.navigate(sc.goal, "").await;
        let log = h.client.log();
        assert_eq!(out.status, NavStatus::Succeeded, "{out:?}; {}", describe(&log));
        let (d, _) = pose_error(log.last_pose().expect("odom"), sc.goal);
        assert!(d <= sc.tolerance.xy + 0.01, "final error {d} m");
        // Against the true world: the three circles and the walls' circles.
        let c = min_clearance(&log, sc.robot.radius, &sc.all_circles(), out.accepted_s).expect("odom");
        assert!(c >= CLEARANCE_SLACK_M, "min clearance to the true obstacles {c} m");
        println!(
            "corridor, lasers only, default tree: {:.1} s of sim time, min clearance {c:.4} m",
            out.ended_s - out.accepted_s
        );
        h.stop().await;
    });
}
