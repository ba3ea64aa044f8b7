//! Typed node parameters: one struct per node with `Default`, a declared list of [`ParamSpec`]s
//! (name, type, default, description, range), start-up validation and the shared live value
//! the node reads each cycle ([`Params`]).

use crate::value::{ParamType, ParamValue};
use std::future::Future;
use std::pin::Pin;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, RwLock, RwLockReadGuard};
use std::task::{Context, Poll, Waker};
use thiserror::Error;

/// A parameter value that is refused; the message names the key and, for ranges, the range.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ParamError {
    /// No such parameter on this node.
    #[error("unknown parameter `{name}` (from {origin}); this node has: {known}")]
    Unknown {
        /// The key.
        name: String,
        /// Where it was given (`-p`, a file, a set request).
        origin: String,
        /// The node's parameter names, comma separated.
        known: String,
    },
    /// Wrong type.
    #[error("parameter `{name}`: expected {expected}, got {got}")]
    Type {
        /// The key.
        name: String,
        /// The declared type.
        expected: String,
        /// What was given.
        got: String,
    },
    /// Outside the declared range.
    #[error("parameter `{name}` = {value} is out of range [{min}, {max}]")]
    Range {
        /// The key.
        name: String,
        /// The value given.
        value: f64,
        /// Lower bound (inclusive).
        min: f64,
        /// Upper bound (inclusive).
        max: f64,
    },
    /// Refused by the node's own check (cross-field rules, allowed words, ...).
    #[error("parameter `{name}`: {reason}")]
    Invalid {
        /// The key.
        name: String,
        /// Why, with the allowed values.
        reason: String,
    },
    /// A start-up value refused, with where it came from (`FILE (section /**)`, `-p name:=...`).
    #[error("{origin}: {source}")]
    At {
        /// Where the value was given.
        origin: String,
        /// The refusal.
        source: Box<ParamError>,
    },
    /// A parameter renamed since: the message gives the new name.
    #[error("parameter `{old}` was renamed `{new}`: use `{new}`")]
    Renamed {
        /// The old key, as given.
        old: String,
        /// Its name now.
        new: String,
    },
    /// Read-only parameters cannot change after start-up.
    #[error("parameter `{name}` is read-only after start-up")]
    ReadOnly {
        /// The key.
        name: String,
    },
}

impl ParamError {
    /// A refusal from a node's own `validate` (cross-field rules).
    pub fn invalid(name: &str, reason: impl Into<String>) -> Self {
        ParamError::Invalid {
            name: name.to_string(),
            reason: reason.into(),
        }
    }
}

/// Describes a value for error messages (`double 1.5`).
pub fn describe_value(v: &ParamValue) -> String {
    v.describe()
}

/// A Rust type a parameter can have, with its ROS parameter type.
pub trait ParamKind: Clone + Send + Sync + 'static {
    /// ROS parameter type.
    const TYPE: ParamType;
    /// Human name for errors.
    const TYPE_NAME: &'static str;
    /// To the wire value.
    fn to_value(&self) -> ParamValue;
    /// From a wire value (`None` = wrong type).
    fn from_value(v: &ParamValue) -> Option<Self>;
    /// The numbers to range-check (scalars: itself; arrays: every element).
    fn numbers(&self) -> Vec<f64> {
        Vec::new()
    }
}

impl ParamKind for f64 {
    const TYPE: ParamType = ParamType::Double;
    const TYPE_NAME: &'static str = "double";
    fn to_value(&self) -> ParamValue {
        ParamValue::Double(*self)
    }
    fn from_value(v: &ParamValue) -> Option<Self> {
        match v {
            ParamValue::Double(d) => Some(*d),
            ParamValue::Integer(i) => Some(*i as f64),
            _ => None,
        }
    }
    fn numbers(&self) -> Vec<f64> {
        vec![*self]
    }
}

macro_rules! int_kind {
    ($($t:ty),*) => {$(
        impl ParamKind for $t {
            const TYPE: ParamType = ParamType::Integer;
            const TYPE_NAME: &'static str = concat!("integer (", stringify!($t), ")");
            fn to_value(&self) -> ParamValue {
                ParamValue::Integer(i64::try_from(*self).unwrap_or(i64::MAX))
            }
            fn from_value(v: &ParamValue) -> Option<Self> {
                match v {
                    ParamValue::Integer(i) => <$t>::try_from(*i).ok(),
                    _ => None,
                }
            }
            fn numbers(&self) -> Vec<f64> {
                vec![*self as f64]
            }
        }
    )*};
}
int_kind!(i64, i32, u32, u16, u8, usize);

