//! The action client every omninav client sends goals with ([`GoalClient`]): a goal request is
//! sent again every [`RESEND_AFTER`] until it is acknowledged or its deadline passes (a request
//! written before the server's reader matched ours is lost on a volatile topic, and
//! ros2-client's service wait only sees our side), results are requested again with a growing
//! pause while unanswered, every call has a timeout, and calls on one ros2-client service client
//! never overlap (concurrent calls steal each other's responses), so a lost or timed-out request
//! never poisons the client: the next one is answered.

use crate::runtime::{ActionClientOf, NodeRuntime};
use crate::service::{call_resending, CallError};
use futures::StreamExt;
use interfaces::{GoalId, GoalStatusEnum, RosAction};
use ros2_client::action::CancelGoalResponse;
use std::time::{Duration, Instant};
use thiserror::Error;
use tokio::sync::Mutex;

pub use crate::service::RESEND_AFTER;
/// The longest pause between two result requests for one goal.
pub const RESULT_RESEND_MAX: Duration = Duration::from_secs(5);

/// Why an action call did not give an answer.
#[derive(Debug, Clone, Error, PartialEq, Eq)]
pub enum ActionError {
    /// No answer in time (server absent, silent or lost).
    #[error("{action}: no answer to the {what} within {after:?}")]
    Timeout {
        /// The action name.
        action: String,
        /// What was asked (`goal request`, `result`, `cancel`).
        what: &'static str,
        /// The deadline.
        after: Duration,
    },
    /// The server rejected the goal.
    #[error("{action}: goal rejected by the action server")]
    Rejected {
        /// The action name.
        action: String,
    },
    /// The request could not be written or the answer not read.
    #[error("{action}: {what}: {reason}")]
    Transport {
        /// The action name.
        action: String,
        /// What failed.
        what: &'static str,
        /// ros2-client's message.
        reason: String,
    },
}

/// A typed action client of action `A` (one ros2-client client, calls serialized per service).
pub struct GoalClient<A: RosAction> {
    client: ActionClientOf<A>,
    name: String,
    goal_lock: Mutex<()>,
    result_lock: Mutex<()>,
    cancel_lock: Mutex<()>,
}

impl<A: RosAction> std::fmt::Debug for GoalClient<A> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GoalClient").field("action", &self.name).finish()
    }
}

impl<A: RosAction> GoalClient<A> {
    /// A client of the action `name` (resolved with the node's namespace and remaps).
    pub fn new(rt: &mut NodeRuntime, name: &str) -> Result<Self, crate::RuntimeError> {
        let client = rt.action_client::<A>(name)?;
        Ok(GoalClient {
            name: rt.resolve(name)?,
            client,
            goal_lock: Mutex::new(()),
            result_lock: Mutex::new(()),
            cancel_lock: Mutex::new(()),
        })
    }

    /// The resolved action name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// ros2-client's client (graph queries; the calls go through the methods here).
    pub fn raw(&self) -> &ActionClientOf<A> {
        &self.client
    }

    /// True when the server is discovered: its status and feedback publishers matched ours.
    pub fn server_present(&self, rt: &NodeRuntime) -> bool {
        self.client.status_subscription().get_publisher_count(rt.node()) > 0
            && self.client.feedback_subscription().get_publisher_count(rt.node()) > 0
    }

    /// Waits until the server's goal, result and cancel services are matched (sliced graph
    /// waits), at most `timeout`. A goal sent before that is resent anyway; waiting first keeps a
    /// slow first answer from being taken for a lost request (and the goal from being sent twice).
    pub async fn wait_for_server(&self, rt: &NodeRuntime, timeout: Duration) -> Result<(), crate::RuntimeError> {
        let deadline = Instant::now() + timeout;
        let left = || deadline.saturating_duration_since(Instant::now());
        rt.wait_for_service(self.client.goal_client(), left()).await?;
        rt.wait_for_service(self.client.result_client(), left()).await?;
        rt.wait_for_service(self.client.cancel_client(), left()).await
    }

