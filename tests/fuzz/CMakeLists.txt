# libFuzzer targets for every parser of untrusted input (docs/fuzzing.md):
# the track CSV, both AIS dialects, the alog, the evaluation configuration,
# suites, profiles and DSSE envelopes. Built only with -DROADTEST_FUZZ=ON and
# clang (root CMakeLists.txt), which instruments every project library with
# -fsanitize=fuzzer-no-link,address,undefined; run them with scripts/fuzz.
#
#   roadtest_fuzzer(NAME name SRCS ... DEPS ... SEEDS dir-or-file ...)
#     -> build/bin/fuzz_<name>; SEEDS (absolute paths) go to
#        build/fuzz-seeds/<name>.txt, one a line, for scripts/fuzz.
set(ROADTEST_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)

function(roadtest_fuzzer)
  cmake_parse_arguments(RT "" "NAME" "SRCS;DEPS;SEEDS" ${ARGN})
  add_executable(fuzz_${RT_NAME} ${RT_SRCS} fuzz_input.h)
  target_compile_options(fuzz_${RT_NAME} PRIVATE ${ROADTEST_WARNINGS} ${ROADTEST_FUZZ_FLAGS})
  target_link_options(fuzz_${RT_NAME} PRIVATE ${ROADTEST_FUZZ_FLAGS})
  target_include_directories(fuzz_${RT_NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(fuzz_${RT_NAME} PRIVATE ROADTEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(fuzz_${RT_NAME} PRIVATE ${RT_DEPS})
  list(JOIN RT_SEEDS "\n" seeds)
  file(WRITE ${PROJECT_BINARY_DIR}/fuzz-seeds/${RT_NAME}.txt "${seeds}\n")
  set_property(GLOBAL APPEND PROPERTY ROADTEST_FUZZERS fuzz_${RT_NAME})
endfunction()

set(_data ${PROJECT_SOURCE_DIR}/tests/data)
set(_seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
set(_regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
roadtest_fuzzer(NAME track_csv SRCS fuzz_track_csv.cc DEPS roadtest::io roadtest::evaluation_report
  SEEDS ${_data}/track_basic.csv ${_data}/track_latlon.csv ${_data}/track_unsorted.csv
        ${_data}/cli/head_on.csv ${_data}/cli/far_apart.csv)
roadtest_fuzzer(NAME ais_marinecadastre SRCS fuzz_ais.cc
  DEPS roadtest::io roadtest::evaluation_report SEEDS ${_data}/ais_marinecadastre.csv)
roadtest_fuzzer(NAME ais_kystverket SRCS fuzz_ais.cc
  DEPS roadtest::io roadtest::evaluation_report SEEDS ${_data}/ais_kystverket_small.csv)
roadtest_fuzzer(NAME alog SRCS fuzz_alog.cc DEPS roadtest::io roadtest::evaluation_report
  SEEDS ${_data}/mission.alog ${_data}/mission_latlon.alog)
roadtest_fuzzer(NAME config SRCS fuzz_config.cc DEPS roadtest::eval SEEDS ${_seeds}/config)
roadtest_fuzzer(NAME suite SRCS fuzz_suite.cc DEPS roadtest::scenario
  SEEDS ${PROJECT_SOURCE_DIR}/scenarios/canonical.json
        ${PROJECT_SOURCE_DIR}/scenarios/multi-contact.json
        ${PROJECT_SOURCE_DIR}/scenarios/headon-current.json)
roadtest_fuzzer(NAME profile SRCS fuzz_profile.cc DEPS roadtest::dossier
  SEEDS ${PROJECT_SOURCE_DIR}/reports/profiles)
roadtest_fuzzer(NAME dsse SRCS fuzz_dsse.cc DEPS roadtest::dossier SEEDS ${_seeds}/dsse)

# `cmake --build B --target fuzzers`: every target above and nothing else.
get_property(_rt_fuzzers GLOBAL PROPERTY ROADTEST_FUZZERS)
add_custom_target(fuzzers DEPENDS ${_rt_fuzzers})
