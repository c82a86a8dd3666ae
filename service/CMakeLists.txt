# The evaluator service (`roadtest evaluator`) and rescoring (`roadtest verify
# --rescore`): the integration layer that joins DDS, the scoring core and the
# dossier (docs/architecture.md).
roadtest_library(NAME rescore SRCS rescore.cc
  PUBLIC_DEPS roadtest::eval roadtest::dossier
  DEPS roadtest::io roadtest::evaluation_report roadtest::sha256)
roadtest_library(NAME evaluator_service SRCS evaluator_service.cc
  PUBLIC_DEPS roadtest::rescore roadtest::idl
  DEPS roadtest::dossier roadtest::evaluation_report roadtest::idl_state roadtest::io roadtest::log
       roadtest::sha256 roadtest::files)
target_compile_definitions(roadtest_evaluator_service PRIVATE ROADTEST_VERSION="${PROJECT_VERSION}")
