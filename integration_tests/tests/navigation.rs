//! The whole stack over DDS on loopback (simulator, obstacle layer, base controller,
//! nmpc_controller, bt_navigator, each its own participant; a user client), on simulated time
//! run faster than real time; one stack at a time, each test on its own domain (90..99).

use integration_tests::{
    describe, min_clearance, options, pose_error, serial, tree, Harness, NavStatus, NodeKind, GOAL_TIMEOUT,
};
use interfaces::nav2_msgs::ComputePathToPoseResult;
use omninav::stack::StackOptions;
use params::scenario::Scenario;
use std::time::Duration;

fn load(name: &str) -> Scenario {
    Scenario::load(&integration_tests::scenario(name)).expect("scenario")
}

/// Wheel-speed bound the base controller enforces, with float slack.
fn wheel_limit(sc: &Scenario) -> f64 {
    sc.robot.u_max.abs().min(sc.robot.u_min.abs()) + 1e-9
}

/// Time (s) the NMPC alone takes to bring the scenario's robot to its goal offline (the
/// controller's model as the plant, no DDS, no tree): the baseline the stack is held to.
fn offline_time_to_goal_s(sc: &Scenario) -> f64 {
    let mut nmpc = nmpc_controller::Nmpc::from_scenario(sc).expect("controller");
    let obstacles = nmpc_controller::Obstacles::from_scenario(sc);
    let (dt, integrator) = (nmpc.settings().dt_s, nmpc.settings().integrator);
    let geometry = *nmpc.geometry();
    let mut state = sc.start;
    for k in 0..((sc.max_time / dt) as usize) {
        let (d, yaw) = pose_error(state, sc.goal);
        if d <= sc.tolerance.xy && yaw <= sc.tolerance.yaw {
            return k as f64 * dt;
        }
        let u = nmpc.step(state, sc.goal, &obstacles).command_rad_s;
        state = nmpc_controller::plant_step(&geometry, integrator, dt, &state, &u);
    }
    panic!("the NMPC alone does not reach the goal of {} offline", sc.name);
}

/// The controller keeps the footprint on the boundary of a circle it slides along; the plant
/// (50 Hz integration) and the NMPC (Euler at dt) differ by a little: 5 mm of slack.
const CLEARANCE_SLACK_M: f64 = -0.005;

#[test]
fn sim1_reaches_the_goal_through_navigate_to_pose_with_wheel_limits_and_clearance_held() {
    serial(|| async {
        let sc = load("paper_sim1");
        let h = Harness::start(options("paper_sim1", 90)).await;
        let out = h.navigate(sc.goal, "").await;
        let log = h.client.log();
        assert_eq!(out.status, NavStatus::Succeeded, "{out:?}; {}", describe(&log));
        assert_eq!(out.error_code, 0);
        let (d, yaw) = pose_error(log.last_pose().expect("odom"), sc.goal);
        assert!(
            d <= sc.tolerance.xy + 0.01 && yaw <= sc.tolerance.yaw + 0.01,
            "final error {d} m, {yaw} rad"
        );
        let w = log.max_abs_wheel_speed_since(out.accepted_s);
        assert!(w > 0.1 && w <= wheel_limit(&sc), "max |wheel speed| {w} rad/s");
        // The NMPC's own commands respect the limits (not only the base controller's saturation).
        let g = mecanum_base::MecanumGeometry::new(sc.robot.r, sc.robot.lx, sc.robot.ly).expect("geometry");
        for c in &log.cmd_vel {
            let u = g.inverse(mecanum_base::BodyTwist {
                vx_m_s: c.twist[0],
                vy_m_s: c.twist[1],
                wz_rad_s: c.twist[2],
            });
            let worst = u.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
            assert!(
                worst <= wheel_limit(&sc) + 1e-6,
                "cmd_vel {:?} needs {worst} rad/s",
                c.twist
            );
        }
        let c = min_clearance(&log, sc.robot.radius, &sc.all_circles(), out.accepted_s).expect("odom");
        assert!(c >= CLEARANCE_SLACK_M, "min clearance {c} m");
        assert!(!log.control.is_empty(), "the NMPC drove (ReachPose feedback)");
        // The tree adds a plan (the feasibility check) and DDS latency, not a slower drive: the
        // stack reaches the goal nearly as fast as the NMPC alone does offline (28.7 s vs 28.0 s
        // measured; a ReachPose that tracked the planned path took 46.8 s). Sim time, with
        // slack for a loaded machine on which the nodes fall behind the simulated clock.
        let offline_s = offline_time_to_goal_s(&sc);
        let stack_s = out.ended_s - out.accepted_s;
        assert!(
            stack_s <= 1.5 * offline_s + 2.0,
            "through the stack {stack_s:.2} s, the NMPC alone offline {offline_s:.2} s"
        );
        h.stop().await;
    });
}

