//! `bt_navigator` binary (placeholder until the navigator lands).
fn main() {}
