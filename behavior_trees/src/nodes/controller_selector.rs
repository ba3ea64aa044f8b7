//! `ControllerSelector` (Nav2's action, ID, ports and default topic): writes the controller name last received
//! on `topic_name` (std_msgs/String, default `controller_selector`) to `selected_controller`, or
//! `default_controller` before any message; FAILURE while neither is set. The implementation shared
//! by the five selectors is [`crate::selector`].
//!
//! Usage in XML:
//! ```xml
//! <ControllerSelector selected_controller="{selected_controller}" default_controller="FollowPath" topic_name="controller_selector"/>
//! ```

use crate::selector::SelectorSpec;

/// XML ID.
pub const ID: &str = "ControllerSelector";

/// IDs and port names.
pub const SPEC: SelectorSpec = SelectorSpec {
    id: ID,
    default_port: "default_controller",
    default_topic: "controller_selector",
    output_port: "selected_controller",
};
