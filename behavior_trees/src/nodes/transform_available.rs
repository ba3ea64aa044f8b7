//! `TransformAvailable` (Nav2's condition, ID and ports): SUCCESS once the TF source can
//! transform between `parent` and `child` (tf2's `canTransform(child, parent)` at the latest
//! time), and from then on without asking again (Nav2 latches the first success for the node's
//! life); FAILURE while it cannot, or while no TF source is installed on the navigator's state
//! ([`crate::NavState::set_transform_source`]). An empty `child` or `parent` is an error.
//!
//! Usage in XML (wait for localization before navigating):
//! ```xml
//! <RetryUntilSuccessful num_attempts="-1">
//!   <Sequence>
//!     <Sleep msec="100"/>
//!     <TransformAvailable child="base_link" parent="map"/>
//!   </Sequence>
//! </RetryUntilSuccessful>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};

use crate::state::NavState;
use crate::NavContext;

/// XML ID.
pub const ID: &str = "TransformAvailable";

/// Ports (Nav2's).
pub const PORTS: &[PortSpec] = &[
    input_port::<String>("child")
        .default_value("")
        .describe("Child frame for transform"),
    input_port::<String>("parent")
        .default_value("")
        .describe("parent frame for transform"),
];

/// The node.
#[derive(Debug)]
pub struct TransformAvailable {
    state: NavState,
    was_found: bool,
}

impl TreeNode for TransformAvailable {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let child = ctx.try_input::<String>("child")?.unwrap_or_default();
        let parent = ctx.try_input::<String>("parent")?.unwrap_or_default();
        if child.is_empty() || parent.is_empty() {
            return Err(ctx.error(format!(
                "child frame ({child:?}) or parent frame ({parent:?}) is empty: both must be set"
            )));
        }
        if self.was_found {
            return Ok(NodeStatus::Success);
        }
        let Some(tf) = self.state.transform_source() else {
            tracing::info!("{}: no TF source installed: {parent} -> {child} unknown", ctx.path());
            return Ok(NodeStatus::Failure);
        };
        match tf.can_transform(&child, &parent) {
            Ok(()) => {
                self.was_found = true;
                Ok(NodeStatus::Success)
            }
            Err(e) => {
                tracing::info!("{}: transform from {child} to {parent} was not found: {e}", ctx.path());
                Ok(NodeStatus::Failure)
            }
        }
    }
}

/// Registers `TransformAvailable`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    f.register_node(ID, NodeKind::Condition, PORTS, move |_| {
        Ok(Box::new(TransformAvailable {
            state: state.clone(),
            was_found: false,
        }))
    });
}
