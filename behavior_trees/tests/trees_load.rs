//! The shipped trees pass bt_runtime's loader check with our nodes registered, and the paper
//! tree's retry structure holds when every server call fails (no ROS link, manual clock).

use std::sync::Arc;
use std::time::Duration;

use behavior_trees::{factory, trees_dir, NavContext, PosePort};
use bt_runtime::{ManualClock, NodeStatus};
use interfaces::geometry_msgs::PoseStamped;

const TREES: &[&str] = &[
    "navigate_paper.xml",
    "navigate_w_global_route.xml",
    "navigate_through_poses_paper.xml",
    "navigate_to_pose_nav2_style.xml",
    "navigate_through_poses_nav2_style.xml",
];

#[test]
fn shipped_trees_pass_the_loader_check() {
    let f = factory(&NavContext::offline());
    for t in TREES {
        let path = trees_dir().join(t);
        if let Err(e) = f.load_file(&path) {
            panic!("{t} does not load:\n{e}");
        }
        f.create_tree_from_file(&path, None)
            .unwrap_or_else(|e| panic!("{t} does not instantiate:\n{e}"));
    }
}

#[test]
fn a_misspelt_node_is_reported_with_file_line_and_column() {
    let f = factory(&NavContext::offline());
    let xml = "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n  <ReachPoze goal=\"{goal}\"/>\n</BehaviorTree>\n</root>\n";
    let err = f.load_str(xml, "bad.xml").expect_err("unknown ID must not load");
    let text = err.to_string();
    assert!(text.starts_with("bad.xml:3:"), "{text}");
    assert!(text.contains("ReachPose"), "closest name suggested: {text}");
}

/// Without servers every ComputePathToPose fails: the task is tried 1 + 3 times, the global
/// recovery runs once and the task again 1 + 3 times, then the tree fails. The global recovery's
/// actions are counted (GlobalRecoveryAction, ClearEntireCostmap of the obstacle layer and, in
/// the route tree, of the route planner's memory); the pauses between retries
/// are the tree's own Sleep, not recovery actions.
#[test]
fn paper_tree_retries_then_fails_when_nothing_answers() {
    for t in &TREES[..2] {
        let cx = NavContext::offline();
        let mut f = factory(&cx);
        let clock = ManualClock::new();
        f.set_clock(Arc::new(clock.clone()));
        let mut tree = f.create_tree_from_file(trees_dir().join(t), None).unwrap();
        tree.set("goal", PosePort(PoseStamped::default()));
        let rec = bt_runtime::TransitionRecorder::new();
        let log = rec.transitions.clone();
        tree.add_observer(Box::new(rec));
        let mut status = NodeStatus::Running;
        for _ in 0..10_000 {
            status = tree.tick_once().unwrap();
            if status != NodeStatus::Running {
                break;
            }
            clock.advance(Duration::from_millis(50));
        }
        assert_eq!(status, NodeStatus::Failure, "{t}");
        let plans = log
            .lock()
            .unwrap()
            .iter()
            .filter(|tr| tr.path.contains("ComputePathToPose") && tr.new == NodeStatus::Failure)
            .count();
        assert_eq!(plans, 8, "{t}: 2 x (1 + 3) planning attempts");
        let recoveries: i32 = tree.get("number_recoveries").unwrap_or(0);
        // The route tree's global recovery also clears the route planner's obstacle memory.
        let clears = if *t == "navigate_w_global_route.xml" { 2 } else { 1 };
        assert_eq!(
            recoveries,
            1 + clears,
            "{t}: GlobalRecoveryAction once, ClearEntireCostmap {clears} time(s)"
        );
    }
}

/// Our Nav2-style tree without servers (no ROS link: every leaf fails at once): the planning
/// failure (UNKNOWN 200, one a planner recovery can help with) runs the contextual clear, which
/// fails too; then every general recovery is tried in turn (RoundRobin), all fail, and the tree
/// fails. Each recovery action counts itself, as in Nav2.
#[test]
fn nav2_style_tree_tries_every_recovery_then_fails_when_nothing_answers() {
    let cx = NavContext::offline();
    let mut f = factory(&cx);
    let clock = ManualClock::new();
    f.set_clock(Arc::new(clock.clone()));
    let mut tree = f
        .create_tree_from_file(trees_dir().join("navigate_to_pose_nav2_style.xml"), None)
        .unwrap();
    tree.set(
        "goal",
        PosePort(PoseStamped::from_xy_yaw("odom", Default::default(), 1.0, 0.0, 0.0)),
    );
    tree.set("number_recoveries", 0i32);
    let rec = bt_runtime::TransitionRecorder::new();
    let log = rec.transitions.clone();
    tree.add_observer(Box::new(rec));
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Failure);
    let failed: Vec<String> = log
        .lock()
        .unwrap()
        .iter()
        .filter(|tr| tr.new == NodeStatus::Failure)
        .map(|tr| tr.path.rsplit('/').next().unwrap_or("").to_string())
        .filter(|n| {
            [
                "ComputePathToPose",
                "ClearObstacles",
                "Spin",
                "Wait",
                "BackUp",
                "FollowPath",
            ]
            .iter()
            .any(|k| n.starts_with(k))
        })
        .collect();
    let names: Vec<&str> = failed.iter().map(|n| n.split("::").next().unwrap_or("")).collect();
    assert_eq!(
        names,
        [
            "ComputePathToPose",
            "ClearObstacles-Planning",
            "ClearObstacles-General",
            "Spin",
            "Wait",
            "BackUp"
        ]
    );
    assert_eq!(
        tree.get::<i32>("number_recoveries"),
        Some(5),
        "the clears, Spin, Wait and BackUp"
    );
}
