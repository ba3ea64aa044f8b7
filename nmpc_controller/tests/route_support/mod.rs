//! Shared by the route tests and the route benchmark: true worlds (circles and walls) and their
//! clearance, seeded random circle fields with a free route, an independent grid shortest path,
//! the sampled visibility graph the planner replaced (as a baseline), and the laser pipeline
//! (mecanum_base's simulator ray-casting, obstacle_layer's core clustering) with a re-planning
//! walk along the route.
#![allow(
    dead_code,
    reason = "shared by the route tests and the route bench; each uses a part"
)]

use mecanum_base::sim_core::{self, LaserSettings, SimCore, SimSettings, World};
use nmpc_controller::point_segment_distance;
use nmpc_controller::route::{
    plan_route, replan_route, MemorySettings, ObstacleMemory, Route, RouteError, RouteSettings,
};
use obstacle_layer::{LayerSettings, ObstacleLayer, ScanPlacement, ScanView};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// A point (m).
pub type P2 = [f64; 2];

/// Distance between points (m).
pub fn dist(a: P2, b: P2) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn cross(o: P2, a: P2, b: P2) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Distance between segments `a`-`b` and `c`-`d` (m).
pub fn seg_seg_dist(a: P2, b: P2, c: P2, d: P2) -> f64 {
    let crosses = cross(a, b, c) * cross(a, b, d) < 0.0 && cross(c, d, a) * cross(c, d, b) < 0.0;
    if crosses {
        return 0.0;
    }
    point_segment_distance(c, a, b)
        .min(point_segment_distance(d, a, b))
        .min(point_segment_distance(a, c, d))
        .min(point_segment_distance(b, c, d))
}

/// The true obstacles: circles `[x, y, r]` and wall segments `[x0, y0, x1, y1]` (m).
#[derive(Debug, Clone, Default)]
pub struct TrueWorld {
    /// Circles.
    pub circles: Vec<[f64; 3]>,
    /// Walls.
    pub walls: Vec<[f64; 4]>,
}

impl TrueWorld {
    /// From a scenario file: its obstacles and walls (not its wall circles).
    pub fn from_scenario(sc: &params::scenario::Scenario) -> Self {
        Self {
            circles: sc.obstacles.clone(),
            walls: sc.walls.clone(),
        }
    }

    /// Distance from the segment to the nearest obstacle surface (m); < 0 inside a circle.
    pub fn segment_clearance(&self, a: P2, b: P2) -> f64 {
        let c = self
            .circles
            .iter()
            .map(|c| point_segment_distance([c[0], c[1]], a, b) - c[2])
            .fold(f64::INFINITY, f64::min);
        let w = self
            .walls
            .iter()
            .map(|w| seg_seg_dist(a, b, [w[0], w[1]], [w[2], w[3]]))
            .fold(f64::INFINITY, f64::min);
        c.min(w)
    }

    /// Smallest clearance of a polyline (m).
    pub fn polyline_clearance(&self, pts: &[P2]) -> f64 {
        match pts {
            [p] => self.segment_clearance(*p, *p),
            _ => pts
                .windows(2)
                .map(|w| self.segment_clearance(w[0], w[1]))
                .fold(f64::INFINITY, f64::min),
        }
    }

    /// The obstacles as circles for the exact planner: walls as chains of points every 2 cm
    /// (the chain's keep-out differs from the wall's by under 0.3 mm for a 0.2 m footprint).
    pub fn as_circles(&self) -> Vec<[f64; 3]> {
        let mut out = self.circles.clone();
        for w in &self.walls {
            let len = dist([w[0], w[1]], [w[2], w[3]]);
            let n = (len / 0.02).ceil().max(1.0) as usize;
            for k in 0..=n {
                let f = k as f64 / n as f64;
                out.push([w[0] + f * (w[2] - w[0]), w[1] + f * (w[3] - w[1]), 0.0]);
            }
        }
        out
    }

    /// The world as the simulator ray-casts it.
    pub fn sim_world(&self) -> World {
        World {
            circles: self
                .circles
                .iter()
                .enumerate()
                .map(|(i, c)| sim_core::CircleObstacle {
                    id: format!("c{i}"),
                    x_m: c[0],
                    y_m: c[1],
                    radius_m: c[2],
                })
                .collect(),
            walls: self
                .walls
                .iter()
                .map(|w| sim_core::WallSegment {
                    a: (w[0], w[1]),
                    b: (w[2], w[3]),
                })
                .collect(),
        }
    }
}

