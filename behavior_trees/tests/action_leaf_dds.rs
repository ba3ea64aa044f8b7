//! The generic action leaf against real ros2-client action servers in the same process over DDS
//! on loopback (each node its own Context, domains 70..79): success, abort with the error code,
//! cancel on halt, timeout when the server is absent, re-send on a changed goal port.

mod common;

use std::time::Duration;

use behavior_trees::nodes::reach_pose::REACH_POSE_TIMEOUT;
use behavior_trees::{NavContext, PathPort, PosePort, RosLink};
use bt_runtime::{NodeStatus, Tree};
use common::{fake_server, tick_n, tick_until_done, Script, Seen};
use interfaces::geometry_msgs::PoseStamped;
use interfaces::nav2_msgs::{ComputePathToPose, ComputePathToPoseResult};
use interfaces::nav_msgs::Path;
use interfaces::omninav_msgs::{ReachPose, ReachPoseFeedback, ReachPoseResult};
use params::NoParams;
use ros_node::{NodeConfig, NodeRuntime};

const LIMIT: Duration = Duration::from_secs(8);

fn pose(x: f64, y: f64) -> PoseStamped {
    PoseStamped::from_xy_yaw("map", Default::default(), x, y, 0.0)
}

/// A navigator-side node and a tree built from `xml` with our nodes registered.
fn client_tree(domain: u16, xml: &str) -> (RosLink, Tree) {
    let (rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("bt_client", domain)).expect("client node");
    let ros = RosLink::new(rt, tokio::runtime::Handle::current());
    let cx = NavContext {
        ros: Some(ros.clone()),
        ..NavContext::default()
    };
    let f = behavior_trees::factory(&cx);
    let tree = f.create_tree_from_text(xml, None).unwrap_or_else(|e| panic!("{e}"));
    (ros, tree)
}

fn reach_xml(extra: &str) -> String {
    format!(
        r#"<root BTCPP_format="4"><BehaviorTree ID="T">
             <ReachPose goal="{{goal}}" error_code_id="{{code}}" error_msg="{{msg}}" {extra}/>
           </BehaviorTree></root>"#
    )
}

