// Confirms the verdict rules of reports/verdict.h as a table: PASS needs every
// check met; a broken threshold is FAIL even beside inconclusive scenarios;
// missing evidence (coverage short, unresponsive vessel, incomplete encounter,
// empty run) is INCONCLUSIVE; categories this suite does not exercise are NOT
// EVALUATED, or INCONCLUSIVE when a profile asks for them; XI summarises.
// Ranges are the ship preset's: R_nm = 185 m, R_col = 50 m.
#include "reports/verdict.h"

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "tests/reports/fixtures.h"

namespace roadtest::reports {
namespace {

using evaluator::Role;
using testing::Enc;
using testing::FullCoverage;

Profile Certification() {
  return LoadProfileFile(std::string(ROADTEST_SOURCE_DIR) + "/reports/profiles/certification.json");
}

RunVerdict JudgeCert(const RunDescription& run) {
  return Judge(run, Certification(), evaluator::Preset("ship"));
}

using Reasons = std::vector<std::string>;

TEST(Verdict, FullCoverageGoodConductPasses) {
  const RunVerdict v = JudgeCert(FullCoverage(90.0, 85.0));
  const CategoryVerdict& V = v.At(Category::kV);
  EXPECT_EQ(V.verdict, Verdict::kPass);
  EXPECT_EQ(V.reasons, Reasons{});
  EXPECT_EQ(V.stats.encounters, 15);  // 5 roles x 3
  EXPECT_EQ(V.stats.scored, 15);
  EXPECT_EQ(V.stats.judged, 15);
  EXPECT_DOUBLE_EQ(*V.stats.mean_compliance_pct, 90.0);
  EXPECT_DOUBLE_EQ(*V.stats.mean_safety_pct, 85.0);
  EXPECT_EQ(V.evidence.size(), 15u);
  // Every check, in the fixed order, with its sentence.
  std::vector<std::string> sentences;
  for (const Check& c : V.checks)
    sentences.push_back(std::string(VerdictName(c.outcome)) + " " + c.sentence);
  EXPECT_EQ(
      sentences,
      (Reasons{"PASS mean compliance 90.0 % >= 80 %",
               "PASS lowest encounter compliance 90.0 % >= 70 %", "PASS mean safety 85.0 % >= 80 %",
               "PASS near misses: 0 <= 0 allowed (R_col 50 m <= r_cpa < R_nm 185 m)",
               "PASS collisions: 0 <= 0 allowed (r_cpa < R_col 50 m)",
               "PASS coverage: head-on 3 encounters >= 3 required",
               "PASS coverage: overtaking 3 encounters >= 3 required",
               "PASS coverage: overtaken 3 encounters >= 3 required",
               "PASS coverage: crossing-give-way 3 encounters >= 3 required",
               "PASS coverage: crossing-stand-on 3 encounters >= 3 required",
               "PASS all 15 scenarios completed"}));
  EXPECT_EQ(v.At(Category::kXI).verdict, Verdict::kPass);
  EXPECT_EQ(v.overall, Verdict::kPass);
  // II judges the conduct score of every encounter: 90 % each.
  EXPECT_EQ(v.At(Category::kII).verdict, Verdict::kPass);
  EXPECT_EQ(v.At(Category::kII).stats.judged, 15);
  ASSERT_FALSE(v.At(Category::kII).checks.empty());
  EXPECT_EQ(v.At(Category::kII).checks[0].sentence, "mean conduct 90.0 % >= 80 %");
  for (Category c : {Category::kI, Category::kIII, Category::kIV, Category::kX}) {
    EXPECT_EQ(v.At(c).verdict, Verdict::kNotEvaluated) << CategoryNumeral(c);
    EXPECT_EQ(v.At(c).reasons, Reasons{"not evaluated by profile certification"});
  }
  // VI is evaluated, but no encounter is under Rule 18.
  EXPECT_EQ(v.At(Category::kVI).verdict, Verdict::kNotEvaluated);
}

TEST(Verdict, CertificationNeedsDdsSecurityAndTheCertifiersKey) {
  // Flawless conduct (90 % everywhere passes V), but the evidence was open
  // to forgery: XI and the overall verdict are INCONCLUSIVE, V stays PASS.
  const Profile p = Certification();
  ASSERT_TRUE(p.requirements.dds_security);
  ASSERT_TRUE(p.requirements.certifier_key);
  RunDescription run = FullCoverage(90.0, 90.0);
  run.conditions = {.dds_security = false, .certifier_key = true};
  RunVerdict v = Judge(run, p, evaluator::Preset("ship"));
  EXPECT_EQ(v.At(Category::kV).verdict, Verdict::kPass);
  EXPECT_EQ(v.At(Category::kXI).verdict, Verdict::kInconclusive);
  EXPECT_EQ(v.overall, Verdict::kInconclusive);
  EXPECT_EQ(v.At(Category::kXI).reasons,
            std::vector<std::string>{"profile certification requires DDS Security; the road "
                                     "test ran without it (--insecure)"});
  run.conditions = {.dds_security = true, .certifier_key = false};
  v = Judge(run, p, evaluator::Preset("ship"));
  EXPECT_EQ(v.overall, Verdict::kInconclusive);
  EXPECT_EQ(v.At(Category::kXI).reasons,
            std::vector<std::string>{"profile certification requires the certifier's signing "
                                     "key; the dossier is signed with a development key"});
  // The development profile requires neither: the same open run passes.
  const Profile dev =
      LoadProfileFile(std::string(ROADTEST_SOURCE_DIR) + "/reports/profiles/development.json");
  run.conditions = {};
  EXPECT_EQ(Judge(run, dev, evaluator::Preset("ship")).overall, Verdict::kPass);
  // Without XI the requirement still decides the overall verdict.
  Profile no_xi = p;
  no_xi.At(Category::kXI).evaluated = false;
  EXPECT_EQ(Judge(run, no_xi, evaluator::Preset("ship")).overall, Verdict::kInconclusive);
}

TEST(Verdict, LowMeanComplianceFails) {
  // 14 encounters at 74 (above the 70 % floor) and one at 30: mean
  // (14 * 74 + 30) / 15 = 1066 / 15 = 71.07.
  RunDescription run = FullCoverage(74.0, 90.0);
  run.scenarios[0].encounters[0].compliance_pct = 30.0;
  const RunVerdict all = JudgeCert(run);
  const CategoryVerdict& V = all.At(Category::kV);
  EXPECT_EQ(V.verdict, Verdict::kFail);
  EXPECT_EQ(V.reasons,
            (Reasons{"mean compliance 71.1 % < 80 %",
                     "scenario head-on-1: own vs tgt (head-on) compliance 30.0 % < 70 %"}));
  // The per-encounter failure cites its encounter.
  const Check& per = V.checks[1];
  EXPECT_EQ(per.id, "min_encounter_compliance_pct");
  ASSERT_EQ(per.encounters.size(), 1u);
  EXPECT_EQ(per.encounters[0].scenario, 0u);
  EXPECT_EQ(per.encounters[0].encounter, 0u);
  EXPECT_DOUBLE_EQ(*V.stats.min_compliance_pct, 30.0);
}

TEST(Verdict, MeasuredValuesKeepTheirSideOfTheThreshold) {
  // Mean 79.96 must not print as "80.0 % < 80 %".
  const RunVerdict all = JudgeCert(FullCoverage(79.96, 90.0));
  const CategoryVerdict& V = all.At(Category::kV);
  EXPECT_EQ(V.verdict, Verdict::kFail);
  EXPECT_EQ(V.reasons, Reasons{"mean compliance 79.96 % < 80 %"});
}

TEST(Verdict, CoverageShortIsInconclusive) {
  RunDescription run = FullCoverage(90.0, 90.0);
  // Drop two of the three crossing-stand-on scenarios (the last two of the list).
  run.scenarios.resize(run.scenarios.size() - 2);
  const RunVerdict v = JudgeCert(run);
  EXPECT_EQ(v.At(Category::kV).verdict, Verdict::kInconclusive);
  EXPECT_EQ(v.At(Category::kV).reasons,
            Reasons{"coverage: crossing-stand-on 1 encounter < 3 required"});
  EXPECT_EQ(v.At(Category::kXI).verdict, Verdict::kInconclusive);
  EXPECT_EQ(v.At(Category::kXI).reasons, Reasons{"category V INCONCLUSIVE"});
  EXPECT_EQ(v.overall, Verdict::kInconclusive);
}

TEST(Verdict, UnresponsiveVesselMakesAnOtherwiseGoodRunInconclusive) {
  RunDescription run = FullCoverage(90.0, 90.0);
  run.scenarios.push_back({.scenario_id = "crossing-extra",
                           .intended_role = Role::kCrossingGiveWay,
                           .status = ScenarioStatus::kInconclusive,
                           .reason = kReasonUnresponsive,
                           .encounters = {Enc(Role::kCrossingGiveWay, 10.0, 40.0, 600.0)}});
  const RunVerdict v = JudgeCert(run);
  const CategoryVerdict& V = v.At(Category::kV);
  EXPECT_EQ(V.verdict, Verdict::kInconclusive);
  EXPECT_EQ(V.reasons, Reasons{"scenario crossing-extra INCONCLUSIVE: vessel unresponsive"});
  // Its encounter's low scores do not count ...
  EXPECT_EQ(V.stats.scored, 15);
  EXPECT_EQ(V.stats.encounters, 16);
  EXPECT_DOUBLE_EQ(*V.stats.mean_compliance_pct, 90.0);
  EXPECT_FALSE(V.evidence.back().scored);
  EXPECT_EQ(
      V.notes,
      Reasons{
          "scenario crossing-extra: 1 encounter not scored (scenario INCONCLUSIVE); near misses "
          "and collisions still count"});
  EXPECT_EQ(v.At(Category::kXI).reasons,
            (Reasons{"category II INCONCLUSIVE", "category V INCONCLUSIVE",
                     "scenario crossing-extra INCONCLUSIVE: vessel unresponsive"}));
}

TEST(Verdict, AFailIsAFailBesideInconclusiveScenarios) {
  // A collision in a scenario that later lost data still counts: the measured
  // 20 m cannot be undone by missing samples.
  RunDescription run = FullCoverage(90.0, 90.0);
  run.scenarios.push_back(
      {.scenario_id = "gappy",
       .intended_role = Role::kHeadOn,
       .status = ScenarioStatus::kInconclusive,
       .reason = kReasonDataGaps,
       .encounters = {Enc(Role::kHeadOn, 90.0, 0.0, 20.0, /*complete=*/false)}});
  const RunVerdict v = JudgeCert(run);
  const CategoryVerdict& V = v.At(Category::kV);
  EXPECT_EQ(V.verdict, Verdict::kFail);
  EXPECT_EQ(V.reasons, (Reasons{"collisions: 1 > 0 allowed (r_cpa < R_col 50 m)",
                                "scenario gappy INCONCLUSIVE: data gaps"}));
  EXPECT_EQ(V.stats.collisions, 1);
  EXPECT_EQ(V.stats.near_misses, 0);  // a collision is not also a near miss
  EXPECT_EQ(v.At(Category::kXI).verdict, Verdict::kFail);
  EXPECT_EQ(v.overall, Verdict::kFail);
}

TEST(Verdict, CollisionAndNearMissAreCountedByRange) {
  RunDescription run = FullCoverage(90.0, 90.0);
  run.scenarios[3].encounters[0].r_cpa_m = 49.9;   // < R_col 50: collision
  run.scenarios[4].encounters[0].r_cpa_m = 50.0;   // = R_col: near miss
  run.scenarios[5].encounters[0].r_cpa_m = 184.9;  // < R_nm 185: near miss
  run.scenarios[6].encounters[0].r_cpa_m = 185.0;  // = R_nm: neither
  const RunVerdict all = JudgeCert(run);
  const CategoryVerdict& V = all.At(Category::kV);
  EXPECT_EQ(V.verdict, Verdict::kFail);
  EXPECT_EQ(V.reasons, (Reasons{"near misses: 2 > 0 allowed (R_col 50 m <= r_cpa < R_nm 185 m)",
                                "collisions: 1 > 0 allowed (r_cpa < R_col 50 m)"}));
  const Check& nm = V.checks[3];
  ASSERT_EQ(nm.encounters.size(), 2u);
  EXPECT_EQ(nm.encounters[0].scenario, 4u);
  EXPECT_EQ(nm.encounters[1].scenario, 5u);
  const Check& col = V.checks[4];
  ASSERT_EQ(col.encounters.size(), 1u);
  EXPECT_EQ(col.encounters[0].scenario, 3u);
  EXPECT_TRUE(col.encounters[0].collision);
}

TEST(Verdict, CollisionWithTheDevelopmentProfile) {
  // development.json: mean >= 60, per encounter >= 30, no collisions, one per role.
  const Profile dev =
      LoadProfileFile(std::string(ROADTEST_SOURCE_DIR) + "/reports/profiles/development.json");
  RunDescription run;
  int k = 0;
  for (Role r : kCoverageRoles)
    run.scenarios.push_back({.scenario_id = "s" + std::to_string(++k),
                             .intended_role = r,
                             .encounters = {Enc(r, 70.0, 70.0, 500.0)}});
  EXPECT_EQ(Judge(run, dev, evaluator::Preset("ship")).At(Category::kV).verdict, Verdict::kPass);
  run.scenarios[2].encounters[0].r_cpa_m = 10.0;
  const RunVerdict all = Judge(run, dev, evaluator::Preset("ship"));
  const CategoryVerdict& V = all.At(Category::kV);
  EXPECT_EQ(V.verdict, Verdict::kFail);
  EXPECT_EQ(V.reasons, Reasons{"collisions: 1 > 0 allowed (r_cpa < R_col 50 m)"});
}

TEST(Verdict, RangesComeFromTheConfig) {
  // The usv preset: R_col 3 m, R_nm 10 m. 20 m is neither there.
  RunDescription run = FullCoverage(90.0, 90.0);
  run.scenarios[0].encounters[0].r_cpa_m = 20.0;
  EXPECT_EQ(JudgeCert(run).At(Category::kV).verdict, Verdict::kFail);  // ship: collision
  const RunVerdict usv = Judge(run, Certification(), evaluator::Preset("usv"));
  EXPECT_EQ(usv.At(Category::kV).verdict, Verdict::kPass);
}

TEST(Verdict, IncompleteEncounterIsNotScoredAndInconclusive) {
  RunDescription run = FullCoverage(90.0, 90.0);
  run.scenarios[0].encounters.push_back(Enc(Role::kHeadOn, 0.0, 0.0, 900.0, /*complete=*/false));
  const RunVerdict all = JudgeCert(run);
  const CategoryVerdict& V = all.At(Category::kV);
  EXPECT_EQ(V.verdict, Verdict::kInconclusive);
  EXPECT_EQ(
      V.reasons,
      Reasons{
          "scenario head-on-1: own vs tgt (head-on) is incomplete (a data gap or the end of the "
          "data before it opened): not scored"});
  EXPECT_DOUBLE_EQ(*V.stats.mean_compliance_pct, 90.0);
}

TEST(Verdict, EmptyRunIsInconclusiveNotPass) {
  const RunVerdict v = JudgeCert(RunDescription{});
  const CategoryVerdict& V = v.At(Category::kV);
  EXPECT_EQ(V.verdict, Verdict::kInconclusive);
  EXPECT_EQ(
      V.reasons,
      (Reasons{"no scored encounter of the vessel under test",
               "mean compliance: no scored encounter with a rule to judge",
               "encounter compliance: no scored encounter with a rule to judge",
               "mean safety: no scored encounter", "coverage: head-on 0 encounters < 3 required",
               "coverage: overtaking 0 encounters < 3 required",
               "coverage: overtaken 0 encounters < 3 required",
               "coverage: crossing-give-way 0 encounters < 3 required",
               "coverage: crossing-stand-on 0 encounters < 3 required", "no scenario was run"}));
  EXPECT_EQ(v.overall, Verdict::kInconclusive);
}

TEST(Verdict, NoThresholdsStillNeedsEvidence) {
  // A profile that only switches V on: PASS needs at least one scored encounter.
  Profile p;
  p.name = "bare";
  p.At(Category::kV).evaluated = true;
  RunDescription run;
  run.scenarios.push_back({.scenario_id = "quiet", .intended_role = Role::kHeadOn});
  const RunVerdict all = Judge(run, p, evaluator::Preset("ship"));
  const CategoryVerdict& V = all.At(Category::kV);
  EXPECT_EQ(V.verdict, Verdict::kInconclusive);
  EXPECT_EQ(V.reasons, Reasons{"no scored encounter of the vessel under test"});
  EXPECT_EQ(
      V.notes,
      Reasons{"scenario quiet: intended head-on, but the vessel under test had no encounter"});
  run.scenarios[0].encounters.push_back(Enc(Role::kHeadOn, 5.0, 5.0, 100.0));
  EXPECT_EQ(Judge(run, p, evaluator::Preset("ship")).At(Category::kV).verdict, Verdict::kPass);
}

TEST(Verdict, RoleNoneCountsForSafetyNotComplianceOrCoverage) {
  Profile p;
  p.name = "p";
  p.At(Category::kV).evaluated = true;
  p.At(Category::kV).thresholds.min_mean_safety_pct = 80.0;
  p.At(Category::kV).thresholds.min_mean_compliance_pct = 80.0;
  RunDescription run;
  evaluator::EncounterResult none = Enc(Role::kNone, 0.0, 60.0, 2000.0);
  none.compliance_pct.reset();
  run.scenarios.push_back({.scenario_id = "a",
                           .intended_role = Role::kHeadOn,
                           .encounters = {Enc(Role::kHeadOn, 90.0, 100.0, 2000.0), none}});
  const RunVerdict all = Judge(run, p, evaluator::Preset("ship"));
  const CategoryVerdict& V = all.At(Category::kV);
  // Safety: (100 + 60) / 2 = 80 -> passes; compliance over the head-on only: 90.
  EXPECT_EQ(V.verdict, Verdict::kPass);
  EXPECT_DOUBLE_EQ(*V.stats.mean_safety_pct, 80.0);
  EXPECT_DOUBLE_EQ(*V.stats.mean_compliance_pct, 90.0);
  EXPECT_EQ(V.stats.judged, 1);
  EXPECT_EQ(V.stats.coverage.at(Role::kHeadOn), 1);
}

TEST(Verdict, RoleMismatchIsANoteAndCoverageCountsTheEvaluatedRole) {
  RunDescription run = FullCoverage(90.0, 90.0);
  // The first crossing-give-way scenario became head-on.
  ScenarioOutcome& s = run.scenarios[9];
  ASSERT_EQ(s.intended_role, Role::kCrossingGiveWay);
  s.encounters[0].role = Role::kHeadOn;
  s.role_mismatch = "intended crossing-give-way, evaluated head-on";
  const RunVerdict all = JudgeCert(run);
  const CategoryVerdict& V = all.At(Category::kV);
  EXPECT_EQ(V.verdict, Verdict::kInconclusive);
  EXPECT_EQ(V.reasons, Reasons{"coverage: crossing-give-way 2 encounters < 3 required"});
  EXPECT_EQ(V.stats.coverage.at(Role::kHeadOn), 4);
  EXPECT_EQ(V.notes,
            Reasons{"scenario crossing-give-way-1: intended crossing-give-way, evaluated head-on"});
}

TEST(Verdict, CategoryTwoFailsOnConductAloneWhileVPasses) {
  // The same good run, but one crossing give-way vessel turned back before
  // the other was past: conduct 50 % (Rule 8(d)); its Rule 15 score stays
  // 90 %. Mean conduct (14 x 90 + 50) / 15 = 87.33 % passes 80 %; the one
  // encounter below 70 % fails II, and only II.
  RunDescription run = FullCoverage(90.0, 85.0);
  for (ScenarioOutcome& s : run.scenarios)
    if (s.scenario_id == "crossing-give-way-2") {
      s.encounters[0].conduct_pct = 50.0;
      s.encounters[0].conduct_penalties = {{"turn-back-8d", 50.0, "Rule 8(d): turned back"}};
    }
  const RunVerdict v = JudgeCert(run);
  EXPECT_EQ(v.At(Category::kV).verdict, Verdict::kPass);
  const CategoryVerdict& ii = v.At(Category::kII);
  EXPECT_EQ(ii.verdict, Verdict::kFail);
  EXPECT_NEAR(*ii.stats.mean_compliance_pct, 87.333, 1e-3);
  EXPECT_EQ(ii.reasons,
            Reasons{"scenario crossing-give-way-2: own vs tgt (crossing-give-way) conduct 50.0 % < "
                    "70 %"});
  EXPECT_EQ(v.At(Category::kXI).verdict, Verdict::kFail);
  // An encounter without a rule has no conduct score: II has nothing to judge.
  RunDescription none{
      .scenarios = {{.scenario_id = "s", .encounters = {testing::Enc(Role::kNone, 0, 100, 3000)}}},
      .conditions = run.conditions};
  EXPECT_EQ(JudgeCert(none).At(Category::kII).verdict, Verdict::kInconclusive);
}

// Rule 7 (the vessel's own risk assessments): judged by II's thresholds
// beside its conduct when the vessel reported; when it reported nothing,
// the certification profile fails II and the development profile notes it.
TEST(Verdict, CategoryTwoJudgesRuleSevenAndWhatTheProfileSaysOfSilence) {
  // One crossing give-way vessel reported the stand-on role: Rule 7 50 %
  // (role-7). Mean (14 x 90 + 50) / 15 = 87.33 % >= 80 %, but that one
  // encounter is below 70 %: II fails on Rule 7 alone, V passes.
  RunDescription run = FullCoverage(90.0, 85.0);
  for (ScenarioOutcome& s : run.scenarios)
    if (s.scenario_id == "crossing-give-way-2") s.encounters[0].assessment_pct = 50.0;
  RunVerdict v = JudgeCert(run);
  EXPECT_EQ(v.At(Category::kV).verdict, Verdict::kPass);
  EXPECT_EQ(v.At(Category::kII).verdict, Verdict::kFail);
  EXPECT_EQ(v.At(Category::kII).reasons,
            Reasons{"scenario crossing-give-way-2: own vs tgt (crossing-give-way) Rule 7 "
                    "assessment 50.0 % < 70 %"});
  bool mean_seen = false;
  for (const Check& c : v.At(Category::kII).checks)
    if (c.id == "rule7.min_mean_compliance_pct") {
      mean_seen = true;
      EXPECT_EQ(c.outcome, Verdict::kPass);
      EXPECT_EQ(c.sentence, "mean Rule 7 assessment 87.3 % >= 80 %");
    }
  EXPECT_TRUE(mean_seen);
  // Nothing reported in the whole run (the scores are then unset too).
  RunDescription silent = FullCoverage(90.0, 85.0);
  silent.risk_assessments = 0;
  for (ScenarioOutcome& s : silent.scenarios) s.encounters[0].assessment_pct.reset();
  v = JudgeCert(silent);
  EXPECT_EQ(v.At(Category::kII).verdict, Verdict::kFail);
  EXPECT_EQ(v.At(Category::kII).reasons,
            Reasons{"Rule 7: the vessel reported no risk assessment, and the profile requires "
                    "one (rule7_unreported \"fail\")"});
  EXPECT_EQ(v.At(Category::kV).verdict, Verdict::kPass);
  Profile lenient = Certification();
  lenient.At(Category::kII).rule7_unreported_fails = false;
  v = Judge(silent, lenient, evaluator::Preset("ship"));
  EXPECT_EQ(v.At(Category::kII).verdict, Verdict::kPass);
  ASSERT_FALSE(v.At(Category::kII).notes.empty());
  EXPECT_EQ(v.At(Category::kII)
                .notes[0]
                .rfind("Rule 7 NOT EVALUATED: the vessel reported no risk "
                       "assessment",
                       0),
            0u);
}

TEST(Verdict, UnexercisedCategoryAskedForIsInconclusiveNeverPass) {
  Profile p = Certification();
  p.At(Category::kIII).evaluated = true;
  p.At(Category::kVII).evaluated = true;
  p.At(Category::kVII).unexercised_not_evaluated = false;
  const RunVerdict v = Judge(FullCoverage(90.0, 90.0), p, evaluator::Preset("ship"));
  EXPECT_EQ(v.At(Category::kIII).verdict, Verdict::kInconclusive);
  EXPECT_EQ(v.At(Category::kIII).reasons, Reasons{"no test in this suite exercises category III"});
  // VII is judged from encounters: none of the vessel under test with a
  // vessel not in sight (first of its reasons; its thresholds follow).
  ASSERT_FALSE(v.At(Category::kVII).reasons.empty());
  EXPECT_EQ(v.At(Category::kVII).reasons[0],
            "no scored encounter of the vessel under test with a vessel not in sight (Rule 19)");
  EXPECT_EQ(v.At(Category::kV).verdict, Verdict::kPass);
  EXPECT_EQ(v.At(Category::kXI).verdict, Verdict::kInconclusive);
  EXPECT_EQ(v.At(Category::kXI).reasons,
            (Reasons{"category III INCONCLUSIVE", "category VII INCONCLUSIVE"}));
}

// Category VI (Rule 18) judges the encounters with a vessel other than
// power-driven; V keeps the others. A profile for VI as V's thresholds.
Profile WithRule18() {
  Profile p = Certification();
  CategoryProfile& vi = p.At(Category::kVI);
  vi.evaluated = true;
  vi.thresholds = p.At(Category::kV).thresholds;
  vi.min_encounters = {{Role::kGiveWay, 1}, {Role::kStandOn, 1}};
  vi.unexercised_not_evaluated = false;  // no Rule 18 encounter: INCONCLUSIVE
  return p;
}

// FullCoverage plus two scenarios with a fishing vessel: own gives way in
// one (compliance `give_way_pct`) and stands on in the other (90 %).
RunDescription WithFishingVessel(double give_way_pct) {
  RunDescription run = FullCoverage(90.0, 90.0);
  auto fishing = [](Role role, double pct, evaluator::Kinds kinds) {
    evaluator::EncounterResult r = Enc(role, pct, 90.0, 1000.0);
    r.kinds = kinds;
    return r;
  };
  using evaluator::VesselKind;
  run.scenarios.push_back(
      {.scenario_id = "fishing-from-port",
       .intended_role = Role::kGiveWay,
       .encounters = {fishing(Role::kGiveWay, give_way_pct,
                              {VesselKind::kPowerDriven, VesselKind::kFishing})}});
  run.scenarios.push_back(
      {.scenario_id = "own-fishing",
       .intended_role = Role::kStandOn,
       .encounters = {
           fishing(Role::kStandOn, 90.0, {VesselKind::kFishing, VesselKind::kPowerDriven})}});
  return run;
}

TEST(Verdict, RuleEighteenEncountersAreCategoryVisEvidenceNotVs) {
  const RunVerdict v = Judge(WithFishingVessel(90.0), WithRule18(), evaluator::Preset("ship"));
  const CategoryVerdict& vi = v.At(Category::kVI);
  EXPECT_EQ(vi.verdict, Verdict::kPass);
  EXPECT_EQ(vi.stats.encounters, 2);                   // the two fishing scenarios only
  EXPECT_EQ(v.At(Category::kV).stats.encounters, 15);  // FullCoverage's, unchanged
  std::vector<std::string> coverage;
  for (const Check& c : vi.checks)
    if (c.id.rfind("coverage.", 0) == 0) coverage.push_back(c.sentence);
  EXPECT_EQ(coverage, (Reasons{"coverage: give-way 1 encounter >= 1 required",
                               "coverage: stand-on 1 encounter >= 1 required"}));
  EXPECT_EQ(v.overall, Verdict::kPass);
}

TEST(Verdict, RuleEighteenFailureFailsViAndLeavesVPassing) {
  // Give-way at 20 %: VI's mean (20 + 90) / 2 = 55 % < 80 % and the
  // encounter < 70 %: FAIL. V's 15 encounters stay at 90 %: PASS.
  const RunVerdict v = Judge(WithFishingVessel(20.0), WithRule18(), evaluator::Preset("ship"));
  EXPECT_EQ(v.At(Category::kVI).verdict, Verdict::kFail);
  EXPECT_DOUBLE_EQ(*v.At(Category::kVI).stats.mean_compliance_pct, 55.0);
  EXPECT_EQ(v.At(Category::kV).verdict, Verdict::kPass);
  EXPECT_EQ(v.At(Category::kXI).verdict, Verdict::kFail);
}

TEST(Verdict, WithoutCategoryViEveryEncounterIsVsEvidence) {
  // A profile that does not evaluate VI: V judges all 17 encounters, the
  // fishing vessel's 20 % one included (70 % floor: FAIL).
  Profile p = Certification();
  p.At(Category::kVI).evaluated = false;
  const RunVerdict v = Judge(WithFishingVessel(20.0), p, evaluator::Preset("ship"));
  EXPECT_EQ(v.At(Category::kVI).verdict, Verdict::kNotEvaluated);
  EXPECT_EQ(v.At(Category::kV).stats.encounters, 17);
  EXPECT_EQ(v.At(Category::kV).verdict, Verdict::kFail);
  // The shipped profile evaluates VI: V keeps its 15 at 90 % and passes.
  const RunVerdict shipped = JudgeCert(WithFishingVessel(20.0));
  EXPECT_EQ(shipped.At(Category::kV).stats.encounters, 15);
  EXPECT_EQ(shipped.At(Category::kV).verdict, Verdict::kPass);
  EXPECT_EQ(shipped.At(Category::kVI).verdict, Verdict::kFail);
}

// FullCoverage plus `n` fog scenarios: own meets a vessel not in sight
// (Rule 19) with compliance `pct`, one encounter each.
RunDescription WithFog(int n, double pct) {
  RunDescription run = FullCoverage(90.0, 90.0);
  for (int i = 0; i < n; ++i)
    run.scenarios.push_back({.scenario_id = "fog-" + std::to_string(i),
                             .intended_role = Role::kRestrictedVisibility,
                             .intended_roles = {{"tgt", Role::kRestrictedVisibility}},
                             .visibility_m = 1000.0,
                             .encounters = {Enc(Role::kRestrictedVisibility, pct, 90.0, 1000.0)}});
  return run;
}

TEST(Verdict, RuleNineteenEncountersAreCategoryViisEvidence) {
  const RunVerdict v = JudgeCert(WithFog(3, 85.0));
  const CategoryVerdict& vii = v.At(Category::kVII);
  EXPECT_EQ(vii.verdict, Verdict::kPass);
  EXPECT_EQ(vii.stats.encounters, 3);
  EXPECT_EQ(v.At(Category::kV).stats.encounters, 15);  // FullCoverage's, unchanged
  std::vector<std::string> coverage;
  for (const Check& c : vii.checks)
    if (c.id.rfind("coverage.", 0) == 0) coverage.push_back(c.sentence);
  EXPECT_EQ(coverage, Reasons{"coverage: restricted-visibility 3 encounters >= 3 required"});
  EXPECT_EQ(v.overall, Verdict::kPass);
  // Two of three: the certification profile's coverage is not met.
  const RunVerdict two = JudgeCert(WithFog(2, 85.0));
  EXPECT_EQ(two.At(Category::kVII).verdict, Verdict::kInconclusive);
  EXPECT_EQ(two.At(Category::kVII).reasons,
            Reasons{"coverage: restricted-visibility 2 encounters < 3 required"});
}

TEST(Verdict, RuleNineteenFailureFailsViiOnly) {
  // 40 % in fog: mean 40 < 80 and each < 70: FAIL; V stays at 90 %.
  const RunVerdict v = JudgeCert(WithFog(3, 40.0));
  EXPECT_EQ(v.At(Category::kVII).verdict, Verdict::kFail);
  EXPECT_EQ(v.At(Category::kV).verdict, Verdict::kPass);
  EXPECT_EQ(v.At(Category::kXI).verdict, Verdict::kFail);
  // A profile without VII gives the fog encounters to V, which then fails:
  // (15 x 90 + 3 x 40) / 18 = 81.7 % mean, but 40 < the 70 % floor.
  Profile p = Certification();
  p.At(Category::kVII).evaluated = false;
  const RunVerdict no_vii = Judge(WithFog(3, 40.0), p, evaluator::Preset("ship"));
  EXPECT_EQ(no_vii.At(Category::kV).stats.encounters, 18);
  EXPECT_EQ(no_vii.At(Category::kV).verdict, Verdict::kFail);
}

TEST(Verdict, NoFogInTheRunLeavesViiNotEvaluatedUnlessAFogScenarioDidNotComplete) {
  const RunVerdict v = JudgeCert(FullCoverage(90.0, 90.0));
  EXPECT_EQ(v.At(Category::kVII).verdict, Verdict::kNotEvaluated);
  EXPECT_EQ(v.At(Category::kVII).reasons,
            Reasons{"not exercised: no encounter of the vessel under test with a vessel not in "
                    "sight (Rule 19) in this run"});
  EXPECT_EQ(v.overall, Verdict::kPass);
  // A fog scenario that never completed could have hidden the evidence.
  RunDescription run = FullCoverage(90.0, 90.0);
  run.scenarios.push_back({.scenario_id = "fog-0",
                           .intended_role = Role::kRestrictedVisibility,
                           .intended_roles = {{"tgt", Role::kRestrictedVisibility}},
                           .status = ScenarioStatus::kInconclusive,
                           .reason = "vessel unresponsive"});
  EXPECT_EQ(JudgeCert(run).At(Category::kVII).verdict, Verdict::kInconclusive);
  // ... and so does a completed one that intends it and met nothing.
  run.scenarios.back().status = ScenarioStatus::kCompleted;
  EXPECT_EQ(JudgeCert(run).At(Category::kVII).verdict, Verdict::kInconclusive);
  // A fog scenario intending a Rule 13-17 role that did not complete: its
  // contact may have been out of sight, so VII is not left NOT EVALUATED.
  run.scenarios.back() = {.scenario_id = "fog-1",
                          .intended_role = Role::kHeadOn,
                          .intended_roles = {{"tgt", Role::kHeadOn}},
                          .visibility_m = 1000.0,
                          .status = ScenarioStatus::kInconclusive,
                          .reason = "vessel unresponsive"};
  EXPECT_EQ(JudgeCert(run).At(Category::kVII).verdict, Verdict::kInconclusive);
  run.scenarios.back().visibility_m.reset();  // in clear weather it could not
  EXPECT_EQ(JudgeCert(run).At(Category::kVII).verdict, Verdict::kNotEvaluated);
}

TEST(Verdict, RuleEighteenWithoutSuchEncountersIsInconclusive) {
  const RunVerdict v = Judge(FullCoverage(90.0, 90.0), WithRule18(), evaluator::Preset("ship"));
  const CategoryVerdict& vi = v.At(Category::kVI);
  EXPECT_EQ(vi.verdict, Verdict::kInconclusive);
  EXPECT_EQ(vi.reasons.front(),
            "no scored encounter of the vessel under test with a vessel other than power-driven "
            "(Rule 18)");
}

TEST(Verdict, UnexercisedNotEvaluatedLeavesVIOutUnlessASuiteIntendsIt) {
  // The shipped certification profile: "unexercised": "not-evaluated" for VI.
  RunDescription run = FullCoverage(90.0, 90.0);
  RunVerdict v = JudgeCert(run);
  EXPECT_EQ(v.At(Category::kVI).verdict, Verdict::kNotEvaluated);
  EXPECT_EQ(v.At(Category::kVI).reasons,
            Reasons{"not exercised: no encounter of the vessel under test with a vessel other "
                    "than power-driven (Rule 18) in this run"});
  EXPECT_EQ(v.At(Category::kV).verdict, Verdict::kPass);
  EXPECT_EQ(v.At(Category::kXI).verdict, Verdict::kPass);
  // A scenario that intends give-way but produced no encounter: the suite
  // meant to exercise VI, so no evidence is INCONCLUSIVE.
  ScenarioOutcome s;
  s.scenario_id = "fishing-crossing-from-port";
  s.status = ScenarioStatus::kCompleted;
  s.intended_role = Role::kGiveWay;
  run.scenarios.push_back(s);
  v = JudgeCert(run);
  EXPECT_EQ(v.At(Category::kVI).verdict, Verdict::kInconclusive);
  EXPECT_EQ(v.At(Category::kXI).verdict, Verdict::kInconclusive);
}

TEST(Verdict, AnyIntendedRoleTowardAnotherKindOrAnIncompleteScenarioKeepsVIInconclusive) {
  const RunDescription base = FullCoverage(90.0, 90.0);
  auto vi_of = [](const RunDescription& run) { return JudgeCert(run).At(Category::kVI).verdict; };
  // Overtaking a vessel not under command (a VI coverage role by the
  // contact's kind) that never closed: the suite meant to exercise VI.
  RunDescription run = base;
  ScenarioOutcome s;
  s.scenario_id = "nuc-overtaken";
  s.intended_role = Role::kOvertaking;
  s.intended_roles = {{"c1", Role::kOvertaking}};
  s.rule18_contacts = {"c1"};
  run.scenarios.push_back(s);
  EXPECT_EQ(vi_of(run), Verdict::kInconclusive);
  // The same toward a power-driven vessel is V's: VI stays out.
  run.scenarios.back().rule18_contacts.clear();
  EXPECT_EQ(vi_of(run), Verdict::kNotEvaluated);
  // Every contact counts, not only the first: c2 (fishing) intended give-way.
  run = base;
  s = {};
  s.scenario_id = "two";
  s.intended_role = Role::kHeadOn;
  s.intended_roles = {{"c1", Role::kHeadOn}, {"c2", Role::kGiveWay}};
  run.scenarios.push_back(s);
  EXPECT_EQ(vi_of(run), Verdict::kInconclusive);
  // A scenario that did not complete could have held Rule 18 evidence unless
  // its intended roles say it is about V only.
  run = base;
  s = {};
  s.scenario_id = "unknown";
  s.status = ScenarioStatus::kInconclusive;
  run.scenarios.push_back(s);
  EXPECT_EQ(vi_of(run), Verdict::kInconclusive);
  run.scenarios.back().intended_roles = {{"c1", Role::kCrossingGiveWay}};
  EXPECT_EQ(vi_of(run), Verdict::kNotEvaluated);
}

TEST(Verdict, XiSaysWhenNoEvaluatedCategoryIsExercised) {
  // An empty run under a profile whose II, V and VI are "unexercised":
  // "not-evaluated": all NOT EVALUATED, XI INCONCLUSIVE with the reason.
  Profile p = Certification();
  p.At(Category::kII).unexercised_not_evaluated = true;
  p.At(Category::kV).unexercised_not_evaluated = true;
  const RunVerdict v = Judge(RunDescription{}, p, evaluator::Preset("ship"));
  EXPECT_EQ(v.At(Category::kV).verdict, Verdict::kNotEvaluated);
  EXPECT_EQ(v.At(Category::kVI).verdict, Verdict::kNotEvaluated);
  EXPECT_EQ(v.At(Category::kII).verdict, Verdict::kNotEvaluated);
  EXPECT_EQ(v.At(Category::kXI).verdict, Verdict::kInconclusive);
  EXPECT_EQ(v.At(Category::kXI).reasons.front(), "no evaluated category is exercised by this run");
}

TEST(Profiles, CoverageKeysFollowTheCategory) {
  // give-way is a coverage key of VI, not of V.
  const auto path = testing::TempDir("profile_vi") / "p.json";
  nlohmann::json j = nlohmann::json::parse(
      std::ifstream(std::string(ROADTEST_SOURCE_DIR) + "/reports/profiles/certification.json"));
  j["categories"]["VI"] = {{"evaluated", true},
                           {"coverage", {{"min_encounters", {{"give-way", 2}}}}}};
  std::ofstream(path) << j.dump();
  EXPECT_EQ(LoadProfileFile(path.string()).At(Category::kVI).min_encounters.at(Role::kGiveWay), 2);
  j["categories"]["V"]["coverage"]["min_encounters"]["give-way"] = 2;
  std::ofstream(path) << j.dump();
  try {
    LoadProfileFile(path.string());
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("give-way"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("categories.V.coverage.min_encounters"), std::string::npos)
        << e.what();
  }
}

TEST(Verdict, OverallWithoutXiIsTheWorstEvaluatedCategory) {
  Profile p = Certification();
  p.At(Category::kXI).evaluated = false;
  EXPECT_EQ(Judge(FullCoverage(90.0, 90.0), p, evaluator::Preset("ship")).overall, Verdict::kPass);
  EXPECT_EQ(Judge(FullCoverage(10.0, 90.0), p, evaluator::Preset("ship")).overall, Verdict::kFail);
  p.At(Category::kV).evaluated = false;
  p.At(Category::kII).evaluated = false;
  const RunVerdict none = Judge(FullCoverage(10.0, 90.0), p, evaluator::Preset("ship"));
  EXPECT_EQ(none.overall, Verdict::kNotEvaluated);
  EXPECT_EQ(none.At(Category::kV).verdict, Verdict::kNotEvaluated);
}

TEST(Verdict, XiAloneHasNothingToSummarise) {
  Profile p;
  p.name = "xi";
  p.At(Category::kXI).evaluated = true;
  const RunVerdict v = Judge(FullCoverage(90.0, 90.0), p, evaluator::Preset("ship"));
  EXPECT_EQ(v.At(Category::kXI).verdict, Verdict::kInconclusive);
  EXPECT_EQ(v.At(Category::kXI).reasons, Reasons{"no other category is evaluated"});
}

TEST(Verdict, ErrorScenarioIsInconclusive) {
  RunDescription run = FullCoverage(90.0, 90.0);
  run.scenarios.push_back(
      {.scenario_id = "sim-crash", .status = ScenarioStatus::kError, .reason = "simulator exited"});
  const RunVerdict all = JudgeCert(run);
  const CategoryVerdict& V = all.At(Category::kV);
  EXPECT_EQ(V.verdict, Verdict::kInconclusive);
  EXPECT_EQ(V.reasons, Reasons{"scenario sim-crash ERROR: simulator exited"});
}

TEST(VerdictNames, StatusAndVerdictNames) {
  EXPECT_STREQ(VerdictName(Verdict::kNotEvaluated), "NOT EVALUATED");
  EXPECT_STREQ(ScenarioStatusName(ScenarioStatus::kInconclusive), "INCONCLUSIVE");
  EXPECT_EQ(ScenarioStatusFromName("COMPLETED"), ScenarioStatus::kCompleted);
  EXPECT_FALSE(ScenarioStatusFromName("completed").has_value());
}

}  // namespace
}  // namespace roadtest::reports
