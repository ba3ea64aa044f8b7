//! Issue 9's interop promises, checked with the stock ROS 2 peer (rclpy 9 on Fast DDS,
//! `../shared/ros-peer`; our side of the talk is `tests/peer/interop.py`), each test on its own
//! domain in 160..169:
//! * every node of the stack answers `ros2 param dump` + describe of every name, and its
//!   `get_parameters` answers after it; a request sent the moment rclpy sees the service (our
//!   side of discovery maybe not done) is answered;
//! * a ComputePathToPose result of 500 poses arrives intact (node defaults: `result_max_poses` 0);
//! * a NavigateThroughPoses result arrives; 200 back-to-back `get_parameters` calls while the
//!   robot drives are all answered (p50/p99 printed, not asserted);
//! * start-ups of a node process against a running rclpy driver all match its `odom` and
//!   `cmd_vel` within 5 s, counted from the rclpy side (`OMNINAV_INTEROP_STARTUPS`, default 10);
//! * a node process paused with SIGSTOP (2 s and 10 s; `OMNINAV_INTEROP_PAUSES_S`) serves
//!   parameter requests and publishes again after SIGCONT (30 s does not yet: an ignored test
//!   says why);
//! * a 200 KB topic message arrives intact (`OMNINAV_INTEROP_TOPIC_BYTES`; 2 MB only late: a
//!   rustdds 0.15.1 repair limit, see the test).
//!
//! Skipped (with a printed reason) only when the peer is absent and OMNINAV_REQUIRE_PEER is not
//! set (CI sets it).

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

use integration_tests::{scenario, serial, Harness, READY_TIMEOUT};
use interfaces::sensor_msgs::LaserScan;
use interfaces::std_msgs::Header;
use omninav::stack::{NodeKind, Stack, StackOptions};
use params::{NoParams, NodeParams};
use ros_node::testing::Peer;
use ros_node::{qos, Node, NodeConfig, NodeRuntime};
use serde_json::Value;
use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

fn peer() -> Option<Peer> {
    Peer::find(&["send_goal.py"])
}

fn script() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/peer/interop.py")
}

/// `interop.py ARGS` on `domain`; its last stdout line as JSON (panics with its output otherwise).
fn interop_json(peer: &Peer, domain: u16, args: &[&str]) -> Value {
    let out = peer
        .python_command(domain)
        .arg(script())
        .args(args)
        .output()
        .expect("running interop.py");
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    let last = stdout.lines().last().unwrap_or("");
    let v: Value =
        serde_json::from_str(last).unwrap_or_else(|e| panic!("interop.py {args:?}: no JSON ({e}): {stdout}\n{stderr}"));
    assert!(
        out.status.success() && v.get("error").is_none(),
        "interop.py {args:?} failed: {stdout}\n{stderr}"
    );
    v
}

async fn interop_async(peer: &Peer, domain: u16, args: &[&str]) -> Value {
    let (peer, args) = (peer.clone(), args.iter().map(|s| s.to_string()).collect::<Vec<_>>());
    tokio::task::spawn_blocking(move || {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        interop_json(&peer, domain, &args)
    })
    .await
    .unwrap()
}

/// (name, ROS type id, description, read_only) of every parameter node `N` declares.
fn declared<N: Node>() -> Vec<(String, u8, String, bool)> {
    <N::Params as NodeParams>::specs()
        .iter()
        .map(|s| {
            (
                s.name.to_string(),
                s.param_type as u8,
                s.description.to_string(),
                s.read_only,
            )
        })
        .collect()
}

fn declared_by(kind: NodeKind) -> Vec<(String, u8, String, bool)> {
    match kind {
        NodeKind::Simulator => declared::<mecanum_base::node::MecanumSim>(),
        NodeKind::ObstacleLayer => declared::<obstacle_layer::node::ObstacleLayerNode>(),
        NodeKind::BaseController => declared::<mecanum_base::node::BaseController>(),
        NodeKind::NmpcController => declared::<nmpc_controller::node::NmpcControllerNode>(),
        NodeKind::BtNavigator => declared::<behavior_trees::Navigator>(),
    }
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let i = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[i.min(sorted.len() - 1)]
}

