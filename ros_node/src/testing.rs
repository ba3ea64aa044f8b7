//! Helpers for DDS tests (feature `testing`): the real ROS 2 peer with one set of environment
//! variables, loopback domain allocation, and a navigation client.
//!
//! The peer (stock rclpy on Fast DDS, `../shared/ros-peer`) is found through
//! * `OMNINAV_PEER_DIR`: its tools (default `<workspace>/../shared/ros-peer`);
//! * `OMNINAV_PEER_VENV`: its venv, made by `setup.sh` (default `<workspace>/.venv-ros`);
//! * `OMNINAV_REQUIRE_PEER`: when set and non-empty (CI), a missing peer fails the test instead
//!   of skipping it with a printed reason.

use crate::action_client::{ActionError, GoalClient};
use crate::runtime::{NodeConfig, NodeRuntime, RuntimeError};
use interfaces::geometry_msgs::PoseStamped;
use interfaces::nav2_msgs::{NavigateThroughPoses, NavigateThroughPosesGoal, NavigateToPose, NavigateToPoseGoal};
use interfaces::nav_msgs::Goals;
use interfaces::GoalId;
use params::NoParams;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

pub use crate::domain::{domain_looks_free, pick_domain_id};

/// The workspace root (this crate's parent folder).
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

/// Whether `OMNINAV_REQUIRE_PEER` asks for the peer.
pub fn peer_required() -> bool {
    std::env::var_os("OMNINAV_REQUIRE_PEER").is_some_and(|v| !v.is_empty())
}

/// The ROS 2 peer: its tools folder and its venv.
#[derive(Debug, Clone)]
pub struct Peer {
    dir: PathBuf,
    venv: PathBuf,
}

impl Peer {
    /// The peer, when its venv and the `tools` (file names in the tools folder) exist. Else
    /// `None` with the reason printed, or a panic naming what is missing under
    /// `OMNINAV_REQUIRE_PEER`.
    pub fn find(tools: &[&str]) -> Option<Peer> {
        let dir =
            std::env::var_os("OMNINAV_PEER_DIR").map_or_else(|| workspace().join("../shared/ros-peer"), PathBuf::from);
        let venv = std::env::var_os("OMNINAV_PEER_VENV").map_or_else(|| workspace().join(".venv-ros"), PathBuf::from);
        let peer = Peer { dir, venv };
        let missing = if !peer.python().is_file() {
            Some(format!(
                "no peer venv at {} (make it: bash {}/setup.sh {}; or set OMNINAV_PEER_VENV)",
                peer.venv.display(),
                peer.dir.display(),
                peer.venv.display()
            ))
        } else {
            tools
                .iter()
                .map(|t| peer.dir.join(t))
                .find(|p| !p.is_file())
                .map(|p| format!("no peer tool {} (set OMNINAV_PEER_DIR)", p.display()))
        };
        match missing {
            None => Some(peer),
            Some(why) if peer_required() => panic!("OMNINAV_REQUIRE_PEER is set but {why}"),
            Some(why) => {
                println!("skipped: {why}");
                None
            }
        }
    }

    /// The tools folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The venv.
    pub fn venv(&self) -> &Path {
        &self.venv
    }

    /// The venv's python.
    pub fn python(&self) -> PathBuf {
        self.venv.join("bin/python")
    }

    /// A tool's path.
    pub fn tool(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// The venv's python with the ROS environment of `domain`: loopback discovery, Fast DDS,
    /// `ROS_LOCALHOST_ONLY` removed. Add the script (`.arg(peer.tool("echo.py"))` or `-c CODE`).
    pub fn python_command(&self, domain: u16) -> Command {
        let mut c = Command::new(self.python());
        c.env("ROS_DOMAIN_ID", domain.to_string())
            .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
            .env("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
            .env_remove("ROS_LOCALHOST_ONLY");
        c
    }

    /// `python <tool> args...` with [`Peer::python_command`]'s environment.
    pub fn command(&self, tool: &str, domain: u16) -> Command {
        let mut c = self.python_command(domain);
        c.arg(self.tool(tool));
        c
    }
}

/// A user of the navigator over DDS (its own node on `domain`, loopback): NavigateToPose and
/// NavigateThroughPoses clients with resend, results with feedback, cancel.
pub struct NavClient {
    /// The client node.
    pub rt: NodeRuntime,
    /// `navigate_to_pose`.
    pub to_pose: GoalClient<NavigateToPose>,
    /// `navigate_through_poses`.
    pub through: GoalClient<NavigateThroughPoses>,
}

impl std::fmt::Debug for NavClient {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NavClient").field("node", &self.rt).finish()
    }
}

impl NavClient {
    /// A client node `name` on `domain` (inside a tokio runtime).
    pub fn new(name: &str, domain: u16) -> Result<Self, RuntimeError> {
        let mut cfg = NodeConfig::new(name, domain);
        cfg.enable_rosout = false;
        let (mut rt, _) = NodeRuntime::new::<NoParams>(cfg)?;
        let to_pose = GoalClient::new(&mut rt, "navigate_to_pose")?;
        let through = GoalClient::new(&mut rt, "navigate_through_poses")?;
        Ok(NavClient { rt, to_pose, through })
    }

    /// Waits until both navigation servers are discovered (their goal, result and cancel services matched).
    pub async fn wait_ready(&self, timeout: Duration) -> Result<(), RuntimeError> {
        self.to_pose.wait_for_server(&self.rt, timeout).await?;
        self.through.wait_for_server(&self.rt, timeout).await
    }

    /// Sends a NavigateToPose goal (`tree` empty = the navigator's default).
    pub async fn send_pose(&self, pose: PoseStamped, tree: &str, timeout: Duration) -> Result<GoalId, ActionError> {
        let goal = NavigateToPoseGoal {
            pose,
            behavior_tree: tree.to_string(),
        };
        self.to_pose.send_goal(goal, timeout).await
    }

    /// Sends a NavigateThroughPoses goal.
    pub async fn send_poses(
        &self,
        poses: Vec<PoseStamped>,
        tree: &str,
        timeout: Duration,
    ) -> Result<GoalId, ActionError> {
        let goal = NavigateThroughPosesGoal {
            poses: Goals {
                goals: poses,
                ..Default::default()
            },
            behavior_tree: tree.to_string(),
        };
        self.through.send_goal(goal, timeout).await
    }
}
