//! `GlobalRecoveryAction` (the paper's Figure 5): the recovery for system failures, run after the
//! navigation subtree failed all its retries. Commands zero velocity (through the navigator's stop
//! hook), forgets the planned `path` (so the next attempt replans) and counts one recovery in the
//! root blackboard's `number_recoveries`. Always SUCCESS, so the navigation subtree runs again.

use bt_runtime::ports::inout_port;
use bt_runtime::{Factory, NodeStatus, PortSpec, TickContext, TickError};

use crate::nodes::increment_recoveries;
use crate::types::PathPort;
use crate::NavContext;

/// XML ID.
pub const ID: &str = "GlobalRecoveryAction";

/// Ports.
pub const PORTS: &[PortSpec] =
    &[inout_port::<PathPort>("path").describe("Planned path to forget (unset) so the next attempt replans")];

/// Registers `GlobalRecoveryAction` (a synchronous action).
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    f.register_sync_action(
        ID,
        PORTS,
        move |ctx: &mut TickContext<'_>| -> Result<NodeStatus, TickError> {
            if !state.stop_robot() {
                tracing::debug!("{}: no stop hook installed", ctx.path());
            }
            if let Some(id) = ctx.port_entry("path") {
                let e = ctx.blackboard_mut().entry_mut(id);
                e.value = bt_runtime::Value::Empty;
                e.sequence_id += 1;
            }
            increment_recoveries(ctx);
            tracing::info!("{}: global recovery (robot stopped, path forgotten)", ctx.path());
            Ok(NodeStatus::Success)
        },
    );
}
