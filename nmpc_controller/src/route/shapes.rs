//! The obstacles as the route planner sees them: keep-out discs merged into shapes. Discs that
//! overlap, or whose gap is narrower than `merge_gap_m`, belong to one shape (union-find); a
//! narrow gap is closed by a *bridge* (the gap's part of the centre line), so no route slips
//! through it. Each disc's boundary is split into free arcs (not inside another disc, not at a
//! bridge): a route hugs a disc only along a free arc, and a disc with no free arc lies inside
//! the others and is left out of the graph.

use super::geometry::{norm_angle, seg_dist2, segment_circle_crossings, segments_meet, sub, P2};
use super::grid::Grid;
use std::f64::consts::TAU;
use std::time::Instant;

/// One keep-out disc: the route keeps its polyline at least `rho` (minus the arc tolerance on
/// arcs) from `c`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    /// Centre (m).
    pub c: P2,
    /// Planning radius (m).
    pub rho: f64,
}

/// A closed narrow gap between two discs of one shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bridge {
    /// On the first disc's boundary.
    pub a: P2,
    /// On the second disc's boundary.
    pub b: P2,
}

/// The free arcs of one disc's boundary.
#[derive(Debug, Clone, PartialEq)]
pub struct Arcs {
    /// Nothing blocks the boundary: every arc is free, also across angle 0.
    pub full: bool,
    /// `(start angle in [0, 2 pi), length)` of each free arc, sorted by start; empty with
    /// `full == false` means the disc is covered by the others.
    pub free: Vec<(f64, f64)>,
}

impl Arcs {
    /// The free arc holding angle `theta` and the offset of `theta` from that arc's start,
    /// or `None` when `theta` is blocked.
    pub fn locate(&self, theta: f64) -> Option<(u32, f64)> {
        let t = norm_angle(theta);
        if self.full {
            return Some((0, t));
        }
        if self.free.is_empty() {
            return None;
        }
        let k = match self.free.partition_point(|a| a.0 <= t) {
            0 => self.free.len() - 1,
            k => k - 1,
        };
        let (s, len) = self.free[k];
        let off = (t - s).rem_euclid(TAU);
        (off <= len).then_some((k as u32, off))
    }

    /// Whether the disc lies inside the other discs (no free boundary at all).
    pub fn covered(&self) -> bool {
        !self.full && self.free.is_empty()
    }
}

/// Discs, bridges, free arcs and the grid over them.
#[derive(Debug)]
pub struct Shapes {
    /// The keep-out discs.
    pub discs: Vec<Disc>,
    /// The closed gaps.
    pub bridges: Vec<Bridge>,
    /// Per disc, its free boundary.
    pub arcs: Vec<Arcs>,
    /// Number of merged shapes (connected components of the discs).
    pub shapes: usize,
    /// Items `0..discs.len()` are discs, then the bridges.
    grid: Grid,
}

/// The deadline passed while building.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DeadlinePassed;

fn disc_box(d: &Disc, pad: f64) -> [f64; 4] {
    let r = d.rho + pad;
    [d.c[0] - r, d.c[0] + r, d.c[1] - r, d.c[1] + r]
}

fn find(parent: &mut [u32], mut i: usize) -> usize {
    while parent[i] as usize != i {
        let p = parent[i] as usize;
        parent[i] = parent[p];
        i = p;
    }
    i
}

/// Blocked angular intervals `(start, length)` -> free arcs.
fn free_arcs(mut blocked: Vec<(f64, f64)>, covered: bool) -> Arcs {
    if covered {
        return Arcs {
            full: false,
            free: Vec::new(),
        };
    }
    if blocked.is_empty() {
        return Arcs {
            full: true,
            free: Vec::new(),
        };
    }
    for b in &mut blocked {
        b.0 = norm_angle(b.0);
    }
    blocked.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Merge into [start, end) with end possibly beyond 2 pi.
    let mut merged: Vec<(f64, f64)> = Vec::with_capacity(blocked.len());
    for (s, len) in blocked {
        let e = s + len;
        match merged.last_mut() {
            Some(last) if s <= last.1 => last.1 = last.1.max(e),
            _ => merged.push((s, e)),
        }
    }
    // The last one may wrap over the first ones.
    while merged.len() > 1 {
        let first = merged[0];
        let last = merged.len() - 1;
        if merged[last].1 >= first.0 + TAU {
            merged[last].1 = merged[last].1.max(first.1 + TAU);
            merged.remove(0);
        } else {
            break;
        }
    }
    if merged.iter().any(|m| m.1 - m.0 >= TAU) {
        return Arcs {
            full: false,
            free: Vec::new(),
        };
    }
    let mut free = Vec::with_capacity(merged.len());
    for k in 0..merged.len() {
        let end = merged[k].1;
        let next = if k + 1 < merged.len() {
            merged[k + 1].0
        } else {
            merged[0].0 + TAU
        };
        if next > end {
            free.push((norm_angle(end), next - end));
        }
    }
    if free.is_empty() {
        return Arcs { full: false, free };
    }
    free.sort_by(|a, b| a.0.total_cmp(&b.0));
    Arcs { full: false, free }
}