/// Issue 9: `ros2 param dump` and describe of all names hung (replies > ~1.4 KB), and after one
/// lost reply `get_parameters` never answered again. For every node as the stack starts it:
/// list, get all, describe all (one request, and one request per name) agree with what the
/// node declares, and a get afterwards answers. Then a fresh rclpy process sends a request the
/// moment its client sees the service (rclpy's side of discovery done; ours, i.e. our reply
/// writer matching its reply reader, not necessarily), without retry: every node answers it.
/// Sent before rclpy sees the service at all, a request is lost by Fast DDS's volatile request
/// writer, between two stock rclpy nodes too (5 of 8 in a trial): not a promise ROS 2 makes.
#[test]
fn every_node_answers_a_full_parameter_dump_and_an_early_request() {
    let Some(peer) = peer() else { return };
    serial(|| async {
        let domain = 160;
        let stack = Stack::start(StackOptions::new(scenario("paper_sim1"), domain)).expect("stack starts");
        for kind in NodeKind::ALL {
            let fqn = format!("/{}", kind.node_name());
            let v = interop_async(&peer, domain, &["dump", &fqn]).await;
            let names: Vec<&str> = v["names"]
                .as_array()
                .unwrap()
                .iter()
                .map(|n| n.as_str().unwrap())
                .collect();
            let declared = declared_by(kind);
            let mut expected: Vec<&str> = declared.iter().map(|d| d.0.as_str()).collect();
            expected.push(ros_node::param_server::USE_SIM_TIME);
            let (mut got_sorted, mut expected_sorted) = (names.clone(), expected.clone());
            got_sorted.sort_unstable();
            expected_sorted.sort_unstable();
            assert_eq!(got_sorted, expected_sorted, "{fqn}: listed names");
            assert_eq!(
                v["values"].as_u64(),
                Some(names.len() as u64),
                "{fqn}: a value per name"
            );
            assert_eq!(
                v["descriptors"].as_u64(),
                Some(names.len() as u64),
                "{fqn}: a descriptor per name"
            );
            for (name, ty, description, read_only) in &declared {
                let p = &v["params"][name.as_str()];
                assert_eq!(p["described_name"].as_str(), Some(name.as_str()), "{fqn} {name}");
                assert_eq!(p["type"].as_u64(), Some(u64::from(*ty)), "{fqn} {name}: described type");
                assert_eq!(
                    p["value_type"].as_u64(),
                    Some(u64::from(*ty)),
                    "{fqn} {name}: value type"
                );
                assert_eq!(p["description"].as_str(), Some(description.as_str()), "{fqn} {name}");
                assert_eq!(p["read_only"].as_bool(), Some(*read_only), "{fqn} {name}: read_only");
                assert_eq!(
                    p["same_one_by_one"].as_bool(),
                    Some(true),
                    "{fqn} {name}: describe alone"
                );
            }
            assert_eq!(
                v["get_after"].as_u64(),
                Some(1),
                "{fqn}: get_parameters answers after the dump"
            );
            println!(
                "{fqn}: {} parameters listed, got and described ({} describe requests) in {:.3} s",
                names.len(),
                names.len() + 1,
                v["dump_s"].as_f64().unwrap()
            );
        }
        for kind in NodeKind::ALL {
            let fqn = format!("/{}", kind.node_name());
            let v = interop_async(&peer, domain, &["early", &fqn]).await;
            assert_eq!(
                v["answered"].as_bool(),
                Some(true),
                "{fqn}: a request sent before discovery completed: {v}"
            );
            println!(
                "{fqn}: request sent {:.3} s after rclpy started looking, answered after {:.3} s",
                v["seen_after_s"].as_f64().unwrap(),
                v["latency_s"].as_f64().unwrap()
            );
        }
        stack.shutdown().await;
    });
}

