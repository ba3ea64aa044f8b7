//! Interop with a stock ROS 2 peer (rclpy 9 on Fast DDS, `../shared/ros-peer/param.py`): it lists,
//! gets and sets the parameters of one of our nodes; a set out of range is refused with the reason
//! and the node keeps its value; replies far larger than a datagram (a `ros2 param dump` of
//! 100 KB) arrive, and the service answers the next request. Skipped (with a printed reason) only when the peer is absent
//! and OMNINAV_REQUIRE_PEER is not set (see `ros_node::testing`); CI sets it.

use params::{NodeParams, ParamError, ParamSpec, ParamValue};

use ros_node::{NodeConfig, NodeRuntime};

#[derive(Debug, Clone, PartialEq)]
struct Demo {
    gain: f64,
    frame: String,
    joints: Vec<String>,
}

impl Default for Demo {
    fn default() -> Self {
        Demo {
            gain: 1.0,
            frame: "odom".into(),
            joints: vec!["fl".into(), "fr".into()],
        }
    }
}

impl NodeParams for Demo {
    fn specs() -> Vec<ParamSpec<Self>> {
        vec![
            Self::param("gain", "controller gain (1)", |p| &p.gain, |p| &mut p.gain).range(0.0, 10.0),
            Self::param("frame", "world frame", |p| &p.frame, |p| &mut p.frame),
            Self::param("joints", "joint names", |p| &p.joints, |p| &mut p.joints),
        ]
    }
    fn validate(&self) -> Result<(), ParamError> {
        if self.frame.is_empty() {
            return Err(ParamError::invalid("frame", "must not be empty"));
        }
        Ok(())
    }
}

/// Describes `/peer_demo`'s `gain` with rclpy's AsyncParameterClient; prints
/// `name type 'description' read_only from to`.
const DESCRIBE_PY: &str = r#"
import rclpy
from rclpy.parameter_client import AsyncParameterClient
rclpy.init()
node = rclpy.create_node('_describe_peer')
client = AsyncParameterClient(node, '/peer_demo')
assert client.wait_for_services(timeout_sec=20.0), 'no parameter services'
future = client.describe_parameters(['gain'])
rclpy.spin_until_future_complete(node, future, timeout_sec=20.0)
d = future.result().descriptors[0]
r = d.floating_point_range[0]
print(d.name, d.type, repr(d.description), d.read_only, r.from_value, r.to_value)
node.destroy_node()
rclpy.shutdown()
"#;

struct Peer {
    peer: ros_node::testing::Peer,
    domain: u16,
}

impl Peer {
    fn find(domain: u16) -> Option<Peer> {
        let peer = ros_node::testing::Peer::find(&["param.py"])?;
        Some(Peer { peer, domain })
    }

    /// Runs `param.py ARGS`, returning (exit code, stdout, stderr).
    fn param(&self, args: &[&str]) -> (i32, String, String) {
        self.tool("param.py", args, &["--timeout", "20"])
    }

