//! `PlannerSelector` (Nav2's action, ID, ports and default topic): writes the planner name last received
//! on `topic_name` (std_msgs/String, default `planner_selector`) to `selected_planner`, or
//! `default_planner` before any message; FAILURE while neither is set. The implementation shared
//! by the five selectors is [`crate::selector`].
//!
//! Usage in XML:
//! ```xml
//! <PlannerSelector selected_planner="{selected_planner}" default_planner="GridBased" topic_name="planner_selector"/>
//! ```

use crate::selector::SelectorSpec;

/// XML ID.
pub const ID: &str = "PlannerSelector";

/// IDs and port names.
pub const SPEC: SelectorSpec = SelectorSpec {
    id: ID,
    default_port: "default_planner",
    default_topic: "planner_selector",
    output_port: "selected_planner",
};
