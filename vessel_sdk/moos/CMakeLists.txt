# The MOOS-IvP bridge (docs/vessel-sdk.md, "MOOS-IvP vessels").
#
# roadtest::moos_mission (mission files and the community's processes) has
# no MOOS code and always builds, so that its tests run everywhere.
# roadtest-moos-bridge builds when ROADTEST_MOOS_DIR names a MOOS-IvP build
# made by scripts/build-moos (which prints the folder; scripts/test passes
# it). It is the only target that links MOOS (GPLv3 / LGPLv3): MOOS stays in
# this one executable, in its own process.
roadtest_library(NAME moos_mission
  SRCS mission.cc community.cc
  HDRS mission.h community.h
  PUBLIC_DEPS roadtest::vessel_sdk DEPS roadtest::common ${GeographicLib_LIBRARIES})
target_include_directories(roadtest_moos_mission SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})

set(ROADTEST_MOOS_FOUND OFF PARENT_SCOPE)
if(NOT ROADTEST_MOOS_DIR)
  message(STATUS "roadtest-moos-bridge: not built (ROADTEST_MOOS_DIR is empty; scripts/build-moos "
                 "builds MOOS-IvP and prints the folder)")
  return()
endif()
# MOOS_DIR is found anew each time, so that another ROADTEST_MOOS_DIR (a new
# archive) never links the old libMOOS.
unset(MOOS_DIR CACHE)
find_package(MOOS CONFIG PATHS "${ROADTEST_MOOS_DIR}/build/MOOSCore" NO_DEFAULT_PATH)
if(NOT MOOS_FOUND OR NOT EXISTS "${ROADTEST_MOOS_DIR}/complete")
  message(WARNING "roadtest-moos-bridge: not built: ROADTEST_MOOS_DIR=${ROADTEST_MOOS_DIR} is not "
                  "a complete build of scripts/build-moos (build/MOOSCore/MOOSConfig.cmake and "
                  "the file 'complete'); run scripts/build-moos")
  return()
endif()
message(STATUS "roadtest-moos-bridge: MOOS-IvP from ${ROADTEST_MOOS_DIR}")
roadtest_executable(NAME roadtest-moos-bridge SRCS main.cc moos_bridge.cc moos_bridge.h
  DEPS roadtest::moos_mission roadtest::vessel_program roadtest::log CLI11::CLI11 MOOS::MOOS)
target_compile_definitions(roadtest-moos-bridge PRIVATE ROADTEST_VERSION="${PROJECT_VERSION}"
  ROADTEST_MOOS_BIN_DIR="${ROADTEST_MOOS_DIR}/bin")
set(ROADTEST_MOOS_FOUND ON PARENT_SCOPE)
set(ROADTEST_MOOS_BIN_DIR "${ROADTEST_MOOS_DIR}/bin" PARENT_SCOPE)
