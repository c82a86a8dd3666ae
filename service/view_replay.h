// The browser view's replay documents (`roadtest view`, docs/view.md): what
// the page plays back, built from a finished road test or from recorded
// tracks and the `roadtest evaluate --json` results on them. No scoring is
// redone: encounters, scores and verdicts are those of the files; only the
// range alerts are found again on the tracks, with the thresholds the files
// record, as the evaluator service raises them live (evaluator::ClassifyRange).
//
// Document (JSON), the same scenario shape the live stream sends:
//   {"mode": "replay", "title": "...", "utc_start": "..."|null,
//    "scenarios": [{"id", "index", "count", "vut", "rings": {detect, pref,
//        min, nm, col} (m), "thresholds": {compliance, safety} (%),
//        "intended": {contact: role}, "names": {id: name},
//        "t0", "t1" (s), "tracks": {id: [[t, x, y, heading, speed], ...]}
//        (s, m east, m north, deg true, m/s; at least kReplayStepS apart,
//        first and last sample kept), "encounters": [evaluation JSON record
//        + "alerts": [{"t", "kind", "colour", "message"}]]}],
//    "verdicts": {"overall", "categories": [...]}|null}
//
// Example:
//   nlohmann::json r = RunReplay("out");  // out/dossier.json, out/observed/*.csv
//   view.SetReplay(r);
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluator/config.h"
#include "evaluator/track.h"

namespace roadtest::service {

/// Replay samples are kept at least this far apart, s (the page interpolates).
inline constexpr double kReplayStepS = 1.0;

/// {"detect", "pref", "min", "nm", "col"} of `config.ranges_m`, m.
nlohmann::json RingsJson(const evaluator::EvalConfig& config);

/// The colour the page gives each alert kind (paper Sect. 6.3, Fig. 17):
/// "range-minimum" green, "near-miss" yellow, "collision" red,
/// "compliance-low" and "safety-low" blue, "stale-report" grey.
const char* AlertColour(const std::string& kind);

/// `track` as replay samples, at least kReplayStepS apart.
nlohmann::json TrackJson(const evaluator::Track& track);

/// The alerts the evaluator raises for one encounter record (evaluation
/// JSON: vessel, contact, t_detect, t_end, t_cpa, safety, compliance): the
/// first instant the range between the two tracks falls below R_min, R_nm
/// and R_col (each at most once, sampled where either track has a sample),
/// and a blue alert at the CPA for compliance or safety below the alert
/// thresholds.
nlohmann::json EncounterAlerts(const nlohmann::json& encounter, const evaluator::Track& own,
                               const evaluator::Track& contact,
                               const evaluator::EvalConfig& config);

/// The replay of a finished road test in `run_dir` (`roadtest run --out`):
/// dossier.json for scenarios, encounters, the effective configuration and
/// the verdicts; observed/<scenario>.csv for the tracks; proctor/
/// outcome.json, when present, for contact names. Throws common::Error
/// view.803 naming the file and field when one is missing or malformed.
nlohmann::json RunReplay(const std::string& run_dir);

/// The replay of a post-mission evaluation: `tracks` loaded as `roadtest
/// evaluate` loaded them (the evaluation JSON's options: AIS resampling and
/// ship register) and the encounters of `evaluation_json`
/// (roadtest.evaluation/1). One scenario. Throws common::Error view.803 for
/// a malformed evaluation file, view.804 when an encounter names a vessel
/// that the tracks do not have (the wrong pair of files), and input.2xx for
/// bad tracks.
nlohmann::json EvaluationReplay(const std::vector<std::string>& tracks,
                                const std::string& evaluation_json);

}  // namespace roadtest::service
