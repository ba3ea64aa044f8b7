//! Evaluation of a parsed script against a [`ScriptEnv`], with BT.CPP 4.10's value model
//! (`scripting/operators.hpp`, `Any::copyInto`), checked case by case by the differential suite.
//!
//! No allocation for numeric programs: values are evaluated into [`Val`], whose strings borrow
//! string literals from the program (`Cow::Borrowed`); the AST is a flat arena walked by index;
//! keys are resolved once to entry handles (see [`ScriptEnv::resolution_owner`]); chained
//! comparisons iterate over a precomputed slice. Only string operations (`..`, string `+`,
//! reading a string entry, a string result) allocate, and errors (which end the tick anyway).
//!
//! Semantics, as BT.CPP 4.10:
//! - Numbers are integers (`int64`, from integer literals and integer entries) or doubles.
//!   `true`/`false` are the doubles 1 and 0; a registered enum name reads as a double.
//! - `+ - * /` on two numbers compute in double and give a double (`2 + 3` is `5.0`, `7 / 2` is
//!   `3.5`, `1 / 0` is `inf`); an integer beyond 2^53 cannot take part (precision loss error).
//! - `+` on two strings concatenates; `..` concatenates string..string, string..number and
//!   number..string, numbers printed as C++ does (`3`, `3.500000`); anything else is an error.
//! - `& | ^ ~` need integral operands (`2.0` is accepted, `5.1` is an error) and give a double.
//! - `&& ||` evaluate both sides (no short-circuit) and give 1.0/0.0; an integer operand must be
//!   0 or 1, a double operand is true when non-zero (C++'s double-to-bool).
//! - Comparisons chain (`1 < x < 3`) and give 1.0/0.0; doubles are equal within `f32::EPSILON`
//!   (absolute); two strings compare lexicographically; a string compared with a number is
//!   converted (`'true'`, `'false'`, an enum name, or a number), else it is an error.
//! - `c ? a : b`: `c` is a number (non-zero is true), or a string holding a number.
//! - Reading a name: an enum registered under that name wins, then the blackboard; a missing key
//!   is an error, an empty entry evaluates to empty, which every operator rejects.
//! - `:=` creates the entry (before evaluating the right side, so a failing right side leaves it
//!   empty) or overwrites one; `=` needs an existing entry. The first value of an empty entry is
//!   stored as it is; after that the entry keeps its kind: a number entry converts numbers
//!   (an integer entry only takes integral values) and strings holding numbers, a string entry
//!   takes strings, an entry whose port declared a type converts strings with that type's
//!   parser.
//! - `+= -= *= /=` need an existing, non-empty number (or `+=` on two strings), compute in
//!   double and convert back to the entry's kind (`x := 3; x /= 2` fails: 1.5 is not integral).
//!
//! Deliberate differences (found at load time instead of at run time): see `parser.rs`.

use std::borrow::Cow;

use super::fast::{FastEnv, Num};
use super::parser::{AssignOp, BinOp, CmpOp, Node, NodeId, Program, UnOp, ENUM_NAME, UNRESOLVED};
use super::value::{exact_i64, Location, ScriptEnv, ScriptError, ScriptValue};

/// A value during evaluation; strings borrow literals from the program.
#[derive(Debug, Clone, PartialEq)]
enum Val<'p> {
    Empty,
    Int(i64),
    Double(f64),
    Str(Cow<'p, str>),
}

/// Largest integer a double holds exactly (BT.CPP refuses to convert larger ones).
pub(super) const EXACT_INT: u64 = 1 << 53;

