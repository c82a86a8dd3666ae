// Hand-made evaluator results for the reports tests: encounters with chosen
// role, scores and CPA range, and runs covering every role.
#pragma once

#include <filesystem>
#include <string>

#include "evaluator/evaluation.h"
#include "reports/dossier.h"
#include "reports/verdict.h"

namespace roadtest::reports::testing {

/// A fresh, empty folder for one test under build/tests/reports/tmp/NAME.
inline std::filesystem::path TempDir(const std::string& name) {
  std::filesystem::path d =
      std::filesystem::path(ROADTEST_BINARY_DIR) / "tests" / "reports" / "tmp" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// own vs tgt, detected at 100 s / 5556 m, CPA at 500 s, ended at 900 s.
inline evaluator::EncounterResult Enc(evaluator::Role role, double compliance_pct,
                                      double safety_pct, double r_cpa_m, bool complete = true) {
  evaluator::EncounterResult r;
  r.vessel = "own";
  r.contact = "tgt";
  r.role = role;
  r.t_detect_s = 100.0;
  r.r_detect_m = 5556.0;
  r.t_entry_s = 100.0;
  r.r_entry_m = 5556.0;
  r.t_cpa_s = 500.0;
  r.r_cpa_m = r_cpa_m;
  r.pose_cpa = {.alpha_deg = -90.0, .beta_deg = 270.0};
  r.t_end_s = 900.0;
  r.complete = complete;
  r.safety.score_pct = safety_pct;
  r.safety.range_pct = safety_pct;
  r.safety.why = "r_cpa " + std::to_string(static_cast<int>(r_cpa_m)) + " m";
  if (role != evaluator::Role::kNone) {
    r.compliance_pct = compliance_pct;
    r.conduct_pct = compliance_pct;     // general conduct (II) as good as the rule's
    r.assessment_pct = compliance_pct;  // and its Rule 7 self-assessment too
  }
  if (compliance_pct < 100.0)
    r.penalties.push_back(
        {"delayed-action", 100.0 - compliance_pct, "turned late at 1830 m: <late> & \"slow\""});
  return r;
}

/// Three completed scenarios per coverage role ("head-on-1" ... "crossing-stand-on-3"),
/// each with one encounter of that role at r_cpa 1000 m; run with DDS Security
/// and signed with the certifier's key (the certification profile's requirements),
/// the vessel having reported its Rule 7 assessments (one per scenario).
inline RunDescription FullCoverage(double compliance_pct, double safety_pct) {
  RunDescription run;
  run.conditions = {.dds_security = true, .certifier_key = true};
  run.risk_assessments = 3 * kCoverageRoles.size();
  for (evaluator::Role role : kCoverageRoles)
    for (int k = 1; k <= 3; ++k)
      run.scenarios.push_back(
          {.scenario_id = std::string(evaluator::RoleName(role)) + "-" + std::to_string(k),
           .intended_role = role,
           .encounters = {Enc(role, compliance_pct, safety_pct, 1000.0)}});
  return run;
}

/// Head-on tracks for "own" and "tgt": own north from (0, -3000), tgt south
/// from (300, 3000), 6 m/s, sampled every 50 s over [0, 1000] s. CPA at 500 s, 300 m.
inline TrackSet HeadOnTracks() {
  TrackSet t;
  for (int i = 0; i <= 20; ++i) {
    const double s = 50.0 * i;
    t["own"].push_back({s, 0.0, -3000.0 + 6.0 * s});
    t["tgt"].push_back({s, 300.0, 3000.0 - 6.0 * s});
  }
  return t;
}

}  // namespace roadtest::reports::testing
