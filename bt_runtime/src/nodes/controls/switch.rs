//! `Switch2` .. `Switch6`: ticks the child whose `case_N` equals `variable` (as strings, or as
//! numbers/registered enums), else the last (default) child; a change of case halts the child
//! that was running.

use std::collections::HashMap;

use crate::model::NodeModel;
use crate::ports::{input_port, PortSpec};
use crate::value::Value;
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

/// Ports of `Switch6`; `SwitchN` uses the first `N + 1`.
pub const PORTS: &[PortSpec] = &[
    input_port::<String>("variable").required(),
    input_port::<String>("case_1").required(),
    input_port::<String>("case_2").required(),
    input_port::<String>("case_3").required(),
    input_port::<String>("case_4").required(),
    input_port::<String>("case_5").required(),
    input_port::<String>("case_6").required(),
];

/// `SwitchN` state.
#[derive(Debug)]
pub struct Switch {
    cases: usize,
    running: Option<usize>,
}

fn as_number(v: &Value, enums: &HashMap<String, i64>) -> Option<f64> {
    match v {
        Value::Int(i) => Some(*i as f64),
        Value::Double(d) => Some(*d),
        Value::Bool(b) => Some(f64::from(u8::from(*b))),
        Value::Str(s) => {
            if let Some(e) = enums.get(s.trim()) {
                return Some(*e as f64);
            }
            s.trim()
                .parse::<i64>()
                .map(|i| i as f64)
                .ok()
                .or_else(|| s.trim().parse::<f64>().ok())
        }
        _ => None,
    }
}

/// BT.CPP's `CheckStringEquality`: equal strings, or equal numbers (enum names count as numbers).
pub fn values_match(a: &Value, b: &Value, enums: &HashMap<String, i64>) -> bool {
    if let (Value::Str(x), Value::Str(y)) = (a, b) {
        if x == y {
            return true;
        }
    }
    match (as_number(a, enums), as_number(b, enums)) {
        (Some(x), Some(y)) => x == y,
        _ => false,
    }
}

impl TreeNode for Switch {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        if ctx.child_count() != self.cases + 1 {
            return Err(ctx.error("wrong number of children in Switch: must be (number of cases + default)"));
        }
        let mut matched = self.cases;
        if let Some(var) = ctx.input_value("variable").filter(|v| !v.is_empty()) {
            for (i, port) in PORTS[1..=self.cases].iter().enumerate() {
                if let Some(case) = ctx.input_value(port.name) {
                    if values_match(var, case, ctx.enums()) {
                        matched = i;
                        break;
                    }
                }
            }
        }
        if let Some(r) = self.running {
            if r != matched {
                ctx.halt_child(r);
            }
        }
        let s = ctx.tick_child(matched)?;
        match s {
            NodeStatus::Skipped => self.running = None,
            NodeStatus::Running => self.running = Some(matched),
            _ => {
                ctx.halt_children();
                self.running = None;
            }
        }
        Ok(s)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.running = None;
    }
}

/// Registers `Switch2` .. `Switch6`.
pub fn register(f: &mut Factory) {
    for cases in 2..=6usize {
        let id = format!("Switch{cases}");
        let m =
            NodeModel::from_specs(&id, NodeKind::Control, &PORTS[..=cases]).with_children(cases + 1, Some(cases + 1));
        f.register_model(m, move |_| Ok(Box::new(Switch { cases, running: None })));
    }
}
