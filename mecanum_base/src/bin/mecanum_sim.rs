//! `mecanum_sim` binary: `ros2 run`-style entry point (`mecanum_sim --ros-args -p scenario:=FILE ...`).

fn main() -> std::process::ExitCode {
    ros_node::main::<mecanum_base::node::MecanumSim>()
}
