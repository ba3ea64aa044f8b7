//! Checks the Rust structs against the interface files: every `.msg`/`.action` in `omninav_msgs/`
//! (all of them, so a new file without a struct fails), Nav2's Kilted actions when the ROS peer's
//! copies are present (fields and error codes), and hand-written field lists of the standard messages we use.

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

use interfaces::nav2_msgs::*;
use interfaces::omninav_msgs::*;
use interfaces::{
    geometry_msgs as geo, nav_msgs, rosgraph_msgs, sensor_msgs, std_msgs, tf2_msgs, visualization_msgs as viz,
};
use interfaces::{MsgFields, RosMessage};
use std::path::{Path, PathBuf};

const PRIMITIVES: &[&str] = &[
    "bool", "byte", "char", "int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "float32",
    "float64", "string", "wstring",
];

/// `(name, type)` of the fields of one message text; constants and comments skipped; types
/// normalised (`Obstacle[]` -> `pkg/Obstacle[]`, `geometry_msgs/msg/Pose` -> `geometry_msgs/Pose`, `byte` -> `uint8`).
fn parse_fields(text: &str, pkg: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for line in text.lines() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let mut parts = line.split_whitespace();
        let (Some(ty), Some(name)) = (parts.next(), parts.next()) else {
            panic!("bad line {line:?}")
        };
        if name.contains('=') || parts.clone().next().is_some_and(|t| t.starts_with('=')) {
            continue; // constant
        }
        let (base, suffix) = match ty.find('[') {
            Some(i) => (&ty[..i], &ty[i..]),
            None => (ty, ""),
        };
        let base = match base {
            "byte" | "char" => "uint8".to_string(),
            b if PRIMITIVES.contains(&b) => b.to_string(),
            b if b.contains('/') => b.replace("/msg/", "/"),
            "Header" => "std_msgs/Header".to_string(),
            b => format!("{pkg}/{b}"),
        };
        out.push((name.to_string(), format!("{base}{suffix}")));
    }
    out
}

fn rust_fields<M: MsgFields>() -> Vec<(String, String)> {
    M::fields().into_iter().map(|(n, t)| (n.to_string(), t)).collect()
}

fn check<M: MsgFields + RosMessage>(text: &str, pkg: &str, what: &str) {
    assert_eq!(
        rust_fields::<M>(),
        parse_fields(text, pkg),
        "{what} ({}/{}) differs from its definition",
        M::PACKAGE,
        M::NAME
    );
}

