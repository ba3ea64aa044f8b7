//! The obstacle_layer node through DDS on loopback, with the simulator in the same process (each
//! node its own Context): on the paper's corridor its circles cover every in-range scan point of
//! both lasers within R + 1e-3 m (known circles: within merge_tolerance_m + 1e-3 m) and every scan
//! circle lies within R + 1e-3 m of a wall or obstacle of the scenario; the clear service empties
//! the scan obstacles, and a scan in a frame TF does not know adds nothing; `~/published_footprint`
//! is the footprint polygon at the TF pose `global_frame <- robot_base_frame`, only once TF has
//! it, and follows a `robot_radius` set at run time. Domains 100, 101 and 102.

use futures::StreamExt;
use interfaces::geometry_msgs::{PolygonStamped, TransformStamped};
use interfaces::nav2_msgs::{ClearEntireCostmap, ClearEntireCostmapRequest};
use interfaces::nav_msgs::Odometry;
use interfaces::omninav_msgs::{Obstacle, ObstacleArray};
use interfaces::sensor_msgs::LaserScan;
use interfaces::std_msgs::Header;
use interfaces::tf2_msgs::TFMessage;
use interfaces::visualization_msgs::{Marker, MarkerArray};
use mecanum_base::node::{MecanumSim, MecanumSimParams};
use obstacle_layer::node::{ObstacleLayerNode, ObstacleLayerParams};
use params::{NoParams, ParamValue, Scenario};
use ros_node::{qos, NodeConfig, NodeRuntime};
use std::path::PathBuf;
use std::time::Duration;

const T: Duration = Duration::from_secs(10);
const TOL_M: f64 = 1e-3;

async fn next<M: 'static, S>(s: &mut S, what: &str) -> M
where
    S: futures::Stream<Item = Result<(M, ros_node::MessageInfo), ros_node::ReadError>> + Unpin,
{
    tokio::time::timeout(T, async {
        loop {
            if let Some(Ok((m, _))) = s.next().await {
                return m;
            }
        }
    })
    .await
    .unwrap_or_else(|_| panic!("timed out waiting for {what}"))
}

/// Static transforms `(parent, child, x m, y m, yaw rad)` as one `/tf_static` message.
fn statics(edges: &[(&str, &str, f64, f64, f64)]) -> TFMessage {
    TFMessage {
        transforms: edges
            .iter()
            .map(|(p, c, x, y, yaw)| TransformStamped::planar(Default::default(), p, c, *x, *y, *yaw))
            .collect(),
    }
}

fn seg_dist(p: (f64, f64), w: &[f64; 4]) -> f64 {
    let (ax, ay, bx, by) = (w[0], w[1], w[2], w[3]);
    let (ex, ey) = (bx - ax, by - ay);
    let t = (((p.0 - ax) * ex + (p.1 - ay) * ey) / (ex * ex + ey * ey)).clamp(0.0, 1.0);
    (p.0 - ax - t * ex).hypot(p.1 - ay - t * ey)
}

/// Distance from a point to the nearest surface of the scenario (walls and circles).
fn surface_dist(sc: &Scenario, p: (f64, f64)) -> f64 {
    let walls = sc.walls.iter().map(|w| seg_dist(p, w));
    let circles = sc
        .obstacles
        .iter()
        .map(|c| ((p.0 - c[0]).hypot(p.1 - c[1]) - c[2]).abs());
    walls.chain(circles).fold(f64::INFINITY, f64::min)
}

