# roadtest::idl - the DDS data model (roadtest.idl, compiled by fastddsgen at
# build time; generated code is never committed) plus topic names, type
# support and QoS in one place (topics.h/.cc). See docs/dds.md.
#
# Consumers include "idl/roadtest.h" (sample types), "idl/roadtestPubSubTypes.h"
# (type support) and "idl/topics.h".

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(ROADTEST_FASTDDSGEN fastddsgen REQUIRED)

set(_rt_idl ${CMAKE_CURRENT_SOURCE_DIR}/roadtest.idl)
# generated/idl/ so that the include spelling is "idl/roadtest.h".
set(_rt_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/idl)
set(_rt_gen_tmp ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen-tmp)
set(_rt_gen_srcs ${_rt_gen_dir}/roadtest.cxx ${_rt_gen_dir}/roadtestPubSubTypes.cxx)
set(_rt_gen_hdrs ${_rt_gen_dir}/roadtest.h ${_rt_gen_dir}/roadtestPubSubTypes.h)

# -typeros2: register types under ROS 2's mangled names
#            ("roadtest::msg::dds_::VesselState_"), see docs/dds.md.
# -replace:  overwrite the previous generation.
# -t:        private temporary directory, so parallel builds never collide.
# No -typeobject: the TypeObject code is large and no peer needs it.
add_custom_command(
  OUTPUT ${_rt_gen_srcs} ${_rt_gen_hdrs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_rt_gen_dir} ${_rt_gen_tmp}
  COMMAND ${ROADTEST_FASTDDSGEN} -replace -typeros2 -d ${_rt_gen_dir} -t ${_rt_gen_tmp} ${_rt_idl}
  DEPENDS ${_rt_idl}
  COMMENT "fastddsgen: generating C++ types from idl/roadtest.idl"
  VERBATIM)

add_library(roadtest_idl STATIC ${_rt_gen_srcs} ${_rt_gen_hdrs} topics.cc topics.h
  participant.cc participant.h network.cc network.h)
add_library(roadtest::idl ALIAS roadtest_idl)
target_compile_features(roadtest_idl PUBLIC cxx_std_20)
set_target_properties(roadtest_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Project warnings for topics.cc; generated code is not ours to fix, so it is
# compiled with -w (which wins over -Werror) and its headers are SYSTEM for
# consumers.
target_compile_options(roadtest_idl PRIVATE ${ROADTEST_WARNINGS} ${ROADTEST_SANITIZE_FLAGS})
set_source_files_properties(${_rt_gen_srcs} PROPERTIES COMPILE_OPTIONS "-w")
target_include_directories(roadtest_idl SYSTEM PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
target_include_directories(roadtest_idl PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# roadtest::common is a build-time need only (its headers), so the installed
# SDK does not carry it.
target_link_libraries(roadtest_idl PUBLIC fastrtps fastcdr $<BUILD_INTERFACE:roadtest_common>)

# The conversion between msg::VesselState and the scoring core's State, for
# the proctor and the evaluator service. A target of its own so that the
# vessel SDK (roadtest::idl only) does not link the scoring core.
roadtest_library(NAME idl_state SRCS state.cc HDRS state.h PUBLIC_DEPS roadtest::idl roadtest::eval)

# Road-test DDS Security credentials (CA, identities, governance and
# permissions, S/MIME-signed) through OpenSSL; only `roadtest run` and
# `roadtest ca` issue them, so the SDK does not link OpenSSL.
find_package(OpenSSL 3 REQUIRED)
roadtest_library(NAME dds_security SRCS security.cc HDRS security.h
  PUBLIC_DEPS roadtest::idl DEPS OpenSSL::Crypto)
