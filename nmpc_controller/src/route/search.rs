//! The shortest route around the discs: A* over the tangent graph. A shortest path among discs
//! is made of common tangents (between two discs, from the start, to the goal) and arcs along the
//! discs it hugs. A node is a *departure*: the touching point of one tangent line on a disc, the
//! route travelling round the disc in the sense that line leaves in. From a node the route
//! either leaves along its line, arriving on the far disc (and going round it, in the sense it
//! arrived in, to that disc's next departure of that sense), or stays on the disc to its next
//! departure of the same sense — never across a blocked part of the boundary. A disc's touching
//! points are computed only when the search first arrives on it, and a line is tested for
//! visibility only when popped (lazy A*), so a request solved near the start never looks at the
//! far discs' tangents.

use super::geometry::{bitangents, dist, on_circle, point_tangent_angles, P2};
use super::shapes::{Arcs, Shapes};
use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};
use std::f64::consts::TAU;
use std::time::Instant;

const START: u32 = u32::MAX - 1;
const GOAL: u32 = u32::MAX;
const NONE: usize = usize::MAX;

/// One touching point of a tangent line on a disc.
#[derive(Debug, Clone, Copy)]
struct Entry {
    theta: f64,
    /// The other end: a disc, START or GOAL.
    partner: u32,
    /// Which of the (up to four) tangents of the pair.
    kind: u8,
    /// Leaving along the line from here travels counter-clockwise around this disc.
    leaves_ccw: bool,
    /// Free arc holding this point, and the offset from its start.
    arc: u32,
    offset: f64,
    /// The far end of the line (the partner disc's touching point, or the start / goal).
    far: P2,
}

#[derive(Debug, Default)]
struct DiscTangents {
    /// Sorted by angle (then partner, kind).
    entries: Vec<Entry>,
    /// `(partner, kind)` -> entry index, sorted.
    index: Vec<(u32, u8, u32)>,
    /// Entries the route can leave from, by sense (`[clockwise, counter-clockwise]`), in the
    /// order of `entries`.
    departures: [Vec<u32>; 2],
}

impl DiscTangents {
    fn find(&self, partner: u32, kind: u8) -> Option<usize> {
        self.index
            .binary_search_by(|e| (e.0, e.1).cmp(&(partner, kind)))
            .ok()
            .map(|k| self.index[k].2 as usize)
    }

    /// The first departure entry other than `k` met going around from entry `k` in sense `ccw`
    /// (a departure at the same angle counts as met at once).
    fn next_departure(&self, k: usize, ccw: bool) -> Option<usize> {
        let list = &self.departures[ccw as usize];
        let theta = self.entries[k].theta;
        let at = |x: u32| self.entries[x as usize].theta;
        let m = list.len();
        if m == 0 {
            return None;
        }
        let pick = |i: usize| list[i % m] as usize;
        if ccw {
            let p = list.partition_point(|&x| at(x) < theta);
            (0..m.min(2)).map(|d| pick(p + d)).find(|&x| x != k)
        } else {
            let p = list.partition_point(|&x| at(x) <= theta);
            (1..=m.min(2)).map(|d| pick(p + m - d)).find(|&x| x != k)
        }
    }
}

/// A departure node: the touching point of line `(partner, kind)` on `disc`, the route about to
/// leave along it (travelling around the disc in the sense the line leaves in), packed.
type Key = u64;
const NO_PARENT: Key = u64::MAX;

fn key(disc: u32, partner: u32, kind: u8) -> Key {
    ((disc as u64) << 32) | ((partner as u64 & 0x3fff_ffff) << 2) | kind as u64
}

fn key_disc(k: Key) -> usize {
    (k >> 32) as usize
}

/// A multiplicative hash for the packed keys (the default SipHash cost a tenth of the search).
#[derive(Default)]
struct KeyHasher(u64);

impl std::hash::Hasher for KeyHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.0 = (self.0.rotate_left(8) ^ *b as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (v ^ (v >> 29)).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
}

type KeyMap<V> = HashMap<Key, V, std::hash::BuildHasherDefault<KeyHasher>>;

/// How the route reached a departure node.
#[derive(Debug, Clone, Copy)]
enum Link {
    /// Along the disc from the previous departure node on it (not taken).
    Arc(Key),
    /// Along a line from the previous departure node (or the start) to `arrival` (an angle on
    /// this disc), then along the disc.
    Line { prev: Key, arrival: f64 },
}

