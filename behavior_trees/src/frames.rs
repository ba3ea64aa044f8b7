//! The narrow TF interface tree nodes use ([`TransformSource`]: "the latest transform between two
//! frames") and the robot-pose lookup built on it, Nav2's `getCurrentPose(global_frame,
//! robot_base_frame)`. A TF buffer (crate `tf_buffer`, or anything else) implements the trait and
//! is installed on the navigator's [`crate::NavState`]; without one, the pose comes from odometry
//! when the asked global frame is the odometry frame.

use bt_runtime::{TickContext, TickError};
use interfaces::geometry_msgs::{Point, Pose, PoseStamped, TransformStamped};

/// Why a transform is not available.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("no transform from `{source_frame}` to `{target_frame}`: {reason}")]
pub struct TransformError {
    /// Frame the transform maps into (tf2's target frame).
    pub target_frame: String,
    /// Frame the transform maps from (tf2's source frame).
    pub source_frame: String,
    /// Why (unknown frame, frames not connected, data too old...).
    pub reason: String,
}

/// What nodes need from a TF buffer: tf2's `lookupTransform(target, source, TimePointZero)`.
pub trait TransformSource: Send + Sync {
    /// The latest transform taking coordinates in `source_frame` into `target_frame`, i.e. the
    /// pose of `source_frame` in `target_frame`.
    fn lookup_latest(&self, target_frame: &str, source_frame: &str) -> Result<TransformStamped, TransformError>;

    /// tf2's `canTransform(target, source, TimePointZero)`; the reason when not.
    fn can_transform(&self, target_frame: &str, source_frame: &str) -> Result<(), TransformError> {
        self.lookup_latest(target_frame, source_frame).map(|_| ())
    }
}

/// Why the robot pose is not available (Nav2's `getCurrentPose` returning false).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PoseUnavailable {
    /// No odometry has arrived yet and no TF source is installed.
    #[error("no robot pose yet (no odometry received)")]
    NoOdometry,
    /// The pose is asked in a frame other than the odometry's and no TF source is installed.
    #[error("the robot pose is known in `{odometry_frame}` only (no TF source installed), asked in `{asked}`")]
    NoTransformSource {
        /// The frame asked for.
        asked: String,
        /// The odometry pose's frame.
        odometry_frame: String,
    },
    /// The TF source has no such transform.
    #[error(transparent)]
    Transform(#[from] TransformError),
}

/// The pose of a transform's child frame in its parent frame (tf2's `transformToPose`).
pub fn pose_of_transform(t: &TransformStamped) -> PoseStamped {
    let tr = &t.transform.translation;
    PoseStamped {
        header: t.header.clone(),
        pose: Pose {
            position: Point {
                x: tr.x,
                y: tr.y,
                z: tr.z,
            },
            orientation: t.transform.rotation,
        },
    }
}

/// A node's `global_frame` and `robot_base_frame` ports, empty when unset or absent (then
/// [`crate::NavState::robot_pose_in`] uses the navigator's parameters: Nav2's
/// `deconflictPortAndParamFrame`).
pub fn frame_ports(ctx: &TickContext<'_>) -> Result<(String, String), TickError> {
    Ok((
        ctx.try_input::<String>("global_frame")?.unwrap_or_default(),
        ctx.try_input::<String>("robot_base_frame")?.unwrap_or_default(),
    ))
}