fn scan_points(s: &LaserScan, mount: (f64, f64, f64), robot: (f64, f64, f64), d_max: f64) -> Vec<(f64, f64)> {
    let (rs, rc) = robot.2.sin_cos();
    let lx = robot.0 + rc * mount.0 - rs * mount.1;
    let ly = robot.1 + rs * mount.0 + rc * mount.1;
    let lyaw = robot.2 + mount.2;
    s.ranges
        .iter()
        .enumerate()
        .filter_map(|(k, r)| {
            let r = *r as f64;
            if !(r.is_finite() && r >= s.range_min as f64 && r <= s.range_max as f64) {
                return None;
            }
            let a = lyaw + s.angle_min as f64 + s.angle_increment as f64 * k as f64;
            let p = (lx + r * a.cos(), ly + r * a.sin());
            ((p.0 - robot.0).hypot(p.1 - robot.1) <= d_max).then_some(p)
        })
        .collect()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn circles_cover_the_corridor_scans() {
    const D: u16 = 100;
    let scenario_path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../scenarios/paper_corridor.yaml");
    let sc = Scenario::load(&scenario_path).expect("corridor");
    let known: Vec<f64> = sc.obstacles.iter().flatten().copied().collect();
    // a pose where both lasers see walls and obstacles within d_max
    let (sim_rt, sim_p) = NodeRuntime::new::<MecanumSimParams>(
        NodeConfig::new("mecanum_sim", D)
            .param("scenario", ParamValue::String(scenario_path.display().to_string()))
            .param("start_pose", ParamValue::DoubleArray(vec![2.6, 1.0, 0.3])),
    )
    .expect("sim");
    let (layer_rt, layer_p) = NodeRuntime::new::<ObstacleLayerParams>(
        NodeConfig::new("obstacle_layer", D).param("known_obstacles", ParamValue::DoubleArray(known)),
    )
    .expect("layer");
    let settings = layer_p.get();
    let (stop_sim, stop_layer) = (sim_rt.shutdown(), layer_rt.shutdown());
    let sim = ros_node::spawn_on::<MecanumSim>(sim_rt, sim_p).expect("sim");
    let layer = ros_node::spawn_on::<ObstacleLayerNode>(layer_rt, layer_p).expect("layer");

    let (mut probe, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("probe", D)).expect("probe");
    let obstacles = probe
        .subscription::<ObstacleArray>("obstacles", qos::reliable(10))
        .expect("sub");
    let markers = probe
        .subscription::<MarkerArray>("obstacle_markers", qos::reliable(10))
        .expect("sub");
    let front = probe
        .subscription::<LaserScan>("scan_front", qos::sensor_data())
        .expect("sub");
    let rear = probe
        .subscription::<LaserScan>("scan_rear", qos::sensor_data())
        .expect("sub");
    let odom = probe.subscription::<Odometry>("odom", qos::reliable(10)).expect("sub");
    let mut obstacles = Box::pin(obstacles.async_stream());
    let mut markers = Box::pin(markers.async_stream());

    // the robot stands still: every scan is the same, so any pair checks against any array
    let o = next(&mut Box::pin(odom.async_stream()), "odom").await;
    let robot = o.pose.pose.xy_yaw();
    let f = next(&mut Box::pin(front.async_stream()), "scan_front").await;
    let r = next(&mut Box::pin(rear.async_stream()), "scan_rear").await;
    let mut points = scan_points(&f, (0.35, 0.0, 0.0), robot, settings.d_max_m);
    points.extend(scan_points(
        &r,
        (-0.35, 0.0, std::f64::consts::PI),
        robot,
        settings.d_max_m,
    ));
    assert!(points.len() > 500, "{} points", points.len());
    for p in &points {
        assert!(surface_dist(&sc, *p) < TOL_M, "scan point {p:?} is on no surface");
    }

    // an array made after both lasers were processed
    let arr = tokio::time::timeout(T, async {
        loop {
            let a: ObstacleArray = next(&mut obstacles, "obstacles").await;
            if a.obstacles.iter().filter(|o| o.source == Obstacle::SOURCE_SCAN).count() > 5 {
                // one more, to be sure both scans of a pair are in
                return next(&mut obstacles, "obstacles").await;
            }
        }
    })
    .await
    .expect("scan obstacles never published");
    assert_eq!(arr.header.frame_id, "odom");
    let scan_circles: Vec<&Obstacle> = arr
        .obstacles
        .iter()
        .filter(|o| o.source == Obstacle::SOURCE_SCAN)
        .collect();
    let known_circles: Vec<&Obstacle> = arr
        .obstacles
        .iter()
        .filter(|o| o.source == Obstacle::SOURCE_KNOWN)
        .collect();
    assert_eq!(known_circles.len(), 3);
    assert!(
        scan_circles.len() < settings.max_circles,
        "bound not hit: {}",
        scan_circles.len()
    );
    assert!(
        scan_circles.len() * 10 < points.len(),
        "{} circles for {} points: not clustered",
        scan_circles.len(),
        points.len()
    );
    for p in &points {
        let covered = scan_circles
            .iter()
            .any(|c| (p.0 - c.x).hypot(p.1 - c.y) <= c.radius + TOL_M)
            || known_circles
                .iter()
                .any(|c| (p.0 - c.x).hypot(p.1 - c.y) <= c.radius + settings.merge_tolerance_m + TOL_M);
        assert!(covered, "scan point {p:?} not covered");
    }
    for c in &scan_circles {
        assert!((c.radius - settings.safety_radius_m).abs() < 1e-12);
        assert!(
            surface_dist(&sc, (c.x, c.y)) <= c.radius + TOL_M,
            "phantom circle at ({}, {})",
            c.x,
            c.y
        );
    }
    let ids: std::collections::HashSet<u32> = arr.obstacles.iter().map(|o| o.id).collect();
    assert_eq!(ids.len(), arr.obstacles.len(), "ids unique within an array");

    // the markers: DELETEALL, then one cylinder per obstacle
    let m = next(&mut markers, "markers").await;
    assert_eq!(m.markers[0].action, Marker::DELETEALL);
    assert!(m.markers[1..].iter().all(|k| k.r#type == Marker::CYLINDER));
    assert!(m.markers.len() > 3);

    stop_sim.trigger();
    stop_layer.trigger();
    sim.stop(T).await.expect("sim stops");
    layer.stop(T).await.expect("layer stops");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn clear_service_empties_and_unknown_frames_add_nothing() {
    const D: u16 = 101;
    let (layer_rt, layer_p) = NodeRuntime::new::<ObstacleLayerParams>(
        NodeConfig::new("obstacle_layer", D).param("decay_s", ParamValue::Double(60.0)),
    )
    .expect("layer");
    let stop = layer_rt.shutdown();
    let layer = ros_node::spawn_on::<ObstacleLayerNode>(layer_rt, layer_p).expect("layer");
    let (mut probe, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("probe", D)).expect("probe");
    let tf_pub = probe
        .publisher::<TFMessage>("/tf_static", qos::tf_static())
        .expect("pub");
    let scan_pub = probe
        .publisher::<LaserScan>("scan_front", qos::sensor_data())
        .expect("pub");
    let obstacles = probe
        .subscription::<ObstacleArray>("obstacles", qos::reliable(10))
        .expect("sub");
    let clear = probe
        .service_client::<ClearEntireCostmap>("/obstacle_layer/clear_entirely_obstacle_layer")
        .expect("client");
    let mut obstacles = Box::pin(obstacles.async_stream());
    let n = 181;
    let wall: Vec<f32> = (0..n)
        .map(|k| {
            let a = -1.2 + 2.4 * k as f64 / (n - 1) as f64;
            (1.0 / a.cos()) as f32
        })
        .collect();
    let scan = |frame: &str| LaserScan {
        header: Header::new(Default::default(), frame),
        angle_min: -1.2,
        angle_max: 1.2,
        angle_increment: 2.4 / (n - 1) as f32,
        range_min: 0.05,
        range_max: 10.0,
        ranges: wall.clone(),
        ..Default::default()
    };
    // the robot and its front laser in TF only (stamp 0 scans: the latest transforms)
    let tf = statics(&[
        ("odom", "base_link", 0.0, 0.0, 0.0),
        ("base_link", "laser_front", 0.35, 0.0, 0.0),
    ]);
    let _ = tf_pub.async_publish(tf).await;
    let n_scan = |a: &ObstacleArray| a.obstacles.iter().filter(|o| o.source == Obstacle::SOURCE_SCAN).count();

    // a wall scan until the wall shows up
    tokio::time::timeout(T, async {
        loop {
            let _ = scan_pub.async_publish(scan("laser_front")).await;
            if let Ok(Some(Ok((a, _)))) = tokio::time::timeout(Duration::from_millis(200), obstacles.next()).await {
                if n_scan(&a) > 0 {
                    return;
                }
            }
        }
    })
    .await
    .expect("wall never seen");

    // clear (decay is 60 s, so only the service can empty it now)
    probe.wait_for_service(clear.raw(), T).await.expect("clear service");
    clear
        .call(ClearEntireCostmapRequest::default(), T)
        .await
        .expect("clear");
    tokio::time::timeout(T, async {
        loop {
            if n_scan(&next(&mut obstacles, "obstacles").await) == 0 {
                return;
            }
        }
    })
    .await
    .expect("not cleared");

    // scans in a frame TF does not know are dropped
    for _ in 0..10 {
        let _ = scan_pub.async_publish(scan("mystery_laser")).await;
        tokio::time::sleep(Duration::from_millis(30)).await;
    }
    for _ in 0..5 {
        assert_eq!(n_scan(&next(&mut obstacles, "obstacles").await), 0);
    }
    stop.trigger();
    layer.stop(T).await.expect("layer stops");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn published_footprint_is_the_radius_polygon_at_the_tf_pose() {
    const D: u16 = 102;
    let (layer_rt, layer_p) = NodeRuntime::new::<ObstacleLayerParams>(
        NodeConfig::new("obstacle_layer", D)
            .param("robot_radius", ParamValue::Double(0.3))
            .param("global_frame", ParamValue::String("world".into()))
            .param("robot_base_frame", ParamValue::String("base_footprint".into())),
    )
    .expect("layer");
    let tune = layer_p.clone();
    let stop = layer_rt.shutdown();
    let layer = ros_node::spawn_on::<ObstacleLayerNode>(layer_rt, layer_p).expect("layer");
    let (mut probe, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("probe", D)).expect("probe");
    let tf_pub = probe
        .publisher::<TFMessage>("/tf_static", qos::tf_static())
        .expect("pub");
    let footprint = probe
        .subscription::<PolygonStamped>("/obstacle_layer/published_footprint", qos::reliable(10))
        .expect("sub");
    let mut footprint = Box::pin(footprint.async_stream());

    // no pose yet: nothing (the layer publishes at 20 Hz once it has one)
    let early = tokio::time::timeout(Duration::from_millis(600), footprint.next()).await;
    assert!(early.is_err(), "footprint published before TF had the robot: {early:?}");

    let (x, y, yaw) = (1.0, -2.0, 0.5);
    // the robot in TF (transient local: the layer gets it whenever it matches)
    let _ = tf_pub
        .async_publish(statics(&[("world", "base_footprint", x, y, yaw)]))
        .await;
    let poly = next(&mut footprint, "footprint").await;
    assert_eq!(poly.header.frame_id, "world");
    assert!(poly.header.stamp.sec > 0, "unstamped: {:?}", poly.header.stamp);
    let pts = &poly.polygon.points;
    assert_eq!(pts.len(), obstacle_layer::CIRCLE_VERTICES);
    for p in pts {
        let d = (p.x as f64 - x).hypot(p.y as f64 - y);
        assert!((d - 0.3).abs() < 1e-5, "vertex {p:?} is {d} m from the robot");
        assert_eq!(p.z, 0.0);
    }
    // vertex 0 is on the robot's +x axis, so it shows the heading
    let (s, c) = yaw.sin_cos();
    assert!((pts[0].x as f64 - (x + 0.3 * c)).abs() < 1e-5 && (pts[0].y as f64 - (y + 0.3 * s)).abs() < 1e-5);

    // a radius set at run time is in the next polygons
    tune.set("robot_radius", &ParamValue::Double(0.45)).expect("in range");
    tokio::time::timeout(T, async {
        loop {
            let p: PolygonStamped = next(&mut footprint, "footprint").await;
            let d = (p.polygon.points[0].x as f64 - x).hypot(p.polygon.points[0].y as f64 - y);
            if (d - 0.45).abs() < 1e-5 {
                return;
            }
        }
    })
    .await
    .expect("robot_radius 0.45 never applied");
    let bad = tune.set("footprint_points", &ParamValue::DoubleArray(vec![0.0, 0.0, 1.0, 0.0]));
    assert!(bad.unwrap_err().to_string().contains("footprint_points"));

    stop.trigger();
    layer.stop(T).await.expect("layer stops");
}