impl Val<'_> {
    fn into_value(self) -> ScriptValue {
        match self {
            Val::Empty => ScriptValue::Empty,
            Val::Int(i) => ScriptValue::Int(i),
            Val::Double(d) => ScriptValue::Double(d),
            Val::Str(s) => ScriptValue::Str(s.into_owned()),
        }
    }

    fn is_number(&self) -> bool {
        matches!(self, Val::Int(_) | Val::Double(_))
    }

    /// BT.CPP's `cast<double>()` of a number.
    fn f(&self) -> Result<f64, String> {
        match self {
            Val::Int(i) if i.unsigned_abs() > EXACT_INT => Err(format!(
                "loss of precision when converting the large integer {i} to a double"
            )),
            Val::Int(i) => Ok(*i as f64),
            Val::Double(d) => Ok(*d),
            _ => Err("not a number".to_owned()),
        }
    }

    /// BT.CPP's `cast<int64_t>()` of a number: doubles must be integral.
    fn exact_int(&self) -> Option<i64> {
        match self {
            Val::Int(i) => Some(*i),
            Val::Double(d) => exact_i64(*d),
            _ => None,
        }
    }

    /// BT.CPP's `cast<bool>()` of a number: integers 0/1, doubles C-style (non-zero is true).
    fn truth(&self) -> Option<bool> {
        match self {
            Val::Int(0) => Some(false),
            Val::Int(1) => Some(true),
            Val::Double(d) => Some(*d != 0.0),
            _ => None,
        }
    }

    fn type_name(&self) -> &'static str {
        match self {
            Val::Empty => "empty",
            Val::Int(_) => "int",
            Val::Double(_) => "double",
            Val::Str(_) => "string",
        }
    }

    /// BT.CPP's `cast<std::string>()`: integers in decimal, doubles as `std::to_string` (`%f`).
    fn push_to(&self, out: &mut String) {
        use std::fmt::Write;
        let _ = match self {
            Val::Empty => Ok(()),
            Val::Int(i) => write!(out, "{i}"),
            Val::Double(d) => crate::value::write_double_fixed(out, *d),
            Val::Str(s) => {
                out.push_str(s);
                Ok(())
            }
        };
    }

    fn shown(&self) -> String {
        match self {
            Val::Str(s) => format!("the string '{s}'"),
            other => {
                let mut s = String::new();
                other.push_to(&mut s);
                format!("{} {s}", other.type_name())
            }
        }
    }
}

impl From<ScriptValue> for Val<'_> {
    fn from(v: ScriptValue) -> Self {
        match v {
            ScriptValue::Empty => Val::Empty,
            // BT.CPP keeps booleans as integers.
            ScriptValue::Bool(b) => Val::Int(i64::from(b)),
            ScriptValue::Int(i) => Val::Int(i),
            ScriptValue::Double(d) => Val::Double(d),
            ScriptValue::Str(s) => Val::Str(Cow::Owned(s)),
        }
    }
}

fn number(b: bool) -> Val<'static> {
    Val::Double(if b { 1.0 } else { 0.0 })
}

/// BT.CPP's `StringToDouble`: `true`, `false`, an enum name, or a number.
fn string_to_number<E: ScriptEnv + ?Sized>(s: &str, env: &E) -> Option<f64> {
    match s {
        "true" => Some(1.0),
        "false" => Some(0.0),
        _ => env.enum_value(s).map(|v| v as f64).or_else(|| parse_f64(s)),
    }
}

/// A number as C++'s `from_chars` reads a whole string (no spaces, no `+`, no hex).
fn parse_f64(s: &str) -> Option<f64> {
    let t = s.strip_prefix('-').unwrap_or(s);
    if t.starts_with(['+', ' ']) || t.is_empty() || t.starts_with("0x") || t.starts_with("0X") {
        return None;
    }
    s.parse::<f64>().ok()
}

/// Equality of doubles as BT.CPP's `IsSame`: absolute tolerance `f32::EPSILON`.
fn same_f64(a: f64, b: f64) -> bool {
    (a - b).abs() <= f64::from(f32::EPSILON)
}

#[inline]
pub(super) fn compare_f64(op: CmpOp, a: f64, b: f64) -> bool {
    match op {
        CmpOp::Eq => same_f64(a, b),
        CmpOp::Ne => !same_f64(a, b),
        CmpOp::Lt => a < b,
        CmpOp::Le => a <= b,
        CmpOp::Gt => a > b,
        CmpOp::Ge => a >= b,
    }
}

fn compare_str(op: CmpOp, a: &str, b: &str) -> bool {
    match op {
        CmpOp::Eq => a == b,
        CmpOp::Ne => a != b,
        CmpOp::Lt => a < b,
        CmpOp::Le => a <= b,
        CmpOp::Gt => a > b,
        CmpOp::Ge => a >= b,
    }
}

