//! `GoalCheckerSelector` (Nav2's action, ID, ports and default topic): writes the goal checker name last received
//! on `topic_name` (std_msgs/String, default `goal_checker_selector`) to `selected_goal_checker`, or
//! `default_goal_checker` before any message; FAILURE while neither is set. The implementation shared
//! by the five selectors is [`crate::selector`].
//!
//! Usage in XML:
//! ```xml
//! <GoalCheckerSelector selected_goal_checker="{selected_goal_checker}" default_goal_checker="general_goal_checker" topic_name="goal_checker_selector"/>
//! ```

use crate::selector::SelectorSpec;

/// XML ID.
pub const ID: &str = "GoalCheckerSelector";

/// IDs and port names.
pub const SPEC: SelectorSpec = SelectorSpec {
    id: ID,
    default_port: "default_goal_checker",
    default_topic: "goal_checker_selector",
    output_port: "selected_goal_checker",
};
