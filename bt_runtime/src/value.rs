//! Blackboard values and the [`PortValue`] trait through which typed ports read, write and parse
//! literals (BT.CPP's `convertFromString<T>`); users implement it for their own types.

use std::any::Any;
use std::collections::VecDeque;
use std::fmt;
use std::sync::{Arc, Mutex};

use crate::status::NodeStatus;

/// A value stored in a blackboard entry or a parsed port literal.
///
/// Numbers, booleans and strings have their own variants (so scripts and the CLI can read them);
/// any other type lives in [`Value::Any`].
#[derive(Debug, Default)]
pub enum Value {
    /// The entry exists but holds nothing yet (an output port never written).
    #[default]
    Empty,
    Bool(bool),
    Int(i64),
    Double(f64),
    Str(String),
    /// A user type (pose, duration, queue...).
    Any(Box<dyn AnyValue>),
}

impl Clone for Value {
    fn clone(&self) -> Self {
        match self {
            Value::Empty => Value::Empty,
            Value::Bool(b) => Value::Bool(*b),
            Value::Int(i) => Value::Int(*i),
            Value::Double(d) => Value::Double(*d),
            Value::Str(s) => Value::Str(s.clone()),
            Value::Any(a) => Value::Any(a.clone_box()),
        }
    }
}

impl Value {
    /// True for [`Value::Empty`].
    pub fn is_empty(&self) -> bool {
        matches!(self, Value::Empty)
    }

    /// The value as text, the way `omninav bt run` prints blackboards: integers without a decimal
    /// point, doubles in their shortest round-trip form, `true`/`false`, strings verbatim.
    /// `None` for [`Value::Empty`].
    pub fn to_text(&self) -> Option<String> {
        Some(match self {
            Value::Empty => return None,
            Value::Bool(b) => b.to_string(),
            Value::Int(i) => i.to_string(),
            Value::Double(d) => format_double(*d),
            Value::Str(s) => s.clone(),
            Value::Any(a) => a.to_text(),
        })
    }

    /// Copies `other` into `self`, reusing `self`'s allocation when both are strings.
    pub fn assign_from(&mut self, other: &Value) {
        match (&mut *self, other) {
            (Value::Str(dst), Value::Str(src)) => dst.clone_from(src),
            _ => *self = other.clone(),
        }
    }
}

/// Shortest round-trip form of a double (`0.1`, `2.5e-7`, `1e21`, `3`): the shortest digits that
/// read back to the same value, in exponent form for very large or small magnitudes.
pub fn format_double(d: f64) -> String {
    let a = d.abs();
    if d.is_finite() && a != 0.0 && !(1e-5..1e16).contains(&a) {
        format!("{d:e}")
    } else {
        format!("{d}")
    }
}

/// A double as C++'s `std::to_string` prints it (`%f`: `3.500000`, `inf`, `nan`): how BT.CPP
/// turns a number into a string (script concatenation, a double read through a string port).
pub fn write_double_fixed(out: &mut impl fmt::Write, d: f64) -> fmt::Result {
    if d.is_nan() {
        out.write_str(if d.is_sign_negative() { "-nan" } else { "nan" })
    } else if d.is_infinite() {
        out.write_str(if d < 0.0 { "-inf" } else { "inf" })
    } else {
        write!(out, "{d:.6}")
    }
}

/// A user type stored in [`Value::Any`]. Implemented for every [`PortValue`].
pub trait AnyValue: Send + fmt::Debug {
    /// For downcasting.
    fn as_any(&self) -> &dyn Any;
    /// For in-place assignment without reallocating.
    fn as_any_mut(&mut self) -> &mut dyn Any;
    /// A boxed copy.
    fn clone_box(&self) -> Box<dyn AnyValue>;
    /// Text form (for printing blackboards and for scripts).
    fn to_text(&self) -> String;
    /// The port type name (`geometry_msgs::msg::PoseStamped`).
    fn type_name(&self) -> &'static str;
}

