// Unit tests of track.h: gap-aware interpolation, trimming, sorted insertion,
// and the actual CPA of two tracks with sub-sample accuracy.
// Every expectation is computed by hand; the arithmetic is in the comment.
#include "evaluator/track.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/eval/synthetic.h"

namespace roadtest::evaluator {
namespace {

constexpr double kTol = 1e-9;

using testing::At;

// Vessel A: north at 10 m/s from (0, -1000) at t = 0: pos(t) = (0, -1000 + 10 t).
State NorthBound(double t_s) { return At(t_s, 0.0, -1000.0 + 10.0 * t_s, 0.0, 10.0); }
// Vessel B: west at 10 m/s from (1000, 100) at t = 0: pos(t) = (1000 - 10 t, 100).
State WestBound(double t_s) { return At(t_s, 1000.0 - 10.0 * t_s, 100.0, 270.0, 10.0); }

TEST(Track, AtASampleReturnsTheSample) {
  // Confirms At() at a sample time returns that sample unchanged.
  Track t(VesselInfo{.id = "a"}, 30.0);
  t.Append(At(0, 0, 0, 350, 5));
  t.Append(At(10, 0, 50, 10, 7));
  const auto s = t.At(10.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->t_s, 10.0);
  EXPECT_EQ(s->pos_m.y(), 50.0);
  EXPECT_EQ(s->heading_deg, 10.0);
  EXPECT_EQ(s->speed_mps, 7.0);
  const auto s0 = t.At(0.0);
  ASSERT_TRUE(s0.has_value());
  EXPECT_EQ(s0->heading_deg, 350.0);
}

TEST(Track, InterpolatesLinearlyBetweenSamples) {
  // Confirms position and speed move linearly between two samples.
  Track t(VesselInfo{.id = "a"}, 30.0);
  t.Append(At(0, 0, 0, 0, 5));
  t.Append(At(10, 20, 50, 0, 7));
  const auto s = t.At(4.0);
  ASSERT_TRUE(s.has_value());
  // u = 4/10 = 0.4: x = 0.4 * 20 = 8, y = 0.4 * 50 = 20, v = 5 + 0.4 * 2 = 5.8
  EXPECT_NEAR(s->t_s, 4.0, kTol);
  EXPECT_NEAR(s->pos_m.x(), 8.0, kTol);
  EXPECT_NEAR(s->pos_m.y(), 20.0, kTol);
  EXPECT_NEAR(s->speed_mps, 5.8, kTol);
}

TEST(Track, HeadingInterpolatesTheShortWayRound) {
  // Confirms 350 -> 10 turns through 0 (north), not through 180.
  Track t(VesselInfo{.id = "a"}, 30.0);
  t.Append(At(0, 0, 0, 350, 5));
  t.Append(At(10, 0, 50, 10, 5));
  struct Case {
    double t_s, want_deg;
  };
  // heading = 350 + u * common::AngleDiff(10, 350) = 350 + u * 20, wrapped
  const std::vector<Case> cases = {
      {2.5, 355.0},  // 350 + 5
      {5.0, 0.0},    // 350 + 10 = 360 -> 0
      {7.5, 5.0},    // 350 + 15 = 365 -> 5
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("t = " + std::to_string(c.t_s));
    const auto s = t.At(c.t_s);
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(s->heading_deg, c.want_deg, kTol);
  }
}

TEST(Track, CogInterpolatesTheShortWayRoundAndNeedsBothEnds) {
  // Confirms COG/SOG interpolate like heading/speed when both samples have them, else stay unset.
  State a = At(0, 0, 0, 0, 5);
  State b = At(10, 0, 50, 0, 5);
  a.cog_deg = 20.0;
  b.cog_deg = 340.0;
  a.sog_mps = 4.0;
  b.sog_mps = 6.0;
  const State m = Interpolate(a, b, 5.0);
  ASSERT_TRUE(m.cog_deg.has_value());
  ASSERT_TRUE(m.sog_mps.has_value());
  // 20 + 0.5 * common::AngleDiff(340, 20) = 20 + 0.5 * (-40) = 0; sog 4 + 0.5 * 2 = 5
  EXPECT_NEAR(*m.cog_deg, 0.0, kTol);
  EXPECT_NEAR(*m.sog_mps, 5.0, kTol);

  b.cog_deg.reset();
  b.sog_mps.reset();
  const State n = Interpolate(a, b, 5.0);
  EXPECT_FALSE(n.cog_deg.has_value());
  EXPECT_FALSE(n.sog_mps.has_value());
}

TEST(Track, GapLongerThanMaxGapHasNoValue) {
  // Confirms samples further apart than max_gap_s are never interpolated, but the samples remain.
  Track t(VesselInfo{.id = "a"}, 30.0);
  t.Append(At(0, 0, 0, 0, 5));
  t.Append(At(40, 0, 200, 0, 5));  // 40 s > 30 s: a gap
  EXPECT_FALSE(t.At(20.0).has_value());
  EXPECT_FALSE(t.At(0.001).has_value());
  EXPECT_TRUE(t.At(0.0).has_value());
  EXPECT_TRUE(t.At(40.0).has_value());
}

TEST(Track, GapEqualToMaxGapIsInterpolated) {
  // Confirms a spacing of exactly max_gap_s is not "further apart" and is interpolated.
  Track t(VesselInfo{.id = "a"}, 30.0);
  t.Append(At(0, 0, 0, 0, 5));
  t.Append(At(30, 0, 150, 0, 5));
  const auto s = t.At(15.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->pos_m.y(), 75.0, kTol);  // 0.5 * 150
}

TEST(Track, OutsideTheTrackHasNoValue) {
  // Confirms At() before the first and after the last sample (and on an empty track) is nullopt.
  Track empty;
  EXPECT_FALSE(empty.At(0.0).has_value());
  Track t(VesselInfo{.id = "a"}, 30.0);
  t.Append(At(10, 0, 0, 0, 5));
  t.Append(At(20, 0, 50, 0, 5));
  EXPECT_FALSE(t.At(9.999).has_value());
  EXPECT_FALSE(t.At(20.001).has_value());
  EXPECT_FALSE(t.At(-1e9).has_value());
}

TEST(Track, IndexAtOrBefore) {
  // Confirms the index of the last sample at or before t.
  Track t(VesselInfo{.id = "a"}, 30.0);
  for (double s : {0.0, 10.0, 20.0}) t.Append(At(s, 0, 0, 0, 5));
  EXPECT_FALSE(t.IndexAtOrBefore(-0.5).has_value());
  EXPECT_EQ(t.IndexAtOrBefore(0.0).value(), 0u);
  EXPECT_EQ(t.IndexAtOrBefore(9.9).value(), 0u);
  EXPECT_EQ(t.IndexAtOrBefore(10.0).value(), 1u);
  EXPECT_EQ(t.IndexAtOrBefore(99.0).value(), 2u);
}

TEST(Track, TrimBeforeKeepsTheSampleNeededToInterpolate) {
  // Confirms TrimBefore(t) keeps the last sample at or before t, so At(t) still works.
  Track t(VesselInfo{.id = "a"}, 30.0);
  for (double s : {0.0, 10.0, 20.0, 30.0}) t.Append(At(s, 0, 5.0 * s, 0, 5));
  t.TrimBefore(-5.0);  // before the track: nothing to drop
  EXPECT_EQ(t.size(), 4u);
  t.TrimBefore(15.0);  // keeps 10 (needed for 15), 20, 30
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t.front().t_s, 10.0);
  const auto s = t.At(15.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->pos_m.y(), 75.0, kTol);  // 5 * 15
  t.TrimBefore(20.0);                     // exactly on a sample: keeps 20, 30
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.front().t_s, 20.0);
  t.TrimBefore(100.0);  // beyond the end: the last sample stays
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t.front().t_s, 30.0);
}

