//! Interop with a real ROS 2 peer (stock rclpy on Fast DDS, `../shared/ros-peer`): rclpy sees our
//! nodes and topics with the right types (/tf and /tf_static included), receives odom, scans and
//! our wheel commands, and publishes cmd_vel that our base controller follows. Domain 34.
//! (The peer has no tf2_msgs Python package, so it cannot subscribe /tf itself.)
//!
//! Needs the peer venv (`bash ../shared/ros-peer/setup.sh .venv-ros`); without it the test prints
//! why and passes, unless OMNINAV_REQUIRE_PEER is set (CI), then it fails.

use super::{BaseController, BaseControllerParams, MecanumSim, MecanumSimParams};
use crate::kinematics::{BodyTwist, MecanumGeometry};
use futures::StreamExt;
use interfaces::sensor_msgs::JointState;
use params::{NoParams, ParamValue};
use ros_node::{qos, NodeConfig, NodeRuntime};
use std::process::{Command, Output, Stdio};
use std::time::Duration;

const D: u16 = 34;

struct Peer(ros_node::testing::Peer);

fn peer() -> Option<Peer> {
    ros_node::testing::Peer::find(&["echo.py", "graph.py"]).map(Peer)
}

impl Peer {
    /// `python SCRIPT args` with the peer's ROS environment on domain D, output captured.
    fn command(&self, script: std::path::PathBuf, args: &[&str]) -> Command {
        let mut c = self.0.python_command(D);
        c.arg(script).args(args).stdout(Stdio::piped()).stderr(Stdio::piped());
        c
    }

    fn tool(&self, name: &str, args: &[&str]) -> Command {
        self.command(self.0.tool(name), args)
    }
}

async fn output(mut c: Command, what: &str) -> Output {
    let child = c.spawn().unwrap_or_else(|e| panic!("{what}: cannot start: {e}"));
    tokio::task::spawn_blocking(move || child.wait_with_output())
        .await
        .expect("join")
        .unwrap_or_else(|e| panic!("{what}: {e}"))
}

fn text(o: &Output) -> String {
    format!(
        "status {:?}\n--- stdout\n{}\n--- stderr\n{}",
        o.status.code(),
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn rclpy_sees_our_topics_and_drives_the_base() {
    let Some(peer) = peer() else { return };
    let (sim_rt, sim_p) = NodeRuntime::new::<MecanumSimParams>(
        NodeConfig::new("mecanum_sim", D).param("obstacles", ParamValue::DoubleArray(vec![3.0, 0.0, 0.5])),
    )
    .expect("sim");
    let (base_rt, base_p) =
        NodeRuntime::new::<BaseControllerParams>(NodeConfig::new("base_controller", D)).expect("base");
    let (stop_sim, stop_base) = (sim_rt.shutdown(), base_rt.shutdown());
    let sim = ros_node::spawn_on::<MecanumSim>(sim_rt, sim_p).expect("sim");
    let base = ros_node::spawn_on::<BaseController>(base_rt, base_p).expect("base");
    let (mut probe, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("probe", D)).expect("probe");
    let wheels = probe
        .subscription::<JointState>("wheel_commands", qos::reliable(10))
        .expect("sub");

    // graph and echo, in parallel
    let graph = output(peer.tool("graph.py", &["topics", "--wait", "8"]), "graph.py topics");
    let nodes = output(peer.tool("graph.py", &["nodes", "--wait", "8"]), "graph.py nodes");
    let odom = output(
        peer.tool("echo.py", &["/odom", "--once", "--timeout", "20"]),
        "echo /odom",
    );
    let scan = output(
        peer.tool(
            "echo.py",
            &["/scan_front", "--once", "--timeout", "20", "--field", "ranges.540"],
        ),
        "echo /scan_front",
    );
    let wheel_echo = output(
        peer.tool(
            "echo.py",
            &["/wheel_commands", "--once", "--timeout", "20", "--field", "name"],
        ),
        "echo /wheel_commands",
    );
    let (graph, nodes, odom, scan, wheel_echo) = futures::join!(graph, nodes, odom, scan, wheel_echo);

    let g = String::from_utf8_lossy(&graph.stdout);
    for want in [
        "/cmd_vel [geometry_msgs/msg/Twist]",
        "/odom [nav_msgs/msg/Odometry]",
        "/scan_front [sensor_msgs/msg/LaserScan]",
        "/scan_rear [sensor_msgs/msg/LaserScan]",
        "/tf [tf2_msgs/msg/TFMessage]",
        "/tf_static [tf2_msgs/msg/TFMessage]",
        "/wheel_commands [sensor_msgs/msg/JointState]",
        "/mecanum_sim/set_obstacles [omninav_msgs/msg/ObstacleArray]",
    ] {
        assert!(g.contains(want), "graph lacks `{want}`:\n{}", text(&graph));
    }
    let n = String::from_utf8_lossy(&nodes.stdout);
    assert!(
        n.contains("/mecanum_sim") && n.contains("/base_controller"),
        "{}",
        text(&nodes)
    );
    let o = String::from_utf8_lossy(&odom.stdout);
    assert!(
        odom.status.success() && o.contains("child_frame_id: base_link"),
        "{}",
        text(&odom)
    );
    // the middle beam of the front laser: the circle at x = 2.5 seen from x = 0.35
    let r: f64 = String::from_utf8_lossy(&scan.stdout)
        .lines()
        .next()
        .and_then(|l| l.trim().parse().ok())
        .unwrap_or_else(|| panic!("no range: {}", text(&scan)));
    assert!((r - 2.15).abs() < 1e-3, "{r}");
    // /tf and /tf_static are checked by type on the graph only: the peer venv has no tf2_msgs
    // Python package, so rclpy cannot subscribe them (their content is tested Rust-side).
    let w = String::from_utf8_lossy(&wheel_echo.stdout);
    assert!(w.contains("wheel_front_left_joint"), "{}", text(&wheel_echo));

    // rclpy publishes cmd_vel; our base controller follows it (seen here and by rclpy)
    let script = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("peer/cmd_vel_pub.py");
    let publisher = output(
        peer.command(
            script,
            &["--vx", "0.1", "--vy", "-0.05", "--wz", "0.2", "--duration", "6"],
        ),
        "cmd_vel_pub.py",
    );
    let follows = async {
        let g = MecanumGeometry::PAPER;
        let want = g.inverse(BodyTwist {
            vx_m_s: 0.1,
            vy_m_s: -0.05,
            wz_rad_s: 0.2,
        });
        let mut s = Box::pin(wheels.async_stream());
        tokio::time::timeout(Duration::from_secs(15), async {
            loop {
                if let Some(Ok((m, _))) = s.next().await {
                    if m.velocity.len() == 4 && m.velocity.iter().zip(want.iter()).all(|(a, b)| (a - b).abs() < 1e-12) {
                        return;
                    }
                }
            }
        })
        .await
        .is_ok()
    };
    let (publisher, followed) = futures::join!(publisher, follows);
    assert!(publisher.status.success(), "{}", text(&publisher));
    assert!(followed, "wheel commands never followed rclpy's cmd_vel");

    stop_sim.trigger();
    stop_base.trigger();
    sim.stop(Duration::from_secs(10)).await.expect("sim stops");
    base.stop(Duration::from_secs(10)).await.expect("base stops");
}
