//! DDS over loopback, in one process, each node with its own Context: a topic between two
//! nodes (with remap and namespace resolution), and the parameter services (a set refused by
//! validation keeps the old value) called from a second node.

use interfaces::geometry_msgs::Twist;
use params::{NoParams, NodeParams, ParamError, ParamSpec, ParamValue};
use ros_node::{qos, NodeConfig, NodeRuntime, ParamClient};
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

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn parameter_services_refuse_invalid_sets_and_keep_old_values() {
    let cfg = NodeConfig::new("demo_node", 11).param("gain", ParamValue::Double(2.0));
    let (server, params) = NodeRuntime::new::<Demo>(cfg).unwrap();
    assert_eq!(params.get().gain, 2.0);
    let (mut other, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("param_client", 11)).unwrap();
    let pc = ParamClient::new(&mut other, "/demo_node", T).unwrap();
    pc.wait(&other).await.unwrap();

    let names = pc.list().await.unwrap();
    for n in ["gain", "frame", "limits.lo_m", "limits.hi_m", "use_sim_time"] {
        assert!(names.iter().any(|x| x == n), "{n} missing from {names:?}");
    }

    // accepted
    assert_eq!(pc.set("gain", ParamValue::Double(3.5)).await.unwrap(), Ok(()));
    assert_eq!(params.get().gain, 3.5);
    let v1 = params.version();

    // out of range: refused with the key and the range, old value kept
    let reason = pc.set("gain", ParamValue::Double(11.0)).await.unwrap().unwrap_err();
    assert!(reason.contains("`gain`") && reason.contains("[0, 10]"), "{reason}");
    // cross-field rule
    let reason = pc
        .set("limits.lo_m", ParamValue::Double(2.0))
        .await
        .unwrap()
        .unwrap_err();
    assert!(reason.contains("limits.lo_m"), "{reason}");
    // wrong type
    assert!(pc.set("frame", ParamValue::Integer(3)).await.unwrap().is_err());
    // unknown
    assert!(pc.set("bogus", ParamValue::Integer(3)).await.unwrap().is_err());

    assert_eq!(
        params.get(),
        Demo {
            gain: 3.5,
            ..Demo::default()
        }
    );
    assert_eq!(params.version(), v1);
    let vals = pc.get(&["gain", "limits.lo_m"]).await.unwrap();
    assert_eq!(vals, [ParamValue::Double(3.5), ParamValue::Double(0.0)]);

    // use_sim_time switches our clock
    assert!(!server.clock().is_sim());
    assert_eq!(pc.set("use_sim_time", ParamValue::Boolean(true)).await.unwrap(), Ok(()));
    assert!(server.clock().is_sim());

    let d = pc.describe(&["gain"]).await.unwrap();
    assert_eq!(d[0].name, "gain");
    assert_eq!(d[0].r#type, 3);
    assert_eq!(d[0].description, "controller gain (1)");
    assert_eq!(
        (
            d[0].floating_point_range[0].from_value,
            d[0].floating_point_range[0].to_value
        ),
        (0.0, 10.0)
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn startup_refuses_unknown_and_out_of_range_parameters() {
    let e = NodeRuntime::new::<Demo>(NodeConfig::new("bad1", 12).param("gian", ParamValue::Double(1.0))).unwrap_err();
    assert!(e.to_string().contains("unknown parameter `gian`"), "{e}");
    let e = NodeRuntime::new::<Demo>(NodeConfig::new("bad2", 12).param("gain", ParamValue::Double(-1.0))).unwrap_err();
    assert_eq!(
        e.to_string(),
        "NodeConfig::params: parameter `gain` = -1 is out of range [0, 10]"
    );
    let e = NodeRuntime::new::<Demo>(NodeConfig::new("bad3", 12).param("use_sim_time", ParamValue::Integer(1)))
        .unwrap_err();
    assert!(e.to_string().contains("use_sim_time"), "{e}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sim_time_follows_clock_published_by_another_node() {
    use interfaces::builtin_interfaces::Time;
    use interfaces::rosgraph_msgs::Clock;
    let (mut sim, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("sim", 15)).unwrap();
    let cfg = NodeConfig::new("follower", 15).param("use_sim_time", ParamValue::Boolean(true));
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
async fn param_client_sets_gets_and_describes() {
    let (_server, params) = NodeRuntime::new::<Demo>(NodeConfig::new("tuned", 18).namespace("/r2")).unwrap();
    let (mut rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("tuner", 18)).unwrap();
    let pc = ParamClient::new(&mut rt, "/r2/tuned", T).unwrap();
    pc.wait(&rt).await.unwrap();
    assert_eq!(
        pc.list().await.unwrap(),
        ["gain", "frame", "limits.lo_m", "limits.hi_m", "use_sim_time"]
    );
    assert_eq!(pc.set("limits.hi_m", ParamValue::Double(4.0)).await.unwrap(), Ok(()));
    let refused = pc
        .set("limits.hi_m", ParamValue::Double(-1.0))
        .await
        .unwrap()
        .unwrap_err();
    assert!(refused.contains("limits.lo_m"), "{refused}");
    assert_eq!(
        pc.get(&["limits.hi_m", "nope"]).await.unwrap(),
        [ParamValue::Double(4.0), ParamValue::NotSet]
    );
    assert_eq!(params.get().hi_m, 4.0);
    let d = pc.describe(&["limits.hi_m"]).await.unwrap();
    assert_eq!(d[0].description, "upper limit (m)");
}
