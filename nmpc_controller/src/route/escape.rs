//! Leaving a margin band: a start (or goal) inside some keep-out discs, but outside their
//! footprint keep-out, is joined to the nearest point outside every disc by one straight piece
//! that never comes closer to any disc's centre than the end already is. The route proper then
//! starts (or ends) there with every disc at full size, so a robot that re-plans while skimming
//! an obstacle moves back out to the full keep-out instead of ratcheting inwards.

use super::geometry::{dist, seg_dist2, P2};
use super::shapes::Disc;
use std::f64::consts::TAU;

/// Directions tried (evenly spaced, plus the one straight out of the deepest disc).
const DIRECTIONS: usize = 64;
/// How far beyond a disc's boundary the exit point lies (m).
const OUTSIDE_M: f64 = 1e-7;

/// Where a point stands towards the discs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Exit {
    /// Outside every disc already.
    Outside,
    /// Inside some; this is the nearest point outside all of them that a straight piece
    /// reaches without coming closer to any centre than the point is (for the discs holding
    /// it) or entering any other disc.
    At(P2),
    /// Inside some, and no straight piece leaves them that way.
    Trapped,
}

/// The way out of the discs from `p` (see [`Exit`]).
pub fn exit_point(p: P2, discs: &[Disc]) -> Exit {
    let holding: Vec<&Disc> = discs.iter().filter(|d| dist(p, d.c) < d.rho).collect();
    let Some(deepest) = holding
        .iter()
        .max_by(|a, b| (a.rho - dist(p, a.c)).total_cmp(&(b.rho - dist(p, b.c))))
    else {
        return Exit::Outside;
    };
    // A piece out of the union is no longer than the widest disc's diameter: only discs
    // within that reach matter.
    let reach = 2.0 * holding.iter().map(|d| d.rho).fold(0.0, f64::max);
    let near: Vec<&Disc> = discs.iter().filter(|d| dist(p, d.c) < d.rho + reach).collect();
    let out = {
        let v = [p[0] - deepest.c[0], p[1] - deepest.c[1]];
        v[1].atan2(v[0])
    };
    let mut best: Option<(f64, P2)> = None;
    for k in 0..=DIRECTIONS {
        let a = if k == DIRECTIONS {
            out
        } else {
            out + TAU * k as f64 / DIRECTIONS as f64
        };
        let u = [a.cos(), a.sin()];
        let Some(t) = exit_along(p, u, &near) else { continue };
        if best.is_some_and(|(bt, _)| bt <= t) {
            continue;
        }
        let e = [p[0] + t * u[0], p[1] + t * u[1]];
        let keeps = near.iter().all(|d| {
            let floor = dist(p, d.c).min(d.rho);
            seg_dist2(p, e, d.c) >= floor * floor * (1.0 - 1e-12)
        });
        if keeps {
            best = Some((t, e));
        }
    }
    best.map_or(Exit::Trapped, |(_, e)| Exit::At(e))
}

/// Distance along the unit ray `p + t u` to the first point outside every disc of `near`.
fn exit_along(p: P2, u: P2, near: &[&Disc]) -> Option<f64> {
    let mut t = 0.0f64;
    for _ in 0..32 {
        let q = [p[0] + t * u[0], p[1] + t * u[1]];
        let mut next = t;
        for d in near {
            let f = [q[0] - d.c[0], q[1] - d.c[1]];
            let c = f[0] * f[0] + f[1] * f[1] - d.rho * d.rho;
            if c < 0.0 {
                // inside: the far root of |q + s u - c| = rho
                let b = f[0] * u[0] + f[1] * u[1];
                let s = -b + (b * b - c).sqrt();
                next = next.max(t + s + OUTSIDE_M);
            }
        }
        if next == t {
            return Some(t);
        }
        t = next;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn leaves_radially_and_never_closer() {
        let discs = [
            Disc {
                c: [0.0, 0.0],
                rho: 0.5,
            },
            Disc {
                c: [3.0, 0.0],
                rho: 0.5,
            },
        ];
        let Exit::At(e) = exit_point([0.45, 0.0], &discs) else {
            panic!("no exit")
        };
        assert!((e[0] - 0.5).abs() < 1e-6 && e[1].abs() < 1e-9, "{e:?}");
        assert_eq!(exit_point([1.0, 0.0], &discs), Exit::Outside);
        // inside a disc ringed by others: every way out enters a neighbour
        let mut ring: Vec<Disc> = (0..12)
            .map(|k| {
                let a = TAU * k as f64 / 12.0;
                Disc {
                    c: [1.3 * a.cos(), 1.3 * a.sin()],
                    rho: 0.5,
                }
            })
            .collect();
        ring.push(Disc {
            c: [0.0, 0.0],
            rho: 1.0,
        });
        assert_eq!(exit_point([0.1, 0.0], &ring), Exit::Trapped);
    }

    #[test]
    fn in_a_crevice_it_leaves_where_both_allow() {
        // Two overlapping discs; the point sits in the notch between them.
        let discs = [
            Disc {
                c: [-0.3, 0.0],
                rho: 0.5,
            },
            Disc {
                c: [0.3, 0.0],
                rho: 0.5,
            },
        ];
        let p = [0.0, 0.39];
        let Exit::At(e) = exit_point(p, &discs) else {
            panic!("no exit")
        };
        for d in &discs {
            assert!(dist(e, d.c) >= d.rho);
            assert!(seg_dist2(p, e, d.c).sqrt() >= dist(p, d.c) - 1e-9);
        }
        // about straight up (the nearest way out is 0.01 m)
        assert!(e[1] > 0.39 && dist(p, e) < 0.02, "{e:?}");
    }
}
