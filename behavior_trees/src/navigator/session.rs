//! The navigator's goal session, without DDS: it owns the goal being navigated and the trees,
//! and [`GoalSession::on_goal`], [`GoalSession::on_cancel`] and [`GoalSession::tick`] return
//! what the server must send ([`Output`]). The goal has one owner: this session writes it to the
//! root blackboard (`goal_blackboard_id`, `goals_blackboard_id`) when a goal starts and when a
//! new one preempts in place, and the tree reads it there (Nav2's contract); nothing copies it
//! back.
//!
//! Rules (Nav2's bt_navigator): a goal of another kind, or a new list of poses, halts the tree
//! and restarts it for the new goal (the old one ends ABORTED, code 0, "preempted by a new
//! goal"); a new NavigateToPose goal for the same tree preempts in place (the blackboard goal
//! changes, `GoalUpdated` fires); a new goal for another tree is refused while one runs
//! (FAILED_TO_LOAD_BEHAVIOR_TREE); a failed tree reports the lowest non-zero
//! `<prefix>_error_code` (Nav2 Jazzy); every end but success commands zero velocity.

use std::collections::HashMap;
use std::path::{Path as FsPath, PathBuf};
use std::time::{Duration, Instant};

use bt_runtime::{Factory, NodeStatus, ObserverId, Tree};
use interfaces::builtin_interfaces::Duration as RosDuration;
use interfaces::geometry_msgs::PoseStamped;
use interfaces::nav2_msgs::WaypointStatus;
use interfaces::GoalId;
use params::Params;

use super::groot::GrootMonitor;
use super::params::{resolve_tree, NavigatorParams};
use super::waypoints::{Waypoints, WAYPOINT_INDEX};
use crate::frames::transform_pose;
use crate::nodes::NUMBER_RECOVERIES;
use crate::state::NavState;
use crate::types::{planar_distance, GoalsPort, Millis, PathPort, PosePort};

/// Feedback goes out at most this often.
pub const FEEDBACK_PERIOD: Duration = Duration::from_millis(50);

/// What kind of goal: everything the session needs to know of its action type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GoalKind {
    /// The action (`NavigateToPose`), for logs.
    pub name: &'static str,
    /// A list of poses visited in order (NavigateThroughPoses): the tree gets them all in
    /// `goals`, each pose's status is followed, and a new goal restarts the tree.
    pub through: bool,
    /// FAILED_TO_LOAD_BEHAVIOR_TREE of this action.
    pub load_failed: u16,
    /// UNKNOWN of this action (also a goal pose with NaN/inf, a zero quaternion or beyond
    /// any map: Nav2's navigators have no invalid-goal code).
    pub unknown: u16,
    /// TF_ERROR of this action: a goal frame that cannot be transformed to `global_frame`.
    pub tf_error: u16,
}

/// An accepted goal, as the session sees it.
#[derive(Debug, Clone)]
pub struct GoalRequest {
    /// Its id.
    pub id: GoalId,
    /// Its kind.
    pub kind: GoalKind,
    /// The pose(s) to reach.
    pub poses: Vec<PoseStamped>,
    /// The goal's `behavior_tree` (empty: the kind's default tree).
    pub behavior_tree: String,
}

/// How a goal ended.
#[derive(Debug, Clone, PartialEq)]
pub enum End {
    /// SUCCEEDED.
    Succeeded,
    /// ABORTED with a code and message.
    Aborted(u16, String),
    /// CANCELED.
    Canceled,
}

/// One feedback message, in the fields both Nav2 actions share.
#[derive(Debug, Clone, PartialEq)]
pub struct Progress {
    /// Where the robot is.
    pub current_pose: PoseStamped,
    /// Time since the goal started.
    pub navigation_time: RosDuration,
    /// Estimate of the time left.
    pub estimated_time_remaining: RosDuration,
    /// Recoveries so far.
    pub number_of_recoveries: i16,
    /// Distance left (m).
    pub distance_remaining_m: f64,
    /// Poses left (1 for a single pose).
    pub number_of_poses_remaining: i16,
}

