//! Global route planning around obstacle circles: the shortest path in a visibility graph over
//! the circles inflated by the robot's footprint and a margin. The NMPC alone stalls in local
//! minima such as the corridor's inner corner; a route through intermediate poses gets past them
//! (the paper's future work).

use std::cmp::Ordering;
use std::collections::BinaryHeap;
use thiserror::Error;

/// Settings of the route planner.
#[derive(Debug, Clone, PartialEq)]
pub struct RouteSettings {
    /// Footprint radius of the robot (m): a waypoint or edge closer than this to an obstacle's
    /// surface collides.
    pub robot_radius_m: f64,
    /// Extra distance kept from every obstacle on top of the footprint (m), so the route leaves
    /// the NMPC room to manoeuvre.
    pub margin_m: f64,
    /// Candidate waypoints per inflated circle (>= 6); more gives a shorter route at a higher cost.
    pub samples_per_circle: usize,
    /// Upper bound on candidate waypoints, so a crowded map cannot make planning unbounded.
    pub max_vertices: usize,
}

impl Default for RouteSettings {
    fn default() -> Self {
        Self {
            robot_radius_m: 0.2,
            margin_m: 0.1,
            samples_per_circle: 16,
            max_vertices: 4000,
        }
    }
}

/// A setting outside its allowed range.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("route setting `{field}` = {value}: allowed {allowed}")]
pub struct RouteSettingsError {
    /// The field's name.
    pub field: &'static str,
    /// The value given.
    pub value: f64,
    /// The allowed range.
    pub allowed: &'static str,
}

impl RouteSettings {
    /// Checks every field's range.
    pub fn validate(&self) -> Result<(), RouteSettingsError> {
        let nonneg = |field, value: f64| {
            if value.is_finite() && value >= 0.0 {
                Ok(())
            } else {
                Err(RouteSettingsError {
                    field,
                    value,
                    allowed: "finite, >= 0",
                })
            }
        };
        nonneg("robot_radius_m", self.robot_radius_m)?;
        nonneg("margin_m", self.margin_m)?;
        if self.samples_per_circle < 6 {
            return Err(RouteSettingsError {
                field: "samples_per_circle",
                value: self.samples_per_circle as f64,
                allowed: ">= 6",
            });
        }
        if self.max_vertices < 2 {
            return Err(RouteSettingsError {
                field: "max_vertices",
                value: self.max_vertices as f64,
                allowed: ">= 2",
            });
        }
        Ok(())
    }
}

/// Why no route was found.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RouteError {
    /// A setting is out of range.
    #[error(transparent)]
    Settings(#[from] RouteSettingsError),
    /// A coordinate or radius is NaN or infinite.
    #[error("invalid input: {0}")]
    InvalidInput(&'static str),
    /// The start overlaps an obstacle (footprint intersects it).
    #[error("start overlaps obstacle {0}")]
    StartOccupied(usize),
    /// The goal overlaps an obstacle (footprint intersects it).
    #[error("goal overlaps obstacle {0}")]
    GoalOccupied(usize),
    /// Start and goal are not connected around the obstacles.
    #[error("no collision-free route from start to goal")]
    NoRoute,
}

/// A collision-free polyline from start to goal.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    /// Points from the start (first) to the goal (last), world frame (m).
    pub waypoints: Vec<[f64; 2]>,
    /// Length of the polyline (m).
    pub length_m: f64,
}

#[derive(Clone, Copy)]
struct Inflated {
    cx: f64,
    cy: f64,
    /// Footprint + margin + obstacle radius (m).
    keep_m: f64,
}

/// Squared distance from point `p` to segment `a`-`b`.
fn seg_dist2(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (qx, qy) = (a[0] + t * dx - p[0], a[1] + t * dy - p[1]);
    qx * qx + qy * qy
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

#[derive(PartialEq)]
struct Open {
    f: f64,
    v: usize,
}
impl Eq for Open {}
impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        other.f.total_cmp(&self.f)
    }
}

