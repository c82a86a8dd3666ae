// The options of `roadtest evaluate`, declared once for both binaries that
// run it: the lean `roadtest` (evaluate only, no DDS, OpenSSL or SQLite
// loaded) and `roadtest-full` (every command; tools/roadtest_full_main.cc).
#pragma once

#include <CLI/CLI.hpp>

#include "tools/evaluate_command.h"

namespace roadtest::tools {

/// Adds the `evaluate` subcommand to `app`, its options bound to `ev`.
CLI::App* AddEvaluateCommand(CLI::App& app, EvaluateOptions* ev);

}  // namespace roadtest::tools
