//! Our own ROS clock: system time, or simulated time following `/clock` (rosgraph_msgs/Clock)
//! when `use_sim_time` is true; sleeps and fixed-rate loops that follow whichever is in use.

use interfaces::builtin_interfaces::Time;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;
use tokio::sync::watch;

struct Inner {
    use_sim: AtomicBool,
    /// Latest simulated time (ns); `None` until the first `/clock` message.
    sim_ns: watch::Sender<Option<i64>>,
}

/// The node's clock; cheap to clone, shared with the `/clock` subscriber.
#[derive(Clone)]
pub struct RosClock {
    inner: Arc<Inner>,
}

impl std::fmt::Debug for RosClock {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RosClock")
            .field("use_sim_time", &self.is_sim())
            .field("sim_ns", &self.sim_nanos())
            .finish()
    }
}

impl Default for RosClock {
    fn default() -> Self {
        Self::new(false)
    }
}

impl RosClock {
    /// A clock; `use_sim_time` chooses simulated time.
    pub fn new(use_sim_time: bool) -> Self {
        let (sim_ns, _) = watch::channel(None);
        RosClock {
            inner: Arc::new(Inner {
                use_sim: AtomicBool::new(use_sim_time),
                sim_ns,
            }),
        }
    }

    /// Whether simulated time is in use.
    pub fn is_sim(&self) -> bool {
        self.inner.use_sim.load(Ordering::SeqCst)
    }

    /// Switches between system and simulated time (the `use_sim_time` parameter does this).
    pub fn set_use_sim_time(&self, on: bool) {
        self.inner.use_sim.store(on, Ordering::SeqCst);
        self.inner.sim_ns.send_modify(|_| {}); // wake sleepers so they re-check
    }

    /// Latest simulated time in ns, if any `/clock` arrived.
    pub fn sim_nanos(&self) -> Option<i64> {
        *self.inner.sim_ns.borrow()
    }

    /// Feeds a simulated time (the `/clock` subscriber calls this; tests may too).
    /// Time never goes backwards except by a jump of more than 1 s back (a simulator reset).
    pub fn set_sim_time(&self, t: Time) {
        let ns = t.to_nanos();
        self.inner.sim_ns.send_modify(|cur| {
            *cur = Some(match *cur {
                Some(old) if ns < old && old - ns < 1_000_000_000 => old,
                _ => ns,
            })
        });
    }

    /// Now, in ns since the epoch (simulated: 0 until the first `/clock`).
    pub fn now_nanos(&self) -> i64 {
        if self.is_sim() {
            self.sim_nanos().unwrap_or(0)
        } else {
            Time::now_system().to_nanos()
        }
    }

    /// Now, for message stamps.
    pub fn now(&self) -> Time {
        Time::from_nanos(self.now_nanos())
    }

    /// Now in seconds.
    pub fn now_s(&self) -> f64 {
        self.now_nanos() as f64 * 1e-9
    }

    /// Sleeps until the clock reads at least `deadline_ns` (simulated time: until `/clock` gets there).
    pub async fn sleep_until_nanos(&self, deadline_ns: i64) {
        let mut rx = self.inner.sim_ns.subscribe();
        loop {
            if !self.is_sim() {
                let left = deadline_ns - Time::now_system().to_nanos();
                if left <= 0 {
                    return;
                }
                // Wake early if the clock source changes.
                tokio::select! {
                    _ = tokio::time::sleep(Duration::from_nanos(left as u64)) => return,
                    r = rx.changed() => if r.is_err() { return },
                }
            } else {
                if self.sim_nanos().is_some_and(|n| n >= deadline_ns) {
                    return;
                }
                if rx.changed().await.is_err() {
                    return;
                }
            }
        }
    }

    /// Sleeps for `d` of this clock's time.
    pub async fn sleep(&self, d: Duration) {
        let deadline = self
            .now_nanos()
            .saturating_add(d.as_nanos().min(i64::MAX as u128) as i64);
        self.sleep_until_nanos(deadline).await
    }

    /// A fixed-rate ticker on this clock.
    pub fn rate(&self, period: Duration) -> Rate {
        Rate {
            clock: self.clone(),
            period_ns: period.as_nanos().clamp(1, i64::MAX as u128) as i64,
            next_ns: None,
        }
    }
}

/// Fixed-period loop timing on a [`RosClock`]; a tick late by more than one period re-phases
/// instead of bursting to catch up.
#[derive(Debug)]
pub struct Rate {
    clock: RosClock,
    period_ns: i64,
    next_ns: Option<i64>,
}

impl Rate {
    /// Waits for the next tick (the first tick is immediate).
    pub async fn tick(&mut self) {
        let now = self.clock.now_nanos();
        let next = match self.next_ns {
            None => now,
            Some(n) if now - n > self.period_ns || n - now > 2 * self.period_ns => now, // late, or clock jumped back
            Some(n) => n,
        };
        self.clock.sleep_until_nanos(next).await;
        self.next_ns = Some(next + self.period_ns);
    }

    /// The period.
    pub fn period(&self) -> Duration {
        Duration::from_nanos(self.period_ns as u64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn sim_time_follows_clock_messages() {
        let c = RosClock::new(true);
        assert_eq!(c.now_nanos(), 0);
        c.set_sim_time(Time { sec: 10, nanosec: 0 });
        assert_eq!(c.now().sec, 10);
        let c2 = c.clone();
        let sleeper = tokio::spawn(async move { c2.sleep(Duration::from_millis(500)).await });
        tokio::task::yield_now().await;
        c.set_sim_time(Time {
            sec: 10,
            nanosec: 200_000_000,
        });
        tokio::task::yield_now().await;
        assert!(
            !sleeper.is_finished(),
            "must not wake before sim time reaches the deadline"
        );
        c.set_sim_time(Time {
            sec: 10,
            nanosec: 600_000_000,
        });
        tokio::time::timeout(Duration::from_secs(5), sleeper)
            .await
            .unwrap()
            .unwrap();
        // small backwards steps are ignored, a reset (> 1 s back) is followed
        c.set_sim_time(Time {
            sec: 10,
            nanosec: 500_000_000,
        });
        assert_eq!(c.now_nanos(), 10_600_000_000);
        c.set_sim_time(Time { sec: 1, nanosec: 0 });
        assert_eq!(c.now().sec, 1);
        c.set_use_sim_time(false);
        assert!(c.now().sec > 1_600_000_000);
    }

    #[tokio::test]
    async fn rate_ticks_on_sim_time_periods() {
        let c = RosClock::new(true);
        c.set_sim_time(Time { sec: 5, nanosec: 0 });
        let mut r = c.rate(Duration::from_millis(100));
        r.tick().await; // first tick at once
        let c2 = c.clone();
        let ticker = tokio::spawn(async move {
            r.tick().await;
            c2.now_nanos()
        });
        tokio::task::yield_now().await;
        c.set_sim_time(Time {
            sec: 5,
            nanosec: 50_000_000,
        });
        tokio::task::yield_now().await;
        assert!(!ticker.is_finished(), "ticked before one period of sim time");
        c.set_sim_time(Time {
            sec: 5,
            nanosec: 100_000_000,
        });
        let at = tokio::time::timeout(Duration::from_secs(5), ticker)
            .await
            .unwrap()
            .unwrap();
        assert_eq!(at, 5_100_000_000);
    }
}