/// Plans the shortest route from `start` to `goal` that keeps `robot_radius_m + margin_m` from
/// every circle `[x, y, radius]` (m). Circles whose margin band (but not the footprint itself)
/// holds the start or the goal are ignored on the edges leaving the start or reaching the goal,
/// so a robot parked close to a wall can still leave it.
pub fn plan_route(
    start: [f64; 2],
    goal: [f64; 2],
    circles: &[[f64; 3]],
    settings: &RouteSettings,
) -> Result<Route, RouteError> {
    settings.validate()?;
    if !start.iter().chain(goal.iter()).all(|v| v.is_finite()) {
        return Err(RouteError::InvalidInput("start or goal is not finite"));
    }
    if !circles.iter().flatten().all(|v| v.is_finite()) || circles.iter().any(|c| c[2] < 0.0) {
        return Err(RouteError::InvalidInput(
            "an obstacle circle is not finite or has a negative radius",
        ));
    }
    let inflated: Vec<Inflated> = circles
        .iter()
        .map(|c| Inflated {
            cx: c[0],
            cy: c[1],
            keep_m: c[2] + settings.robot_radius_m + settings.margin_m,
        })
        .collect();
    let hard = |p: [f64; 2], c: &[f64; 3]| dist(p, [c[0], c[1]]) < c[2] + settings.robot_radius_m;
    if let Some(i) = circles.iter().position(|c| hard(start, c)) {
        return Err(RouteError::StartOccupied(i));
    }
    if let Some(i) = circles.iter().position(|c| hard(goal, c)) {
        return Err(RouteError::GoalOccupied(i));
    }
    let inside = |p: [f64; 2], c: &Inflated| dist(p, [c.cx, c.cy]) < c.keep_m;
    let start_in: Vec<bool> = inflated.iter().map(|c| inside(start, c)).collect();
    let goal_in: Vec<bool> = inflated.iter().map(|c| inside(goal, c)).collect();

    // Vertex 0 is the start, 1 the goal, then samples on each inflated circle. The samples sit
    // on a circle of radius keep / cos(pi / n), so the chord between neighbours stays outside.
    let n = settings.samples_per_circle;
    let grow = 1.0 / (std::f64::consts::PI / n as f64).cos() * (1.0 + 1e-6);
    let mut verts = vec![start, goal];
    'circles: for c in &inflated {
        for k in 0..n {
            let a = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
            let p = [c.cx + c.keep_m * grow * a.cos(), c.cy + c.keep_m * grow * a.sin()];
            if inflated.iter().any(|o| inside(p, o)) {
                continue;
            }
            if verts.len() >= settings.max_vertices {
                break 'circles;
            }
            verts.push(p);
        }
    }

    let visible = |i: usize, j: usize| -> bool {
        let (a, b) = (verts[i], verts[j]);
        inflated.iter().enumerate().all(|(k, c)| {
            let exempt = ((i == 0 || j == 0) && start_in[k]) || ((i == 1 || j == 1) && goal_in[k]);
            exempt || seg_dist2(a, b, [c.cx, c.cy]) >= c.keep_m * c.keep_m * (1.0 - 1e-9)
        })
    };

    // A* over the implicit complete graph, edges checked for visibility when relaxed.
    let mut g = vec![f64::INFINITY; verts.len()];
    let mut parent = vec![usize::MAX; verts.len()];
    let mut closed = vec![false; verts.len()];
    let mut open = BinaryHeap::new();
    g[0] = 0.0;
    open.push(Open {
        f: dist(start, goal),
        v: 0,
    });
    while let Some(Open { v, .. }) = open.pop() {
        if closed[v] {
            continue;
        }
        closed[v] = true;
        if v == 1 {
            break;
        }
        for w in 1..verts.len() {
            if closed[w] {
                continue;
            }
            let cand = g[v] + dist(verts[v], verts[w]);
            if cand < g[w] && visible(v, w) {
                g[w] = cand;
                parent[w] = v;
                open.push(Open {
                    f: cand + dist(verts[w], goal),
                    v: w,
                });
            }
        }
    }
    if !g[1].is_finite() {
        return Err(RouteError::NoRoute);
    }
    let mut waypoints = vec![goal];
    let mut v = 1;
    while v != 0 {
        v = parent[v];
        waypoints.push(verts[v]);
    }
    waypoints.reverse();
    Ok(Route {
        waypoints,
        length_m: g[1],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn clear_of(route: &Route, circles: &[[f64; 3]], keep: f64) -> bool {
        route.waypoints.windows(2).all(|w| {
            circles
                .iter()
                .all(|c| seg_dist2(w[0], w[1], [c[0], c[1]]).sqrt() >= c[2] + keep - 1e-6)
        })
    }

    #[test]
    fn free_space_is_a_straight_line() {
        let r = plan_route([0.0, 0.0], [3.0, 4.0], &[], &RouteSettings::default()).expect("route");
        assert_eq!(r.waypoints, vec![[0.0, 0.0], [3.0, 4.0]]);
        assert!((r.length_m - 5.0).abs() < 1e-12);
    }

    #[test]
    fn goes_around_a_circle_and_keeps_the_margin() {
        let s = RouteSettings::default();
        let circles = [[1.0, 0.0, 0.5]];
        let r = plan_route([-1.0, 0.0], [3.0, 0.0], &circles, &s).expect("route");
        assert!(r.waypoints.len() > 2);
        assert!(clear_of(&r, &circles, s.robot_radius_m + s.margin_m));
        // Not much longer than the true shortest path around the inflated circle.
        let keep: f64 = 0.5 + 0.3;
        let d: f64 = 2.0;
        let tangent = (d * d - keep * keep).sqrt();
        let arc = keep * (std::f64::consts::PI - 2.0 * (keep / d).acos());
        let optimum = 2.0 * tangent + arc;
        assert!(
            r.length_m >= optimum - 1e-9 && r.length_m < optimum * 1.03,
            "{} vs {}",
            r.length_m,
            optimum
        );
    }

    #[test]
    fn enclosed_goal_has_no_route() {
        let ring: Vec<[f64; 3]> = (0..24)
            .map(|k| {
                let a = k as f64 * std::f64::consts::PI / 12.0;
                [2.0 * a.cos(), 2.0 * a.sin(), 0.3]
            })
            .collect();
        let err = plan_route([5.0, 0.0], [0.0, 0.0], &ring, &RouteSettings::default()).expect_err("enclosed");
        assert_eq!(err, RouteError::NoRoute);
    }

    #[test]
    fn occupied_ends_are_named() {
        let circles = [[0.0, 0.0, 1.0]];
        let s = RouteSettings::default();
        assert_eq!(
            plan_route([0.5, 0.0], [5.0, 0.0], &circles, &s),
            Err(RouteError::StartOccupied(0))
        );
        assert_eq!(
            plan_route([5.0, 0.0], [1.1, 0.0], &circles, &s),
            Err(RouteError::GoalOccupied(0))
        );
        assert!(matches!(
            plan_route([f64::NAN, 0.0], [5.0, 0.0], &circles, &s),
            Err(RouteError::InvalidInput(_))
        ));
    }

    #[test]
    fn corridor_route_clears_every_circle() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/paper_corridor.yaml");
        let sc = params::scenario::Scenario::load(&path).expect("corridor scenario");
        let circles = sc.all_circles();
        let s = RouteSettings {
            robot_radius_m: sc.robot.radius,
            ..RouteSettings::default()
        };
        let start = [sc.start[0], sc.start[1]];
        let goal = [sc.goal[0], sc.goal[1]];
        let r = plan_route(start, goal, &circles, &s).expect("corridor has a route");
        assert_eq!(r.waypoints.first(), Some(&start));
        assert_eq!(r.waypoints.last(), Some(&goal));
        // The straight line crosses obstacles, so the route must bend around them.
        assert!(r.waypoints.len() > 2);
        assert!(
            clear_of(&r, &circles, s.robot_radius_m + s.margin_m),
            "{:?}",
            r.waypoints
        );
        let polyline: f64 = r.waypoints.windows(2).map(|w| dist(w[0], w[1])).sum();
        assert!((polyline - r.length_m).abs() < 1e-9);
    }

    #[test]
    fn start_in_the_margin_band_can_leave() {
        let circles = [[0.0, 0.0, 1.0]];
        let s = RouteSettings::default();
        // 1.25 from the centre: outside footprint contact (1.2) but inside the margin (1.3).
        let r = plan_route([1.25, 0.0], [4.0, 0.0], &circles, &s).expect("route");
        assert_eq!(r.waypoints.first(), Some(&[1.25, 0.0]));
    }
}
