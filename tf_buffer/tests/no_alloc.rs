//! Lookups allocate nothing in steady state: a counting global allocator watches lookups on the
//! bench's 5-frame chain with 100-sample histories (interpolated, latest, via a common ancestor,
//! with a tolerance hold, `can_transform`) after a warm-up. Only failures allocate (their
//! messages name frames).

#[path = "../benches/lookup.rs"]
#[allow(
    dead_code,
    reason = "the shared counting allocator has helpers this test does not use"
)]
mod lookup_bench;

/// The thread-local counting allocator of bt_runtime's no-allocation tests (one definition).
#[path = "../../bt_runtime/tests/common/counting_alloc.rs"]
mod counting_alloc;

use counting_alloc::allocations_during;
use tf_buffer::{LookupOptions, Time};

#[global_allocator]
static GLOBAL: counting_alloc::CountingAlloc = counting_alloc::CountingAlloc;

#[test]
fn steady_state_lookups_allocate_nothing() {
    let tf = lookup_bench::chain_buffer();
    let times = lookup_bench::query_times(500);
    let newest = Time::from_secs_f64((lookup_bench::SAMPLES - 1) as f64 * lookup_bench::PERIOD_S).unwrap();
    let held = Time::from_nanos(newest.as_nanos() + 10_000_000);
    let tolerance = LookupOptions::with_tolerance(0.05);
    let mut checksum = 0.0;
    let mut run = || {
        for at in &times {
            checksum += tf
                .lookup_transform("map", "laser", *at)
                .unwrap()
                .transform
                .translation
                .x;
            checksum += tf
                .lookup_transform("laser", "odom", *at)
                .unwrap()
                .transform
                .translation
                .y;
        }
        checksum += tf
            .lookup_transform("/map", "laser", Time::LATEST)
            .unwrap()
            .stamp
            .as_secs_f64();
        checksum += tf
            .lookup_transform_with("map", "laser", held, &tolerance)
            .unwrap()
            .held_s;
        assert!(tf.can_transform("base_link", "laser_mount", newest));
        assert!(tf.latest_common_time("map", "laser").is_ok());
    };
    run(); // warm-up (the first leading-slash name is kept once)
           // the counter works (this allocates) ...
    assert!(allocations_during(|| drop(std::hint::black_box(vec![1u8; 4]))) >= 1);
    // ... and the lookups do not
    let n = allocations_during(&mut run);
    assert_eq!(n, 0, "{n} allocations in {} lookups", 2 * times.len() + 2);
    assert!(checksum.is_finite());
}
