//! Test helpers: scripted action servers (`ros_node`'s action server, on their own DDS Context,
//! loopback), and a tick loop that never sleeps inside the tick.
#![allow(dead_code, reason = "shared test helpers: each test binary uses some of them")]

use std::collections::BTreeMap;
use std::sync::Arc;
use std::time::Duration;

use bt_runtime::{NodeStatus, Tree};
use interfaces::{GoalId, RosAction};
use params::NoParams;
use ros_node::{GoalEnd, NodeConfig, NodeRuntime, ServerEvent};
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
    A: RosAction<Result: Default> + 'static,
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
    A: RosAction<Result: Default> + 'static,
    F: Fn(&A::Goal) -> Script<A::Result> + Send + Sync + 'static,
{
    let (mut rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new(node_name, domain)).expect("server node");
    let mut server = rt.action_server::<A>(action_name).expect("action server");
    let (seen_tx, seen) = mpsc::unbounded_channel();
    let script = Arc::new(script);
    let task = tokio::spawn(async move {
        let mut cancels: BTreeMap<GoalId, oneshot::Sender<()>> = BTreeMap::new();
        while let Some(event) = server.next().await {
            match event {
                ServerEvent::Goal(handle, goal) => {
                    let id = handle.id();
                    let _ = seen_tx.send(Seen::Goal(id, goal.clone()));
                    let (ctx, mut crx) = oneshot::channel();
                    cancels.insert(id, ctx);
                    let plan = script(&goal);
                    let feedback = feedback.clone();
                    tokio::spawn(async move {
                        let (end, result) = match plan {
                            Script::Succeed(d, r) => {
                                tokio::time::sleep(d).await;
                                (GoalEnd::Succeeded, r)
                            }
                            Script::Abort(d, r) => {
                                tokio::time::sleep(d).await;
                                (GoalEnd::Aborted, r)
                            }
                            Script::Hold(r) => {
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
                                                handle.feedback(fb.clone());
                                            }
                                        }
                                    }
                                }
                                (GoalEnd::Canceled, r)
                            }
                        };
                        handle.finish(end, result);
                    });
                }
                ServerEvent::Cancel(id) => {
                    if let Some(tx) = cancels.remove(&id) {
                        let _ = tx.send(());
                    }
                    let _ = seen_tx.send(Seen::Cancel(vec![id]));
                }
            }
        }
    });
    FakeServer {
        rt,
        seen,
        tasks: vec![task],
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
