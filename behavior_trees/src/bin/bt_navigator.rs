//! `bt_navigator`: the behavior-tree navigator node, started like a ROS 2 node:
//! `bt_navigator --ros-args -p bt_loop_duration:=10 -p default_nav_to_pose_bt_xml:=/path/tree.xml`
//! (`--params-file`, `-r` remaps, ROS_DOMAIN_ID, ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST). Runs
//! until SIGINT/SIGTERM; a bad argument or parameter exits 1 with the reason.

fn main() -> std::process::ExitCode {
    ros_node::main::<behavior_trees::Navigator>()
}
