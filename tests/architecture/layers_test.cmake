# Confirms the layering of docs/architecture.md from the sources themselves
# (ctest architecture_layers, label unit): every #include "folder/..." of a
# project file must name its own folder or one the table below allows, and
# the scoring core (evaluator/) and the dossier (reports/) include no DDS
# header (<fastdds/...>, <fastrtps/...>, <fastcdr/...>, "idl/..."), and only
# the MOOS-IvP bridge (vessel_sdk/moos/) includes a MOOS header.
#
# cmake -DROADTEST_SOURCE_DIR=... -P layers_test.cmake
cmake_minimum_required(VERSION 3.25)
if(NOT DEFINED ROADTEST_SOURCE_DIR)
  message(FATAL_ERROR "layers_test.cmake: -DROADTEST_SOURCE_DIR=... is required")
endif()

# folder (or file prefix) -> the project folders it may include besides itself.
set(allowed_common "")
set(allowed_evaluator "common")
set(allowed_reports "common;evaluator")
set(allowed_idl "common")
set(allowed_idl/state "common;evaluator")  # the one VesselState <-> State conversion
set(allowed_vessel_sdk "common;idl;roadtest")
set(allowed_vessel_sdk/reference "common;idl;roadtest;evaluator")
set(allowed_vessel_sdk/program "common;roadtest")
# The Python module binds the SDK and the command's evaluation (docs/python.md).
set(allowed_vessel_sdk/python "common;idl;roadtest;evaluator;reports;tools;vessel_sdk")
# The MOOS-IvP bridge: the SDK's public header, no DDS types; the only
# folder that may include MOOS (GPL) headers.
set(allowed_vessel_sdk/moos "common;roadtest;vessel_sdk")
set(allowed_proctor "common;evaluator;idl")
set(allowed_service "common;evaluator;reports;idl")
set(allowed_tools "common;evaluator;reports;idl;proctor;service;tools")
set(allowed_bench "common;evaluator")
# ROS 2 wire compatibility: its own generated types only, to show what a ROS 2
# node needs (no roadtest library, not even common).
set(allowed_ros2 "")
set(no_dds evaluator reports common)

set(failures "")
foreach(folder common evaluator reports idl vessel_sdk proctor service tools bench ros2)
  file(GLOB_RECURSE sources RELATIVE ${ROADTEST_SOURCE_DIR}
       ${ROADTEST_SOURCE_DIR}/${folder}/*.h ${ROADTEST_SOURCE_DIR}/${folder}/*.cc)
  foreach(src ${sources})
    # The most specific table entry: "idl/state" for idl/state.cc, else the folder.
    set(key ${folder})
    foreach(special idl/state vessel_sdk/reference vessel_sdk/python vessel_sdk/moos vessel_sdk/program)
      string(FIND "${src}" "${special}" at)
      if(at EQUAL 0)
        set(key ${special})
      endif()
    endforeach()
    set(ok ${folder} ${allowed_${key}})
    file(STRINGS ${ROADTEST_SOURCE_DIR}/${src} includes REGEX "^#include")
    foreach(line ${includes})
      if(line MATCHES "^#include \"([a-z0-9_]+)/")
        set(target ${CMAKE_MATCH_1})
        if(NOT target IN_LIST ok)
          string(APPEND failures "  ${src}: ${line} (${key} may include only: ${ok})\n")
        endif()
      endif()
      if(NOT key STREQUAL "vessel_sdk/moos" AND line MATCHES "^#include [<\"]MOOS/")
        string(APPEND failures "  ${src}: ${line} (only vessel_sdk/moos/ may include MOOS)\n")
      endif()
      if(folder IN_LIST no_dds AND line MATCHES "^#include [<\"](fastdds|fastrtps|fastcdr|idl)/")
        string(APPEND failures "  ${src}: ${line} (${folder}/ knows no DDS)\n")
      endif()
    endforeach()
  endforeach()
endforeach()

if(failures)
  message(FATAL_ERROR "includes that cross the layers of docs/architecture.md:\n${failures}")
endif()
message(STATUS "every include follows the layers of docs/architecture.md")
