# One helper shapes every target (Abseil's AbseilHelpers.cmake idea):
#
#   roadtest_library(NAME name SRCS a.cc ... [HDRS ...] [DEPS ...] [PUBLIC_DEPS ...])
#     -> static library roadtest_<name>, alias roadtest::<name>, C++20,
#        project warnings (errors when ROADTEST_WERROR), include root = repo root.
#   roadtest_header_library(NAME name HDRS ... [DEPS ...]) -> INTERFACE roadtest::<name>
#   roadtest_executable(NAME name SRCS ... [DEPS ...])  -> build/bin/<name>
#   roadtest_test(NAME name SRCS ... [DEPS ...] [LABELS ...])
#     -> GoogleTest binary registered with ctest via gtest_discover_tests.

set(ROADTEST_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wno-missing-field-initializers -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
if(ROADTEST_WERROR)
  list(APPEND ROADTEST_WARNINGS -Werror)
endif()

function(_roadtest_shape target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE ${ROADTEST_WARNINGS})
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
  gtest_discover_tests(${RT_NAME} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${RT_LABELS}" ENVIRONMENT "ROADTEST_BIN=${PROJECT_BINARY_DIR}/bin"
               TIMEOUT 300)
endfunction()
