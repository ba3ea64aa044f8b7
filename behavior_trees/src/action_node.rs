//! The generic BT leaf over a ROS 2 action (Nav2's `BtActionNode`, done once for every action
//! type): [`RosActionNode<L>`] sends the goal built from the ports on start, stays RUNNING while
//! a tokio task drives the ros2-client futures (the tick only drains a channel with `try_recv`),
//! re-sends when the goal built from the ports changes, cancels on halt, fails with the leaf's
//! timeout code when the server does not acknowledge within `server_timeout`, and writes
//! `error_code_id` / `error_msg`.
//!
//! A concrete leaf implements [`ActionLeaf`]: its action type, XML ID, default server name, its
//! own ports, goal-from-ports, result-to-ports and error-code extraction.
//!
//! Goal lifecycle (one tokio task per goal, see `goal_worker`), on `ros_node`'s
//! [`GoalClient`]:
//! 1. wait until the server is discovered (status and feedback publishers matched);
//! 2. send the goal, resent while unanswered ([`GoalClient::send_goal`]); 1 and 2 together at
//!    most `server_timeout`;
//! 3. accepted: request the result, forward feedback; every [`LIVENESS_PERIOD`] check that the
//!    server is still discovered (a dead server fails the leaf with the timeout code instead of
//!    leaving it RUNNING forever);
//! 4. halt: the task cancels the goal (waiting for the acknowledgement first when the goal was
//!    still unacknowledged), then ends. A re-send drops the old task's command channel: the old
//!    goal is abandoned to the server's preemption, as Nav2 does.
//!
//! Every leaf instance owns its client, so its calls never wait behind another leaf's.

use std::marker::PhantomData;
use std::sync::Arc;
use std::time::{Duration, Instant};

use bt_runtime::ports::{input_port, output_port};
use bt_runtime::{NodeStatus, PortSpec, PortValue, StatefulAction, TickContext, TickError};
use interfaces::{GoalId, GoalStatusEnum, RosAction};
use ros_node::{ActionError, GoalClient};
use tokio::sync::{mpsc, oneshot};

use crate::ros::RosLink;
use crate::types::Millis;

/// Default `server_timeout` when neither the port nor the blackboard `server_timeout` is set.
pub const DEFAULT_SERVER_TIMEOUT: Duration = Duration::from_millis(1000);
/// How often a running goal checks that its server is still discovered.
pub const LIVENESS_PERIOD: Duration = Duration::from_millis(100);

/// An error code and message for `error_code_id` / `error_msg`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LeafError {
    /// Nav2-style code (0 = none).
    pub code: u16,
    /// Text.
    pub msg: String,
}

/// What a concrete action leaf provides.
pub trait ActionLeaf: Send + Default + 'static {
    /// The ROS action.
    type Action: RosAction<Goal: PartialEq>;
    /// XML ID.
    const ID: &'static str;
    /// Default of the `server_name` port.
    const DEFAULT_SERVER_NAME: &'static str;
    /// Written to `error_code_id` when the server is absent / does not acknowledge in time.
    const TIMEOUT_CODE: u16;
    /// Written when the goal is rejected or the transport fails.
    const UNKNOWN_CODE: u16;
    /// The leaf's own ports (the generic ones are added by [`ports_of`]).
    fn own_ports() -> Vec<PortSpec>;
    /// Builds the goal from the input ports (Nav2's `on_tick`). `Err` = FAILURE without sending.
    fn goal_from_ports(&mut self, ctx: &TickContext<'_>) -> Result<<Self::Action as RosAction>::Goal, LeafError>;
    /// The result's error code and message.
    fn result_error(result: &<Self::Action as RosAction>::Result) -> LeafError;
    /// SUCCEEDED: write outputs (Nav2's `on_success`). Default: SUCCESS.
    fn on_success(
        &mut self,
        _ctx: &mut TickContext<'_>,
        _result: &<Self::Action as RosAction>::Result,
    ) -> Result<NodeStatus, TickError> {
        Ok(NodeStatus::Success)
    }
    /// Feedback arrived (Nav2's `on_wait_for_result`).
    fn on_feedback(&mut self, _ctx: &mut TickContext<'_>, _feedback: &<Self::Action as RosAction>::Feedback) {}
}

/// The generic ports every action leaf has: `server_name`, `server_timeout`, `error_code_id`, `error_msg`.
pub fn generic_ports(default_server: &'static str) -> Vec<PortSpec> {
    vec![
        input_port::<String>("server_name")
            .default_value(default_server)
            .describe("Action server name"),
        input_port::<Millis>("server_timeout")
            .default_value("{server_timeout}")
            .describe("Time (ms) for the server to acknowledge the goal, discovery included"),
        output_port::<u16>("error_code_id").describe("The error code of the action (0 = none)"),
        output_port::<String>("error_msg").describe("The error message of the action"),
    ]
}

/// All ports of leaf `L` (its own, then the generic ones). Leaked once per call: call it at
/// registration time only.
pub fn ports_of<L: ActionLeaf>() -> &'static [PortSpec] {
    let mut v = L::own_ports();
    v.extend(generic_ports(L::DEFAULT_SERVER_NAME));
    Box::leak(v.into_boxed_slice())
}

