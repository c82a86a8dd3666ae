// Rule evaluators (Alg. 4-15) on hand-made facts: every expected score is
// computed by hand from the algorithm, with the arithmetic beside it.
#include "evaluator/rules.h"

#include <gtest/gtest.h>

namespace roadtest::evaluator {
namespace {

constexpr double kTol = 1e-6;

// Facts for a vessel that detected at 5556 m and acted at once, passing with
// full safety; tests change what they exercise.
EncounterFacts Facts(Role role) {
  EncounterFacts f;
  f.role = role;
  f.r_detect_m = 5556.0;
  f.r_cpa_m = 2000.0;
  f.t_cpa_s = 600.0;
  f.pose_cpa = {-135.0, 270.0};
  f.safety.score_pct = 100.0;
  f.safety.why = "range at CPA 2000 m: range score 100.0 %";
  f.own.v0_mps = f.own.v_min_mps = f.own.v_max_mps = 6.0;
  return f;
}

void Turned(EncounterFacts* f, double deg, double r_m) {
  f->own.t_maneuver_s = 100.0;
  f->own.r_maneuver_m = r_m;
  f->own.maneuver_is_turn = true;
  f->own.max_deviation_deg = deg;
  f->own.turns = {Turn{100.0, 120.0, deg, r_m}};
  f->own.largest_turn_deg = std::abs(deg);
  f->own.largest_turn_signed_deg = deg;
}

const Penalty* Find(const RuleScore& s, const std::string& id) {
  for (const auto& p : s.penalties)
    if (p.id == id) return &p;
  return nullptr;
}

TEST(PenaltyFunctions, DelayIsNormalisedBetweenDetectionAndCpa) {
  // Alg. 5: (5556 - 4000) / (5556 - 1852) = 1556 / 3704 = 0.4200864
  EXPECT_NEAR(DelayFraction(5556, 4000, 1852, RampShape::kLinear), 0.4200864, 1e-6);
  // quadratic: 0.4200864^2 = 0.1764726
  EXPECT_NEAR(DelayFraction(5556, 4000, 1852, RampShape::kQuadratic), 0.1764726, 1e-6);
  // no maneuver before CPA: full penalty
  EXPECT_EQ(DelayFraction(5556, std::nullopt, 1852, RampShape::kLinear), 1.0);
  // r_maneuver = min(r_maneuver, r_detect) (Alg. 5 line 4): no delay
  EXPECT_EQ(DelayFraction(5556, 6000, 1852, RampShape::kLinear), 0.0);
}

TEST(PenaltyFunctions, NonApparentTurnIsLinearBelowThirtyDegrees) {
  // Alg. 7: 0.5 * (30 - 12) / (30 - 0) = 0.3
  EXPECT_NEAR(NonApparentTurnPenalty(12, 30, 0, 50, RampShape::kLinear), 0.3, kTol);
  // with md 2: 0.5 * 18 / 28 = 0.3214286
  EXPECT_NEAR(NonApparentTurnPenalty(12, 30, 2, 50, RampShape::kLinear), 0.3214286, 1e-6);
  // quadratic: 0.5 * (18/30)^2 = 0.18
  EXPECT_NEAR(NonApparentTurnPenalty(12, 30, 0, 50, RampShape::kQuadratic), 0.18, kTol);
  EXPECT_EQ(NonApparentTurnPenalty(31, 30, 0, 50, RampShape::kLinear), 0.0);
  EXPECT_NEAR(NonApparentTurnPenalty(0, 30, 0, 50, RampShape::kLinear), 0.5, kTol);
}

TEST(PenaltyFunctions, NonApparentSpeedIsRelativeToInitialSpeed) {
  // Alg. 8: dv = (10 - 8) / 10 = 0.2; 0.5 * (0.5 - 0.2) / 0.5 = 0.3
  EXPECT_NEAR(NonApparentSpeedPenalty(10, 8, 50, 50), 0.3, kTol);
  EXPECT_EQ(NonApparentSpeedPenalty(10, 5, 50, 50), 0.0);  // halved: apparent
  EXPECT_NEAR(NonApparentSpeedPenalty(10, 10, 50, 50), 0.5, kTol);
}

TEST(PenaltyFunctions, StandOnCourseChangeFollowsFigure9) {
  // Alg. 10: 50 * (15 - 2) / (30 - 2) = 50 * 13 / 28 = 23.2142857
  EXPECT_NEAR(CourseChangeDeduction(15, 2, 30, 50, RampShape::kLinear), 23.2142857, 1e-6);
  // quadratic: 50 * (13/28)^2 = 10.7780612
  EXPECT_NEAR(CourseChangeDeduction(15, 2, 30, 50, RampShape::kQuadratic), 10.7780612, 1e-6);
  EXPECT_EQ(CourseChangeDeduction(1.9, 2, 30, 50, RampShape::kLinear), 0.0);
  EXPECT_EQ(CourseChangeDeduction(31, 2, 30, 50, RampShape::kLinear), 50.0);
}

TEST(StandOn, HoldingCourseAndSpeedLosesNothing) {
  // Alg. 9 with safety 100 % and no maneuver: R = 100.
  const RuleScore s = ScoreRule(Facts(Role::kCrossingStandOn), EvalConfig{});
  ASSERT_TRUE(s.compliance_pct);
  EXPECT_NEAR(*s.compliance_pct, 100.0, kTol);
  EXPECT_TRUE(s.penalties.empty());
}

TEST(StandOn, FifteenDegreeTurnLosesWhatAlgorithm10Says) {
  // 100 - 50 * (15 - 2) / (30 - 2) = 100 - 23.2142857 = 76.7857143
  EncounterFacts f = Facts(Role::kOvertaken);
  Turned(&f, 15.0, 3000.0);
  f.predicted_cpa_at_maneuver_m = 2000.0;
  const RuleScore s = ScoreRule(f, EvalConfig{});
  EXPECT_NEAR(*s.compliance_pct, 76.7857143, 1e-6);
  const Penalty* p = Find(s, "course-change");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->why,
            "stand-on changed course by up to 15.0 deg to starboard (detectable above 2 deg, full "
            "penalty at 30 deg): "
            "course-change deduction 23.2 points");
}

TEST(StandOn, SpeedChangesArePenalisedBothWays) {
  // Slowing 10 -> 8 m/s: 100 - 50 * 2 / 10 = 90 (Alg. 11 line 14).
  EncounterFacts slow = Facts(Role::kCrossingStandOn);
  slow.own.v0_mps = 10.0;
  slow.own.v_min_mps = 8.0;
  slow.own.v_max_mps = 10.0;
  slow.own.t_maneuver_s = 50.0;
  slow.own.r_maneuver_m = 4000.0;
  EXPECT_NEAR(*ScoreRule(slow, EvalConfig{}).compliance_pct, 90.0, kTol);
  // Speeding up 10 -> 12.5 m/s: 100 * (10 / 12.5)^2 = 64 (line 13).
  EncounterFacts fast = slow;
  fast.own.v_min_mps = 10.0;
  fast.own.v_max_mps = 12.5;
  EXPECT_NEAR(*ScoreRule(fast, EvalConfig{}).compliance_pct, 64.0, kTol);
}

TEST(StandOn, InExtremisManeuverIsCompensated) {
  // Turned 40 deg at 500 m (<= 926 m) with predicted CPA 100 m (< R_min): no
  // course penalty; safety 100 -> 100, and a note says why.
  EncounterFacts f = Facts(Role::kOvertaken);
  Turned(&f, 40.0, 500.0);
  f.predicted_cpa_at_maneuver_m = 100.0;
  const RuleScore s = ScoreRule(f, EvalConfig{});
  EXPECT_NEAR(*s.compliance_pct, 100.0, kTol);
  ASSERT_NE(Find(s, "in-extremis"), nullptr);
  EXPECT_EQ(Find(s, "course-change"), nullptr);
}

TEST(StandOn, PortTurnForPortContactBreaksRule17c) {
  // 20 deg to port: 100 - 50 * 18 / 28 = 67.8571429; x (1 - 0.5) = 33.9285714
  EncounterFacts f = Facts(Role::kCrossingStandOn);
  Turned(&f, -20.0, 3000.0);
  f.predicted_cpa_at_maneuver_m = 50.0;
  f.contact_to_port_at_maneuver = true;
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 33.9285714, 1e-6);
  // The same turn by an overtaken vessel is not a Rule 17(c) case: 67.8571429.
  f.role = Role::kOvertaken;
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 67.8571429, 1e-6);
}

