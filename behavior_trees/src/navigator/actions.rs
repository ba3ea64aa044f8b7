//! The navigator generic over its action type (Nav2's `BehaviorTreeNavigator<ActionT>`):
//! [`NavigatorAction`] says what differs between NavigateToPose and NavigateThroughPoses (the
//! goal's poses, what is refused, the result and feedback messages), and one [`NavServer<A>`]
//! serves any of them.

use std::collections::BTreeMap;

use interfaces::geometry_msgs::PoseStamped;
use interfaces::nav2_msgs::{
    NavigateThroughPoses, NavigateThroughPosesFeedback, NavigateThroughPosesResult, NavigateToPose,
    NavigateToPoseFeedback, NavigateToPoseResult, WaypointStatus,
};
use interfaces::{GoalId, RosAction};
use params::Params;
use ros_node::{ActionServer, GoalEnd, GoalHandle, NodeRuntime, RuntimeError, ServerEvent};

use super::params::NavigatorParams;
use super::session::{End, GoalKind, GoalRequest, Output, Progress};

/// What one navigation action needs beyond the shared logic of the session.
pub trait NavigatorAction: RosAction<Result: Default> + 'static {
    /// Its kind, for the session.
    const KIND: GoalKind;
    /// The server's name (relative to the node).
    const SERVER: &'static str;
    /// The goal's poses and its `behavior_tree`.
    fn poses_and_tree(goal: Self::Goal) -> (Vec<PoseStamped>, String);
    /// Refuses a goal before it is accepted (the reason is logged): a wrong number of poses.
    /// Bad poses and frames are accepted and end ABORTED at once with their code.
    fn check(goal: &Self::Goal, params: &NavigatorParams) -> Result<(), String>;
    /// The result message.
    fn result(end: &End, waypoints: Vec<WaypointStatus>) -> Self::Result;
    /// The feedback message.
    fn feedback(progress: Progress, waypoints: Vec<WaypointStatus>) -> Self::Feedback;
}

fn code_and_msg(end: &End) -> (u16, String) {
    match end {
        End::Aborted(c, m) => (*c, m.clone()),
        End::Succeeded | End::Canceled => (0, String::new()),
    }
}

impl NavigatorAction for NavigateToPose {
    const KIND: GoalKind = GoalKind {
        name: "NavigateToPose",
        through: false,
        load_failed: NavigateToPoseResult::FAILED_TO_LOAD_BEHAVIOR_TREE,
        unknown: NavigateToPoseResult::UNKNOWN,
        tf_error: NavigateToPoseResult::TF_ERROR,
    };
    const SERVER: &'static str = "navigate_to_pose";

    fn poses_and_tree(goal: Self::Goal) -> (Vec<PoseStamped>, String) {
        (vec![goal.pose], goal.behavior_tree)
    }

    fn check(_goal: &Self::Goal, _params: &NavigatorParams) -> Result<(), String> {
        // A bad pose or frame is accepted and ends ABORTED at once with its code (the session).
        Ok(())
    }

    fn result(end: &End, _waypoints: Vec<WaypointStatus>) -> Self::Result {
        let (error_code, error_msg) = code_and_msg(end);
        NavigateToPoseResult { error_code, error_msg }
    }

    fn feedback(p: Progress, _waypoints: Vec<WaypointStatus>) -> Self::Feedback {
        NavigateToPoseFeedback {
            current_pose: p.current_pose,
            navigation_time: p.navigation_time,
            estimated_time_remaining: p.estimated_time_remaining,
            number_of_recoveries: p.number_of_recoveries,
            distance_remaining: p.distance_remaining_m as f32,
        }
    }
}

impl NavigatorAction for NavigateThroughPoses {
    const KIND: GoalKind = GoalKind {
        name: "NavigateThroughPoses",
        through: true,
        load_failed: NavigateThroughPosesResult::FAILED_TO_LOAD_BEHAVIOR_TREE,
        unknown: NavigateThroughPosesResult::UNKNOWN,
        tf_error: NavigateThroughPosesResult::TF_ERROR,
    };
    const SERVER: &'static str = "navigate_through_poses";

