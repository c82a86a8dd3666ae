# Every test of roadtest, registered here and nowhere else. A listed source
# that is missing fails the configure step (roadtest_test never skips).
#
# Labels: unit (no process, no network), cli (the real `roadtest` binary),
# integration (DDS on loopback, several processes, installs), python (the
# Python module with the system python3, no network).

# ------------------------------------------------------------ architecture
# The include arrows of docs/architecture.md, checked on the sources.
add_test(NAME architecture_layers
  COMMAND ${CMAKE_COMMAND} -DROADTEST_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/layers_test.cmake)
set_tests_properties(architecture_layers PROPERTIES LABELS unit)

# ------------------------------------------------------------ shared vocabulary
roadtest_test(NAME common_test SRCS common/common_test.cc DEPS roadtest::sha256 roadtest::log LABELS unit)
roadtest_test(NAME json_writer_test SRCS common/json_writer_test.cc DEPS roadtest::json_writer
  LABELS unit)
roadtest_test(NAME atomic_file_test SRCS common/atomic_file_test.cc DEPS roadtest::files
  LABELS unit)
# Strict JSON of every input file: depth limit, duplicate keys (issue 12, section 5).
roadtest_test(NAME json_strict_test SRCS common/json_strict_test.cc DEPS roadtest::json_strict
  LABELS unit)
roadtest_test(NAME json_schema_test SRCS common/json_schema_test.cc DEPS roadtest::json_schema
  LABELS unit)

# ------------------------------------------------------------ scoring core
foreach(unit geometry track track_storage config functions safety entry_criteria responsibility
             maneuver rules restricted_visibility conduct risk_assessment fidelity
             encounter engine_options evaluation explanation)
  roadtest_test(NAME ${unit}_test SRCS eval/${unit}_test.cc DEPS roadtest::eval LABELS unit)
endforeach()
roadtest_test(NAME report_test SRCS eval/report_test.cc DEPS roadtest::evaluation_report
  LABELS unit)
# Generator of the bundled demo log (scenarios/data/canonical-encounters.csv).
roadtest_executable(NAME roadtest-make-canonical-log SRCS eval/make_canonical_log.cc
  DEPS roadtest::eval)

# ------------------------------------------------------------ log readers
# Fixtures in tests/data/; real AIS samples in ../shared/data/ais/kystverket/
# (those cases skip, saying so, when the folder is absent).
roadtest_test(NAME io_test SRCS io/io_test.cc DEPS roadtest::io LABELS unit)
roadtest_test(NAME number_test SRCS io/number_test.cc DEPS roadtest::io LABELS unit)
# The CSV field splitter: its one-pass path against a plain scan.
roadtest_test(NAME split_test SRCS io/split_test.cc DEPS roadtest::io LABELS unit)
# AIS report gaps, and the certifier's close-approach check over every AIS
# file in tests/data, the shared samples and $ROADTEST_AIS_CHECK_DIR.
roadtest_test(NAME ais_gaps_test SRCS io/ais_gaps_test.cc DEPS roadtest::io roadtest::eval
  LABELS unit)
roadtest_test(NAME prune_test SRCS io/prune_test.cc DEPS roadtest::io LABELS unit)
# Rule 18 kinds from AIS navigational status and the track CSV's kind column.
roadtest_test(NAME kinds_test SRCS io/kinds_test.cc DEPS roadtest::io LABELS unit)
# --threads: the same results in the same order for any number of threads.
roadtest_test(NAME threads_test SRCS io/threads_test.cc DEPS roadtest::io roadtest::bench_traffic
  LABELS unit)
roadtest_test(NAME track_csv_writer_test SRCS io/track_csv_writer_test.cc DEPS roadtest::io
  LABELS unit)

# ------------------------------------------------------------ dossier
# Golden files in tests/reports/golden/.
foreach(unit signing profile verdict dossier dossier_html commands certification)
  roadtest_test(NAME reports_${unit}_test SRCS reports/${unit}_test.cc
    DEPS roadtest::dossier roadtest::evaluation_report roadtest::sha256 LABELS unit)
