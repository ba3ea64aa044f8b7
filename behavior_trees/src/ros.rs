//! The link from tree nodes to ROS 2: the navigator's [`ros_node::NodeRuntime`] behind a mutex
//! (held only for short, non-blocking calls: creating endpoints, reading match counts) and the
//! tokio runtime handle on which leaves spawn their DDS futures, so a tick never blocks. The
//! link exists before the runtime (the trees are built at configure time) and the runtime is
//! attached while the node runs, so a later run can attach a fresh one.

use std::sync::{Arc, Mutex, MutexGuard};

use interfaces::{RosAction, RosService};
use ros_node::{GoalClient, NodeRuntime, RosClock, RuntimeError, ServiceClient};

/// Shared handle: the node's runtime (while attached) and the tokio handle. Cheap to clone.
#[derive(Clone)]
pub struct RosLink {
    rt: Arc<Mutex<Option<NodeRuntime>>>,
    handle: tokio::runtime::Handle,
}

impl std::fmt::Debug for RosLink {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RosLink")
            .field("node", &self.lock().as_ref().map(|rt| rt.fully_qualified_name()))
            .finish()
    }
}

impl RosLink {
    /// Wraps a runtime; `handle` runs the leaves' futures (the runtime's own).
    pub fn new(rt: NodeRuntime, handle: tokio::runtime::Handle) -> Self {
        let link = Self::detached(handle);
        link.attach(rt);
        link
    }

    /// A link without a runtime yet: endpoint requests fail until [`RosLink::attach`].
    pub fn detached(handle: tokio::runtime::Handle) -> Self {
        RosLink {
            rt: Arc::new(Mutex::new(None)),
            handle,
        }
    }

    /// Gives the link its runtime (the node's, while it runs).
    pub fn attach(&self, rt: NodeRuntime) {
        *self.lock() = Some(rt);
    }

    /// Takes the runtime back (the node leaves the graph when it is dropped).
    pub fn detach(&self) -> Option<NodeRuntime> {
        self.lock().take()
    }

    fn lock(&self) -> MutexGuard<'_, Option<NodeRuntime>> {
        self.rt.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Runs `f` on the runtime (never hold on to it across an await).
    pub fn with_runtime<R>(&self, f: impl FnOnce(&mut NodeRuntime) -> R) -> Result<R, RuntimeError> {
        match self.lock().as_mut() {
            Some(rt) => Ok(f(rt)),
            None => Err(RuntimeError::Dds {
                what: "ROS link".into(),
                reason: "the node is not running (no runtime attached)".into(),
            }),
        }
    }

    /// The node's clock, while a runtime is attached.
    pub fn clock(&self) -> Option<RosClock> {
        self.lock().as_ref().map(NodeRuntime::clock)
    }

    /// The tokio handle.
    pub fn handle(&self) -> &tokio::runtime::Handle {
        &self.handle
    }

    /// A new action client on `name` (resolved by the node's namespace and remaps).
    pub fn action_client<A: RosAction>(&self, name: &str) -> Result<Arc<GoalClient<A>>, RuntimeError> {
        Ok(Arc::new(self.with_runtime(|rt| GoalClient::new(rt, name))??))
    }

    /// A new service client on `name`.
    pub fn service_client<S: RosService>(&self, name: &str) -> Result<Arc<ServiceClient<S>>, RuntimeError> {
        Ok(Arc::new(self.with_runtime(|rt| rt.service_client::<S>(name))??))
    }

    /// True when the action server behind `client` is discovered (its status and feedback
    /// publishers matched ours); false while detached.
    pub fn action_server_present<A: RosAction>(&self, client: &GoalClient<A>) -> bool {
        self.lock().as_ref().is_some_and(|rt| client.server_present(rt))
    }
}
