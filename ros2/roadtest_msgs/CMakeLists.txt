# The ROS 2 package "roadtest" (folder roadtest_msgs; package.xml says why the
# names differ). Built by colcon in a ROS 2 workspace, never by roadtest's own
# CMake (there is no ROS 2 in roadtest's build image); tests/ros2 checks that
# these .msg files match idl/roadtest.idl field by field.
#
#   mkdir -p ~/ws/src && cp -r ros2/roadtest_msgs ~/ws/src/
#   cd ~/ws && colcon build --packages-select roadtest
cmake_minimum_required(VERSION 3.8)
project(roadtest)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  # nested types first
  "msg/Waypoint.msg"
  "msg/Pose.msg"
  "msg/Route.msg"
  "msg/EvaluationRanges.msg"
  "msg/VesselState.msg"
  "msg/ContactReport.msg"
  # one per topic
  "msg/SessionAnnounce.msg"
  "msg/Join.msg"
  "msg/Assignment.msg"
  "msg/ClockTick.msg"
  "msg/HelmCommand.msg"
  "msg/Perception.msg"
  "msg/TruthFrame.msg"
  "msg/EvaluatorAlert.msg"
  "msg/EncounterResult.msg"
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
