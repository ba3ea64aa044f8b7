//! Fuzz target: parse any text as a script, and run whatever parses against a small blackboard.
#![no_main]

use bt_runtime::script::{parse, validate, MapEnv, ScriptError, ScriptValue};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let src = String::from_utf8_lossy(data);
    let parsed = parse(&src);
    assert_eq!(parsed.is_ok(), validate(&src).is_ok());
    let program = match parsed {
        Ok(p) => p,
        Err(e) => {
            check_error(&src, &e);
            return;
        }
    };
    let mut env = MapEnv::default()
        .with_enum("RED", 1)
        .with_enum("BLUE", 3)
        .with_var("x", 3)
        .with_var("d", 2.5)
        .with_var("b", true)
        .with_var("s", "text")
        .with_var("e", ScriptValue::Empty)
        .with_var("@root", 7);
    // Twice: the second run sees the entries the first one created or changed.
    for _ in 0..2 {
        match program.eval(&mut env) {
            Ok(v) => {
                let _ = v.to_string();
                let _ = v.as_condition();
            }
            Err(e) => check_error(&src, &e),
        }
    }
    if let Err(e) = program.eval_condition(&mut env) {
        check_error(&src, &e);
    }
    let _ = program.written_keys().count() + program.read_names().count();
});

fn check_error(src: &str, e: &ScriptError) {
    let at = e.location();
    assert!(
        at.offset <= src.len(),
        "error offset {} past the end ({})",
        at.offset,
        src.len()
    );
    assert!(at.line >= 1 && at.column >= 1);
    let text = e.to_string();
    assert!(text.starts_with("script error at "), "{text}");
}
