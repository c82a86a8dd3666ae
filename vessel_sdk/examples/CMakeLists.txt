# Builds the vessel SDK example against an installed roadtest package:
#   cmake --install build --prefix /opt/roadtest --component sdk
#   cmake -S vessel_sdk/examples -B build-example -DCMAKE_PREFIX_PATH=/opt/roadtest
#   cmake --build build-example
cmake_minimum_required(VERSION 3.16)
project(roadtest_vessel_sdk_examples LANGUAGES CXX)

find_package(roadtest 0.1 REQUIRED COMPONENTS sdk)

add_executable(hold_course hold_course.cc)
target_link_libraries(hold_course PRIVATE roadtest::vessel_sdk)
