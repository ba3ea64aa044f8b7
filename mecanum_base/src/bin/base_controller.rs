//! `base_controller` binary: `ros2 run`-style entry point (`base_controller --ros-args ...`).

use mecanum_base::node::{run_base_controller, BaseControllerParams};
use params::NodeRuntime;

#[tokio::main(flavor = "multi_thread", worker_threads = 2)]
async fn main() -> anyhow::Result<()> {
    let (rt, params, user) = NodeRuntime::from_args::<BaseControllerParams>("base_controller", std::env::args())?;
    if !user.is_empty() {
        anyhow::bail!("unexpected arguments {user:?}: ROS arguments go after --ros-args");
    }
    run_base_controller(rt, params).await?;
    Ok(())
}
