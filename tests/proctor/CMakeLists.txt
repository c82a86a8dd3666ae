roadtest_test(NAME scenario_test SRCS scenario_test.cc DEPS roadtest::scenario LABELS unit)
