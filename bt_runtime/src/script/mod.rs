//! BehaviorTree.CPP's scripting language (`Script`, `ScriptCondition`, `_skipIf`, `_post`, ...).
//!
//! ```
//! use bt_runtime::script::{parse, MapEnv, ScriptValue};
//! let program = parse("speed := 0.5; count := 3; count += 1; count > 3 ? 'go' : 'wait'").unwrap();
//! let mut env = MapEnv::default();
//! assert_eq!(program.eval(&mut env).unwrap(), ScriptValue::Str("go".into()));
//! assert_eq!(env.vars["count"], ScriptValue::Int(4));
//! let err = parse("x := 1 +").unwrap_err();
//! assert_eq!(err.to_string(), "script error at column 9: expected an expression after '+', found end of script");
//! ```
//!
//! Parse once at load time ([`parse`], or [`validate`] to only check), evaluate on every tick
//! ([`Program::eval`] / [`Program::eval_condition`]). Evaluating a program that only uses
//! numbers and booleans allocates nothing (see `eval.rs` for how, and for the exact semantics
//! and where they deliberately differ from BT.CPP).

mod eval;
mod fast;
mod parser;
mod value;

#[cfg(test)]
mod tests;

use std::collections::HashMap;

pub(crate) use fast::{FastEnv, Stored};
pub use parser::{parse, validate, Program, MAX_DEPTH};
pub(crate) use parser::{validate_with, ParseBuffers};
pub use value::{Location, ScriptEnv, ScriptError, ScriptValue};

/// A simple [`ScriptEnv`] over hash maps: for tests, tools and fuzzing. Keys are stored as
/// written (an `@key` is just another key here).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MapEnv {
    pub vars: HashMap<String, ScriptValue>,
    pub enums: HashMap<String, i64>,
}

impl MapEnv {
    /// Register an enum name usable in scripts (BT.CPP `registerScriptingEnum`).
    pub fn with_enum(mut self, name: &str, value: i64) -> Self {
        self.enums.insert(name.to_owned(), value);
        self
    }

    /// Set a variable before running a script.
    pub fn with_var(mut self, key: &str, value: impl Into<ScriptValue>) -> Self {
        self.vars.insert(key.to_owned(), value.into());
        self
    }
}

impl ScriptEnv for MapEnv {
    fn get(&self, key: &str) -> Option<ScriptValue> {
        self.vars.get(key).cloned()
    }

    fn set(&mut self, key: &str, v: ScriptValue) -> Result<(), ScriptError> {
        match self.vars.get_mut(key) {
            Some(slot) => *slot = v,
            None => {
                self.vars.insert(key.to_owned(), v);
            }
        }
        Ok(())
    }

    fn enum_value(&self, name: &str) -> Option<i64> {
        self.enums.get(name).copied()
    }
}
