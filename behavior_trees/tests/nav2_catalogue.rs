//! Conformance of Nav2's node catalogue without DDS: every node ticked with controlled inputs (a
//! manual clock, robot poses and velocities written into the navigator's state, a planar TF
//! tree) against Nav2's documented behaviour, and every node's ports against Nav2 Kilted's.

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

use std::collections::{BTreeMap, BTreeSet};
use std::sync::{Arc, Mutex};

use behavior_trees::frames::{TransformError, TransformSource};
use behavior_trees::{
    factory, GoalsPort, IntListPort, NavContext, PathPort, PosePort, TreeNodeParams, WaypointStatusesPort,
};
use bt_runtime::{ManualClock, NodeStatus, Tree};
use interfaces::builtin_interfaces::Time;
use interfaces::geometry_msgs::{PoseStamped, Transform, TransformStamped, Twist, Vector3};
use interfaces::nav2_msgs::WaypointStatus;
use interfaces::nav_msgs::Path;
use interfaces::{quaternion_to_yaw, yaw_to_quaternion};

fn pose(frame: &str, x: f64, y: f64, yaw: f64) -> PoseStamped {
    PoseStamped::from_xy_yaw(frame, Time::default(), x, y, yaw)
}

fn path(points: &[(f64, f64)]) -> Path {
    Path {
        poses: points.iter().map(|&(x, y)| pose("odom", x, y, 0.0)).collect(),
        ..Default::default()
    }
}

