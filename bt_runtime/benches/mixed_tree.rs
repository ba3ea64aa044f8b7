//! A deterministic generator of large mixed trees (shared by the tick bench and the
//! zero-allocation test) and the `Pulse` test action they use.

#![allow(dead_code, reason = "included by several targets, each using part of it")]

use bt_runtime::ports::{input_port, PortSpec};
use bt_runtime::{Factory, NodeStatus, StatefulAction, TickContext, TickError};

/// RUNNING for `ticks` ticks, then SUCCESS.
#[derive(Debug, Default)]
pub struct Pulse {
    left: u32,
}

/// Ports of `Pulse`.
pub const PULSE_PORTS: &[PortSpec] = &[input_port::<u32>("ticks").default_value("2")];

impl StatefulAction for Pulse {
    fn on_start(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.left = ctx.get_input("ticks")?;
        Ok(if self.left == 0 {
            NodeStatus::Success
        } else {
            NodeStatus::Running
        })
    }
    fn on_running(&mut self, _ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.left = self.left.saturating_sub(1);
        Ok(if self.left == 0 {
            NodeStatus::Success
        } else {
            NodeStatus::Running
        })
    }
    fn on_halted(&mut self, _ctx: &mut TickContext<'_>) {
        self.left = 0;
    }
}

/// A factory with the built-ins and `Pulse`.
pub fn factory() -> Factory {
    let mut f = Factory::new();
    f.register_stateful_action("Pulse", PULSE_PORTS, Pulse::default);
    f
}

struct Gen {
    seed: u64,
    nodes: usize,
    target: usize,
    out: String,
}

impl Gen {
    fn next(&mut self, n: u64) -> u64 {
        self.seed = self
            .seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.seed >> 33) % n
    }

    fn leaf(&mut self, indent: usize) {
        self.nodes += 1;
        let pad = " ".repeat(indent);
        let leaf = match self.next(8) {
            0..=2 => "<AlwaysSuccess/>".to_string(),
            3 => "<AlwaysFailure/>".to_string(),
            4 => format!("<Pulse ticks=\"{}\"/>", self.next(4)),
            5 => "<ScriptCondition code=\"counter &lt; 1000000000\"/>".to_string(),
            6 => "<Script code=\"counter += 1\"/>".to_string(),
            _ => format!("<Pulse ticks=\"{}\"/>", 1 + self.next(3)),
        };
        self.out.push_str(&format!("{pad}{leaf}\n"));
    }

    fn node(&mut self, depth: usize, indent: usize) {
        if depth == 0 || self.nodes >= self.target {
            self.leaf(indent);
            return;
        }
        self.nodes += 1;
        let pad = " ".repeat(indent);
        let kind = self.next(10);
        match kind {
            0..=5 => {
                let tag = [
                    "Sequence",
                    "Fallback",
                    "ReactiveSequence",
                    "Sequence",
                    "ParallelAll",
                    "Parallel",
                ][kind as usize];
                let attrs = match tag {
                    "Parallel" => " success_count=\"-1\" failure_count=\"-1\"",
                    "ParallelAll" => " max_failures=\"-1\"",
                    _ => "",
                };
                self.out.push_str(&format!("{pad}<{tag}{attrs}>\n"));
                let children = 2 + self.next(4) as usize;
                for _ in 0..children {
                    self.node(depth - 1, indent + 2);
                }
                self.out.push_str(&format!("{pad}</{tag}>\n"));
            }
            6..=8 => {
                let (open, close) = match kind {
                    6 => ("<ForceSuccess>".to_string(), "</ForceSuccess>"),
                    7 => (
                        "<RetryUntilSuccessful num_attempts=\"2\">".to_string(),
                        "</RetryUntilSuccessful>",
                    ),
                    _ => (format!("<Repeat num_cycles=\"{}\">", 1 + self.next(3)), "</Repeat>"),
                };
                self.out.push_str(&format!("{pad}{open}\n"));
                self.node(depth - 1, indent + 2);
                self.out.push_str(&format!("{pad}{close}\n"));
            }
            _ => {
                self.out.push_str(&format!("{pad}<IfThenElse>\n"));
                self.node(0, indent + 2);
                self.node(depth - 1, indent + 2);
                self.node(depth - 1, indent + 2);
                self.out.push_str(&format!("{pad}</IfThenElse>\n"));
            }
        }
    }
}

/// XML of a tree of about `target` nodes: controls, decorators, running actions and scripts.
/// The root is a `ParallelAll` of branches each kept alive by `KeepRunningUntilFailure` +
/// `ForceSuccess`, so every branch is re-evaluated on every tick (a reactive workload).
/// Returns the XML and the exact node count.
pub fn mixed_tree_xml(target: usize) -> (String, usize) {
    let mut g = Gen {
        seed: 42,
        nodes: 0,
        target,
        out: String::new(),
    };
    g.out
        .push_str("<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"Main\">\n    <Sequence>\n");
    g.nodes += 1;
    g.out.push_str("      <Script code=\"counter := 0\"/>\n");
    g.nodes += 1;
    g.out.push_str("      <ParallelAll max_failures=\"-1\">\n");
    g.nodes += 1;
    while g.nodes < target {
        g.out
            .push_str("        <KeepRunningUntilFailure>\n          <ForceSuccess>\n");
        g.nodes += 2;
        g.node(4, 12);
        g.out
            .push_str("          </ForceSuccess>\n        </KeepRunningUntilFailure>\n");
    }
    g.out
        .push_str("      </ParallelAll>\n    </Sequence>\n  </BehaviorTree>\n</root>\n");
    (g.out, g.nodes)
}
