//! `SetBlackboard`: writes `value` (a literal, or a copy of another entry `{key}`) into the entry
//! named by `output_key`; SUCCESS.

use crate::ports::{PortDirection, PortSpec};
use crate::value::Value;
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `SetBlackboard`.
pub const PORTS: &[PortSpec] = &[
    PortSpec::untyped(PortDirection::Input, "value")
        .required()
        .describe("Value to be written into the output_key"),
    PortSpec::untyped(PortDirection::InOut, "output_key")
        .required()
        .describe("Name of the blackboard entry where the value should be written"),
];

/// `SetBlackboard`.
#[derive(Debug, Default)]
pub struct SetBlackboard {
    value: Value,
}

impl TreeNode for SetBlackboard {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let Some(v) = ctx.input_value("value").filter(|v| !v.is_empty()) else {
            return Err(TickError::MissingInput {
                node: ctx.path().to_string(),
                port: "value".into(),
            });
        };
        self.value.assign_from(v);
        let now = ctx.now();
        let scope = ctx.scope();
        // `output_key="name"` names the entry; `output_key="{name}"` is bound to it directly.
        let target = match ctx.port_entry("output_key") {
            Some(id) => id,
            None => {
                let key = match ctx.input_value("output_key") {
                    Some(Value::Str(s)) => s.clone(),
                    _ => {
                        return Err(TickError::MissingInput {
                            node: ctx.path().to_string(),
                            port: "output_key".into(),
                        })
                    }
                };
                let bb = ctx.blackboard_mut();
                match bb.resolve(scope, &key) {
                    Some(id) => id,
                    None => bb.get_or_create(scope, &key, "", None),
                }
            }
        };
        let bb = ctx.blackboard_mut();
        let converted = match (&self.value, bb.entry(target).parse) {
            (Value::Str(s), Some(parse)) if crate::ports::is_strongly_typed(&bb.entry(target).type_name) => parse(s)
                .map_err(|m| TickError::Port {
                    node: String::new(),
                    port: "value".into(),
                    message: m,
                })?,
            _ => std::mem::take(&mut self.value),
        };
        bb.write_value(target, &converted, now);
        self.value = converted;
        Ok(NodeStatus::Success)
    }
}

/// Registers `SetBlackboard`.
pub fn register(f: &mut Factory) {
    f.register_node("SetBlackboard", NodeKind::Action, PORTS, |_| {
        Ok(Box::new(SetBlackboard::default()))
    });
    crate::nodes::actions::script::mark_sync(f, "SetBlackboard");
}