/// A tree from `body` (the inside of `<BehaviorTree>`) on a manual clock, with `cx`'s state.
fn tree(cx: &NavContext, body: &str) -> (Tree, ManualClock) {
    let mut f = factory(cx);
    let clock = ManualClock::new();
    f.set_clock(Arc::new(clock.clone()));
    let xml = format!(r#"<root BTCPP_format="4"><BehaviorTree ID="T">{body}</BehaviorTree></root>"#);
    let t = f.create_tree_from_text(&xml, None).unwrap_or_else(|e| panic!("{e}"));
    (t, clock)
}

fn set_robot(cx: &NavContext, x: f64, y: f64) {
    cx.state.set_robot_pose(pose("odom", x, y, 0.0));
}

/// `n := n + 1` wrapped in a node body: counts how often the decorator ticked its child.
const COUNT: &str = r#"<Script code="n := n + 1"/>"#;

/// `condition` under an Inverter beside a long-running sibling in a ReactiveSequence (both
/// reset it to IDLE on every tick): the tree FAILs exactly on the ticks it fires.
fn fires_beside_running(condition: &str) -> String {
    format!(r#"<ReactiveSequence><Inverter>{condition}</Inverter><Sleep msec="1000000"/></ReactiveSequence>"#)
}

fn count(t: &Tree) -> i64 {
    t.get::<i64>("n").unwrap_or(0)
}

/// A decorator kept active beside a long-running sibling, as Nav2's PipelineSequence does.
fn in_pipeline(decorator_open: &str, decorator_close: &str) -> String {
    format!(r#"<PipelineSequence>{decorator_open}{COUNT}{decorator_close}<Sleep msec="1000000"/></PipelineSequence>"#)
}

#[test]
fn rate_controller_ticks_the_child_at_most_hz() {
    let cx = NavContext::offline();
    let (mut t, clock) = tree(&cx, &in_pipeline(r#"<RateController hz="2.0">"#, "</RateController>"));
    t.set("n", 0i64);
    // 2 s at 100 ms: the child runs at 0, 0.5, 1.0, 1.5 and 2.0 s.
    for _ in 0..=20 {
        assert_eq!(t.tick_once().unwrap(), NodeStatus::Running);
        clock.advance_ms(100);
    }
    assert_eq!(count(&t), 5);
}

#[test]
fn distance_controller_ticks_after_the_robot_moved_distance() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(
        &cx,
        &in_pipeline(r#"<DistanceController distance="1.0">"#, "</DistanceController>"),
    );
    t.set("n", 0i64);
    let mut ticked_at = Vec::new();
    for k in 0..=10 {
        let x = 0.3 * f64::from(k);
        set_robot(&cx, x, 0.0);
        let before = count(&t);
        assert_eq!(t.tick_once().unwrap(), NodeStatus::Running);
        if count(&t) > before {
            ticked_at.push((x * 10.0).round() / 10.0);
        }
    }
    // From 0: 1.2 is the first pose >= 1.0 m away; then 2.4 (>= 1.0 from 1.2).
    assert_eq!(ticked_at, vec![0.0, 1.2, 2.4]);
}

#[test]
fn distance_controller_fails_without_a_robot_pose() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(
        &cx,
        &in_pipeline(r#"<DistanceController distance="1.0">"#, "</DistanceController>"),
    );
    t.set("n", 0i64);
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure);
    assert_eq!(count(&t), 0);
}

fn record_speed(cx: &NavContext, t_s: f64, v: f64) {
    let twist = Twist {
        linear: Vector3 { x: v, y: 0.0, z: 0.0 },
        ..Default::default()
    };
    cx.state.record_velocity(Time::from_secs_f64(t_s), &twist);
}

/// Seconds (on the manual clock) at which SpeedController ticks its child over `secs` s at 100 ms.
fn speed_ticks(cx: &NavContext, speed: f64, secs: u32) -> Vec<f64> {
    let body = in_pipeline(
        r#"<SpeedController min_rate="0.1" max_rate="1.0" min_speed="0.0" max_speed="0.5">"#,
        "</SpeedController>",
    );
    let (mut t, clock) = tree(cx, &body);
    t.set("n", 0i64);
    let mut at = Vec::new();
    for k in 0..=(secs * 10) {
        let now = f64::from(k) / 10.0;
        record_speed(cx, now, speed);
        let before = count(&t);
        t.tick_once().unwrap();
        if count(&t) > before {
            at.push(now);
        }
        clock.advance_ms(100);
    }
    at
}

#[test]
fn speed_controller_scales_the_rate_with_the_smoothed_speed() {
    // Standing: the first period is 1 / max_rate, then 1 / min_rate = 10 s.
    let standing = speed_ticks(&NavContext::offline(), 0.0, 12);
    assert_eq!(standing, vec![0.0, 1.0, 11.0]);
    // At max_speed: max_rate, every second.
    let fast = speed_ticks(&NavContext::offline(), 0.5, 4);
    assert_eq!(fast, vec![0.0, 1.0, 2.0, 3.0, 4.0]);
    // Half speed: 0.55 Hz, a period of 1/0.55 = 1.82 s after the first second.
    let half = speed_ticks(&NavContext::offline(), 0.25, 5);
    assert_eq!(half, vec![0.0, 1.0, 2.9, 4.8]);
}

#[test]
fn speed_controller_ticks_at_once_when_the_goal_changes() {
    let cx = NavContext::offline();
    let body = in_pipeline(
        r#"<SpeedController min_rate="0.1" max_rate="1.0" min_speed="0.0" max_speed="0.5">"#,
        "</SpeedController>",
    );
    let (mut t, clock) = tree(&cx, &body);
    t.set("n", 0i64);
    t.set("goal", PosePort(pose("odom", 1.0, 0.0, 0.0)));
    t.tick_once().unwrap();
    clock.advance_ms(300);
    t.tick_once().unwrap();
    assert_eq!(count(&t), 1, "within the first period");
    t.set("goal", PosePort(pose("odom", 2.0, 0.0, 0.0)));
    t.tick_once().unwrap();
    assert_eq!(count(&t), 2, "a new goal restarts the period and ticks the child");
}

#[test]
fn speed_controller_rejects_bad_limits() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(
        &cx,
        &format!(r#"<SpeedController min_rate="0.0">{COUNT}</SpeedController>"#),
    );
    let e = t.tick_once().unwrap_err().to_string();
    assert!(e.contains("rate <= 0.0"), "{e}");
}

#[test]
fn goal_updater_without_updates_passes_the_input_through() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(
        &cx,
        r#"<GoalUpdater input_goal="{goal}" output_goal="{updated_goal}" input_goals="{goals}" output_goals="{updated_goals}">
             <AlwaysSuccess/>
           </GoalUpdater>"#,
    );
    let g = PosePort(pose("odom", 3.0, 1.0, 0.5));
    t.set("goal", g.clone());
    t.set("goals", GoalsPort(vec![g.0.clone()]));
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success, "the child's status");
    assert_eq!(t.get::<PosePort>("updated_goal"), Some(g.clone()));
    assert_eq!(t.get::<GoalsPort>("updated_goals"), Some(GoalsPort(vec![g.0])));
}

#[test]
fn path_longer_on_approach_ticks_the_child_only_for_a_much_longer_replan_near_the_goal() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(
        &cx,
        &format!(
            r#"<PathLongerOnApproach path="{{path}}" prox_len="3.0" length_factor="2.0">{COUNT}</PathLongerOnApproach>"#
        ),
    );
    t.set("n", 0i64);
    let near = path(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)]); // 2 m to (2, 0)
    t.set("path", PathPort(near.clone()));
    assert_eq!(
        t.tick_once().unwrap(),
        NodeStatus::Success,
        "first path: only remembered"
    );
    t.set(
        "path",
        PathPort(path(&[(0.0, 0.0), (0.0, 2.0), (2.0, 2.0), (2.0, 0.0)])),
    ); // 6 m
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success, "the child's status");
    assert_eq!(count(&t), 1, "a replan 3x longer within 3 m of the goal");
    // A path to another end point only re-arms, even if long.
    t.set("path", PathPort(path(&[(0.0, 0.0), (0.0, 9.0), (5.0, 5.0)])));
    t.tick_once().unwrap();
    t.set("path", PathPort(near.clone()));
    t.tick_once().unwrap();
    // A slightly longer replan (3 m, < 2x) does not tick it.
    t.set(
        "path",
        PathPort(path(&[(0.0, 0.0), (0.5, 0.5), (1.5, 0.5), (2.0, 0.0)])),
    );
    t.tick_once().unwrap();
    assert_eq!(count(&t), 1);
    // Far from the goal (the old path 4 m > prox_len), even 2x longer is fine.
    t.set("path", PathPort(path(&[(0.0, 0.0), (4.0, 0.0)])));
    t.tick_once().unwrap();
    t.set(
        "path",
        PathPort(path(&[(0.0, 0.0), (0.0, 5.0), (4.0, 5.0), (4.0, 0.0)])),
    );
    t.tick_once().unwrap();
    assert_eq!(count(&t), 1);
}

