//! `FollowPath` (Nav2's ID, ports and error codes): sends `path` to the controller's `follow_path`
//! action server (nav2_msgs/action/FollowPath, Kilted layout) with the controller, goal checker
//! and progress checker ids, and stays RUNNING until the server ends the goal. While it runs, a
//! changed non-empty `path` or a changed id is sent again (the server preempts in place); an empty
//! new `path` is ignored, as Nav2 does. A missing or empty `path` at the start fails at once with
//! `INVALID_PATH` (103), what the server would answer. No server: `CONTROLLER_TIMED_OUT` (107).
//!
//! Usage in XML:
//! ```xml
//! <FollowPath path="{path}" controller_id="{selected_controller}"
//!             goal_checker_id="{selected_goal_checker}" progress_checker_id="{selected_progress_checker}"
//!             error_code_id="{follow_path_error_code}" error_msg="{follow_path_error_msg}"/>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{PortSpec, TickContext};
use interfaces::nav2_msgs::{FollowPath as Action, FollowPathGoal, FollowPathResult};
use interfaces::nav_msgs::Path;

use crate::action_node::{ActionLeaf, LeafError};
use crate::leaf_inputs::{port_error, result_error};
use crate::types::PathPort;

/// XML ID.
pub const ID: &str = "FollowPath";

/// The leaf; remembers the last non-empty path it sent.
#[derive(Debug, Default)]
pub struct FollowPath {
    last_path: Option<Path>,
}

impl ActionLeaf for FollowPath {
    type Action = Action;
    const ID: &'static str = ID;
    const DEFAULT_SERVER_NAME: &'static str = "follow_path";
    const TIMEOUT_CODE: u16 = FollowPathResult::CONTROLLER_TIMED_OUT;
    const UNKNOWN_CODE: u16 = FollowPathResult::UNKNOWN;

    fn own_ports() -> Vec<PortSpec> {
        vec![
            input_port::<PathPort>("path").describe("Path to follow"),
            input_port::<String>("controller_id")
                .default_value("")
                .describe("Controller to use (empty: the server's only one)"),
            input_port::<String>("goal_checker_id")
                .default_value("")
                .describe("Goal checker to use (empty: the server's only one)"),
            input_port::<String>("progress_checker_id")
                .default_value("")
                .describe("Progress checker to use (empty: the server's only one)"),
        ]
    }

    fn goal_from_ports(&mut self, ctx: &TickContext<'_>) -> Result<FollowPathGoal, LeafError> {
        let bad = port_error(FollowPathResult::INVALID_PATH);
        let new_path = ctx.try_input::<PathPort>("path").map_err(&bad)?.map(|p| p.0);
        let path = match (new_path, ctx.status().is_active(), &self.last_path) {
            (Some(p), _, _) if !p.poses.is_empty() => p,
            // Running: an empty new path keeps the one being followed (Nav2's on_wait_for_result).
            (_, true, Some(last)) => last.clone(),
            _ => {
                return Err(LeafError {
                    code: FollowPathResult::INVALID_PATH,
                    msg: format!("{}: no path to follow (port `path` unset or empty)", ctx.path()),
                })
            }
        };
        self.last_path = Some(path.clone());
        let id = |port: &str| -> Result<String, LeafError> {
            Ok(ctx
                .try_input::<String>(port)
                .map_err(port_error(FollowPathResult::UNKNOWN))?
                .unwrap_or_default())
        };
        Ok(FollowPathGoal {
            path,
            controller_id: id("controller_id")?,
            goal_checker_id: id("goal_checker_id")?,
            progress_checker_id: id("progress_checker_id")?,
        })
    }

    fn result_error(r: &FollowPathResult) -> LeafError {
        result_error(r.error_code, &r.error_msg)
    }
}
