//! The action server every omninav node serves its actions with: a stream of accepted goals
//! (a filter may reject them with a reason), cancel requests, feedback, and results that can
//! never block the node.
//!
//! One task per server owns ros2-client's `ActionServer` and the goals' states: it answers goal
//! requests (a duplicate goal id gets the same answer again), cancel requests (every goal still
//! running that the request names goes CANCELING and the node hears [`ServerEvent::Cancel`]; the
//! answer is sent before the node can end the goal), and result requests (answered at once when
//! the goal has ended, else when it ends; any number of requests per goal; an unknown goal gets
//! status UNKNOWN as rcl_action answers). Results are kept [`RESULT_KEEP`] (at most
//! [`MAX_ENDED`] ended goals), as rcl's `result_timeout`. `/status` lists every goal that is
//! running or kept. The node talks to that task through channels only, so nothing it does waits
//! for a client: [`GoalHandle::finish`] returns at once, even when the client never asks for the
//! result. A goal whose handle is dropped unfinished ends ABORTED with a default result.
//!
//! ```no_run
//! # async fn demo(rt: &mut ros_node::NodeRuntime) -> Result<(), ros_node::RuntimeError> {
//! use interfaces::omninav_msgs::{ReachPose, ReachPoseResult};
//! use ros_node::action_server::{GoalEnd, ServerEvent};
//! let mut server = rt.action_server::<ReachPose>("reach_pose")?;
//! while let Some(event) = server.next().await {
//!     match event {
//!         ServerEvent::Goal(handle, _goal) => handle.finish(GoalEnd::Succeeded, ReachPoseResult::default()),
//!         ServerEvent::Cancel(_id) => {} // end that goal CANCELED
//!     }
//! }
//! # Ok(()) }
//! ```

use crate::clock::RosClock;
use crate::readiness::Readiness;
use crate::reply::reply_or_log;
use interfaces::{GoalId, GoalInfo, GoalStatusEnum, RosAction};
use ros2_client::action::{
    CancelGoalRequest, CancelGoalResponse, GetResultResponse, SendGoalRequest, SendGoalResponse,
};
use ros2_client::action_msgs::{CancelGoalResponseEnum, GoalStatus, GoalStatusArray};
use ros2_client::builtin_interfaces::Time;
use ros2_client::service::RmwRequestId;
use std::collections::BTreeMap;
use std::time::{Duration, Instant};
use tokio::sync::mpsc;
use tokio::task::JoinHandle;

/// How long an ended goal's result is kept for result requests (rcl's `result_timeout` default
/// is 15 min; Nav2 clients ask for the result as soon as the goal is accepted).
pub const RESULT_KEEP: Duration = Duration::from_secs(300);
/// At most this many ended goals are kept (the oldest go first).
pub const MAX_ENDED: usize = 64;

/// ros2-client's action server of action `A`.
type Inner<A> =
    ros2_client::action::ActionServer<<A as RosAction>::Goal, <A as RosAction>::Result, <A as RosAction>::Feedback>;

/// Decides whether a goal is accepted: `Err(reason)` rejects it (the reason is logged; the
/// action protocol has no field for it).
pub type GoalFilter<A> = Box<dyn Fn(&<A as RosAction>::Goal) -> Result<(), String> + Send>;

/// How a goal ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GoalEnd {
    /// SUCCEEDED.
    Succeeded,
    /// ABORTED.
    Aborted,
    /// CANCELED (after a cancel request, or as the server decides).
    Canceled,
}

impl GoalEnd {
    fn status(self) -> GoalStatusEnum {
        match self {
            GoalEnd::Succeeded => GoalStatusEnum::Succeeded,
            GoalEnd::Aborted => GoalStatusEnum::Aborted,
            GoalEnd::Canceled => GoalStatusEnum::Canceled,
        }
    }
}

/// What the node hears from its server.
pub enum ServerEvent<A: RosAction>
where
    A::Result: Default,
{
    /// A goal was accepted (its client already has the answer) and is executing.
    Goal(GoalHandle<A>, A::Goal),
    /// A cancel request named this running goal; it is CANCELING and its client has the
    /// answer. End it (usually [`GoalEnd::Canceled`]).
    Cancel(GoalId),
}

enum Cmd<A: RosAction> {
    Feedback(GoalId, A::Feedback),
    Finish(GoalId, GoalEnd, A::Result),
    /// Handle what came before, then stop.
    Stop,
}

/// One accepted goal: feedback and its end go to the server task and never wait.
pub struct GoalHandle<A: RosAction>
where
    A::Result: Default,
{
    id: GoalId,
    cmds: mpsc::UnboundedSender<Cmd<A>>,
    ended: bool,
}

