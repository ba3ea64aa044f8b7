//! Tests of the nodes through DDS on loopback, in one process, each node with its own Context:
//! cmd_vel in -> wheel speeds out (with NaN rejection and the watchdog), and the simulator's
//! odometry and scans against the analytic geometry, run-time obstacles included.
//! Domains 30 and 31.

use super::{BaseController, MecanumSim};
use crate::kinematics::{BodyTwist, MecanumGeometry};
use crate::sim_core::ray_circle;
use futures::StreamExt;
use interfaces::geometry_msgs::Twist;
use interfaces::nav_msgs::Odometry;
use interfaces::omninav_msgs::{Obstacle, ObstacleArray};
use interfaces::sensor_msgs::{JointState, LaserScan};
use interfaces::tf2_msgs::TFMessage;
use params::{NoParams, ParamValue};
use ros_node::{qos, NodeConfig, NodeRuntime, Shutdown};
use std::time::Duration;

const T: Duration = Duration::from_secs(10);

/// Reads `stream` until `pred` holds, at most `T`.
async fn until<M, S>(stream: &mut S, what: &str, mut pred: impl FnMut(&M) -> bool) -> M
where
    S: futures::Stream<Item = Result<(M, ros_node::MessageInfo), ros_node::ReadError>> + Unpin,
{
    tokio::time::timeout(T, async {
        loop {
            if let Some(Ok((m, _))) = stream.next().await {
                if pred(&m) {
                    return m;
                }
            }
        }
    })
    .await
    .unwrap_or_else(|_| panic!("timed out waiting for {what}"))
}

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

struct Running(ros_node::NodeHandle);

impl Running {
    async fn stop(self) {
        self.0.stop(T).await.expect("the node stops cleanly");
    }
}

fn start_base(domain: u16, cfg: NodeConfig) -> Running {
    let _ = domain;
    Running(ros_node::spawn::<BaseController>(cfg).expect("base_controller starts"))
}

