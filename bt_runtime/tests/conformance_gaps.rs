//! Conformance cases no other test had, each pinned to BehaviorTree.CPP 4.10's behaviour (the same
//! trees were run on a build of it; the one case where 4.10 contradicts its own documentation says
//! so): (a) `@key`, the root blackboard, through SubTree ports (`x="{@key}"`) and inside SubTrees
//! (ports and scripts), at any depth; (b) the queue loops `LoopDouble`, `LoopInt`, `LoopString`,
//! `LoopBool` sharing one set of semantics (`queue` literal or shared blackboard queue, `if_empty`,
//! `value` output); (c) `<include path>` relative to the including file, nested includes, and a
//! missing include reported at the `file:line:column` of its `<include>` element (bt_runtime's
//! promise: BT.CPP only names the missing file).

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

mod common;

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use bt_runtime::ports::{input_port, output_port, PortDirection, PortSpec};
use bt_runtime::{Diagnostic, Factory, NodeKind, NodeStatus, SharedQueue, Tree};

use NodeStatus::{Failure, Running, Skipped, Success};

type Log = Arc<Mutex<Vec<String>>>;

const RECORD_PORTS: &[PortSpec] = &[PortSpec::untyped(PortDirection::Input, "value")];
const PUT_PORTS: &[PortSpec] = &[input_port::<i32>("value"), output_port::<i32>("out")];
const GET_DOUBLE_PORTS: &[PortSpec] = &[input_port::<f64>("value")];

/// The built-in catalogue plus the shared test nodes, `Record value="..."` (appends what it reads,
/// as text, or `<none>`), `Put value="N" out="{key}"` (an int output) and `GetDouble value="{key}"`
/// (a double input).
fn factory(log: &Log) -> Factory {
    let mut f = Factory::new();
    common::register(&mut f, &common::Shared::default());
    let l = log.clone();
    f.register_sync_action("Record", RECORD_PORTS, move |ctx| {
        // The display form of the value (not BT.CPP's string conversion, which prints `%f`).
        let v = ctx.input_value("value").and_then(bt_runtime::Value::to_text);
        l.lock().unwrap().push(v.unwrap_or_else(|| "<none>".into()));
        Ok(Success)
    });
    f.register_sync_action("Put", PUT_PORTS, |ctx| {
        let v: i32 = ctx.get_input("value")?;
        ctx.set_output("out", v)?;
        Ok(Success)
    });
    f.register_sync_action("GetDouble", GET_DOUBLE_PORTS, |ctx| {
        let _: f64 = ctx.get_input("value")?;
        Ok(Success)
    });
    f
}

/// A tree of `xml` built by [`factory`], and the log its `Record` nodes write.
fn tree(xml: &str) -> (Tree, Log) {
    let log = Log::default();
    let t = factory(&log)
        .create_tree_from_text(xml, None)
        .unwrap_or_else(|e| panic!("load failed:\n{e}"));
    (t, log)
}

fn taken(log: &Log) -> Vec<String> {
    std::mem::take(&mut *log.lock().unwrap())
}

/// `(key, value)` entries of every blackboard scope of `t` except the root's (scope 0): one scope
/// per SubTree instance, numbered from 1.
fn subtree_entries(t: &Tree) -> Vec<(String, String)> {
    let scopes = t.nodes().filter(|n| n.kind == NodeKind::SubTree).count();
    (1..=scopes).flat_map(|s| t.blackboard().text_entries(s)).collect()
}

fn root_entries(t: &Tree) -> Vec<(String, String)> {
    t.blackboard().text_entries(0)
}

fn kv(pairs: &[(&str, &str)]) -> Vec<(String, String)> {
    pairs.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect()
}

// ---------------------------------------------------------------------------------------------
// (a) `@key`: the root blackboard
// ---------------------------------------------------------------------------------------------

