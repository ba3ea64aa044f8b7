//! Typed errors, in tf2's categories: lookup (unknown frame), connectivity, extrapolation,
//! invalid argument; plus what `set_transform` and the settings refuse.

use crate::time::Time;
use std::fmt;
use thiserror::Error;

/// Which argument of a call a frame name was given as.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameRole {
    /// The frame a lookup expresses its result in.
    Target,
    /// The frame whose data a lookup transforms.
    Source,
    /// The parent (`header.frame_id`) of a transform being set.
    Parent,
    /// The child (`child_frame_id`) of a transform being set.
    Child,
}

impl fmt::Display for FrameRole {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            FrameRole::Target => "target frame",
            FrameRole::Source => "source frame",
            FrameRole::Parent => "parent frame",
            FrameRole::Child => "child frame",
        })
    }
}

/// An argument no transform can be made of (tf2's `InvalidArgumentException`).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum InvalidArgument {
    /// A frame name that is empty (after stripping a leading `/`).
    #[error("the {role} name is empty")]
    EmptyFrame {
        /// Which argument.
        role: FrameRole,
    },
    /// A transform from a frame to itself (tf2's TF_SELF_TRANSFORM).
    #[error("transform from `{frame}` to itself refused: parent and child are the same frame")]
    SelfTransform {
        /// The frame.
        frame: String,
    },
    /// NaN or infinity in a transform's translation or rotation (tf2's TF_NAN_INPUT).
    #[error("transform `{parent}` -> `{child}` refused: NaN or infinity in its translation or rotation")]
    NonFiniteTransform {
        /// Parent frame.
        parent: String,
        /// Child frame.
        child: String,
    },
    /// A rotation quaternion of (near) zero length, which is no rotation at all.
    #[error("transform `{parent}` -> `{child}` refused: its rotation quaternion has length {norm:e} (zero)")]
    ZeroQuaternion {
        /// Parent frame.
        parent: String,
        /// Child frame.
        child: String,
        /// The quaternion's length.
        norm: f64,
    },
    /// A time in seconds that is NaN, infinite or out of the representable range.
    #[error("time {seconds} s is not a representable time (NaN, infinite or beyond ±292 years)")]
    BadTime {
        /// The seconds given.
        seconds: f64,
    },
    /// A `transform_tolerance` that is NaN, infinite or negative.
    #[error("transform_tolerance = {tolerance_s} s is out of range: allowed finite and >= 0")]
    BadTolerance {
        /// The tolerance given (s).
        tolerance_s: f64,
    },
}

/// Whether a lookup asked for a time before or after the data an edge holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExtrapolationDirection {
    /// Before the oldest sample (it was pruned, or never received).
    Past,
    /// After the newest sample (beyond `transform_tolerance`, if one was given).
    Future,
}

/// A lookup at a time an edge of the chain has no data for (tf2's `ExtrapolationException`).
#[derive(Debug, Clone, PartialEq, Error)]
#[error(
    "lookup would require extrapolation into the {}: requested time {requested} s, but edge `{parent}` -> `{child}` has data for [{earliest}, {latest}] s",
    match .direction { ExtrapolationDirection::Past => "past", ExtrapolationDirection::Future => "future" }
)]
pub struct ExtrapolationError {
    /// Into the past or the future.
    pub direction: ExtrapolationDirection,
    /// The time asked for.
    pub requested: Time,
    /// The edge's oldest sample.
    pub earliest: Time,
    /// The edge's newest sample.
    pub latest: Time,
    /// The edge's parent (at its newest sample).
    pub parent: String,
    /// The edge's child.
    pub child: String,
}

/// Why a lookup failed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TfError {
    /// A frame nothing has published (tf2's `LookupException`).
    #[error("frame `{frame}` (the {role}) does not exist in the TF tree")]
    UnknownFrame {
        /// The frame as asked for (leading `/` stripped).
        frame: String,
        /// Which argument it was.
        role: FrameRole,
    },
    /// The parents at the requested time form a loop (tf2 reports it as a `LookupException`).
    #[error("the TF tree is invalid: it contains a loop through `{frame}`")]
    Loop {
        /// A frame on the loop.
        frame: String,
    },
    /// Both frames exist but are in different trees (tf2's `ConnectivityException`).
    #[error("`{target_frame}` and `{source_frame}` are not connected: they are in two unconnected TF trees (roots `{target_root}` and `{source_root}`)")]
    Connectivity {
        /// The target frame.
        target_frame: String,
        /// The source frame.
        source_frame: String,
        /// The topmost frame reached from the target.
        target_root: String,
        /// The topmost frame reached from the source.
        source_root: String,
    },
    /// An edge of the chain has no data at the requested time.
    #[error(transparent)]
    Extrapolation(#[from] ExtrapolationError),
    /// An argument no lookup can be made with.
    #[error(transparent)]
    InvalidArgument(#[from] InvalidArgument),
}

/// tf2's exception categories, for callers that branch on the kind only.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TfErrorKind {
    /// Unknown frame (or a loop): `tf2::LookupException`.
    Lookup,
    /// Unconnected trees: `tf2::ConnectivityException`.
    Connectivity,
    /// No data at the time: `tf2::ExtrapolationException`.
    Extrapolation,
    /// Bad argument: `tf2::InvalidArgumentException`.
    InvalidArgument,
}

impl TfError {
    /// The tf2 category.
    pub fn kind(&self) -> TfErrorKind {
        match self {
            TfError::UnknownFrame { .. } | TfError::Loop { .. } => TfErrorKind::Lookup,
            TfError::Connectivity { .. } => TfErrorKind::Connectivity,
            TfError::Extrapolation(_) => TfErrorKind::Extrapolation,
            TfError::InvalidArgument(_) => TfErrorKind::InvalidArgument,
        }
    }
}

/// Why `set_transform` refused a transform; the buffer is unchanged.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SetTransformError {
    /// Empty frame, self-transform, NaN/inf or zero quaternion.
    #[error(transparent)]
    Invalid(#[from] InvalidArgument),
    /// Older than the edge's history keeps (tf2's TF_OLD_DATA).
    #[error("transform `{parent}` -> `{child}` at {stamp} s ignored: older than the history kept for this edge (from {oldest_kept} s; cache_time_s)")]
    OldData {
        /// Parent frame.
        parent: String,
        /// Child frame.
        child: String,
        /// The refused stamp.
        stamp: Time,
        /// The oldest stamp the edge still accepts.
        oldest_kept: Time,
    },
    /// The child is an ancestor of the parent (at the newest data): the tree would loop.
    #[error("transform `{parent}` -> `{child}` ignored: `{child}` is already an ancestor of `{parent}`, the TF tree would loop")]
    WouldLoop {
        /// Parent frame.
        parent: String,
        /// Child frame.
        child: String,
    },
    /// The buffer already holds `max_frames` frames.
    #[error("transform `{parent}` -> `{child}` ignored: the buffer already holds max_frames = {limit} frames")]
    TooManyFrames {
        /// Parent frame.
        parent: String,
        /// Child frame.
        child: String,
        /// The limit.
        limit: usize,
    },
}

/// A setting out of range.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SettingsError {
    /// The named field is out of range.
    #[error("tf_buffer setting `{field}` = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// The field's name as in `TfBufferSettings`.
        field: &'static str,
        /// The value given, printed.
        value: String,
        /// The allowed range in words.
        allowed: &'static str,
    },
}
