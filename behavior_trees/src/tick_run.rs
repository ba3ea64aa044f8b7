//! [`TickRun`]: whether a node ticked now was also ticked on the previous tree tick. Nav2's
//! conditions (`GoalUpdated`, `TimeExpired`, `DistanceTraveled`) restart when their status is
//! IDLE, but BT.CPP 4's decorators and reactive controls reset a completed child to IDLE on every
//! tick, so there they would restart on every tick and never fire. With [`TickRun`] a run is a
//! stretch of consecutive tree ticks that tick the node: a node skipped for a tree tick (branch
//! left, new navigation) starts a new run, a node ticked on every tree tick keeps its run.

use bt_runtime::TickContext;

/// Remembers the tree tick a node was last ticked on.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct TickRun {
    last_tree_tick: u64,
}

impl TickRun {
    /// Call once per node tick: true when this tick continues the run (the node was also ticked
    /// on the previous tree tick, or earlier on this one), false when a new run starts.
    pub fn continues(&mut self, ctx: &TickContext<'_>) -> bool {
        let now = ctx.tree_tick();
        let continuing = self.last_tree_tick != 0 && now.saturating_sub(self.last_tree_tick) <= 1;
        self.last_tree_tick = now;
        continuing
    }
}