impl ParamKind for bool {
    const TYPE: ParamType = ParamType::Bool;
    const TYPE_NAME: &'static str = "bool";
    fn to_value(&self) -> ParamValue {
        ParamValue::Boolean(*self)
    }
    fn from_value(v: &ParamValue) -> Option<Self> {
        match v {
            ParamValue::Boolean(b) => Some(*b),
            _ => None,
        }
    }
}

impl ParamKind for String {
    const TYPE: ParamType = ParamType::String;
    const TYPE_NAME: &'static str = "string";
    fn to_value(&self) -> ParamValue {
        ParamValue::String(self.clone())
    }
    fn from_value(v: &ParamValue) -> Option<Self> {
        match v {
            ParamValue::String(s) => Some(s.clone()),
            _ => None,
        }
    }
}

fn is_empty_array(v: &ParamValue) -> bool {
    v.is_empty_array()
}

impl ParamKind for Vec<f64> {
    const TYPE: ParamType = ParamType::DoubleArray;
    const TYPE_NAME: &'static str = "double array";
    fn to_value(&self) -> ParamValue {
        ParamValue::DoubleArray(self.clone())
    }
    fn from_value(v: &ParamValue) -> Option<Self> {
        match v {
            ParamValue::DoubleArray(a) => Some(a.clone()),
            ParamValue::IntegerArray(a) => Some(a.iter().map(|i| *i as f64).collect()),
            v if is_empty_array(v) => Some(Vec::new()),
            _ => None,
        }
    }
    fn numbers(&self) -> Vec<f64> {
        self.clone()
    }
}

impl ParamKind for Vec<i64> {
    const TYPE: ParamType = ParamType::IntegerArray;
    const TYPE_NAME: &'static str = "integer array";
    fn to_value(&self) -> ParamValue {
        ParamValue::IntegerArray(self.clone())
    }
    fn from_value(v: &ParamValue) -> Option<Self> {
        match v {
            ParamValue::IntegerArray(a) => Some(a.clone()),
            v if is_empty_array(v) => Some(Vec::new()),
            _ => None,
        }
    }
    fn numbers(&self) -> Vec<f64> {
        self.iter().map(|i| *i as f64).collect()
    }
}

impl ParamKind for Vec<String> {
    const TYPE: ParamType = ParamType::StringArray;
    const TYPE_NAME: &'static str = "string array";
    fn to_value(&self) -> ParamValue {
        ParamValue::StringArray(self.clone())
    }
    fn from_value(v: &ParamValue) -> Option<Self> {
        match v {
            ParamValue::StringArray(a) => Some(a.clone()),
            v if is_empty_array(v) => Some(Vec::new()),
            _ => None,
        }
    }
}

impl ParamKind for Vec<bool> {
    const TYPE: ParamType = ParamType::BoolArray;
    const TYPE_NAME: &'static str = "bool array";
    fn to_value(&self) -> ParamValue {
        ParamValue::BooleanArray(self.clone())
    }
    fn from_value(v: &ParamValue) -> Option<Self> {
        match v {
            ParamValue::BooleanArray(a) => Some(a.clone()),
            v if is_empty_array(v) => Some(Vec::new()),
            _ => None,
        }
    }
}

type Getter<P> = Box<dyn Fn(&P) -> ParamValue + Send + Sync>;
type Setter<P> = Box<dyn Fn(&mut P, &ParamValue, Option<(f64, f64)>) -> Result<(), ParamError> + Send + Sync>;

/// One declared parameter of the struct `P`.
pub struct ParamSpec<P> {
    /// ROS name (dotted for groups: `watchdog.timeout_s`).
    pub name: &'static str,
    /// What it does, with its unit.
    pub description: &'static str,
    /// ROS type.
    pub param_type: ParamType,
    /// Human type name.
    pub type_name: &'static str,
    /// Inclusive numeric range (for arrays: of every element).
    pub range: Option<(f64, f64)>,
    /// Cannot change after start-up.
    pub read_only: bool,
    get: Getter<P>,
    set: Setter<P>,
}

