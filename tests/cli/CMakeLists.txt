# Tests of the real `roadtest` binary (exit codes, messages, outputs, golden
# text reports); fixtures and goldens in tests/data/cli/. The binary must be
# built first: cmake --build BUILD --target roadtest cli_test.
roadtest_test(NAME cli_test SRCS cli_test.cc DEPS roadtest::io roadtest::eval LABELS cli)
if(TARGET roadtest)
  add_dependencies(cli_test roadtest)
endif()
