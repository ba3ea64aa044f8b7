//! The nmpc_controller node over DDS on loopback (domains 50..69 and 105..109), in one process
//! with a tiny in-test plant (integrates cmd_vel, Twist or TwistStamped, publishes odom):
//! ReachPose reaches the goal and stops, ComputePathToPose answers with Nav2's codes, cancel
//! commands zero at once, a canceled ComputePathToPose stops planning and ends CANCELED, a
//! refused parameter set keeps the old value, and `enable_stamped_cmd_vel` publishes TwistStamped.

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

use futures::StreamExt;
use interfaces::geometry_msgs::{PoseStamped, PoseWithCovariance, TransformStamped, Twist};
use interfaces::nav2_msgs::{ComputePathToPose, ComputePathToPoseGoal, ComputePathToPoseResult};
use interfaces::nav_msgs::{Odometry, Path};
use interfaces::omninav_msgs::{ReachPose, ReachPoseGoal, ReachPoseResult};
use interfaces::std_msgs::Header;
use interfaces::tf2_msgs::TFMessage;
use interfaces::{GoalStatusEnum, RosAction};
use nmpc_controller::node::NmpcControllerNode;
use params::{NoParams, ParamValue};
use ros_node::{qos, CmdVelSubscription, GoalClient, NodeConfig, NodeHandle, NodeRuntime, ParamClient, Shutdown};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

const T: Duration = Duration::from_secs(15);

/// What the plant saw: every cmd_vel with its arrival time, and the pose it integrated.
#[derive(Default)]
struct PlantLog {
    cmds: Vec<(Instant, Twist)>,
    /// Headers of the TwistStamped commands (stamped plant only).
    headers: Vec<Header>,
    pose: [f64; 3],
    /// Stop publishing odometry (to make it stale).
    mute: bool,
}

struct Stack {
    shutdown: Shutdown,
    node: NodeHandle,
    client: NodeRuntime,
    log: Arc<Mutex<PlantLog>>,
    tasks: Vec<tokio::task::JoinHandle<()>>,
}

impl Stack {
    async fn stop(self) {
        self.shutdown.trigger();
        self.node
            .stop(Duration::from_secs(5))
            .await
            .expect("the node stops cleanly");
        for t in self.tasks {
            let _ = tokio::time::timeout(Duration::from_secs(5), t).await;
        }
    }
}

/// Starts the node with `params`, a plant at `start` integrating cmd_vel every 10 ms and
/// publishing odom, and a client node; all on `domain`.
async fn start(domain: u16, params: &[(&str, ParamValue)], start: [f64; 3]) -> Stack {
    start_plant(domain, params, start, false).await
}

/// As [`start`]; the plant reads cmd_vel as TwistStamped when `stamped`.
async fn start_plant(domain: u16, params: &[(&str, ParamValue)], start: [f64; 3], stamped: bool) -> Stack {
    ros_node::init_tracing(None, &[]);
    let shutdown = Shutdown::new();
    let mut cfg = NodeConfig::new("nmpc_controller", domain);
    for (k, v) in params {
        cfg = cfg.param(k, v.clone());
    }
    let node = ros_node::spawn::<NmpcControllerNode>(cfg).expect("node starts");

    let log = Arc::new(Mutex::new(PlantLog {
        pose: start,
        ..Default::default()
    }));
    let (mut plant, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("plant", domain)).expect("plant node");
    let odom_pub = plant
        .publisher::<Odometry>("odom", qos::reliable(5))
        .expect("odom publisher");
    let cmd_vel = CmdVelSubscription::new(&mut plant, "cmd_vel", stamped).expect("cmd_vel subscription");
    let plant_log = Arc::clone(&log);
    let sd = shutdown.clone();
    let plant_task = tokio::spawn(async move {
        let _keep = &plant;
        // One stream of (header if stamped, twist), whichever type is subscribed.
        let mut cmds = std::pin::pin!(cmd_vel.stream());
        let mut tick = tokio::time::interval(Duration::from_millis(10));
        let mut twist = Twist::default();
        loop {
            tokio::select! {
                _ = sd.wait() => break,
                m = cmds.next() => if let Some(Ok((header, t))) = m {
                    twist = t;
                    let mut l = plant_log.lock().unwrap();
                    l.cmds.push((Instant::now(), t));
                    l.headers.extend(header);
                },
                _ = tick.tick() => {
                    let pose = {
                        let mut l = plant_log.lock().unwrap();
                        let [x, y, yaw] = l.pose;
                        let (s, c) = yaw.sin_cos();
                        let (vx, vy, wz) = (twist.linear.x, twist.linear.y, twist.angular.z);
                        l.pose = [x + 0.01 * (c * vx - s * vy), y + 0.01 * (s * vx + c * vy), yaw + 0.01 * wz];
                        l.pose
                    };
                    let odom = Odometry {
                        header: Header::new(plant.clock().now(), "odom"),
                        child_frame_id: "base_link".into(),
                        pose: PoseWithCovariance { pose: interfaces::geometry_msgs::Pose::from_xy_yaw(pose[0], pose[1], pose[2]), ..Default::default() },
                        ..Default::default()
                    };
                    if !plant_log.lock().unwrap().mute {
                        let _ = odom_pub.publish(odom);
                    }
                }
            }
        }
    });
    let (client, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("test_client", domain)).expect("client node");
    Stack {
        shutdown,
        node,
        client,
        log,
        tasks: vec![plant_task],
    }
}

