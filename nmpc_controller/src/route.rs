//! Global route planning around obstacle circles: the shortest path around the *union* of the
//! circles inflated by the robot's footprint and a margin. The NMPC alone stalls in local minima
//! such as the corridor's inner corner; a route through intermediate poses gets past them (the
//! paper's future work).
//!
//! # What the planner sees
//!
//! Each circle `[x, y, r]` becomes a keep-out disc of radius `r + robot_radius_m + margin_m`.
//! Laser scans arrive as chains and clusters of small circles (obstacle_layer's cover of the scan
//! points): discs that overlap, or whose gap is narrower than `merge_gap_m`, are one shape; a
//! narrow gap is closed, so no route slips between two circles of one wall. Discs lying inside
//! the others drop out (`route/shapes.rs`).
//!
//! # The route
//!
//! The exact shortest path around the discs is made of common tangents (disc to disc, start to
//! disc, disc to goal) and arcs along the discs; it is found by A* over this tangent graph
//! (touching points computed per disc when the search first reaches it, visibility tested when a
//! tangent is popped). The arcs are returned as chords of a disc grown by `arc_tolerance_m`, so
//! **every segment of the returned polyline keeps at least `r + robot_radius_m + margin_m` from
//! every circle's centre**, between the vertices too — except at the ends: a start (or goal)
//! inside a margin band is joined by one straight piece to the nearest point outside every
//! keep-out disc, a piece that never comes closer to any circle than the start already is (so a
//! robot skimming an obstacle is led back out to the full keep-out, not along its current
//! distance). Only when no straight piece leaves (a pocket) are the discs shrunk to pass just
//! outside the start instead. A start up to `start_tolerance_m` inside the footprint keep-out
//! `r + robot_radius_m` (a robot stopped a hair inside after a cancel) is accepted the same way;
//! deeper is [`RouteError::StartOccupied`] with the depth. A goal inside the footprint keep-out is
//! [`RouteError::GoalOccupied`].
//!
//! # Re-planning
//!
//! From the start the lasers see part of the world; the route is re-planned as more is seen.
//! Two parts make that settle instead of dither: [`ObstacleMemory`] keeps the circles seen over
//! the last seconds (the live obstacle layer forgets what leaves `d_max` or what the robot's own
//! approach hides), and [`replan_route`] keeps the previous route while it stays clear and no
//! markedly shorter one appears.
//!
//! # Bounds
//!
//! Every request is bounded before the work starts: at most `max_circles` circles, a goal at most
//! `max_goal_distance_m` from the start, at most `max_poses` poses (checked on the route's length
//! before any pose is made), and `time_budget_s` of wall time (checked while merging and
//! searching). Memory is O(`max_circles`^2) in the worst case (the touching points of every disc
//! pair, ~64 bytes each), O(circles + route) typically. Out of bounds is a typed error naming the
//! bound, with its Nav2 ComputePathToPose code ([`RouteError::code`]).
//!
//! # Example
//!
//! ```
//! use nmpc_controller::route::{plan_route, RouteSettings};
//! let s = RouteSettings::default();
//! // a wall of scan circles between start and goal
//! let wall: Vec<[f64; 3]> = (0..8).map(|k| [1.0, -1.4 + 0.4 * k as f64, 0.2]).collect();
//! let route = plan_route([0.0, 0.0], [2.0, 0.0], &wall, &s).unwrap();
//! assert!(route.length_m > 2.0);
//! let poses = route.poses(0.0, 0.0, &s).unwrap();
//! assert_eq!(poses.first().map(|p| [p[0], p[1]]), Some([0.0, 0.0]));
//! ```

mod escape;
mod geometry;
mod grid;
mod memory;
mod search;
mod shapes;

pub use memory::{MemorySettings, ObstacleMemory};

use escape::Exit;
use geometry::{dist, on_circle, sub, P2};
use search::{shortest_route, Piece, SearchFailure};
use shapes::{Disc, Shapes};
use std::time::{Duration, Instant};
use thiserror::Error;

