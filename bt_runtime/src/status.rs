//! Node statuses and node kinds, with BehaviorTree.CPP's names.

use std::fmt;

/// The status a node returns from a tick (BT.CPP's `BT::NodeStatus`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum NodeStatus {
    /// Not running; the state of every node before its first tick and after a halt.
    #[default]
    Idle,
    /// Still working; tick it again.
    Running,
    /// Finished successfully.
    Success,
    /// Finished with a failure.
    Failure,
    /// Did not execute (a `_skipIf`/`_while` precondition, or a node that chose to skip). The node
    /// itself stays IDLE; only its parent sees SKIPPED.
    Skipped,
}

impl NodeStatus {
    /// SUCCESS or FAILURE.
    pub fn is_completed(self) -> bool {
        matches!(self, NodeStatus::Success | NodeStatus::Failure)
    }
    /// Neither IDLE nor SKIPPED (BT.CPP's `isStatusActive`).
    pub fn is_active(self) -> bool {
        !matches!(self, NodeStatus::Idle | NodeStatus::Skipped)
    }
    /// The upper-case name used in XML and logs (`RUNNING`).
    pub fn as_str(self) -> &'static str {
        match self {
            NodeStatus::Idle => "IDLE",
            NodeStatus::Running => "RUNNING",
            NodeStatus::Success => "SUCCESS",
            NodeStatus::Failure => "FAILURE",
            NodeStatus::Skipped => "SKIPPED",
        }
    }
    /// Parses `IDLE|RUNNING|SUCCESS|FAILURE|SKIPPED` (as BT.CPP's `convertFromString<NodeStatus>`).
    pub fn parse(s: &str) -> Option<Self> {
        Some(match s.trim() {
            "IDLE" => NodeStatus::Idle,
            "RUNNING" => NodeStatus::Running,
            "SUCCESS" => NodeStatus::Success,
            "FAILURE" => NodeStatus::Failure,
            "SKIPPED" => NodeStatus::Skipped,
            _ => return None,
        })
    }
    /// Numeric code used by BT.CPP's loggers (IDLE=0, RUNNING=1, SUCCESS=2, FAILURE=3, SKIPPED=4).
    pub fn code(self) -> u8 {
        match self {
            NodeStatus::Idle => 0,
            NodeStatus::Running => 1,
            NodeStatus::Success => 2,
            NodeStatus::Failure => 3,
            NodeStatus::Skipped => 4,
        }
    }
}

impl fmt::Display for NodeStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The category of a node (BT.CPP's `BT::NodeType`), which fixes how many children it takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NodeKind {
    /// A leaf that does something.
    Action,
    /// A leaf that checks something, synchronously.
    Condition,
    /// One or more children.
    Control,
    /// Exactly one child.
    Decorator,
    /// A reference to another `<BehaviorTree>`.
    SubTree,
}

impl NodeKind {
    /// The XML tag of the explicit form and of `<TreeNodesModel>` entries (`Action`, ...).
    pub fn as_str(self) -> &'static str {
        match self {
            NodeKind::Action => "Action",
            NodeKind::Condition => "Condition",
            NodeKind::Control => "Control",
            NodeKind::Decorator => "Decorator",
            NodeKind::SubTree => "SubTree",
        }
    }
    /// Inverse of [`NodeKind::as_str`].
    pub fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "Action" => NodeKind::Action,
            "Condition" => NodeKind::Condition,
            "Control" => NodeKind::Control,
            "Decorator" => NodeKind::Decorator,
            "SubTree" => NodeKind::SubTree,
            _ => return None,
        })
    }
    /// Code used by BT.CPP's loggers (UNDEFINED=0, ACTION=1, CONDITION=2, CONTROL=3, DECORATOR=4, SUBTREE=5).
    pub fn code(self) -> u8 {
        match self {
            NodeKind::Action => 1,
            NodeKind::Condition => 2,
            NodeKind::Control => 3,
            NodeKind::Decorator => 4,
            NodeKind::SubTree => 5,
        }
    }
}

impl fmt::Display for NodeKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}