async fn action_client<A: RosAction>(rt: &mut NodeRuntime, name: &str) -> GoalClient<A> {
    let c = GoalClient::<A>::new(rt, name).expect("action client");
    c.wait_for_server(rt, T).await.expect("action server");
    c
}

fn pose(x: f64, y: f64, yaw: f64) -> PoseStamped {
    PoseStamped::from_xy_yaw("odom", Default::default(), x, y, yaw)
}

/// Sends `goal` (resent until acknowledged) and checks it was accepted.
async fn send_goal<A: RosAction>(c: &GoalClient<A>, goal: A::Goal) -> interfaces::GoalId {
    c.send_goal(goal, T).await.expect("goal accepted")
}

/// The node's parameter services, matched.
async fn param_client(rt: &mut NodeRuntime) -> ParamClient {
    let pc = ParamClient::new(rt, "/nmpc_controller", T).expect("parameter client");
    pc.wait(rt).await.expect("parameter services");
    pc
}

fn fast() -> Vec<(&'static str, ParamValue)> {
    vec![
        ("dt", ParamValue::Double(0.1)),
        ("N", ParamValue::Integer(20)),
        ("R", ParamValue::DoubleArray(vec![1.0; 4])),
        ("u_min", ParamValue::Double(-10.0)),
        ("u_max", ParamValue::Double(10.0)),
    ]
}

fn percentile(sorted: &[f64], q: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * q).round() as usize]
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn reach_pose_succeeds_near_the_goal_and_stops() {
    let mut s = start(50, &fast(), [0.0, 0.0, 0.0]).await;
    let c = action_client::<ReachPose>(&mut s.client, "reach_pose").await;
    let goal = ReachPoseGoal {
        pose: pose(0.8, 0.4, 0.5),
        ..Default::default()
    };
    let id = send_goal(&c, goal).await;
    let mut solve_times = Vec::new();
    let mut distances = Vec::new();
    let (status, result): (GoalStatusEnum, ReachPoseResult) = {
        let outcome = tokio::time::timeout(
            T,
            c.result(id, None, |f| {
                solve_times.push(f.solve_time as f64);
                distances.push(f.distance_remaining as f64);
            }),
        )
        .await;
        outcome.map(|r| r.expect("result")).unwrap_or_else(|_| {
            let msg = {
                let l = s.log.lock().unwrap();
                format!(
                    "plant at {:?}, {} commands, last {:?}",
                    l.pose,
                    l.cmds.len(),
                    l.cmds.last()
                )
            };
            panic!("no result within 15 s; {msg}, {} feedbacks", distances.len())
        })
    };
    assert_eq!(status, GoalStatusEnum::Succeeded, "{result:?}");
    assert_eq!(result.error_code, ReachPoseResult::NONE);
    let (x, y, yaw) = result.final_pose.pose.xy_yaw();
    assert!(
        (x - 0.8).hypot(y - 0.4) <= 0.05 && (yaw - 0.5).abs() <= 0.05,
        "final pose ({x}, {y}, {yaw})"
    );
    assert!(!distances.is_empty(), "feedback arrived");
    assert!(
        distances.first() > distances.last(),
        "distance remaining shrinks: {distances:?}"
    );
    // The last command is zero, and the plant really is at the goal.
    tokio::time::sleep(Duration::from_millis(200)).await;
    {
        let l = s.log.lock().unwrap();
        let last = l.cmds.last().expect("commands").1;
        assert_eq!(last, Twist::default());
        let p = l.pose;
        assert!((p[0] - 0.8).hypot(p[1] - 0.4) <= 0.06, "plant at {p:?}");
    }
    solve_times.sort_by(f64::total_cmp);
    eprintln!(
        "reach_pose over DDS: {} feedbacks, solve time p50 {:.2} ms, p90 {:.2} ms, max {:.2} ms",
        solve_times.len(),
        1e3 * percentile(&solve_times, 0.5),
        1e3 * percentile(&solve_times, 0.9),
        1e3 * percentile(&solve_times, 1.0)
    );
    s.stop().await;
}