#[test]
fn goal_reached_uses_the_navigators_tolerance() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(&cx, r#"<GoalReached goal="{goal}"/>"#);
    t.set("goal", PosePort(pose("odom", 1.0, 1.0, 0.0)));
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure, "no robot pose yet");
    set_robot(&cx, 1.2, 1.0);
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success, "0.2 m <= 0.25 m");
    set_robot(&cx, 1.3, 1.0);
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure, "0.3 m > 0.25 m");
    let p = TreeNodeParams {
        goal_reached_tol_m: 0.5,
        ..Default::default()
    };
    cx.state.set_tree_node_params(p).unwrap();
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success, "0.3 m <= 0.5 m");
    // A goal in a frame the robot pose is not known in (no TF source): not reached.
    t.set("goal", PosePort(pose("map", 1.3, 1.0, 0.0)));
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure);
    let bad = TreeNodeParams {
        goal_reached_tol_m: f64::NAN,
        ..Default::default()
    };
    let e = cx.state.set_tree_node_params(bad).unwrap_err();
    assert_eq!(e.key, "goal_reached_tol");
    assert_eq!(cx.state.tree_node_params().goal_reached_tol_m, 0.5, "old value kept");
}

#[test]
fn global_updated_goal_fires_first_and_on_every_change() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(&cx, r#"<GlobalUpdatedGoal/>"#);
    t.set("goal", PosePort(pose("odom", 1.0, 0.0, 0.0)));
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success, "first tick");
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure);
    t.set("goal", PosePort(pose("odom", 2.0, 0.0, 0.0)));
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success);
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure);
    t.set("goals", GoalsPort(vec![pose("odom", 3.0, 0.0, 0.0)]));
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success, "goals count too");
}

#[test]
fn is_stuck_detects_a_deceleration_beyond_the_brake_limit() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(&cx, r#"<IsStuck/>"#);
    record_speed(&cx, 0.0, 0.5);
    record_speed(&cx, 0.1, 0.5);
    assert_eq!(
        t.tick_once().unwrap(),
        NodeStatus::Failure,
        "two samples: nothing computed"
    );
    record_speed(&cx, 0.2, 0.2); // -3 m/s²
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure);
    record_speed(&cx, 0.25, -0.4); // -12 m/s²
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success);
    record_speed(&cx, 0.35, -0.4);
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure, "steady again");
}

/// A planar pose `(x, y, yaw)`.
type Xyyaw = (f64, f64, f64);

/// A real (planar) TF tree: each child frame's parent and its pose there, looked up through the
/// common root.
#[derive(Default)]
struct PlanarTf {
    links: Mutex<BTreeMap<String, (String, Xyyaw)>>,
}

impl PlanarTf {
    fn set(&self, parent: &str, child: &str, x: f64, y: f64, yaw: f64) {
        self.links
            .lock()
            .unwrap()
            .insert(child.into(), (parent.into(), (x, y, yaw)));
    }
    fn remove(&self, child: &str) {
        self.links.lock().unwrap().remove(child);
    }
    /// The chain from `frame` to its root: (frame, pose of frame in the root).
    fn to_root(&self, frame: &str) -> (String, Xyyaw) {
        let links = self.links.lock().unwrap();
        let mut f = frame.to_string();
        let mut acc = (0.0, 0.0, 0.0);
        while let Some((parent, (x, y, yaw))) = links.get(&f) {
            // pose_in_parent = link ∘ acc
            let (ax, ay, ayaw) = acc;
            acc = (
                x + yaw.cos() * ax - yaw.sin() * ay,
                y + yaw.sin() * ax + yaw.cos() * ay,
                yaw + ayaw,
            );
            f = parent.clone();
        }
        (f, acc)
    }
}

