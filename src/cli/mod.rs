//! Subcommands of the `omninav` binary, one module each.

pub mod bt;
pub mod demo;
pub mod launch;
pub mod plot;
pub mod sim;
pub mod sim_report;
