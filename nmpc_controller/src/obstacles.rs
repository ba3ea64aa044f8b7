//! Obstacles handed to the NMPC (known circles and laser points, world frame) and their reduction
//! to constraint data: the keep-out discs (grown by a margin and for continuous time, see
//! [`Inflation`]), the reach filter (drop what the robot cannot reach within the horizon) and the
//! per-stage choice of the K nearest obstacles with their tangent half-planes.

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

/// How far each keep-out disc is grown beyond its nominal radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Inflation {
    /// Extra distance (m) kept from known circles (not laser points).
    pub circle_margin_m: f64,
    /// Longest distance (m) the base centre moves in one step (0 = samples only).
    pub step_m: f64,
    /// Largest distance (m) between the executed path within a step and the straight segment
    /// between its end points (the arc of a turning base against the Euler chord).
    pub arc_m: f64,
}

impl Inflation {
    /// Nothing added: the OCP constrains the samples only, at the nominal radii.
    pub const NONE: Self = Self {
        circle_margin_m: 0.0,
        step_m: 0.0,
        arc_m: 0.0,
    };

    /// The radius that keeps a disc of radius `d` clear in continuous time: a segment of length
    /// `<= step_m` whose end points are at least `d' = sqrt(d^2 + step_m^2 / 4)` from the centre
    /// stays at least `d` away (its midpoint is the closest point at worst), and the executed
    /// path stays within `arc_m` of that segment.
    pub fn radius(&self, d: f64) -> f64 {
        if self.step_m <= 0.0 && self.arc_m <= 0.0 {
            return d;
        }
        (d * d + 0.25 * self.step_m * self.step_m).sqrt() + self.arc_m
    }
}

/// Every keep-out disc of `obstacles` for these radii, in order circles then points, grown by
/// `inflation`.
pub(crate) fn keep_outs(
    obstacles: &Obstacles,
    robot_radius_m: f64,
    safety_radius_m: f64,
    inflation: Inflation,
) -> impl Iterator<Item = KeepOut> + '_ {
    obstacles
        .circles
        .iter()
        .map(move |c| KeepOut {
            centre: [c.x_m, c.y_m],
            min_dist: inflation.radius(robot_radius_m + c.radius_m + inflation.circle_margin_m),
        })
        .chain(obstacles.points.iter().map(move |p| KeepOut {
            centre: *p,
            min_dist: inflation.radius(safety_radius_m),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chords_between_samples_outside_the_grown_disc_stay_outside_the_nominal_one() {
        let inf = Inflation {
            circle_margin_m: 0.0,
            step_m: 0.08,
            arc_m: 0.0,
        };
        for d in [0.3, 0.4, 1.2] {
            let grown = inf.radius(d);
            // Two points on the grown circle one full step apart: the chord's midpoint is the
            // closest point to the centre, exactly at the nominal radius.
            let half = 0.5 * inf.step_m / grown;
            let a = [grown * half.cos(), grown * half.sin()];
            let b = [grown * half.cos(), -grown * half.sin()];
            let mid = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
            let chord = (a[0] - b[0]).hypot(a[1] - b[1]);
            assert!(chord <= inf.step_m + 1e-12);
            let closest = mid[0].hypot(mid[1]);
            assert!(closest >= d - 1e-12 && closest - d < 1e-4, "d {d}: {closest}");
            // The sagitta bound (v dt)^2 / (8 d) of the issue, to first order (within 1 %).
            let sagitta = inf.step_m * inf.step_m / (8.0 * d);
            assert!(
                (grown - d - sagitta).abs() < 0.01 * sagitta,
                "d {d}: {} vs {sagitta}",
                grown - d
            );
        }
        assert_eq!(Inflation::NONE.radius(0.4), 0.4);
    }
}
