// Rule 7, risk of collision, as the vessel under test reports it (Table 1
// category II with Rules 6 and 8; docs/scoring.md 8.11). The paper leaves
// category II to future work (Sect. 5.3) and the tracks cannot show what a
// vessel concluded, only what it did; so the vessel says it through the SDK
// (RiskAssessment, idl/roadtest.idl) and the evaluator checks the claim
// against its own rule entry (Alg. 3) and role, in the style of Alg. 4-8:
// R^max = 100, one factor per item, each recorded as a Penalty naming it.
//
// The reports' times are the proctor's (the tick at which it took each one),
// never the vessel's own, so a vessel cannot date an assessment back.
//
// Example:
//   std::vector<RiskReport> reports = ...;  // from observed/<scenario>.assessments.csv
//   ApplyRiskAssessments(reports, "vut", cfg, &results);
//   results[0].assessment_pct;              // e.g. 50.0
//   results[0].assessment_penalties[0].id;  // "role-7"
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/enum_names.h"
#include "evaluator/config.h"
#include "evaluator/entry_criteria.h"
#include "evaluator/evaluation.h"

namespace roadtest::evaluator {

/// The role a vessel says it takes (idl AssessedRole, in its order): coarser
/// than Role, since a vessel says "give way", not which rule makes it so.
enum class AssessedRole {
  kNone,                  ///< no role: no risk of collision, or not said
  kGiveWay,               ///< keeps out of the way (Rules 13, 15, 16, 18)
  kStandOn,               ///< keeps her course and speed (Rule 17)
  kHeadOn,                ///< Rule 14
  kRestrictedVisibility,  ///< Rule 19
};
inline constexpr common::EnumNames<AssessedRole, 5> kAssessedRoleNames{{{
    {AssessedRole::kNone, "none"},
    {AssessedRole::kGiveWay, "give-way"},
    {AssessedRole::kStandOn, "stand-on"},
    {AssessedRole::kHeadOn, "head-on"},
    {AssessedRole::kRestrictedVisibility, "restricted-visibility"},
}}};
/// "none", "give-way", "stand-on", "head-on", "restricted-visibility".
inline const char* AssessedRoleName(AssessedRole r) { return kAssessedRoleNames.Name(r); }
inline std::optional<AssessedRole> AssessedRoleFromName(std::string_view name) {
  return kAssessedRoleNames.FromName(name);
}

/// What the evaluator's role `r` is in the vessel's words: overtaking,
/// crossing give-way and Rule 18 give-way are kGiveWay; overtaken, crossing
/// stand-on and Rule 18 stand-on kStandOn; kNone for kNone.
AssessedRole AssessedRoleOf(Role r);

/// One assessment of `contact` by `vessel`: from t_s on (s, scenario time
/// as the proctor credited it) the vessel deems a risk of collision to
/// exist or not, and takes `role`.
struct RiskReport {
  std::string vessel, contact;
  double t_s = 0.0;
  bool risk = false;
  AssessedRole role = AssessedRole::kNone;
};

/// The Rule 7 score of encounter `e` (own = e.vessel) from the reports of
/// e.vessel about e.contact made at or after `since_s` (the end of the
/// pair's previous meeting: an assessment of that one is none of this one),
/// in time order; others are ignored. nullopt when e has no role (no rule
/// entry, nothing to detect). Otherwise, with
/// due = min(t_entry + risk_assessment.lag_s, t_cpa):
///   in time: the assessment in force at t_entry (the latest report at or
///   before it) says risk, or a report after it and by `due` does; the
///   report that counts is the latest of those (the vessel's view at due);
///   else late-risk-7: the first report that says risk after `due` and by
///   the CPA, late_penalty_pct x (t - due) / (t_cpa - due), and it counts;
///   else missed-risk-7: missed_penalty_pct;
///   role-7: the role of the report that counts is not AssessedRoleOf(
///   e.role), role_penalty_pct.
/// `penalties` gets one entry per factor applied.
std::optional<double> ScoreRiskAssessment(
    const EncounterResult& e, const std::vector<RiskReport>& reports, const EvalConfig& config,
    Penalties* penalties, double since_s = -std::numeric_limits<double>::infinity());

/// The evaluator's record of the reports of one scenario
/// (observed/<scenario>.assessments.csv): this header line, then one
/// RiskReportCsvRow per report in the order received.
inline constexpr const char* kRiskReportsCsvHeader = "t_s,vessel,contact,risk,role";
/// "12.5,vut,tgt,true,give-way\n": t_s with the digits to read it back
/// exactly, risk "true" | "false", role AssessedRoleName.
std::string RiskReportCsvRow(const RiskReport& r);
/// Reads such a file (LF or CRLF). A missing file is no report. Throws
/// common::Error [roadtest.input.236] naming the file, line, field and value
/// for an empty or unreadable file, any other header, a row without five fields, a t_s that is not
/// a finite number >= 0, an empty or control-character id, a risk other than true/false, or an
/// unknown role.
std::vector<RiskReport> LoadRiskReportsCsv(const std::string& path);

/// Sets assessment_pct and assessment_penalties of every result of vessel
/// `vessel` (ScoreRiskAssessment, since the end of the same pair's previous
/// meeting in `results`), from `reports` (any order; those of other vessels
/// are ignored). Called only when the vessel reported at all
/// in the run: a vessel that reports nothing has Rule 7 NOT EVALUATED
/// (reports/verdict.h), not every encounter missed.
void ApplyRiskAssessments(const std::vector<RiskReport>& reports, const std::string& vessel,
                          const EvalConfig& config, std::vector<EncounterResult>* results);

}  // namespace roadtest::evaluator