/// Writes an output only when the XML bound it to a blackboard entry (Nav2 ignores unbound outputs).
pub fn set_output_if_bound<T: PortValue>(ctx: &mut TickContext<'_>, port: &str, value: T) -> Result<(), TickError> {
    if ctx.port_entry(port).is_some() {
        ctx.set_output(port, value)?;
    }
    Ok(())
}

/// Writes `error_code_id` and `error_msg` (when bound).
pub fn write_error(ctx: &mut TickContext<'_>, code: u16, msg: &str) -> Result<(), TickError> {
    set_output_if_bound(ctx, "error_code_id", code)?;
    set_output_if_bound(ctx, "error_msg", msg.to_string())
}

/// `server_timeout` of a node: the port, else the blackboard's `server_timeout`, else the default.
pub fn server_timeout(ctx: &TickContext<'_>) -> Result<Duration, TickError> {
    if let Some(m) = ctx.try_input::<Millis>("server_timeout")? {
        return Ok(m.0);
    }
    Ok(ctx
        .blackboard()
        .get::<Millis>(0, "server_timeout")
        .map_or(DEFAULT_SERVER_TIMEOUT, |m| m.0))
}

/// What the goal task reports to the leaf.
enum Event<A: RosAction> {
    Sent(GoalId),
    Accepted,
    Rejected,
    Feedback(A::Feedback),
    Result(GoalStatusEnum, A::Result),
    Timeout(String),
    Lost,
    Failed(String),
}

/// A goal in flight.
struct InFlight<A: RosAction> {
    events: mpsc::UnboundedReceiver<Event<A>>,
    /// Sending `()` cancels the goal; dropping it abandons the goal (the task ends quietly).
    cancel: Option<oneshot::Sender<()>>,
    goal_id: Option<GoalId>,
}

/// The generic action leaf.
pub struct RosActionNode<L: ActionLeaf> {
    leaf: L,
    ros: Option<RosLink>,
    client: Option<(String, Arc<GoalClient<L::Action>>)>,
    sent_goal: Option<<L::Action as RosAction>::Goal>,
    in_flight: Option<InFlight<L::Action>>,
    _marker: PhantomData<L>,
}

impl<L: ActionLeaf> RosActionNode<L> {
    /// A leaf talking through `ros` (`None`: every start fails with a clear message; for
    /// factories that only check trees).
    pub fn new(ros: Option<RosLink>) -> Self {
        RosActionNode {
            leaf: L::default(),
            ros,
            client: None,
            sent_goal: None,
            in_flight: None,
            _marker: PhantomData,
        }
    }

    fn client_for(&mut self, ctx: &TickContext<'_>) -> Result<Arc<GoalClient<L::Action>>, LeafError> {
        let name = ctx
            .try_input::<String>("server_name")
            .map_err(|e| LeafError {
                code: L::UNKNOWN_CODE,
                msg: e.to_string(),
            })?
            .unwrap_or_else(|| L::DEFAULT_SERVER_NAME.to_string());
        if let Some((n, c)) = &self.client {
            if *n == name {
                return Ok(c.clone());
            }
        }
        let Some(ros) = &self.ros else {
            return Err(LeafError {
                code: L::UNKNOWN_CODE,
                msg: format!("{}: no ROS link (tree built for checking only)", L::ID),
            });
        };
        let c = ros.action_client::<L::Action>(&name).map_err(|e| LeafError {
            code: L::UNKNOWN_CODE,
            msg: format!("action client {name}: {e}"),
        })?;
        self.client = Some((name, c.clone()));
        Ok(c)
    }

