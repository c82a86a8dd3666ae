// Encounter detection: start at R_detect, end past CPA beyond R_detect plus
// hysteresis, no flicker, repeated meetings, gaps, streaming equals whole
// tracks, memory bounded by active state, and the vessel-type filter.
#include "evaluator/encounter.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "tests/eval/synthetic.h"

namespace roadtest::evaluator {
namespace {

using testing::Script;
using testing::Simulate;

// Two vessels on a straight line: B starts at (0, y0) and moves with vy_b;
// A sits still at the origin. Sampled at 1 s.
Track Line(const std::string& id, double y0, double heading, double speed, double t_end) {
  return Simulate(Script{.id = id, .y_m = y0, .heading_deg = heading, .speed_mps = speed}, t_end);
}

TEST(EncounterEngine, RepeatedMeetingsAreSeparateEncounters) {
  // B passes A northbound at 10 m/s from y = -8000, turns back at t = 1600 s
  // (y = 8000), passes again southbound. Two meetings, numbered 1 and 2.
  Script a{.id = "A", .x_m = 100, .heading_deg = 0, .speed_mps = 0};
  Script b{.id = "B",
           .y_m = -8000,
           .heading_deg = 0,
           .speed_mps = 10,
           .orders = {{1600, 180.0, {}}},
           .turn_rate_dps = 180};
  const auto rs = EvaluateTracks({Simulate(a, 3300), Simulate(b, 3300)}, EvalConfig{});
  ASSERT_EQ(rs.size(), 4u);  // two meetings x two perspectives
  EXPECT_EQ(rs[0].meeting, 1);
  EXPECT_EQ(rs[2].meeting, 2);
  // First detection when B reaches y = -sqrt(5556^2 - 100^2) = -5555.1:
  // t = (8000 - 5555.1) / 10 = 244.49 s.
  EXPECT_NEAR(rs[0].t_detect_s, (8000.0 - std::sqrt(5556.0 * 5556.0 - 100.0 * 100.0)) / 10.0, 1e-6);
  // CPA abeam at y = 0: t = 800 s, r = 100 m.
  EXPECT_NEAR(rs[0].t_cpa_s, 800.0, 1e-6);
  EXPECT_NEAR(rs[0].r_cpa_m, 100.0, 1e-6);
  // Ends beyond 5556 + 500 = 6056 m opening: first frame with y > 6055.2,
  // t > 1405.5 -> 1406 s.
  EXPECT_NEAR(rs[0].t_end_s, 1406.0, 1e-9);
}

TEST(EncounterEngine, RangeHoveringAtDetectionDoesNotFlicker) {
  // B approaches to 5400 m, backs off to 5900 m (< 5556 + 500) and comes in
  // again: one encounter, not two.
  Script a{.id = "A", .heading_deg = 0, .speed_mps = 0};
  Script b{.id = "B",
           .y_m = 6000,
           .heading_deg = 180,
           .speed_mps = 5,
           .orders = {{120, 0.0, {}}, {220, 180.0, {}}},
           .turn_rate_dps = 180};
  const auto rs = EvaluateTracks({Simulate(a, 3000), Simulate(b, 3000)}, EvalConfig{});
  int meetings = 0;
  for (const auto& r : rs) meetings = std::max(meetings, r.meeting);
  EXPECT_EQ(meetings, 1);
}

TEST(EncounterEngine, DataGapTruncatesTheEncounter) {
  // B's track stops reporting for 120 s (> max_gap 60 s) before CPA.
  Track a = Line("A", 0, 0, 0, 2000);
  Track full = Line("B", 8000, 180, 10, 2000);
  Track b(full.info(), 60.0);
  for (const State& s : full.samples())
    if (s.t_s < 500 || s.t_s > 620) b.Append(s);
  const auto rs = EvaluateTracks({a, b}, EvalConfig{});
  ASSERT_FALSE(rs.empty());
  EXPECT_FALSE(rs[0].complete);
  // A lies still (speed 0): its perspective also notes that no rule applies.
  const auto& notes = rs[0].notes;
  EXPECT_NE(std::find(notes.begin(), notes.end(),
                      "encounter truncated (data gap) before it opened beyond R_detect"),
            notes.end());
}

TEST(EncounterEngine, PairSeenAtASingleInstantIsNotEvaluated) {
  // A heads north at 5 m/s from (0,0). B, 1000 m east of A's track, reports at
  // t = 0 and t = 100 only, more than max_gap_s = 60 s apart: at each of the
  // two frames the pair is seen together once, and never at the next frame.
  // Nothing to judge: no result, 2 instants. Then B reports every second
  // from t = 200 to 600: a real encounter, the pair's meeting 1 (the two
  // instants give their numbers back).
  const Track a = Line("A", 0, 0, 5, 600);
  Track b(VesselInfo{.id = "B"}, 60.0);
  b.Append(testing::At(0, 1000, 0, 0, 5));
  b.Append(testing::At(100, 1000, 500, 0, 5));
  for (int t = 200; t <= 600; ++t) b.Append(testing::At(t, 1000, 5.0 * t, 0, 5));
  EncounterEngine::Stats stats;
  const auto rs = EvaluateTracks({a, b}, EvalConfig{}, &stats);
  EXPECT_EQ(stats.instants, 2u);
  ASSERT_EQ(rs.size(), 2u);  // the encounter from t = 200 on, both perspectives
  for (const auto& r : rs) {
    EXPECT_DOUBLE_EQ(r.t_detect_s, 200.0);
    EXPECT_EQ(r.meeting, 1);
  }
}

TEST(EncounterEngine, StreamingGivesTheSameResultsAsWholeTracks) {
  Script own{.id = "own", .heading_deg = 0, .speed_mps = 6, .orders = {{350, 60.0, {}}}};
  Script tgt{.id = "tgt", .x_m = 6000, .y_m = 6000, .heading_deg = 270, .speed_mps = 6};
  const Track a = Simulate(own, 2500), b = Simulate(tgt, 2500);
  const auto whole = EvaluateTracks({a, b}, EvalConfig{});

  std::vector<EncounterResult> streamed;
  EncounterEngine e(EvalConfig{}, [&](EncounterResult&& r) { streamed.push_back(std::move(r)); });
  for (std::size_t i = 0; i < a.size(); ++i) {  // interleaved by time, as a log is
    e.Add(a.info(), a[i]);
    e.Add(b.info(), b[i]);
    e.AdvanceTo(a[i].t_s);
  }
  e.Finish();
  ASSERT_EQ(whole.size(), streamed.size());
  for (std::size_t i = 0; i < whole.size(); ++i) {
    EXPECT_EQ(whole[i].vessel, streamed[i].vessel);
    EXPECT_DOUBLE_EQ(whole[i].t_detect_s, streamed[i].t_detect_s);
    EXPECT_DOUBLE_EQ(whole[i].r_cpa_m, streamed[i].r_cpa_m);
    EXPECT_DOUBLE_EQ(*whole[i].compliance_pct, *streamed[i].compliance_pct);
  }
}

TEST(EncounterEngine, MemoryIsBoundedByActiveState) {
  // Two vessels 20 km apart for 20000 s at 1 Hz: no encounter, so held samples
  // stay near lag (60 s) + trim period (64 frames) per vessel, not 20001.
  EncounterEngine e(EvalConfig{}, [](EncounterResult&&) {});
  for (int k = 0; k <= 20000; ++k) {
    const double t = k;
    e.Add({.id = "A"}, State{.t_s = t, .pos_m = {0, 0}, .heading_deg = 0, .speed_mps = 0});
    e.Add({.id = "B"}, State{.t_s = t, .pos_m = {20000, 0}, .heading_deg = 0, .speed_mps = 0});
    e.AdvanceTo(t);
  }
  e.Finish();
  EXPECT_LT(e.stats().peak_samples, 2u * (60 + 64 + 4));
  EXPECT_EQ(e.stats().encounters, 0u);
}

TEST(EncounterEngine, OutOfOrderAndDuplicateSamplesAreReported) {
  EncounterEngine e(EvalConfig{}, [](EncounterResult&&) {});
  const VesselInfo a{.id = "A"};
  EXPECT_EQ(e.Add(a, State{.t_s = 10}), EncounterEngine::AddStatus::kOk);
  EXPECT_EQ(e.Add(a, State{.t_s = 5}), EncounterEngine::AddStatus::kReordered);
  EXPECT_EQ(e.Add(a, State{.t_s = 5}), EncounterEngine::AddStatus::kDuplicate);
  e.AdvanceTo(200);  // frames up to 200 - 60 = 140 analysed
  EXPECT_EQ(e.Add(a, State{.t_s = 100}), EncounterEngine::AddStatus::kTooLate);
}

TEST(EncounterEngine, VesselTypesFilterIgnoresOtherTypes) {
  EvalConfig c;
  c.encounter.vessel_types = {"power"};
  Track a = Line("A", 0, 0, 0, 1500);
  Track b = Line("B", 8000, 180, 10, 1500);
  b.mutable_info().type = "uuv";  // an underwater vehicle: not a COLREGS candidate
  EXPECT_TRUE(EvaluateTracks({a, b}, c).empty());
  b.mutable_info().type = "power";
  EXPECT_EQ(EvaluateTracks({a, b}, c).size(), 2u);
}

TEST(EncounterEngine, RuleEntryAfterAnEarlierApproachIsANewMeeting) {
  // Confirms a closer approach without risk is not hidden by a later rule
  // entry (docs/scoring.md 4.3). A: north at 5 m/s from (0, -3000). B: moored
  // at (300, 0) (speed 0: stationary, no rule), under way at t = 1000 s on
  // 030 toward 10 m/s (0.1 m/s^2). A passes B at t = 600 s: A at (0, 0),
  // range 300 m (meeting 1, role none). B then closes from astern of A
  // (B - A = (300, -2000) at t = 1000 s, bearing 171 deg from A's bow) and
  // becomes the overtaking vessel once closing (about t = 1063 s, B at
  // 6.3 m/s): meeting 2. At 10 m/s the predicted CPA from there is about
  // 1.8 km (relative velocity (5, 3.66) m/s from (300, -2000) m: tau = 5820 /
  // 38.4 = 151.6 s, d = (1058, -1445), r = 1791 m). Before the split the one
  // meeting took its CPA from rule entry, far more than 300 m.
  Script a{.id = "A", .y_m = -3000, .heading_deg = 0, .speed_mps = 5};
  Script b{.id = "B",
           .x_m = 300,
           .heading_deg = 30,
           .speed_mps = 0,
           .orders = {{.t_s = 1000, .speed_mps = 10.0}}};
  const auto rs = EvaluateTracks({Simulate(a, 2500), Simulate(b, 2500)}, EvalConfig{});
  const EncounterResult* first = nullptr;
  const EncounterResult* second = nullptr;
  for (const auto& r : rs) {
    if (r.vessel != "B") continue;
    (r.meeting == 1 ? first : second) = &r;
  }
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(first->role, Role::kNone);
  EXPECT_NEAR(first->r_cpa_m, 300.0, 1e-6);
  EXPECT_NEAR(first->t_cpa_s, 600.0, 1e-6);
  EXPECT_TRUE(first->complete);
  EXPECT_EQ(second->role, Role::kOvertaking);
  EXPECT_GT(second->t_detect_s, 1000.0);
  EXPECT_LT(second->t_detect_s, 1100.0);
  EXPECT_GT(second->r_cpa_m, 1000.0);
  EXPECT_EQ(second->meeting, 2);
}

}  // namespace
}  // namespace roadtest::evaluator
