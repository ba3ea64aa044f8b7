//! Graph waits that do not hang: ros2-client's `wait_for_*` re-check a match only when a graph
//! event arrives, and it drops graph events when their 8-slot queue is full (as happens while
//! many participants start at once), so one long wait can hang although the peer is matched.
//! [`wait_in_slices`] restarts such a wait every [`WAIT_SLICE`] (a fresh wait checks the current
//! state first) until its timeout; [`crate::NodeRuntime`]'s waits all use it.

use crate::runtime::RuntimeError;
use std::future::Future;
use std::time::Duration;

/// How long one ros2-client graph wait runs before it is started afresh.
pub const WAIT_SLICE: Duration = Duration::from_millis(200);

/// Runs the wait `start()` makes in slices of [`WAIT_SLICE`], at most `timeout` in all; `what`
/// names what is waited for in the error.
pub async fn wait_in_slices<F: Future<Output = ()>>(
    what: &str,
    timeout: Duration,
    mut start: impl FnMut() -> F,
) -> Result<(), RuntimeError> {
    let deadline = tokio::time::Instant::now() + timeout;
    loop {
        let now = tokio::time::Instant::now();
        if now >= deadline {
            return Err(RuntimeError::Timeout {
                what: what.to_string(),
                after: timeout,
            });
        }
        let slice = WAIT_SLICE.min(deadline - now);
        if tokio::time::timeout(slice, start()).await.is_ok() {
            return Ok(());
        }
    }
}
