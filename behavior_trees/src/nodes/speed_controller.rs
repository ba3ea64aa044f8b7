//! `SpeedController` (Nav2's decorator, ID, ports and defaults): ticks its child at a rate that
//! grows linearly with the robot's speed, `min_rate` at `min_speed` to `max_rate` at `max_speed`,
//! clamped to `[min_rate, max_rate]`, where `speed` is the planar speed
//! of the odometry twist averaged over the navigator's `filter_duration`
//! ([`crate::NavState::smoothed_speed_m_s`]). On activation and whenever `goal`/`goals` change the
//! period restarts at `1 / max_rate` and the child is ticked at once; while the child runs it is
//! ticked every tick; between periods the node returns RUNNING. After each period the rate is
//! re-computed from the current speed.
//!
//! Usage in XML (replan at 0.1 Hz standing, 1 Hz at 0.26 m/s):
//! ```xml
//! <SpeedController min_rate="0.1" max_rate="1.0" min_speed="0.0" max_speed="0.26">
//!   <ComputePathToPose goal="{goal}" path="{path}"/>
//! </SpeedController>
//! ```

use std::time::Duration;

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeKind, NodeStatus, PortSpec, TickContext, TickError, TreeNode};

use crate::state::NavState;
use crate::types::{GoalsPort, PosePort};
use crate::NavContext;

/// XML ID.
pub const ID: &str = "SpeedController";

/// Ports (Nav2's; `goal`/`goals` default to the blackboard keys, Nav2's getInputOrBlackboard).
pub const PORTS: &[PortSpec] = &[
    input_port::<f64>("min_rate")
        .default_value("0.1")
        .describe("Minimum rate (Hz)"),
    input_port::<f64>("max_rate")
        .default_value("1.0")
        .describe("Maximum rate (Hz)"),
    input_port::<f64>("min_speed")
        .default_value("0.0")
        .describe("Minimum speed (m/s)"),
    input_port::<f64>("max_speed")
        .default_value("0.5")
        .describe("Maximum speed (m/s)"),
    input_port::<GoalsPort>("goals")
        .default_value("{goals}")
        .describe("Vector of navigation goals"),
    input_port::<PosePort>("goal")
        .default_value("{goal}")
        .describe("Navigation goal"),
];

/// The rate limits of one activation, validated.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Limits {
    min_rate: f64,
    max_rate: f64,
    min_speed: f64,
    max_speed: f64,
}

impl Limits {
    fn read(ctx: &TickContext<'_>) -> Result<Self, TickError> {
        let l = Limits {
            min_rate: ctx.get_input("min_rate")?,
            max_rate: ctx.get_input("max_rate")?,
            min_speed: ctx.get_input("min_speed")?,
            max_speed: ctx.get_input("max_speed")?,
        };
        if !(l.min_rate > 0.0 && l.max_rate > 0.0 && l.min_rate.is_finite() && l.max_rate.is_finite()) {
            return Err(ctx.error(format!(
                "SpeedController cannot have rate <= 0.0 (min_rate {}, max_rate {})",
                l.min_rate, l.max_rate
            )));
        }
        if !(l.min_speed.is_finite() && l.max_speed.is_finite() && l.max_speed > l.min_speed) {
            return Err(ctx.error(format!(
                "max_speed ({}) must be a finite number greater than min_speed ({})",
                l.max_speed, l.min_speed
            )));
        }
        Ok(l)
    }

    /// Nav2's `getScaledRate`.
    fn scaled_rate(&self, speed: f64) -> f64 {
        let r = (speed - self.min_speed) / (self.max_speed - self.min_speed) * (self.max_rate - self.min_rate)
            + self.min_rate;
        r.min(self.max_rate).max(self.min_rate)
    }
}

/// The node.
#[derive(Debug)]
pub struct SpeedController {
    state: NavState,
    limits: Option<Limits>,
    start: Duration,
    period_s: f64,
    first_tick: bool,
    goal: Option<PosePort>,
    goals: Option<GoalsPort>,
}

impl SpeedController {
    fn restart(&mut self, ctx: &TickContext<'_>, max_rate: f64) {
        self.period_s = 1.0 / max_rate;
        self.start = ctx.now();
        self.first_tick = true;
    }
}

impl TreeNode for SpeedController {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let goal = ctx.try_input::<PosePort>("goal")?;
        let goals = ctx.try_input::<GoalsPort>("goals")?;
        if !ctx.status().is_active() {
            let limits = Limits::read(ctx)?;
            self.limits = Some(limits);
            self.goal = goal.clone();
            self.goals = goals.clone();
            self.restart(ctx, limits.max_rate);
        }
        let Some(limits) = self.limits else {
            return Err(ctx.error("ticked RUNNING before its first activation"));
        };
        if goal != self.goal || goals != self.goals {
            self.goal = goal;
            self.goals = goals;
            self.restart(ctx, limits.max_rate);
        }
        ctx.set_running();
        let elapsed_s = ctx.now().saturating_sub(self.start).as_secs_f64();
        if self.first_tick || ctx.child_status(0) == NodeStatus::Running || elapsed_s >= self.period_s {
            self.first_tick = false;
            if elapsed_s >= self.period_s {
                self.period_s = 1.0 / limits.scaled_rate(self.state.smoothed_speed_m_s());
                self.start = ctx.now();
            }
            return ctx.tick_child(0);
        }
        Ok(ctx.status())
    }
}

/// Registers `SpeedController`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    f.register_node(ID, NodeKind::Decorator, PORTS, move |_| {
        Ok(Box::new(SpeedController {
            state: state.clone(),
            limits: None,
            start: Duration::ZERO,
            period_s: 1.0,
            first_tick: false,
            goal: None,
            goals: None,
        }))
    });
}
