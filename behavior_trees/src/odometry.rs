//! The odometry velocity history tree nodes read: the mean twist over the last `filter_duration`
//! seconds (Nav2's `OdomSmoother`, read by `SpeedController`) and the forward acceleration between
//! the two latest samples (what Nav2's `IsStuck` compares with its brake limit).

use std::collections::VecDeque;

/// One odometry velocity sample (body frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VelocitySample {
    /// Stamp of the odometry message (s).
    pub stamp_s: f64,
    /// Forward velocity (m/s).
    pub vx_m_s: f64,
    /// Lateral velocity (m/s).
    pub vy_m_s: f64,
    /// Yaw rate (rad/s).
    pub wz_rad_s: f64,
}

/// Velocity history: samples within `filter_duration_s` of the newest one, plus the forward
/// acceleration of the latest pair.
#[derive(Debug, Clone, Default)]
pub struct OdomHistory {
    window: VecDeque<VelocitySample>,
    /// The newest sample (for the acceleration), whatever the window.
    previous: Option<VelocitySample>,
    received: u64,
    accel_x_m_s2: Option<f64>,
}

impl OdomHistory {
    /// Adds a sample; drops samples older than `filter_duration_s` before the new one (Nav2's
    /// OdomSmoother). Non-finite samples are ignored (the navigator rejects them first).
    pub fn push(&mut self, s: VelocitySample, filter_duration_s: f64) {
        if ![s.stamp_s, s.vx_m_s, s.vy_m_s, s.wz_rad_s]
            .iter()
            .all(|v| v.is_finite())
        {
            return;
        }
        while self
            .window
            .front()
            .is_some_and(|f| s.stamp_s - f.stamp_s > filter_duration_s)
        {
            self.window.pop_front();
        }
        self.received += 1;
        // Nav2's IsStuck updates its acceleration from the third message on.
        if self.received > 2 {
            if let Some(p) = self.previous {
                let dt = s.stamp_s - p.stamp_s;
                if dt > 0.0 {
                    self.accel_x_m_s2 = Some((s.vx_m_s - p.vx_m_s) / dt);
                }
            }
        }
        self.previous = Some(s);
        self.window.push_back(s);
    }

    /// Mean `(vx, vy, wz)` over the window; `None` before the first sample.
    pub fn smoothed_twist(&self) -> Option<(f64, f64, f64)> {
        let n = self.window.len();
        if n == 0 {
            return None;
        }
        let (sx, sy, sw) = self.window.iter().fold((0.0, 0.0, 0.0), |(x, y, w), s| {
            (x + s.vx_m_s, y + s.vy_m_s, w + s.wz_rad_s)
        });
        let k = n as f64;
        Some((sx / k, sy / k, sw / k))
    }

    /// Forward acceleration between the two latest samples (m/s^2), once three have arrived.
    pub fn accel_x_m_s2(&self) -> Option<f64> {
        self.accel_x_m_s2
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(t: f64, vx: f64) -> VelocitySample {
        VelocitySample {
            stamp_s: t,
            vx_m_s: vx,
            vy_m_s: 0.0,
            wz_rad_s: 0.0,
        }
    }

    #[test]
    fn the_mean_covers_the_filter_window_only() {
        let mut h = OdomHistory::default();
        assert_eq!(h.smoothed_twist(), None);
        for (t, v) in [(0.0, 10.0), (0.1, 1.0), (0.2, 1.0), (0.35, 1.0)] {
            h.push(s(t, v), 0.3);
        }
        // The sample at 0.0 is more than 0.3 s before 0.35: dropped.
        assert_eq!(h.smoothed_twist(), Some((1.0, 0.0, 0.0)));
    }

    #[test]
    fn acceleration_from_the_third_sample_on() {
        let mut h = OdomHistory::default();
        h.push(s(0.0, 1.0), 0.3);
        h.push(s(0.1, 0.0), 0.3);
        assert_eq!(h.accel_x_m_s2(), None, "Nav2 waits for a third message");
        h.push(s(0.2, -2.0), 0.3);
        let a = h.accel_x_m_s2().unwrap();
        assert!((a + 20.0).abs() < 1e-9, "{a}");
        h.push(s(f64::NAN, 0.0), 0.3);
        assert!((h.accel_x_m_s2().unwrap() + 20.0).abs() < 1e-9, "NaN ignored");
    }
}
