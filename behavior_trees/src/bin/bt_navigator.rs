//! `bt_navigator`: the behavior-tree navigator node, started like a ROS 2 node:
//! `bt_navigator --ros-args -p bt_loop_duration:=10 -p default_nav_to_pose_bt_xml:=/path/tree.xml`
//! (`--params-file`, `-r` remaps, ROS_DOMAIN_ID, ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST). Runs
//! until SIGINT/SIGTERM; a bad argument or parameter exits 1 with the reason.

#[tokio::main]
async fn main() -> anyhow::Result<()> {
    if let Err(e) = behavior_trees::run_from_args(std::env::args()).await {
        eprintln!("bt_navigator: {e}");
        std::process::exit(1);
    }
    Ok(())
}
