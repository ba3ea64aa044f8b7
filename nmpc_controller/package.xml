<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- ROS 2 manifest of the nmpc_controller crate: colcon (colcon-ros-cargo + cargo-ament-build) builds it as an
     ament_cargo package, installing its executables under lib/nmpc_controller/ for `ros2 run nmpc_controller ...`.
     Rust crates of the omninav workspace it uses are path dependencies resolved by Cargo, not listed here;
     the exec_depends are the interface packages whose types appear on its topics, services and actions,
     so that ros2 topic/action/param tools can show them. -->
<package format="3">
  <name>nmpc_controller</name>
  <version>0.1.0</version>
  <description>The nmpc_controller node: a nonlinear MPC (multiple shooting, SQP, Clarabel QPs) serving nav2_msgs/action/ComputePathToPose (the feasibility check) and omninav_msgs/action/ReachPose (receding-horizon control on cmd_vel).</description>
  <maintainer email="omninav@example.invalid">omninav</maintainer>
  <license>Apache-2.0</license>

  <!-- the mecanum_base crate (kinematics) is a Cargo dependency and a ROS package of this workspace -->
  <build_depend>mecanum_base</build_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>nav2_msgs</exec_depend>
  <exec_depend>action_msgs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>omninav_msgs</exec_depend>

  <export>
    <build_type>ament_cargo</build_type>
  </export>
</package>
