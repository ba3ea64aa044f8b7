//! The numeric fast path of script evaluation. Statements made only of numbers, booleans, names
//! and the numeric operators (`a := a + 1`, `x > 3 && y < 2`, `n += 1`, `c ? 1 : 2`) are
//! compiled at parse time into a short postfix program ([`Op`]s) that runs on plain `Copy`
//! numbers on a small fixed stack, reading and writing entries through the program's cached
//! handles ([`FastEnv`]): no recursion, no strings, no error values.
//!
//! The fast path gives up (`None`) at the first thing it does not handle (a name whose handle
//! is not cached yet, an entry that is empty, removed or holds a string or a user type, an
//! integer beyond 2^53, any value an operator refuses) before writing anything; the statement
//! is then evaluated by the general evaluator (`eval.rs`), which produces the result or the
//! error. Since numeric expressions have no side effects, evaluating both branches of `?:`
//! here (the general evaluator evaluates one) changes nothing but when the fast path gives up.
//! So the fast path only ever computes what the general evaluator would, with the same rules
//! (BT.CPP 4.10's, described in `eval.rs`); `script/tests.rs` compares the two on generated
//! scripts.

use std::cell::Cell;

use super::eval::{compare_f64, EXACT_INT};
use super::parser::{AssignOp, BinOp, CmpOp, Node, NodeId, Program, Span, Spanned, UnOp, ENUM_NAME, UNRESOLVED};
use super::value::{exact_i64, ScriptEnv};

#[cfg(test)]
thread_local! {
    /// Statements run on the fast path by this thread (tests check that it is taken).
    pub(super) static FAST_STATEMENTS: Cell<usize> = const { Cell::new(0) };
}

/// Deepest operand stack of a compiled statement (deeper ones use the general evaluator).
const MAX_STACK: usize = 8;

/// A number on the fast path: an integer (integer literals and entries, booleans read from
/// entries) or a double (everything an operator computes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Num {
    Int(i64),
    Double(f64),
}

impl Num {
    /// BT.CPP's `cast<double>()`; `None` for an integer that a double cannot hold exactly.
    #[inline]
    fn f(self) -> Option<f64> {
        match self {
            Num::Int(i) if i.unsigned_abs() > EXACT_INT => None,
            Num::Int(i) => Some(i as f64),
            Num::Double(d) => Some(d),
        }
    }

    /// BT.CPP's `cast<int64_t>()`: doubles must be integral.
    #[inline]
    fn exact_int(self) -> Option<i64> {
        match self {
            Num::Int(i) => Some(i),
            Num::Double(d) => exact_i64(d),
        }
    }

    /// BT.CPP's `cast<bool>()`: integers 0/1, doubles C-style.
    #[inline]
    fn truth(self) -> Option<bool> {
        match self {
            Num::Int(0) => Some(false),
            Num::Int(1) => Some(true),
            Num::Int(_) => None,
            Num::Double(d) => Some(d != 0.0),
        }
    }
}

/// What the fast path reads from an entry, and writes back: an empty entry, a boolean or a
/// number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Stored {
    Empty,
    Bool(bool),
    Int(i64),
    Double(f64),
}

/// The environment side of the fast path, implemented by the engine's blackboard scope: reads
/// and writes of the entry behind a cached handle, without going through [`ScriptValue`].
pub(crate) trait FastEnv: ScriptEnv {
    /// The value of entry `handle` when it exists and holds nothing, a boolean or a number;
    /// `None` otherwise (removed, a string, a user type).
    fn stored(&self, handle: u32) -> Option<Stored>;
    /// Writes `v` into entry `handle` (which [`FastEnv::stored`] just read), as the general
    /// evaluator's assignment does (sequence number, time stamp).
    fn write_stored(&mut self, handle: u32, v: Stored);
}

impl Stored {
    /// The value as an operand (booleans are integers); `None` when empty.
    #[inline]
    fn num(self) -> Option<Num> {
        match self {
            Stored::Empty => None,
            Stored::Bool(b) => Some(Num::Int(i64::from(b))),
            Stored::Int(i) => Some(Num::Int(i)),
            Stored::Double(d) => Some(Num::Double(d)),
        }
    }
}

#[inline]
fn number(b: bool) -> Num {
    Num::Double(if b { 1.0 } else { 0.0 })
}

/// One step of a compiled statement, on an operand stack.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Op {
    /// Pushes a literal (`true`/`false` are the doubles 1/0).
    Push(Num),
    /// Pushes the value of the key with cache slot `slot` (an enum name, or an entry).
    Load { slot: u16, name: Span },
    /// Replaces the top with the operator applied to it.
    Unary(UnOp),
    /// Replaces the two top values with the operator applied to them (never `..`).
    Binary(BinOp),
    /// Replaces the two top values with the comparison (1/0).
    Compare(CmpOp),
    /// `c ? a : b`: replaces `c a b` with `a` or `b`.
    Select,
}

