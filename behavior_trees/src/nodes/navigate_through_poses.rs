//! `NavigateThroughPoses` (Nav2's ID, ports and error codes): sends `goals` (and `behavior_tree`)
//! to a `navigate_through_poses` action server (nav2_msgs/action/NavigateThroughPoses, Kilted
//! layout: `poses` is a `nav_msgs/Goals`, its header the first pose's) and stays RUNNING until it
//! ends. A changed `goals` while running is sent again. No or empty `goals`: FAILURE with
//! `UNKNOWN` (9100) without sending; no server: `TIMEOUT` (9103).
//!
//! Usage in XML:
//! ```xml
//! <NavigateThroughPoses goals="{goals}" behavior_tree=""
//!                       error_code_id="{navigate_error_code}" error_msg="{navigate_error_msg}"/>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{PortSpec, TickContext};
use interfaces::nav2_msgs::{NavigateThroughPoses as Action, NavigateThroughPosesGoal, NavigateThroughPosesResult};

use crate::action_node::{ActionLeaf, LeafError};
use crate::leaf_inputs::{port_error, result_error};
use crate::types::GoalsPort;

/// XML ID.
pub const ID: &str = "NavigateThroughPoses";

/// The leaf.
#[derive(Debug, Default)]
pub struct NavigateThroughPoses;

impl ActionLeaf for NavigateThroughPoses {
    type Action = Action;
    const ID: &'static str = ID;
    const DEFAULT_SERVER_NAME: &'static str = "navigate_through_poses";
    const TIMEOUT_CODE: u16 = NavigateThroughPosesResult::TIMEOUT;
    const UNKNOWN_CODE: u16 = NavigateThroughPosesResult::UNKNOWN;

    fn own_ports() -> Vec<PortSpec> {
        vec![
            input_port::<GoalsPort>("goals").describe("Destinations to plan through"),
            input_port::<String>("behavior_tree").describe("Behavior tree to run"),
        ]
    }

    fn goal_from_ports(&mut self, ctx: &TickContext<'_>) -> Result<NavigateThroughPosesGoal, LeafError> {
        let bad = port_error(Self::UNKNOWN_CODE);
        let goals = ctx.try_input::<GoalsPort>("goals").map_err(&bad)?.unwrap_or_default();
        if goals.0.is_empty() {
            return Err(LeafError {
                code: Self::UNKNOWN_CODE,
                msg: format!(
                    "{}: no poses to navigate through (port `goals` unset or empty)",
                    ctx.path()
                ),
            });
        }
        Ok(NavigateThroughPosesGoal {
            poses: goals.into_msg(),
            behavior_tree: ctx
                .try_input::<String>("behavior_tree")
                .map_err(&bad)?
                .unwrap_or_default(),
        })
    }

    fn result_error(r: &NavigateThroughPosesResult) -> LeafError {
        result_error(r.error_code, &r.error_msg)
    }
}