/// The kind of an entry's current value, for BT.CPP's `Any::copyInto`.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Empty,
    Bool,
    Int,
    Double,
    Str,
}

fn kind_of(v: &ScriptValue) -> Kind {
    match v {
        ScriptValue::Empty => Kind::Empty,
        ScriptValue::Bool(_) => Kind::Bool,
        ScriptValue::Int(_) => Kind::Int,
        ScriptValue::Double(_) => Kind::Double,
        ScriptValue::Str(_) => Kind::Str,
    }
}

impl Program {
    /// Run every statement in order against `env` and return the value of the last one.
    ///
    /// Side effects of statements before a failing one are kept (as in BT.CPP).
    pub fn eval<E: ScriptEnv + ?Sized>(&self, env: &mut E) -> Result<ScriptValue, ScriptError> {
        self.eval_val(env).map(Val::into_value)
    }

    /// Run the script and interpret the result as a condition with BT.CPP's `cast<bool>()`: an
    /// integer 0 or 1, or a double (non-zero is true); anything else is an error. What
    /// `ScriptCondition`, `_skipIf`, `_while`, ... use. Does not allocate.
    pub fn eval_condition<E: ScriptEnv + ?Sized>(&self, env: &mut E) -> Result<bool, ScriptError> {
        let v = self.eval_val(env)?;
        self.condition_of(v)
    }

    /// [`Program::eval`] with the numeric fast path (`fast.rs`) tried first on every statement:
    /// what the engine runs.
    pub(crate) fn run<F: FastEnv>(&self, env: &mut F) -> Result<ScriptValue, ScriptError> {
        self.run_val(env).map(Val::into_value)
    }

    /// [`Program::eval_condition`] with the numeric fast path.
    pub(crate) fn run_condition<F: FastEnv>(&self, env: &mut F) -> Result<bool, ScriptError> {
        let v = self.run_val(env)?;
        self.condition_of(v)
    }

    /// The script result `v` as a condition (BT.CPP's `cast<bool>()`).
    fn condition_of(&self, v: Val<'_>) -> Result<bool, ScriptError> {
        match v.truth() {
            Some(b) => Ok(b),
            None => {
                let offset = self
                    .statements
                    .last()
                    .map_or(0, |&s| self.nodes[s as usize].offset as usize);
                Err(match v {
                    Val::Empty => ScriptError::env("the script result is empty, expected a boolean"),
                    other => ScriptError::env(format!(
                        "the script result {} is not a boolean (expected true/false, 0/1 or a double)",
                        other.shown()
                    )),
                }
                .located(&self.src, offset))
            }
        }
    }

