//! Properties over random trees and histories: a lookup and its reverse compose to the identity;
//! lookups compose through any intermediate frame; a chain is the product of its edges;
//! interpolation hits its samples and moves at constant speed in between; the insertion order
//! of samples does not matter.

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

use proptest::prelude::*;
use tf_buffer::nalgebra::{Isometry3, Translation3, UnitQuaternion};
use tf_buffer::{planar, yaw_rad, TfBuffer, Time};

const TOL: f64 = 1e-8;

fn close(a: &Isometry3<f64>, b: &Isometry3<f64>) -> bool {
    (a.translation.vector - b.translation.vector).norm() < TOL && a.rotation.angle_to(&b.rotation) < TOL
}

fn iso() -> impl Strategy<Value = Isometry3<f64>> {
    (prop::array::uniform3(-5.0..5.0f64), prop::array::uniform3(-3.2..3.2f64)).prop_map(|(t, [r, p, y])| {
        Isometry3::from_parts(
            Translation3::new(t[0], t[1], t[2]),
            UnitQuaternion::from_euler_angles(r, p, y),
        )
    })
}

fn name(i: usize) -> String {
    format!("f{i}")
}

fn secs(s: f64) -> Time {
    Time::from_secs_f64(s).unwrap()
}

/// A random tree: frame `i > 0` has a parent among `0..i`; each edge static, or dynamic with
/// samples at 0 s, 1 s and up to two stamps between, so every time in [0, 1] s has data.
#[derive(Debug, Clone)]
struct Tree {
    parents: Vec<usize>,
    edges: Vec<(bool, Samples)>,
}

/// An edge's samples: (stamp in s, transform).
type Samples = Vec<(f64, Isometry3<f64>)>;

fn tree() -> impl Strategy<Value = Tree> {
    (2usize..8)
        .prop_flat_map(|n| {
            let parents: Vec<_> = (1..n).map(|i| (0..i).boxed()).collect();
            let edges = prop::collection::vec(
                (
                    any::<bool>(),
                    prop::collection::vec((0.01..0.99f64, iso()), 0..3),
                    iso(),
                    iso(),
                ),
                n - 1,
            );
            (parents, edges)
        })
        .prop_map(|(parents, edges)| Tree {
            parents,
            edges: edges
                .into_iter()
                .map(|(is_static, mid, first, last)| {
                    let mut samples = vec![(0.0, first), (1.0, last)];
                    samples.extend(mid);
                    (is_static, samples)
                })
                .collect(),
        })
}

impl Tree {
    fn frames(&self) -> usize {
        self.parents.len() + 1
    }

    fn buffer(&self) -> TfBuffer {
        let mut tf = TfBuffer::default();
        for (i, (is_static, samples)) in self.edges.iter().enumerate() {
            let (parent, child) = (name(self.parents[i]), name(i + 1));
            let samples = if *is_static { &samples[..1] } else { &samples[..] };
            for (s, iso) in samples {
                tf.set_transform(&parent, &child, secs(*s), *iso, "prop", *is_static)
                    .unwrap();
            }
        }
        tf
    }
}