/// What the server must do.
#[derive(Debug, Clone, PartialEq)]
pub enum Output {
    /// End goal `id`; `waypoints`: each pose's status (for a list of poses).
    End {
        /// The goal.
        id: GoalId,
        /// How.
        end: End,
        /// The poses' statuses.
        waypoints: Vec<WaypointStatus>,
    },
    /// Feedback for goal `id`.
    Feedback {
        /// The goal.
        id: GoalId,
        /// The shared fields.
        progress: Progress,
        /// The poses' statuses.
        waypoints: Vec<WaypointStatus>,
    },
    /// Command zero velocity.
    StopRobot,
}

/// The goal being navigated.
struct Active {
    id: GoalId,
    kind: GoalKind,
    tree_file: PathBuf,
    poses: Vec<PoseStamped>,
    waypoints: Waypoints,
    start_ns: i64,
    last_feedback: Option<Instant>,
    /// The run's `.btlog` writer, attached to the tree while the run lasts.
    btlog: Option<ObserverId>,
}

/// The session (see the module docs).
pub struct GoalSession {
    params: Params<NavigatorParams>,
    factory: Factory,
    trees: HashMap<PathBuf, Tree>,
    groot: Option<GrootMonitor>,
    active: Option<Active>,
    state: NavState,
}

impl std::fmt::Debug for GoalSession {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GoalSession")
            .field("active", &self.active.as_ref().map(|a| a.id))
            .field("trees", &self.trees.keys().collect::<Vec<_>>())
            .finish()
    }
}

impl GoalSession {
    /// A session building trees with `factory` (whose nodes read `state`).
    pub fn new(
        params: Params<NavigatorParams>,
        factory: Factory,
        groot: Option<GrootMonitor>,
        state: NavState,
    ) -> Self {
        GoalSession {
            params,
            factory,
            trees: HashMap::new(),
            groot,
            active: None,
            state,
        }
    }

    /// Whether Groot2 monitoring is attached.
    pub fn has_groot(&self) -> bool {
        self.groot.is_some()
    }

    /// Serves Groot2 monitoring of the tree each goal runs (`None`: off).
    pub fn set_groot(&mut self, groot: Option<GrootMonitor>) {
        self.groot = groot;
    }

    /// The goal being navigated.
    pub fn active_goal(&self) -> Option<GoalId> {
        self.active.as_ref().map(|a| a.id)
    }

    /// The tree a goal of `kind` asking for `requested` runs.
    fn tree_file(&self, kind: &GoalKind, requested: &str) -> PathBuf {
        let p = self.params.read();
        if requested.trim().is_empty() {
            resolve_tree(if kind.through {
                &p.default_nav_through_poses_bt_xml
            } else {
                &p.default_nav_to_pose_bt_xml
            })
        } else {
            resolve_tree(requested)
        }
    }

    /// The goal's poses checked ([`ros_node::checked_goal_pose`]: finite, a quaternion,
    /// within a map's size; normalized) and in `global_frame` (through the TF source, as Nav2's
    /// `initializeGoalPose`), or the code and message the goal ends with at once.
    fn checked_poses(&self, req: &GoalRequest) -> Result<Vec<PoseStamped>, (u16, String)> {
        let global = self.params.read().global_frame.clone();
        let tf = self.state.transform_source();
        let name = req.kind.name;
        let mut poses = Vec::with_capacity(req.poses.len());
        for (i, p) in req.poses.iter().enumerate() {
            let field = if req.kind.through {
                format!("poses[{i}].pose")
            } else {
                "pose".to_string()
            };
            let p = ros_node::checked_goal_pose(p, &field)
                .map_err(|e| (req.kind.unknown, format!("{name} goal refused: {e}")))?;
            let frame = p.header.frame_id.clone();
            let moved = match &tf {
                Some(tf) => transform_pose(tf.as_ref(), &p, &global).map_err(|e| e.reason),
                None if frame.is_empty() || frame == global => {
                    let mut same = p.clone();
                    same.header.frame_id.clone_from(&global);
                    Ok(same)
                }
                None => Err("the navigator has no TF buffer".to_string()),
            };
            poses.push(moved.map_err(|why| {
                (
                    req.kind.tf_error,
                    format!("{name} goal refused: {field} is in frame `{frame}`, which cannot be transformed to global_frame `{global}`: {why}"),
                )
            })?);
        }
        Ok(poses)
    }

