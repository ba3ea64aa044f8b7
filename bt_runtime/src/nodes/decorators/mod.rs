//! Decorators (exactly one child) and the SubTree node.

pub mod delay;
pub mod force_failure;
pub mod force_success;
pub mod inverter;
pub mod keep_running_until_failure;
pub mod loop_queue;
pub mod precondition;
pub mod rate_controller;
pub mod repeat;
pub mod retry_until_successful;
pub mod run_once;
pub mod single_trigger;
pub mod skip_unless_updated;
pub mod subtree;
pub mod timeout;
pub mod wait_value_update;
