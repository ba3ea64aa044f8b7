//! The TF adapter: `/tf` and `/tf_static` into a shared [`tf_buffer::TfBuffer`] (the pure core),
//! as tf2_ros's `TransformListener` + `Buffer`. A node makes one [`TfListener`] and hands
//! [`TfHandle`]s (cheap clones) to whatever looks transforms up; lookups never wait for the wire.
//!
//! - `/tf`: reliable, volatile, keep last 100; `/tf_static`: reliable, transient local, keep last
//!   100 (a late-joining node still gets every static transform: a URDF's robot_state_publisher,
//!   our simulator's laser mounts, the peer simulator's `lidar_link`).
//! - Each transform of a message is stored on its own: a refused one (NaN, a loop, stale) is
//!   logged once per child frame and changes nothing; the others of the message are kept.
//! - A transform whose kind changes (a static and a dynamic publisher for the same edge) is
//!   warned about once per child frame; the newest input wins, as in tf2.

use std::collections::HashSet;
use std::sync::{Arc, Mutex, PoisonError, RwLock};

use futures::StreamExt;
use interfaces::builtin_interfaces::Time as MsgTime;
use interfaces::geometry_msgs::{Point, Pose, PoseStamped, Quaternion, Transform, TransformStamped, Vector3};
use interfaces::std_msgs::Header;
use interfaces::tf2_msgs::TFMessage;
use tf_buffer::nalgebra::{Point3, Quaternion as NaQuaternion, UnitQuaternion};
use tf_buffer::{LookupOptions, RawTransform, StampedTransform, Stored, TfBuffer, TfBufferSettings, TfError, Time};

use crate::{qos, NodeRuntime, RuntimeError};

/// A message stamp as a TF time (nanoseconds since the epoch of the node's clock).
pub fn tf_time(stamp: &MsgTime) -> Time {
    Time::from_nanos(i64::from(stamp.sec) * 1_000_000_000 + i64::from(stamp.nanosec))
}

/// A TF time as a message stamp (saturating outside `i32` seconds).
pub fn msg_time(t: Time) -> MsgTime {
    let ns = t.as_nanos();
    let sec = ns.div_euclid(1_000_000_000);
    MsgTime {
        sec: sec.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32,
        nanosec: ns.rem_euclid(1_000_000_000) as u32,
    }
}

/// The buffer a node's lookups read, filled by its [`TfListener`]. Cheap to clone.
#[derive(Clone, Default)]
pub struct TfHandle {
    buffer: Arc<RwLock<TfBuffer>>,
    warned: Arc<Mutex<HashSet<String>>>,
}

impl std::fmt::Debug for TfHandle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TfHandle").finish_non_exhaustive()
    }
}

impl TfHandle {
    /// An empty buffer with `settings` (history length, frame limit).
    pub fn new(settings: TfBufferSettings) -> Result<Self, tf_buffer::SettingsError> {
        Ok(TfHandle {
            buffer: Arc::new(RwLock::new(TfBuffer::new(settings)?)),
            warned: Arc::default(),
        })
    }

    /// The transform taking coordinates in `source` into `target` at `time` ([`Time::LATEST`]:
    /// the newest time the whole chain has), accepting data up to `transform_tolerance_s` old.
    pub fn lookup(
        &self,
        target: &str,
        source: &str,
        time: Time,
        transform_tolerance_s: f64,
    ) -> Result<StampedTransform, TfError> {
        let options = LookupOptions::with_tolerance(transform_tolerance_s);
        self.read().lookup_transform_with(target, source, time, &options)
    }

    /// `pose` (in its header frame) expressed in `target` (tf2's `doTransform` of a pose, Nav2's
    /// `transformPoseInTargetFrame`): looked up at the pose's stamp, or the latest common time
    /// for a zero stamp (tf2's `TimePointZero`, what RViz and most clients send), accepting data
    /// up to `transform_tolerance_s` old. An empty header frame is taken as `target` (our
    /// nodes' convention). The result carries `target` and the lookup's stamp.
    pub fn transform_pose(
        &self,
        pose: &PoseStamped,
        target: &str,
        transform_tolerance_s: f64,
    ) -> Result<PoseStamped, TfError> {
        let source = pose.header.frame_id.as_str();
        if source.is_empty() || source == target {
            let mut same = pose.clone();
            same.header.frame_id = target.to_string();
            return Ok(same);
        }
        let stamp = tf_time(&pose.header.stamp);
        let t = self.lookup(target, source, stamp, transform_tolerance_s)?;
        let (p, q) = (&pose.pose.position, &pose.pose.orientation);
        let moved = t.transform * Point3::new(p.x, p.y, p.z);
        let rotated = t.transform.rotation * UnitQuaternion::from_quaternion(NaQuaternion::new(q.w, q.x, q.y, q.z));
        let r = rotated.quaternion();
        Ok(PoseStamped {
            header: Header::new(msg_time(t.stamp), target),
            pose: Pose {
                position: Point {
                    x: moved.x,
                    y: moved.y,
                    z: moved.z,
                },
                orientation: Quaternion {
                    x: r.i,
                    y: r.j,
                    z: r.k,
                    w: r.w,
                },
            },
        })
    }

