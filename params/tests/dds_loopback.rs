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
    assert_eq!(e.to_string(), "parameter `gain` = -1 is out of range [0, 10]");
    let e = NodeRuntime::new::<Demo>(NodeConfig::new("bad3", 12).param("use_sim_time", ParameterValue::Integer(1)))
        .unwrap_err();
    assert!(e.to_string().contains("use_sim_time"), "{e}");
}
