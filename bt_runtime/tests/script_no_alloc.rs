//! Checks that evaluating numeric scripts allocates nothing (the engine's tick must not allocate).

#[path = "common/counting_alloc.rs"]
mod counting_alloc;

use bt_runtime::script::{parse, MapEnv, ScriptValue};
use counting_alloc::{allocations_during, CountingAlloc};

#[global_allocator]
static GLOBAL: CountingAlloc = CountingAlloc;

#[test]
fn numeric_scripts_evaluate_without_allocating() {
    let scripts = [
        "count += 1; ratio := count / 4.0; flag := count > 2 && ratio <= 10",
        "x = (count * 3 - 1) & 0xFF | 2 ^ 1; y := ~x; z := -y + RED",
        "1 < count <= 100 ? count : 0",
        "state == 'IDLE' ? 1 : 2",
        "!flag || !(ratio != 0.5)",
    ];
    let programs: Vec<_> = scripts.iter().map(|s| parse(s).unwrap()).collect();
    let mut env = MapEnv::default()
        .with_enum("RED", 1)
        .with_var("count", 0)
        .with_var("x", 0)
        .with_var("state", "RUNNING");
    // First run creates the keys (allocation allowed), then steady state.
    for p in &programs {
        p.eval(&mut env).unwrap();
    }
    for p in &programs[..3] {
        let n = allocations_during(|| {
            for _ in 0..100 {
                p.eval(&mut env).unwrap();
            }
        });
        assert_eq!(n, 0, "`{}` allocated {n} times in 100 evaluations", p.source());
    }
    let n = allocations_during(|| {
        assert!(programs[4].eval_condition(&mut env).is_ok());
    });
    assert_eq!(n, 0, "eval_condition of a numeric script allocated");
    assert!(matches!(env.vars["count"], ScriptValue::Int(n) if n > 100));
}

#[test]
fn the_counter_sees_allocations() {
    let n = allocations_during(|| {
        let p = parse("s := 'a' .. 'b'").unwrap();
        let mut env = MapEnv::default();
        p.eval(&mut env).unwrap();
    });
    assert!(n > 0, "a string program allocates, so the counter works");
}
