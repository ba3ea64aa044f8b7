//! One edge's data (tf2's `TimeCache` / `StaticCache`): a static sample valid at all times, or a
//! stamp-sorted history kept `cache_time_s` behind its newest sample.

use crate::buffer::Stored;
use crate::error::ExtrapolationDirection;
use crate::time::Time;
use crate::transform::interpolate;
use nalgebra::Isometry3;
use std::collections::VecDeque;

/// Index of a frame in the buffer's frame table.
pub(crate) type FrameId = u32;

/// One stored transform: the child's pose in `parent` at `stamp`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sample {
    pub stamp: Time,
    pub parent: FrameId,
    pub transform: Isometry3<f64>,
}

/// An edge's data.
#[derive(Debug, Clone)]
pub(crate) enum History {
    /// Valid at every time (from `/tf_static`); a new one replaces it.
    Static(Sample),
    /// A history in stamp order.
    Dynamic(Dynamic),
}

/// A dynamic edge's samples: sorted by stamp, oldest first, never empty, stamps unique; and how
/// many neighbouring pairs differ in parent (zero for nearly every edge, which lets a walk
/// find the parent without a search).
#[derive(Debug, Clone)]
pub(crate) struct Dynamic {
    samples: VecDeque<Sample>,
    parent_changes: usize,
}

impl Dynamic {
    /// Whether samples `i` and `i + 1` (both present) differ in parent.
    fn change_at(&self, i: usize) -> usize {
        usize::from(self.samples[i].parent != self.samples[i + 1].parent)
    }

    /// The parent-change count of the pairs around index `i` (those present).
    fn changes_around(&self, i: usize) -> usize {
        let n = self.samples.len();
        let before = if i > 0 && i < n { self.change_at(i - 1) } else { 0 };
        let after = if i + 1 < n { self.change_at(i) } else { 0 };
        before + after
    }
}

/// What an edge holds for a requested time.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Found<'a> {
    /// One sample answers (exact stamp, static, latest, or the newest held within the
    /// tolerance, `held_ns` behind the requested time).
    One(&'a Sample, i64),
    /// The time falls strictly between two samples, at `ratio` in (0, 1) from the first.
    Two(&'a Sample, &'a Sample, f64),
    /// No data at the time.
    Miss(Miss),
}

/// An edge without data at a time (child and parent names are filled in by the buffer).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Miss {
    pub direction: ExtrapolationDirection,
    pub requested: Time,
    pub earliest: Time,
    pub latest: Time,
}

impl History {
    /// A new history holding one sample.
    pub fn new(sample: Sample, is_static: bool) -> History {
        if is_static {
            History::Static(sample)
        } else {
            History::Dynamic(Dynamic {
                samples: VecDeque::from([sample]),
                parent_changes: 0,
            })
        }
    }

    pub fn is_static(&self) -> bool {
        matches!(self, History::Static(_))
    }

    /// The newest sample.
    pub fn latest(&self) -> &Sample {
        match self {
            History::Static(s) => s,
            // never empty: created with one sample, pruning keeps the newest
            History::Dynamic(d) => &d.samples[d.samples.len() - 1],
        }
    }

    /// The oldest sample.
    pub fn oldest(&self) -> &Sample {
        match self {
            History::Static(s) => s,
            History::Dynamic(d) => &d.samples[0],
        }
    }

    /// Number of samples held.
    pub fn len(&self) -> usize {
        match self {
            History::Static(_) => 1,
            History::Dynamic(d) => d.samples.len(),
        }
    }

    /// The oldest stamp a new sample may carry, `cache_ns` behind the newest (`None` for a
    /// static edge).
    pub fn oldest_accepted(&self, cache_ns: i64) -> Option<Time> {
        match self {
            History::Static(_) => None,
            History::Dynamic(_) => Some(self.latest().stamp.plus_nanos(-cache_ns)),
        }
    }

