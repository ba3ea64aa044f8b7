//! `ScriptCondition`: evaluates the script in `code`; true is SUCCESS, false FAILURE.

use crate::model::NodeModel;
use crate::nodes::actions::script::{mark_sync, CachedScript};
use crate::ports::{input_port, PortSpec};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `ScriptCondition`.
pub const PORTS: &[PortSpec] = &[input_port::<String>("code")
    .required()
    .describe("Piece of code that can be parsed. Must return false or true")];

/// `ScriptCondition`.
#[derive(Debug, Default)]
pub struct ScriptCondition {
    script: CachedScript,
}

impl TreeNode for ScriptCondition {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let p = self.script.get(ctx, "code")?;
        Ok(if ctx.eval_condition(p)? {
            NodeStatus::Success
        } else {
            NodeStatus::Failure
        })
    }
}

/// Registers `ScriptCondition`.
pub fn register(f: &mut Factory) {
    let m = NodeModel::from_specs("ScriptCondition", NodeKind::Condition, PORTS).with_script_ports(&["code"]);
    f.register_model(m, |_| Ok(Box::new(ScriptCondition::default())));
    mark_sync(f, "ScriptCondition");
}
