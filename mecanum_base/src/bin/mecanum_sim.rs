//! `mecanum_sim` binary: `ros2 run`-style entry point (`mecanum_sim --ros-args -p scenario:=FILE ...`).

use mecanum_base::node::{run_mecanum_sim, MecanumSimParams};
use params::NodeRuntime;

#[tokio::main(flavor = "multi_thread", worker_threads = 2)]
async fn main() -> anyhow::Result<()> {
    let (rt, params, user) = NodeRuntime::from_args::<MecanumSimParams>("mecanum_sim", std::env::args())?;
    if !user.is_empty() {
        anyhow::bail!("unexpected arguments {user:?}: ROS arguments go after --ros-args");
    }
    run_mecanum_sim(rt, params).await?;
    Ok(())
}
