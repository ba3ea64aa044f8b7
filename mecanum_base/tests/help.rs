//! `mecanum_sim --help` and `base_controller --help` list their topics and parameters and exit 0
//! without touching DDS.

fn help(exe: &str) -> String {
    let out = std::process::Command::new(exe).arg("--help").output().expect("runs");
    assert!(out.status.success(), "{out:?}");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn every_node_binary_answers_help() {
    let sim = help(env!("CARGO_BIN_EXE_mecanum_sim"));
    for word in [
        "scan_rate_hz",
        "map_to_odom",
        "map_to_odom_drift",
        "/clock",
        "rosgraph_msgs/Clock",
    ] {
        assert!(sim.contains(word), "`{word}` missing from:\n{sim}");
    }
    let base = help(env!("CARGO_BIN_EXE_base_controller"));
    for word in ["cmd_vel", "wheel_commands", "enable_stamped_cmd_vel"] {
        assert!(base.contains(word), "`{word}` missing from:\n{base}");
    }
}