#[test]
fn corridor_reaches_the_goal_through_the_global_route_tree() {
    serial(|| async {
        let sc = load("paper_corridor");
        // The paper's tree aborts here (NO_VALID_PATH: the NMPC alone stalls at the inner corner);
        // the global-route tree plans around the circles and reaches it through intermediate poses.
        let h = Harness::start(
            options("paper_corridor", 91)
                .real_time_factor(10.0)
                .tree(tree("navigate_w_global_route.xml")),
        )
        .await;
        let out = h.navigate(sc.goal, "").await;
        let log = h.client.log();
        assert_eq!(out.status, NavStatus::Succeeded, "{out:?}; {}", describe(&log));
        let (d, _) = pose_error(log.last_pose().expect("odom"), sc.goal);
        assert!(d <= sc.tolerance.xy + 0.01, "final error {d} m");
        let w = log.max_abs_wheel_speed_since(out.accepted_s);
        assert!(w <= wheel_limit(&sc), "max |wheel speed| {w} rad/s");
        let c = min_clearance(&log, sc.robot.radius, &sc.obstacles, out.accepted_s).expect("odom");
        assert!(c >= CLEARANCE_SLACK_M, "min clearance to the known circles {c} m");
        h.stop().await;
    });
}

#[test]
fn navigate_through_five_poses_visits_each_and_ends_at_the_last() {
    serial(|| async {
        let sc = load("paper_sim1");
        let poses = [
            [1.2, -1.5, 0.0],
            [2.3, -1.0, 0.5],
            [2.6, -0.2, 1.0],
            [2.52, 0.79, 0.0],
            [2.0, 1.5, 0.0],
        ];
        let h = Harness::start(options("paper_sim1", 92)).await;
        let g = h
            .client
            .send_poses(&poses, "", Duration::from_secs(10))
            .await
            .expect("accepted");
        let mut remaining = Vec::new();
        let out = h
            .client
            .poses_result(&g, GOAL_TIMEOUT, |p| remaining.push(p.poses_remaining))
            .await
            .expect("result");
        let log = h.client.log();
        assert_eq!(out.status, NavStatus::Succeeded, "{out:?}; {}", describe(&log));
        for (i, p) in poses.iter().enumerate() {
            let nearest = log
                .odom
                .iter()
                .filter(|o| o.t_s >= out.accepted_s)
                .map(|o| pose_error(o.pose, *p).0)
                .fold(f64::INFINITY, f64::min);
            assert!(nearest <= 0.15, "pose {i} {p:?}: passed {nearest} m away");
        }
        let (d, _) = pose_error(log.last_pose().expect("odom"), poses[4]);
        assert!(d <= sc.tolerance.xy + 0.01, "final error {d} m");
        assert!(
            remaining.first().is_some_and(|r| *r >= 4),
            "poses remaining at start: {remaining:?}"
        );
        h.stop().await;
    });
}

