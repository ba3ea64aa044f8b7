//! `NavigateToPose` (Nav2's ID, ports and error codes): sends `goal` (and `behavior_tree`, a tree
//! file or ID; empty = the navigator's default) to a `navigate_to_pose` action server
//! (nav2_msgs/action/NavigateToPose), e.g. another robot's or a sub-navigator's bt_navigator, and
//! stays RUNNING until it ends. A changed `goal` while running is sent again. No `goal`: FAILURE
//! with `UNKNOWN` (9000) without sending; no server: `TIMEOUT` (9003).
//!
//! Usage in XML:
//! ```xml
//! <NavigateToPose goal="{goal}" behavior_tree="" server_name="navigate_to_pose"
//!                 error_code_id="{navigate_error_code}" error_msg="{navigate_error_msg}"/>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{PortSpec, TickContext};
use interfaces::nav2_msgs::{NavigateToPose as Action, NavigateToPoseGoal, NavigateToPoseResult};

use crate::action_node::{ActionLeaf, LeafError};
use crate::leaf_inputs::{port_error, result_error};
use crate::types::PosePort;

/// XML ID.
pub const ID: &str = "NavigateToPose";

/// The leaf.
#[derive(Debug, Default)]
pub struct NavigateToPose;

impl ActionLeaf for NavigateToPose {
    type Action = Action;
    const ID: &'static str = ID;
    const DEFAULT_SERVER_NAME: &'static str = "navigate_to_pose";
    const TIMEOUT_CODE: u16 = NavigateToPoseResult::TIMEOUT;
    const UNKNOWN_CODE: u16 = NavigateToPoseResult::UNKNOWN;

    fn own_ports() -> Vec<PortSpec> {
        vec![
            input_port::<PosePort>("goal").describe("Destination to plan to"),
            input_port::<String>("behavior_tree").describe("Behavior tree to run"),
        ]
    }

    fn goal_from_ports(&mut self, ctx: &TickContext<'_>) -> Result<NavigateToPoseGoal, LeafError> {
        let bad = port_error(Self::UNKNOWN_CODE);
        Ok(NavigateToPoseGoal {
            pose: ctx.get_input::<PosePort>("goal").map_err(&bad)?.0,
            behavior_tree: ctx
                .try_input::<String>("behavior_tree")
                .map_err(&bad)?
                .unwrap_or_default(),
        })
    }

    fn result_error(r: &NavigateToPoseResult) -> LeafError {
        result_error(r.error_code, &r.error_msg)
    }
}
