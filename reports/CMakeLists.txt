# The certification dossier core (docs/certification.md): profiles, verdicts
# per Table 1 category, the dossier files and their DSSE/Ed25519 signature.
# Knows nothing of DDS: a separate service feeds it scenario outcomes.
find_package(OpenSSL 3 REQUIRED)

roadtest_library(NAME dossier
  SRCS signing.cc profile.cc verdict.cc dossier.cc dossier_html.cc commands.cc
       internal/text.h internal/text.cc
  HDRS signing.h profile.h verdict.h dossier.h commands.h
  PUBLIC_DEPS roadtest::eval nlohmann_json::nlohmann_json
  DEPS roadtest::evaluation_report roadtest::sha256 roadtest::files roadtest::json_strict
       OpenSSL::Crypto)

