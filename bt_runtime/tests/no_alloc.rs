//! The tick allocates nothing in steady state, on every tree shape of the speed comparison
//! (`bench/bt_trees/`: wide mixed, 200-deep decorators, 200 scripts, a Nav2-style navigation
//! tree) and on the 1,000-node mixed tree with stateful actions: a counting global allocator
//! watches 200 ticks of each after a warm-up.

#[path = "../benches/mixed_tree.rs"]
mod mixed_tree;

#[path = "common/counting_alloc.rs"]
mod counting_alloc;

use bt_runtime::{Factory, NodeStatus, Tree};
use counting_alloc::allocations_during;

#[global_allocator]
static GLOBAL: counting_alloc::CountingAlloc = counting_alloc::CountingAlloc;

/// Ticks `tree` 50 times, then asserts 200 more ticks allocate nothing; returns the node ticks
/// per tree tick and the statuses seen.
fn assert_steady_state_allocates_nothing(name: &str, tree: &mut Tree) -> (u64, Vec<NodeStatus>) {
    let mut statuses = Vec::new();
    for _ in 0..50 {
        let s = tree.tick_once().unwrap_or_else(|e| panic!("{name}: {e}"));
        if !statuses.contains(&s) {
            statuses.push(s);
        }
    }
    let before = tree.node_ticks();
    let allocs = allocations_during(|| {
        for _ in 0..200 {
            let _ = tree.tick_once();
        }
    });
    assert_eq!(allocs, 0, "{name}: allocations during 200 steady-state ticks");
    ((tree.node_ticks() - before) / 200, statuses)
}

#[test]
fn the_allocation_counter_counts() {
    let n = allocations_during(|| {
        let v = std::hint::black_box(vec![1u8; 16]);
        assert_eq!(v.len(), 16);
    });
    assert!(n >= 1);
}

#[test]
fn steady_state_tick_allocates_nothing_on_the_mixed_tree() {
    let f = mixed_tree::factory();
    let (xml, nodes) = mixed_tree::mixed_tree_xml(1000);
    assert!(nodes >= 1000);
    let mut tree = f.create_tree_from_text(&xml, None).unwrap();
    let (per_tick, statuses) = assert_steady_state_allocates_nothing("mixed", &mut tree);
    assert!(
        per_tick >= 150,
        "the tree does real work each tick ({per_tick} node ticks)"
    );
    let counter: i64 = tree.get("counter").unwrap();
    assert!(counter > 0, "the scripts ran");
    assert!(statuses.contains(&NodeStatus::Running));
}

#[test]
fn steady_state_tick_allocates_nothing_on_every_benchmark_shape() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../bench/bt_trees");
    for (name, min_visits) in [
        ("wide_mixed", 800),
        ("deep_decorators", 201),
        ("scripts", 202),
        ("nav2_navigate", 25),
    ] {
        let xml = std::fs::read_to_string(dir.join(format!("{name}.xml"))).expect("bench tree");
        let mut tree = Factory::new().create_tree_from_text(&xml, None).expect("loads");
        let (per_tick, statuses) = assert_steady_state_allocates_nothing(name, &mut tree);
        assert_eq!(statuses, [NodeStatus::Success], "{name}: every tick succeeds");
        assert!(per_tick >= min_visits, "{name}: {per_tick} node ticks per tick");
    }
}
