//! [`TfBuffer`]: the frame tree with a history per edge, and lookups over any chain at a time
//! (tf2's `BufferCore`, without the ROS interface).

use crate::error::{ExtrapolationError, FrameRole, InvalidArgument, SetTransformError, SettingsError, TfError};
use crate::history::{FrameId, History, Miss, Sample};
use crate::time::{secs_to_nanos, Time};
use crate::transform::{xy_yaw, RawTransform};
use nalgebra::Isometry3;
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::OnceLock;

/// Settings of a [`TfBuffer`] (flat, validated by [`TfBufferSettings::validate`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TfBufferSettings {
    /// How far behind its newest sample an edge's history reaches (s); tf2's `cache_time`,
    /// default 10 s. Older samples are dropped, and older incoming ones refused.
    pub cache_time_s: f64,
    /// The most frames the buffer holds (a guard against a peer publishing endless names);
    /// transforms that would add more are refused.
    pub max_frames: usize,
}

impl Default for TfBufferSettings {
    fn default() -> Self {
        Self {
            cache_time_s: 10.0,
            max_frames: 10_000,
        }
    }
}

impl TfBufferSettings {
    /// Checks every field's range; the error names the field and its allowed range.
    pub fn validate(&self) -> Result<(), SettingsError> {
        if !(self.cache_time_s.is_finite() && self.cache_time_s > 0.0 && self.cache_time_s <= 3600.0) {
            return Err(SettingsError::OutOfRange {
                field: "cache_time_s",
                value: self.cache_time_s.to_string(),
                allowed: "finite, > 0 and <= 3600",
            });
        }
        if !(2..=1_000_000).contains(&self.max_frames) {
            return Err(SettingsError::OutOfRange {
                field: "max_frames",
                value: self.max_frames.to_string(),
                allowed: "2..=1000000",
            });
        }
        Ok(())
    }
}

/// What [`TfBuffer::set_transform`] did with a transform it accepted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stored {
    /// Added to the edge (or it started the edge).
    Added,
    /// Replaced the sample the edge held at the same stamp (last writer wins).
    ReplacedStamp,
    /// Replaced a static edge by a dynamic one or the reverse (`now_static` says which it is
    /// now): two publishers disagree about the edge.
    KindChanged {
        /// Whether the edge is static now.
        now_static: bool,
    },
}

/// Options of a lookup.
///
/// `transform_tolerance_s` is Nav2's `transform_tolerance` as a lookup option: an edge whose
/// newest sample is older than the requested time by at most this much is used at that newest
/// sample (held) instead of failing with an extrapolation into the future. Each edge is held
/// separately, so a fresh `odom -> base_link` is still interpolated at the requested time while a
/// `map -> odom` from a localizer publishing at a few Hz is held. It never extrapolates, never
/// helps a time before an edge's oldest sample, and does not matter for [`Time::LATEST`]
/// lookups. The result's [`StampedTransform::held_s`] says how far the oldest held edge lagged.
/// Zero (the default) is tf2's exact behaviour.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LookupOptions {
    /// How stale (s) an edge's newest sample may be for a lookup after it; finite and >= 0.
    pub transform_tolerance_s: f64,
}

impl LookupOptions {
    /// Options with the given tolerance (s).
    pub fn with_tolerance(transform_tolerance_s: f64) -> Self {
        Self { transform_tolerance_s }
    }

    fn hold_nanos(&self) -> Result<i64, InvalidArgument> {
        let s = self.transform_tolerance_s;
        if s.is_finite() && s >= 0.0 {
            Ok(secs_to_nanos(s))
        } else {
            Err(InvalidArgument::BadTolerance { tolerance_s: s })
        }
    }
}

/// The result of a lookup: the transform taking coordinates in the source frame to the target
/// frame (equally: the source frame's pose in the target frame), `p_target = transform * p_source`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StampedTransform {
    /// The rigid transform.
    pub transform: Isometry3<f64>,
    /// The time it holds for: the requested time, or for a [`Time::LATEST`] lookup the latest
    /// time the whole chain has data for (zero when the chain is all static).
    pub stamp: Time,
    /// How far (s) behind `stamp` the stalest edge held under `transform_tolerance_s` was; 0 when
    /// every edge had data at `stamp`.
    pub held_s: f64,
}

impl StampedTransform {
    /// The planar part: `(x_m, y_m, yaw_rad)` (see [`crate::xy_yaw`]).
    pub fn xy_yaw(&self) -> (f64, f64, f64) {
        xy_yaw(&self.transform)
    }
}