impl<P: 'static> ParamSpec<P> {
    /// A parameter stored in a field of `P`: `Self::param("rate_hz", "loop rate (Hz)", |p| &p.rate_hz, |p| &mut p.rate_hz)`.
    pub fn new<T: ParamKind>(
        name: &'static str,
        description: &'static str,
        get: fn(&P) -> &T,
        get_mut: fn(&mut P) -> &mut T,
    ) -> Self {
        ParamSpec {
            name,
            description,
            param_type: T::TYPE,
            type_name: T::TYPE_NAME,
            range: None,
            read_only: false,
            get: Box::new(move |p| get(p).to_value()),
            set: Box::new(move |p, v, range| {
                let t = T::from_value(v).ok_or_else(|| ParamError::Type {
                    name: name.to_string(),
                    expected: T::TYPE_NAME.to_string(),
                    got: describe_value(v),
                })?;
                if let Some((min, max)) = range {
                    if let Some(bad) = t.numbers().into_iter().find(|x| !(*x >= min && *x <= max)) {
                        return Err(ParamError::Range {
                            name: name.to_string(),
                            value: bad,
                            min,
                            max,
                        });
                    }
                } else if let Some(bad) = t.numbers().into_iter().find(|x| !x.is_finite()) {
                    return Err(ParamError::Invalid {
                        name: name.to_string(),
                        reason: format!("{bad} is not finite"),
                    });
                }
                *get_mut(p) = t;
                Ok(())
            }),
        }
    }

    /// Inclusive range `[min, max]` (NaN is always out of range).
    pub fn range(mut self, min: f64, max: f64) -> Self {
        self.range = Some((min, max));
        self
    }

    /// Fixed after start-up (set by `-p`/files only).
    pub fn read_only(mut self) -> Self {
        self.read_only = true;
        self
    }

    /// The current value in `p`.
    pub fn get(&self, p: &P) -> ParamValue {
        (self.get)(p)
    }

    /// Type-checks, range-checks and stores `v` into `p` (no cross-field check).
    pub fn set(&self, p: &mut P, v: &ParamValue) -> Result<(), ParamError> {
        (self.set)(p, v, self.range)
    }

    /// The range as text, for descriptions.
    pub fn range_text(&self) -> String {
        match self.range {
            Some((a, b)) => format!("[{a}, {b}]"),
            None => String::new(),
        }
    }
}

/// A node's parameter struct: defaults from `Default`, the declared list from `specs`,
/// cross-field rules in `validate`.
pub trait NodeParams: Clone + Default + Send + Sync + 'static {
    /// Every parameter, in the order `ros2 param list` should show them, e.g.
    /// `vec![Self::param("rate_hz", "loop rate (Hz)", |p| &p.rate_hz, |p| &mut p.rate_hz).range(1.0, 100.0)]`.
    fn specs() -> Vec<ParamSpec<Self>>;
    /// Shorthand for `ParamSpec::<Self>::new` (lets the closures infer their types).
    fn param<T: ParamKind>(
        name: &'static str,
        description: &'static str,
        get: fn(&Self) -> &T,
        get_mut: fn(&mut Self) -> &mut T,
    ) -> ParamSpec<Self> {
        ParamSpec::new(name, description, get, get_mut)
    }
    /// Old names of renamed parameters, `(old, new)`: giving an old name is refused with the new
    /// one in the message (one name per concept; no silent alias).
    fn renamed() -> &'static [(&'static str, &'static str)] {
        &[]
    }
    /// Cross-field rules (each field's own range is already checked). Name the key in the error.
    fn validate(&self) -> Result<(), ParamError> {
        Ok(())
    }
}

/// For nodes without parameters of their own.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct NoParams;

impl NodeParams for NoParams {
    fn specs() -> Vec<ParamSpec<Self>> {
        Vec::new()
    }
}