/// Half-width of the blocked interval marking a bridge's end on a boundary (rad).
const POINT_BLOCK_RAD: f64 = 1e-9;

impl Shapes {
    /// Merges `discs` (gaps narrower than `merge_gap_m` closed) and finds their free arcs.
    pub fn build(discs: Vec<Disc>, merge_gap_m: f64, deadline: Instant) -> Result<Self, DeadlinePassed> {
        let n = discs.len();
        let mut rhos: Vec<f64> = discs.iter().map(|d| d.rho).collect();
        let typical = if n == 0 {
            1.0
        } else {
            let mid = n / 2;
            rhos.select_nth_unstable_by(mid, f64::total_cmp);
            2.0 * rhos[mid]
        };
        let boxes: Vec<[f64; 4]> = discs.iter().map(|d| disc_box(d, 0.0)).collect();
        let mut near = Grid::new(&boxes, typical);
        let mut blocked: Vec<Vec<(f64, f64)>> = vec![Vec::new(); n];
        let mut covered = vec![false; n];
        let mut parent: Vec<u32> = (0..n as u32).collect();
        let mut bridges = Vec::new();
        let mut bridge_ends = Vec::new();
        let mut neighbours = Vec::new();
        for i in 0..n {
            if i.is_multiple_of(64) && Instant::now() > deadline {
                return Err(DeadlinePassed);
            }
            let di = discs[i];
            neighbours.clear();
            near.query_box(disc_box(&di, merge_gap_m), |j| {
                neighbours.push(j);
                true
            });
            for &j in &neighbours {
                if j == i {
                    continue;
                }
                let dj = discs[j];
                let v = sub(dj.c, di.c);
                let d = v[0].hypot(v[1]);
                if d >= di.rho + dj.rho + merge_gap_m {
                    continue;
                }
                let (a, b) = (find(&mut parent, i), find(&mut parent, j));
                if a != b {
                    parent[a.max(b)] = a.min(b) as u32;
                }
                let tiny = 1e-12 * (1.0 + di.rho + dj.rho);
                let identical = d <= tiny && (di.rho - dj.rho).abs() <= tiny;
                if identical {
                    // One of two equal discs stands for both.
                    if i > j {
                        covered[i] = true;
                    }
                    continue;
                }
                if d + di.rho <= dj.rho + tiny {
                    covered[i] = true;
                    continue;
                }
                if d + dj.rho <= di.rho + tiny {
                    continue; // j inside i: nothing of i's boundary is blocked
                }
                let towards = v[1].atan2(v[0]);
                if d < di.rho + dj.rho {
                    let c = ((di.rho * di.rho + d * d - dj.rho * dj.rho) / (2.0 * di.rho * d)).clamp(-1.0, 1.0);
                    let half = c.acos();
                    blocked[i].push((towards - half, 2.0 * half));
                } else {
                    // A narrow gap: bridged (once per pair), both ends blocked.
                    blocked[i].push((towards - POINT_BLOCK_RAD, 2.0 * POINT_BLOCK_RAD));
                    if i < j {
                        let u = [v[0] / d, v[1] / d];
                        bridges.push(Bridge {
                            a: [di.c[0] + u[0] * di.rho, di.c[1] + u[1] * di.rho],
                            b: [dj.c[0] - u[0] * dj.rho, dj.c[1] - u[1] * dj.rho],
                        });
                        bridge_ends.push((i, j));
                    }
                }
            }
        }
        // A bridge crossing a third disc's boundary blocks the crossing points.
        for (k, br) in bridges.iter().enumerate() {
            if k.is_multiple_of(64) && Instant::now() > deadline {
                return Err(DeadlinePassed);
            }
            let (i, j) = bridge_ends[k];
            let bb = [
                br.a[0].min(br.b[0]),
                br.a[0].max(br.b[0]),
                br.a[1].min(br.b[1]),
                br.a[1].max(br.b[1]),
            ];
            neighbours.clear();
            near.query_box(bb, |m| {
                neighbours.push(m);
                true
            });
            for &m in &neighbours {
                if m == i || m == j {
                    continue;
                }
                let dm = discs[m];
                for t in segment_circle_crossings(br.a, br.b, dm.c, dm.rho) {
                    let p = [br.a[0] + t * (br.b[0] - br.a[0]), br.a[1] + t * (br.b[1] - br.a[1])];
                    let ang = (p[1] - dm.c[1]).atan2(p[0] - dm.c[0]);
                    blocked[m].push((ang - POINT_BLOCK_RAD, 2.0 * POINT_BLOCK_RAD));
                }
            }
        }
        let arcs: Vec<Arcs> = blocked
            .into_iter()
            .zip(&covered)
            .map(|(b, &c)| free_arcs(b, c))
            .collect();
        let shapes = (0..n).filter(|&i| find(&mut parent, i) == i).count();
        let mut boxes: Vec<[f64; 4]> = discs
            .iter()
            .zip(&arcs)
            .map(|(d, a)| {
                if a.covered() {
                    // registered nowhere useful: a zero box at the centre
                    [d.c[0], d.c[0], d.c[1], d.c[1]]
                } else {
                    disc_box(d, 0.0)
                }
            })
            .collect();
        boxes.extend(bridges.iter().map(|b| {
            [
                b.a[0].min(b.b[0]),
                b.a[0].max(b.b[0]),
                b.a[1].min(b.b[1]),
                b.a[1].max(b.b[1]),
            ]
        }));
        let grid = Grid::new(&boxes, typical);
        Ok(Self {
            discs,
            bridges,
            arcs,
            shapes,
            grid,
        })
    }

