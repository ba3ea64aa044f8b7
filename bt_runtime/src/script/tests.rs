//! Unit tests of the scripting language: every operator, precedence, chaining, errors, locations.

use super::*;

fn run(env: &mut MapEnv, src: &str) -> Result<ScriptValue, ScriptError> {
    parse(src)?.eval(env)
}

fn ok(src: &str) -> ScriptValue {
    let mut env = MapEnv::default();
    run(&mut env, src).unwrap_or_else(|e| panic!("{src}: {e}"))
}

fn eval_err(src: &str) -> String {
    let mut env = MapEnv::default();
    match run(&mut env, src) {
        Err(e @ ScriptError::Eval { .. }) => e.to_string(),
        other => panic!("{src}: expected an evaluation error, got {other:?}"),
    }
}

fn syntax_err(src: &str) -> String {
    match parse(src) {
        Err(e @ ScriptError::Syntax { .. }) => e.to_string(),
        other => panic!("{src}: expected a syntax error, got {other:?}"),
    }
}

use ScriptValue::{Bool, Double, Int, Str};

fn s(v: &str) -> ScriptValue {
    Str(v.to_owned())
}

#[test]
fn malformed_literals_are_syntax_errors() {
    for bad in [
        "0X100g", "0X100.", "3foo", "65.", "65.43foo", "0x", "0xG", "3e", "3e+", "'hello", ".5",
    ] {
        assert!(validate(bad).is_err(), "{bad} should not parse");
    }
    assert_eq!(
        syntax_err("x := 3foo"),
        "script error at column 6: malformed number '3foo'"
    );
    assert_eq!(
        syntax_err("99999999999999999999"),
        "script error at column 1: integer literal '99999999999999999999' does not fit in 64 bits"
    );
    assert_eq!(
        syntax_err("a := 'abc"),
        "script error at column 6: unterminated string literal (missing closing ')"
    );
    assert_eq!(
        syntax_err("a := \"abc\""),
        "script error at column 6: unexpected character '\"' (strings use single quotes: 'text')"
    );
    assert_eq!(
        syntax_err("a := 1 # 2"),
        "script error at column 8: unexpected character '#'"
    );
    assert_eq!(
        syntax_err("a := é"),
        "script error at column 6: unexpected character 'é'"
    );
}

#[test]
fn empty_scripts_are_errors() {
    for bad in ["", "   ", "\t\n\r"] {
        assert_eq!(syntax_err(bad), "script error at column 1: empty script");
    }
    assert!(validate(";").is_err());
}

#[test]
fn dot_dot_after_integer_is_concatenation() {
    assert_eq!(ok("A:='65'; B:='66'; A..B"), s("6566"));
    assert_eq!(ok("65..'x'"), s("65x"));
}

#[test]
fn empty_entries_are_rejected_by_operators() {
    let mut env = MapEnv::default().with_var("x", ScriptValue::Empty);
    assert_eq!(
        run(&mut env, "x").unwrap(),
        ScriptValue::Empty,
        "reading an empty entry is fine"
    );
    for src in ["x < 0", "x == 0", "0 > x", "x + 1", "-x", "x ? 1 : 2", "y := x"] {
        assert!(run(&mut env, src).is_err(), "{src}");
    }
    assert_eq!(
        run(&mut env, "x + 1").unwrap_err().to_string(),
        "script error at column 3: the left operand of '+' is empty (entry 'x' has no value)"
    );
    assert_eq!(
        run(&mut env, "x += 1").unwrap_err().to_string(),
        "script error at column 1: the left operand of '+=' is empty (entry 'x' has no value)"
    );
    assert_eq!(
        run(&mut env, "x = 5").unwrap(),
        Int(5),
        "'=' fills an empty existing entry"
    );
}

#[test]
fn missing_key_is_an_error() {
    assert_eq!(
        eval_err("a := 1; a + foo"),
        "script error at column 13: no blackboard entry named 'foo'"
    );
}

#[test]
fn root_blackboard_keys_pass_through() {
    let mut env = MapEnv::default();
    run(&mut env, "@battery := 0.8; @battery > 0.5").unwrap();
    assert_eq!(env.vars["@battery"], Double(0.8));
}

#[test]
fn side_effects_before_an_error_are_kept() {
    let mut env = MapEnv::default();
    assert!(run(&mut env, "a := 1; b = 2").is_err());
    assert_eq!(env.vars["a"], Int(1));
}

