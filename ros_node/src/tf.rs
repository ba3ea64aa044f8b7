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
use interfaces::geometry_msgs::TransformStamped;
use interfaces::tf2_msgs::TFMessage;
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
