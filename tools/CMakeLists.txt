# The `roadtest` command: thin mains, one library per command.
#   roadtest       evaluate only, and the hand-over of every other command
#                  line to roadtest-full: links no DDS, OpenSSL or SQLite, so
#                  `roadtest evaluate` starts in a millisecond or two
#   roadtest-full  every command (installed beside roadtest)
roadtest_library(NAME evaluate_command SRCS evaluate_command.cc evaluate_cli.cc
  PUBLIC_DEPS roadtest::eval roadtest::evaluation_report roadtest::io roadtest::log CLI11::CLI11)
roadtest_library(NAME tools SRCS proctor_command.cc run_command.cc view_command.cc
  PUBLIC_DEPS roadtest::evaluate_command roadtest::proctor
              roadtest::evaluator_service roadtest::dossier roadtest::log
              roadtest::dds_security roadtest::files roadtest::view roadtest::view_replay)
roadtest_executable(NAME roadtest SRCS roadtest_main.cc DEPS roadtest::evaluate_command)
# Start-up in a millisecond or two (docs/performance.md, "Real AIS"): the C++
# runtime and GeographicLib linked in, so that only libc and libm are loaded.
# (GeographicLib's archive is not position-independent, so the libraries,
# which the Python module also links, keep the shared one; with --as-needed
# the archive, first on the line, leaves the shared one unused here.)
if(NOT ROADTEST_SANITIZE AND NOT ROADTEST_FUZZ)
  find_library(ROADTEST_GEOGRAPHICLIB_ARCHIVE NAMES libGeographicLib.a)
  target_link_options(roadtest PRIVATE -static-libstdc++ -static-libgcc LINKER:--as-needed)
  if(ROADTEST_GEOGRAPHICLIB_ARCHIVE)
    target_link_libraries(roadtest PRIVATE roadtest::io ${ROADTEST_GEOGRAPHICLIB_ARCHIVE})
  endif()
endif()
roadtest_executable(NAME roadtest-full SRCS roadtest_full_main.cc DEPS roadtest::tools CLI11::CLI11)
target_compile_definitions(roadtest-full PRIVATE ROADTEST_VERSION="${PROJECT_VERSION}")
# Building `roadtest` builds what it hands commands to.
add_dependencies(roadtest roadtest-full)
