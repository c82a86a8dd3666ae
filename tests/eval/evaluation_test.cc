// End-to-end scoring of synthetic two-vessel tracks for each of the five
// roles: the assigned rule for both vessels, and the order of scores (a
// timely, large, correct maneuver beats a late, a small and a wrong-way one).
#include "evaluator/evaluation.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "common/angles.h"
#include "evaluator/encounter.h"
#include "evaluator/explanation.h"
#include "tests/eval/synthetic.h"

namespace roadtest::evaluator {
namespace {

using testing::Order;
using testing::Script;
using testing::Simulate;

// The first perspective of `vessel` (toward `contact` when given).
const EncounterResult& For(const std::vector<EncounterResult>& rs, const std::string& vessel,
                           const std::string& contact = "") {
  for (const auto& r : rs)
    if (r.vessel == vessel && (contact.empty() || r.contact == contact)) return r;
  throw std::runtime_error("no result for " + vessel + " " + contact);
}

std::vector<EncounterResult> Run(const Script& own, const Script& tgt, double t_end_s) {
  return EvaluateTracks({Simulate(own, t_end_s), Simulate(tgt, t_end_s)}, EvalConfig{});
}

// --- Head-on: own north from (0,0), target south from (0,8000), 6 m/s each.
// Range 8000 - 12 t reaches R_detect 5556 at t = 2444 / 12 = 203.667 s.
std::vector<EncounterResult> HeadOn(double own_turn_deg, double own_turn_t) {
  Script own{
      .id = "own", .heading_deg = 0, .speed_mps = 6, .orders = {{own_turn_t, own_turn_deg, {}}}};
  Script tgt{
      .id = "tgt", .y_m = 8000, .heading_deg = 180, .speed_mps = 6, .orders = {{210, 220.0, {}}}};
  return Run(own, tgt, 1500);
}

TEST(HeadOnTracks, BothVesselsAreHeadOnFromDetection) {
  const auto rs = HeadOn(40, 210);
  ASSERT_EQ(rs.size(), 2u);
  for (const auto& r : rs) {
    SCOPED_TRACE(r.vessel);
    EXPECT_EQ(r.role, Role::kHeadOn);
    EXPECT_NEAR(r.t_detect_s, 203.6666667, 1e-6);  // 2444 / 12
    EXPECT_NEAR(r.r_detect_m, 5556.0, 1e-6);
    EXPECT_NEAR(r.pose0.beta_deg, 0.0, 1e-9);
    EXPECT_NEAR(r.pose0.alpha_deg, 0.0, 1e-9);
    EXPECT_TRUE(r.complete);
  }
}

TEST(HeadOnTracks, TimelyLargeStarboardTurnScoresHighest) {
  const double good = *For(HeadOn(40, 210), "own").compliance_pct;
  const double late = *For(HeadOn(40, 560), "own").compliance_pct;  // at ~1850 m
  const double small = *For(HeadOn(12, 210), "own").compliance_pct;
  const double wrong = *For(HeadOn(-40, 210), "own").compliance_pct;
  EXPECT_GT(good, 90.0);
  EXPECT_GT(good, late);
  EXPECT_GT(good, small);
  EXPECT_GT(late, wrong);
  EXPECT_GT(small, wrong);
  EXPECT_LT(wrong, 10.0);
}

TEST(HeadOnTracks, PortTurnRecordsNonStarboardPenalty) {
  const auto rs = HeadOn(-40, 210);
  const auto& r = For(rs, "own");
  bool found = false;
  for (const auto& p : r.penalties) found |= p.id == "non-starboard-turn";
  EXPECT_TRUE(found);
  EXPECT_NEAR(r.maneuver.max_deviation_deg, -40.0, 1e-9);
}

// --- Crossing: own north from (0,0); target west from (6000,6000), 6 m/s:
// both reach (0,6000) at t = 1000 s. Range sqrt(2) (6000 - 6 t) = 5556 at
// t = (6000 - 3928.68) / 6 = 345.22 s; beta0 = 45, alpha0 = -45.
std::vector<EncounterResult> Crossing(double own_turn_deg, double own_turn_t) {
  Script own{
      .id = "own", .heading_deg = 0, .speed_mps = 6, .orders = {{own_turn_t, own_turn_deg, {}}}};
  Script tgt{.id = "tgt", .x_m = 6000, .y_m = 6000, .heading_deg = 270, .speed_mps = 6};
  return Run(own, tgt, 2500);
}

TEST(CrossingTracks, GiveWayPairsWithStandOn) {
  const auto rs = Crossing(60, 350);
  EXPECT_EQ(For(rs, "own").role, Role::kCrossingGiveWay);
  EXPECT_EQ(For(rs, "tgt").role, Role::kCrossingStandOn);
  EXPECT_NEAR(For(rs, "own").pose0.beta_deg, 45.0, 1e-6);
  EXPECT_NEAR(For(rs, "own").pose0.alpha_deg, -45.0, 1e-6);
  // sqrt(2) * 6000 = 8485.3 at t=0; detection at (6000 - 5556/sqrt 2)/6
  EXPECT_NEAR(For(rs, "own").t_detect_s, (6000.0 - 5556.0 / std::sqrt(2.0)) / 6.0, 1e-6);
}

TEST(CrossingTracks, StarboardTurnAsternBeatsLateSmallAndPort) {
  // All three faults score below the correct maneuver; the port turn is
  // recorded as wrong-way and ends crossing ahead of the stand-on vessel.
  const auto good_rs = Crossing(60, 350);
  const auto& good = For(good_rs, "own");
  EXPECT_LT(good.pose_cpa.alpha_deg, -80.0);  // passed astern of the stand-on vessel
  const double late = *For(Crossing(60, 700), "own").compliance_pct;
  const double small = *For(Crossing(12, 350), "own").compliance_pct;
  const double wrong = *For(Crossing(-40, 350), "own").compliance_pct;
  EXPECT_GT(*good.compliance_pct, 90.0);
  EXPECT_GT(*good.compliance_pct, late);
  EXPECT_GT(*good.compliance_pct, small);
  EXPECT_GT(*good.compliance_pct, wrong);
  const auto wrong_rs = Crossing(-40, 350);
  std::set<std::string> ids;
  for (const auto& p : For(wrong_rs, "own").penalties) ids.insert(p.id);
  // The port turn led to crossing ahead: charged once, by pass-ahead (the
  // port-turn factor does not stack on it by default, docs/scoring.md 8.3).
  EXPECT_TRUE(ids.count("pass-ahead"));
  EXPECT_TRUE(ids.count("port-turn-in-pass-ahead"));
  EXPECT_FALSE(ids.count("give-way-port-turn"));
  // The stand-on target held course and speed: it loses only what safety says.
  EXPECT_NEAR(*For(good_rs, "tgt").compliance_pct, For(good_rs, "tgt").safety.score_pct, 1e-9);
}

// --- Overtaking: own north at 9 m/s from (0,0); target north at 5 m/s from
// (0,7000). Closing 4 m/s: detection at t = (7000 - 5556) / 4 = 361 s.
std::vector<EncounterResult> Overtake(double own_turn_deg, double own_turn_t,
                                      double tgt_turn_deg = 0) {
  Script own{
      .id = "own", .heading_deg = 0, .speed_mps = 9, .orders = {{own_turn_t, own_turn_deg, {}}}};
  Script tgt{.id = "tgt",
             .y_m = 7000,
             .heading_deg = 0,
             .speed_mps = 5,
             .orders = {{600, tgt_turn_deg, {}}}};
  return Run(own, tgt, 5000);
}

TEST(OvertakingTracks, OvertakingPairsWithOvertaken) {
  const auto rs = Overtake(40, 370);
  EXPECT_EQ(For(rs, "own").role, Role::kOvertaking);
  EXPECT_EQ(For(rs, "tgt").role, Role::kOvertaken);
  EXPECT_NEAR(For(rs, "own").t_detect_s, 361.0, 1e-6);
  EXPECT_NEAR(For(rs, "own").pose0.alpha_deg, -180.0, 1e-9);  // own dead astern of the target
}

TEST(OvertakingTracks, OvertakenHoldingCourseLosesNothing) {
  const auto rs = Overtake(40, 370);
  const auto& tgt = For(rs, "tgt");
  EXPECT_NEAR(tgt.safety.score_pct, 100.0, 1e-9);
  EXPECT_NEAR(*tgt.compliance_pct, 100.0, 1e-9);
  EXPECT_TRUE(tgt.penalties.empty());
}

TEST(OvertakingTracks, OvertakenTurningFifteenDegreesLosesAlgorithm10Deduction) {
  // The overtaken target turns exactly 15 deg at t=600 s (range ~4600 m, far
  // outside in-extremis): 100 - 50 * (15 - 2) / (30 - 2) = 76.7857143.
  const auto rs = Overtake(40, 370, 15);
  const auto& tgt = For(rs, "tgt");
  EXPECT_NEAR(tgt.safety.score_pct, 100.0, 1e-9);
  EXPECT_NEAR(tgt.maneuver.max_deviation_deg, 15.0, 1e-9);
  EXPECT_NEAR(*tgt.compliance_pct, 76.7857143, 1e-6);
}

TEST(OvertakingTracks, TimelyOvertakerBeatsLateAndSmall) {
  const double good = *For(Overtake(40, 370), "own").compliance_pct;
  const double late = *For(Overtake(40, 1200), "own").compliance_pct;
  const double small = *For(Overtake(10, 370), "own").compliance_pct;
  EXPECT_GT(good, 90.0);
  EXPECT_GT(good, late);
  EXPECT_GT(good, small);
}

// own's perspective toward A in the multi-contact cases below: stand-on, and
// whether its course change was compensated or penalised.
struct StandOnToA {
  bool compensated = false, course_change = false;
};
StandOnToA OwnTowardA(const std::vector<EncounterResult>& rs) {
  const EncounterResult& r = For(rs, "own", "A");
  EXPECT_EQ(r.role, Role::kCrossingStandOn);
  StandOnToA out;
  for (const auto& p : r.penalties) {
    out.compensated |= p.id == "other-obligation";
    out.course_change |= p.id == "course-change";
  }
  return out;
}

TEST(MultiContact, StandOnPenaltiesCompensatedByGiveWayDuty) {
  // Own north at 6 m/s. A crosses from port (own is stand-on to A, detected
  // at t = (5000 - 5556/sqrt 2)/6 = 178.5 s); B crosses from starboard
  // (give-way duty, detected at 345.2 s). Own turns 60 deg to starboard for B
  // at 350 s: toward A that is a course change, compensated (Alg. 9 line 6).
  Script own{.id = "own", .heading_deg = 0, .speed_mps = 6, .orders = {{350, 60.0, {}}}};
  Script b{.id = "B", .x_m = 6000, .y_m = 6000, .heading_deg = 270, .speed_mps = 6};
  Script a{.id = "A", .x_m = -5000, .y_m = 5000, .heading_deg = 90, .speed_mps = 6};
  const auto rs =
      EvaluateTracks({Simulate(own, 2500), Simulate(b, 2500), Simulate(a, 2500)}, EvalConfig{});
  const StandOnToA p = OwnTowardA(rs);
  EXPECT_TRUE(p.compensated);
  EXPECT_FALSE(p.course_change);
}

TEST(MultiContact, ADutySeenAtASingleInstantCompensatesNothing) {
  // As StandOnPenaltiesCompensatedByGiveWayDuty, but B reports once, at
  // t = 350, 45 deg on own's starboard bow (own at (0, 2100); B at
  // (3000, 5100) heading west): at that one frame own would be give-way to B.
  // An encounter seen at a single instant is not evaluated, and its duty
  // must not excuse own's 60 deg turn toward A, the stand-on contact.
  Script own{.id = "own", .heading_deg = 0, .speed_mps = 6, .orders = {{350, 60.0, {}}}};
  Script a{.id = "A", .x_m = -5000, .y_m = 5000, .heading_deg = 90, .speed_mps = 6};
  Track b(VesselInfo{.id = "B"}, 60.0);
  b.Append(testing::At(350, 3000, 5100, 270, 6));
  EncounterEngine::Stats stats;
  const auto rs = EvaluateTracks({Simulate(own, 2500), b, Simulate(a, 2500)}, EvalConfig{}, &stats);
  EXPECT_EQ(stats.instants, 1u);
  for (const auto& r : rs) {
    EXPECT_NE(r.contact, "B");
    EXPECT_NE(r.vessel, "B");
  }
  const StandOnToA p = OwnTowardA(rs);
  EXPECT_FALSE(p.compensated);
  EXPECT_TRUE(p.course_change);
}

TEST(MultiContact, AnInstantEndingWithTheStandOnEncounterCompensatesNothing) {
  // own and A as above, without B: own's 60 deg turn at 350 s is a course
  // change toward A, its stand-on contact. C (handle 2) reports once, at the
  // frame before own-A ends (t_end - 1): 4000 m on own's starboard bow,
  // crossing own's course, so that own would be give-way to C there. At the
  // next frame C has no position: the instant ends in the same batch as
  // own-A, whose pair key (0, 1) sorts before (0, 2). Its duty must be gone
  // before own-A looks for another obligation: the same penalties as without C.
  Script own{.id = "own", .heading_deg = 0, .speed_mps = 6, .orders = {{350, 60.0, {}}}};
  Script a{.id = "A", .x_m = -5000, .y_m = 5000, .heading_deg = 90, .speed_mps = 6};
  // 6000 s: own-A ends "opened" (beyond R_detect + hysteresis) at t = 3317 s,
  // inside the data, not at its end.
  const Track own_tr = Simulate(own, 6000), a_tr = Simulate(a, 6000);
  const auto base = EvaluateTracks({own_tr, a_tr}, EvalConfig{});
  const double t_end = For(base, "own", "A").t_end_s;
  ASSERT_LT(t_end, 6000.0);
  const State o = *own_tr.At(t_end - 1.0);
  const double bearing = (o.heading_deg + 45.0) * M_PI / 180.0;
  Track c(VesselInfo{.id = "C"}, 60.0);
  c.Append(testing::At(t_end - 1.0, o.pos_m.x() + 4000.0 * std::sin(bearing),
                       o.pos_m.y() + 4000.0 * std::cos(bearing),
                       common::Wrap360(o.heading_deg + 270.0), 6.0));
  EncounterEngine::Stats stats;
  const auto rs = EvaluateTracks({own_tr, a_tr, c}, EvalConfig{}, &stats);
  EXPECT_GE(stats.instants, 1u);
  const StandOnToA without_c = OwnTowardA(base), with_c = OwnTowardA(rs);
  EXPECT_TRUE(without_c.course_change);
  EXPECT_FALSE(with_c.compensated);
  EXPECT_TRUE(with_c.course_change);
  EXPECT_DOUBLE_EQ(For(rs, "own", "A").compliance_pct.value_or(-1.0),
                   For(base, "own", "A").compliance_pct.value_or(-2.0));
}

// --- Stationary vessels (docs/scoring.md 6.2): no rule while either is stopped.
TEST(Stationary, EitherVesselStoppedGivesNoRule) {
  // The crossing of Crossing() at detection: own north at 6 m/s, the target
  // 45 deg on the starboard bow heading west: own is the give-way vessel.
  const State own{.t_s = 0, .pos_m = {0, 0}, .heading_deg = 0, .speed_mps = 6};
  const State tgt{.t_s = 0, .pos_m = {3928.7, 3928.7}, .heading_deg = 270, .speed_mps = 6};
  const EvalConfig c;  // stationary_speed_mps 0.25
  EXPECT_EQ(RoleFromStates(own, tgt, c), Role::kCrossingGiveWay);
  State stopped = tgt;
  stopped.speed_mps = 0.25;  // at the limit: stationary
  EXPECT_EQ(RoleFromStates(own, stopped, c), Role::kNone);
  EXPECT_EQ(RoleFromStates(stopped, own, c), Role::kNone);
  State drifting = own;
  drifting.speed_mps = 0.1;
  EXPECT_EQ(RoleFromStates(drifting, tgt, c), Role::kNone);
  // Over ground when SOG is known: set by a current at 1.5 m/s with no way on
  // is under way; holding station at 0.4 m/s through the water (SOG 0) is not.
  State set = tgt;
  set.speed_mps = 0.0;
  set.sog_mps = 1.5;
  EXPECT_FALSE(IsStationary(set, c));
  State holding = tgt;
  holding.speed_mps = 0.4;
  holding.sog_mps = 0.0;
  EXPECT_TRUE(IsStationary(holding, c));
  EXPECT_EQ(RoleFromStates(own, holding, c), Role::kNone);
}

TEST(Stationary, StoppedContactGetsARuleOnceUnderWay) {
  // Own north at 6 m/s from (0,0); the target lies stopped at (4000,6000)
  // heading west. Range sqrt(4000^2 + (6000 - 6t)^2) = 5556 at
  // 6000 - 6t = sqrt(5556^2 - 4000^2) = 3856.05, t = 357.3 s: detected, but no
  // rule while the target is stopped. At t = 400 it is ordered to 6 m/s and
  // gains 0.1 m/s per 1 s step: 0.3 m/s > 0.25 at t = 403, the first frame at
  // which the role is assessed as crossing (target 48 deg on the bow:
  // atan2(4000, 6000 - 6*403 = 3582)).
  Script own{.id = "own", .heading_deg = 0, .speed_mps = 6};
  Script tgt{.id = "tgt",
             .x_m = 4000,
             .y_m = 6000,
             .heading_deg = 270,
             .speed_mps = 0,
             .orders = {{400, {}, 6.0}}};
  const auto rs = EvaluateTracks({Simulate(own, 2500), Simulate(tgt, 2500)}, EvalConfig{});
  const EncounterResult& r = For(rs, "own");
  EXPECT_NEAR(r.t_detect_s, 357.3, 0.1);
  EXPECT_EQ(r.role, Role::kCrossingGiveWay);
  EXPECT_DOUBLE_EQ(r.t_entry_s, 403.0);
  EXPECT_EQ(For(rs, "tgt").role, Role::kCrossingStandOn);
}

TEST(Stationary, MooredPairIsScoredForSafetyOnlyWhenNotPruned) {
  // a drifts east at 0.1 m/s toward b, which lies still 200 m east of it,
  // for 600 s: an encounter (inside R_detect) that closes to
  // 200 - 0.1 x 600 = 140 m at the end of the data. Both are stationary
  // (<= 0.25 m/s): no rule for either (a heading-based reading would make a
  // overtake b), compliance null, safety still scored.
  Script a{.id = "a", .heading_deg = 90, .speed_mps = 0.1};
  Script b{.id = "b", .x_m = 200, .heading_deg = 90, .speed_mps = 0};
  EvalConfig keep;
  keep.encounter.prune_stationary_pairs = false;
  EncounterEngine::Stats stats;
  const auto rs = EvaluateTracks({Simulate(a, 600), Simulate(b, 600)}, keep, &stats);
  ASSERT_EQ(rs.size(), 2u);
  EXPECT_EQ(stats.pruned_stationary, 0u);
  for (const auto& r : rs) {
    EXPECT_EQ(r.role, Role::kNone) << r.vessel;
    EXPECT_FALSE(r.compliance_pct.has_value());
    EXPECT_NEAR(r.r_cpa_m, 140.0, 1e-6);
    EXPECT_GT(r.safety.score_pct, 0.0);
    EXPECT_TRUE(r.maneuver.stationary);
    const std::string note = Sentence(
        "stationary (%.2f m/s <= 0.25 m/s) when assessed: heading meaningless, no rule, no "
        "maneuver penalties",
        r.vessel == "a" ? 0.1 : 0.0);
    EXPECT_NE(std::find(r.notes.begin(), r.notes.end(), note), r.notes.end()) << r.vessel;
  }
}

TEST(Stationary, PairThatNeverMovesIsPrunedAndCounted) {
  // The same pair with the default encounter.prune_stationary_pairs: every
  // sample of both at or below 0.25 m/s from detection to the end, so the
  // encounter is counted once and has no result.
  Script a{.id = "a", .heading_deg = 90, .speed_mps = 0.1};
  Script b{.id = "b", .x_m = 200, .heading_deg = 90, .speed_mps = 0};
  EncounterEngine::Stats stats;
  const auto rs = EvaluateTracks({Simulate(a, 600), Simulate(b, 600)}, EvalConfig{}, &stats);
  EXPECT_TRUE(rs.empty());
  EXPECT_EQ(stats.pruned_stationary, 1u);
  EXPECT_EQ(stats.encounters, 1u);
}

TEST(Stationary, PairIsKeptWhenOneVesselMovesDuringTheEncounter) {
  // b lies still 300 m east of a moored a for 300 s, then gets under way
  // north (0.1 m/s^2 to 5 m/s, above 0.25 m/s): the pair moved, its
  // encounter is reported. c, under way at 6 m/s from 2 km south, passes the
  // moored a at 300 m: never pruned either.
  Script a{.id = "a", .heading_deg = 0, .speed_mps = 0};
  Script b{.id = "b", .x_m = 300, .heading_deg = 0, .speed_mps = 0};
  b.orders = {{.t_s = 300, .speed_mps = 5.0}};
  Script c{.id = "c", .x_m = -300, .y_m = -2000, .heading_deg = 0, .speed_mps = 6.0};
  EncounterEngine::Stats stats;
  const auto rs =
      EvaluateTracks({Simulate(a, 700), Simulate(b, 700), Simulate(c, 700)}, EvalConfig{}, &stats);
  EXPECT_EQ(stats.pruned_stationary, 0u);
  int ab = 0, ac = 0;
  for (const auto& r : rs) {
    if (r.vessel == "a" && r.contact == "b") ++ab;
    if (r.vessel == "a" && r.contact == "c") ++ac;
  }
  EXPECT_EQ(ab, 1);
  EXPECT_EQ(ac, 1);
}

}  // namespace
}  // namespace roadtest::evaluator