#[derive(Debug, Clone, Copy)]
struct Closed {
    link: Link,
    theta: f64,
    ccw: bool,
}

#[derive(Debug, Clone, Copy)]
enum Step {
    /// Arrive along a line from `from` (on disc `from_disc`, `u32::MAX` for the start, leaving
    /// departure node `parent`) at the touching point `to` of line `(partner, kind)` on `disc`;
    /// the line is tested for visibility when popped.
    Arrive {
        disc: u32,
        partner: u32,
        kind: u8,
        parent: Key,
        from: P2,
        from_disc: u32,
        to: P2,
    },
    /// Settle the departure node at `entry` of `disc`, reached by `link`.
    Depart { disc: u32, entry: u32, link: Link },
    /// Reach the goal along a line from `from` (as for `Arrive`).
    Goal { parent: Key, from: P2, from_disc: u32 },
}

#[derive(Debug, Clone, Copy)]
struct Candidate {
    f: f64,
    g: f64,
    step: Step,
}

impl PartialEq for Candidate {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Candidate {}
impl PartialOrd for Candidate {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Candidate {
    fn cmp(&self, other: &Self) -> Ordering {
        // min-heap on f, ties: larger g first (deeper)
        other.f.total_cmp(&self.f).then(self.g.total_cmp(&other.g))
    }
}

/// Counters of one search.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SearchStats {
    /// Nodes closed.
    pub expanded: usize,
    /// Discs whose tangents were computed.
    pub discs_reached: usize,
    /// Tangent points stored.
    pub tangent_points: usize,
    /// Segments tested for visibility.
    pub visibility_tests: usize,
}

/// How the search ended without a route.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SearchFailure {
    /// Every reachable node was closed: start and goal are not connected.
    Disconnected,
    /// The deadline passed.
    DeadlinePassed,
}

/// A found route: the exact length (arcs as arcs) and its pieces.
#[derive(Debug, Clone)]
pub struct Found {
    /// Exact length of tangents and arcs (m).
    pub length_m: f64,
    /// The route as pieces: `Line(to)` or `Arc(disc, from, to, ccw)` angles.
    pub pieces: Vec<Piece>,
    /// Counters.
    pub stats: SearchStats,
}

/// One piece of a route.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Piece {
    /// Straight to this point.
    Line(P2),
    /// Along disc `0` from angle `1` to angle `2`, counter-clockwise when `3`.
    Arc(usize, f64, f64, bool),
}

fn ccw_tangent(theta: f64) -> P2 {
    let (s, c) = theta.sin_cos();
    [-s, c]
}

fn leaves_ccw(theta: f64, from: P2, to: P2) -> bool {
    let t = ccw_tangent(theta);
    (to[0] - from[0]) * t[0] + (to[1] - from[1]) * t[1] > 0.0
}

struct Search<'a> {
    shapes: &'a mut Shapes,
    start: P2,
    goal: P2,
    tangents: Vec<Option<DiscTangents>>,
    stats: SearchStats,
}

