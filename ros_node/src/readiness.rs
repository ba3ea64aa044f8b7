//! Awaiting several rustdds readers at once without borrowing them: a mio poll over their
//! notification sources, itself awaited on tokio. ros2-client's action server hands out its
//! three request readers only one at a time (`&mut`), so its async streams cannot be awaited
//! together; registered here once, they can, and the owner then takes their samples without
//! blocking.

use rustdds::mio1::{event::Source, Events, Interest, Poll, Token};
use std::time::Duration;
use tokio::io::unix::AsyncFd;

/// A set of registered readers to wait on.
pub(crate) struct Readiness {
    fd: AsyncFd<Poll>,
    events: Events,
}

impl Readiness {
    /// An empty set (needs a tokio runtime with I/O enabled).
    pub(crate) fn new() -> std::io::Result<Self> {
        let poll = Poll::new()?;
        // SAFETY: the poll's epoll fd is valid and open, the AsyncFd owns the poll (nothing else
        // can close or swap it), and `as_raw_fd` of a mio Poll always returns that same fd.
        let fd = unsafe { AsyncFd::register_with_interest(poll, tokio::io::Interest::READABLE) }
            .map_err(|e| e.into_parts().1)?;
        Ok(Readiness {
            fd,
            events: Events::with_capacity(16),
        })
    }

    /// Adds a reader (a ros2-client `Server` or `Subscription`).
    pub(crate) fn register<S: Source + ?Sized>(&self, source: &mut S, token: usize) -> std::io::Result<()> {
        self.fd
            .get_ref()
            .registry()
            .register(source, Token(token), Interest::READABLE)
    }

    /// Returns when a registered reader may have new samples; the caller then takes every
    /// sample of every reader until none is left (samples that arrive meanwhile wake the next call).
    pub(crate) async fn wait(&mut self) -> std::io::Result<()> {
        let mut guard = self.fd.readable_mut().await?;
        guard.clear_ready();
        guard.get_inner_mut().poll(&mut self.events, Some(Duration::ZERO))?;
        Ok(())
    }
}
