# Confirms that an install is the product (ctest install_test, label
# integration): everything below uses only the installed prefix, from a
# working directory outside the source and build trees.
#   1. `cmake --install` of every component to a fresh prefix; the SDK
#      component alone installs exactly roadtest/vessel_sdk.h, which includes
#      neither Fast DDS nor spdlog nor any generated IDL header.
#   2. `roadtest evaluate` from the prefix scores the bundled demo log from
#      the prefix (share/roadtest/scenarios/data): 5 encounters, 10
#      perspectives, every one with a rule (make_canonical_log.cc scripts
#      five two-vessel encounters).
#   3. A program built with find_package(roadtest COMPONENTS eval) counts the
#      same 10 perspectives with the installed library.
#   4. vessel_sdk/examples builds with find_package(roadtest COMPONENTS sdk)
#      and runs: with an invalid session it prints the [roadtest.dds.101]
#      Status and exits 1 (no proctor needed).
#   5. `roadtest run` of the installed canonical suite with the installed
#      reference vessel, without --profile: the default development profile
#      is found in the prefix, category V passes, and `roadtest verify
#      --rescore` reproduces every score.
#   7. When the Python module is built: python3 imports it from the prefix
#      and roadtest.evaluate scores the log of step 2 the same.
#
# cmake -DROADTEST_BUILD_DIR=... -DROADTEST_SOURCE_DIR=... -DWORK_DIR=...
#       -DGENERATOR=... -DCXX_COMPILER=... -P install_test.cmake
foreach(v ROADTEST_BUILD_DIR ROADTEST_SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "install_test.cmake: -D${v}=... is required")
  endif()
endforeach()

set(prefix ${WORK_DIR}/prefix)
set(sdk_prefix ${WORK_DIR}/sdk-prefix)
set(run_dir ${WORK_DIR}/cwd)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${run_dir})

