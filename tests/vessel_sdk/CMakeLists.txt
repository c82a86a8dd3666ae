# Vessel SDK and reference vessel tests. Added from vessel_sdk/CMakeLists.txt
# (not through ROADTEST_TEST_DIRS) so that they follow the SDK.
#   unit:        convert_test (SDK contract, no DDS), autonomy_test (decisions)
#   integration: vessel_client_test (a fake proctor in-process over loopback
#                UDP), reference_vessel_test (the binary against a fake
#                proctor), vessel_sdk_install_example (install + find_package)
roadtest_test(NAME vessel_sdk_convert_test SRCS convert_test.cc
  DEPS roadtest::vessel_sdk roadtest::idl LABELS unit)
roadtest_test(NAME reference_autonomy_test SRCS autonomy_test.cc
  DEPS roadtest::reference_vessel LABELS unit)
roadtest_test(NAME vessel_client_test SRCS vessel_client_test.cc
  DEPS roadtest::vessel_sdk roadtest::idl LABELS integration)
roadtest_test(NAME reference_vessel_test SRCS reference_vessel_test.cc
  DEPS roadtest::idl LABELS integration)
add_dependencies(reference_vessel_test roadtest-reference-vessel)

# Installs the SDK to a private prefix and builds vessel_sdk/examples against
# it with find_package(roadtest), then runs the example once.
add_test(NAME vessel_sdk_install_example
  COMMAND ${CMAKE_COMMAND}
    -DROADTEST_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DROADTEST_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_example
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_example_test.cmake)
set_tests_properties(vessel_sdk_install_example PROPERTIES LABELS integration TIMEOUT 300)
