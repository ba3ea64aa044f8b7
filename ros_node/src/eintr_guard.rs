//! Keeps rustdds's background threads alive across a pause (SIGSTOP/SIGCONT) or a signal
//! delivery: a process-wide `epoll_wait` that reports "no events" instead of `EINTR`.
//!
//! # Why
//! rustdds 0.15.1 ends its participant event loop (`dp_event_loop poll failed: Interrupted
//! system call`) and its discovery thread (`Failed in waiting of poll in discovery`) on *any*
//! error of `mio::Poll::poll`, including `EINTR`. On Linux `epoll_wait` fails with `EINTR`
//! after the process was stopped and continued, even without signal handlers (signal(7),
//! "Interruption of system calls ... by a stop signal"), and after any caught signal, whatever
//! `SA_RESTART` says (epoll_wait is never restarted). No rustdds/ros2-client release retries.
//!
//! # How
//! mio (which both rustdds and tokio use) calls the C symbol `epoll_wait`. This module defines
//! that symbol in our binary, so the static linker binds every call in the executable to it (a
//! definition in the executable takes precedence over libc's). It calls `epoll_pwait` with no
//! signal mask — the same system call — and turns `EINTR` into `0` ready events, which every
//! caller already handles as a spurious wake-up/timeout (rustdds re-runs its timers and polls
//! again; tokio re-polls its timers and drivers). All other results pass through unchanged.
//!
//! Call [`ensure_linked`] once from `main` (e.g. in `NodeRuntime::new`): it forces the linker to
//! keep this object file, and [`is_active`] says whether this definition is the one in use.
//!
//! Linux only; on other targets the module is empty and [`is_active`] is `false`.

#[cfg(target_os = "linux")]
mod imp {
    use std::os::raw::c_int;
    use std::sync::atomic::{AtomicU64, Ordering};

    /// EINTRs turned into empty wake-ups.
    static SWALLOWED_EINTR: AtomicU64 = AtomicU64::new(0);
    /// Calls with `epfd == -1` (only [`is_active`] makes them).
    static PROBE_CALLS: AtomicU64 = AtomicU64::new(0);

    /// `epoll_wait(2)`, except that `EINTR` is reported as a wake-up with no events.
    ///
    /// # Safety
    /// Same contract as libc's `epoll_wait`: `events` points to `maxevents` writable entries.
    #[no_mangle]
    pub unsafe extern "C" fn epoll_wait(
        epfd: c_int,
        events: *mut libc::epoll_event,
        maxevents: c_int,
        timeout: c_int,
    ) -> c_int {
        if epfd == -1 {
            PROBE_CALLS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: forwarded unchanged; a null sigmask makes epoll_pwait behave as epoll_wait.
        let n = unsafe { libc::epoll_pwait(epfd, events, maxevents, timeout, std::ptr::null()) };
        // SAFETY: errno is thread-local and valid to read right after the call.
        if n < 0 && unsafe { *libc::__errno_location() } == libc::EINTR {
            SWALLOWED_EINTR.fetch_add(1, Ordering::Relaxed);
            return 0;
        }
        n
    }

    /// Keeps this object in the link (our own code never calls the symbol by name).
    pub fn ensure_linked() {
        let f: unsafe extern "C" fn(c_int, *mut libc::epoll_event, c_int, c_int) -> c_int = epoll_wait;
        std::hint::black_box(f);
    }

    /// How many `EINTR`s were turned into empty wake-ups since start (for logs and tests).
    pub fn swallowed_eintr() -> u64 {
        SWALLOWED_EINTR.load(Ordering::Relaxed)
    }

    /// True when calls to `epoll_wait` in this process reach the definition above: calls it
    /// through the ordinary libc binding (as mio does) with an invalid fd and zero timeout, and
    /// checks that our counter moved. Costs one failing system call.
    pub fn is_active() -> bool {
        ensure_linked();
        let before = PROBE_CALLS.load(Ordering::Relaxed);
        let mut ev = libc::epoll_event { events: 0, u64: 0 };
        // SAFETY: an invalid fd only yields EBADF; `ev` is one valid entry.
        let _ = unsafe { libc::epoll_wait(-1, &mut ev, 1, 0) };
        PROBE_CALLS.load(Ordering::Relaxed) > before
    }
}

#[cfg(target_os = "linux")]
pub use imp::{ensure_linked, is_active, swallowed_eintr};

/// No-op off Linux.
#[cfg(not(target_os = "linux"))]
pub fn ensure_linked() {}
/// Always `false` off Linux.
#[cfg(not(target_os = "linux"))]
pub fn is_active() -> bool {
    false
}
/// Always 0 off Linux.
#[cfg(not(target_os = "linux"))]
pub fn swallowed_eintr() -> u64 {
    0
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;
    use std::os::raw::c_int;
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::time::{Duration, Instant};

    extern "C" fn on_usr1(_: c_int) {}

    #[test]
    fn the_guard_is_the_epoll_wait_in_use() {
        assert!(is_active());
    }

    /// A caught signal makes a plain epoll_wait fail with EINTR (as a stop/continue does);
    /// through the guard the waiting thread sees an empty wake-up instead.
    #[test]
    fn an_interrupted_wait_returns_no_events_instead_of_eintr() {
        // SAFETY: installs a no-op handler without SA_RESTART (epoll_wait is never restarted anyway).
        unsafe {
            let mut sa: libc::sigaction = std::mem::zeroed();
            sa.sa_sigaction = on_usr1 as extern "C" fn(c_int) as usize;
            libc::sigemptyset(&mut sa.sa_mask);
            assert_eq!(libc::sigaction(libc::SIGUSR1, &sa, std::ptr::null_mut()), 0);
        }
        let waiting = std::sync::Arc::new(AtomicBool::new(false));
        let w = waiting.clone();
        let before = swallowed_eintr();
        let waiter = std::thread::spawn(move || {
            // SAFETY: a fresh epoll fd with no registrations; one valid event slot.
            let epfd = unsafe { libc::epoll_create1(0) };
            assert!(epfd >= 0);
            let mut ev = libc::epoll_event { events: 0, u64: 0 };
            w.store(true, Ordering::SeqCst);
            let t0 = Instant::now();
            // SAFETY: as above; 5 s timeout, the signal arrives long before.
            let n = unsafe { libc::epoll_wait(epfd, &mut ev, 1, 5000) };
            let errno = std::io::Error::last_os_error();
            // SAFETY: closing our own fd.
            unsafe { libc::close(epfd) };
            (n, errno, t0.elapsed())
        });
        while !waiting.load(Ordering::SeqCst) {
            std::thread::yield_now();
        }
        std::thread::sleep(Duration::from_millis(100));
        use std::os::unix::thread::JoinHandleExt;
        // SAFETY: the thread is alive (it waits for up to 5 s).
        assert_eq!(unsafe { libc::pthread_kill(waiter.as_pthread_t(), libc::SIGUSR1) }, 0);
        let (n, errno, waited) = waiter.join().expect("join");
        assert_eq!(n, 0, "epoll_wait returned {n} ({errno}) instead of an empty wake-up");
        assert!(waited < Duration::from_secs(4), "the wait was not interrupted at all");
        assert!(swallowed_eintr() > before);
    }
}