TEST(Track, InsertSortedOrdersAndRejectsDuplicates) {
  // Confirms InsertSorted keeps time order and refuses a second sample at the same time.
  Track t(VesselInfo{.id = "a"}, 30.0);
  EXPECT_TRUE(t.InsertSorted(At(20, 0, 2, 0, 5)));
  EXPECT_TRUE(t.InsertSorted(At(0, 0, 0, 0, 5)));
  EXPECT_TRUE(t.InsertSorted(At(10, 0, 1, 0, 5)));
  EXPECT_TRUE(t.InsertSorted(At(30, 0, 3, 0, 5)));
  ASSERT_EQ(t.size(), 4u);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(t[i].t_s, 10.0 * static_cast<double>(i));

  EXPECT_FALSE(t.InsertSorted(At(10, 999, 999, 0, 5)));  // duplicate time
  EXPECT_FALSE(t.InsertSorted(At(30, 999, 999, 0, 5)));  // duplicate of the last sample
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[1].pos_m.x(), 0.0);  // the original sample is untouched
  EXPECT_EQ(t[3].pos_m.x(), 0.0);
}

TEST(Track, ActualCpaBetweenSamplesOfDifferentlySampledTracks) {
  // Confirms ActualCpa finds the analytic minimum between samples of differently sampled tracks.
  Track a(VesselInfo{.id = "north"}, 20.0);
  Track b(VesselInfo{.id = "west"}, 20.0);
  for (int k = 0; k <= 20; ++k) a.Append(NorthBound(10.0 * k));       // t = 0, 10, ..., 200
  for (int k = 0; k <= 20; ++k) b.Append(WestBound(3.0 + 10.0 * k));  // t = 3, 13, ..., 203
  // d(t) = B - A = (1000 - 10 t, 1100 - 10 t); d/dt |d|^2 = 0:
  //   -20 (1000 - 10 t) - 20 (1100 - 10 t) = 0 -> 400 t = 42000 -> t = 105
  //   d(105) = (-50, 50), r = 50 sqrt 2 = 70.710678
  // t = 105 is a sample time of neither track (A: 100, 110; B: 103, 113).
  const auto c = ActualCpa(a, b, 0.0, 1000.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->t_s, 105.0, 1e-9);
  EXPECT_NEAR(c->r_m, 70.71067811865476, 1e-9);
  // The best sample time is worse: t = 103, d = (-30, 70), r = sqrt(5800) = 76.16
  EXPECT_LT(c->r_m, 76.0);
}

