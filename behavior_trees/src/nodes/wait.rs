//! `Wait` (Nav2's ID, ports, default and error codes): asks the behavior server's `wait` action
//! (nav2_msgs/action/Wait, Kilted layout) to wait `wait_duration` s; a negative duration is
//! taken as its absolute value, as Nav2 does. Each start counts one recovery in the root
//! blackboard's `number_recoveries`, as Nav2's does. No server: FAILURE with `TIMEOUT` (741)
//! after `server_timeout`.
//!
//! No local fallback: Nav2's Wait is the server's behavior (a Nav2 tree with Wait does not even
//! load without a `wait` server), and waiting in the tree when the server is missing would hide
//! a missing behavior server behind a SUCCESS. For a pause in the tree itself, BT.CPP's
//! `<Sleep msec="..."/>` is the node.
//!
//! Usage in XML:
//! ```xml
//! <Wait wait_duration="5.0" error_code_id="{wait_error_code}" error_msg="{wait_error_msg}"/>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{PortSpec, TickContext};
use interfaces::nav2_msgs::{Wait as Action, WaitGoal, WaitResult};

use crate::action_node::{ActionLeaf, LeafError};
use crate::leaf_inputs::{finite_input, result_error, seconds_to_duration};

/// XML ID.
pub const ID: &str = "Wait";

/// The leaf.
#[derive(Debug, Default)]
pub struct Wait;

impl ActionLeaf for Wait {
    type Action = Action;
    const ID: &'static str = ID;
    const DEFAULT_SERVER_NAME: &'static str = "wait";
    const TIMEOUT_CODE: u16 = WaitResult::TIMEOUT;
    const UNKNOWN_CODE: u16 = WaitResult::UNKNOWN;

    fn own_ports() -> Vec<PortSpec> {
        vec![input_port::<f64>("wait_duration")
            .default_value("1.0")
            .describe("Wait time (s)")]
    }

    fn goal_from_ports(&mut self, ctx: &TickContext<'_>) -> Result<WaitGoal, LeafError> {
        let code = WaitResult::UNKNOWN;
        let s = finite_input(ctx, "wait_duration", 1.0, code)?;
        if s < 0.0 && !ctx.status().is_active() {
            tracing::warn!("{}: wait_duration {s} is negative, waiting {} s", ctx.path(), -s);
        }
        Ok(WaitGoal {
            time: seconds_to_duration(ctx, "wait_duration", s.abs(), code)?,
        })
    }

    fn result_error(r: &WaitResult) -> LeafError {
        result_error(r.error_code, &r.error_msg)
    }
}