    /// A goal was accepted at `now_ns` (node clock). A goal with a bad pose or frame ends at
    /// once (no tree is ticked; a running goal goes on).
    pub fn on_goal(&mut self, req: GoalRequest, now_ns: i64) -> Vec<Output> {
        let req = match self.checked_poses(&req) {
            Ok(poses) => GoalRequest { poses, ..req },
            Err((code, msg)) => {
                tracing::warn!("{msg}");
                let end = End::Aborted(code, msg);
                return vec![Output::End {
                    id: req.id,
                    waypoints: Waypoints::new(&req.poses).finish(&end),
                    end,
                }];
            }
        };
        let mut out = Vec::new();
        let refuse = |code: u16, msg: String| {
            tracing::warn!("{msg}");
            let end = End::Aborted(code, msg);
            Output::End {
                id: req.id,
                waypoints: Waypoints::new(&req.poses).finish(&end),
                end,
            }
        };
        let Some(first) = req.poses.first().cloned() else {
            return vec![refuse(
                req.kind.unknown,
                format!("{} goal without a pose", req.kind.name),
            )];
        };
        let file = self.tree_file(&req.kind, &req.behavior_tree);
        if let Some(a) = &mut self.active {
            let same_kind = a.kind == req.kind;
            if same_kind && a.tree_file != file {
                let msg = format!(
                    "preemption with another behavior tree ({}) refused: cancel the current goal first",
                    file.display()
                );
                return vec![refuse(req.kind.load_failed, msg)];
            }
            if same_kind && !req.kind.through {
                // Preemption in place: the old goal is aborted (as Nav2's action server does),
                // the blackboard goal changes and GoalUpdated fires.
                let old_id = std::mem::replace(&mut a.id, req.id);
                let old_waypoints = std::mem::replace(&mut a.waypoints, Waypoints::new(&req.poses));
                a.poses.clone_from(&req.poses);
                let end = End::Aborted(0, "preempted by a new goal".into());
                out.push(Output::End {
                    id: old_id,
                    waypoints: old_waypoints.finish(&end),
                    end,
                });
                let key = self.params.read().goal_blackboard_id.clone();
                if let Some(tree) = self.trees.get_mut(&file) {
                    tree.set(&key, PosePort(first.clone()));
                }
                tracing::info!("goal preempted in place: {:?}", first.pose.xy_yaw());
                return out;
            }
            // Another kind of goal, or new poses for a list: restart the tree.
            out.extend(self.finish(End::Aborted(0, "preempted by a new goal".into())));
        }
        if !self.trees.contains_key(&file) {
            if !file.exists() {
                let msg = format!("behavior tree file {} does not exist", file.display());
                out.push(refuse(req.kind.load_failed, msg));
                return out;
            }
            match self.factory.create_tree_from_file(&file, None) {
                Ok(t) => {
                    self.trees.insert(file.clone(), t);
                }
                Err(e) => {
                    let msg = format!("behavior tree {} failed to load:\n{e}", file.display());
                    out.push(refuse(req.kind.load_failed, msg));
                    return out;
                }
            }
        }
        if let Some(g) = &mut self.groot {
            g.watch(&mut self.trees, &file, &self.factory);
        }
        let p = self.params.get();
        let Some(tree) = self.trees.get_mut(&file) else {
            return out;
        };
        tree.halt();
        tree.set(&p.goal_blackboard_id, PosePort(first));
        tree.set(
            &p.goals_blackboard_id,
            GoalsPort(if req.kind.through {
                req.poses.clone()
            } else {
                Vec::new()
            }),
        );
        tree.set(
            "server_timeout",
            Millis::from_ms(u64::try_from(p.default_server_timeout).unwrap_or(1000)),
        );
        tree.set(NUMBER_RECOVERIES, 0i32);
        for prefix in &p.error_code_name_prefixes {
            tree.set(&format!("{prefix}_error_code"), 0u16);
            tree.set(&format!("{prefix}_error_msg"), String::new());
        }
        tree.set(WAYPOINT_INDEX, -1i32);
        let btlog = if p.btlog_dir.is_empty() {
            None
        } else {
            let stem = file.file_stem().and_then(|s| s.to_str()).unwrap_or("tree");
            let path = FsPath::new(&p.btlog_dir).join(format!("{stem}_{now_ns}.btlog"));
            match bt_runtime::loggers::FileLogger2::for_tree(&path, tree, Some(&self.factory)) {
                Ok(logger) => Some(tree.add_observer(Box::new(logger))),
                Err(e) => {
                    tracing::warn!("no .btlog for this run ({}): {e}", path.display());
                    None
                }
            }
        };
        tracing::info!(
            "{}: navigating to {} pose(s) with {}",
            req.kind.name,
            req.poses.len(),
            file.display()
        );
        self.active = Some(Active {
            id: req.id,
            kind: req.kind,
            tree_file: file,
            waypoints: Waypoints::new(&req.poses),
            poses: req.poses,
            start_ns: now_ns,
            last_feedback: None,
            btlog,
        });
        out
    }

