//! A ROS 2 service call that never blocks the tick: [`ServiceCaller<S>`] owns one client per
//! service name (every node instance owns its own), runs the call on tokio through `ros_node`'s
//! [`ServiceClient::call`](ros_node::ServiceClient::call) (re-sent while unanswered, since a
//! request written before discovery is lost; bounded by the timeout); the node polls the outcome
//! with [`ServiceCaller::poll`] on each tick.

use std::sync::Arc;
use std::time::Duration;

use interfaces::RosService;
use ros_node::{RuntimeError, ServiceClient};
use tokio::sync::oneshot;

use crate::ros::RosLink;

/// Why a call produced no response.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CallError {
    /// No ROS link (a factory built for checking trees only).
    #[error("no ROS link (tree built for checking only)")]
    NoRosLink,
    /// The client could not be created.
    #[error("service client {name}: {message}")]
    Client {
        /// Service name.
        name: String,
        /// Why.
        message: String,
    },
    /// No response within the timeout (discovery included).
    #[error("service {name} did not answer within {timeout:?}")]
    Timeout {
        /// Service name.
        name: String,
        /// The timeout.
        timeout: Duration,
    },
    /// The transport failed.
    #[error("service {name}: {message}")]
    Transport {
        /// Service name.
        name: String,
        /// Why.
        message: String,
    },
    /// The call task ended without an answer (runtime shutting down).
    #[error("service call ended without an answer")]
    Dropped,
}

type Outcome<S> = Result<<S as RosService>::Response, CallError>;

/// One node's client of service `S` and its call in flight.
pub struct ServiceCaller<S: RosService + 'static> {
    ros: Option<RosLink>,
    client: Option<(String, Arc<ServiceClient<S>>)>,
    pending: Option<(oneshot::Receiver<Outcome<S>>, tokio::task::JoinHandle<()>)>,
}

impl<S: RosService + 'static> ServiceCaller<S> {
    /// A caller talking through `ros` (`None`: every call fails with [`CallError::NoRosLink`]).
    pub fn new(ros: Option<RosLink>) -> Self {
        ServiceCaller {
            ros,
            client: None,
            pending: None,
        }
    }

    /// True while a call is in flight.
    pub fn is_pending(&self) -> bool {
        self.pending.is_some()
    }

    /// Starts a call of `name` with `request` (a call in flight is aborted first).
    pub fn start(&mut self, name: &str, request: S::Request, timeout: Duration) -> Result<(), CallError>
    where
        S::Request: Sync,
        S::Response: Sync,
    {
        self.abort();
        let ros = self.ros.clone().ok_or(CallError::NoRosLink)?;
        let client = match &self.client {
            Some((n, c)) if n == name => c.clone(),
            _ => {
                let c = ros.service_client::<S>(name).map_err(|e| CallError::Client {
                    name: name.to_string(),
                    message: e.to_string(),
                })?;
                self.client = Some((name.to_string(), c.clone()));
                c
            }
        };
        let (tx, rx) = oneshot::channel();
        let name = name.to_string();
        let task = ros.handle().spawn(async move {
            let out = client.call(request, timeout).await.map_err(|e| match e {
                RuntimeError::Timeout { .. } => CallError::Timeout { name, timeout },
                other => CallError::Transport {
                    name,
                    message: other.to_string(),
                },
            });
            let _ = tx.send(out);
        });
        self.pending = Some((rx, task));
        Ok(())
    }

    /// The outcome once the call ended (`None` while it runs or when none was started).
    pub fn poll(&mut self) -> Option<Outcome<S>> {
        let (rx, _) = self.pending.as_mut()?;
        let out = match rx.try_recv() {
            Err(oneshot::error::TryRecvError::Empty) => return None,
            Ok(out) => out,
            Err(oneshot::error::TryRecvError::Closed) => Err(CallError::Dropped),
        };
        self.pending = None;
        Some(out)
    }

    /// Aborts the call in flight, if any.
    pub fn abort(&mut self) {
        if let Some((_, task)) = self.pending.take() {
            task.abort();
        }
    }
}

impl<S: RosService + 'static> Drop for ServiceCaller<S> {
    fn drop(&mut self) {
        self.abort();
    }
}
