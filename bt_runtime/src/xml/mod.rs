//! XML: the located DOM, file loading (includes, v3 aliases, models), the static check and the
//! instantiation.

pub mod build;
pub mod check;
pub mod dom;
pub mod loader;
