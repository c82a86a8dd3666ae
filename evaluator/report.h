// Reports of an evaluation run (paper Sect. 6.4): the human-readable text
// report (three verbosity levels), one CSV row per encounter and perspective,
// and the JSON document of schema "roadtest.evaluation/1" (docs/formats.md).
//
// Example:
//   EvaluationRun run{.config = cfg, .vessels = ..., .encounters = results};
//   WriteText(run, /*verbosity=*/1, std::cout);
//   nlohmann::json j = ToJson(run);
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "evaluator/config.h"
#include "evaluator/evaluation.h"
#include "evaluator/track.h"

namespace roadtest::eval {

struct InputFile {
  std::string path;
  std::string format;  ///< "csv", "ais", "alog"
};

struct VesselReport {
  VesselInfo info;
  std::vector<std::string> notes;  ///< data-quality notes
};

struct EvaluationRun {
  EvalConfig config;
  std::vector<InputFile> inputs;
  std::optional<std::string> utc_start;  ///< ISO-8601 UTC of time 0 (AIS)
  std::vector<std::string> warnings;     ///< file-level warnings
  std::vector<VesselReport> vessels;
  std::vector<EncounterResult> encounters;
};

/// Per-vessel aggregate used by summaries.
struct VesselSummary {
  int encounters = 0;
  int judged = 0;  ///< encounters with a rule (compliance defined)
  double mean_safety_pct = 0.0;
  std::optional<double> mean_compliance_pct;
  std::optional<double> min_compliance_pct;
  double min_r_cpa_m = 0.0;
};
VesselSummary Summarize(const std::vector<const EncounterResult*>& rs);

/// Orders encounters by vessel, then t_detect, then contact (stable output).
void SortEncounters(std::vector<EncounterResult>* rs);

/// verbosity 0: one line per encounter and summaries; 1 (-v): plus every
/// penalty with its sentence; 2 (-vv): plus the measured series.
void WriteText(const EvaluationRun& run, int verbosity, std::ostream& out);
void WriteCsv(const EvaluationRun& run, std::ostream& out);
nlohmann::json EncounterToJson(const EncounterResult& r);
nlohmann::json ToJson(const EvaluationRun& run);

}  // namespace roadtest::eval