/// Settings of the route planner (lengths in m, times in s).
#[derive(Debug, Clone, PartialEq)]
pub struct RouteSettings {
    /// Footprint radius of the robot (m): a route point closer than this to an obstacle's surface
    /// collides. Allowed: finite, >= 0.
    pub robot_radius_m: f64,
    /// Extra distance kept from every obstacle on top of the footprint (m), so the route leaves
    /// the NMPC room to manoeuvre. Allowed: finite, >= 0.
    pub margin_m: f64,
    /// Keep-out discs whose gap is narrower than this are one obstacle: no route between them
    /// (m). Allowed: finite, >= 0.
    pub merge_gap_m: f64,
    /// The start may lie this far inside the footprint keep-out `radius + robot_radius_m` of a
    /// circle before it is START_OCCUPIED (m); the route then leaves without getting closer.
    /// Allowed: finite, >= 0.
    pub start_tolerance_m: f64,
    /// Arcs are returned as chords; the discs are grown by this much so the chords keep the
    /// keep-out (m). Smaller: more waypoints. Allowed: finite, > 0.
    pub arc_tolerance_m: f64,
    /// Spacing of the poses of [`Route::poses`] (m). Allowed: finite, > 0.
    pub spacing_m: f64,
    /// A goal farther than this from the start is refused before any work (GOAL_OUTSIDE_MAP)
    /// (m). Allowed: finite, > 0.
    pub max_goal_distance_m: f64,
    /// More circles than this are refused before any work. Allowed: >= 1.
    pub max_circles: usize,
    /// A route needing more poses (at `spacing_m`) than this is refused before they are made.
    /// Allowed: >= 2.
    pub max_poses: usize,
    /// Wall-time budget of one request (s): TIMEOUT beyond it. Allowed: finite, > 0.
    pub time_budget_s: f64,
    /// [`replan_route`]: the previous route is kept unless the new one is shorter by more than
    /// this fraction of it. Allowed: [0, 1).
    pub replan_hysteresis: f64,
    /// [`replan_route`]: the previous route is dropped when the start is farther than this from
    /// it (m). Allowed: finite, >= 0.
    pub replan_max_offset_m: f64,
}