    /// Stores a sample (caller checked it against [`History::oldest_accepted`]): a static edge
    /// is replaced; a dynamic one gets it in stamp order (a sample at a stored stamp replaces
    /// that one: last writer wins), then drops what is more than `cache_ns` older than its
    /// newest sample. Says whether it added or replaced.
    pub fn insert(&mut self, sample: Sample, cache_ns: i64) -> Stored {
        match self {
            History::Static(s) => {
                *s = sample;
                Stored::Added
            }
            History::Dynamic(d) => {
                let at = d.samples.partition_point(|s| s.stamp < sample.stamp);
                let outcome = if d.samples.get(at).is_some_and(|s| s.stamp == sample.stamp) {
                    d.parent_changes -= d.changes_around(at);
                    d.samples[at] = sample;
                    d.parent_changes += d.changes_around(at);
                    Stored::ReplacedStamp
                } else {
                    // the pair (at - 1, at) is split by the new sample
                    if at > 0 && at < d.samples.len() {
                        d.parent_changes -= d.change_at(at - 1);
                    }
                    d.samples.insert(at, sample);
                    d.parent_changes += d.changes_around(at);
                    Stored::Added
                };
                let keep_from = d.samples[d.samples.len() - 1].stamp.plus_nanos(-cache_ns);
                while d.samples.len() > 1 && d.samples[0].stamp < keep_from {
                    d.parent_changes -= d.change_at(0);
                    d.samples.pop_front();
                }
                outcome
            }
        }
    }

    /// The samples that answer for `time`: [`Time::LATEST`] gives the newest; a time after the
    /// newest sample by at most `hold_ns` gives the newest (held); no extrapolation otherwise.
    pub fn find(&self, time: Time, hold_ns: i64) -> Found<'_> {
        let d = match self {
            History::Static(s) => return Found::One(s, 0),
            History::Dynamic(d) => &d.samples,
        };
        let (first, last) = (&d[0], &d[d.len() - 1]);
        if time.is_latest() || time == last.stamp {
            return Found::One(last, 0);
        }
        let miss = |direction| {
            Found::Miss(Miss {
                direction,
                requested: time,
                earliest: first.stamp,
                latest: last.stamp,
            })
        };
        if time > last.stamp {
            let behind = time.nanos_since(last.stamp);
            return if behind <= hold_ns {
                Found::One(last, behind)
            } else {
                miss(ExtrapolationDirection::Future)
            };
        }
        if time < first.stamp {
            return miss(ExtrapolationDirection::Past);
        }
        // first.stamp <= time < last.stamp: `after` is in 1..len
        let after = d.partition_point(|s| s.stamp <= time);
        let (a, b) = (&d[after - 1], &d[after]);
        if a.stamp == time {
            return Found::One(a, 0);
        }
        let ratio = time.nanos_since(a.stamp) as f64 / b.stamp.nanos_since(a.stamp) as f64;
        Found::Two(a, b, ratio)
    }
}

impl History {
    /// The parent at `time` (as [`History::find`] would give it), without a search when the
    /// edge never changed parent.
    pub fn parent_at(&self, time: Time, hold_ns: i64) -> Result<FrameId, Miss> {
        match self {
            History::Dynamic(d) if d.parent_changes == 0 => {
                let (first, last) = (&d.samples[0], &d.samples[d.samples.len() - 1]);
                let direction = if time.is_latest() || (time >= first.stamp && time <= last.stamp) {
                    return Ok(last.parent);
                } else if time > last.stamp {
                    if time.nanos_since(last.stamp) <= hold_ns {
                        return Ok(last.parent);
                    }
                    ExtrapolationDirection::Future
                } else {
                    ExtrapolationDirection::Past
                };
                Err(Miss {
                    direction,
                    requested: time,
                    earliest: first.stamp,
                    latest: last.stamp,
                })
            }
            _ => self.find(time, hold_ns).parent(),
        }
    }
}

