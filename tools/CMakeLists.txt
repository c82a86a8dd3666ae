# The `roadtest` command: thin main, one library per command.
roadtest_library(NAME tools SRCS evaluate_command.cc proctor_command.cc run_command.cc view_command.cc
  PUBLIC_DEPS roadtest::eval roadtest::evaluation_report roadtest::io roadtest::proctor
              roadtest::evaluator_service roadtest::dossier roadtest::log
              roadtest::dds_security roadtest::files roadtest::view roadtest::view_replay)
roadtest_executable(NAME roadtest SRCS roadtest_main.cc DEPS roadtest::tools CLI11::CLI11)
target_compile_definitions(roadtest PRIVATE ROADTEST_VERSION="${PROJECT_VERSION}")
