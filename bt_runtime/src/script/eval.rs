//! Evaluation of a parsed script against a [`ScriptEnv`], with BT.CPP's type-mixing rules.
//!
//! No allocation for numeric programs: values are evaluated into [`Val`], whose strings borrow
//! string literals from the program (`Cow::Borrowed`); the AST is a flat arena walked by index;
//! keys are passed to the environment as `&str` slices of the AST; chained comparisons iterate
//! over a precomputed slice. Only string operations (`..`, string `+`, reading a string entry, a
//! string result) allocate, and errors (which end the tick anyway).
//!
//! Semantics (BT.CPP 4.10 `scripting/operators.hpp`), with the deliberate differences marked *:
//! - Booleans count as 0/1 in arithmetic and comparisons.
//! - `+ - *` on two integers give an integer (* BT.CPP computes in double; overflow falls back
//!   to double, so results agree); with a double they give a double. `/` always gives a double
//!   (`5/2` is `2.5`); * dividing by zero is an error instead of `inf`.
//! - `+` also concatenates two strings. `..` concatenates string..string, string..number and
//!   number..string (* doubles printed shortest, `2.5`, not `2.500000`); number..number is an error.
//! - `& | ^ ~` need integral operands (a double such as `2.0` is accepted, `5.1` is an error).
//! - `&& ||` evaluate both sides (no short-circuit, as BT.CPP) and need 0/1 or booleans.
//! - Comparisons chain, give booleans (* BT.CPP: 1.0/0.0); doubles are equal within
//!   `f32::EPSILON` (absolute) as in BT.CPP; a string compared with a number is converted
//!   (`'true'`, `'false'`, an enum name, or a number literal), else it is an error.
//! - `c ? a : b`: `c` is a number (non-zero is true) or a string convertible as above.
//! - Reading a name: an enum registered under that name wins, then the blackboard; a missing key
//!   is an error, an empty entry evaluates to `Empty`, which every operator rejects.
//! - `:=` creates (or overwrites) an entry, `=` needs an existing one. Assigning to an entry that
//!   holds a value keeps that value's type: an int entry accepts ints, booleans, integral doubles
//!   and strings that convert to an integer; a double entry any number; a bool entry booleans
//!   and 0/1; a string entry only strings (BT.CPP `Any::copyInto`).
//! - `+= -= *= /=` need an existing, non-empty numeric entry (or `+=` on two strings) and keep
//!   the entry's type (`x := 3; x /= 2` is an error, 1.5 does not fit an int, as in BT.CPP).

use std::borrow::Cow;
use std::cmp::Ordering;

use super::parser::{AssignOp, BinOp, CmpOp, Node, NodeId, Program, UnOp};
use super::value::{exact_i64, write_double, Location, ScriptEnv, ScriptError, ScriptValue};

/// A value during evaluation; strings borrow literals from the program.
#[derive(Debug, Clone, PartialEq)]
enum Val<'p> {
    Empty,
    Bool(bool),
    Int(i64),
    Double(f64),
    Str(Cow<'p, str>),
}

impl Val<'_> {
    fn into_value(self) -> ScriptValue {
        match self {
            Val::Empty => ScriptValue::Empty,
            Val::Bool(b) => ScriptValue::Bool(b),
            Val::Int(i) => ScriptValue::Int(i),
            Val::Double(d) => ScriptValue::Double(d),
            Val::Str(s) => ScriptValue::Str(s.into_owned()),
        }
    }

    fn num(&self) -> Option<Num> {
        match self {
            Val::Bool(b) => Some(Num::I(i64::from(*b))),
            Val::Int(i) => Some(Num::I(*i)),
            Val::Double(d) => Some(Num::F(*d)),
            _ => None,
        }
    }

    fn type_name(&self) -> &'static str {
        match self {
            Val::Empty => "empty",
            Val::Bool(_) => "bool",
            Val::Int(_) => "int",
            Val::Double(_) => "double",
            Val::Str(_) => "string",
        }
    }

    /// Display form, used by `..`.
    fn push_to(&self, out: &mut String) {
        use std::fmt::Write;
        let _ = match self {
            Val::Empty => Ok(()),
            Val::Bool(b) => write!(out, "{b}"),
            Val::Int(i) => write!(out, "{i}"),
            Val::Double(d) => write_double(out, *d),
            Val::Str(s) => {
                out.push_str(s);
                Ok(())
            }
        };
    }
}