TEST(StandOn, AnotherObligationCompensatesCourseChange) {
  // Stand-on to this contact, give-way to another: the 15 deg turn is not
  // penalised (Alg. 9 line 6) and the report says why.
  EncounterFacts f = Facts(Role::kCrossingStandOn);
  Turned(&f, 15.0, 3000.0);
  f.other_obligation = "crossing-give-way duty to B from t=10 s";
  const RuleScore s = ScoreRule(f, EvalConfig{});
  EXPECT_NEAR(*s.compliance_pct, 100.0, kTol);
  ASSERT_NE(Find(s, "other-obligation"), nullptr);
  EXPECT_EQ(Find(s, "other-obligation")->why,
            "course and speed penalties compensated: crossing-give-way duty to B from t=10 s");
}

TEST(GiveWay, EarlyLargeStarboardTurnAsternScoresFull) {
  // Turn 40 deg at detection, alpha_cpa -135 (astern): no deduction.
  EncounterFacts f = Facts(Role::kCrossingGiveWay);
  Turned(&f, 40.0, 5556.0);
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 100.0, kTol);
}

TEST(GiveWay, TwelveDegreeTurnIsNotReadilyApparent) {
  // Alg. 7: p_turn = 0.5 * 18 / 30 = 0.3, not below thresh 0.3, and no
  // slow-down (p_speed = 0.5): Alg. 6 applies both: 100 * 0.7 * 0.5 = 35.
  EncounterFacts f = Facts(Role::kCrossingGiveWay);
  Turned(&f, 12.0, 5556.0);
  const RuleScore s = ScoreRule(f, EvalConfig{});
  EXPECT_NEAR(*s.compliance_pct, 35.0, kTol);
  ASSERT_NE(Find(s, "non-apparent-turn"), nullptr);
  EXPECT_EQ(Find(s, "non-apparent-turn")->why,
            "turned 12.0 deg to starboard at 5556 m; 30 deg is readily apparent: non-apparent turn "
            "penalty 30.0 %");
  // 13 deg: p_turn = 0.5 * 17 / 30 = 0.2833333 < 0.3: only the turn counts:
  // 100 * (1 - 0.2833333) = 71.6666667.
  Turned(&f, 13.0, 5556.0);
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 71.6666667, 1e-6);
}