impl TransformSource for PlanarTf {
    fn lookup_latest(&self, target: &str, source: &str) -> Result<TransformStamped, TransformError> {
        let (rt, (tx, ty, tyaw)) = self.to_root(target);
        let (rs, (sx, sy, syaw)) = self.to_root(source);
        if rt != rs {
            return Err(TransformError {
                target_frame: target.into(),
                source_frame: source.into(),
                reason: "frames are not connected".into(),
            });
        }
        // source in target = inverse(target in root) ∘ (source in root)
        let (dx, dy) = (sx - tx, sy - ty);
        let (c, s) = (tyaw.cos(), tyaw.sin());
        let mut t = TransformStamped::default();
        t.header.frame_id = target.into();
        t.child_frame_id = source.into();
        t.transform = Transform {
            translation: Vector3 {
                x: c * dx + s * dy,
                y: -s * dx + c * dy,
                z: 0.0,
            },
            rotation: yaw_to_quaternion(syaw - tyaw),
        };
        Ok(t)
    }
}

#[test]
fn transform_available_latches_the_first_success() {
    let cx = NavContext::offline();
    let tf = Arc::new(PlanarTf::default());
    let (mut t, _) = tree(&cx, r#"<TransformAvailable child="base_link" parent="map"/>"#);
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure, "no TF source installed");
    cx.state.set_transform_source(tf.clone());
    tf.set("odom", "base_link", 1.0, 0.0, 0.0);
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure, "map not connected yet");
    tf.set("map", "odom", 5.0, 0.0, 0.0);
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success);
    tf.remove("odom");
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success, "latched, as Nav2's");
    let (mut bad, _) = tree(&cx, r#"<TransformAvailable child="base_link"/>"#);
    let e = bad.tick_once().unwrap_err().to_string();
    assert!(e.contains("parent frame"), "{e}");
}

