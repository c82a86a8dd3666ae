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
  cmake_parse_arguments(RT "" "NAME" "SRCS;DEPS;LABELS" ${ARGN})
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
               TIMEOUT 300)
endfunction()
