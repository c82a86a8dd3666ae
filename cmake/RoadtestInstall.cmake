# Everything `cmake --install` puts in a prefix, in one place. Components:
#
#   cli               bin/roadtest, bin/roadtest-full (every command but
#                     evaluate, which roadtest hands them to)
#   reference_vessel  bin/roadtest-reference-vessel
#   data              share/roadtest/{profiles,scenarios,docs}: what the CLI
#                     finds by itself (tools/data_files.h)
#   sdk               the vessel SDK: lib/libroadtest_vessel_sdk.a (+ the DDS
#                     types it links), include/roadtest/vessel_sdk.h
#   eval              the scoring library: lib/libroadtest_{eval,io,json_strict,
#                     evaluation_report}.a, include/roadtest/{common,evaluator}/
#
# find_package(roadtest REQUIRED COMPONENTS sdk eval) loads the targets of the
# components asked for (cmake/roadtestConfig.cmake.in); with no COMPONENTS,
# both. Installing everything: cmake --install BUILD --prefix PREFIX.

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(_rt_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/roadtest)
set(_rt_share ${CMAKE_INSTALL_DATADIR}/roadtest)

# ------------------------------------------------------------ programs
install(TARGETS roadtest roadtest-full RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
install(TARGETS roadtest-reference-vessel RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  COMPONENT reference_vessel)
# The MOOS-IvP bridge (only when built: ROADTEST_MOOS_DIR) and its mission.
# It runs the MOOS apps of the MOOS-IvP build it was configured with
# (--moos-bin to change that).
if(TARGET roadtest-moos-bridge)
  install(TARGETS roadtest-moos-bridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    COMPONENT moos_bridge)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/vessel_sdk/moos/mission/
    DESTINATION ${CMAKE_INSTALL_DATADIR}/roadtest/moos COMPONENT moos_bridge)
endif()

# ------------------------------------------------------------ data
install(FILES ${ROADTEST_PROFILE_FILES} DESTINATION ${_rt_share}/profiles COMPONENT data)
install(FILES ${ROADTEST_SCENARIO_FILES} DESTINATION ${_rt_share}/scenarios COMPONENT data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/data/ DESTINATION ${_rt_share}/scenarios/data
  COMPONENT data)
foreach(dir dnv-responsibilities dnv-restricted-visibility)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/${dir}/
    DESTINATION ${_rt_share}/scenarios/${dir} COMPONENT data)
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${_rt_share}/docs COMPONENT data
  FILES_MATCHING PATTERN "*.md")
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${_rt_share}/docs COMPONENT data)

# ------------------------------------------------------------ libraries
# Headers keep their project spelling ("evaluator/config.h") under
# include/roadtest/, so the installed targets add both include/ and
# include/roadtest/. internal/ folders are never installed.
foreach(name eval io evaluation_report)
  target_include_directories(roadtest_${name} INTERFACE $<INSTALL_INTERFACE:include/roadtest>)
  set_target_properties(roadtest_${name} PROPERTIES EXPORT_NAME ${name})
endforeach()
set_target_properties(roadtest_common PROPERTIES EXPORT_NAME common)
set_target_properties(roadtest_json_strict PROPERTIES EXPORT_NAME json_strict)
set_target_properties(roadtest_idl PROPERTIES EXPORT_NAME idl)
set_target_properties(roadtest_vessel_sdk PROPERTIES EXPORT_NAME vessel_sdk)
target_include_directories(roadtest_common INTERFACE $<INSTALL_INTERFACE:include/roadtest>)

# The SDK links the generated DDS types statically, so roadtest_idl ships too
# (a link dependency only; its headers are not installed). It needs
# roadtest::common at build time only (idl/CMakeLists.txt).
install(TARGETS roadtest_vessel_sdk roadtest_idl EXPORT roadtest-sdk-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk)
install(FILES ${PROJECT_SOURCE_DIR}/vessel_sdk/include/roadtest/vessel_sdk.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/roadtest COMPONENT sdk)
install(EXPORT roadtest-sdk-targets NAMESPACE roadtest:: DESTINATION ${_rt_cmake_dir}
  COMPONENT sdk)

install(TARGETS roadtest_common roadtest_json_strict roadtest_json_writer roadtest_eval roadtest_io
  roadtest_evaluation_report EXPORT roadtest-eval-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT eval)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/common ${PROJECT_SOURCE_DIR}/evaluator
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/roadtest COMPONENT eval
  FILES_MATCHING PATTERN "*.h" PATTERN "internal" EXCLUDE PATTERN "log.h" EXCLUDE
  PATTERN "sha256.h" EXCLUDE)
install(EXPORT roadtest-eval-targets NAMESPACE roadtest:: DESTINATION ${_rt_cmake_dir}
  COMPONENT eval)

# ------------------------------------------------------------ package files
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/roadtestConfig.cmake.in
  ${PROJECT_BINARY_DIR}/roadtestConfig.cmake INSTALL_DESTINATION ${_rt_cmake_dir})
# 0.x: only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/roadtestConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
foreach(component sdk eval)
  install(FILES ${PROJECT_BINARY_DIR}/roadtestConfig.cmake
    ${PROJECT_BINARY_DIR}/roadtestConfigVersion.cmake
    DESTINATION ${_rt_cmake_dir} COMPONENT ${component})
endforeach()
