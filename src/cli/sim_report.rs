//! What `omninav sim` records and reports: the per-step log, the stall rule, the summary (the
//! exact JSON keys of issue 2) and the table printed on stdout.

use serde::Serialize;

/// Simulated time without progress after which a run counts as stalled (s).
pub const STALL_WINDOW_S: f64 = 5.0;
/// Least drop of the best progress measure over [`STALL_WINDOW_S`] that counts as progress (m + rad).
pub const STALL_PROGRESS: f64 = 0.01;

/// One control step: the state before it, the wheel speeds applied, the solve's wall time.
#[derive(Debug, Clone, Serialize)]
pub struct StepRecord {
    /// Simulated time at the start of the step (s).
    pub t: f64,
    /// [x (m), y (m), theta (rad)] before the step, world frame.
    pub state: [f64; 3],
    /// The four wheel speeds applied (rad/s), FL, FR, RL, RR.
    pub u: [f64; 4],
    /// Wall time of the controller's solve for this step (ms).
    pub solve_ms: f64,
}

/// Median, 95th percentile and maximum of the per-step solve times (ms); `null` with no step.
#[derive(Debug, Clone, Copy, Serialize, PartialEq)]
pub struct SolveStats {
    /// Median (ms).
    pub median: Option<f64>,
    /// 95th percentile, nearest rank (ms).
    pub p95: Option<f64>,
    /// Maximum (ms).
    pub max: Option<f64>,
}

impl SolveStats {
    /// Statistics of a list of times (ms).
    pub fn of(times_ms: &[f64]) -> Self {
        if times_ms.is_empty() {
            return Self {
                median: None,
                p95: None,
                max: None,
            };
        }
        let mut v = times_ms.to_vec();
        v.sort_by(f64::total_cmp);
        let n = v.len();
        let median = if n % 2 == 1 {
            v[n / 2]
        } else {
            0.5 * (v[n / 2 - 1] + v[n / 2])
        };
        let rank = ((0.95 * n as f64).ceil() as usize).clamp(1, n);
        Self {
            median: Some(median),
            p95: Some(v[rank - 1]),
            max: Some(v[n - 1]),
        }
    }
}

/// The summary of a run: exactly the keys issue 2 fixes for `--json`.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// The goal tolerance was met.
    pub reached: bool,
    /// Not reached, and no progress for [`STALL_WINDOW_S`] (see [`StallDetector`]).
    pub stalled: bool,
    /// Control steps run.
    pub steps: usize,
    /// Simulated time at which the tolerance was first met (s); `null` if not reached.
    pub time_to_goal_s: Option<f64>,
    /// Distance from the final position to the goal (m).
    pub final_position_error_m: f64,
    /// |final yaw - goal yaw| wrapped to [0, pi] (rad).
    pub final_yaw_error_rad: f64,
    /// Closest approach of the robot's footprint (a circle of `robot.radius`) to the surface of
    /// any circle (obstacles and wall_circles) over the executed path (every visited state and
    /// the straight segments between them), negative when overlapping (m); `null` when the
    /// scenario has no circle.
    pub min_clearance_m: Option<f64>,
    /// Largest |wheel speed| applied (rad/s).
    pub max_abs_wheel_speed_rad_s: f64,
    /// Wall time of the solve per control step (ms).
    pub solve_ms: SolveStats,
    /// Sum over the steps run of e'Qe + u'Ru at the state before the step and the input applied.
    pub closed_loop_cost: f64,
}

/// The whole `--json` document.
#[derive(Debug, Clone, Serialize)]
pub struct Report<'a> {
    /// The summary.
    pub summary: &'a Summary,
    /// Every control step.
    pub steps: &'a [StepRecord],
}

/// Position error (m) and wrapped yaw error (rad) of `state` with respect to `goal`.
pub fn goal_error(state: &[f64; 3], goal: &[f64; 3]) -> (f64, f64) {
    let e = nmpc_controller::state_error(state, goal);
    (e[0].hypot(e[1]), e[2])
}

/// Clearance of a footprint of radius `robot_radius_m` at `state` to the nearest circle surface
/// (m, negative when overlapping); `None` with no circle.
pub fn clearance(state: &[f64; 3], robot_radius_m: f64, circles: &[[f64; 3]]) -> Option<f64> {
    circles
        .iter()
        .map(|c| (state[0] - c[0]).hypot(state[1] - c[1]) - robot_radius_m - c[2])
        .min_by(f64::total_cmp)
}

/// The stall rule. Progress measure d = distance to the goal (m) + |yaw error| (rad); the run is
/// stalled when the best d so far has not dropped by [`STALL_PROGRESS`] over the last
/// [`STALL_WINDOW_S`] of simulated time. A robot that is still creeping or circling without
/// getting nearer to the goal is stalled; one that makes a detour and comes nearer again within
/// the window is not.
#[derive(Debug, Clone)]
pub struct StallDetector {
    window_steps: usize,
    best: f64,
    history: Vec<f64>,
}

