//! The nmpc_controller node over DDS on loopback (domains 50..69 and 105..109), in one process
//! with a tiny in-test plant (integrates cmd_vel, Twist or TwistStamped, publishes odom):
//! ReachPose reaches the goal and stops, ComputePathToPose answers with Nav2's codes, cancel
//! commands zero at once, a canceled ComputePathToPose stops planning and ends CANCELED, a
//! refused parameter set keeps the old value, and `enable_stamped_cmd_vel` publishes TwistStamped.

use futures::StreamExt;
use interfaces::geometry_msgs::{PoseStamped, PoseWithCovariance, Twist, TwistStamped};
use interfaces::nav2_msgs::{ComputePathToPose, ComputePathToPoseGoal, ComputePathToPoseResult};
use interfaces::nav_msgs::{Odometry, Path};
use interfaces::omninav_msgs::{ReachPose, ReachPoseGoal, ReachPoseResult};
use interfaces::std_msgs::Header;
use interfaces::{GoalStatusEnum, RosAction};
use nmpc_controller::node::run_nmpc_controller;
use params::{call_service, qos, NoParams, NodeConfig, NodeRuntime, ParameterValue, Shutdown};
use ros2_client::action::ActionClient;
use ros2_client::parameters::raw;
use ros2_client::rcl_interfaces::{
    GetParametersRequest, GetParametersResponse, SetParametersRequest, SetParametersResponse,
};
use ros2_client::{Client, ServiceMapping, ServiceTypeName};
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
    client: NodeRuntime,
    log: Arc<Mutex<PlantLog>>,
    tasks: Vec<tokio::task::JoinHandle<()>>,
}

impl Stack {
    async fn stop(self) {
        self.shutdown.trigger();
        for t in self.tasks {
            let _ = tokio::time::timeout(Duration::from_secs(5), t).await;
        }
    }
}

/// Starts the node with `params`, a plant at `start` integrating cmd_vel every 10 ms and
/// publishing odom, and a client node; all on `domain`.
async fn start(domain: u16, params: &[(&str, ParameterValue)], start: [f64; 3]) -> Stack {
    start_plant(domain, params, start, false).await
}