#[test]
fn robot_poses_come_from_the_tf_source_when_installed() {
    let cx = NavContext::offline();
    let tf = Arc::new(PlanarTf::default());
    tf.set("map", "odom", 10.0, 0.0, std::f64::consts::FRAC_PI_2);
    tf.set("odom", "base_link", 1.0, 0.0, 0.0);
    cx.state.set_transform_source(tf.clone());
    let p = cx.state.robot_pose_in("map", "base_link").unwrap();
    assert!(
        (p.pose.position.x - 10.0).abs() < 1e-9 && (p.pose.position.y - 1.0).abs() < 1e-9,
        "{p:?}"
    );
    assert!((quaternion_to_yaw(&p.pose.orientation) - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
    // GoalReached in the map frame: the robot is at (10, 1) there.
    let (mut t, _) = tree(&cx, r#"<GoalReached goal="{goal}"/>"#);
    t.set("goal", PosePort(pose("map", 10.1, 1.0, 0.0)));
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success);
    t.set("goal", PosePort(pose("odom", 10.1, 1.0, 0.0)));
    assert_eq!(
        t.tick_once().unwrap(),
        NodeStatus::Failure,
        "in odom the robot is at (1, 0)"
    );
    assert!(cx.state.robot_pose_in("elsewhere", "base_link").is_err());
}

#[test]
fn time_expired_fires_every_period_even_under_an_inverter() {
    let cx = NavContext::offline();
    let (mut t, clock) = tree(&cx, &fires_beside_running(r#"<TimeExpired seconds="1.0"/>"#));
    let mut fired = Vec::new();
    for k in 0..=25 {
        if t.tick_once().unwrap() == NodeStatus::Failure {
            fired.push(k);
        }
        clock.advance_ms(100);
    }
    // Started at tick 0; expires at 1.0 s (tick 10) and 2.0 s (tick 20).
    assert_eq!(fired, vec![10, 20]);
}

#[test]
fn distance_traveled_fires_each_distance() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(&cx, &fires_beside_running(r#"<DistanceTraveled distance="1.0"/>"#));
    let mut fired = Vec::new();
    for k in 0..=10 {
        let x = 0.3 * f64::from(k);
        set_robot(&cx, x, 0.0);
        if t.tick_once().unwrap() == NodeStatus::Failure {
            fired.push((x * 10.0).round() / 10.0);
        }
    }
    assert_eq!(fired, vec![1.2, 2.4]);
}

#[test]
fn truncate_path_drops_the_poses_within_distance_of_the_end() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(
        &cx,
        r#"<TruncatePath distance="{d}" input_path="{in}" output_path="{out}"/>"#,
    );
    let straight: Vec<(f64, f64)> = (0..=10).map(|k| (0.1 * f64::from(k), 0.0)).collect();
    t.set("d", 0.35);
    t.set("in", PathPort(path(&straight)));
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success);
    let out = t.get::<PathPort>("out").unwrap().0;
    assert_eq!(out.poses.len(), 7, "1.0, 0.9, 0.8, 0.7 are within 0.35 m of the end");
    assert!((out.poses[6].pose.position.x - 0.6).abs() < 1e-9);
    // A path turning left at its end: the new last pose faces the removed end point.
    t.set("d", 0.25);
    t.set(
        "in",
        PathPort(path(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (2.0, 0.2), (2.0, 0.3)])),
    );
    t.tick_once().unwrap();
    let out = t.get::<PathPort>("out").unwrap().0;
    assert_eq!(out.poses.len(), 3);
    let yaw = quaternion_to_yaw(&out.poses[2].pose.orientation);
    assert!(
        (yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-9,
        "faces (2, 0.3): {yaw}"
    );
    // Never fewer than two poses; an empty path stays empty.
    t.set("d", 5.0);
    t.set("in", PathPort(path(&straight)));
    t.tick_once().unwrap();
    assert_eq!(t.get::<PathPort>("out").unwrap().0.poses.len(), 2);
    t.set("in", PathPort(Path::default()));
    t.tick_once().unwrap();
    assert!(t.get::<PathPort>("out").unwrap().0.poses.is_empty());
}

#[test]
fn truncate_path_local_cuts_a_window_around_the_robot() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(
        &cx,
        r#"<TruncatePathLocal input_path="{in}" output_path="{out}" distance_forward="2.0" distance_backward="1.0"/>"#,
    );
    let line: Vec<(f64, f64)> = (0..=20).map(|k| (0.5 * f64::from(k), 0.0)).collect();
    let mut p = path(&line);
    p.header.frame_id = "odom".into();
    t.set("in", PathPort(p.clone()));
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure, "no robot pose");
    set_robot(&cx, 4.1, 0.2);
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success);
    let xs: Vec<f64> = t
        .get::<PathPort>("out")
        .unwrap()
        .0
        .poses
        .iter()
        .map(|p| p.pose.position.x)
        .collect();
    // Closest pose 4.0; 1 m behind: 3.0; 2 m ahead: 6.0 (the pose at 6.5 is past 2 m).
    assert_eq!(xs, vec![3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0]);
    // `pose` overrides the robot pose.
    let (mut t2, _) = tree(
        &cx,
        r#"<TruncatePathLocal input_path="{in}" output_path="{out}" pose="{robot}" distance_forward="2.0" distance_backward="1.0"/>"#,
    );
    t2.set("in", PathPort(p));
    t2.set("robot", PosePort(pose("odom", 9.0, 0.0, 0.0)));
    t2.tick_once().unwrap();
    let first = t2.get::<PathPort>("out").unwrap().0.poses[0].pose.position.x;
    assert_eq!(first, 8.0);
}

#[test]
fn truncate_path_local_follows_a_looping_path_in_order_when_the_search_is_bounded() {
    let cx = NavContext::offline();
    // Out along y = 0 to x = 10, back along y = 0.1: the way back passes the same places.
    let mut pts: Vec<(f64, f64)> = (0..=10).map(|k| (f64::from(k), 0.0)).collect();
    pts.extend((0..=10).rev().map(|k| (f64::from(k), 0.1)));
    let loop_path = path(&pts);
    // The robot drives the path pose by pose to (4, 0.1) on the way back, then stands at
    // (3, 0.05), as close to (3, 0) on the way out as to (3, 0.1) on the way back.
    let start_of_window = |bound: &str| {
        let (mut t, _) = tree(
            &cx,
            &format!(
                r#"<TruncatePathLocal input_path="{{in}}" output_path="{{out}}" distance_forward="0.5" distance_backward="0.0" max_robot_pose_search_dist="{bound}"/>"#
            ),
        );
        t.set("in", PathPort(loop_path.clone()));
        for &(x, y) in &pts[..=17] {
            set_robot(&cx, x, y);
            assert_eq!(t.tick_once().unwrap(), NodeStatus::Success);
        }
        set_robot(&cx, 3.0, 0.05);
        t.tick_once().unwrap();
        t.get::<PathPort>("out").unwrap().0.poses[0].pose.position.y
    };
    assert_eq!(
        start_of_window("1.5"),
        0.1,
        "bounded: continues from where it was, on the way back"
    );
    assert_eq!(
        start_of_window("inf"),
        0.0,
        "whole path: the first closest pose, on the way out"
    );
}