    fn fail(&mut self, ctx: &mut TickContext<'_>, e: &LeafError) -> Result<NodeStatus, TickError> {
        tracing::debug!("{} failed: {} ({})", ctx.path(), e.msg, e.code);
        self.in_flight = None;
        self.sent_goal = None;
        write_error(ctx, e.code, &e.msg)?;
        Ok(NodeStatus::Failure)
    }

    fn send(&mut self, ctx: &mut TickContext<'_>, goal: <L::Action as RosAction>::Goal) -> Result<(), LeafError> {
        let client = self.client_for(ctx)?;
        let timeout = server_timeout(ctx).map_err(|e| LeafError {
            code: L::UNKNOWN_CODE,
            msg: e.to_string(),
        })?;
        let Some(ros) = self.ros.clone() else {
            return Err(LeafError {
                code: L::UNKNOWN_CODE,
                msg: "no ROS link".into(),
            });
        };
        let (tx, rx) = mpsc::unbounded_channel();
        let (ctx_tx, ctx_rx) = oneshot::channel();
        let handle = ros.handle().clone();
        handle.spawn(goal_worker::<L::Action>(ros, client, goal.clone(), timeout, tx, ctx_rx));
        // Dropping the previous in-flight goal abandons it (the server preempts it).
        self.in_flight = Some(InFlight {
            events: rx,
            cancel: Some(ctx_tx),
            goal_id: None,
        });
        self.sent_goal = Some(goal);
        Ok(())
    }

    fn poll(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        loop {
            let Some(f) = self.in_flight.as_mut() else {
                return self.fail(
                    ctx,
                    &LeafError {
                        code: L::UNKNOWN_CODE,
                        msg: "no goal in flight".into(),
                    },
                );
            };
            let ev = match f.events.try_recv() {
                Ok(ev) => ev,
                Err(mpsc::error::TryRecvError::Empty) => return Ok(NodeStatus::Running),
                Err(mpsc::error::TryRecvError::Disconnected) => {
                    return self.fail(
                        ctx,
                        &LeafError {
                            code: L::UNKNOWN_CODE,
                            msg: "goal task ended without a result".into(),
                        },
                    )
                }
            };
            match ev {
                Event::Sent(id) => f.goal_id = Some(id),
                Event::Accepted => {}
                Event::Feedback(fb) => self.leaf.on_feedback(ctx, &fb),
                Event::Rejected => {
                    return self.fail(
                        ctx,
                        &LeafError {
                            code: L::UNKNOWN_CODE,
                            msg: format!("{}: goal was rejected by the action server", L::ID),
                        },
                    )
                }
                Event::Timeout(what) => {
                    return self.fail(
                        ctx,
                        &LeafError {
                            code: L::TIMEOUT_CODE,
                            msg: what,
                        },
                    )
                }
                Event::Lost => {
                    return self.fail(
                        ctx,
                        &LeafError {
                            code: L::TIMEOUT_CODE,
                            msg: format!("{}: action server lost while running", L::ID),
                        },
                    )
                }
                Event::Failed(msg) => {
                    return self.fail(
                        ctx,
                        &LeafError {
                            code: L::UNKNOWN_CODE,
                            msg,
                        },
                    )
                }
                Event::Result(status, result) => {
                    self.in_flight = None;
                    self.sent_goal = None;
                    return match status {
                        GoalStatusEnum::Succeeded => {
                            write_error(ctx, 0, "")?;
                            self.leaf.on_success(ctx, &result)
                        }
                        GoalStatusEnum::Canceled => {
                            // Nav2's on_cancelled: SUCCESS (canceled from outside the tree).
                            let e = L::result_error(&result);
                            write_error(ctx, e.code, &e.msg)?;
                            Ok(NodeStatus::Success)
                        }
                        _ => {
                            let mut e = L::result_error(&result);
                            if e.code == 0 {
                                e = LeafError {
                                    code: L::UNKNOWN_CODE,
                                    msg: format!("goal ended with status {status:?}"),
                                };
                            }
                            self.fail(ctx, &e)
                        }
                    };
                }
            }
        }
    }
}

impl<L: ActionLeaf> StatefulAction for RosActionNode<L> {
    fn on_start(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let goal = match self.leaf.goal_from_ports(ctx) {
            Ok(g) => g,
            Err(e) => return self.fail(ctx, &e),
        };
        if let Err(e) = self.send(ctx, goal) {
            return self.fail(ctx, &e);
        }
        ctx.set_running();
        self.poll(ctx)
    }

