//! `Spin` (Nav2's ID, ports, defaults and error codes): asks the behavior server's `spin` action
//! (nav2_msgs/action/Spin, Kilted layout) to turn in place by `spin_dist` rad within
//! `time_allowance` s. With `is_recovery` (default true) each start counts one recovery in the
//! root blackboard's `number_recoveries`, as Nav2's does. No server: `TIMEOUT` (701).
//!
//! Usage in XML:
//! ```xml
//! <Spin spin_dist="1.57" time_allowance="10.0" is_recovery="true"
//!       error_code_id="{spin_error_code}" error_msg="{spin_error_msg}"/>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{PortSpec, TickContext};
use interfaces::nav2_msgs::{Spin as Action, SpinGoal, SpinResult};

use crate::action_node::{ActionLeaf, LeafError};
use crate::leaf_inputs::{duration_input, finite_input, port_error, result_error};

/// XML ID.
pub const ID: &str = "Spin";

/// The leaf.
#[derive(Debug, Default)]
pub struct Spin;

impl ActionLeaf for Spin {
    type Action = Action;
    const ID: &'static str = ID;
    const DEFAULT_SERVER_NAME: &'static str = "spin";
    const TIMEOUT_CODE: u16 = SpinResult::TIMEOUT;
    const UNKNOWN_CODE: u16 = SpinResult::UNKNOWN;

    fn own_ports() -> Vec<PortSpec> {
        vec![
            input_port::<f64>("spin_dist")
                .default_value("1.57")
                .describe("Spin distance (rad)"),
            input_port::<f64>("time_allowance")
                .default_value("10.0")
                .describe("Allowed time for spinning (s)"),
            input_port::<bool>("is_recovery")
                .default_value("true")
                .describe("True if recovery: counts in number_recoveries"),
            input_port::<bool>("disable_collision_checks")
                .default_value("false")
                .describe("Disable collision checking"),
        ]
    }

    fn goal_from_ports(&mut self, ctx: &TickContext<'_>) -> Result<SpinGoal, LeafError> {
        let code = SpinResult::UNKNOWN;
        Ok(SpinGoal {
            target_yaw: finite_input(ctx, "spin_dist", 1.57, code)? as f32,
            time_allowance: duration_input(ctx, "time_allowance", 10.0, code)?,
            disable_collision_checks: ctx
                .try_input::<bool>("disable_collision_checks")
                .map_err(port_error(code))?
                .unwrap_or(false),
        })
    }

    fn result_error(r: &SpinResult) -> LeafError {
        result_error(r.error_code, &r.error_msg)
    }
}
