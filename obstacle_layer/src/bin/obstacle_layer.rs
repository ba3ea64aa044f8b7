//! `obstacle_layer` binary: `ros2 run`-style entry point (`obstacle_layer --ros-args ...`).

fn main() -> std::process::ExitCode {
    ros_node::main::<obstacle_layer::node::ObstacleLayerNode>()
}
