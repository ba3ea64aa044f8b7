//! `DriveOnHeading` (Nav2's ID, ports, defaults and error codes): asks the behavior server's
//! `drive_on_heading` action (nav2_msgs/action/DriveOnHeading, Kilted layout) to drive
//! `dist_to_travel` m along the current heading at `speed` m/s within `time_allowance` s (the
//! goal's `target.x` is `dist_to_travel`, `y` and `z` zero, as Nav2's leaf sends). Not counted as
//! a recovery (Nav2's is not). A non-finite input fails with `INVALID_INPUT` (724); no server:
//! `TIMEOUT` (721).
//!
//! Usage in XML:
//! ```xml
//! <DriveOnHeading dist_to_travel="0.5" speed="0.2" time_allowance="10.0"
//!                 error_code_id="{drive_on_heading_error_code}" error_msg="{drive_on_heading_error_msg}"/>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{PortSpec, TickContext};
use interfaces::nav2_msgs::{DriveOnHeading as Action, DriveOnHeadingGoal, DriveOnHeadingResult};

use crate::action_node::{ActionLeaf, LeafError};
use crate::leaf_inputs::{linear_motion, result_error};

/// XML ID.
pub const ID: &str = "DriveOnHeading";

/// The leaf.
#[derive(Debug, Default)]
pub struct DriveOnHeading;

impl ActionLeaf for DriveOnHeading {
    type Action = Action;
    const ID: &'static str = ID;
    const DEFAULT_SERVER_NAME: &'static str = "drive_on_heading";
    const TIMEOUT_CODE: u16 = DriveOnHeadingResult::TIMEOUT;
    const UNKNOWN_CODE: u16 = DriveOnHeadingResult::UNKNOWN;

    fn own_ports() -> Vec<PortSpec> {
        vec![
            input_port::<f64>("dist_to_travel")
                .default_value("0.15")
                .describe("Distance to travel (m)"),
            input_port::<f64>("speed")
                .default_value("0.025")
                .describe("Speed at which to travel (m/s)"),
            input_port::<f64>("time_allowance")
                .default_value("10.0")
                .describe("Allowed time for driving on heading (s)"),
            input_port::<bool>("disable_collision_checks")
                .default_value("false")
                .describe("Disable collision checking"),
        ]
    }

    fn goal_from_ports(&mut self, ctx: &TickContext<'_>) -> Result<DriveOnHeadingGoal, LeafError> {
        let code = DriveOnHeadingResult::INVALID_INPUT;
        let m = linear_motion(ctx, "dist_to_travel", "speed", code)?;
        Ok(DriveOnHeadingGoal {
            target: m.target,
            speed: m.speed,
            time_allowance: m.time_allowance,
            disable_collision_checks: m.disable_collision_checks,
        })
    }

    fn result_error(r: &DriveOnHeadingResult) -> LeafError {
        result_error(r.error_code, &r.error_msg)
    }
}
