//! Nav2's action leaves, selectors, `GoalUpdater` and `IsPathValid` against real ros2-client
//! servers and publishers in the same process over DDS on loopback (each node its own Context,
//! domains 160..171): the Kilted goal each leaf sends from its ports, the result codes it writes,
//! the timeout codes without a server, FollowPath's re-send rules, topic-driven selection.

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

mod common;

use std::time::Duration;

use behavior_trees::{GoalsPort, Millis, NavContext, PathPort, PosePort, RosLink};
use bt_runtime::{NodeStatus, Tree};
use common::{fake_server, tick_n, tick_until_done, Script, Seen};
use interfaces::builtin_interfaces::Time;
use interfaces::geometry_msgs::PoseStamped;
use interfaces::nav2_msgs::*;
use interfaces::nav_msgs::{Goals, Path};
use interfaces::std_msgs::StringMsg;
use interfaces::RosAction;
use params::NoParams;
use ros_node::{qos, NodeConfig, NodeRuntime};

const LIMIT: Duration = Duration::from_secs(8);

fn pose(x: f64, y: f64) -> PoseStamped {
    PoseStamped::from_xy_yaw("map", Time::default(), x, y, 0.0)
}

fn line(n: u32) -> Path {
    Path {
        header: interfaces::std_msgs::Header::new(Time::default(), "map"),
        poses: (0..n).map(|k| pose(f64::from(k), 0.0)).collect(),
    }
}