impl<T: PortValue> AnyValue for T {
    fn as_any(&self) -> &dyn Any {
        self
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
    fn clone_box(&self) -> Box<dyn AnyValue> {
        Box::new(self.clone())
    }
    fn to_text(&self) -> String {
        self.to_port_string()
    }
    fn type_name(&self) -> &'static str {
        T::TYPE_NAME
    }
}

/// A type that ports can carry: parsed from XML literals, stored in blackboards, read back.
///
/// For a user type, implement `TYPE_NAME` and `from_port_str`; the rest has defaults that store the
/// value as [`Value::Any`]:
///
/// ```
/// use bt_runtime::PortValue;
/// #[derive(Debug, Clone, PartialEq)]
/// struct Pose2D { x_m: f64, y_m: f64, yaw_rad: f64 }
/// impl PortValue for Pose2D {
///     const TYPE_NAME: &'static str = "Pose2D";
///     fn from_port_str(s: &str) -> Result<Self, String> {
///         let v: Vec<f64> = s.split(';').map(|p| p.trim().parse::<f64>().map_err(|e| e.to_string()))
///             .collect::<Result<_, _>>()?;
///         match v[..] { [x_m, y_m, yaw_rad] => Ok(Pose2D { x_m, y_m, yaw_rad }),
///                       _ => Err(format!("expected x;y;yaw, got {} numbers", v.len())) }
///     }
/// }
/// assert!(Pose2D::from_port_str("1;2;0.5").is_ok());
/// ```
pub trait PortValue: Sized + Clone + Send + fmt::Debug + 'static {
    /// The type name used in `<TreeNodesModel>` and for type checks of blackboard entries
    /// (BT.CPP's demangled names: `int`, `double`, `std::string`, `bool`, `unsigned int`).
    const TYPE_NAME: &'static str;

    /// Parses an XML literal (or a string stored in the blackboard).
    fn from_port_str(s: &str) -> Result<Self, String>;

    /// Wraps the value for storage.
    fn into_value(self) -> Value {
        Value::Any(Box::new(self))
    }

    /// Reads a stored value: the same type, or a string that parses (BT.CPP converts strings).
    fn from_value(v: &Value) -> Option<Self> {
        match v {
            Value::Any(a) => a.as_any().downcast_ref::<Self>().cloned(),
            Value::Str(s) => Self::from_port_str(s).ok(),
            _ => None,
        }
    }

    /// Stores the value into `slot`, in place when it already holds this type (no allocation).
    fn assign_into(self, slot: &mut Value) {
        if let Value::Any(a) = slot {
            if let Some(dst) = a.as_any_mut().downcast_mut::<Self>() {
                *dst = self;
                return;
            }
        }
        *slot = self.into_value();
    }

    /// Text form, for printing (defaults to `Debug`).
    fn to_port_string(&self) -> String {
        format!("{self:?}")
    }
}

/// Parses a literal into a stored [`Value`] with `T`'s parser (used by port specs).
pub fn parse_as<T: PortValue>(s: &str) -> Result<Value, String> {
    T::from_port_str(s).map(PortValue::into_value)
}

fn parse_bool(s: &str) -> Result<bool, String> {
    match s.trim() {
        "true" | "True" | "TRUE" | "1" => Ok(true),
        "false" | "False" | "FALSE" | "0" => Ok(false),
        other => Err(format!("`{other}` is not a boolean (true/false/1/0)")),
    }
}

impl PortValue for bool {
    const TYPE_NAME: &'static str = "bool";
    fn from_port_str(s: &str) -> Result<Self, String> {
        parse_bool(s)
    }
    fn into_value(self) -> Value {
        Value::Bool(self)
    }
    fn from_value(v: &Value) -> Option<Self> {
        match v {
            Value::Bool(b) => Some(*b),
            Value::Int(i) if *i == 0 || *i == 1 => Some(*i == 1),
            // C++'s double-to-bool, as BT.CPP's `convertNumber`: non-zero is true.
            Value::Double(d) => Some(*d != 0.0),
            Value::Str(s) => parse_bool(s).ok(),
            _ => None,
        }
    }
    fn assign_into(self, slot: &mut Value) {
        *slot = Value::Bool(self);
    }
    fn to_port_string(&self) -> String {
        self.to_string()
    }
}

