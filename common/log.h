// Logging of roadtest's processes through spdlog: one set-up call per
// process, then spdlog::info(...) / warn / error anywhere. Every line says
// when, how severe, which component, and which session and scenario it
// concerns, on the console (stderr) and in a log file of the run folder:
//
//   [2026-12-17 09:12:03.412] [warning] [proctor session=run-77 scenario=head-on-0] vessel ...
//
// Logs are for people and diagnostics. What a command is asked to produce
// (reports, verdict tables, progress lines) goes to stdout, never through
// here, so that scripts can read it without parsing log lines.
//
// Example:
//   common::SetUpLogging({.component = "proctor", .level = "info",
//                         .file = "out/proctor.log", .session = "s1"});
//   common::SetLogScenario("head-on-0");
//   spdlog::warn("vessel {} missed tick {}", id, k);
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "common/enum_names.h"

namespace roadtest::common {

/// Severity, as --log-level takes it; a level shows itself and every more severe one.
enum class LogLevel { kTrace, kDebug, kInfo, kWarn, kError, kOff };
inline constexpr EnumNames<LogLevel, 6> kLogLevelNames{{{
    {LogLevel::kTrace, "trace"},
    {LogLevel::kDebug, "debug"},
    {LogLevel::kInfo, "info"},
    {LogLevel::kWarn, "warn"},
    {LogLevel::kError, "error"},
    {LogLevel::kOff, "off"},
}}};

struct LogOptions {
  std::string component;       ///< "proctor", "evaluator", "run", "reference-vessel", "evaluate"
  std::string level = "info";  ///< a kLogLevelNames name
  std::string file;            ///< appended to as well as the console; empty: console only
  std::string session;         ///< shown in every line when not empty
  /// Console lines in the short form "LEVEL: message" (for `roadtest
  /// evaluate`, whose stderr people read directly), instead of the full one.
  bool short_console = false;
};

/// Replaces the default spdlog logger by one writing to stderr and, when
/// options.file is set, to that file (created with its folder, appended to).
/// Throws Error [roadtest.usage.408] for an unknown level and
/// [roadtest.output.302] for a log file that cannot be opened. Call once,
/// early in main, before other threads log.
void SetUpLogging(const LogOptions& options);

/// The scenario named in every line from now on; empty between scenarios.
/// Thread-safe.
void SetLogScenario(std::string_view scenario_id);

/// Flushes every sink (call before exit and after errors).
void FlushLogs();

}  // namespace roadtest::common