impl Default for RouteSettings {
    fn default() -> Self {
        Self {
            robot_radius_m: 0.2,
            margin_m: 0.1,
            merge_gap_m: 0.05,
            start_tolerance_m: 0.02,
            arc_tolerance_m: 0.002,
            spacing_m: 0.1,
            max_goal_distance_m: 1000.0,
            max_circles: 500,
            max_poses: 100_000,
            time_budget_s: 1.0,
            replan_hysteresis: 0.1,
            replan_max_offset_m: 0.2,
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
        let check = |field, value: f64, ok: bool, allowed| {
            if value.is_finite() && ok {
                Ok(())
            } else {
                Err(RouteSettingsError { field, value, allowed })
            }
        };
        const NONNEG: &str = "finite, >= 0";
        const POS: &str = "finite, > 0";
        check(
            "robot_radius_m",
            self.robot_radius_m,
            self.robot_radius_m >= 0.0,
            NONNEG,
        )?;
        check("margin_m", self.margin_m, self.margin_m >= 0.0, NONNEG)?;
        check("merge_gap_m", self.merge_gap_m, self.merge_gap_m >= 0.0, NONNEG)?;
        check(
            "start_tolerance_m",
            self.start_tolerance_m,
            self.start_tolerance_m >= 0.0,
            NONNEG,
        )?;
        check("arc_tolerance_m", self.arc_tolerance_m, self.arc_tolerance_m > 0.0, POS)?;
        check("spacing_m", self.spacing_m, self.spacing_m > 0.0, POS)?;
        check(
            "max_goal_distance_m",
            self.max_goal_distance_m,
            self.max_goal_distance_m > 0.0,
            POS,
        )?;
        check("time_budget_s", self.time_budget_s, self.time_budget_s > 0.0, POS)?;
        check(
            "replan_hysteresis",
            self.replan_hysteresis,
            (0.0..1.0).contains(&self.replan_hysteresis),
            "[0, 1)",
        )?;
        check(
            "replan_max_offset_m",
            self.replan_max_offset_m,
            self.replan_max_offset_m >= 0.0,
            NONNEG,
        )?;
        check("max_circles", self.max_circles as f64, self.max_circles >= 1, ">= 1")?;
        check("max_poses", self.max_poses as f64, self.max_poses >= 2, ">= 2")?;
        Ok(())
    }
}

/// Why no route was returned. [`RouteError::code`] gives the Nav2 ComputePathToPose code.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RouteError {
    /// A setting is out of range (UNKNOWN = 200).
    #[error(transparent)]
    Settings(#[from] RouteSettingsError),
    /// A coordinate or radius is NaN, infinite or negative (UNKNOWN = 200).
    #[error("invalid input: {0}")]
    InvalidInput(String),
    /// More circles than `max_circles` (UNKNOWN = 200).
    #[error("{count} obstacle circles exceed the route planner's max_circles = {max}")]
    TooManyCircles {
        /// Circles given.
        count: usize,
        /// The bound.
        max: usize,
    },
    /// The goal is farther than `max_goal_distance_m` from the start (GOAL_OUTSIDE_MAP = 204).
    #[error("the goal is {distance_m:.6e} m from the start, beyond max_goal_distance_m = {max_m} m")]
    GoalTooFar {
        /// Start-goal distance (m).
        distance_m: f64,
        /// The bound (m).
        max_m: f64,
    },
    /// The start lies deeper than `start_tolerance_m` inside the footprint keep-out of a circle
    /// (START_OCCUPIED = 205).
    #[error(
        "the start is {depth_m:.4} m inside the keep-out of obstacle {index} {circle:?} \
         (radius + robot radius; tolerance {tolerance_m} m)"
    )]
    StartOccupied {
        /// Index of the circle (the deepest one).
        index: usize,
        /// The circle `[x, y, r]`.
        circle: [f64; 3],
        /// How far inside `r + robot_radius_m` the start is (m).
        depth_m: f64,
        /// The tolerance that was exceeded (m).
        tolerance_m: f64,
    },
    /// The goal lies inside the footprint keep-out of a circle (GOAL_OCCUPIED = 206).
    #[error("the goal is {depth_m:.4} m inside the keep-out of obstacle {index} {circle:?} (radius + robot radius)")]
    GoalOccupied {
        /// Index of the circle (the deepest one).
        index: usize,
        /// The circle `[x, y, r]`.
        circle: [f64; 3],
        /// How far inside `r + robot_radius_m` the goal is (m).
        depth_m: f64,
    },
    /// The wall-time budget ran out (TIMEOUT = 207).
    #[error("route planning took longer than time_budget_s = {budget_s} s ({circles} circles)")]
    Timeout {
        /// The budget (s).
        budget_s: f64,
        /// Circles of the request.
        circles: usize,
    },
    /// The route needs more poses than `max_poses` (NO_VALID_PATH = 208).
    #[error("the route is {length_m:.1} m long: {needed} poses at {spacing_m} m exceed max_poses = {max}")]
    TooManyPoses {
        /// Route length (m).
        length_m: f64,
        /// Poses it would need (at least).
        needed: usize,
        /// The spacing (m).
        spacing_m: f64,
        /// The bound.
        max: usize,
    },
    /// Start and goal are not connected around the obstacles (NO_VALID_PATH = 208).
    #[error("no collision-free route from start to goal around {circles} circles ({shapes} merged obstacles)")]
    NoRoute {
        /// Circles of the request.
        circles: usize,
        /// Merged obstacles they form.
        shapes: usize,
    },
}

impl RouteError {
    /// The Nav2 ComputePathToPose `error_code` (nav2_msgs/action/ComputePathToPose constants).
    pub fn code(&self) -> u16 {
        match self {
            Self::Settings(_) | Self::InvalidInput(_) | Self::TooManyCircles { .. } => 200,
            Self::GoalTooFar { .. } => 204,
            Self::StartOccupied { .. } => 205,
            Self::GoalOccupied { .. } => 206,
            Self::Timeout { .. } => 207,
            Self::TooManyPoses { .. } | Self::NoRoute { .. } => 208,
        }
    }
}

/// Counters of one request (for logs and benchmarks).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RouteStats {
    /// Circles given.
    pub circles: usize,
    /// Keep-out discs on the boundary of the union (not inside the others).
    pub boundary_discs: usize,
    /// Merged obstacles (connected groups of discs).
    pub shapes: usize,
    /// Narrow gaps closed.
    pub bridges: usize,
    /// Discs whose touching points the search computed.
    pub discs_reached: usize,
    /// Graph nodes closed by A*.
    pub expanded: usize,
    /// Segments tested for visibility.
    pub visibility_tests: usize,
}

/// A collision-free polyline from start to goal.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    /// Points from the start (first) to the goal (last), world frame (m); arcs as chords.
    pub waypoints: Vec<[f64; 2]>,
    /// Length of the polyline (m).
    pub length_m: f64,
    /// Counters of the request.
    pub stats: RouteStats,
}