#[test]
fn remove_passed_goals_drops_goals_within_radius_and_marks_them() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(
        &cx,
        r#"<RemovePassedGoals input_goals="{goals}" output_goals="{goals}" radius="0.7"
             input_waypoint_statuses="{statuses}" output_waypoint_statuses="{statuses}"/>"#,
    );
    let goals = vec![
        pose("odom", 0.0, 0.0, 0.0),
        pose("odom", 0.5, 0.0, 0.0),
        pose("odom", 3.0, 0.0, 0.0),
    ];
    let statuses: Vec<WaypointStatus> = goals
        .iter()
        .enumerate()
        .map(|(i, g)| WaypointStatus {
            waypoint_index: i as u32,
            waypoint_pose: g.clone(),
            ..Default::default()
        })
        .collect();
    t.set("goals", GoalsPort(goals.clone()));
    t.set("statuses", WaypointStatusesPort(statuses));
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure, "no robot pose");
    set_robot(&cx, 0.1, 0.0);
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success);
    assert_eq!(t.get::<GoalsPort>("goals").unwrap().0, vec![goals[2].clone()]);
    let marked: Vec<u8> = t
        .get::<WaypointStatusesPort>("statuses")
        .unwrap()
        .0
        .iter()
        .map(|s| s.waypoint_status)
        .collect();
    assert_eq!(
        marked,
        vec![
            WaypointStatus::COMPLETED,
            WaypointStatus::COMPLETED,
            WaypointStatus::PENDING
        ]
    );
    // The last goal stays, however close.
    set_robot(&cx, 3.0, 0.0);
    t.tick_once().unwrap();
    assert_eq!(t.get::<GoalsPort>("goals").unwrap().0.len(), 1);
    // A passed goal without a PENDING status: FAILURE, as Nav2.
    t.set("goals", GoalsPort(goals.clone()));
    set_robot(&cx, 0.0, 0.0);
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure);
}

#[test]
fn get_pose_from_path_indexes_from_both_ends() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(&cx, r#"<GetPoseFromPath path="{path}" index="{i}" pose="{pose}"/>"#);
    let mut p = path(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)]);
    p.header.frame_id = "map".into();
    p.poses[2].header.frame_id.clear();
    t.set("path", PathPort(p));
    for (i, x) in [(0, 0.0), (1, 1.0), (-1, 2.0), (-3, 0.0)] {
        t.set("i", i);
        assert_eq!(t.tick_once().unwrap(), NodeStatus::Success, "index {i}");
        assert_eq!(t.get::<PosePort>("pose").unwrap().0.pose.position.x, x);
    }
    t.set("i", -1);
    t.tick_once().unwrap();
    assert_eq!(
        t.get::<PosePort>("pose").unwrap().0.header.frame_id,
        "map",
        "the path's frame"
    );
    for i in [3, -4] {
        t.set("i", i);
        assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure, "index {i}");
    }
    t.set("path", PathPort(Path::default()));
    t.set("i", 0);
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure, "empty path");
}

