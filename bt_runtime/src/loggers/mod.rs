//! Observers that log status transitions: a text logger (BT.CPP's `StdCoutLogger`) and a `.btlog`
//! writer in BT.CPP's FileLogger2 format that Groot2 replays, with its reader.
//!
//! ```no_run
//! # fn demo(factory: &bt_runtime::Factory, mut tree: bt_runtime::Tree) -> Result<(), bt_runtime::loggers::BtlogError> {
//! use bt_runtime::loggers::{FileLogger2, TextLogger};
//! let file = FileLogger2::for_tree("run.btlog".as_ref(), &tree, Some(factory))?;
//! tree.add_observer(Box::new(file));
//! tree.add_observer(Box::new(TextLogger::stdout(&tree)));
//! # Ok(()) }
//! ```

pub mod btlog;
pub mod console;
pub mod file_logger;
#[cfg(feature = "groot2")]
pub mod groot2_publisher;

/// The `.btlog` header XML; written by the crate's one tree writer ([`crate::tree_xml`]).
pub use crate::tree_xml::tree_xml;
pub use btlog::{Btlog, BtlogError, TransitionRecord};
pub use console::TextLogger;
pub use file_logger::FileLogger2;
#[cfg(feature = "groot2")]
pub use groot2_publisher::{Groot2Error, Groot2Observer, Groot2Publisher, Groot2Settings};

#[cfg(test)]
mod tests;
