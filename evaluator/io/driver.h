// Drives recorded logs through the scoring core into an EvaluationRun: the
// post-mission analysis of `roadtest evaluate` (paper Sect. 6.4) without its
// options parsing or output, so that the CLI, the benchmarks and library
// users run the very same path.
//
// Two ways in:
//   * StreamTrackCsv: one track CSV, row by row through EncounterEngine;
//     memory bounded by the active state, not by the file.
//   * LoadAndEvaluate: any set of files (AIS, alog, track CSV) loaded whole
//     and evaluated with EvaluateTracks.
//
// Example:
//   EvaluationRun run;
//   run.config = Preset("ship");
//   if (!StreamTrackCsv("mission.csv", run.config, &run))  // out of order
//     LoadAndEvaluate({{"mission.csv", Format::kTrackCsv}}, {}, run.config, &run);
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "evaluator/config.h"
#include "evaluator/io/readers.h"
#include "evaluator/report.h"

namespace roadtest::evaluator::io {

/// What one streamed pass measured (the benchmarks print it).
struct StreamStats {
  std::size_t rows = 0;          ///< data rows read
  std::size_t peak_samples = 0;  ///< most samples the engine held at once
  std::uint64_t pair_checks = 0;
};

/// Streams one track CSV through the encounter engine. Fills run->vessels,
/// run->warnings and run->encounters (unsorted); leaves the rest of *run as
/// it was. A time-sorted file streams once with prompt frames; a file a
/// little out of order is read a second time with frames encounter.max_gap_s
/// behind, with the same results. nullopt (and *run untouched) when the file
/// is out of time order beyond encounter.max_gap_s: load it whole instead.
/// `series`: fill each result's measured series (only the -vv text report
/// prints it). `threads` >= 2: the rows are read and parsed on a thread of
/// their own while the encounters are followed, and closed encounters are
/// scored on threads - 1 workers (EncounterEngine::Options::threads); the
/// results are the same as with 1, in the same order. Throws common::Error
/// input.2xx for bad input (the same error, whatever `threads`).
std::optional<StreamStats> StreamTrackCsv(const std::string& path, const EvalConfig& config,
                                          EvaluationRun* run, bool series = true, int threads = 1);

/// Options of LoadAndEvaluate that are not part of the configuration.
struct LoadRunOptions {
  double ais_resample_s = 10.0;  ///< LoadOptions::resample_period_s
  std::string ships_path;        ///< LoadOptions::ships_path (AIS only)
  bool series = true;            ///< fill each result's measured series (-vv)
  int threads = 1;               ///< EncounterEngine::Options::threads (>= 1)
};

/// Loads every file whole and evaluates all vessels together. Several AIS
/// files (and nothing else) are one data set (LoadAis of all paths). Appends
/// to run->vessels, run->warnings (prefixed with the file) and sets
/// run->encounters and run->utc_start. Throws common::Error input.2xx,
/// input.230 (a vessel id in two files), input.231 (an alog or lat/lon file
/// with other files: each has its own time base or origin).
void LoadAndEvaluate(const std::vector<std::pair<std::string, Format>>& files,
                     const LoadRunOptions& options, const EvalConfig& config, EvaluationRun* run);

}  // namespace roadtest::evaluator::io