#[test]
fn syntax_errors_are_located_and_readable() {
    assert_eq!(
        syntax_err("x := 1 +"),
        "script error at column 9: expected an expression after '+', found end of script"
    );
    assert_eq!(
        syntax_err("a + * 2"),
        "script error at column 5: expected an expression after '+', found '*'"
    );
    assert_eq!(
        syntax_err(") + 1"),
        "script error at column 1: expected an expression, found ')'"
    );
    assert_eq!(
        syntax_err("a := 1; )"),
        "script error at column 9: expected an expression, found ')'"
    );
    assert_eq!(
        syntax_err("(1 + 2"),
        "script error at column 7: expected ')' to close the '(' at column 1, found end of script"
    );
    assert_eq!(
        syntax_err("3 := 2"),
        "script error at column 1: the left side of ':=' must be a blackboard key, not an expression"
    );
    assert_eq!(
        syntax_err(" 'hello' = 'world' "),
        "script error at column 2: the left side of '=' must be a blackboard key, not an expression"
    );
    assert_eq!(
        syntax_err("a + b := 2"),
        "script error at column 3: the left side of ':=' must be a blackboard key, not an expression"
    );
    assert_eq!(
        syntax_err("a := 1;\nb := * 2"),
        "script error at line 2, column 6: expected an expression after ':=', found '*'"
    );
    let err = parse("x := 1 +").unwrap_err();
    assert_eq!(
        err.location(),
        Location {
            offset: 8,
            line: 1,
            column: 9
        }
    );
    assert_eq!(err.message(), "expected an expression after '+', found end of script");
}

#[test]
fn columns_count_characters_not_bytes() {
    assert_eq!(
        eval_err("s := 'été'; s - 1"),
        "script error at column 15: operator '-' cannot be applied to string and int"
    );
}

#[test]
fn value_helpers() {
    assert!(Int(2).is_truthy());
    assert!(!Double(0.0).is_truthy());
    assert!(!s("").is_truthy());
    assert!(!ScriptValue::Empty.is_truthy());
    assert_eq!(Bool(true).as_f64(), Some(1.0));
    assert_eq!(Double(3.0).as_i64(), Some(3));
    assert_eq!(Double(3.5).as_i64(), None);
    assert_eq!(Double(2.5).to_string(), "2.5");
    assert_eq!(Double(3.0).to_string(), "3");
    assert_eq!(Int(-4).to_string(), "-4");
    assert_eq!(ScriptValue::from("a"), s("a"));
    assert_eq!(Int(1).as_condition(), Ok(true));
    assert!(Int(2).as_condition().is_err());
}

#[test]
fn environment_errors_get_the_location() {
    struct ReadOnly;
    impl ScriptEnv for ReadOnly {
        fn get(&self, _: &str) -> Option<ScriptValue> {
            Some(Int(1))
        }
        fn set(&mut self, key: &str, _: ScriptValue) -> Result<(), ScriptError> {
            Err(ScriptError::env(format!("entry '{key}' is read-only")))
        }
        fn enum_value(&self, _: &str) -> Option<i64> {
            None
        }
    }
    let err = parse("a := 1; b := 2").unwrap().eval(&mut ReadOnly).unwrap_err();
    assert_eq!(err.to_string(), "script error at column 1: entry 'a' is read-only");
}

#[test]
fn key_listing_for_the_loader() {
    let p = parse("a := b + 1; c += RED; d = 'x'").unwrap();
    assert_eq!(p.written_keys().collect::<Vec<_>>(), ["a", "c", "d"]);
    assert_eq!(p.read_names().collect::<Vec<_>>(), ["b", "RED", "c"]);
    assert_eq!(p.source(), "a := b + 1; c += RED; d = 'x'");
}

#[test]
fn deep_nesting_is_an_error_not_a_stack_overflow() {
    let deep = format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000));
    assert!(syntax_err(&deep).contains("nested too deeply"));
    let long_chain = vec!["1"; 10_000].join(" + ");
    assert!(syntax_err(&long_chain).contains("nested too deeply"));
    let minus = format!("{}1", "-".repeat(10_000));
    assert!(syntax_err(&minus).contains("nested too deeply"));
    let ok_chain = vec!["1"; 200].join(" + ");
    assert_eq!(
        super::parse(&ok_chain).unwrap().eval(&mut MapEnv::default()).unwrap(),
        Double(200.0)
    );
}