/// Issue 9: a ComputePathToPose result of 16 or more poses never reached rclpy. The node with
/// its defaults (`result_max_poses` 0 = all) plans a straight route of 49.9 m at 0.1 m spacing:
/// 500 poses, each of which rclpy prints as we made it.
#[test]
fn a_500_pose_compute_path_to_pose_result_reaches_rclpy_intact() {
    let Some(peer) = peer() else { return };
    serial(|| async {
        let domain = 161;
        let node =
            ros_node::spawn::<nmpc_controller::node::NmpcControllerNode>(NodeConfig::new("nmpc_controller", domain))
                .expect("node starts");
        let p = peer.clone();
        let out = tokio::task::spawn_blocking(move || {
            p.command("send_goal.py", domain)
                .args(["--plan", "49.9", "0", "0", "odom", "--start", "0", "0", "0"])
                .args([
                    "--planner-id",
                    "route",
                    "--poses",
                    "--timeout",
                    "30",
                    "--server-timeout",
                    "20",
                ])
                .output()
                .expect("send_goal.py")
        })
        .await
        .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout).to_string();
        let result = stdout
            .lines()
            .find(|l| l.starts_with("result "))
            .unwrap_or_else(|| panic!("no result line: {stdout}\n{}", String::from_utf8_lossy(&out.stderr)));
        assert!(
            result.contains("status=SUCCEEDED") && result.contains(" poses=500 "),
            "{result}"
        );
        let poses: Vec<&str> = stdout.lines().filter(|l| l.starts_with("pose ")).collect();
        assert_eq!(poses.len(), 500, "pose lines");
        for (i, line) in poses.iter().enumerate() {
            let x = 0.1 * i as f64;
            assert_eq!(*line, format!("pose {i} ({x:.3}, 0.000, 0.000)"), "pose {i}");
        }
        println!("{result}");
        node.stop(Duration::from_secs(5)).await.expect("node stops");
    });
}

/// Issue 9: a NavigateThroughPoses goal from rclpy ends with its result in rclpy; while the robot
/// drives it, 200 back-to-back `get_parameters` calls from rclpy to `nmpc_controller` are all
/// answered (latency printed; timing is not asserted).
#[test]
fn navigate_through_poses_from_rclpy_and_200_calls_while_driving() {
    let Some(peer) = peer() else { return };
    serial(|| async {
        let domain = 162;
        let h = Harness::start(StackOptions::new(scenario("paper_sim1"), domain).real_time_factor(2.0)).await;
        let p = peer.clone();
        let through = tokio::task::spawn_blocking(move || {
            let v = interop_json(&p, domain, &["through", "1.2,-1.5,0", "2.52,0.79,0"]);
            (v, Instant::now())
        });
        let moving = tokio::time::timeout(READY_TIMEOUT, async {
            while !h
                .client
                .log()
                .odom
                .last()
                .is_some_and(|o| o.twist[0].hypot(o.twist[1]) > 0.05)
            {
                tokio::time::sleep(Duration::from_millis(10)).await;
            }
        })
        .await;
        assert!(moving.is_ok(), "the robot never moved");
        let calls = interop_async(&peer, domain, &["calls", "/nmpc_controller", "200"]).await;
        let calls_done = Instant::now();
        let (result, result_at) = through.await.unwrap();
        assert_eq!(calls["answered"].as_u64(), Some(200), "{calls}");
        let mut lat: Vec<f64> = calls["latencies_s"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        lat.sort_by(f64::total_cmp);
        println!(
            "200 get_parameters while driving: all answered, p50 {:.2} ms, p99 {:.2} ms, max {:.2} ms",
            1e3 * percentile(&lat, 0.5),
            1e3 * percentile(&lat, 0.99),
            1e3 * lat.last().copied().unwrap_or(f64::NAN)
        );
        assert!(
            result_at > calls_done,
            "the calls ran while the robot drove (the goal ended after them)"
        );
        assert_eq!(result["status"].as_u64(), Some(4), "SUCCEEDED in rclpy: {result}");
        assert_eq!(result["error_code"].as_u64(), Some(0), "{result}");
        println!("NavigateThroughPoses result in rclpy: {result}");
        h.stop().await;
    });
}

/// Lines of a child's stdout with their arrival time.
fn lines_of(child: &mut Child) -> mpsc::Receiver<(Instant, String)> {
    let stdout = child.stdout.take().expect("piped stdout");
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if tx.send((Instant::now(), line)).is_err() {
                break;
            }
        }
    });
    rx
}

