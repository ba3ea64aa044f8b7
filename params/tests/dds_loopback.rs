//! DDS over loopback, in one process, each node with its own Context: a topic between two
//! nodes (with remap and namespace resolution), and the parameter services (a set refused by
//! validation keeps the old value) called from a second node.

use interfaces::geometry_msgs::Twist;
use params::{call_service, qos, NoParams, NodeConfig, NodeParams, NodeRuntime, ParamError, ParamSpec, ParameterValue};
use ros2_client::parameters::raw;
use ros2_client::rcl_interfaces::{
    DescribeParametersRequest, DescribeParametersResponse, GetParametersRequest, GetParametersResponse,
    ListParametersRequest, ListParametersResponse, SetParametersRequest, SetParametersResponse,
};
use ros2_client::{Client, Message, ServiceMapping, ServiceTypeName};
use std::time::Duration;

const T: Duration = Duration::from_secs(10);

#[derive(Debug, Clone, PartialEq)]
struct Demo {
    gain: f64,
    frame: String,
    lo_m: f64,
    hi_m: f64,
}

impl Default for Demo {
    fn default() -> Self {
        Demo {
            gain: 1.0,
            frame: "odom".into(),
            lo_m: 0.0,
            hi_m: 1.0,
        }
    }
}

impl NodeParams for Demo {
    fn specs() -> Vec<ParamSpec<Self>> {
        vec![
            Self::param("gain", "controller gain (1)", |p| &p.gain, |p| &mut p.gain).range(0.0, 10.0),
            Self::param("frame", "world frame", |p| &p.frame, |p| &mut p.frame),
            Self::param("limits.lo_m", "lower limit (m)", |p| &p.lo_m, |p| &mut p.lo_m).range(-5.0, 5.0),
            Self::param("limits.hi_m", "upper limit (m)", |p| &p.hi_m, |p| &mut p.hi_m).range(-5.0, 5.0),
        ]
    }
    fn validate(&self) -> Result<(), ParamError> {
        if self.lo_m >= self.hi_m {
            return Err(ParamError::invalid(
                "limits.lo_m",
                format!("must be below limits.hi_m = {}", self.hi_m),
            ));
        }
        Ok(())
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn two_nodes_talk_over_a_remapped_topic() {
    let (mut talker, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("talker", 10).namespace("/robot")).unwrap();
    let (mut listener, _) =
        NodeRuntime::new::<NoParams>(NodeConfig::new("listener", 10).remap("velocity", "/robot/cmd_vel")).unwrap();
    assert_eq!(talker.resolve("cmd_vel").unwrap(), "/robot/cmd_vel");
    assert_eq!(listener.resolve("velocity").unwrap(), "/robot/cmd_vel");

    let publisher = talker.publisher::<Twist>("cmd_vel", qos::default()).unwrap();
    let sub = listener.subscription::<Twist>("velocity", qos::default()).unwrap();
    talker.wait_for_subscriber(&publisher, T).await.unwrap();
    let sent = Twist::planar(0.25, -0.5, 1.5);
    // Reliable, but volatile: publish until the first sample arrives (discovery of the reverse direction).
    let got = tokio::time::timeout(T, async {
        loop {
            let _ = publisher.async_publish(sent).await;
            if let Ok(Ok((m, _))) = tokio::time::timeout(Duration::from_millis(200), sub.async_take()).await {
                return m;
            }
        }
    })
    .await
    .expect("no Twist received within 10 s");
    assert_eq!(got, sent);
}

fn client<Req: Message + Clone + 'static, Resp: Message + 'static>(
    rt: &mut NodeRuntime,
    node: &str,
    srv: &str,
) -> Client<Req, Resp> {
    // `SetParameters` is served as `<node>/set_parameters`.
    let snake: String = srv
        .chars()
        .enumerate()
        .flat_map(|(i, c)| {
            if c.is_uppercase() && i > 0 {
                vec!['_', c.to_ascii_lowercase()]
            } else {
                vec![c.to_ascii_lowercase()]
            }
        })
        .collect();
    let name = ros2_client::Name::parse(&format!("{node}/{snake}")).unwrap();
    rt.node_mut()
        .create_client(
            ServiceMapping::Enhanced,
            &name,
            &ServiceTypeName::new("rcl_interfaces", srv),
            qos::services(),
            qos::services(),
        )
        .unwrap()
}

fn set_req(name: &str, v: ParameterValue) -> SetParametersRequest {
    SetParametersRequest {
        parameter: vec![raw::Parameter {
            name: name.into(),
            value: v.into(),
        }],
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn parameter_services_refuse_invalid_sets_and_keep_old_values() {
    let cfg = NodeConfig::new("demo_node", 11).param("gain", ParameterValue::Double(2.0));
    let (server, params) = NodeRuntime::new::<Demo>(cfg).unwrap();
    assert_eq!(params.get().gain, 2.0);
    let (mut other, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("param_client", 11)).unwrap();

    let set: Client<SetParametersRequest, SetParametersResponse> = client(&mut other, "/demo_node", "SetParameters");
    let get: Client<GetParametersRequest, GetParametersResponse> = client(&mut other, "/demo_node", "GetParameters");
    let list: Client<ListParametersRequest, ListParametersResponse> =
        client(&mut other, "/demo_node", "ListParameters");
    other.wait_for_service(&set, T).await.unwrap();
    other.wait_for_service(&get, T).await.unwrap();
    other.wait_for_service(&list, T).await.unwrap();

    let names = call_service(
        &list,
        ListParametersRequest {
            prefixes: vec![],
            depth: 0,
        },
        T,
    )
    .await
    .unwrap()
    .result
    .names;
    for n in ["gain", "frame", "limits.lo_m", "limits.hi_m", "use_sim_time"] {
        assert!(names.iter().any(|x| x == n), "{n} missing from {names:?}");
    }

    // accepted
    let r = call_service(&set, set_req("gain", ParameterValue::Double(3.5)), T)
        .await
        .unwrap();
    assert!(r.results[0].successful, "{:?}", r.results[0].reason);
    assert_eq!(params.get().gain, 3.5);
    let v1 = params.version();

    // out of range: refused with the key and the range, old value kept
    let r = call_service(&set, set_req("gain", ParameterValue::Double(11.0)), T)
        .await
        .unwrap();
    assert!(!r.results[0].successful);
    assert!(
        r.results[0].reason.contains("`gain`") && r.results[0].reason.contains("[0, 10]"),
        "{}",
        r.results[0].reason
    );
    // cross-field rule
    let r = call_service(&set, set_req("limits.lo_m", ParameterValue::Double(2.0)), T)
        .await
        .unwrap();
    assert!(!r.results[0].successful);
    assert!(r.results[0].reason.contains("limits.lo_m"), "{}", r.results[0].reason);
    // wrong type
    let r = call_service(&set, set_req("frame", ParameterValue::Integer(3)), T)
        .await
        .unwrap();
    assert!(!r.results[0].successful);
    // unknown
    let r = call_service(&set, set_req("bogus", ParameterValue::Integer(3)), T)
        .await
        .unwrap();
    assert!(!r.results[0].successful);

    assert_eq!(
        params.get(),
        Demo {
            gain: 3.5,
            ..Demo::default()
        }
    );
    assert_eq!(params.version(), v1);
    let got = call_service(
        &get,
        GetParametersRequest {
            names: vec!["gain".into(), "limits.lo_m".into()],
        },
        T,
    )
    .await
    .unwrap();
    let vals: Vec<ParameterValue> = got.values.into_iter().map(ParameterValue::from).collect();
    assert_eq!(vals, [ParameterValue::Double(3.5), ParameterValue::Double(0.0)]);

    // use_sim_time switches our clock
    assert!(!server.clock().is_sim());
    let r = call_service(&set, set_req("use_sim_time", ParameterValue::Boolean(true)), T)
        .await
        .unwrap();
    assert!(r.results[0].successful, "{}", r.results[0].reason);
    assert!(server.clock().is_sim());

    let describe: Client<DescribeParametersRequest, DescribeParametersResponse> =
        client(&mut other, "/demo_node", "DescribeParameters");
    other.wait_for_service(&describe, T).await.unwrap();
    let d = call_service(
        &describe,
        DescribeParametersRequest {
            names: vec!["gain".into()],
        },
        T,
    )
    .await
    .unwrap();
    assert_eq!(d.values[0].name, "gain");
    assert_eq!(d.values[0].r#type, 3);
    assert_eq!(d.values[0].description, "controller gain (1)");
    assert_eq!(
        (
            d.values[0].floating_point_range[0].from_value,
            d.values[0].floating_point_range[0].to_value
        ),
        (0.0, 10.0)
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn startup_refuses_unknown_and_out_of_range_parameters() {
    let e =
        NodeRuntime::new::<Demo>(NodeConfig::new("bad1", 12).param("gian", ParameterValue::Double(1.0))).unwrap_err();
    assert!(e.to_string().contains("unknown parameter `gian`"), "{e}");
    let e =
        NodeRuntime::new::<Demo>(NodeConfig::new("bad2", 12).param("gain", ParameterValue::Double(-1.0))).unwrap_err();
    assert_eq!(
        e.to_string(),
        "NodeConfig::params: parameter `gain` = -1 is out of range [0, 10]"
    );
    let e = NodeRuntime::new::<Demo>(NodeConfig::new("bad3", 12).param("use_sim_time", ParameterValue::Integer(1)))
        .unwrap_err();
    assert!(e.to_string().contains("use_sim_time"), "{e}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sim_time_follows_clock_published_by_another_node() {
    use interfaces::builtin_interfaces::Time;
    use interfaces::rosgraph_msgs::Clock;
    let (mut sim, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("sim", 15)).unwrap();
    let cfg = NodeConfig::new("follower", 15).param("use_sim_time", ParameterValue::Boolean(true));
    let (follower, _) = NodeRuntime::new::<NoParams>(cfg).unwrap();
    let clock_pub = sim.publisher::<Clock>("/clock", qos::clock_publisher()).unwrap();
    let clock = follower.clock();
    assert!(clock.is_sim());
    assert_eq!(clock.now_nanos(), 0, "no /clock yet: time zero");
    tokio::time::timeout(T, async {
        let mut t = 100.0;
        while clock.now_s() < 100.0 {
            let _ = clock_pub
                .async_publish(Clock {
                    clock: Time::from_secs_f64(t),
                })
                .await;
            t += 0.01;
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
    })
    .await
    .expect("follower never saw /clock");
    // a sim-time sleep ends when /clock passes its deadline
    let start = clock.now_s();
    let c2 = clock.clone();
    let sleeper = tokio::spawn(async move { c2.sleep(Duration::from_secs(5)).await });
    let mut t = start;
    while !sleeper.is_finished() && t < start + 10.0 {
        t += 0.5;
        let _ = clock_pub
            .async_publish(Clock {
                clock: Time::from_secs_f64(t),
            })
            .await;
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    tokio::time::timeout(T, sleeper).await.unwrap().unwrap();
    assert!(clock.now_s() >= start + 5.0);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn action_server_and_client_through_the_runtime() {
    use interfaces::omninav_msgs::{ReachPose, ReachPoseFeedback, ReachPoseGoal, ReachPoseResult};
    use ros2_client::action::GoalEndStatus;
    let (mut srv_rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("nmpc", 16)).unwrap();
    let (mut cli_rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("bt", 16)).unwrap();
    let server = srv_rt.action_server::<ReachPose>("reach_pose").unwrap();
    let client = cli_rt.action_client::<ReachPose>("/reach_pose").unwrap();

    let serve = tokio::spawn(async move {
        let new_goal = server.receive_new_goal().await.unwrap();
        let goal = server.get_new_goal(new_goal.clone()).unwrap();
        let accepted = server.accept_goal(new_goal).await.unwrap();
        let executing = server.start_executing_goal(accepted).await.unwrap();
        let fb = ReachPoseFeedback {
            distance_remaining: 1.0,
            ..Default::default()
        };
        server.publish_feedback(executing.clone(), fb).await.unwrap();
        let result = ReachPoseResult {
            error_code: 0,
            error_msg: String::new(),
            final_pose: goal.pose.clone(),
        };
        server
            .send_result_response(executing, GoalEndStatus::Succeeded, result)
            .await
            .unwrap();
        goal
    });

    cli_rt.wait_for_service(client.goal_client(), T).await.unwrap();
    let goal = ReachPoseGoal {
        pose: interfaces::geometry_msgs::PoseStamped::from_xy_yaw("odom", Default::default(), 1.0, 2.0, 0.5),
        xy_tolerance: 0.05,
        ..Default::default()
    };
    let (goal_id, resp) = params::with_timeout("send goal", T, client.async_send_goal(goal.clone()))
        .await
        .unwrap()
        .unwrap();
    assert!(resp.accepted);
    let (status, result) = params::with_timeout("result", T, client.async_request_result(goal_id))
        .await
        .unwrap()
        .unwrap();
    assert_eq!(status, ros2_client::action::GoalStatusEnum::Succeeded);
    assert_eq!(result.final_pose.pose, goal.pose.pose);
    assert_eq!(tokio::time::timeout(T, serve).await.unwrap().unwrap(), goal);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn param_client_sets_gets_and_describes() {
    let (_server, params) = NodeRuntime::new::<Demo>(NodeConfig::new("tuned", 18).namespace("/r2")).unwrap();
    let (mut rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("tuner", 18)).unwrap();
    let pc = params::ParamClient::new(&mut rt, "/r2/tuned", T).unwrap();
    pc.wait(&rt).await.unwrap();
    assert_eq!(
        pc.list().await.unwrap(),
        ["gain", "frame", "limits.lo_m", "limits.hi_m", "use_sim_time"]
    );
    assert_eq!(
        pc.set("limits.hi_m", ParameterValue::Double(4.0)).await.unwrap(),
        Ok(())
    );
    let refused = pc
        .set("limits.hi_m", ParameterValue::Double(-1.0))
        .await
        .unwrap()
        .unwrap_err();
    assert!(refused.contains("limits.lo_m"), "{refused}");
    assert_eq!(
        pc.get(&["limits.hi_m", "nope"]).await.unwrap(),
        [ParameterValue::Double(4.0), ParameterValue::NotSet]
    );
    assert_eq!(params.get().hi_m, 4.0);
    let d = pc.describe(&["limits.hi_m"]).await.unwrap();
    assert_eq!(d[0].description, "upper limit (m)");
}
