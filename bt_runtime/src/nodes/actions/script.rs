//! `Script`: runs the script in `code` and returns SUCCESS (a failing script is a tick error).
//! Also the script cache shared by `ScriptCondition` and `Precondition`.

use crate::model::NodeModel;
use crate::ports::{input_port, PortSpec};
use crate::script::Program;
use crate::value::Value;
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `Script`.
pub const PORTS: &[PortSpec] = &[input_port::<String>("code")
    .required()
    .describe("Piece of code that can be parsed")];

/// A script read from a port, parsed once: a literal `code` is never read again, a `code`
/// taken from a blackboard entry is re-parsed when the entry's text changes.
#[derive(Debug, Default)]
pub struct CachedScript {
    program: Option<Program>,
    literal: bool,
}

impl CachedScript {
    /// The program in input `port`.
    pub fn get(&mut self, ctx: &TickContext<'_>, port: &str) -> Result<&Program, TickError> {
        if self.literal && self.program.is_some() {
            return self.program.as_ref().ok_or_else(|| ctx.error("no script"));
        }
        self.literal = ctx.port_entry(port).is_none();
        let text: std::borrow::Cow<'_, str> = match ctx.input_value(port) {
            Some(Value::Str(s)) => std::borrow::Cow::Borrowed(s.as_str()),
            Some(v) if !v.is_empty() => std::borrow::Cow::Owned(v.to_text().unwrap_or_default()),
            _ => {
                return Err(TickError::MissingInput {
                    node: ctx.path().to_string(),
                    port: port.to_string(),
                })
            }
        };
        let stale = self.program.as_ref().is_none_or(|p| p.source() != text.as_ref());
        if stale {
            let p = crate::script::parse(&text).map_err(|e| TickError::Script {
                node: ctx.path().to_string(),
                message: e.to_string(),
            })?;
            self.program = Some(p);
        }
        self.program.as_ref().ok_or_else(|| ctx.error("no script"))
    }
}

/// `Script`.
#[derive(Debug, Default)]
pub struct Script {
    script: CachedScript,
}

impl TreeNode for Script {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let p = self.script.get(ctx, "code")?;
        ctx.eval_script(p)?;
        Ok(NodeStatus::Success)
    }
}

/// Registers `Script`.
pub fn register(f: &mut Factory) {
    let m = NodeModel::from_specs("Script", NodeKind::Action, PORTS).with_script_ports(&["code"]);
    f.register_model(m, |_| Ok(Box::new(Script::default())));
    mark_sync(f, "Script");
}

/// Marks a registered node as a synchronous leaf (RUNNING is an error).
pub(crate) fn mark_sync(f: &mut Factory, id: &str) {
    if let Some(r) = f.regs.get_mut(id) {
        r.sync_leaf = true;
    }
}
