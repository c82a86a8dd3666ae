# The ROS 2 package "roadtest" (folder roadtest_msgs; package.xml says why the
# names differ). Built by colcon in a ROS 2 workspace, never by roadtest's own
# CMake (there is no ROS 2 in roadtest's build image); tests/ros2 checks that
# these files match idl/roadtest.idl field by field.
#
#   mkdir -p ~/ws/src && cp -r ros2/roadtest_msgs ~/ws/src/
#   cd ~/ws && colcon build --packages-select roadtest [--cmake-args -DROADTEST_KEYED=ON]
#
# ROADTEST_KEYED=OFF (any distribution): every message from its .msg, all
# unkeyed; a node then matches only the road test's unkeyed topics.
# ROADTEST_KEYED=ON (ROS 2 Kilted or later with rmw_fastrtps_cpp): the seven
# keyed messages from keyed/msg/*.idl, which carry the road test's @key, so
# the node also matches Join, Assignment, VesselState, HelmCommand,
# ContactReport, Perception and RiskAssessment. docs/dds.md, "ROS 2 interop".
cmake_minimum_required(VERSION 3.8)
project(roadtest)

option(ROADTEST_KEYED "Keyed messages from keyed/msg/*.idl (ROS 2 Kilted or later)" OFF)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

set(_keyed Join Assignment VesselState HelmCommand ContactReport Perception RiskAssessment)
set(_interfaces "")
foreach(m Waypoint Pose Route EvaluationRanges VesselState ContactReport SessionAnnounce Join
          Assignment ClockTick HelmCommand Perception RiskAssessment TruthFrame EvaluatorAlert
          EncounterResult)
  if(ROADTEST_KEYED AND m IN_LIST _keyed)
    # base:relative, so that the interface is roadtest/msg/<m> as from the .msg
    list(APPEND _interfaces "${CMAKE_CURRENT_SOURCE_DIR}/keyed:msg/${m}.idl")
  else()
    list(APPEND _interfaces "msg/${m}.msg")
  endif()
endforeach()

rosidl_generate_interfaces(${PROJECT_NAME} ${_interfaces})

ament_export_dependencies(rosidl_default_runtime)
ament_package()
