//! Side-by-side tick/load benchmark of bt_runtime, with the protocol of the C++ harness
//! `shared/bt-bench/btperf.cpp` for BehaviorTree.CPP, so the two print comparable figures (one
//! JSON line per figure, `{"engine":"bt_runtime","proc":P,"tree":NAME,"kind":...,"value":...}`):
//!
//! * load: a fresh `Factory` (built-in nodes only) per load, untimed; only
//!   `create_tree_from_text` on the in-memory XML is timed, the tree is dropped after the timer
//!   stops; 3 untimed warm-up loads, then 50 timed loads per tree;
//! * ticks: one factory + one tree per XML, 1,000 warm-up ticks, then 20 repetitions of 10,000
//!   `tick_once()` calls, interleaved across trees; every tick must return SUCCESS (anything else
//!   is counted and followed by `halt()`); wall and thread CPU time per repetition;
//! * allocations: every allocation of the timing thread is counted (a thread-local counter,
//!   always on, also in the timed runs); `--allocs` prints the counts instead of the times.
//!
//! `bench/bt_compare.sh` runs this and the C++ harness alternately and prints the ratios.
//!
//! usage: `btperf [--allocs] [--loads N] [--ticks N] [--reps N] <proc-index> <tree.xml>...`
//!
//! `--loads/--ticks/--reps` shrink the protocol (timed loads, ticks per repetition, repetitions)
//! for instruction counting under `valgrind --tool=callgrind` (`bench/bt_callgrind.sh`); the
//! ratios of `bench/bt_compare.sh` use the defaults.

use std::time::Instant;

use bt_runtime::{Factory, NodeStatus};

#[path = "../tests/common/counting_alloc.rs"]
mod counting_alloc;

#[global_allocator]
static GLOBAL: counting_alloc::CountingAlloc = counting_alloc::CountingAlloc;

#[repr(C)]
struct Timespec {
    tv_sec: i64,
    tv_nsec: i64,
}

extern "C" {
    fn clock_gettime(clock: i32, tp: *mut Timespec) -> i32;
}

/// Linux's `CLOCK_THREAD_CPUTIME_ID`.
const CLOCK_THREAD_CPUTIME_ID: i32 = 3;

/// CPU time of this thread, in ns (the figure to read on a shared machine).
fn thread_cpu_ns() -> u64 {
    let mut t = Timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: `t` is a valid, writable timespec; the clock id is valid on Linux.
    let r = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut t) };
    if r != 0 {
        return 0;
    }
    (t.tv_sec as u64) * 1_000_000_000 + t.tv_nsec as u64
}

const WARMUP_LOADS: usize = 3;
const WARMUP_TICKS: usize = 1000;

/// Counts of the protocol (the defaults are the C++ harness's).
struct Counts {
    loads: usize,
    reps: usize,
    ticks: usize,
}

fn list<T: std::fmt::Display>(v: &[T]) -> String {
    let items: Vec<String> = v.iter().map(|x| x.to_string()).collect();
    format!("[{}]", items.join(","))
}

