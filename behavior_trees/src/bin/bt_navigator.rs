//! `bt_navigator`: the behavior-tree navigator node. `ros2 run`-style:
//! `bt_navigator --ros-args -p bt_loop_duration:=10 -p default_nav_to_pose_bt_xml:=/path/tree.xml`.

#[tokio::main]
async fn main() -> anyhow::Result<()> {
    behavior_trees::run_from_args(std::env::args()).await?;
    Ok(())
}
