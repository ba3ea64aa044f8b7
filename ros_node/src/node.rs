//! How every omninav node starts: the [`Node`] trait (a name, typed parameters, `configure`,
//! one `run`), one generic [`main`] for every binary (`fn main() -> ExitCode {
//! ros_node::main::<MyNode>() }`), and [`spawn`] for in-process starts (the stack, tests).
//!
//! The split follows Nav2's lifecycle so that managed nodes (issue 12) map onto it: `configure`
//! reads and validates the parameters and builds what needs no DDS (solvers, trees);
//! entering `run` is activate (endpoints created, serving); `run` returning after the runtime's
//! shutdown is deactivate (the node leaves the robot commanded to stop); dropping the value is
//! cleanup. State that must outlive one DDS participant lives in the node value, not in locals
//! of `run`, so a supervisor that rebuilds a dead participant (issue 14) can call `run` again
//! on a fresh [`NodeRuntime`] with the same value.

use crate::runtime::{NodeConfig, NodeRuntime, RuntimeError};
use crate::shutdown::Shutdown;
use params::{NodeParams, Params};
use std::future::Future;
use std::process::ExitCode;
use std::time::Duration;
use tokio::task::JoinHandle;

/// One omninav node.
pub trait Node: Sized + Send + 'static {
    /// Default node name (`-r __node:=` renames it; the stack's section name in parameter files).
    const NAME: &'static str;
    /// What `--help` says besides the parameters: the topics, services and actions the node
    /// uses, one per line (`sub  scan_front  sensor_msgs/LaserScan`, ...).
    const INTERFACES: &'static str = "";
    /// Its parameters.
    type Params: NodeParams;
    /// Why it could not start or stopped.
    type Error: std::error::Error + From<RuntimeError> + Send + Sync + 'static;

    /// Builds the node from its start-up parameters (no DDS): refuses a combination the node
    /// cannot run with, naming the parameter.
    fn configure(params: &Params<Self::Params>) -> Result<Self, Self::Error>;

    /// Serves on `rt` until `rt.shutdown()` fires, then leaves the robot safe and returns.
    fn run(
        &mut self,
        rt: NodeRuntime,
        params: Params<Self::Params>,
    ) -> impl Future<Output = Result<(), Self::Error>> + Send + '_;
}

/// Runs node `N` as a process: `--ros-args` from the command line, ROS_DOMAIN_ID and
/// ROS_AUTOMATIC_DISCOVERY_RANGE from the environment, SIGINT/SIGTERM stop it. Exit code 0 after
/// a clean stop, 1 (with the reason on stderr) when it could not start or failed.
pub fn main<N: Node>() -> ExitCode {
    let runtime = match tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .enable_all()
        .build()
    {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{}: cannot start the tokio runtime: {e}", N::NAME);
            return ExitCode::FAILURE;
        }
    };
    match runtime.block_on(run_from_args::<N>(std::env::args())) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{}: error: {e}", N::NAME);
            ExitCode::FAILURE
        }
    }
}

/// [`main`]'s body: `args` with the program name first. `--help` or `-h` before any
/// `--ros-args` prints [`help_text`] and returns (no DDS); other arguments outside `--ros-args`
/// are refused.
pub async fn run_from_args<N: Node>(args: impl IntoIterator<Item = String>) -> Result<(), N::Error> {
    let args: Vec<String> = args.into_iter().collect();
    if args
        .iter()
        .skip(1)
        .take_while(|a| *a != "--ros-args")
        .any(|a| a == "--help" || a == "-h")
    {
        print!("{}", help_text::<N>());
        return Ok(());
    }
    let (rt, params, user) = NodeRuntime::from_args::<N::Params>(N::NAME, args)?;
    if let Some(a) = user.first() {
        return Err(RuntimeError::UnexpectedArgument(a.clone()).into());
    }
    let mut node = N::configure(&params)?;
    node.run(rt, params).await
}