/// A frame of the table: its name and, unless it is only known as a parent, its edge to its
/// parent.
#[derive(Debug, Clone)]
pub(crate) struct Frame {
    pub name: String,
    pub edge: Option<Edge>,
}

/// The edge from a frame to its parent: its data and who last wrote it.
#[derive(Debug, Clone)]
pub(crate) struct Edge {
    pub history: History,
    pub authority: String,
}

/// One step up the tree from a frame.
#[derive(Debug, Clone, Copy)]
enum Step {
    /// To this parent.
    Parent(FrameId),
    /// The frame has no parent: a root.
    Root,
    /// The frame's edge has no data at the time: the walk ends here.
    Miss(FrameId, Miss),
}

/// Where a walk up from a frame ended.
#[derive(Debug, Clone, Copy)]
struct Walk {
    top: FrameId,
    steps: usize,
    miss: Option<(FrameId, Miss)>,
}

/// The first leading-`/` frame name seen, reported once.
#[derive(Debug, Default)]
struct SlashWarning {
    first: OnceLock<String>,
    reported: AtomicBool,
}

/// The TF buffer: frames, one parent per child at a time, a time-indexed history per edge, and
/// lookups between any two frames at any time (see the crate documentation).
///
/// Frame names are tf2's: a leading `/` is stripped (and reported once by
/// [`TfBuffer::take_leading_slash_warning`]); ROS 2's tf2 strips it in `setTransform` but refuses
/// it in lookups, we strip it in both, so a `/map` goal from an old tool still works. Lookups
/// take `&self` and allocate nothing unless they fail, so a buffer behind an `RwLock` serves many
/// readers (it is `Send + Sync`).
#[derive(Debug)]
pub struct TfBuffer {
    settings: TfBufferSettings,
    cache_ns: i64,
    pub(crate) frames: Vec<Frame>,
    ids: HashMap<String, FrameId>,
    slash: SlashWarning,
}

impl Default for TfBuffer {
    fn default() -> Self {
        Self::build(TfBufferSettings::default())
    }
}

impl TfBuffer {
    /// An empty buffer; the settings are validated.
    pub fn new(settings: TfBufferSettings) -> Result<Self, SettingsError> {
        settings.validate()?;
        Ok(Self::build(settings))
    }

    fn build(settings: TfBufferSettings) -> Self {
        Self {
            settings,
            cache_ns: secs_to_nanos(settings.cache_time_s),
            frames: Vec::new(),
            ids: HashMap::new(),
            slash: SlashWarning::default(),
        }
    }

    /// The settings.
    pub fn settings(&self) -> &TfBufferSettings {
        &self.settings
    }

    /// Stores the transform `parent -> child` at `stamp` (the child's pose in the parent, as in
    /// a geometry_msgs/TransformStamped), written by `authority` (the publisher, for the debug
    /// dump). A static transform (`/tf_static`) is valid at all times and replaces the edge's
    /// previous one; a dynamic one joins the edge's history in stamp order (out-of-order
    /// arrival is fine; a repeated stamp replaces the stored sample), and samples more than
    /// `cache_time_s` older than the newest are dropped. The child's parent may change over
    /// time (each sample names its parent), as in tf2.
    ///
    /// A static transform for a dynamic edge, or the reverse, replaces the edge with one of the
    /// new kind (the newest input decides, as tf2 does), reported as [`Stored::KindChanged`] so
    /// an adapter can warn that two publishers disagree.
    ///
    /// Refused, with the buffer unchanged: empty names, `parent == child`, NaN/inf, a zero
    /// quaternion (a finite non-unit one is normalised, where tf2 refuses one off by more than
    /// 1 %), a stamp older than the edge keeps, a parent that descends from the child (a loop,
    /// which tf2 only finds at lookup), and frames beyond `max_frames`.
    pub fn set_transform(
        &mut self,
        parent: &str,
        child: &str,
        stamp: Time,
        transform: impl Into<RawTransform>,
        authority: &str,
        is_static: bool,
    ) -> Result<Stored, SetTransformError> {
        let parent = self.normalize(parent, FrameRole::Parent)?;
        let child = self.normalize(child, FrameRole::Child)?;
        if parent == child {
            return Err(InvalidArgument::SelfTransform {
                frame: child.to_string(),
            }
            .into());
        }
        let transform = transform.into().to_isometry(parent, child)?;
        let (parent_id, child_id) = (self.ids.get(parent).copied(), self.ids.get(child).copied());
        let new_frames = usize::from(parent_id.is_none()) + usize::from(child_id.is_none());
        if self.frames.len() + new_frames > self.settings.max_frames {
            return Err(SetTransformError::TooManyFrames {
                parent: parent.to_string(),
                child: child.to_string(),
                limit: self.settings.max_frames,
            });
        }
        let stored = child_id.and_then(|c| self.frames[c as usize].edge.as_ref());
        let kind_changes = stored.is_some_and(|e| e.history.is_static() != is_static);
        if let Some(edge) = stored.filter(|_| !kind_changes) {
            if let Some(oldest_kept) = edge.history.oldest_accepted(self.cache_ns).filter(|o| stamp < *o) {
                return Err(SetTransformError::OldData {
                    parent: parent.to_string(),
                    child: child.to_string(),
                    stamp,
                    oldest_kept,
                });
            }
        }
        if let (Some(p), Some(c)) = (parent_id, child_id) {
            if self.descends_from(p, c) {
                return Err(SetTransformError::WouldLoop {
                    parent: parent.to_string(),
                    child: child.to_string(),
                });
            }
        }
        let parent_id = match parent_id {
            Some(p) => p,
            None => self.intern(parent),
        };
        let child_id = match child_id {
            Some(c) => c,
            None => self.intern(child),
        };
        let sample = Sample {
            stamp,
            parent: parent_id,
            transform,
        };
        let cache_ns = self.cache_ns;
        let slot = &mut self.frames[child_id as usize].edge;
        match slot {
            Some(edge) if !kind_changes => {
                let outcome = edge.history.insert(sample, cache_ns);
                if edge.authority != authority {
                    edge.authority.clear();
                    edge.authority.push_str(authority);
                }
                Ok(outcome)
            }
            _ => {
                *slot = Some(Edge {
                    history: History::new(sample, is_static),
                    authority: authority.to_string(),
                });
                Ok(if kind_changes {
                    Stored::KindChanged { now_static: is_static }
                } else {
                    Stored::Added
                })
            }
        }
    }

