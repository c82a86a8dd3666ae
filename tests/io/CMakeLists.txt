# Unit tests of the log readers; fixtures in tests/data/, real AIS samples in
# ../shared/data/ais/kystverket/ (skipped when absent).
roadtest_test(NAME io_test SRCS io_test.cc DEPS roadtest::io LABELS unit)
roadtest_test(NAME number_test SRCS number_test.cc DEPS roadtest::io LABELS unit)
