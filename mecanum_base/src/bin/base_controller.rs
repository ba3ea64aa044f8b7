//! `base_controller` binary: `ros2 run`-style entry point (`base_controller --ros-args ...`).

fn main() -> std::process::ExitCode {
    ros_node::main::<mecanum_base::node::BaseController>()
}
