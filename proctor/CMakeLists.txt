# The proctor: scenarios (no DDS) and the DDS service.

# DNV's Traffic Situation JSON Schema (data/maritime-schema/, MIT), compiled
# in as a string so that an installed roadtest validates without the file.
set(_rt_schema_cc ${CMAKE_CURRENT_BINARY_DIR}/generated/traffic_situation_schema.cc)
roadtest_embed(OUTPUT ${_rt_schema_cc} NAMESPACE roadtest::proctor::internal
  ENTRIES kTrafficSituationSchema ${CMAKE_CURRENT_SOURCE_DIR}/data/maritime-schema/traffic_situation.json)

roadtest_library(NAME scenario
  SRCS scenario.cc scenario_check.cc kinematics.cc contact_pilot.cc traffic_situation.cc
       ${_rt_schema_cc}
  PUBLIC_DEPS roadtest::eval
  DEPS roadtest::sha256 roadtest::json_strict roadtest::json_schema ${GeographicLib_LIBRARIES})
target_include_directories(roadtest_scenario SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
roadtest_library(NAME proctor SRCS proctor.cc PUBLIC_DEPS roadtest::scenario roadtest::idl
  DEPS roadtest::idl_state roadtest::io roadtest::log roadtest::files)
