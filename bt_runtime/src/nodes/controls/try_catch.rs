//! `TryCatch`: the children but the last are a `Sequence` (the try block); when one of them
//! fails, the try block is reset and the last child (the catch block) runs to completion, and the
//! node returns FAILURE. With `catch_on_halt="true"` the catch block also runs (synchronously,
//! one tick) when the node is halted while in the try block.
//!
//! Usage in XML:
//! ```xml
//! <TryCatch catch_on_halt="true">
//!   <OpenGripper/>
//!   <Pick/>
//!   <ReleaseAndRetract/>   <!-- catch block -->
//! </TryCatch>
//! ```

use crate::ports::{input_port, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `TryCatch`.
pub const PORTS: &[PortSpec] = &[input_port::<bool>("catch_on_halt")
    .default_value("false")
    .describe("If true, the catch child is also executed when the TryCatch node is halted")];

/// `TryCatch` state.
#[derive(Debug, Default)]
pub struct TryCatch {
    current: usize,
    skipped: usize,
    in_catch: bool,
}

impl TryCatch {
    fn catch_block(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let last = ctx.child_count() - 1;
        if ctx.tick_child(last)? == NodeStatus::Running {
            return Ok(NodeStatus::Running);
        }
        ctx.halt_children();
        self.current = 0;
        self.in_catch = false;
        Ok(NodeStatus::Failure)
    }
}

impl TreeNode for TryCatch {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let n = ctx.child_count();
        if n < 2 {
            return Err(ctx.error("TryCatch requires at least 2 children"));
        }
        if !ctx.status().is_active() {
            self.skipped = 0;
            self.in_catch = false;
        }
        ctx.set_running();
        if self.in_catch {
            return self.catch_block(ctx);
        }
        let tries = n - 1;
        while self.current < tries {
            match ctx.tick_child(self.current)? {
                NodeStatus::Running => return Ok(NodeStatus::Running),
                NodeStatus::Failure => {
                    ctx.halt_children();
                    self.current = 0;
                    self.in_catch = true;
                    return self.catch_block(ctx);
                }
                NodeStatus::Success => self.current += 1,
                NodeStatus::Skipped => {
                    self.current += 1;
                    self.skipped += 1;
                }
                NodeStatus::Idle => return Err(ctx.error("a child returned IDLE")),
            }
        }
        let all_skipped = self.skipped == tries;
        ctx.halt_children();
        self.current = 0;
        self.skipped = 0;
        Ok(if all_skipped {
            NodeStatus::Skipped
        } else {
            NodeStatus::Success
        })
    }

    fn halt(&mut self, ctx: &mut TickContext<'_>) {
        let catch_on_halt = ctx.try_input::<bool>("catch_on_halt").ok().flatten().unwrap_or(false);
        let n = ctx.child_count();
        if catch_on_halt && !self.in_catch && ctx.status().is_active() && n >= 2 {
            for k in 0..n - 1 {
                ctx.halt_child(k);
            }
            // Best-effort cleanup: one tick of the catch block, halted if it keeps running.
            if let Ok(NodeStatus::Running) = ctx.tick_child(n - 1) {
                ctx.halt_child(n - 1);
            }
        }
        self.current = 0;
        self.skipped = 0;
        self.in_catch = false;
    }
}

/// Registers `TryCatch`.
pub fn register(f: &mut Factory) {
    f.register_node("TryCatch", NodeKind::Control, PORTS, |_| {
        Ok(Box::new(TryCatch::default()))
    });
}