TEST(GiveWay, ApparentSlowDownAloneSuffices) {
  // No turn, slowed 6 -> 3 m/s (50 %): p_speed = 0 < thresh: no deduction.
  EncounterFacts f = Facts(Role::kCrossingGiveWay);
  f.own.t_maneuver_s = 10.0;
  f.own.r_maneuver_m = 5556.0;
  f.own.v_min_mps = 3.0;
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 100.0, kTol);
}

TEST(GiveWay, LateActionAndSafetyAreFactors) {
  // Safety 80 %: x 0.8. Maneuver at 4000 m, CPA 2000 m: delay fraction
  // 1556 / 3556 = 0.4375703, penalty 0.5 * 0.4375703 = 0.2187852.
  // R = 100 * 0.8 * (1 - 0.2187852) = 62.4971879
  EncounterFacts f = Facts(Role::kOvertaking);
  f.safety.score_pct = 80.0;
  Turned(&f, 45.0, 4000.0);
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 62.4971879, 1e-6);
}

TEST(GiveWay, NoManeuverIsPenalisedForDelayAndApparentness) {
  // Delay 50 %, turn 50 % and speed 50 %: 100 * 0.5 * 0.5 * 0.5 = 12.5
  EXPECT_NEAR(*ScoreRule(Facts(Role::kCrossingGiveWay), EvalConfig{}).compliance_pct, 12.5, kTol);
}