    /// The transform from `source` to `target` at `time` (tf2's `lookupTransform(target,
    /// source, time)`): the chain is walked from both frames up to their common ancestor; each
    /// dynamic edge is interpolated between its two samples around `time` (translation linearly,
    /// rotation by SLERP). [`Time::LATEST`] asks for the latest time at which every edge of the
    /// chain has data. `target == source` is the identity, even for a frame never published
    /// (as tf2).
    pub fn lookup_transform(&self, target: &str, source: &str, time: Time) -> Result<StampedTransform, TfError> {
        self.lookup_transform_with(target, source, time, &LookupOptions::default())
    }

    /// [`TfBuffer::lookup_transform`] with options (`transform_tolerance_s`, see
    /// [`LookupOptions`]).
    pub fn lookup_transform_with(
        &self,
        target: &str,
        source: &str,
        time: Time,
        options: &LookupOptions,
    ) -> Result<StampedTransform, TfError> {
        let hold_ns = options.hold_nanos()?;
        let target = self.normalize(target, FrameRole::Target)?;
        let source = self.normalize(source, FrameRole::Source)?;
        if target == source {
            let stamp = match (time.is_latest(), self.edge(target)) {
                (true, Some(edge)) => edge.history.latest().stamp,
                _ => time,
            };
            return Ok(StampedTransform {
                transform: Isometry3::identity(),
                stamp,
                held_s: 0.0,
            });
        }
        let target_id = self.resolve(target, FrameRole::Target)?;
        let source_id = self.resolve(source, FrameRole::Source)?;
        let time = if time.is_latest() {
            self.common_time(target_id, source_id)?
        } else {
            time
        };
        let step = |f: FrameId| self.step_at(f, time, hold_ns);
        let ancestor = self.common_ancestor(target_id, source_id, &step)?;
        let (ancestor_from_source, held_source) = self.to_ancestor(source_id, ancestor, time, hold_ns);
        let (ancestor_from_target, held_target) = self.to_ancestor(target_id, ancestor, time, hold_ns);
        Ok(StampedTransform {
            transform: ancestor_from_target.inverse() * ancestor_from_source,
            stamp: time,
            held_s: held_source.max(held_target) as f64 * 1e-9,
        })
    }

    /// Whether [`TfBuffer::lookup_transform`] would succeed.
    pub fn can_transform(&self, target: &str, source: &str, time: Time) -> bool {
        self.lookup_transform(target, source, time).is_ok()
    }

    /// Whether [`TfBuffer::lookup_transform_with`] would succeed.
    pub fn can_transform_with(&self, target: &str, source: &str, time: Time, options: &LookupOptions) -> bool {
        self.lookup_transform_with(target, source, time, options).is_ok()
    }

