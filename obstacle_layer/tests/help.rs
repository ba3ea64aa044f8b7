//! `obstacle_layer --help` lists its topics and parameters and exits 0 without touching DDS.

#[test]
fn help_lists_topics_and_parameters() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_obstacle_layer"))
        .arg("--help")
        .output()
        .expect("runs");
    assert!(out.status.success(), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout);
    for word in [
        "scan_topics",
        "global_frame",
        "robot_base_frame",
        "transform_tolerance",
        "~/clear_entirely_obstacle_layer",
        "obstacles",
    ] {
        assert!(text.contains(word), "`{word}` missing from:\n{text}");
    }
}
