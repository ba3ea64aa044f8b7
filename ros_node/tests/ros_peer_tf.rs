//! TF from a stock ROS 2 peer (rclpy on Fast DDS, as a robot_state_publisher and a localization
//! node would publish it): a static `base_link -> lidar_link` on `/tf_static` published before
//! our node exists (transient local: a late joiner still gets it), a `map -> odom` and a moving
//! `odom -> base_link` on `/tf`. Our [`ros_node::TfListener`] must answer the whole chain
//! `map -> lidar_link` at a time between two samples (interpolated), and refuse a frame nobody
//! publishes with tf2's error. Skipped only when the peer is absent and OMNINAV_REQUIRE_PEER is
//! unset (CI sets it; the peer needs tf2_msgs, which `.ci/run` builds into its venv).

#![allow(clippy::unwrap_used, reason = "test code: a failed unwrap is a failed test")]

use std::time::{Duration, Instant};

use params::NoParams;
use ros_node::{NodeConfig, NodeRuntime, TfListener};
use tf_buffer::{TfBufferSettings, TfErrorKind, Time};

/// Publishes the static mount at once, then map->odom and odom->base_link at t = 100.0 s and
/// 100.5 s (base at x = 1.0 and 2.0 in odom) every 0.1 s for 20 s.
const PUBLISHER_PY: &str = r#"
import math, time, rclpy
from rclpy.qos import QoSProfile, DurabilityPolicy, ReliabilityPolicy
from geometry_msgs.msg import TransformStamped
from tf2_msgs.msg import TFMessage
rclpy.init()
node = rclpy.create_node('_tf_peer')
static_qos = QoSProfile(depth=100, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)
st = node.create_publisher(TFMessage, '/tf_static', static_qos)
tf = node.create_publisher(TFMessage, '/tf', QoSProfile(depth=100))
def t(parent, child, sec, nsec, x, y, yaw):
    m = TransformStamped()
    m.header.frame_id = parent; m.child_frame_id = child
    m.header.stamp.sec = sec; m.header.stamp.nanosec = nsec
    m.transform.translation.x = x; m.transform.translation.y = y
    m.transform.rotation.z = math.sin(yaw / 2); m.transform.rotation.w = math.cos(yaw / 2)
    return m
st.publish(TFMessage(transforms=[t('base_link', 'lidar_link', 0, 0, 0.12, -0.03, 0.0)]))
print('static sent', flush=True)
end = time.time() + 20
while time.time() < end:
    tf.publish(TFMessage(transforms=[t('map', 'odom', 100, 0, 1.5, -0.7, 0.0),
                                     t('map', 'odom', 100, 500000000, 1.5, -0.7, 0.0),
                                     t('odom', 'base_link', 100, 0, 1.0, 0.0, 0.0),
                                     t('odom', 'base_link', 100, 500000000, 2.0, 0.0, 0.0)]))
    time.sleep(0.1)
"#;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn our_listener_answers_a_chain_published_by_rclpy() {
    let domain = 15;
    let Some(peer) = ros_node::testing::Peer::find(&[]) else {
        return;
    };
    let mut child = peer
        .python_command(domain)
        .arg("-c")
        .arg(PUBLISHER_PY)
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("python");
    // The static transform is sent before our node exists: transient local must deliver it.
    std::thread::sleep(Duration::from_secs(2));
    let (mut rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("tf_probe", domain)).unwrap();
    let tf = TfListener::new(&mut rt, TfBufferSettings::default()).unwrap();
    let h = tf.handle();
    let at = Time::from_nanos(100_250_000_000);
    let deadline = Instant::now() + Duration::from_secs(15);
    let found = loop {
        match h.lookup("map", "lidar_link", at, 0.0) {
            Ok(t) => break Ok(t),
            Err(e) if Instant::now() > deadline => break Err(e),
            Err(_) => tokio::time::sleep(Duration::from_millis(100)).await,
        }
    };
    let _ = child.kill();
    let _ = child.wait();
    let t = found.unwrap_or_else(|e| panic!("map -> lidar_link never available: {e}\n{}", h.frames_as_yaml()));
    let (x, y, yaw) = t.xy_yaw();
    // map->odom (1.5, -0.7) + odom->base_link interpolated at 100.25 s (1.5, 0) + mount (0.12, -0.03)
    assert!((x - 3.12).abs() < 1e-9, "x = {x}");
    assert!((y + 0.73).abs() < 1e-9, "y = {y}");
    assert!(yaw.abs() < 1e-9, "yaw = {yaw}");

    let e = h.lookup("map", "nobody_publishes_this", Time::LATEST, 0.0).unwrap_err();
    assert_eq!(e.kind(), TfErrorKind::Lookup, "{e}");
    assert!(e.to_string().contains("nobody_publishes_this"), "{e}");
}
