# roadtest::vessel_sdk - connects a vessel under test to the proctor over DDS
# (docs/vessel-sdk.md). Public header: include/roadtest/vessel_sdk.h, which
# exposes neither Fast DDS nor spdlog; internal/ is never installed.
#
# Also here: the reference vessel (reference/, roadtest-reference-vessel) and
# the install + CMake package rules (component "vessel_sdk"):
#   cmake --install build --prefix P --component vessel_sdk
#   find_package(roadtest REQUIRED)  ->  target roadtest::vessel_sdk

roadtest_library(NAME vessel_sdk
  SRCS status.cc vessel_client.cc internal/convert.cc
  HDRS include/roadtest/vessel_sdk.h internal/convert.h
  DEPS roadtest::idl)
target_include_directories(roadtest_vessel_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
set_target_properties(roadtest_vessel_sdk PROPERTIES EXPORT_NAME vessel_sdk)

# The reference vessel: autonomy (pure decision function) + Handler, and a
# thin main. It reuses the certifier's entry criteria (roadtest::eval).
roadtest_library(NAME reference_vessel
  SRCS reference/autonomy.cc reference/reference_vessel.cc
  HDRS reference/autonomy.h reference/reference_vessel.h
  PUBLIC_DEPS roadtest::vessel_sdk roadtest::eval)
roadtest_executable(NAME roadtest-reference-vessel SRCS reference/main.cc
  DEPS roadtest::reference_vessel CLI11::CLI11)
target_compile_definitions(roadtest-reference-vessel PRIVATE ROADTEST_VERSION="${PROJECT_VERSION}")

# ------------------------------------------------------------ install

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(_rt_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/roadtest)

# The SDK links the generated types statically, so roadtest_idl ships too
# (as roadtest::idl, a link dependency only; its headers are not installed).
set_target_properties(roadtest_idl PROPERTIES EXPORT_NAME idl)
set_target_properties(roadtest_common PROPERTIES EXPORT_NAME common)
install(TARGETS roadtest_vessel_sdk roadtest_idl roadtest_common EXPORT roadtestTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT vessel_sdk)
install(FILES include/roadtest/vessel_sdk.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/roadtest COMPONENT vessel_sdk)
install(EXPORT roadtestTargets NAMESPACE roadtest:: DESTINATION ${_rt_cmake_dir}
  COMPONENT vessel_sdk)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/roadtestConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/roadtestConfig.cmake INSTALL_DESTINATION ${_rt_cmake_dir})
# 0.x: only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/roadtestConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/roadtestConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/roadtestConfigVersion.cmake
  DESTINATION ${_rt_cmake_dir} COMPONENT vessel_sdk)

install(TARGETS roadtest-reference-vessel RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  COMPONENT reference_vessel)
