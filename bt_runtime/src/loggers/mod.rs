//! Observers that log status transitions: a `.btlog` writer in BT.CPP's FileLogger2 format
//! (replayable in Groot2) and its reader.

pub mod btlog;
pub mod file_logger;

pub use btlog::{Btlog, BtlogError, TransitionRecord};
pub use file_logger::FileLogger2;