    /// Whether the segment `a`-`b` keeps clear of every disc (touching allowed) other than
    /// `skip` (the discs it is tangent to) and crosses no bridge.
    pub fn segment_free(&mut self, a: P2, b: P2, skip: [usize; 2]) -> bool {
        let n = self.discs.len();
        let (discs, arcs, bridges) = (&self.discs, &self.arcs, &self.bridges);
        self.grid.query_segment(a, b, |k| {
            if k < n {
                if k == skip[0] || k == skip[1] || arcs[k].covered() {
                    return true;
                }
                let d = discs[k];
                seg_dist2(a, b, d.c) >= d.rho * d.rho * (1.0 - 1e-9)
            } else {
                let br = bridges[k - n];
                !segments_meet(a, b, br.a, br.b)
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    fn later() -> Instant {
        Instant::now() + Duration::from_secs(10)
    }

    #[test]
    fn free_arcs_merge_and_wrap() {
        let a = free_arcs(vec![(-0.5, 1.0), (0.2, 0.5), (3.0, 0.5)], false);
        assert!(!a.full);
        assert_eq!(a.free.len(), 2);
        assert!(a.locate(0.0).is_none());
        assert!(a.locate(0.69).is_none());
        assert!(a.locate(0.71).is_some());
        assert!(a.locate(3.2).is_none());
        assert!(a.locate(5.0).is_some());
        assert!(free_arcs(vec![(0.0, 4.0), (3.9, 2.5)], false).covered());
        assert!(free_arcs(vec![], false).full);
    }

    #[test]
    fn chain_of_circles_is_one_shape_with_free_sides() {
        // A wall seen as scan circles: centres 0.4 apart, keep-outs of 0.5.
        let discs: Vec<Disc> = (0..10)
            .map(|k| Disc {
                c: [k as f64 * 0.4, 0.0],
                rho: 0.5,
            })
            .collect();
        let mut s = Shapes::build(discs, 0.05, later()).expect("in time");
        assert_eq!(s.shapes, 1);
        assert!(s.bridges.is_empty());
        // the inner circles are free only above and below
        let a = &s.arcs[5];
        assert!(a.locate(std::f64::consts::FRAC_PI_2).is_some());
        assert!(a.locate(0.0).is_none());
        assert!(a.locate(std::f64::consts::PI).is_none());
        assert!(!s.segment_free([1.0, -1.0], [1.0, 1.0], [usize::MAX; 2]));
        assert!(s.segment_free([-1.0, 0.6], [5.0, 0.6], [usize::MAX; 2]));
    }

    #[test]
    fn narrow_gap_is_bridged_wide_gap_is_not() {
        let d = |x: f64| Disc { c: [x, 0.0], rho: 0.5 };
        let mut s = Shapes::build(vec![d(0.0), d(1.03)], 0.05, later()).expect("in time");
        assert_eq!(s.shapes, 1);
        assert_eq!(s.bridges.len(), 1);
        assert!(!s.segment_free([0.515, -1.0], [0.515, 1.0], [usize::MAX; 2]));
        let mut s = Shapes::build(vec![d(0.0), d(1.2)], 0.05, later()).expect("in time");
        assert_eq!(s.shapes, 2);
        assert!(s.segment_free([0.6, -1.0], [0.6, 1.0], [usize::MAX; 2]));
    }

    #[test]
    fn nested_and_identical_discs_are_covered_once() {
        let s = Shapes::build(
            vec![
                Disc {
                    c: [0.0, 0.0],
                    rho: 1.0,
                },
                Disc {
                    c: [0.2, 0.0],
                    rho: 0.3,
                },
                Disc {
                    c: [0.0, 0.0],
                    rho: 1.0,
                },
            ],
            0.05,
            later(),
        )
        .expect("in time");
        assert!(!s.arcs[0].covered());
        assert!(s.arcs[1].covered());
        assert!(s.arcs[2].covered());
        assert!(s.arcs[0].full);
    }
}