impl From<ScriptValue> for Val<'_> {
    fn from(v: ScriptValue) -> Self {
        match v {
            ScriptValue::Empty => Val::Empty,
            ScriptValue::Bool(b) => Val::Bool(b),
            ScriptValue::Int(i) => Val::Int(i),
            ScriptValue::Double(d) => Val::Double(d),
            ScriptValue::Str(s) => Val::Str(Cow::Owned(s)),
        }
    }
}

#[derive(Debug, Clone, Copy)]
enum Num {
    I(i64),
    F(f64),
}

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Num::I(i) => write!(f, "{i}"),
            Num::F(d) => write_double(f, *d),
        }
    }
}

impl Num {
    fn f(self) -> f64 {
        match self {
            Num::I(i) => i as f64,
            Num::F(d) => d,
        }
    }

    fn exact_int(self) -> Option<i64> {
        match self {
            Num::I(i) => Some(i),
            Num::F(d) => exact_i64(d),
        }
    }

    fn to_val<'p>(self) -> Val<'p> {
        match self {
            Num::I(i) => Val::Int(i),
            Num::F(d) => Val::Double(d),
        }
    }
}

/// BT.CPP's `StringToDouble`: `true`, `false`, an enum name, or a number.
fn string_to_number(s: &str, env: &dyn ScriptEnv) -> Option<f64> {
    match s {
        "true" => Some(1.0),
        "false" => Some(0.0),
        _ => env.enum_value(s).map(|v| v as f64).or_else(|| s.parse::<f64>().ok()),
    }
}

/// Equality of doubles as BT.CPP's `IsSame`: absolute tolerance `f32::EPSILON`.
fn same_f64(a: f64, b: f64) -> bool {
    (a - b).abs() <= f64::from(f32::EPSILON)
}

fn compare_f64(op: CmpOp, a: f64, b: f64) -> bool {
    match op {
        CmpOp::Eq => same_f64(a, b),
        CmpOp::Ne => !same_f64(a, b),
        CmpOp::Lt => a < b,
        CmpOp::Le => a <= b,
        CmpOp::Gt => a > b,
        CmpOp::Ge => a >= b,
    }
}

fn compare_ord<T: Ord + ?Sized>(op: CmpOp, a: &T, b: &T) -> bool {
    let o = a.cmp(b);
    match op {
        CmpOp::Eq => o == Ordering::Equal,
        CmpOp::Ne => o != Ordering::Equal,
        CmpOp::Lt => o == Ordering::Less,
        CmpOp::Le => o != Ordering::Greater,
        CmpOp::Gt => o == Ordering::Greater,
        CmpOp::Ge => o != Ordering::Less,
    }
}

/// `+ - * /` on two numbers.
fn arith(op: BinOp, a: Num, b: Num) -> Result<Num, String> {
    if let (Num::I(x), Num::I(y)) = (a, b) {
        let exact = match op {
            BinOp::Add => x.checked_add(y),
            BinOp::Sub => x.checked_sub(y),
            BinOp::Mul => x.checked_mul(y),
            _ => None,
        };
        if let Some(r) = exact {
            return Ok(Num::I(r));
        }
    }
    let (x, y) = (a.f(), b.f());
    Ok(Num::F(match op {
        BinOp::Add => x + y,
        BinOp::Sub => x - y,
        BinOp::Mul => x * y,
        BinOp::Div => {
            if y == 0.0 {
                return Err("division by zero".to_owned());
            }
            x / y
        }
        _ => return Err(format!("internal error: '{}' is not arithmetic", op.symbol())),
    }))
}

impl Program {
    /// Run every statement in order against `env` and return the value of the last one.
    ///
    /// Side effects of statements before a failing one are kept (as in BT.CPP).
    pub fn eval(&self, env: &mut dyn ScriptEnv) -> Result<ScriptValue, ScriptError> {
        self.eval_val(env).map(Val::into_value)
    }

