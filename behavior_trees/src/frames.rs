//! The narrow TF interface tree nodes use ([`TransformSource`]: "the latest transform between two
//! frames") and the robot-pose lookup built on it, Nav2's `getCurrentPose(global_frame,
//! robot_base_frame)`. A TF buffer (crate `tf_buffer`, or anything else) implements the trait and
//! is installed on the navigator's [`crate::NavState`]; without one, the pose comes from odometry
//! when the asked global frame is the odometry frame.

use bt_runtime::{TickContext, TickError};
use interfaces::geometry_msgs::{Point, Pose, PoseStamped, Quaternion, TransformStamped};
use ros_node::TfHandle;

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

/// A node's TF buffer ([`TfHandle`], filled by its `ros_node::TfListener`) as the tree's
/// [`TransformSource`], with Nav2's `transform_tolerance`.
#[derive(Debug, Clone)]
pub struct TfSource {
    /// The buffer.
    pub handle: TfHandle,
    /// `transform_tolerance` (s): how old a transform may be and still be used.
    pub transform_tolerance_s: f64,
}

impl TransformSource for TfSource {
    fn lookup_latest(&self, target_frame: &str, source_frame: &str) -> Result<TransformStamped, TransformError> {
        self.handle
            .lookup_latest_msg(target_frame, source_frame, self.transform_tolerance_s)
            .map_err(|e| TransformError {
                target_frame: target_frame.to_string(),
                source_frame: source_frame.to_string(),
                reason: e.to_string(),
            })
    }
}

fn quat_mul(a: &Quaternion, b: &Quaternion) -> Quaternion {
    Quaternion {
        w: a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
        x: a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
        y: a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
        z: a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
    }
}

/// `pose` (in its header frame; empty = `target`) expressed in `target` with the latest
/// transform of `tf` (Nav2's `transformPoseInTargetFrame`). The result's header is `target`
/// with the transform's stamp.
pub fn transform_pose(
    tf: &dyn TransformSource,
    pose: &PoseStamped,
    target: &str,
) -> Result<PoseStamped, TransformError> {
    let source = pose.header.frame_id.as_str();
    if source.is_empty() || source == target {
        let mut same = pose.clone();
        same.header.frame_id = target.to_string();
        return Ok(same);
    }
    let t = tf.lookup_latest(target, source)?;
    let (tr, r) = (&t.transform.translation, &t.transform.rotation);
    let p = &pose.pose.position;
    // r * p * conj(r) + t
    let v = Quaternion {
        x: p.x,
        y: p.y,
        z: p.z,
        w: 0.0,
    };
    let conj = Quaternion {
        x: -r.x,
        y: -r.y,
        z: -r.z,
        w: r.w,
    };
    let rotated = quat_mul(&quat_mul(r, &v), &conj);
    Ok(PoseStamped {
        header: interfaces::std_msgs::Header::new(t.header.stamp, target),
        pose: Pose {
            position: Point {
                x: rotated.x + tr.x,
                y: rotated.y + tr.y,
                z: rotated.z + tr.z,
            },
            orientation: quat_mul(r, &pose.pose.orientation),
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use interfaces::builtin_interfaces::Time;
    use interfaces::tf2_msgs::TFMessage;

    #[test]
    fn a_tf_handle_is_a_transform_source_and_poses_move_through_it() {
        let handle = TfHandle::default();
        let t = TransformStamped::planar(Time { sec: 1, nanosec: 0 }, "map", "odom", 1.5, -0.7, 0.4);
        handle.insert(&TFMessage { transforms: vec![t] }, "/tf", false);
        let tf = TfSource {
            handle,
            transform_tolerance_s: 0.1,
        };
        let goal = PoseStamped::from_xy_yaw("map", Time::default(), 3.0, 1.0, 1.0);
        let odom = transform_pose(&tf, &goal, "odom").expect("map -> odom");
        let back = transform_pose(&tf, &odom, "map").expect("odom -> map");
        let ((x, y, yaw), (bx, by, byaw)) = (goal.pose.xy_yaw(), back.pose.xy_yaw());
        assert!((x - bx).abs() < 1e-12 && (y - by).abs() < 1e-12 && (yaw - byaw).abs() < 1e-12);
        let (ox, oy, oyaw) = odom.pose.xy_yaw();
        let (s, c) = 0.4f64.sin_cos();
        assert!((1.5 + c * ox - s * oy - 3.0).abs() < 1e-12 && (-0.7 + s * ox + c * oy - 1.0).abs() < 1e-12);
        assert!((oyaw - 0.6).abs() < 1e-12);
        let e = transform_pose(
            &tf,
            &PoseStamped::from_xy_yaw("nowhere", Time::default(), 0.0, 0.0, 0.0),
            "map",
        )
        .unwrap_err();
        assert!(e.to_string().contains("nowhere"), "{e}");
    }
}
