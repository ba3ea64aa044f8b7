//! Helpers for leaf nodes: closures as synchronous actions/conditions, BT.CPP's
//! `StatefulActionNode` (on_start / on_running / on_halted) and future-based async actions that are
//! polled once per tick with a no-op waker (no runtime needed; the future may come from tokio).

use std::future::Future;
use std::pin::Pin;
use std::task::{Context, Poll, Waker};

use crate::error::TickError;
use crate::status::NodeStatus;
use crate::tree::{TickContext, TreeNode};

/// A closure as a node (BT.CPP's `SimpleActionNode` / `SimpleConditionNode`).
pub struct FnNode<F>(pub F);

impl<F> TreeNode for FnNode<F>
where
    F: FnMut(&mut TickContext<'_>) -> Result<NodeStatus, TickError> + Send,
{
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        (self.0)(ctx)
    }
}

/// BT.CPP's `StatefulActionNode`: an action that starts, is polled while RUNNING and can be
/// halted. None of the three may block.
pub trait StatefulAction: Send {
    /// First tick (node IDLE). Return RUNNING to be polled through `on_running`.
    fn on_start(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError>;
    /// Following ticks while RUNNING.
    fn on_running(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError>;
    /// Halted by the parent while RUNNING.
    fn on_halted(&mut self, ctx: &mut TickContext<'_>);
}

/// Adapts a [`StatefulAction`] to [`TreeNode`].
pub struct Stateful<A>(pub A);

impl<A: StatefulAction> TreeNode for Stateful<A> {
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        match ctx.status() {
            NodeStatus::Idle => self.0.on_start(ctx),
            NodeStatus::Running => self.0.on_running(ctx),
            other => Ok(other),
        }
    }
    fn halt(&mut self, ctx: &mut TickContext<'_>) {
        if ctx.status() == NodeStatus::Running {
            self.0.on_halted(ctx);
        }
    }
}

/// A boxed future.
pub type BoxFuture<T> = Pin<Box<dyn Future<Output = T> + Send>>;

/// What [`AsyncAction::start`] decided.
pub enum Started<T> {
    /// Poll this future on this and the following ticks.
    Future(BoxFuture<T>),
    /// Finish right away with this status.
    Done(NodeStatus),
}

/// An action whose work is a future (a ROS action goal, a tokio task's `JoinHandle` mapped to the
/// result...). The engine polls it once per tick with a no-op waker; the tick never blocks.
pub trait AsyncAction: Send {
    /// What the future yields.
    type Output: Send + 'static;
    /// Reads inputs and starts the work.
    fn start(&mut self, ctx: &mut TickContext<'_>) -> Result<Started<Self::Output>, TickError>;
    /// The future finished: write outputs and choose the status (not RUNNING... RUNNING keeps it
    /// RUNNING without a future, so it is treated as FAILURE-free polling end: prefer SUCCESS/FAILURE).
    fn finish(&mut self, ctx: &mut TickContext<'_>, output: Self::Output) -> Result<NodeStatus, TickError>;
    /// Halted while the future was pending (the future is dropped right after, which cancels it).
    fn on_halted(&mut self) {}
}

/// Adapts an [`AsyncAction`] to a [`StatefulAction`].
pub struct FutureAction<A: AsyncAction> {
    /// The action.
    pub action: A,
    future: Option<BoxFuture<A::Output>>,
}

impl<A: AsyncAction> FutureAction<A> {
    /// Wraps `action`.
    pub fn new(action: A) -> Self {
        FutureAction { action, future: None }
    }

    fn poll(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        let Some(fut) = self.future.as_mut() else {
            return Err(ctx.error("async action has no future to poll"));
        };
        let mut cx = Context::from_waker(Waker::noop());
        match fut.as_mut().poll(&mut cx) {
            Poll::Pending => Ok(NodeStatus::Running),
            Poll::Ready(out) => {
                self.future = None;
                self.action.finish(ctx, out)
            }
        }
    }
}

impl<A: AsyncAction> StatefulAction for FutureAction<A> {
    fn on_start(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        match self.action.start(ctx)? {
            Started::Done(s) => Ok(s),
            Started::Future(f) => {
                self.future = Some(f);
                self.poll(ctx)
            }
        }
    }
    fn on_running(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError> {
        self.poll(ctx)
    }
    fn on_halted(&mut self, _ctx: &mut TickContext<'_>) {
        self.action.on_halted();
        self.future = None;
    }
}
