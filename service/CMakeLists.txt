# The evaluator service (`roadtest evaluator`) and rescoring (`roadtest verify
# --rescore`): the integration layer that joins DDS, the scoring core and the
# dossier (docs/architecture.md).
roadtest_library(NAME rescore SRCS rescore.cc
  PUBLIC_DEPS roadtest::eval roadtest::dossier
  DEPS roadtest::io roadtest::evaluation_report roadtest::sha256)
# The browser view (docs/view.md): the web server with its page compiled in,
# and the replay documents built from a finished run or recorded tracks.
set(_rt_view_cc ${CMAKE_CURRENT_BINARY_DIR}/generated/view_assets.cc)
roadtest_embed(OUTPUT ${_rt_view_cc} NAMESPACE roadtest::service
  ENTRIES kViewIndexHtml ${CMAKE_CURRENT_SOURCE_DIR}/view/index.html
          kViewJs ${CMAKE_CURRENT_SOURCE_DIR}/view/view.js
          kViewCss ${CMAKE_CURRENT_SOURCE_DIR}/view/view.css)
roadtest_library(NAME view SRCS view_server.cc ${_rt_view_cc}
  PUBLIC_DEPS roadtest::common nlohmann_json::nlohmann_json
  DEPS PkgConfig::HTTPLIB roadtest::log)
roadtest_library(NAME view_replay SRCS view_replay.cc
  PUBLIC_DEPS roadtest::eval nlohmann_json::nlohmann_json
  DEPS roadtest::io roadtest::evaluation_report roadtest::json_strict)
roadtest_library(NAME evaluator_service SRCS evaluator_service.cc
  PUBLIC_DEPS roadtest::rescore roadtest::idl roadtest::view roadtest::view_replay
  DEPS roadtest::dossier roadtest::evaluation_report roadtest::idl_state roadtest::io roadtest::log
       roadtest::sha256 roadtest::files)
target_compile_definitions(roadtest_evaluator_service PRIVATE ROADTEST_VERSION="${PROJECT_VERSION}")
