# ROS 2 wire compatibility, shown without ROS 2 (docs/dds.md, "ROS 2 interop").
#
#   roadtest_msgs/      the ROS 2 package "roadtest" (.msg files, package.xml,
#                       rosidl CMakeLists.txt); built by colcon in a ROS 2
#                       workspace, never here
#   interop/roadtest_ros2.idl   the same messages at the DDS level, as rmw_fastrtps
#                       puts them on the wire (module roadtest::msg::dds_, types X_)
#   roadtest::ros2_types  fastddsgen's code for it (generated at build time, never
#                       committed), WITHOUT -typeros2: the names come from the module
#   roadtest-ros2-wire-vessel   a vessel under test that uses only those types
#   fastdds_roadtest_vessel.xml the Fast DDS profile a ROS 2 node needs (partition,
#                       loopback transport); interop/ros2-node-env applies it
#
# Tests: tests/ros2/ (registered in tests/CMakeLists.txt).

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(spdlog 1.10 REQUIRED)
find_program(ROADTEST_FASTDDSGEN fastddsgen REQUIRED)

# roadtest_ros2.idl: the road test's messages; rmw_dds_common.idl: the graph
# message ("ros_discovery_info") every rmw_fastrtps participant also creates.
# generated/ros2/interop/ so that the include spelling is "ros2/interop/roadtest_ros2.h".
set(_ros2_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/ros2/interop)
set(_ros2_gen_tmp ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen-tmp)
set(_ros2_gen_srcs "")
set(_ros2_gen_hdrs "")
foreach(_idl roadtest_ros2 rmw_dds_common)
  set(_srcs ${_ros2_gen_dir}/${_idl}.cxx ${_ros2_gen_dir}/${_idl}PubSubTypes.cxx)
  set(_hdrs ${_ros2_gen_dir}/${_idl}.h ${_ros2_gen_dir}/${_idl}PubSubTypes.h)
  add_custom_command(
    OUTPUT ${_srcs} ${_hdrs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_ros2_gen_dir} ${_ros2_gen_tmp}/${_idl}
    COMMAND ${ROADTEST_FASTDDSGEN} -replace -d ${_ros2_gen_dir} -t ${_ros2_gen_tmp}/${_idl}
            ${CMAKE_CURRENT_SOURCE_DIR}/interop/${_idl}.idl
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/interop/${_idl}.idl
    COMMENT "fastddsgen: generating C++ types from ros2/interop/${_idl}.idl (no -typeros2)"
    VERBATIM)
  list(APPEND _ros2_gen_srcs ${_srcs})
  list(APPEND _ros2_gen_hdrs ${_hdrs})
endforeach()

# Generated code is not ours to fix: -w, and SYSTEM headers for consumers (as idl/).
add_library(roadtest_ros2_types STATIC ${_ros2_gen_srcs} ${_ros2_gen_hdrs})
add_library(roadtest::ros2_types ALIAS roadtest_ros2_types)
target_compile_features(roadtest_ros2_types PUBLIC cxx_std_20)
target_compile_options(roadtest_ros2_types PRIVATE -w ${ROADTEST_SANITIZE_FLAGS})
target_include_directories(roadtest_ros2_types SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(roadtest_ros2_types PUBLIC fastrtps fastcdr)

# The wire vessel's helm: plain numbers, no DDS.
roadtest_library(NAME ros2_give_way SRCS interop/give_way.cc HDRS interop/give_way.h)

roadtest_executable(NAME roadtest-ros2-wire-vessel SRCS interop/ros2_wire_vessel.cc
  DEPS roadtest::ros2_types roadtest::ros2_give_way roadtest::spdlog CLI11::CLI11)
