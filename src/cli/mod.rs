//! Subcommands of the `omninav` binary, one module each.

pub mod bt;
pub mod sim;