#[test]
fn cancel_mid_run_stops_the_robot_within_one_control_period() {
    serial(|| async {
        let sc = load("paper_sim1");
        let h = Harness::start(options("paper_sim1", 93)).await;
        let g = h
            .client
            .send_pose(sc.goal, "", Duration::from_secs(10))
            .await
            .expect("accepted");
        // Wait until the robot drives, then cancel.
        let moving = tokio::time::timeout(Duration::from_secs(30), async {
            loop {
                if h.client
                    .log()
                    .odom
                    .last()
                    .is_some_and(|o| o.twist[0].hypot(o.twist[1]) > 0.05)
                {
                    break;
                }
                tokio::time::sleep(Duration::from_millis(10)).await;
            }
        })
        .await;
        assert!(moving.is_ok(), "the robot never moved: {}", describe(&h.client.log()));
        let t_cancel = h.client.now_s();
        let (cancel, out) = tokio::join!(
            h.client.cancel_pose(&g, Duration::from_secs(10)),
            h.client.pose_result(&g, GOAL_TIMEOUT, |_| {})
        );
        cancel.expect("cancel accepted");
        let out = out.expect("result");
        assert_eq!(out.status, NavStatus::Canceled, "{out:?}");
        // Let a few control periods of sim time pass, then look at the odometry.
        h.client
            .sleep_sim(Duration::from_secs_f64(5.0 * sc.controller.dt))
            .await;
        let log = h.client.log();
        let after: Vec<_> = log
            .odom
            .iter()
            .filter(|o| o.t_s >= t_cancel + sc.controller.dt)
            .collect();
        assert!(after.len() >= 5, "odometry after the cancel: {}", after.len());
        let worst = after
            .iter()
            .map(|o| o.twist[0].hypot(o.twist[1]) + o.twist[2].abs())
            .fold(0.0, f64::max);
        assert!(
            worst < 1e-6,
            "still moving {worst} (m/s + rad/s) one control period ({} s) after the cancel",
            sc.controller.dt
        );
        h.stop().await;
    });
}

#[test]
fn a_new_goal_preempts_the_running_one() {
    serial(|| async {
        let sc = load("paper_sim1");
        let h = Harness::start(options("paper_sim1", 94)).await;
        let first = h
            .client
            .send_pose(sc.goal, "", Duration::from_secs(10))
            .await
            .expect("accepted");
        let second_goal = [2.6, -1.2, 0.5];
        // The new goal comes from a second user (as RViz's goal beside an app): two result
        // requests in flight on one ros2-client action client get each other's answers.
        let other = omninav::stack::client::NavClient::new("test_user_2", 94, true).expect("second client");
        other
            .wait_ready(integration_tests::READY_TIMEOUT)
            .await
            .expect("second client ready");
        let (r1, r2) = tokio::join!(h.client.pose_result(&first, GOAL_TIMEOUT, |_| {}), async {
            other.sleep_sim(Duration::from_secs(4)).await;
            let g = other
                .send_pose(second_goal, "", Duration::from_secs(10))
                .await
                .expect("second goal accepted");
            other.pose_result(&g, GOAL_TIMEOUT, |_| {}).await
        });
        let (r1, r2) = (r1.expect("first result"), r2.expect("second result"));
        assert_ne!(r1.status, NavStatus::Succeeded, "the first goal was preempted: {r1:?}");
        assert_eq!(r2.status, NavStatus::Succeeded, "{r2:?}");
        let log = h.client.log();
        let (d, _) = pose_error(log.last_pose().expect("odom"), second_goal);
        assert!(d <= sc.tolerance.xy + 0.01, "ended {d} m from the second goal");
        let (d1, _) = pose_error(log.last_pose().expect("odom"), sc.goal);
        assert!(d1 > 0.5, "not at the first goal");
        h.stop().await;
    });
}

