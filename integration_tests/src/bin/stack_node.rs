//! One node of the stack as its own process, started exactly as its product binary starts it
//! (the generic `ros_node::main`): `OMNINAV_NODE=nmpc_controller stack_node --ros-args ...`.
//! The interop tests pause it or start it many times; a test can only name the binaries of its
//! own package, and the node binaries live in five other crates.

use std::process::ExitCode;

fn main() -> ExitCode {
    match std::env::var("OMNINAV_NODE").as_deref() {
        Ok("mecanum_sim") => ros_node::main::<mecanum_base::node::MecanumSim>(),
        Ok("base_controller") => ros_node::main::<mecanum_base::node::BaseController>(),
        Ok("obstacle_layer") => ros_node::main::<obstacle_layer::node::ObstacleLayerNode>(),
        Ok("nmpc_controller") => ros_node::main::<nmpc_controller::node::NmpcControllerNode>(),
        Ok("bt_navigator") => ros_node::main::<behavior_trees::Navigator>(),
        other => {
            eprintln!(
                "stack_node: OMNINAV_NODE must be one of mecanum_sim, base_controller, obstacle_layer, \
                 nmpc_controller, bt_navigator (got {other:?})"
            );
            ExitCode::from(2)
        }
    }
}
