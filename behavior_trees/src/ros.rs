//! The link from tree nodes to ROS 2: the navigator's [`params::NodeRuntime`] behind a mutex (held
//! only for short, non-blocking calls: creating endpoints, reading match counts) and the tokio
//! runtime handle on which leaves spawn their DDS futures, so a tick never blocks.

use std::sync::{Arc, Mutex, MutexGuard};

use interfaces::{RosAction, RosService};
use params::{NodeRuntime, RuntimeError};
use ros2_client::{ActionClient, Client};

/// An action client of action `A`.
pub type ActionClientOf<A> = ActionClient<<A as RosAction>::Goal, <A as RosAction>::Result, <A as RosAction>::Feedback>;
/// A service client of service `S`.
pub type ServiceClientOf<S> = Client<<S as RosService>::Request, <S as RosService>::Response>;

/// Shared handle: the node's runtime and the tokio handle. Cheap to clone.
#[derive(Clone)]
pub struct RosLink {
    rt: Arc<Mutex<NodeRuntime>>,
    handle: tokio::runtime::Handle,
}

impl std::fmt::Debug for RosLink {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RosLink")
            .field("node", &self.lock().fully_qualified_name())
            .finish()
    }
}

impl RosLink {
    /// Wraps a runtime; `handle` runs the leaves' futures (the runtime's own).
    pub fn new(rt: NodeRuntime, handle: tokio::runtime::Handle) -> Self {
        RosLink {
            rt: Arc::new(Mutex::new(rt)),
            handle,
        }
    }

    /// Locks the runtime. Never hold the guard across an await.
    pub fn lock(&self) -> MutexGuard<'_, NodeRuntime> {
        self.rt.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The tokio handle.
    pub fn handle(&self) -> &tokio::runtime::Handle {
        &self.handle
    }

    /// A new action client on `name` (resolved by the node's namespace and remaps).
    pub fn action_client<A: RosAction>(&self, name: &str) -> Result<Arc<ActionClientOf<A>>, RuntimeError> {
        Ok(Arc::new(self.lock().action_client::<A>(name)?))
    }

    /// A new service client on `name`.
    pub fn service_client<S: RosService>(&self, name: &str) -> Result<Arc<ServiceClientOf<S>>, RuntimeError> {
        Ok(Arc::new(self.lock().service_client::<S>(name)?))
    }

    /// True when the action server behind `client` is discovered: its status and feedback
    /// publishers are matched (ros2-client has no non-borrowing wait for the goal service).
    pub fn action_server_present<A: RosAction>(&self, client: &ActionClientOf<A>) -> bool {
        let rt = self.lock();
        client.status_subscription().get_publisher_count(rt.node()) > 0
            && client.feedback_subscription().get_publisher_count(rt.node()) > 0
    }
}