    /// A cancel request named goal `id` (already answered: it is CANCELING). Ends it when it is
    /// the one being navigated.
    pub fn on_cancel(&mut self, id: GoalId) -> Vec<Output> {
        if self.active_goal() != Some(id) {
            return Vec::new();
        }
        tracing::info!("goal canceled");
        self.finish(End::Canceled)
    }

    /// Ends the goal being navigated, if any (the node is shutting down).
    pub fn shutdown(&mut self) -> Vec<Output> {
        let unknown = self.active.as_ref().map_or(0, |a| a.kind.unknown);
        self.finish(End::Aborted(unknown, "bt_navigator shutting down".into()))
    }

    /// Ends the active goal: halts the tree (cancels the leaves' goals), commands zero velocity
    /// unless it succeeded, and answers the client.
    fn finish(&mut self, end: End) -> Vec<Output> {
        let Some(a) = self.active.take() else { return Vec::new() };
        if let Some(tree) = self.trees.get_mut(&a.tree_file) {
            tree.halt();
            // Dropping the logger flushes and closes the run's .btlog.
            if let Some(id) = a.btlog {
                drop(tree.remove_observer(id));
            }
        }
        let (status, code, msg) = match &end {
            End::Succeeded => ("SUCCEEDED", 0, ""),
            End::Aborted(c, m) => ("ABORTED", *c, m.as_str()),
            End::Canceled => ("CANCELED", 0, ""),
        };
        tracing::info!("{} goal ended: {status} {code} {msg}", a.kind.name);
        let mut out = Vec::new();
        if end != End::Succeeded {
            out.push(Output::StopRobot);
        }
        out.push(Output::End {
            id: a.id,
            waypoints: a.waypoints.finish(&end),
            end,
        });
        out
    }

    /// The lowest non-zero `<prefix>_error_code` and its message (Nav2 Jazzy's rule).
    fn failing_code(&self, tree: &Tree) -> Option<(u16, String)> {
        let p = self.params.read();
        p.error_code_name_prefixes
            .iter()
            .filter_map(|prefix| {
                let code: u16 = tree.get(&format!("{prefix}_error_code"))?;
                let msg: String = tree.get(&format!("{prefix}_error_msg")).unwrap_or_default();
                (code != 0).then_some((code, msg))
            })
            .min_by_key(|(c, _)| *c)
    }

    /// Ticks the tree of the goal being navigated (none: nothing to do) at `now_ns`.
    pub fn tick(&mut self, now_ns: i64) -> Vec<Output> {
        let Some(a) = &mut self.active else { return Vec::new() };
        let Some(tree) = self.trees.get_mut(&a.tree_file) else {
            return Vec::new();
        };
        let status = tree.tick_once();
        if a.kind.through {
            let index = tree.get::<i32>(WAYPOINT_INDEX).and_then(|i| usize::try_from(i).ok());
            a.waypoints.advance(index);
        }
        let unknown = a.kind.unknown;
        match status {
            Ok(NodeStatus::Running) => self.feedback(now_ns).into_iter().collect(),
            Ok(NodeStatus::Success) => self.finish(End::Succeeded),
            Ok(_) => {
                let (code, msg) = self
                    .active
                    .as_ref()
                    .and_then(|a| self.trees.get(&a.tree_file))
                    .and_then(|t| self.failing_code(t))
                    .unwrap_or_else(|| (unknown, "the behavior tree failed".into()));
                self.finish(End::Aborted(code, msg))
            }
            Err(e) => self.finish(End::Aborted(unknown, format!("behavior tree error: {e}"))),
        }
    }