fn main() -> anyhow::Result<()> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let count = args.first().is_some_and(|a| a == "--allocs");
    if count {
        args.remove(0);
    }
    let mut n = Counts {
        loads: 50,
        reps: 20,
        ticks: 10_000,
    };
    while let Some(flag) = args.first().filter(|a| a.starts_with("--")).cloned() {
        let value: usize = match args.get(1).map(|v| v.parse()) {
            Some(Ok(v)) => v,
            _ => anyhow::bail!("{flag} needs a number"),
        };
        match flag.as_str() {
            "--loads" => n.loads = value,
            "--ticks" => n.ticks = value,
            "--reps" => n.reps = value,
            _ => anyhow::bail!("unknown option {flag}"),
        }
        args.drain(..2);
    }
    if args.len() < 2 {
        anyhow::bail!("usage: btperf [--allocs] [--loads N] [--ticks N] [--reps N] <proc-index> <tree.xml>...");
    }
    let proc_index: u32 = args[0].parse()?;
    let mut inputs = Vec::new();
    for path in &args[1..] {
        let name = std::path::Path::new(path)
            .file_stem()
            .map_or_else(|| path.clone(), |s| s.to_string_lossy().into_owned());
        inputs.push((name, std::fs::read_to_string(path)?));
    }
    let emit = |tree: &str, kind: &str, value: String| {
        println!("{{\"engine\":\"bt_runtime\",\"proc\":{proc_index},\"tree\":\"{tree}\",\"kind\":\"{kind}\",\"value\":{value}}}");
    };
    for (name, xml) in &inputs {
        match Factory::new().create_tree_from_text(xml, None) {
            Ok(t) => emit(name, "node_count", t.node_count().to_string()),
            Err(e) => anyhow::bail!("{name}: {e}"),
        }
    }

    // ---- load ----
    for (name, xml) in &inputs {
        for _ in 0..WARMUP_LOADS {
            let f = Factory::new();
            drop(f.create_tree_from_text(xml, None)?);
        }
        let (mut ns, mut cpu, mut la) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..n.loads {
            let f = Factory::new();
            let (mut t0, mut t1, mut c0, mut c1) = (Instant::now(), Instant::now(), 0, 0);
            let mut t = None;
            let a = counting_alloc::allocations_during(|| {
                c0 = thread_cpu_ns();
                t0 = Instant::now();
                t = Some(f.create_tree_from_text(xml, None));
                t1 = Instant::now();
                c1 = thread_cpu_ns();
            });
            if let Some(t) = t {
                drop(t?);
            }
            ns.push((t1 - t0).as_nanos() as u64);
            cpu.push(c1 - c0);
            la.push(a);
        }
        if count {
            emit(name, "allocs_per_load", list(&la));
        } else {
            emit(name, "load_ns", list(&ns));
            emit(name, "load_cpu_ns", list(&cpu));
        }
    }

    // ---- node visits per tick ----
    for (name, xml) in &inputs {
        let mut t = Factory::new().create_tree_from_text(xml, None)?;
        t.tick_once()?;
        let before = t.node_ticks();
        for _ in 0..5 {
            t.tick_once()?;
        }
        emit(
            name,
            "visits_per_tick",
            format!("{}", (t.node_ticks() - before) as f64 / 5.0),
        );
    }

    // ---- ticks ----
    let factories: Vec<Factory> = inputs.iter().map(|_| Factory::new()).collect();
    let mut trees = Vec::new();
    for (k, (_, xml)) in inputs.iter().enumerate() {
        trees.push(factories[k].create_tree_from_text(xml, None)?);
    }
    let mut bad = vec![0u64; trees.len()];
    for (k, t) in trees.iter_mut().enumerate() {
        for _ in 0..WARMUP_TICKS {
            if t.tick_once()? != NodeStatus::Success {
                bad[k] += 1;
                t.halt();
            }
        }
    }
    let mut rep_ns = vec![Vec::new(); trees.len()];
    let mut rep_cpu = vec![Vec::new(); trees.len()];
    let mut rep_allocs = vec![Vec::new(); trees.len()];
    for _ in 0..n.reps {
        for (k, t) in trees.iter_mut().enumerate() {
            let mut failures = 0;
            let (mut t0, mut t1, mut c0, mut c1) = (Instant::now(), Instant::now(), 0, 0);
            let mut result = Ok(());
            let a = counting_alloc::allocations_during(|| {
                c0 = thread_cpu_ns();
                t0 = Instant::now();
                for _ in 0..n.ticks {
                    match t.tick_once() {
                        Ok(NodeStatus::Success) => {}
                        Ok(_) => {
                            failures += 1;
                            t.halt();
                        }
                        Err(e) => {
                            result = Err(e);
                            break;
                        }
                    }
                }
                t1 = Instant::now();
                c1 = thread_cpu_ns();
            });
            result?;
            bad[k] += failures;
            rep_ns[k].push((t1 - t0).as_nanos() as f64 / n.ticks as f64);
            rep_cpu[k].push((c1 - c0) as f64 / n.ticks as f64);
            rep_allocs[k].push(a as f64 / n.ticks as f64);
        }
    }
    for (k, (name, _)) in inputs.iter().enumerate() {
        if count {
            emit(name, "allocs_per_tick", list(&rep_allocs[k]));
        } else {
            emit(name, "tick_ns", list(&rep_ns[k]));
            emit(name, "tick_cpu_ns", list(&rep_cpu[k]));
        }
        emit(name, "non_success_ticks", bad[k].to_string());
        emit(name, "total_ticks", (WARMUP_TICKS + n.reps * n.ticks).to_string());
    }
    Ok(())
}
