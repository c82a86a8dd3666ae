# Benchmarks (docs/performance.md has the figures and the commands behind them).
#   roadtest-gen-traffic  deterministic synthetic dense traffic as a track CSV
#   roadtest-bench        Google Benchmark cases: end to end from CSV, engine
#                         scaling with the number of vessels, CSV parsing
roadtest_library(NAME bench_traffic SRCS traffic.cc HDRS traffic.h DEPS roadtest::io)
roadtest_executable(NAME roadtest-gen-traffic SRCS gen_traffic.cc DEPS roadtest::bench_traffic CLI11::CLI11)
if(ROADTEST_BUILD_BENCH)
  roadtest_executable(NAME roadtest-bench SRCS evaluate_bench.cc
    DEPS roadtest::bench_traffic roadtest::io roadtest::eval benchmark::benchmark)
endif()
