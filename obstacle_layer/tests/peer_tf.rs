//! Scans placed by TF a real ROS 2 peer publishes: the independent rclpy simulator
//! (`integration_tests/peer_sim/omni_sim.py`, paper sim1, standing still) publishes one 360°
//! `scan` in `lidar_link`, known only from its `/tf_static` (`base_footprint -> lidar_link`, yaw
//! 0.3), `odom -> base_footprint` on `/tf`, an offset and drifting `map -> odom`, and `/clock`.
//! The layer, in `map` with `robot_base_frame` `base_footprint` on sim time, must put every
//! scan circle on the scenario's obstacle (within R + 2 cm), none near the robot; a scan in
//! `ghost_link` (no transform anywhere) on a second topic is never integrated. Domain 103.

use futures::StreamExt;
use interfaces::omninav_msgs::{Obstacle, ObstacleArray};
use interfaces::sensor_msgs::LaserScan;
use interfaces::std_msgs::Header;
use obstacle_layer::node::{ObstacleLayerNode, ObstacleLayerParams};
use params::{NoParams, ParamValue, Scenario};
use ros_node::testing::{workspace, Peer};
use ros_node::{qos, NodeConfig, NodeRuntime};
use std::process::Stdio;
use std::time::Duration;

const D: u16 = 103;
const TOL_M: f64 = 0.02;

/// Kills the peer simulator when the test ends, however it ends.
struct Child(std::process::Child);

impl Drop for Child {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn peer_lidar_in_its_static_frame_is_placed_and_an_unknown_frame_is_dropped() {
    let Some(peer) = Peer::find(&["echo.py"]) else { return };
    let scenario = workspace().join("scenarios/paper_sim1.yaml");
    let sc = Scenario::load(&scenario).expect("sim1");
    let sim = workspace().join("integration_tests/peer_sim/omni_sim.py");
    let _sim = Child(
        peer.python_command(D)
            .arg(&sim)
            .arg("--scenario")
            .arg(&scenario)
            .args(["--rtf", "2", "--max-time", "120"])
            .stdout(Stdio::null())
            .spawn()
            .expect("omni_sim.py starts"),
    );

    let (layer_rt, layer_p) = NodeRuntime::new::<ObstacleLayerParams>(
        NodeConfig::new("obstacle_layer", D)
            .param("use_sim_time", ParamValue::Boolean(true))
            .param(
                "scan_topics",
                ParamValue::StringArray(vec!["scan".into(), "scan_ghost".into()]),
            )
            .param("global_frame", ParamValue::String("map".into()))
            .param("robot_base_frame", ParamValue::String("base_footprint".into())),
    )
    .expect("layer");
    let r_m = layer_p.get().safety_radius_m;
    let stop = layer_rt.shutdown();
    let layer = ros_node::spawn_on::<ObstacleLayerNode>(layer_rt, layer_p).expect("layer");

    let (mut probe, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("probe", D)).expect("probe");
    let ghost_pub = probe
        .publisher::<LaserScan>("scan_ghost", qos::sensor_data())
        .expect("pub");
    let obstacles = probe
        .subscription::<ObstacleArray>("obstacles", qos::reliable(10))
        .expect("sub");
    let mut obstacles = Box::pin(obstacles.async_stream());
    // A ring of returns 0.3 m around `ghost_link`, facing away from the obstacle: placed with
    // any assumed mount it would make circles next to the robot, on no surface.
    let n = 61;
    let ghost = LaserScan {
        header: Header::new(Default::default(), "ghost_link"),
        angle_min: -3.1,
        angle_max: -1.2,
        angle_increment: 1.9 / (n - 1) as f32,
        range_min: 0.05,
        range_max: 10.0,
        ranges: vec![0.3; n],
        ..Default::default()
    };

    let surface = |x: f64, y: f64| {
        sc.obstacles
            .iter()
            .map(|c| ((x - c[0]).hypot(y - c[1]) - c[2]).abs())
            .fold(f64::INFINITY, f64::min)
    };
    let scan_circles = |a: &ObstacleArray| -> Vec<Obstacle> {
        a.obstacles
            .iter()
            .filter(|o| o.source == Obstacle::SOURCE_SCAN)
            .cloned()
            .collect()
    };
    // until 20 arrays with scan circles came (the peer starts in ~1-2 s), the ghost scan keeps
    // coming; every array is checked
    let mut seen = 0;
    tokio::time::timeout(Duration::from_secs(60), async {
        while seen < 20 {
            let _ = ghost_pub.async_publish(ghost.clone()).await;
            let Ok(Some(Ok((a, _)))) = tokio::time::timeout(Duration::from_millis(200), obstacles.next()).await else {
                continue;
            };
            assert_eq!(a.header.frame_id, "map");
            let circles = scan_circles(&a);
            for c in &circles {
                let d = surface(c.x, c.y);
                assert!(
                    d <= r_m + TOL_M,
                    "scan circle at ({:.3}, {:.3}) is {d:.3} m from the obstacle's surface: misplaced",
                    c.x,
                    c.y
                );
                let from_robot = (c.x - sc.start[0]).hypot(c.y - sc.start[1]);
                assert!(
                    from_robot > 0.45,
                    "circle {from_robot:.3} m from the robot: the ghost scan was used"
                );
            }
            if circles.len() >= 3 {
                seen += 1;
            }
        }
    })
    .await
    .expect("the peer's scan never made obstacles (is /tf_static lidar_link reaching the layer?)");

    stop.trigger();
    layer.stop(Duration::from_secs(10)).await.expect("layer stops");
}