impl StallDetector {
    /// A detector for control steps of `dt_s`.
    pub fn new(dt_s: f64) -> Self {
        Self {
            window_steps: ((STALL_WINDOW_S / dt_s).round() as usize).max(1),
            best: f64::INFINITY,
            history: Vec::new(),
        }
    }

    /// Feeds the state at the start of a step; returns true when stalled.
    pub fn update(&mut self, position_error_m: f64, yaw_error_rad: f64) -> bool {
        self.best = self.best.min(position_error_m + yaw_error_rad.abs());
        self.history.push(self.best);
        let n = self.history.len();
        n > self.window_steps && self.history[n - 1 - self.window_steps] - self.best < STALL_PROGRESS
    }
}

/// The human-readable summary, one aligned `key  value` line each.
pub fn table(name: &str, horizon: usize, summary: &Summary, failed_steps: &[(String, usize)]) -> String {
    fn opt(v: Option<f64>, prec: usize) -> String {
        v.map_or_else(|| "-".to_string(), |v| format!("{v:.prec$}"))
    }
    let s = summary;
    let mut rows: Vec<(&str, String)> = vec![
        ("scenario", format!("{name} (N = {horizon})")),
        ("reached", s.reached.to_string()),
        ("stalled", s.stalled.to_string()),
        ("steps", s.steps.to_string()),
        ("time to goal (s)", opt(s.time_to_goal_s, 2)),
        ("final position error (m)", format!("{:.4}", s.final_position_error_m)),
        ("final yaw error (rad)", format!("{:.4}", s.final_yaw_error_rad)),
        (
            "min clearance (m)",
            s.min_clearance_m.map_or_else(
                || "- (no circle)".to_string(),
                |c| {
                    if c.abs() < 1e-3 {
                        format!("{c:.2e}")
                    } else {
                        format!("{c:.4}")
                    }
                },
            ),
        ),
        (
            "max |wheel speed| (rad/s)",
            format!("{:.4}", s.max_abs_wheel_speed_rad_s),
        ),
        (
            "solve ms median / p95 / max",
            format!(
                "{} / {} / {}",
                opt(s.solve_ms.median, 3),
                opt(s.solve_ms.p95, 3),
                opt(s.solve_ms.max, 3)
            ),
        ),
        ("closed-loop cost", format!("{:.1}", s.closed_loop_cost)),
    ];
    let failed = if failed_steps.is_empty() {
        "none".to_string()
    } else {
        failed_steps
            .iter()
            .map(|(k, n)| format!("{k}: {n}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    rows.push(("steps not solved", failed));
    let w = rows.iter().map(|(k, _)| k.len()).max().unwrap_or(0);
    rows.iter().map(|(k, v)| format!("{k:<w$}  {v}\n")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_nearest_rank() {
        let v: Vec<f64> = (1..=20).map(f64::from).collect();
        let s = SolveStats::of(&v);
        assert_eq!(s.median, Some(10.5));
        assert_eq!(s.p95, Some(19.0));
        assert_eq!(s.max, Some(20.0));
        assert_eq!(SolveStats::of(&[]).median, None);
    }

    #[test]
    fn stall_after_window_without_progress_only() {
        // Steady progress of 1 cm per step (0.2 s) never stalls.
        let mut d = StallDetector::new(0.2);
        assert!((0..100).all(|i| !d.update(2.0 - 0.01 * f64::from(i), 0.0)));
        // Standing still from the start: stalled at the first step 5 s (25 steps) later.
        let mut d = StallDetector::new(0.2);
        let stalled_at = (0..40).position(|_| d.update(1.0, 0.1)).expect("stalls");
        assert_eq!(stalled_at, 25);
    }

    #[test]
    fn detour_within_window_is_progress() {
        let mut d = StallDetector::new(0.2);
        let mut stalled = false;
        for i in 0..60 {
            // Moves away for 2 s, then comes back nearer than before.
            let e = if i < 10 {
                2.0 + 0.05 * f64::from(i)
            } else {
                2.5 - 0.05 * f64::from(i - 10)
            };
            stalled |= d.update(e, 0.0);
        }
        assert!(!stalled);
    }

    #[test]
    fn clearance_and_goal_error() {
        let c = clearance(&[0.0, 0.0, 0.0], 0.2, &[[1.0, 0.0, 0.5], [0.0, 3.0, 0.1]]);
        assert!((c.expect("some") - 0.3).abs() < 1e-12);
        assert_eq!(clearance(&[0.0; 3], 0.2, &[]), None);
        // Yaw error wraps: 3.0 - (-3.0) = 6.0 rad is really 6 - 2 pi.
        let (d, yaw) = goal_error(&[3.0, 4.0, 3.0], &[0.0, 0.0, -3.0]);
        assert!((d - 5.0).abs() < 1e-12);
        assert!((yaw - (6.0 - 2.0 * std::f64::consts::PI)).abs() < 1e-12);
    }
}
