//! Observers of status transitions (for the loggers in `loggers/`: the text logger and the
//! `.btlog` FileLogger2 writer) and the description of a tree's nodes.

use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::status::{NodeKind, NodeStatus};

/// Called by the engine on every status change of every node, in order, during
/// [`crate::Tree::tick_once`] / [`crate::Tree::halt`]. Implementations must not block.
pub trait TreeObserver: Send {
    /// `timestamp`: the tree clock's time. `uid`: the node's uid (see [`NodeInfo`]).
    /// `path`: its full path (`Main/Sub/MyAction::7`).
    fn on_transition(&mut self, timestamp: Duration, uid: u16, path: &str, prev: NodeStatus, new: NodeStatus);
    /// Write out buffered data (called by owners, never by the engine).
    fn flush(&mut self) {}
    /// Called at the end of every [`crate::Tree::tick_once`] with the tree's blackboards (read
    /// only), for observers that answer questions about them between ticks (the Groot2
    /// publisher's blackboard dump). Must not block.
    fn after_tick(&mut self, _blackboard: &crate::blackboard::BlackboardStore) {}
}

/// One node of an instantiated tree, as [`crate::Tree::nodes`] lists them (depth-first, root first,
/// which is also BT.CPP's uid order).
#[derive(Debug, Clone)]
pub struct NodeInfo<'a> {
    /// Unique id, 1-based, in depth-first order (BT.CPP numbers nodes the same way).
    pub uid: u16,
    /// Parent's uid (`None` for the root).
    pub parent_uid: Option<u16>,
    /// Children's uids in order (a SubTree node has the subtree's root as its only child).
    pub children_uids: Vec<u16>,
    /// Instance name (`name=` attribute, else the ID).
    pub name: &'a str,
    /// Registration ID (`Sequence`, `MyAction`, `SubTree`).
    pub registration_id: &'a str,
    /// Full path.
    pub path: &'a str,
    /// Category.
    pub kind: NodeKind,
    /// Current status.
    pub status: NodeStatus,
    /// For a SubTree node: the `<BehaviorTree ID>` it instantiates.
    pub subtree_id: Option<&'a str>,
    /// The XML attributes as written (ports, remappings, pre/post scripts), in order.
    pub attributes: &'a [(String, String)],
}

/// One recorded transition.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition {
    /// Clock time.
    pub timestamp: Duration,
    /// Node uid.
    pub uid: u16,
    /// Node path.
    pub path: String,
    /// Previous status.
    pub prev: NodeStatus,
    /// New status.
    pub new: NodeStatus,
}

/// Records every transition into a shared vector (tests, tools).
#[derive(Debug, Clone, Default)]
pub struct TransitionRecorder {
    /// The transitions so far.
    pub transitions: Arc<Mutex<Vec<Transition>>>,
}

impl TransitionRecorder {
    /// A new, empty recorder. Keep a clone to read it while the tree owns the other.
    pub fn new() -> Self {
        Self::default()
    }
    /// Takes the recorded transitions.
    pub fn take(&self) -> Vec<Transition> {
        self.transitions
            .lock()
            .map(|mut v| std::mem::take(&mut *v))
            .unwrap_or_default()
    }
}

impl TreeObserver for TransitionRecorder {
    fn on_transition(&mut self, timestamp: Duration, uid: u16, path: &str, prev: NodeStatus, new: NodeStatus) {
        if let Ok(mut v) = self.transitions.lock() {
            v.push(Transition {
                timestamp,
                uid,
                path: path.to_string(),
                prev,
                new,
            });
        }
    }
}