    fn poses_and_tree(goal: Self::Goal) -> (Vec<PoseStamped>, String) {
        (goal.poses.goals, goal.behavior_tree)
    }

    fn check(goal: &Self::Goal, params: &NavigatorParams) -> Result<(), String> {
        let n = goal.poses.goals.len();
        let max = usize::try_from(params.max_poses).unwrap_or(0);
        if n == 0 || n > max {
            return Err(format!(
                "a goal with {n} poses (1..={max} allowed, parameter max_poses)"
            ));
        }
        Ok(())
    }

    fn result(end: &End, waypoints: Vec<WaypointStatus>) -> Self::Result {
        let (error_code, error_msg) = code_and_msg(end);
        NavigateThroughPosesResult {
            error_code,
            error_msg,
            waypoint_statuses: waypoints,
        }
    }

    fn feedback(p: Progress, waypoints: Vec<WaypointStatus>) -> Self::Feedback {
        NavigateThroughPosesFeedback {
            current_pose: p.current_pose,
            navigation_time: p.navigation_time,
            estimated_time_remaining: p.estimated_time_remaining,
            number_of_recoveries: p.number_of_recoveries,
            distance_remaining: p.distance_remaining_m as f32,
            number_of_poses_remaining: p.number_of_poses_remaining,
            waypoint_statuses: waypoints,
        }
    }
}

/// What a server heard, for the session.
pub enum Incoming {
    /// An accepted goal.
    Goal(GoalRequest),
    /// A cancel of this goal (already answered).
    Cancel(GoalId),
}

/// The server of one navigation action and the handles of its running goals.
pub struct NavServer<A: NavigatorAction> {
    server: ActionServer<A>,
    handles: BTreeMap<GoalId, GoalHandle<A>>,
}

impl<A: NavigatorAction> NavServer<A> {
    /// Serves `A::SERVER` on `rt`, refusing what [`NavigatorAction::check`] refuses with the
    /// parameters current at the request.
    pub fn new(rt: &mut NodeRuntime, params: &Params<NavigatorParams>) -> Result<Self, RuntimeError> {
        let params = params.clone();
        let server = rt.action_server_with::<A>(A::SERVER, move |goal| A::check(goal, &params.read()))?;
        Ok(NavServer {
            server,
            handles: BTreeMap::new(),
        })
    }

    /// The next goal or cancel (`None`: the server stopped).
    pub async fn next(&mut self) -> Option<Incoming> {
        Some(match self.server.next().await? {
            ServerEvent::Goal(handle, goal) => {
                let id = handle.id();
                self.handles.insert(id, handle);
                let (poses, behavior_tree) = A::poses_and_tree(goal);
                Incoming::Goal(GoalRequest {
                    id,
                    kind: A::KIND,
                    poses,
                    behavior_tree,
                })
            }
            ServerEvent::Cancel(id) => Incoming::Cancel(id),
        })
    }

    /// Sends `out` when it is for one of this server's goals; false otherwise.
    pub fn deliver(&mut self, out: &Output) -> bool {
        match out {
            Output::End { id, end, waypoints } => {
                let Some(handle) = self.handles.remove(id) else {
                    return false;
                };
                let status = match end {
                    End::Succeeded => GoalEnd::Succeeded,
                    End::Aborted(..) => GoalEnd::Aborted,
                    End::Canceled => GoalEnd::Canceled,
                };
                handle.finish(status, A::result(end, waypoints.clone()));
                true
            }
            Output::Feedback {
                id,
                progress,
                waypoints,
            } => {
                let Some(handle) = self.handles.get(id) else {
                    return false;
                };
                handle.feedback(A::feedback(progress.clone(), waypoints.clone()));
                true
            }
            Output::StopRobot => false,
        }
    }

    /// Leaves the graph after sending what the goals' handles sent.
    pub async fn close(self) {
        drop(self.handles);
        self.server.close().await;
    }
}
