<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- omninav_bringup: how to start the omninav stack with ROS 2 tools (launch file, the default
     parameter file in Nav2's layout, the RViz config, the scenarios and a copy of the shipped trees). -->
<package format="3">
  <name>omninav_bringup</name>
  <version>0.1.0</version>
  <description>Launch file, default parameters (Nav2 layout), RViz config and scenarios that start the omninav navigation stack (mecanum_sim, base_controller, obstacle_layer, nmpc_controller, bt_navigator).</description>
  <maintainer email="omninav@example.invalid">omninav</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>

  <exec_depend>mecanum_base</exec_depend>
  <exec_depend>obstacle_layer</exec_depend>
  <exec_depend>nmpc_controller</exec_depend>
  <exec_depend>behavior_trees</exec_depend>
  <exec_depend>omninav_msgs</exec_depend>
  <exec_depend>nav2_msgs</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>rviz2</exec_depend>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