# Runs a command in run_dir; fails the test unless it exits `want`.
function(run what want)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${run_dir} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
  if(NOT rc EQUAL want)
    message(FATAL_ERROR "${what}: exit ${rc}, expected ${want}:\n${out}\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
  set(last_err "${err}" PARENT_SCOPE)
  message(STATUS "${what}: ok")
endfunction()

function(expect_in text needle what)
  string(FIND "${text}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: '${needle}' not found in:\n${text}")
  endif()
endfunction()

# 1. Install.
run("install all components" 0 ${CMAKE_COMMAND} --install ${ROADTEST_BUILD_DIR} --prefix ${prefix})
run("install the sdk component" 0
    ${CMAKE_COMMAND} --install ${ROADTEST_BUILD_DIR} --prefix ${sdk_prefix} --component sdk)
file(GLOB_RECURSE headers RELATIVE ${sdk_prefix}/include ${sdk_prefix}/include/*)
if(NOT headers STREQUAL "roadtest/vessel_sdk.h")
  message(FATAL_ERROR "the sdk component installs '${headers}', expected only roadtest/vessel_sdk.h")
endif()
file(STRINGS ${sdk_prefix}/include/roadtest/vessel_sdk.h includes REGEX "^#include")
foreach(line ${includes})
  if(NOT line MATCHES "^#include <[a-z_]+>$")
    message(FATAL_ERROR "roadtest/vessel_sdk.h includes more than the standard library: ${line}")
  endif()
endforeach()
foreach(f bin/roadtest bin/roadtest-full bin/roadtest-reference-vessel
          share/roadtest/profiles/development.json
          share/roadtest/profiles/certification.json share/roadtest/scenarios/canonical.json
          share/roadtest/scenarios/responsibilities.json
          share/roadtest/scenarios/dnv-responsibilities/fishing-crossing-from-port.json
          share/roadtest/scenarios/dnv-responsibilities/LICENSE
          share/roadtest/scenarios/restricted-visibility.json
          share/roadtest/scenarios/dnv-restricted-visibility/fog-head-on.json
          share/roadtest/scenarios/dnv-restricted-visibility/LICENSE
          share/roadtest/docs/scoring.md lib/cmake/roadtest/roadtestConfig.cmake)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()

# 2. Evaluate the bundled log with the installed CLI.
set(log ${prefix}/share/roadtest/scenarios/data/canonical-encounters.csv)
run("roadtest evaluate from the prefix" 0 ${prefix}/bin/roadtest evaluate ${log})
expect_in("${last_out}" "5 encounters (10 perspectives, 10 with a rule)" "roadtest evaluate")

# 3. The scoring library through find_package(roadtest COMPONENTS eval).
run("configure the eval consumer" 0 ${CMAKE_COMMAND}
    -S ${ROADTEST_SOURCE_DIR}/tests/install/eval_consumer -B ${WORK_DIR}/eval-build
    -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
run("build the eval consumer" 0 ${CMAKE_COMMAND} --build ${WORK_DIR}/eval-build)
run("run the eval consumer" 0 ${WORK_DIR}/eval-build/count_encounters ${log})
expect_in("${last_out}" "perspectives 10 judged 10" "count_encounters")

# 4. The SDK example through find_package(roadtest COMPONENTS sdk), from the
#    sdk-only prefix.
run("configure the sdk example" 0 ${CMAKE_COMMAND}
    -S ${ROADTEST_SOURCE_DIR}/vessel_sdk/examples -B ${WORK_DIR}/sdk-build
    -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${sdk_prefix} -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
run("build the sdk example" 0 ${CMAKE_COMMAND} --build ${WORK_DIR}/sdk-build)
run("run the sdk example" 1 ${WORK_DIR}/sdk-build/hold_course "s*")
expect_in("${last_err}"
          "INVALID_ARGUMENT: [roadtest.dds.101] session_id = 's*' must be 1..64 characters"
          "hold_course 's*'")

# 5. A road test from the prefix alone, default profile included; the
# road-test CA and the development key it makes go to a private config
# folder, not the user's.
set(ENV{XDG_CONFIG_HOME} ${WORK_DIR}/xdg)
# The vessel is a bare command: the SDK takes ROADTEST_SESSION and
# ROADTEST_DOMAIN, which roadtest run sets.
set(vessel "${prefix}/bin/roadtest-reference-vessel")
run("roadtest run from the prefix" 0 ${prefix}/bin/roadtest run
    --suite ${prefix}/share/roadtest/scenarios/canonical.json --vessel ${vessel}
    --out ${WORK_DIR}/run --join-timeout-s 20 --tick-timeout-s 3)
expect_in("${last_out}" "verdict per Table 1 category (development)" "roadtest run")
expect_in("${last_out}" "V     PASS" "roadtest run")
run("roadtest verify --rescore" 0 ${prefix}/bin/roadtest verify ${WORK_DIR}/run/dossier.json.dsse
    --key ${WORK_DIR}/run/signing-key.pub --rescore)
expect_in("${last_out}" "reproduced exactly" "roadtest verify")

# 6. The SDK example built against the install, as a bare --vessel command
# (docs/vessel-sdk.md, the example): it joins every scenario and, holding its
# course, fails category V (exit 1) with a complete dossier.
run("roadtest run --vessel hold_course" 1 ${prefix}/bin/roadtest run
    --suite ${prefix}/share/roadtest/scenarios/canonical.json
    --vessel ${WORK_DIR}/sdk-build/hold_course
    --out ${WORK_DIR}/run-example --join-timeout-s 20 --tick-timeout-s 3)
expect_in("${last_out}" "[15/15] overtaken-2" "roadtest run --vessel hold_course")
expect_in("${last_out}" "V     FAIL" "roadtest run --vessel hold_course")

# 7. The Python module from the prefix (when built, -DPYTHON3=... and
# -DPYTHON_DIR=... given; docs/python.md): the system python3 imports it from
# PREFIX/PYTHON_DIR (and roadtest_dask beside it, docs/distributed.md) and
# roadtest.evaluate finds the 10 perspectives of step 2.
# (No ';' in the program: CMake would split the argument there.)
if(DEFINED PYTHON3)
  run("python3 -c 'import roadtest' from the prefix" 0 ${CMAKE_COMMAND} -E env
      PYTHONPATH=${prefix}/${PYTHON_DIR} ${PYTHON3} -c
      "import roadtest, roadtest_dask\nprint(len(roadtest.evaluate('${log}')['encounters']), 'perspectives')")
  expect_in("${last_out}" "10 perspectives" "roadtest.evaluate from the prefix")
endif()
