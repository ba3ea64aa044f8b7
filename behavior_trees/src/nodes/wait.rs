//! `Wait` (Nav2's ID and ports): RUNNING for `wait_duration` seconds on the tree's clock, then
//! SUCCESS. Nav2 runs it on its behavior server; we time it in the node (no server), and accept
//! `server_name` / `server_timeout` / `error_code_id` / `error_msg` so Nav2 trees load. Counts one
//! recovery (`number_recoveries`), as Nav2's does.

use std::time::Duration;

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeStatus, PortSpec, Stateful, StatefulAction, TickContext, TickError};

use crate::action_node::generic_ports;
use crate::nodes::increment_recoveries;
use crate::NavContext;

/// XML ID.
pub const ID: &str = "Wait";

/// Ports (Nav2's).
pub fn ports() -> &'static [PortSpec] {
    let mut v = vec![input_port::<f64>("wait_duration")
        .default_value("1.0")
        .describe("Wait time (s)")];
    v.extend(generic_ports("wait"));
    Box::leak(v.into_boxed_slice())
}

/// The node.
#[derive(Debug, Default)]
pub struct Wait {
    until: Option<Duration>,
}

impl StatefulAction for Wait {
    fn on_start(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let s: f64 = ctx.try_input("wait_duration")?.unwrap_or(1.0);
        if !s.is_finite() || s < 0.0 {
            return Err(ctx.error(format!("wait_duration must be a number of seconds >= 0, got {s}")));
        }
        increment_recoveries(ctx);
        if s == 0.0 {
            return Ok(NodeStatus::Success);
        }
        let Some(until) = Duration::try_from_secs_f64(s)
            .ok()
            .and_then(|d| ctx.now().checked_add(d))
        else {
            return Err(ctx.error(format!("wait_duration {s} s is too large to wait for")));
        };
        ctx.set_running();
        self.until = Some(until);
        Ok(NodeStatus::Running)
    }
    fn on_running(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        match self.until {
            Some(t) if ctx.now() < t => Ok(NodeStatus::Running),
            _ => {
                self.until = None;
                Ok(NodeStatus::Success)
            }
        }
    }
    fn on_halted(&mut self, _ctx: &mut TickContext<'_>) {
        self.until = None;
    }
}

/// Registers `Wait`.
pub fn register(f: &mut Factory, _cx: &NavContext) {
    f.register_node(ID, bt_runtime::NodeKind::Action, ports(), |_| {
        Ok(Box::new(Stateful(Wait::default())))
    });
}

#[cfg(test)]
mod tests {
    use crate::NavContext;

    #[test]
    fn a_huge_wait_duration_is_an_error_not_a_panic() {
        let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="T">
            <Wait wait_duration="1e30"/>
          </BehaviorTree></root>"#;
        let mut t = crate::factory(&NavContext::offline())
            .create_tree_from_text(xml, None)
            .expect("tree");
        let e = t.tick_once().expect_err("cannot wait 1e30 s");
        assert!(e.to_string().contains("too large"), "{e}");
    }
}
