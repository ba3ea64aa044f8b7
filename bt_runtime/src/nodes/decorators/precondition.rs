//! `Precondition`: evaluates the script `if` when the child is not running; true ticks the child
//! (until it completes, without re-evaluating), false returns `else` (default FAILURE).

use crate::ports::{input_port, PortSpec};
use crate::script::Program;
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `Precondition`.
pub const PORTS: &[PortSpec] = &[
    input_port::<String>("if").required(),
    input_port::<NodeStatus>("else")
        .default_value("FAILURE")
        .describe("Return status if condition is false"),
];

/// `Precondition` state.
#[derive(Debug, Default)]
pub struct Precondition {
    script: crate::nodes::actions::script::CachedScript,
    child_running: bool,
}

impl TreeNode for Precondition {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let else_status: NodeStatus = ctx.get_input("else")?;
        if !self.child_running {
            let program: &Program = self.script.get(ctx, "if")?;
            self.child_running = ctx.eval_condition(program)?;
            if !self.child_running {
                return Ok(else_status);
            }
        }
        let s = ctx.tick_child(0)?;
        if s.is_completed() {
            ctx.halt_child(0);
            self.child_running = false;
        }
        Ok(s)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.child_running = false;
    }
}

/// Registers `Precondition`.
pub fn register(f: &mut Factory) {
    let m = crate::model::NodeModel::from_specs("Precondition", NodeKind::Decorator, PORTS).with_script_ports(&["if"]);
    f.register_model(m, |_| Ok(Box::new(Precondition::default())));
}