/// Ticks (the tree must stay RUNNING) until the server sees the next goal; panics on a cancel or after 8 s.
async fn next_goal(
    server: &mut common::FakeServer<ReachPose>,
    tree: &mut Tree,
) -> (interfaces::GoalId, interfaces::omninav_msgs::ReachPoseGoal) {
    for _ in 0..400 {
        assert_eq!(tick_n(tree, 1).await, NodeStatus::Running);
        match server.next(Duration::from_millis(10)).await {
            Some(Seen::Goal(id, g)) => return (id, g),
            Some(other) => panic!("expected a goal, got {other:?}"),
            None => {}
        }
    }
    panic!("no goal reached the server");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn compute_path_succeeds_and_writes_the_path() {
    let path = Path {
        poses: vec![pose(0.0, 0.0), pose(1.0, 0.5), pose(2.0, 1.0)],
        ..Default::default()
    };
    let result = ComputePathToPoseResult {
        path,
        ..Default::default()
    };
    let mut server = fake_server::<ComputePathToPose, _>(70, "planner", "compute_path_to_pose", move |_| {
        Script::Succeed(Duration::from_millis(50), result.clone())
    });
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="T">
        <ComputePathToPose goal="{goal}" path="{path}" planner_id="route" error_code_id="{code}" server_timeout="3000"/>
      </BehaviorTree></root>"#;
    let (_ros, mut tree) = client_tree(70, xml);
    tree.set("goal", PosePort(pose(2.0, 1.0)));
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Success);
    let p: PathPort = tree.get("path").expect("path written");
    assert_eq!(p.0.poses.len(), 3);
    assert_eq!(tree.get::<u16>("code"), Some(0));
    match server.next(Duration::from_secs(1)).await {
        Some(Seen::Goal(_, g)) => {
            assert_eq!(g.planner_id, "route");
            assert!(!g.use_start);
            assert_eq!(g.goal.pose.position.x, 2.0);
        }
        other => panic!("expected the goal, got {other:?}"),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn abort_fails_with_the_servers_error_code() {
    let result = ReachPoseResult {
        error_code: ReachPoseResult::STALLED,
        error_msg: "stalled".into(),
        ..Default::default()
    };
    let _server = fake_server::<ReachPose, _>(71, "controller", "reach_pose", move |_| {
        Script::Abort(Duration::from_millis(50), result.clone())
    });
    let (_ros, mut tree) = client_tree(71, &reach_xml(r#"server_timeout="3000""#));
    tree.set("goal", PosePort(pose(1.0, 0.0)));
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Failure);
    assert_eq!(tree.get::<u16>("code"), Some(ReachPoseResult::STALLED));
    assert_eq!(tree.get::<String>("msg").as_deref(), Some("stalled"));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn halt_cancels_the_goal_on_the_server() {
    let mut server = fake_server::<ReachPose, _>(72, "controller", "reach_pose", |_| {
        Script::Hold(ReachPoseResult::default())
    });
    let (_ros, mut tree) = client_tree(72, &reach_xml(r#"server_timeout="3000""#));
    tree.set("goal", PosePort(pose(1.0, 0.0)));
    let (goal_id, _) = next_goal(&mut server, &mut tree).await;
    assert_eq!(
        tick_n(&mut tree, 3).await,
        NodeStatus::Running,
        "RUNNING while the server works"
    );
    tree.halt();
    match server.next(Duration::from_secs(5)).await {
        Some(Seen::Cancel(ids)) => assert_eq!(ids, vec![goal_id]),
        other => panic!("expected the cancel, got {other:?}"),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn absent_server_fails_with_the_timeout_code() {
    let (_ros, mut tree) = client_tree(73, &reach_xml(r#"server_timeout="300""#));
    tree.set("goal", PosePort(pose(1.0, 0.0)));
    let start = std::time::Instant::now();
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Failure);
    assert!(
        start.elapsed() >= Duration::from_millis(300),
        "not before server_timeout"
    );
    assert_eq!(tree.get::<u16>("code"), Some(REACH_POSE_TIMEOUT));
    assert!(tree.get::<String>("msg").unwrap_or_default().contains("reach_pose"));

    // Same for ComputePathToPose, with Nav2's TIMEOUT code; `server_timeout` from the blackboard.
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="T">
        <ComputePathToPose goal="{goal}" path="{path}" error_code_id="{code}"/>
      </BehaviorTree></root>"#;
    let (_ros2, mut tree) = client_tree(74, xml);
    tree.set("goal", PosePort(pose(1.0, 0.0)));
    tree.set("server_timeout", behavior_trees::Millis::from_ms(200));
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Failure);
    assert_eq!(tree.get::<u16>("code"), Some(ComputePathToPoseResult::TIMEOUT));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_changed_goal_port_resends_the_goal() {
    let mut server = fake_server::<ReachPose, _>(75, "controller", "reach_pose", |_| {
        Script::Hold(ReachPoseResult::default())
    });
    let (_ros, mut tree) = client_tree(75, &reach_xml(r#"server_timeout="3000""#));
    tree.set("goal", PosePort(pose(1.0, 0.0)));
    let (_, first) = next_goal(&mut server, &mut tree).await;
    assert_eq!(first.pose.pose.position.x, 1.0);
    tree.set("goal", PosePort(pose(3.0, -1.0)));
    let (_, second) = next_goal(&mut server, &mut tree).await;
    assert_eq!(second.pose.pose.position.x, 3.0);
    assert_eq!(second.pose.pose.position.y, -1.0);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_dead_server_fails_with_the_timeout_code_and_a_restarted_one_serves_the_next_goal() {
    let feedback = ReachPoseFeedback {
        distance_remaining: 1.5,
        ..Default::default()
    };
    let mut server = common::fake_server_with_feedback::<ReachPose, _>(
        76,
        "controller",
        "reach_pose",
        |_| Script::Hold(ReachPoseResult::default()),
        Some(feedback),
    );
    let (_ros, mut tree) = client_tree(
        76,
        &reach_xml(r#"server_timeout="3000" distance_remaining="{remaining}""#),
    );
    tree.set("goal", PosePort(pose(1.0, 0.0)));
    next_goal(&mut server, &mut tree).await;
    // Feedback reaches the tree only once the client has the acceptance: only then is the goal
    // running on the server (a server dropped before its answer arrives is an unacknowledged
    // goal, a different failure with its own message).
    for _ in 0..800 {
        if tree.get::<f64>("remaining").is_some() {
            break;
        }
        assert_eq!(tick_n(&mut tree, 1).await, NodeStatus::Running);
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    assert_eq!(tree.get::<f64>("remaining"), Some(1.5), "feedback arrived");
    drop(server);
    let start = std::time::Instant::now();
    assert_eq!(
        tick_until_done(&mut tree, Duration::from_secs(30)).await,
        NodeStatus::Failure
    );
    eprintln!("server loss noticed after {:?}", start.elapsed());
    assert_eq!(tree.get::<u16>("code"), Some(REACH_POSE_TIMEOUT));
    assert!(tree.get::<String>("msg").unwrap_or_default().contains("lost"));

    let _server = fake_server::<ReachPose, _>(76, "controller", "reach_pose", |_| {
        Script::Succeed(Duration::from_millis(50), ReachPoseResult::default())
    });
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Success);
    assert_eq!(tree.get::<u16>("code"), Some(0));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn clear_entire_costmap_calls_the_service_and_times_out_without_it() {
    use interfaces::nav2_msgs::{ClearEntireCostmap, ClearEntireCostmapResponse};
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="T">
        <ClearEntireCostmap service_name="obstacle_layer/clear_entirely_obstacle_layer" server_timeout="{t}"/>
      </BehaviorTree></root>"#;
    // absent: FAILURE after server_timeout
    let (_ros, mut tree) = client_tree(77, xml);
    tree.set("t", behavior_trees::Millis::from_ms(400));
    let start = std::time::Instant::now();
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Failure);
    assert!(start.elapsed() >= Duration::from_millis(400));
    assert_eq!(
        tree.get::<i32>("number_recoveries"),
        Some(1),
        "counted as a recovery, as Nav2's"
    );

    // present: the request arrives and the node succeeds
    let (mut srv_rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("obstacle_layer", 77)).unwrap();
    let server = srv_rt
        .service_server::<ClearEntireCostmap>("~/clear_entirely_obstacle_layer")
        .unwrap();
    let (seen_tx, mut seen) = tokio::sync::mpsc::unbounded_channel();
    let task = tokio::spawn(async move {
        use futures::StreamExt;
        let mut requests = std::pin::pin!(server.requests());
        while let Some((id, _)) = requests.next().await {
            let _ = seen_tx.send(());
            server.reply(id, ClearEntireCostmapResponse::default());
        }
    });
    tree.set("t", behavior_trees::Millis::from_ms(3000));
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Success);
    assert!(seen.try_recv().is_ok(), "the server saw the request");
    task.abort();
}
