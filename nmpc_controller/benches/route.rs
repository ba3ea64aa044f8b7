//! Route planning time for 10 / 100 / 500 circles: seeded random fields (the circle density kept,
//! the field growing with the count) and chains of r = 0.2 scan circles (walls as the lasers see
//! them). For each size: the exact tangent-graph planner's median and worst time and its peak
//! heap use, against the sampled visibility graph it replaced (16 samples per circle, the old
//! default) measured in the same run, with the ratio of their route lengths.
//!
//! `cargo bench -p nmpc_controller --bench route` (add `-- --quick` for fewer fields).

#[path = "../tests/route_support/mod.rs"]
mod route_support;

use nmpc_controller::route::{plan_route, RouteSettings};
use route_support::{sampled_route, Rng, P2};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// Tracks the live heap bytes and their peak.
struct Peak;
static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

fn grew(by: usize) {
    let now = LIVE.fetch_add(by, Ordering::Relaxed) + by;
    PEAK.fetch_max(now, Ordering::Relaxed);
}

unsafe impl GlobalAlloc for Peak {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        grew(layout.size());
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
        // SAFETY: `ptr` came from `alloc` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if new_size >= layout.size() {
            grew(new_size - layout.size());
        } else {
            LIVE.fetch_sub(layout.size() - new_size, Ordering::Relaxed);
        }
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Peak = Peak;

/// A field of `n` circles with the start and goal on opposite sides, a route between them.
fn field(seed: u64, n: usize, scan_chains: bool, s: &RouteSettings) -> (Vec<[f64; 3]>, P2, P2) {
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let side = (n as f64).sqrt() * 1.6 + 3.0;
    loop {
        let (start, goal) = ([0.0, side / 2.0], [side, side / 2.0]);
        let keep = s.robot_radius_m + s.margin_m + 0.3;
        let mut circles = Vec::with_capacity(n);
        while circles.len() < n {
            if scan_chains {
                // a wall segment of 4-12 circles 0.4 apart
                let (x, y, a) = (rng.range(1.0, side - 1.0), rng.range(0.0, side), rng.range(0.0, 6.3));
                let k = 4 + (rng.next() * 9.0) as usize;
                for j in 0..k.min(n - circles.len()) {
                    circles.push([x + 0.4 * j as f64 * a.cos(), y + 0.4 * j as f64 * a.sin(), 0.2]);
                }
            } else {
                circles.push([rng.range(1.0, side - 1.0), rng.range(0.0, side), rng.range(0.15, 0.6)]);
            }
        }
        circles.retain(|c: &[f64; 3]| {
            route_support::dist([c[0], c[1]], start) > c[2] + keep
                && route_support::dist([c[0], c[1]], goal) > c[2] + keep
        });
        if circles.len() == n && plan_route(start, goal, &circles, s).is_ok() {
            return (circles, start, goal);
        }
    }
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let s = RouteSettings {
        time_budget_s: 60.0,
        ..RouteSettings::default()
    };
    println!(
        "| field | circles | fields | exact median ms | exact worst ms | exact peak heap MB | sampled median ms | \
         sampled / exact time | sampled / exact length |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    for scan_chains in [false, true] {
        for n in [10usize, 100, 500] {
            let fields = if quick { 3 } else { 12 };
            let (mut exact_ms, mut sampled_ms, mut len_ratio) = (Vec::new(), Vec::new(), Vec::new());
            let mut peak_mb = 0.0f64;
            for seed in 0..fields {
                let (circles, start, goal) = field(seed as u64 + 1, n, scan_chains, &s);
                let reps = if n <= 100 { 5 } else { 2 };
                let mut best = f64::INFINITY;
                let mut length = 0.0;
                for _ in 0..reps {
                    let base = LIVE.load(Ordering::Relaxed);
                    PEAK.store(base, Ordering::Relaxed);
                    let t = Instant::now();
                    let r = plan_route(start, goal, &circles, &s).expect("route");
                    best = best.min(t.elapsed().as_secs_f64() * 1e3);
                    peak_mb = peak_mb.max((PEAK.load(Ordering::Relaxed) - base) as f64 / 1e6);
                    length = r.length_m;
                }
                exact_ms.push(best);
                // The old planner is O(V^2 n): only the smaller sizes.
                if n <= 100 {
                    let keep = s.robot_radius_m + s.margin_m;
                    let discs: Vec<(P2, f64)> = circles.iter().map(|c| ([c[0], c[1]], c[2] + keep)).collect();
                    let t = Instant::now();
                    let b = sampled_route(start, goal, &discs, 16);
                    sampled_ms.push(t.elapsed().as_secs_f64() * 1e3);
                    if let Some(b) = b {
                        len_ratio.push(b / length);
                    }
                }
            }
            let worst = exact_ms.iter().fold(0.0f64, |a, b| a.max(*b));
            let em = median(&mut exact_ms);
            let (sm, ratio, lr) = if sampled_ms.is_empty() {
                ("-".to_string(), "-".to_string(), "-".to_string())
            } else {
                let sm = median(&mut sampled_ms);
                let lr = if len_ratio.is_empty() {
                    "-".into()
                } else {
                    format!("{:.3}", median(&mut len_ratio))
                };
                (format!("{sm:.2}"), format!("{:.1}x", sm / em), lr)
            };
            let kind = if scan_chains { "scan chains" } else { "random" };
            println!("| {kind} | {n} | {fields} | {em:.3} | {worst:.3} | {peak_mb:.2} | {sm} | {ratio} | {lr} |");
        }
    }
    // A hostile request: the goal 1e9 m away ends before any work.
    let (circles, start, _) = field(1, 100, false, &s);
    let base = LIVE.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    let t = Instant::now();
    let e = plan_route(start, [1e9, 0.0], &circles, &s).expect_err("beyond max_goal_distance_m");
    println!(
        "goal 1e9 m away: error {} after {:.1} us, {} bytes of heap at the peak: {e}",
        e.code(),
        t.elapsed().as_secs_f64() * 1e6,
        PEAK.load(Ordering::Relaxed) - base
    );
}