endforeach()

# ------------------------------------------------------------ scenarios
roadtest_test(NAME scenario_test SRCS proctor/scenario_test.cc DEPS roadtest::scenario LABELS unit)
# Rule 18 kinds in suites and scenarios/responsibilities.json, dnv-responsibilities/.
roadtest_test(NAME kinds_suite_test SRCS proctor/kinds_suite_test.cc DEPS roadtest::scenario
  LABELS unit)
# ProctorOptions checked by the Proctor's constructor (usage.416); creates a
# loopback participant when the options are valid (hence integration).
roadtest_test(NAME proctor_options_test SRCS proctor/proctor_options_test.cc
  DEPS roadtest::proctor LABELS integration)
# DNV traffic situations (tests/data/dnv/, MIT) imported as suites.
roadtest_test(NAME traffic_situation_test SRCS proctor/traffic_situation_test.cc
  DEPS roadtest::scenario roadtest::sha256 LABELS unit)

# ------------------------------------------------------------ DDS data model
# Generated types, topic names, QoS, partitions and a loopback-only round trip
# between two participants (needs 127.0.0.1/UDP).
roadtest_test(NAME idl_test SRCS idl/idl_test.cc DEPS roadtest::idl roadtest::idl_state
  LABELS integration)
# The network choice (loopback | default | udp, peers, discovery server) and its QoS; no participant.
roadtest_test(NAME idl_network_test SRCS idl/network_test.cc DEPS roadtest::idl LABELS unit)
# DDS Security attacked over loopback: no credentials, a vessel's, another session's.
roadtest_test(NAME dds_security_test SRCS idl/security_test.cc DEPS roadtest::dds_security
  LABELS integration)

# ------------------------------------------------------------ vessel SDK
#   convert_test: SDK contract, no DDS; autonomy_test: reference decisions;
#   vessel_client_test: a fake proctor in-process over loopback UDP;
#   reference_vessel_test: the binary against a fake proctor.
roadtest_test(NAME vessel_sdk_convert_test SRCS vessel_sdk/convert_test.cc
  DEPS roadtest::vessel_sdk roadtest::idl LABELS unit)
roadtest_test(NAME reference_autonomy_test SRCS vessel_sdk/autonomy_test.cc
  DEPS roadtest::reference_vessel LABELS unit)
roadtest_test(NAME vessel_client_test SRCS vessel_sdk/vessel_client_test.cc
  DEPS roadtest::vessel_sdk roadtest::idl LABELS integration)
roadtest_test(NAME reference_vessel_test SRCS vessel_sdk/reference_vessel_test.cc
  DEPS roadtest::idl LABELS integration)
add_dependencies(reference_vessel_test roadtest-reference-vessel)
# The MOOS-IvP bridge's mission files and processes (no MOOS needed).
roadtest_test(NAME moos_mission_test SRCS vessel_sdk/moos_mission_test.cc
  DEPS roadtest::moos_mission LABELS unit)

# An install is the product: cmake --install to a temporary prefix, then an
# evaluation, two programs built with find_package(roadtest COMPONENTS ...)
# and a road test, each using only that prefix (tests/install/install_test.cmake).
set(_rt_install_python "")
if(TARGET roadtest_python)  # its step 7: the Python module from the prefix
  set(_rt_install_python -DPYTHON3=${ROADTEST_PYTHON3} -DPYTHON_DIR=${ROADTEST_PYTHON_DIR})