#[test]
fn an_obstacle_appearing_on_the_path_is_avoided_by_replanning() {
    serial(|| async {
        let sc = load("paper_sim1");
        let h = Harness::start(options("paper_sim1", 95)).await;
        let g = h
            .client
            .send_pose(sc.goal, "", Duration::from_secs(10))
            .await
            .expect("accepted");
        let (out, placed) = tokio::join!(h.client.pose_result(&g, GOAL_TIMEOUT, |_| {}), async {
            // Once the robot has left the known circle's boundary (it slides along it first) and is
            // still 0.9 m from the goal, drop a circle half-way between it and the goal.
            let known = sc.obstacles[0];
            loop {
                let pose = h.client.log().last_pose();
                let clear_of_known =
                    |p: &[f64; 3]| (p[0] - known[0]).hypot(p[1] - known[1]) - known[2] - sc.robot.radius;
                if let Some(p) = pose.filter(|p| clear_of_known(p) > 0.08 && pose_error(*p, sc.goal).0 > 0.9) {
                    let c = [0.5 * (p[0] + sc.goal[0]), 0.5 * (p[1] + sc.goal[1]), 0.15];
                    let t = h.client.now_s();
                    let plans_before = h.client.log().plans.len();
                    h.client.set_obstacle(1, c[0], c[1], c[2]).await.expect("obstacle set");
                    break (c, t, plans_before, p);
                }
                assert!(
                    h.client.now_s() < g.accepted_s + sc.max_time,
                    "the robot never got clear of the known circle 0.9 m before the goal: {}",
                    describe(&h.client.log())
                );
                tokio::time::sleep(Duration::from_millis(5)).await;
            }
        });
        let out = out.expect("result");
        let (circle, t_placed, plans_before, robot_at) = placed;
        let log = h.client.log();
        assert_eq!(out.status, NavStatus::Succeeded, "{out:?}; {}", describe(&log));
        let c = min_clearance(&log, sc.robot.radius, &[circle], t_placed + 0.5).expect("odom");
        assert!(
            c >= CLEARANCE_SLACK_M,
            "clearance to the new obstacle {circle:?} {c} m (robot was at {robot_at:?})"
        );
        assert!(
            log.plans.len() > plans_before,
            "a new plan after the obstacle appeared ({} plans before, {} after)",
            plans_before,
            log.plans.len()
        );
        h.stop().await;
    });
}

#[test]
fn a_goal_inside_an_obstacle_ends_aborted_with_goal_occupied() {
    serial(|| async {
        let h = Harness::start(options("paper_sim1", 96)).await;
        let out = h.navigate([1.0, 0.0, 0.0], "").await;
        assert_eq!(out.status, NavStatus::Aborted, "{out:?}");
        assert_eq!(out.error_code, ComputePathToPoseResult::GOAL_OCCUPIED, "{out:?}");
        assert!(out.recoveries >= 1, "the recoveries ran first: {out:?}");
        h.stop().await;
    });
}

#[test]
fn a_dead_nmpc_controller_fails_with_a_timeout_and_the_next_goal_succeeds_once_it_is_back() {
    serial(|| async {
        let sc = load("paper_sim1");
        let opts: StackOptions = options("paper_sim1", 97);
        let mut h = Harness::start(opts).await;
        h.stack.stop_node(NodeKind::NmpcController).await;
        assert!(!h.stack.is_running(NodeKind::NmpcController));
        let out = h.navigate(sc.goal, "").await;
        assert_eq!(out.status, NavStatus::Aborted, "{out:?}");
        assert_eq!(out.error_code, ComputePathToPoseResult::TIMEOUT, "{out:?}");
        h.stack.start_node(NodeKind::NmpcController).expect("restart");
        let out = h.navigate(sc.goal, "").await;
        let log = h.client.log();
        assert_eq!(out.status, NavStatus::Succeeded, "{out:?}; {}", describe(&log));
        h.stop().await;
    });
}