fn start_sim(cfg: NodeConfig) -> Running {
    Running(ros_node::spawn::<MecanumSim>(cfg).expect("mecanum_sim starts"))
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn cmd_vel_in_wheel_speeds_out() {
    const D: u16 = 30;
    let base = start_base(
        D,
        NodeConfig::new("base_controller", D).param("cmd_timeout_s", ParamValue::Double(0.3)),
    );
    let (mut probe, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("probe", D)).expect("probe");
    let cmd = probe.publisher::<Twist>("cmd_vel", qos::reliable(10)).expect("pub");
    let wheels = probe
        .subscription::<JointState>("wheel_commands", qos::reliable(10))
        .expect("sub");
    let mut ws = Box::pin(wheels.async_stream());
    let g = MecanumGeometry::PAPER;
    let v = BodyTwist {
        vx_m_s: 0.1,
        vy_m_s: -0.05,
        wz_rad_s: 0.2,
    };
    let expect = g.inverse(v).to_vec();

    // keep sending until the wheels follow (discovery), then check names and values
    let sender = {
        let stop = Shutdown::new();
        let s2 = stop.clone();
        let t = tokio::spawn(async move {
            while !s2.is_triggered() {
                let _ = cmd.async_publish(Twist::planar(0.1, -0.05, 0.2)).await;
                tokio::time::sleep(Duration::from_millis(50)).await;
            }
            cmd
        });
        (stop, t)
    };
    let m = until(&mut ws, "wheel speeds of the command", |m: &JointState| {
        close(&m.velocity, &expect, 1e-12)
    })
    .await;
    assert_eq!(m.name, super::default_joint_names());
    assert_eq!(m.header.frame_id, "base_link");
    sender.0.trigger();
    let cmd = sender.1.await.expect("sender");

    // a NaN command is dropped: the wheels keep the previous command (never NaN) ...
    let _ = cmd.async_publish(Twist::planar(f64::NAN, 0.0, 0.0)).await;
    for _ in 0..5 {
        let m = until(&mut ws, "a wheel command", |_: &JointState| true).await;
        assert!(m.velocity.iter().all(|x| x.is_finite()), "{:?}", m.velocity);
    }
    // ... and with no new command the watchdog zeroes them
    until(&mut ws, "zero after the timeout", |m: &JointState| {
        m.velocity == vec![0.0; 4]
    })
    .await;

    // saturation keeps the direction: 2 m/s forward and 1 m/s left -> scaled to 4 rad/s peak
    let _ = cmd.async_publish(Twist::planar(2.0, 1.0, 0.0)).await;
    let m = until(&mut ws, "a saturated command", |m: &JointState| {
        m.velocity.iter().any(|x| *x != 0.0)
    })
    .await;
    let peak = m.velocity.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    assert!((peak - 4.0).abs() < 1e-12, "{:?}", m.velocity);
    let back = g.forward(&[m.velocity[0], m.velocity[1], m.velocity[2], m.velocity[3]]);
    assert!((back.vy_m_s / back.vx_m_s - 0.5).abs() < 1e-12);
    base.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sim_scans_and_odometry_match_the_geometry() {
    const D: u16 = 31;
    let sim = start_sim(
        NodeConfig::new("mecanum_sim", D)
            .param("obstacles", ParamValue::DoubleArray(vec![3.0, 0.0, 0.5]))
            .param("rate_hz", ParamValue::Double(50.0))
            .param("scan_rate_hz", ParamValue::Double(25.0)),
    );
    let base = start_base(D, NodeConfig::new("base_controller", D));
    let (mut probe, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("probe", D)).expect("probe");
    let scan_sub = probe
        .subscription::<LaserScan>("scan_front", qos::sensor_data())
        .expect("sub");
    let odom_sub = probe.subscription::<Odometry>("odom", qos::reliable(10)).expect("sub");
    let tf_static = probe
        .subscription::<TFMessage>("/tf_static", qos::tf_static())
        .expect("sub");
    let set_obstacles = probe
        .publisher::<ObstacleArray>("/mecanum_sim/set_obstacles", qos::reliable(10))
        .expect("pub");
    let cmd = probe.publisher::<Twist>("cmd_vel", qos::reliable(10)).expect("pub");
    let mut scans = Box::pin(scan_sub.async_stream());
    let mut odoms = Box::pin(odom_sub.async_stream());
    let mut statics = Box::pin(tf_static.async_stream());

    // the static transforms (transient local) name both lasers at their mounts
    let st = until(&mut statics, "/tf_static", |_: &TFMessage| true).await;
    let frames: Vec<(&str, &str, f64)> = st
        .transforms
        .iter()
        .map(|t| {
            (
                t.header.frame_id.as_str(),
                t.child_frame_id.as_str(),
                t.transform.translation.x,
            )
        })
        .collect();
    assert_eq!(
        frames,
        vec![("base_link", "laser_front", 0.35), ("base_link", "laser_rear", -0.35)]
    );

    // /tf carries odom -> base_link at the pose (the origin, standing), then the default
    // identity map -> odom
    let tf = probe.subscription::<TFMessage>("/tf", qos::tf()).expect("sub");
    let t = until(&mut Box::pin(tf.async_stream()), "/tf", |_: &TFMessage| true).await;
    assert_eq!(t.transforms.len(), 2);
    assert_eq!(
        (
            t.transforms[1].header.frame_id.as_str(),
            t.transforms[1].child_frame_id.as_str()
        ),
        ("map", "odom")
    );
    assert_eq!(
        (
            t.transforms[0].header.frame_id.as_str(),
            t.transforms[0].child_frame_id.as_str()
        ),
        ("odom", "base_link")
    );
    assert_eq!(t.transforms[0].transform.translation.x, 0.0);

    // standing at the origin: the middle beam hits the circle at x = 2.5, 2.15 m from the laser
    let beam = |s: &LaserScan, k: usize| s.angle_min as f64 + s.angle_increment as f64 * k as f64;
    let s = until(&mut scans, "a front scan", |_: &LaserScan| true).await;
    assert_eq!(s.ranges.len(), 1080);
    assert_eq!(s.header.frame_id, "laser_front");
    for k in [500, 539, 540, 580] {
        let a = beam(&s, k);
        let exact = ray_circle(0.35, 0.0, a.cos(), a.sin(), 3.0, 0.0, 0.5).expect("hits");
        assert!(
            (s.ranges[k] as f64 - exact).abs() < 1e-4,
            "beam {k}: {} vs {exact}",
            s.ranges[k]
        );
    }
    assert_eq!(s.ranges[0], f32::INFINITY, "nothing to the right");

    // an obstacle added at run time by the topic appears to the left
    let o = ObstacleArray {
        obstacles: vec![Obstacle {
            id: 7,
            x: 0.35,
            y: 2.0,
            radius: 0.3,
            ..Default::default()
        }],
        ..Default::default()
    };
    let k_left = 899; // ~ +90 degrees
    let s = tokio::time::timeout(T, async {
        loop {
            let _ = set_obstacles.async_publish(o.clone()).await;
            if let Ok(Some(Ok((s, _)))) = tokio::time::timeout(Duration::from_millis(200), scans.next()).await {
                if s.ranges[k_left].is_finite() {
                    return s;
                }
            }
        }
    })
    .await
    .expect("run-time obstacle never seen");
    let a = beam(&s, k_left);
    let exact = ray_circle(0.35, 0.0, a.cos(), a.sin(), 0.35, 2.0, 0.3).expect("hits");
    assert!((s.ranges[k_left] as f64 - exact).abs() < 1e-4);

    // drive forward through the base controller: odometry twist is the command, and each scan
    // agrees with the odometry of the same stamp (the middle beam ray-cast from x + 0.35)
    let driver = tokio::spawn(async move {
        for _ in 0..30 {
            let _ = cmd.async_publish(Twist::planar(0.2, 0.0, 0.0)).await;
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        cmd
    });
    let moving = until(&mut odoms, "odometry of the command", |o: &Odometry| {
        (o.twist.twist.linear.x - 0.2).abs() < 1e-12 && o.pose.pose.position.x > 0.05
    })
    .await;
    assert_eq!(moving.header.frame_id, "odom");
    assert_eq!(moving.child_frame_id, "base_link");
    assert!(moving.twist.twist.linear.y.abs() < 1e-12 && moving.twist.twist.angular.z.abs() < 1e-12);
    // a scan is stamped with its own schedule time, between two odometry stamps: the pose there
    // is interpolated (constant speed, so exact)
    let mut odom_xs: Vec<(f64, f64)> = Vec::new();
    let mut checked = 0;
    tokio::time::timeout(T, async {
        while checked < 3 {
            tokio::select! {
                Some(Ok((o, _))) = odoms.next() => odom_xs.push((o.header.stamp.to_secs_f64(), o.pose.pose.position.x)),
                Some(Ok((s, _))) = scans.next() => {
                    let ts = s.header.stamp.to_secs_f64();
                    let x = odom_xs.windows(2).find(|w| w[0].0 <= ts && ts <= w[1].0).map(|w| {
                        let f = if w[1].0 > w[0].0 { (ts - w[0].0) / (w[1].0 - w[0].0) } else { 0.0 };
                        w[0].1 + f * (w[1].1 - w[0].1)
                    });
                    if let Some(x) = x.filter(|x| *x > 0.05) {
                        let a = beam(&s, 540);
                        let expect = ray_circle(x + 0.35, 0.0, a.cos(), a.sin(), 3.0, 0.0, 0.5).expect("hits");
                        assert!((s.ranges[540] as f64 - expect).abs() < 2e-4, "scan {} vs odom x {x}", s.ranges[540]);
                        checked += 1;
                    }
                }
            }
        }
    })
    .await
    .expect("scans matched with odometry");
    let _ = driver.await;
    sim.stop().await;
    base.stop().await;
}