TEST(Track, ActualCpaRespectsTheWindow) {
  // Confirms the window [t0, t1] bounds the search: still closing at t1 = 50 -> CPA at 50.
  Track a(VesselInfo{.id = "north"}, 20.0);
  Track b(VesselInfo{.id = "west"}, 20.0);
  for (int k = 0; k <= 20; ++k) a.Append(NorthBound(10.0 * k));
  for (int k = 0; k <= 20; ++k) b.Append(WestBound(3.0 + 10.0 * k));
  // d(50) = (500, 600), r = sqrt(250000 + 360000) = sqrt(610000) = 781.024968
  const auto c = ActualCpa(a, b, 0.0, 50.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->t_s, 50.0, 1e-9);
  EXPECT_NEAR(c->r_m, 781.0249675906654, 1e-9);
}

TEST(Track, ActualCpaDoesNotInterpolateAcrossAGap) {
  // Confirms a gap in one track is not bridged: the CPA is taken at the gap's edge.
  // The true minimum (t = 105) lies inside the gap.
  Track a(VesselInfo{.id = "north"}, 20.0);
  Track b(VesselInfo{.id = "west"}, 20.0);
  for (int k = 0; k <= 9; ++k) a.Append(NorthBound(10.0 * k));    // t = 0 .. 90
  for (int k = 13; k <= 20; ++k) a.Append(NorthBound(10.0 * k));  // t = 130 .. 200: 40 s gap > 20
  for (int k = 0; k <= 20; ++k) b.Append(WestBound(3.0 + 10.0 * k));
  // Range decreases up to t = 90 and increases from t = 130:
  //   d(90) = (100, 200), r = sqrt(50000) = 223.606798
  //   d(130) = (-300, -200), r = sqrt(130000) = 360.555128
  // Interpolating A linearly across the gap would have found 70.71 at t = 105.
  const auto c = ActualCpa(a, b, 0.0, 1000.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->t_s, 90.0, 1e-9);
  EXPECT_NEAR(c->r_m, 223.60679774997897, 1e-9);
}

