//! Interop of our wire structs with real rosidl types: `omninav_msgs` is built with the ROS 2
//! rosidl pipeline of the peer venv (ament_cmake + rosidl_generate_interfaces, cached under the
//! target dir), then stock rclpy (`../shared/ros-peer/echo.py`) receives an ObstacleArray, an
//! Odometry, a LaserScan and a JointState published by one of our nodes and prints the values we
//! sent. Skipped (with a printed reason) only when the peer venv is absent and
//! OMNINAV_REQUIRE_PEER is not set.

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

use interfaces::builtin_interfaces::Time;
use interfaces::geometry_msgs::{Pose, Twist};
use interfaces::nav_msgs::Odometry;
use interfaces::omninav_msgs::{Obstacle, ObstacleArray};
use interfaces::sensor_msgs::{JointState, LaserScan};
use interfaces::std_msgs::Header;
use params::NoParams;
use ros_node::{qos, NodeConfig, NodeRuntime};
use serde_yaml_ng::Value;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

struct Peer {
    venv: PathBuf,
    dir: PathBuf,
    msgs_prefix: PathBuf,
}

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn find_peer() -> Option<(PathBuf, PathBuf)> {
    let peer = ros_node::testing::Peer::find(&["echo.py"])?;
    let rosidl = peer.venv().join("share/rosidl_default_generators");
    if !rosidl.is_dir() {
        let why = format!("the peer venv has no rosidl ({} missing)", rosidl.display());
        assert!(
            !ros_node::testing::peer_required(),
            "OMNINAV_REQUIRE_PEER is set but {why}"
        );
        println!("skipped: {why}");
        return None;
    }
    Some((peer.venv().to_path_buf(), peer.dir().to_path_buf()))
}

