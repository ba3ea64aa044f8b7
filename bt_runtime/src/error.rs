//! Errors: located load diagnostics (`file:line:column: message`) and tick-time errors.

use std::fmt;

use thiserror::Error;

/// Severity of a [`Diagnostic`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Severity {
    /// The tree does not load.
    Error,
    /// The tree loads, but something deserves attention (v3 aliases, ...).
    Warning,
}

/// One located message from loading or checking a tree.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Diagnostic {
    /// File as given (or `<string>` for text input).
    pub file: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
    /// What is wrong.
    pub message: String,
    /// Error or warning.
    pub severity: Severity,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.severity {
            Severity::Error => write!(f, "{}:{}:{}: {}", self.file, self.line, self.column, self.message),
            Severity::Warning => write!(
                f,
                "{}:{}:{}: warning: {}",
                self.file, self.line, self.column, self.message
            ),
        }
    }
}

/// Every error found while loading (never only the first).
#[derive(Debug, Clone, Error)]
pub struct LoadError {
    /// The errors, in file order.
    pub errors: Vec<Diagnostic>,
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, d) in self.errors.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{d}")?;
        }
        Ok(())
    }
}

/// An error raised while ticking (BT.CPP throws exceptions in these cases).
#[derive(Debug, Clone, Error, PartialEq)]
pub enum TickError {
    /// A required input port has no value.
    #[error("node `{node}`: input port `{port}` has no value")]
    MissingInput { node: String, port: String },
    /// A port value cannot be converted to the requested type.
    #[error("node `{node}`: port `{port}`: {message}")]
    Port {
        node: String,
        port: String,
        message: String,
    },
    /// A node broke a rule of the engine (returned IDLE, a sync action returned RUNNING...).
    #[error("node `{node}`: {message}")]
    Logic { node: String, message: String },
    /// A script failed.
    #[error("node `{node}`: {message}")]
    Script { node: String, message: String },
    /// An error from a user node.
    #[error("node `{node}`: {message}")]
    Node { node: String, message: String },
}