/// The `--help` text of node `N`: usage, [`Node::INTERFACES`], and every parameter with its
/// type, default, range and whether it is read-only.
pub fn help_text<N: Node>() -> String {
    use std::fmt::Write as _;
    let mut out = format!(
        "{name}: an omninav ROS 2 node\n\nusage: {name} [--ros-args [-p NAME:=VALUE] [--params-file FILE] \
         [-r FROM:=TO] [-r __node:=NAME] [-r __ns:=NS]]\n",
        name = N::NAME
    );
    if !N::INTERFACES.is_empty() {
        out.push_str("\ninterfaces (names relative to the node's namespace; `~/` = the node's own):\n");
        for line in N::INTERFACES.lines() {
            let _ = writeln!(out, "  {}", line.trim());
        }
    }
    out.push_str("\nparameters (name  type  default  range  description):\n");
    let defaults = N::Params::default();
    for spec in N::Params::specs() {
        let _ = writeln!(
            out,
            "  {}  {}  {}  {}{}  {}",
            spec.name,
            spec.type_name,
            spec.get(&defaults).describe(),
            if spec.range.is_some() {
                spec.range_text()
            } else {
                "-".into()
            },
            if spec.read_only { "  read-only" } else { "" },
            spec.description
        );
    }
    out
}

/// A node that stopped with an error (or panicked, or did not stop in time).
#[derive(Debug, Clone, thiserror::Error)]
#[error("{node}: {reason}")]
pub struct NodeFailure {
    /// The node's fully qualified name.
    pub node: String,
    /// What happened.
    pub reason: String,
}

/// A node started with [`spawn`].
#[derive(Debug)]
pub struct NodeHandle {
    name: String,
    shutdown: Shutdown,
    task: JoinHandle<Result<(), NodeFailure>>,
}

impl NodeHandle {
    /// The node's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Its runtime's shutdown signal (trigger it to stop the node).
    pub fn shutdown(&self) -> Shutdown {
        self.shutdown.clone()
    }

    /// True once `run` returned.
    pub fn is_finished(&self) -> bool {
        self.task.is_finished()
    }

    /// Stops the node and waits at most `timeout` for `run` to return (then aborts it).
    /// `Err` carries the node's failure.
    pub async fn stop(self, timeout: Duration) -> Result<(), NodeFailure> {
        self.shutdown.trigger();
        let mut task = self.task;
        let failure = |reason: String| NodeFailure {
            node: self.name.clone(),
            reason,
        };
        match tokio::time::timeout(timeout, &mut task).await {
            Ok(r) => r.unwrap_or_else(|e| Err(failure(format!("panicked: {e}")))),
            Err(_) => {
                task.abort();
                Err(failure(format!("did not stop within {timeout:?}: aborted")))
            }
        }
    }

    /// Waits for `run` to return on its own. `Err` carries the node's failure.
    pub async fn join(self) -> Result<(), NodeFailure> {
        let node = self.name.clone();
        self.task.await.unwrap_or_else(|e| {
            Err(NodeFailure {
                node,
                reason: format!("panicked: {e}"),
            })
        })
    }

    /// Aborts the node's task at once (no clean stop).
    pub fn abort(&self) {
        self.shutdown.trigger();
        self.task.abort();
    }
}

/// Starts node `N` in the current tokio runtime from `config` (its own DDS participant; tests,
/// the in-process stack). Returns once its parameters are validated and it is configured;
/// `run` goes on in a spawned task.
pub fn spawn<N: Node>(config: NodeConfig) -> Result<NodeHandle, N::Error> {
    let (rt, params) = NodeRuntime::new::<N::Params>(config)?;
    spawn_on::<N>(rt, params)
}

/// As [`spawn`], on a runtime already made (to read its parameters or clock first).
pub fn spawn_on<N: Node>(rt: NodeRuntime, params: Params<N::Params>) -> Result<NodeHandle, N::Error> {
    let mut node = N::configure(&params)?;
    let name = rt.fully_qualified_name();
    let shutdown = rt.shutdown();
    let node_name = name.clone();
    let task = tokio::spawn(async move {
        node.run(rt, params).await.map_err(|e| NodeFailure {
            node: node_name,
            reason: e.to_string(),
        })
    });
    Ok(NodeHandle { name, shutdown, task })
}