proptest! {
    #[test]
    fn a_lookup_and_its_reverse_compose_to_the_identity(tree in tree(), a in 0usize..8, b in 0usize..8, s in 0.0..1.0f64) {
        let (a, b) = (name(a % tree.frames()), name(b % tree.frames()));
        let tf = tree.buffer();
        let ab = tf.lookup_transform(&a, &b, secs(s)).unwrap();
        let ba = tf.lookup_transform(&b, &a, secs(s)).unwrap();
        prop_assert!(close(&(ab.transform * ba.transform), &Isometry3::identity()));
    }

    #[test]
    fn lookups_compose_through_any_third_frame(
        tree in tree(), a in 0usize..8, b in 0usize..8, c in 0usize..8, s in 0.0..1.0f64
    ) {
        let n = tree.frames();
        let (a, b, c) = (name(a % n), name(b % n), name(c % n));
        let tf = tree.buffer();
        let at = |x: &str, y: &str| tf.lookup_transform(x, y, secs(s)).unwrap().transform;
        prop_assert!(close(&at(&a, &c), &(at(&a, &b) * at(&b, &c))));
    }

    #[test]
    fn a_chain_is_the_product_of_its_edges(edges in prop::collection::vec(iso(), 1..8), s in 0.0..5.0f64) {
        let mut tf = TfBuffer::default();
        for (i, e) in edges.iter().enumerate() {
            tf.set_transform(&name(i), &name(i + 1), secs(0.0), *e, "prop", true).unwrap();
        }
        let product = edges.iter().fold(Isometry3::identity(), |acc, e| acc * e);
        let root_from_leaf = tf.lookup_transform(&name(0), &name(edges.len()), secs(s)).unwrap();
        prop_assert!(close(&root_from_leaf.transform, &product));
    }

    #[test]
    fn interpolation_hits_the_samples_and_moves_at_constant_speed(
        a in iso(), b in iso(), s0 in -100.0..100.0f64, dt in 0.001..5.0f64, r in 0.0..1.0f64
    ) {
        let mut tf = TfBuffer::default();
        tf.set_transform("p", "c", secs(s0), a, "prop", false).unwrap();
        tf.set_transform("p", "c", secs(s0 + dt), b, "prop", false).unwrap();
        let (t0, t1) = (secs(s0), secs(s0 + dt));
        prop_assert!(close(&tf.lookup_transform("p", "c", t0).unwrap().transform, &a));
        prop_assert!(close(&tf.lookup_transform("p", "c", t1).unwrap().transform, &b));
        // the ratio the buffer sees, from the integer-nanosecond stamps
        let tm = Time::from_nanos(t0.as_nanos() + ((t1.as_nanos() - t0.as_nanos()) as f64 * r) as i64);
        let ratio = (tm.as_nanos() - t0.as_nanos()) as f64 / (t1.as_nanos() - t0.as_nanos()) as f64;
        let m = tf.lookup_transform("p", "c", tm).unwrap().transform;
        let lerp = a.translation.vector * (1.0 - ratio) + b.translation.vector * ratio;
        prop_assert!((m.translation.vector - lerp).norm() < TOL);
        let total = a.rotation.angle_to(&b.rotation);
        prop_assert!((a.rotation.angle_to(&m.rotation) - ratio * total).abs() < 1e-7);
        prop_assert!((m.rotation.angle_to(&b.rotation) - (1.0 - ratio) * total).abs() < 1e-7);
    }

    #[test]
    fn planar_yaw_is_interpolated_the_short_way(y0 in -3.1..3.1f64, y1 in -3.1..3.1f64, r in 0.0..1.0f64) {
        let mut tf = TfBuffer::default();
        tf.set_transform("odom", "base", secs(1.0), planar(0.0, 0.0, y0), "prop", false).unwrap();
        tf.set_transform("odom", "base", secs(2.0), planar(0.0, 0.0, y1), "prop", false).unwrap();
        let yaw = yaw_rad(&tf.lookup_transform("odom", "base", secs(1.0 + r)).unwrap().transform.rotation);
        let mut d = y1 - y0;
        if d > std::f64::consts::PI { d -= std::f64::consts::TAU }
        if d < -std::f64::consts::PI { d += std::f64::consts::TAU }
        let expected = y0 + r * d;
        let err = (yaw - expected).rem_euclid(std::f64::consts::TAU);
        prop_assert!(err.min(std::f64::consts::TAU - err) < 1e-7, "yaw {yaw} expected {expected}");
    }

    #[test]
    fn the_order_samples_arrive_in_does_not_matter(
        samples in prop::collection::vec((0.0..5.0f64, iso()), 2..12),
        order in any::<u64>(),
        q in 0.0..1.0f64,
    ) {
        // distinct stamps (a repeated stamp is last-writer-wins, so order would matter there)
        let mut samples = samples;
        samples.sort_by(|x, y| x.0.total_cmp(&y.0));
        samples.dedup_by(|x, y| (x.0 - y.0).abs() < 1e-6);
        let mut shuffled = samples.clone();
        let mut state = order | 1;
        for i in (1..shuffled.len()).rev() {
            state ^= state << 13; state ^= state >> 7; state ^= state << 17;
            shuffled.swap(i, (state % (i as u64 + 1)) as usize);
        }
        let fill = |list: &[(f64, Isometry3<f64>)]| {
            let mut tf = TfBuffer::default();
            for (s, iso) in list {
                tf.set_transform("p", "c", secs(*s), *iso, "prop", false).unwrap();
            }
            tf
        };
        let (sorted, arrived) = (fill(&samples), fill(&shuffled));
        let (lo, hi) = (samples[0].0, samples[samples.len() - 1].0);
        let at = secs(lo + q * (hi - lo));
        let x = sorted.lookup_transform("p", "c", at).unwrap().transform;
        let y = arrived.lookup_transform("p", "c", at).unwrap().transform;
        prop_assert!(close(&x, &y));
    }
}