/// Largest angle of one chord on a disc of radius `rho` so that it sags at most `tol`.
fn chord_angle(rho: f64, tol: f64) -> f64 {
    let max = std::f64::consts::FRAC_PI_4;
    if rho <= tol {
        return max;
    }
    (2.0 * (1.0 - tol / rho).acos()).clamp(1e-6, max)
}

fn check_input(start: P2, goal: P2, circles: &[[f64; 3]]) -> Result<(), RouteError> {
    for (name, p) in [("start", start), ("goal", goal)] {
        if let Some(k) = p.iter().position(|v| !v.is_finite()) {
            return Err(RouteError::InvalidInput(format!(
                "{name}[{k}] = {} is not finite",
                p[k]
            )));
        }
    }
    for (i, c) in circles.iter().enumerate() {
        if !c.iter().all(|v| v.is_finite()) {
            return Err(RouteError::InvalidInput(format!("obstacle {i} {c:?} is not finite")));
        }
        if c[2] < 0.0 {
            return Err(RouteError::InvalidInput(format!(
                "obstacle {i} {c:?} has a negative radius"
            )));
        }
    }
    Ok(())
}

/// Plans the shortest route from `start` to `goal` around the circles `[x, y, radius]` (m)
/// within the bounds of `settings` (see the module docs for what the route keeps).
pub fn plan_route(
    start: [f64; 2],
    goal: [f64; 2],
    circles: &[[f64; 3]],
    settings: &RouteSettings,
) -> Result<Route, RouteError> {
    settings.validate()?;
    if circles.len() > settings.max_circles {
        return Err(RouteError::TooManyCircles {
            count: circles.len(),
            max: settings.max_circles,
        });
    }
    check_input(start, goal, circles)?;
    let span = dist(start, goal);
    if span > settings.max_goal_distance_m {
        return Err(RouteError::GoalTooFar {
            distance_m: span,
            max_m: settings.max_goal_distance_m,
        });
    }
    if span / settings.spacing_m > settings.max_poses as f64 {
        return Err(RouteError::TooManyPoses {
            length_m: span,
            needed: (span / settings.spacing_m).ceil() as usize,
            spacing_m: settings.spacing_m,
            max: settings.max_poses,
        });
    }
    let deadline = Instant::now() + Duration::from_secs_f64(settings.time_budget_s);
    let timeout = || RouteError::Timeout {
        budget_s: settings.time_budget_s,
        circles: circles.len(),
    };

    // Footprint checks at the ends, deepest circle named.
    let rr = settings.robot_radius_m;
    let depth = |p: P2, c: &[f64; 3]| c[2] + rr - dist(p, [c[0], c[1]]);
    let deepest = |p: P2| {
        circles
            .iter()
            .enumerate()
            .map(|(i, c)| (i, depth(p, c)))
            .max_by(|a, b| a.1.total_cmp(&b.1))
    };
    if let Some((index, d)) = deepest(start) {
        if d > settings.start_tolerance_m {
            return Err(RouteError::StartOccupied {
                index,
                circle: circles[index],
                depth_m: d,
                tolerance_m: settings.start_tolerance_m,
            });
        }
    }
    if let Some((index, d)) = deepest(goal) {
        if d > 0.0 {
            return Err(RouteError::GoalOccupied {
                index,
                circle: circles[index],
                depth_m: d,
            });
        }
    }

    // Planning discs: keep-out grown by the arc tolerance. An end inside some (in their margin
    // band) is joined to the nearest point outside them by a straight piece; when no straight
    // piece leaves, the discs holding it are shrunk to pass just outside it.
    const END_GAP_M: f64 = 1e-6;
    let mut discs: Vec<Disc> = circles
        .iter()
        .map(|c| Disc {
            c: [c[0], c[1]],
            rho: c[2] + rr + settings.margin_m + settings.arc_tolerance_m,
        })
        .collect();
    let ends = [start, goal].map(|p| (p, escape::exit_point(p, &discs)));
    for (p, exit) in ends {
        if exit == Exit::Trapped {
            for d in &mut discs {
                d.rho = d.rho.min(dist(p, d.c) - END_GAP_M);
            }
        }
    }
    discs.retain(|d| d.rho > 0.0);
    let inner = ends.map(|(p, exit)| match exit {
        Exit::At(e) => e,
        _ => p,
    });
    let mut shapes = Shapes::build(discs, settings.merge_gap_m, deadline).map_err(|_| timeout())?;
    let mut stats = RouteStats {
        circles: circles.len(),
        boundary_discs: shapes.arcs.iter().filter(|a| !a.covered()).count(),
        shapes: shapes.shapes,
        bridges: shapes.bridges.len(),
        ..RouteStats::default()
    };
    let found = shortest_route(&mut shapes, inner[0], inner[1], deadline).map_err(|e| match e {
        SearchFailure::DeadlinePassed => timeout(),
        SearchFailure::Disconnected => RouteError::NoRoute {
            circles: circles.len(),
            shapes: shapes.shapes,
        },
    })?;
    stats.discs_reached = found.stats.discs_reached;
    stats.expanded = found.stats.expanded;
    stats.visibility_tests = found.stats.visibility_tests;
    let too_long = |needed: usize| RouteError::TooManyPoses {
        length_m: found.length_m,
        needed,
        spacing_m: settings.spacing_m,
        max: settings.max_poses,
    };
    if found.length_m / settings.spacing_m > settings.max_poses as f64 {
        return Err(too_long((found.length_m / settings.spacing_m).ceil() as usize));
    }

    // The polyline: count first (bounded by max_poses), then fill.
    let arc_steps = |i: usize, from: f64, to: f64, ccw: bool| {
        let sweep = if ccw {
            (to - from).rem_euclid(std::f64::consts::TAU)
        } else {
            (from - to).rem_euclid(std::f64::consts::TAU)
        };
        let step = chord_angle(shapes.discs[i].rho, settings.arc_tolerance_m);
        (sweep, (sweep / step).ceil().max(1.0) as usize)
    };
    let count = 3 + found
        .pieces
        .iter()
        .map(|p| match *p {
            Piece::Line(_) => 1,
            Piece::Arc(i, a, b, ccw) => arc_steps(i, a, b, ccw).1,
        })
        .sum::<usize>();
    if count > settings.max_poses {
        return Err(too_long(count));
    }
    let mut waypoints = Vec::with_capacity(count);
    waypoints.push(start);
    waypoints.push(inner[0]);
    for p in &found.pieces {
        match *p {
            Piece::Line(q) => waypoints.push(q),
            Piece::Arc(i, a, b, ccw) => {
                let (sweep, n) = arc_steps(i, a, b, ccw);
                let d = shapes.discs[i];
                let sign = if ccw { 1.0 } else { -1.0 };
                for k in 1..n {
                    waypoints.push(on_circle(d.c, d.rho, a + sign * sweep * k as f64 / n as f64));
                }
                waypoints.push(on_circle(d.c, d.rho, b));
            }
        }
    }
    waypoints.push(goal);
    // Drop repeated points (a tangent leaving where the previous one arrived), keep both ends.
    let mut kept: Vec<[f64; 2]> = Vec::with_capacity(waypoints.len());
    for p in waypoints {
        if !kept.last().is_some_and(|q| dist(*q, p) < 1e-12) {
            kept.push(p);
        }
    }
    match kept.len() {
        1 => kept.push(goal),
        _ => {
            if let Some(l) = kept.last_mut() {
                *l = goal;
            }
        }
    }
    let length_m = kept.windows(2).map(|w| dist(w[0], w[1])).sum();
    Ok(Route {
        waypoints: kept,
        length_m,
        stats,
    })
}

