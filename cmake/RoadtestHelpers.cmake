# One helper shapes every target (Abseil's AbseilHelpers.cmake idea):
#
#   roadtest_library(NAME name SRCS a.cc ... [HDRS ...] [DEPS ...] [PUBLIC_DEPS ...])
#     -> static library roadtest_<name>, alias roadtest::<name>, C++20,
#        project warnings (errors when ROADTEST_WERROR), sanitizers when
#        ROADTEST_SANITIZE, include root = repo root.
#   roadtest_header_library(NAME name HDRS ... [DEPS ...]) -> INTERFACE roadtest::<name>
#   roadtest_executable(NAME name SRCS ... [DEPS ...])  -> build/bin/<name>
#   roadtest_test(NAME name SRCS ... [DEPS ...] [LABELS ...])
#     -> GoogleTest binary registered with ctest via gtest_discover_tests.

set(ROADTEST_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wno-missing-field-initializers -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
# GCC 12 at -O3 (the Release build type) reports -Wrestrict inside libstdc++'s
# std::string for ordinary code ("v" + s, s.insert(p, " ")): GCC bugs 105329
# and 105651, fixed in GCC 13. The warning is off for GCC 12 only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND ROADTEST_WARNINGS -Wno-restrict)
endif()
if(ROADTEST_WERROR)
  list(APPEND ROADTEST_WARNINGS -Werror)
endif()

# -fsanitize=... for compile and link when ROADTEST_SANITIZE is set; UB
# aborts the test (no recovery), frames stay for readable reports.
set(ROADTEST_SANITIZE_FLAGS "")
if(ROADTEST_SANITIZE)
  set(ROADTEST_SANITIZE_FLAGS -fsanitize=${ROADTEST_SANITIZE} -fno-omit-frame-pointer)
  # GCC's -Wmaybe-uninitialized is unreliable under -fsanitize (its manual
  # says so); here it fires inside libstdc++'s std::regex.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND ROADTEST_SANITIZE_FLAGS -Wno-maybe-uninitialized)
  endif()
  if(ROADTEST_SANITIZE MATCHES "undefined")
    list(APPEND ROADTEST_SANITIZE_FLAGS -fno-sanitize-recover=undefined)
  endif()
endif()

function(_roadtest_shape target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE ${ROADTEST_WARNINGS} ${ROADTEST_SANITIZE_FLAGS})
  target_link_options(${target} PRIVATE ${ROADTEST_SANITIZE_FLAGS})
endfunction()

function(roadtest_library)
  cmake_parse_arguments(RT "" "NAME" "SRCS;HDRS;DEPS;PUBLIC_DEPS" ${ARGN})
  add_library(roadtest_${RT_NAME} STATIC ${RT_SRCS} ${RT_HDRS})
  add_library(roadtest::${RT_NAME} ALIAS roadtest_${RT_NAME})
  _roadtest_shape(roadtest_${RT_NAME})
  set_target_properties(roadtest_${RT_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(roadtest_${RT_NAME} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
  target_link_libraries(roadtest_${RT_NAME} PUBLIC ${RT_PUBLIC_DEPS} PRIVATE ${RT_DEPS})
endfunction()

# roadtest_header_library(NAME name HDRS ... [DEPS ...]) -> INTERFACE library
# roadtest_<name>, alias roadtest::<name>, for headers with no .cc.
function(roadtest_header_library)
  cmake_parse_arguments(RT "" "NAME" "HDRS;DEPS" ${ARGN})
  add_library(roadtest_${RT_NAME} INTERFACE ${RT_HDRS})
  add_library(roadtest::${RT_NAME} ALIAS roadtest_${RT_NAME})
  target_compile_features(roadtest_${RT_NAME} INTERFACE cxx_std_20)
  target_include_directories(roadtest_${RT_NAME} INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
  target_link_libraries(roadtest_${RT_NAME} INTERFACE ${RT_DEPS})
endfunction()

function(roadtest_executable)
  cmake_parse_arguments(RT "" "NAME" "SRCS;DEPS" ${ARGN})
  add_executable(${RT_NAME} ${RT_SRCS})
  _roadtest_shape(${RT_NAME})
  target_include_directories(${RT_NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${RT_NAME} PRIVATE ${RT_DEPS})
endfunction()

function(roadtest_test)
  cmake_parse_arguments(RT "" "NAME;TIMEOUT;COST" "SRCS;DEPS;LABELS" ${ARGN})
  if(NOT RT_TIMEOUT)
    set(RT_TIMEOUT 300)
  endif()
  if(NOT RT_COST)
    set(RT_COST 0)
  endif()
  add_executable(${RT_NAME} ${RT_SRCS})
  _roadtest_shape(${RT_NAME})
  target_include_directories(${RT_NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${RT_NAME} PRIVATE ${RT_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${RT_NAME} PRIVATE
    ROADTEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ROADTEST_BINARY_DIR="${PROJECT_BINARY_DIR}")
  foreach(label ${RT_LABELS})
    set_property(GLOBAL APPEND PROPERTY ROADTEST_TESTS_${label} ${RT_NAME})
  endforeach()
  gtest_discover_tests(${RT_NAME} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${RT_LABELS}" ENVIRONMENT "ROADTEST_BIN=${PROJECT_BINARY_DIR}/bin"
               TIMEOUT ${RT_TIMEOUT} COST ${RT_COST})
endfunction()

# roadtest_embed(OUTPUT file.cc NAMESPACE ns ENTRIES var1 path1 var2 path2 ...)
#   -> writes file.cc defining `extern const char var1[]` ... in namespace ns,
#      each the text of its file as a raw string, so that an installed binary
#      needs none of the files. Reconfigures when a file changes; the .cc is
#      rewritten only when its content changed, so nothing recompiles else.
function(roadtest_embed)
  cmake_parse_arguments(RT "" "OUTPUT;NAMESPACE" "ENTRIES" ${ARGN})
  set(_text "// Generated by roadtest_embed (cmake/RoadtestHelpers.cmake); do not edit.\n")
  string(APPEND _text "namespace ${RT_NAMESPACE} {\n")
  list(LENGTH RT_ENTRIES _n)
  math(EXPR _last "${_n} - 1")
  foreach(_i RANGE 0 ${_last} 2)
    math(EXPR _j "${_i} + 1")
    list(GET RT_ENTRIES ${_i} _var)
    list(GET RT_ENTRIES ${_j} _file)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_file})
    file(READ ${_file} _content)
    string(FIND "${_content}" ")embed\"" _delim)
    if(NOT _delim EQUAL -1)
      message(FATAL_ERROR "${_file} contains the raw-string delimiter )embed\"")
    endif()
    string(APPEND _text "extern const char ${_var}[];\n"
                        "const char ${_var}[] = R\"embed(${_content})embed\";\n")
  endforeach()
  string(APPEND _text "}  // namespace ${RT_NAMESPACE}\n")
  file(WRITE ${RT_OUTPUT}.tmp "${_text}")
  configure_file(${RT_OUTPUT}.tmp ${RT_OUTPUT} COPYONLY)
endfunction()
