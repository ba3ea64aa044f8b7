//! Control nodes (one or more children).

pub mod fallback;
pub mod if_then_else;
pub mod parallel;
pub mod parallel_all;
pub mod pipeline_sequence;
pub mod reactive_fallback;
pub mod reactive_sequence;
pub mod recovery_node;
pub mod round_robin;
pub mod sequence;
pub mod sequence_with_memory;
pub mod switch;
pub mod while_do_else;
