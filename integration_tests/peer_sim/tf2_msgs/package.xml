<?xml version="1.0"?>
<package format="3">
  <name>tf2_msgs</name>
  <version>0.43.0</version>
  <description>The one message of tf2_msgs that /tf and /tf_static carry (TFMessage), for the
    stock-rclpy test peer, which has no tf2_msgs wheel. Same field as the ROS 2 message, so the
    DDS type name and the RIHS01 type hash are those of a real ROS 2 install.</description>
  <maintainer email="nobody@example.invalid">omninav peer_sim</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>geometry_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