impl<A: RosAction> std::fmt::Debug for GoalHandle<A>
where
    A::Result: Default,
{
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GoalHandle").field("id", &self.id).finish()
    }
}

impl<A: RosAction> GoalHandle<A>
where
    A::Result: Default,
{
    /// The goal's id.
    pub fn id(&self) -> GoalId {
        self.id
    }

    /// Publishes feedback for this goal.
    pub fn feedback(&self, feedback: A::Feedback) {
        // Err: the server is gone (node shutting down): nobody to tell.
        let _ = self.cmds.send(Cmd::Feedback(self.id, feedback));
    }

    /// Ends the goal with `result`; its client gets it whenever it asks.
    pub fn finish(mut self, end: GoalEnd, result: A::Result) {
        self.ended = true;
        let _ = self.cmds.send(Cmd::Finish(self.id, end, result));
    }
}

impl<A: RosAction> Drop for GoalHandle<A>
where
    A::Result: Default,
{
    fn drop(&mut self) {
        if !self.ended {
            tracing::debug!("goal {:?} dropped without a result: ABORTED", self.id);
            let _ = self
                .cmds
                .send(Cmd::Finish(self.id, GoalEnd::Aborted, A::Result::default()));
        }
    }
}

/// A running action server; dropping it leaves the graph.
pub struct ActionServer<A: RosAction>
where
    A::Result: Default,
{
    name: String,
    events: mpsc::UnboundedReceiver<ServerEvent<A>>,
    cmds: mpsc::UnboundedSender<Cmd<A>>,
    task: Option<JoinHandle<()>>,
}

impl<A: RosAction> std::fmt::Debug for ActionServer<A>
where
    A::Result: Default,
{
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ActionServer").field("name", &self.name).finish()
    }
}

impl<A: RosAction + 'static> ActionServer<A>
where
    A::Result: Default,
{
    /// Starts the server task on `inner` (created by [`crate::NodeRuntime::action_server`]).
    pub(crate) fn start(
        name: String,
        mut inner: Inner<A>,
        filter: GoalFilter<A>,
        clock: RosClock,
    ) -> std::io::Result<Self> {
        let ready = Readiness::new()?;
        ready.register(inner.goal_server(), 0)?;
        ready.register(inner.cancel_server(), 1)?;
        ready.register(inner.result_server(), 2)?;
        let (events_tx, events) = mpsc::unbounded_channel();
        let (cmds_tx, cmds) = mpsc::unbounded_channel();
        let task = Task {
            name: name.clone(),
            inner,
            goals: BTreeMap::new(),
            filter,
            clock,
            events: events_tx,
            cmds_tx: cmds_tx.clone(),
        };
        let task = tokio::spawn(task.run(ready, cmds));
        Ok(ActionServer {
            name,
            events,
            cmds: cmds_tx,
            task: Some(task),
        })
    }

    /// The next goal or cancel; `None` once the server task ended (it does not on its own).
    pub async fn next(&mut self) -> Option<ServerEvent<A>> {
        self.events.recv().await
    }

    /// The action's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Sends what the goals' handles already sent (results of goals ended just before), then
    /// leaves the graph; waits at most one second.
    pub async fn close(mut self) {
        let _ = self.cmds.send(Cmd::Stop);
        if let Some(task) = self.task.take() {
            let _ = tokio::time::timeout(Duration::from_secs(1), task).await;
        }
    }
}

impl<A: RosAction> Drop for ActionServer<A>
where
    A::Result: Default,
{
    fn drop(&mut self) {
        if let Some(task) = &self.task {
            task.abort();
        }
    }
}

struct Goal<R> {
    status: GoalStatusEnum,
    accepted: Time,
    result: Option<R>,
    /// Result requests waiting for the end.
    waiting: Vec<RmwRequestId>,
    ended_at: Option<Instant>,
}

impl<R> Goal<R> {
    fn running(&self) -> bool {
        matches!(
            self.status,
            GoalStatusEnum::Accepted | GoalStatusEnum::Executing | GoalStatusEnum::Canceling
        )
    }
}

struct Task<A: RosAction>
where
    A::Result: Default,
{
    name: String,
    inner: Inner<A>,
    goals: BTreeMap<GoalId, Goal<A::Result>>,
    filter: GoalFilter<A>,
    clock: RosClock,
    events: mpsc::UnboundedSender<ServerEvent<A>>,
    /// Handed to each goal's handle.
    cmds_tx: mpsc::UnboundedSender<Cmd<A>>,
}