fn int_from_value(v: &Value) -> Option<i64> {
    match v {
        Value::Int(i) => Some(*i),
        Value::Bool(b) => Some(i64::from(*b)),
        Value::Double(d) if d.fract() == 0.0 && d.is_finite() && d.abs() < 9.0e15 => Some(*d as i64),
        Value::Str(s) => parse_int_prefix(s),
        _ => None,
    }
}

/// An integer as BT.CPP's `convertFromString` reads it (C++'s `from_chars`): an optional `-` and
/// decimal digits at the start of the text, the rest ignored (`4.5` reads 4, `0x10` reads 0); no
/// leading space or `+`; out of range is an error.
pub fn parse_int_prefix(s: &str) -> Option<i64> {
    let b = s.as_bytes();
    let start = usize::from(b.first() == Some(&b'-'));
    let digits = b[start..].iter().take_while(|c| c.is_ascii_digit()).count();
    if digits == 0 {
        return None;
    }
    s[..start + digits].parse::<i64>().ok()
}

/// A double as BT.CPP reads it (C++'s `from_chars`, whole text): no leading space, `+` or hex.
pub fn parse_f64_strict(s: &str) -> Option<f64> {
    let t = s.strip_prefix('-').unwrap_or(s);
    if t.is_empty() || t.starts_with(['+', ' ', '\t', '\n']) || t.starts_with("0x") || t.starts_with("0X") {
        return None;
    }
    s.parse::<f64>().ok()
}

macro_rules! int_port_value {
    ($t:ty, $name:expr) => {
        impl PortValue for $t {
            const TYPE_NAME: &'static str = $name;
            fn from_port_str(s: &str) -> Result<Self, String> {
                parse_int_prefix(s)
                    .and_then(|i| <$t>::try_from(i).ok())
                    .ok_or_else(|| format!("`{s}` is not a valid {} (digits, optionally after a `-`)", $name))
            }
            fn into_value(self) -> Value {
                Value::Int(self as i64)
            }
            fn from_value(v: &Value) -> Option<Self> {
                int_from_value(v).and_then(|i| <$t>::try_from(i).ok())
            }
            fn assign_into(self, slot: &mut Value) {
                *slot = Value::Int(self as i64);
            }
            fn to_port_string(&self) -> String {
                self.to_string()
            }
        }
    };
}
int_port_value!(i32, "int");
int_port_value!(u32, "unsigned int");
int_port_value!(i64, "int64_t");
int_port_value!(u64, "uint64_t");
int_port_value!(u16, "unsigned short");
int_port_value!(i16, "short");
int_port_value!(u8, "unsigned char");
int_port_value!(usize, "size_t");

fn double_from_value(v: &Value) -> Option<f64> {
    match v {
        Value::Double(d) => Some(*d),
        Value::Int(i) => Some(*i as f64),
        Value::Bool(b) => Some(f64::from(u8::from(*b))),
        Value::Str(s) => parse_f64_strict(s),
        _ => None,
    }
}

impl PortValue for f64 {
    const TYPE_NAME: &'static str = "double";
    fn from_port_str(s: &str) -> Result<Self, String> {
        parse_f64_strict(s).ok_or_else(|| format!("`{s}` is not a valid double"))
    }
    fn into_value(self) -> Value {
        Value::Double(self)
    }
    fn from_value(v: &Value) -> Option<Self> {
        double_from_value(v)
    }
    fn assign_into(self, slot: &mut Value) {
        *slot = Value::Double(self);
    }
    fn to_port_string(&self) -> String {
        format_double(*self)
    }
}

