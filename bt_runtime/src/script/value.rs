//! Values, located errors and the environment trait of the scripting language.

use std::fmt;

use thiserror::Error;

/// A value produced or stored by a script.
///
/// BT.CPP keeps every number in an `Any` (int64 or double) and booleans as numbers; here booleans,
/// integers and doubles are distinct variants, but booleans still take part in arithmetic and
/// comparisons as `0`/`1` exactly as they do in BT.CPP.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum ScriptValue {
    /// An entry that exists but holds no value yet (BT.CPP's empty `Any`).
    #[default]
    Empty,
    Bool(bool),
    Int(i64),
    Double(f64),
    Str(String),
}

impl ScriptValue {
    /// Short type name used in error messages: `empty`, `bool`, `int`, `double` or `string`.
    pub fn type_name(&self) -> &'static str {
        match self {
            ScriptValue::Empty => "empty",
            ScriptValue::Bool(_) => "bool",
            ScriptValue::Int(_) => "int",
            ScriptValue::Double(_) => "double",
            ScriptValue::Str(_) => "string",
        }
    }

    /// Loose truthiness: `false`, `0`, `0.0`, `NaN`, `""` and `Empty` are false, everything else true.
    ///
    /// This is *not* what BT.CPP's `ScriptCondition` and `_skipIf` use; for those call
    /// [`ScriptValue::as_condition`], which is as strict as BT.CPP's `cast<bool>()`.
    pub fn is_truthy(&self) -> bool {
        match self {
            ScriptValue::Empty => false,
            ScriptValue::Bool(b) => *b,
            ScriptValue::Int(i) => *i != 0,
            ScriptValue::Double(d) => *d != 0.0 && !d.is_nan(),
            ScriptValue::Str(s) => !s.is_empty(),
        }
    }

    /// The value as a condition result, with BT.CPP's `Any::cast<bool>()` rules: a boolean, or a
    /// number that is exactly 0 or 1. Anything else (2, 0.5, a string, empty) is an error, as it
    /// is in BT.CPP (`Implicit casting to bool is not allowed`).
    pub fn as_condition(&self) -> Result<bool, ScriptError> {
        match self {
            ScriptValue::Bool(b) => Ok(*b),
            ScriptValue::Int(0) => Ok(false),
            ScriptValue::Int(1) => Ok(true),
            ScriptValue::Double(0.0) => Ok(false),
            ScriptValue::Double(1.0) => Ok(true),
            ScriptValue::Empty => Err(ScriptError::env("the script result is empty, expected a boolean")),
            other => Err(ScriptError::env(format!(
                "the script result {} '{other}' is not a boolean (expected true/false or 0/1)",
                other.type_name()
            ))),
        }
    }

    /// The value as `f64` when it is a number or a boolean (`true` = 1).
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            ScriptValue::Bool(b) => Some(f64::from(u8::from(*b))),
            ScriptValue::Int(i) => Some(*i as f64),
            ScriptValue::Double(d) => Some(*d),
            _ => None,
        }
    }

    /// The value as `i64` when it is an integer, a boolean, or a double with an exact integer value.
    pub fn as_i64(&self) -> Option<i64> {
        match self {
            ScriptValue::Bool(b) => Some(i64::from(*b)),
            ScriptValue::Int(i) => Some(*i),
            ScriptValue::Double(d) => exact_i64(*d),
            _ => None,
        }
    }

    /// The string slice when the value is a string.
    pub fn as_str(&self) -> Option<&str> {
        match self {
            ScriptValue::Str(s) => Some(s),
            _ => None,
        }
    }
}