TEST(Track, ActualCpaDoesNotBridgeAGapWithNoOtherSampleInside) {
  // Confirms the gap check holds when the gap's two edges are consecutive breakpoints.
  // A: max gap 20 s, samples 0..90 and 130..200 (40 s gap). B: max gap 60 s, samples at
  // 3, 53, 83, 133, 183, 203 - none inside (90, 130), and B is defined throughout.
  Track a(VesselInfo{.id = "north"}, 20.0);
  Track b(VesselInfo{.id = "west"}, 60.0);
  for (int k = 0; k <= 9; ++k) a.Append(NorthBound(10.0 * k));
  for (int k = 13; k <= 20; ++k) a.Append(NorthBound(10.0 * k));
  for (double t : {3.0, 53.0, 83.0, 133.0, 183.0, 203.0}) b.Append(WestBound(t));
  // Same geometry as above: d(90) = (100, 200), r = sqrt(50000) = 223.606798; bridging the
  // interval [90, 130] would find r = 70.71 at t = 105.
  const auto c = ActualCpa(a, b, 0.0, 1000.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->t_s, 90.0, 1e-9);
  EXPECT_NEAR(c->r_m, 223.60679774997897, 1e-9);
}

TEST(Track, ActualCpaOfTracksSampledAtTheSameTimes) {
  // Confirms the step ActualCpa takes when both tracks have samples at the same times (its
  // usual case) finds the same minimum between samples, honours gaps common to both, and
  // hands the window's end to the general step. Geometry as above: d(t) = (1000 - 10 t,
  // 1100 - 10 t), minimum at t = 105 (between the samples 100 and 110): r = 50 sqrt 2.
  Track a(VesselInfo{.id = "north"}, 20.0);
  Track b(VesselInfo{.id = "west"}, 20.0);
  for (int k = 0; k <= 20; ++k) a.Append(NorthBound(10.0 * k));  // t = 0, 10, ..., 200
  for (int k = 0; k <= 20; ++k) b.Append(WestBound(10.0 * k));   // the same times
  auto c = ActualCpa(a, b, 0.0, 1000.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->t_s, 105.0, 1e-9);
  EXPECT_NEAR(c->r_m, 70.71067811865476, 1e-9);
  // A window that ends between samples, at t = 104 (still closing): d(104) = (-40, 60),
  // r = sqrt(1600 + 3600) = sqrt(5200) = 72.111026.
  c = ActualCpa(a, b, 0.0, 104.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->t_s, 104.0, 1e-9);
  EXPECT_NEAR(c->r_m, 72.11102550927978, 1e-9);

  // Both tracks with the same 40 s gap, 90 -> 130 (> 20 s): not bridged, so the CPA is at
  // the gap's edge, d(90) = (100, 200), r = sqrt(50000) = 223.606798.
  Track ga(VesselInfo{.id = "north"}, 20.0);
  Track gb(VesselInfo{.id = "west"}, 20.0);
  for (int k = 0; k <= 20; ++k) {
    if (k >= 10 && k <= 12) continue;  // no samples at 100, 110, 120
    ga.Append(NorthBound(10.0 * k));
    gb.Append(WestBound(10.0 * k));
  }
  c = ActualCpa(ga, gb, 0.0, 1000.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->t_s, 90.0, 1e-9);
  EXPECT_NEAR(c->r_m, 223.60679774997897, 1e-9);
  // The same gap bridged (a limit of 60 s for both): the minimum at t = 105 again.
  c = ActualCpa(ga, gb, 0.0, 1000.0, 60.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->t_s, 105.0, 1e-9);
  EXPECT_NEAR(c->r_m, 70.71067811865476, 1e-9);
  // Each track with its own limit: the gap is one for the first (20 s) though not for the
  // second (60 s), so it is not bridged: 223.606798 at t = 90 again.
  Track wide(VesselInfo{.id = "west"}, 60.0);
  for (int k = 0; k <= 20; ++k)
    if (k < 10 || k > 12) wide.Append(WestBound(10.0 * k));
  c = ActualCpa(ga, wide, 0.0, 1000.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->t_s, 90.0, 1e-9);
  EXPECT_NEAR(c->r_m, 223.60679774997897, 1e-9);
  c = ActualCpa(wide, ga, 0.0, 1000.0);  // in either order
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->t_s, 90.0, 1e-9);
}

