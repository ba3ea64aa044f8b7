//! The tick allocates nothing in steady state: a counting global allocator watches 200 ticks of
//! the 1,000-node mixed tree (controls, decorators, stateful actions, scripts) after a warm-up.

#[path = "../benches/mixed_tree.rs"]
mod mixed_tree;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

struct Counting;

static COUNTING: AtomicBool = AtomicBool::new(false);
static ALLOCS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn steady_state_tick_allocates_nothing() {
    let f = mixed_tree::factory();
    let (xml, nodes) = mixed_tree::mixed_tree_xml(1000);
    assert!(nodes >= 1000);
    let mut tree = f.create_tree_from_text(&xml, None).unwrap();
    let mut statuses = std::collections::HashSet::new();
    for _ in 0..50 {
        statuses.insert(tree.tick_once().unwrap());
    }
    // The counter works (this allocates) ...
    COUNTING.store(true, Ordering::SeqCst);
    let probe = vec![1u8; 16];
    COUNTING.store(false, Ordering::SeqCst);
    assert!(ALLOCS.load(Ordering::SeqCst) >= 1, "{probe:?}");
    ALLOCS.store(0, Ordering::SeqCst);
    // ... and the ticks do not.
    let before = tree.node_ticks();
    COUNTING.store(true, Ordering::SeqCst);
    for _ in 0..200 {
        let _ = tree.tick_once();
    }
    COUNTING.store(false, Ordering::SeqCst);
    assert_eq!(
        ALLOCS.load(Ordering::SeqCst),
        0,
        "allocations during 200 steady-state ticks"
    );
    let per_tick = (tree.node_ticks() - before) / 200;
    println!("{per_tick} node ticks per tree tick");
    assert!(
        per_tick >= 150,
        "the tree does real work each tick ({per_tick} node ticks)"
    );
    let counter: i64 = tree.get("counter").unwrap();
    assert!(counter > 0, "the scripts ran");
    assert!(statuses.contains(&bt_runtime::NodeStatus::Running));
}
