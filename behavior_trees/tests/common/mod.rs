//! Test helpers: scripted ros2-client action servers on their own DDS Context (loopback), and a
//! tick loop that never sleeps inside the tick.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use bt_runtime::{NodeStatus, Tree};
use interfaces::{GoalId, RosAction};
use params::{NoParams, NodeConfig, NodeRuntime};
use ros2_client::action::GoalEndStatus;
use tokio::sync::{mpsc, oneshot};

/// What the fake server does with one goal.
pub enum Script<R> {
    /// Answer SUCCEEDED with `R` after the delay.
    Succeed(Duration, R),
    /// Answer ABORTED with `R` after the delay.
    Abort(Duration, R),
    /// Keep running until canceled (then CANCELED with `R`).
    Hold(R),
}

/// What the fake server saw.
#[derive(Debug)]
pub enum Seen<G> {
    /// A goal arrived (and was accepted).
    Goal(GoalId, G),
    /// A cancel request for these goals arrived.
    Cancel(Vec<GoalId>),
}

/// A running fake server; dropping it leaves the graph.
pub struct FakeServer<A: RosAction> {
    pub rt: NodeRuntime,
    pub seen: mpsc::UnboundedReceiver<Seen<A::Goal>>,
    tasks: Vec<tokio::task::JoinHandle<()>>,
}

impl<A: RosAction> Drop for FakeServer<A> {
    fn drop(&mut self) {
        for t in &self.tasks {
            t.abort();
        }
    }
}

impl<A: RosAction> FakeServer<A> {
    /// Waits for the next event, at most `timeout`.
    pub async fn next(&mut self, timeout: Duration) -> Option<Seen<A::Goal>> {
        tokio::time::timeout(timeout, self.seen.recv()).await.ok().flatten()
    }
}

/// Starts node `node_name` on `domain` serving action `A` on `action_name` with `script`.
pub fn fake_server<A, F>(domain: u16, node_name: &str, action_name: &str, script: F) -> FakeServer<A>
where
    A: RosAction,
    F: Fn(&A::Goal) -> Script<A::Result> + Send + Sync + 'static,
{
    fake_server_with_feedback(domain, node_name, action_name, script, None)
}

/// As [`fake_server`]; a held goal also publishes `feedback` every 50 ms, so a client can tell
/// that its goal was accepted (feedback is only forwarded after the acceptance arrived).
pub fn fake_server_with_feedback<A, F>(
    domain: u16,
    node_name: &str,
    action_name: &str,
    script: F,
    feedback: Option<A::Feedback>,
) -> FakeServer<A>
where
    A: RosAction,
    F: Fn(&A::Goal) -> Script<A::Result> + Send + Sync + 'static,
{
    let (mut rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new(node_name, domain)).expect("server node");
    let server = Arc::new(rt.action_server::<A>(action_name).expect("action server"));
    let (seen_tx, seen) = mpsc::unbounded_channel();
    let cancels: Arc<Mutex<BTreeMap<GoalId, oneshot::Sender<()>>>> = Arc::default();
    let script = Arc::new(script);

    let goals = {
        let server = server.clone();
        let seen_tx = seen_tx.clone();
        let cancels = cancels.clone();
        tokio::spawn(async move {
            loop {
                let Ok(handle) = server.receive_new_goal().await else {
                    continue;
                };
                let Some(goal) = server.get_new_goal(handle.clone()) else {
                    continue;
                };
                let id = handle.goal_id();
                let Ok(accepted) = server.accept_goal(handle).await else {
                    continue;
                };
                let Ok(exec) = server.start_executing_goal(accepted).await else {
                    continue;
                };
                let _ = seen_tx.send(Seen::Goal(id, goal.clone()));
                let (ctx, crx) = oneshot::channel();
                cancels.lock().unwrap().insert(id, ctx);
                let server = server.clone();
                let plan = script(&goal);
                let feedback = feedback.clone();
                // Results are sent from their own task: send_result_response waits for the request.
                tokio::spawn(async move {
                    let (status, result) = match plan {
                        Script::Succeed(d, r) => {
                            tokio::time::sleep(d).await;
                            (GoalEndStatus::Succeeded, r)
                        }
                        Script::Abort(d, r) => {
                            tokio::time::sleep(d).await;
                            (GoalEndStatus::Aborted, r)
                        }
                        Script::Hold(r) => {
                            let mut crx = crx;
                            loop {
                                tokio::select! {
                                    c = &mut crx => {
                                        if c.is_err() {
                                            return; // the server went away: never answer
                                        }
                                        break;
                                    }
                                    _ = tokio::time::sleep(Duration::from_millis(50)) => {
                                        if let Some(fb) = &feedback {
                                            let _ = server.publish_feedback(exec.clone(), fb.clone()).await;
                                        }
                                    }
                                }
                            }
                            (GoalEndStatus::Canceled, r)
                        }
                    };
                    let _ = tokio::time::timeout(
                        Duration::from_secs(10),
                        server.send_result_response(exec, status, result),
                    )
                    .await;
                });
            }
        })
    };
    let cancel_task = {
        let server = server.clone();
        tokio::spawn(async move {
            loop {
                let Ok(req) = server.receive_cancel_request().await else {
                    continue;
                };
                let ids: Vec<GoalId> = req.goals().collect();
                let _ = server.respond_to_cancel_requests(&req, ids.iter().copied()).await;
                for id in &ids {
                    if let Some(tx) = cancels.lock().unwrap().remove(id) {
                        let _ = tx.send(());
                    }
                }
                let _ = seen_tx.send(Seen::Cancel(ids));
            }
        })
    };
    FakeServer {
        rt,
        seen,
        tasks: vec![goals, cancel_task],
    }
}

/// Ticks `tree` every 10 ms until it is not RUNNING or `limit` passed; returns the last status.
pub async fn tick_until_done(tree: &mut Tree, limit: Duration) -> NodeStatus {
    let start = std::time::Instant::now();
    loop {
        let s = tree.tick_once().expect("tick");
        if s != NodeStatus::Running || start.elapsed() > limit {
            return s;
        }
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
}

/// Ticks `tree` `n` times, 10 ms apart.
pub async fn tick_n(tree: &mut Tree, n: usize) -> NodeStatus {
    let mut s = NodeStatus::Idle;
    for _ in 0..n {
        s = tree.tick_once().expect("tick");
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    s
}

/// Polls `rt.wait_for_service` in 200 ms slices until `timeout`. ros2-client's waits only re-check
/// the match map when a graph event arrives, and events are dropped when its bounded(8) channel
/// is full (start-up bursts under load), so one long wait can hang although the server matched.
pub async fn wait_service<Req, Resp>(rt: &NodeRuntime, client: &ros2_client::Client<Req, Resp>, timeout: Duration)
where
    Req: ros2_client::Message + Clone + 'static,
    Resp: ros2_client::Message + 'static,
{
    let deadline = std::time::Instant::now() + timeout;
    while rt.wait_for_service(client, Duration::from_millis(200)).await.is_err() {
        assert!(
            std::time::Instant::now() < deadline,
            "service not matched within {timeout:?}"
        );
    }
}