/// A small deterministic generator (xorshift64).
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [0, 1).
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [a, b).
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

#[derive(PartialEq)]
struct Open(f64, usize);
impl Eq for Open {}
impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        other.0.total_cmp(&self.0)
    }
}

/// Shortest path on a grid of `cell_m` over the box `lo`..`hi`, 16-connected, through cell
/// centres at least `keep_m` from every surface (the moves checked as segments): an independent
/// estimate of the true shortest path (a grid path runs up to ~3 % longer than the straight
/// lines it approximates). `None` when the grid finds no path.
pub fn grid_shortest(world: &TrueWorld, start: P2, goal: P2, keep_m: f64, cell_m: f64, lo: P2, hi: P2) -> Option<f64> {
    let nx = ((hi[0] - lo[0]) / cell_m).ceil() as usize + 1;
    let ny = ((hi[1] - lo[1]) / cell_m).ceil() as usize + 1;
    let at = |ix: usize, iy: usize| [lo[0] + ix as f64 * cell_m, lo[1] + iy as f64 * cell_m];
    let cell = |p: P2| {
        let ix = ((p[0] - lo[0]) / cell_m).round().clamp(0.0, (nx - 1) as f64) as usize;
        let iy = ((p[1] - lo[1]) / cell_m).round().clamp(0.0, (ny - 1) as f64) as usize;
        iy * nx + ix
    };
    let free: Vec<bool> = (0..nx * ny)
        .map(|k| {
            let p = at(k % nx, k / nx);
            world.segment_clearance(p, p) >= keep_m
        })
        .collect();
    let (s, g) = (cell(start), cell(goal));
    if !free[s] || !free[g] {
        return None;
    }
    let moves: Vec<(i64, i64)> = [(1, 0), (0, 1), (1, 1), (1, -1), (2, 1), (1, 2), (2, -1), (1, -2)]
        .iter()
        .flat_map(|&(a, b)| [(a, b), (-a, -b)])
        .collect();
    let mut best = vec![f64::INFINITY; nx * ny];
    let mut heap = BinaryHeap::new();
    best[s] = 0.0;
    heap.push(Open(0.0, s));
    while let Some(Open(d, k)) = heap.pop() {
        if d > best[k] {
            continue;
        }
        if k == g {
            // the ends themselves are off-grid by up to half a cell
            return Some(d + dist(at(s % nx, s / nx), start) + dist(at(g % nx, g / nx), goal));
        }
        let (ix, iy) = ((k % nx) as i64, (k / nx) as i64);
        for &(dx, dy) in &moves {
            let (jx, jy) = (ix + dx, iy + dy);
            if jx < 0 || jy < 0 || jx >= nx as i64 || jy >= ny as i64 {
                continue;
            }
            let j = jy as usize * nx + jx as usize;
            if !free[j] {
                continue;
            }
            let step = cell_m * ((dx * dx + dy * dy) as f64).sqrt();
            if d + step >= best[j] {
                continue;
            }
            if (dx.abs() == 2 || dy.abs() == 2)
                && world.segment_clearance(at(ix as usize, iy as usize), at(jx as usize, jy as usize)) < keep_m
            {
                continue;
            }
            best[j] = d + step;
            heap.push(Open(d + step, j));
        }
    }
    None
}

/// The planner this one replaced, as a baseline: A* over a complete graph on `samples` points
/// per disc (on a circle grown so the chords between neighbours clear it), every edge tested
/// against every disc. Returns the length, or `None` without a route.
pub fn sampled_route(start: P2, goal: P2, discs: &[(P2, f64)], samples: usize) -> Option<f64> {
    let grow = 1.0 / (std::f64::consts::PI / samples as f64).cos() * (1.0 + 1e-9);
    let mut v = vec![start, goal];
    for &(c, k) in discs {
        for j in 0..samples {
            let a = j as f64 * std::f64::consts::TAU / samples as f64;
            let p = [c[0] + k * grow * a.cos(), c[1] + k * grow * a.sin()];
            if discs.iter().all(|&(c2, k2)| dist(p, c2) >= k2) {
                v.push(p);
            }
        }
    }
    let free = |a: P2, b: P2| discs.iter().all(|&(c, k)| point_segment_distance(c, a, b) >= k);
    let mut g = vec![f64::INFINITY; v.len()];
    let mut closed = vec![false; v.len()];
    let mut heap = BinaryHeap::new();
    g[0] = 0.0;
    heap.push(Open(dist(start, goal), 0));
    while let Some(Open(_, u)) = heap.pop() {
        if closed[u] {
            continue;
        }
        closed[u] = true;
        if u == 1 {
            return Some(g[1]);
        }
        for w in 1..v.len() {
            let c = g[u] + dist(v[u], v[w]);
            if !closed[w] && c < g[w] && free(v[u], v[w]) {
                g[w] = c;
                heap.push(Open(c + dist(v[w], goal), w));
            }
        }
    }
    None
}