/// The error for a name `P` does not declare: renamed (with the new name) or unknown.
fn unknown_param<P: NodeParams>(specs: &[ParamSpec<P>], name: &str, origin: &str) -> ParamError {
    if let Some((old, new)) = P::renamed().iter().find(|(old, _)| *old == name) {
        return ParamError::Renamed {
            old: old.to_string(),
            new: new.to_string(),
        };
    }
    ParamError::Unknown {
        name: name.to_string(),
        origin: origin.to_string(),
        known: specs
            .iter()
            .map(|s| s.name)
            .chain(BUILTIN_PARAMS.iter().copied())
            .collect::<Vec<_>>()
            .join(", "),
    }
}

struct Inner<P> {
    specs: Vec<ParamSpec<P>>,
    value: RwLock<P>,
    started: AtomicBool,
    version: AtomicU64,
    /// Tasks waiting in [`Params::changed`].
    waiters: Mutex<Vec<Waker>>,
}

/// The live, validated parameters of a node; cheap to clone, shared with the parameter services.
/// Read [`Params::get`] (a copy) or [`Params::read`] each cycle: remote sets apply there.
pub struct Params<P> {
    inner: Arc<Inner<P>>,
}

impl<P> Clone for Params<P> {
    fn clone(&self) -> Self {
        Params {
            inner: Arc::clone(&self.inner),
        }
    }
}

impl<P: NodeParams> std::fmt::Debug for Params<P> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Params")
            .field("names", &self.names())
            .field("version", &self.version())
            .finish()
    }
}

/// Parameter names every node has besides its own (handled by the runtime).
pub const BUILTIN_PARAMS: &[&str] = &["use_sim_time"];

impl<P: NodeParams> Params<P> {
    /// Defaults, then `overrides` `(name, value, origin)` in order, then `validate`.
    /// Unknown keys, wrong types and out-of-range values are errors naming the key.
    pub fn with_overrides(overrides: &[(String, ParamValue, String)]) -> Result<Self, ParamError> {
        let specs = P::specs();
        let mut p = P::default();
        for (name, value, origin) in overrides {
            if BUILTIN_PARAMS.contains(&name.as_str()) {
                continue;
            }
            let spec = specs
                .iter()
                .find(|s| s.name == name)
                .ok_or_else(|| unknown_param(&specs, name, origin))?;
            spec.set(&mut p, value).map_err(|e| ParamError::At {
                origin: origin.clone(),
                source: Box::new(e),
            })?;
        }
        p.validate()?;
        Ok(Params {
            inner: Arc::new(Inner {
                specs,
                value: RwLock::new(p),
                started: AtomicBool::new(false),
                version: AtomicU64::new(0),
                waiters: Mutex::new(Vec::new()),
            }),
        })
    }

    /// Defaults only (validated).
    pub fn defaults() -> Result<Self, ParamError> {
        Self::with_overrides(&[])
    }

    /// A copy of the current values.
    pub fn get(&self) -> P {
        self.read().clone()
    }