    /// The latest transform `target` <- `source` as a message (tf2_ros `Buffer::lookupTransform`
    /// with `TimePointZero`).
    pub fn lookup_latest_msg(
        &self,
        target: &str,
        source: &str,
        transform_tolerance_s: f64,
    ) -> Result<TransformStamped, TfError> {
        let t = self.lookup(target, source, Time::LATEST, transform_tolerance_s)?;
        let (v, r) = (t.transform.translation.vector, t.transform.rotation.quaternion());
        Ok(TransformStamped {
            header: Header::new(msg_time(t.stamp), target),
            child_frame_id: source.to_string(),
            transform: Transform {
                translation: Vector3 { x: v.x, y: v.y, z: v.z },
                rotation: Quaternion {
                    x: r.i,
                    y: r.j,
                    z: r.k,
                    w: r.w,
                },
            },
        })
    }

    /// True when `frame` is known (some transform named it).
    pub fn frame_exists(&self, frame: &str) -> bool {
        self.read().frame_exists(frame)
    }

    /// tf2's `allFramesAsYAML` (for logs and `omninav` tools).
    pub fn frames_as_yaml(&self) -> String {
        self.read().frames_as_yaml(None)
    }

    /// Stores every transform of `msg` (`is_static`: from `/tf_static`); returns how many were
    /// stored. Refusals are logged once per child frame.
    pub fn insert(&self, msg: &TFMessage, authority: &str, is_static: bool) -> usize {
        let mut stored = 0;
        let mut buffer = self.buffer.write().unwrap_or_else(PoisonError::into_inner);
        for t in &msg.transforms {
            match buffer.set_transform(
                &t.header.frame_id,
                &t.child_frame_id,
                tf_time(&t.header.stamp),
                raw(t),
                authority,
                is_static,
            ) {
                Ok(Stored::KindChanged { .. }) => {
                    stored += 1;
                    self.warn_once(&t.child_frame_id, || {
                        format!(
                            "TF {} -> {}: published both on /tf and /tf_static; the newest wins",
                            t.header.frame_id, t.child_frame_id
                        )
                    });
                }
                Ok(_) => stored += 1,
                Err(e) => self.warn_once(&t.child_frame_id, || {
                    format!("TF {} -> {} refused: {e}", t.header.frame_id, t.child_frame_id)
                }),
            }
        }
        stored
    }

    fn warn_once(&self, key: &str, message: impl FnOnce() -> String) {
        let first = self
            .warned
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .insert(key.to_string());
        if first {
            tracing::warn!("{}", message());
        }
    }

    fn read(&self) -> std::sync::RwLockReadGuard<'_, TfBuffer> {
        self.buffer.read().unwrap_or_else(PoisonError::into_inner)
    }
}

/// Goal coordinates beyond this (m) from their frame's origin are refused: no map is 100 km
/// wide, and the actions' `f32` feedback (`distance_remaining`) resolves only ~1 cm there.
pub const MAX_GOAL_COORDINATE_M: f64 = 1e5;

/// Why a goal pose is refused before any lookup or planning (each names the field).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GoalPoseError {
    /// A NaN or infinite number.
    #[error("{field} = {value} is not finite")]
    NotFinite {
        /// The field, e.g. `pose.position.x`.
        field: String,
        /// Its value.
        value: f64,
    },
    /// A quaternion too short to normalize (all zero, as a default-constructed message).
    #[error("{field} is a zero quaternion (norm {norm:e}): no orientation")]
    ZeroQuaternion {
        /// The field, e.g. `pose.orientation`.
        field: String,
        /// Its norm.
        norm: f64,
    },
    /// A coordinate beyond [`MAX_GOAL_COORDINATE_M`].
    #[error("{field} = {value} m is farther than {MAX_GOAL_COORDINATE_M} m from the origin of its frame")]
    TooFar {
        /// The field, e.g. `pose.position.x`.
        field: String,
        /// Its value.
        value: f64,
    },
}

