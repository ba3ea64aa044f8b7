//! Our navigation nodes driving a robot they did not start: `integration_tests/peer_sim/
//! omni_sim.py` (stock rclpy, Fast DDS) plays the robot (odometry in `base_footprint`, a
//! drifting `map -> odom` with an offset on `/tf`, TwistStamped commands, its own collision
//! check), and the stock rclpy client `send_goal.py` sends NavigateToPose goals in `map`.
//! nmpc_controller and bt_navigator run in-process, both with `global_frame: map`, so goals,
//! the robot pose (TF map <- odom <- base_footprint, re-read every control step) and the known
//! obstacle all live in `map`. Obstacles: the scenario's circle as a known obstacle, 5 cm
//! larger than it is (obstacle_layer is not part of this test; laser-only wiring is another
//! item of issue 10). Domain 131 (this helper's range 120-139).

use std::io::Read;
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use behavior_trees::navigator::Navigator;
use integration_tests::serial;
use nmpc_controller::node::NmpcControllerNode;
use params::ParamValue;
use ros_node::testing::Peer;
use ros_node::NodeConfig;

const DOMAIN: u16 = 131;

fn workspace() -> PathBuf {
    integration_tests::workspace()
}

/// One `send_goal.py` goal in `frame`; its stdout (one line per event) and exit status.
fn send_goal(peer: &Peer, x: &str, y: &str, yaw: &str, frame: &str, expect: &str) -> (String, Option<i32>) {
    let out = peer
        .command("send_goal.py", DOMAIN)
        .args([
            x,
            y,
            yaw,
            frame,
            "--expect",
            expect,
            "--timeout",
            "150",
            "--feedback-period",
            "5",
        ])
        .args(["--server-timeout", "30"])
        .output()
        .expect("send_goal.py runs");
    let text = String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr);
    (text, out.status.code())
}

fn result_line(out: &str) -> &str {
    out.lines().rev().find(|l| l.starts_with("result")).unwrap_or("")
}

/// SIGTERM (the simulator prints its JSON summary on it), then the summary.
fn stop_sim(mut sim: Child) -> serde_json::Value {
    let _ = Command::new("kill").arg("-TERM").arg(sim.id().to_string()).status();
    let mut stdout = String::new();
    if let Some(mut s) = sim.stdout.take() {
        let _ = s.read_to_string(&mut stdout);
    }
    let _ = sim.wait();
    serde_json::from_str(stdout.trim()).unwrap_or_else(|e| panic!("omni_sim summary is not JSON ({e}): {stdout}"))
}

#[test]
fn a_goal_in_map_from_the_stock_rclpy_client_reaches_the_goal_on_the_independent_simulator() {
    let Some(peer) = Peer::find(&["send_goal.py"]) else {
        return;
    };
    serial(|| async move {
        let ws = workspace();
        let sim = peer
            .python_command(DOMAIN)
            .arg(ws.join("integration_tests/peer_sim/omni_sim.py"))
            .args([
                "--scenario",
                &ws.join("scenarios/paper_sim1.yaml").display().to_string(),
            ])
            .args(["--rtf", "4", "--max-time", "600"])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("omni_sim.py starts");
        let common = |name: &str| {
            NodeConfig::new(name, DOMAIN)
                .param("use_sim_time", ParamValue::Boolean(true))
                .param("enable_stamped_cmd_vel", ParamValue::Boolean(true))
                .param("robot_base_frame", ParamValue::String("base_footprint".into()))
                .param("global_frame", ParamValue::String("map".into()))
        };
        let nmpc = ros_node::spawn::<NmpcControllerNode>(
            common("nmpc_controller").param("known_obstacles", ParamValue::DoubleArray(vec![1.0, 0.0, 1.05])),
        )
        .expect("nmpc_controller");
        let nav = ros_node::spawn::<Navigator>(common("bt_navigator")).expect("bt_navigator");

        let peer2 = peer.clone();
        let (unknown, bad, good) = tokio::task::spawn_blocking(move || {
            let unknown = send_goal(&peer2, "1.0", "1.0", "0.0", "mapp", "ABORTED");
            let bad = send_goal(&peer2, "nan", "0.79", "0.0", "map", "ABORTED");
            let good = send_goal(&peer2, "2.52", "0.79", "0.0", "map", "SUCCEEDED");
            (unknown, bad, good)
        })
        .await
        .expect("client thread");
        let summary = stop_sim(sim);
        let _ = nav.stop(Duration::from_secs(3)).await;
        let _ = nmpc.stop(Duration::from_secs(3)).await;

        let r = result_line(&unknown.0);
        assert!(
            unknown.1 == Some(0) && r.contains("error_code=9002") && r.contains("mapp"),
            "goal in an unknown frame: {}",
            unknown.0
        );
        let r = result_line(&bad.0);
        assert!(
            bad.1 == Some(0) && r.contains("error_code=9000") && r.contains("pose.position.x"),
            "NaN goal: {}",
            bad.0
        );
        assert_eq!(good.1, Some(0), "goal in map: {}\nsummary {summary}", good.0);
        assert!(result_line(&good.0).contains("status=SUCCEEDED"), "{}", good.0);
        assert_eq!(summary["contacts"], 0, "the simulator saw contacts: {summary}");
        let d = summary["goal_distance_m"].as_f64().expect("goal_distance_m");
        assert!(d <= 0.06, "true final pose {d} m from the goal in map: {summary}");
        println!(
            "peer_sim sim1 in map: goal distance {d:.3} m, min clearance {} m, sim time {} s, {}",
            summary["min_clearance_m"],
            summary["sim_time_s"],
            result_line(&good.0)
        );
    });
}