impl PortValue for f32 {
    const TYPE_NAME: &'static str = "float";
    fn from_port_str(s: &str) -> Result<Self, String> {
        parse_f64_strict(s)
            .map(|d| d as f32)
            .ok_or_else(|| format!("`{s}` is not a valid float"))
    }
    fn into_value(self) -> Value {
        Value::Double(f64::from(self))
    }
    fn from_value(v: &Value) -> Option<Self> {
        double_from_value(v).map(|d| d as f32)
    }
    fn assign_into(self, slot: &mut Value) {
        *slot = Value::Double(f64::from(self));
    }
    fn to_port_string(&self) -> String {
        format_double(f64::from(*self))
    }
}

impl PortValue for String {
    const TYPE_NAME: &'static str = "std::string";
    fn from_port_str(s: &str) -> Result<Self, String> {
        Ok(s.to_string())
    }
    fn into_value(self) -> Value {
        Value::Str(self)
    }
    /// BT.CPP's `cast<std::string>()`: integers (booleans too) in decimal, doubles as
    /// `std::to_string` prints them (`%f`: `3.500000`), user types in their text form.
    fn from_value(v: &Value) -> Option<Self> {
        match v {
            Value::Empty => None,
            Value::Bool(b) => Some(u8::from(*b).to_string()),
            Value::Double(d) => {
                let mut s = String::new();
                write_double_fixed(&mut s, *d).ok()?;
                Some(s)
            }
            other => other.to_text(),
        }
    }
    fn assign_into(self, slot: &mut Value) {
        *slot = Value::Str(self);
    }
    fn to_port_string(&self) -> String {
        self.clone()
    }
}

impl PortValue for NodeStatus {
    const TYPE_NAME: &'static str = "BT::NodeStatus";
    fn from_port_str(s: &str) -> Result<Self, String> {
        NodeStatus::parse(s)
            .ok_or_else(|| format!("`{s}` is not a NodeStatus (SUCCESS, FAILURE, RUNNING, SKIPPED, IDLE)"))
    }
    fn from_value(v: &Value) -> Option<Self> {
        // BT.CPP reads an enum from a number (its code) or a string holding a number, never
        // from a status name stored as a string.
        let code = match v {
            Value::Any(a) => return a.as_any().downcast_ref::<Self>().copied(),
            Value::Int(i) => *i,
            Value::Str(s) => parse_int_prefix(s)?,
            _ => return None,
        };
        Some(match code {
            0 => NodeStatus::Idle,
            1 => NodeStatus::Running,
            2 => NodeStatus::Success,
            3 => NodeStatus::Failure,
            4 => NodeStatus::Skipped,
            _ => return None,
        })
    }
    fn to_port_string(&self) -> String {
        self.as_str().to_string()
    }
}

/// A queue shared through the blackboard, as BT.CPP's `SharedQueue<T>` (a `shared_ptr<deque<T>>`):
/// `LoopInt` and friends pop from it. Literal form: items separated by `;`.
#[derive(Debug, Default)]
pub struct SharedQueue<T>(pub Arc<Mutex<VecDeque<T>>>);

impl<T> Clone for SharedQueue<T> {
    fn clone(&self) -> Self {
        SharedQueue(Arc::clone(&self.0))
    }
}

