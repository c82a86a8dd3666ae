# The scoring core: knows nothing of DDS.
roadtest_library(NAME eval
  SRCS geometry.cc track.cc config.cc functions.cc explanation.cc safety.cc entry_criteria.cc
       maneuver.cc rules.cc encounter.cc evaluation.cc live_feed.cc
  PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)

roadtest_library(NAME report SRCS report.cc PUBLIC_DEPS roadtest::eval)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/io/CMakeLists.txt)
  add_subdirectory(io)
endif()