/// `d` as an `i64` when it is finite, integral and in range.
#[inline]
pub(crate) fn exact_i64(d: f64) -> Option<i64> {
    // 2^63 is exactly representable; every double below it and >= -2^63 fits in an i64 (NaN
    // and infinities are outside). In range, `d as i64` truncates; it is `d` itself exactly when
    // `d` is integral (a double with a fraction is below 2^52, so the integer converts back
    // exactly). No `fract()`: it is a libm call.
    const LIMIT: f64 = 9_223_372_036_854_775_808.0;
    if (-LIMIT..LIMIT).contains(&d) {
        let i = d as i64;
        (i as f64 == d).then_some(i)
    } else {
        None
    }
}

/// Text form: integers without a decimal point, doubles in Rust's shortest round-trip form
/// (`2.5`, `3` for 3.0, `1e300`), booleans `true`/`false`, strings verbatim, `Empty` as the empty string.
/// This is also what `..` concatenation uses (BT.CPP would print doubles with `%f`, `2.500000`).
impl fmt::Display for ScriptValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScriptValue::Empty => Ok(()),
            ScriptValue::Bool(b) => write!(f, "{b}"),
            ScriptValue::Int(i) => write!(f, "{i}"),
            ScriptValue::Double(d) => write_double(f, *d),
            ScriptValue::Str(s) => f.write_str(s),
        }
    }
}

/// Shortest round-trip digits; exponent form outside 1e-5..1e16 so huge values stay short (`1e300`).
pub(crate) fn write_double(out: &mut impl fmt::Write, d: f64) -> fmt::Result {
    let a = d.abs();
    if a != 0.0 && a.is_finite() && !(1e-5..1e16).contains(&a) {
        write!(out, "{d:e}")
    } else {
        write!(out, "{d}")
    }
}

impl From<bool> for ScriptValue {
    fn from(v: bool) -> Self {
        ScriptValue::Bool(v)
    }
}
impl From<i64> for ScriptValue {
    fn from(v: i64) -> Self {
        ScriptValue::Int(v)
    }
}
impl From<i32> for ScriptValue {
    fn from(v: i32) -> Self {
        ScriptValue::Int(i64::from(v))
    }
}
impl From<f64> for ScriptValue {
    fn from(v: f64) -> Self {
        ScriptValue::Double(v)
    }
}
impl From<&str> for ScriptValue {
    fn from(v: &str) -> Self {
        ScriptValue::Str(v.to_owned())
    }
}
impl From<String> for ScriptValue {
    fn from(v: String) -> Self {
        ScriptValue::Str(v)
    }
}

/// Where the scripting language reads and writes variables (the blackboard) and finds enums.
///
/// Keys are passed exactly as written in the script, including a leading `@` for BT.CPP's
/// root-blackboard references (`@battery := 3`): resolving `@` is the environment's job.
/// For a tick that allocates nothing, `get` of a numeric/boolean entry and `set` of an existing
/// key must not allocate (a `HashMap<String, _>` looked up with `&str` does not).
pub trait ScriptEnv {
    /// `None`: no such entry. `Some(ScriptValue::Empty)`: the entry exists but holds no value
    /// (e.g. declared by a port). `=` and compound assignments need `Some`.
    fn get(&self, key: &str) -> Option<ScriptValue>;
    /// Store a value, creating the entry if needed. The evaluator has already converted the value
    /// to the type of the current value (if any); the environment may still refuse it (a typed,
    /// empty entry), with [`ScriptError::env`]; the evaluator adds the location.
    fn set(&mut self, key: &str, v: ScriptValue) -> Result<(), ScriptError>;
    /// The integer value of a user-registered enum name (`RED`), if any. Enums shadow keys when
    /// read, as in BT.CPP.
    fn enum_value(&self, name: &str) -> Option<i64>;

    /// Whether entry `key` has a type declared by a port (BT.CPP's entry `info`, not
    /// `AnyTypeAllowed`): the first value written by a script then goes through
    /// [`ScriptEnv::store_converted`] when it is a string.
    fn entry_is_typed(&self, _key: &str) -> bool {
        false
    }
    /// Stores the string `s` into entry `key` converted by the parser of the entry's declared
    /// type (BT.CPP's `entry_info->converter()`); `None` when the entry has no such parser.
    fn store_converted(&mut self, _key: &str, _s: &str) -> Option<Result<(), ScriptError>> {
        None
    }

