//! Criterion benches: ticks per second of a 1,000-node mixed tree, and the cost of loading
//! (parse + check + instantiate) a large XML.

#[path = "mixed_tree.rs"]
mod mixed_tree;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};

fn tick_mixed(c: &mut Criterion) {
    let f = mixed_tree::factory();
    let (xml, nodes) = mixed_tree::mixed_tree_xml(1000);
    let mut tree = f.create_tree_from_text(&xml, None).expect("tree loads");
    assert_eq!(tree.node_count(), nodes);
    // Work per tree tick, averaged over 1,000 steady-state ticks.
    for _ in 0..100 {
        tree.tick_once().expect("tick");
    }
    let before = tree.node_ticks();
    for _ in 0..1000 {
        tree.tick_once().expect("tick");
    }
    println!(
        "mixed tree: {nodes} nodes, {:.0} node ticks per tree tick",
        (tree.node_ticks() - before) as f64 / 1000.0
    );
    let mut g = c.benchmark_group("tick");
    g.throughput(Throughput::Elements(1));
    g.bench_function(format!("mixed_{nodes}_nodes"), |b| {
        b.iter(|| tree.tick_once().expect("tick"))
    });
    g.finish();
}

fn load_large(c: &mut Criterion) {
    let f = mixed_tree::factory();
    let mut g = c.benchmark_group("load");
    for target in [1000usize, 10_000] {
        let (xml, nodes) = mixed_tree::mixed_tree_xml(target);
        g.throughput(Throughput::Bytes(xml.len() as u64));
        g.bench_function(format!("parse_check_build_{nodes}_nodes_{}kB", xml.len() / 1024), |b| {
            b.iter(|| f.create_tree_from_text(&xml, None).expect("tree loads"))
        });
    }
    g.finish();
}

criterion_group!(benches, tick_mixed, load_large);
criterion_main!(benches);