impl<T> SharedQueue<T> {
    /// A new queue holding `items`.
    pub fn new(items: impl IntoIterator<Item = T>) -> Self {
        SharedQueue(Arc::new(Mutex::new(items.into_iter().collect())))
    }
    /// Pops the front item.
    pub fn pop_front(&self) -> Option<T> {
        self.0.lock().map(|mut q| q.pop_front()).unwrap_or(None)
    }
    /// Number of items.
    pub fn len(&self) -> usize {
        self.0.lock().map(|q| q.len()).unwrap_or(0)
    }
    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

macro_rules! queue_port_value {
    ($t:ty, $name:expr) => {
        impl PortValue for SharedQueue<$t> {
            const TYPE_NAME: &'static str = $name;
            fn from_port_str(s: &str) -> Result<Self, String> {
                let mut items = VecDeque::new();
                if !s.trim().is_empty() {
                    for part in s.split(';') {
                        items.push_back(<$t as PortValue>::from_port_str(part)?);
                    }
                }
                Ok(SharedQueue(Arc::new(Mutex::new(items))))
            }
            fn to_port_string(&self) -> String {
                let q = match self.0.lock() {
                    Ok(q) => q,
                    Err(_) => return String::new(),
                };
                q.iter().map(|v| v.to_port_string()).collect::<Vec<_>>().join(";")
            }
        }
    };
}
queue_port_value!(i32, "std::shared_ptr<std::deque<int, std::allocator<int> > >");
queue_port_value!(f64, "std::shared_ptr<std::deque<double, std::allocator<double> > >");
queue_port_value!(bool, "std::shared_ptr<std::deque<bool, std::allocator<bool> > >");
queue_port_value!(
    String,
    "std::shared_ptr<std::deque<std::string, std::allocator<std::string> > >"
);

macro_rules! vec_port_value {
    ($t:ty, $name:expr) => {
        /// BT.CPP's `std::vector<T>` ports: literal items separated by `;`.
        impl PortValue for Vec<$t> {
            const TYPE_NAME: &'static str = $name;
            fn from_port_str(s: &str) -> Result<Self, String> {
                if s.trim().is_empty() {
                    return Ok(Vec::new());
                }
                s.split(';').map(<$t as PortValue>::from_port_str).collect()
            }
            fn to_port_string(&self) -> String {
                self.iter()
                    .map(|v| v.to_port_string())
                    .collect::<Vec<_>>()
                    .join(";")
            }
        }
    };
}
vec_port_value!(i32, "std::vector<int, std::allocator<int> >");
vec_port_value!(f64, "std::vector<double, std::allocator<double> >");
vec_port_value!(bool, "std::vector<bool, std::allocator<bool> >");
vec_port_value!(String, "std::vector<std::string, std::allocator<std::string> >");

/// The value of an untyped port (BT.CPP's `AnyTypeAllowed`/`BT::Any`): whatever is stored, read as a
/// [`Value`]; literals stay strings.
#[derive(Debug, Clone, Default)]
pub struct AnyPort(pub Value);

impl PortValue for AnyPort {
    const TYPE_NAME: &'static str = "";
    fn from_port_str(s: &str) -> Result<Self, String> {
        Ok(AnyPort(Value::Str(s.to_string())))
    }
    fn into_value(self) -> Value {
        self.0
    }
    fn from_value(v: &Value) -> Option<Self> {
        if v.is_empty() {
            None
        } else {
            Some(AnyPort(v.clone()))
        }
    }
    fn assign_into(self, slot: &mut Value) {
        *slot = self.0;
    }
    fn to_port_string(&self) -> String {
        self.0.to_text().unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doubles_print_in_shortest_round_trip_form() {
        for (d, s) in [
            (0.1, "0.1"),
            (2.5e-7, "2.5e-7"),
            (1e21, "1e21"),
            (3.0, "3"),
            (-0.5, "-0.5"),
            (123456.789, "123456.789"),
        ] {
            assert_eq!(format_double(d), s);
            assert_eq!(format_double(d).parse::<f64>().unwrap(), d);
        }
    }

    #[test]
    fn typed_reads_convert_like_bt_cpp() {
        assert_eq!(i32::from_value(&Value::Str("42".into())), Some(42));
        assert_eq!(f64::from_value(&Value::Int(2)), Some(2.0));
        assert_eq!(i32::from_value(&Value::Double(2.5)), None);
        assert_eq!(u32::from_value(&Value::Int(-1)), None);
        assert_eq!(bool::from_value(&Value::Str("true".into())), Some(true));
        assert_eq!(String::from_value(&Value::Int(7)), Some("7".into()));
        assert!(SharedQueue::<i32>::from_port_str("1;x").is_err());
        assert_eq!(SharedQueue::<i32>::from_port_str("1;2;3").unwrap().len(), 3);
    }
}
