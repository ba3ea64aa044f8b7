<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- ROS 2 manifest of the obstacle_layer crate: colcon (colcon-ros-cargo + cargo-ament-build) builds it as an
     ament_cargo package, installing its executables under lib/obstacle_layer/ for `ros2 run obstacle_layer ...`.
     Rust crates of the omninav workspace it uses are path dependencies resolved by Cargo, not listed here;
     the exec_depends are the interface packages whose types appear on its topics, services and actions,
     so that ros2 topic/action/param tools can show them. -->
<package format="3">
  <name>obstacle_layer</name>
  <version>0.1.0</version>
  <description>The obstacle_layer node: the front and rear laser scans become obstacle circles of the safety radius (omninav_msgs/ObstacleArray and a visualization_msgs/MarkerArray for RViz), with a Nav2-style clear service.</description>
  <maintainer email="omninav@example.invalid">omninav</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>nav2_msgs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>omninav_msgs</exec_depend>

  <export>
    <build_type>ament_cargo</build_type>
  </export>
</package>