fn check_action<G: MsgFields + RosMessage, R: MsgFields + RosMessage, F: MsgFields + RosMessage>(
    path: &Path,
    pkg: &str,
) {
    let text = std::fs::read_to_string(path).unwrap();
    let parts: Vec<&str> = text.split("\n---").collect();
    assert_eq!(parts.len(), 3, "{}: goal/result/feedback", path.display());
    let what = path.display().to_string();
    check::<G>(parts[0], pkg, &what);
    check::<R>(parts[1], pkg, &what);
    // An empty feedback gets rosidl's placeholder member.
    if parse_fields(parts[2], pkg).is_empty() {
        assert_eq!(
            rust_fields::<F>(),
            [("structure_needs_at_least_one_member".to_string(), "uint8".to_string())]
        );
    } else {
        check::<F>(parts[2], pkg, &what);
    }
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

#[test]
fn every_omninav_msgs_file_matches_its_struct() {
    let pkg_dir = repo().join("omninav_msgs");
    let mut seen = Vec::new();
    for sub in ["msg", "action", "srv"] {
        let Ok(dir) = std::fs::read_dir(pkg_dir.join(sub)) else {
            continue;
        };
        for entry in dir {
            let path = entry.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().to_string();
            let text = std::fs::read_to_string(&path).unwrap();
            match name.as_str() {
                "Obstacle.msg" => check::<Obstacle>(&text, "omninav_msgs", &name),
                "ObstacleArray.msg" => check::<ObstacleArray>(&text, "omninav_msgs", &name),
                "ReachPose.action" => {
                    check_action::<ReachPoseGoal, ReachPoseResult, ReachPoseFeedback>(&path, "omninav_msgs")
                }
                other => panic!("omninav_msgs/{sub}/{other} has no Rust struct in interfaces::omninav_msgs"),
            }
            seen.push(name);
        }
    }
    seen.sort();
    assert_eq!(seen, ["Obstacle.msg", "ObstacleArray.msg", "ReachPose.action"]);
    // The CMakeLists lists exactly these files.
    let cmake = std::fs::read_to_string(pkg_dir.join("CMakeLists.txt")).unwrap();
    for f in ["msg/Obstacle.msg", "msg/ObstacleArray.msg", "action/ReachPose.action"] {
        assert!(cmake.contains(&format!("\"{f}\"")), "CMakeLists.txt misses {f}");
    }
}

/// Nav2's Kilted interface files, when the ROS peer's copies are present: in `OMNINAV_PEER_DIR`
/// (default `<workspace>/../shared/ros-peer`); required when `OMNINAV_REQUIRE_PEER` is set, as CI
/// does after the peer's setup.
fn nav2_kilted_dir() -> Option<PathBuf> {
    let peer = std::env::var_os("OMNINAV_PEER_DIR").map_or_else(|| repo().join("../shared/ros-peer"), PathBuf::from);
    let dir = peer.join("nav2_msgs/kilted");
    if dir.is_dir() {
        return Some(dir);
    }
    assert!(
        std::env::var_os("OMNINAV_REQUIRE_PEER").is_none(),
        "OMNINAV_REQUIRE_PEER is set but {} is missing",
        dir.display()
    );
    println!("skipped: {} not present", dir.display());
    None
}

fn check_service<Q: MsgFields + RosMessage, P: MsgFields + RosMessage>(path: &Path, pkg: &str) {
    let text = std::fs::read_to_string(path).unwrap();
    let parts: Vec<&str> = text.split("\n---").collect();
    assert_eq!(parts.len(), 2, "{}: request/response", path.display());
    let what = path.display().to_string();
    check::<Q>(parts[0], pkg, &what);
    check::<P>(parts[1], pkg, &what);
}

#[test]
fn nav2_kilted_actions_match_when_the_peer_files_are_present() {
    let Some(kilted) = nav2_kilted_dir() else {
        return;
    };
    let dir = kilted.join("action");
    check_action::<NavigateToPoseGoal, NavigateToPoseResult, NavigateToPoseFeedback>(
        &dir.join("NavigateToPose.action"),
        "nav2_msgs",
    );
    check_action::<ComputePathToPoseGoal, ComputePathToPoseResult, ComputePathToPoseFeedback>(
        &dir.join("ComputePathToPose.action"),
        "nav2_msgs",
    );
    check_action::<NavigateThroughPosesGoal, NavigateThroughPosesResult, NavigateThroughPosesFeedback>(
        &dir.join("NavigateThroughPoses.action"),
        "nav2_msgs",
    );
    check_action::<ComputePathThroughPosesGoal, ComputePathThroughPosesResult, ComputePathThroughPosesFeedback>(
        &dir.join("ComputePathThroughPoses.action"),
        "nav2_msgs",
    );
    check_action::<FollowPathGoal, FollowPathResult, FollowPathFeedback>(&dir.join("FollowPath.action"), "nav2_msgs");
    check_action::<SpinGoal, SpinResult, SpinFeedback>(&dir.join("Spin.action"), "nav2_msgs");
    check_action::<BackUpGoal, BackUpResult, BackUpFeedback>(&dir.join("BackUp.action"), "nav2_msgs");
    check_action::<DriveOnHeadingGoal, DriveOnHeadingResult, DriveOnHeadingFeedback>(
        &dir.join("DriveOnHeading.action"),
        "nav2_msgs",
    );
    check_action::<WaitGoal, WaitResult, WaitFeedback>(&dir.join("Wait.action"), "nav2_msgs");
    let status = std::fs::read_to_string(kilted.join("msg/WaypointStatus.msg")).unwrap();
    check::<WaypointStatus>(&status, "nav2_msgs", "WaypointStatus.msg");
    check_service::<IsPathValidRequest, IsPathValidResponse>(&kilted.join("srv/IsPathValid.srv"), "nav2_msgs");
    check_service::<ClearEntireCostmapRequest, ClearEntireCostmapResponse>(
        &kilted.join("srv/ClearEntireCostmap.srv"),
        "nav2_msgs",
    );
}

/// The error-code constants of each Kilted result section equal ours, name for name.
#[test]
fn nav2_kilted_error_codes_match_when_the_peer_files_are_present() {
    let Some(kilted) = nav2_kilted_dir() else {
        return;
    };
    let result_constants = |file: &str| {
        let text = std::fs::read_to_string(kilted.join("action").join(file)).unwrap();
        parse_constants(text.split("---").nth(1).expect("a result section"))
    };
    let named =
        |v: &[(&str, u16)]| -> Vec<(String, i64)> { v.iter().map(|(n, c)| (n.to_string(), i64::from(*c))).collect() };
    type Cp = ComputePathThroughPosesResult;
    assert_eq!(
        result_constants("ComputePathThroughPoses.action"),
        named(&[
            ("NONE", Cp::NONE),
            ("UNKNOWN", Cp::UNKNOWN),
            ("INVALID_PLANNER", Cp::INVALID_PLANNER),
            ("TF_ERROR", Cp::TF_ERROR),
            ("START_OUTSIDE_MAP", Cp::START_OUTSIDE_MAP),
            ("GOAL_OUTSIDE_MAP", Cp::GOAL_OUTSIDE_MAP),
            ("START_OCCUPIED", Cp::START_OCCUPIED),
            ("GOAL_OCCUPIED", Cp::GOAL_OCCUPIED),
            ("TIMEOUT", Cp::TIMEOUT),
            ("NO_VALID_PATH", Cp::NO_VALID_PATH),
            ("NO_VIAPOINTS_GIVEN", Cp::NO_VIAPOINTS_GIVEN),
        ])
    );
    type Fp = FollowPathResult;
    assert_eq!(
        result_constants("FollowPath.action"),
        named(&[
            ("NONE", Fp::NONE),
            ("UNKNOWN", Fp::UNKNOWN),
            ("INVALID_CONTROLLER", Fp::INVALID_CONTROLLER),
            ("TF_ERROR", Fp::TF_ERROR),
            ("INVALID_PATH", Fp::INVALID_PATH),
            ("PATIENCE_EXCEEDED", Fp::PATIENCE_EXCEEDED),
            ("FAILED_TO_MAKE_PROGRESS", Fp::FAILED_TO_MAKE_PROGRESS),
            ("NO_VALID_CONTROL", Fp::NO_VALID_CONTROL),
            ("CONTROLLER_TIMED_OUT", Fp::CONTROLLER_TIMED_OUT),
        ])
    );
    assert_eq!(
        result_constants("Spin.action"),
        named(&[
            ("NONE", SpinResult::NONE),
            ("UNKNOWN", SpinResult::UNKNOWN),
            ("TIMEOUT", SpinResult::TIMEOUT),
            ("TF_ERROR", SpinResult::TF_ERROR),
            ("COLLISION_AHEAD", SpinResult::COLLISION_AHEAD),
        ])
    );
    assert_eq!(
        result_constants("BackUp.action"),
        named(&[
            ("NONE", BackUpResult::NONE),
            ("UNKNOWN", BackUpResult::UNKNOWN),
            ("TIMEOUT", BackUpResult::TIMEOUT),
            ("TF_ERROR", BackUpResult::TF_ERROR),
            ("INVALID_INPUT", BackUpResult::INVALID_INPUT),
            ("COLLISION_AHEAD", BackUpResult::COLLISION_AHEAD),
        ])
    );
    type Dh = DriveOnHeadingResult;
    assert_eq!(
        result_constants("DriveOnHeading.action"),
        named(&[
            ("NONE", Dh::NONE),
            ("UNKNOWN", Dh::UNKNOWN),
            ("TIMEOUT", Dh::TIMEOUT),
            ("TF_ERROR", Dh::TF_ERROR),
            ("COLLISION_AHEAD", Dh::COLLISION_AHEAD),
            ("INVALID_INPUT", Dh::INVALID_INPUT),
        ])
    );
    assert_eq!(
        result_constants("Wait.action"),
        named(&[
            ("NONE", WaitResult::NONE),
            ("UNKNOWN", WaitResult::UNKNOWN),
            ("TIMEOUT", WaitResult::TIMEOUT),
        ])
    );
    type Np = NavigateThroughPosesResult;
    assert_eq!(
        result_constants("NavigateThroughPoses.action"),
        named(&[
            ("NONE", Np::NONE),
            ("UNKNOWN", Np::UNKNOWN),
            ("FAILED_TO_LOAD_BEHAVIOR_TREE", Np::FAILED_TO_LOAD_BEHAVIOR_TREE),
            ("TF_ERROR", Np::TF_ERROR),
            ("TIMEOUT", Np::TIMEOUT),
        ])
    );
}

/// Field lists of the standard messages as in ROS 2 Kilted (= Jazzy), written out by hand.
#[test]
fn standard_messages_have_the_kilted_fields() {
    check::<std_msgs::Header>("builtin_interfaces/Time stamp\nstring frame_id", "std_msgs", "Header");
    check::<geo::Twist>("Vector3 linear\nVector3 angular", "geometry_msgs", "Twist");
    check::<geo::TwistStamped>("std_msgs/Header header\nTwist twist", "geometry_msgs", "TwistStamped");
    check::<geo::Quaternion>(
        "float64 x\nfloat64 y\nfloat64 z\nfloat64 w",
        "geometry_msgs",
        "Quaternion",
    );
    check::<geo::Pose>("Point position\nQuaternion orientation", "geometry_msgs", "Pose");
    check::<geo::Point32>("float32 x\nfloat32 y\nfloat32 z", "geometry_msgs", "Point32");
    check::<geo::Polygon>("Point32[] points", "geometry_msgs", "Polygon");
    check::<geo::PolygonStamped>(
        "std_msgs/Header header\nPolygon polygon",
        "geometry_msgs",
        "PolygonStamped",
    );
    check::<geo::PoseWithCovariance>(
        "Pose pose\nfloat64[36] covariance",
        "geometry_msgs",
        "PoseWithCovariance",
    );
    check::<geo::TwistWithCovariance>(
        "Twist twist\nfloat64[36] covariance",
        "geometry_msgs",
        "TwistWithCovariance",
    );
    check::<geo::TransformStamped>(
        "std_msgs/Header header\nstring child_frame_id\nTransform transform",
        "geometry_msgs",
        "TransformStamped",
    );
    check::<geo::Transform>("Vector3 translation\nQuaternion rotation", "geometry_msgs", "Transform");
    check::<nav_msgs::Odometry>(
        "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\ngeometry_msgs/TwistWithCovariance twist",
        "nav_msgs",
        "Odometry",
    );
    check::<nav_msgs::Path>(
        "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses",
        "nav_msgs",
        "Path",
    );
    check::<nav_msgs::Goals>(
        "std_msgs/Header header\ngeometry_msgs/PoseStamped[] goals",
        "nav_msgs",
        "Goals",
    );
    check::<sensor_msgs::LaserScan>(
        "std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\nfloat32 time_increment\n\
         float32 scan_time\nfloat32 range_min\nfloat32 range_max\nfloat32[] ranges\nfloat32[] intensities",
        "sensor_msgs",
        "LaserScan",
    );
    check::<sensor_msgs::JointState>(
        "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort",
        "sensor_msgs",
        "JointState",
    );
    check::<tf2_msgs::TFMessage>("geometry_msgs/TransformStamped[] transforms", "tf2_msgs", "TFMessage");
    check::<rosgraph_msgs::Clock>("builtin_interfaces/Time clock", "rosgraph_msgs", "Clock");
    check::<viz::Marker>(
        "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\ngeometry_msgs/Pose pose\n\
         geometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\nbuiltin_interfaces/Duration lifetime\nbool frame_locked\n\
         geometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\nstring texture_resource\n\
         sensor_msgs/CompressedImage texture\nUVCoordinate[] uv_coordinates\nstring text\nstring mesh_resource\n\
         MeshFile mesh_file\nbool mesh_use_embedded_materials",
        "visualization_msgs",
        "Marker",
    );
    check::<std_msgs::StringMsg>("string data", "std_msgs", "String");
    check::<viz::MarkerArray>("Marker[] markers", "visualization_msgs", "MarkerArray");
}

/// `(name, value)` of the constants (`uint16 NAME=value`) of one message text.
fn parse_constants(text: &str) -> Vec<(String, i64)> {
    text.lines()
        .filter_map(|l| {
            let l = l.split('#').next().unwrap_or("").trim();
            let (lhs, value) = l.split_once('=')?;
            let name = lhs.split_whitespace().nth(1)?;
            Some((name.to_string(), value.trim().parse().ok()?))
        })
        .collect()
}

#[test]
fn reach_pose_error_codes_match_the_action_file() {
    let text = std::fs::read_to_string(repo().join("omninav_msgs/action/ReachPose.action")).unwrap();
    let result = text.split("---").nth(1).expect("a result section");
    let rust: Vec<(String, i64)> = [
        ("NONE", ReachPoseResult::NONE),
        ("UNKNOWN", ReachPoseResult::UNKNOWN),
        ("INFEASIBLE", ReachPoseResult::INFEASIBLE),
        ("STALLED", ReachPoseResult::STALLED),
        ("ODOM_STALE", ReachPoseResult::ODOM_STALE),
        ("SOLVER_FAILED", ReachPoseResult::SOLVER_FAILED),
        ("TF_ERROR", ReachPoseResult::TF_ERROR),
        ("INVALID_GOAL", ReachPoseResult::INVALID_GOAL),
        ("TIMEOUT", ReachPoseResult::TIMEOUT),
    ]
    .into_iter()
    .map(|(n, v)| (n.to_string(), i64::from(v)))
    .collect();
    assert_eq!(parse_constants(result), rust);
}