/// A seeded random field: `n` circles in `[1, len - 1] x [-half_w, half_w]`, the start at
/// `(0, y0)` and the goal at `(len, y1)`, kept only when the independent grid finds a route
/// keeping `route_keep_m` from every surface (so a planner that over-approximates obstacles by
/// less than `route_keep_m - robot radius` can still pass). Returns the world, start, goal.
pub fn random_field(seed: u64, n: usize, len: f64, half_w: f64, route_keep_m: f64) -> (TrueWorld, P2, P2) {
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    loop {
        let start = [0.0, rng.range(-0.5, 0.5)];
        let goal = [len, rng.range(-0.5, 0.5)];
        let mut circles: Vec<[f64; 3]> = Vec::new();
        while circles.len() < n {
            let c = [
                rng.range(1.0, len - 1.0),
                rng.range(-half_w, half_w),
                rng.range(0.15, 0.6),
            ];
            if dist([c[0], c[1]], start) - c[2] > route_keep_m + 0.2
                && dist([c[0], c[1]], goal) - c[2] > route_keep_m + 0.2
            {
                circles.push(c);
            }
        }
        let world = TrueWorld {
            circles,
            walls: Vec::new(),
        };
        let (lo, hi) = ([-0.5, -half_w - 1.0], [len + 0.5, half_w + 1.0]);
        if grid_shortest(&world, start, goal, route_keep_m, 0.05, lo, hi).is_some() {
            return (world, start, goal);
        }
    }
}

/// The laser pipeline offline: the simulator's two lasers ray-cast the true world, the obstacle
/// layer's core turns the scans into circles (as the stack wires them, no known obstacles).
pub struct LaserView {
    /// The simulator (its pose is set to where the robot is).
    pub sim: SimCore,
    /// The obstacle layer core.
    pub layer: ObstacleLayer,
}

impl LaserView {
    /// The default lasers and layer settings of the stack, on `world`.
    pub fn new(world: &TrueWorld, layer: LayerSettings) -> Self {
        let lasers = vec![LaserSettings::front(), LaserSettings::rear()];
        let l = ObstacleLayer::new(layer).expect("layer settings");
        let settings = SimSettings {
            lasers,
            ..SimSettings::default()
        };
        let sim = SimCore::new(settings, sim_core::Pose2D::default(), world.sim_world()).expect("simulator");
        Self { sim, layer: l }
    }

    /// Scans from `pose` at time `t_s` and returns the obstacle circles the layer publishes.
    pub fn circles_at(&mut self, pose: [f64; 3], t_s: f64) -> Vec<[f64; 3]> {
        self.sim
            .set_pose(sim_core::Pose2D::new(pose[0], pose[1], pose[2]))
            .expect("finite pose");
        let robot = obstacle_layer::Pose2D::new(pose[0], pose[1], pose[2]);
        for i in 0..self.sim.settings().lasers.len() {
            let s = self.sim.scan(i).expect("laser");
            // Each scan placed as the node does from TF: the laser's mount composed on the base.
            let m = &self.sim.settings().lasers[i].mount;
            let sensor = robot.compose(&obstacle_layer::Pose2D::new(m.x_m, m.y_m, m.yaw_rad));
            let view = ScanView {
                frame_id: &s.frame_id,
                stamp_s: t_s,
                angle_min_rad: s.angle_min_rad,
                angle_increment_rad: s.angle_increment_rad,
                range_min_m: s.range_min_m,
                range_max_m: s.range_max_m,
                ranges_m: &s.ranges_m,
            };
            self.layer
                .process_scan(&view, ScanPlacement { sensor, base: robot })
                .expect("scan");
        }
        self.layer
            .obstacles(t_s, robot)
            .circles
            .iter()
            .map(|c| [c.x_m, c.y_m, c.radius_m])
            .collect()
    }
}