endif()
add_test(NAME install_test
  COMMAND ${CMAKE_COMMAND}
    -DROADTEST_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DROADTEST_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    ${_rt_install_python}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(install_test PROPERTIES LABELS integration TIMEOUT 600)

# The browser view's server and replay documents (an HTTP client on loopback).
roadtest_test(NAME view_test SRCS service/view_test.cc
  DEPS roadtest::view roadtest::view_replay PkgConfig::HTTPLIB LABELS unit)

# The browser view in headless Chromium (chromedriver): a live lock-step road
# test with --view, its replay and an AIS replay; screenshots in the build
# folder. Exits 77 (SKIPPED) only when Chromium cannot start.
add_test(NAME view_browser_test
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser/view_browser_test.py
          --build ${CMAKE_BINARY_DIR} --source ${PROJECT_SOURCE_DIR})
set_tests_properties(view_browser_test PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 300)

# ------------------------------------------------------------ the roadtest command
# The real binary: exit codes, messages, outputs, golden text reports
# (fixtures and goldens in tests/data/cli/).
roadtest_test(NAME cli_test SRCS cli/cli_test.cc DEPS roadtest::io roadtest::eval LABELS cli)
add_dependencies(cli_test roadtest)

# End-to-end road tests: real processes over DDS on loopback.
roadtest_test(NAME road_test_test SRCS integration/road_test_test.cc
  DEPS nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(road_test_test roadtest roadtest-reference-vessel)
# Category VII (Rule 19): scenarios/restricted-visibility.json over DDS.
roadtest_test(NAME rule19_road_test SRCS integration/rule19_road_test.cc
  DEPS roadtest::dossier nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(rule19_road_test roadtest roadtest-reference-vessel)
# Category II (Rules 6, 8): scenarios/canonical.json with resume-early over DDS.
roadtest_test(NAME conduct_road_test SRCS integration/conduct_road_test.cc
  DEPS roadtest::dossier nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(conduct_road_test roadtest roadtest-reference-vessel)
# Category II (Rule 7): the vessel's own risk assessments over DDS, misreport-risk, no-risk-report.
roadtest_test(NAME risk_assessment_road_test SRCS integration/risk_assessment_road_test.cc
  DEPS roadtest::dossier nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(risk_assessment_road_test roadtest roadtest-reference-vessel)
roadtest_test(NAME trust_test SRCS integration/trust_test.cc
  DEPS roadtest::dossier nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(trust_test roadtest roadtest-reference-vessel)

# The canonical suite over shared memory scores as over UDP (issue 16 item 4).
roadtest_test(NAME road_test_shm_test SRCS integration/road_test_shm_test.cc
  DEPS nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(road_test_shm_test roadtest roadtest-reference-vessel)

# A MOOS-IvP vessel (MOOSDB, pHelmIvP with BHV_AvdColregsV22, pContactMgrV20)
# through roadtest-moos-bridge on the paced clock: the canonical suite, and
# its faults. Built when ROADTEST_MOOS_DIR names a MOOS-IvP build
# (scripts/build-moos; scripts/test passes it). The suite takes minutes of
# wall time but little CPU, so it is scheduled first (COST).
if(ROADTEST_MOOS_FOUND)
  roadtest_test(NAME moos_bridge_test SRCS integration/moos_bridge_test.cc
    DEPS nlohmann_json::nlohmann_json LABELS integration TIMEOUT 900 COST 100000)
  add_dependencies(moos_bridge_test roadtest roadtest-moos-bridge)
  target_compile_definitions(moos_bridge_test PRIVATE
    ROADTEST_MOOS_BIN_DIR="${ROADTEST_MOOS_BIN_DIR}")
endif()

# Several road tests on one domain at once (four concurrent `roadtest run`s).
roadtest_test(NAME shared_domain_test SRCS integration/shared_domain_test.cc
  DEPS nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(shared_domain_test roadtest roadtest-reference-vessel)
# Hardware-in-the-loop across two network namespaces joined by a veth pair
# (UDP, DDS Security, multicast and Discovery Server). Needs root for
# `ip netns`; exits 77 (SKIPPED) otherwise. Its own main, hence add_test.
add_executable(hil_netns_test integration/hil_netns_test.cc)
_roadtest_shape(hil_netns_test)
target_link_libraries(hil_netns_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest)
target_include_directories(hil_netns_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(hil_netns_test PRIVATE
  ROADTEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ROADTEST_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(hil_netns_test roadtest roadtest-reference-vessel)
add_test(NAME hil_netns_test COMMAND hil_netns_test)
set_tests_properties(hil_netns_test PROPERTIES LABELS integration SKIP_RETURN_CODE 77
  TIMEOUT 180 ENVIRONMENT "ROADTEST_BIN=${PROJECT_BINARY_DIR}/bin")

# ------------------------------------------------------------ Python module
# tests/python/ with the system python3 against the build tree's module
# (vessel_sdk/python/; not built under ROADTEST_SANITIZE): roadtest.evaluate
# against `roadtest evaluate --json` (label python), and a Python vessel
# taking the canonical suite through `roadtest run` (label integration).
if(TARGET roadtest_python)
  set(_rt_py_env "PYTHONPATH=$<TARGET_FILE_DIR:roadtest_python>"
    "ROADTEST_BIN=${PROJECT_BINARY_DIR}/bin" "ROADTEST_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_test(NAME python_evaluate_test
    COMMAND ${ROADTEST_PYTHON3} -m unittest -v evaluate_test
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_evaluate_test PROPERTIES LABELS python ENVIRONMENT "${_rt_py_env}")
  add_test(NAME python_vessel_road_test
    COMMAND ${ROADTEST_PYTHON3} -m unittest -v vessel_road_test
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_vessel_road_test PROPERTIES LABELS integration
    ENVIRONMENT "${_rt_py_env}" TIMEOUT 300)
  # roadtest_dask (docs/distributed.md): an AIS archive evaluated window by window on a Dask
  # LocalCluster of 2 worker processes (TCP on loopback) equals one roadtest.evaluate.
  add_test(NAME python_dask_archive_test
    COMMAND ${ROADTEST_PYTHON3} -m unittest -v dask_archive_test
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_dask_archive_test PROPERTIES LABELS integration
    ENVIRONMENT "${_rt_py_env}" TIMEOUT 180)
endif()

# ------------------------------------------------------------ ROS 2 wire compatibility
# ros2/ (docs/dds.md, "ROS 2 interop"): the .msg files, the ROS-side IDL and
# idl/roadtest.idl never drift; the ROS-side types have the ROS 2 names and the
# road test's bytes; keyed vs unkeyed matching over loopback; a road test with
# the ROS 2 wire vessel as the vessel under test.
if(ROADTEST_BUILD_ROS2_INTEROP)
  roadtest_test(NAME ros2_msg_drift_test SRCS ros2/msg_drift_test.cc LABELS unit)
  roadtest_test(NAME ros2_wire_test SRCS ros2/ros2_wire_test.cc
    DEPS roadtest::ros2_types roadtest::idl LABELS unit)
  roadtest_test(NAME ros2_give_way_test SRCS ros2/give_way_test.cc DEPS roadtest::ros2_give_way
    LABELS unit)
  roadtest_test(NAME ros2_match_test SRCS ros2/ros2_match_test.cc
    DEPS roadtest::ros2_types roadtest::idl LABELS integration)
  roadtest_test(NAME ros2_road_test SRCS ros2/ros2_road_test.cc
    DEPS nlohmann_json::nlohmann_json LABELS integration)
  add_dependencies(ros2_road_test roadtest roadtest-ros2-wire-vessel)
endif()

# `cmake --build B --target tests-unit-cli`: what `ctest -L "unit|cli"` runs
# (the sanitizer build of scripts/test builds only this).
get_property(_rt_unit GLOBAL PROPERTY ROADTEST_TESTS_unit)
get_property(_rt_cli GLOBAL PROPERTY ROADTEST_TESTS_cli)
add_custom_target(tests-unit-cli DEPENDS ${_rt_unit} ${_rt_cli} roadtest)
