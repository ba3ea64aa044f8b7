//! `obstacle_layer` binary: `ros2 run`-style entry point (`obstacle_layer --ros-args ...`).

use obstacle_layer::node::{run_obstacle_layer, ObstacleLayerParams};
use params::NodeRuntime;

#[tokio::main(flavor = "multi_thread", worker_threads = 2)]
async fn main() -> anyhow::Result<()> {
    let (rt, params, user) = NodeRuntime::from_args::<ObstacleLayerParams>("obstacle_layer", std::env::args())?;
    if !user.is_empty() {
        anyhow::bail!("unexpected arguments {user:?}: ROS arguments go after --ros-args");
    }
    run_obstacle_layer(rt, params).await?;
    Ok(())
}
