# The evaluator service: the only DDS code in evaluator/ (docs: README.md).
roadtest_library(NAME rescore SRCS rescore.cc PUBLIC_DEPS roadtest::eval roadtest::reports DEPS roadtest::io roadtest::report)
roadtest_library(NAME evaluator_service SRCS evaluator_service.cc
  PUBLIC_DEPS roadtest::rescore roadtest::idl DEPS roadtest::reports roadtest::report)
target_compile_definitions(roadtest_evaluator_service PRIVATE ROADTEST_VERSION="${PROJECT_VERSION}")