TEST(Track, ActualCpaOfTracksThatNeverOverlapIsNullopt) {
  // Confirms no CPA when the tracks share no time (or one is empty).
  Track a(VesselInfo{.id = "a"}, 20.0);
  Track b(VesselInfo{.id = "b"}, 20.0);
  for (int k = 0; k <= 10; ++k) a.Append(NorthBound(10.0 * k));         // 0 .. 100
  for (int k = 0; k <= 10; ++k) b.Append(WestBound(200.0 + 10.0 * k));  // 200 .. 300
  EXPECT_FALSE(ActualCpa(a, b, 0.0, 1000.0).has_value());
  EXPECT_FALSE(ActualCpa(a, Track(), 0.0, 1000.0).has_value());
}

TEST(Track, IntervalAtAndLongestInterval) {
  // Confirms the sample intervals used for cpa_interpolated and max_gap_s:
  // samples at 0, 10, 20, 220, 230 s (a 200 s gap from 20 to 220 s).
  Track t(VesselInfo{.id = "a"}, 60.0);
  for (double s : {0.0, 10.0, 20.0, 220.0, 230.0}) t.Append(NorthBound(s));
  EXPECT_DOUBLE_EQ(t.IntervalAt(15.0), 10.0);    // inside [10, 20]
  EXPECT_DOUBLE_EQ(t.IntervalAt(100.0), 200.0);  // inside the gap [20, 220]
  EXPECT_DOUBLE_EQ(t.IntervalAt(20.0), 0.0);     // on a sample: not inside an interval
  EXPECT_DOUBLE_EQ(t.IntervalAt(-5.0), 0.0);     // before the track
  EXPECT_DOUBLE_EQ(t.IntervalAt(300.0), 0.0);    // after it
  // Intervals overlapping the window: [0, 15] meets [0, 10] and [10, 20];
  // [15, 25] meets [10, 20] and [20, 220]; [0, 20] ends where the gap starts.
  EXPECT_DOUBLE_EQ(t.LongestInterval(0.0, 15.0), 10.0);
  EXPECT_DOUBLE_EQ(t.LongestInterval(15.0, 25.0), 200.0);
  EXPECT_DOUBLE_EQ(t.LongestInterval(0.0, 20.0), 10.0);
  EXPECT_DOUBLE_EQ(t.LongestInterval(225.0, 300.0), 10.0);
  EXPECT_DOUBLE_EQ(t.LongestInterval(20.0, 10.0), 0.0);  // empty window
}

TEST(Track, ExplicitGapLimitBridgesAGap) {
  // Confirms At(t, limit) and ActualCpa(..., limit) interpolate across a gap
  // the track's own limit (20 s) splits. Same geometry as
  // ActualCpaDoesNotInterpolateAcrossAGap: A has a 40 s gap (90-130 s); it
  // moves linearly, so bridging is exact. d(t) = B - A = (1000 - 10 t,
  // 1100 - 10 t); d/dt |d|^2 = 0 at 20 t = 2100, t = 105 s, d = (-50, 50),
  // r = 50 sqrt(2) = 70.710678 m.
  Track a(VesselInfo{.id = "north"}, 20.0);
  Track b(VesselInfo{.id = "west"}, 20.0);
  for (int k = 0; k <= 9; ++k) a.Append(NorthBound(10.0 * k));
  for (int k = 13; k <= 20; ++k) a.Append(NorthBound(10.0 * k));
  for (int k = 0; k <= 20; ++k) b.Append(WestBound(3.0 + 10.0 * k));
  EXPECT_FALSE(a.At(105.0).has_value());
  const auto mid = a.At(105.0, 60.0);  // A at (0, -1000 + 1050) = (0, 50)
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR(mid->pos_m.y(), 50.0, kTol);
  EXPECT_FALSE(a.At(105.0, 30.0).has_value());  // 40 s > 30 s: still a gap
  const auto c = ActualCpa(a, b, 0.0, 1000.0, 60.0);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->t_s, 105.0, 1e-9);
  EXPECT_NEAR(c->r_m, 70.71067811865476, 1e-9);
  // The tracks' own limit: the edge of the gap, as before (223.606798 m at 90 s).
  EXPECT_NEAR(ActualCpa(a, b, 0.0, 1000.0)->r_m, 223.60679774997897, 1e-9);
}

}  // namespace
}  // namespace roadtest::evaluator
