//! `omninav bt check|nodes|run` as users and scripts call them: exit codes and output formats.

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
        r#"{"status": "FAILURE", "ticks": ["RUNNING","RUNNING","RUNNING","FAILURE"], "blackboard": {"big":"1e21","half":"0.5","n":"3","name":"bot","ok":"true"}}"#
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