/// Re-plans from `start` with the previous route to the same goal: plans afresh (as
/// [`plan_route`]) but keeps [`Route::rest_from`] the start of `previous` while it is
/// [`Route::clear_of`] the circles by the footprint plus half the margin (the other half absorbs
/// the centimetres by which re-clustered scan circles move) and the fresh route is not shorter
/// by more than `replan_hysteresis` of it. Obstacles seen from a new place are clustered anew:
/// without hysteresis two near-equal ways round an obstacle take turns and the robot dithers
/// between them. Errors are the fresh plan's.
pub fn replan_route(
    previous: Option<&Route>,
    start: [f64; 2],
    goal: [f64; 2],
    circles: &[[f64; 3]],
    settings: &RouteSettings,
) -> Result<Route, RouteError> {
    let fresh = plan_route(start, goal, circles, settings)?;
    let rest = previous
        .filter(|p| p.waypoints.last() == Some(&goal))
        .and_then(|p| p.rest_from(start, settings));
    Ok(match rest {
        Some(rest)
            if fresh.length_m >= rest.length_m * (1.0 - settings.replan_hysteresis)
                && rest.clear_of(circles, settings.robot_radius_m + settings.margin_m / 2.0) =>
        {
            Route {
                stats: fresh.stats,
                ..rest
            }
        }
        _ => fresh,
    })
}