/// Builds and installs omninav_msgs with the venv's rosidl into `<target tmp>/omninav_msgs`,
/// unless the installed copy was built from the same files.
fn build_omninav_msgs(venv: &Path) -> PathBuf {
    let src = repo().join("omninav_msgs");
    let base = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("omninav_msgs_rosidl");
    let (build, prefix) = (base.join("build"), base.join("install"));
    let mut stamp_text = String::new();
    for f in [
        "package.xml",
        "CMakeLists.txt",
        "msg/Obstacle.msg",
        "msg/ObstacleArray.msg",
        "action/ReachPose.action",
    ] {
        stamp_text.push_str(&std::fs::read_to_string(src.join(f)).unwrap());
    }
    let stamp = base.join("stamp");
    if std::fs::read_to_string(&stamp).ok().as_deref() == Some(stamp_text.as_str()) {
        return prefix;
    }
    let _ = std::fs::remove_dir_all(&base);
    std::fs::create_dir_all(&build).unwrap();
    let path = format!(
        "{}:{}",
        venv.join("bin").display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let fix = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/ros_peer/pypi_wheel_includes.cmake");
    let run = |args: Vec<String>| {
        let out = Command::new("cmake")
            .args(&args)
            .env("AMENT_PREFIX_PATH", venv)
            .env("CMAKE_PREFIX_PATH", venv)
            .env("PATH", &path)
            .output()
            .expect("cmake");
        assert!(
            out.status.success(),
            "cmake {args:?} failed:\n{}\n{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    };
    run(vec![
        "-S".into(),
        src.display().to_string(),
        "-B".into(),
        build.display().to_string(),
        format!("-DCMAKE_INSTALL_PREFIX={}", prefix.display()),
        "-DCMAKE_BUILD_TYPE=Release".into(),
        "-DBUILD_TESTING=OFF".into(),
        format!("-DPython3_EXECUTABLE={}", venv.join("bin/python3").display()),
        format!("-DCMAKE_PROJECT_INCLUDE={}", fix.display()),
    ]);
    run(vec!["--build".into(), build.display().to_string(), "-j2".into()]);
    run(vec!["--install".into(), build.display().to_string()]);
    std::fs::write(&stamp, stamp_text).unwrap();
    prefix
}

impl Peer {
    fn echo(&self, topic: &str, ty: &str, domain: u16) -> Value {
        let site = self.msgs_prefix.join("lib/python3.11/site-packages");
        let out = Command::new(self.venv.join("bin/python"))
            .arg(self.dir.join("echo.py"))
            .args([topic, ty, "--once", "--full", "--timeout", "30"])
            .env("ROS_DOMAIN_ID", domain.to_string())
            .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
            .env("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
            .env(
                "AMENT_PREFIX_PATH",
                format!("{}:{}", self.venv.display(), self.msgs_prefix.display()),
            )
            .env("PYTHONPATH", site)
            .env("LD_LIBRARY_PATH", self.msgs_prefix.join("lib"))
            .env_remove("ROS_LOCALHOST_ONLY")
            .output()
            .expect("running echo.py");
        let stdout = String::from_utf8_lossy(&out.stdout).to_string();
        assert!(
            out.status.success(),
            "echo.py {topic} {ty}: {}\n{}",
            stdout,
            String::from_utf8_lossy(&out.stderr)
        );
        let doc = stdout.split("\n---").next().unwrap_or("");
        serde_yaml_ng::from_str(doc).unwrap_or_else(|e| panic!("echo.py output is not YAML ({e}): {stdout}"))
    }
}

fn f(v: &Value, path: &str) -> f64 {
    let mut cur = v;
    for k in path.split('.') {
        cur = match k.parse::<usize>() {
            Ok(i) => &cur[i],
            Err(_) => &cur[k],
        };
    }
    cur.as_f64()
        .unwrap_or_else(|| panic!("{path} is not a number in {v:?}"))
}

fn s<'a>(v: &'a Value, path: &str) -> &'a str {
    let mut cur = v;
    for k in path.split('.') {
        cur = match k.parse::<usize>() {
            Ok(i) => &cur[i],
            Err(_) => &cur[k],
        };
    }
    cur.as_str()
        .unwrap_or_else(|| panic!("{path} is not a string in {v:?}"))
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn rclpy_receives_our_messages_with_the_values_we_sent() {
    let domain = 17;
    let Some((venv, dir)) = find_peer() else { return };
    let venv2 = venv.clone();
    let msgs_prefix = tokio::task::spawn_blocking(move || build_omninav_msgs(&venv2))
        .await
        .unwrap();
    let peer = std::sync::Arc::new(Peer { venv, dir, msgs_prefix });

    let (mut rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("wire_check", domain)).unwrap();
    let stamp = Time { sec: 12, nanosec: 345 };
    let obstacles = ObstacleArray {
        header: Header::new(stamp, "odom"),
        obstacles: vec![
            Obstacle {
                x: 1.5,
                y: -2.0,
                radius: 0.3,
                source: Obstacle::SOURCE_SCAN,
                id: 7,
                last_seen: stamp,
            },
            Obstacle {
                x: 0.0,
                y: 4.25,
                radius: 0.5,
                source: Obstacle::SOURCE_KNOWN,
                id: 9,
                last_seen: Time::default(),
            },
        ],
    };
    let mut odom = Odometry {
        header: Header::new(stamp, "odom"),
        child_frame_id: "base_link".into(),
        ..Default::default()
    };
    odom.pose.pose = Pose::from_xy_yaw(1.0, 2.0, 0.5);
    odom.pose.covariance.0[35] = 0.25;
    odom.twist.twist = Twist::planar(0.1, -0.2, 0.3);
    let scan = LaserScan {
        header: Header::new(stamp, "front_laser"),
        angle_min: -1.5,
        angle_max: 1.5,
        angle_increment: 1.0,
        range_min: 0.05,
        range_max: 10.0,
        ranges: vec![1.0, 2.5, 10.5, 0.75],
        ..Default::default()
    };
    let joints = JointState {
        header: Header::new(stamp, ""),
        name: ["fl", "fr", "rl", "rr"].map(String::from).to_vec(),
        velocity: vec![1.0, -1.0, 2.0, -2.0],
        ..Default::default()
    };
    let p1 = rt.publisher::<ObstacleArray>("obstacles", qos::default()).unwrap();
    let p2 = rt.publisher::<Odometry>("odom", qos::default()).unwrap();
    let p3 = rt.publisher::<LaserScan>("scan_front", qos::sensor_data()).unwrap();
    let p4 = rt.publisher::<JointState>("wheel_cmd", qos::default()).unwrap();
    let (m1, m2, m3, m4) = (obstacles.clone(), odom.clone(), scan.clone(), joints.clone());
    let publishing = tokio::spawn(async move {
        loop {
            let _ = p1.async_publish(m1.clone()).await;
            let _ = p2.async_publish(m2.clone()).await;
            let _ = p3.async_publish(m3.clone()).await;
            let _ = p4.async_publish(m4.clone()).await;
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    });
    let echo = |topic: &'static str, ty: &'static str| {
        let peer = peer.clone();
        tokio::task::spawn_blocking(move || peer.echo(topic, ty, domain))
    };
    let (a, b, c, d) = (
        echo("/obstacles", "omninav_msgs/msg/ObstacleArray"),
        echo("/odom", "nav_msgs/msg/Odometry"),
        echo("/scan_front", "sensor_msgs/msg/LaserScan"),
        echo("/wheel_cmd", "sensor_msgs/msg/JointState"),
    );
    let (a, b, c, d) = (a.await.unwrap(), b.await.unwrap(), c.await.unwrap(), d.await.unwrap());
    publishing.abort();

    assert_eq!(s(&a, "header.frame_id"), "odom");
    assert_eq!(f(&a, "header.stamp.sec"), 12.0);
    assert_eq!(f(&a, "header.stamp.nanosec"), 345.0);
    assert_eq!(a["obstacles"].as_sequence().unwrap().len(), 2);
    assert_eq!(
        (
            f(&a, "obstacles.0.x"),
            f(&a, "obstacles.0.y"),
            f(&a, "obstacles.0.radius")
        ),
        (1.5, -2.0, 0.3)
    );
    assert_eq!(
        (
            f(&a, "obstacles.0.source"),
            f(&a, "obstacles.0.id"),
            f(&a, "obstacles.0.last_seen.sec")
        ),
        (0.0, 7.0, 12.0)
    );
    assert_eq!(
        (
            f(&a, "obstacles.1.y"),
            f(&a, "obstacles.1.source"),
            f(&a, "obstacles.1.id")
        ),
        (4.25, 1.0, 9.0)
    );

    assert_eq!(s(&b, "child_frame_id"), "base_link");
    assert_eq!(
        (f(&b, "pose.pose.position.x"), f(&b, "pose.pose.position.y")),
        (1.0, 2.0)
    );
    assert!((f(&b, "pose.pose.orientation.z") - (0.25f64).sin()).abs() < 1e-12);
    assert_eq!(f(&b, "pose.covariance.35"), 0.25);
    assert_eq!(
        (f(&b, "twist.twist.linear.y"), f(&b, "twist.twist.angular.z")),
        (-0.2, 0.3)
    );

    assert_eq!(s(&c, "header.frame_id"), "front_laser");
    assert_eq!((f(&c, "angle_min"), f(&c, "range_max")), (-1.5, 10.0));
    let ranges: Vec<f64> = c["ranges"]
        .as_sequence()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(ranges, [1.0, 2.5, 10.5, 0.75]);

    let names: Vec<&str> = d["name"]
        .as_sequence()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert_eq!(names, ["fl", "fr", "rl", "rr"]);
    assert_eq!(f(&d, "velocity.3"), -2.0);
}