async fn plan(
    c: &GoalClient<ComputePathToPose>,
    goal: ComputePathToPoseGoal,
) -> (GoalStatusEnum, ComputePathToPoseResult) {
    let id = send_goal(c, goal).await;
    c.result(id, Some(T), |_| {}).await.expect("result in time")
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn compute_path_to_pose_has_nav2_codes() {
    let mut p = fast();
    p.push(("known_obstacles", ParamValue::DoubleArray(vec![1.0, -0.1, 0.3])));
    let mut s = start(51, &p, [0.0, 0.0, 0.0]).await;
    let plan_sub = s
        .client
        .subscription::<Path>("plan", qos::latched())
        .expect("plan subscription");
    let c = action_client::<ComputePathToPose>(&mut s.client, "compute_path_to_pose").await;
    // Wait until the node has odometry (the plan starts at the current pose).
    tokio::time::sleep(Duration::from_millis(300)).await;

    let goal_in_obstacle = ComputePathToPoseGoal {
        goal: pose(1.1, 0.1, 0.0),
        ..Default::default()
    };
    let (status, r) = plan(&c, goal_in_obstacle).await;
    assert_eq!(status, GoalStatusEnum::Aborted);
    assert_eq!(r.error_code, ComputePathToPoseResult::GOAL_OCCUPIED, "{}", r.error_msg);

    let start_in_obstacle = ComputePathToPoseGoal {
        goal: pose(2.0, 0.0, 0.0),
        start: pose(0.9, 0.0, 0.0),
        use_start: true,
        ..Default::default()
    };
    let (_, r) = plan(&c, start_in_obstacle).await;
    assert_eq!(r.error_code, ComputePathToPoseResult::START_OCCUPIED, "{}", r.error_msg);

    let bad_planner = ComputePathToPoseGoal {
        goal: pose(2.0, 0.0, 0.0),
        planner_id: "GridBased".into(),
        ..Default::default()
    };
    let (_, r) = plan(&c, bad_planner).await;
    assert_eq!(
        r.error_code,
        ComputePathToPoseResult::INVALID_PLANNER,
        "{}",
        r.error_msg
    );

    // Feasible: the NMPC rollout around the obstacle from the current pose.
    let ok = ComputePathToPoseGoal {
        goal: pose(2.0, 0.2, 0.0),
        ..Default::default()
    };
    let (status, r) = plan(&c, ok).await;
    assert_eq!(status, GoalStatusEnum::Succeeded, "{}", r.error_msg);
    assert_eq!(r.error_code, 0);
    let first = r.path.poses.first().expect("path").pose.xy_yaw();
    let last = r.path.poses.last().expect("path").pose.xy_yaw();
    assert!(first.0.hypot(first.1) < 0.05, "starts at the robot: {first:?}");
    assert!((last.0 - 2.0).hypot(last.1 - 0.2) <= 0.05, "ends at the goal: {last:?}");
    for p in &r.path.poses {
        let (x, y, _) = p.pose.xy_yaw();
        assert!(
            (x - 1.0).hypot(y + 0.1) >= 0.3 + 0.2 - 0.02,
            "({x}, {y}) inside the keep-out disc"
        );
    }
    let published = tokio::time::timeout(T, plan_sub.async_take())
        .await
        .expect("plan published")
        .expect("read")
        .0;
    assert_eq!(published.poses.len(), r.path.poses.len());
    s.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn cancel_commands_zero_at_once_and_nothing_else_after() {
    let dt_s = 0.25;
    let mut p = fast();
    p[0] = ("dt", ParamValue::Double(dt_s));
    let mut s = start(52, &p, [0.0, 0.0, 0.0]).await;
    let c = action_client::<ReachPose>(&mut s.client, "reach_pose").await;
    let goal = ReachPoseGoal {
        pose: pose(5.0, 0.0, 0.0),
        ..Default::default()
    };
    let id = send_goal(&c, goal).await;
    let result = c.result(id, Some(T), |_| {});
    // Let it drive for a while.
    tokio::time::timeout(T, async {
        loop {
            tokio::time::sleep(Duration::from_millis(20)).await;
            let l = s.log.lock().unwrap();
            if l.cmds.iter().filter(|(_, t)| t.linear.x > 0.1).count() >= 2 {
                break;
            }
        }
    })
    .await
    .expect("the robot drives");
    let t_cancel = Instant::now();
    let cancel = c.cancel(id, T).await;
    let t_answered = Instant::now();
    assert!(cancel.is_ok(), "cancel answered: {cancel:?}");
    let (status, r) = result.await.expect("result in time");
    assert_eq!(status, GoalStatusEnum::Canceled, "{r:?}");
    tokio::time::sleep(Duration::from_secs_f64(2.0 * dt_s)).await;
    let after: Vec<(Instant, Twist)> = s
        .log
        .lock()
        .unwrap()
        .cmds
        .iter()
        .filter(|(t, _)| *t >= t_cancel)
        .copied()
        .collect();
    let first_zero = after
        .iter()
        .position(|(_, t)| *t == Twist::default())
        .expect("a zero command after the cancel");
    let latency = after[first_zero].0 - t_cancel;
    eprintln!(
        "cancel -> zero cmd_vel: {:.2} ms (control period {dt_s} s)",
        latency.as_secs_f64() * 1e3
    );
    // "At once", without a wall-clock bound (shared machines): the zero comes before the next
    // control step would have moved the robot, i.e. from the cancel's acknowledgement on the node
    // commands nothing but zero.
    assert!(
        after
            .iter()
            .filter(|(t, _)| *t >= t_answered)
            .all(|(_, t)| *t == Twist::default()),
        "a motion command after the cancel was acknowledged"
    );
    assert!(
        after[first_zero..].iter().all(|(_, t)| *t == Twist::default()),
        "nothing but zero after the cancel"
    );
    s.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn refused_parameter_set_keeps_the_old_value() {
    let mut s = start(53, &[], [0.0, 0.0, 0.0]).await;
    let pc = param_client(&mut s.client).await;
    // Accepted: new weights.
    let r = pc
        .set("Q", ParamValue::DoubleArray(vec![100.0, 100.0, 500.0]))
        .await
        .expect("set answered");
    assert_eq!(r, Ok(()));
    // Refused: horizon 0, a Q of the wrong length, a positive lower wheel limit.
    for (name, v, says) in [
        ("N", ParamValue::Integer(0), "`N`"),
        ("Q", ParamValue::DoubleArray(vec![1.0, 2.0]), "`Q`"),
        ("u_min", ParamValue::Double(2.0), "u_min"),
    ] {
        let reason = pc.set(name, v).await.expect("set answered").expect_err("refused");
        assert!(reason.contains(says), "{name}: {reason}");
    }
    let values = pc.get(&["N", "Q", "u_min"]).await.expect("get");
    assert_eq!(
        values,
        vec![
            ParamValue::Integer(20),
            ParamValue::DoubleArray(vec![100.0, 100.0, 500.0]),
            ParamValue::Double(-4.0)
        ]
    );
    s.stop().await;
}

async fn reach(c: &GoalClient<ReachPose>, goal: ReachPoseGoal) -> (GoalStatusEnum, ReachPoseResult) {
    let id = send_goal(c, goal).await;
    c.result(id, Some(T), |_| {}).await.expect("result in time")
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn preemption_invalid_goals_and_stale_odometry_abort_with_codes() {
    let mut s = start(54, &fast(), [0.0, 0.0, 0.0]).await;
    let c = action_client::<ReachPose>(&mut s.client, "reach_pose").await;

    // A far goal, preempted by a near one: the first ends ABORTED, the second SUCCEEDED.
    let far = ReachPoseGoal {
        pose: pose(5.0, 0.0, 0.0),
        ..Default::default()
    };
    let far_id = send_goal(&c, far).await;
    let far_result = c.result(far_id, Some(T), |_| {});
    tokio::time::sleep(Duration::from_millis(300)).await;
    let near = ReachPoseGoal {
        pose: pose(0.2, 0.3, 0.0),
        ..Default::default()
    };
    let (near_status, near_r) = reach(&c, near).await;
    let (far_status, far_r) = far_result.await.expect("far result");
    assert_eq!(far_status, GoalStatusEnum::Aborted, "{far_r:?}");
    assert!(far_r.error_msg.contains("preempted"), "{}", far_r.error_msg);
    assert_eq!(near_status, GoalStatusEnum::Succeeded, "{near_r:?}");

    // NaN in the goal, a negative tolerance, a foreign frame.
    let (st, r) = reach(
        &c,
        ReachPoseGoal {
            pose: pose(f64::NAN, 0.0, 0.0),
            ..Default::default()
        },
    )
    .await;
    assert_eq!(
        (st, r.error_code),
        (GoalStatusEnum::Aborted, ReachPoseResult::INVALID_GOAL),
        "{}",
        r.error_msg
    );
    let (_, r) = reach(
        &c,
        ReachPoseGoal {
            pose: pose(1.0, 0.0, 0.0),
            xy_tolerance: -1.0,
            ..Default::default()
        },
    )
    .await;
    assert_eq!(r.error_code, ReachPoseResult::INVALID_GOAL, "{}", r.error_msg);
    let mut in_map = pose(1.0, 0.0, 0.0);
    in_map.header.frame_id = "map".into();
    let (_, r) = reach(
        &c,
        ReachPoseGoal {
            pose: in_map,
            ..Default::default()
        },
    )
    .await;
    assert_eq!(r.error_code, ReachPoseResult::TF_ERROR, "{}", r.error_msg);

    // Odometry stops: ODOM_STALE, and the robot is commanded to zero.
    s.log.lock().unwrap().mute = true;
    let (st, r) = reach(
        &c,
        ReachPoseGoal {
            pose: pose(1.0, 0.0, 0.0),
            ..Default::default()
        },
    )
    .await;
    assert_eq!(
        (st, r.error_code),
        (GoalStatusEnum::Aborted, ReachPoseResult::ODOM_STALE),
        "{}",
        r.error_msg
    );
    tokio::time::sleep(Duration::from_millis(100)).await;
    assert_eq!(s.log.lock().unwrap().cmds.last().map(|c| c.1), Some(Twist::default()));
    s.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn enable_stamped_cmd_vel_publishes_twist_stamped() {
    let mut p = fast();
    p.push(("enable_stamped_cmd_vel", ParamValue::Boolean(true)));
    let mut s = start_plant(105, &p, [0.0, 0.0, 0.0], true).await;
    let c = action_client::<ReachPose>(&mut s.client, "reach_pose").await;
    let goal = ReachPoseGoal {
        pose: pose(0.5, 0.2, 0.0),
        ..Default::default()
    };
    let (status, r) = reach(&c, goal).await;
    // The plant only reads TwistStamped: the goal is reached on stamped commands alone.
    assert_eq!(status, GoalStatusEnum::Succeeded, "{r:?}");
    {
        let l = s.log.lock().unwrap();
        assert!(
            l.cmds.iter().any(|(_, t)| t.linear.x > 0.05),
            "no driving TwistStamped among {} commands",
            l.cmds.len()
        );
        assert_eq!(l.headers.len(), l.cmds.len());
        assert!(
            l.headers.iter().all(|h| h.frame_id == "base_link"),
            "{:?}",
            l.headers.first()
        );
        // Stamped with the node's clock (wall time here): increasing, and not left at zero.
        assert!(l.headers.iter().all(|h| h.stamp.sec > 0), "{:?}", l.headers.first());
        assert!(l
            .headers
            .windows(2)
            .all(|w| w[1].stamp.to_nanos() >= w[0].stamp.to_nanos()));
    }
    // Start-up only: a live set is refused with the reason, the value stays.
    let pc = param_client(&mut s.client).await;
    let reason = pc
        .set("enable_stamped_cmd_vel", ParamValue::Boolean(false))
        .await
        .expect("set answered")
        .expect_err("refused");
    assert!(reason.contains("read-only"), "{reason}");
    s.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn cancel_stops_a_running_compute_path_to_pose() {
    // A rollout that would run for minutes: 300 m at 0.1 m/s (wheels at 1 rad/s), dt 0.01 s,
    // 300 000 control steps, within a 600 s budget. Uncanceled, no result would come within T.
    let mut p = fast();
    p.retain(|(k, _)| !["dt", "u_min", "u_max"].contains(k));
    p.extend([
        ("dt", ParamValue::Double(0.01)),
        ("u_min", ParamValue::Double(-1.0)),
        ("u_max", ParamValue::Double(1.0)),
        ("planner_time_budget", ParamValue::Double(600.0)),
        ("planner_max_sim_time", ParamValue::Double(3600.0)),
    ]);
    let mut s = start(106, &p, [0.0, 0.0, 0.0]).await;
    let c = action_client::<ComputePathToPose>(&mut s.client, "compute_path_to_pose").await;
    // Wait until the node has odometry (the plan starts at the current pose).
    tokio::time::sleep(Duration::from_millis(300)).await;
    let far = ComputePathToPoseGoal {
        goal: pose(300.0, 0.0, 0.0),
        ..Default::default()
    };
    let id = send_goal(&c, far).await;
    let result = c.result(id, Some(T), |_| {});
    // Let the rollout run.
    tokio::time::sleep(Duration::from_millis(500)).await;
    let t_cancel = Instant::now();
    let cancel = c.cancel(id, T).await.expect("cancel answered");
    assert_eq!(cancel.return_code, ros_node::CancelGoalResponseEnum::None);
    assert_eq!(
        cancel.goals_canceling.iter().map(|g| g.goal_id).collect::<Vec<_>>(),
        vec![id]
    );
    let (status, r) = result.await.expect("result in time");
    eprintln!(
        "compute_path_to_pose cancel -> result: {:.1} ms",
        t_cancel.elapsed().as_secs_f64() * 1e3
    );
    assert_eq!(status, GoalStatusEnum::Canceled, "{}", r.error_msg);
    assert_eq!(r.error_code, ComputePathToPoseResult::NONE);
    assert!(r.path.poses.is_empty());
    // The planner (one NMPC, behind a lock) is free again: the canceled rollout did not run on.
    let near = ComputePathToPoseGoal {
        goal: pose(0.3, 0.1, 0.0),
        planner_id: "horizon".into(),
        ..Default::default()
    };
    let (status, r) = plan(&c, near).await;
    assert_eq!(status, GoalStatusEnum::Succeeded, "{}", r.error_msg);
    s.stop().await;
}

/// A localization's `map -> odom` on `/tf_static` (transient local: late joiners get it).
async fn publish_map_to_odom(rt: &mut NodeRuntime, x: f64, y: f64, yaw: f64) -> ros_node::Publisher<TFMessage> {
    let p = rt
        .publisher::<TFMessage>("/tf_static", qos::tf_static())
        .expect("tf_static publisher");
    let t = TransformStamped::planar(Default::default(), "map", "odom", x, y, yaw);
    p.async_publish(TFMessage { transforms: vec![t] })
        .await
        .expect("tf_static published");
    p
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn goals_in_map_are_transformed_and_bad_goals_end_at_once_naming_the_field() {
    let mut s = start(122, &fast(), [0.0, 0.0, 0.0]).await;
    let _tf = publish_map_to_odom(&mut s.client, 1.5, -0.7, 0.4).await;
    let c = action_client::<ReachPose>(&mut s.client, "reach_pose").await;
    // (0.8, 0.4, 0.5) in odom, given in map.
    let (sn, cs) = 0.4f64.sin_cos();
    let map_goal = PoseStamped::from_xy_yaw(
        "map",
        Default::default(),
        1.5 + cs * 0.8 - sn * 0.4,
        -0.7 + sn * 0.8 + cs * 0.4,
        0.9,
    );
    let mut result = None;
    // The static transform may take a moment to be matched: TF_ERROR until then.
    for _ in 0..50 {
        let r = reach(
            &c,
            ReachPoseGoal {
                pose: map_goal.clone(),
                ..Default::default()
            },
        )
        .await;
        if r.1.error_code != ReachPoseResult::TF_ERROR {
            result = Some(r);
            break;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    let (status, r) = result.expect("map -> odom never arrived");
    assert_eq!(status, GoalStatusEnum::Succeeded, "{r:?}");
    let p = s.log.lock().unwrap().pose;
    assert!(
        (p[0] - 0.8).hypot(p[1] - 0.4) <= 0.06 && (p[2] - 0.5).abs() <= 0.06,
        "plant (odom) at {p:?}"
    );

    let bad = |f: &dyn Fn(&mut PoseStamped)| {
        let mut g = pose(1.0, 0.0, 0.0);
        f(&mut g);
        ReachPoseGoal {
            pose: g,
            ..Default::default()
        }
    };
    let cases: [(ReachPoseGoal, u16, &str); 4] = [
        (
            bad(&|g| g.pose.position.y = f64::INFINITY),
            ReachPoseResult::INVALID_GOAL,
            "pose.position.y",
        ),
        (
            bad(&|g| g.pose.orientation.w = 0.0),
            ReachPoseResult::INVALID_GOAL,
            "pose.orientation",
        ),
        (
            bad(&|g| g.pose.position.x = 1e9),
            ReachPoseResult::INVALID_GOAL,
            "pose.position.x",
        ),
        (
            bad(&|g| g.header.frame_id = "mapp".into()),
            ReachPoseResult::TF_ERROR,
            "mapp",
        ),
    ];
    for (goal, code, field) in cases {
        let t0 = Instant::now();
        let (st, r) = reach(&c, goal).await;
        assert_eq!((st, r.error_code), (GoalStatusEnum::Aborted, code), "{}", r.error_msg);
        assert!(r.error_msg.contains(field), "`{}` does not name {field}", r.error_msg);
        eprintln!(
            "bad reach_pose goal ({field}) ended in {:.1} ms: {}",
            t0.elapsed().as_secs_f64() * 1e3,
            r.error_msg
        );
    }
    // A finite non-unit quaternion is normalized, not refused.
    let mut scaled = pose(0.8, 0.4, 0.5);
    scaled.pose.orientation.z *= 3.0;
    scaled.pose.orientation.w *= 3.0;
    let (st, r) = reach(
        &c,
        ReachPoseGoal {
            pose: scaled,
            ..Default::default()
        },
    )
    .await;
    assert_eq!(st, GoalStatusEnum::Succeeded, "{r:?}");

    // compute_path_to_pose: a goal in map planned in odom; an unknown frame is TF_ERROR 202.
    let pc = action_client::<ComputePathToPose>(&mut s.client, "compute_path_to_pose").await;
    let id = send_goal(
        &pc,
        ComputePathToPoseGoal {
            goal: map_goal.clone(),
            ..Default::default()
        },
    )
    .await;
    let (st, r) = pc.result(id, Some(T), |_| {}).await.expect("plan result");
    assert_eq!(st, GoalStatusEnum::Succeeded, "{r:?}");
    assert_eq!(r.path.header.frame_id, "odom");
    let (x, y, _) = r.path.poses.last().expect("poses").pose.xy_yaw();
    assert!((x - 0.8).hypot(y - 0.4) <= 0.06, "path ends at ({x}, {y}) in odom");
    let mut lost = map_goal;
    lost.header.frame_id = "mapp".into();
    let id = send_goal(
        &pc,
        ComputePathToPoseGoal {
            goal: lost,
            ..Default::default()
        },
    )
    .await;
    let (st, r) = pc.result(id, Some(T), |_| {}).await.expect("plan result");
    assert_eq!(
        (st, r.error_code),
        (GoalStatusEnum::Aborted, ComputePathToPoseResult::TF_ERROR),
        "{r:?}"
    );
    assert!(
        r.error_msg.contains("mapp") && r.error_msg.contains("goal.pose"),
        "{}",
        r.error_msg
    );
    s.stop().await;
}
