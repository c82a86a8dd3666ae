// Unit tests of EncounterEngine's streaming interface (encounter.h): dense
// vessel handles, Add(handle, info, s) equal to Add(info, s), and
// Options::series (false: no series, every other field unchanged), and the
// spatial grid's two sorting paths (counting sort, std::sort) agreeing,
// Options::time_ordered (prompt frames, the same results as the lag), and
// LiveFeed (live frames with repeated and late reports, in time order).
// Every expectation is computed by hand; the arithmetic is in the comment.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "evaluator/encounter.h"
#include "evaluator/live_feed.h"
#include "tests/eval/synthetic.h"

namespace roadtest::evaluator {
namespace {

using testing::Script;
using testing::Simulate;

// Head-on on straight lines, sampled at 1 s for 2000 s:
//   A from (0, -5000) north at 5 m/s: A(t) = (0, -5000 + 5 t)
//   B from (100, 5000) south at 5 m/s: B(t) = (100, 5000 - 5 t)
// d(t) = B - A = (100, 10000 - 10 t): CPA at t = 1000 s, r = 100 m.
std::vector<Track> HeadOn() {
  const Script a{.id = "A", .x_m = 0, .y_m = -5000, .heading_deg = 0, .speed_mps = 5};
  const Script b{.id = "B", .x_m = 100, .y_m = 5000, .heading_deg = 180, .speed_mps = 5};
  return {Simulate(a, 2000), Simulate(b, 2000)};
}

// Crossing with a give-way turn: "own" north at 6 m/s turns to 060 at t = 350 s; "tgt"
// comes from (6000, 6000) west at 6 m/s (on own's starboard bow).
std::vector<Track> Crossing() {
  const Script own{.id = "own", .heading_deg = 0, .speed_mps = 6, .orders = {{350, 60.0, {}}}};
  const Script tgt{.id = "tgt", .x_m = 6000, .y_m = 6000, .heading_deg = 270, .speed_mps = 6};
  return {Simulate(own, 2500), Simulate(tgt, 2500)};
}

enum class Feed { kById, kByHandle };

// Streams equally sampled tracks through an engine, interleaved by time as a log is.
std::vector<EncounterResult> Stream(const std::vector<Track>& tracks, Feed feed, bool series) {
  std::vector<EncounterResult> out;
  EncounterEngine e(
      EvalConfig{}, [&out](EncounterResult&& r) { out.push_back(std::move(r)); },
      EncounterEngine::Options{.series = series});
  std::vector<int> handles;
  if (feed == Feed::kByHandle)
    for (const Track& tr : tracks) handles.push_back(e.Handle(tr.info()));
  for (std::size_t i = 0; i < tracks.front().size(); ++i) {
    for (std::size_t v = 0; v < tracks.size(); ++v) {
      const Track& tr = tracks[v];
      const auto status =
          feed == Feed::kByHandle ? e.Add(handles[v], tr.info(), tr[i]) : e.Add(tr.info(), tr[i]);
      EXPECT_EQ(status, EncounterEngine::AddStatus::kOk);
    }
    e.AdvanceTo(tracks.front()[i].t_s);
  }
  e.Finish();
  return out;
}

// Every field of two results is identical (exact: the same arithmetic ran),
// the series too when `with_series`.
void ExpectSameResult(const EncounterResult& x, const EncounterResult& y, bool with_series) {
  EXPECT_EQ(x.vessel, y.vessel);
  EXPECT_EQ(x.contact, y.contact);
  EXPECT_EQ(x.meeting, y.meeting);
  EXPECT_EQ(x.role, y.role);
  EXPECT_EQ(x.t_detect_s, y.t_detect_s);
  EXPECT_EQ(x.r_detect_m, y.r_detect_m);
  EXPECT_EQ(x.t_entry_s, y.t_entry_s);
  EXPECT_EQ(x.r_entry_m, y.r_entry_m);
  EXPECT_EQ(x.pose0.alpha_deg, y.pose0.alpha_deg);
  EXPECT_EQ(x.pose0.beta_deg, y.pose0.beta_deg);
  EXPECT_EQ(x.predicted_r_cpa0_m, y.predicted_r_cpa0_m);
  EXPECT_EQ(x.t_cpa_s, y.t_cpa_s);
  EXPECT_EQ(x.r_cpa_m, y.r_cpa_m);
  EXPECT_EQ(x.pose_cpa.alpha_deg, y.pose_cpa.alpha_deg);
  EXPECT_EQ(x.pose_cpa.beta_deg, y.pose_cpa.beta_deg);
  EXPECT_EQ(x.t_end_s, y.t_end_s);
  EXPECT_EQ(x.complete, y.complete);

  const ManeuverSummary& m = x.maneuver;
  const ManeuverSummary& n = y.maneuver;
  EXPECT_EQ(m.course0_deg, n.course0_deg);
  EXPECT_EQ(m.v0_mps, n.v0_mps);
  EXPECT_EQ(m.stationary, n.stationary);
  EXPECT_EQ(m.t_maneuver_s, n.t_maneuver_s);
  EXPECT_EQ(m.r_maneuver_m, n.r_maneuver_m);
  EXPECT_EQ(m.maneuver_is_turn, n.maneuver_is_turn);
  EXPECT_EQ(m.max_deviation_deg, n.max_deviation_deg);
  EXPECT_EQ(m.t_max_deviation_s, n.t_max_deviation_s);
  EXPECT_EQ(m.v_min_mps, n.v_min_mps);
  EXPECT_EQ(m.v_max_mps, n.v_max_mps);
  EXPECT_EQ(m.largest_turn_deg, n.largest_turn_deg);
  EXPECT_EQ(m.largest_turn_signed_deg, n.largest_turn_signed_deg);
  ASSERT_EQ(m.turns.size(), n.turns.size());
  for (std::size_t i = 0; i < m.turns.size(); ++i) {
    EXPECT_EQ(m.turns[i].t_start_s, n.turns[i].t_start_s);
    EXPECT_EQ(m.turns[i].t_end_s, n.turns[i].t_end_s);
    EXPECT_EQ(m.turns[i].change_deg, n.turns[i].change_deg);
    EXPECT_EQ(m.turns[i].range_start_m, n.turns[i].range_start_m);
  }

  EXPECT_EQ(x.safety.score_pct, y.safety.score_pct);
  EXPECT_EQ(x.safety.range_pct, y.safety.range_pct);
  EXPECT_EQ(x.safety.pose_pct, y.safety.pose_pct);
  EXPECT_EQ(x.safety.r_eff_m, y.safety.r_eff_m);
  EXPECT_EQ(x.safety.why, y.safety.why);
  EXPECT_EQ(x.compliance_pct, y.compliance_pct);
  ASSERT_EQ(x.penalties.size(), y.penalties.size());
  for (std::size_t i = 0; i < x.penalties.size(); ++i) {
    EXPECT_EQ(x.penalties[i].id, y.penalties[i].id);
    EXPECT_EQ(x.penalties[i].value, y.penalties[i].value);
    EXPECT_EQ(x.penalties[i].why, y.penalties[i].why);
  }
  EXPECT_EQ(x.notes, y.notes);

  if (!with_series) return;
  ASSERT_EQ(x.series.size(), y.series.size());
  for (std::size_t i = 0; i < x.series.size(); ++i) {
    EXPECT_EQ(x.series[i].t_s, y.series[i].t_s);
    EXPECT_EQ(x.series[i].heading_deg, y.series[i].heading_deg);
    EXPECT_EQ(x.series[i].speed_mps, y.series[i].speed_mps);
    EXPECT_EQ(x.series[i].range_m, y.series[i].range_m);
  }
}

void ExpectSameResults(const std::vector<EncounterResult>& x, const std::vector<EncounterResult>& y,
                       bool with_series) {
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    SCOPED_TRACE("result " + std::to_string(i) + " (" + x[i].vessel + " vs " + x[i].contact + ")");
    ExpectSameResult(x[i], y[i], with_series);
  }
}

TEST(EngineHandle, UnknownHandleThrowsInsteadOfCorruptingMemory) {
  EncounterEngine e(EvalConfig{}, [](EncounterResult&&) {});
  EXPECT_EQ(e.Handle({.id = "a"}), 0);
  EXPECT_THROW(e.Add(1, {.id = "b"}, State{.t_s = 1.0}), std::out_of_range);
  EXPECT_THROW(e.Add(-1, {.id = "a"}, State{.t_s = 1.0}), std::out_of_range);
  EXPECT_EQ(e.Add(0, {.id = "a"}, State{.t_s = 1.0}), EncounterEngine::AddStatus::kOk);
}

TEST(EngineHandle, DenseInOrderOfFirstAppearance) {
  // Confirms Handle() gives 0, 1, 0 for ids a, b, a, the next new id 2, and that the
  // other VesselInfo fields do not make a new vessel.
  EncounterEngine e(EvalConfig{}, [](EncounterResult&&) {});
  EXPECT_EQ(e.Handle({.id = "a"}), 0);
  EXPECT_EQ(e.Handle({.id = "b"}), 1);
  EXPECT_EQ(e.Handle({.id = "a"}), 0);
  EXPECT_EQ(e.Handle({.id = "a", .name = "Alpha", .type = "cargo", .length_m = 120.0}), 0);
  EXPECT_EQ(e.Handle({.id = "c"}), 2);
  EXPECT_EQ(e.Handle({.id = "b"}), 1);
  EXPECT_EQ(e.stats().vessels, 3u);

  // Add(info, s) for a registered id uses its handle: still three vessels.
  EXPECT_EQ(e.Add({.id = "b"}, State{.t_s = 1.0}), EncounterEngine::AddStatus::kOk);
  EXPECT_EQ(e.Add(e.Handle({.id = "b"}), {.id = "b"}, State{.t_s = 2.0}),
            EncounterEngine::AddStatus::kOk);
  // The same time through the other entry point is the same vessel's duplicate.
  EXPECT_EQ(e.Add(1, {.id = "b"}, State{.t_s = 1.0}), EncounterEngine::AddStatus::kDuplicate);
  EXPECT_EQ(e.Add({.id = "d"}, State{.t_s = 1.0}), EncounterEngine::AddStatus::kOk);
  EXPECT_EQ(e.Handle({.id = "d"}), 3);
  EXPECT_EQ(e.stats().vessels, 4u);

  // Add by handle records the fields that were still empty for that vessel.
  EXPECT_EQ(e.Add(2, {.id = "c", .name = "Charlie"}, State{.t_s = 1.0}),
            EncounterEngine::AddStatus::kOk);

  const std::vector<VesselInfo> vs = e.vessels();
  ASSERT_EQ(vs.size(), 4u);
  EXPECT_EQ(vs[0].id, "a");
  EXPECT_EQ(vs[1].id, "b");
  EXPECT_EQ(vs[2].id, "c");
  EXPECT_EQ(vs[3].id, "d");
  EXPECT_EQ(vs[2].name, "Charlie");
}

TEST(EngineHandle, AddByHandleEqualsAddByIdForAHeadOn) {
  // Confirms Add(Handle(info), info, s) gives exactly the results of Add(info, s).
  const std::vector<Track> tracks = HeadOn();
  const auto by_id = Stream(tracks, Feed::kById, true);
  const auto by_handle = Stream(tracks, Feed::kByHandle, true);
  ASSERT_EQ(by_id.size(), 2u);  // one meeting, two perspectives
  ExpectSameResults(by_id, by_handle, true);

  // The geometry by hand (HeadOn): CPA at t = 1000 s, r = 100 m, both head-on.
  for (const EncounterResult& r : by_handle) {
    SCOPED_TRACE(r.vessel);
    EXPECT_EQ(r.role, Role::kHeadOn);
    EXPECT_NEAR(r.t_cpa_s, 1000.0, 1e-6);
    EXPECT_NEAR(r.r_cpa_m, 100.0, 1e-6);
    // Detection at |d| = 5556: 10000 - 10 t = sqrt(5556^2 - 100^2) = 5555.1 -> t = 444.49 s.
    EXPECT_NEAR(r.t_detect_s, (10000.0 - std::sqrt(5556.0 * 5556.0 - 100.0 * 100.0)) / 10.0, 1e-6);
    ASSERT_TRUE(r.compliance_pct.has_value());
  }
  EXPECT_EQ(by_handle[0].vessel, "A");
  EXPECT_EQ(by_handle[0].contact, "B");
  EXPECT_EQ(by_handle[1].vessel, "B");
  EXPECT_EQ(by_handle[1].contact, "A");
}

TEST(EngineHandle, AddByHandleEqualsAddByIdForACrossing) {
  // Confirms the equality for a crossing with a give-way turn (roles, maneuver, penalties).
  const std::vector<Track> tracks = Crossing();
  const auto by_id = Stream(tracks, Feed::kById, true);
  const auto by_handle = Stream(tracks, Feed::kByHandle, true);
  ASSERT_EQ(by_id.size(), 2u);
  ExpectSameResults(by_id, by_handle, true);
  // tgt is on own's starboard bow (relative bearing 45 deg at t = 0): own gives way.
  EXPECT_EQ(by_handle[0].vessel, "own");
  EXPECT_EQ(by_handle[0].role, Role::kCrossingGiveWay);
  EXPECT_EQ(by_handle[1].role, Role::kCrossingStandOn);
  // Own turned from 000 to 060 at 3 deg/s: one turn of +60 deg (starboard).
  ASSERT_FALSE(by_handle[0].maneuver.turns.empty());
  EXPECT_NEAR(by_handle[0].maneuver.largest_turn_signed_deg, 60.0, 1e-6);
}

TEST(EngineOptions, SeriesFalseLeavesSeriesEmptyAndEverythingElseEqual) {
  // Confirms Options{.series = false} empties every series and changes nothing else.
  for (const auto& [name, tracks] :
       {std::pair{"head-on", HeadOn()}, std::pair{"crossing", Crossing()}}) {
    SCOPED_TRACE(name);
    const auto with = Stream(tracks, Feed::kByHandle, true);
    const auto without = Stream(tracks, Feed::kByHandle, false);
    ASSERT_EQ(with.size(), 2u);
    ExpectSameResults(with, without, false);
    for (const EncounterResult& r : without) EXPECT_TRUE(r.series.empty()) << r.vessel;
    for (const EncounterResult& r : with) EXPECT_FALSE(r.series.empty()) << r.vessel;
  }
}

TEST(EngineOptions, SeriesOfAStraightHeadOnIsTheGeometry) {
  // Confirms the series points of A in the head-on: A keeps 000 at 5 m/s, and the range is
  // |d(t)| = sqrt(100^2 + (10000 - 10 t)^2), inside [t_detect, t_cpa] = [444.49, 1000].
  const auto rs = Stream(HeadOn(), Feed::kById, true);
  ASSERT_EQ(rs.size(), 2u);
  const EncounterResult& a = rs[0];
  ASSERT_EQ(a.vessel, "A");
  ASSERT_FALSE(a.series.empty());
  // Times: t_detect = 444.49, A's samples 445 .. 1000 (556), plus t_cpa when it is not
  // exactly the sample 1000: 557 or 558 times. Decimated with stride 557 / 60 = 9 (or
  // 558 / 60 = 9): ceil(557 / 9) = ceil(558 / 9) = 62 points, the first at t_detect.
  EXPECT_EQ(a.series.size(), 62u);
  EXPECT_EQ(a.series.front().t_s, a.t_detect_s);
  EXPECT_NEAR(a.series.front().range_m, 5556.0, 1e-6);  // R_detect at detection
  EXPECT_NEAR(a.series[1].t_s, 445.0 + 8.0, 1e-9);      // index 9 of the times: sample 453
  for (const SeriesPoint& p : a.series) {
    SCOPED_TRACE("t = " + std::to_string(p.t_s));
    EXPECT_GE(p.t_s, a.t_detect_s - 1e-9);
    EXPECT_LE(p.t_s, a.t_cpa_s + 1e-9);
    EXPECT_NEAR(p.heading_deg, 0.0, 1e-9);
    EXPECT_NEAR(p.speed_mps, 5.0, 1e-9);
    const double dy = 10000.0 - 10.0 * p.t_s;
    EXPECT_NEAR(p.range_m, std::sqrt(100.0 * 100.0 + dy * dy), 1e-6);
  }
}

// Three head-on pairs like HeadOn(), pair k shifted by (dx_k, dy_k), with the two
// vessels of each pair in different grid cells (cell = R_detect = 5556 m):
//   pair 0 at x = -50 / +50: cells cx = -1 and 0;
//   pair 1 shifted by (40000, 5556): A at x = 39950 (cx = 7), B at 40050 (cx = 7),
//     y crosses the cell rows 5556 k on the way;
//   pair 2 shifted by (-40000, -2778).
// Pairs are >= 40 km apart, so each vessel meets only its partner.
std::vector<Track> ThreeHeadOns() {
  std::vector<Track> out;
  const double dx[3] = {0.0, 40000.0, -40000.0}, dy[3] = {0.0, 5556.0, -2778.0};
  for (int k = 0; k < 3; ++k) {
    const std::string n = std::to_string(k);
    const Script a{
        .id = "A" + n, .x_m = dx[k] - 50, .y_m = dy[k] - 5000, .heading_deg = 0, .speed_mps = 5};
    const Script b{
        .id = "B" + n, .x_m = dx[k] + 50, .y_m = dy[k] + 5000, .heading_deg = 180, .speed_mps = 5};
    out.push_back(Simulate(a, 2000));
    out.push_back(Simulate(b, 2000));
  }
  return out;
}

TEST(EngineGrid, SparseBoxSortPathGivesTheCountingSortResults) {
  // Confirms that the grid finds the same pairs at the same times whichever way it is
  // sorted. Without the far vessel the occupied cells span about 90 km x 10 km: 17 x 3
  // cells <= 4 n + 1024, counting sort. A seventh vessel 10^8 m east makes the box
  // 18000 cells wide (> 4 * 7 + 1024): std::sort. It meets nobody.
  const std::vector<Track> dense = ThreeHeadOns();
  std::vector<Track> sparse = dense;
  sparse.push_back(
      Simulate(Script{.id = "far", .x_m = 1e8, .y_m = 0, .heading_deg = 90, .speed_mps = 5}, 2000));
  const auto counting = Stream(dense, Feed::kByHandle, false);
  const auto sorted = Stream(sparse, Feed::kByHandle, false);
  ASSERT_EQ(counting.size(), 6u);  // three meetings, two perspectives each
  ExpectSameResults(counting, sorted, false);
  // Every pair as HeadOn() computes it by hand: CPA 100 m at t = 1000 s, detection at
  // (10000 - sqrt(5556^2 - 100^2)) / 10 = 444.49 s.
  for (const EncounterResult& r : counting) {
    SCOPED_TRACE(r.vessel + " vs " + r.contact);
    EXPECT_EQ(r.vessel.substr(1), r.contact.substr(1));  // partner of the same pair
    EXPECT_EQ(r.role, Role::kHeadOn);
    EXPECT_NEAR(r.r_cpa_m, 100.0, 1e-6);
    EXPECT_NEAR(r.t_cpa_s, 1000.0, 1e-6);
    EXPECT_NEAR(r.t_detect_s, (10000.0 - std::sqrt(5556.0 * 5556.0 - 100.0 * 100.0)) / 10.0, 1e-6);
  }
}

// `n` straight-running vessels "v0", "v1", ... at uniformly random positions in the
// square [-half_m, half_m]^2, random headings, speeds 2-8 m/s, sampled at 1 s for
// `duration_s`. SplitMix64 from `seed`: the same tracks on every platform.
std::vector<Track> RandomTraffic(int n, double half_m, std::uint64_t seed, int duration_s) {
  auto uniform = [&seed](double lo, double hi) {  // SplitMix64, [lo, hi)
    std::uint64_t z = (seed += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) / 9007199254740992.0;
  };
  std::vector<Track> out;
  for (int i = 0; i < n; ++i)
    out.push_back(Simulate(Script{.id = "v" + std::to_string(i),
                                  .x_m = uniform(-half_m, half_m),
                                  .y_m = uniform(-half_m, half_m),
                                  .heading_deg = uniform(0, 360),
                                  .speed_mps = uniform(2, 8)},
                           duration_s));
  return out;
}

TEST(EngineGrid, BothSortPathsAgreeOnRandomTraffic) {
  // Confirms the same on 60 vessels at random positions in a 40 km square (7 x 7 to 8 x 8
  // cells, about one vessel per cell), random headings and speeds 2-8 m/s, 1500 s:
  // dozens of meetings across cell edges. The reference is the std::sort path (a far
  // vessel widens the box); the counting sort must give the same results, in order.
  const std::vector<Track> dense = RandomTraffic(60, 20000, 12345, 1500);
  std::vector<Track> sparse = dense;
  sparse.push_back(
      Simulate(Script{.id = "far", .x_m = 1e8, .y_m = 0, .heading_deg = 90, .speed_mps = 5}, 1500));
  const auto counting = Stream(dense, Feed::kByHandle, false);
  const auto sorted = Stream(sparse, Feed::kByHandle, false);
  EXPECT_GE(counting.size(), 20u);
  ExpectSameResults(counting, sorted, false);
}

// Every sample of `tracks` merged in time order (ties by track), as a sorted log.
struct Row {
  std::size_t v;
  State s;
};
std::vector<Row> Merge(const std::vector<Track>& tracks) {
  std::vector<Row> rows;
  for (std::size_t v = 0; v < tracks.size(); ++v)
    for (const State& s : tracks[v].samples()) rows.push_back({v, s});
  std::stable_sort(rows.begin(), rows.end(),
                   [](const Row& x, const Row& y) { return x.s.t_s < y.s.t_s; });
  return rows;
}

// Streams merged rows, AdvanceTo(row time) every `every` rows, as the CLI does.
std::vector<EncounterResult> StreamMerged(const std::vector<Track>& tracks, bool time_ordered,
                                          std::size_t every) {
  std::vector<EncounterResult> out;
  EncounterEngine e(
      EvalConfig{}, [&out](EncounterResult&& r) { out.push_back(std::move(r)); },
      EncounterEngine::Options{.series = true, .time_ordered = time_ordered});
  std::size_t n = 0;
  for (const Row& r : Merge(tracks)) {
    EXPECT_EQ(e.Add(tracks[r.v].info(), r.s), EncounterEngine::AddStatus::kOk);
    if (++n % every == 0) e.AdvanceTo(r.s.t_s);
  }
  e.Finish();
  return out;
}

// Keeps every `k`-th sample of a track, and none in [gap_from, gap_to).
Track Thin(const Track& tr, std::size_t k, double gap_from = 1e300, double gap_to = 1e300) {
  Track out(tr.info(), tr.max_gap_s());
  for (std::size_t i = 0; i < tr.size(); i += k)
    if (!(tr[i].t_s >= gap_from && tr[i].t_s < gap_to)) out.Append(tr[i]);
  return out;
}

TEST(EngineTimeOrdered, SameResultsAsTheLagWithMixedReportIntervalsAndGaps) {
  // Confirms Options::time_ordered changes when frames run, not what they find: 40
  // random vessels (as BothSortPathsAgreeOnRandomTraffic) reporting every 1, 2, 5, 10
  // or 30 s, and every fifth of them silent for 90 s (> max_gap_s = 60: a gap) from
  // t = 400 s. Every field of every result is identical, series included, whether the
  // engine is advanced every row or every 7 rows.
  const std::size_t every_k[5] = {1, 2, 5, 10, 30};
  std::vector<Track> tracks;
  const std::vector<Track> full = RandomTraffic(40, 15000, 777, 1500);
  for (std::size_t i = 0; i < full.size(); ++i)
    tracks.push_back(i % 5 == 4 ? Thin(full[i], 1, 400.0, 490.0) : Thin(full[i], every_k[i % 5]));
  for (std::size_t every : {std::size_t{1}, std::size_t{7}}) {
    SCOPED_TRACE("AdvanceTo every " + std::to_string(every) + " rows");
    const auto lag = StreamMerged(tracks, false, every);
    const auto prompt = StreamMerged(tracks, true, every);
    EXPECT_GE(lag.size(), 20u);
    ExpectSameResults(lag, prompt, true);
  }
}

TEST(EngineTimeOrdered, FramesRunAsSoonAsEveryReportingVesselHasReachedThem) {
  // A reports every 1 s, B every 10 s, from t = 0; step_s = 1, max_gap_s = 60.
  EncounterEngine e(
      EvalConfig{}, [](EncounterResult&&) {}, EncounterEngine::Options{.time_ordered = true});
  auto add = [&e](const char* id, double t) {
    return e.Add({.id = id}, State{.t_s = t, .pos_m = {0.0, 0.0}});
  };
  for (int t = 0; t <= 95; ++t) {
    EXPECT_EQ(add("A", t), EncounterEngine::AddStatus::kOk);
    if (t % 10 == 0) {
      EXPECT_EQ(add("B", t), EncounterEngine::AddStatus::kOk);
    }
  }
  // Promise 95: B's latest is 90 and it reported within 60 s, so frame 91 could still
  // change (its next report may come at 95..150): frames 0..90 run. The lag would stop
  // at 95 - 60 = 35.
  e.AdvanceTo(95);
  EXPECT_EQ(e.analysed_until(), 90.0);
  EXPECT_EQ(add("A", 94.5), EncounterEngine::AddStatus::kTooLate);  // before the promise
  // B falls silent. At promise 150, 150 - 90 = 60 is not more than max_gap_s: B's next
  // report could still bracket frame 91 without a gap, so nothing moves.
  for (int t = 96; t <= 150; ++t) add("A", t);
  e.AdvanceTo(150);
  EXPECT_EQ(e.analysed_until(), 90.0);
  // At 151, 151 - 90 = 61 > 60: any later report of B leaves a gap. Only A counts,
  // whose latest is 151, so frames strictly before the promise run: up to 150.
  add("A", 151);
  e.AdvanceTo(151);
  EXPECT_EQ(e.analysed_until(), 150.0);
}

TEST(EngineTimeOrdered, RowsOfFilteredVesselsAfterTheLastKeptSampleAnalyseNoMore) {
  // Confirms the lag's frames when only filtered vessels keep reporting (the CLI
  // advances on their rows too). encounter.vessel_types = {cargo}: A and B (cargo,
  // HeadOn() cut at t = 900 s, encounter open, CPA still ahead) stop; a tug reports on
  // up to t = 960.5. There no kept vessel is reporting any more (960.5 - 900 > 60), so
  // every later frame is fixed; but the lag analyses up to 960.5 - 60 = 900.5 only,
  // and Finish stops at the last kept sample (900), closing the encounter as "end of
  // data" at 900. Analysing every frame before 960.5 would have closed it as a "data
  // gap" at frame 901.
  EvalConfig config;
  config.encounter.vessel_types = {"cargo"};
  std::vector<Track> tracks;
  for (const Track& full : HeadOn()) {
    VesselInfo info = full.info();
    info.type = "cargo";
    Track cut(info, full.max_gap_s());
    for (const State& st : full.samples())
      if (st.t_s <= 900.0) cut.Append(st);
    tracks.push_back(cut);
  }
  Track tug({.id = "tug", .type = "tug"}, 60.0);
  for (int t = 0; t <= 960; ++t) tug.Append(State{.t_s = static_cast<double>(t)});
  tug.Append(State{.t_s = 960.5});
  tracks.push_back(tug);

  std::vector<EncounterResult> results[2];
  for (const bool ordered : {false, true}) {
    EncounterEngine e(
        config, [&](EncounterResult&& r) { results[ordered].push_back(std::move(r)); },
        EncounterEngine::Options{.time_ordered = ordered});
    for (const Row& r : Merge(tracks)) {
      e.Add(tracks[r.v].info(), r.s);
      e.AdvanceTo(r.s.t_s);
    }
    e.Finish();
  }
  ASSERT_EQ(results[false].size(), 2u);
  ExpectSameResults(results[false], results[true], true);
  for (const EncounterResult& r : results[true]) {
    EXPECT_EQ(r.t_end_s, 900.0);
    EXPECT_FALSE(r.complete);
    ASSERT_FALSE(r.notes.empty());
    EXPECT_NE(r.notes[0].find("end of data"), std::string::npos) << r.notes[0];
  }
}

TEST(EngineTimeOrdered, OutOfOrderInputFallsBackToTheLag) {
  // Confirms a sample earlier than another vessel's latest (but not before the
  // promise) is taken, and from then on frames lag max_gap_s = 60 s behind.
  EncounterEngine e(
      EvalConfig{}, [](EncounterResult&&) {}, EncounterEngine::Options{.time_ordered = true});
  for (int t = 0; t <= 100; ++t) {
    e.Add({.id = "A"}, State{.t_s = static_cast<double>(t)});
    e.Add({.id = "B"}, State{.t_s = static_cast<double>(t)});
  }
  e.AdvanceTo(100);
  EXPECT_EQ(e.analysed_until(), 99.0);  // both at 100: every frame before the promise
  EXPECT_EQ(e.Add({.id = "A"}, State{.t_s = 105}), EncounterEngine::AddStatus::kOk);
  // B at 102 < A's 105: out of order, yet after the promise (100): accepted.
  EXPECT_EQ(e.Add({.id = "B"}, State{.t_s = 102}), EncounterEngine::AddStatus::kOk);
  // Lag from now on: AdvanceTo(140) would analyse up to 140 - 60 = 80 < 99: nothing new.
  e.AdvanceTo(140);
  EXPECT_EQ(e.analysed_until(), 99.0);
  for (int t = 106; t <= 200; ++t) e.Add({.id = "A"}, State{.t_s = static_cast<double>(t)});
  e.AdvanceTo(200);
  EXPECT_EQ(e.analysed_until(), 140.0);  // 200 - 60
}

// Live frames of the head-on every 0.5 s, as the evaluator service sees them:
// each frame carries every vessel's latest report, A's on time (its report of
// floor(t)) and B's one second late (floor(t) - 1), both repeated at the half
// seconds. `window_s` 2 covers B's delay.
struct LiveRun {
  std::vector<EncounterResult> results;
  double analysed_at_600 = 0.0;  // analysed_until() after the frame at t = 600
  std::size_t late = 0;
};
LiveRun RunLive(const std::vector<Track>& tracks, double window_s) {
  LiveRun run;
  EncounterEngine e(
      EvalConfig{}, [&run](EncounterResult&& r) { run.results.push_back(std::move(r)); },
      EncounterEngine::Options{.time_ordered = true});
  LiveFeed feed(&e, window_s);
  for (int k = 0; k <= 4000; ++k) {  // frames t = 0, 0.5, ..., 2000
    const double t = 0.5 * k;
    const auto a = static_cast<std::size_t>(std::floor(t));
    feed.Offer(tracks[0].info(), tracks[0][a]);
    if (a >= 1) feed.Offer(tracks[1].info(), tracks[1][a - 1]);
    feed.FrameDone(t);
    if (t == 600.0) run.analysed_at_600 = e.analysed_until();
  }
  feed.Finish();
  run.late = feed.late();
  return run;
}

TEST(LiveFeed, RepeatedAndLateReportsGiveTheResultsOfTheWholeTracks) {
  // B's last report (t = 2000) never comes: the live run sees B up to 1999.
  std::vector<Track> tracks = HeadOn();
  Track b(tracks[1].info(), tracks[1].max_gap_s());
  for (std::size_t i = 0; i + 1 < tracks[1].size(); ++i) b.Append(tracks[1][i]);
  const auto whole = EvaluateTracks({tracks[0], b}, EvalConfig{});
  const LiveRun live = RunLive({tracks[0], b}, 2.0);
  EXPECT_EQ(live.late, 0u);
  ASSERT_EQ(whole.size(), 2u);
  ExpectSameResults(whole, live.results, true);
}

TEST(LiveFeed, FramesOutOfOrderWithinTheWindowLoseNothing) {
  // Frames every 1 s of the head-on, every pair (2k, 2k + 1) delivered
  // swapped: frame 2k + 1 with both vessels' reports of 2k + 1, then frame 2k
  // with those of 2k. Window 2 s covers the swap: the older reports are held,
  // not taken for repeats, and the results are the whole tracks'.
  const std::vector<Track> tracks = HeadOn();
  std::vector<EncounterResult> out;
  EncounterEngine e(
      EvalConfig{}, [&out](EncounterResult&& r) { out.push_back(std::move(r)); },
      EncounterEngine::Options{.time_ordered = true});
  LiveFeed feed(&e, 2.0);
  for (std::size_t k = 0; k + 1 < tracks[0].size(); k += 2) {
    for (const std::size_t i : {k + 1, k}) {
      feed.Offer(tracks[0].info(), tracks[0][i]);
      feed.Offer(tracks[1].info(), tracks[1][i]);
      feed.FrameDone(tracks[0][i].t_s);
    }
  }
  feed.Offer(tracks[0].info(), tracks[0][2000]);  // the last, unpaired frame
  feed.Offer(tracks[1].info(), tracks[1][2000]);
  feed.FrameDone(2000.0);
  feed.Finish();
  EXPECT_EQ(feed.late(), 0u);
  ExpectSameResults(EvaluateTracks(tracks, EvalConfig{}), out, true);
}

TEST(LiveFeed, FramesRunTheWindowBehindTheLiveFrameNotTheGapLimit) {
  // At the frame t = 600 the cut is 600 - 2 = 598. A's reports up to 598 and
  // B's up to 598 (of 599 offered) are in the engine, and AdvanceTo(598)
  // runs the frames before it: up to 597. The lag would be at
  // 598 - max_gap_s 60 = 538.
  const LiveRun live = RunLive(HeadOn(), 2.0);
  EXPECT_EQ(live.analysed_at_600, 597.0);
}

TEST(LiveFeed, AReportLaterThanTheWindowIsCountedAndLeftOut) {
  // C appears at the frame t = 600 (cut 598 after it) with reports of
  // t = 590 and 591 in the next frames: older than the released 598, so
  // left out (2 late), and the engine never sees C.
  std::vector<EncounterResult> out;
  EncounterEngine e(
      EvalConfig{}, [&out](EncounterResult&& r) { out.push_back(std::move(r)); },
      EncounterEngine::Options{.time_ordered = true});
  LiveFeed feed(&e, 2.0);
  for (int t = 0; t <= 600; ++t) {
    feed.Offer({.id = "A"}, State{.t_s = static_cast<double>(t), .pos_m = {0.0, 5.0 * t}});
    feed.FrameDone(t);
  }
  feed.Offer({.id = "C"}, State{.t_s = 590.0, .pos_m = {100.0, 2950.0}});
  feed.Offer({.id = "C"}, State{.t_s = 591.0, .pos_m = {100.0, 2955.0}});
  feed.Offer({.id = "C"}, State{.t_s = 591.0, .pos_m = {100.0, 2955.0}});  // a repeat: ignored
  EXPECT_EQ(feed.late(), 2u);
  feed.Finish();
  EXPECT_TRUE(out.empty());  // C, 100 m from A, was never analysed
}

}  // namespace
}  // namespace roadtest::evaluator