/// BT.CPP 4.10's value model (`tests/differential/` checks the same against BT.CPP itself):
/// literals keep their kind, every operator on numbers gives a double, booleans are 1.0/0.0,
/// numbers print as C++ does in strings.
#[test]
fn operators_give_btcpp_values() {
    let cases: &[(&str, ScriptValue)] = &[
        ("628", Int(628)),
        ("0x1F", Int(31)),
        ("2.75e2", Double(275.0)),
        ("true", Double(1.0)),
        ("-3", Double(-3.0)),
        ("2 + 3", Double(5.0)),
        ("7 / 2", Double(3.5)),
        ("1 / 0", Double(f64::INFINITY)),
        ("2 + 3 * 4 - 6 / 3", Double(12.0)),
        ("6 & 3", Double(2.0)),
        ("~5", Double(-6.0)),
        ("!0", Double(1.0)),
        ("1 < 2 < 3", Double(1.0)),
        ("3 == 3.0", Double(1.0)),
        ("0.1 + 0.2 == 0.3", Double(1.0)),
        ("'abc' < 'abd'", Double(1.0)),
        ("'3' == 3", Double(1.0)),
        ("1 && 1", Double(1.0)),
        ("0.5 || 0", Double(1.0)),
        ("1 < 2 ? 'yes' : 'no'", s("yes")),
        ("'n=' .. 3", s("n=3")),
        ("'pi=' .. 3.5", s("pi=3.500000")),
        ("'ab' + 'cd'", s("abcd")),
        ("x := 5; x += 2", Int(7)),
        ("x := 5.0; x /= 2", Double(2.5)),
        ("x := 'a'; x += 'b'", s("ab")),
        ("x := 5; x = '7'", Double(7.0)),
        ("x := 5; x = 2.0", Int(2)),
    ];
    for (src, want) in cases {
        assert_eq!(&ok(src), want, "{src}");
    }
    for bad in [
        "2 && 1",
        "1 .. 2",
        "'a' + 1",
        "-'a'",
        "x := 5; x = 2.5",
        "x := 5; x /= 2",
        "x := 'a'; x = 5",
        "y = 1",
        "x += 1",
        "'true' ? 1 : 2",
        "9223372036854775807 + 1",
    ] {
        eval_err(bad);
    }
}

#[test]
fn a_failing_right_side_leaves_the_created_entry_empty() {
    let mut env = MapEnv::default();
    assert!(run(&mut env, "y := nothing + 1").is_err());
    assert_eq!(env.vars.get("y"), Some(&ScriptValue::Empty));
}

#[test]
fn conditions_cast_to_bool_as_btcpp() {
    let cond = |src: &str| parse(src).unwrap().eval_condition(&mut MapEnv::default());
    assert_eq!(cond("1 < 2"), Ok(true));
    assert_eq!(cond("0"), Ok(false));
    assert_eq!(cond("1"), Ok(true));
    assert_eq!(cond("0.5"), Ok(true), "a double is true when non-zero");
    assert!(cond("2").is_err(), "an integer must be 0 or 1");
    assert!(cond("'true'").is_err(), "a string is not a boolean");
}

/// A blackboard with entries of every kind the fast path meets (and gives up on).
fn fast_path_store() -> crate::blackboard::BlackboardStore {
    use crate::value::Value;
    let mut store = crate::blackboard::BlackboardStore::new();
    let now = std::time::Duration::ZERO;
    for (key, v) in [
        ("i", Value::Int(3)),
        ("j", Value::Int(-2)),
        ("z", Value::Int(0)),
        ("one", Value::Int(1)),
        ("d", Value::Double(2.5)),
        ("h", Value::Double(0.5)),
        ("t", Value::Bool(true)),
        ("f", Value::Bool(false)),
        ("big", Value::Int(1 << 60)),
        ("e", Value::Empty),
        ("s", Value::Str("4".into())),
        ("w", Value::Str("word".into())),
    ] {
        let id = store.get_or_create(0, key, "", None);
        store.write_value(id, &v, now);
    }
    let typed = store.get_or_create(0, "typed", "int", Some(crate::value::parse_as::<i32>));
    store.entry_mut(typed).value = Value::Empty;
    store
}

