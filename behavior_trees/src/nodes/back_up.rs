//! `BackUp` (Nav2's ID, ports, defaults and error codes): asks the behavior server's `backup`
//! action (nav2_msgs/action/BackUp, Kilted layout) to drive `backup_dist` m backwards at
//! `backup_speed` m/s within `time_allowance` s (the goal's `target.x` is `backup_dist`, `y` and
//! `z` zero, as Nav2's leaf sends). Each start counts one recovery in the root blackboard's
//! `number_recoveries`, as Nav2's does. A non-finite input fails with `INVALID_INPUT` (713); no
//! server: `TIMEOUT` (711).
//!
//! Usage in XML:
//! ```xml
//! <BackUp backup_dist="0.30" backup_speed="0.15" time_allowance="10.0"
//!         error_code_id="{backup_error_code}" error_msg="{backup_error_msg}"/>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{PortSpec, TickContext};
use interfaces::nav2_msgs::{BackUp as Action, BackUpGoal, BackUpResult};

use crate::action_node::{ActionLeaf, LeafError};
use crate::leaf_inputs::{linear_motion, result_error};

/// XML ID.
pub const ID: &str = "BackUp";

/// The leaf.
#[derive(Debug, Default)]
pub struct BackUp;

impl ActionLeaf for BackUp {
    type Action = Action;
    const ID: &'static str = ID;
    const DEFAULT_SERVER_NAME: &'static str = "backup";
    const TIMEOUT_CODE: u16 = BackUpResult::TIMEOUT;
    const UNKNOWN_CODE: u16 = BackUpResult::UNKNOWN;

    fn own_ports() -> Vec<PortSpec> {
        vec![
            input_port::<f64>("backup_dist")
                .default_value("0.15")
                .describe("Distance to backup (m)"),
            input_port::<f64>("backup_speed")
                .default_value("0.025")
                .describe("Speed at which to backup (m/s)"),
            input_port::<f64>("time_allowance")
                .default_value("10.0")
                .describe("Allowed time for reversing (s)"),
            input_port::<bool>("disable_collision_checks")
                .default_value("false")
                .describe("Disable collision checking"),
        ]
    }

    fn goal_from_ports(&mut self, ctx: &TickContext<'_>) -> Result<BackUpGoal, LeafError> {
        let code = BackUpResult::INVALID_INPUT;
        let m = linear_motion(ctx, "backup_dist", "backup_speed", code)?;
        Ok(BackUpGoal {
            target: m.target,
            speed: m.speed,
            time_allowance: m.time_allowance,
            disable_collision_checks: m.disable_collision_checks,
        })
    }

    fn result_error(r: &BackUpResult) -> LeafError {
        result_error(r.error_code, &r.error_msg)
    }
}