/// Main -> A (no remapping) -> S, where S's port `x` is remapped to `{@key}`: reading `{x}` inside S
/// reads the root's `key`, two levels up, although A never mentions it (BT.CPP's
/// `Blackboard::getEntry`: an external key starting with `@` is looked up in the root).
#[test]
fn subtree_port_remapped_to_at_key_reads_the_root_entry() {
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SubTree ID="A"/>
      <SubTree ID="S" x="{@key}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="A">
    <SubTree ID="S" x="{@key}"/>
  </BehaviorTree>
  <BehaviorTree ID="S">
    <Record value="{x}"/>
  </BehaviorTree>
</root>"#;
    let (mut t, log) = tree(xml);
    assert_eq!(t.tick_once().unwrap(), Success);
    assert_eq!(taken(&log), ["<none>", "<none>"], "no root entry yet");
    t.set("key", 7_i64);
    assert_eq!(t.tick_once().unwrap(), Success);
    assert_eq!(
        taken(&log),
        ["7", "7"],
        "nested and direct SubTree both see the root's key"
    );
    t.set("key", 8_i64);
    assert_eq!(t.tick_once().unwrap(), Success);
    assert_eq!(
        taken(&log),
        ["8", "8"],
        "the remap follows the root entry, it is not a copy"
    );
}

/// Writing through a port remapped to `{@key}` from a nested SubTree, by a node's output port and by
/// a script: BT.CPP documents `@` as "search the entry in the top-level blackboard", so the root's
/// `key` gets the value and no SubTree scope gets an entry. (BehaviorTree.CPP 4.10 itself, measured,
/// honours the script write but loses the output-port write: `Blackboard::set` creates the entry
/// through `createEntryImpl`, which does not resolve `@`, so the value lands in a hidden entry
/// literally named `@key` in the SubTree's parent scope while reads of `{x}` go to the root. This
/// case pins the documented meaning, which bt_runtime implements.)
#[test]
fn subtree_port_remapped_to_at_key_writes_the_root_entry() {
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="key := 0"/>
      <SubTree ID="A"/>
      <Record value="{key}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="A">
    <SubTree ID="S" x="{@key}"/>
  </BehaviorTree>
  <BehaviorTree ID="S">
    <Sequence>
      <Put value="42" out="{x}"/>
      <Record value="{x}"/>
      <Script code="x := x + 1"/>
    </Sequence>
  </BehaviorTree>
</root>"#;
    let (mut t, log) = tree(xml);
    assert_eq!(t.tick_once().unwrap(), Success);
    assert_eq!(taken(&log), ["42", "43"]);
    assert_eq!(t.get::<i32>("key"), Some(43));
    assert!(
        subtree_entries(&t).is_empty(),
        "no SubTree scope got an entry: {:?}",
        subtree_entries(&t)
    );
}

/// `{@key}` used directly by a port, and `@key` in a script, inside a SubTree of a SubTree without
/// any remapping: both reach the root blackboard, creating the entry there when it is new
/// (BT.CPP's `RootBlackboard` test: `out_port="{@var5}"`, `@var4 := 4` in nested SubTrees).
#[test]
fn at_key_inside_nested_subtrees_reaches_the_root_without_remapping() {
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="msg := 'hello'"/>
      <SubTree ID="A"/>
      <Record value="{made_by_port}"/>
      <Record value="{made_by_script}"/>
      <Record value="{sum}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="A">
    <Sequence>
      <Script code="local := 1"/>
      <SubTree ID="B"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="B">
    <Sequence>
      <Record value="{@msg}"/>
      <Record value="{msg}"/>
      <Put value="5" out="{@made_by_port}"/>
      <Script code="@made_by_script := 6"/>
      <Script code="@sum := @made_by_port + @made_by_script"/>
    </Sequence>
  </BehaviorTree>
</root>"#;
    let (mut t, log) = tree(xml);
    assert_eq!(t.tick_once().unwrap(), Success);
    assert_eq!(
        taken(&log),
        ["hello", "<none>", "5", "6", "11"],
        "B's own `msg` is not the root's"
    );
    assert_eq!(
        root_entries(&t),
        kv(&[
            ("made_by_port", "5"),
            ("made_by_script", "6"),
            ("msg", "hello"),
            ("sum", "11")
        ])
    );
    assert_eq!(
        subtree_entries(&t),
        kv(&[("local", "1")]),
        "only A's private entry is outside the root"
    );
}

