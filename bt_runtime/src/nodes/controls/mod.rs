//! Control nodes (one or more children).

pub mod fallback;
pub mod if_then_else;
pub mod parallel;
pub mod parallel_all;
pub mod pipeline_sequence;
pub mod reactive_fallback;
pub mod reactive_sequence;
pub mod recovery_node;
pub mod round_robin;
pub mod sequence;
pub mod sequence_with_memory;
pub mod switch;
pub mod try_catch;
pub mod while_do_else;

/// What an in-order walk (Sequence, Fallback and their reactive forms) returns after its last
/// child: SKIPPED if every child was skipped, else the completed status that is not `stop_on`.
pub(crate) fn walk_finished(all_skipped: bool, stop_on: crate::NodeStatus) -> crate::NodeStatus {
    use crate::NodeStatus;
    if all_skipped {
        NodeStatus::Skipped
    } else if stop_on == NodeStatus::Failure {
        NodeStatus::Success
    } else {
        NodeStatus::Failure
    }
}
