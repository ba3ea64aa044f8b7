//! bt_navigator end to end over DDS on loopback (domains 80..89 and 100..104), with scripted
//! compute_path_to_pose / reach_pose servers and a user node as the client: success with
//! feedback, the failing leaf's error code in the result, cancel (CANCELED, zero cmd_vel, goal
//! canceled on the server), preemption in place, bad tree files, NavigateThroughPoses bounds,
//! and the goal_pose topic (an action goal like any other: status, feedback, cancel).

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

mod common;

use std::path::PathBuf;
use std::time::Duration;

use behavior_trees::Navigator;
use common::{fake_server, FakeServer, Script, Seen};
use interfaces::geometry_msgs::{PoseStamped, TransformStamped, Twist};
use interfaces::nav2_msgs::{
    ComputePathToPose, ComputePathToPoseResult, NavigateThroughPosesResult, NavigateToPoseFeedback,
    NavigateToPoseResult, WaypointStatus,
};
use interfaces::nav_msgs::Path;
use interfaces::omninav_msgs::{ReachPose, ReachPoseResult};
use interfaces::tf2_msgs::TFMessage;
use interfaces::{GoalId, GoalStatusEnum, RosAction};
use params::{NoParams, ParamValue};
use ros_node::testing::NavClient;
use ros_node::{qos, ActionError, NodeConfig, NodeHandle, NodeRuntime, Publisher};

const WAIT: Duration = Duration::from_secs(8);

fn pose(x: f64, y: f64) -> PoseStamped {
    PoseStamped::from_xy_yaw("odom", Default::default(), x, y, 0.0)
}

fn test_tree(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/trees")
        .join(name)
        .display()
        .to_string()
}

/// The user: a client node on `domain` once the navigator's servers are matched.
async fn user(domain: u16) -> NavClient {
    let u = NavClient::new("user", domain).unwrap();
    u.wait_ready(WAIT).await.unwrap();
    u
}

/// Sends a NavigateToPose goal (resent until acknowledged) that must be accepted.
async fn send(u: &NavClient, p: PoseStamped, tree: &str) -> GoalId {
    u.send_pose(p, tree, WAIT)
        .await
        .expect("navigate_to_pose accepts the goal")
}

/// Sends a NavigateThroughPoses goal with `poses`.
async fn send_through(u: &NavClient, poses: Vec<PoseStamped>) -> Result<GoalId, ActionError> {
    u.send_poses(poses, "", WAIT).await
}

async fn result(u: &NavClient, id: GoalId) -> (GoalStatusEnum, NavigateToPoseResult) {
    u.to_pose
        .result(id, Some(Duration::from_secs(20)), |_| {})
        .await
        .unwrap()
}

async fn through_result(u: &NavClient, id: GoalId) -> (GoalStatusEnum, NavigateThroughPosesResult) {
    u.through
        .result(id, Some(Duration::from_secs(20)), |_| {})
        .await
        .unwrap()
}