    /// A read guard on the current values (do not hold it across `.await`).
    pub fn read(&self) -> RwLockReadGuard<'_, P> {
        self.inner.value.read().unwrap_or_else(|e| e.into_inner())
    }

    /// Increases by one on every accepted change.
    pub fn version(&self) -> u64 {
        self.inner.version.load(Ordering::SeqCst)
    }

    /// Resolves with the new version once [`Params::version`] differs from `seen` (at once when
    /// it already does): `let mut v = p.version(); loop { v = p.changed(v).await; ... }`.
    pub fn changed(&self, seen: u64) -> Changed<'_, P> {
        Changed { params: self, seen }
    }

    /// Declared names.
    pub fn names(&self) -> Vec<&'static str> {
        self.inner.specs.iter().map(|s| s.name).collect()
    }

    /// The declared specs.
    pub fn specs(&self) -> &[ParamSpec<P>] {
        &self.inner.specs
    }

    /// `(name, current value)` of every declared parameter.
    pub fn values(&self) -> Vec<(&'static str, ParamValue)> {
        let p = self.read();
        self.inner.specs.iter().map(|s| (s.name, s.get(&p))).collect()
    }

    /// Would setting `name` to `value` be accepted? (Type, range, read-only, cross-field rules.)
    pub fn check(&self, name: &str, value: &ParamValue) -> Result<P, ParamError> {
        let spec = self
            .inner
            .specs
            .iter()
            .find(|s| s.name == name)
            .ok_or_else(|| unknown_param(&self.inner.specs, name, "set request"))?;
        if spec.read_only && self.inner.started.load(Ordering::SeqCst) {
            return Err(ParamError::ReadOnly { name: name.to_string() });
        }
        let mut candidate = self.get();
        spec.set(&mut candidate, value)?;
        candidate.validate()?;
        Ok(candidate)
    }

    /// Sets one parameter if [`Params::check`] accepts it; on error the old value stays.
    pub fn set(&self, name: &str, value: &ParamValue) -> Result<(), ParamError> {
        self.set_many(&[(name.to_string(), value.clone())])
    }

    /// Sets several parameters as one: all are checked on a candidate, then committed together;
    /// on any error nothing changes.
    pub fn set_many(&self, items: &[(String, ParamValue)]) -> Result<(), ParamError> {
        let mut guard = self.inner.value.write().unwrap_or_else(|e| e.into_inner());
        let mut candidate = guard.clone();
        for (name, value) in items {
            let spec = self
                .inner
                .specs
                .iter()
                .find(|s| s.name == name)
                .ok_or_else(|| unknown_param(&self.inner.specs, name, "set request"))?;
            if spec.read_only && self.inner.started.load(Ordering::SeqCst) {
                return Err(ParamError::ReadOnly { name: name.to_string() });
            }
            spec.set(&mut candidate, value)?;
        }
        candidate.validate()?;
        let changed = self.inner.specs.iter().any(|s| s.get(&guard) != s.get(&candidate));
        if changed {
            *guard = candidate;
            drop(guard);
            self.inner.version.fetch_add(1, Ordering::SeqCst);
            let waiters = std::mem::take(&mut *self.inner.waiters.lock().unwrap_or_else(|e| e.into_inner()));
            for w in waiters {
                w.wake();
            }
        }
        Ok(())
    }

    /// From now on read-only parameters refuse sets (the runtime calls this once the node is up).
    pub fn mark_started(&self) {
        self.inner.started.store(true, Ordering::SeqCst);
    }
}

/// The future of [`Params::changed`].
#[must_use = "futures do nothing unless awaited"]
pub struct Changed<'a, P> {
    params: &'a Params<P>,
    seen: u64,
}

