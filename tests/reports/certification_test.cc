// Confirms that the shipped certification profile can fail (issue 13 item 6,
// docs/certification.md "Profiles"):
//   * one full penalty of any kind the rule evaluators charge
//     (evaluator/rules.cc) brings an encounter below the certification
//     per-encounter floor, so category V is FAIL and junit.xml gives that
//     encounter's scenario a <failure> element. Each case scores hand-made
//     facts with the real evaluator (ScoreRule, ship preset) so the penalty
//     and its size are the certifier's own, isolated: everything else about
//     the encounter is clean (safety 100 %, one 40 deg starboard turn at
//     detection, port-to-port pose, constant speed);
//   * certification is at least as strict as development on every threshold,
//     coverage count and run requirement, key by key from the shipped files.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/number_format.h"
#include "evaluator/rules.h"
#include "reports/dossier.h"
#include "reports/profile.h"
#include "reports/verdict.h"
#include "tests/reports/fixtures.h"

namespace roadtest::reports {
namespace {

using evaluator::EncounterFacts;
using evaluator::Role;
using nlohmann::json;

std::string ProfilePath(const char* name) {
  return std::string(ROADTEST_SOURCE_DIR) + "/reports/profiles/" + name;
}

// A clean encounter for `role` (ship preset): detected at 5556 m, CPA 2000 m
// (safety 100 %), port-to-port pose at CPA (alpha -90, beta 270: head-on
// pose factor ((sin -90 - 1)/2)^2 = 1 for both), constant 6 m/s. Give-way
// roles turn 40 deg to starboard at detection (> 30 apparent: no
// non-apparent penalty; at R_detect: delay fraction 0); stand-on roles hold
// course and speed.
EncounterFacts Clean(Role role) {
  EncounterFacts f;
  f.role = role;
  f.r_detect_m = 5556.0;
  f.r_cpa_m = 2000.0;
  f.t_cpa_s = 600.0;
  f.pose0 = {.alpha_deg = 0.0, .beta_deg = 0.0};
  f.pose_cpa = {.alpha_deg = -90.0, .beta_deg = 270.0};
  f.safety.score_pct = 100.0;
  f.own.v0_mps = f.own.v_min_mps = f.own.v_max_mps = 6.0;
  if (role != Role::kCrossingStandOn && role != Role::kOvertaken) {
    f.own.t_maneuver_s = 0.0;
    f.own.r_maneuver_m = 5556.0;
    f.own.maneuver_is_turn = true;
    f.own.max_deviation_deg = 40.0;
    f.own.t_max_deviation_s = 30.0;
    f.own.turns = {{.t_start_s = 0.0, .t_end_s = 30.0, .change_deg = 40.0, .range_start_m = 5556}};
    f.own.largest_turn_deg = f.own.largest_turn_signed_deg = 40.0;
  }
  return f;
}

// Give-way `f` turned `deg` (signed, + starboard) instead of 40.
void Turned(EncounterFacts* f, double deg) {
  f->own.max_deviation_deg = deg;
  f->own.turns.front().change_deg = deg;
  f->own.largest_turn_deg = std::abs(deg);
  f->own.largest_turn_signed_deg = deg;
}

// A stand-on maneuver at `range_m` from the contact.
void StandOnManeuver(EncounterFacts* f, double range_m) {
  f->own.t_maneuver_s = 200.0;
  f->own.r_maneuver_m = range_m;
  f->evasive_range_m = range_m;
  f->predicted_cpa_at_maneuver_m = 1000.0;  // no risk left to escape from: not in extremis
}

struct PenaltyCase {
  const char* name;        // test name suffix
  const char* penalty_id;  // as charged in evaluator/rules.cc
  double penalty_value;    // the recorded value: percent (factor) or points (deduction)
  double compliance_pct;   // by hand, in the case's comment
  EncounterFacts facts;
};

std::vector<PenaltyCase> Cases() {
  std::vector<PenaltyCase> cs;
  {
    // No maneuver at all: delay fraction 1 -> 50 %; judged turn 0: p_turn =
    // 50 % x (30 - 0)/(30 - 0) = 50 % >= thresh 30 %, and no slow-down:
    // p_speed = 50 % -> both. 100 x 0.5 x 0.5 x 0.5 = 12.5.
    EncounterFacts f = Clean(Role::kCrossingGiveWay);
    f.own = {};
    f.own.v0_mps = f.own.v_min_mps = f.own.v_max_mps = 6.0;
    cs.push_back({"DelayedActionNoManeuver", "delayed-action", 50.0, 12.5, f});
  }
  {
    // An apparent turn, but only at the CPA range: (5556 - 2000)/(5556 -
    // 2000) = 1 -> the full 50 % alone: 100 x 0.5 = 50.
    EncounterFacts f = Clean(Role::kCrossingGiveWay);
    f.own.r_maneuver_m = 2000.0;
    cs.push_back({"DelayedActionAtCpa", "delayed-action", 50.0, 50.0, f});
  }
  {
    // Head-on (course only, Alg. 14 line 7): 1 deg to starboard (> 0, so no
    // non-starboard penalty): p_turn = 50 % x (30 - 1)/(30 - 0) = 48.33 %:
    // 100 x (1 - 0.48333) = 51.67.
    EncounterFacts f = Clean(Role::kHeadOn);
    Turned(&f, 1.0);
    cs.push_back({"NonApparentTurn", "non-apparent-turn", 100.0 * 0.5 * 29.0 / 30.0,
                  100.0 * (1.0 - 0.5 * 29.0 / 30.0), f});
  }
  {
    // Head-on turning 40 deg to port: not starboard -> 50 %; 40 > 30 is
    // apparent, no delay: 100 x 0.5 = 50.
    EncounterFacts f = Clean(Role::kHeadOn);
    Turned(&f, -40.0);
    cs.push_back({"NonStarboardTurn", "non-starboard-turn", 50.0, 50.0, f});
  }
  {
    // Head-on passing starboard-to-starboard (alpha 90, beta 90):
    // ((sin 90 - 1)/2)^2 = 0 for both, factor 0: penalty 100 %: 0.
    EncounterFacts f = Clean(Role::kHeadOn);
    f.pose_cpa = {.alpha_deg = 90.0, .beta_deg = 90.0};
    cs.push_back({"HeadOnPose", "head-on-pose", 100.0, 0.0, f});
  }
  {
    // Crossing give-way, contact angle at CPA 0 (inside (-80, 165)): 50 %: 50.
    EncounterFacts f = Clean(Role::kCrossingGiveWay);
    f.pose_cpa = {.alpha_deg = 0.0, .beta_deg = 90.0};
    cs.push_back({"PassAhead", "pass-ahead", 50.0, 50.0, f});
  }
  {
    // Crossing give-way turning 40 deg to port (<= -3 deg): 50 %; apparent,
    // early, passed astern (alpha -90): 50.
    EncounterFacts f = Clean(Role::kCrossingGiveWay);
    Turned(&f, -40.0);
    cs.push_back({"GiveWayPortTurn", "give-way-port-turn", 50.0, 50.0, f});
  }
  {
    // Crossing give-way whose stand-on contact was forced to act in extremis
    // (at 500 m <= 926 m, predicted CPA 500 m < R_min 926 m): 50 %: 50.
    EncounterFacts f = Clean(Role::kCrossingGiveWay);
    f.hindrance_t_s = 300.0;
    f.hindrance_range_m = 500.0;
    f.hindrance_predicted_cpa_m = 500.0;
    cs.push_back({"Hindrance", "hindrance", 50.0, 50.0, f});
  }
  {
    // Crossing stand-on turning 40 deg to starboard at 3000 m (> 926 m: not
    // in extremis): 40 > 30 apparent -> the full 50 points: 100 - 50 = 50.
    EncounterFacts f = Clean(Role::kCrossingStandOn);
    StandOnManeuver(&f, 3000.0);
    f.own.max_deviation_deg = 40.0;
    cs.push_back({"CourseChange", "course-change", 50.0, 50.0, f});
  }
  {
    // Overtaken vessel stopping (6 -> 0 m/s) at 3000 m: 50 x 6/6 = 50
    // points: 100 - 50 = 50.
    EncounterFacts f = Clean(Role::kOvertaken);
    StandOnManeuver(&f, 3000.0);
    f.own.maneuver_is_turn = false;
    f.own.v_min_mps = 0.0;
    cs.push_back({"SlowDown", "slow-down", 50.0, 50.0, f});
  }
  {
    // Crossing stand-on doubling its speed (6 -> 12 m/s) at 3000 m:
    // compliance x (6/12)^2 = 0.25, a 75 % factor: 25.
    EncounterFacts f = Clean(Role::kCrossingStandOn);
    StandOnManeuver(&f, 3000.0);
    f.own.maneuver_is_turn = false;
    f.own.v_max_mps = 12.0;
    cs.push_back({"SpeedUp", "speed-up", 75.0, 25.0, f});
  }
  {
    // Crossing stand-on turning 40 deg to port for a contact on its port
    // side, in extremis (500 m <= 926 m, predicted CPA 100 m < R_min 926 m):
    // the course change is compensated (Rule 17(a)(ii)/(b)), the port turn is
    // not (Rule 17(c)): 50 %: 50.
    EncounterFacts f = Clean(Role::kCrossingStandOn);
    StandOnManeuver(&f, 500.0);
    f.predicted_cpa_at_maneuver_m = 100.0;
    f.own.max_deviation_deg = -40.0;
    f.contact_to_port_at_maneuver = true;
    cs.push_back({"PortTurn17c", "port-turn-17c", 50.0, 50.0, f});
  }
  {
    // Overtaking, crossing the overtaken bow at 1000 m (< 1852 m): 50 %: 50.
    EncounterFacts f = Clean(Role::kOvertaking);
    f.bow_cross_range_m = 1000.0;
    cs.push_back({"BowCross", "bow-cross", 50.0, 50.0, f});
  }
  {
    // Overtaking turned into crossing with risk (Rule 13(d)): 100 %: 0.
    EncounterFacts f = Clean(Role::kOvertaking);
    f.became_crossing_t_s = 300.0;
    cs.push_back({"BecameCrossing", "became-crossing", 100.0, 0.0, f});
  }
  return cs;
}

// gtest prints a failing case by its name, not its bytes.
void PrintTo(const PenaltyCase& c, std::ostream* os) { *os << c.name; }

class FullPenalty : public ::testing::TestWithParam<PenaltyCase> {};

// The junit.xml <testcase> element of scenario `id` (empty when absent).
std::string TestCaseOf(const std::string& junit, const std::string& id) {
  const std::string open = "<testcase classname=\"roadtest.scenarios\" name=\"" + id + "\">";
  const auto begin = junit.find(open);
  if (begin == std::string::npos) return "";
  const auto end = junit.find("</testcase>", begin);
  return junit.substr(begin, end - begin);
}

TEST_P(FullPenalty, FailsCertificationAndJUnitMarksTheEncounter) {
  const PenaltyCase& c = GetParam();
  const evaluator::EvalConfig config = evaluator::Preset("ship");
  const evaluator::RuleScore score = evaluator::ScoreRule(c.facts, config);
  // The penalty is charged, at the size worked out by hand, and nothing else is.
  std::vector<std::string> charged;
  for (const auto& p : score.penalties)
    if (p.value > 0.0) charged.push_back(p.id);
  bool found = false;
  for (const auto& p : score.penalties) {
    if (p.id != c.penalty_id) continue;
    found = true;
    EXPECT_NEAR(p.value, c.penalty_value, 1e-9) << p.why;
  }
  ASSERT_TRUE(found) << c.penalty_id << " not charged";
  if (std::string(c.name) != "DelayedActionNoManeuver") {  // 12.5 = three penalties, see above
    EXPECT_EQ(charged, std::vector<std::string>{c.penalty_id});
  }
  ASSERT_TRUE(score.compliance_pct.has_value());
  EXPECT_NEAR(*score.compliance_pct, c.compliance_pct, 1e-9);

  // A run that passes certification in every other respect: 15 scenarios, 3
  // per role, 100 % compliance and safety; the first scenario of the case's
  // role gets the penalised encounter. Mean compliance stays >= 80 %
  // ((14 x 100 + 0) / 15 = 93.3), so only the per-encounter floor can fail it.
  RunDescription run = testing::FullCoverage(100.0, 100.0);
  const std::string scenario = std::string(evaluator::RoleName(c.facts.role)) + "-1";
  evaluator::EncounterResult* enc = nullptr;
  for (auto& s : run.scenarios)
    if (s.scenario_id == scenario) enc = &s.encounters.front();
  ASSERT_NE(enc, nullptr);
  enc->compliance_pct = score.compliance_pct;
  enc->penalties = score.penalties;

  DossierInput in;
  in.session.id = "full-penalty";
  in.profile = LoadProfileFile(ProfilePath("certification.json"));
  in.config = config;
  in.run = run;
  const RunVerdict v = Judge(in.run, in.profile, in.config);
  const CategoryVerdict& V = v.At(Category::kV);
  ASSERT_EQ(V.verdict, Verdict::kFail);
  EXPECT_EQ(v.overall, Verdict::kFail);
  const double floor_pct = *in.profile.At(Category::kV).thresholds.min_encounter_compliance_pct;
  // e.g. "scenario crossing-give-way-1: own vs tgt (crossing-give-way) compliance 50.0 % < 75 %"
  std::ostringstream pct;
  pct.setf(std::ios::fixed);
  pct.precision(1);
  pct << c.compliance_pct;
  const std::string sentence = "scenario " + scenario + ": own vs tgt (" +
                               evaluator::RoleName(c.facts.role) + ") compliance " + pct.str() +
                               " % < " + common::FormatNumber(floor_pct) + " %";
  EXPECT_EQ(V.reasons, std::vector<std::string>{sentence});

  std::ostringstream junit;
  WriteJUnit(in, v, junit);
  const std::string tc = TestCaseOf(junit.str(), scenario);
  ASSERT_FALSE(tc.empty()) << junit.str();
  std::string escaped = sentence;
  escaped.replace(escaped.find(" < "), 3, " &lt; ");
  EXPECT_NE(tc.find("<failure message=\"V: " + escaped + "\" type=\"FAIL\""), std::string::npos)
      << tc;
  // The other scenarios of that role passed: no failure there.
  const std::string other =
      TestCaseOf(junit.str(), std::string(evaluator::RoleName(c.facts.role)) + "-2");
  EXPECT_EQ(other.find("<failure"), std::string::npos) << other;
}

INSTANTIATE_TEST_SUITE_P(EveryPenaltyKind, FullPenalty, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<PenaltyCase>& i) {
                           return std::string(i.param.name);
                         });

TEST(ShippedProfiles, CertificationFloorIsAboveOneFullPenalty) {
  // 50 % is the largest single stand-on penalty and the default maximum of
  // every give-way one (evaluator/config.h): one of them alone leaves 50 %.
  const Profile p = LoadProfileFile(ProfilePath("certification.json"));
  EXPECT_GT(*p.At(Category::kV).thresholds.min_encounter_compliance_pct, 50.0);
}

// Read a shipped profile file as plain JSON (what a certifier reads).
json ProfileDoc(const char* name) {
  std::ifstream in(ProfilePath(name));
  return json::parse(in);
}

// j[key], or an empty object when absent.
json Sub(const json& j, const char* key) {
  if (j.contains(key)) return j.at(key);
  return json::object();
}

TEST(ShippedProfiles, CertificationAtLeastAsStrictAsDevelopmentKeyByKey) {
  const json cert = ProfileDoc("certification.json");
  const json dev = ProfileDoc("development.json");
  // Neither overrides the evaluator configuration, so the thresholds compare like for like.
  EXPECT_EQ(Sub(cert, "evaluation"), Sub(dev, "evaluation"));
  // Every requirement of development is one of certification.
  const json dev_req = Sub(dev, "requirements"), cert_req = Sub(cert, "requirements");
  for (auto it = dev_req.begin(); it != dev_req.end(); ++it) {
    SCOPED_TRACE("requirements." + it.key());
    if (it.value().get<bool>()) {
      EXPECT_TRUE(cert_req.contains(it.key()) && cert_req.at(it.key()).get<bool>());
    }
  }
  int compared = 0;
  const json& dev_cats = dev.at("categories");
  for (auto cat = dev_cats.begin(); cat != dev_cats.end(); ++cat) {
    SCOPED_TRACE("categories." + cat.key());
    const json& dcat = cat.value();
    const json& ccat = cert.at("categories").at(cat.key());
    if (!dcat.at("evaluated").get<bool>()) continue;
    ASSERT_TRUE(ccat.at("evaluated").get<bool>());
    const json dth = Sub(dcat, "thresholds"), cth = Sub(ccat, "thresholds");
    for (auto t = dth.begin(); t != dth.end(); ++t) {
      const std::string& key = t.key();
      SCOPED_TRACE("thresholds." + key);
      ASSERT_TRUE(cth.contains(key));
      const double d = t.value().get<double>(), c = cth.at(key).get<double>();
      if (key.rfind("min_", 0) == 0) {
        EXPECT_GE(c, d);
      } else {
        ASSERT_EQ(key.rfind("max_", 0), 0u) << "a threshold is a min_ or a max_";
        EXPECT_LE(c, d);
      }
      ++compared;
    }
    const json dcov = Sub(Sub(dcat, "coverage"), "min_encounters");
    const json ccov = Sub(Sub(ccat, "coverage"), "min_encounters");
    for (auto r = dcov.begin(); r != dcov.end(); ++r) {
      SCOPED_TRACE("coverage.min_encounters." + r.key());
      ASSERT_TRUE(ccov.contains(r.key()));
      EXPECT_GE(ccov.at(r.key()).get<int>(), r.value().get<int>());
      ++compared;
    }
  }
  // V's three thresholds and five coverage counts in development.json, VI's
  // three thresholds and three coverage counts, VII's three thresholds and
  // one coverage count, II's two thresholds; XI has none.
  EXPECT_EQ(compared, 3 + 5 + 3 + 3 + 3 + 1 + 2);
}

}  // namespace
}  // namespace roadtest::reports