/// The first feedback of goal `id` (polled every 10 ms, at most 2 s).
async fn feedback(u: &NavClient, id: GoalId) -> NavigateToPoseFeedback {
    for _ in 0..200 {
        if let Ok(Some(fb)) = u.to_pose.raw().receive_feedback(id) {
            return fb;
        }
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    panic!("no feedback for goal {id:?}");
}

/// Cancels `id` through the action's cancel service (asserting it is canceling) and returns
/// the status of its result.
async fn cancel(u: &NavClient, id: GoalId) -> GoalStatusEnum {
    let resp = u.to_pose.cancel(id, WAIT).await.unwrap();
    assert_eq!(resp.goals_canceling.len(), 1);
    result(u, id).await.0
}

/// Waits for a goal with `status` on navigate_to_pose's status topic (`id`: that goal, else any).
async fn goal_with_status(user: &NavClient, id: Option<GoalId>, status: GoalStatusEnum) -> GoalId {
    let deadline = std::time::Instant::now() + WAIT;
    loop {
        assert!(
            std::time::Instant::now() < deadline,
            "no goal {id:?} {status:?} on the status topic"
        );
        let Ok(Ok(a)) =
            tokio::time::timeout(Duration::from_millis(200), user.to_pose.raw().async_receive_status()).await
        else {
            continue;
        };
        let wanted = |s: &&ros_node::GoalStatus| s.status == status && id.is_none_or(|id| s.goal_info.goal_id == id);
        if let Some(s) = a.status_list.iter().find(wanted) {
            return s.goal_info.goal_id;
        }
    }
}

/// A `goal_pose` publisher on `rt`, once the navigator's subscriber matched.
async fn goal_pose_publisher(rt: &mut NodeRuntime) -> Publisher<PoseStamped> {
    let publisher = rt.publisher::<PoseStamped>("goal_pose", qos::default()).unwrap();
    rt.wait_for_subscriber(&publisher, WAIT)
        .await
        .expect("goal_pose subscriber matched");
    publisher
}

/// Navigator config with fast settings on `domain`.
fn navigator_config(domain: u16, tree: &str, through_tree: &str) -> NodeConfig {
    NodeConfig::new("bt_navigator", domain)
        .param("default_nav_to_pose_bt_xml", ParamValue::String(test_tree(tree)))
        .param(
            "default_nav_through_poses_bt_xml",
            ParamValue::String(test_tree(through_tree)),
        )
        .param("default_server_timeout", ParamValue::Integer(2000))
}

/// Navigator with fast settings on `domain`.
fn navigator(domain: u16, tree: &str, through_tree: &str) -> NodeHandle {
    ros_node::spawn::<Navigator>(navigator_config(domain, tree, through_tree)).unwrap()
}

fn planner(domain: u16, code: u16) -> FakeServer<ComputePathToPose> {
    fake_server::<ComputePathToPose, _>(domain, "planner", "compute_path_to_pose", move |g| {
        let path = Path {
            poses: vec![pose(0.0, 0.0), g.goal.clone()],
            ..Default::default()
        };
        let r = ComputePathToPoseResult {
            path,
            error_code: code,
            error_msg: format!("code {code}"),
            ..Default::default()
        };
        if code == 0 {
            Script::Succeed(Duration::from_millis(20), r)
        } else {
            Script::Abort(Duration::from_millis(20), r)
        }
    })
}

async fn next_goal<A: RosAction>(server: &mut FakeServer<A>) -> (GoalId, A::Goal)
where
    A::Goal: std::fmt::Debug,
{
    loop {
        match server.next(WAIT).await {
            Some(Seen::Goal(id, g)) => return (id, g),
            Some(Seen::Cancel(_)) => continue,
            None => panic!("no goal reached the server"),
        }
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn navigate_to_pose_succeeds_with_feedback() {
    let d = 80;
    let _planner = planner(d, 0);
    let _reach = fake_server::<ReachPose, _>(d, "controller", "reach_pose", |_| {
        Script::Succeed(Duration::from_millis(600), ReachPoseResult::default())
    });
    let nav = navigator(d, "quick.xml", "quick_through.xml");
    let user = user(d).await;
    let id = send(&user, pose(2.0, 1.0), "").await;
    let fb = feedback(&user, id).await;
    assert!(fb.navigation_time.to_secs_f64() >= 0.0);
    let (status, result) = result(&user, id).await;
    assert_eq!(status, GoalStatusEnum::Succeeded);
    assert_eq!(result.error_code, 0);
    nav.stop(WAIT).await.unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn failing_leaf_code_is_the_result_code_and_behavior_tree_selects_the_file() {
    let d = 81;
    let mut planner = planner(d, ComputePathToPoseResult::GOAL_OCCUPIED);
    // The default tree (the shipped paper tree) would need a reach_pose server; the goal's
    // behavior_tree picks quick.xml.
    let nav = navigator(d, "../../trees/navigate_paper.xml", "quick_through.xml");
    let user = user(d).await;
    let id = send(&user, pose(2.0, 1.0), &test_tree("quick.xml")).await;
    let (status, result) = result(&user, id).await;
    assert_eq!(status, GoalStatusEnum::Aborted);
    assert_eq!(result.error_code, ComputePathToPoseResult::GOAL_OCCUPIED);
    assert_eq!(result.error_msg, "code 206");
    // quick.xml: 1 + 1 planning attempts
    let mut plans = 0;
    while let Some(Seen::Goal(..)) = planner.next(Duration::from_millis(100)).await {
        plans += 1;
    }
    assert_eq!(plans, 2);
    nav.stop(WAIT).await.unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn cancel_halts_the_tree_zeroes_cmd_vel_and_ends_canceled() {
    let d = 82;
    let _planner = planner(d, 0);
    let mut reach = fake_server::<ReachPose, _>(d, "controller", "reach_pose", |_| {
        Script::Hold(ReachPoseResult::default())
    });
    let nav = navigator(d, "quick.xml", "quick_through.xml");
    let mut user = user(d).await;
    let cmd_vel = user.rt.subscription::<Twist>("cmd_vel", qos::default()).unwrap();
    // (the runtime's graph waits restart in 200 ms slices; a miss only delays the first zero)
    let _ = user.rt.wait_for_publisher(&cmd_vel, WAIT).await;
    let id = send(&user, pose(2.0, 1.0), "").await;
    let (reach_id, _) = next_goal(&mut reach).await;
    assert_eq!(cancel(&user, id).await, GoalStatusEnum::Canceled);
    match reach.next(WAIT).await {
        Some(Seen::Cancel(ids)) => assert_eq!(ids, vec![reach_id]),
        other => panic!("reach_pose goal not canceled: {other:?}"),
    }
    let (twist, _) = tokio::time::timeout(WAIT, cmd_vel.async_take()).await.unwrap().unwrap();
    assert_eq!(twist, Twist::default());
    nav.stop(WAIT).await.unwrap();
    drop(user);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn with_enable_stamped_cmd_vel_the_cancel_zero_is_a_twist_stamped() {
    let d = 103;
    let _planner = planner(d, 0);
    let mut reach = fake_server::<ReachPose, _>(d, "controller", "reach_pose", |_| {
        Script::Hold(ReachPoseResult::default())
    });
    let nav = ros_node::spawn::<Navigator>(
        navigator_config(d, "quick.xml", "quick_through.xml")
            .param("enable_stamped_cmd_vel", ParamValue::Boolean(true))
            .param("robot_base_frame", ParamValue::String("base_footprint".into())),
    )
    .unwrap();
    let mut user = user(d).await;
    let cmd_vel = user
        .rt
        .subscription::<interfaces::geometry_msgs::TwistStamped>("cmd_vel", qos::default())
        .unwrap();
    // (the runtime's graph waits restart in 200 ms slices; a miss only delays the first zero)
    let _ = user.rt.wait_for_publisher(&cmd_vel, WAIT).await;
    let id = send(&user, pose(2.0, 1.0), "").await;
    next_goal(&mut reach).await;
    assert_eq!(cancel(&user, id).await, GoalStatusEnum::Canceled);
    let (zero, _) = tokio::time::timeout(WAIT, cmd_vel.async_take()).await.unwrap().unwrap();
    assert_eq!(zero.twist, Twist::default());
    assert_eq!(zero.header.frame_id, "base_footprint", "stamped in robot_base_frame");
    nav.stop(WAIT).await.unwrap();
    drop(user);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_new_goal_preempts_in_place() {
    let d = 83;
    let _planner = planner(d, 0);
    let mut reach = fake_server::<ReachPose, _>(d, "controller", "reach_pose", |_| {
        Script::Hold(ReachPoseResult::default())
    });
    let nav = navigator(d, "quick.xml", "quick_through.xml");
    let user = user(d).await;
    let first = send(&user, pose(2.0, 1.0), "").await;
    let (_, g1) = next_goal(&mut reach).await;
    assert_eq!(g1.pose.pose.position.x, 2.0);
    let second = send(&user, pose(-1.0, 3.0), "").await;
    let (status, _) = result(&user, first).await;
    assert_eq!(status, GoalStatusEnum::Aborted, "the preempted goal ends, as Nav2's");
    let (_, g2) = next_goal(&mut reach).await;
    assert_eq!(
        (g2.pose.pose.position.x, g2.pose.pose.position.y),
        (-1.0, 3.0),
        "GoalUpdated -> replanned, new goal sent"
    );
    // Replanned, not only re-targeted: the path sent with the new goal is the new plan's.
    let end = g2.path.poses.last().map(|p| (p.pose.position.x, p.pose.position.y));
    assert_eq!(end, Some((-1.0, 3.0)), "ReachPose got the new plan's path");
    let _ = user.to_pose.cancel(second, WAIT).await;
    let (status, _) = result(&user, second).await;
    assert_eq!(status, GoalStatusEnum::Canceled);
    nav.stop(WAIT).await.unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_tree_files_abort_with_nav2s_code_and_located_errors() {
    let d = 84;
    let nav = navigator(d, "quick.xml", "quick_through.xml");
    let user = user(d).await;
    let id = send(&user, pose(1.0, 0.0), "/nonexistent/tree.xml").await;
    let (status, r) = result(&user, id).await;
    assert_eq!(status, GoalStatusEnum::Aborted);
    assert_eq!(r.error_code, NavigateToPoseResult::FAILED_TO_LOAD_BEHAVIOR_TREE);
    assert!(r.error_msg.contains("does not exist"), "{}", r.error_msg);

    let id = send(&user, pose(1.0, 0.0), &test_tree("bad.xml")).await;
    let (status, r) = result(&user, id).await;
    assert_eq!(status, GoalStatusEnum::Aborted);
    assert_eq!(r.error_code, NavigateToPoseResult::FAILED_TO_LOAD_BEHAVIOR_TREE);
    assert!(
        r.error_msg.contains("bad.xml:4:"),
        "missing port located: {}",
        r.error_msg
    );
    assert!(
        r.error_msg.contains("bad.xml:5:"),
        "unknown node located: {}",
        r.error_msg
    );
    nav.stop(WAIT).await.unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn navigate_through_poses_visits_each_pose_and_is_bounded() {
    let d = 85;
    let mut reach = fake_server::<ReachPose, _>(d, "controller", "reach_pose", |_| {
        Script::Succeed(Duration::from_millis(30), ReachPoseResult::default())
    });
    let nav = navigator(d, "quick.xml", "quick_through.xml");
    let user = user(d).await;
    let poses: Vec<PoseStamped> = (1..=5).map(|i| pose(f64::from(i), 0.0)).collect();
    let id = send_through(&user, poses.clone()).await.unwrap();
    let (status, r) = through_result(&user, id).await;
    assert_eq!(status, GoalStatusEnum::Succeeded);
    assert_eq!(r.waypoint_statuses.len(), 5);
    assert!(r
        .waypoint_statuses
        .iter()
        .all(|w| w.waypoint_status == WaypointStatus::COMPLETED));
    for p in &poses {
        let (_, g) = next_goal(&mut reach).await;
        assert_eq!(g.pose.pose.position.x, p.pose.position.x);
    }
    // six poses exceed max_poses = 5: rejected
    let six: Vec<PoseStamped> = (1..=6).map(|i| pose(f64::from(i), 0.0)).collect();
    assert!(matches!(
        send_through(&user, six).await,
        Err(ActionError::Rejected { .. })
    ));
    nav.stop(WAIT).await.unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn goal_pose_topic_starts_navigation() {
    let d = 86;
    let _planner = planner(d, 0);
    let mut reach = fake_server::<ReachPose, _>(d, "controller", "reach_pose", |_| {
        Script::Hold(ReachPoseResult::default())
    });
    let nav = navigator(d, "quick.xml", "quick_through.xml");
    let (mut rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("rviz", d)).unwrap();
    let publisher = goal_pose_publisher(&mut rt).await;
    publisher.publish(pose(4.0, -2.0)).unwrap();
    let (_, g) = next_goal(&mut reach).await;
    assert_eq!((g.pose.pose.position.x, g.pose.pose.position.y), (4.0, -2.0));
    nav.stop(WAIT).await.unwrap();
}

/// The goal_pose topic, as RViz's goal tool uses it: the navigator sends itself a NavigateToPose
/// goal, which a user sees on the action's status topic and in its feedback, and cancels with
/// the action's cancel service like any goal (CANCELED; the reach_pose goal is canceled too).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn goal_pose_runs_as_a_navigate_to_pose_goal_with_status_feedback_and_cancel() {
    let d = 100;
    let _planner = planner(d, 0);
    let mut reach = fake_server::<ReachPose, _>(d, "controller", "reach_pose", |_| {
        Script::Hold(ReachPoseResult::default())
    });
    let nav = navigator(d, "quick.xml", "quick_through.xml");
    let mut user = user(d).await;
    let publisher = goal_pose_publisher(&mut user.rt).await;
    publisher.publish(pose(4.0, -2.0)).unwrap();

    // The goal appears on navigate_to_pose's status topic, executing.
    let id = goal_with_status(&user, None, GoalStatusEnum::Executing).await;
    let (_, g) = next_goal(&mut reach).await;
    assert_eq!((g.pose.pose.position.x, g.pose.pose.position.y), (4.0, -2.0));
    feedback(&user, id).await;

    // Canceled through the action, as `ros2 action` or RViz's Nav2 panel would.
    assert_eq!(cancel(&user, id).await, GoalStatusEnum::Canceled);
    goal_with_status(&user, Some(id), GoalStatusEnum::Canceled).await;
    match reach.next(WAIT).await {
        Some(Seen::Cancel(ids)) => assert_eq!(ids.len(), 1),
        other => panic!("reach_pose goal not canceled: {other:?}"),
    }
    nav.stop(WAIT).await.unwrap();
}

/// `tree_nodes_model_file`: the navigator writes the TreeNodesModel of our nodes at start-up, and
/// a file it cannot write stops the start with an error naming it.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn tree_nodes_model_file_is_written_at_start_up() {
    let d = 101;
    let file = std::env::temp_dir().join(format!("omninav_nav_nodes_{}.xml", std::process::id()));
    let cfg = |path: String| {
        navigator_config(d, "quick.xml", "quick_through.xml").param("tree_nodes_model_file", ParamValue::String(path))
    };
    let nav = ros_node::spawn::<Navigator>(cfg(file.display().to_string())).unwrap();
    let xml = std::fs::read_to_string(&file).unwrap();
    std::fs::remove_file(&file).unwrap();
    assert_eq!(xml, behavior_trees::tree_nodes_model_xml(false));
    nav.stop(WAIT).await.unwrap();
    let e = ros_node::spawn::<Navigator>(cfg("/nonexistent/dir/nodes.xml".into())).unwrap_err();
    assert!(e.to_string().contains("/nonexistent/dir/nodes.xml"), "{e}");
}

/// NavigateThroughPoses reports each waypoint as Nav2 Kilted does: feedback carries the current
/// list (the pose passed COMPLETED while the next runs), and the result of a failing pose has the
/// poses passed COMPLETED, the failing one FAILED with the leaf's error code, the rest PENDING.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn navigate_through_poses_reports_waypoint_statuses() {
    let d = 102;
    let _reach = fake_server::<ReachPose, _>(d, "controller", "reach_pose", |g| {
        if g.pose.pose.position.x == 2.0 {
            let r = ReachPoseResult {
                error_code: ReachPoseResult::STALLED,
                error_msg: "stalled at 2".into(),
                ..Default::default()
            };
            Script::Abort(Duration::from_millis(300), r)
        } else {
            Script::Succeed(Duration::from_millis(300), ReachPoseResult::default())
        }
    });
    let nav = navigator(d, "quick.xml", "quick_through.xml");
    let user = user(d).await;
    let poses: Vec<PoseStamped> = (1..=3).map(|i| pose(f64::from(i), 0.0)).collect();
    let id = send_through(&user, poses.clone()).await.unwrap();
    let (pending, completed, failed) = (
        WaypointStatus::PENDING,
        WaypointStatus::COMPLETED,
        WaypointStatus::FAILED,
    );
    let statuses = |w: &[WaypointStatus]| w.iter().map(|s| s.waypoint_status).collect::<Vec<_>>();
    // While the second pose runs, the feedback shows the first one COMPLETED.
    let mut seen = Vec::new();
    for _ in 0..300 {
        if let Ok(Some(fb)) = user.through.raw().receive_feedback(id) {
            seen = statuses(&fb.waypoint_statuses);
            if seen.first() == Some(&completed) {
                break;
            }
        }
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    assert_eq!(seen, [completed, pending, pending], "feedback waypoint_statuses");

    let (status, r) = through_result(&user, id).await;
    assert_eq!(status, GoalStatusEnum::Aborted);
    assert_eq!(r.error_code, ReachPoseResult::STALLED);
    assert_eq!(statuses(&r.waypoint_statuses), [completed, failed, pending]);
    let w = &r.waypoint_statuses[1];
    assert_eq!((w.waypoint_index, w.error_code), (1, ReachPoseResult::STALLED));
    assert_eq!(w.error_msg, "stalled at 2");
    assert_eq!(w.waypoint_pose, poses[1]);
    nav.stop(WAIT).await.unwrap();
}

/// The shipped global-route tree: the direct plan is refused (NO_VALID_PATH), the recovery
/// switches to route mode, and ReachPose drives to the goal along the route (its reference path).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn route_tree_switches_to_the_global_route_and_follows_it() {
    let d = 87;
    let _planner = fake_server::<ComputePathToPose, _>(d, "planner", "compute_path_to_pose", |g| {
        if g.planner_id == "route" {
            let poses = vec![pose(0.0, 0.0), pose(1.0, 1.0), pose(2.0, 1.0), g.goal.clone()];
            Script::Succeed(
                Duration::from_millis(20),
                ComputePathToPoseResult {
                    path: Path {
                        poses,
                        ..Default::default()
                    },
                    ..Default::default()
                },
            )
        } else {
            let r = ComputePathToPoseResult {
                error_code: ComputePathToPoseResult::NO_VALID_PATH,
                ..Default::default()
            };
            Script::Abort(Duration::from_millis(20), r)
        }
    });
    let mut reach = fake_server::<ReachPose, _>(d, "controller", "reach_pose", |_| {
        Script::Succeed(Duration::from_millis(30), ReachPoseResult::default())
    });
    let nav = navigator(d, "quick.xml", "quick_through.xml");
    let user = user(d).await;
    let shipped = behavior_trees::trees_dir()
        .join("navigate_w_global_route.xml")
        .display()
        .to_string();
    let id = send(&user, pose(3.0, 0.0), &shipped).await;
    let (status, r) = result(&user, id).await;
    assert_eq!(status, GoalStatusEnum::Succeeded, "{r:?}");
    let mut reached = Vec::new();
    while let Some(Seen::Goal(_, g)) = reach.next(Duration::from_millis(200)).await {
        let xy = |p: &PoseStamped| (p.pose.position.x, p.pose.position.y);
        reached.push((xy(&g.pose), g.path.poses.iter().map(xy).collect::<Vec<_>>()));
    }
    // One ReachPose goal: the goal itself, with the route as its reference path.
    let route = vec![(0.0, 0.0), (1.0, 1.0), (2.0, 1.0), (3.0, 0.0)];
    assert_eq!(reached, vec![((3.0, 0.0), route)]);
    nav.stop(WAIT).await.unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn btlog_dir_writes_one_replayable_btlog_per_run() {
    let d = 88;
    let dir = std::env::temp_dir().join(format!("omninav_btlog_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let _planner = planner(d, ComputePathToPoseResult::GOAL_OCCUPIED);
    let cfg = navigator_config(d, "quick.xml", "quick_through.xml")
        .param("btlog_dir", ParamValue::String(dir.display().to_string()));
    let nav = ros_node::spawn::<Navigator>(cfg).unwrap();
    let user = user(d).await;
    let id = send(&user, pose(2.0, 1.0), "").await;
    let (status, _) = result(&user, id).await;
    assert_eq!(status, GoalStatusEnum::Aborted);
    nav.stop(WAIT).await.unwrap();
    let logs: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "btlog"))
        .collect();
    assert_eq!(logs.len(), 1, "{logs:?}");
    let log = bt_runtime::loggers::Btlog::parse(&std::fs::read(&logs[0]).unwrap()).unwrap();
    assert!(log.tree_xml.contains("_uid"), "{}", log.tree_xml);
    assert!(!log.transitions.is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn goals_in_map_reach_the_tree_in_global_frame_and_bad_goals_end_at_once() {
    let d = 121;
    let mut planner = planner(d, 0);
    let mut reach = fake_server::<ReachPose, _>(d, "controller", "reach_pose", |_| {
        Script::Succeed(Duration::from_millis(30), ReachPoseResult::default())
    });
    // A localization's map -> odom (transient local: the navigator gets it when it joins).
    let (mut loc, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("localization", d)).unwrap();
    let tf = loc.publisher::<TFMessage>("/tf_static", qos::tf_static()).unwrap();
    let t = TransformStamped::planar(Default::default(), "map", "odom", 1.5, -0.7, 0.4);
    tf.async_publish(TFMessage { transforms: vec![t] }).await.unwrap();
    let nav = navigator(d, "quick.xml", "quick_through.xml");
    let user = user(d).await;

    // The goal (3, 1, 1) in map reaches the planner in odom (the navigator's global_frame).
    let goal = PoseStamped::from_xy_yaw("map", Default::default(), 3.0, 1.0, 1.0);
    let (sn, cs) = 0.4f64.sin_cos();
    let (dx, dy) = (3.0 - 1.5, 1.0 + 0.7);
    let want = (cs * dx + sn * dy, -sn * dx + cs * dy, 0.6);
    let mut done = None;
    for _ in 0..50 {
        let id = send(&user, goal.clone(), "").await;
        let r = result(&user, id).await;
        if r.1.error_code != NavigateToPoseResult::TF_ERROR {
            done = Some(r);
            break;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    let (status, r) = done.expect("map -> odom never arrived");
    assert_eq!(status, GoalStatusEnum::Succeeded, "{r:?}");
    let (_, g) = next_goal(&mut planner).await;
    let (x, y, yaw) = g.goal.pose.xy_yaw();
    assert_eq!(g.goal.header.frame_id, "odom");
    assert!(
        (x - want.0).abs() < 1e-9 && (y - want.1).abs() < 1e-9 && (yaw - want.2).abs() < 1e-9,
        "{x} {y} {yaw}"
    );
    let (_, g) = next_goal(&mut reach).await;
    assert_eq!(g.pose.header.frame_id, "odom");

    // Bad goals: accepted, ABORTED at once with the code, the field named, no leaf ticked.
    let bad = |f: &dyn Fn(&mut PoseStamped)| {
        let mut p = pose(1.0, 0.0);
        f(&mut p);
        p
    };
    let unknown = NavigateToPoseResult::UNKNOWN;
    let cases = [
        (bad(&|p| p.pose.position.x = f64::NAN), unknown, "pose.position.x"),
        (bad(&|p| p.pose.position.y = f64::INFINITY), unknown, "pose.position.y"),
        (bad(&|p| p.pose.orientation.w = 0.0), unknown, "pose.orientation"),
        (bad(&|p| p.pose.orientation.z = f64::NAN), unknown, "pose.orientation.z"),
        (bad(&|p| p.pose.position.x = 1e9), unknown, "pose.position.x"),
        (
            bad(&|p| p.header.frame_id = "mapp".into()),
            NavigateToPoseResult::TF_ERROR,
            "mapp",
        ),
    ];
    for (p, code, field) in cases {
        let t0 = std::time::Instant::now();
        let id = send(&user, p, "").await;
        let (st, r) = result(&user, id).await;
        assert_eq!((st, r.error_code), (GoalStatusEnum::Aborted, code), "{}", r.error_msg);
        assert!(r.error_msg.contains(field), "`{}` does not name {field}", r.error_msg);
        eprintln!(
            "bad goal ({field}) ended in {:.1} ms: {}",
            t0.elapsed().as_secs_f64() * 1e3,
            r.error_msg
        );
    }
    assert!(
        planner.next(Duration::from_millis(300)).await.is_none(),
        "a bad goal reached the planner"
    );
    // A list with one bad pose: TF_ERROR of NavigateThroughPoses, the index named.
    let mut lost = pose(2.0, 0.0);
    lost.header.frame_id = "mapp".into();
    let id = send_through(&user, vec![pose(1.0, 0.0), lost]).await.unwrap();
    let (st, r) = through_result(&user, id).await;
    assert_eq!(
        (st, r.error_code),
        (GoalStatusEnum::Aborted, NavigateThroughPosesResult::TF_ERROR),
        "{}",
        r.error_msg
    );
    assert!(
        r.error_msg.contains("poses[1]") && r.error_msg.contains("mapp"),
        "{}",
        r.error_msg
    );
    nav.stop(WAIT).await.unwrap();
}