/// Without braces, `x="@key"` is not a remapping in BT.CPP (`isBlackboardPointer` wants `{...}`):
/// the SubTree gets the literal string `@key`, and the root's `key` is neither read nor written.
#[test]
fn subtree_literal_at_key_is_a_plain_string() {
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="key := 7"/>
      <SubTree ID="S" x="@key"/>
      <Record value="{key}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="S">
    <Sequence>
      <Record value="{x}"/>
      <Script code="x := 'changed'"/>
    </Sequence>
  </BehaviorTree>
</root>"#;
    let (mut t, log) = tree(xml);
    assert_eq!(t.tick_once().unwrap(), Success);
    assert_eq!(taken(&log), ["@key", "7"]);
    assert_eq!(root_entries(&t), kv(&[("key", "7")]));
}

/// Two strongly typed ports on one root entry must agree on its type also when one names it with
/// `@` from a SubTree (BT.CPP: "The creation of the tree failed because the port [@n] was
/// initially created with type [int] and, later type [double] was used somewhere else").
#[test]
fn at_key_ports_are_type_checked_against_the_root_entry() {
    let direct = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Put value="1" out="{n}"/>
      <SubTree ID="S"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="S">
    <GetDouble value="{@n}"/>
  </BehaviorTree>
</root>"#;
    let remapped = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Put value="1" out="{n}"/>
      <SubTree ID="S" x="{@n}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="S">
    <GetDouble value="{x}"/>
  </BehaviorTree>
</root>"#;
    for xml in [direct, remapped] {
        let err = match factory(&Log::default()).create_tree_from_text(xml, None) {
            Ok(_) => panic!("an int entry read as double loaded:\n{xml}"),
            Err(e) => e.to_string(),
        };
        assert!(err.starts_with("<string>:9:"), "located at GetDouble's port: {err}");
        assert!(err.contains("int") && err.contains("double"), "{err}");
    }
}

// ---------------------------------------------------------------------------------------------
// (b) LoopDouble, LoopInt, LoopString, LoopBool
// ---------------------------------------------------------------------------------------------

/// The four loops and, for each, a literal queue and the texts its items read back as.
const LOOPS: &[(&str, &str, &[&str])] = &[
    ("LoopDouble", "1.5;-2.25;1e3", &["1.5", "-2.25", "1000"]),
    ("LoopInt", "3;-1;7", &["3", "-1", "7"]),
    ("LoopString", "hello;big world;x", &["hello", "big world", "x"]),
    ("LoopBool", "true;false;true", &["true", "false", "true"]),
];

fn loop_tree(id: &str, queue: &str, extra: &str, child: &str) -> String {
    format!(
        r#"<root BTCPP_format="4"><BehaviorTree ID="Main">
  <{id} name="loop" queue="{queue}" value="{{v}}"{extra}>{child}</{id}>
</BehaviorTree></root>"#
    )
}

