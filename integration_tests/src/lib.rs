//! Whole-stack tests over real DDS on loopback live in `tests/`; this library holds their shared
//! helpers: the scenario paths, one stack at a time per test process (each test on its own DDS
//! domain, in 90..139), the stack + client start-up and the checks on what the robot did.

#![warn(missing_docs)]

use omninav::stack::client::NavClient;
use omninav::stack::recorder::RunLog;
use omninav::stack::{Stack, StackOptions};
use std::future::Future;
use std::path::PathBuf;
use std::sync::Mutex;
use std::time::Duration;

pub use omninav::stack::client::{NavOutcome, NavStatus};
pub use omninav::stack::NodeKind;

/// Simulated seconds per wall second in the tests: fast, with room for 2 busy cores.
pub const REAL_TIME_FACTOR: f64 = 5.0;
/// Wall time a test goal may take at most (s); a hang fails the test instead of blocking it.
pub const GOAL_TIMEOUT: Duration = Duration::from_secs(90);
/// Wall time for discovery and the first messages.
pub const READY_TIMEOUT: Duration = Duration::from_secs(30);

/// The workspace root.
pub fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("integration_tests lives in the workspace")
        .to_path_buf()
}

/// `scenarios/<name>.yaml`.
pub fn scenario(name: &str) -> PathBuf {
    workspace().join("scenarios").join(format!("{name}.yaml"))
}

/// `behavior_trees/trees/<file>`.
pub fn tree(file: &str) -> PathBuf {
    workspace().join("behavior_trees").join("trees").join(file)
}

static ONE_STACK_AT_A_TIME: Mutex<()> = Mutex::new(());

/// Runs `body` on a fresh multi-threaded tokio runtime, one at a time in this process: the
/// stacks run on simulated time faster than real time, and two at once would compete for the
/// cores and slow each other's control loops (the simulator does not wait for them).
pub fn serial<F, Fut>(body: F)
where
    F: FnOnce() -> Fut,
    Fut: Future<Output = ()>,
{
    let _guard = ONE_STACK_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let _other_processes = cross_process_lock();
    init_tracing();
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(4)
        .enable_all()
        .build()
        .expect("tokio runtime");
    rt.block_on(body());
    // Participants' background threads wind down before the next test's stack starts.
    rt.shutdown_timeout(Duration::from_secs(2));
}

/// UDP port held while a test stack runs, so that two processes running this suite at once
/// (two engineers' `cargo test --workspace`) take turns instead of sharing domains 90..99 (two
/// navigators on one domain both answer a client). 7399 is below every DDS port (7400 + 250 d + ...).
pub const LOCK_PORT: u16 = 7399;

/// Waits (at most 15 min) until this process holds [`LOCK_PORT`]; released when the socket drops.
pub fn cross_process_lock() -> std::net::UdpSocket {
    let deadline = std::time::Instant::now() + Duration::from_secs(900);
    loop {
        match std::net::UdpSocket::bind(("127.0.0.1", LOCK_PORT)) {
            Ok(s) => return s,
            Err(e) if std::time::Instant::now() < deadline => {
                if e.kind() != std::io::ErrorKind::AddrInUse {
                    panic!("lock port 127.0.0.1:{LOCK_PORT}: {e}");
                }
                std::thread::sleep(Duration::from_millis(200));
            }
            Err(e) => panic!("another process held 127.0.0.1:{LOCK_PORT} for 15 min: {e}"),
        }
    }
}

/// Warnings of our nodes (RUST_LOG overrides); rustdds and ros2-client's shutdown noise off.
pub fn init_tracing() {
    let _ = tracing_subscriber::fmt()
        .with_env_filter(omninav::stack::quiet_log_filter())
        .with_test_writer()
        .try_init();
}

/// A running stack with its user client.
pub struct Harness {
    /// The nodes.
    pub stack: Stack,
    /// The user.
    pub client: NavClient,
}

impl Harness {
    /// Starts the stack of `options` and a client on its domain; waits until it is ready.
    pub async fn start(options: StackOptions) -> Harness {
        let domain = options.domain_id;
        let stack = Stack::start(options).expect("stack starts");
        let client = NavClient::new("test_user", domain, true).expect("client node");
        client.wait_ready(READY_TIMEOUT).await.expect("stack ready");
        Harness { stack, client }
    }

    /// Sends a NavigateToPose and waits for its result.
    pub async fn navigate(&self, goal: [f64; 3], tree: &str) -> NavOutcome {
        let g = self
            .client
            .send_pose(goal, tree, Duration::from_secs(10))
            .await
            .expect("goal accepted");
        self.client
            .pose_result(&g, GOAL_TIMEOUT, |_| {})
            .await
            .expect("a result in time")
    }

    /// Stops everything.
    pub async fn stop(self) {
        drop(self.client);
        self.stack.shutdown().await;
    }
}

/// Options for a test stack: loopback, `domain`, the scenario, [`REAL_TIME_FACTOR`].
pub fn options(scenario_name: &str, domain: u16) -> StackOptions {
    assert!((90..140).contains(&domain), "integration tests use domains 90..139");
    StackOptions::new(scenario(scenario_name), domain).real_time_factor(REAL_TIME_FACTOR)
}

/// Position error (m) and |wrapped yaw error| (rad) of `pose` to `goal`.
pub fn pose_error(pose: [f64; 3], goal: [f64; 3]) -> (f64, f64) {
    let d = (pose[2] - goal[2] + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
    ((pose[0] - goal[0]).hypot(pose[1] - goal[1]), d.abs())
}

/// Smallest gap (m) between the robot's footprint (radius `robot_radius_m`) and any of
/// `circles` over the odometry with stamp >= `from_s` (negative = overlap); None with no sample.
pub fn min_clearance(log: &RunLog, robot_radius_m: f64, circles: &[[f64; 3]], from_s: f64) -> Option<f64> {
    log.odom
        .iter()
        .filter(|o| o.t_s >= from_s)
        .flat_map(|o| {
            circles
                .iter()
                .map(move |c| (o.pose[0] - c[0]).hypot(o.pose[1] - c[1]) - robot_radius_m - c[2])
        })
        .min_by(f64::total_cmp)
}

/// Formats the tail of the run for assertion messages.
pub fn describe(log: &RunLog) -> String {
    format!(
        "{} odom (last {:?}), {} wheel commands, {} NMPC steps, {} plans",
        log.odom.len(),
        log.last_pose(),
        log.wheels.len(),
        log.control.len(),
        log.plans.len()
    )
}
