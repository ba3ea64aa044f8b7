//! TF maths core, as tf2's `BufferCore` in plain Rust (no DDS): frames in a tree with one parent
//! per child at a time, a time-indexed history per edge, lookups over any chain at any time.
//!
//! - [`TfBuffer::set_transform`] stores `parent -> child` at a stamp, static (valid at all
//!   times) or dynamic (kept `cache_time_s` behind the edge's newest sample, default 10 s as
//!   tf2), refusing NaN/inf, zero quaternions, self-parenting, loops and stale data with a typed
//!   [`SetTransformError`] (the buffer unchanged), and saying what it did ([`Stored`]).
//! - [`TfBuffer::lookup_transform`] walks from both frames to their common ancestor and composes
//!   the edges, each interpolated at the time (translation linearly, rotation by SLERP);
//!   [`Time::LATEST`] (zero) asks for the latest time the whole chain has data for (tf2's
//!   semantics). [`LookupOptions::transform_tolerance_s`] is Nav2's `transform_tolerance`.
//! - Failures are [`TfError`]s in tf2's categories ([`TfErrorKind`]) naming the frames and, for
//!   extrapolation, the requested time and the range the edge holds;
//!   [`TfError::error_code`] gives the Nav2 / omninav action code ([`ServedAction`]).
//! - Planar helpers ([`planar`], [`xy_yaw`], [`tilt_rad`]) for the mecanum stack's (x, y, yaw).
//!
//! ```
//! use tf_buffer::{planar, Time, TfBuffer};
//! let mut tf = TfBuffer::default();
//! let t = |s: f64| Time::from_secs_f64(s).unwrap();
//! tf.set_transform("map", "odom", t(0.0), planar(1.0, 0.0, 0.0), "amcl", true).unwrap();
//! tf.set_transform("odom", "base_link", t(1.0), planar(0.0, 0.0, 0.0), "odom", false).unwrap();
//! tf.set_transform("odom", "base_link", t(2.0), planar(2.0, 0.0, 1.0), "odom", false).unwrap();
//! let (x, _, yaw) = tf.lookup_transform("map", "base_link", t(1.5)).unwrap().xy_yaw();
//! assert!((x - 2.0).abs() < 1e-12 && (yaw - 0.5).abs() < 1e-12);
//! ```

mod buffer;
mod codes;
mod dump;
mod error;
mod history;
mod time;
mod transform;

pub use buffer::{LookupOptions, StampedTransform, Stored, TfBuffer, TfBufferSettings};
pub use codes::ServedAction;
pub use error::{
    ExtrapolationDirection, ExtrapolationError, FrameRole, InvalidArgument, SetTransformError, SettingsError, TfError,
    TfErrorKind,
};
pub use time::Time;
pub use transform::{interpolate, planar, slerp, tilt_rad, xy_yaw, yaw_rad, RawTransform, MIN_QUATERNION_NORM};

/// nalgebra, re-exported so users name the same `Isometry3` / `UnitQuaternion` types.
pub use nalgebra;