TEST(GiveWay, CrossingAheadOfStandOnIsPenalised) {
  // alpha_cpa = 10 lies in (-80, 165): x 0.5 -> 50.
  EncounterFacts f = Facts(Role::kCrossingGiveWay);
  Turned(&f, 40.0, 5556.0);
  f.pose_cpa.alpha_deg = 10.0;
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 50.0, kTol);
  // -80 and 165 themselves are outside the open window.
  f.pose_cpa.alpha_deg = -80.0;
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 100.0, kTol);
}

TEST(GiveWay, HindranceOfStandOnIsPenalised) {
  EncounterFacts f = Facts(Role::kCrossingGiveWay);
  Turned(&f, 40.0, 5556.0);
  f.hindrance_t_s = 300.0;
  f.hindrance_predicted_cpa_m = 200.0;
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 50.0, kTol);  // x (1 - 0.5)
}

TEST(GiveWay, StationaryVesselGetsNoManeuverPenalties) {
  EncounterFacts f = Facts(Role::kCrossingGiveWay);
  f.own.stationary = true;
  f.own.v0_mps = 0.0;
  const RuleScore s = ScoreRule(f, EvalConfig{});
  EXPECT_NEAR(*s.compliance_pct, 100.0, kTol);
  ASSERT_NE(Find(s, "stationary"), nullptr);
}

TEST(Overtaking, BowCrossingAndBecomingCrossingArePenalised) {
  EncounterFacts f = Facts(Role::kOvertaking);
  Turned(&f, 40.0, 5556.0);
  f.bow_cross_range_m = 500.0;  // < 1852 m: x 0.5
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 50.0, kTol);
  f.bow_cross_range_m = 2000.0;  // beyond the range: no penalty
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 100.0, kTol);
  f.became_crossing_t_s = 400.0;  // a failure: x (1 - 1.0) = 0
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 0.0, kTol);
}

TEST(HeadOn, StarboardTurnPassingPortToPortScoresFull) {
  // Eq. 13 at alpha -90, beta 270: ((-1-1)/2)^2 * ((-1-1)/2)^2 = 1.
  EncounterFacts f = Facts(Role::kHeadOn);
  Turned(&f, 40.0, 5556.0);
  f.pose_cpa = {-90.0, 270.0};
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 100.0, kTol);
}

TEST(HeadOn, PoseFactorFollowsEquation13) {
  // sin(-60) = sin(300) = -0.8660254; ((-0.8660254 - 1)/2)^2 = 0.8705127;
  // product 0.8705127^2 = 0.7577924 -> 75.77924 %.
  EncounterFacts f = Facts(Role::kHeadOn);
  Turned(&f, 40.0, 5556.0);
  f.pose_cpa = {-60.0, 300.0};
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 75.77924, 1e-4);
}

TEST(HeadOn, PortTurnIsNonStarboard) {
  // 40 deg to port, port-to-port pose anyway: x 0.5 -> 50.
  EncounterFacts f = Facts(Role::kHeadOn);
  Turned(&f, -40.0, 5556.0);
  f.pose_cpa = {-90.0, 270.0};
  const RuleScore s = ScoreRule(f, EvalConfig{});
  EXPECT_NEAR(*s.compliance_pct, 50.0, kTol);
  EXPECT_EQ(Find(s, "non-starboard-turn")->why,
            "turned 40.0 deg to port at 5556 m: Rule 14 requires an alteration to starboard: "
            "non-starboard penalty "
            "50.0 %");
}

TEST(HeadOn, SpeedAloneDoesNotSatisfyRule14) {
  // Slowed by half but no turn: non-starboard 0.5, delay 0 (maneuvered at
  // detection), non-apparent turn 0.5 (course only): 100 * 0.5 * 0.5 = 25.
  EncounterFacts f = Facts(Role::kHeadOn);
  f.own.t_maneuver_s = 10.0;
  f.own.r_maneuver_m = 5556.0;
  f.own.v_min_mps = 3.0;
  f.pose_cpa = {-90.0, 270.0};
  EXPECT_NEAR(*ScoreRule(f, EvalConfig{}).compliance_pct, 25.0, kTol);
}

TEST(NoRule, HasNoComplianceScore) {
  EXPECT_FALSE(ScoreRule(Facts(Role::kNone), EvalConfig{}).compliance_pct.has_value());
}

}  // namespace
}  // namespace roadtest::evaluator
