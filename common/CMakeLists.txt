# roadtest::common - what every layer shares and nothing else owns: the error
# contract (error.h), number formatting (number_format.h), angle conventions
# (angles.h), enum <-> name tables (enum_names.h), SHA-256 (sha256.h) and
# logging (log.h). Depends on no other roadtest folder (docs/architecture.md).
find_package(OpenSSL 3 REQUIRED)
roadtest_library(NAME common
  SRCS sha256.cc
  HDRS error.h number_format.h angles.h sha256.h
  DEPS OpenSSL::Crypto)