impl Search<'_> {
    fn usable(&self, i: usize) -> bool {
        !self.shapes.arcs[i].covered()
    }

    fn build(&mut self, i: usize) {
        if self.tangents[i].is_some() {
            return;
        }
        let sh = &*self.shapes;
        let di = sh.discs[i];
        let mut entries = Vec::new();
        let mut push = |theta: f64, partner: u32, kind: u8, far: P2| {
            let Some((arc, offset)) = sh.arcs[i].locate(theta) else {
                return;
            };
            let p = on_circle(di.c, di.rho, theta);
            if dist(p, far) < 1e-12 {
                return;
            }
            entries.push(Entry {
                theta: theta.rem_euclid(TAU),
                partner,
                kind,
                leaves_ccw: leaves_ccw(theta, p, far),
                arc,
                offset,
                far,
            });
        };
        for j in 0..sh.discs.len() {
            if j == i || sh.arcs[j].covered() {
                continue;
            }
            let dj = sh.discs[j];
            let (lo, hi) = (i.min(j), i.max(j));
            let (dl, dh) = (sh.discs[lo], sh.discs[hi]);
            for (kind, bt) in bitangents(dl.c, dl.rho, dh.c, dh.rho).into_iter().enumerate() {
                let Some(bt) = bt else { continue };
                let (mine, other) = if i == lo {
                    (bt.theta1, bt.theta2)
                } else {
                    (bt.theta2, bt.theta1)
                };
                if sh.arcs[j].locate(other).is_none() {
                    continue;
                }
                push(mine, j as u32, kind as u8, on_circle(dj.c, dj.rho, other));
            }
        }
        for (partner, end) in [(START, self.start), (GOAL, self.goal)] {
            if let Some(angles) = point_tangent_angles(end, di.c, di.rho) {
                for (kind, a) in angles.into_iter().enumerate() {
                    push(a, partner, kind as u8, end);
                }
            }
        }
        entries.sort_by(|a, b| {
            a.theta
                .total_cmp(&b.theta)
                .then(a.partner.cmp(&b.partner))
                .then(a.kind.cmp(&b.kind))
        });
        let mut index: Vec<(u32, u8, u32)> = entries
            .iter()
            .enumerate()
            .map(|(k, e)| (e.partner, e.kind, k as u32))
            .collect();
        index.sort_unstable();
        let departures = [false, true].map(|ccw| {
            (0..entries.len() as u32)
                .filter(|&k| {
                    let e = &entries[k as usize];
                    e.partner != START && e.leaves_ccw == ccw
                })
                .collect()
        });
        self.stats.discs_reached += 1;
        self.stats.tangent_points += entries.len();
        self.tangents[i] = Some(DiscTangents {
            entries,
            index,
            departures,
        });
    }
}

/// The angle swept going from entry `a` to entry `b` in sense `ccw`, when that arc of the disc
/// is free.
fn arc_sweep(arcs: &Arcs, a: &Entry, b: &Entry, ccw: bool) -> Option<f64> {
    let along = arcs.full
        || (a.arc == b.arc
            && if ccw {
                b.offset >= a.offset
            } else {
                b.offset <= a.offset
            });
    along.then(|| {
        if ccw {
            (b.theta - a.theta).rem_euclid(TAU)
        } else {
            (a.theta - b.theta).rem_euclid(TAU)
        }
    })
}

fn skip_of(disc: u32) -> usize {
    if disc == u32::MAX {
        NONE
    } else {
        disc as usize
    }
}

