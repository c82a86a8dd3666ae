# roadtest::vessel_sdk - connects a vessel under test to the proctor over DDS
# (docs/vessel-sdk.md). Public header: include/roadtest/vessel_sdk.h, which
# exposes neither Fast DDS nor spdlog; internal/ is never installed.
#
# Also here: the reference vessel (reference/, roadtest-reference-vessel).
# Installed as components "sdk" and "reference_vessel" (cmake/RoadtestInstall.cmake):
#   cmake --install build --prefix P --component sdk
#   find_package(roadtest REQUIRED COMPONENTS sdk)  ->  target roadtest::vessel_sdk

roadtest_library(NAME vessel_sdk
  SRCS status.cc vessel_client.cc internal/convert.cc
  HDRS include/roadtest/vessel_sdk.h internal/convert.h
  DEPS roadtest::idl)
target_include_directories(roadtest_vessel_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
set_target_properties(roadtest_vessel_sdk PROPERTIES EXPORT_NAME vessel_sdk)

# What every vessel program does around its Handler: the common client
# flags, the signal watcher, the exit codes (roadtest-reference-vessel,
# roadtest-moos-bridge).
roadtest_library(NAME vessel_program
  SRCS program/vessel_program.cc HDRS program/vessel_program.h
  PUBLIC_DEPS roadtest::vessel_sdk DEPS roadtest::log CLI11::CLI11)

# The reference vessel: autonomy (pure decision function) + Handler, and a
# thin main. It reuses the certifier's entry criteria (roadtest::eval).
roadtest_library(NAME reference_vessel
  SRCS reference/autonomy.cc reference/reference_vessel.cc
  HDRS reference/autonomy.h reference/reference_vessel.h
  PUBLIC_DEPS roadtest::vessel_sdk roadtest::eval DEPS roadtest::log)
roadtest_executable(NAME roadtest-reference-vessel SRCS reference/main.cc
  DEPS roadtest::reference_vessel roadtest::vessel_program roadtest::log CLI11::CLI11)
target_compile_definitions(roadtest-reference-vessel PRIVATE ROADTEST_VERSION="${PROJECT_VERSION}")
