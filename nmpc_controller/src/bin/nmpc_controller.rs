//! The `nmpc_controller` node as a binary a user can `ros2 run`: accepts `--ros-args` (remaps,
//! `-p`, `--params-file`, `--log-level`), ROS_DOMAIN_ID and ROS_AUTOMATIC_DISCOVERY_RANGE.

fn main() -> std::process::ExitCode {
    ros_node::main::<nmpc_controller::node::NmpcControllerNode>()
}