impl Route {
    /// What is left of the route from `start`: a straight piece to the route's point nearest
    /// `start`, then the rest; `None` when that point is farther than
    /// `settings.replan_max_offset_m`.
    pub fn rest_from(&self, start: [f64; 2], settings: &RouteSettings) -> Option<Route> {
        let (mut best, mut at) = (f64::INFINITY, (0, [0.0; 2]));
        for (k, w) in self.waypoints.windows(2).enumerate() {
            let (d, t) = (sub(w[1], w[0]), sub(start, w[0]));
            let len2 = d[0] * d[0] + d[1] * d[1];
            let f = if len2 > 0.0 {
                ((t[0] * d[0] + t[1] * d[1]) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let q = [w[0][0] + f * d[0], w[0][1] + f * d[1]];
            if dist(q, start) < best {
                (best, at) = (dist(q, start), (k, q));
            }
        }
        if best.is_nan() || best > settings.replan_max_offset_m {
            return None;
        }
        let mut waypoints = Vec::with_capacity(self.waypoints.len() - at.0 + 1);
        waypoints.push(start);
        for p in std::iter::once(at.1).chain(self.waypoints[at.0 + 1..].iter().copied()) {
            if waypoints.last().is_some_and(|q| dist(*q, p) > 1e-12) {
                waypoints.push(p);
            }
        }
        if waypoints.len() < 2 {
            waypoints.push(start);
        }
        Some(Route {
            length_m: waypoints.windows(2).map(|w| dist(w[0], w[1])).sum(),
            waypoints,
            stats: self.stats,
        })
    }

    /// Whether every segment keeps at least `radius + keep_m` from every circle `[x, y, radius]`.
    pub fn clear_of(&self, circles: &[[f64; 3]], keep_m: f64) -> bool {
        self.waypoints.windows(2).all(|w| {
            circles
                .iter()
                .all(|c| geometry::seg_dist2(w[0], w[1], [c[0], c[1]]) >= (c[2] + keep_m) * (c[2] + keep_m))
        })
    }

    /// Poses `[x, y, yaw]` every `settings.spacing_m` (at most) along the polyline, from the
    /// start (first, yaw `yaw_start_rad`) to the goal (last, yaw `yaw_goal_rad`), the yaw going
    /// linearly with the arc length the short way. At most `settings.max_poses`, checked before
    /// any is made.
    pub fn poses(
        &self,
        yaw_start_rad: f64,
        yaw_goal_rad: f64,
        settings: &RouteSettings,
    ) -> Result<Vec<[f64; 3]>, RouteError> {
        settings.validate()?;
        for (name, v) in [("start yaw", yaw_start_rad), ("goal yaw", yaw_goal_rad)] {
            if !v.is_finite() {
                return Err(RouteError::InvalidInput(format!("{name} = {v} is not finite")));
            }
        }
        let spacing = settings.spacing_m;
        let pieces = |seg: f64| (seg / spacing).ceil().max(1.0);
        let needed_f: f64 = 1.0 + self.waypoints.windows(2).map(|w| pieces(dist(w[0], w[1]))).sum::<f64>();
        if needed_f > settings.max_poses as f64 {
            return Err(RouteError::TooManyPoses {
                length_m: self.length_m,
                needed: needed_f as usize,
                spacing_m: spacing,
                max: settings.max_poses,
            });
        }
        let dyaw = crate::wrap_angle(yaw_goal_rad - yaw_start_rad);
        let total = self.length_m;
        let yaw_at = |s: f64| {
            if total > 0.0 {
                crate::wrap_angle(yaw_start_rad + dyaw * (s / total).min(1.0))
            } else {
                yaw_goal_rad
            }
        };
        let mut out = Vec::with_capacity(needed_f as usize);
        let mut along = 0.0;
        for w in self.waypoints.windows(2) {
            let seg = dist(w[0], w[1]);
            let n = pieces(seg) as usize;
            for k in 0..n {
                let f = k as f64 / n as f64;
                out.push([
                    w[0][0] + f * (w[1][0] - w[0][0]),
                    w[0][1] + f * (w[1][1] - w[0][1]),
                    yaw_at(along + f * seg),
                ]);
            }
            along += seg;
        }
        if let Some(last) = self.waypoints.last() {
            out.push([last[0], last[1], yaw_goal_rad]);
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests;
