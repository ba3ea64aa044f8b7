# tf2_msgs/msg/TFMessage only, built with the real rosidl pipeline into the peer venv
# (see ../build_tf2_msgs.sh, which also passes params/tests/ros_peer/pypi_wheel_includes.cmake
# for the wheels' include paths). The .msg field is the ROS 2 one, so the type hash matches.
cmake_minimum_required(VERSION 3.20)
project(tf2_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME} "msg/TFMessage.msg" DEPENDENCIES geometry_msgs)
ament_export_dependencies(rosidl_default_runtime)
ament_package()

