//! Time stamps of the buffer: integer nanoseconds (exact ordering, as tf2's `TimePoint`), where
//! zero means "the latest available" in a lookup.

use crate::error::InvalidArgument;
use std::fmt;

/// A point in time (ROS time: wall or simulated), in nanoseconds since the clock's epoch.
///
/// [`Time::LATEST`] (zero) has tf2's meaning in a lookup: the latest time at which the whole
/// chain is available. A stored sample may carry stamp zero (a simulation clock starting at 0);
/// looking up at zero then still means "latest".
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Time(i64);

const NS_PER_S: i64 = 1_000_000_000;

impl Time {
    /// Zero: "the latest available" in a lookup (tf2's `TimePointZero`).
    pub const LATEST: Time = Time(0);

    /// From nanoseconds.
    pub const fn from_nanos(ns: i64) -> Time {
        Time(ns)
    }

    /// From a ROS `builtin_interfaces/Time` (`sec`, `nanosec`); a `nanosec` of a second or more
    /// is carried into the seconds, as rclcpp does.
    pub const fn from_ros(sec: i32, nanosec: u32) -> Time {
        Time(sec as i64 * NS_PER_S + nanosec as i64)
    }

    /// From seconds; NaN, infinite or beyond ±292 years is an invalid argument.
    pub fn from_secs_f64(s: f64) -> Result<Time, InvalidArgument> {
        let ns = s * 1e9;
        if !ns.is_finite() || ns.abs() >= i64::MAX as f64 {
            return Err(InvalidArgument::BadTime { seconds: s });
        }
        Ok(Time(ns.round() as i64))
    }

    /// Nanoseconds.
    pub const fn as_nanos(self) -> i64 {
        self.0
    }

    /// Seconds.
    pub fn as_secs_f64(self) -> f64 {
        self.0 as f64 * 1e-9
    }

    /// As a ROS `builtin_interfaces/Time` (`sec`, `nanosec` in `0..1e9`); seconds beyond `i32`
    /// saturate.
    pub fn to_ros(self) -> (i32, u32) {
        let sec = self.0.div_euclid(NS_PER_S);
        let nanosec = self.0.rem_euclid(NS_PER_S) as u32;
        (sec.clamp(i32::MIN as i64, i32::MAX as i64) as i32, nanosec)
    }

    /// True for [`Time::LATEST`].
    pub const fn is_latest(self) -> bool {
        self.0 == 0
    }

    /// `self - other` in nanoseconds (saturating).
    pub(crate) const fn nanos_since(self, other: Time) -> i64 {
        self.0.saturating_sub(other.0)
    }

    /// `self + ns` (saturating).
    pub(crate) const fn plus_nanos(self, ns: i64) -> Time {
        Time(self.0.saturating_add(ns))
    }
}

impl fmt::Display for Time {
    /// Seconds with nine decimals, as tf2 prints times.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let sign = if self.0 < 0 { "-" } else { "" };
        let ns = self.0.unsigned_abs();
        let per_s = NS_PER_S as u64;
        write!(f, "{sign}{}.{:09}", ns / per_s, ns % per_s)
    }
}

/// A duration in seconds (a setting or option) as nanoseconds, for settings already validated
/// as finite and non-negative.
pub(crate) fn secs_to_nanos(s: f64) -> i64 {
    (s * 1e9).round().clamp(0.0, i64::MAX as f64) as i64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ros_and_seconds_round_trip() {
        let t = Time::from_ros(12, 345_000_000);
        assert_eq!(t.as_nanos(), 12_345_000_000);
        assert_eq!(t.to_ros(), (12, 345_000_000));
        assert_eq!(Time::from_secs_f64(12.345).unwrap(), t);
        assert!((t.as_secs_f64() - 12.345).abs() < 1e-12);
        assert_eq!(t.to_string(), "12.345000000");
        assert_eq!(Time::from_nanos(-1).to_ros(), (-1, 999_999_999));
        assert_eq!(Time::from_nanos(-1).to_string(), "-0.000000001");
        assert!(Time::LATEST.is_latest() && !t.is_latest());
    }

    #[test]
    fn non_finite_seconds_are_refused() {
        for s in [f64::NAN, f64::INFINITY, -f64::INFINITY, 1e300] {
            assert!(
                matches!(Time::from_secs_f64(s), Err(InvalidArgument::BadTime { .. })),
                "{s}"
            );
        }
    }
}
