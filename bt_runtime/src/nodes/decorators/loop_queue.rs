//! `LoopInt`, `LoopDouble`, `LoopString`, `LoopBool`: pop values from the queue `queue` into
//! `value` and tick the child once per value; FAILURE stops the loop; an empty queue returns
//! `if_empty` (default SUCCESS). As in BT.CPP 4.10, `queue` is an untyped port: a literal
//! `1;2;3`, or an entry holding a [`SharedQueue`] (popped in place, shared with whoever wrote
//! it), a `Vec<T>` (copied once a run, BT.CPP issue #969) or a string (parsed once a run, issue
//! #1065); an entry holding anything else is an error when the loop ticks.
//!
//! Usage in XML:
//! ```xml
//! <LoopDouble queue="0.5;1.0;2.0" value="{speed}">
//!   <SetSpeed speed="{speed}"/>
//! </LoopDouble>
//! ```

use crate::ports::{input_port, output_port, PortDirection, PortSpec};
use crate::value::{PortValue, SharedQueue, Value};
use crate::{Factory, NodeKind, NodeStatus, TickContext, TickError, TreeNode};

macro_rules! loop_ports {
    ($t:ty) => {
        &[
            PortSpec::untyped_with_literals::<SharedQueue<$t>>(PortDirection::InOut, "queue").required(),
            input_port::<NodeStatus>("if_empty")
                .default_value("SUCCESS")
                .describe("Status to return if queue is empty: SUCCESS, FAILURE, SKIPPED"),
            output_port::<$t>("value"),
        ]
    };
}

/// Ports of `LoopInt`.
pub const PORTS_INT: &[PortSpec] = loop_ports!(i32);
/// Ports of `LoopDouble`.
pub const PORTS_DOUBLE: &[PortSpec] = loop_ports!(f64);
/// Ports of `LoopString`.
pub const PORTS_STRING: &[PortSpec] = loop_ports!(String);
/// Ports of `LoopBool`.
pub const PORTS_BOOL: &[PortSpec] = loop_ports!(bool);

/// Loop state for item type `T`.
#[derive(Debug)]
pub struct LoopQueue<T> {
    child_running: bool,
    current: Option<SharedQueue<T>>,
}

impl<T> Default for LoopQueue<T> {
    fn default() -> Self {
        LoopQueue {
            child_running: false,
            current: None,
        }
    }
}

impl<T: PortValue> TreeNode for LoopQueue<T>
where
    SharedQueue<T>: PortValue,
    Vec<T>: PortValue,
{
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let mut popped = false;
        let literal = ctx.port_entry("queue").is_none();
        if ctx.status() == NodeStatus::Idle {
            self.child_running = false;
            self.current = None;
            // A literal queue is copied afresh for each run.
            if literal {
                self.current = match ctx.input_value("queue") {
                    Some(Value::Str(s)) => Some(SharedQueue::<T>::from_port_str(s).map_err(|m| ctx.error(m))?),
                    Some(v @ Value::Any(_)) => SharedQueue::<T>::from_value(v).map(|q| {
                        SharedQueue::new(
                            q.0.lock()
                                .map(|g| g.iter().cloned().collect::<Vec<_>>())
                                .unwrap_or_default(),
                        )
                    }),
                    _ => None,
                };
            }
        }
        if !self.child_running {
            // A blackboard queue is read again before every pop, as BT.CPP does: a child that
            // replaces the entry's queue redirects the loop. A string entry is parsed once a run.
            if !literal {
                match ctx.input_value("queue") {
                    Some(v @ Value::Any(_)) => match SharedQueue::<T>::from_value(v) {
                        Some(q) => self.current = Some(q),
                        None if self.current.is_some() => {}
                        None => match Vec::<T>::from_value(v) {
                            Some(items) => self.current = Some(SharedQueue::new(items)),
                            None => {
                                return Err(ctx.error(
                                    "port `queue` must hold a SharedQueue<T> or std::vector<T> of this loop's type, or a string",
                                ))
                            }
                        },
                    },
                    Some(Value::Str(s)) => {
                        if self.current.is_none() {
                            self.current = Some(SharedQueue::<T>::from_port_str(s).map_err(|m| ctx.error(m))?);
                        }
                    }
                    Some(Value::Empty) | None => {
                        return Err(ctx.error("port `queue`: the blackboard entry is empty (never written)"))
                    }
                    Some(_) => {
                        if self.current.is_none() {
                            return Err(ctx.error("port `queue`: the entry does not hold a queue"));
                        }
                    }
                }
            }
            if let Some(v) = self.current.as_ref().and_then(SharedQueue::pop_front) {
                popped = true;
                ctx.set_output("value", v)?;
            }
        }
        if !popped && !self.child_running {
            return ctx.get_input::<NodeStatus>("if_empty");
        }
        if ctx.status() == NodeStatus::Idle {
            ctx.set_running();
        }
        let s = ctx.tick_child(0)?;
        self.child_running = s == NodeStatus::Running;
        if s.is_completed() {
            ctx.halt_child(0);
        }
        if s == NodeStatus::Failure {
            return Ok(NodeStatus::Failure);
        }
        Ok(NodeStatus::Running)
    }

    fn halt(&mut self, _ctx: &mut TickContext<'_>) {
        self.child_running = false;
        self.current = None;
    }
}

/// Registers the four loops.
pub fn register(f: &mut Factory) {
    f.register_node("LoopInt", NodeKind::Decorator, PORTS_INT, |_| {
        Ok(Box::new(LoopQueue::<i32>::default()))
    });
    f.register_node("LoopDouble", NodeKind::Decorator, PORTS_DOUBLE, |_| {
        Ok(Box::new(LoopQueue::<f64>::default()))
    });
    f.register_node("LoopString", NodeKind::Decorator, PORTS_STRING, |_| {
        Ok(Box::new(LoopQueue::<String>::default()))
    });
    f.register_node("LoopBool", NodeKind::Decorator, PORTS_BOOL, |_| {
        Ok(Box::new(LoopQueue::<bool>::default()))
    });
}