    fn feedback(&mut self, now_ns: i64) -> Option<Output> {
        let a = self.active.as_mut()?;
        if a.last_feedback.is_some_and(|t| t.elapsed() < FEEDBACK_PERIOD) {
            return None;
        }
        a.last_feedback = Some(Instant::now());
        // The robot pose in global_frame: TF global_frame <- robot_base_frame (Nav2's
        // getCurrentPose), else the odometry pose when it is in global_frame.
        let robot = self.state.robot_pose_in("", "").ok();
        let tree = self.trees.get(&a.tree_file)?;
        let p = self.params.read();
        let speed = self.state.lock().robot_speed_m_s;
        let goal: Option<PosePort> = tree.get(&p.goal_blackboard_id);
        let path: Option<PathPort> = tree.get(&p.path_blackboard_id);
        let mut distance = match (&robot, &goal) {
            (Some(r), Some(g)) => path_remaining(r, &g.0, path.as_ref().map(|p| &p.0.poses[..])),
            _ => 0.0,
        };
        let mut poses_remaining = 1usize;
        if a.kind.through {
            // The tree's waypoint index; for a tree that writes none, the goal's place in the list.
            let current = a
                .waypoints
                .current
                .or_else(|| goal.as_ref().and_then(|g| a.poses.iter().position(|q| *q == g.0)));
            if let Some(i) = current {
                poses_remaining = a.poses.len() - i;
                distance += a.poses[i..]
                    .windows(2)
                    .map(|w| planar_distance(&w[0], &w[1]))
                    .sum::<f64>();
            }
        }
        let eta = if speed > 0.01 { distance / speed } else { 0.0 };
        let recoveries = i16::try_from(tree.get::<i32>(NUMBER_RECOVERIES).unwrap_or(0)).unwrap_or(i16::MAX);
        Some(Output::Feedback {
            id: a.id,
            progress: Progress {
                current_pose: robot.unwrap_or_default(),
                navigation_time: RosDuration::from_nanos(now_ns - a.start_ns),
                estimated_time_remaining: RosDuration::from_secs_f64(eta),
                number_of_recoveries: recoveries,
                distance_remaining_m: distance,
                number_of_poses_remaining: i16::try_from(poses_remaining).unwrap_or(i16::MAX),
            },
            waypoints: a.waypoints.statuses.clone(),
        })
    }
}

