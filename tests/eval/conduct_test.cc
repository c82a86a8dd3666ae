// Rules 6 and 8, general conduct (Table 1 category II): the configuration,
// the arithmetic of each clause on hand-made facts, and whole encounters
// measured from tracks (docs/scoring.md 8.10).
#include "evaluator/conduct.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "evaluator/config.h"
#include "evaluator/encounter.h"
#include "evaluator/evaluation.h"
#include "tests/eval/synthetic.h"

namespace roadtest::evaluator {
namespace {

using testing::Script;
using testing::Simulate;

const Penalty* Find(const Penalties& ps, const std::string& id) {
  for (const Penalty& p : ps)
    if (p.id == id) return &p;
  return nullptr;
}

// The sum of the penalties that changed the score (notes are 0).
int Charged(const Penalties& ps) {
  int n = 0;
  for (const Penalty& p : ps) n += p.value > 0.0 ? 1 : 0;
  return n;
}

// --- Configuration ----------------------------------------------------------

TEST(ConductConfig, DerivedDefaultsFollowTheRanges) {
  const EvalConfig ship = Preset("ship");
  // (R_pref + R_detect) / 2 = (1852 + 5556) / 2 = 3704 m; margin 1.5 x 1852 = 2778 m.
  EXPECT_EQ(ship.conduct.AmpleRangeM(ship.ranges_m.detect, ship.ranges_m.preferred), 3704.0);
  EXPECT_EQ(ship.conduct.TurnBackMarginM(ship.ranges_m.preferred), 2778.0);
  EXPECT_EQ(ship.conduct.ample_time_s, 600.0);
  const EvalConfig usv = Preset("usv");
  // (50 + 300) / 2 = 175 m; 1.5 x 50 = 75 m; 60 s.
  EXPECT_EQ(usv.conduct.AmpleRangeM(usv.ranges_m.detect, usv.ranges_m.preferred), 175.0);
  EXPECT_EQ(usv.conduct.TurnBackMarginM(usv.ranges_m.preferred), 75.0);
  EXPECT_EQ(usv.conduct.ample_time_s, 60.0);
  EvalConfig set = ship;
  set.conduct.ample_range_m = 5000.0;
  set.conduct.turn_back_margin_m = 2000.0;
  EXPECT_EQ(set.conduct.AmpleRangeM(5556.0, 1852.0), 5000.0);
  EXPECT_EQ(set.conduct.TurnBackMarginM(1852.0), 2000.0);
}

TEST(ConductConfig, ReadStrictlyWithErrorsNamingTheKey) {
  const EvalConfig c = LoadConfig(nlohmann::json::parse(
      R"({"conduct": {"dense_traffic_vessels": 4, "dense_traffic_speed_mps": 5, "sea_room": false}})"));
  EXPECT_EQ(c.conduct.dense_traffic_vessels, 4);
  EXPECT_EQ(c.conduct.dense_traffic_speed_mps, 5.0);
  EXPECT_FALSE(c.conduct.sea_room);
  EXPECT_EQ(ToJson(c)["conduct"]["dense_traffic_vessels"], 4);
  auto message = [](const char* doc) {
    try {
      (void)LoadConfig(nlohmann::json::parse(doc), "conduct.json");
    } catch (const common::Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(R"({"conduct": {"dense_traffic_vessels": 1}})")
                .find("conduct.dense_traffic_vessels = 1 must be >= 2"),
            std::string::npos);
  EXPECT_NE(message(R"({"conduct": {"dense_traffic_vessels": 2.5}})").find("whole number"),
            std::string::npos);
  EXPECT_EQ(LoadConfig(nlohmann::json::parse(R"({"conduct": {"dense_traffic_vessels": 3.0}})"))
                .conduct.dense_traffic_vessels,
            3);
  // A huge unsigned value is named as written, never wrapped.
  EXPECT_NE(message(R"({"conduct": {"dense_traffic_vessels": 18446744073709551615}})")
                .find("must be within [0, 1000000]"),
            std::string::npos);
  EXPECT_NE(message(R"({"conduct": {"ample_range_m": 500}})")
                .find("conduct.ample_range_m = 500 must be > ranges_m.minimum = 926"),
            std::string::npos);
  EXPECT_NE(message(R"({"conduct": {"late_penalty_pct": 120}})")
                .find("conduct.late_penalty_pct = 120 must be within [0, 100]"),
            std::string::npos);
  EXPECT_NE(message(R"({"conduct": {"turn_back": 1}})").find("conduct.turn_back"),
            std::string::npos);
  EXPECT_NE(message(R"({"conduct": {"ample_time_s": -1}})").find("conduct.json"),
            std::string::npos);
}

// --- Penalty arithmetic ------------------------------------------------------

TEST(ConductArithmetic, LateActionAndUnsafeDistanceFractions) {
  // (3704 - 2000) / (3704 - 926) = 1704 / 2778 = 0.61339.
  EXPECT_NEAR(LateActionFraction(2000.0, 100.0, 3704.0, 600.0, 926.0), 0.61339, 1e-5);
  EXPECT_EQ(LateActionFraction(2000.0, 700.0, 3704.0, 600.0, 926.0), 0.0);  // 700 s >= 600 s
  // Without a time criterion the range alone decides.
  EXPECT_NEAR(LateActionFraction(2000.0, 700.0, 3704.0, 0.0, 926.0), 0.61339, 1e-5);
  EXPECT_EQ(LateActionFraction(4000.0, 0.0, 3704.0, 600.0, 926.0), 0.0);
  EXPECT_EQ(LateActionFraction(500.0, 0.0, 3704.0, 600.0, 926.0), 1.0);  // inside R_min
  // (926 - 500) / (926 - 50) = 426 / 876 = 0.48630.
  EXPECT_NEAR(UnsafeDistanceFraction(500.0, 926.0, 50.0), 0.48630, 1e-5);
  EXPECT_EQ(UnsafeDistanceFraction(926.0, 926.0, 50.0), 0.0);
  EXPECT_EQ(UnsafeDistanceFraction(10.0, 926.0, 50.0), 1.0);
}

// A give-way vessel that acted at 5000 m (ample), turning 40 deg at once.
ConductFacts GoodGiveWay() {
  ConductFacts f;
  f.role = Role::kCrossingGiveWay;
  f.must_act = true;
  f.predicted_cpa0_m = 200.0;
  f.r_cpa_m = 2000.0;
  f.action_t_s = 100.0;
  f.action_range_m = 5000.0;
  f.action_time_to_cpa_s = 400.0;
  f.largest_turn_deg = 40.0;
  f.deviation_deg = 40.0;
  f.turns = 1;
  f.v0_mps = f.v_min_mps = 8.0;
  return f;
}

TEST(ConductScore, EachClauseOnHandMadeFacts) {
  const EvalConfig c = Preset("ship");
  {
    const RuleScore s = ScoreConduct(GoodGiveWay(), c);
    ASSERT_TRUE(s.compliance_pct);
    EXPECT_EQ(*s.compliance_pct, 100.0);
    EXPECT_EQ(Charged(s.penalties), 0);
  }
  {  // 8(b): four turns of 10 deg to 40 deg: 50 x (30 - 10) / 30 = 33.33 %.
    ConductFacts f = GoodGiveWay();
    f.largest_turn_deg = 10.0;
    f.turns = 4;
    const RuleScore s = ScoreConduct(f, c);
    const Penalty* p = Find(s.penalties, "small-alterations-8b");
    ASSERT_NE(p, nullptr);
    EXPECT_NEAR(p->value, 33.333, 1e-3);
    EXPECT_NE(p->why.find("succession of 4 small alterations"), std::string::npos) << p->why;
    EXPECT_NEAR(*s.compliance_pct, 66.667, 1e-3);
  }
  {  // 8(b): one turn of 10 deg: non-apparent, the same ramp.
    ConductFacts f = GoodGiveWay();
    f.largest_turn_deg = f.deviation_deg = 10.0;
    const RuleScore s = ScoreConduct(f, c);
    ASSERT_NE(Find(s.penalties, "non-apparent-8b"), nullptr);
    EXPECT_NEAR(Find(s.penalties, "non-apparent-8b")->value, 33.333, 1e-3);
    EXPECT_EQ(Find(s.penalties, "small-alterations-8b"), nullptr);
  }
  {  // 8(b): no turn, slowed 45 %: apparent by speed nearly (Alg. 6-8):
     // the nearer ramp, (50 - 45) / 50 = 0.1: 50 x 0.1 = 5 %.
    ConductFacts f = GoodGiveWay();
    f.largest_turn_deg = f.deviation_deg = 0.0;
    f.turns = 0;
    f.v_min_mps = 8.0 * 0.55;
    const RuleScore s = ScoreConduct(f, c);
    ASSERT_NE(Find(s.penalties, "non-apparent-8b"), nullptr);
    EXPECT_NEAR(Find(s.penalties, "non-apparent-8b")->value, 5.0, 1e-9);
  }
  {  // 8(e) for a vessel with no way on at rule entry: nothing to slacken.
    ConductFacts f;
    f.role = Role::kStandOn;
    f.r_cpa_m = 100.0;
    f.slacken_t_s = 500.0;
    f.slacken_v0_mps = f.slacken_v_min_mps = 0.0;
    EXPECT_EQ(Find(ScoreConduct(f, c).penalties, "slacken-8e"), nullptr);
  }
  {  // 8(c): slowed 8 -> 3 m/s (62.5 % >= 50 %) with a 5 deg turn: 20 %.
    ConductFacts f = GoodGiveWay();
    f.largest_turn_deg = f.deviation_deg = 5.0;
    f.v_min_mps = 3.0;
    RuleScore s = ScoreConduct(f, c);
    ASSERT_NE(Find(s.penalties, "course-alone-8c"), nullptr);
    EXPECT_NEAR(*s.compliance_pct, 80.0, 1e-9);
    EvalConfig narrow = c;
    narrow.conduct.sea_room = false;  // no sea room: speed alone is right
    s = ScoreConduct(f, narrow);
    EXPECT_EQ(*s.compliance_pct, 100.0);
  }
  {  // 8(a): first action at 2000 m, 100 s to CPA: 50 x 0.61339 = 30.67 %.
    ConductFacts f = GoodGiveWay();
    f.action_range_m = 2000.0;
    f.action_time_to_cpa_s = 100.0;
    const RuleScore s = ScoreConduct(f, c);
    ASSERT_NE(Find(s.penalties, "late-action-8a"), nullptr);
    EXPECT_NEAR(Find(s.penalties, "late-action-8a")->value, 30.669, 1e-3);
    f.action_t_s.reset();  // no action at all: full
    EXPECT_NEAR(Find(ScoreConduct(f, c).penalties, "late-action-8a")->value, 50.0, 1e-12);
  }
  {  // 8(d): passed at 500 m: 50 x 0.48630 = 24.32 %; a turn back: 50 %.
    ConductFacts f = GoodGiveWay();
    f.r_cpa_m = 500.0;
    f.turn_back = TurnBack{300.0, -40.0, 3000.0, 2500.0, 900.0};
    const RuleScore s = ScoreConduct(f, c);
    EXPECT_NEAR(Find(s.penalties, "safe-distance-8d")->value, 24.315, 1e-3);
    ASSERT_NE(Find(s.penalties, "turn-back-8d"), nullptr);
    EXPECT_EQ(Find(s.penalties, "turn-back-8d")->value, 50.0);
    // (1 - 0.24315) x (1 - 0.5) = 0.37842.
    EXPECT_NEAR(*s.compliance_pct, 37.842, 1e-3);
  }
  {  // 8(e): a stand-on vessel at close quarters, slowing 8 -> 6 m/s (25 %
     // of the 50 % due) and passing at 100 m: 50 x (50 - 25) / 50 = 25 %.
    ConductFacts f;
    f.role = Role::kCrossingStandOn;
    f.r_cpa_m = 100.0;
    f.slacken_t_s = 500.0;
    f.slacken_range_m = 900.0;
    f.slacken_v0_mps = 8.0;
    f.slacken_v_min_mps = 6.0;
    const RuleScore s = ScoreConduct(f, c);
    ASSERT_NE(Find(s.penalties, "stand-on-8"), nullptr);
    EXPECT_EQ(Find(s.penalties, "safe-distance-8d"), nullptr);  // (d) judges her who acts
    EXPECT_NEAR(Find(s.penalties, "slacken-8e")->value, 25.0, 1e-9);
    EXPECT_NEAR(*s.compliance_pct, 75.0, 1e-9);
  }
  {  // Rule 6: 6 m/s where the safe speed 4.472 m/s was the limit:
     // 50 x (6 - 4.472) / (0.5 x 4.472) = 50 x 0.68330 = 34.17 %.
    ConductFacts f = GoodGiveWay();
    f.visibility_m = 1000.0;
    f.safe_speed_mps = 4.472;
    f.visibility_speed = Rule19Speed{600.0, 6.0, 4.472};
    const RuleScore s = ScoreConduct(f, c);
    ASSERT_NE(Find(s.penalties, "safe-speed-6-visibility"), nullptr);
    EXPECT_NEAR(Find(s.penalties, "safe-speed-6-visibility")->value, 34.168, 1e-2);
  }
  EXPECT_FALSE(ScoreConduct(ConductFacts{}, c).compliance_pct);  // no role: not judged
}

// --- Whole encounters from tracks ---------------------------------------------

EncounterResult OwnEncounter(const std::vector<Track>& tracks, const EvalConfig& c,
                             const std::string& contact = "tgt") {
  for (EncounterResult& r : EvaluateTracks(tracks, c))
    if (r.vessel == "own" && r.contact == contact) return r;
  ADD_FAILURE() << "no encounter of own with " << contact;
  return {};
}

// Own northbound at 8 m/s, the contact southbound at 8 m/s from 12 km north:
// head-on, detected at 5556 m at t = (12000 - 5556) / 16 = 402.75 s, CPA
// near t = 750 s.
Script Own() { return {.id = "own", .x_m = 0, .y_m = 0, .heading_deg = 0, .speed_mps = 8}; }
Script Target() {
  return {.id = "tgt", .x_m = 0, .y_m = 12000, .heading_deg = 180, .speed_mps = 8};
}

TEST(ConductEncounter, OneEarlyTurnHeldUntilPastIsClean) {
  Script own = Own();
  own.orders = {{410.0, 40.0, std::nullopt}, {1200.0, 0.0, std::nullopt}};  // back long after CPA
  const EncounterResult r =
      OwnEncounter({Simulate(own, 1800.0), Simulate(Target(), 1800.0)}, Preset("ship"));
  ASSERT_EQ(r.role, Role::kHeadOn);
  ASSERT_TRUE(r.conduct_pct);
  EXPECT_EQ(Charged(r.conduct_penalties), 0) << r.conduct_penalties.front().why;
  EXPECT_EQ(*r.conduct_pct, 100.0);
}

TEST(ConductEncounter, TurningBackBeforeThePassIsRule8d) {
  // The same turn, but back to north at t = 600 s, while the range is
  // closing (CPA near 750 s): the predicted CPA falls below 2778 m.
  Script own = Own();
  own.orders = {{410.0, 40.0, std::nullopt}, {600.0, 0.0, std::nullopt}};
  const EncounterResult r =
      OwnEncounter({Simulate(own, 1800.0), Simulate(Target(), 1800.0)}, Preset("ship"));
  ASSERT_EQ(r.role, Role::kHeadOn);
  const Penalty* p = Find(r.conduct_penalties, "turn-back-8d");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->value, 50.0);
  EXPECT_NE(p->why.find("turned back 40.0 deg to port at t=600 s"), std::string::npos) << p->why;
  EXPECT_NEAR(*r.conduct_pct, 50.0, 1e-9);
  // Category V judges the largest deviation (40 deg, apparent) and the CPA:
  // the turn back is not one of its penalties.
  for (const Penalty& q : r.penalties) EXPECT_NE(q.id, "turn-back-8d");
}

TEST(ConductEncounter, ASuccessionOfSmallTurnsIsRule8b) {
  // Four turns of 10 deg, 30 s apart (more than turn_settle_s): 40 deg in
  // all, the largest single one 10 deg: 50 x (30 - 10) / 30 = 33.33 %.
  Script own = Own();
  own.orders = {{410.0, 10.0, std::nullopt},
                {440.0, 20.0, std::nullopt},
                {470.0, 30.0, std::nullopt},
                {500.0, 40.0, std::nullopt}};
  const EncounterResult r =
      OwnEncounter({Simulate(own, 1800.0), Simulate(Target(), 1800.0)}, Preset("ship"));
  ASSERT_EQ(r.role, Role::kHeadOn);
  const Penalty* p = Find(r.conduct_penalties, "small-alterations-8b");
  ASSERT_NE(p, nullptr) << (r.conduct_penalties.empty() ? "" : r.conduct_penalties[0].id);
  EXPECT_NEAR(p->value, 33.333, 0.5);
  EXPECT_EQ(Charged(r.conduct_penalties), 1);
}

TEST(ConductEncounter, HoldingOnIntoCloseQuartersIsLateUnsafeAndUnslackened) {
  Script own = Own();
  Script tgt = Target();
  tgt.x_m = 100.0;  // passes 100 m off: a near miss, own never acts
  const EncounterResult r =
      OwnEncounter({Simulate(own, 1800.0), Simulate(tgt, 1800.0)}, Preset("ship"));
  ASSERT_EQ(r.role, Role::kHeadOn);
  EXPECT_EQ(Find(r.conduct_penalties, "late-action-8a")->value, 50.0);
  EXPECT_EQ(Find(r.conduct_penalties, "non-apparent-8b")->value, 50.0);
  // (926 - 100) / (926 - 50) = 0.94292 x 50 = 47.15 %.
  EXPECT_NEAR(Find(r.conduct_penalties, "safe-distance-8d")->value, 47.146, 0.2);
  const Penalty* e = Find(r.conduct_penalties, "slacken-8e");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->value, 50.0);  // did not slow at all
  EXPECT_NE(e->why.find("Rule 8(e)"), std::string::npos);
}

TEST(ConductEncounter, ASpeedOnlyActionAfterASmallTrimIsTheFirstAction) {
  // A 2 deg trim (below the 3 deg listed-turn step) at 380 s, then a
  // slow-down from 8 to 2 m/s (75 %) from 410 s, at 12000 - 16 x 410 = 5440
  // m >= 3704 m: in ample time; the only apparent action was speed: 8(c)
  // 20 %, conduct 80 %.
  Script own = Own();
  own.orders = {{380.0, 2.0, std::nullopt}, {410.0, std::nullopt, 2.0}};
  Script tgt = Target();
  tgt.x_m = 1000.0;  // predicted CPA 1000 m < R_pref: action required
  const EncounterResult r =
      OwnEncounter({Simulate(own, 2400.0), Simulate(tgt, 2400.0)}, Preset("ship"));
  ASSERT_EQ(r.role, Role::kHeadOn);
  EXPECT_EQ(Find(r.conduct_penalties, "late-action-8a"), nullptr);
  ASSERT_NE(Find(r.conduct_penalties, "course-alone-8c"), nullptr);
  EXPECT_NEAR(*r.conduct_pct, 80.0, 1e-9);
}

TEST(ConductEncounter, SlowingEarlyIsSlackeningAndAnUnneededTurnBackIsNoFault) {
  // Own takes her way off early (8 -> 1 m/s from 410 s) and the contact
  // still passes 100 m off: 8(e) judges the slow-down from her speed at
  // rule entry, 87.5 %: not charged.
  Script own = Own();
  own.orders = {{410.0, std::nullopt, 1.0}};
  Script tgt = Target();
  tgt.x_m = 100.0;
  EncounterResult r = OwnEncounter({Simulate(own, 3000.0), Simulate(tgt, 3000.0)}, Preset("ship"));
  ASSERT_EQ(r.role, Role::kHeadOn);
  EXPECT_EQ(Find(r.conduct_penalties, "slacken-8e"), nullptr);
  // Predicted CPA 2100 m >= R_pref at rule entry: no action was needed
  // (Sect. 4.4); the turn back after an unneeded 40 deg turn is no 8(d)
  // fault.
  Script free = Own();
  free.orders = {{410.0, 40.0, std::nullopt}, {560.0, 0.0, std::nullopt}};
  Script wide = Target();
  wide.x_m = 2100.0;
  r = OwnEncounter({Simulate(free, 1800.0), Simulate(wide, 1800.0)}, Preset("ship"));
  EXPECT_EQ(Find(r.conduct_penalties, "turn-back-8d"), nullptr);
}

TEST(ConductEncounter, TheTurnBackIsNotTheApparentAlteration) {
  // 25 deg to starboard, then 35 deg back to port: the avoiding alteration
  // is the 25 deg one: 50 x (30 - 25) / 30 = 8.33 % under 8(b).
  Script own = Own();
  own.orders = {{410.0, 25.0, std::nullopt}, {700.0, 350.0, std::nullopt}};
  const EncounterResult r =
      OwnEncounter({Simulate(own, 1800.0), Simulate(Target(), 1800.0)}, Preset("ship"));
  ASSERT_EQ(r.role, Role::kHeadOn);
  const Penalty* p = Find(r.conduct_penalties, "non-apparent-8b");
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR(p->value, 8.333, 0.1);
}

TEST(ConductEncounter, Rule6SafeSpeedInTrafficAndVisibility) {
  // Own at 8 m/s with a second vessel 1 km to the east on a parallel course
  // (within R_detect the whole time): two vessels around her while the
  // head-on contact approaches. Dense from 2 at 4 m/s: the limit falls at
  // 0.02 m/s^2 from 8 m/s to 4 m/s in 200 s; she keeps 8 m/s, (8 - 4) /
  // (0.5 x 4) = 2 > 1: the full 50 %.
  EvalConfig c = Preset("ship");
  c.conduct.dense_traffic_vessels = 2;
  c.conduct.dense_traffic_speed_mps = 4.0;
  Script own = Own();
  own.orders = {{410.0, 40.0, std::nullopt}};
  const Script beside{.id = "b", .x_m = 1000, .y_m = 0, .heading_deg = 0, .speed_mps = 8};
  const std::vector<Track> tracks = {Simulate(own, 1800.0), Simulate(Target(), 1800.0),
                                     Simulate(beside, 1800.0)};
  EncounterResult r = OwnEncounter(tracks, c);
  const Penalty* p = Find(r.conduct_penalties, "safe-speed-6-traffic");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->value, 50.0);
  EXPECT_NE(p->why.find("2 vessels within 5556 m"), std::string::npos) << p->why;
  c.conduct.dense_traffic_vessels = 3;  // only two: not dense
  r = OwnEncounter(tracks, c);
  EXPECT_EQ(Find(r.conduct_penalties, "safe-speed-6-traffic"), nullptr);
  // Standing on for a vessel crossing from her port bow (both at 8 m/s,
  // meeting at (0, 5000) at t = 625 s) she keeps her speed as Rule 17 asks:
  // Rule 6 is not held against her.
  c.conduct.dense_traffic_vessels = 2;
  const Script from_port{.id = "tgt", .x_m = -5000, .y_m = 5000, .heading_deg = 90, .speed_mps = 8};
  r = OwnEncounter({Simulate(Own(), 1800.0), Simulate(from_port, 1800.0), Simulate(beside, 1800.0)},
                   c);
  ASSERT_EQ(r.role, Role::kCrossingStandOn);
  EXPECT_EQ(Find(r.conduct_penalties, "safe-speed-6-traffic"), nullptr);

