// Scoring of the evaluator's observed track logs, shared by the evaluator
// service (when it writes the dossier) and `roadtest verify --rescore` (which
// recomputes every score from the recorded logs): one code path, so a
// difference means the log or the dossier was altered, or the scoring changed.
//
// Example:
//   ScenarioScore s = ScoreObservedLog("out/observed/head-on-0.csv", "vut", cfg);
//   std::vector<std::string> diffs = Rescore(dossier_json, "out");  // empty = same
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluator/config.h"
#include "evaluator/evaluation.h"
#include "reports/dossier.h"

namespace roadtest::service {

struct ScenarioScore {
  std::vector<evaluator::EncounterResult>
      encounters;            ///< the vessel under test's perspective, sorted
  reports::TrackSet tracks;  ///< decimated tracks for plots
  std::string sha256;        ///< of the log file
  /// Vessels of a kind other than power-driven at some time in the log
  /// (ScenarioOutcome::rule18_contacts).
  std::set<std::string> rule18_vessels;
};

/// Scores one observed log (our track CSV). A missing file scores nothing.
/// With `assessments_path` (the vessel reported Rule 7 assessments somewhere
/// in the run), the vessel under test's encounters also get their Rule 7
/// score from the reports in that file (observed/<scenario>.assessments.csv,
/// evaluator/risk_assessment.h; a missing file is no report).
/// Throws roadtest::common::Error for an unreadable or malformed log.
ScenarioScore ScoreObservedLog(const std::string& path, const std::string& vut_id,
                               const evaluator::EvalConfig& config,
                               const std::optional<std::string>& assessments_path = std::nullopt);

/// The evaluator's file of the Rule 7 assessments of scenario `id`,
/// relative to its output folder: "observed/<id>.assessments.csv".
std::string AssessmentsFileOf(const std::string& id);

/// Recomputes every encounter of `dossier` (schema roadtest.dossier/1) from
/// the logs listed in its track_log manifest under `dir`; returns one sentence
/// per difference (hash mismatch, missing log, changed score), empty when all
/// scores are reproduced exactly.
std::vector<std::string> Rescore(const nlohmann::json& dossier, const std::string& dir);

}  // namespace roadtest::service
