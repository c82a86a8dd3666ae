// Maneuver measurement (maneuver.h; paper Sect. 4.2-4.5, Alg. 7, 8, 10, 11):
// confirms on hand-made tracks that MeasureManeuver reports course0 and v0 at
// detection, the stationary flag, the first maneuver (turn beyond the minimum
// detectable turn or speed change beyond the minimum detectable change, with
// its sub-sample time and range), the signed maximum deviation wrapped across
// north, v_min/v_max before CPA only, and the turn segmentation (rate
// threshold, settle-time merging, noise dropping) with each turn's change and
// range at its start; and that JudgedTurnDeg judges one turn by the larger of
// the deviation and the turn, several turns by the largest turn in the
// direction of the first (docs/scoring.md 6.1). Every expected value is worked
// out by hand beside its assertion.
#include "evaluator/maneuver.h"

#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tests/eval/synthetic.h"

namespace roadtest::evaluator {
namespace {

using testing::Script;
using testing::Simulate;

constexpr double kTol = 1e-9;

// Own on the y axis at 5 m/s: position (0, 5 t) whatever the heading, so the
// range to Contact() is 2000 - 5 t. MeasureManeuver takes heading and speed
// from the samples and uses positions only for ranges.
Track Own(const std::vector<std::pair<double, double>>& t_heading) {
  Track tr(VesselInfo{.id = "own"});
  for (const auto& [t, h] : t_heading) tr.Append(testing::At(t, 0.0, 5.0 * t, h, 5.0));
  return tr;
}

// A contact lying still at (0, 2000), one sample a second up to t = 1000.
Track Contact() { return Simulate(Script{.id = "contact", .y_m = 2000, .speed_mps = 0}, 1000); }

// The headings of the segmentation track (5 s samples unless a jump):
//   t   0   5  10  15  20  25  30  35  40  45    50  55  60  65  70
//   h   0   0   0   5  10  10  15  15  15  15.5  15  15  17  15  15
//   t 100 105 110 130 135 140 145 150 160 170
//   h  15   0 345 345 355 355 355  20  20  90
// Turn A: 10-30 (+5, +5, steady 5 s, +5: the pause is below 10 s, merged), +15.
// Drift 40-50: 0.5 deg in 5 s = 0.1 deg/s < 0.2: not turning.
// Noise 55-65: +2 then -2 (rate 0.4, opposite directions: two runs), each below 3 deg.
// Turn B: 100-110, 15 -> 0 -> 345 (through north), -30.
// Turn C1: 130-135, 345 -> 355, +10; pause 135-145 is 10 s, not below 10: not merged.
// Turn C2: 145-150, 355 -> 20 (through north), +25. CPA at 160; the turn at 170 is after it.
Track SegmentationTrack() {
  return Own({{0, 0},     {5, 0},    {10, 0},    {15, 5},    {20, 10},   {25, 10},   {30, 15},
              {35, 15},   {40, 15},  {45, 15.5}, {50, 15},   {55, 15},   {60, 17},   {65, 15},
              {70, 15},   {100, 15}, {105, 0},   {110, 345}, {130, 345}, {135, 355}, {140, 355},
              {145, 355}, {150, 20}, {160, 20},  {170, 90}});
}

void ExpectTurn(const Turn& turn, double t_start, double t_end, double change, double range) {
  EXPECT_NEAR(turn.t_start_s, t_start, kTol);
  EXPECT_NEAR(turn.t_end_s, t_end, kTol);
  EXPECT_NEAR(turn.change_deg, change, kTol);
  EXPECT_NEAR(turn.range_start_m, range, kTol);
}

// ------------------------------------------------------------ detection state

TEST(Maneuver, Course0AndV0AreTheStateAtDetectionAndNothingElseOnASteadyTrack) {
  const Track own = Own({{0, 40}, {10, 40}, {20, 40}, {30, 40}, {40, 40}});
  const ManeuverSummary m = MeasureManeuver(own, Contact(), 10, 40, 0.0, EvalConfig{});
  EXPECT_NEAR(m.course0_deg, 40.0, kTol);  // heading of the sample at t = 10
  EXPECT_NEAR(m.v0_mps, 5.0, kTol);        // speed of the sample at t = 10
  EXPECT_FALSE(m.stationary);              // 5 > 0.25
  EXPECT_FALSE(m.t_maneuver_s);            // heading and speed never change
  EXPECT_FALSE(m.r_maneuver_m);
  EXPECT_FALSE(m.maneuver_is_turn);
  EXPECT_EQ(m.max_deviation_deg, 0.0);
  EXPECT_FALSE(m.t_max_deviation_s);
  EXPECT_NEAR(m.v_min_mps, 5.0, kTol);  // only v0
  EXPECT_NEAR(m.v_max_mps, 5.0, kTol);
  EXPECT_TRUE(m.turns.empty());
  EXPECT_EQ(m.largest_turn_deg, 0.0);
  EXPECT_EQ(m.largest_turn_signed_deg, 0.0);
}

TEST(Maneuver, Course0AndV0BetweenSamplesAreInterpolatedThroughNorth) {
  Track own(VesselInfo{.id = "own"});
  own.Append(testing::At(0, 0, 0, 350, 4));
  own.Append(testing::At(10, 0, 50, 10, 6));
  own.Append(testing::At(20, 0, 110, 10, 6));
  const ManeuverSummary m = MeasureManeuver(own, Contact(), 5, 20, 2.0, EvalConfig{});
  // heading at t = 5: 350 + 0.5 * AngleDiff(10, 350) = 350 + 0.5 * 20 = 360 -> 0
  EXPECT_NEAR(m.course0_deg, 0.0, kTol);
  // speed at t = 5: 4 + 0.5 * (6 - 4) = 5
  EXPECT_NEAR(m.v0_mps, 5.0, kTol);
  // deviation at t = 10: AngleDiff(10, 0) = +10 (measured from the interpolated course0)
  EXPECT_NEAR(m.max_deviation_deg, 10.0, kTol);
  ASSERT_TRUE(m.t_max_deviation_s);
  EXPECT_NEAR(*m.t_max_deviation_s, 10.0, kTol);
  EXPECT_NEAR(m.v_min_mps, 5.0, kTol);  // v0; the samples after are 6
  EXPECT_NEAR(m.v_max_mps, 6.0, kTol);
}

TEST(Maneuver, StationaryWhenGroundSpeedIsAtOrBelowStationarySpeed) {
  const EvalConfig cfg;  // encounter.stationary_speed_mps = 0.25
  auto measure = [&](State s0) {
    Track own(VesselInfo{.id = "own"});
    own.Append(s0);
    State s1 = s0;
    s1.t_s = 10;
    own.Append(s1);
    return MeasureManeuver(own, Contact(), 0, 10, 0.0, cfg);
  };
  EXPECT_TRUE(measure(testing::At(0, 0, 0, 0, 0.25)).stationary);   // 0.25 <= 0.25
  EXPECT_FALSE(measure(testing::At(0, 0, 0, 0, 0.26)).stationary);  // 0.26 > 0.25
  EXPECT_TRUE(measure(testing::At(0, 0, 0, 0, 0.0)).stationary);    // 0 <= 0.25
  // Over ground (entry_criteria.h IsStationary): 3 m/s through the water, SOG 0.2.
  State drifting = testing::At(0, 0, 0, 0, 3.0);
  drifting.sog_mps = 0.2;
  const ManeuverSummary m = measure(drifting);
  EXPECT_TRUE(m.stationary);         // SOG 0.2 <= 0.25
  EXPECT_NEAR(m.v0_mps, 3.0, kTol);  // v0 stays speed_mps
  EvalConfig loose;
  loose.encounter.stationary_speed_mps = 1.0;
  Track own(VesselInfo{.id = "own"});
  own.Append(testing::At(0, 0, 0, 0, 0.8));
  own.Append(testing::At(10, 0, 8, 0, 0.8));
  EXPECT_TRUE(MeasureManeuver(own, Contact(), 0, 10, 0.0, loose).stationary);  // 0.8 <= 1.0
}

// ------------------------------------------------------------ first maneuver

TEST(Maneuver, FirstTurnBeyondMinimumDetectableSetsTManeuverAndRange) {
  const Track own = Own({{0, 0}, {10, 0}, {20, 0}, {30, 0}, {40, 4}, {50, 8}, {60, 8}, {100, 8}});
  const ManeuverSummary m = MeasureManeuver(own, Contact(), 0, 100, 2.0, EvalConfig{});
  ASSERT_TRUE(m.t_maneuver_s);
  // deviation 0 at t = 30, 4 at t = 40: crosses 2 at u = (2 - 0) / (4 - 0) = 0.5, t = 35
  EXPECT_NEAR(*m.t_maneuver_s, 35.0, kTol);
  ASSERT_TRUE(m.r_maneuver_m);
  // range at t = 35: own at (0, 35 * 5 = 175), contact at (0, 2000): 1825 m
  EXPECT_NEAR(*m.r_maneuver_m, 1825.0, kTol);
  EXPECT_TRUE(m.maneuver_is_turn);  // speed constant at 5
  // largest deviation: 8 first reached at t = 50 (t = 60 equals it, not larger)
  EXPECT_NEAR(m.max_deviation_deg, 8.0, kTol);
  ASSERT_TRUE(m.t_max_deviation_s);
  EXPECT_NEAR(*m.t_max_deviation_s, 50.0, kTol);
  // one turn 30-50 (4 deg per 10 s = 0.4 deg/s >= 0.2), +8, range at t = 30: 2000 - 150 = 1850
  ASSERT_EQ(m.turns.size(), 1u);
  ExpectTurn(m.turns[0], 30, 50, 8, 1850);
  // one turn: the larger of |max deviation| 8 and the turn 8 -> +8
  EXPECT_NEAR(JudgedTurnDeg(m), 8.0, kTol);
}

TEST(Maneuver, GiveWayZeroMinimumTurnDatesTheManeuverFromTheLastSteadySample) {
  const Track own = Own({{0, 0}, {10, 0}, {20, 0}, {30, 0}, {40, 4}, {50, 8}, {60, 8}, {100, 8}});
  const ManeuverSummary m = MeasureManeuver(own, Contact(), 0, 100, 0.0, EvalConfig{});
  ASSERT_TRUE(m.t_maneuver_s);
  // deviation 0 at t = 30, 4 at t = 40: exceeds 0 from u = (0 - 0) / 4 = 0, t = 30
  EXPECT_NEAR(*m.t_maneuver_s, 30.0, kTol);
  ASSERT_TRUE(m.r_maneuver_m);
  EXPECT_NEAR(*m.r_maneuver_m, 1850.0, kTol);  // 2000 - 30 * 5
  EXPECT_TRUE(m.maneuver_is_turn);
}

TEST(Maneuver, TurnNotBeyondMinimumDetectableIsNotAManeuver) {
  // Slowly to 2 deg (1 deg per 10 s = 0.1 deg/s), then steady.
  const Track stbd = Own({{0, 0}, {10, 0}, {20, 1}, {30, 2}, {40, 2}, {100, 2}});
  const ManeuverSummary m = MeasureManeuver(stbd, Contact(), 0, 100, 2.0, EvalConfig{});
  EXPECT_FALSE(m.t_maneuver_s);  // |2| is not > 2
  EXPECT_FALSE(m.r_maneuver_m);
  EXPECT_FALSE(m.maneuver_is_turn);
  EXPECT_NEAR(m.max_deviation_deg, 2.0, kTol);  // still the largest deviation
  ASSERT_TRUE(m.t_max_deviation_s);
  EXPECT_NEAR(*m.t_max_deviation_s, 30.0, kTol);
  EXPECT_TRUE(m.turns.empty());  // 0.1 deg/s < 0.2 deg/s, and 2 < 3 deg anyway

  const Track port = Own({{0, 0}, {10, 0}, {20, 359}, {30, 358}, {40, 358}, {100, 358}});
  const ManeuverSummary p = MeasureManeuver(port, Contact(), 0, 100, 2.0, EvalConfig{});
  EXPECT_FALSE(p.t_maneuver_s);                  // |AngleDiff(358, 0)| = |-2| is not > 2
  EXPECT_NEAR(p.max_deviation_deg, -2.0, kTol);  // AngleDiff(358, 0) = -2
}

TEST(Maneuver, SpeedChangeBeyondMinimumIsTheFirstManeuverAndNotATurn) {
  // Heading 0; 5 m/s to t = 30, 4.5 m/s from t = 40; a 10 deg turn at t = 60 comes later.
  // y: 0, 50, 100, 150; t = 40: 150 + 10 * (5 + 4.5) / 2 = 197.5; t = 50: 242.5;
  // t = 60: 287.5; t = 100: 287.5 + 40 * 4.5 = 467.5.
  Track own(VesselInfo{.id = "own"});
  own.Append(testing::At(0, 0, 0, 0, 5));
  own.Append(testing::At(10, 0, 50, 0, 5));
  own.Append(testing::At(20, 0, 100, 0, 5));
  own.Append(testing::At(30, 0, 150, 0, 5));
  own.Append(testing::At(40, 0, 197.5, 0, 4.5));
  own.Append(testing::At(50, 0, 242.5, 0, 4.5));
  own.Append(testing::At(60, 0, 287.5, 10, 4.5));
  own.Append(testing::At(100, 0, 467.5, 10, 4.5));
  const ManeuverSummary m = MeasureManeuver(own, Contact(), 0, 100, 2.0, EvalConfig{});
  ASSERT_TRUE(m.t_maneuver_s);
  // dv 0 at t = 30, -0.5 at t = 40: crosses -0.2 at u = 0.2 / 0.5 = 0.4, t = 34
  EXPECT_NEAR(*m.t_maneuver_s, 34.0, kTol);
  ASSERT_TRUE(m.r_maneuver_m);
  // own at t = 34: y = 150 + 0.4 * (197.5 - 150) = 169; range 2000 - 169 = 1831 m
  EXPECT_NEAR(*m.r_maneuver_m, 1831.0, kTol);
  EXPECT_FALSE(m.maneuver_is_turn);
  EXPECT_NEAR(m.v_min_mps, 4.5, kTol);
  EXPECT_NEAR(m.v_max_mps, 5.0, kTol);
  EXPECT_NEAR(m.max_deviation_deg, 10.0, kTol);  // the later turn does not move t_maneuver
  ASSERT_TRUE(m.t_max_deviation_s);
  EXPECT_NEAR(*m.t_max_deviation_s, 60.0, kTol);

  // A change exactly at the minimum detectable change is not beyond it (0.25 m/s here,
  // so that 4.75 - 5 = -0.25 is exact in binary floating point).
  Track small(VesselInfo{.id = "own"});
  small.Append(testing::At(0, 0, 0, 0, 5));
  small.Append(testing::At(10, 0, 50, 0, 5));
  small.Append(testing::At(20, 0, 99, 0, 4.75));
  small.Append(testing::At(30, 0, 146.5, 0, 4.75));
  EvalConfig cfg;
  cfg.maneuver.min_speed_change_mps = 0.25;  // |4.75 - 5| = 0.25 is not > 0.25
  EXPECT_FALSE(MeasureManeuver(small, Contact(), 0, 30, 2.0, cfg).t_maneuver_s);
}

TEST(Maneuver, TurnAndSpeedChangeInOneIntervalTheEarlierCrossingDecides) {
  // Interval 30-40: heading 0 -> 4 (crosses 2 at u = 0.5, t = 35), speed 5 -> 4
  // (crosses -0.2 at u = 0.2 / 1 = 0.2, t = 32): the speed change comes first.
  // y at t = 40: 150 + 10 * (5 + 4) / 2 = 195.
  Track slow(VesselInfo{.id = "own"});
  slow.Append(testing::At(0, 0, 0, 0, 5));
  slow.Append(testing::At(30, 0, 150, 0, 5));
  slow.Append(testing::At(40, 0, 195, 4, 4));
  slow.Append(testing::At(50, 0, 235, 4, 4));
  const ManeuverSummary s = MeasureManeuver(slow, Contact(), 0, 50, 2.0, EvalConfig{});
  ASSERT_TRUE(s.t_maneuver_s);
  EXPECT_NEAR(*s.t_maneuver_s, 32.0, kTol);
  ASSERT_TRUE(s.r_maneuver_m);
  EXPECT_NEAR(*s.r_maneuver_m, 1841.0, kTol);  // y = 150 + 0.2 * 45 = 159; 2000 - 159
  EXPECT_FALSE(s.maneuver_is_turn);

  // Heading 0 -> 10 (crosses 2 at u = 0.2, t = 32), speed 5 -> 4.5 (crosses -0.2 at
  // u = 0.4, t = 34): the turn comes first. y at t = 40: 150 + 10 * 4.75 = 197.5.
  Track turn(VesselInfo{.id = "own"});
  turn.Append(testing::At(0, 0, 0, 0, 5));
  turn.Append(testing::At(30, 0, 150, 0, 5));
  turn.Append(testing::At(40, 0, 197.5, 10, 4.5));
  turn.Append(testing::At(50, 0, 242.5, 10, 4.5));
  const ManeuverSummary t = MeasureManeuver(turn, Contact(), 0, 50, 2.0, EvalConfig{});
  ASSERT_TRUE(t.t_maneuver_s);
  EXPECT_NEAR(*t.t_maneuver_s, 32.0, kTol);
  ASSERT_TRUE(t.r_maneuver_m);
  EXPECT_NEAR(*t.r_maneuver_m, 1840.5, kTol);  // y = 150 + 0.2 * 47.5 = 159.5; 2000 - 159.5
  EXPECT_TRUE(t.maneuver_is_turn);
}

// ------------------------------------------------------------ deviation and speeds

TEST(Maneuver, MaxDeviationIsSignedAndWrappedAcrossNorth) {
  // 350 -> 0 -> 10 -> 20 -> 15: deviations +10, +20, +30, +25, +25 (not -340 ... -330)
  const Track stbd = Own({{0, 350}, {10, 0}, {20, 10}, {30, 20}, {40, 15}, {50, 15}});
  const ManeuverSummary s = MeasureManeuver(stbd, Contact(), 0, 50, 2.0, EvalConfig{});
  EXPECT_NEAR(s.course0_deg, 350.0, kTol);
  EXPECT_NEAR(s.max_deviation_deg, 30.0, kTol);  // AngleDiff(20, 350) = +30
  ASSERT_TRUE(s.t_max_deviation_s);
  EXPECT_NEAR(*s.t_max_deviation_s, 30.0, kTol);
  ASSERT_TRUE(s.t_maneuver_s);
  // deviation 0 -> +10 over 0-10 crosses 2 at u = 0.2, t = 2; range 2000 - 10 = 1990
  EXPECT_NEAR(*s.t_maneuver_s, 2.0, kTol);
  ASSERT_TRUE(s.r_maneuver_m);
  EXPECT_NEAR(*s.r_maneuver_m, 1990.0, kTol);

  // 10 -> 0 -> 340 -> 350: deviations -10, -30, -20, -20 (not +330)
  const Track port = Own({{0, 10}, {10, 0}, {20, 340}, {30, 350}, {40, 350}});
  const ManeuverSummary p = MeasureManeuver(port, Contact(), 0, 40, 2.0, EvalConfig{});
  EXPECT_NEAR(p.max_deviation_deg, -30.0, kTol);  // AngleDiff(340, 10) = -30
  ASSERT_TRUE(p.t_max_deviation_s);
  EXPECT_NEAR(*p.t_max_deviation_s, 20.0, kTol);
}

TEST(Maneuver, MaxDeviationIsTheLargestMagnitudeNotTheFirstOrLast) {
  // 0 -> 10 -> 0 -> 345 -> 350: deviations +10, 0, -15, -10: the largest magnitude is -15.
  const Track own = Own({{0, 0}, {10, 10}, {20, 0}, {30, 345}, {40, 350}});
  const ManeuverSummary m = MeasureManeuver(own, Contact(), 0, 40, 2.0, EvalConfig{});
  EXPECT_NEAR(m.max_deviation_deg, -15.0, kTol);
  ASSERT_TRUE(m.t_max_deviation_s);
  EXPECT_NEAR(*m.t_max_deviation_s, 30.0, kTol);
}

TEST(Maneuver, SpeedExtremesAndDeviationAreTakenBeforeCpaOnly) {
  // Speeds 5, 6, 4, 5 up to t = 30, then 9 and 1 with a turn to 90 after it.
  Track own(VesselInfo{.id = "own"});
  own.Append(testing::At(0, 0, 0, 0, 5));
  own.Append(testing::At(10, 0, 55, 0, 6));
  own.Append(testing::At(20, 0, 105, 0, 4));
  own.Append(testing::At(30, 0, 150, 0, 5));
  own.Append(testing::At(40, 0, 220, 90, 9));
  own.Append(testing::At(50, 0, 270, 90, 1));

  const ManeuverSummary m = MeasureManeuver(own, Contact(), 0, 30, 2.0, EvalConfig{});
  EXPECT_NEAR(m.v_min_mps, 4.0, kTol);  // t = 20; the 1 m/s at t = 50 is after CPA
  EXPECT_NEAR(m.v_max_mps, 6.0, kTol);  // t = 10; the 9 m/s at t = 40 is after CPA
  EXPECT_EQ(m.max_deviation_deg, 0.0);  // the turn to 90 is after CPA
  EXPECT_FALSE(m.t_max_deviation_s);
  EXPECT_TRUE(m.turns.empty());
  ASSERT_TRUE(m.t_maneuver_s);  // dv 0 -> +1 over 0-10 crosses 0.2 at u = 0.2, t = 2
  EXPECT_NEAR(*m.t_maneuver_s, 2.0, kTol);
  EXPECT_FALSE(m.maneuver_is_turn);

  // CPA at t = 35, between samples: the window ends with the state interpolated there.
  const ManeuverSummary e = MeasureManeuver(own, Contact(), 0, 35, 2.0, EvalConfig{});
  EXPECT_NEAR(e.v_max_mps, 7.0, kTol);           // speed at 35: 5 + 0.5 * (9 - 5) = 7
  EXPECT_NEAR(e.v_min_mps, 4.0, kTol);           // still t = 20
  EXPECT_NEAR(e.max_deviation_deg, 45.0, kTol);  // heading at 35: 0 + 0.5 * 90 = 45
  ASSERT_TRUE(e.t_max_deviation_s);
  EXPECT_NEAR(*e.t_max_deviation_s, 35.0, kTol);
  // 30-35: 45 deg in 5 s = 9 deg/s: one turn of +45; range at t = 30: 2000 - 150 = 1850
  ASSERT_EQ(e.turns.size(), 1u);
  ExpectTurn(e.turns[0], 30, 35, 45, 1850);
}

// ------------------------------------------------------------ turns

TEST(Maneuver, TurnSegmentationMergesShortPausesDropsNoiseAndGivesChangeAndRange) {
  const ManeuverSummary m =
      MeasureManeuver(SegmentationTrack(), Contact(), 0, 160, 0.0, EvalConfig{});
  ASSERT_EQ(m.turns.size(), 4u);
  ExpectTurn(m.turns[0], 10, 30, 15, 1950);             // A: 0 -> 15; range 2000 - 10 * 5
  ExpectTurn(m.turns[1], 100, 110, -30, 1500);          // B: AngleDiff(345, 15); 2000 - 100 * 5
  ExpectTurn(m.turns[2], 130, 135, 10, 1350);           // C1: AngleDiff(355, 345); 2000 - 130 * 5
  ExpectTurn(m.turns[3], 145, 150, 25, 1275);           // C2: AngleDiff(20, 355); 2000 - 145 * 5
  EXPECT_NEAR(m.largest_turn_deg, 30.0, kTol);          // |B|
  EXPECT_NEAR(m.largest_turn_signed_deg, -30.0, kTol);  // B, to port
  // deviations: A 15, drift 15.5, noise 17, B -15, C1 -5, C2 AngleDiff(20, 0) = +20; the
  // 90 at t = 170 is after CPA.
  EXPECT_NEAR(m.max_deviation_deg, 20.0, kTol);
  ASSERT_TRUE(m.t_max_deviation_s);
  EXPECT_NEAR(*m.t_max_deviation_s, 150.0, kTol);
  // first deviation > 0: 0 at t = 10, 5 at t = 15: from u = 0, t = 10; range 1950
  ASSERT_TRUE(m.t_maneuver_s);
  EXPECT_NEAR(*m.t_maneuver_s, 10.0, kTol);
  ASSERT_TRUE(m.r_maneuver_m);
  EXPECT_NEAR(*m.r_maneuver_m, 1950.0, kTol);
  // Alg. 7 judges the course deviation: +20 at t = 150 (the turns do not decide).
  EXPECT_NEAR(JudgedTurnDeg(m), 20.0, kTol);
  // Rule 8 option: the largest starboard turn (C2, +25), at most |+20|: +20.
  EXPECT_NEAR(JudgedTurnDeg(m, /*series_by_largest_turn=*/true), 20.0, kTol);
}

TEST(Maneuver, TurnSegmentationFollowsSettleTimeMinimumStepAndRateSettings) {
  EvalConfig settle;
  settle.maneuver.turn_settle_s = 15;
  const ManeuverSummary s = MeasureManeuver(SegmentationTrack(), Contact(), 0, 160, 0.0, settle);
  // C1 and C2 (pause 10 s < 15) merge: 130-150, AngleDiff(20, 345) = +35, range 1350.
  // A, B and the noise runs are unchanged (pauses 25 s, 35 s, 20 s; B differs in direction).
  ASSERT_EQ(s.turns.size(), 3u);
  ExpectTurn(s.turns[0], 10, 30, 15, 1950);
  ExpectTurn(s.turns[1], 100, 110, -30, 1500);
  ExpectTurn(s.turns[2], 130, 150, 35, 1350);
  EXPECT_NEAR(s.largest_turn_deg, 35.0, kTol);
  EXPECT_NEAR(s.largest_turn_signed_deg, 35.0, kTol);

  EvalConfig step;
  step.maneuver.turn_min_step_deg = 2;
  const ManeuverSummary n = MeasureManeuver(SegmentationTrack(), Contact(), 0, 160, 0.0, step);
  // The noise runs (+2 at 55-60, -2 at 60-65) are no longer below the minimum step.
  ASSERT_EQ(n.turns.size(), 6u);
  ExpectTurn(n.turns[1], 55, 60, 2, 1725);   // 2000 - 55 * 5
  ExpectTurn(n.turns[2], 60, 65, -2, 1700);  // 2000 - 60 * 5

  EvalConfig rate;
  rate.maneuver.turn_rate_min_dps = 4;
  const ManeuverSummary r = MeasureManeuver(SegmentationTrack(), Contact(), 0, 160, 0.0, rate);
  // Only C2 (25 deg in 5 s = 5 deg/s) reaches 4 deg/s; A (5 deg in 5 s = 1 deg/s), the
  // noise (0.4), B (15 deg in 5 s = 3 deg/s) and C1 (10 deg in 5 s = 2 deg/s) do not.
  ASSERT_EQ(r.turns.size(), 1u);
  ExpectTurn(r.turns[0], 145, 150, 25, 1275);
}

TEST(Maneuver, TurnBackWithoutPauseIsASeparateTurnInTheOtherDirection) {
  // 0 -> 20 over 0-10 (+2 deg/s), then at once 20 -> 0 -> 340 over 10-30 (-2 deg/s).
  const Track own = Own({{0, 0}, {10, 20}, {20, 0}, {30, 340}, {60, 340}});
  const ManeuverSummary m = MeasureManeuver(own, Contact(), 0, 60, 0.0, EvalConfig{});
  ASSERT_EQ(m.turns.size(), 2u);
  ExpectTurn(m.turns[0], 0, 10, 20, 2000);    // +20; range 2000 - 0 * 5
  ExpectTurn(m.turns[1], 10, 30, -40, 1950);  // AngleDiff(340, 20) = -40; 2000 - 10 * 5
  EXPECT_NEAR(m.largest_turn_deg, 40.0, kTol);
  EXPECT_NEAR(m.largest_turn_signed_deg, -40.0, kTol);
  EXPECT_NEAR(m.max_deviation_deg, 20.0, kTol);  // +20 at t = 10 first; -20 at t = 30 ties
  ASSERT_TRUE(m.t_max_deviation_s);
  EXPECT_NEAR(*m.t_max_deviation_s, 10.0, kTol);
  EXPECT_NEAR(JudgedTurnDeg(m), 20.0, kTol);  // two turns, the first to starboard: +20
}

TEST(Maneuver, TurnsAreListedBeforeCpaOnly) {
  // Same track, CPA at t = 120: C1 and C2 come later.
  const ManeuverSummary m =
      MeasureManeuver(SegmentationTrack(), Contact(), 0, 120, 0.0, EvalConfig{});
  ASSERT_EQ(m.turns.size(), 2u);
  ExpectTurn(m.turns[0], 10, 30, 15, 1950);
  ExpectTurn(m.turns[1], 100, 110, -30, 1500);
  EXPECT_NEAR(m.max_deviation_deg, 17.0, kTol);  // the noise peak at t = 60 (B reaches -15)
  ASSERT_TRUE(m.t_max_deviation_s);
  EXPECT_NEAR(*m.t_max_deviation_s, 60.0, kTol);
}

// ------------------------------------------------------------ JudgedTurnDeg

TEST(Maneuver, ThreeSeparateTwelveDegreeTurnsAreJudgedAsTwelveAndOneThirtySixAsThirtySix) {
  // docs/scoring.md 6.1: three 12 deg starboard turns, 15 s steady between them.
  const Track three =
      Own({{0, 0}, {10, 0}, {15, 12}, {30, 12}, {35, 24}, {50, 24}, {55, 36}, {70, 36}});
  const ManeuverSummary m = MeasureManeuver(three, Contact(), 0, 70, 0.0, EvalConfig{});
  ASSERT_EQ(m.turns.size(), 3u);
  ExpectTurn(m.turns[0], 10, 15, 12, 1950);      // 2000 - 10 * 5
  ExpectTurn(m.turns[1], 30, 35, 12, 1850);      // 2000 - 30 * 5
  ExpectTurn(m.turns[2], 50, 55, 12, 1750);      // 2000 - 50 * 5
  EXPECT_NEAR(m.max_deviation_deg, 36.0, kTol);  // 12 + 12 + 12
  EXPECT_NEAR(m.largest_turn_deg, 12.0, kTol);
  EXPECT_NEAR(JudgedTurnDeg(m), 36.0, kTol);  // Alg. 7: the deviation, 36
  // Rule 8 option: the largest single starboard turn, 12 (<= 36).
  EXPECT_NEAR(JudgedTurnDeg(m, /*series_by_largest_turn=*/true), 12.0, kTol);

  // One turn: 12 deg every 5 s from t = 10 to 25, no pause.
  const Track one = Own({{0, 0}, {10, 0}, {15, 12}, {20, 24}, {25, 36}, {70, 36}});
  const ManeuverSummary o = MeasureManeuver(one, Contact(), 0, 70, 0.0, EvalConfig{});
  ASSERT_EQ(o.turns.size(), 1u);
  ExpectTurn(o.turns[0], 10, 25, 36, 1950);
  EXPECT_NEAR(JudgedTurnDeg(o), 36.0, kTol);  // max deviation 36 = the one turn 36
}

TEST(Maneuver, JudgedTurnIsTheLargestDeviationWithItsSign) {
  ManeuverSummary none;
  none.max_deviation_deg = -8;  // a slow drift, no turn listed
  EXPECT_NEAR(JudgedTurnDeg(none), -8.0, kTol);

  ManeuverSummary drift;  // a 12 deg turn on top of a slow 8 deg drift the same way
  drift.max_deviation_deg = 20;
  drift.turns = {Turn{100, 120, 12, 3000}};
  drift.largest_turn_deg = 12;
  drift.largest_turn_signed_deg = 12;
  EXPECT_NEAR(JudgedTurnDeg(drift), 20.0, kTol);  // |20| >= 12: the deviation

  ManeuverSummary back;  // drifted 10 deg to port, then one 40 deg starboard turn: dev +30
  back.max_deviation_deg = 30;
  back.turns = {Turn{100, 130, 40, 3000}};
  back.largest_turn_deg = 40;
  back.largest_turn_signed_deg = 40;
  // The course at rule entry is the reference (Alg. 7): +30, not the 40 deg turn.
  EXPECT_NEAR(JudgedTurnDeg(back), 30.0, kTol);
  EXPECT_NEAR(JudgedTurnDeg(back, /*series_by_largest_turn=*/true), 30.0, kTol);  // one turn
}

TEST(Maneuver, AFirstSmallTurnNeverDecidesTheDirection) {
  ManeuverSummary port_first;
  port_first.max_deviation_deg = 25;
  port_first.turns = {Turn{100, 110, -10, 3000}, Turn{120, 140, 35, 2800},
                      Turn{150, 160, -20, 2500}};
  port_first.largest_turn_deg = 35;
  port_first.largest_turn_signed_deg = 35;
  // Before: the first turn's direction decided: port, -20. Now the deviation: +25.
  EXPECT_NEAR(JudgedTurnDeg(port_first), 25.0, kTol);
  // Rule 8 option: largest starboard turn 35, at most |25|: +25.
  EXPECT_NEAR(JudgedTurnDeg(port_first, /*series_by_largest_turn=*/true), 25.0, kTol);

  ManeuverSummary turn_back;  // starboard avoidance, then a larger port turn back
  turn_back.max_deviation_deg = -25;
  turn_back.turns = {Turn{100, 110, 15, 3000}, Turn{150, 170, -40, 2000}};
  turn_back.largest_turn_deg = 40;
  turn_back.largest_turn_signed_deg = -40;
  // The course ended 25 deg to port of the course at rule entry before CPA:
  // judged as a port deviation of 25 (before: the first turn, +15).
  EXPECT_NEAR(JudgedTurnDeg(turn_back), -25.0, kTol);
  EXPECT_NEAR(JudgedTurnDeg(turn_back, /*series_by_largest_turn=*/true), -25.0, kTol);
}

}  // namespace
}  // namespace roadtest::evaluator
