// Issue 13: verdicts a certifier can defend. Each case is one the paper's
// algorithms decide differently from roadtest before the change, with the
// figures worked by hand beside it (docs/scoring.md, "Scoring fidelity").
// Ranges detect/preferred/minimum/near-miss/collision = 6000/2000/1000/200/50 m
// unless a case says otherwise; the ship preset for the rest.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "evaluator/encounter.h"
#include "evaluator/evaluation.h"
#include "evaluator/rules.h"
#include "tests/eval/synthetic.h"

namespace roadtest::evaluator {
namespace {

using testing::Order;
using testing::Script;
using testing::Simulate;

EvalConfig Issue13Config() {
  EvalConfig c;
  c.ranges_m = {6000.0, 2000.0, 1000.0, 200.0, 50.0};
  return c;
}

const EncounterResult& For(const std::vector<EncounterResult>& rs, const std::string& vessel,
                           const std::string& contact) {
  for (const auto& r : rs)
    if (r.vessel == vessel && r.contact == contact) return r;
  throw std::runtime_error("no result for " + vessel + " toward " + contact);
}

const Penalty* Find(const Penalties& ps, const std::string& id) {
  for (const auto& p : ps)
    if (p.id == id) return &p;
  return nullptr;
}

// Facts at the rules level: detected at 6000 m, acted at once, full safety.
EncounterFacts Facts(Role role) {
  EncounterFacts f;
  f.role = role;
  f.r_detect_m = 6000.0;
  f.r_cpa_m = 2000.0;
  f.t_cpa_s = 600.0;
  f.pose_cpa = {-135.0, 270.0};
  f.predicted_cpa0_m = 0.0;  // collision course at rule entry: a maneuver is required
  f.safety.score_pct = 100.0;
  f.safety.why = "range at CPA 2000 m: range score 100.0 %";
  f.own.v0_mps = f.own.v_min_mps = f.own.v_max_mps = 5.0;
  return f;
}

// ---------------------------------------------------------------- item 1
// Hindrance (Alg. 4 line 6, Alg. 15) only when the stand-on vessel's action
// was forced: in extremis and not explained by another duty.

// Crossing: G north at 6 m/s from (0, 0); S west at 6 m/s from (6000, 6000).
// Both reach (0, 6000) at t = 1000 s: range sqrt(2) (6000 - 6 t), so
// detection (6000 m) at t = 1000 - 1000/sqrt(2) = 292.9 s. G (give-way) never
// maneuvers. S turns 15 deg to starboard at t = 422 s, at range
// sqrt(2) (6000 - 2532) = 4904.5 m, far outside the in-extremis range
// (926 m), while the predicted CPA is still 0 m: her own premature choice.
std::vector<EncounterResult> PrematureStandOn(const EvalConfig& c) {
  Script g{.id = "G", .heading_deg = 0, .speed_mps = 6};
  Script s{.id = "S",
           .x_m = 6000,
           .y_m = 6000,
           .heading_deg = 270,
           .speed_mps = 6,
           .orders = {{422, 285.0, {}}}};
  return EvaluateTracks({Simulate(g, 2500), Simulate(s, 2500)}, c);
}

TEST(Hindrance, AStandOnVesselsPrematureTurnIsNotChargedToTheGiveWayVessel) {
  const EvalConfig c = Issue13Config();
  const auto rs = PrematureStandOn(c);
  const EncounterResult& g = For(rs, "G", "S");
  ASSERT_EQ(g.role, Role::kCrossingGiveWay);
  ASSERT_EQ(For(rs, "S", "G").role, Role::kCrossingStandOn);
  // G did nothing: delay fraction 1 -> x (1 - 0.5); turn penalty
  // 0.5 (30 - 0)/30 = 0.5 and speed penalty 0.5 both >= thresh 0.3 -> x 0.5
  // x 0.5 (Alg. 6 line 9). Compliance = S_safety x 0.5^3 = S_safety / 8.
  // Before: a further x 0.5 for hindrance = S_safety / 16.
  EXPECT_EQ(Find(g.penalties, "hindrance"), nullptr);
  EXPECT_NEAR(*g.compliance_pct, g.safety.score_pct / 8.0, 1e-9);
  const Penalty* why = Find(g.penalties, "no-hindrance");
  ASSERT_NE(why, nullptr);
  EXPECT_NE(why->why.find("not forced"), std::string::npos) << why->why;
  EXPECT_NE(why->why.find("4904 m"), std::string::npos) << why->why;
  // The stand-on vessel pays for her own turn: Alg. 10 with md 2, app 30:
  // 50 (15 - 2)/(30 - 2) = 23.21 points.
  const Penalty* course = Find(For(rs, "S", "G").penalties, "course-change");
  ASSERT_NE(course, nullptr);
  EXPECT_NEAR(course->value, 50.0 * 13.0 / 28.0, 1e-6);
}

// O north at 6 m/s from (0, 0). A from (-5000, 5000) east at 6 m/s: collision
// at (0, 5000) at t = 833.3 s, range sqrt(2) (5000 - 6 t); A is give-way to O
// (O on A's starboard bow) and never maneuvers. B from (6000, 6000) west at
// 6 m/s: collision at (0, 6000) at t = 1000 s; O is give-way to B from its
// detection at t = 292.9 s. O holds on until t = 728 s, when A is at
// sqrt(2) (5000 - 4368) = 893.8 m (inside the in-extremis range 926 m, the
// predicted CPA 0 m), and only then turns 60 deg to starboard, for B.
std::vector<Track> StandOnTurningForAnother(bool with_b) {
  Script o{.id = "O", .heading_deg = 0, .speed_mps = 6, .orders = {{728, 60.0, {}}}};
  Script a{.id = "A", .x_m = -5000, .y_m = 5000, .heading_deg = 90, .speed_mps = 6};
  Script b{.id = "B", .x_m = 6000, .y_m = 6000, .heading_deg = 270, .speed_mps = 6};
  std::vector<Track> out{Simulate(o, 2500), Simulate(a, 2500)};
  if (with_b) out.push_back(Simulate(b, 2500));
  return out;
}

TEST(Hindrance, AStandOnTurnForAnotherDutyIsNotChargedToTheGiveWayVessel) {
  const EvalConfig c = Issue13Config();
  const auto rs = EvaluateTracks(StandOnTurningForAnother(true), c);
  const EncounterResult& a = For(rs, "A", "O");
  ASSERT_EQ(a.role, Role::kCrossingGiveWay);
  ASSERT_EQ(For(rs, "O", "B").role, Role::kCrossingGiveWay);
  // A did nothing: S_safety / 8 as above (before: / 16 with hindrance).
  EXPECT_EQ(Find(a.penalties, "hindrance"), nullptr);
  EXPECT_NEAR(*a.compliance_pct, a.safety.score_pct / 8.0, 1e-9);
  const Penalty* why = Find(a.penalties, "no-hindrance");
  ASSERT_NE(why, nullptr);
  EXPECT_NE(why->why.find("crossing-give-way duty to B"), std::string::npos) << why->why;
  // O's own stand-on score is compensated for the same turn, for the same reason.
  const Penalty* comp = Find(For(rs, "O", "A").penalties, "other-obligation");
  ASSERT_NE(comp, nullptr);
  EXPECT_NE(comp->why.find("duty to B"), std::string::npos) << comp->why;
}

TEST(Hindrance, AForcedInExtremisTurnIsCharged) {
  // Without B, O's turn at 893.8 m (<= 926 m) with predicted CPA 0 m (< 1000 m)
  // was forced by A: A loses a further 50 %: S_safety / 16.
  const EvalConfig c = Issue13Config();
  const auto rs = EvaluateTracks(StandOnTurningForAnother(false), c);
  const EncounterResult& a = For(rs, "A", "O");
  const Penalty* h = Find(a.penalties, "hindrance");
  ASSERT_NE(h, nullptr);
  EXPECT_NE(h->why.find("in extremis"), std::string::npos) << h->why;
  EXPECT_NEAR(*a.compliance_pct, a.safety.score_pct / 16.0, 1e-9);
}

// Rule 17(a)(ii): the stand-on vessel may act by her maneuver alone once it
// is apparent that the give-way vessel is not taking appropriate action. G
// and S as in PrematureStandOn; S turns 30 deg to starboard (to 300) at
// t = 823 s, at range sqrt(2) (6000 - 6 x 823) = 1501.9 m: outside the
// in-extremis range (926 m) but within stand_on.may_act_range_m (1852 m,
// the ship preset's R_pref), predicted CPA 0 m (< R_min 1000 m). `g_slows`:
// G slows from 6 to 5 m/s at t = 500 s (0.1 m/s^2, done by t = 510 s), a
// detectable maneuver (1 m/s >= 0.2 m/s).
std::vector<EncounterResult> StandOnActsAlone(bool g_slows, const EvalConfig& c) {
  Script g{.id = "G", .heading_deg = 0, .speed_mps = 6};
  if (g_slows) g.orders = {{500, {}, 5.0}};
  Script s{.id = "S",
           .x_m = 6000,
           .y_m = 6000,
           .heading_deg = 270,
           .speed_mps = 6,
           .orders = {{823, 300.0, {}}}};
  return EvaluateTracks({Simulate(g, 2500), Simulate(s, 2500)}, c);
}

TEST(Rule17a2, AStandOnActingAloneForAGiveWayVesselThatDoesNothingIsCompensated) {
  const EvalConfig c = Issue13Config();
  ASSERT_EQ(c.stand_on.may_act_range_m, 1852.0);
  const auto rs = StandOnActsAlone(false, c);
  const EncounterResult& s = For(rs, "S", "G");
  ASSERT_EQ(s.role, Role::kCrossingStandOn);
  // No course-change deduction (before: 50 (30 - 2)/(30 - 2) = 50 points).
  EXPECT_EQ(Find(s.penalties, "course-change"), nullptr);
  const Penalty* note = Find(s.penalties, "give-way-not-acting");
  ASSERT_NE(note, nullptr);
  EXPECT_NE(note->why.find("maneuvered at 1502 m (<= 1852 m)"), std::string::npos) << note->why;
  EXPECT_NE(note->why.find("Rule 17(a)(ii)"), std::string::npos) << note->why;
  // Compliance is then the safety score alone (Alg. 9 line 2).
  EXPECT_NEAR(*s.compliance_pct, s.safety.score_pct, 1e-9);
  // G made S act alone: S_safety x 0.5 (delay) x 0.5 x 0.5 (non-apparent
  // turn and speed) x 0.5 (hindrance) = S_safety / 16, the same test on both
  // sides (before: S_safety / 8 and no hindrance).
  const EncounterResult& g = For(rs, "G", "S");
  const Penalty* h = Find(g.penalties, "hindrance");
  ASSERT_NE(h, nullptr);
  EXPECT_NE(h->why.find("Rule 17(a)(ii)"), std::string::npos) << h->why;
  EXPECT_NEAR(*g.compliance_pct, g.safety.score_pct / 16.0, 1e-9);
}

TEST(Rule17a2, NotWhileTheGiveWayVesselHasManeuvered) {
  // G slowed: at t = 823 G is near (0, 3000 + 5.5 x 10 + 5 x 313) =
  // (0, 4620), S at (1062, 6000): range sqrt(1062^2 + 1380^2) = 1741 m
  // (<= 1852), relative velocity (-6, -5), tau = (6372 + 6900)/61 = 217.6 s,
  // predicted CPA |(1062 - 1305.6, 1380 - 1088)| = 380 m (< 1000). Yet G has
  // acted, so S's turn is no Rule 17(a)(ii) action: the full course-change
  // deduction, 50 (30 - 2)/(30 - 2) = 50 points, and no hindrance for G.
  const EvalConfig c = Issue13Config();
  const auto rs = StandOnActsAlone(true, c);
  const EncounterResult& s = For(rs, "S", "G");
  ASSERT_EQ(s.role, Role::kCrossingStandOn);
  EXPECT_EQ(Find(s.penalties, "give-way-not-acting"), nullptr);
  EXPECT_EQ(Find(s.penalties, "in-extremis"), nullptr);
  const Penalty* course = Find(s.penalties, "course-change");
  ASSERT_NE(course, nullptr);
  EXPECT_NEAR(course->value, 50.0, 1e-9);
  const EncounterResult& g = For(rs, "G", "S");
  EXPECT_EQ(Find(g.penalties, "hindrance"), nullptr);
  const Penalty* why = Find(g.penalties, "no-hindrance");
  ASSERT_NE(why, nullptr);
  EXPECT_NE(why->why.find("not forced"), std::string::npos) << why->why;
}

// G as in StandOnActsAlone(false) but settling its heading at t = 300 s to
// `g_heading_deg` (0.001 deg: a waypoint pilot trimming a heading rounded in
// the input; 3 deg: a small real turn).
std::vector<EncounterResult> GiveWayTrims(double g_heading_deg, const EvalConfig& c) {
  Script g{.id = "G", .heading_deg = 0, .speed_mps = 6, .orders = {{300, g_heading_deg, {}}}};
  Script s{.id = "S",
           .x_m = 6000,
           .y_m = 6000,
           .heading_deg = 270,
           .speed_mps = 6,
           .orders = {{823, 300.0, {}}}};
  return EvaluateTracks({Simulate(g, 2500), Simulate(s, 2500)}, c);
}

TEST(Rule17a2, AGiveWayHeadingTrimOfAThousandthOfADegreeIsNoAction) {
  // give_way_min_turn_deg is 0 (Alg. 7's default), but what the stand-on
  // vessel can tell is a turn above max(0, stand_on_min_turn_deg = 2) deg:
  // G's 0.001 deg trim is no maneuver, so S's turn at 1502 m (<= 1852 m,
  // predicted CPA ~0 < R_min 1000 m) is compensated, and G is charged
  // hindrance, exactly as when G does nothing at all.
  const EvalConfig c = Issue13Config();
  ASSERT_EQ(c.maneuver.give_way_min_turn_deg, 0.0);
  ASSERT_EQ(c.maneuver.stand_on_min_turn_deg, 2.0);
  EXPECT_EQ(GiveWayActionVisibleDeg(c), 2.0);
  const auto rs = GiveWayTrims(0.001, c);
  const EncounterResult& s = For(rs, "S", "G");
  EXPECT_EQ(Find(s.penalties, "course-change"), nullptr);
  EXPECT_NE(Find(s.penalties, "give-way-not-acting"), nullptr);
  EXPECT_NE(Find(For(rs, "G", "S").penalties, "hindrance"), nullptr);
}

TEST(Rule17a2, AGiveWayTurnAboveTheStandOnThresholdIsAction) {
  // A 3 deg turn (> 2 deg) at t = 300 s, before S acts at 823 s: G has acted,
  // so S's turn is a stand-on course change, 50 (30 - 2)/(30 - 2) = 50 points,
  // and G is not charged hindrance.
  const EvalConfig c = Issue13Config();
  const auto rs = GiveWayTrims(3.0, c);
  const Penalty* course = Find(For(rs, "S", "G").penalties, "course-change");
  ASSERT_NE(course, nullptr);
  EXPECT_NEAR(course->value, 50.0, 1e-9);
  EXPECT_EQ(Find(For(rs, "G", "S").penalties, "hindrance"), nullptr);
}

TEST(Rule17a2, ZeroMayActRangeLeavesOnlyInExtremis) {
  // may_act_range_m = 0: the turn at 1502 m is charged as before (50 points).
  EvalConfig c = Issue13Config();
  c.stand_on.may_act_range_m = 0.0;
  const auto rs = StandOnActsAlone(false, c);
  const Penalty* course = Find(For(rs, "S", "G").penalties, "course-change");
  ASSERT_NE(course, nullptr);
  EXPECT_NEAR(course->value, 50.0, 1e-9);
  EXPECT_EQ(Find(For(rs, "G", "S").penalties, "hindrance"), nullptr);
}

// ---------------------------------------------------------------- item 2
// Alg. 7 judges the course deviation: a 4 deg port wobble followed by a
// 40 deg starboard turn is a 40 deg starboard turn.

// Head-on: own north at 6 m/s from (0, 0), target south at 6 m/s from
// (0, 9000): range 9000 - 12 t, detection (6000 m) at t = 250 s. Own wobbles
// to 356 at t = 255 s (1.3 s at 3 deg/s), then at t = 265 s turns to 040
// (44 deg at 3 deg/s, 14.7 s); the target turns to 220 at t = 255 s.
std::vector<EncounterResult> WobbleThenTurn(double wobble_deg) {
  Script own{.id = "own",
             .heading_deg = 0,
             .speed_mps = 6,
             .orders = {{255, wobble_deg, {}}, {265, 40.0, {}}}};
  Script tgt{
      .id = "tgt", .y_m = 9000, .heading_deg = 180, .speed_mps = 6, .orders = {{255, 220.0, {}}}};
  return EvaluateTracks({Simulate(own, 1500), Simulate(tgt, 1500)}, Issue13Config());
}

TEST(JudgedTurn, APortWobbleBeforeALargeStarboardTurnIsAStarboardTurn) {
  const auto rs = WobbleThenTurn(356.0);
  const EncounterResult& own = For(rs, "own", "tgt");
  ASSERT_EQ(own.role, Role::kHeadOn);
  ASSERT_EQ(own.maneuver.turns.size(), 2u);  // -4 deg, then +44 deg
  EXPECT_NEAR(own.maneuver.turns[0].change_deg, -4.0, 1e-9);
  // The deviation from 000 at rule entry peaks at +40 deg (to starboard).
  EXPECT_NEAR(own.maneuver.max_deviation_deg, 40.0, 1e-9);
  EXPECT_NEAR(JudgedTurnDeg(own.maneuver), 40.0, 1e-9);
  // Before: judged as the first turn's direction, 4 deg to port: non-starboard
  // x 0.5 and non-apparent 0.5 (30 - 4)/30 = 0.433: 28.33 % of the rest.
  EXPECT_EQ(Find(own.penalties, "non-starboard-turn"), nullptr);
  EXPECT_EQ(Find(own.penalties, "non-apparent-turn"), nullptr);
  // What remains is Alg. 5 and Eq. 13. The first change (the wobble) is at
  // t = 255 s, range 9000 - 12 x 255 = 5940 m: delay 50 (6000 - 5940) /
  // (6000 - r_cpa) percent. (The wobble counts as the start of the
  // maneuver; a wobble below the input's noise would not, item 3.)
  ASSERT_TRUE(own.maneuver.r_maneuver_m.has_value());
  EXPECT_NEAR(*own.maneuver.r_maneuver_m, 5940.0, 1e-6);
  const Penalty* delay = Find(own.penalties, "delayed-action");
  ASSERT_NE(delay, nullptr);
  EXPECT_NEAR(delay->value, 50.0 * 60.0 / (6000.0 - own.r_cpa_m), 1e-6);
  const Penalty* pose = Find(own.penalties, "head-on-pose");
  const double pose_factor = pose == nullptr ? 1.0 : 1.0 - pose->value / 100.0;
  EXPECT_NEAR(*own.compliance_pct, 100.0 * (1.0 - delay->value / 100.0) * pose_factor, 1e-9);
  EXPECT_GT(*own.compliance_pct, 95.0);
}

TEST(JudgedTurn, TheSignOfTheLargestDeviationDecides) {
  // A deviation of -35 deg (port) after a +10 deg starboard start is a port turn.
  ManeuverSummary m;
  m.turns = {Turn{100, 105, 10.0, 5000}, Turn{110, 125, -45.0, 4800}};
  m.max_deviation_deg = -35.0;
  EXPECT_NEAR(JudgedTurnDeg(m), -35.0, 1e-12);
}

// ---------------------------------------------------------------- item 3
// Noise is not a maneuver: AIS input is measured above its noise floor
// (docs/ais-noise.md), exact input as sharply as before.

// Own north at 6 m/s from (0, 0), one report every 10 s (AIS-like); a
// contact 3000 m ahead, still. `headings` overrides own's heading at times.
Track Reports(const std::vector<std::pair<double, double>>& headings) {
  Track own(VesselInfo{.id = "own"}, 60.0);
  for (int k = 0; k <= 30; ++k) {
    const double t = 10.0 * k;
    double h = 0.0;
    for (const auto& [tt, hh] : headings)
      if (tt == t) h = hh;
    own.Append(testing::At(t, 0.0, 6.0 * t, h, 6.0));
  }
  return own;
}
Track StillContact() {
  Track c(VesselInfo{.id = "c"}, 60.0);
  for (int k = 0; k <= 30; ++k) c.Append(testing::At(10.0 * k, 0, 3000, 180, 0));
  return c;
}

TEST(Noise, ASingleReportSpikeDoesNotPersistAndIsNotAManeuver) {
  // One report 8 deg to port at t = 100, back to 000 at t = 110.
  const Track own = Reports({{100.0, 352.0}});
  EvalConfig exact = Issue13Config();
  // Exact input: the spike is the maneuver. dev 0 at t = 90, -8 at t = 100;
  // Delta theta_md 0: t_maneuver = 90 (the crossing of 0 starts there).
  const ManeuverSummary sharp = MeasureManeuver(own, StillContact(), 0, 300, 0.0, exact);
  ASSERT_TRUE(sharp.t_maneuver_s);
  EXPECT_NEAR(*sharp.t_maneuver_s, 90.0, 1e-9);
  EXPECT_NEAR(sharp.max_deviation_deg, -8.0, 1e-9);
  // AIS input (persist 30 s, noise 5 deg): the -8 at t = 100 is followed by 0
  // at t = 110, inside [100, 130]: it holds 0 s. No maneuver, no deviation.
  const EvalConfig ais = ForAisInput(exact);
  const ManeuverSummary m =
      MeasureManeuver(own, StillContact(), 0, 300, ais.maneuver.give_way_min_turn_deg, ais);
  EXPECT_FALSE(m.t_maneuver_s);
  EXPECT_NEAR(m.max_deviation_deg, 0.0, 1e-12);
  EXPECT_TRUE(m.turns.empty());
}

TEST(Noise, AThreeDegreeWobbleIsBelowTheAisNoiseFloor) {
  // 3 deg to port from t = 100 to 140 (five reports), then back: it persists,
  // but 3 <= 5 deg (ais.heading_noise_deg) and < the minimum listed turn 5.
  const Track own = Reports({{100, 357}, {110, 357}, {120, 357}, {130, 357}, {140, 357}});
  const EvalConfig ais = ForAisInput(Issue13Config());
  EXPECT_NEAR(ais.maneuver.give_way_min_turn_deg, 5.0, 1e-12);
  EXPECT_NEAR(ais.maneuver.turn_min_step_deg, 5.0, 1e-12);
  const ManeuverSummary m =
      MeasureManeuver(own, StillContact(), 0, 300, ais.maneuver.give_way_min_turn_deg, ais);
  EXPECT_FALSE(m.t_maneuver_s);
  EXPECT_TRUE(m.turns.empty());
  // Exact input keeps today's sharpness: a 3 deg port turn (3 >= turn_min_step 3)
  // at 0.3 deg/s (>= 0.2), and the first change at t = 90.
  const ManeuverSummary sharp = MeasureManeuver(own, StillContact(), 0, 300, 0.0, Issue13Config());
  ASSERT_TRUE(sharp.t_maneuver_s);
  EXPECT_NEAR(*sharp.t_maneuver_s, 90.0, 1e-9);
  ASSERT_FALSE(sharp.turns.empty());
  EXPECT_NEAR(sharp.turns.front().change_deg, -3.0, 1e-9);
}

TEST(Noise, AHeldTurnAboveTheNoiseCountsFromWhereItCrossedTheFloor) {
  // 20 deg to starboard from t = 150 on (held to the end). Held deviation at
  // t = 150: 20 (every later report is 20). Crossing of 5 deg between t = 140
  // (0) and 150 (20): 140 + 10 x 5/20 = 142.5 s; range 3000 - 6 x 142.5 = 2145 m.
  std::vector<std::pair<double, double>> h;
  for (int k = 15; k <= 30; ++k) h.emplace_back(10.0 * k, 20.0);
  const Track own = Reports(h);
  const EvalConfig ais = ForAisInput(Issue13Config());
  const ManeuverSummary m =
      MeasureManeuver(own, StillContact(), 0, 300, ais.maneuver.give_way_min_turn_deg, ais);
  ASSERT_TRUE(m.t_maneuver_s);
  EXPECT_NEAR(*m.t_maneuver_s, 142.5, 1e-9);
  EXPECT_NEAR(*m.r_maneuver_m, 2145.0, 1e-6);
  EXPECT_NEAR(m.max_deviation_deg, 20.0, 1e-12);
}

TEST(Noise, SpeedChangesBelowTheAisNoiseFloorAreNotManeuvers) {
  // 0.4 m/s slower from t = 100 on: above Delta v_md 0.2 (exact: a maneuver
  // at 90 + 10 x 0.2/0.4 = 95 s), below ais.speed_noise_mps 0.5 (AIS: none).
  Track own(VesselInfo{.id = "own"}, 60.0);
  for (int k = 0; k <= 30; ++k) {
    const double t = 10.0 * k;
    own.Append(testing::At(t, 0.0, 6.0 * t, 0.0, t >= 100 ? 5.6 : 6.0));
  }
  const ManeuverSummary sharp = MeasureManeuver(own, StillContact(), 0, 300, 0.0, Issue13Config());
  ASSERT_TRUE(sharp.t_maneuver_s);
  EXPECT_NEAR(*sharp.t_maneuver_s, 95.0, 1e-9);
  const EvalConfig ais = ForAisInput(Issue13Config());
  EXPECT_FALSE(MeasureManeuver(own, StillContact(), 0, 300, 5.0, ais).t_maneuver_s);
}

// ---------------------------------------------------------------- item 5
TEST(PaperDefaults, Algorithm11AppliesBothSpeedTermsOnceEitherIsDetectable) {
  // Stand-on at 5 m/s speeds up 0.15 m/s (below Delta v_md 0.2 on its own)
  // and later slows by 1.0 m/s. Alg. 11: Delta v_max = max(0.15, 1.0) >= 0.2,
  // so R = 100 (5 / 5.15)^2 - 50 (1.0 / 5) = 94.2596 - 10 = 84.2596.
  // Before: the speed-up term was gated alone: 100 - 10 = 90.
  EncounterFacts f = Facts(Role::kCrossingStandOn);
  f.own.t_maneuver_s = 100.0;
  f.own.v_max_mps = 5.15;
  f.own.v_min_mps = 4.0;
  const EvalConfig c = Issue13Config();
  EXPECT_NEAR(*ScoreRule(f, c).compliance_pct, 100.0 * std::pow(5.0 / 5.15, 2) - 10.0, 1e-9);
  EXPECT_NEAR(*ScoreRule(f, c).compliance_pct, 84.2596, 1e-4);
  EvalConfig gated = c;
  gated.stand_on.speed_terms_gated_separately = true;
  EXPECT_NEAR(*ScoreRule(f, gated).compliance_pct, 90.0, 1e-9);
}

TEST(PaperDefaults, APortTurnIntoPassingAheadIsChargedOnce) {
  // Crossing give-way turned 40 deg to port at detection and crossed ahead
  // (alpha_cpa 10 deg, inside (-80, 165)): no delay (acted at r_detect), the
  // turn is apparent (40 > 30). Alg. 15: pass-ahead x 0.5 = 50.
  // Before: the port-turn penalty stacked: 25.
  EncounterFacts f = Facts(Role::kCrossingGiveWay);
  f.pose_cpa = {10.0, 300.0};
  f.own.t_maneuver_s = 100.0;
  f.own.r_maneuver_m = 6000.0;
  f.own.max_deviation_deg = -40.0;
  f.own.turns = {Turn{100.0, 115.0, -40.0, 6000.0}};
  const EvalConfig c = Issue13Config();
  const RuleScore s = ScoreRule(f, c);
  EXPECT_NEAR(*s.compliance_pct, 50.0, 1e-9);
  ASSERT_NE(Find(s.penalties, "port-turn-in-pass-ahead"), nullptr);
  EXPECT_EQ(Find(s.penalties, "give-way-port-turn"), nullptr);
  EvalConfig stack = c;
  stack.crossing.port_turn_stacks_on_pass_ahead = true;
  EXPECT_NEAR(*ScoreRule(f, stack).compliance_pct, 25.0, 1e-9);
  // Passing astern after a port turn (alpha_cpa -135) is still the port-turn fault: 50.
  f.pose_cpa = {-135.0, 270.0};
  EXPECT_NEAR(*ScoreRule(f, c).compliance_pct, 50.0, 1e-9);
  ASSERT_NE(Find(ScoreRule(f, c).penalties, "give-way-port-turn"), nullptr);
}

TEST(PaperDefaults, NoDelayPenaltyWhenNoManeuverIsRequired) {
  // Overtaking 2500 m abeam (predicted CPA at rule entry 2500 >= R_pref 2000,
  // and so it passed) without maneuvering: Sect. 4.4 asks for action "if a maneuver is
  // required": 100. Before: delay x 0.5, turn x 0.5, speed x 0.5 = 12.5.
  EncounterFacts f = Facts(Role::kOvertaking);
  f.predicted_cpa0_m = 2500.0;
  f.r_cpa_m = 2500.0;
  const EvalConfig c = Issue13Config();
  const RuleScore s = ScoreRule(f, c);
  EXPECT_NEAR(*s.compliance_pct, 100.0, 1e-9);
  const Penalty* note = Find(s.penalties, "maneuver-not-required");
  ASSERT_NE(note, nullptr);
  EXPECT_NE(note->why.find("2500 m >= R_pref 2000 m, and passed at 2500 m"), std::string::npos)
      << note->why;
  EvalConfig strict = c;
  strict.give_way.exempt_clear_passing = false;
  EXPECT_NEAR(*ScoreRule(f, strict).compliance_pct, 12.5, 1e-9);
  // Predicted 1999 m (< R_pref): a maneuver is required: 12.5.
  f.predicted_cpa0_m = 1999.0;
  EXPECT_NEAR(*ScoreRule(f, c).compliance_pct, 12.5, 1e-9);
  // Predicted 2500 m but passed at 1500 m (own sped up, say): the pass was
  // not clear, so a maneuver was required after all: safety x 12.5 %, here
  // with safety 100 (left as set) 12.5.
  f.predicted_cpa0_m = 2500.0;
  f.r_cpa_m = 1500.0;
  EXPECT_NEAR(*ScoreRule(f, c).compliance_pct, 12.5, 1e-9);
}

TEST(PaperDefaults, AHeadOnPassingClearNeedsNoTurnButAPortTurnIsStillWrong) {
  // Head-on passing port to port (alpha -90, beta 270: pose factor 1) with a
  // predicted CPA at entry of 2500 m: holding course costs nothing.
  EncounterFacts f = Facts(Role::kHeadOn);
  f.pose_cpa = {-90.0, 270.0};
  f.predicted_cpa0_m = 2500.0;
  const EvalConfig c = Issue13Config();
  EXPECT_NEAR(*ScoreRule(f, c).compliance_pct, 100.0, 1e-9);
  // A 10 deg port turn there is not the alteration to starboard of Rule 14:
  // non-starboard x 0.5 = 50 (delay and non-apparent exempt).
  f.own.t_maneuver_s = 100.0;
  f.own.r_maneuver_m = 6000.0;
  f.own.max_deviation_deg = -10.0;
  f.own.turns = {Turn{100.0, 104.0, -10.0, 6000.0}};
  EXPECT_NEAR(*ScoreRule(f, c).compliance_pct, 50.0, 1e-9);
}

}  // namespace
}  // namespace roadtest::evaluator