    /// The latest time at which the whole chain between the two frames has data (tf2's
    /// `getLatestCommonTime`); zero when the chain is all static.
    pub fn latest_common_time(&self, target: &str, source: &str) -> Result<Time, TfError> {
        let target = self.normalize(target, FrameRole::Target)?;
        let source = self.normalize(source, FrameRole::Source)?;
        if target == source {
            return Ok(self.edge(target).map_or(Time::LATEST, |e| e.history.latest().stamp));
        }
        let target_id = self.resolve(target, FrameRole::Target)?;
        let source_id = self.resolve(source, FrameRole::Source)?;
        self.common_time(target_id, source_id)
    }

    /// Whether a frame is known (published as a child, or named as a parent).
    pub fn frame_exists(&self, frame: &str) -> bool {
        let frame = frame.strip_prefix('/').unwrap_or(frame);
        self.ids.contains_key(frame)
    }

    /// The frame's parent at `time` (tf2's `_getParent`): `Ok(None)` for a root.
    pub fn parent_of(&self, frame: &str, time: Time) -> Result<Option<&str>, TfError> {
        let name = self.normalize(frame, FrameRole::Source)?;
        let id = self.resolve(name, FrameRole::Source)?;
        match self.step_at(id, time, 0) {
            Step::Parent(p) => Ok(Some(&self.frames[p as usize].name)),
            Step::Root => Ok(None),
            Step::Miss(f, miss) => Err(self.extrapolation(f, miss).into()),
        }
    }

    /// The names of every known frame, in the order they were first seen.
    pub fn frame_names(&self) -> impl Iterator<Item = &str> {
        self.frames.iter().map(|f| f.name.as_str())
    }

    /// Drops every edge's data (tf2's `clear`, for a clock that jumped backwards); frame names
    /// stay known.
    pub fn clear(&mut self) {
        for f in &mut self.frames {
            f.edge = None;
        }
    }

    /// The first frame name seen with a leading `/` (stripped, as tf2 does), returned once so
    /// an adapter can warn once; `None` afterwards and when there was none.
    pub fn take_leading_slash_warning(&self) -> Option<&str> {
        let first = self.slash.first.get()?;
        (!self.slash.reported.swap(true, Ordering::Relaxed)).then_some(first.as_str())
    }