#[test]
fn selectors_write_their_default_until_a_name_arrives() {
    let cx = NavContext::offline();
    for (id, default, out) in [
        ("PlannerSelector", "default_planner", "selected_planner"),
        ("ControllerSelector", "default_controller", "selected_controller"),
        ("GoalCheckerSelector", "default_goal_checker", "selected_goal_checker"),
        (
            "ProgressCheckerSelector",
            "default_progress_checker",
            "selected_progress_checker",
        ),
        ("SmootherSelector", "default_smoother", "selected_smoother"),
    ] {
        let (mut t, _) = tree(&cx, &format!(r#"<{id} {default}="A" {out}="{{sel}}"/>"#));
        assert_eq!(t.tick_once().unwrap(), NodeStatus::Success, "{id}");
        assert_eq!(t.get::<String>("sel").as_deref(), Some("A"), "{id}");
        let (mut t, _) = tree(&cx, &format!(r#"<{id} {out}="{{sel}}"/>"#));
        assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure, "{id} without a default");
    }
}

#[test]
fn error_code_conditions_match_nav2s_lists() {
    let cx = NavContext::offline();
    let check = |body: &str, code: Option<u16>| {
        let (mut t, _) = tree(&cx, body);
        if let Some(c) = code {
            t.set("code", c);
        }
        t.tick_once().unwrap()
    };
    let ctrl = r#"<WouldAControllerRecoveryHelp error_code="{code}"/>"#;
    for c in [100, 104, 105, 106] {
        assert_eq!(check(ctrl, Some(c)), NodeStatus::Success, "{c}");
    }
    for c in [0, 101, 102, 103, 107] {
        assert_eq!(check(ctrl, Some(c)), NodeStatus::Failure, "{c}");
    }
    assert_eq!(check(ctrl, None), NodeStatus::Failure, "unset");
    let plan = r#"<WouldAPlannerRecoveryHelp error_code="{code}"/>"#;
    for c in [200, 207, 208, 300, 307, 308] {
        assert_eq!(check(plan, Some(c)), NodeStatus::Success, "{c}");
    }
    for c in [0, 201, 205, 206, 301, 309] {
        assert_eq!(check(plan, Some(c)), NodeStatus::Failure, "{c}");
    }
    let any = r#"<AreErrorCodesPresent error_code="{code}" error_codes_to_check="5;7"/>"#;
    assert_eq!(check(any, Some(7)), NodeStatus::Success);
    assert_eq!(check(any, Some(6)), NodeStatus::Failure);
    let (mut t, _) = tree(
        &cx,
        r#"<AreErrorCodesPresent error_code="{code}" error_codes_to_check="{list}"/>"#,
    );
    t.set("code", 9u16);
    t.set("list", IntListPort(vec![1, 9]));
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success);
}

/// Nav2 Kilted's ports of every node of the catalogue (from the nodes' `providedPorts`),
/// written out: our models must have exactly these names.
const NAV2_PORTS: &[(&str, &[&str])] = &[
    (
        "FollowPath",
        &[
            "path",
            "controller_id",
            "goal_checker_id",
            "progress_checker_id",
            "server_name",
            "server_timeout",
            "error_code_id",
            "error_msg",
        ],
    ),
    (
        "ComputePathThroughPoses",
        &[
            "goals",
            "start",
            "planner_id",
            "path",
            "server_name",
            "server_timeout",
            "error_code_id",
            "error_msg",
        ],
    ),
    (
        "ComputePathToPose",
        &[
            "goal",
            "start",
            "use_start",
            "planner_id",
            "path",
            "server_name",
            "server_timeout",
            "error_code_id",
            "error_msg",
        ],
    ),
    (
        "Spin",
        &[
            "spin_dist",
            "time_allowance",
            "is_recovery",
            "disable_collision_checks",
            "server_name",
            "server_timeout",
            "error_code_id",
            "error_msg",
        ],
    ),
    (
        "BackUp",
        &[
            "backup_dist",
            "backup_speed",
            "time_allowance",
            "disable_collision_checks",
            "server_name",
            "server_timeout",
            "error_code_id",
            "error_msg",
        ],
    ),
    (
        "DriveOnHeading",
        &[
            "dist_to_travel",
            "speed",
            "time_allowance",
            "disable_collision_checks",
            "server_name",
            "server_timeout",
            "error_code_id",
            "error_msg",
        ],
    ),
    (
        "Wait",
        &[
            "wait_duration",
            "server_name",
            "server_timeout",
            "error_code_id",
            "error_msg",
        ],
    ),
    (
        "NavigateToPose",
        &[
            "goal",
            "behavior_tree",
            "server_name",
            "server_timeout",
            "error_code_id",
            "error_msg",
        ],
    ),
    (
        "NavigateThroughPoses",
        &[
            "goals",
            "behavior_tree",
            "server_name",
            "server_timeout",
            "error_code_id",
            "error_msg",
        ],
    ),
    ("ClearEntireCostmap", &["service_name", "server_timeout"]),
    ("TruncatePath", &["input_path", "output_path", "distance"]),
    (
        "TruncatePathLocal",
        &[
            "input_path",
            "output_path",
            "distance_forward",
            "distance_backward",
            "robot_frame",
            "transform_tolerance",
            "pose",
            "angular_distance_weight",
            "max_robot_pose_search_dist",
        ],
    ),
    (
        "RemovePassedGoals",
        &[
            "input_goals",
            "output_goals",
            "radius",
            "robot_base_frame",
            "input_waypoint_statuses",
            "output_waypoint_statuses",
        ],
    ),
    ("GetPoseFromPath", &["path", "pose", "index"]),
    (
        "PlannerSelector",
        &["default_planner", "topic_name", "selected_planner"],
    ),
    (
        "ControllerSelector",
        &["default_controller", "topic_name", "selected_controller"],
    ),
    (
        "GoalCheckerSelector",
        &["default_goal_checker", "topic_name", "selected_goal_checker"],
    ),
    (
        "ProgressCheckerSelector",
        &["default_progress_checker", "topic_name", "selected_progress_checker"],
    ),
    (
        "SmootherSelector",
        &["default_smoother", "topic_name", "selected_smoother"],
    ),
    ("RateController", &["hz"]),
    ("DistanceController", &["distance", "global_frame", "robot_base_frame"]),
    (
        "SpeedController",
        &["min_rate", "max_rate", "min_speed", "max_speed", "goals", "goal"],
    ),
    (
        "GoalUpdater",
        &["input_goal", "input_goals", "output_goal", "output_goals"],
    ),
    ("PathLongerOnApproach", &["path", "prox_len", "length_factor"]),
    ("GoalReached", &["goal", "robot_base_frame"]),
    ("GoalUpdated", &["goal", "goals"]),
    ("GlobalUpdatedGoal", &["goals", "goal"]),
    ("IsStuck", &[]),
    ("TransformAvailable", &["child", "parent"]),
    (
        "IsPathValid",
        &["path", "server_timeout", "max_cost", "consider_unknown_as_obstacle"],
    ),
    ("TimeExpired", &["seconds"]),
    ("DistanceTraveled", &["distance", "global_frame", "robot_base_frame"]),
    ("AreErrorCodesPresent", &["error_code", "error_codes_to_check"]),
    ("WouldAControllerRecoveryHelp", &["error_code"]),
    ("WouldAPlannerRecoveryHelp", &["error_code"]),
    ("PipelineSequence", &[]),
    ("RecoveryNode", &["number_of_retries"]),
    ("RoundRobin", &[]),
];

#[test]
fn every_catalogue_node_has_nav2s_ports_and_is_in_the_tree_nodes_model() {
    let f = factory(&NavContext::offline());
    let model = behavior_trees::tree_nodes_model_xml(true);
    for (id, ports) in NAV2_PORTS {
        let m = f.model(id).unwrap_or_else(|| panic!("{id} is not registered"));
        let ours: BTreeSet<&str> = m.ports.iter().map(|p| p.name.as_str()).collect();
        let theirs: BTreeSet<&str> = ports.iter().copied().collect();
        assert_eq!(ours, theirs, "{id}: ports differ from Nav2 Kilted's");
        assert!(
            model.contains(&format!("ID=\"{id}\"")),
            "{id} missing from the TreeNodesModel"
        );
    }
    let ours_only = behavior_trees::tree_nodes_model_xml(false);
    for (id, _) in NAV2_PORTS {
        let builtin = f.model(id).is_some_and(|m| m.builtin);
        assert_eq!(
            ours_only.contains(&format!("ID=\"{id}\"")),
            !builtin,
            "{id}: in our own model unless a bt_runtime built-in"
        );
    }
}

#[test]
fn action_leaves_without_a_ros_link_fail_with_their_codes() {
    // A check-only factory: the leaves build, and a start fails at once without sending.
    let cx = NavContext::offline();
    let (mut t, _) = tree(
        &cx,
        r#"<FollowPath path="{path}" error_code_id="{code}" error_msg="{msg}"/>"#,
    );
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure);
    assert_eq!(t.get::<u16>("code"), Some(103), "no path: INVALID_PATH");
    t.set("path", PathPort(path(&[(0.0, 0.0), (1.0, 0.0)])));
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure);
    assert_eq!(t.get::<u16>("code"), Some(100), "no ROS link: UNKNOWN");
    let (mut t, _) = tree(
        &cx,
        r#"<BackUp backup_dist="{d}" error_code_id="{code}" error_msg="{msg}"/>"#,
    );
    t.set("d", f64::INFINITY);
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure);
    assert_eq!(t.get::<u16>("code"), Some(713), "INVALID_INPUT");
    assert!(t.get::<String>("msg").unwrap().contains("backup_dist"));
    let (mut t, _) = tree(
        &cx,
        r#"<ComputePathThroughPoses goals="{goals}" path="{path}" error_code_id="{code}"/>"#,
    );
    t.set("goals", GoalsPort(Vec::new()));
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure);
    assert_eq!(t.get::<u16>("code"), Some(309), "NO_VIAPOINTS_GIVEN");
}

