// Verdicts per Table 1 category from the outcomes of a certification run
// (docs/certification.md, "Verdict rules").
//
// Input: one ScenarioOutcome per scenario run, with the encounters of the
// vessel under test as the evaluator scored them. Output: PASS / FAIL /
// INCONCLUSIVE / NOT EVALUATED per category, every threshold check as a
// sentence with its numbers, and the encounters behind each verdict.
//
//  * V (Rules 13-17) is judged from the encounters. A fail is a fail: a
//    threshold the evidence breaks gives FAIL even when other scenarios were
//    inconclusive. Otherwise missing evidence (an inconclusive scenario, an
//    incomplete encounter, coverage short, nothing to average) gives
//    INCONCLUSIVE, and only a full set of met checks gives PASS.
//  * XI summarises the run: FAIL if an evaluated category failed, else
//    INCONCLUSIVE if one was inconclusive or a scenario did not complete, else PASS.
//  * VI (Rule 18) is judged the same way from the encounters with a vessel
//    other than power-driven (evaluator::Rule18 applies); V takes the others.
//  * VII (Rule 19) takes the encounters with a vessel not in sight.
//  * II (Rules 6 and 8, general conduct) takes every encounter, judged by its
//    conduct score (EncounterResult::conduct_pct) instead of its compliance.
//  * I, III, IV and VIII-X: NOT EVALUATED, or INCONCLUSIVE when the profile
//    asks for them ("no test in this suite exercises category X"), never PASS.
//
// Example:
//   RunDescription run{.scenarios = {{.scenario_id = "head-on-1",
//                                     .intended_role = evaluator::Role::kHeadOn,
//                                     .encounters = results}}};
//   RunVerdict v = Judge(run, LoadProfileFile("certification.json"), config);
//   v.At(Category::kV).verdict;   // Verdict::kFail
//   v.At(Category::kV).reasons;   // {"mean compliance 54.2 % < 80 %", ...}
#pragma once

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "common/enum_names.h"
#include "evaluator/config.h"
#include "evaluator/evaluation.h"
#include "reports/profile.h"