    /// An identity of this environment's name resolution: two environments with the same
    /// identity map every key to the same entry handle, forever, and have the same enums. A
    /// program caches the handles of its keys per identity, so a tick reads and writes entries by
    /// index instead of looking names up. `None` (the default): no caching.
    fn resolution_owner(&self) -> Option<u64> {
        None
    }
    /// The stable handle of existing entry `key` (only called when
    /// [`ScriptEnv::resolution_owner`] is `Some`).
    fn resolve_handle(&self, _key: &str) -> Option<u32> {
        None
    }
    /// The value of the entry behind `handle` (from [`ScriptEnv::resolve_handle`]); `None` when
    /// the entry was removed since.
    fn get_by_handle(&self, _handle: u32) -> Option<ScriptValue> {
        None
    }
    /// [`ScriptEnv::set`] on the entry behind `handle`; `key` is its name, for messages.
    fn set_by_handle(&mut self, _handle: u32, key: &str, v: ScriptValue) -> Result<(), ScriptError> {
        self.set(key, v)
    }
}

/// A position in a script: byte offset plus 1-based line and column (column counted in characters).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Location {
    pub offset: usize,
    pub line: u32,
    pub column: u32,
}

impl Location {
    /// Placeholder for errors raised by an environment before the evaluator locates them.
    pub const UNKNOWN: Location = Location {
        offset: usize::MAX,
        line: 0,
        column: 0,
    };

    /// Locate byte `offset` in `src` (clamped to the end and to a character boundary).
    pub fn in_source(src: &str, offset: usize) -> Location {
        let mut offset = offset.min(src.len());
        while !src.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &src[..offset];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let line = 1 + before.bytes().filter(|&b| b == b'\n').count();
        let column = 1 + before[line_start..].chars().count();
        Location {
            offset,
            line: line.try_into().unwrap_or(u32::MAX),
            column: column.try_into().unwrap_or(u32::MAX),
        }
    }

    pub fn is_unknown(&self) -> bool {
        self.line == 0
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_unknown() {
            f.write_str("unknown position")
        } else if self.line == 1 {
            write!(f, "column {}", self.column)
        } else {
            write!(f, "line {}, column {}", self.line, self.column)
        }
    }
}

/// A script that does not parse, or fails while running. Both carry the location in the script,
/// e.g. `script error at column 7: expected an expression after '+', found end of script`.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ScriptError {
    /// The script does not parse (reported when the tree is loaded).
    #[error("script error at {at}: {message}")]
    Syntax { at: Location, message: String },
    /// The script parsed but failed while running (missing key, type mismatch, ...).
    #[error("script error at {at}: {message}")]
    Eval { at: Location, message: String },
}

impl ScriptError {
    /// An evaluation error raised by a [`ScriptEnv`] (or a caller); the evaluator fills in the location.
    pub fn env(message: impl Into<String>) -> Self {
        ScriptError::Eval {
            at: Location::UNKNOWN,
            message: message.into(),
        }
    }

    pub fn location(&self) -> Location {
        match self {
            ScriptError::Syntax { at, .. } | ScriptError::Eval { at, .. } => *at,
        }
    }

    /// The message without the location prefix.
    pub fn message(&self) -> &str {
        match self {
            ScriptError::Syntax { message, .. } | ScriptError::Eval { message, .. } => message,
        }
    }

    /// Fill in the location when it is still unknown.
    pub(crate) fn located(mut self, src: &str, offset: usize) -> Self {
        let (ScriptError::Syntax { at, .. } | ScriptError::Eval { at, .. }) = &mut self;
        if at.is_unknown() {
            *at = Location::in_source(src, offset);
        }
        self
    }
}