    fn transport(&self, what: &'static str) -> impl Fn(String) -> ActionError + '_ {
        move |reason| ActionError::Transport {
            action: self.name.clone(),
            what,
            reason,
        }
    }

    fn call_error(&self, what: &'static str, timeout: Duration) -> impl Fn(CallError) -> ActionError + '_ {
        move |e| match e {
            CallError::Timeout => ActionError::Timeout {
                action: self.name.clone(),
                what,
                after: timeout,
            },
            CallError::Write(reason) | CallError::Read(reason) => self.transport(what)(reason),
        }
    }

    /// Sends `goal`, again every [`RESEND_AFTER`] while unanswered (each time as a new goal: a
    /// foreign server refuses a repeated goal id), until accepted, rejected, or `timeout`.
    /// Returns the id of the accepted goal.
    pub async fn send_goal(&self, goal: A::Goal, timeout: Duration) -> Result<GoalId, ActionError> {
        let _one = self.goal_lock.lock().await;
        // A new goal id each time: a foreign server refuses a repeated one.
        let send = || self.client.send_goal(goal.clone()).map_err(|e| e.to_string());
        let (goal_id, response) = call_resending(self.client.goal_client(), timeout, send)
            .await
            .map_err(self.call_error("goal request", timeout))?;
        if response.accepted {
            Ok(goal_id)
        } else {
            Err(ActionError::Rejected {
                action: self.name.clone(),
            })
        }
    }

    /// The result of goal `id`, with `on_feedback` called for each feedback message meanwhile;
    /// the request is sent again after 0.5 s, 1 s, 2 s, ... ([`RESULT_RESEND_MAX`] at most)
    /// while unanswered. `timeout`: `None` waits as long as the goal runs.
    pub async fn result(
        &self,
        id: GoalId,
        timeout: Option<Duration>,
        mut on_feedback: impl FnMut(A::Feedback),
    ) -> Result<(GoalStatusEnum, A::Result), ActionError> {
        let _one = self.result_lock.lock().await;
        let start = Instant::now();
        let mut feedback = std::pin::pin!(self.client.feedback_stream(id));
        let mut pause = Duration::from_millis(500);
        let mut feedback_live = true;
        loop {
            let req_id = self
                .client
                .request_result(id)
                .map_err(|e| self.transport("result request")(e.to_string()))?;
            let sent = Instant::now();
            let response = self.client.result_client().async_receive_response(req_id);
            let mut response = std::pin::pin!(response);
            loop {
                let slice_end = sent + pause;
                let until = match timeout {
                    Some(t) => slice_end.min(start + t),
                    None => slice_end,
                };
                let left = until.saturating_duration_since(Instant::now());
                tokio::select! {
                    r = &mut response => {
                        return match r {
                            Ok(r) => Ok((r.status, r.result)),
                            Err(e) => Err(self.transport("result response")(e.to_string())),
                        };
                    }
                    fb = feedback.next(), if feedback_live => {
                        match fb {
                            Some(Ok(fb)) => on_feedback(fb),
                            Some(Err(e)) => tracing::debug!("{}: feedback: {e}", self.name),
                            None => feedback_live = false,
                        }
                        continue;
                    }
                    _ = tokio::time::sleep(left) => {}
                }
                if let Some(t) = timeout.filter(|t| start.elapsed() >= *t) {
                    return Err(ActionError::Timeout {
                        action: self.name.clone(),
                        what: "result",
                        after: t,
                    });
                }
                break; // resend
            }
            pause = (pause * 2).min(RESULT_RESEND_MAX);
        }
    }

    /// Asks the server to cancel goal `id` (sent again while unanswered, until `timeout`).
    pub async fn cancel(&self, id: GoalId, timeout: Duration) -> Result<CancelGoalResponse, ActionError> {
        let _one = self.cancel_lock.lock().await;
        let send = || self.client.cancel_goal(id).map(|r| (r, ())).map_err(|e| e.to_string());
        let ((), response) = call_resending(self.client.cancel_client(), timeout, send)
            .await
            .map_err(self.call_error("cancel", timeout))?;
        Ok(response)
    }
}
