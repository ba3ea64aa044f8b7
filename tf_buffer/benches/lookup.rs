//! Benchmark: lookups on a 5-frame chain (map -> odom -> base_link -> laser_mount -> laser, every
//! edge dynamic with a 100-sample history), interpolated and latest, against the arithmetic floor
//! measured in the same run (interpolating the four edges' bracketing samples, already found, and
//! composing them); prints the ratios. `tests/no_alloc.rs` reuses the fixture.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::time::Instant;
use tf_buffer::nalgebra::Isometry3;
use tf_buffer::{interpolate, planar, TfBuffer, Time};

/// The chain's frames, root first.
pub const CHAIN: [&str; 5] = ["map", "odom", "base_link", "laser_mount", "laser"];
/// Samples per edge.
pub const SAMPLES: usize = 100;
/// Sample period (s): 100 samples span 1.98 s.
pub const PERIOD_S: f64 = 0.02;

/// Edge `i` (parent `CHAIN[i]`, child `CHAIN[i + 1]`) at sample `k`.
pub fn edge_sample(i: usize, k: usize) -> Isometry3<f64> {
    let (i, k) = (i as f64, k as f64);
    planar(0.1 * k + i, 0.05 * k * i, 0.01 * k + 0.3 * i)
}

/// The buffer holding the chain, stamps `k * PERIOD_S` for `k` in `0..SAMPLES`.
pub fn chain_buffer() -> TfBuffer {
    let mut tf = TfBuffer::default();
    for k in 0..SAMPLES {
        let stamp = Time::from_secs_f64(k as f64 * PERIOD_S).expect("finite");
        for i in 0..CHAIN.len() - 1 {
            tf.set_transform(CHAIN[i], CHAIN[i + 1], stamp, edge_sample(i, k), "bench", false)
                .expect("valid transform");
        }
    }
    tf
}

/// Query times strictly inside the history (between samples), cycling.
pub fn query_times(n: usize) -> Vec<Time> {
    (0..n)
        .map(|j| Time::from_secs_f64(0.013 + (j % 97) as f64 * PERIOD_S).expect("finite"))
        .collect()
}

/// The floor: interpolate each edge between its two known samples and compose.
fn floor(pairs: &[(Isometry3<f64>, Isometry3<f64>); 4], ratio: f64) -> Isometry3<f64> {
    let mut acc = Isometry3::identity();
    for (a, b) in pairs.iter().rev() {
        acc = interpolate(a, b, ratio) * acc;
    }
    acc
}

fn bench(c: &mut Criterion) {
    let tf = chain_buffer();
    let times = query_times(1000);
    let pairs: [(Isometry3<f64>, Isometry3<f64>); 4] =
        std::array::from_fn(|i| (edge_sample(i, 40), edge_sample(i, 41)));
    let mut j = 0;
    c.bench_function("tf_buffer/lookup_5_frames_interpolated", |b| {
        b.iter(|| {
            j = (j + 1) % times.len();
            black_box(
                tf.lookup_transform(black_box("map"), black_box("laser"), times[j])
                    .expect("chain"),
            )
        })
    });
    c.bench_function("tf_buffer/lookup_5_frames_latest", |b| {
        b.iter(|| {
            black_box(
                tf.lookup_transform(black_box("map"), black_box("laser"), Time::LATEST)
                    .expect("chain"),
            )
        })
    });
    c.bench_function("tf_buffer/lookup_siblings_via_ancestor", |b| {
        b.iter(|| {
            j = (j + 1) % times.len();
            black_box(
                tf.lookup_transform(black_box("laser"), black_box("odom"), times[j])
                    .expect("chain"),
            )
        })
    });
    c.bench_function("floor/interpolate_and_compose_4_edges", |b| {
        b.iter(|| black_box(floor(black_box(&pairs), black_box(0.65))))
    });

    // the ratios, timed here the same way for each
    let n = 200_000;
    let time_per = |f: &mut dyn FnMut(usize)| {
        let t0 = Instant::now();
        for k in 0..n {
            f(k);
        }
        t0.elapsed().as_secs_f64() / n as f64
    };
    let t_interp = time_per(&mut |k| {
        black_box(
            tf.lookup_transform("map", "laser", times[k % times.len()])
                .expect("chain"),
        );
    });
    let t_latest = time_per(&mut |_| {
        black_box(tf.lookup_transform("map", "laser", Time::LATEST).expect("chain"));
    });
    let t_floor = time_per(&mut |k| {
        black_box(floor(black_box(&pairs), (k % 97) as f64 / 97.0));
    });
    println!(
        "5-frame chain, {SAMPLES}-sample histories: lookup interpolated {:.0} ns, latest {:.0} ns; \
         floor (interpolate + compose 4 edges, samples given) {:.0} ns; ratios interpolated/floor {:.2}, \
         latest/floor {:.2}",
        t_interp * 1e9,
        t_latest * 1e9,
        t_floor * 1e9,
        t_interp / t_floor,
        t_latest / t_floor
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