/// The point `s_m` along a polyline (its end beyond the length).
pub fn point_along(pts: &[P2], s_m: f64) -> P2 {
    let mut left = s_m;
    for w in pts.windows(2) {
        let seg = dist(w[0], w[1]);
        if left <= seg && seg > 0.0 {
            let f = left / seg;
            return [w[0][0] + f * (w[1][0] - w[0][0]), w[0][1] + f * (w[1][1] - w[0][1])];
        }
        left -= seg;
    }
    *pts.last().expect("a polyline has points")
}

/// What a re-planning walk did.
#[derive(Debug, Clone)]
pub struct Walk {
    /// The first route (planned on what the lasers see from the start).
    pub first: Route,
    /// Positions driven through, start first.
    pub driven: Vec<P2>,
    /// Whether the goal was reached.
    pub reached: bool,
    /// Per plan: the step it was made at, and the length travelled so far + planned (m).
    pub predicted_total_m: Vec<(usize, f64)>,
    /// Re-plans that failed, with the error.
    pub failures: Vec<(usize, RouteError)>,
    /// Largest number of circles seen in one plan.
    pub max_circles: usize,
}

impl Walk {
    /// Length driven (m).
    pub fn driven_m(&self) -> f64 {
        self.driven.windows(2).map(|w| dist(w[0], w[1])).sum()
    }

    /// The step after which every plan predicted the driven length within `fraction`: where
    /// the re-plans settled.
    pub fn settled_at(&self, fraction: f64) -> usize {
        let end = self.driven_m();
        self.predicted_total_m
            .iter()
            .rev()
            .find(|(_, p)| (p - end).abs() > fraction * end)
            .map_or(0, |(k, _)| *k)
    }
}

/// Walks from `start` to `goal` along the route, `step_m` at a time at `speed_m_s`, scanning after
/// every step into an [`ObstacleMemory`] (default settings) and planning on it. Re-plans as a
/// navigator would: every `replan_period_s` (with [`replan_route`]'s hysteresis), and at once
/// when what is left of the route no longer keeps the footprint plus half the margin from what
/// is remembered. The yaw stays the start's (the two lasers see all round).
/// A failed re-plan keeps the previous route; the walk gives up after `max_steps`.
#[allow(
    clippy::too_many_arguments,
    reason = "a scenario builder taking every world dimension explicitly"
)]
pub fn replanning_walk(
    view: &mut LaserView,
    start: [f64; 3],
    goal: P2,
    settings: &RouteSettings,
    step_m: f64,
    speed_m_s: f64,
    replan_period_s: f64,
    max_steps: usize,
) -> Result<Walk, RouteError> {
    let mut t = 0.0;
    let mut memory = ObstacleMemory::new(MemorySettings::default())?;
    memory.update(
        t,
        [start[0], start[1]],
        settings.robot_radius_m,
        &view.circles_at(start, t),
    )?;
    let circles = memory.circles();
    let first = plan_route([start[0], start[1]], goal, &circles, settings)?;
    let mut route = first.clone();
    let mut walk = Walk {
        first,
        driven: vec![[start[0], start[1]]],
        reached: false,
        predicted_total_m: vec![(0, route.length_m)],
        failures: Vec::new(),
        max_circles: circles.len(),
    };
    let mut last_plan_s = 0.0;
    let keep = settings.robot_radius_m + settings.margin_m / 2.0;
    for k in 0..max_steps {
        let next = point_along(&route.waypoints, step_m);
        t += step_m / speed_m_s;
        walk.driven.push(next);
        if dist(next, goal) < 1e-9 {
            walk.reached = true;
            break;
        }
        let seen = view.circles_at([next[0], next[1], start[2]], t);
        memory.update(t, next, settings.robot_radius_m, &seen)?;
        let circles = memory.circles();
        walk.max_circles = walk.max_circles.max(circles.len());
        let rest = route.rest_from(next, settings).filter(|r| r.clear_of(&circles, keep));
        if let Some(rest) = &rest {
            if t - last_plan_s < replan_period_s {
                route = rest.clone();
                continue;
            }
        }
        last_plan_s = t;
        match replan_route(Some(&route), next, goal, &circles, settings) {
            Ok(r) => {
                walk.predicted_total_m.push((k + 1, walk.driven_m() + r.length_m));
                route = r;
            }
            Err(e) => {
                walk.failures.push((k, e));
                route = rest.or_else(|| route.rest_from(next, settings)).unwrap_or(Route {
                    waypoints: vec![next, goal],
                    length_m: dist(next, goal),
                    stats: route.stats,
                });
            }
        }
    }
    Ok(walk)
}
