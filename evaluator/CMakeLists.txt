# The scoring core: knows nothing of DDS, of the dossier or of the services
# (docs/architecture.md).
roadtest_library(NAME eval
  SRCS geometry.cc track.cc config.cc functions.cc explanation.cc safety.cc entry_criteria.cc
       responsibility.cc fog_signals.cc
       maneuver.cc rules.cc conduct.cc risk_assessment.cc encounter.cc evaluation.cc live_feed.cc
  PUBLIC_DEPS roadtest::common Eigen3::Eigen nlohmann_json::nlohmann_json
  DEPS roadtest::json_strict)

# The report of one `roadtest evaluate` run (text, CSV, JSON).
roadtest_library(NAME evaluation_report SRCS report.cc PUBLIC_DEPS roadtest::eval
  DEPS roadtest::json_writer)

add_subdirectory(io)
