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
fn literals() {
    assert_eq!(ok("628"), Int(628));
    assert_eq!(ok("-628"), Int(-628));
    assert_eq!(ok("0x100"), Int(256));
    assert_eq!(ok("0X1f"), Int(31));
    assert_eq!(ok("2.75"), Double(2.75));
    assert_eq!(ok("-2.75"), Double(-2.75));
    assert_eq!(ok("2.75e2"), Double(275.0));
    assert_eq!(ok("3e-2"), Double(0.03));
    assert_eq!(ok("3E2"), Double(300.0));
    assert_eq!(ok("'hello world '"), s("hello world "));
    assert_eq!(ok("''"), s(""));
    assert_eq!(ok("true"), Bool(true));
    assert_eq!(ok("false"), Bool(false));
    assert_eq!(ok("9223372036854775807"), Int(i64::MAX));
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
fn arithmetic_and_promotion() {
    assert_eq!(ok("2 + 3"), Int(5));
    assert_eq!(ok("2 - 3"), Int(-1));
    assert_eq!(ok("2 * 3"), Int(6));
    assert_eq!(ok("6 / 3"), Double(2.0), "division always gives a double, as in BT.CPP");
    assert_eq!(ok("5 / 2"), Double(2.5));
    assert_eq!(ok("2 + 0.5"), Double(2.5));
    assert_eq!(ok("0.5 * 4"), Double(2.0));
    assert_eq!(ok("true + 1"), Int(2), "booleans count as 0/1");
    assert_eq!(
        ok("9223372036854775807 + 1"),
        Double(9223372036854775808.0),
        "overflow falls back to double"
    );
    assert_eq!(ok("-(3 + 2)"), Int(-5));
    assert_eq!(ok("10 + -3"), Int(7));
    assert_eq!(ok("--3"), Int(3));
    assert_eq!(ok("-true"), Int(-1));
}

#[test]
fn left_associativity_and_precedence() {
    assert_eq!(ok("5 - 2 + 1"), Int(4));
    assert_eq!(ok("10 - 3 - 2"), Int(5));
    assert_eq!(ok("12 / 3 / 2"), Double(2.0));
    assert_eq!(ok("12 / 3 * 2"), Double(8.0));
    assert_eq!(ok("2 + 3 * 4 - 1"), Int(13));
    assert_eq!(ok("(2 + 3) * 4"), Int(20));
    assert_eq!(ok("2 * (3 + 4)"), Int(14));
    assert_eq!(ok("6 | 3 & 5"), Int(7), "& binds tighter than |");
    assert_eq!(ok("6 ^ 3 & 5"), Int(7), "& binds tighter than ^");
    assert_eq!(ok("1 | 2 ^ 3"), Int(0), "| and ^ are at one level, left to right");
    assert_eq!(ok("1 + 2 & 3"), Int(3), "+ binds tighter than &");
    assert_eq!(ok("true && (6 | 0) == 6"), Bool(true));
    assert_eq!(ok("false || true && true"), Bool(true), "&& binds tighter than ||");
    assert_eq!(ok("false && true || true"), Bool(true));
    assert_eq!(ok("1 + 1 == 2"), Bool(true), "arithmetic binds tighter than comparison");
    assert_eq!(ok("2 == 2 && 3 == 3"), Bool(true), "comparison binds tighter than &&");
    assert_eq!(ok("-2 * 3"), Int(-6));
    assert_eq!(ok("!0 == 1"), Bool(true), "prefix binds tighter than comparison");
    assert_eq!(ok("1 + 2 .. 'a'"), s("3a"), ".. is at the level of +, left to right");
    assert!(validate("'a' .. 1 + 2").is_ok());
    assert!(
        parse("'a' .. 1 + 2").unwrap().eval(&mut MapEnv::default()).is_err(),
        "('a'..1)+2 is string + int"
    );
}

#[test]
fn unary_operators() {
    assert_eq!(ok("!true"), Bool(false));
    assert_eq!(ok("!false"), Bool(true));
    assert_eq!(ok("!!true"), Bool(true));
    assert_eq!(ok("!0"), Bool(true));
    assert_eq!(ok("!2.5"), Bool(false));
    assert_eq!(ok("~0"), Int(-1));
    assert_eq!(ok("~5"), Int(-6));
    assert_eq!(ok("~2.7"), Int(-3), "BT.CPP truncates doubles before ~");
    assert_eq!(ok("-2.5"), Double(-2.5));
    assert_eq!(
        eval_err("-'a'"),
        "script error at column 1: operator '-' cannot be applied to a string"
    );
    assert_eq!(
        eval_err("!'a'"),
        "script error at column 1: operator '!' cannot be applied to a string"
    );
    assert_eq!(
        eval_err("~1e300"),
        "script error at column 1: number 1e300 out of range for operator '~'"
    );
}

#[test]
fn bitwise_operators() {
    assert_eq!(ok("5 & 3"), Int(1));
    assert_eq!(ok("5 | 3"), Int(7));
    assert_eq!(ok("5 ^ 3"), Int(6));
    assert_eq!(ok("4.0 | 1"), Int(5), "integral doubles are accepted");
    assert_eq!(
        eval_err("y := 5; y ^ 5.1"),
        "script error at column 11: operator '^' needs integer operands, found 5 and 5.1"
    );
}

#[test]
fn logic_operators() {
    assert_eq!(ok("true && false"), Bool(false));
    assert_eq!(ok("true || false"), Bool(true));
    assert_eq!(ok("1 && 1"), Bool(true));
    assert_eq!(ok("0 || 0"), Bool(false));
    assert_eq!(
        eval_err("2 && 1"),
        "script error at column 3: operator '&&' needs booleans (true/false or 0/1), found 2 and 1"
    );
    assert_eq!(
        eval_err("'a' || true"),
        "script error at column 5: operator '||' cannot be applied to string and bool"
    );
}

#[test]
fn logic_operators_evaluate_both_sides_like_btcpp() {
    let mut env = MapEnv::default();
    assert_eq!(run(&mut env, "false && (x := true)").unwrap(), Bool(false));
    assert_eq!(env.vars["x"], Bool(true));
}

#[test]
fn comparisons() {
    let mut env = MapEnv::default();
    run(&mut env, "x := 3; y := 5").unwrap();
    for (src, want) in [
        ("x < y", true),
        ("y > x", true),
        ("y != x", true),
        ("y == x", false),
        ("x <= 3", true),
        ("x >= 4", false),
        ("x == 3", true),
        ("3 == 3.0", true),
        ("0.1 + 0.2 == 0.3", true),
        ("1e-8 == 0", true),
        ("1e-3 == 0", false),
        ("true == 1", true),
        ("'hello' == 'hello'", true),
        ("'hello' != 'world'", true),
        ("'hello' < 'world'", true),
        ("'hello' > 'world'", false),
        ("'3' == 3", true),
        ("3 == '3'", true),
        ("'2.5' < 3", true),
        ("'true' == 1", true),
        ("9007199254740993 == 9007199254740992", false),
    ] {
        assert_eq!(run(&mut env, src).unwrap(), Bool(want), "{src}");
    }
    assert_eq!(
        eval_err("'abc' == 3"),
        "script error at column 7: cannot compare the string 'abc' with a number (it is not a number, true/false or an enum)"
    );
}

#[test]
fn chained_comparisons() {
    assert_eq!(ok("1 < 2 < 3"), Bool(true));
    assert_eq!(ok("3 > 2 > 1"), Bool(true));
    assert_eq!(ok("1 < 2 > 3"), Bool(false));
    assert_eq!(ok("5 == 5 == 5"), Bool(true));
    assert_eq!(ok("5 == 5 != 3"), Bool(true));
    assert_eq!(ok("1 <= 2 <= 3"), Bool(true));
    assert_eq!(ok("3 >= 2 >= 1"), Bool(true));
    assert_eq!(ok("1 < 3 < 2"), Bool(false), "not (1 < 3) < 2");
    let mut env = MapEnv::default().with_var("x", 5);
    assert_eq!(run(&mut env, "0 < x <= 10 && x != 7").unwrap(), Bool(true));
}

#[test]
fn comparison_with_negative_numbers() {
    assert_eq!(ok("A:=0; A!=-1"), Bool(true));
    assert_eq!(ok("A:=-1; A!=-1"), Bool(false));
    assert_eq!(ok("A:=0; A>-1"), Bool(true));
    assert_eq!(ok("A:=0; A<-1"), Bool(false));
}

#[test]
fn ternary() {
    assert_eq!(ok("true ? 1 : 2"), Int(1));
    assert_eq!(ok("false ? 1 : 2"), Int(2));
    assert_eq!(ok("true ? 2 + 3 : 10"), Int(5));
    assert_eq!(ok("false ? 10 : 2 + 3"), Int(5));
    assert_eq!(ok("3 > 2 ? 'yes' : 'no'"), s("yes"));
    assert_eq!(ok("3 < 2 ? 'yes' : 'no'"), s("no"));
    assert_eq!(ok("false ? 1 : true ? 2 : 3"), Int(2), "right-associative");
    assert_eq!(ok("0.5 ? 'a' : 'b'"), s("a"), "non-zero numbers are true");
    assert_eq!(ok("'0' ? 'a' : 'b'"), s("b"), "strings convert to numbers");
    let mut env = MapEnv::default();
    assert_eq!(run(&mut env, "r := 2 > 1 ? 'big' : 'small'").unwrap(), s("big"));
    assert_eq!(env.vars["r"], s("big"));
    assert_eq!(
        eval_err("'abc' ? 1 : 2"),
        "script error at column 7: the condition of '?' is the string 'abc', not a number or boolean"
    );
    assert_eq!(
        syntax_err("true ? 1 2"),
        "script error at column 10: expected ':' in the conditional expression '? :', found '2'"
    );
}

#[test]
fn strings_concatenate() {
    assert_eq!(ok("A:='hello'; B:=' '; C:='world'; A+B+C"), s("hello world"));
    assert_eq!(ok("A:='hello'; B:=' world'; A .. B"), s("hello world"));
    assert_eq!(ok("'n=' .. 3"), s("n=3"));
    assert_eq!(ok("2.5 .. 'm'"), s("2.5m"));
    assert_eq!(ok("'x' .. true"), s("xtrue"));
    assert_eq!(ok("'a' .. ' ' .. 'b'"), s("a b"));
    assert_eq!(
        eval_err("1 .. 2"),
        "script error at column 3: operator '..' needs at least one string operand (both are numbers)"
    );
    assert_eq!(
        eval_err("'a' + 1"),
        "script error at column 5: operator '+' cannot be applied to string and int"
    );
    assert_eq!(
        eval_err("'a' * 'b'"),
        "script error at column 5: operator '*' cannot be applied to string and string"
    );
}

#[test]
fn assignment_creates_and_requires_existing() {
    let mut env = MapEnv::default();
    assert_eq!(run(&mut env, "x:= 3; y:=5; x+y").unwrap(), Int(8));
    assert_eq!(env.vars.len(), 2);
    assert_eq!(run(&mut env, "x = 10").unwrap(), Int(10));
    assert_eq!(env.vars["x"], Int(10));
    let err = run(&mut env, "new_var=69").unwrap_err().to_string();
    assert_eq!(
        err,
        "script error at column 1: the blackboard entry 'new_var' does not exist yet; use ':=' to create it"
    );
    assert_eq!(env.vars.len(), 2, "a failed '=' creates nothing");
    assert_eq!(
        run(&mut env, "a := b := 4").unwrap(),
        Int(4),
        "assignment is an expression"
    );
    assert_eq!((env.vars["a"].clone(), env.vars["b"].clone()), (Int(4), Int(4)));
}

#[test]
fn assignment_keeps_the_type_of_the_entry() {
    let mut env = MapEnv::default();
    run(&mut env, "i := 3; d := 1.5; b := true; t := 'txt'").unwrap();
    assert_eq!(run(&mut env, "i = 4.0").unwrap(), Int(4));
    assert_eq!(run(&mut env, "i = true").unwrap(), Int(1));
    assert_eq!(run(&mut env, "i = '7'").unwrap(), Int(7), "numeric strings convert");
    assert_eq!(run(&mut env, "d = 2").unwrap(), Double(2.0));
    assert_eq!(run(&mut env, "b = 0").unwrap(), Bool(false));
    assert_eq!(run(&mut env, "b = 'true'").unwrap(), Bool(true));
    assert_eq!(run(&mut env, "t := 'other'").unwrap(), s("other"));
    assert_eq!(
        run(&mut env, "i = 2.5").unwrap_err().to_string(),
        "script error at column 3: cannot assign double 2.5 to entry 'i', which holds a int"
    );
    assert_eq!(
        run(&mut env, "i := 'msg'").unwrap_err().to_string(),
        "script error at column 3: cannot assign the string 'msg' to entry 'i', which holds a int"
    );
    assert!(run(&mut env, "t = 1.0").is_err(), "a string entry takes only strings");
    assert!(run(&mut env, "b = 2").is_err());
    assert_eq!(env.vars["i"], Int(7), "a refused assignment changes nothing");
}

#[test]
fn compound_assignment() {
    let mut env = MapEnv::default();
    run(&mut env, "x := 3").unwrap();
    assert_eq!(run(&mut env, "x+=1").unwrap(), Int(4));
    assert_eq!(run(&mut env, "x -= 1").unwrap(), Int(3));
    assert_eq!(run(&mut env, "x*=2").unwrap(), Int(6));
    assert_eq!(
        run(&mut env, "x/=2").unwrap(),
        Int(3),
        "6/2 is 3.0, stored back into an int entry"
    );
    assert!(
        run(&mut env, "x /= 2").is_err(),
        "1.5 does not fit an int entry, as in BT.CPP"
    );
    assert_eq!(env.vars["x"], Int(3));
    run(&mut env, "d := 1.0; d += 1; s := 'ab'; s += 'cd'").unwrap();
    assert_eq!(env.vars["d"], Double(2.0));
    assert_eq!(env.vars["s"], s("abcd"));
    assert_eq!(
        run(&mut env, "s -= 'x'").unwrap_err().to_string(),
        "script error at column 3: operator '-=' cannot combine entry 's' (string) with string"
    );
    assert!(run(&mut env, "x += 'a'").is_err());
    assert!(run(&mut env, "s += 1").is_err());
    assert_eq!(
        run(&mut env, "nope += 1").unwrap_err().to_string(),
        "script error at column 1: the blackboard entry 'nope' does not exist; '+=' needs an existing value"
    );
    assert_eq!(
        run(&mut env, "x /= 0").unwrap_err().to_string(),
        "script error at column 3: division by zero"
    );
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
fn division_by_zero_is_an_error() {
    assert_eq!(eval_err("1 / 0"), "script error at column 3: division by zero");
    assert_eq!(eval_err("1.0 / 0.0"), "script error at column 5: division by zero");
}

#[test]
fn enums() {
    let mut env = MapEnv::default()
        .with_enum("RED", 1)
        .with_enum("BLUE", 3)
        .with_enum("THE_ANSWER", 42);
    run(&mut env, "A:=RED; B:=RED; C:=BLUE; D:=THE_ANSWER").unwrap();
    assert_eq!(env.vars["A"], Int(1));
    assert_eq!(env.vars["D"], Int(42));
    assert_eq!(run(&mut env, "A==B").unwrap(), Bool(true));
    assert_eq!(run(&mut env, "A!=C").unwrap(), Bool(true));
    assert_eq!(run(&mut env, "C == BLUE ? 'blue' : 'other'").unwrap(), s("blue"));
    run(&mut env, "name := 'BLUE'").unwrap();
    assert_eq!(
        run(&mut env, "name == 3").unwrap(),
        Bool(true),
        "an enum name in a string converts"
    );
    env.vars.insert("RED".into(), Int(99));
    assert_eq!(run(&mut env, "RED").unwrap(), Int(1), "enums shadow keys when read");
}

#[test]
fn root_blackboard_keys_pass_through() {
    let mut env = MapEnv::default();
    run(&mut env, "@battery := 0.8; @battery > 0.5").unwrap();
    assert_eq!(env.vars["@battery"], Double(0.8));
}

#[test]
fn statements_and_semicolons() {
    let mut env = MapEnv::default();
    run(&mut env, "a:=1;;; b:=2;;").unwrap();
    assert_eq!((env.vars["a"].clone(), env.vars["b"].clone()), (Int(1), Int(2)));
    assert_eq!(run(&mut env, "a:=10; b:=20; a+b").unwrap(), Int(30));
    assert_eq!(
        run(&mut env, "c:=1 d:=2").unwrap(),
        Int(2),
        "as in BT.CPP, ';' is optional"
    );
    assert_eq!(run(&mut env, "A:=5;\nB:=6").unwrap(), Int(6));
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
        Int(200)
    );
}

#[test]
fn eval_condition_follows_btcpp_cast_to_bool() {
    let mut env = MapEnv::default();
    assert!(parse("1 < 2").unwrap().eval_condition(&mut env).unwrap());
    assert!(!parse("0").unwrap().eval_condition(&mut env).unwrap());
    assert!(parse("1.0").unwrap().eval_condition(&mut env).unwrap());
    let err = parse("x := 2").unwrap().eval_condition(&mut env).unwrap_err();
    assert_eq!(
        err.to_string(),
        "script error at column 1: the script result int '2' is not a boolean (expected true/false or 0/1)"
    );
    assert!(parse("'true'").unwrap().eval_condition(&mut env).is_err());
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
fn btcpp_tutorial_09_scripts() {
    let mut env = MapEnv::default()
        .with_enum("RED", 1)
        .with_enum("BLUE", 2)
        .with_enum("THE_ANSWER", 42);
    run(&mut env, " msg:='hello world' ").unwrap();
    run(&mut env, " A:=THE_ANSWER; B:=3.14; color:=RED ").unwrap();
    assert_eq!(run(&mut env, "A>-B && color != BLUE").unwrap(), Bool(true));
    assert_eq!(env.vars["msg"], s("hello world"));
    assert_eq!(
        env.vars["color"],
        Int(1),
        "enums are stored as integers (BT.CPP stores 1.0)"
    );
}