#[test]
fn recovery_leaves_count_themselves_as_nav2s_do() {
    // The count happens at the start, before the goal is sent (here: no ROS link, so FAILURE).
    let cx = NavContext::offline();
    for (body, counted) in [
        (r#"<Spin/>"#, 1),
        (r#"<Spin is_recovery="false"/>"#, 0),
        (r#"<BackUp/>"#, 1),
        (r#"<Wait wait_duration="-2.0"/>"#, 1),
        (r#"<DriveOnHeading/>"#, 0),
        (r#"<FollowPath path="0;0;0|1;0;0"/>"#, 0),
        (r#"<ClearEntireCostmap/>"#, 1),
    ] {
        let (mut t, _) = tree(&cx, body);
        t.set("number_recoveries", 3i32);
        assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure, "{body}");
        assert_eq!(t.get::<i32>("number_recoveries"), Some(3 + counted), "{body}");
    }
}

#[test]
fn wait_duration_zero_and_huge_are_handled() {
    let cx = NavContext::offline();
    let (mut t, _) = tree(
        &cx,
        r#"<Wait wait_duration="1e30" error_code_id="{code}" error_msg="{msg}"/>"#,
    );
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Failure);
    assert_eq!(t.get::<u16>("code"), Some(740));
    assert!(t.get::<String>("msg").unwrap().contains("out of range"));
}