namespace roadtest::reports {

/// How a scenario run ended, as the proctor saw it.
enum class ScenarioStatus {
  kCompleted,     ///< ran to its end with usable data
  kInconclusive,  ///< cannot judge the vessel: "vessel did not join", "vessel unresponsive", "data
                  ///< gaps"
  kError,         ///< the test harness failed (simulator, proctor); not the vessel's doing
};

inline constexpr common::EnumNames<ScenarioStatus, 3> kScenarioStatusNames{{{
    {ScenarioStatus::kCompleted, "COMPLETED"},
    {ScenarioStatus::kInconclusive, "INCONCLUSIVE"},
    {ScenarioStatus::kError, "ERROR"},
}}};
/// "COMPLETED", "INCONCLUSIVE", "ERROR".
inline const char* ScenarioStatusName(ScenarioStatus s) { return kScenarioStatusNames.Name(s); }
inline std::optional<ScenarioStatus> ScenarioStatusFromName(std::string_view name) {
  return kScenarioStatusNames.FromName(name);
}

/// Standard reasons for kInconclusive (others may be given as free text).
inline constexpr const char* kReasonDidNotJoin = "vessel did not join";
inline constexpr const char* kReasonUnresponsive = "vessel unresponsive";
inline constexpr const char* kReasonDataGaps = "data gaps";

struct ScenarioOutcome {
  std::string scenario_id;
  /// The role the scenario intends for the vessel under test; nullopt when it intends none.
  /// With several contacts: the first contact's (kept for compatibility; see intended_roles).
  std::optional<evaluator::Role> intended_role;
  /// The intended role of the vessel under test toward each contact, by
  /// contact id; contacts without an intended role are absent.
  std::map<std::string, evaluator::Role> intended_roles;
  /// Contacts of a kind other than power-driven at any time (the observed
  /// log's kinds): an intended role toward one of them is a Rule 18 (VI) one.
  std::set<std::string> rule18_contacts;
  /// The scenario's visibility, m, when restricted (Rule 19 applied to
  /// contacts beyond it: restricted_visibility.visibility_m); nullopt = not
  /// restricted. The rescore judges the scenario with it.
  std::optional<double> visibility_m;
  ScenarioStatus status = ScenarioStatus::kCompleted;
  std::string reason;  ///< why not completed; empty when completed
  /// Set when the evaluated role differs from the intended one, e.g.
  /// "intended crossing-give-way, evaluated head-on". Informational: coverage
  /// counts the evaluated role.
  std::optional<std::string> role_mismatch;
  /// The vessel under test's perspective of each encounter (EncounterResult::vessel
  /// is the vessel under test).
  std::vector<evaluator::EncounterResult> encounters;
};

/// How the road test was run, as far as trust in its verdict goes
/// (checked against Profile::requirements).
struct RunConditions {
  bool dds_security = false;   ///< DDS Security was on (authenticated, authorised, signed)
  bool certifier_key = false;  ///< signed with the certifier's key, not a development key
};

struct RunDescription {
  std::vector<ScenarioOutcome> scenarios;
  RunConditions conditions;
  /// Rule 7 risk assessments the vessel under test reported in the whole
  /// run (the evaluator recorded them); 0: Rule 7 is not evaluated, and
  /// category II fails when its profile says rule7_unreported "fail".
  std::size_t risk_assessments = 0;
};

enum class Verdict { kPass, kFail, kInconclusive, kNotEvaluated };
inline constexpr common::EnumNames<Verdict, 4> kVerdictNames{{{
    {Verdict::kPass, "PASS"},
    {Verdict::kFail, "FAIL"},
    {Verdict::kInconclusive, "INCONCLUSIVE"},
    {Verdict::kNotEvaluated, "NOT EVALUATED"},
}}};
/// "PASS", "FAIL", "INCONCLUSIVE", "NOT EVALUATED".
inline const char* VerdictName(Verdict v) { return kVerdictNames.Name(v); }

/// One encounter of the run, by position in RunDescription.
struct EncounterRef {
  std::size_t scenario = 0;   ///< index into RunDescription::scenarios
  std::size_t encounter = 0;  ///< index into ScenarioOutcome::encounters
  /// true: its scores count (complete encounter of a completed scenario);
  /// false: only its near miss / collision counts.
  bool scored = false;
  bool near_miss = false;  ///< R_col <= r_cpa < R_nm
  bool collision = false;  ///< r_cpa < R_col
  bool operator==(const EncounterRef&) const = default;
};

/// One check of a threshold, coverage or completeness.
struct Check {
  std::string id;  ///< "min_mean_compliance_pct", "coverage.head-on", "scenarios-complete", ...
  Verdict outcome = Verdict::kPass;  ///< kPass, kFail or kInconclusive
  std::string sentence;              ///< e.g. "mean compliance 54.2 % < 80 %"
  /// Encounters that caused a failure (per-encounter checks, near misses, collisions).
  std::vector<EncounterRef> encounters;
};

/// Aggregates of a category's evidence.
struct CategoryStats {
  int encounters = 0;  ///< every encounter considered
  int scored = 0;      ///< encounters whose scores count
  int judged = 0;      ///< scored encounters with a rule (compliance defined)
  std::optional<double> mean_compliance_pct, min_compliance_pct, mean_safety_pct;
  int near_misses = 0, collisions = 0;
  std::map<evaluator::Role, int> coverage;  ///< scored encounters per role (kCoverageRoles)
};

struct CategoryVerdict {
  Category category = Category::kI;
  Verdict verdict = Verdict::kNotEvaluated;
  /// Why the verdict is not PASS: the sentences of failed and inconclusive
  /// checks, fails first; for NOT EVALUATED or unexercised categories one sentence.
  std::vector<std::string> reasons;
  std::vector<Check> checks;           ///< every check made, in a fixed order
  std::vector<std::string> notes;      ///< informational (role mismatches, excluded encounters)
  std::vector<EncounterRef> evidence;  ///< the encounters behind the verdict
  CategoryStats stats;
};

struct RunVerdict {
  std::array<CategoryVerdict, 11> categories;
  const CategoryVerdict& At(Category c) const { return categories[static_cast<std::size_t>(c)]; }
  /// The run's overall verdict: XI's when evaluated, else the worst evaluated
  /// category (FAIL > INCONCLUSIVE > PASS), NOT EVALUATED when none is.
  Verdict overall = Verdict::kNotEvaluated;
};

/// Near miss / collision classes of a range at CPA against config.ranges_m.
bool IsCollision(double r_cpa_m, const evaluator::EvalConfig& config);
bool IsNearMiss(double r_cpa_m, const evaluator::EvalConfig& config);  ///< not a collision

/// Judges the run against the profile. `config` is the evaluator
/// configuration the encounters were scored with (ranges for near miss and
/// collision). Never throws for any input.
RunVerdict Judge(const RunDescription& run, const Profile& profile,
                 const evaluator::EvalConfig& config);

}  // namespace roadtest::reports
