//! What a run of the stack looked like from outside, as plain data (no DDS): odometry, wheel
//! commands, velocity commands, ReachPose feedback (solve times) and scan/obstacle arrivals,
//! each stamped with simulated time (s) and, where latency matters, wall time.

use std::time::Instant;

/// One odometry message.
#[derive(Debug, Clone, Copy)]
pub struct OdomSample {
    /// Stamp (s of sim time).
    pub t_s: f64,
    /// [x m, y m, yaw rad] in `odom`.
    pub pose: [f64; 3],
    /// Body twist [vx m/s, vy m/s, wz rad/s].
    pub twist: [f64; 3],
}

/// One wheel command the simulator received (rad/s, FL FR RL RR).
#[derive(Debug, Clone, Copy)]
pub struct WheelSample {
    /// Stamp (s of sim time).
    pub t_s: f64,
    /// Wheel speeds (rad/s).
    pub speeds_rad_s: [f64; 4],
}

/// One cmd_vel message.
#[derive(Debug, Clone, Copy)]
pub struct CmdSample {
    /// Arrival, sim time (s).
    pub t_s: f64,
    /// Arrival, wall clock.
    pub wall: Instant,
    /// [vx m/s, vy m/s, wz rad/s].
    pub twist: [f64; 3],
}

/// One NMPC control step as ReachPose feedback reports it.
#[derive(Debug, Clone, Copy)]
pub struct ControlSample {
    /// Stamp of the pose the step started from (s of sim time).
    pub t_s: f64,
    /// The pose the NMPC used.
    pub pose: [f64; 3],
    /// Wall time of the solve (s).
    pub solve_time_s: f64,
    /// SQP iterations.
    pub iterations: u32,
    /// Distance left (m).
    pub distance_remaining_m: f64,
}

/// Everything recorded; grows while the recorder runs.
#[derive(Debug, Default, Clone)]
pub struct RunLog {
    /// Odometry.
    pub odom: Vec<OdomSample>,
    /// Wheel commands.
    pub wheels: Vec<WheelSample>,
    /// Velocity commands.
    pub cmd_vel: Vec<CmdSample>,
    /// NMPC control steps (ReachPose feedback).
    pub control: Vec<ControlSample>,
    /// Wall arrival times of `scan_front` messages.
    pub scans: Vec<Instant>,
    /// Wall arrival times of `obstacles` messages.
    pub obstacles: Vec<Instant>,
    /// Paths the NMPC published on `plan` (one per successful ComputePathToPose): arrival sim
    /// time (s) and pose count.
    pub plans: Vec<(f64, usize)>,
}

impl RunLog {
    /// The last odometry sample.
    pub fn last_pose(&self) -> Option<[f64; 3]> {
        self.odom.last().map(|o| o.pose)
    }

    /// Largest |wheel speed| commanded to the simulator (rad/s), over samples with `t_s >= from_s`.
    pub fn max_abs_wheel_speed_since(&self, from_s: f64) -> f64 {
        self.wheels
            .iter()
            .filter(|w| w.t_s >= from_s)
            .flat_map(|w| w.speeds_rad_s)
            .fold(0.0, |m: f64, v| m.max(v.abs()))
    }

    /// Wall latency (s) from each scan to the first cmd_vel after it, for the scans from the
    /// first cmd_vel on (while the controller drives; scans with no later cmd_vel skipped).
    pub fn scan_to_cmd_vel_latencies_s(&self) -> Vec<f64> {
        let Some(first) = self.cmd_vel.iter().map(|c| c.wall).min() else {
            return Vec::new();
        };
        let driving: Vec<Instant> = self.scans.iter().copied().filter(|s| *s >= first).collect();
        next_after(&driving, self.cmd_vel.iter().map(|c| c.wall))
    }

    /// Wall latency (s) from each scan to the first `obstacles` message after it.
    pub fn scan_to_obstacles_latencies_s(&self) -> Vec<f64> {
        next_after(&self.scans, self.obstacles.iter().copied())
    }

    /// Solve times (ms) of the NMPC control steps.
    pub fn solve_times_ms(&self) -> Vec<f64> {
        self.control.iter().map(|c| c.solve_time_s * 1e3).collect()
    }
}

fn next_after(from: &[Instant], to: impl Iterator<Item = Instant>) -> Vec<f64> {
    let mut to: Vec<Instant> = to.collect();
    to.sort();
    from.iter()
        .filter_map(|s| {
            let i = to.partition_point(|t| t < s);
            to.get(i).map(|t| t.duration_since(*s).as_secs_f64())
        })
        .collect()
}

/// Nearest-rank percentile `q` in [0, 1] of `v` (None when empty).
pub fn percentile(v: &[f64], q: f64) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let rank = ((q * s.len() as f64).ceil() as usize).clamp(1, s.len());
    Some(s[rank - 1])
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn latency_pairs_each_scan_with_the_next_command() {
        let t0 = Instant::now();
        let ms = |m| t0 + Duration::from_millis(m);
        let log = RunLog {
            scans: vec![ms(0), ms(10), ms(50)],
            cmd_vel: [3, 30]
                .iter()
                .map(|m| CmdSample {
                    t_s: 0.0,
                    wall: ms(*m),
                    twist: [0.0; 3],
                })
                .collect(),
            ..Default::default()
        };
        let l = log.scan_to_cmd_vel_latencies_s();
        // The scan at 0 ms is before any command (not driving yet); the one at 50 ms has none after it.
        assert_eq!(l.len(), 1, "{l:?}");
        assert!((l[0] - 0.020).abs() < 1e-9, "{l:?}");
        assert_eq!(percentile(&[3.0, 1.0, 2.0, 4.0], 0.5), Some(2.0));
        assert_eq!(percentile(&[], 0.5), None);
    }
}
