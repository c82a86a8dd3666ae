# A user's program built against the installed scoring library only:
#   find_package(roadtest COMPONENTS eval), then roadtest::io (readers and the
#   evaluation driver) and roadtest::eval. tests/install/install_test.cmake
#   builds and runs it.
cmake_minimum_required(VERSION 3.16)
project(roadtest_eval_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(roadtest 0.1 REQUIRED COMPONENTS eval)

add_executable(count_encounters count_encounters.cc)
target_link_libraries(count_encounters PRIVATE roadtest::io roadtest::eval)