/// How statement `k` of a program runs: by the general evaluator only, or compiled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum FastStatement {
    /// Not compiled.
    General,
    /// An expression: the ops `start..end` of [`Program::ops`].
    Expr { start: u32, end: u32 },
    /// An assignment of the value of ops `start..end` to the key of the statement's node.
    Assign { start: u32, end: u32, op: AssignOp },
}

/// Compiles the statements of a parsed program: `(per-statement plan, ops)`.
pub(super) fn compile(nodes: &[Spanned], key_slot: &[u16], statements: &[NodeId]) -> (Vec<FastStatement>, Vec<Op>) {
    let mut ops = Vec::with_capacity(nodes.len());
    let mut plan = Vec::with_capacity(statements.len());
    for &s in statements {
        let start = ops.len();
        let (root, op) = match &nodes[s as usize].node {
            Node::Assign { op, rhs, .. } if key_slot.get(s as usize).is_some_and(|&k| k != u16::MAX) => {
                (Some(*rhs), Some(*op))
            }
            Node::Assign { .. } => (None, None),
            _ => (Some(s), None),
        };
        let mut c = Compiler {
            nodes,
            key_slot,
            ops: &mut ops,
            depth: 0,
        };
        let compiled = root.is_some_and(|r| c.expr(r).is_some());
        let range = (u32::try_from(start), u32::try_from(ops.len()));
        plan.push(match (compiled, range, op) {
            (true, (Ok(start), Ok(end)), None) => FastStatement::Expr { start, end },
            (true, (Ok(start), Ok(end)), Some(op)) => FastStatement::Assign { start, end, op },
            _ => {
                ops.truncate(start);
                FastStatement::General
            }
        });
    }
    if plan.iter().all(|p| *p == FastStatement::General) {
        return (Vec::new(), Vec::new());
    }
    (plan, ops)
}

struct Compiler<'a> {
    nodes: &'a [Spanned],
    key_slot: &'a [u16],
    ops: &'a mut Vec<Op>,
    depth: usize,
}

impl Compiler<'_> {
    fn push(&mut self, op: Op, pops: usize) -> Option<()> {
        self.depth = self.depth.checked_sub(pops)? + 1;
        if self.depth > MAX_STACK {
            return None;
        }
        self.ops.push(op);
        Some(())
    }

    /// Appends the ops of numeric expression `id`; `None` when it is not one.
    fn expr(&mut self, id: NodeId) -> Option<()> {
        match &self.nodes[id as usize].node {
            Node::Bool(b) => self.push(Op::Push(number(*b)), 0),
            Node::Int(i) => self.push(Op::Push(Num::Int(*i)), 0),
            Node::Double(d) => self.push(Op::Push(Num::Double(*d)), 0),
            Node::Name(name) => {
                let slot = *self.key_slot.get(id as usize).filter(|&&k| k != u16::MAX)?;
                self.push(Op::Load { slot, name: *name }, 0)
            }
            Node::Unary { op, rhs } => {
                self.expr(*rhs)?;
                self.push(Op::Unary(*op), 1)
            }
            Node::Binary { op, lhs, rhs } if *op != BinOp::Concat => {
                self.expr(*lhs)?;
                self.expr(*rhs)?;
                self.push(Op::Binary(*op), 2)
            }
            // Chains (`1 < x < 3`) stop at the first false comparison: left to the general path.
            Node::Compare { first, rest } if rest.len() == 1 => {
                self.expr(*first)?;
                self.expr(rest[0].1)?;
                self.push(Op::Compare(rest[0].0), 2)
            }
            Node::Ternary { cond, then, otherwise } => {
                self.expr(*cond)?;
                self.expr(*then)?;
                self.expr(*otherwise)?;
                self.push(Op::Select, 3)
            }
            _ => None,
        }
    }
}