/// A navigator-side node and a tree from `body` (inside `<BehaviorTree>`) with our nodes.
fn client_tree(domain: u16, body: &str) -> (RosLink, Tree) {
    let (rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("bt_client", domain)).expect("client node");
    let ros = RosLink::new(rt, tokio::runtime::Handle::current());
    let cx = NavContext {
        ros: Some(ros.clone()),
        ..NavContext::default()
    };
    let xml = format!(r#"<root BTCPP_format="4"><BehaviorTree ID="T">{body}</BehaviorTree></root>"#);
    let tree = behavior_trees::factory(&cx)
        .create_tree_from_text(&xml, None)
        .unwrap_or_else(|e| panic!("{e}"));
    (ros, tree)
}

/// Ticks (the tree must stay RUNNING) until `server` sees a goal.
async fn next_goal<A: RosAction>(server: &mut common::FakeServer<A>, tree: &mut Tree) -> A::Goal {
    for _ in 0..400 {
        assert_eq!(tick_n(tree, 1).await, NodeStatus::Running);
        match server.next(Duration::from_millis(10)).await {
            Some(Seen::Goal(_, g)) => return g,
            Some(Seen::Cancel(_)) => panic!("expected a goal, got a cancel"),
            None => {}
        }
    }
    panic!("no goal reached the server");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn follow_path_sends_kilted_goals_resends_new_paths_and_ignores_empty_ones() {
    let mut server = fake_server::<FollowPath, _>(160, "controller_server", "follow_path", |_| {
        Script::Hold(FollowPathResult::default())
    });
    let (_ros, mut tree) = client_tree(
        160,
        r#"<FollowPath path="{path}" controller_id="FollowPath" goal_checker_id="{gc}" progress_checker_id="pc"
                       server_timeout="3000" error_code_id="{code}"/>"#,
    );
    tree.set("path", PathPort(line(3)));
    tree.set("gc", "precise".to_string());
    let g = next_goal(&mut server, &mut tree).await;
    assert_eq!(g.path.poses.len(), 3);
    assert_eq!(
        (
            g.controller_id.as_str(),
            g.goal_checker_id.as_str(),
            g.progress_checker_id.as_str()
        ),
        ("FollowPath", "precise", "pc")
    );
    // A new path: sent again in place.
    tree.set("path", PathPort(line(5)));
    assert_eq!(next_goal(&mut server, &mut tree).await.path.poses.len(), 5);
    // A new goal checker id: sent again with the path being followed.
    tree.set("gc", "loose".to_string());
    let g = next_goal(&mut server, &mut tree).await;
    assert_eq!((g.goal_checker_id.as_str(), g.path.poses.len()), ("loose", 5));
    // An empty path: ignored, the leaf keeps following.
    tree.set("path", PathPort(Path::default()));
    for _ in 0..30 {
        assert_eq!(tick_n(&mut tree, 1).await, NodeStatus::Running);
        if let Some(Seen::Goal(_, g)) = server.next(Duration::from_millis(5)).await {
            panic!("an empty path was sent: {g:?}");
        }
    }
    tree.halt();
    match server.next(Duration::from_secs(5)).await {
        Some(Seen::Cancel(_)) => {}
        other => panic!("expected the cancel, got {other:?}"),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn follow_path_writes_the_controllers_error_code() {
    let result = FollowPathResult {
        error_code: FollowPathResult::FAILED_TO_MAKE_PROGRESS,
        error_msg: "no progress".into(),
        ..Default::default()
    };
    let _server = fake_server::<FollowPath, _>(161, "controller_server", "follow_path", move |_| {
        Script::Abort(Duration::from_millis(30), result.clone())
    });
    let (_ros, mut tree) = client_tree(
        161,
        r#"<FollowPath path="{path}" server_timeout="3000" error_code_id="{code}" error_msg="{msg}"/>"#,
    );
    tree.set("path", PathPort(line(2)));
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Failure);
    assert_eq!(tree.get::<u16>("code"), Some(105));
    assert_eq!(tree.get::<String>("msg").as_deref(), Some("no progress"));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn compute_path_through_poses_sends_the_goals_and_writes_the_path() {
    let mut server =
        fake_server::<ComputePathThroughPoses, _>(162, "planner_server", "compute_path_through_poses", |g| {
            Script::Succeed(
                Duration::from_millis(30),
                ComputePathThroughPosesResult {
                    path: line(u32::try_from(g.goals.goals.len()).unwrap_or(0) * 2),
                    ..Default::default()
                },
            )
        });
    let (_ros, mut tree) = client_tree(
        162,
        r#"<ComputePathThroughPoses goals="{goals}" path="{path}" planner_id="route" server_timeout="3000" error_code_id="{code}"/>"#,
    );
    tree.set("goals", GoalsPort(vec![pose(1.0, 0.0), pose(2.0, 1.0)]));
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Success);
    assert_eq!(tree.get::<PathPort>("path").unwrap().0.poses.len(), 4);
    assert_eq!(tree.get::<u16>("code"), Some(0));
    match server.next(Duration::from_secs(1)).await {
        Some(Seen::Goal(_, g)) => {
            assert_eq!(g.goals.goals.len(), 2);
            assert_eq!(g.goals.header.frame_id, "map", "the first pose's header");
            assert_eq!(g.planner_id, "route");
            assert!(!g.use_start, "no start given");
        }
        other => panic!("expected the goal, got {other:?}"),
    }
}

/// Spin, BackUp, DriveOnHeading and Wait in a row against one behavior server node: the goals
/// carry Nav2's defaults and the ports, each succeeds, three of them count as recoveries.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn behavior_leaves_send_nav2s_goals_and_count_recoveries() {
    let ok = Duration::from_millis(20);
    let mut spin = fake_server::<Spin, _>(163, "behavior_spin", "spin", move |_| {
        Script::Succeed(ok, SpinResult::default())
    });
    let mut backup = fake_server::<BackUp, _>(163, "behavior_backup", "backup", move |_| {
        Script::Succeed(ok, BackUpResult::default())
    });
    let mut drive = fake_server::<DriveOnHeading, _>(163, "behavior_drive", "drive_on_heading", move |_| {
        Script::Succeed(ok, DriveOnHeadingResult::default())
    });
    let mut wait = fake_server::<Wait, _>(163, "behavior_wait", "wait", move |_| {
        Script::Succeed(ok, WaitResult::default())
    });
    let (_ros, mut tree) = client_tree(
        163,
        r#"<Sequence>
             <Spin server_timeout="3000" error_code_id="{spin_code}"/>
             <BackUp backup_dist="0.30" backup_speed="0.15" server_timeout="3000" error_code_id="{backup_code}"/>
             <DriveOnHeading dist_to_travel="0.5" speed="0.2" time_allowance="4" disable_collision_checks="true" server_timeout="3000"/>
             <Wait wait_duration="-5.0" server_timeout="3000" error_code_id="{wait_code}"/>
           </Sequence>"#,
    );
    tree.set("number_recoveries", 0i32);
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Success);
    assert_eq!(tree.get::<i32>("number_recoveries"), Some(3), "Spin, BackUp, Wait");
    for k in ["spin_code", "backup_code", "wait_code"] {
        assert_eq!(tree.get::<u16>(k), Some(0), "{k}");
    }
    let second = Duration::from_secs(1);
    match spin.next(second).await {
        Some(Seen::Goal(_, g)) => {
            assert!((g.target_yaw - 1.57).abs() < 1e-6);
            assert_eq!((g.time_allowance.sec, g.disable_collision_checks), (10, false));
        }
        other => panic!("spin: {other:?}"),
    }
    match backup.next(second).await {
        Some(Seen::Goal(_, g)) => {
            assert_eq!((g.target.x, g.target.y, g.target.z), (0.30, 0.0, 0.0));
            assert!((g.speed - 0.15).abs() < 1e-6);
            assert_eq!(g.time_allowance.sec, 10);
        }
        other => panic!("backup: {other:?}"),
    }
    match drive.next(second).await {
        Some(Seen::Goal(_, g)) => {
            assert_eq!(g.target.x, 0.5);
            assert!((g.speed - 0.2).abs() < 1e-6);
            assert_eq!((g.time_allowance.sec, g.disable_collision_checks), (4, true));
        }
        other => panic!("drive_on_heading: {other:?}"),
    }
    match wait.next(second).await {
        Some(Seen::Goal(_, g)) => assert_eq!((g.time.sec, g.time.nanosec), (5, 0), "|-5| s"),
        other => panic!("wait: {other:?}"),
    }
}

/// Without servers every leaf fails after `server_timeout` with its own Nav2 timeout code.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn absent_servers_fail_each_leaf_with_its_timeout_code() {
    let leaves = [
        (
            "FollowPath",
            r#"path="0;0;0|1;0;0""#,
            FollowPathResult::CONTROLLER_TIMED_OUT,
        ),
        (
            "ComputePathThroughPoses",
            r#"goals="1;0;0""#,
            ComputePathThroughPosesResult::TIMEOUT,
        ),
        ("Spin", "", SpinResult::TIMEOUT),
        ("BackUp", "", BackUpResult::TIMEOUT),
        ("DriveOnHeading", "", DriveOnHeadingResult::TIMEOUT),
        ("Wait", "", WaitResult::TIMEOUT),
        ("NavigateToPose", r#"goal="1;0;0""#, NavigateToPoseResult::TIMEOUT),
        (
            "NavigateThroughPoses",
            r#"goals="1;0;0""#,
            NavigateThroughPosesResult::TIMEOUT,
        ),
    ];
    let body: String = leaves
        .iter()
        .map(|(id, ports, _)| {
            format!(
                r#"<ForceSuccess><{id} {ports} server_timeout="300" error_code_id="{{{id}_code}}"/></ForceSuccess>"#
            )
        })
        .collect();
    let (_ros, mut tree) = client_tree(164, &format!(r#"<ParallelAll max_failures="-1">{body}</ParallelAll>"#));
    let start = std::time::Instant::now();
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Success);
    assert!(
        start.elapsed() >= Duration::from_millis(300),
        "not before server_timeout"
    );
    for (id, _, code) in leaves {
        assert_eq!(tree.get::<u16>(&format!("{id}_code")), Some(code), "{id}");
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn navigate_leaves_send_goal_goals_and_behavior_tree() {
    let mut to_pose = fake_server::<NavigateToPose, _>(165, "other_navigator", "navigate_to_pose", |_| {
        Script::Succeed(Duration::from_millis(20), NavigateToPoseResult::default())
    });
    let abort = NavigateThroughPosesResult {
        error_code: NavigateThroughPosesResult::TF_ERROR,
        ..Default::default()
    };
    let mut through =
        fake_server::<NavigateThroughPoses, _>(165, "other_navigator2", "navigate_through_poses", move |_| {
            Script::Abort(Duration::from_millis(20), abort.clone())
        });
    let (_ros, mut tree) = client_tree(
        165,
        r#"<Sequence>
             <NavigateToPose goal="{goal}" behavior_tree="tree_a" server_timeout="3000"/>
             <NavigateThroughPoses goals="{goals}" server_timeout="3000" error_code_id="{code}"/>
           </Sequence>"#,
    );
    tree.set("goal", PosePort(pose(4.0, 2.0)));
    tree.set("goals", GoalsPort(vec![pose(1.0, 0.0), pose(2.0, 0.0), pose(3.0, 0.0)]));
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Failure);
    assert_eq!(tree.get::<u16>("code"), Some(NavigateThroughPosesResult::TF_ERROR));
    match to_pose.next(Duration::from_secs(1)).await {
        Some(Seen::Goal(_, g)) => {
            assert_eq!((g.pose.pose.position.x, g.behavior_tree.as_str()), (4.0, "tree_a"));
        }
        other => panic!("navigate_to_pose: {other:?}"),
    }
    match through.next(Duration::from_secs(1)).await {
        Some(Seen::Goal(_, g)) => {
            assert_eq!(g.poses.goals.len(), 3);
            assert_eq!(g.behavior_tree, "");
        }
        other => panic!("navigate_through_poses: {other:?}"),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn selectors_switch_to_the_name_received_on_their_topic() {
    let (_ros, mut tree) = client_tree(
        166,
        r#"<Sequence>
             <PlannerSelector default_planner="GridBased" selected_planner="{planner}" topic_name="planner_selector"/>
             <ControllerSelector default_controller="FollowPath" selected_controller="{controller}"/>
           </Sequence>"#,
    );
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Success);
    assert_eq!(tree.get::<String>("planner").as_deref(), Some("GridBased"));
    let (mut pub_rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("selector_gui", 166)).unwrap();
    let planner_pub = pub_rt
        .publisher::<StringMsg>("/planner_selector", qos::latched())
        .unwrap();
    let controller_pub = pub_rt
        .publisher::<StringMsg>("/controller_selector", qos::latched())
        .unwrap();
    for (p, name) in [(&planner_pub, "route"), (&controller_pub, "Precise")] {
        p.async_publish(StringMsg { data: name.into() }).await.unwrap();
    }
    // Transient local: delivered once matched, whenever that happens.
    for _ in 0..500 {
        assert_eq!(tick_n(&mut tree, 1).await, NodeStatus::Success);
        if tree.get::<String>("planner").as_deref() == Some("route")
            && tree.get::<String>("controller").as_deref() == Some("Precise")
        {
            return;
        }
    }
    panic!(
        "selection not received: planner {:?}, controller {:?}",
        tree.get::<String>("planner"),
        tree.get::<String>("controller")
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn goal_updater_writes_a_newer_goal_from_its_topic() {
    let (_ros, mut tree) = client_tree(
        167,
        r#"<KeepRunningUntilFailure>
             <GoalUpdater input_goal="{goal}" output_goal="{updated}" input_goals="{goals}" output_goals="{updated_goals}">
               <AlwaysSuccess/>
             </GoalUpdater>
           </KeepRunningUntilFailure>"#,
    );
    let stamped = |sec: i32, x: f64| PoseStamped::from_xy_yaw("map", Time { sec, nanosec: 0 }, x, 0.0, 0.0);
    tree.set("goal", PosePort(stamped(10, 1.0)));
    tree.set("goals", GoalsPort(vec![stamped(10, 1.0)]));
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Running);
    assert_eq!(tree.get::<PosePort>("updated").unwrap().0.pose.position.x, 1.0);

    let (mut pub_rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("tracker", 167)).unwrap();
    let goal_pub = pub_rt
        .publisher::<PoseStamped>("/goal_update", qos::reliable(10))
        .unwrap();
    let goals_pub = pub_rt.publisher::<Goals>("/goals_update", qos::reliable(10)).unwrap();
    pub_rt
        .wait_for_subscriber(&goal_pub, Duration::from_secs(5))
        .await
        .unwrap();
    pub_rt
        .wait_for_subscriber(&goals_pub, Duration::from_secs(5))
        .await
        .unwrap();
    // Older than the current goal: ignored. Then newer: written.
    goal_pub.async_publish(stamped(5, 2.0)).await.unwrap();
    for _ in 0..20 {
        tick_n(&mut tree, 1).await;
    }
    assert_eq!(
        tree.get::<PosePort>("updated").unwrap().0.pose.position.x,
        1.0,
        "older: ignored"
    );
    goal_pub.async_publish(stamped(11, 3.0)).await.unwrap();
    let newer = Goals {
        header: interfaces::std_msgs::Header::new(Time { sec: 12, nanosec: 0 }, "map"),
        goals: vec![stamped(12, 7.0), stamped(12, 8.0)],
    };
    goals_pub.async_publish(newer).await.unwrap();
    for _ in 0..300 {
        tick_n(&mut tree, 1).await;
        let g = tree.get::<PosePort>("updated").unwrap().0.pose.position.x;
        let gs = tree.get::<GoalsPort>("updated_goals").unwrap().0.len();
        if g == 3.0 && gs == 2 {
            // A newer input goal takes over again.
            tree.set("goal", PosePort(stamped(20, 9.0)));
            tick_n(&mut tree, 1).await;
            assert_eq!(tree.get::<PosePort>("updated").unwrap().0.pose.position.x, 9.0);
            return;
        }
    }
    panic!("the newer goal never came through");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn is_path_valid_asks_the_service_and_fails_without_it() {
    let body =
        r#"<IsPathValid path="{path}" max_cost="200" consider_unknown_as_obstacle="true" server_timeout="{t}"/>"#;
    let (_ros, mut tree) = client_tree(168, body);
    tree.set("path", PathPort(line(4)));
    tree.set("t", Millis::from_ms(300));
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Running, "never blocks the tick");
    let start = std::time::Instant::now();
    assert_eq!(
        tick_until_done(&mut tree, LIMIT).await,
        NodeStatus::Failure,
        "no server"
    );
    assert!(start.elapsed() >= Duration::from_millis(250));

    let (mut srv_rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("planner_server", 168)).unwrap();
    let server = srv_rt.service_server::<IsPathValid>("/is_path_valid").unwrap();
    let (seen_tx, mut seen) = tokio::sync::mpsc::unbounded_channel();
    let task = tokio::spawn(async move {
        use futures::StreamExt;
        let mut requests = std::pin::pin!(server.requests());
        while let Some((id, req)) = requests.next().await {
            // Valid while the path has at most 4 poses.
            let resp = IsPathValidResponse {
                is_valid: req.path.poses.len() <= 4,
                invalid_pose_indices: Vec::new(),
            };
            let _ = seen_tx.send((req.max_cost, req.consider_unknown_as_obstacle));
            server.reply(id, resp);
        }
    });
    let probe = srv_rt.service_client::<IsPathValid>("/is_path_valid").unwrap();
    srv_rt
        .wait_for_service(probe.raw(), Duration::from_secs(5))
        .await
        .expect("the server matched");
    tree.set("t", Millis::from_ms(3000));
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Success);
    assert_eq!(seen.try_recv().ok(), Some((200, true)), "the request carries the ports");
    tree.set("path", PathPort(line(6)));
    assert_eq!(
        tick_until_done(&mut tree, LIMIT).await,
        NodeStatus::Failure,
        "invalid path"
    );
    task.abort();

    let (_ros2, mut bad) = client_tree(168, r#"<IsPathValid path="{path}" max_cost="300"/>"#);
    bad.set("path", PathPort(line(2)));
    let e = bad.tick_once().unwrap_err().to_string();
    assert!(e.contains("max_cost"), "{e}");
}

/// How many goals `server` received so far.
fn goals_seen<A: RosAction>(server: &mut common::FakeServer<A>) -> usize {
    let mut n = 0;
    while let Ok(ev) = server.seen.try_recv() {
        if matches!(ev, Seen::Goal(..)) {
            n += 1;
        }
    }
    n
}

/// The obstacle layer's clear service on `domain`, answering every request.
fn clear_service(domain: u16) -> (NodeRuntime, tokio::task::JoinHandle<()>) {
    let (mut rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("obstacle_layer", domain)).unwrap();
    let server = rt
        .service_server::<ClearEntireCostmap>("~/clear_entirely_obstacle_layer")
        .unwrap();
    let task = tokio::spawn(async move {
        use futures::StreamExt;
        let mut requests = std::pin::pin!(server.requests());
        while let Some((id, _)) = requests.next().await {
            server.reply(id, ClearEntireCostmapResponse::default());
        }
    });
    (rt, task)
}

fn nav2_style_tree(domain: u16) -> (RosLink, Tree) {
    let (rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("bt_navigator", domain)).unwrap();
    let ros = RosLink::new(rt, tokio::runtime::Handle::current());
    let cx = NavContext {
        ros: Some(ros.clone()),
        ..NavContext::default()
    };
    let mut tree = behavior_trees::factory(&cx)
        .create_tree_from_file(
            behavior_trees::trees_dir().join("navigate_to_pose_nav2_style.xml"),
            None,
        )
        .unwrap_or_else(|e| panic!("{e}"));
    tree.set("goal", PosePort(pose(3.0, 0.0)));
    tree.set("number_recoveries", 0i32);
    tree.set("server_timeout", Millis::from_ms(3000));
    (ros, tree)
}

/// Our Nav2-style tree against servers: a planner that never finds a path makes every round
/// plan, clear, replan, then run the next general recovery; after 1 + 6 rounds it fails.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn nav2_style_tree_recovers_in_rounds_while_planning_fails() {
    let no_path = ComputePathToPoseResult {
        error_code: ComputePathToPoseResult::NO_VALID_PATH,
        ..Default::default()
    };
    let ok = Duration::from_millis(10);
    let _planner = fake_server::<ComputePathToPose, _>(170, "planner_server", "compute_path_to_pose", move |_| {
        Script::Abort(ok, no_path.clone())
    });
    let _clear = clear_service(170);
    let mut spin = fake_server::<Spin, _>(170, "behavior_spin", "spin", move |_| {
        Script::Succeed(ok, SpinResult::default())
    });
    let mut wait = fake_server::<Wait, _>(170, "behavior_wait", "wait", move |_| {
        Script::Succeed(ok, WaitResult::default())
    });
    let mut backup = fake_server::<BackUp, _>(170, "behavior_backup", "backup", move |_| {
        Script::Succeed(ok, BackUpResult::default())
    });
    let (_ros, mut tree) = nav2_style_tree(170);
    assert_eq!(
        tick_until_done(&mut tree, Duration::from_secs(40)).await,
        NodeStatus::Failure
    );
    assert_eq!(
        tree.get::<u16>("compute_path_error_code"),
        Some(ComputePathToPoseResult::NO_VALID_PATH)
    );
    // Six general recoveries in turn: clear, spin, wait, backup, clear, spin.
    assert_eq!(
        (goals_seen(&mut spin), goals_seen(&mut wait), goals_seen(&mut backup)),
        (2, 1, 1)
    );
    // 7 contextual clears + 2 general clears + spin, spin, wait, backup.
    assert_eq!(tree.get::<i32>("number_recoveries"), Some(13));
}

/// And with a planner and a controller that succeed: the path is planned, followed, SUCCESS.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn nav2_style_tree_plans_and_follows_the_path() {
    let _planner = fake_server::<ComputePathToPose, _>(171, "planner_server", "compute_path_to_pose", |_| {
        Script::Succeed(
            Duration::from_millis(10),
            ComputePathToPoseResult {
                path: line(4),
                ..Default::default()
            },
        )
    });
    let mut controller = fake_server::<FollowPath, _>(171, "controller_server", "follow_path", |_| {
        Script::Succeed(Duration::from_millis(200), FollowPathResult::default())
    });
    let (_ros, mut tree) = nav2_style_tree(171);
    assert_eq!(tick_until_done(&mut tree, LIMIT).await, NodeStatus::Success);
    assert_eq!(tree.get::<i32>("number_recoveries"), Some(0));
    match controller.seen.try_recv() {
        Ok(Seen::Goal(_, g)) => assert_eq!(g.path.poses.len(), 4, "the planned path"),
        other => panic!("expected a FollowPath goal, got {other:?}"),
    }
}