/// As [`start`]; the plant reads cmd_vel as TwistStamped when `stamped`.
async fn start_plant(domain: u16, params: &[(&str, ParameterValue)], start: [f64; 3], stamped: bool) -> Stack {
    params::init_tracing(None, &[]);
    let shutdown = Shutdown::new();
    let mut cfg = NodeConfig::new("nmpc_controller", domain);
    for (k, v) in params {
        cfg = cfg.param(k, v.clone());
    }
    let sd = shutdown.clone();
    let node = tokio::spawn(async move {
        if let Err(e) = run_nmpc_controller(cfg, sd).await {
            panic!("node failed: {e}");
        }
    });

    let log = Arc::new(Mutex::new(PlantLog {
        pose: start,
        ..Default::default()
    }));
    let (mut plant, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("plant", domain)).expect("plant node");
    let odom_pub = plant
        .publisher::<Odometry>("odom", qos::reliable(5))
        .expect("odom publisher");
    let (plain_sub, stamped_sub) = if stamped {
        let s = plant.subscription::<TwistStamped>("cmd_vel", qos::default());
        (None, Some(s.expect("cmd_vel subscription")))
    } else {
        let s = plant.subscription::<Twist>("cmd_vel", qos::default());
        (Some(s.expect("cmd_vel subscription")), None)
    };
    let plant_log = Arc::clone(&log);
    let sd = shutdown.clone();
    let plant_task = tokio::spawn(async move {
        let _keep = &plant;
        // One stream of (header if stamped, twist), whichever type is subscribed.
        let mut cmds = match (&plain_sub, &stamped_sub) {
            (Some(s), _) => s.async_stream().map(|r| r.map(|(t, _)| (None, t))).boxed(),
            (_, Some(s)) => s
                .async_stream()
                .map(|r| r.map(|(t, _)| (Some(t.header), t.twist)))
                .boxed(),
            _ => futures::stream::pending().boxed(),
        };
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
        client,
        log,
        tasks: vec![node, plant_task],
    }
}

async fn action_client<A: RosAction>(rt: &mut NodeRuntime, name: &str) -> ActionClient<A::Goal, A::Result, A::Feedback>
where
    A::Goal: 'static,
    A::Result: 'static,
{
    let c = rt.action_client::<A>(name).expect("action client");
    rt.wait_for_service(c.goal_client(), T).await.expect("goal service");
    rt.wait_for_service(c.result_client(), T).await.expect("result service");
    rt.wait_for_service(c.cancel_client(), T).await.expect("cancel service");
    c
}

fn pose(x: f64, y: f64, yaw: f64) -> PoseStamped {
    PoseStamped::from_xy_yaw("odom", Default::default(), x, y, yaw)
}

/// Sends `goal` and checks it was accepted; sends it again when unanswered within 3 s (at most 3
/// times): a request written before the server's reader matched ours is lost, and ros2-client's
/// service wait only sees the client side (the ReachPose leaf resends the same way).
async fn send_goal<G, R, F>(c: &ActionClient<G, R, F>, goal: G) -> interfaces::GoalId
where
    G: ros2_client::Message + Clone + 'static,
    R: ros2_client::Message + Clone,
    F: ros2_client::Message,
{
    for _ in 0..3 {
        if let Ok(r) = tokio::time::timeout(Duration::from_secs(3), c.async_send_goal(goal.clone())).await {
            let (id, resp) = r.expect("sent");
            assert!(resp.accepted, "goal refused");
            return id;
        }
    }
    panic!("the goal request was never answered");
}

fn fast() -> Vec<(&'static str, ParameterValue)> {
    vec![
        ("dt", ParameterValue::Double(0.1)),
        ("N", ParameterValue::Integer(20)),
        ("R", ParameterValue::DoubleArray(vec![1.0; 4])),
        ("u_min", ParameterValue::Double(-10.0)),
        ("u_max", ParameterValue::Double(10.0)),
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
        let mut fb = std::pin::pin!(c.feedback_stream(id));
        let mut res = std::pin::pin!(c.async_request_result(id));
        tokio::time::timeout(T, async {
            loop {
                tokio::select! {
                    r = &mut res => break r.expect("result"),
                    Some(Ok(f)) = fb.next() => {
                        solve_times.push(f.solve_time as f64);
                        distances.push(f.distance_remaining as f64);
                    }
                }
            }
        })
        .await
        .unwrap_or_else(|_| {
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
    c: &ActionClient<ComputePathToPoseGoal, ComputePathToPoseResult, <ComputePathToPose as RosAction>::Feedback>,
    goal: ComputePathToPoseGoal,
) -> (GoalStatusEnum, ComputePathToPoseResult) {
    let id = send_goal(c, goal).await;
    tokio::time::timeout(T, c.async_request_result(id))
        .await
        .expect("result in time")
        .expect("result")
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn compute_path_to_pose_has_nav2_codes() {
    let mut p = fast();
    p.push(("known_obstacles", ParameterValue::DoubleArray(vec![1.0, -0.1, 0.3])));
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
    p[0] = ("dt", ParameterValue::Double(dt_s));
    let mut s = start(52, &p, [0.0, 0.0, 0.0]).await;
    let c = action_client::<ReachPose>(&mut s.client, "reach_pose").await;
    let goal = ReachPoseGoal {
        pose: pose(5.0, 0.0, 0.0),
        ..Default::default()
    };
    let id = send_goal(&c, goal).await;
    let result = c.async_request_result(id);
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
    let cancel = tokio::time::timeout(T, c.async_cancel_goal(id, ros2_client::builtin_interfaces::Time::ZERO))
        .await
        .expect("cancel answered");
    let t_answered = Instant::now();
    assert!(cancel.is_ok());
    let (status, r) = tokio::time::timeout(T, result)
        .await
        .expect("result in time")
        .expect("result");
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

fn param_client<Req: ros2_client::Message + Clone + 'static, Resp: ros2_client::Message + 'static>(
    rt: &mut NodeRuntime,
    service: &str,
    type_name: &str,
) -> Client<Req, Resp> {
    let name = ros2_client::Name::parse(&format!("/nmpc_controller/{service}")).expect("name");
    rt.node_mut()
        .create_client(
            ServiceMapping::Enhanced,
            &name,
            &ServiceTypeName::new("rcl_interfaces", type_name),
            qos::services(),
            qos::services(),
        )
        .expect("client")
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn refused_parameter_set_keeps_the_old_value() {
    let mut s = start(53, &[], [0.0, 0.0, 0.0]).await;
    let set: Client<SetParametersRequest, SetParametersResponse> =
        param_client(&mut s.client, "set_parameters", "SetParameters");
    let get: Client<GetParametersRequest, GetParametersResponse> =
        param_client(&mut s.client, "get_parameters", "GetParameters");
    s.client.wait_for_service(&set, T).await.expect("set service");
    s.client.wait_for_service(&get, T).await.expect("get service");
    let set_one = |name: &str, v: ParameterValue| SetParametersRequest {
        parameter: vec![raw::Parameter {
            name: name.into(),
            value: v.into(),
        }],
    };
    // Accepted: new weights.
    let r = call_service(
        &set,
        set_one("Q", ParameterValue::DoubleArray(vec![100.0, 100.0, 500.0])),
        T,
    )
    .await
    .expect("set");
    assert!(r.results[0].successful, "{}", r.results[0].reason);
    // Refused: horizon 0, a Q of the wrong length, a positive lower wheel limit.
    for (name, v, says) in [
        ("N", ParameterValue::Integer(0), "`N`"),
        ("Q", ParameterValue::DoubleArray(vec![1.0, 2.0]), "`Q`"),
        ("u_min", ParameterValue::Double(2.0), "u_min"),
    ] {
        let r = call_service(&set, set_one(name, v), T).await.expect("set");
        assert!(!r.results[0].successful, "{name} accepted");
        assert!(r.results[0].reason.contains(says), "{name}: {}", r.results[0].reason);
    }
    let got = call_service(
        &get,
        GetParametersRequest {
            names: vec!["N".into(), "Q".into(), "u_min".into()],
        },
        T,
    )
    .await
    .expect("get");
    let values: Vec<ParameterValue> = got.values.into_iter().map(ParameterValue::from).collect();
    assert_eq!(
        values,
        vec![
            ParameterValue::Integer(20),
            ParameterValue::DoubleArray(vec![100.0, 100.0, 500.0]),
            ParameterValue::Double(-4.0)
        ]
    );
    s.stop().await;
}

async fn reach(
    c: &ActionClient<ReachPoseGoal, ReachPoseResult, <ReachPose as RosAction>::Feedback>,
    goal: ReachPoseGoal,
) -> (GoalStatusEnum, ReachPoseResult) {
    let id = send_goal(c, goal).await;
    tokio::time::timeout(T, c.async_request_result(id))
        .await
        .expect("result in time")
        .expect("result")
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
    let far_result = c.async_request_result(far_id);
    tokio::time::sleep(Duration::from_millis(300)).await;
    let near = ReachPoseGoal {
        pose: pose(0.2, 0.3, 0.0),
        ..Default::default()
    };
    let (near_status, near_r) = reach(&c, near).await;
    let (far_status, far_r) = tokio::time::timeout(T, far_result)
        .await
        .expect("far result")
        .expect("far");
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
    p.push(("enable_stamped_cmd_vel", ParameterValue::Boolean(true)));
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
    let set: Client<SetParametersRequest, SetParametersResponse> =
        param_client(&mut s.client, "set_parameters", "SetParameters");
    s.client.wait_for_service(&set, T).await.expect("set service");
    let r = call_service(
        &set,
        SetParametersRequest {
            parameter: vec![raw::Parameter {
                name: "enable_stamped_cmd_vel".into(),
                value: ParameterValue::Boolean(false).into(),
            }],
        },
        T,
    )
    .await
    .expect("set");
    assert!(!r.results[0].successful);
    assert!(r.results[0].reason.contains("read-only"), "{}", r.results[0].reason);
    s.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn cancel_stops_a_running_compute_path_to_pose() {
    // A rollout that would run for minutes: 300 m at 0.1 m/s (wheels at 1 rad/s), dt 0.01 s,
    // 300 000 control steps, within a 600 s budget. Uncanceled, no result would come within T.
    let mut p = fast();
    p.retain(|(k, _)| !["dt", "u_min", "u_max"].contains(k));
    p.extend([
        ("dt", ParameterValue::Double(0.01)),
        ("u_min", ParameterValue::Double(-1.0)),
        ("u_max", ParameterValue::Double(1.0)),
        ("planner_time_budget", ParameterValue::Double(600.0)),
        ("planner_max_sim_time", ParameterValue::Double(3600.0)),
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
    let result = c.async_request_result(id);
    // Let the rollout run.
    tokio::time::sleep(Duration::from_millis(500)).await;
    let t_cancel = Instant::now();
    let cancel = tokio::time::timeout(T, c.async_cancel_goal(id, ros2_client::builtin_interfaces::Time::ZERO))
        .await
        .expect("cancel answered")
        .expect("cancel response");
    assert_eq!(
        cancel.return_code,
        ros2_client::action_msgs::CancelGoalResponseEnum::None
    );
    assert_eq!(
        cancel.goals_canceling.iter().map(|g| g.goal_id).collect::<Vec<_>>(),
        vec![id]
    );
    let (status, r) = tokio::time::timeout(T, result)
        .await
        .expect("result in time")
        .expect("result");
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
