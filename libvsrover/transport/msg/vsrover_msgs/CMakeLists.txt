# SPDX-License-Identifier: GPL-2.0-or-later
# ROS 2 package vsrover_msgs (build it in a colcon workspace: copy or symlink this folder into
# src/). vsrover's own build does not use this file.
cmake_minimum_required(VERSION 3.8)
project(vsrover_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Designation.msg"
  "msg/DriveState.msg"
  "msg/HeadStatus.msg"
  "msg/ParameterStatus.msg"
  "msg/Parameters.msg"
  "msg/ServoStatus.msg"
  "msg/SimTruth.msg"
  DEPENDENCIES std_msgs)
ament_export_dependencies(rosidl_default_runtime)
ament_package()