/// The goal info of a cancel request. ros2-client keeps the field to itself (its own server reads
/// it), so it is read back through the request's serde form: the struct has that one field.
fn cancel_goal_info(req: &CancelGoalRequest) -> Result<GoalInfo, serde_json::Error> {
    #[derive(serde::Deserialize)]
    struct Mirror {
        goal_info: GoalInfo,
    }
    Ok(serde_json::from_value::<Mirror>(serde_json::to_value(req)?)?.goal_info)
}

/// Most samples taken from one reader in a row before the others get their turn.
const BURST: usize = 256;

impl<A: RosAction> Task<A>
where
    A::Result: Default,
{
    async fn run(mut self, mut ready: Readiness, mut cmds: mpsc::UnboundedReceiver<Cmd<A>>) {
        let mut expiry = tokio::time::interval(Duration::from_secs(1));
        expiry.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
        // Requests that arrived before the readers were registered.
        self.drain();
        loop {
            tokio::select! {
                r = ready.wait() => {
                    if let Err(e) = r {
                        tracing::error!("{}: waiting for requests failed, the server stops: {e}", self.name);
                        return;
                    }
                    self.drain();
                }
                c = cmds.recv() => match c {
                    Some(Cmd::Stop) | None => return,
                    Some(c) => self.on_cmd(c),
                },
                _ = expiry.tick() => self.expire(),
            }
        }
    }

    fn drain(&mut self) {
        loop {
            let mut any = false;
            for _ in 0..BURST {
                match self.inner.receive_goal() {
                    Ok(Some((id, req))) => {
                        any = true;
                        self.on_goal(id, req);
                    }
                    Ok(None) => break,
                    Err(e) => tracing::warn!("{}: unreadable goal request dropped: {e}", self.name),
                }
            }
            for _ in 0..BURST {
                match self.inner.receive_cancel_request() {
                    Ok(Some((id, req))) => {
                        any = true;
                        self.on_cancel(id, req);
                    }
                    Ok(None) => break,
                    Err(e) => tracing::warn!("{}: unreadable cancel request dropped: {e}", self.name),
                }
            }
            for _ in 0..BURST {
                match self.inner.receive_result_request() {
                    Ok(Some((id, req))) => {
                        any = true;
                        self.on_result_request(id, req.goal_id);
                    }
                    Ok(None) => break,
                    Err(e) => tracing::warn!("{}: unreadable result request dropped: {e}", self.name),
                }
            }
            if !any {
                return;
            }
        }
    }

    fn now(&self) -> Time {
        self.clock.now().into()
    }

    fn on_goal(&mut self, id: RmwRequestId, req: SendGoalRequest<A::Goal>) {
        let what = format!("{} goal", self.name);
        if let Some(g) = self.goals.get(&req.goal_id) {
            // A resent request: the same answer again.
            let stamp = g.accepted;
            reply_or_log(
                self.inner.goal_server(),
                id,
                SendGoalResponse { accepted: true, stamp },
                &what,
            );
            return;
        }
        let verdict = if self.events.is_closed() {
            Err("the node no longer serves this action".to_string())
        } else {
            (self.filter)(&req.goal)
        };
        let stamp = self.now();
        if let Err(reason) = verdict {
            tracing::warn!("{}: goal {:?} rejected: {reason}", self.name, req.goal_id);
            reply_or_log(
                self.inner.goal_server(),
                id,
                SendGoalResponse { accepted: false, stamp },
                &what,
            );
            return;
        }
        self.goals.insert(
            req.goal_id,
            Goal {
                status: GoalStatusEnum::Executing,
                accepted: stamp,
                result: None,
                waiting: Vec::new(),
                ended_at: None,
            },
        );
        self.publish_status();
        reply_or_log(
            self.inner.goal_server(),
            id,
            SendGoalResponse { accepted: true, stamp },
            &what,
        );
        let handle = GoalHandle {
            id: req.goal_id,
            cmds: self.cmds_tx.clone(),
            ended: false,
        };
        if let Err(e) = self.events.send(ServerEvent::Goal(handle, req.goal)) {
            // The node stopped listening: the handle inside is dropped, which ends the goal.
            drop(e);
        }
    }

    fn on_cancel(&mut self, id: RmwRequestId, req: CancelGoalRequest) {
        let GoalInfo { goal_id, stamp } = match cancel_goal_info(&req) {
            Ok(info) => info,
            Err(e) => {
                tracing::warn!("{}: unreadable cancel request dropped: {e}", self.name);
                return;
            }
        };
        let by_id = goal_id != GoalId::ZERO;
        let by_stamp = stamp != Time::ZERO;
        let named = |gid: &GoalId, g: &Goal<A::Result>| {
            let id_match = by_id && *gid == goal_id;
            let stamp_match = by_stamp && g.accepted <= stamp;
            match (by_id, by_stamp) {
                (false, false) => true,
                _ => id_match || stamp_match,
            }
        };
        let canceling: Vec<GoalInfo> = self
            .goals
            .iter()
            .filter(|(gid, g)| g.running() && g.status != GoalStatusEnum::Canceling && named(gid, g))
            .map(|(gid, g)| GoalInfo {
                goal_id: *gid,
                stamp: g.accepted,
            })
            .collect();
        let return_code = if !canceling.is_empty() {
            CancelGoalResponseEnum::None
        } else if by_id && !self.goals.contains_key(&goal_id) {
            CancelGoalResponseEnum::UnknownGoal
        } else if by_id && self.goals.get(&goal_id).is_some_and(|g| !g.running()) {
            CancelGoalResponseEnum::GoalTerminated
        } else {
            CancelGoalResponseEnum::Rejected
        };
        for info in &canceling {
            if let Some(g) = self.goals.get_mut(&info.goal_id) {
                g.status = GoalStatusEnum::Canceling;
            }
        }
        if !canceling.is_empty() {
            self.publish_status();
        }
        let what = format!("{} cancel", self.name);
        let ids: Vec<GoalId> = canceling.iter().map(|i| i.goal_id).collect();
        reply_or_log(
            self.inner.cancel_server(),
            id,
            CancelGoalResponse {
                return_code,
                goals_canceling: canceling,
            },
            &what,
        );
        for gid in ids {
            let _ = self.events.send(ServerEvent::Cancel(gid));
        }
    }

    fn on_result_request(&mut self, id: RmwRequestId, goal_id: GoalId) {
        let what = format!("{} result", self.name);
        match self.goals.get_mut(&goal_id) {
            Some(g) => match &g.result {
                Some(r) => {
                    let response = GetResultResponse {
                        status: g.status,
                        result: r.clone(),
                    };
                    reply_or_log(self.inner.result_server(), id, response, &what);
                }
                None => g.waiting.push(id),
            },
            None => {
                let response = GetResultResponse {
                    status: GoalStatusEnum::Unknown,
                    result: A::Result::default(),
                };
                reply_or_log(self.inner.result_server(), id, response, &what);
            }
        }
    }

    fn on_cmd(&mut self, cmd: Cmd<A>) {
        match cmd {
            Cmd::Feedback(id, feedback) => {
                if self.goals.get(&id).is_some_and(Goal::running) {
                    if let Err(e) = self.inner.send_feedback(id, feedback) {
                        tracing::debug!("{}: feedback not published: {e}", self.name);
                    }
                }
            }
            Cmd::Stop => {}
            Cmd::Finish(id, end, result) => {
                let Some(g) = self.goals.get_mut(&id).filter(|g| g.running()) else {
                    tracing::debug!("{}: goal {id:?} already ended", self.name);
                    return;
                };
                g.status = end.status();
                g.ended_at = Some(Instant::now());
                let waiting = std::mem::take(&mut g.waiting);
                let status = g.status;
                g.result = Some(result.clone());
                self.publish_status();
                let what = format!("{} result", self.name);
                for req in waiting {
                    let response = GetResultResponse {
                        status,
                        result: result.clone(),
                    };
                    reply_or_log(self.inner.result_server(), req, response, &what);
                }
            }
        }
    }

    /// Forgets ended goals older than [`RESULT_KEEP`] and all but the [`MAX_ENDED`] newest.
    fn expire(&mut self) {
        let mut ended: Vec<(Instant, GoalId)> = self
            .goals
            .iter()
            .filter_map(|(id, g)| g.ended_at.map(|t| (t, *id)))
            .collect();
        ended.sort();
        let surplus = ended.len().saturating_sub(MAX_ENDED);
        let before = self.goals.len();
        for (i, (t, id)) in ended.into_iter().enumerate() {
            if i < surplus || t.elapsed() > RESULT_KEEP {
                self.goals.remove(&id);
            }
        }
        if self.goals.len() != before {
            self.publish_status();
        }
    }

    fn publish_status(&self) {
        let status_list = self
            .goals
            .iter()
            .map(|(id, g)| GoalStatus {
                goal_info: GoalInfo {
                    goal_id: *id,
                    stamp: g.accepted,
                },
                status: g.status,
            })
            .collect();
        if let Err(e) = self.inner.send_goal_statuses(GoalStatusArray { status_list }) {
            tracing::warn!("{}: status not published: {e}", self.name);
        }
    }
}
