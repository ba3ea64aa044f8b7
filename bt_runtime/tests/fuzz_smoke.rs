//! Smoke fuzzing inside `cargo test`: deterministic pseudo-random scripts and mutated XML trees
//! must never panic (the libFuzzer targets in `bt_runtime/fuzz/` do the same for minutes; this
//! keeps the guarantee checked on stable, in CI). Also replays inputs the fuzzers found.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;

use bt_runtime::script::{parse, MapEnv, ScriptValue};
use bt_runtime::{Factory, ManualClock};

/// splitmix64: small, deterministic, good enough to drive a generator.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.below(items.len())]
    }
}

const SCRIPT_TOKENS: &[&str] = &[
    ":=",
    "=",
    "+=",
    "-=",
    "*=",
    "/=",
    "+",
    "-",
    "*",
    "/",
    "..",
    "&",
    "|",
    "^",
    "~",
    "!",
    "&&",
    "||",
    "==",
    "!=",
    "<",
    "<=",
    ">",
    ">=",
    "?",
    ":",
    "(",
    ")",
    ";",
    "'",
    "'abc'",
    "''",
    "true",
    "false",
    "0",
    "1",
    "2",
    "3.5",
    "1e3",
    "0x1F",
    "9223372036854775807",
    "x",
    "d",
    "b",
    "s",
    "e",
    "RED",
    "@root",
    "new",
    " ",
    "\n",
    ".",
    "é",
    "\"",
    "#",
    "0.",
    "3e",
];

fn env() -> MapEnv {
    MapEnv::default()
        .with_enum("RED", 1)
        .with_var("x", 3)
        .with_var("d", 2.5)
        .with_var("b", true)
        .with_var("s", "text")
        .with_var("e", ScriptValue::Empty)
        .with_var("@root", 7)
}

fn run_script(src: &str) {
    match parse(src) {
        Ok(p) => {
            let mut env = env();
            for _ in 0..2 {
                match p.eval(&mut env) {
                    Ok(v) => {
                        let _ = v.to_string();
                    }
                    Err(e) => assert!(e.to_string().starts_with("script error at "), "{e}"),
                }
            }
            let _ = p.eval_condition(&mut env);
        }
        Err(e) => {
            assert!(e.location().offset <= src.len());
            assert!(e.to_string().starts_with("script error at "), "{e}");
        }
    }
}

fn must_not_panic(what: &str, input: &str, f: impl FnOnce()) {
    if catch_unwind(AssertUnwindSafe(f)).is_err() {
        panic!("{what} panicked on input {input:?}");
    }
}

#[test]
fn random_scripts_never_panic() {
    let mut rng = Rng(0x5EED_0001);
    for _ in 0..50_000 {
        let n = 1 + rng.below(24);
        let src: String = (0..n)
            .map(|_| rng.pick(SCRIPT_TOKENS))
            .collect::<Vec<_>>()
            .join(if rng.below(2) == 0 { "" } else { " " });
        must_not_panic("script", &src, || run_script(&src));
    }
    // Raw bytes too (lossy UTF-8, as the libFuzzer target does).
    for _ in 0..5_000 {
        let bytes: Vec<u8> = (0..rng.below(40)).map(|_| rng.next() as u8).collect();
        let src = String::from_utf8_lossy(&bytes).into_owned();
        must_not_panic("script", &src, || run_script(&src));
    }
}

const SEED_TREES: &[&str] = &[
    include_str!("../fuzz/seeds/xml_load/basic.xml"),
    include_str!("../fuzz/seeds/xml_load/v3_and_model.xml"),
];

const XML_TOKENS: &[&str] = &[
    "<",
    ">",
    "/>",
    "</",
    "\"",
    "=",
    "{",
    "}",
    "@",
    "&amp;",
    "&lt;",
    "&#10;",
    "<![CDATA[x]]>",
    "<!-- c -->",
    "<Sequence>",
    "</Sequence>",
    "<Fallback>",
    "</Fallback>",
    "<ReactiveSequence>",
    "</ReactiveSequence>",
    "<AlwaysSuccess/>",
    "<AlwaysFailure/>",
    "<Sleep msec=\"10\"/>",
    "<Repeat num_cycles=\"-1\">",
    "</Repeat>",
    "<SubTree ID=\"Sub\"/>",
    "<SubTree ID=\"Main\"/>",
    "<BehaviorTree ID=\"Sub\">",
    "</BehaviorTree>",
    "_skipIf=\"x\"",
    "_while=\"true\"",
    "code=\"x := \"",
    "<Script code=\"n += 1\"/>",
    "<include path=\"none.xml\"/>",
    "BTCPP_format=\"3\"",
    "ID=\"\"",
    "name=\"n\"",
    "<Timeout msec=\"x\">",
    "</Timeout>",
    "\u{0}",
    "é",
];

fn load_and_tick(xml: &str) {
    let clock = Arc::new(ManualClock::new());
    let mut factory = Factory::new();
    factory.set_clock(clock.clone());
    let Ok(project) = factory.load_str(xml, "smoke.xml") else {
        return;
    };
    let Ok(mut tree) = factory.create_tree(&project, None) else {
        return;
    };
    let _ = bt_runtime::loggers::tree_xml(&tree, Some(&factory));
    for _ in 0..5 {
        clock.advance_ms(50);
        if tree.tick_once().is_err() {
            break;
        }
    }
    tree.halt();
}

fn mutate(rng: &mut Rng, seed: &str) -> String {
    let mut bytes = seed.as_bytes().to_vec();
    for _ in 0..1 + rng.below(6) {
        let at = rng.below(bytes.len() + 1);
        match rng.below(4) {
            0 if !bytes.is_empty() => {
                let end = (at + rng.below(16)).min(bytes.len());
                bytes.drain(at.min(end)..end);
            }
            1 => {
                let t = rng.pick(XML_TOKENS).as_bytes().to_vec();
                bytes.splice(at..at, t);
            }
            2 if at < bytes.len() => bytes[at] = rng.next() as u8,
            _ => bytes.truncate(at),
        }
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

#[test]
fn mutated_xml_never_panics() {
    let mut rng = Rng(0x5EED_0002);
    for i in 0..6_000 {
        let xml = mutate(&mut rng, SEED_TREES[i % SEED_TREES.len()]);
        must_not_panic("xml loader", &xml, || load_and_tick(&xml));
    }
}

/// Hand-picked edge cases (deep nesting, unterminated literals, non-ASCII). Minimized inputs that
/// the libFuzzer targets find are appended here; none so far (see the fuzz/Cargo.toml header).
#[test]
fn fuzz_edge_cases() {
    for src in [
        "((((((((((1",
        "-----------1",
        "1+1+1+1+1+1+1+1+1+1+1+1",
        "'",
        "0x",
        "x:=é",
        "a?b:c?d:e",
    ] {
        must_not_panic("script", src, || run_script(src));
    }
}
