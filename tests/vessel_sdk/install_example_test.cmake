# Confirms the installed vessel SDK package (ctest vessel_sdk_install_example):
#   1. `cmake --install <build> --prefix <tmp> --component vessel_sdk` works;
#   2. the installed headers are only roadtest/vessel_sdk.h, which includes
#      neither Fast DDS nor spdlog nor any generated IDL header;
#   3. vessel_sdk/examples configures with find_package(roadtest) from that
#      prefix alone and builds hold_course;
#   4. the example runs: with an invalid session id it prints the
#      [roadtest.dds.101] Status and exits 1 (no proctor needed).
#
# cmake -DROADTEST_BUILD_DIR=... -DROADTEST_SOURCE_DIR=... -DWORK_DIR=...
#       -DGENERATOR=... -DCXX_COMPILER=... -P install_example_test.cmake
foreach(v ROADTEST_BUILD_DIR ROADTEST_SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "install_example_test.cmake: -D${v}=... is required")
  endif()
endforeach()

set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
endfunction()

# 1. Install.
run("install" ${CMAKE_COMMAND} --install ${ROADTEST_BUILD_DIR} --prefix ${prefix}
    --component sdk)

# 2. Public headers: exactly one, standard library only.
file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/*)
if(NOT headers STREQUAL "roadtest/vessel_sdk.h")
  message(FATAL_ERROR "installed headers are '${headers}', expected only roadtest/vessel_sdk.h")
endif()
file(STRINGS ${prefix}/include/roadtest/vessel_sdk.h includes REGEX "^#include")
foreach(line ${includes})
  if(NOT line MATCHES "^#include <[a-z_]+>$")
    message(FATAL_ERROR "roadtest/vessel_sdk.h includes more than the standard library: ${line}")
  endif()
endforeach()

# 3. Configure and build the example against the installed package only.
run("configure example" ${CMAKE_COMMAND} -S ${ROADTEST_SOURCE_DIR}/vessel_sdk/examples -B ${build}
    -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
run("build example" ${CMAKE_COMMAND} --build ${build})

# 4. Run it once.
execute_process(COMMAND ${build}/hold_course "s*" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err TIMEOUT 30)
set(expected "INVALID_ARGUMENT: [roadtest.dds.101] session_id = 's*' must be 1..64 characters")
string(FIND "${err}" "${expected}" at)
if(NOT rc EQUAL 1 OR at EQUAL -1)
  message(FATAL_ERROR "hold_course 's*': exit ${rc}, stderr:\n${err}\nexpected exit 1 and '${expected}'")
endif()
message(STATUS "run example: ok")
