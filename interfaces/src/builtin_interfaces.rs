//! builtin_interfaces: Time and Duration (seconds + nanoseconds in [0, 1e9)).

ros_msg! {
    /// builtin_interfaces/Time. `nanosec` is in [0, 1e9); negative times have negative `sec`.
    #[derive(Default, Copy, Eq, PartialOrd, Ord, Hash)]
    pub struct Time("builtin_interfaces", "Time") {
        /// Seconds.
        pub sec: i32,
        /// Nanoseconds within the second.
        pub nanosec: u32,
    }
}

ros_msg! {
    /// builtin_interfaces/Duration.
    #[derive(Default, Copy, Eq, PartialOrd, Ord, Hash)]
    pub struct Duration("builtin_interfaces", "Duration") {
        /// Seconds.
        pub sec: i32,
        /// Nanoseconds within the second, in [0, 1e9).
        pub nanosec: u32,
    }
}

fn split_nanos(nanos: i64) -> (i32, u32) {
    let sec = nanos.div_euclid(1_000_000_000);
    let ns = nanos.rem_euclid(1_000_000_000);
    (sec.clamp(i32::MIN as i64, i32::MAX as i64) as i32, ns as u32)
}

impl Time {
    /// From nanoseconds since the epoch (clamped to the i32 seconds range).
    pub fn from_nanos(nanos: i64) -> Self {
        let (sec, nanosec) = split_nanos(nanos);
        Time { sec, nanosec }
    }
    /// From seconds (non-finite input gives zero).
    pub fn from_secs_f64(secs: f64) -> Self {
        if !secs.is_finite() {
            return Time::default();
        }
        Self::from_nanos((secs * 1e9).round() as i64)
    }
    /// Nanoseconds since the epoch.
    pub fn to_nanos(&self) -> i64 {
        self.sec as i64 * 1_000_000_000 + self.nanosec as i64
    }
    /// Seconds since the epoch.
    pub fn to_secs_f64(&self) -> f64 {
        self.sec as f64 + self.nanosec as f64 * 1e-9
    }
    /// The system clock now.
    pub fn now_system() -> Self {
        let d = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap_or_default();
        Time {
            sec: d.as_secs().min(i32::MAX as u64) as i32,
            nanosec: d.subsec_nanos(),
        }
    }
}

impl Duration {
    /// From nanoseconds.
    pub fn from_nanos(nanos: i64) -> Self {
        let (sec, nanosec) = split_nanos(nanos);
        Duration { sec, nanosec }
    }
    /// From seconds (non-finite input gives zero).
    pub fn from_secs_f64(secs: f64) -> Self {
        if !secs.is_finite() {
            return Duration::default();
        }
        Self::from_nanos((secs * 1e9).round() as i64)
    }
    /// Seconds.
    pub fn to_secs_f64(&self) -> f64 {
        self.sec as f64 + self.nanosec as f64 * 1e-9
    }
}

impl From<std::time::Duration> for Duration {
    fn from(d: std::time::Duration) -> Self {
        Duration {
            sec: d.as_secs().min(i32::MAX as u64) as i32,
            nanosec: d.subsec_nanos(),
        }
    }
}

impl From<ros2_client::builtin_interfaces::Time> for Time {
    fn from(t: ros2_client::builtin_interfaces::Time) -> Self {
        Time::from_nanos(t.to_nanos())
    }
}

impl From<Time> for ros2_client::builtin_interfaces::Time {
    fn from(t: Time) -> Self {
        ros2_client::builtin_interfaces::Time::from_nanos(t.to_nanos())
    }
}