impl Found<'_> {
    /// The parent at the time (the older sample's, when the parent changed in between: tf2's
    /// rule), or the miss.
    pub fn parent(&self) -> Result<FrameId, Miss> {
        match self {
            Found::One(s, _) | Found::Two(s, _, _) => Ok(s.parent),
            Found::Miss(m) => Err(*m),
        }
    }

    /// The transform at the time and how long (ns) the sample was held past its stamp:
    /// interpolated between two samples of one parent, else the older sample as is.
    pub fn transform(&self) -> Result<(Isometry3<f64>, i64), Miss> {
        match self {
            Found::One(s, held) => Ok((s.transform, *held)),
            Found::Two(a, b, ratio) if a.parent == b.parent => Ok((interpolate(&a.transform, &b.transform, *ratio), 0)),
            Found::Two(a, _, _) => Ok((a.transform, 0)),
            Found::Miss(m) => Err(*m),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::transform::planar;

    fn sample(stamp_s: i64, x_m: f64) -> Sample {
        Sample {
            stamp: Time::from_nanos(stamp_s * 1_000_000_000),
            parent: 0,
            transform: planar(x_m, 0.0, 0.0),
        }
    }

    fn stamps(h: &History) -> Vec<i64> {
        match h {
            History::Dynamic(d) => d.samples.iter().map(|s| s.stamp.as_nanos() / 1_000_000_000).collect(),
            History::Static(s) => vec![s.stamp.as_nanos()],
        }
    }

    /// The kept count against a recount.
    fn changes_are_counted(h: &History) -> bool {
        match h {
            History::Dynamic(d) => {
                let recount = (0..d.samples.len() - 1).map(|i| d.change_at(i)).sum::<usize>();
                recount == d.parent_changes
            }
            History::Static(_) => true,
        }
    }

    #[test]
    fn parent_changes_stay_counted_through_inserts_replacements_and_pruning() {
        // a small deterministic generator: stamps 0..40 s, parents 0..3, cache 10 s
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = |m: u64| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state % m
        };
        let mut h = History::new(sample(0, 0.0), false);
        for _ in 0..2000 {
            let mut s = sample(next(40) as i64, 0.0);
            s.parent = next(3) as FrameId;
            if h.oldest_accepted(10_000_000_000).is_some_and(|o| s.stamp >= o) {
                h.insert(s, 10_000_000_000);
            }
            assert!(changes_are_counted(&h), "{h:?}");
            // the shortcut and the search agree on the parent
            for q in 0..45 {
                let t = Time::from_nanos(q * 1_000_000_000 + 500_000_000);
                let by_search = h.find(t, 0).parent().map_err(|m| m.direction);
                assert_eq!(h.parent_at(t, 0).map_err(|m| m.direction), by_search);
            }
        }
    }

    #[test]
    fn out_of_order_samples_are_sorted_a_repeated_stamp_replaced_and_old_ones_pruned() {
        let cache = 10_000_000_000;
        let mut h = History::new(sample(5, 5.0), false);
        for s in [3, 8, 4, 6] {
            h.insert(sample(s, s as f64), cache);
        }
        assert_eq!(stamps(&h), vec![3, 4, 5, 6, 8]);
        assert_eq!(h.insert(sample(6, 60.0), cache), Stored::ReplacedStamp);
        assert_eq!(stamps(&h), vec![3, 4, 5, 6, 8]);
        assert_eq!(
            h.find(Time::from_nanos(6_000_000_000), 0)
                .transform()
                .unwrap()
                .0
                .translation
                .x,
            60.0
        );
        // newest 15: keep >= 5
        h.insert(sample(15, 15.0), cache);
        assert_eq!(stamps(&h), vec![5, 6, 8, 15]);
        assert_eq!(h.oldest_accepted(cache), Some(Time::from_nanos(5_000_000_000)));
    }

    #[test]
    fn find_interpolates_holds_within_tolerance_and_reports_misses() {
        let mut h = History::new(sample(2, 2.0), false);
        h.insert(sample(4, 4.0), 10_000_000_000);
        let at = |s: f64, hold| h.find(Time::from_secs_f64(s).unwrap(), hold);
        let x = |f: Found| f.transform().map(|(t, held)| (t.translation.x, held));
        assert_eq!(x(at(3.0, 0)).unwrap(), (3.0, 0));
        assert_eq!(x(at(2.0, 0)).unwrap(), (2.0, 0));
        assert_eq!(x(at(4.0, 0)).unwrap(), (4.0, 0));
        assert_eq!(x(at(0.0, 0)).unwrap(), (4.0, 0), "zero = latest");
        assert_eq!(x(at(4.5, 500_000_000)).unwrap(), (4.0, 500_000_000));
        let m = x(at(4.5, 499_999_999)).unwrap_err();
        assert_eq!(m.direction, ExtrapolationDirection::Future);
        assert_eq!(
            (m.earliest.as_nanos(), m.latest.as_nanos()),
            (2_000_000_000, 4_000_000_000)
        );
        assert_eq!(
            x(at(1.0, i64::MAX)).unwrap_err().direction,
            ExtrapolationDirection::Past
        );
        let s = History::new(sample(2, 7.0), true);
        assert_eq!(
            x(s.find(Time::from_nanos(-5), 0)).unwrap(),
            (7.0, 0),
            "static: any time"
        );
    }
}
