//! Nav2-style trees (our own, in Humble / Jazzy / main flavours) validate against a Nav2-like
//! `<TreeNodesModel>` alone, without any plugin, as Groot2 does; mistakes are still caught.

use std::path::{Path, PathBuf};

use bt_runtime::{Factory, Severity};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/nav2")
}

fn check(file: &Path) -> Vec<bt_runtime::Diagnostic> {
    Factory::new().check_files(&[file], Some(&dir().join("nav2_like_tree_nodes.xml")))
}

#[test]
fn nav2_style_trees_validate_against_the_model() {
    let trees = [
        "humble_navigate_to_pose_w_replanning_and_recovery.xml",
        "humble_navigate_through_poses_w_replanning_and_recovery.xml",
        "jazzy_navigate_to_pose_w_replanning_and_recovery.xml",
        "jazzy_navigate_to_pose_w_replanning_goal_patience_and_recovery.xml",
        "main_navigate_through_poses_w_replanning_and_recovery.xml",
    ];
    for t in trees {
        let diags = check(&dir().join(t));
        let errors: Vec<_> = diags.iter().filter(|d| d.severity == Severity::Error).collect();
        assert!(errors.is_empty(), "{t}: {errors:#?}");
        let v3 = diags
            .iter()
            .any(|d| d.severity == Severity::Warning && d.message.contains("v3"));
        assert_eq!(
            v3,
            t.starts_with("humble"),
            "{t}: v3 warning expected only for Humble files: {diags:?}"
        );
    }
}

#[test]
fn without_the_model_nav2_nodes_are_unknown() {
    let f = dir().join("jazzy_navigate_to_pose_w_replanning_and_recovery.xml");
    let diags = Factory::new().check_files(&[&f], None);
    assert!(
        diags
            .iter()
            .any(|d| d.message.starts_with("unknown node `ComputePathToPose`")),
        "{diags:#?}"
    );
}

#[test]
fn model_catches_typos_and_type_errors() {
    let tmp = std::env::temp_dir().join(format!("bt_nav2_bad_{}.xml", std::process::id()));
    std::fs::write(
        &tmp,
        r#"<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <PipelineSequence>
      <ComputePathToPose goal="{goal}" path="{path}" planer_id="GridBased"/>
      <FollowPath path="{goal}"/>
      <Spin spin_dist="a lot"/>
      <FolowPath path="{path}"/>
    </PipelineSequence>
  </BehaviorTree>
</root>"#,
    )
    .unwrap();
    let diags = check(&tmp);
    let _ = std::fs::remove_file(&tmp);
    let msgs: Vec<String> = diags
        .iter()
        .map(|d| format!("{}:{}: {}", d.line, d.column, d.message))
        .collect();
    let want = [
        "4:54: `ComputePathToPose` has no port `planer_id`; did you mean `planner_id`?",
        "6:24: bad value `a lot` for port `spin_dist` of `Spin` (type double)",
        "7:7: unknown node `FolowPath`; did you mean `FollowPath`?",
    ];
    for w in want {
        assert!(msgs.iter().any(|m| m.starts_with(w)), "missing {w} in {msgs:#?}");
    }
}

#[test]
fn type_mismatch_through_the_model() {
    let tmp = std::env::temp_dir().join(format!("bt_nav2_types_{}.xml", std::process::id()));
    std::fs::write(
        &tmp,
        r#"<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <ComputePathToPose goal="{goal}" path="{path}"/>
      <FollowPath path="{goal}"/>
    </Sequence>
  </BehaviorTree>
</root>"#,
    )
    .unwrap();
    let diags = check(&tmp);
    let _ = std::fs::remove_file(&tmp);
    assert_eq!(diags.len(), 1, "{diags:#?}");
    assert!(
        diags[0]
            .message
            .contains("blackboard entry `goal` has type `geometry_msgs::msg::PoseStamped`"),
        "{diags:#?}"
    );
    assert_eq!((diags[0].line, diags[0].column), (5, 19));
}

/// Nav2 main's `nav2_tree_nodes.xml` writes an InOut port as `<bidirectional_port>` (Groot2's
/// tag): the model is read (it used to be refused as an unknown tag), so a tree using the port
/// checks clean and a misspelt port is still caught.
#[test]
fn bidirectional_port_in_a_model_is_read() {
    let check_body = |attr: &str| {
        let tmp = std::env::temp_dir().join(format!("bt_nav2_bidir_{}_{attr}.xml", std::process::id()));
        std::fs::write(
            &tmp,
            format!(
                r#"<root BTCPP_format="4">
  <TreeNodesModel>
    <Control ID="PersistentSequence">
      <bidirectional_port name="current_child_idx" type="int">The index of the current child.</bidirectional_port>
    </Control>
  </TreeNodesModel>
  <BehaviorTree ID="Main">
    <PersistentSequence {attr}="{{idx}}">
      <AlwaysSuccess/>
    </PersistentSequence>
  </BehaviorTree>
</root>"#
            ),
        )
        .unwrap();
        let diags = Factory::new().check_files(&[&tmp], None);
        let _ = std::fs::remove_file(&tmp);
        diags
            .into_iter()
            .filter(|d| d.severity == Severity::Error)
            .map(|d| d.message)
            .collect::<Vec<_>>()
    };
    assert_eq!(check_body("current_child_idx"), Vec::<String>::new());
    let typo = check_body("current_child_idz");
    assert!(typo.iter().any(|m| m.contains("current_child_idz")), "{typo:#?}");
}
