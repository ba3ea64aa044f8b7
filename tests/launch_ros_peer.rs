//! A real ROS 2 user (rclpy on Fast DDS: `ros-peer/send_goal.py`) drives `omninav launch` over
//! DDS on loopback: a NavigateToPose goal with feedback to SUCCEEDED, a cancel (CANCELED), a
//! preemption (goal 1 ends, goal 2 SUCCEEDED). Domain 100.
//!
//! The peer lives in `OMNINAV_PEER_DIR` (default `<workspace>/../shared/ros-peer`), its venv in
//! `OMNINAV_PEER_VENV` (default `<workspace>/.venv-ros`; make it with
//! `bash $OMNINAV_PEER_DIR/setup.sh $OMNINAV_PEER_VENV`). Without the venv the test prints why and
//! passes, unless `OMNINAV_REQUIRE_PEER` is set (CI), where a missing peer fails it.

use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::Duration;

const DOMAIN: u16 = 100;

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The peer, or None with the reason printed (a panic when it is required).
fn peer() -> Option<ros_node::testing::Peer> {
    ros_node::testing::Peer::find(&["send_goal.py"])
}

/// `omninav launch` on DOMAIN; kills it (SIGTERM, then SIGKILL) when dropped.
struct Launch(Child);

impl Drop for Launch {
    fn drop(&mut self) {
        let _ = Command::new("kill").args(["-TERM", &self.0.id().to_string()]).status();
        for _ in 0..50 {
            if matches!(self.0.try_wait(), Ok(Some(_))) {
                return;
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn launch() -> Launch {
    let mut child = Command::new(env!("CARGO_BIN_EXE_omninav"))
        // The shipped params file says `scenario: ""`, `publish_clock: false`, `use_sim_time:
        // false`; the command line's scenario (and the sim time it needs) must win.
        .args([
            "launch",
            "--params",
            "omninav_bringup/params/omninav.yaml",
            "--scenario",
            "scenarios/paper_sim1.yaml",
            "--real-time-factor",
            "4",
        ])
        .current_dir(workspace())
        .env("ROS_DOMAIN_ID", DOMAIN.to_string())
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
        .env("RUST_LOG", "warn,rustdds=off,ros2_client=off")
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("omninav launch starts");
    let stdout = child.stdout.take().expect("stdout");
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    let launch = Launch(child);
    // Logs go to stderr; stdout's first line is the ready line.
    let line = rx
        .recv_timeout(Duration::from_secs(60))
        .expect("omninav launch prints ready");
    assert!(line.starts_with("ready domain=100"), "{line}");
    launch
}

/// Runs send_goal.py with `args`; returns (exit code, stdout).
fn send_goal(peer: &ros_node::testing::Peer, args: &[&str]) -> (i32, String) {
    let out = peer
        .command("send_goal.py", DOMAIN)
        .args(args)
        .output()
        .expect("send_goal.py runs");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    eprintln!(
        "send_goal.py {args:?}:\n{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.code().unwrap_or(-1), stdout)
}

fn results(out: &str) -> Vec<&str> {
    out.lines().filter(|l| l.starts_with("result ")).collect()
}

#[test]
fn a_ros2_user_sends_cancels_and_preempts_navigate_to_pose_goals() {
    let Some(peer) = peer() else { return };
    let _launch = launch();

    // Goal: accepted, feedback, SUCCEEDED.
    let (code, out) = send_goal(
        &peer,
        &[
            "2.52",
            "0.79",
            "0.0",
            "odom",
            "--timeout",
            "90",
            "--server-timeout",
            "30",
        ],
    );
    assert!(out.lines().any(|l| l.starts_with("accepted goal=1")), "{out}");
    let feedback: Vec<&str> = out.lines().filter(|l| l.starts_with("feedback goal=1")).collect();
    assert!(feedback.len() >= 3, "feedback lines: {}", feedback.len());
    assert!(feedback.iter().any(|l| l.contains("distance_remaining=")), "{out}");
    let r = results(&out);
    assert!(
        r.len() == 1 && r[0].contains("status=SUCCEEDED") && r[0].contains("error_code=0"),
        "{out}"
    );
    assert_eq!(code, 0, "{out}");

    // Cancel 2 s after acceptance: CANCELED (exit 0 with --cancel-after).
    let (code, out) = send_goal(
        &peer,
        &["2.6", "-1.2", "0.5", "odom", "--cancel-after", "2", "--timeout", "60"],
    );
    let r = results(&out);
    assert!(r.len() == 1 && r[0].contains("status=CANCELED"), "{out}");
    assert_eq!(code, 0, "{out}");

    // Preempt 2 s after acceptance: goal 1 ends without success, goal 2 SUCCEEDED.
    let (code, out) = send_goal(
        &peer,
        &[
            "0.3",
            "-1.3",
            "0.0",
            "odom",
            "--preempt-after",
            "2",
            "2.6",
            "-1.2",
            "0.5",
            "--timeout",
            "90",
        ],
    );
    let r = results(&out);
    assert!(r.len() == 2, "{out}");
    let g1 = r
        .iter()
        .find(|l| l.starts_with("result goal=1"))
        .expect("goal 1 result");
    let g2 = r
        .iter()
        .find(|l| l.starts_with("result goal=2"))
        .expect("goal 2 result");
    assert!(!g1.contains("status=SUCCEEDED"), "{out}");
    assert!(g2.contains("status=SUCCEEDED"), "{out}");
    assert_eq!(code, 0, "{out}");
}