/// A child process, stopped (SIGTERM, then SIGKILL after 5 s) when dropped.
struct Proc(Child);

impl Proc {
    fn signal(&self, sig: &str) {
        let ok = Command::new("kill")
            .args([sig, &self.0.id().to_string()])
            .status()
            .is_ok_and(|s| s.success());
        assert!(ok, "kill {sig} {}", self.0.id());
    }

    /// SIGTERM; waits at most 5 s, then SIGKILL. Returns whether it exited on SIGTERM.
    fn stop(&mut self) -> bool {
        let _ = Command::new("kill").args(["-TERM", &self.0.id().to_string()]).status();
        let deadline = Instant::now() + Duration::from_secs(5);
        while Instant::now() < deadline {
            if matches!(self.0.try_wait(), Ok(Some(_))) {
                return true;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        let _ = self.0.kill();
        let _ = self.0.wait();
        false
    }
}

impl Drop for Proc {
    fn drop(&mut self) {
        if matches!(self.0.try_wait(), Ok(None)) {
            let _ = Command::new("kill").args(["-CONT", &self.0.id().to_string()]).status();
            self.stop();
        }
    }
}

/// Node `name` as its own process (`stack_node`, the generic `ros_node::main`) on `domain`.
fn node_process(name: &str, domain: u16, ros_args: &[&str]) -> Proc {
    let mut c = Command::new(env!("CARGO_BIN_EXE_stack_node"));
    if !ros_args.is_empty() {
        c.arg("--ros-args").args(ros_args);
    }
    let child = c
        .env("OMNINAV_NODE", name)
        .env("ROS_DOMAIN_ID", domain.to_string())
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
        .env("RUST_LOG", "error,rustdds=off,ros2_client=off")
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("stack_node starts");
    Proc(child)
}

/// Reads a driver line `match odom|cmd_vel total=N current=M` into the totals.
fn update(line: &str, odom: &mut u64, cmd: &mut u64) {
    let total = line
        .split_whitespace()
        .find_map(|w| w.strip_prefix("total="))
        .and_then(|t| t.parse().ok());
    match (line.split_whitespace().nth(1), total) {
        (Some("odom"), Some(t)) => *odom = t,
        (Some("cmd_vel"), Some(t)) => *cmd = t,
        _ => {}
    }
}

fn env_or<T: std::str::FromStr>(var: &str, default: T) -> T {
    std::env::var(var).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// Issue 9: driven by a foreign rclpy driver, nmpc_controller's `odom` reader and/or `cmd_vel`
/// writer sometimes never matched. Start-ups of the nmpc_controller process against one running
/// rclpy driver: each must add one match to the driver's `odom` publisher and one to its
/// `cmd_vel` subscription within 5 s. Counted with rclpy's matched events' `total_count`, which
/// only grows: an exited node stays matched in Fast DDS for ~50 s (a ghost), so current counts
/// would mislead. `OMNINAV_INTEROP_STARTUPS` (default 10 in CI; 50 for the note).
#[test]
fn node_startups_all_match_a_running_rclpy_driver_within_5_s() {
    let Some(peer) = peer() else { return };
    let domain = 163;
    let runs: usize = env_or("OMNINAV_INTEROP_STARTUPS", 10);
    let _one_at_a_time = integration_tests::cross_process_lock();
    let mut driver = Proc(
        peer.python_command(domain)
            .arg(script())
            .arg("driver")
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("driver starts"),
    );
    let lines = lines_of(&mut driver.0);
    let (_, ready) = lines.recv_timeout(Duration::from_secs(30)).expect("driver ready");
    assert_eq!(ready, "ready");
    let (mut odom_total, mut cmd_total) = (0u64, 0u64);
    let mut times = Vec::new();
    let mut failures = Vec::new();
    for k in 0..runs {
        while let Ok((_, l)) = lines.try_recv() {
            update(&l, &mut odom_total, &mut cmd_total);
        }
        let (odom_before, cmd_before) = (odom_total, cmd_total);
        let t0 = Instant::now();
        let mut node = node_process("nmpc_controller", domain, &[]);
        let deadline = t0 + Duration::from_secs(5);
        let matched = loop {
            if odom_total > odom_before && cmd_total > cmd_before {
                break Some(t0.elapsed());
            }
            let now = Instant::now();
            if now >= deadline {
                break None;
            }
            if let Ok((_, l)) = lines.recv_timeout(deadline - now) {
                update(&l, &mut odom_total, &mut cmd_total);
            }
        };
        match matched {
            Some(t) => times.push(t.as_secs_f64()),
            None => failures.push(format!(
                "start-up {k}: odom matches {odom_before} -> {odom_total}, cmd_vel {cmd_before} -> {cmd_total}"
            )),
        }
        assert!(node.stop(), "start-up {k}: nmpc_controller did not stop on SIGTERM");
    }
    times.sort_by(f64::total_cmp);
    println!(
        "{} of {runs} start-ups matched the driver's odom and cmd_vel within 5 s: median {:.2} s, max {:.2} s",
        times.len(),
        percentile(&times, 0.5),
        times.last().copied().unwrap_or(f64::NAN)
    );
    assert!(failures.is_empty(), "{failures:#?}");
}

/// Issue 14: SIGSTOP/SIGCONT made rustdds's event loops exit (epoll_wait EINTR): nothing served or
/// published again. The simulator as its own process is paused 2 s and 10 s
/// (`OMNINAV_INTEROP_PAUSES_S` for others); after each SIGCONT an rclpy probe that was connected
/// before receives `odom` again and a `get_parameters` call it sends after the SIGCONT is answered.
#[test]
fn a_paused_node_process_serves_and_publishes_again_after_sigcont() {
    let Some(peer) = peer() else { return };
    let pauses: Vec<f64> = std::env::var("OMNINAV_INTEROP_PAUSES_S")
        .ok()
        .map(|v| v.split(',').filter_map(|s| s.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![2.0, 10.0]);
    pause_and_check(&peer, 164, &pauses);
}

/// Issue 14 asks for 30 s too. It fails: the peer connected before the pause never hears from
/// the node again (a fresh rclpy process is served). Fast DDS's participant lease is 20 s; after
/// SIGCONT rustdds 0.15.1 drops the Fast DDS participant whose lease ran out during the pause and
/// never adds it back while it lives: its periodic SPDP announcements only log `Participant alive
/// update for unknown ...`, so its endpoints stay unmatched. 15 s pauses pass, 25 s fail (by
/// hand). The cure is issue 14's supervision (rebuild the participant after a pause), not here yet.
#[test]
#[ignore = "fails until a pause longer than the peer's 20 s lease is survived (issue 14); run by hand"]
fn a_30_s_pause_of_a_node_process_is_survived() {
    let Some(peer) = peer() else { return };
    pause_and_check(&peer, 166, &[30.0]);
}

/// Runs mecanum_sim as its own process on `domain` with an rclpy probe, pauses it for each of
/// `pauses` (s) and checks that the probe gets odom and parameter answers again after each.
fn pause_and_check(peer: &Peer, domain: u16, pauses: &[f64]) {
    let _one_at_a_time = integration_tests::cross_process_lock();
    let sc = scenario("paper_sim1");
    let scenario_arg = format!("scenario:={}", sc.display());
    let sim = node_process("mecanum_sim", domain, &["-p", &scenario_arg]);
    let mut probe = Proc(
        peer.python_command(domain)
            .arg(script())
            .args(["probe", "/mecanum_sim", "/odom"])
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("probe starts"),
    );
    let lines = lines_of(&mut probe.0);
    // Served and publishing before the pauses; then after each SIGCONT (by arrival time).
    let wait_both = |after: Instant, within: Duration| -> Option<(f64, f64)> {
        let deadline = after + within;
        let (mut msg, mut served) = (None, None);
        let mut sent_after = std::collections::BTreeSet::new();
        while msg.is_none() || served.is_none() {
            let now = Instant::now();
            if now >= deadline {
                return None;
            }
            let Ok((t, l)) = lines.recv_timeout(deadline - now) else {
                return None;
            };
            let mut w = l.split_whitespace();
            let (kind, n) = (w.next().unwrap_or(""), w.next().unwrap_or(""));
            match kind {
                "msg" if t > after && msg.is_none() => msg = Some((t - after).as_secs_f64()),
                "sent" if t > after => {
                    sent_after.insert(n.to_string());
                }
                "ok" if sent_after.contains(n) && served.is_none() => served = Some((t - after).as_secs_f64()),
                _ => {}
            }
        }
        Some((msg?, served?))
    };
    assert!(
        wait_both(Instant::now(), Duration::from_secs(30)).is_some(),
        "the probe never got odom and a parameter answer before any pause"
    );
    for &pause_s in pauses {
        sim.signal("-STOP");
        std::thread::sleep(Duration::from_secs_f64(pause_s));
        sim.signal("-CONT");
        let cont = Instant::now();
        let r = wait_both(cont, Duration::from_secs(15));
        let Some((msg_s, served_s)) = r else {
            panic!("after a {pause_s} s pause: no odom and/or no parameter answer within 15 s of SIGCONT")
        };
        println!(
            "paused {pause_s} s: odom again {msg_s:.2} s and a new get_parameters answered {served_s:.2} s after SIGCONT"
        );
    }
    let mut sim = sim;
    assert!(sim.stop(), "mecanum_sim stops on SIGTERM after the pauses");
}

/// Issue 9 asks for a 2 MB topic message: rustdds 0.15.1 does not repair one for Fast DDS (one
/// trial: published every second, the 22nd copy arrived, 21.8 s after the first). The first burst overflows Fast DDS's receive socket, Fast DDS sends one NACK_FRAG, and rustdds
/// neither resends the fragments nor sends another HEARTBEAT for that writer (its repair and
/// heartbeat logic, not reachable from our layer; /work/scratch/dds_rca/REPORT.md, Q1). 200 KB,
/// published once a second until it arrives, reaches rclpy intact. `OMNINAV_INTEROP_TOPIC_BYTES`
/// tries another size (2000000 for the note).
#[test]
fn a_200_kb_topic_message_reaches_rclpy_intact() {
    let Some(peer) = peer() else { return };
    serial(|| async {
        let domain = 165;
        let bytes: usize = env_or("OMNINAV_INTEROP_TOPIC_BYTES", 200_000);
        let n = bytes / 4;
        let (mut rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("big_publisher", domain)).unwrap();
        let publisher = rt.publisher::<LaserScan>("big_scan", qos::reliable(10)).unwrap();
        let scan = LaserScan {
            header: Header::new(Default::default(), "front_laser"),
            ranges: (0..n).map(|i| i as f32).collect(),
            ..Default::default()
        };
        let p = peer.clone();
        let size = bytes.to_string();
        let mut receiver = tokio::task::spawn_blocking(move || interop_json(&p, domain, &["scan", "/big_scan", &size]));
        let mut first: Option<Instant> = None;
        let mut published = 0;
        let v = loop {
            tokio::select! {
                v = &mut receiver => break v.unwrap(),
                () = tokio::time::sleep(Duration::from_secs(1)) => {
                    let _ = publisher.async_publish(scan.clone()).await;
                    first.get_or_insert_with(Instant::now);
                    published += 1;
                }
            }
        };
        let since_first_s = first.map_or(0.0, |t| t.elapsed().as_secs_f64());
        assert_eq!(
            v["received"].as_bool(),
            Some(true),
            "a {bytes}-byte LaserScan never arrived: {v}"
        );
        assert_eq!(v["ranges"].as_u64(), Some(n as u64), "{v}");
        assert_eq!(v["intact"].as_bool(), Some(true), "{v}");
        println!(
            "{} bytes of ranges arrived intact in rclpy, {:.2} s after the first of {published} publications",
            4 * n,
            since_first_s
        );
        drop(rt);
    });
}
