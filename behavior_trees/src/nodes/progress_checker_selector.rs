//! `ProgressCheckerSelector` (Nav2's action, ID, ports and default topic): writes the progress checker name last received
//! on `topic_name` (std_msgs/String, default `progress_checker_selector`) to `selected_progress_checker`, or
//! `default_progress_checker` before any message; FAILURE while neither is set. The implementation shared
//! by the five selectors is [`crate::selector`].
//!
//! Usage in XML:
//! ```xml
//! <ProgressCheckerSelector selected_progress_checker="{selected_progress_checker}" default_progress_checker="progress_checker" topic_name="progress_checker_selector"/>
//! ```

use crate::selector::SelectorSpec;

/// XML ID.
pub const ID: &str = "ProgressCheckerSelector";

/// IDs and port names.
pub const SPEC: SelectorSpec = SelectorSpec {
    id: ID,
    default_port: "default_progress_checker",
    default_topic: "progress_checker_selector",
    output_port: "selected_progress_checker",
};