/// A random numeric statement over the keys of [`fast_path_store`] (and a missing one).
fn random_statement(seed: &mut u64) -> String {
    fn next(seed: &mut u64, n: u64) -> u64 {
        *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (*seed >> 33) % n
    }
    fn expr(seed: &mut u64, depth: u32) -> String {
        const LEAVES: &[&str] = &[
            "i", "j", "z", "one", "d", "h", "t", "f", "big", "e", "s", "w", "typed", "nokey", "RED", "0", "1", "2",
            "7", "0.5", "3.0", "true", "false", "0x10", "1e3",
        ];
        const BIN: &[&str] = &[
            "+", "-", "*", "/", "&", "|", "^", "&&", "||", "==", "!=", "<", "<=", ">", ">=",
        ];
        if depth == 0 || next(seed, 3) == 0 {
            return LEAVES[next(seed, LEAVES.len() as u64) as usize].to_string();
        }
        match next(seed, 6) {
            0 => format!("-{}", expr(seed, depth - 1)),
            1 => format!("!{}", expr(seed, depth - 1)),
            2 => format!("~{}", expr(seed, depth - 1)),
            3 => format!(
                "({} ? {} : {})",
                expr(seed, depth - 1),
                expr(seed, depth - 1),
                expr(seed, depth - 1)
            ),
            _ => format!(
                "({} {} {})",
                expr(seed, depth - 1),
                BIN[next(seed, BIN.len() as u64) as usize],
                expr(seed, depth - 1)
            ),
        }
    }
    const TARGETS: &[&str] = &["i", "d", "t", "e", "s", "typed", "big", "nokey", "fresh"];
    const ASSIGN: &[&str] = &[":=", "=", "+=", "-=", "*=", "/="];
    if next(seed, 4) == 0 {
        expr(seed, 3)
    } else {
        format!(
            "{} {} {}",
            TARGETS[next(seed, TARGETS.len() as u64) as usize],
            ASSIGN[next(seed, ASSIGN.len() as u64) as usize],
            expr(seed, 3)
        )
    }
}

/// The root scope of `store`, as the engine evaluates scripts in it.
fn scope<'a>(
    store: &'a mut crate::blackboard::BlackboardStore,
    enums: &'a std::collections::HashMap<String, i64>,
) -> crate::blackboard::ScopeEnv<'a> {
    crate::blackboard::ScopeEnv {
        store,
        scope: 0,
        enums,
        now: std::time::Duration::from_secs(1),
    }
}

#[test]
fn fast_path_agrees_with_the_general_evaluator() {
    use crate::blackboard::BlackboardStore;
    let enums = std::collections::HashMap::from([("RED".to_string(), 2i64)]);
    let entries = |s: &BlackboardStore| {
        s.scope_entries(0)
            .into_iter()
            .map(|(k, e)| format!("{k}={:?}#{}", e.value, e.sequence_id))
            .collect::<Vec<_>>()
    };
    let mut seed = 7;
    let mut fast_runs = 0;
    let taken_before = super::fast::FAST_STATEMENTS.with(std::cell::Cell::get);
    for _ in 0..3000 {
        let src = format!("{}; {}", random_statement(&mut seed), random_statement(&mut seed));
        let (fast, general) = (parse(&src).unwrap(), parse(&src).unwrap());
        let (mut a, mut b) = (fast_path_store(), fast_path_store());
        // Three runs: the first resolves the handles, the next ones can take the fast path.
        for _ in 0..3 {
            let ra = fast.run(&mut scope(&mut a, &enums));
            let rb = general.eval(&mut scope(&mut b, &enums));
            // Debug text: NaN results compare equal.
            assert_eq!(format!("{ra:?}"), format!("{rb:?}"), "{src}");
            assert_eq!(entries(&a), entries(&b), "{src}");
            let ca = fast.run_condition(&mut scope(&mut a, &enums));
            let cb = general.eval_condition(&mut scope(&mut b, &enums));
            assert_eq!(ca, cb, "{src} as a condition");
            assert_eq!(entries(&a), entries(&b), "{src}");
        }
        fast_runs += usize::from(!fast.plan.is_empty());
    }
    assert!(fast_runs > 1000, "most generated scripts are compiled ({fast_runs})");
    let taken = super::fast::FAST_STATEMENTS.with(std::cell::Cell::get) - taken_before;
    assert!(taken > 1000, "the fast path ran {taken} statements");
}

#[test]
fn numeric_statements_are_compiled_and_others_are_not() {
    for (src, compiled) in [
        ("a := a + 1", true),
        ("x > 3 && y < 2", true),
        ("n += 1; m -= n * 2", true),
        ("c ? 1 : 2", true),
        ("a := 'text'", false),
        ("a := b .. 'x'", false),
        ("1 < x < 3", false),
        ("a := b := 2", false),
    ] {
        let p = parse(src).unwrap();
        assert_eq!(!p.plan.is_empty(), compiled, "{src}");
    }
}

#[test]
fn validating_in_reused_buffers_gives_the_errors_of_a_fresh_parse() {
    let mut buffers = super::ParseBuffers::default();
    for src in [
        "a := a + 1; b := a * 2",
        "x := (1 + ",
        "",
        "1 < x < 3; y := x ? 'a' : 'b'",
        "a := \"text\"",
        "0x",
        "n += 1; m -= n * 2",
        "((((1))))",
        "a :=",
    ] {
        let reused = super::validate_with(src, &mut buffers).map_err(|e| e.to_string());
        let fresh = parse(src).map(|_| ()).map_err(|e| e.to_string());
        assert_eq!(reused, fresh, "{src:?}");
    }
}
