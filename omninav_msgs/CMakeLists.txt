# omninav_msgs: omninav's own interfaces, built with the standard rosidl pipeline so that
# `ros2 topic echo /obstacles` and `ros2 action send_goal /reach_pose ...` work from stock ROS 2.
cmake_minimum_required(VERSION 3.8)
project(omninav_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(nav_msgs REQUIRED)
find_package(action_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Obstacle.msg"
  "msg/ObstacleArray.msg"
  "action/ReachPose.action"
  DEPENDENCIES builtin_interfaces std_msgs geometry_msgs nav_msgs action_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