/// `pose` checked as Nav2's servers check a goal, its orientation normalized (a finite non-unit
/// quaternion is scaled to unit length, as tf2 does); `prefix` names the pose in errors
/// (`pose`, `poses[2].pose`, `goal.pose`).
pub fn checked_goal_pose(pose: &PoseStamped, prefix: &str) -> Result<PoseStamped, GoalPoseError> {
    let (p, q) = (&pose.pose.position, &pose.pose.orientation);
    let numbers = [
        ("position.x", p.x),
        ("position.y", p.y),
        ("position.z", p.z),
        ("orientation.x", q.x),
        ("orientation.y", q.y),
        ("orientation.z", q.z),
        ("orientation.w", q.w),
    ];
    if let Some((f, v)) = numbers.iter().find(|(_, v)| !v.is_finite()) {
        return Err(GoalPoseError::NotFinite {
            field: format!("{prefix}.{f}"),
            value: *v,
        });
    }
    if let Some((f, v)) = numbers[..3].iter().find(|(_, v)| v.abs() > MAX_GOAL_COORDINATE_M) {
        return Err(GoalPoseError::TooFar {
            field: format!("{prefix}.{f}"),
            value: *v,
        });
    }
    let norm = (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w).sqrt();
    if norm < tf_buffer::MIN_QUATERNION_NORM {
        return Err(GoalPoseError::ZeroQuaternion {
            field: format!("{prefix}.orientation"),
            norm,
        });
    }
    let mut out = pose.clone();
    out.pose.orientation = Quaternion {
        x: q.x / norm,
        y: q.y / norm,
        z: q.z / norm,
        w: q.w / norm,
    };
    Ok(out)
}

fn raw(t: &TransformStamped) -> RawTransform {
    let (p, q) = (&t.transform.translation, &t.transform.rotation);
    RawTransform::new([p.x, p.y, p.z], [q.x, q.y, q.z, q.w])
}

/// Subscribes `/tf` and `/tf_static` of a node and fills its [`TfHandle`]; the subscriptions
/// end when the listener is dropped.
pub struct TfListener {
    handle: TfHandle,
    tasks: Vec<tokio::task::JoinHandle<()>>,
}

impl std::fmt::Debug for TfListener {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TfListener").finish_non_exhaustive()
    }
}

impl TfListener {
    /// Subscribes on `rt` (topics resolved by its remaps, so `/tf:=/robot1/tf` works).
    pub fn new(rt: &mut NodeRuntime, settings: TfBufferSettings) -> Result<Self, RuntimeError> {
        let handle = TfHandle::new(settings).map_err(|e| RuntimeError::Dds {
            what: "TF buffer".into(),
            reason: e.to_string(),
        })?;
        let mut tasks = Vec::new();
        for (topic, is_static) in [("/tf", false), ("/tf_static", true)] {
            let profile = if is_static { qos::tf_static() } else { qos::tf() };
            let sub = rt.subscription::<TFMessage>(topic, profile)?;
            let h = handle.clone();
            tasks.push(tokio::spawn(async move {
                let mut stream = std::pin::pin!(sub.async_stream());
                while let Some(msg) = stream.next().await {
                    match msg {
                        Ok((m, _)) => {
                            h.insert(&m, topic, is_static);
                        }
                        Err(e) => tracing::warn!("{topic}: unreadable message dropped: {e:?}"),
                    }
                }
            }));
        }
        Ok(TfListener { handle, tasks })
    }

    /// The buffer this listener fills.
    pub fn handle(&self) -> TfHandle {
        self.handle.clone()
    }
}

