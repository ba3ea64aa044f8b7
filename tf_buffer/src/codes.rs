//! The error codes a TF failure ends an action with, for the actions omninav serves. Nav2 maps
//! every tf2 exception of a goal (unknown frame, extrapolation, unconnected trees, bad argument)
//! to the action's `TF_ERROR`, and so do we; the message names the frames.

use crate::error::TfError;

/// An action whose goals can fail on TF.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ServedAction {
    /// nav2_msgs/action/NavigateToPose.
    NavigateToPose,
    /// nav2_msgs/action/NavigateThroughPoses.
    NavigateThroughPoses,
    /// nav2_msgs/action/ComputePathToPose.
    ComputePathToPose,
    /// omninav_msgs/action/ReachPose.
    ReachPose,
}

impl ServedAction {
    /// The action result's `TF_ERROR` constant (the same numbers as `interfaces::nav2_msgs` and
    /// `omninav_msgs/action/ReachPose.action`; a test reads both files to keep them so).
    pub const fn tf_error_code(self) -> u16 {
        match self {
            ServedAction::NavigateToPose => 9002,
            ServedAction::NavigateThroughPoses => 9102,
            ServedAction::ComputePathToPose => 202,
            ServedAction::ReachPose => 9205,
        }
    }
}

impl TfError {
    /// The error code a goal of `action` ends with on this error: the action's `TF_ERROR`, for
    /// every kind (as Nav2's servers do). Put [`TfError`]'s message into `error_msg`.
    pub fn error_code(&self, action: ServedAction) -> u16 {
        action.tf_error_code()
    }
}