    fn tool(&self, tool: &str, args: &[&str], extra: &[&str]) -> (i32, String, String) {
        let mut cmd = if tool == "-c" {
            let mut c = self.peer.python_command(self.domain);
            c.arg("-c");
            c
        } else {
            self.peer.command(tool, self.domain)
        };
        let out = cmd.args(args).args(extra).output().expect("running param.py");
        let r = (
            out.status.code().unwrap_or(-1),
            String::from_utf8_lossy(&out.stdout).to_string(),
            String::from_utf8_lossy(&out.stderr).to_string(),
        );
        println!(
            "{tool} {args:?} -> {} {:?} {:?}",
            r.0,
            r.1.trim(),
            r.2.lines().last().unwrap_or("")
        );
        r
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn rclpy_lists_gets_and_sets_our_parameters() {
    let domain = 13;
    let Some(peer) = Peer::find(domain) else { return };
    let cfg = NodeConfig::new("peer_demo", domain).param("gain", ParamValue::Double(2.0));
    let (rt, params) = NodeRuntime::new::<Demo>(cfg).unwrap();
    let peer = std::sync::Arc::new(peer);
    let run = |args: Vec<&'static str>| {
        let peer = peer.clone();
        async move { tokio::task::spawn_blocking(move || peer.param(&args)).await.unwrap() }
    };

    let graph = {
        let peer = peer.clone();
        tokio::task::spawn_blocking(move || peer.tool("graph.py", &["nodes"], &[]))
            .await
            .unwrap()
    };
    assert!(
        graph.1.lines().any(|l| l.trim() == "/peer_demo"),
        "rclpy does not list our node: {}",
        graph.1
    );

    let (code, out, _) = run(vec!["list", "/peer_demo"]).await;
    assert_eq!(code, 0);
    let names: Vec<&str> = out.lines().collect();
    assert_eq!(names, ["frame", "gain", "joints", "use_sim_time"]);

    let (code, out, _) = run(vec!["get", "/peer_demo", "gain"]).await;
    assert_eq!((code, out.trim()), (0, "Double value is: 2.0"));

    // `ros2 param describe` as rclpy's parameter client does it (param.py has no describe).
    let described = {
        let peer = peer.clone();
        tokio::task::spawn_blocking(move || peer.tool("-c", &[DESCRIBE_PY], &[]))
            .await
            .unwrap()
    };
    assert_eq!(described.0, 0, "{}", described.2);
    assert_eq!(described.1.trim(), "gain 3 'controller gain (1)' False 0.0 10.0");

    let (code, out, _) = run(vec!["set", "/peer_demo", "gain", "3.5"]).await;
    assert_eq!((code, out.trim()), (0, "Set parameter successful"));
    assert_eq!(params.get().gain, 3.5);

    let (code, out, _) = run(vec!["set", "/peer_demo", "gain", "11"]).await;
    assert_eq!(code, 1);
    assert_eq!(
        out.trim(),
        "Setting parameter failed: parameter `gain` = 11 is out of range [0, 10]"
    );
    assert_eq!(
        params.get(),
        Demo {
            gain: 3.5,
            ..Demo::default()
        }
    );

    let (code, out, _) = run(vec!["get", "/peer_demo", "gain"]).await;
    assert_eq!((code, out.trim()), (0, "Double value is: 3.5"));
    let (code, out, _) = run(vec!["set", "/peer_demo", "use_sim_time", "true"]).await;
    assert_eq!((code, out.trim()), (0, "Set parameter successful"));
    assert!(rt.clock().is_sim());
}

/// Issue 9 item 2: replies larger than one datagram reached Fast DDS malformed (rustdds 0.15.1's
/// DATA_FRAG with inline QoS), were lost, and the reliable reader's NACKs deafened the service
/// for good. A 100 KB `get_parameters` reply is fragmented on any interface (a UDP datagram
/// holds at most 64 KB), so this dump goes through `ros_node::rtps_repair`; the `get` after it
/// shows the service still answers.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_100_kb_reply_reaches_rclpy_and_the_service_keeps_answering() {
    let domain = 14;
    let Some(peer) = Peer::find(domain) else { return };
    let joints: Vec<String> = (0..8000).map(|i| format!("joint_{i:05}")).collect();
    let cfg = NodeConfig::new("peer_big", domain).param("joints", ParamValue::StringArray(joints.clone()));
    let (_rt, params) = NodeRuntime::new::<Demo>(cfg).unwrap();
    assert_eq!(params.get().joints.len(), 8000);
    let repaired_before = ros_node::rtps_repair::repaired_datagrams();
    let peer = std::sync::Arc::new(peer);
    let run = |args: Vec<&'static str>| {
        let peer = peer.clone();
        async move { tokio::task::spawn_blocking(move || peer.param(&args)).await.unwrap() }
    };

    let (code, out, err) = run(vec!["dump", "/peer_big"]).await;
    assert_eq!(code, 0, "dump failed: {err}");
    let dumped: serde_yaml_ng::Value = serde_yaml_ng::from_str(&out).expect("dump is YAML");
    let got: Vec<String> = dumped["/peer_big"]["ros__parameters"]["joints"]
        .as_sequence()
        .expect("joints in the dump")
        .iter()
        .map(|v| v.as_str().unwrap_or_default().to_string())
        .collect();
    assert_eq!(got, joints, "every one of the 8000 names arrived, in order");
    assert!(
        ros_node::rtps_repair::repaired_datagrams() > repaired_before,
        "the reply went out in repaired DATA_FRAGs"
    );

    let (code, out, _) = run(vec!["get", "/peer_big", "gain"]).await;
    assert_eq!(
        (code, out.trim()),
        (0, "Double value is: 1.0"),
        "the service answers after the large reply"
    );
}
