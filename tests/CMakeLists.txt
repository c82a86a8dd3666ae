# Unit tests of the scoring core, one binary per unit.
foreach(unit geometry track track_storage config functions safety entry_criteria maneuver rules encounter
             engine_options evaluation)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/eval/${unit}_test.cc)
    roadtest_test(NAME ${unit}_test SRCS eval/${unit}_test.cc DEPS roadtest::eval LABELS unit)
  endif()
endforeach()

set(ROADTEST_TEST_DIRS "io;idl;proctor;cli;integration" CACHE STRING "Test folders to build")
foreach(dir ${ROADTEST_TEST_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

roadtest_test(NAME report_test SRCS eval/report_test.cc DEPS roadtest::report LABELS unit)

# Generator of the bundled demo log (scenarios/data/canonical-encounters.csv).
roadtest_executable(NAME roadtest-make-canonical-log SRCS eval/make_canonical_log.cc DEPS roadtest::eval)