    /// A name as tf2 takes it: one leading `/` stripped (noted for the warning), empty refused.
    fn normalize<'a>(&self, name: &'a str, role: FrameRole) -> Result<&'a str, InvalidArgument> {
        let name = match name.strip_prefix('/') {
            Some(stripped) => {
                if self.slash.first.get().is_none() {
                    let _ = self.slash.first.set(name.to_string());
                }
                stripped
            }
            None => name,
        };
        if name.is_empty() {
            return Err(InvalidArgument::EmptyFrame { role });
        }
        Ok(name)
    }

    fn resolve(&self, name: &str, role: FrameRole) -> Result<FrameId, TfError> {
        self.ids.get(name).copied().ok_or_else(|| TfError::UnknownFrame {
            frame: name.to_string(),
            role,
        })
    }

    fn intern(&mut self, name: &str) -> FrameId {
        let id = self.frames.len() as FrameId;
        self.frames.push(Frame {
            name: name.to_string(),
            edge: None,
        });
        self.ids.insert(name.to_string(), id);
        id
    }

    fn edge(&self, name: &str) -> Option<&Edge> {
        let id = *self.ids.get(name)?;
        self.frames[id as usize].edge.as_ref()
    }

    /// Whether `ancestor` is reached from `frame` by the newest parents (or is `frame`).
    fn descends_from(&self, frame: FrameId, ancestor: FrameId) -> bool {
        let mut f = frame;
        for _ in 0..=self.frames.len() {
            if f == ancestor {
                return true;
            }
            match self.step_latest(f) {
                Step::Parent(p) => f = p,
                _ => return false,
            }
        }
        false
    }

    /// One step up at `time`, holding newest samples up to `hold_ns`.
    fn step_at(&self, frame: FrameId, time: Time, hold_ns: i64) -> Step {
        match &self.frames[frame as usize].edge {
            None => Step::Root,
            Some(edge) => match edge.history.parent_at(time, hold_ns) {
                Ok(p) => Step::Parent(p),
                Err(miss) => Step::Miss(frame, miss),
            },
        }
    }

    /// One step up by the newest sample.
    fn step_latest(&self, frame: FrameId) -> Step {
        match &self.frames[frame as usize].edge {
            None => Step::Root,
            Some(edge) => Step::Parent(edge.history.latest().parent),
        }
    }

    /// Walks up from `from` until a root or an edge without data.
    fn walk(&self, from: FrameId, step: &impl Fn(FrameId) -> Step) -> Result<Walk, TfError> {
        let mut f = from;
        for steps in 0..=self.frames.len() {
            match step(f) {
                Step::Parent(p) => f = p,
                Step::Root => {
                    return Ok(Walk {
                        top: f,
                        steps,
                        miss: None,
                    })
                }
                Step::Miss(child, miss) => {
                    return Ok(Walk {
                        top: f,
                        steps,
                        miss: Some((child, miss)),
                    })
                }
            }
        }
        Err(TfError::Loop {
            frame: self.frames[f as usize].name.clone(),
        })
    }

    /// The nearest frame both walks pass through. Frames that share an ancestor share every
    /// step above it, so they end at one top; different tops mean unconnected trees, or an
    /// edge without data on the way (extrapolation).
    fn common_ancestor(
        &self,
        target: FrameId,
        source: FrameId,
        step: &impl Fn(FrameId) -> Step,
    ) -> Result<FrameId, TfError> {
        let from_source = self.walk(source, step)?;
        let from_target = self.walk(target, step)?;
        if from_source.top != from_target.top {
            if let Some((child, miss)) = from_source.miss.or(from_target.miss) {
                return Err(self.extrapolation(child, miss).into());
            }
            return Err(self.connectivity(target, source, from_target.top, from_source.top));
        }
        let up = |f: FrameId| match step(f) {
            Step::Parent(p) => p,
            _ => f,
        };
        let (mut s, mut t) = (source, target);
        for _ in from_target.steps..from_source.steps {
            s = up(s);
        }
        for _ in from_source.steps..from_target.steps {
            t = up(t);
        }
        for _ in 0..=from_source.steps.min(from_target.steps) {
            if s == t {
                return Ok(s);
            }
            (s, t) = (up(s), up(t));
        }
        // unreachable for walks that ended at one top; refused rather than trusted
        Err(self.connectivity(target, source, from_target.top, from_source.top))
    }

    /// `ancestor <- frame` at `time` (a chain the walk found complete) and the longest hold (ns).
    fn to_ancestor(&self, frame: FrameId, ancestor: FrameId, time: Time, hold_ns: i64) -> (Isometry3<f64>, i64) {
        let mut acc = Isometry3::identity();
        let mut held_ns = 0;
        let mut f = frame;
        while f != ancestor {
            let Some(edge) = &self.frames[f as usize].edge else {
                break;
            };
            let found = edge.history.find(time, hold_ns);
            let (Ok(parent), Ok((transform, held))) = (found.parent(), found.transform()) else {
                break;
            };
            acc = transform * acc;
            held_ns = held_ns.max(held);
            f = parent;
        }
        (acc, held_ns)
    }

    /// The latest time every dynamic edge between the two frames has data for: the oldest of
    /// their newest stamps, along the newest parents; zero when they are all static.
    fn common_time(&self, target: FrameId, source: FrameId) -> Result<Time, TfError> {
        let step = |f: FrameId| self.step_latest(f);
        let ancestor = self.common_ancestor(target, source, &step)?;
        let mut common: Option<Time> = None;
        for start in [source, target] {
            let mut f = start;
            while f != ancestor {
                let Some(edge) = &self.frames[f as usize].edge else {
                    break;
                };
                let latest = edge.history.latest();
                if !edge.history.is_static() {
                    common = Some(common.map_or(latest.stamp, |c| c.min(latest.stamp)));
                }
                f = latest.parent;
            }
        }
        Ok(common.unwrap_or(Time::LATEST))
    }

    fn extrapolation(&self, child: FrameId, miss: Miss) -> ExtrapolationError {
        let frame = &self.frames[child as usize];
        let parent = frame
            .edge
            .as_ref()
            .map(|e| self.frames[e.history.latest().parent as usize].name.clone())
            .unwrap_or_default();
        ExtrapolationError {
            direction: miss.direction,
            requested: miss.requested,
            earliest: miss.earliest,
            latest: miss.latest,
            parent,
            child: frame.name.clone(),
        }
    }

    fn connectivity(&self, target: FrameId, source: FrameId, target_root: FrameId, source_root: FrameId) -> TfError {
        let name = |f: FrameId| self.frames[f as usize].name.clone();
        TfError::Connectivity {
            target_frame: name(target),
            source_frame: name(source),
            target_root: name(target_root),
            source_root: name(source_root),
        }
    }
}