    /// Run the script and interpret the result as a condition with BT.CPP's rules (see
    /// [`ScriptValue::as_condition`]); what `ScriptCondition`, `_skipIf`, `_while`, ... use.
    /// Does not allocate even when the result is a string literal.
    pub fn eval_condition(&self, env: &mut dyn ScriptEnv) -> Result<bool, ScriptError> {
        let offset = self
            .statements
            .last()
            .map_or(0, |&s| self.nodes[s as usize].offset as usize);
        match self.eval_val(env)? {
            Val::Bool(b) => Ok(b),
            Val::Int(0) => Ok(false),
            Val::Int(1) => Ok(true),
            Val::Double(0.0) => Ok(false),
            Val::Double(1.0) => Ok(true),
            other => Err(other
                .into_value()
                .as_condition()
                .err()
                .unwrap_or_else(|| ScriptError::env("not a boolean"))),
        }
        .map_err(|e: ScriptError| e.located(&self.src, offset))
    }

    fn eval_val(&self, env: &mut dyn ScriptEnv) -> Result<Val<'_>, ScriptError> {
        let mut last = Val::Empty;
        for &s in &self.statements {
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
            Node::Name(name) => format!(" (entry '{name}' has no value)"),
            _ => String::new(),
        };
        self.err(offset, format!("the {side} operand of '{op}' is empty{what}"))
    }

    fn eval_node<'p>(&'p self, id: NodeId, env: &mut dyn ScriptEnv) -> Result<Val<'p>, ScriptError> {
        let spanned = &self.nodes[id as usize];
        let offset = spanned.offset;
        match &spanned.node {
            Node::Bool(b) => Ok(Val::Bool(*b)),
            Node::Int(i) => Ok(Val::Int(*i)),
            Node::Double(d) => Ok(Val::Double(*d)),
            Node::Str(s) => Ok(Val::Str(Cow::Borrowed(s))),
            Node::Name(name) => {
                if let Some(v) = env.enum_value(name) {
                    return Ok(Val::Int(v));
                }
                match env.get(name) {
                    Some(v) => Ok(Val::from(v)),
                    None => Err(self.err(offset, format!("no blackboard entry named '{name}'"))),
                }
            }
            Node::Unary { op, rhs } => self.eval_unary(*op, *rhs, offset, env),
            Node::Binary { op, lhs, rhs } => self.eval_binary(*op, *lhs, *rhs, offset, env),
            Node::Compare { first, rest } => {
                let mut left = self.eval_node(*first, env)?;
                let mut left_id = *first;
                let mut result = true;
                for &(op, right_id, op_offset) in rest.iter() {
                    let right = self.eval_node(right_id, env)?;
                    if matches!(left, Val::Empty) {
                        return Err(self.empty_operand("left", op.symbol(), left_id, op_offset));
                    }
                    if matches!(right, Val::Empty) {
                        return Err(self.empty_operand("right", op.symbol(), right_id, op_offset));
                    }
                    if !self.compare(op, &left, &right, op_offset, env)? {
                        result = false;
                        break;
                    }
                    left = right;
                    left_id = right_id;
                }
                Ok(Val::Bool(result))
            }
            Node::Ternary { cond, then, otherwise } => {
                let c = self.eval_node(*cond, env)?;
                let truth = match &c {
                    Val::Empty => return Err(self.empty_operand("condition", "?", *cond, offset)),
                    Val::Str(s) => match string_to_number(s, env) {
                        Some(x) => x != 0.0,
                        None => {
                            return Err(self.err(
                                offset,
                                format!("the condition of '?' is the string '{s}', not a number or boolean"),
                            ))
                        }
                    },
                    v => v.num().is_some_and(|n| n.f() != 0.0),
                };
                self.eval_node(if truth { *then } else { *otherwise }, env)
            }
            Node::Assign {
                op,
                key,
                rhs,
                op_offset,
            } => self.eval_assign(*op, key, *rhs, offset, *op_offset, env),
        }
    }

    fn eval_unary<'p>(
        &'p self,
        op: UnOp,
        rhs: NodeId,
        offset: u32,
        env: &mut dyn ScriptEnv,
    ) -> Result<Val<'p>, ScriptError> {
        let v = self.eval_node(rhs, env)?;
        let symbol = match op {
            UnOp::Neg => "-",
            UnOp::Not => "!",
            UnOp::Complement => "~",
        };
        let n = match &v {
            Val::Empty => return Err(self.empty_operand("right", symbol, rhs, offset)),
            Val::Str(_) => return Err(self.err(offset, format!("operator '{symbol}' cannot be applied to a string"))),
            v => v.num().unwrap_or(Num::I(0)),
        };
        match op {
            UnOp::Neg => Ok(match n {
                Num::I(i) => i.checked_neg().map_or(Val::Double(-(i as f64)), Val::Int),
                Num::F(d) => Val::Double(-d),
            }),
            UnOp::Not => Ok(Val::Bool(n.f() == 0.0)),
            UnOp::Complement => match n {
                Num::I(i) => Ok(Val::Int(!i)),
                // BT.CPP truncates a double towards zero before complementing.
                Num::F(d) => match exact_i64(d.trunc()) {
                    Some(i) => Ok(Val::Int(!i)),
                    None => Err(self.err(offset, format!("number {} out of range for operator '~'", Num::F(d)))),
                },
            },
        }
    }

    fn eval_binary<'p>(
        &'p self,
        op: BinOp,
        lhs: NodeId,
        rhs: NodeId,
        offset: u32,
        env: &mut dyn ScriptEnv,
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
        match (a.num(), b.num()) {
            (Some(x), Some(y)) => match op {
                BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div => {
                    arith(op, x, y).map(Num::to_val).map_err(|m| self.err(offset, m))
                }
                BinOp::BitAnd | BinOp::BitOr | BinOp::BitXor => match (x.exact_int(), y.exact_int()) {
                    (Some(i), Some(j)) => Ok(Val::Int(match op {
                        BinOp::BitAnd => i & j,
                        BinOp::BitOr => i | j,
                        _ => i ^ j,
                    })),
                    _ => Err(self.err(
                        offset,
                        format!("operator '{symbol}' needs integer operands, found {x} and {y}"),
                    )),
                },
                BinOp::And | BinOp::Or => {
                    let as_bool = |n: Num| {
                        let f = n.f();
                        if f == 0.0 {
                            Some(false)
                        } else if f == 1.0 {
                            Some(true)
                        } else {
                            None
                        }
                    };
                    match (as_bool(x), as_bool(y)) {
                        (Some(p), Some(q)) => Ok(Val::Bool(if op == BinOp::And { p && q } else { p || q })),
                        _ => Err(self.err(
                            offset,
                            format!("operator '{symbol}' needs booleans (true/false or 0/1), found {x} and {y}"),
                        )),
                    }
                }
                BinOp::Concat => Err(self.err(
                    offset,
                    "operator '..' needs at least one string operand (both are numbers)".to_owned(),
                )),
            },
            _ => {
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
                    Ok(Val::Str(Cow::Owned(out)))
                } else {
                    Err(self.err(
                        offset,
                        format!(
                            "operator '{symbol}' cannot be applied to {} and {}",
                            a.type_name(),
                            b.type_name()
                        ),
                    ))
                }
            }
        }
    }

    fn compare(
        &self,
        op: CmpOp,
        a: &Val<'_>,
        b: &Val<'_>,
        offset: u32,
        env: &dyn ScriptEnv,
    ) -> Result<bool, ScriptError> {
        match (a, b) {
            (Val::Str(x), Val::Str(y)) => Ok(compare_ord(op, x.as_ref(), y.as_ref())),
            (Val::Str(s), other) | (other, Val::Str(s)) => {
                let Some(n) = other.num() else {
                    return Err(self.err(offset, format!("cannot compare a string with {}", other.type_name())));
                };
                let Some(x) = string_to_number(s, env) else {
                    return Err(self.err(
                        offset,
                        format!(
                            "cannot compare the string '{s}' with a number (it is not a number, true/false or an enum)"
                        ),
                    ));
                };
                Ok(if matches!(a, Val::Str(_)) {
                    compare_f64(op, x, n.f())
                } else {
                    compare_f64(op, n.f(), x)
                })
            }
            _ => match (a.num(), b.num()) {
                (Some(Num::I(x)), Some(Num::I(y))) => Ok(compare_ord(op, &x, &y)),
                (Some(x), Some(y)) => Ok(compare_f64(op, x.f(), y.f())),
                _ => Err(self.err(
                    offset,
                    format!(
                        "cannot compare {} with {} using '{}'",
                        a.type_name(),
                        b.type_name(),
                        op.symbol()
                    ),
                )),
            },
        }
    }

    /// Convert `v` to the type of the entry's current value `current` (BT.CPP `Any::copyInto`).
    fn convert_like(
        &self,
        key: &str,
        current: &ScriptValue,
        v: Val<'_>,
        offset: u32,
        env: &dyn ScriptEnv,
    ) -> Result<ScriptValue, ScriptError> {
        let refuse = |v: &Val<'_>| {
            let shown = match v {
                Val::Str(s) => format!("the string '{s}'"),
                other => format!("{} {}", other.type_name(), other.clone().into_value()),
            };
            self.err(
                offset,
                format!(
                    "cannot assign {shown} to entry '{key}', which holds a {}",
                    current.type_name()
                ),
            )
        };
        let num = match &v {
            Val::Str(s) => match current {
                ScriptValue::Str(_) | ScriptValue::Empty => return Ok(v.into_value()),
                _ => match string_to_number(s, env) {
                    Some(x) => Num::F(x),
                    None => return Err(refuse(&v)),
                },
            },
            Val::Empty => return Ok(ScriptValue::Empty),
            other => other.num().unwrap_or(Num::I(0)),
        };
        match current {
            ScriptValue::Empty => Ok(v.into_value()),
            ScriptValue::Str(_) => Err(refuse(&v)),
            ScriptValue::Double(_) => Ok(ScriptValue::Double(num.f())),
            ScriptValue::Int(_) => num.exact_int().map(ScriptValue::Int).ok_or_else(|| refuse(&v)),
            ScriptValue::Bool(_) => match num.exact_int() {
                Some(0) => Ok(ScriptValue::Bool(false)),
                Some(1) => Ok(ScriptValue::Bool(true)),
                _ => Err(refuse(&v)),
            },
        }
    }

    fn eval_assign<'p>(
        &'p self,
        op: AssignOp,
        key: &str,
        rhs: NodeId,
        offset: u32,
        op_offset: u32,
        env: &mut dyn ScriptEnv,
    ) -> Result<Val<'p>, ScriptError> {
        let symbol = op.symbol();
        let current = env.get(key);
        let stored = match op {
            AssignOp::Create | AssignOp::Existing => {
                if current.is_none() && op == AssignOp::Existing {
                    return Err(self.err(
                        offset,
                        format!("the blackboard entry '{key}' does not exist yet; use ':=' to create it"),
                    ));
                }
                let v = self.eval_node(rhs, env)?;
                if matches!(v, Val::Empty) {
                    return Err(self.empty_operand("right", symbol, rhs, op_offset));
                }
                match &current {
                    None | Some(ScriptValue::Empty) => v.into_value(),
                    Some(cur) => self.convert_like(key, cur, v, op_offset, env)?,
                }
            }
            AssignOp::Add | AssignOp::Sub | AssignOp::Mul | AssignOp::Div => {
                let cur = match current {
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
                let bin = match op {
                    AssignOp::Add => BinOp::Add,
                    AssignOp::Sub => BinOp::Sub,
                    AssignOp::Mul => BinOp::Mul,
                    _ => BinOp::Div,
                };
                match (&cur, &v) {
                    (_, Val::Empty) => return Err(self.empty_operand("right", symbol, rhs, op_offset)),
                    (ScriptValue::Str(s), Val::Str(t)) if op == AssignOp::Add => {
                        let mut out = String::with_capacity(s.len() + t.len());
                        out.push_str(s);
                        out.push_str(t);
                        ScriptValue::Str(out)
                    }
                    (_, Val::Str(_)) | (ScriptValue::Str(_), _) => {
                        return Err(self.err(
                            op_offset,
                            format!(
                                "operator '{symbol}' cannot combine entry '{key}' ({}) with {}",
                                cur.type_name(),
                                v.type_name()
                            ),
                        ))
                    }
                    _ => {
                        let x = Val::from(cur.clone()).num().unwrap_or(Num::I(0));
                        let y = v.num().unwrap_or(Num::I(0));
                        let r = arith(bin, x, y).map_err(|m| self.err(op_offset, m))?;
                        self.convert_like(key, &cur, r.to_val(), op_offset, env)?
                    }
                }
            }
        };
        let result = Val::from(stored.clone());
        env.set(key, stored)
            .map_err(|e| e.located(&self.src, offset as usize))?;
        Ok(result)
    }
}
