// Reports of an evaluation run (paper Sect. 6.4): the human-readable text
// report (three verbosity levels), one CSV row per encounter and perspective,
// and the JSON document of schema "roadtest.evaluation/1" (docs/formats.md).
//
// Example:
//   EvaluationRun run{.config = cfg, .vessels = ..., .encounters = results};
//   WriteText(run, /*verbosity=*/1, std::cout);
//   nlohmann::json j = ToJson(run);   // or WriteJson(run, file): streamed
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluator/config.h"
#include "evaluator/evaluation.h"
#include "evaluator/track.h"

namespace roadtest::evaluator {

struct InputFile {
  std::string path;
  std::string format;  ///< "csv", "ais", "alog"
};

struct VesselReport {
  VesselInfo info;
  std::vector<std::string> notes;  ///< data-quality notes
  /// Samples evaluated (after duplicates are dropped; AIS: after resampling).
  /// A vessel with fewer than 2 is not evaluated: each of its encounters is
  /// seen at a single instant, which the engine drops (Stats::instants).
  std::size_t samples = 0;
};

struct EvaluationRun {
  EvalConfig config;
  std::vector<InputFile> inputs;
  std::optional<std::string> utc_start;  ///< ISO-8601 UTC of time 0 (AIS)
  /// Options of the run that change its results besides `config`: the AIS
  /// resampling grid (s; nullopt when no input is AIS), the ship register
  /// (AIS), and the vessels the report is limited to (empty: all).
  std::optional<double> ais_resample_s;
  std::optional<std::string> ships_path;
  std::vector<std::string> vessel_filter;
  std::vector<std::string> warnings;  ///< file-level warnings
  std::vector<VesselReport> vessels;
  std::vector<EncounterResult> encounters;
  /// Encounters between two vessels that did not move, counted and not
  /// scored (EncounterEngine::Stats::pruned_stationary).
  std::uint64_t pruned_stationary = 0;
};

/// Per-vessel aggregate used by summaries.
struct VesselSummary {
  int encounters = 0;
  int judged = 0;                         ///< encounters with a rule (compliance defined)
  std::optional<double> mean_safety_pct;  ///< nullopt without encounters
  std::optional<double> mean_compliance_pct;
  std::optional<double> min_compliance_pct;
  std::optional<double> min_r_cpa_m;  ///< closest CPA, m; nullopt without encounters
};
VesselSummary Summarize(const std::vector<const EncounterResult*>& rs);

/// Orders encounters by vessel, then t_detect, then contact (stable output).
void SortEncounters(std::vector<EncounterResult>* rs);

/// Distinct encounters (pair and meeting) among `rs`: each has up to two
/// perspectives, one when a --vessel filter kept only one side.
std::size_t CountEncounters(const std::vector<EncounterResult>& rs);

/// verbosity 0: one line per encounter and summaries; 1 (-v): plus every
/// penalty with its sentence; 2 (-vv): plus the measured series.
void WriteText(const EvaluationRun& run, int verbosity, std::ostream& out);
void WriteCsv(const EvaluationRun& run, std::ostream& out);
nlohmann::json EncounterToJson(const EncounterResult& r);
/// The roadtest.evaluation/1 document of `run` as a tree.
nlohmann::json ToJson(const EvaluationRun& run);
/// The same document written to `out` as it is produced, in bounded memory:
/// byte for byte ToJson(run).dump(2) followed by a newline. Throws
/// std::ios_base::failure when `out` fails. `threads` > 1: the encounters
/// are rendered on this thread and one helper, alternately in blocks of 256
/// (the same bytes). Returns how many encounters the helper rendered: 0 with
/// one thread, with fewer than 512 encounters, or when no thread could start.
std::size_t WriteJson(const EvaluationRun& run, std::ostream& out, int threads = 1);

}  // namespace roadtest::evaluator
