//! The omninav library side of the root package: the in-process stack launcher and user client
//! shared by `omninav demo`, `omninav launch` and the integration tests.

#![warn(missing_docs)]

pub mod stack;
