//! `omninav bt check|nodes|run` as users and scripts call them: exit codes and output formats.

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

use std::path::PathBuf;
use std::process::Command;

fn omninav(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_omninav"))
        .args(args)
        .output()
        .expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn write(name: &str, xml: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("bt_cli_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, xml).unwrap();
    p
}

#[test]
fn run_prints_status_ticks_and_sorted_blackboard() {
    let f = write(
        "run.xml",
        r#"<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="n := 0; half := 0.5; name := 'bot'; ok := true; big := 1e21"/>
      <KeepRunningUntilFailure>
        <Script code="n += 1" _successIf="n >= 3" _failureIf="n >= 3"/>
      </KeepRunningUntilFailure>
    </Sequence>
  </BehaviorTree>
</root>"#,
    );
    let (code, out, _) = omninav(&["bt", "run", f.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}");
    assert_eq!(
        out.trim(),
        r#"{"status": "FAILURE", "ticks": ["RUNNING","RUNNING","RUNNING","FAILURE"], "blackboard": {"big":"1e21","half":"0.5","n":"3","name":"bot","ok":"1"}}"#
    );
}

#[test]
fn run_stops_after_max_ticks() {
    let f = write(
        "sleep.xml",
        r#"<root BTCPP_format="4"><BehaviorTree ID="Main"><Sleep msec="100000"/></BehaviorTree></root>"#,
    );
    let (code, out, _) = omninav(&["bt", "run", f.to_str().unwrap(), "--max-ticks", "3"]);
    assert_eq!(code, 0);
    assert_eq!(
        out.trim(),
        r#"{"status": "RUNNING", "ticks": ["RUNNING","RUNNING","RUNNING"], "blackboard": {}}"#
    );
}

#[test]
fn run_selects_tree_and_reports_load_errors_as_json() {
    let f = write(
        "two.xml",
        r#"<root BTCPP_format="4">
  <BehaviorTree ID="A"><Script code="a := 1"/></BehaviorTree>
  <BehaviorTree ID="B"><Script code="b := 2"/></BehaviorTree>
</root>"#,
    );
    let (code, out, _) = omninav(&["bt", "run", f.to_str().unwrap(), "--tree", "B"]);
    assert_eq!(code, 0);
    assert_eq!(
        out.trim(),
        r#"{"status": "SUCCESS", "ticks": ["SUCCESS"], "blackboard": {"b":"2"}}"#
    );
    let bad = write(
        "bad.xml",
        r#"<root BTCPP_format="4"><BehaviorTree ID="M"><Nope/></BehaviorTree></root>"#,
    );
    let (code, out, _) = omninav(&["bt", "run", bad.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(out.starts_with(r#"{"status": "ERROR", "error": ""#), "{out}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["status"], "ERROR");
    assert!(
        v["error"]
            .as_str()
            .unwrap()
            .contains("bad.xml:1:45: unknown node `Nope`"),
        "{out}"
    );
}

#[test]
fn check_lists_every_error_and_exits_1() {
    let good = write(
        "good.xml",
        r#"<root BTCPP_format="4"><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>"#,
    );
    let (code, out, _) = omninav(&["bt", "check", good.to_str().unwrap()]);
    assert_eq!((code, out.as_str()), (0, ""));
    let bad = write(
        "bad2.xml",
        "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n<Sequence>\n<Fallbak/>\n<Repeat><AlwaysSuccess/></Repeat>\n</Sequence>\n</BehaviorTree>\n</root>",
    );
    let (code, out, _) = omninav(&["bt", "check", good.to_str().unwrap(), bad.to_str().unwrap()]);
    assert_eq!(code, 1);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 2, "{out}");
    assert!(
        lines[0].ends_with("bad2.xml:4:1: unknown node `Fallbak`; did you mean `Fallback`?"),
        "{out}"
    );
    assert!(
        lines[1].ends_with("bad2.xml:5:1: `Repeat` is missing its required port `num_cycles`"),
        "{out}"
    );
}

#[test]
fn check_with_a_model_file_knows_foreign_nodes() {
    let model = write(
        "model.xml",
        r#"<root BTCPP_format="4"><TreeNodesModel><Action ID="Dock"><input_port name="station" type="int"/></Action></TreeNodesModel></root>"#,
    );
    let tree = write(
        "dock.xml",
        r#"<root BTCPP_format="4"><BehaviorTree ID="M"><Dock station="3"/></BehaviorTree></root>"#,
    );
    let (code, out, _) = omninav(&["bt", "check", tree.to_str().unwrap()]);
    assert_eq!(code, 1, "{out}");
    let (code, out, _) = omninav(&[
        "bt",
        "check",
        tree.to_str().unwrap(),
        "--model",
        model.to_str().unwrap(),
    ]);
    assert_eq!((code, out.as_str()), (0, ""));
}

#[test]
fn nodes_prints_the_model_xml() {
    let (code, out, _) = omninav(&["bt", "nodes"]);
    assert_eq!(code, 0);
    assert!(out.contains("<TreeNodesModel>"));
    assert!(out.contains(r#"<Decorator ID="Repeat">"#));
    assert!(out.contains(r#"<input_port name="num_cycles" type="int">"#), "{out}");
    assert!(out.contains(r#"<Control ID="RecoveryNode">"#));
    assert!(out.contains(r#"<input_port name="number_of_retries" type="int" default="1">"#));
    assert!(out.contains(r#"<Action ID="Sleep">"#));
}

#[test]
fn check_knows_the_navigators_nodes_and_nav2s_catalogue() {
    let trees = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("behavior_trees/trees");
    for t in [
        "navigate_paper.xml",
        "navigate_to_pose_nav2_style.xml",
        "navigate_through_poses_nav2_style.xml",
    ] {
        let (code, out, err) = omninav(&["bt", "check", trees.join(t).to_str().unwrap()]);
        assert_eq!((code, out.as_str()), (0, ""), "{t}: {err}");
    }
    let typo = write(
        "typo.xml",
        r#"<root BTCPP_format="4"><BehaviorTree ID="M"><FollowPath path="{path}" controler_id="X"/></BehaviorTree></root>"#,
    );
    let (code, out, _) = omninav(&["bt", "check", typo.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(out.contains("controler_id"), "{out}");
    let (_, nodes, _) = omninav(&["bt", "nodes"]);
    assert!(nodes.contains(r#"<Action ID="FollowPath">"#), "{nodes}");
}

/// Issue 14: `Repeat num_cycles="-1"` over a synchronous child yields between cycles (BT.CPP 4's
/// RUNNING + wake-up), so `bt run` stops at `--max-ticks` instead of spinning inside one tick.
#[test]
fn run_stops_an_endless_repeat_at_max_ticks() {
    let f = write(
        "endless.xml",
        r#"<root BTCPP_format="4"><BehaviorTree ID="Main">
  <Repeat num_cycles="-1"><Script code="n := 1"/></Repeat>
</BehaviorTree></root>"#,
    );
    let (code, out, _) = omninav(&["bt", "run", f.to_str().unwrap(), "--max-ticks", "4"]);
    assert_eq!(code, 0, "{out}");
    assert_eq!(
        out.trim(),
        r#"{"status": "RUNNING", "ticks": ["RUNNING","RUNNING","RUNNING","RUNNING"], "blackboard": {"n":"1"}}"#
    );
}

/// A FIFO, `/dev/zero`, a too large file, as the tree or as an `<include>`: refused at once with
/// a located error naming the limit (a FIFO would block the read, `/dev/zero` never ends).
#[cfg(unix)]
#[test]
fn run_refuses_unbounded_tree_files_at_once() {
    let dir = std::env::temp_dir().join(format!("bt_cli_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let fifo = dir.join("tree.fifo");
    let _ = std::fs::remove_file(&fifo);
    let made = Command::new("mkfifo").arg(&fifo).status().expect("mkfifo runs");
    assert!(made.success());
    for path in [fifo.to_str().unwrap(), "/dev/zero"] {
        let (code, out, _) = omninav(&["bt", "run", path]);
        assert_eq!(code, 1, "{out}");
        assert!(out.contains("not a regular file"), "{path}: {out}");
        let include = write(
            "include_dev.xml",
            &format!(
                r#"<root BTCPP_format="4"><include path="{path}"/><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>"#
            ),
        );
        let (code, out, _) = omninav(&["bt", "check", include.to_str().unwrap()]);
        assert_eq!(code, 1, "{out}");
        assert!(
            out.contains("include_dev.xml:1:24: cannot read included file") && out.contains("not a regular file"),
            "{path}: {out}"
        );
    }
    let big = dir.join("big.xml");
    let mut text = String::from(r#"<root BTCPP_format="4"><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree>"#);
    text.push_str(&"<!-- padding -->".repeat(600_000));
    text.push_str("</root>");
    std::fs::write(&big, text).unwrap();
    let (code, out, _) = omninav(&["bt", "run", big.to_str().unwrap()]);
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("8388608-byte limit (LoaderSettings::max_file_bytes)"),
        "{out}"
    );
}

/// 100,000 attributes on one element, 100,000 nested elements: rejected fast, located, naming
/// the limit.
#[test]
fn check_rejects_huge_attribute_counts_and_nesting_fast() {
    let mut attrs = String::new();
    for i in 0..100_000 {
        attrs.push_str(&format!(" a{i}=\"1\""));
    }
    let wide = write(
        "wide.xml",
        &format!(r#"<root BTCPP_format="4"><BehaviorTree ID="M"><AlwaysSuccess{attrs}/></BehaviorTree></root>"#),
    );
    let deep = write(
        "deep.xml",
        &format!(
            r#"<root BTCPP_format="4"><BehaviorTree ID="M">{}{}</BehaviorTree></root>"#,
            "<Inverter>".repeat(100_000),
            "</Inverter>".repeat(100_000)
        ),
    );
    let (code, out, _) = omninav(&["bt", "check", wide.to_str().unwrap()]);
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("wide.xml:1:45: <AlwaysSuccess> has more than 256 attributes (LoaderSettings::max_attributes)"),
        "{out}"
    );
    let (code, out, _) = omninav(&["bt", "check", deep.to_str().unwrap()]);
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("elements nested deeper than 256 levels (LoaderSettings::max_depth)"),
        "{out}"
    );
}

/// Nav2's `nav2_tree_nodes.xml` shape (issue 12): comments, `<bidirectional_port>`, empty
/// `<Decorator>` bodies, descriptions in quotes, `default` attributes, built-in IDs declared again.
#[test]
fn check_accepts_a_nav2_style_model_file() {
    let model = write(
        "nav2_model.xml",
        r#"<?xml version="1.0"?>
<!-- a model in the shape of nav2_behavior_tree/nav2_tree_nodes.xml -->
<root BTCPP_format="4">
  <TreeNodesModel>
    <!-- ####### ACTION NODES ####### -->
    <Action ID="SmoothPath">
      <input_port name="smoother_id" default="SmoothPath"/>
      <output_port name="error_code_id">"Smooth Path error code"</output_port>
    </Action>
    <Condition ID="IsStuck"/>
    <Control ID="RoundRobin">
      <input_port name="wrap_around" default="false">Enable wrap-around</input_port>
    </Control>
    <Control ID="PersistentSequence">
      <bidirectional_port name="current_child_idx">Index of the child to execute</bidirectional_port>
    </Control>
    <Decorator ID="SingleTrigger">
    </Decorator>
  </TreeNodesModel>
</root>"#,
    );
    let tree = write(
        "nav2_use.xml",
        r#"<root BTCPP_format="4"><BehaviorTree ID="M">
  <PersistentSequence current_child_idx="{idx}">
    <SmoothPath error_code_id="{code}"/>
    <SingleTrigger><IsStuck/></SingleTrigger>
  </PersistentSequence>
</BehaviorTree></root>"#,
    );
    let (code, out, _) = omninav(&[
        "bt",
        "check",
        tree.to_str().unwrap(),
        "--model",
        model.to_str().unwrap(),
    ]);
    assert_eq!((code, out.as_str()), (0, ""));
}
