//! `SmootherSelector` (Nav2's action, ID, ports and default topic): writes the smoother name last received
//! on `topic_name` (std_msgs/String, default `smoother_selector`) to `selected_smoother`, or
//! `default_smoother` before any message; FAILURE while neither is set. The implementation shared
//! by the five selectors is [`crate::selector`].
//!
//! Usage in XML:
//! ```xml
//! <SmootherSelector selected_smoother="{selected_smoother}" default_smoother="simple_smoother" topic_name="smoother_selector"/>
//! ```

use crate::selector::SelectorSpec;

/// XML ID.
pub const ID: &str = "SmootherSelector";

/// IDs and port names.
pub const SPEC: SelectorSpec = SelectorSpec {
    id: ID,
    default_port: "default_smoother",
    default_topic: "smoother_selector",
    output_port: "selected_smoother",
};