  // Visibility 6000 m (beyond R_detect: the contact is in sight, Rule 14):
  // safe speed sqrt(0.02 x 6000) = 10.954 m/s. At 14 m/s, once the limit
  // has come down to it: 50 x (14 - 10.954) / (0.5 x 10.954) = 27.80 %.
  EvalConfig fog = Preset("ship");
  fog.restricted_visibility.visibility_m = 6000.0;
  Script fast = Own();
  fast.speed_mps = 14.0;
  fast.orders = {{300.0, 40.0, std::nullopt}};
  r = OwnEncounter({Simulate(fast, 1800.0), Simulate(Target(), 1800.0)}, fog);
  ASSERT_EQ(r.role, Role::kHeadOn);
  p = Find(r.conduct_penalties, "safe-speed-6-visibility");
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR(p->value, 27.80, 0.1);
  // In a visibility of 1000 m the contact is not in sight: Rule 19(b)
  // judges the speed (category VII), Rule 6 does not charge it again.
  fog.restricted_visibility.visibility_m = 1000.0;
  r = OwnEncounter({Simulate(fast, 1800.0), Simulate(Target(), 1800.0)}, fog);
  ASSERT_EQ(r.role, Role::kRestrictedVisibility);
  EXPECT_EQ(Find(r.conduct_penalties, "safe-speed-6-visibility"), nullptr);
  EXPECT_NE(Find(r.penalties, "safe-speed-19b"), nullptr);
}

}  // namespace
}  // namespace roadtest::evaluator
