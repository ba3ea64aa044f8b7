//! The `nmpc_controller` node as a binary a user can `ros2 run`: accepts `--ros-args` (remaps,
//! `-p`, `--params-file`, `--log-level`), ROS_DOMAIN_ID and ROS_AUTOMATIC_DISCOVERY_RANGE.

use anyhow::Context as _;
use nmpc_controller::node::{serve, NmpcNodeParams};
use params::NodeRuntime;
use std::process::ExitCode;

async fn run() -> anyhow::Result<()> {
    let (rt, params, user_args) = NodeRuntime::from_args::<NmpcNodeParams>("nmpc_controller", std::env::args())
        .context("starting nmpc_controller")?;
    if let Some(a) = user_args.first() {
        anyhow::bail!("unexpected argument `{a}` (this node takes only --ros-args ...)");
    }
    let shutdown = rt.shutdown();
    serve(rt, params, shutdown).await.context("nmpc_controller")
}

#[tokio::main]
async fn main() -> ExitCode {
    match run().await {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