    fn on_running(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        // Re-send when the goal built from the ports changed (Nav2's goal_updated_).
        if let Ok(goal) = self.leaf.goal_from_ports(ctx) {
            if self.sent_goal.as_ref() != Some(&goal) {
                tracing::debug!("{}: input goal changed, sending the new goal", ctx.path());
                if let Err(e) = self.send(ctx, goal) {
                    return self.fail(ctx, &e);
                }
            }
        }
        self.poll(ctx)
    }

    fn on_halted(&mut self, _ctx: &mut TickContext<'_>) {
        if let Some(mut f) = self.in_flight.take() {
            if let Some(c) = f.cancel.take() {
                let _ = c.send(());
            }
        }
        self.sent_goal = None;
    }
}

impl<L: ActionLeaf> Drop for RosActionNode<L> {
    fn drop(&mut self) {
        // A tree destroyed while a goal runs cancels it.
        if let Some(mut f) = self.in_flight.take() {
            if let Some(c) = f.cancel.take() {
                let _ = c.send(());
            }
        }
    }
}

/// Drives one goal: send (with resends), result, feedback, liveness, cancel.
async fn goal_worker<A: RosAction>(
    ros: RosLink,
    client: Arc<GoalClient<A>>,
    goal: A::Goal,
    timeout: Duration,
    tx: mpsc::UnboundedSender<Event<A>>,
    mut cancel: oneshot::Receiver<()>,
) {
    let name = client.name().to_string();
    let deadline = Instant::now() + timeout;
    // 1. Discovery (a goal sent before it is resent anyway, but a slow first answer would then
    //    send the goal twice).
    while !ros.action_server_present(&client) {
        if Instant::now() >= deadline {
            let _ = tx.send(Event::Timeout(format!(
                "action server {name} not available after {timeout:?}"
            )));
            return;
        }
        tokio::select! {
            _ = tokio::time::sleep(Duration::from_millis(5)) => {}
            _ = &mut cancel => return, // nothing was sent: nothing to cancel
        }
    }
    // 2. Send, resent while unanswered, until server_timeout.
    let mut cancel_requested = false;
    let sent = client.send_goal(goal, deadline.saturating_duration_since(Instant::now()));
    let mut sent = std::pin::pin!(sent);
    let goal_id = loop {
        tokio::select! {
            r = &mut sent => match r {
                Ok(id) => break id,
                Err(ActionError::Rejected { .. }) => {
                    let _ = tx.send(Event::Rejected);
                    return;
                }
                Err(ActionError::Timeout { .. }) => {
                    let _ = tx.send(Event::Timeout(format!(
                        "timed out after {timeout:?} waiting for action server {name} to acknowledge the goal"
                    )));
                    return;
                }
                Err(e) => {
                    let _ = tx.send(Event::Failed(e.to_string()));
                    return;
                }
            },
            r = &mut cancel, if !cancel_requested => {
                if r.is_err() {
                    return; // abandoned
                }
                // Halted before the acknowledgement: wait for it (bounded), then cancel.
                cancel_requested = true;
            }
        }
    };
    let _ = tx.send(Event::Sent(goal_id));
    if cancel_requested {
        send_cancel(&client, goal_id, timeout).await;
        return;
    }
    let _ = tx.send(Event::Accepted);
    // 3. Result, feedback, liveness.
    let feedback_tx = tx.clone();
    let result = client.result(goal_id, None, move |fb| {
        let _ = feedback_tx.send(Event::Feedback(fb));
    });
    let mut result = std::pin::pin!(result);
    let mut liveness = tokio::time::interval(LIVENESS_PERIOD);
    liveness.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    loop {
        tokio::select! {
            r = &mut result => {
                match r {
                    Ok((status, res)) => { let _ = tx.send(Event::Result(status, res)); }
                    Err(e) => { let _ = tx.send(Event::Failed(e.to_string())); }
                }
                return;
            }
            r = &mut cancel => {
                if r.is_ok() {
                    send_cancel(&client, goal_id, timeout).await;
                }
                return;
            }
            _ = liveness.tick() => {
                if !ros.action_server_present(&client) {
                    let _ = tx.send(Event::Lost);
                    return;
                }
            }
        }
    }
}

async fn send_cancel<A: RosAction>(client: &GoalClient<A>, goal_id: GoalId, timeout: Duration) {
    match client.cancel(goal_id, timeout.max(Duration::from_millis(200))).await {
        Ok(resp) => tracing::debug!("cancel of {goal_id:?} on {}: {:?}", client.name(), resp.return_code),
        Err(e) => tracing::warn!("cancel of a goal: {e}"),
    }
}