/// The shortest route from `start` to `goal` around `shapes` (both ends outside every disc).
pub fn shortest_route(shapes: &mut Shapes, start: P2, goal: P2, deadline: Instant) -> Result<Found, SearchFailure> {
    let n = shapes.discs.len();
    let mut s = Search {
        shapes,
        start,
        goal,
        tangents: (0..n).map(|_| None).collect(),
        stats: SearchStats::default(),
    };
    let mut heap = BinaryHeap::new();
    let mut closed: KeyMap<Closed> = KeyMap::default();
    let sg = dist(start, goal);
    heap.push(Candidate {
        f: sg,
        g: sg,
        step: Step::Goal {
            parent: NO_PARENT,
            from: start,
            from_disc: u32::MAX,
        },
    });
    for i in 0..n {
        if !s.usable(i) {
            continue;
        }
        let d = s.shapes.discs[i];
        let Some(angles) = point_tangent_angles(start, d.c, d.rho) else {
            continue;
        };
        for (kind, a) in angles.into_iter().enumerate() {
            if s.shapes.arcs[i].locate(a).is_none() {
                continue;
            }
            let p = on_circle(d.c, d.rho, a);
            let g = dist(start, p);
            heap.push(Candidate {
                f: g + dist(p, goal),
                g,
                step: Step::Arrive {
                    disc: i as u32,
                    partner: START,
                    kind: kind as u8,
                    parent: NO_PARENT,
                    from: start,
                    from_disc: u32::MAX,
                    to: p,
                },
            });
        }
    }
    let mut pops = 0usize;
    while let Some(c) = heap.pop() {
        pops += 1;
        if pops.is_multiple_of(256) && Instant::now() > deadline {
            return Err(SearchFailure::DeadlinePassed);
        }
        let (i, k, link) = match c.step {
            Step::Goal {
                parent,
                from,
                from_disc,
            } => {
                s.stats.visibility_tests += 1;
                if !s.shapes.segment_free(from, goal, [skip_of(from_disc), NONE]) {
                    continue;
                }
                s.stats.expanded = closed.len();
                return Ok(Found {
                    length_m: c.g,
                    pieces: pieces(&closed, parent, goal, &s),
                    stats: s.stats,
                });
            }
            Step::Arrive {
                disc,
                partner,
                kind,
                parent,
                from,
                from_disc,
                to,
            } => {
                let j = disc as usize;
                s.stats.visibility_tests += 1;
                if !s.shapes.segment_free(from, to, [skip_of(from_disc), j]) {
                    continue;
                }
                s.build(j);
                let Some(t) = s.tangents[j].as_ref() else { continue };
                let Some(e) = t.find(partner, kind) else { continue };
                // Arrived travelling in the sense opposite to the line's own departure: go
                // round in that sense to the first place to leave from.
                let ccw = !t.entries[e].leaves_ccw;
                let Some(k) = t.next_departure(e, ccw) else { continue };
                let (ea, ek) = (t.entries[e], t.entries[k]);
                let Some(sweep) = arc_sweep(&s.shapes.arcs[j], &ea, &ek, ccw) else {
                    continue;
                };
                if closed.contains_key(&key(disc, ek.partner, ek.kind)) {
                    continue;
                }
                let d = s.shapes.discs[j];
                let g = c.g + d.rho * sweep;
                heap.push(Candidate {
                    f: g + dist(on_circle(d.c, d.rho, ek.theta), goal),
                    g,
                    step: Step::Depart {
                        disc,
                        entry: k as u32,
                        link: Link::Line {
                            prev: parent,
                            arrival: ea.theta,
                        },
                    },
                });
                continue;
            }
            Step::Depart { disc, entry, link } => (disc as usize, entry as usize, link),
        };
        let Some(t) = s.tangents[i].as_ref() else { continue };
        let e = t.entries[k];
        let node = key(i as u32, e.partner, e.kind);
        if closed.contains_key(&node) {
            continue;
        }
        closed.insert(
            node,
            Closed {
                link,
                theta: e.theta,
                ccw: e.leaves_ccw,
            },
        );
        let d = s.shapes.discs[i];
        let p = on_circle(d.c, d.rho, e.theta);
        // Leave along the line ...
        let g = c.g + dist(p, e.far);
        let step = if e.partner == GOAL {
            Step::Goal {
                parent: node,
                from: p,
                from_disc: i as u32,
            }
        } else {
            Step::Arrive {
                disc: e.partner,
                partner: i as u32,
                kind: e.kind,
                parent: node,
                from: p,
                from_disc: i as u32,
                to: e.far,
            }
        };
        heap.push(Candidate {
            f: g + dist(e.far, goal),
            g,
            step,
        });
        // ... or stay on the disc to the next departure in the same sense.
        if let Some(k2) = t.next_departure(k, e.leaves_ccw) {
            let e2 = t.entries[k2];
            if let Some(sweep) = arc_sweep(&s.shapes.arcs[i], &e, &e2, e.leaves_ccw) {
                if !closed.contains_key(&key(i as u32, e2.partner, e2.kind)) {
                    let g = c.g + d.rho * sweep;
                    heap.push(Candidate {
                        f: g + dist(on_circle(d.c, d.rho, e2.theta), goal),
                        g,
                        step: Step::Depart {
                            disc: i as u32,
                            entry: k2 as u32,
                            link: Link::Arc(node),
                        },
                    });
                }
            }
        }
    }
    Err(SearchFailure::Disconnected)
}

/// The route's pieces from the start, back-tracked from the departure node `last` (or the start).
fn pieces(closed: &KeyMap<Closed>, last: Key, goal: P2, s: &Search<'_>) -> Vec<Piece> {
    let mut rev = vec![Piece::Line(goal)];
    let mut cur = last;
    while cur != NO_PARENT {
        let Some(c) = closed.get(&cur) else { break };
        let i = key_disc(cur);
        match c.link {
            Link::Arc(prev) => {
                let from = closed.get(&prev).map_or(c.theta, |p| p.theta);
                rev.push(Piece::Arc(i, from, c.theta, c.ccw));
                cur = prev;
            }
            Link::Line { prev, arrival } => {
                let d = s.shapes.discs[i];
                rev.push(Piece::Arc(i, arrival, c.theta, c.ccw));
                rev.push(Piece::Line(on_circle(d.c, d.rho, arrival)));
                cur = prev;
            }
        }
    }
    rev.reverse();
    rev
}
