# What every layer shares and nothing else owns (docs/architecture.md). No
# other roadtest folder is used here.
#   roadtest::common  headers only: the error contract (error.h), number
#                     formatting (number_format.h), angle conventions
#                     (angles.h), enum <-> name tables (enum_names.h)
#   roadtest::sha256  SHA-256 through OpenSSL (sha256.h)
#   roadtest::log     process logging through spdlog (log.h)
#   roadtest::json_strict  JSON parsing with a depth limit and no duplicate
#                     keys, for every input file (json_strict.h)
#   roadtest::files   atomic, private-mode file writes (atomic_file.h)
# Split so that the vessel SDK, which needs only the headers, brings its
# users neither OpenSSL nor spdlog.
find_package(OpenSSL 3 REQUIRED)
find_package(spdlog 1.10 REQUIRED)

roadtest_header_library(NAME common HDRS error.h number_format.h angles.h enum_names.h utf8.h)
roadtest_library(NAME sha256 SRCS sha256.cc HDRS sha256.h
  PUBLIC_DEPS roadtest::common DEPS OpenSSL::Crypto)
# spdlog and fmt header-only (spdlog's headers with Debian's fmt, both
# compiled into the project's code): no libspdlog.so or libfmt.so, which pull
# in libstdc++.so, so the lean `roadtest` (tools/CMakeLists.txt) starts without
# loading any C++ shared library. spdlog::spdlog_header_only would still link
# the shared fmt.
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
add_library(roadtest_spdlog INTERFACE)
add_library(roadtest::spdlog ALIAS roadtest_spdlog)
target_compile_definitions(roadtest_spdlog INTERFACE SPDLOG_FMT_EXTERNAL)
target_link_libraries(roadtest_spdlog INTERFACE fmt::fmt-header-only Threads::Threads)
roadtest_library(NAME log SRCS log.cc HDRS log.h PUBLIC_DEPS roadtest::common roadtest::spdlog)
roadtest_library(NAME files SRCS atomic_file.cc HDRS atomic_file.h PUBLIC_DEPS roadtest::common)
roadtest_library(NAME json_strict SRCS json_strict.cc HDRS json_strict.h
  PUBLIC_DEPS roadtest::common nlohmann_json::nlohmann_json)
# JSON Schema (the draft 2020-12 subset imported formats use), json_schema.h.
roadtest_library(NAME json_schema SRCS json_schema.cc HDRS json_schema.h
  PUBLIC_DEPS roadtest::common nlohmann_json::nlohmann_json)
roadtest_library(NAME json_writer SRCS json_writer.cc HDRS json_writer.h
  PUBLIC_DEPS roadtest::common nlohmann_json::nlohmann_json)
