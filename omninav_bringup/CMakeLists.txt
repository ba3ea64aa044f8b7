# omninav_bringup: installs the launch file, the parameter file, the RViz config, the scenarios and
# a copy of the shipped behavior trees into share/omninav_bringup/ (no code is compiled here).
cmake_minimum_required(VERSION 3.8)
project(omninav_bringup NONE)

find_package(ament_cmake REQUIRED)

install(DIRECTORY launch params rviz DESTINATION share/${PROJECT_NAME})
# The scenarios and trees live at the repository's top and in behavior_trees/ (one copy in git);
# the launch file prefers share/behavior_trees/trees when behavior_trees installs its trees.
# REALPATH: a colcon workspace may hold this folder as a symlink into the repository.
get_filename_component(_here "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
install(DIRECTORY ${_here}/../scenarios/ DESTINATION share/${PROJECT_NAME}/scenarios
  FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY ${_here}/../behavior_trees/trees/ DESTINATION share/${PROJECT_NAME}/trees
  FILES_MATCHING PATTERN "*.xml")

ament_package()