/// Distance left (m): along `path` from its pose nearest to the robot when the path ends at the
/// goal, else straight to the goal.
pub fn path_remaining(robot: &PoseStamped, goal: &PoseStamped, path: Option<&[PoseStamped]>) -> f64 {
    let straight = planar_distance(robot, goal);
    let Some(poses) = path.filter(|p| p.len() >= 2) else {
        return straight;
    };
    let Some(last) = poses.last() else { return straight };
    if planar_distance(last, goal) > 0.5 {
        return straight; // the path is for another goal
    }
    let nearest = poses
        .iter()
        .enumerate()
        .min_by(|a, b| planar_distance(robot, a.1).total_cmp(&planar_distance(robot, b.1)))
        .map_or(0, |(i, _)| i);
    planar_distance(robot, &poses[nearest])
        + poses[nearest..]
            .windows(2)
            .map(|w| planar_distance(&w[0], &w[1]))
            .sum::<f64>()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::NavContext;
    use bt_runtime::ManualClock;
    use std::sync::Arc;

    const TO_POSE: GoalKind = GoalKind {
        name: "NavigateToPose",
        through: false,
        load_failed: 9001,
        unknown: 9000,
        tf_error: 9002,
    };
    const THROUGH: GoalKind = GoalKind {
        name: "NavigateThroughPoses",
        through: true,
        load_failed: 9101,
        unknown: 9100,
        tf_error: 9102,
    };

    fn pose(x: f64, y: f64) -> PoseStamped {
        PoseStamped::from_xy_yaw("odom", Default::default(), x, y, 0.0)
    }

    /// Goal ids 1, 2, ... of one test (fixed for the test, distinct from each other).
    fn id(n: u8) -> GoalId {
        thread_local! {
            static IDS: std::cell::RefCell<Vec<GoalId>> = const { std::cell::RefCell::new(Vec::new()) };
        }
        IDS.with(|ids| {
            let mut ids = ids.borrow_mut();
            while ids.len() <= usize::from(n) {
                ids.push(GoalId::new_random());
            }
            ids[usize::from(n)]
        })
    }

    /// A tree file `<name>.xml` with one tree `T` of `body`, in a folder of this test process.
    fn tree_file(name: &str, body: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("omninav_session_{}_{name}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(format!("{name}.xml"));
        let xml = format!(
            "<root BTCPP_format=\"4\" main_tree_to_execute=\"T\"><BehaviorTree ID=\"T\">{body}</BehaviorTree></root>"
        );
        std::fs::write(&path, xml).unwrap();
        path
    }

    fn session() -> (GoalSession, ManualClock) {
        let cx = NavContext::offline();
        let mut factory = crate::factory(&cx);
        let clock = ManualClock::new();
        factory.set_clock(Arc::new(clock.clone()));
        let params = Params::<NavigatorParams>::defaults().unwrap();
        (GoalSession::new(params, factory, None, cx.state), clock)
    }

    fn req(n: u8, kind: GoalKind, poses: Vec<PoseStamped>, tree: &FsPath) -> GoalRequest {
        GoalRequest {
            id: id(n),
            kind,
            poses,
            behavior_tree: tree.display().to_string(),
        }
    }

    fn ends(out: &[Output]) -> Vec<(GoalId, End)> {
        out.iter()
            .filter_map(|o| match o {
                Output::End { id, end, .. } => Some((*id, end.clone())),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn a_tree_that_succeeds_ends_the_goal_succeeded_without_a_stop() {
        let (mut s, _) = session();
        let t = tree_file("ok", "<AlwaysSuccess/>");
        assert!(s.on_goal(req(1, TO_POSE, vec![pose(1.0, 0.0)], &t), 0).is_empty());
        assert_eq!(s.active_goal(), Some(id(1)));
        let out = s.tick(1);
        assert_eq!(ends(&out), vec![(id(1), End::Succeeded)]);
        assert!(!out.contains(&Output::StopRobot));
        assert_eq!(s.active_goal(), None);
        assert!(s.tick(2).is_empty(), "nothing runs without a goal");
    }

    #[test]
    fn a_failing_tree_reports_the_lowest_non_zero_error_code_and_stops_the_robot() {
        let (mut s, _) = session();
        let t = tree_file(
            "fail",
            "<Sequence><Script code=\"reach_pose_error_code := 9202; compute_path_error_code := 208\"/><AlwaysFailure/></Sequence>",
        );
        s.on_goal(req(1, TO_POSE, vec![pose(1.0, 0.0)], &t), 0);
        let out = s.tick(1);
        assert!(out.contains(&Output::StopRobot));
        assert_eq!(ends(&out), vec![(id(1), End::Aborted(208, String::new()))]);
        // No code at all: the action's UNKNOWN.
        let t = tree_file("fail_plain", "<AlwaysFailure/>");
        s.on_goal(req(2, THROUGH, vec![pose(1.0, 0.0)], &t), 2);
        let e = ends(&s.tick(3));
        assert!(matches!(&e[..], [(g, End::Aborted(9100, _))] if *g == id(2)), "{e:?}");
    }

    #[test]
    fn cancel_ends_only_the_goal_being_navigated() {
        let (mut s, _) = session();
        let t = tree_file("run", "<Sleep msec=\"100000\"/>");
        s.on_goal(req(1, TO_POSE, vec![pose(1.0, 0.0)], &t), 0);
        assert!(matches!(s.tick(1)[..], [Output::Feedback { .. }]));
        assert!(s.on_cancel(id(9)).is_empty());
        let out = s.on_cancel(id(1));
        assert_eq!(out[0], Output::StopRobot);
        assert_eq!(ends(&out), vec![(id(1), End::Canceled)]);
        assert_eq!(s.active_goal(), None);
    }

    #[test]
    fn a_new_pose_preempts_in_place_and_another_tree_is_refused() {
        let (mut s, _) = session();
        let t = tree_file("hold", "<Sleep msec=\"100000\"/>");
        s.on_goal(req(1, TO_POSE, vec![pose(1.0, 0.0)], &t), 0);
        s.tick(1);
        let out = s.on_goal(req(2, TO_POSE, vec![pose(2.0, 0.0)], &t), 2);
        assert_eq!(
            ends(&out),
            vec![(id(1), End::Aborted(0, "preempted by a new goal".into()))]
        );
        assert!(!out.contains(&Output::StopRobot), "in place: the robot keeps going");
        assert_eq!(s.active_goal(), Some(id(2)));
        let goal: PosePort = s.trees[&t].get("goal").unwrap();
        assert_eq!(goal.0.pose.position.x, 2.0, "the blackboard goal is the new one");

        let other = tree_file("other", "<Sleep msec=\"100000\"/>");
        let out = s.on_goal(req(3, TO_POSE, vec![pose(3.0, 0.0)], &other), 3);
        let e = ends(&out);
        assert!(
            matches!(&e[..], [(g, End::Aborted(9001, m))] if *g == id(3) && m.contains("cancel the current goal")),
            "{e:?}"
        );
        assert_eq!(s.active_goal(), Some(id(2)), "the running goal goes on");
    }

    #[test]
    fn a_list_of_poses_restarts_the_tree_and_follows_its_waypoints() {
        let (mut s, _) = session();
        let t = tree_file("hold2", "<Sleep msec=\"100000\"/>");
        s.on_goal(req(1, TO_POSE, vec![pose(1.0, 0.0)], &t), 0);
        let poses = vec![pose(1.0, 0.0), pose(2.0, 0.0), pose(4.0, 0.0)];
        let out = s.on_goal(req(2, THROUGH, poses.clone(), &t), 1);
        assert!(
            out.contains(&Output::StopRobot),
            "the tree restarts: the old goal stops"
        );
        assert_eq!(
            ends(&out),
            vec![(id(1), End::Aborted(0, "preempted by a new goal".into()))]
        );
        let goals: GoalsPort = s.trees[&t].get("goals").unwrap();
        assert_eq!(goals.0, poses);
        s.trees.get_mut(&t).unwrap().set(WAYPOINT_INDEX, 1i32);
        s.state.set_robot_pose(pose(1.5, 0.0));
        match &s.tick(5)[..] {
            [Output::Feedback {
                id: g,
                progress,
                waypoints,
            }] => {
                assert_eq!(*g, id(2));
                assert_eq!(progress.number_of_poses_remaining, 2);
                assert!((progress.distance_remaining_m - 2.5).abs() < 1e-9, "{progress:?}");
                assert_eq!(waypoints[0].waypoint_status, WaypointStatus::SKIPPED);
                assert_eq!(waypoints[1].waypoint_status, WaypointStatus::PENDING);
            }
            other => panic!("{other:?}"),
        }
        let out = s.on_cancel(id(2));
        match &out[..] {
            [Output::StopRobot, Output::End {
                waypoints,
                end: End::Canceled,
                ..
            }] => assert_eq!(waypoints.len(), 3),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn bad_goals_end_with_the_load_code_or_unknown() {
        let (mut s, _) = session();
        let missing = PathBuf::from("/nonexistent/tree.xml");
        let e = ends(&s.on_goal(req(1, TO_POSE, vec![pose(1.0, 0.0)], &missing), 0));
        assert!(
            matches!(&e[..], [(_, End::Aborted(9001, m))] if m.contains("does not exist")),
            "{e:?}"
        );
        let broken = tree_file("broken", "<NoSuchNode/>");
        let e = ends(&s.on_goal(req(2, THROUGH, vec![pose(1.0, 0.0)], &broken), 0));
        assert!(
            matches!(&e[..], [(_, End::Aborted(9101, m))] if m.contains("failed to load")),
            "{e:?}"
        );
        let e = ends(&s.on_goal(req(3, TO_POSE, vec![], &broken), 0));
        assert!(matches!(&e[..], [(_, End::Aborted(9000, _))]), "{e:?}");
        assert_eq!(s.active_goal(), None);
    }

    #[test]
    fn shutdown_aborts_the_running_goal() {
        let (mut s, _) = session();
        let t = tree_file("hold3", "<Sleep msec=\"100000\"/>");
        s.on_goal(req(1, THROUGH, vec![pose(1.0, 0.0)], &t), 0);
        let out = s.shutdown();
        let e = ends(&out);
        assert!(
            matches!(&e[..], [(_, End::Aborted(9100, m))] if m.contains("shutting down")),
            "{e:?}"
        );
        assert!(s.shutdown().is_empty());
    }

    #[test]
    fn distance_follows_the_path_when_it_leads_to_the_goal() {
        let path = [pose(0.0, 0.0), pose(0.0, 1.0), pose(1.0, 1.0)];
        assert!((path_remaining(&pose(0.0, 0.0), &pose(1.0, 1.0), Some(&path)) - 2.0).abs() < 1e-9);
        // a path for another goal is ignored
        assert!((path_remaining(&pose(0.0, 0.0), &pose(3.0, 4.0), Some(&path)) - 5.0).abs() < 1e-9);
    }
}
