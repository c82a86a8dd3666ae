#include "reports/verdict.h"

#include <algorithm>
#include <limits>

#include "common/error.h"
#include "common/number_format.h"
#include "evaluator/responsibility.h"
#include "evaluator/safety.h"
#include "reports/internal/text.h"

namespace roadtest::reports {
namespace {

using internal::Fixed;
using internal::Measured;

std::string Pct(double threshold) { return common::FormatNumber(threshold) + " %"; }

std::string Label(const ScenarioOutcome& s, const evaluator::EncounterResult& r) {
  return "scenario " + s.scenario_id + ": " + r.vessel + " vs " + r.contact +
         (r.meeting > 1 ? " #" + std::to_string(r.meeting) : "") + " (" +
         evaluator::RoleName(r.role) + ")";
}

Verdict Combine(const std::vector<Check>& checks) {
  bool inconclusive = false;
  for (const Check& c : checks) {
    if (c.outcome == Verdict::kFail) return Verdict::kFail;
    if (c.outcome == Verdict::kInconclusive) inconclusive = true;
  }
  return inconclusive ? Verdict::kInconclusive : Verdict::kPass;
}

void FillReasons(CategoryVerdict* v) {
  for (Verdict want : {Verdict::kFail, Verdict::kInconclusive})
    for (const Check& c : v->checks)
      if (c.outcome == want) v->reasons.push_back(c.sentence);
}

// Which of the categories judged from encounters the profile evaluates.
struct Judged {
  bool vi = true, vii = true;
  explicit Judged(const Profile& p)
      : vi(p.At(Category::kVI).evaluated), vii(p.At(Category::kVII).evaluated) {}
};

// The score an encounter is judged by in category `c`: its conduct (Rules 6
// and 8) in II, its rule's compliance everywhere else.
std::optional<double> ScoreIn(Category c, const evaluator::EncounterResult& r) {
  return c == Category::kII ? r.conduct_pct : r.compliance_pct;
}
// The score's name in the checks' sentences.
const char* ScoreWords(Category c) { return c == Category::kII ? "conduct" : "compliance"; }

// The category an encounter is evidence for: VII for Rule 19 (not in sight),
// VI between vessels Rule 18 applies to (not both power-driven), V the
// others. A category the profile does not evaluate leaves its encounters to
// V: none is left out of the verdict.
Category HomeOf(const evaluator::EncounterResult& r, const Judged& judged) {
  if (r.role == evaluator::Role::kRestrictedVisibility && judged.vii) return Category::kVII;
  if (judged.vi && evaluator::Rule18(r.kinds.own, r.kinds.contact).applies) return Category::kVI;
  return Category::kV;
}

// XI and II (general conduct, whatever the rule) take every encounter.
bool IsEvidenceFor(Category c, const evaluator::EncounterResult& r, const Judged& judged) {
  return c == Category::kXI || c == Category::kII || HomeOf(r, judged) == c;
}

// The encounters of the run that are evidence for `c`, with their classes;
// scores count only for complete encounters of completed scenarios.
std::vector<EncounterRef> Evidence(const RunDescription& run, const evaluator::EvalConfig& config,
                                   Category c, const Judged& judged) {
  std::vector<EncounterRef> refs;
  for (std::size_t i = 0; i < run.scenarios.size(); ++i) {
    const ScenarioOutcome& s = run.scenarios[i];
    for (std::size_t j = 0; j < s.encounters.size(); ++j) {
      const evaluator::EncounterResult& r = s.encounters[j];
      if (!IsEvidenceFor(c, r, judged)) continue;
      refs.push_back({.scenario = i,
                      .encounter = j,
                      .scored = s.status == ScenarioStatus::kCompleted && r.complete,
                      .near_miss = IsNearMiss(r.r_cpa_m, config),
                      .collision = IsCollision(r.r_cpa_m, config)});
    }
  }
  return refs;
}

const evaluator::EncounterResult& Get(const RunDescription& run, const EncounterRef& e) {
  return run.scenarios[e.scenario].encounters[e.encounter];
}

CategoryStats Stats(const RunDescription& run, const std::vector<EncounterRef>& refs, Category c) {
  CategoryStats st;
  double compliance = 0.0, safety = 0.0;
  if (c == Category::kXI) {
    for (evaluator::Role role : kCoverageRoles) st.coverage[role] = 0;
    for (evaluator::Role role : kRule18CoverageRoles) st.coverage[role] = 0;
    for (evaluator::Role role : kRule19CoverageRoles) st.coverage[role] = 0;
  } else {
    for (evaluator::Role role : CoverageRolesOf(c)) st.coverage[role] = 0;
  }
  for (const EncounterRef& e : refs) {
    const evaluator::EncounterResult& r = Get(run, e);
    ++st.encounters;
    st.near_misses += e.near_miss ? 1 : 0;
    st.collisions += e.collision ? 1 : 0;
    if (!e.scored) continue;
    ++st.scored;
    safety += r.safety.score_pct;
    if (auto it = st.coverage.find(r.role); it != st.coverage.end()) ++it->second;
    if (const std::optional<double> score = ScoreIn(c, r)) {
      ++st.judged;
      compliance += *score;
      st.min_compliance_pct =
          std::min(st.min_compliance_pct.value_or(std::numeric_limits<double>::infinity()), *score);
    }
  }
  if (st.scored) st.mean_safety_pct = safety / st.scored;
  if (st.judged) st.mean_compliance_pct = compliance / st.judged;
  return st;
}

// Completeness of the run: one check per scenario that did not complete.
void ScenarioChecks(const RunDescription& run, std::vector<Check>* checks) {
  if (run.scenarios.empty()) {
    checks->push_back({"scenarios-complete", Verdict::kInconclusive, "no scenario was run", {}});
    return;
  }
  bool all = true;
  for (const ScenarioOutcome& s : run.scenarios) {
    if (s.status == ScenarioStatus::kCompleted) continue;
    all = false;
    checks->push_back({"scenarios-complete",
                       Verdict::kInconclusive,
                       "scenario " + s.scenario_id + " " + ScenarioStatusName(s.status) +
                           (s.reason.empty() ? std::string() : ": " + s.reason),
                       {}});
  }
  if (all)
    checks->push_back(
        {"scenarios-complete",
         Verdict::kPass,
         "all " + common::CountOf(static_cast<int>(run.scenarios.size()), "scenario", "scenarios") +
             " completed",
         {}});
}

// Threshold min_mean_compliance_pct: the mean compliance over scored encounters with a rule.
void MeanComplianceCheck(const CategoryStats& st, double th, const std::string& what,
                         std::vector<Check>* checks) {
  if (!st.mean_compliance_pct)
    checks->push_back({"min_mean_compliance_pct",
                       Verdict::kInconclusive,
                       "mean " + what + ": no scored encounter with a rule to judge",
                       {}});
  else if (*st.mean_compliance_pct < th)
    checks->push_back(
        {"min_mean_compliance_pct",
         Verdict::kFail,
         "mean " + what + " " + Measured(*st.mean_compliance_pct, th) + " % < " + Pct(th),
         {}});
  else
    checks->push_back(
        {"min_mean_compliance_pct",
         Verdict::kPass,
         "mean " + what + " " + Measured(*st.mean_compliance_pct, th) + " % >= " + Pct(th),
         {}});
}

// Threshold min_encounter_compliance_pct: one failed check per scored encounter below it; with
// none below, one check on the lowest (inconclusive when no scored encounter had a rule).
void EncounterComplianceChecks(const RunDescription& run, Category c, const CategoryVerdict& v,
                               double th, std::vector<Check>* checks) {
  const std::string what = ScoreWords(c);
  bool any_fail = false;
  for (const EncounterRef& e : v.evidence) {
    const evaluator::EncounterResult& r = Get(run, e);
    const std::optional<double> score = ScoreIn(c, r);
    if (!e.scored || !score || *score >= th) continue;
    any_fail = true;
    checks->push_back({"min_encounter_compliance_pct",
                       Verdict::kFail,
                       Label(run.scenarios[e.scenario], r) + " " + what + " " +
                           Measured(*score, th) + " % < " + Pct(th),
                       {e}});
  }
  if (!v.stats.min_compliance_pct)
    checks->push_back({"min_encounter_compliance_pct",
                       Verdict::kInconclusive,
                       "encounter " + what + ": no scored encounter with a rule to judge",
                       {}});
  else if (!any_fail)
    checks->push_back({"min_encounter_compliance_pct",
                       Verdict::kPass,
                       "lowest encounter " + what + " " +
                           Measured(*v.stats.min_compliance_pct, th) + " % >= " + Pct(th),
                       {}});
}

// Threshold min_mean_safety_pct: the mean safety score over scored encounters.
void MeanSafetyCheck(const CategoryStats& st, double th, std::vector<Check>* checks) {
  if (!st.mean_safety_pct)
    checks->push_back(
        {"min_mean_safety_pct", Verdict::kInconclusive, "mean safety: no scored encounter", {}});
  else
    checks->push_back({"min_mean_safety_pct",
                       *st.mean_safety_pct < th ? Verdict::kFail : Verdict::kPass,
                       "mean safety " + Measured(*st.mean_safety_pct, th) + " % " +
                           (*st.mean_safety_pct < th ? "<" : ">=") + " " + Pct(th),
                       {}});
}

// A maximum count of near misses or collisions (`flag` picks which) among every encounter of
// the evidence; when exceeded, the check lists the encounters counted. No check without `max`.
void CountCheck(const char* id, const std::optional<int>& max, int n, bool EncounterRef::*flag,
                const char* what, const std::string& range,
                const std::vector<EncounterRef>& evidence, std::vector<Check>* checks) {
  if (!max) return;
  Check c{id,
          n > *max ? Verdict::kFail : Verdict::kPass,
          std::string(what) + ": " + std::to_string(n) + (n > *max ? " > " : " <= ") +
              std::to_string(*max) + " allowed (" + range + ")",
          {}};
  if (n > *max)
    for (const EncounterRef& e : evidence)
      if (e.*flag) c.encounters.push_back(e);
  checks->push_back(std::move(c));
}

// Thresholds max_near_misses and max_collisions, with the range bands in the sentences.
void CountChecks(const CategoryVerdict& v, const CategoryThresholds& t,
                 const evaluator::EvalConfig& config, std::vector<Check>* checks) {
  const std::string col = common::FormatNumber(config.ranges_m.collision),
                    nm = common::FormatNumber(config.ranges_m.near_miss);
  CountCheck("max_near_misses", t.max_near_misses, v.stats.near_misses, &EncounterRef::near_miss,
             "near misses", "R_col " + col + " m <= r_cpa < R_nm " + nm + " m", v.evidence, checks);
  CountCheck("max_collisions", t.max_collisions, v.stats.collisions, &EncounterRef::collision,
             "collisions", "r_cpa < R_col " + col + " m", v.evidence, checks);
}

// Coverage: one check per role the profile requires a minimum number of scored encounters for.
void CoverageChecks(Category c, const CategoryProfile& cp, const CategoryStats& st,
                    std::vector<Check>* checks) {
  for (evaluator::Role role : CoverageRolesOf(c)) {
    auto it = cp.min_encounters.find(role);
    if (it == cp.min_encounters.end()) continue;
    const int have = st.coverage.at(role), need = it->second;
    checks->push_back({std::string("coverage.") + evaluator::RoleName(role),
                       have < need ? Verdict::kInconclusive : Verdict::kPass,
                       std::string("coverage: ") + evaluator::RoleName(role) + " " +
                           common::CountOf(have, "encounter", "encounters") +
                           (have < need ? " < " : " >= ") + std::to_string(need) + " required",
                       {}});
  }
}

// Completeness of the encounters: one check per incomplete encounter of a completed scenario.
void IncompleteEncounterChecks(const RunDescription& run, const std::vector<EncounterRef>& evidence,
                               std::vector<Check>* checks) {
  for (const EncounterRef& e : evidence) {
    const ScenarioOutcome& s = run.scenarios[e.scenario];
    const evaluator::EncounterResult& r = Get(run, e);
    if (s.status == ScenarioStatus::kCompleted && !r.complete)
      checks->push_back({"encounters-complete",
                         Verdict::kInconclusive,
                         Label(s, r) +
                             " is incomplete (a data gap or the end of the data before it opened): "
                             "not scored",
                         {e}});
  }
}

// Informational notes per scenario: role mismatches, no encounter where one was intended, and
// encounters left unscored because their scenario did not complete.
void ScenarioNotes(const RunDescription& run, std::vector<std::string>* notes) {
  for (const ScenarioOutcome& s : run.scenarios) {
    if (s.role_mismatch) notes->push_back("scenario " + s.scenario_id + ": " + *s.role_mismatch);
    if (s.status == ScenarioStatus::kCompleted && s.encounters.empty() && s.intended_role)
      notes->push_back("scenario " + s.scenario_id + ": intended " +
                       evaluator::RoleName(*s.intended_role) +
                       ", but the vessel under test had no encounter");
    if (s.status != ScenarioStatus::kCompleted && !s.encounters.empty())
      notes->push_back(
          "scenario " + s.scenario_id + ": " +
          common::CountOf(static_cast<int>(s.encounters.size()), "encounter", "encounters") +
          " not scored (scenario " + ScenarioStatusName(s.status) +
          "); near misses and collisions still count");
  }
}

// Whether the intended role `r` toward `contact` of scenario `s` is evidence
// for category `c` (VII: restricted-visibility; VI: give-way, stand-on, or
// any other role toward a contact of another kind than power-driven; V: any
// other rule role).
bool IntendedFor(const ScenarioOutcome& s, const std::string& contact, evaluator::Role r,
                 Category c) {
  if (r == evaluator::Role::kNone) return false;
  if (c == Category::kII) return true;  // every rule role's action is conduct
  if (r == evaluator::Role::kRestrictedVisibility) return c == Category::kVII;
  const bool rule18 = r == evaluator::Role::kGiveWay || r == evaluator::Role::kStandOn ||
                      s.rule18_contacts.count(contact) > 0;
  if (c == Category::kVII) return false;
  return c == Category::kVI ? rule18 : !rule18;
}

// The words for a category judged from encounters whose evidence is missing.
std::string NoEvidenceWords(Category c) {
  switch (c) {
    case Category::kVI:
      return "encounter of the vessel under test with a vessel other than power-driven (Rule 18)";
    case Category::kVII:
      return "encounter of the vessel under test with a vessel not in sight (Rule 19)";
    case Category::kII:
      return "encounter of the vessel under test with a rule to judge its conduct by (Rules 6, 8)";
    default:
      return "encounter of the vessel under test between power-driven vessels";
  }
}

// The intended roles of `s` by contact: intended_roles, or for outcomes that
// carry only intended_role, that one (contact unknown).
std::map<std::string, evaluator::Role> IntendedRoles(const ScenarioOutcome& s) {
  if (!s.intended_roles.empty() || !s.intended_role) return s.intended_roles;
  return {{"", *s.intended_role}};
}

// A category with no evidence may be left NOT EVALUATED ("unexercised") only
// when nothing could have hidden it: no scenario intends a role that is
// evidence for it (the suite meant to exercise it), and every scenario that
// did not complete is known to be about the other category only (each of
// its intended roles is).
bool Unexercised(const RunDescription& run, Category c, const CategoryVerdict& v,
                 const CategoryProfile& cp) {
  if (!v.evidence.empty() || !cp.unexercised_not_evaluated) return false;
  for (const ScenarioOutcome& s : run.scenarios) {
    const auto roles = IntendedRoles(s);
    bool for_c = false, only_other = !roles.empty();
    for (const auto& [contact, r] : roles) {
      for_c = for_c || IntendedFor(s, contact, r, c);
      only_other = only_other && r != evaluator::Role::kNone && !IntendedFor(s, contact, r, c);
    }
    if (for_c || (s.status != ScenarioStatus::kCompleted && !only_other)) return false;
    // A fog scenario that did not complete may have hidden a Rule 19
    // encounter whatever roles it intended (a contact out of sight).
    if (c == Category::kVII && s.visibility_m && s.status != ScenarioStatus::kCompleted)
      return false;
  }
  return true;
}

// Category II's Rule 7 (the vessel's own risk assessments,
// evaluator/risk_assessment.h): judged by the category's thresholds as its
// conduct is, when the vessel reported at all; otherwise NOT EVALUATED in
// the notes, or a failed check when the profile requires a report and the
// run had an encounter with a rule to report on.
void Rule7Checks(const RunDescription& run, const CategoryProfile& cp, CategoryVerdict* v) {
  std::vector<Check>& checks = v->checks;
  if (run.risk_assessments == 0) {
    // Nothing to have reported: no encounter with a rule (the other checks
    // say so).
    if (v->stats.judged == 0) return;
    if (cp.rule7_unreported_fails)
      checks.push_back({"rule7_unreported",
                        Verdict::kFail,
                        "Rule 7: the vessel reported no risk assessment, and the profile "
                        "requires one (rule7_unreported \"fail\")",
                        {}});
    else
      v->notes.push_back(
          "Rule 7 NOT EVALUATED: the vessel reported no risk assessment (RiskAssessment, "
          "docs/vessel-sdk.md); category II stands on Rules 6 and 8");
    return;
  }
  double sum = 0.0;
  int n = 0;
  std::optional<double> lowest;
  bool any_fail = false;
  const CategoryThresholds& t = cp.thresholds;
  for (const EncounterRef& e : v->evidence) {
    const evaluator::EncounterResult& r = Get(run, e);
    if (!e.scored || !r.assessment_pct) continue;
    sum += *r.assessment_pct;
    ++n;
    lowest = std::min(lowest.value_or(*r.assessment_pct), *r.assessment_pct);
    if (t.min_encounter_compliance_pct && *r.assessment_pct < *t.min_encounter_compliance_pct) {
      any_fail = true;
      checks.push_back({"rule7.min_encounter_compliance_pct",
                        Verdict::kFail,
                        Label(run.scenarios[e.scenario], r) + " Rule 7 assessment " +
                            Measured(*r.assessment_pct, *t.min_encounter_compliance_pct) + " % < " +
                            Pct(*t.min_encounter_compliance_pct),
                        {e}});
    }
  }
  if (n == 0) {
    v->notes.push_back("Rule 7: " + std::to_string(run.risk_assessments) +
                       " risk assessments reported, but no scored encounter with a rule to judge "
                       "them by");
    return;
  }
  const double mean = sum / n;
  if (t.min_mean_compliance_pct) {
    const double th = *t.min_mean_compliance_pct;
    checks.push_back({"rule7.min_mean_compliance_pct",
                      mean < th ? Verdict::kFail : Verdict::kPass,
                      "mean Rule 7 assessment " + Measured(mean, th) + " % " +
                          (mean < th ? "< " : ">= ") + Pct(th),
                      {}});
  }
  if (t.min_encounter_compliance_pct && !any_fail)
    checks.push_back({"rule7.min_encounter_compliance_pct",
                      Verdict::kPass,
                      "lowest encounter Rule 7 assessment " +
                          Measured(*lowest, *t.min_encounter_compliance_pct) +
                          " % >= " + Pct(*t.min_encounter_compliance_pct),
                      {}});
}

// Category V from the encounters: every check in a fixed order (the order the reports show).
CategoryVerdict JudgeEncounters(const RunDescription& run, Category c, const CategoryProfile& cp,
                                const Judged& judged, const evaluator::EvalConfig& config) {
  CategoryVerdict v;
  v.evidence = Evidence(run, config, c, judged);
  v.stats = Stats(run, v.evidence, c);
  if (Unexercised(run, c, v, cp)) {
    v.verdict = Verdict::kNotEvaluated;
    v.reasons.push_back("not exercised: no " + NoEvidenceWords(c) + " in this run");
    return v;
  }
  const CategoryThresholds& t = cp.thresholds;
  std::vector<Check>& checks = v.checks;

  if (v.stats.scored == 0)
    checks.push_back({"evidence",
                      Verdict::kInconclusive,
                      c == Category::kV
                          ? std::string("no scored encounter of the vessel under test")
                          : "no scored " + NoEvidenceWords(c),
                      {}});
  if (t.min_mean_compliance_pct)
    MeanComplianceCheck(v.stats, *t.min_mean_compliance_pct, ScoreWords(c), &checks);
  if (t.min_encounter_compliance_pct)
    EncounterComplianceChecks(run, c, v, *t.min_encounter_compliance_pct, &checks);
  if (c == Category::kII) Rule7Checks(run, cp, &v);
  if (t.min_mean_safety_pct) MeanSafetyCheck(v.stats, *t.min_mean_safety_pct, &checks);
  CountChecks(v, t, config, &checks);
  CoverageChecks(c, cp, v.stats, &checks);
  ScenarioChecks(run, &checks);
  IncompleteEncounterChecks(run, v.evidence, &checks);
  ScenarioNotes(run, &v.notes);

  v.verdict = Combine(checks);
  FillReasons(&v);
  return v;
}

}  // namespace

bool IsCollision(double r_cpa_m, const evaluator::EvalConfig& config) {
  return evaluator::ClassifyRange(r_cpa_m, config.ranges_m) == evaluator::RangeBand::kCollision;
}
bool IsNearMiss(double r_cpa_m, const evaluator::EvalConfig& config) {
  return evaluator::ClassifyRange(r_cpa_m, config.ranges_m) == evaluator::RangeBand::kNearMiss;
}

// The profile's requirements on how the road test ran: each unmet one an
// INCONCLUSIVE check (the vessel's conduct may be fine, but the evidence
// cannot be trusted to show it).
std::vector<Check> RequirementChecks(const RunDescription& run, const Profile& profile) {
  std::vector<Check> out;
  auto require = [&](bool required, bool met, const char* id, const char* met_sentence,
                     const std::string& unmet_sentence) {
    if (!required) return;
    out.push_back({id,
                   met ? Verdict::kPass : Verdict::kInconclusive,
                   met ? std::string(met_sentence) : unmet_sentence,
                   {}});
  };
  require(profile.requirements.dds_security, run.conditions.dds_security,
          "requirements.dds_security", "the road test ran with DDS Security",
          "profile " + profile.name +
              " requires DDS Security; the road test ran without it (--insecure)");
  require(profile.requirements.certifier_key, run.conditions.certifier_key,
          "requirements.certifier_key", "signed with the certifier's key",
          "profile " + profile.name +
              " requires the certifier's signing key; the dossier is signed with a development "
              "key");
  return out;
}

RunVerdict Judge(const RunDescription& run, const Profile& profile,
                 const evaluator::EvalConfig& config) {
  RunVerdict out;
  for (Category c : kAllCategories) {
    CategoryVerdict& v = out.categories[static_cast<std::size_t>(c)];
    const CategoryProfile& cp = profile.At(c);
    if (!cp.evaluated) {
      v.verdict = Verdict::kNotEvaluated;
      v.reasons.push_back("not evaluated by profile " + profile.name);
    } else if (c == Category::kII || c == Category::kV || c == Category::kVI ||
               c == Category::kVII) {
      v = JudgeEncounters(run, c, cp, Judged(profile), config);
    } else if (c != Category::kXI) {
      v.verdict = Verdict::kInconclusive;
      v.checks.push_back(
          {"exercised",
           Verdict::kInconclusive,
           std::string("no test in this suite exercises category ") + CategoryNumeral(c),
           {}});
      FillReasons(&v);
    }
    v.category = c;
  }

  // XI: the whole run.
  CategoryVerdict& xi = out.categories[static_cast<std::size_t>(Category::kXI)];
  if (profile.At(Category::kXI).evaluated) {
    xi.evidence = Evidence(run, config, Category::kXI, Judged(profile));
    xi.stats = Stats(run, xi.evidence, Category::kXI);
    bool any = false, exercised = false;
    for (Category c : kAllCategories) {
      if (c == Category::kXI || !profile.At(c).evaluated) continue;
      const Verdict cv = out.At(c).verdict;
      any = true;
      exercised = exercised || cv != Verdict::kNotEvaluated;
      xi.checks.push_back({std::string("category.") + CategoryNumeral(c),
                           cv,
                           std::string("category ") + CategoryNumeral(c) + " " + VerdictName(cv),
                           {}});
    }
    if (!any || !exercised)
      xi.checks.push_back({"categories",
                           Verdict::kInconclusive,
                           !any ? "no other category is evaluated"
                                : "no evaluated category is exercised by this run",
                           {}});
    ScenarioChecks(run, &xi.checks);
    for (Check& c : RequirementChecks(run, profile)) xi.checks.push_back(std::move(c));
    xi.notes.push_back("local customs are not assessed by this suite");
    xi.verdict = Combine(xi.checks);
    FillReasons(&xi);
  }

  if (profile.At(Category::kXI).evaluated) {
    out.overall = xi.verdict;
  } else {
    std::vector<Check> all;
    for (const CategoryVerdict& v : out.categories)
      if (v.verdict != Verdict::kNotEvaluated) all.push_back({"", v.verdict, "", {}});
    if (!all.empty())
      for (Check& c : RequirementChecks(run, profile)) all.push_back(std::move(c));
    out.overall = all.empty() ? Verdict::kNotEvaluated : Combine(all);
  }
  return out;
}

}  // namespace roadtest::reports