impl Drop for TfListener {
    fn drop(&mut self) {
        for t in &self.tasks {
            t.abort();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use interfaces::builtin_interfaces::Time as T;

    fn msg(parent: &str, child: &str, sec: i32, x: f64) -> TFMessage {
        TFMessage {
            transforms: vec![TransformStamped::planar(
                T { sec, nanosec: 0 },
                parent,
                child,
                x,
                0.0,
                0.0,
            )],
        }
    }

    #[test]
    fn a_pose_is_transformed_through_the_chain_and_an_unknown_frame_is_named() {
        let h = TfHandle::default();
        let mut m = TFMessage {
            transforms: vec![TransformStamped::planar(
                T { sec: 1, nanosec: 0 },
                "map",
                "odom",
                1.0,
                2.0,
                0.5,
            )],
        };
        h.insert(&m, "/tf", false);
        m.transforms[0] = TransformStamped::planar(T { sec: 1, nanosec: 0 }, "odom", "base_link", 0.0, 0.0, 0.0);
        h.insert(&m, "/tf", false);
        let goal = PoseStamped::from_xy_yaw("map", T::default(), 1.0, 2.0, 0.7);
        let in_odom = h.transform_pose(&goal, "odom", 0.0).expect("map -> odom known");
        let (x, y, yaw) = in_odom.pose.xy_yaw();
        assert!(
            x.abs() < 1e-12 && y.abs() < 1e-12 && (yaw - 0.2).abs() < 1e-12,
            "{x} {y} {yaw}"
        );
        assert_eq!(in_odom.header.frame_id, "odom");
        let back = h.transform_pose(&in_odom, "map", 0.0).expect("and back");
        let (x, y, yaw) = back.pose.xy_yaw();
        assert!((x - 1.0).abs() < 1e-12 && (y - 2.0).abs() < 1e-12 && (yaw - 0.7).abs() < 1e-12);
        let lost = PoseStamped::from_xy_yaw("mapp", T::default(), 1.0, 2.0, 0.7);
        let e = h.transform_pose(&lost, "odom", 0.0).unwrap_err();
        assert!(e.to_string().contains("mapp"), "{e}");
        let t = h.lookup_latest_msg("map", "base_link", 0.0).expect("chain");
        assert_eq!(
            (t.header.frame_id.as_str(), t.child_frame_id.as_str()),
            ("map", "base_link")
        );
        assert!((t.transform.translation.x - 1.0).abs() < 1e-12);
    }

    #[test]
    fn goal_poses_are_checked_field_by_field_and_normalized() {
        let ok = PoseStamped::from_xy_yaw("map", T::default(), 1.0, 2.0, 0.0);
        let mut q = ok.clone();
        q.pose.orientation.w = 2.0;
        assert!((checked_goal_pose(&q, "pose").unwrap().pose.orientation.w - 1.0).abs() < 1e-15);
        let mut nan = ok.clone();
        nan.pose.position.y = f64::NAN;
        let e = checked_goal_pose(&nan, "pose").unwrap_err().to_string();
        assert!(e.contains("pose.position.y") && e.contains("not finite"), "{e}");
        let mut inf = ok.clone();
        inf.pose.orientation.z = f64::INFINITY;
        let e = checked_goal_pose(&inf, "poses[1].pose").unwrap_err().to_string();
        assert!(e.contains("poses[1].pose.orientation.z"), "{e}");
        let mut zero = ok.clone();
        zero.pose.orientation.w = 0.0;
        let e = checked_goal_pose(&zero, "pose").unwrap_err().to_string();
        assert!(e.contains("pose.orientation") && e.contains("zero quaternion"), "{e}");
        let mut far = ok;
        far.pose.position.x = 1e9;
        let e = checked_goal_pose(&far, "pose").unwrap_err().to_string();
        assert!(e.contains("pose.position.x") && e.contains("1000000000"), "{e}");
    }

    #[test]
    fn stamps_convert_both_ways() {
        let s = T {
            sec: 12,
            nanosec: 345_000_000,
        };
        assert_eq!(tf_time(&s).as_nanos(), 12_345_000_000);
        assert_eq!(msg_time(tf_time(&s)), s);
    }

    #[test]
    fn a_refused_transform_changes_nothing_and_the_rest_of_the_message_is_kept() {
        let h = TfHandle::default();
        assert_eq!(h.insert(&msg("map", "odom", 1, 1.0), "/tf_static", true), 1);
        let mut m = msg("odom", "base_link", 1, f64::NAN);
        m.transforms
            .push(msg("base_link", "laser", 1, 0.2).transforms.remove(0));
        assert_eq!(h.insert(&m, "/tf", false), 1, "the NaN one is refused, the laser kept");
        assert!(
            h.lookup("map", "base_link", Time::LATEST, 0.0).is_err(),
            "no odom -> base_link yet"
        );
        assert!(h.frame_exists("laser"));
        h.insert(&msg("odom", "base_link", 1, 3.0), "/tf", false);
        let t = h.lookup("map", "laser", Time::LATEST, 0.0).expect("chain complete");
        assert!((t.xy_yaw().0 - 4.2).abs() < 1e-12);
    }
}