impl Program {
    /// Runs compiled statement `s` (plan `plan`) on the fast path; `None`, before any side
    /// effect, when the general evaluator must do it.
    #[inline]
    pub(super) fn fast_statement<F: FastEnv>(
        &self,
        s: NodeId,
        plan: FastStatement,
        handles: &[Cell<u32>],
        env: &mut F,
    ) -> Option<Num> {
        let (start, end, op) = match plan {
            FastStatement::General => return None,
            FastStatement::Expr { start, end } => return self.run_ops(start, end, handles, env),
            FastStatement::Assign { start, end, op } => (start, end, op),
        };
        let slot = *self.key_slot.get(s as usize)?;
        let h = match handles.get(usize::from(slot))?.get() {
            UNRESOLVED | ENUM_NAME => return None,
            h => h,
        };
        let current = env.stored(h)?;
        let v = self.run_ops(start, end, handles, env)?;
        // `Any::copyInto`: the new value takes the kind of the current one (see `eval.rs`).
        let stored = match op {
            AssignOp::Create | AssignOp::Existing => match current {
                Stored::Empty => match v {
                    Num::Int(i) => Stored::Int(i),
                    Num::Double(d) => Stored::Double(d),
                },
                Stored::Int(_) => Stored::Int(v.exact_int()?),
                Stored::Double(_) => Stored::Double(v.f()?),
                Stored::Bool(_) => Stored::Bool(v.exact_int()? != 0),
            },
            AssignOp::Add | AssignOp::Sub | AssignOp::Mul | AssignOp::Div => {
                let (x, y) = (current.num()?.f()?, v.f()?);
                let t = match op {
                    AssignOp::Add => x + y,
                    AssignOp::Sub => x - y,
                    AssignOp::Mul => x * y,
                    _ => x / y,
                };
                match current {
                    Stored::Int(_) => Stored::Int(exact_i64(t)?),
                    Stored::Double(_) => Stored::Double(t),
                    Stored::Bool(_) => Stored::Bool(exact_i64(t)? != 0),
                    Stored::Empty => return None,
                }
            }
        };
        env.write_stored(h, stored);
        stored.num()
    }

    /// The value of ops `start..end`; `None` when the general evaluator must compute it.
    fn run_ops<F: FastEnv>(&self, start: u32, end: u32, handles: &[Cell<u32>], env: &F) -> Option<Num> {
        let ops = self.ops.get(start as usize..end as usize)?;
        let mut stack = [Num::Int(0); MAX_STACK];
        let mut sp = 0usize;
        for op in ops {
            match *op {
                Op::Push(n) => {
                    *stack.get_mut(sp)? = n;
                    sp += 1;
                }
                Op::Load { slot, name } => {
                    let v = match handles.get(usize::from(slot))?.get() {
                        UNRESOLVED => return None,
                        ENUM_NAME => Num::Double(env.enum_value(self.text(name))? as f64),
                        h => env.stored(h)?.num()?,
                    };
                    *stack.get_mut(sp)? = v;
                    sp += 1;
                }
                Op::Unary(op) => {
                    let top = stack.get_mut(sp.checked_sub(1)?)?;
                    let x = top.f()?;
                    *top = match op {
                        UnOp::Neg => Num::Double(-x),
                        UnOp::Not => number(x == 0.0),
                        UnOp::Complement => Num::Double(!exact_i64(x.trunc())? as f64),
                    };
                }
                Op::Binary(op) => {
                    sp = sp.checked_sub(1)?;
                    let b = *stack.get(sp)?;
                    let top = stack.get_mut(sp.checked_sub(1)?)?;
                    let a = *top;
                    *top = match op {
                        BinOp::Add => Num::Double(a.f()? + b.f()?),
                        BinOp::Sub => Num::Double(a.f()? - b.f()?),
                        BinOp::Mul => Num::Double(a.f()? * b.f()?),
                        BinOp::Div => Num::Double(a.f()? / b.f()?),
                        BinOp::BitAnd => Num::Double((a.exact_int()? & b.exact_int()?) as f64),
                        BinOp::BitOr => Num::Double((a.exact_int()? | b.exact_int()?) as f64),
                        BinOp::BitXor => Num::Double((a.exact_int()? ^ b.exact_int()?) as f64),
                        BinOp::And => {
                            let (p, q) = (a.truth()?, b.truth()?);
                            number(p && q)
                        }
                        BinOp::Or => {
                            let (p, q) = (a.truth()?, b.truth()?);
                            number(p || q)
                        }
                        BinOp::Concat => return None,
                    };
                }
                Op::Compare(op) => {
                    sp = sp.checked_sub(1)?;
                    let b = *stack.get(sp)?;
                    let top = stack.get_mut(sp.checked_sub(1)?)?;
                    *top = number(compare_f64(op, top.f()?, b.f()?));
                }
                Op::Select => {
                    // `c a b` -> `a` or `b`.
                    sp = sp.checked_sub(2)?;
                    let (then, otherwise) = (*stack.get(sp)?, *stack.get(sp + 1)?);
                    let top = stack.get_mut(sp.checked_sub(1)?)?;
                    let taken = top.f()? != 0.0;
                    *top = if taken { then } else { otherwise };
                }
            }
        }
        (sp == 1).then_some(stack[0])
    }
}