/// One item per tick: the loop pops an item into `value`, ticks its child and returns RUNNING;
/// after the last item the next tick finds the queue empty and returns `if_empty` (default
/// SUCCESS). A literal queue starts afresh on every run (BT.CPP copies its static queue).
/// `if_empty="SKIPPED"` at the end of a run leaves the loop RUNNING (a SKIPPED result is not
/// stored), so it does not start over: it returns SKIPPED on every later tick (measured with
/// BT.CPP 4.10).
#[test]
fn loops_pop_one_item_per_tick_then_return_if_empty() {
    for (id, queue, items) in LOOPS {
        for (extra, end) in [
            ("", Success),
            (r#" if_empty="FAILURE""#, Failure),
            (r#" if_empty="SKIPPED""#, Skipped),
        ] {
            let (mut t, log) = tree(&loop_tree(id, queue, extra, r#"<Record value="{v}"/>"#));
            for run in 0..2 {
                for (k, item) in items.iter().enumerate() {
                    let got = t.tick_once().unwrap();
                    if end == Skipped && run == 1 {
                        assert_eq!(got, Skipped, "{id}{extra} run {run} item {k}");
                        continue;
                    }
                    assert_eq!(got, Running, "{id}{extra} run {run} item {k}");
                    assert_eq!(taken(&log), [*item], "{id}{extra} run {run} item {k}");
                }
                assert_eq!(t.tick_once().unwrap(), end, "{id}{extra} run {run}: queue exhausted");
                assert!(taken(&log).is_empty(), "{id}: child ticked on an empty queue");
                let loop_status = t.find("loop").unwrap().status;
                let want = if end == Skipped { Running } else { NodeStatus::Idle };
                assert_eq!(loop_status, want, "{id}{extra} run {run}");
            }
            assert_eq!(root_entries(&t), kv(&[("v", items[items.len() - 1])]), "{id}");
        }
    }
}

/// An empty literal queue returns `if_empty` at once and never ticks the child.
#[test]
fn loops_over_an_empty_queue_return_if_empty_without_ticking_the_child() {
    for (id, _, _) in LOOPS {
        for (extra, end) in [
            ("", Success),
            (r#" if_empty="SUCCESS""#, Success),
            (r#" if_empty="FAILURE""#, Failure),
            (r#" if_empty="SKIPPED""#, Skipped),
        ] {
            let (mut t, log) = tree(&loop_tree(id, "", extra, r#"<Record value="{v}"/>"#));
            assert_eq!(t.tick_once().unwrap(), end, "{id}{extra}");
            assert!(taken(&log).is_empty(), "{id}{extra}");
            assert!(
                root_entries(&t).is_empty(),
                "{id}{extra}: value written from an empty queue"
            );
        }
    }
}

/// A RUNNING child is ticked again with the same item (nothing is popped while it runs); a failing
/// child stops the loop with FAILURE; a succeeding child moves on to the next item.
#[test]
fn loops_keep_the_item_while_the_child_runs_and_stop_on_failure() {
    for (id, queue, items) in LOOPS {
        let child =
            r#"<ReactiveSequence><Record value="{v}"/><TestAction name="c" results="R,S,F"/></ReactiveSequence>"#;
        let (mut t, log) = tree(&loop_tree(id, queue, "", child));
        assert_eq!(t.tick_once().unwrap(), Running, "{id}");
        assert_eq!(t.tick_once().unwrap(), Running, "{id}");
        assert_eq!(taken(&log), [items[0], items[0]], "{id}: popped while the child ran");
        assert_eq!(t.tick_once().unwrap(), Failure, "{id}: child FAILURE ends the loop");
        assert_eq!(taken(&log), [items[1]], "{id}");
        assert_eq!(t.find("loop").unwrap().status, NodeStatus::Idle, "{id}");
        // The next run starts the literal queue over.
        assert_eq!(t.tick_once().unwrap(), Failure, "{id}");
        assert_eq!(taken(&log), [items[0]], "{id}");
    }
}

/// A queue on the blackboard (`queue="{q}"`) is shared, as BT.CPP's `SharedQueue<T>` (a
/// `shared_ptr<deque<T>>`): the loop pops it in place, so what a failing child left is where the
/// next run resumes, and a consumed queue stays empty (the next run returns `if_empty` at once).
#[test]
fn loops_pop_a_blackboard_queue_in_place() {
    let child = r#"<Sequence><Record value="{v}"/><ScriptCondition code="v != 2.5"/></Sequence>"#;
    let (mut t, log) = tree(&loop_tree("LoopDouble", "{q}", "", child));
    let q = SharedQueue::new([1.0, 2.5, 4.0]);
    t.set("q", q.clone());
    assert_eq!(t.tick_once().unwrap(), Running);
    assert_eq!(t.tick_once().unwrap(), Failure, "2.5 fails the condition");
    assert_eq!(taken(&log), ["1", "2.5"]);
    assert_eq!(q.len(), 1, "the caller's queue was popped in place");
    assert_eq!(
        t.tick_once().unwrap(),
        Running,
        "the next run resumes with what is left"
    );
    assert_eq!(taken(&log), ["4"]);
    assert_eq!(t.tick_once().unwrap(), Success);
    assert!(q.is_empty());
    assert_eq!(t.tick_once().unwrap(), Success, "a consumed shared queue stays empty");
    assert!(taken(&log).is_empty());

    // The same for the other element types.
    let (mut t, log) = tree(&loop_tree("LoopInt", "{q}", "", r#"<Record value="{v}"/>"#));
    t.set("q", SharedQueue::new([5, 6]));
    let statuses: Vec<_> = (0..4).map(|_| t.tick_once().unwrap()).collect();
    assert_eq!(statuses, [Running, Running, Success, Success]);
    assert_eq!(taken(&log), ["5", "6"]);
    let (mut t, log) = tree(&loop_tree(
        "LoopString",
        "{q}",
        r#" if_empty="FAILURE""#,
        r#"<Record value="{v}"/>"#,
    ));
    t.set("q", SharedQueue::new(["a".to_string()]));
    let statuses: Vec<_> = (0..3).map(|_| t.tick_once().unwrap()).collect();
    assert_eq!(statuses, [Running, Failure, Failure]);
    assert_eq!(taken(&log), ["a"]);
}

/// BT.CPP reads the `queue` port again before every pop (not only when the loop starts): a new
/// queue written into the entry while the loop runs is the one the next item comes from.
#[test]
fn loops_pop_from_the_queue_currently_in_the_entry() {
    const REFILL: &[PortSpec] = &[output_port::<SharedQueue<f64>>("q")];
    let log = Log::default();
    let mut f = factory(&log);
    f.register_sync_action("Refill", REFILL, |ctx| {
        ctx.set_output("q", SharedQueue::new([10.0, 20.0]))?;
        Ok(Success)
    });
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="Main">
  <LoopDouble queue="{q}" value="{v}">
    <Sequence>
      <Record value="{v}"/>
      <Refill _skipIf="v != 1" q="{q}"/>
    </Sequence>
  </LoopDouble>
</BehaviorTree></root>"#;
    let mut t = f.create_tree_from_text(xml, None).unwrap();
    t.set("q", SharedQueue::new([1.0, 2.0, 3.0]));
    let statuses: Vec<_> = (0..4).map(|_| t.tick_once().unwrap()).collect();
    assert_eq!(taken(&log), ["1", "10", "20"], "statuses {statuses:?}");
    assert_eq!(statuses, [Running, Running, Running, Success]);
}

/// A `queue` entry holding a string (here a SubTree literal, BT.CPP issue #1065) is parsed as a
/// literal queue, afresh on every run.
#[test]
fn loops_parse_a_string_entry_as_a_queue() {
    for (id, queue, items) in LOOPS {
        let xml = format!(
            r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="S" q="{queue}"/></BehaviorTree>
  <BehaviorTree ID="S"><{id} queue="{{q}}" value="{{v}}"><Record value="{{v}}"/></{id}></BehaviorTree>
</root>"#
        );
        let (mut t, log) = tree(&xml);
        for run in 0..2 {
            let statuses: Vec<_> = (0..=items.len()).map(|_| t.tick_once().unwrap()).collect();
            assert_eq!(statuses.last(), Some(&Success), "{id} run {run}: {statuses:?}");
            assert_eq!(taken(&log), *items, "{id} run {run}");
        }
    }
}

/// A `queue` entry that was never written is an error when the loop ticks, not an empty queue
/// (BT.CPP 4.10, measured: the tick throws "Any::cast failed because it is empty").
#[test]
fn loops_over_an_unset_entry_are_an_error() {
    for (id, _, _) in LOOPS {
        let (mut t, log) = tree(&loop_tree(
            id,
            "{nothing}",
            r#" if_empty="SUCCESS""#,
            r#"<Record value="{v}"/>"#,
        ));
        let r = t.tick_once();
        assert!(r.is_err(), "{id}: an unset queue entry gave {r:?}");
        assert!(taken(&log).is_empty(), "{id}");
    }
}

/// `queue` is untyped, as in BT.CPP 4.10 (its issue #969): loops of different element types
/// may name one entry; the tree loads, and the loop that finds a queue of another type in the
/// entry fails when it ticks.
#[test]
fn loops_of_different_types_on_one_queue_entry_fail_at_the_tick() {
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="Main">
  <Sequence>
    <LoopInt queue="{q}" value="{a}"><AlwaysSuccess/></LoopInt>
    <LoopDouble queue="{q}" value="{b}"><AlwaysSuccess/></LoopDouble>
  </Sequence>
</BehaviorTree></root>"#;
    let mut t = factory(&Log::default())
        .create_tree_from_text(xml, None)
        .expect("loads");
    t.set("q", SharedQueue::new([1, 2]));
    assert_eq!(t.tick_once().unwrap(), Running);
    assert_eq!(t.tick_once().unwrap(), Running);
    let err = t.tick_once().expect_err("LoopDouble over a queue of ints").to_string();
    assert!(err.contains("LoopDouble") && err.contains("queue"), "{err}");
    assert_eq!(t.get::<i32>("a"), Some(2));
}

/// A loop over an entry holding a `Vec<T>` (an upstream node's `std::vector<T>` output, BT.CPP
/// issue #969) copies it once per run and pops the copy.
#[test]
fn loops_accept_a_vector_entry() {
    let (mut t, log) = tree(&loop_tree("LoopInt", "{q}", "", r#"<Record value="{v}"/>"#));
    t.set("q", vec![4, 5]);
    let statuses: Vec<_> = (0..3).map(|_| t.tick_once().unwrap()).collect();
    assert_eq!(statuses, [Running, Running, Success]);
    assert_eq!(taken(&log), ["4", "5"]);
    assert_eq!(
        t.get::<Vec<i32>>("q"),
        Some(vec![4, 5]),
        "the vector itself is not popped"
    );
    let statuses: Vec<_> = (0..3).map(|_| t.tick_once().unwrap()).collect();
    assert_eq!(statuses, [Running, Running, Success], "a new run copies it again");
}

/// `value` is an output port of the loop's element type: it is written as that type, and a port
/// of another strong type on the same entry is a load error (BT.CPP's `OutputPort<T>("value")`).
#[test]
fn loop_value_port_has_the_element_type() {
    let (mut t, _) = tree(&loop_tree("LoopInt", "4", "", r#"<Record value="{v}"/>"#));
    t.tick_once().unwrap();
    assert_eq!(t.get::<i32>("v"), Some(4));
    let (mut t, _) = tree(&loop_tree("LoopDouble", "0.5", "", r#"<GetDouble value="{v}"/>"#));
    t.tick_once().unwrap();
    assert_eq!(t.get::<f64>("v"), Some(0.5));
    let (mut t, _) = tree(&loop_tree("LoopBool", "true", "", r#"<Record value="{v}"/>"#));
    t.tick_once().unwrap();
    assert_eq!(t.get::<bool>("v"), Some(true));
    let (mut t, _) = tree(&loop_tree("LoopString", "007", "", r#"<Record value="{v}"/>"#));
    t.tick_once().unwrap();
    assert_eq!(
        t.get::<String>("v").as_deref(),
        Some("007"),
        "kept as text, not read as a number"
    );

    let clash = loop_tree("LoopInt", "1", "", r#"<GetDouble value="{v}"/>"#);
    let err = match factory(&Log::default()).create_tree_from_text(&clash, None) {
        Ok(_) => panic!("LoopInt value read by a double port loaded"),
        Err(e) => e.to_string(),
    };
    assert!(
        err.contains("`v`") && err.contains("int") && err.contains("double"),
        "{err}"
    );
}

/// A bad item in a literal queue is a load error located at the attribute (BT.CPP throws from
/// `convertFromString` when the loop is created).
#[test]
fn loop_literal_with_a_bad_item_is_a_load_error() {
    for (id, bad) in [
        ("LoopDouble", "1.5;abc"),
        ("LoopInt", "1;x"),
        ("LoopBool", "true;maybe"),
    ] {
        let xml = loop_tree(id, bad, "", "<AlwaysSuccess/>");
        let errs = match factory(&Log::default()).load_str(&xml, "loop.xml") {
            Ok(_) => panic!("{id} queue=\"{bad}\" loaded"),
            Err(e) => e.errors,
        };
        assert_eq!(errs.len(), 1, "{errs:?}");
        assert_eq!((errs[0].file.as_str(), errs[0].line), ("loop.xml", 2), "{errs:?}");
        assert!(errs[0].message.contains("queue"), "{errs:?}");
    }
}

// ---------------------------------------------------------------------------------------------
// (c) <include path>
// ---------------------------------------------------------------------------------------------

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/include_fixtures")
}

fn load_errors(path: &Path) -> Vec<Diagnostic> {
    match Factory::new().load_file(path) {
        Ok(p) => panic!("{} loaded; warnings {:?}", path.display(), p.warnings()),
        Err(e) => e.errors,
    }
}

/// main.xml includes sub/a.xml, which includes `c.xml` (found next to a.xml, not the decoy next to
/// main.xml), which includes `deeper/d.xml`, which includes `../../shared/e.xml`: every relative
/// path is resolved against the folder of the file that contains the `<include>` (BT.CPP switches
/// its current path to the included file's folder while loading it).
#[test]
fn include_paths_are_relative_to_the_including_file_at_every_depth() {
    let mut t = Factory::new()
        .create_tree_from_file(fixtures().join("main.xml"), None)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(t.tick_once().unwrap(), Success);
    assert_eq!(t.get::<String>("trail").as_deref(), Some("ACDE"));
}

/// A relative path to the main file does not change that: includes follow the files, not the
/// working directory (cargo runs tests in the package folder, so this path is relative to it).
#[test]
fn include_paths_do_not_depend_on_how_the_main_file_was_named() {
    let rel = Path::new("tests/include_fixtures/main.xml");
    assert!(rel.exists(), "tests run in the package folder");
    let mut t = Factory::new()
        .create_tree_from_file(rel, None)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(t.tick_once().unwrap(), Success);
    assert_eq!(t.get::<String>("trail").as_deref(), Some("ACDE"));
}

/// XML given as text has no folder of its own: its includes resolve against the working directory
/// (BT.CPP's parser starts from `std::filesystem::current_path()`), and the included files' own
/// includes against their folders.
#[test]
fn includes_of_text_resolve_against_the_working_directory() {
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="tests/include_fixtures/sub/a.xml"/>
  <BehaviorTree ID="Main">
    <Sequence><SubTree ID="A"/><SubTree ID="C"/><SubTree ID="D"/><SubTree ID="E"/></Sequence>
  </BehaviorTree>
</root>"#;
    let mut t = Factory::new()
        .create_tree_from_text(xml, None)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(t.tick_once().unwrap(), Success);
    assert_eq!(t.get::<String>("trail").as_deref(), Some("ACDE"));
}

/// A missing included file is an error at the `file:line:column` of its `<include>` element, in
/// the file that contains it, naming the file it looked for.
#[test]
fn a_missing_include_is_located_at_its_include_element() {
    let main = fixtures().join("missing_include.xml");
    let errs = load_errors(&main);
    assert_eq!(errs.len(), 1, "{errs:?}");
    let e = &errs[0];
    assert_eq!(
        (e.file.as_str(), e.line, e.column),
        (main.to_str().unwrap(), 5, 5),
        "{e}"
    );
    assert!(e.message.contains("sub/not_there.xml"), "{e}");
    assert!(e.to_string().starts_with(&format!("{}:5:5: ", main.display())), "{e}");

    // One level down: the location is in the included file that has the broken <include>.
    let errs = load_errors(&fixtures().join("nested_missing_include.xml"));
    assert_eq!(errs.len(), 1, "{errs:?}");
    let e = &errs[0];
    assert!(e.file.ends_with("include_fixtures/sub/includes_missing.xml"), "{e}");
    assert_eq!((e.line, e.column), (5, 3), "{e}");
    assert!(e.message.contains("sub/gone/missing_too.xml"), "{e}");
}

/// Errors inside an included file are located in that file.
#[test]
fn errors_in_an_included_file_are_located_in_it() {
    let errs = load_errors(&fixtures().join("error_in_include.xml"));
    assert_eq!(errs.len(), 1, "{errs:?}");
    let e = &errs[0];
    assert!(e.file.ends_with("include_fixtures/sub/bad_node.xml"), "{e}");
    assert_eq!((e.line, e.column), (4, 7), "{e}");
    assert!(e.message.contains("AlwaysSucess"), "{e}");
}
