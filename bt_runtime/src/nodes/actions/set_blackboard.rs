//! `SetBlackboard`: writes `value` (a literal, or a copy of entry `{key}`) into the entry named by
//! `output_key`; SUCCESS, or FAILURE when the source entry is empty. As BT.CPP 4.10:
//! `output_key` is read as a string (so `output_key="{k}"` names the entry whose *name* is the
//! value of `k`); a missing destination is created with the source entry's type; a string written
//! into an entry of another declared type is parsed as that type (see
//! [`crate::TreeSettings::set_blackboard_empties_untyped_entries`] for untyped entries).
//!
//! Usage in XML:
//! ```xml
//! <SetBlackboard value="42" output_key="answer"/>
//! <SetBlackboard value="{goal}" output_key="last_goal"/>
//! ```

use crate::ports::{is_strongly_typed, PortDirection, PortSpec};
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

/// `SetBlackboard` (keeps a scratch value so a steady-state write does not allocate).
#[derive(Debug, Default)]
pub struct SetBlackboard {
    value: Value,
    key: String,
}

impl TreeNode for SetBlackboard {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let missing = |ctx: &TickContext<'_>| TickError::MissingInput {
            node: ctx.path().to_string(),
            port: "output_key".into(),
        };
        match ctx.input_value("output_key") {
            Some(Value::Str(s)) => self.key.clone_from(s),
            Some(v) if !v.is_empty() => self.key = v.to_text().unwrap_or_default(),
            _ => return Err(missing(ctx)),
        }
        let source = ctx.port_entry("value");
        let now = ctx.now();
        let scope = ctx.scope();
        let empties_untyped = ctx.settings().set_blackboard_empties_untyped_entries;
        // A missing destination is created with the source entry's type, before anything else
        // (so it exists even when the source turns out empty).
        let target = {
            let bb = ctx.blackboard_mut();
            match bb.resolve(scope, &self.key) {
                Some(id) => Some(id),
                None => source.map(|src| {
                    let (ty, parse) = (bb.entry(src).type_name.clone(), bb.entry(src).parse);
                    bb.get_or_create(scope, &self.key, &ty, parse)
                }),
            }
        };
        match ctx.input_value("value") {
            Some(v) if !v.is_empty() => self.value.assign_from(v),
            // An empty source entry (declared by a port, never written): FAILURE.
            _ if source.is_some() => return Ok(NodeStatus::Failure),
            _ => {
                return Err(TickError::MissingInput {
                    node: ctx.path().to_string(),
                    port: "value".into(),
                })
            }
        }
        let bb = ctx.blackboard_mut();
        let Some(target) = target else {
            let id = bb.get_or_create(scope, &self.key, "", None);
            bb.write_value(id, &self.value, now);
            return Ok(NodeStatus::Success);
        };
        let entry = bb.entry(target);
        if let Value::Str(s) = &self.value {
            if entry.type_name != "std::string" {
                let parsed = match entry.parse.filter(|_| is_strongly_typed(&entry.type_name)) {
                    Some(parse) => Some(parse(s).map_err(|m| TickError::Port {
                        node: String::new(),
                        port: "value".into(),
                        message: format!("cannot convert `{s}` to {}: {m}", entry.type_name),
                    })?),
                    None if empties_untyped => Some(Value::Empty),
                    None => None,
                };
                if let Some(v) = parsed {
                    self.value = v;
                }
            }
        }
        let e = bb.entry_mut(target);
        e.value.assign_from(&self.value);
        e.sequence_id += 1;
        e.stamp = now;
        e.unset = false;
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
