cmake_minimum_required(VERSION 3.25)
project(roadtest VERSION 0.1.0 LANGUAGES CXX)

# Options are prefixed ROADTEST_ (spdlog's shape). Tests and benchmarks are on
# when roadtest is the top-level project.
option(ROADTEST_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(ROADTEST_BUILD_BENCH "Build the Google Benchmark cases" ${PROJECT_IS_TOP_LEVEL})
# Off for users (a newer compiler's new warning must not break their build);
# scripts/test and CI turn it on.
option(ROADTEST_WERROR "Treat warnings in project code as errors" OFF)
# Sanitizers for every project target, e.g. -DROADTEST_SANITIZE=address,undefined
# (scripts/test builds build-sanitize/ so and runs the unit and cli tests).
set(ROADTEST_SANITIZE "" CACHE STRING "Sanitizers: empty, or a comma list of address, undefined")
# libFuzzer targets in tests/fuzz/ (clang only; scripts/fuzz, docs/fuzzing.md).
# ros2/: the ROS 2 message package (not built here) and the wire-compatibility
# participant and tests (docs/dds.md, "ROS 2 interop").
option(ROADTEST_BUILD_ROS2_INTEROP "Build the ROS 2 wire-compatibility types, vessel and tests" ON)
option(ROADTEST_FUZZ "Build the libFuzzer targets (clang; instruments every library)" OFF)
if(ROADTEST_FUZZ AND ROADTEST_SANITIZE)
  message(FATAL_ERROR "ROADTEST_FUZZ=ON already builds with address,undefined: leave "
                      "ROADTEST_SANITIZE empty")
endif()

if(ROADTEST_SANITIZE)
  string(REPLACE "," ";" _rt_sanitizers "${ROADTEST_SANITIZE}")
  foreach(s ${_rt_sanitizers})
    if(NOT s MATCHES "^(address|undefined)$")
      message(FATAL_ERROR "ROADTEST_SANITIZE=${ROADTEST_SANITIZE}: '${s}' is not one of address, "
                          "undefined")
    endif()
  endforeach()
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake /usr/share/cmake/geographiclib)
include(RoadtestHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(GeographicLib REQUIRED)
# cpp-httplib (the browser view, service/view_server.cc): Debian ships a
# compiled library with a pkg-config file, no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

if(ROADTEST_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(ROADTEST_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

if(ROADTEST_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROADTEST_FUZZ=ON needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
endif()

# Layers, lowest first; a folder may use only those above it
# (docs/architecture.md, checked by tests/architecture).
add_subdirectory(common)      # error contract, numbers, angles, names, SHA-256, logging
add_subdirectory(evaluator)   # the scoring core and its log readers: no DDS
add_subdirectory(reports)     # profiles, verdicts, the signed dossier: no DDS
add_subdirectory(idl)         # the DDS data model, topics, QoS, participants
add_subdirectory(vessel_sdk)  # the vessel side of the road test, and the reference vessel
add_subdirectory(proctor)     # scenarios and the DDS proctor
add_subdirectory(service)     # the evaluator service: DDS + scoring + dossier
add_subdirectory(tools)       # the roadtest command
if(ROADTEST_BUILD_ROS2_INTEROP)
  add_subdirectory(ros2)      # ROS 2 wire compatibility: its own types only, no roadtest library
endif()
# The Python module `roadtest` (pybind11; docs/python.md); needs tools/.
option(ROADTEST_BUILD_PYTHON "Build the Python module when pybind11 is found" ON)
if(ROADTEST_BUILD_PYTHON)
  add_subdirectory(vessel_sdk/python)
endif()
# The MOOS-IvP bridge: its mission handling always, the bridge executable
# when ROADTEST_MOOS_DIR names a MOOS-IvP build (scripts/build-moos).
set(ROADTEST_MOOS_DIR "" CACHE PATH "A MOOS-IvP build made by scripts/build-moos (empty: no bridge)")
add_subdirectory(vessel_sdk/moos)

# The data the CLI ships (profiles, suites), copied into the build tree in
# the layout of an install (build/share/roadtest/), so that build/bin/roadtest
# finds them as an installed roadtest does (tools/data_files.h).
file(GLOB ROADTEST_PROFILE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/reports/profiles/*.json)
file(GLOB ROADTEST_SCENARIO_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.json)
foreach(f ${ROADTEST_PROFILE_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${PROJECT_BINARY_DIR}/share/roadtest/profiles/${name} COPYONLY)
endforeach()
foreach(f ${ROADTEST_SCENARIO_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${PROJECT_BINARY_DIR}/share/roadtest/scenarios/${name} COPYONLY)
endforeach()
# The DNV-format Rule 18 and Rule 19 situations: directory suites (`--suite DIR`).
foreach(dir dnv-responsibilities dnv-restricted-visibility)
  file(GLOB _rt_dnv_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/${dir}/*)
  foreach(f ${_rt_dnv_files})
    get_filename_component(name ${f} NAME)
    configure_file(${f} ${PROJECT_BINARY_DIR}/share/roadtest/scenarios/${dir}/${name} COPYONLY)
  endforeach()
endforeach()
include(RoadtestInstall)
if(ROADTEST_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# The synthetic traffic generator serves the tests too; the benchmarks
# themselves build with ROADTEST_BUILD_BENCH.
if(ROADTEST_BUILD_BENCH OR ROADTEST_BUILD_TESTS)
  add_subdirectory(bench)
endif()
if(ROADTEST_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