    fn eval_val<E: ScriptEnv + ?Sized>(&self, env: &mut E) -> Result<Val<'_>, ScriptError> {
        let mut last = Val::Empty;
        for &s in &self.statements {
            last = self.eval_node(s, env)?;
        }
        Ok(last)
    }

    fn run_val<F: FastEnv>(&self, env: &mut F) -> Result<Val<'_>, ScriptError> {
        let handles = if self.plan.is_empty() {
            None
        } else {
            self.cache.for_env(env)
        };
        let mut last = Val::Empty;
        for (k, &s) in self.statements.iter().enumerate() {
            if let (Some(handles), Some(&plan)) = (handles, self.plan.get(k)) {
                if let Some(r) = self.fast_statement(s, plan, handles, env) {
                    #[cfg(test)]
                    super::fast::FAST_STATEMENTS.with(|c| c.set(c.get() + 1));
                    last = match r {
                        Num::Int(i) => Val::Int(i),
                        Num::Double(d) => Val::Double(d),
                    };
                    continue;
                }
            }
            last = self.eval_node(s, env)?;
        }
        Ok(last)
    }

    fn err(&self, offset: u32, message: String) -> ScriptError {
        ScriptError::Eval {
            at: Location::in_source(&self.src, offset as usize),
            message,
        }
    }

    /// "the left operand of '+' is empty (entry 'x' has no value)".
    fn empty_operand(&self, side: &str, op: &str, node: NodeId, offset: u32) -> ScriptError {
        let what = match &self.nodes[node as usize].node {
            Node::Name(name) => format!(" (entry '{}' has no value)", self.text(*name)),
            _ => String::new(),
        };
        self.err(offset, format!("the {side} operand of '{op}' is empty{what}"))
    }

    fn eval_node<'p, E: ScriptEnv + ?Sized>(&'p self, id: NodeId, env: &mut E) -> Result<Val<'p>, ScriptError> {
        let spanned = &self.nodes[id as usize];
        let offset = spanned.offset;
        match &spanned.node {
            Node::Bool(b) => Ok(number(*b)),
            Node::Int(i) => Ok(Val::Int(*i)),
            Node::Double(d) => Ok(Val::Double(*d)),
            Node::Str(s) => Ok(Val::Str(Cow::Borrowed(self.text(*s)))),
            Node::Name(name) => {
                let name = self.text(*name);
                match self.read_key(id, name, env) {
                    Some(v) => Ok(v),
                    None => Err(self.err(offset, format!("no blackboard entry named '{name}'"))),
                }
            }
            Node::Unary { op, rhs } => self.eval_unary(*op, *rhs, offset, env),
            Node::Binary { op, lhs, rhs } => self.eval_binary(*op, *lhs, *rhs, offset, env),
            Node::Compare { first, rest } => {
                let mut left = self.eval_node(*first, env)?;
                let mut left_id = *first;
                for &(op, right_id, op_offset) in rest.iter() {
                    let right = self.eval_node(right_id, env)?;
                    if matches!(left, Val::Empty) {
                        return Err(self.empty_operand("left", op.symbol(), left_id, op_offset));
                    }
                    if matches!(right, Val::Empty) {
                        return Err(self.empty_operand("right", op.symbol(), right_id, op_offset));
                    }
                    if !self.compare(op, &left, &right, op_offset, env)? {
                        return Ok(number(false));
                    }
                    left = right;
                    left_id = right_id;
                }
                Ok(number(true))
            }
            Node::Ternary { cond, then, otherwise } => {
                let c = self.eval_node(*cond, env)?;
                let truth = match &c {
                    Val::Empty => return Err(self.empty_operand("condition", "?", *cond, offset)),
                    Val::Str(s) => match parse_f64(s) {
                        Some(x) => x != 0.0,
                        None => {
                            return Err(self.err(
                                offset,
                                format!("the condition of '?' is the string '{s}', not a number"),
                            ))
                        }
                    },
                    v => v.f().map_err(|m| self.err(offset, m))? != 0.0,
                };
                self.eval_node(if truth { *then } else { *otherwise }, env)
            }
            Node::Assign {
                op,
                key,
                rhs,
                op_offset,
            } => self.eval_assign(id, *op, self.text(*key), *rhs, offset, *op_offset, env),
        }
    }

    /// The cache cell of node `id`'s key in `env`, if `env` has stable handles.
    fn key_cell<E: ScriptEnv + ?Sized>(&self, id: NodeId, env: &E) -> Option<&std::cell::Cell<u32>> {
        let slot = *self.key_slot.get(id as usize)?;
        self.cache.for_env(env)?.get(usize::from(slot))
    }

    /// Reads name `name` (node `id`): an enum, else an entry (`None`: no such entry).
    fn read_key<'p, E: ScriptEnv + ?Sized>(&'p self, id: NodeId, name: &str, env: &E) -> Option<Val<'p>> {
        let cell = self.key_cell(id, env);
        match cell.map(std::cell::Cell::get) {
            Some(ENUM_NAME) => return env.enum_value(name).map(|v| Val::Double(v as f64)),
            Some(h) if h != UNRESOLVED => {
                if let Some(v) = env.get_by_handle(h) {
                    return Some(Val::from(v));
                }
            }
            _ => {}
        }
        if let Some(v) = env.enum_value(name) {
            if let Some(c) = cell {
                c.set(ENUM_NAME);
            }
            return Some(Val::Double(v as f64));
        }
        if let Some(c) = cell {
            if let Some(h) = env.resolve_handle(name) {
                c.set(h);
                return env.get_by_handle(h).map(Val::from);
            }
        }
        env.get(name).map(Val::from)
    }

    /// The current value of assignment target `key` (node `id`), through the cache.
    fn current_of<E: ScriptEnv + ?Sized>(&self, id: NodeId, key: &str, env: &E) -> Option<ScriptValue> {
        if let Some(c) = self.key_cell(id, env) {
            let h = c.get();
            if h != UNRESOLVED && h != ENUM_NAME {
                if let Some(v) = env.get_by_handle(h) {
                    return Some(v);
                }
            } else if let Some(h) = env.resolve_handle(key) {
                c.set(h);
                return env.get_by_handle(h);
            }
        }
        env.get(key)
    }

    /// Stores `v` into assignment target `key` (node `id`), through the cache.
    fn store_key<E: ScriptEnv + ?Sized>(
        &self,
        id: NodeId,
        key: &str,
        v: ScriptValue,
        env: &mut E,
    ) -> Result<(), ScriptError> {
        if let Some(c) = self.key_cell(id, env) {
            let h = c.get();
            if h != UNRESOLVED && h != ENUM_NAME {
                return env.set_by_handle(h, key, v);
            }
            env.set(key, v)?;
            if let Some(h) = env.resolve_handle(key) {
                c.set(h);
            }
            return Ok(());
        }
        env.set(key, v)
    }

    fn eval_unary<'p, E: ScriptEnv + ?Sized>(
        &'p self,
        op: UnOp,
        rhs: NodeId,
        offset: u32,
        env: &mut E,
    ) -> Result<Val<'p>, ScriptError> {
        let v = self.eval_node(rhs, env)?;
        let symbol = match op {
            UnOp::Neg => "-",
            UnOp::Not => "!",
            UnOp::Complement => "~",
        };
        match &v {
            Val::Empty => return Err(self.empty_operand("right", symbol, rhs, offset)),
            Val::Str(_) => return Err(self.err(offset, format!("operator '{symbol}' cannot be applied to a string"))),
            _ => {}
        }
        let x = v.f().map_err(|m| self.err(offset, m))?;
        match op {
            UnOp::Neg => Ok(Val::Double(-x)),
            UnOp::Not => Ok(number(x == 0.0)),
            // BT.CPP truncates a double towards zero before complementing.
            UnOp::Complement => match exact_i64(x.trunc()) {
                Some(i) => Ok(Val::Double(!i as f64)),
                None => Err(self.err(offset, format!("number {x} out of range for operator '~'"))),
            },
        }
    }

    fn eval_binary<'p, E: ScriptEnv + ?Sized>(
        &'p self,
        op: BinOp,
        lhs: NodeId,
        rhs: NodeId,
        offset: u32,
        env: &mut E,
    ) -> Result<Val<'p>, ScriptError> {
        let a = self.eval_node(lhs, env)?;
        let b = self.eval_node(rhs, env)?;
        let symbol = op.symbol();
        if matches!(a, Val::Empty) {
            return Err(self.empty_operand("left", symbol, lhs, offset));
        }
        if matches!(b, Val::Empty) {
            return Err(self.empty_operand("right", symbol, rhs, offset));
        }
        if a.is_number() && b.is_number() {
            return match op {
                BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div => {
                    let (x, y) = (
                        a.f().map_err(|m| self.err(offset, m))?,
                        b.f().map_err(|m| self.err(offset, m))?,
                    );
                    Ok(Val::Double(match op {
                        BinOp::Add => x + y,
                        BinOp::Sub => x - y,
                        BinOp::Mul => x * y,
                        _ => x / y,
                    }))
                }
                BinOp::BitAnd | BinOp::BitOr | BinOp::BitXor => match (a.exact_int(), b.exact_int()) {
                    (Some(i), Some(j)) => Ok(Val::Double(match op {
                        BinOp::BitAnd => i & j,
                        BinOp::BitOr => i | j,
                        _ => i ^ j,
                    } as f64)),
                    _ => Err(self.err(
                        offset,
                        format!(
                            "operator '{symbol}' needs integer operands, found {} and {}",
                            a.shown(),
                            b.shown()
                        ),
                    )),
                },
                BinOp::And | BinOp::Or => match (a.truth(), b.truth()) {
                    (Some(p), Some(q)) => Ok(number(if op == BinOp::And { p && q } else { p || q })),
                    _ => Err(self.err(
                        offset,
                        format!(
                            "operator '{symbol}' needs booleans (true/false, 0/1 or a double), found {} and {}",
                            a.shown(),
                            b.shown()
                        ),
                    )),
                },
                BinOp::Concat => Err(self.err(
                    offset,
                    "operator '..' needs at least one string operand (both are numbers)".to_owned(),
                )),
            };
        }
        let strings = matches!((&a, &b), (Val::Str(_), Val::Str(_)));
        if op == BinOp::Concat || (op == BinOp::Add && strings) {
            let mut out = match a {
                Val::Str(s) => s.into_owned(),
                other => {
                    let mut s = String::new();
                    other.push_to(&mut s);
                    s
                }
            };
            b.push_to(&mut out);
            return Ok(Val::Str(Cow::Owned(out)));
        }
        Err(self.err(
            offset,
            format!(
                "operator '{symbol}' cannot be applied to {} and {}",
                a.type_name(),
                b.type_name()
            ),
        ))
    }

    fn compare<E: ScriptEnv + ?Sized>(
        &self,
        op: CmpOp,
        a: &Val<'_>,
        b: &Val<'_>,
        offset: u32,
        env: &E,
    ) -> Result<bool, ScriptError> {
        let num = |v: &Val<'_>| v.f().map_err(|m| self.err(offset, m));
        let from_str = |s: &str| {
            string_to_number(s, env).ok_or_else(|| {
                self.err(
                    offset,
                    format!(
                        "cannot compare the string '{s}' with a number (it is not a number, true/false or an enum)"
                    ),
                )
            })
        };
        match (a, b) {
            (Val::Str(x), Val::Str(y)) => Ok(compare_str(op, x, y)),
            (Val::Str(s), n) => Ok(compare_f64(op, from_str(s)?, num(n)?)),
            (n, Val::Str(s)) => Ok(compare_f64(op, num(n)?, from_str(s)?)),
            (x, y) => Ok(compare_f64(op, num(x)?, num(y)?)),
        }
    }

    /// BT.CPP's `Any::copyInto(dst)`: `v` converted to the kind of the entry's current value.
    fn copy_into(&self, key: &str, current: &ScriptValue, v: Val<'_>, offset: u32) -> Result<ScriptValue, ScriptError> {
        let refuse = |v: &Val<'_>| {
            self.err(
                offset,
                format!(
                    "cannot assign {} to entry '{key}', which holds a {}",
                    v.shown(),
                    current.type_name()
                ),
            )
        };
        match (kind_of(current), &v) {
            (Kind::Empty, _) => Ok(v.into_value()),
            (Kind::Str, Val::Str(_)) => Ok(v.into_value()),
            (Kind::Int, Val::Int(_)) | (Kind::Double, Val::Double(_)) => Ok(v.into_value()),
            (Kind::Int, Val::Double(_)) => v.exact_int().map(ScriptValue::Int).ok_or_else(|| refuse(&v)),
            (Kind::Bool, Val::Int(_) | Val::Double(_)) => match v.exact_int() {
                Some(i) => Ok(ScriptValue::Bool(i != 0)),
                None => Err(refuse(&v)),
            },
            (Kind::Double, Val::Int(_)) => v.f().map(ScriptValue::Double).map_err(|m| self.err(offset, m)),
            _ => Err(refuse(&v)),
        }
    }

    #[allow(clippy::too_many_arguments, reason = "the parts of one parsed node, passed unpacked")]
    fn eval_assign<'p, E: ScriptEnv + ?Sized>(
        &'p self,
        id: NodeId,
        op: AssignOp,
        key: &str,
        rhs: NodeId,
        offset: u32,
        op_offset: u32,
        env: &mut E,
    ) -> Result<Val<'p>, ScriptError> {
        let symbol = op.symbol();
        let stored = match op {
            AssignOp::Create | AssignOp::Existing => {
                if self.current_of(id, key, env).is_none() {
                    if op == AssignOp::Existing {
                        return Err(self.err(
                            offset,
                            format!("the blackboard entry '{key}' does not exist yet; use ':=' to create it"),
                        ));
                    }
                    // BT.CPP creates the (empty) entry before evaluating the right side.
                    self.store_key(id, key, ScriptValue::Empty, env)
                        .map_err(|e| e.located(&self.src, offset as usize))?;
                }
                let v = self.eval_node(rhs, env)?;
                if matches!(v, Val::Empty) {
                    return Err(self.empty_operand("right", symbol, rhs, op_offset));
                }
                let current = self.current_of(id, key, env).unwrap_or_default();
                match (&current, &v) {
                    (ScriptValue::Empty, _) if !env.entry_is_typed(key) => v.into_value(),
                    (cur, Val::Str(s)) if !matches!(cur, ScriptValue::Str(_)) => match env.store_converted(key, s) {
                        Some(r) => {
                            r.map_err(|e| e.located(&self.src, offset as usize))?;
                            return Ok(self.current_of(id, key, env).map(Val::from).unwrap_or(Val::Empty));
                        }
                        None if matches!(cur, ScriptValue::Int(_) | ScriptValue::Double(_) | ScriptValue::Bool(_)) => {
                            match string_to_number(s, env) {
                                Some(x) => ScriptValue::Double(x),
                                None => {
                                    return Err(self.err(
                                        op_offset,
                                        format!(
                                            "cannot assign the string '{s}' to entry '{key}', which holds a number"
                                        ),
                                    ))
                                }
                            }
                        }
                        None if matches!(cur, ScriptValue::Empty) => v.into_value(),
                        None => {
                            return Err(self.err(
                                op_offset,
                                format!(
                                    "cannot assign the string '{s}' to entry '{key}', which holds a {}",
                                    cur.type_name()
                                ),
                            ))
                        }
                    },
                    _ => self.copy_into(key, &current, v, op_offset)?,
                }
            }
            AssignOp::Add | AssignOp::Sub | AssignOp::Mul | AssignOp::Div => {
                let cur = match self.current_of(id, key, env) {
                    None => {
                        return Err(self.err(
                            offset,
                            format!("the blackboard entry '{key}' does not exist; '{symbol}' needs an existing value"),
                        ))
                    }
                    Some(ScriptValue::Empty) => {
                        return Err(self.err(
                            offset,
                            format!("the left operand of '{symbol}' is empty (entry '{key}' has no value)"),
                        ))
                    }
                    Some(cur) => cur,
                };
                let v = self.eval_node(rhs, env)?;
                let left = Val::from(cur.clone());
                let temp = match &v {
                    Val::Empty => return Err(self.empty_operand("right", symbol, rhs, op_offset)),
                    Val::Int(_) | Val::Double(_) => {
                        if !left.is_number() {
                            return Err(self.err(
                                op_offset,
                                format!(
                                    "operator '{symbol}' cannot combine entry '{key}' ({}) with a number",
                                    cur.type_name()
                                ),
                            ));
                        }
                        let (x, y) = (
                            left.f().map_err(|m| self.err(op_offset, m))?,
                            v.f().map_err(|m| self.err(op_offset, m))?,
                        );
                        Val::Double(match op {
                            AssignOp::Add => x + y,
                            AssignOp::Sub => x - y,
                            AssignOp::Mul => x * y,
                            _ => x / y,
                        })
                    }
                    Val::Str(t) => {
                        if op != AssignOp::Add {
                            return Err(
                                self.err(op_offset, format!("operator '{symbol}' is not supported for strings"))
                            );
                        }
                        let mut out = String::new();
                        left.push_to(&mut out);
                        out.push_str(t);
                        Val::Str(Cow::Owned(out))
                    }
                };
                self.copy_into(key, &cur, temp, op_offset)?
            }
        };
        let result = Val::from(stored.clone());
        self.store_key(id, key, stored, env)
            .map_err(|e| e.located(&self.src, offset as usize))?;
        Ok(result)
    }
}