impl<P> Future for Changed<'_, P> {
    type Output = u64;

    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<u64> {
        let inner = &self.params.inner;
        let now = inner.version.load(Ordering::SeqCst);
        if now != self.seen {
            return Poll::Ready(now);
        }
        {
            let mut waiters = inner.waiters.lock().unwrap_or_else(|e| e.into_inner());
            if !waiters.iter().any(|w| w.will_wake(cx.waker())) {
                waiters.push(cx.waker().clone());
            }
        }
        // A change between the first check and the registration woke nobody: check again.
        let now = inner.version.load(Ordering::SeqCst);
        if now != self.seen {
            Poll::Ready(now)
        } else {
            Poll::Pending
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Clone, PartialEq)]
    struct Demo {
        rate_hz: f64,
        beams: usize,
        frame: String,
        min_m: f64,
        max_m: f64,
        joints: Vec<String>,
    }

    impl Default for Demo {
        fn default() -> Self {
            Demo {
                rate_hz: 50.0,
                beams: 360,
                frame: "odom".into(),
                min_m: 0.1,
                max_m: 10.0,
                joints: vec![],
            }
        }
    }

    impl NodeParams for Demo {
        fn specs() -> Vec<ParamSpec<Self>> {
            vec![
                Self::param("rate_hz", "loop rate (Hz)", |p| &p.rate_hz, |p| &mut p.rate_hz).range(1.0, 1000.0),
                Self::param("beams", "beam count", |p| &p.beams, |p| &mut p.beams)
                    .range(1.0, 10000.0)
                    .read_only(),
                Self::param("frame", "world frame", |p| &p.frame, |p| &mut p.frame),
                Self::param("range.min_m", "min range (m)", |p| &p.min_m, |p| &mut p.min_m).range(0.0, 100.0),
                Self::param("range.max_m", "max range (m)", |p| &p.max_m, |p| &mut p.max_m).range(0.0, 100.0),
                Self::param("joints", "joint names", |p| &p.joints, |p| &mut p.joints),
            ]
        }
        fn validate(&self) -> Result<(), ParamError> {
            if self.min_m >= self.max_m {
                return Err(ParamError::invalid(
                    "range.min_m",
                    format!("must be < range.max_m ({})", self.max_m),
                ));
            }
            Ok(())
        }
    }

    /// Runs a future to completion on this thread (parking until woken).
    fn futures_lite_block_on<F: Future>(f: F) -> F::Output {
        struct Unpark(std::thread::Thread);
        impl std::task::Wake for Unpark {
            fn wake(self: Arc<Self>) {
                self.0.unpark();
            }
        }
        let waker = Waker::from(Arc::new(Unpark(std::thread::current())));
        let mut cx = Context::from_waker(&waker);
        let mut f = std::pin::pin!(f);
        loop {
            if let Poll::Ready(v) = f.as_mut().poll(&mut cx) {
                return v;
            }
            std::thread::park();
        }
    }

    fn o(name: &str, v: ParamValue) -> (String, ParamValue, String) {
        (name.to_string(), v, "-p".to_string())
    }

    #[test]
    fn overrides_apply_and_errors_name_the_key() {
        let p = Params::<Demo>::with_overrides(&[
            o("rate_hz", ParamValue::Integer(20)),
            o("joints", ParamValue::StringArray(vec!["a".into()])),
            o("use_sim_time", ParamValue::Boolean(true)),
        ])
        .unwrap();
        assert_eq!(p.get().rate_hz, 20.0);
        assert_eq!(p.get().joints, ["a"]);

        let e = Params::<Demo>::with_overrides(&[o("rat_hz", ParamValue::Double(1.0))]).unwrap_err();
        assert!(
            matches!(&e, ParamError::Unknown { name, .. } if name == "rat_hz"),
            "{e}"
        );
        assert!(e.to_string().contains("rate_hz"), "lists the known names: {e}");

        let e = Params::<Demo>::with_overrides(&[o("rate_hz", ParamValue::Double(0.0))]).unwrap_err();
        assert_eq!(e.to_string(), "-p: parameter `rate_hz` = 0 is out of range [1, 1000]");
        let e = Params::<Demo>::with_overrides(&[o("rate_hz", ParamValue::Double(f64::NAN))]).unwrap_err();
        assert!(matches!(e, ParamError::At { source, .. } if matches!(*source, ParamError::Range { .. })));
        let e = Params::<Demo>::with_overrides(&[o("beams", ParamValue::Integer(-1))]).unwrap_err();
        assert!(
            matches!(&e, ParamError::At { source, .. } if matches!(**source, ParamError::Type { .. })),
            "{e}"
        );
        let e = Params::<Demo>::with_overrides(&[o("frame", ParamValue::Integer(1))]).unwrap_err();
        assert!(e.to_string().contains("`frame`: expected string"), "{e}");
        let e = Params::<Demo>::with_overrides(&[o("range.min_m", ParamValue::Double(20.0))]).unwrap_err();
        assert!(e.to_string().contains("range.min_m"), "{e}");
    }

    #[test]
    fn refused_set_keeps_old_value() {
        let p = Params::<Demo>::defaults().unwrap();
        let waiter = p.clone();
        let changed = std::thread::spawn(move || futures_lite_block_on(waiter.changed(0)));
        p.set("rate_hz", &ParamValue::Double(10.0)).unwrap();
        assert_eq!(p.get().rate_hz, 10.0);
        assert_eq!(p.version(), 1);
        assert_eq!(changed.join().unwrap(), 1, "a waiter wakes on an accepted change");
        assert!(p.set("rate_hz", &ParamValue::Double(5000.0)).is_err());
        assert!(p.set("range.max_m", &ParamValue::Double(0.05)).is_err());
        assert_eq!(p.get().rate_hz, 10.0);
        assert_eq!(p.get().max_m, 10.0);
        assert_eq!(p.version(), 1);
        p.set("beams", &ParamValue::Integer(10)).unwrap();
        p.mark_started();
        assert_eq!(
            p.set("beams", &ParamValue::Integer(20)).unwrap_err(),
            ParamError::ReadOnly { name: "beams".into() }
        );
        assert_eq!(p.get().beams, 10);
    }
}
