//! Obstacles handed to the NMPC (known circles and laser points, world frame) and their reduction
//! to constraint data: the reach filter (drop what the robot cannot reach within the horizon) and
//! the per-stage choice of the K nearest obstacles with their tangent half-planes.

/// A circular obstacle in the world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    /// Centre x (m).
    pub x_m: f64,
    /// Centre y (m).
    pub y_m: f64,
    /// Radius (m), >= 0.
    pub radius_m: f64,
}

/// Everything the controller must keep away from, world frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Obstacles {
    /// Known circles: the base centre stays `robot_radius_m + radius_m` away (Eq. 15/22e).
    pub circles: Vec<Circle>,
    /// Laser points [x, y] (m): the base centre stays `safety_radius_m` away (Eq. 14/22d).
    pub points: Vec<[f64; 2]>,
}

impl Obstacles {
    /// The scenario's known obstacles plus its wall circles (what a controller with no laser is
    /// given), no points. (Feature `scenario`.)
    #[cfg(feature = "scenario")]
    pub fn from_scenario(s: &params::scenario::Scenario) -> Self {
        Self {
            circles: s
                .all_circles()
                .into_iter()
                .map(|c| Circle {
                    x_m: c[0],
                    y_m: c[1],
                    radius_m: c[2],
                })
                .collect(),
            points: Vec::new(),
        }
    }

    /// Circles made from `[x, y, radius]` rows.
    pub fn from_circles(rows: &[[f64; 3]]) -> Self {
        Self {
            circles: rows
                .iter()
                .map(|c| Circle {
                    x_m: c[0],
                    y_m: c[1],
                    radius_m: c[2],
                })
                .collect(),
            points: Vec::new(),
        }
    }

    /// Checks every number is finite and every radius >= 0; the message names the element.
    pub fn validate(&self) -> Result<(), String> {
        for (i, c) in self.circles.iter().enumerate() {
            if !(c.x_m.is_finite() && c.y_m.is_finite()) {
                return Err(format!(
                    "obstacles.circles[{i}] centre is not finite ({}, {})",
                    c.x_m, c.y_m
                ));
            }
            if !(c.radius_m.is_finite() && c.radius_m >= 0.0) {
                return Err(format!(
                    "obstacles.circles[{i}].radius_m = {} (allowed: finite, >= 0)",
                    c.radius_m
                ));
            }
        }
        for (i, p) in self.points.iter().enumerate() {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(format!("obstacles.points[{i}] is not finite ({}, {})", p[0], p[1]));
            }
        }
        Ok(())
    }
}

/// One keep-out disc: the base centre must satisfy `|p - centre| >= min_dist`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct KeepOut {
    pub centre: [f64; 2],
    pub min_dist: f64,
}

impl KeepOut {
    /// Signed gap (m) of position `p`: >= 0 means the constraint holds.
    pub fn gap(&self, p: [f64; 2]) -> f64 {
        (p[0] - self.centre[0]).hypot(p[1] - self.centre[1]) - self.min_dist
    }
}

/// Every keep-out disc of `obstacles` for these radii, in order circles then points.
pub(crate) fn keep_outs(
    obstacles: &Obstacles,
    robot_radius_m: f64,
    safety_radius_m: f64,
) -> impl Iterator<Item = KeepOut> + '_ {
    obstacles
        .circles
        .iter()
        .map(move |c| KeepOut {
            centre: [c.x_m, c.y_m],
            min_dist: robot_radius_m + c.radius_m,
        })
        .chain(obstacles.points.iter().map(move |p| KeepOut {
            centre: *p,
            min_dist: safety_radius_m,
        }))
}

/// The tangent half-plane of a keep-out disc at linearisation point `p_bar`: `n . p >= rhs`, with
/// `n` the unit vector from the centre to `p_bar`. Because `|p - c|` is convex, its linearisation
/// is a lower bound: every `p` satisfying the half-plane satisfies the disc constraint.
/// `fallback_dir` is used when `p_bar` sits on the centre.
pub(crate) fn tangent_half_plane(k: &KeepOut, p_bar: [f64; 2], fallback_dir: [f64; 2]) -> ([f64; 2], f64) {
    let dx = p_bar[0] - k.centre[0];
    let dy = p_bar[1] - k.centre[1];
    let norm = dx.hypot(dy);
    let n = if norm > 1e-9 {
        [dx / norm, dy / norm]
    } else {
        let f = fallback_dir[0].hypot(fallback_dir[1]);
        if f > 1e-9 {
            [fallback_dir[0] / f, fallback_dir[1] / f]
        } else {
            [1.0, 0.0]
        }
    };
    (n, k.min_dist + n[0] * k.centre[0] + n[1] * k.centre[1])
}
