// Tests of AIS report gaps (issue 13, item 4; docs/scoring.md "AIS gaps"):
// an AIS track is bridged by linear interpolation across report gaps up to
// encounter.ais_max_gap_s, so that a closest approach inside such a gap is
// found and marked cpa_interpolated; an encounter cut by a longer gap still
// gets a CPA across it, marked cpa_estimate; exact input (track CSV) keeps
// splitting at encounter.max_gap_s.
//
// And the certifier's check (AisGapCheck.EveryCloseApproachIsReported): a
// brute-force closest approach of every pair of moving vessels (linear
// interpolation, report gaps up to 300 s bridged) over every AIS file in
// tests/data, the shared Kystverket samples when present, and every AIS file
// in $ROADTEST_AIS_CHECK_DIR; every pair under 2 km must have an encounter
// whose r_cpa is within max(20 m, 5 %) of it, and its mirrored perspective.
// Run it on other files with
//   ROADTEST_AIS_CHECK_DIR=/path/to/ais ctest -R AisGapCheck --output-on-failure
// (ROADTEST_AIS_CHECK_MAX_GAP_S changes the 300 s bridge of the check).
// tests/data/ais_kystverket_gap.csv is MeetingAis(1000, 1200) below, written
// to a file (byte for byte), so that the check has a pair in a gap in CI.
//
// The built AIS files lie on the equator, where (WGS84, a = 6378137 m,
// e^2 = 0.00669438) one degree of longitude is a * pi/180 = 111319.49 m east
// and one degree of latitude is a (1 - e^2) * pi/180 = 110574.27 m north;
// the tangent plane departs from these arcs by far less than a millimetre
// over the 11 km used here. Positions are written with 6 decimals (+-0.06 m).

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "evaluator/config.h"
#include "evaluator/encounter.h"
#include "evaluator/io/driver.h"
#include "evaluator/io/readers.h"
#include "tests/common/scratch.h"

namespace roadtest::evaluator::io {
namespace {

namespace fs = std::filesystem;

constexpr double kEastPerDeg = 111319.49;  // m per degree of longitude at the equator
// Longitude of x = 0: the tracks lie east of 0 N 0 E, the position a
// transponder without a fix reports (dropped). On the equator a shift in
// longitude changes no distance: the ellipsoid is symmetric about its axis.
constexpr double kLon0Deg = 1.0;
constexpr double kNorthPerDeg = 110574.27;  // m per degree of latitude at the equator
constexpr double kOffsetLatDeg = 0.0009;    // B's track: 0.0009 * 110574.27 = 99.517 m north

std::string TempPath(const std::string& name) {
  return roadtest_test::ScratchPath("roadtest_gaps_", name);
}

std::string WriteTemp(const std::string& name, const std::string& content) {
  const std::string path = TempPath(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  return path;
}

// "2020-01-01 HH:MM:SS" for t seconds after midnight (t < 1 day).
std::string Time(int t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "2020-01-01 %02d:%02d:%02d", t / 3600, t / 60 % 60, t % 60);
  return buf;
}

// A meeting of two vessels on the equator, as a Kystverket AIS file: A
// (mmsi 111111111) at x = -5500 + 5 t m, y = 0, heading east at 5 m/s
// (9.7 kn); B (222222222) at x = 5500 - 5 t, y = 99.517 m, heading west at
// 5 m/s. Reports every 10 s for t = 0..2200 s, except that B sends none
// strictly inside (gap_from_s, gap_to_s). Both move in straight lines, so the
// interpolated CPA is the true one: at t = 1100 s both are at x = 0 and the
// range is B's offset, 99.517 m.
std::string MeetingAis(int gap_from_s, int gap_to_s) {
  std::ostringstream out;
  out << "mmsi;date_time_utc;sog;cog;true_heading;nav_status;calc_speed;lon;lat\n";
  char buf[160];
  for (int t = 0; t <= 2200; t += 10) {
    std::snprintf(buf, sizeof buf, "111111111;%s;9.7;90.0;90;0;;%.6f;0.000000\n", Time(t).c_str(),
                  kLon0Deg + (-5500.0 + 5.0 * t) / kEastPerDeg);
    out << buf;
    if (t > gap_from_s && t < gap_to_s) continue;
    std::snprintf(buf, sizeof buf, "222222222;%s;9.7;270.0;270;0;;%.6f;%.6f\n", Time(t).c_str(),
                  kLon0Deg + (5500.0 - 5.0 * t) / kEastPerDeg, kOffsetLatDeg);
    out << buf;
  }
  return out.str();
}

// The same meeting as a track CSV (exact input), x/y in metres.
std::string MeetingTrackCsv(int gap_from_s, int gap_to_s) {
  std::ostringstream out;
  out << "time,id,x,y,heading,speed\n";
  for (int t = 0; t <= 2200; t += 10) {
    out << t << ",A," << (-5500 + 5 * t) << ",0,90,5\n";
    if (t > gap_from_s && t < gap_to_s) continue;
    out << t << ",B," << (5500 - 5 * t) << "," << kOffsetLatDeg * kNorthPerDeg << ",270,5\n";
  }
  return out.str();
}

EvaluationRun Evaluate(const std::string& path, Format format) {
  EvaluationRun run;
  run.config = Preset("ship");
  LoadAndEvaluate({{path, format}}, {}, run.config, &run);
  return run;
}

const EncounterResult* Find(const EvaluationRun& run, const std::string& vessel,
                            const std::string& contact, int meeting) {
  for (const auto& r : run.encounters)
    if (r.vessel == vessel && r.contact == contact && r.meeting == meeting) return &r;
  return nullptr;
}

bool HasNoteStarting(const EncounterResult& r, const std::string& prefix) {
  return std::any_of(r.notes.begin(), r.notes.end(),
                     [&](const std::string& n) { return n.rfind(prefix, 0) == 0; });
}

TEST(AisGaps, CpaInsideA200SecondGapIsInterpolated) {
  // Confirms a closest approach inside a 200 s AIS report gap is found by
  // interpolating across it. B is silent from t = 1000 s to 1200 s; the CPA
  // is at t = 1100 s, 99.517 m (MeetingAis). Splitting at max_gap_s = 60 s
  // (before this change) ended the encounter at t = 1000 s with
  // r_cpa = sqrt(1000^2 + 99.517^2) = 1004.94 m (A at -500 m, B at +500 m).
  const EvaluationRun run = Evaluate(WriteTemp("gap200.csv", MeetingAis(1000, 1200)), Format::kAis);
  for (const auto& [own, contact] :
       {std::pair{"111111111", "222222222"}, std::pair{"222222222", "111111111"}}) {
    SCOPED_TRACE(own);
    const EncounterResult* r = Find(run, own, contact, 1);
    ASSERT_NE(r, nullptr);
    EXPECT_NEAR(r->r_cpa_m, 99.517, 0.3);
    EXPECT_NEAR(r->t_cpa_s, 1100.0, 0.5);
    EXPECT_DOUBLE_EQ(r->max_gap_s, 200.0);  // B's reports at 1000 s and 1200 s
    EXPECT_TRUE(r->cpa_interpolated);
    EXPECT_FALSE(r->cpa_estimate);
    // One meeting: the encounter goes on across the gap and opens at
    // 10 (t - 1100) = 5556 + 500 m, t = 1705.6 s, past CPA.
    EXPECT_TRUE(r->complete);
    EXPECT_EQ(Find(run, own, contact, 2), nullptr);
    EXPECT_TRUE(HasNoteStarting(
        *r,
        "CPA interpolated: 222222222 sent no report for 200 s (t=1000.0-1200.0 s, longer than "
        "encounter.max_gap_s = 60 s, bridged up to 600 s); the closest approach 100 m at t=1100.0 "
        "s lies inside that gap"))
        << ::testing::PrintToString(r->notes);
  }
}

TEST(AisGaps, GapBeyondTheLimitGivesAnEstimatedCpa) {
  // Confirms an encounter cut by a gap beyond encounter.ais_max_gap_s (600 s)
  // is still reported, its CPA estimated across the gap and marked so. B is
  // silent from t = 700 s to 1500 s (800 s). Detection at R_detect:
  // 11000 - 10 t = 5556 -> t = 544.4 s; the frames end the encounter at the
  // gap (t = 700 s, range sqrt(4000^2 + 99.517^2) = 4001.2 m, the CPA before
  // this change); across the gap both move straight, so the estimate is the
  // true CPA, 99.517 m at t = 1100 s.
  const EvaluationRun run = Evaluate(WriteTemp("gap800.csv", MeetingAis(700, 1500)), Format::kAis);
  for (const auto& [own, contact] :
       {std::pair{"111111111", "222222222"}, std::pair{"222222222", "111111111"}}) {
    SCOPED_TRACE(own);
    const EncounterResult* r = Find(run, own, contact, 1);
    ASSERT_NE(r, nullptr);
    EXPECT_NEAR(r->t_detect_s, 544.4, 0.5);
    EXPECT_NEAR(r->t_end_s, 700.0, 1.0);
    EXPECT_FALSE(r->complete);
    EXPECT_NEAR(r->r_cpa_m, 99.517, 0.3);
    EXPECT_NEAR(r->t_cpa_s, 1100.0, 0.5);
    EXPECT_DOUBLE_EQ(r->max_gap_s, 800.0);
    EXPECT_TRUE(r->cpa_interpolated);
    EXPECT_TRUE(r->cpa_estimate);
    EXPECT_TRUE(HasNoteStarting(
        *r,
        "CPA estimate: 222222222 sent no report for 800 s (t=700.0-1500.0 s), beyond the bridging "
        "limit of 600 s"))
        << ::testing::PrintToString(r->notes);
  }
}

TEST(AisGaps, ExactTrackCsvWithTheSameGapStillSplits) {
  // Confirms exact input is unchanged: the same 200 s gap in a track CSV
  // splits B at encounter.max_gap_s = 60 s, so the first meeting ends at the
  // gap with r_cpa = sqrt(1000^2 + 99.517^2) = 1004.94 m (t = 1000 s), not
  // interpolated, and no perspective reports the 99.5 m inside the gap.
  const EvaluationRun run =
      Evaluate(WriteTemp("gap200_track.csv", MeetingTrackCsv(1000, 1200)), Format::kTrackCsv);
  const EncounterResult* r = Find(run, "A", "B", 1);
  ASSERT_NE(r, nullptr);
  EXPECT_NEAR(r->r_cpa_m, 1004.94, 0.05);
  EXPECT_NEAR(r->t_cpa_s, 1000.0, 1e-6);
  EXPECT_FALSE(r->complete);
  EXPECT_FALSE(r->cpa_interpolated);
  EXPECT_FALSE(r->cpa_estimate);
  EXPECT_DOUBLE_EQ(r->max_gap_s, 10.0);  // the gap itself starts at the window's end
  for (const auto& e : run.encounters) {
    EXPECT_GT(e.r_cpa_m, 1000.0) << e.vessel << " vs " << e.contact << " #" << e.meeting;
    EXPECT_FALSE(e.cpa_interpolated);
  }
}

TEST(AisGaps, BridgingLimitComesFromTheConfiguration) {
  // Confirms encounter.ais_max_gap_s is the limit: at 150 s the 200 s gap is
  // beyond it, so the encounter ends at t = 1000 s and its CPA (99.517 m at
  // 1100 s) is an estimate across the gap, with the limit named in the note.
  EvaluationRun run;
  run.config = Preset("ship");
  run.config.encounter.ais_max_gap_s = 150.0;
  LoadAndEvaluate({{WriteTemp("gap200_150.csv", MeetingAis(1000, 1200)), Format::kAis}}, {},
                  run.config, &run);
  const EncounterResult* r = Find(run, "111111111", "222222222", 1);
  ASSERT_NE(r, nullptr);
  EXPECT_NEAR(r->r_cpa_m, 99.517, 0.3);
  EXPECT_TRUE(r->cpa_estimate);
  EXPECT_FALSE(r->complete);
  EXPECT_TRUE(HasNoteStarting(*r,
                              "CPA estimate: 222222222 sent no report for 200 s (t=1000.0-1200.0 "
                              "s), beyond the bridging limit of 150 s"))
      << ::testing::PrintToString(r->notes);
}

TEST(AisGaps, ReportsWithoutGapsAreNotMarked) {
  // Confirms a meeting with reports every 10 s is neither interpolated nor an
  // estimate, and its largest interval is the 10 s reporting period.
  const EvaluationRun run = Evaluate(WriteTemp("nogap.csv", MeetingAis(0, 0)), Format::kAis);
  const EncounterResult* r = Find(run, "111111111", "222222222", 1);
  ASSERT_NE(r, nullptr);
  EXPECT_NEAR(r->r_cpa_m, 99.517, 0.3);
  EXPECT_DOUBLE_EQ(r->max_gap_s, 10.0);
  EXPECT_FALSE(r->cpa_interpolated);
  EXPECT_FALSE(r->cpa_estimate);
  EXPECT_TRUE(r->complete);
}

TEST(AisGaps, ResamplingKeepsTheReportsAtABridgedGap) {
  // Confirms the 10 s grid keeps the reports on both sides of a bridged gap
  // (off the grid), so the gap measured is the reports' one: B reports at
  // 995 s and 1195 s around a 200 s gap (every 10 s from 5 s otherwise:
  // off the grid t = 10 k), and its track holds samples at 995 and 1195 s
  // with nothing between; its gap limit is the bridging limit.
  std::ostringstream csv;
  csv << "mmsi;date_time_utc;sog;cog;true_heading;nav_status;calc_speed;lon;lat\n";
  csv << "111111111;" << Time(0) << ";9.7;90.0;90;0;;1.000000;0.000000\n";  // kLon0Deg
  for (int t = 5; t <= 1405; t += 10) {
    if (t > 995 && t < 1195) continue;
    csv << "222222222;" << Time(t) << ";9.7;90.0;90;0;;"
        << std::to_string(kLon0Deg + 5.0 * t / kEastPerDeg) << ";0.000000\n";
  }
  LoadOptions lo;
  lo.bridge_max_gap_s = 600.0;
  const LoadedLog log = LoadAis(WriteTemp("edges.csv", csv.str()), lo);
  const Track* b = nullptr;
  for (const Track& t : log.tracks)
    if (t.info().id == "222222222") b = &t;
  ASSERT_NE(b, nullptr);
  EXPECT_DOUBLE_EQ(b->max_gap_s(), 600.0);
  const auto i = b->IndexAtOrBefore(1000.0);
  ASSERT_TRUE(i.has_value());
  EXPECT_DOUBLE_EQ((*b)[*i].t_s, 995.0);  // the report, not the grid time 990 s
  EXPECT_DOUBLE_EQ((*b)[*i + 1].t_s, 1195.0);
  EXPECT_DOUBLE_EQ((*b)[*i - 1].t_s, 990.0);  // the grid before it
  EXPECT_DOUBLE_EQ((*b)[*i + 2].t_s, 1200.0);
  // Interpolated across: at 1095 s, x = 5 * 1095 = 5475 m.
  const auto mid = b->At(1095.0);
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR(mid->pos_m.x(), 5475.0, 0.2);
}

TEST(AisGaps, BadBridgeOptionIsInput216) {
  // Confirms LoadOptions::bridge_max_gap_s below max_gap_s is rejected, naming both.
  LoadOptions lo;
  lo.bridge_max_gap_s = 30.0;
  try {
    LoadAis(WriteTemp("bad_opt.csv", MeetingAis(0, 0)), lo);
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_STREQ(e.what(),
                 "[roadtest.input.216] load options: bridge_max_gap_s = 30 must be 0 or >= "
                 "max_gap_s = 60");
  }
}

// ------------------------------------------------------------ the checker

struct Approach {
  double t_s = 0.0, r_m = std::numeric_limits<double>::infinity();
};

// Brute-force closest approach of two raw tracks: every interval between
// consecutive sample times of either track where both are defined with gaps
// up to `bridge_s` interpolated, solved exactly (both move linearly there);
// only instants at which both vessels move faster than `stationary_mps`
// and both are on a stretch of track (not a lone report) count. Independent of EncounterEngine
// (frames, windows, rule entry).
Approach BruteForceCpa(const Track& a, const Track& b, double bridge_s, double stationary_mps) {
  std::vector<double> times;
  for (const State& s : a.samples()) times.push_back(s.t_s);
  for (const State& s : b.samples()) times.push_back(s.t_s);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  Approach best;
  // On the track at t: defined there and on an interval (a report isolated
  // between gaps beyond the bridge, or a vessel's only report, is no track).
  auto on_track = [&](const Track& tr, double t) {
    const double eps = 1e-6 * std::max(1.0, std::abs(t));
    return tr.At(t - eps, bridge_s).has_value() || tr.At(t + eps, bridge_s).has_value();
  };
  auto consider = [&](double t) {
    const auto sa = a.At(t, bridge_s), sb = b.At(t, bridge_s);
    if (!sa || !sb || !on_track(a, t) || !on_track(b, t)) return;
    if (sa->speed_mps <= stationary_mps || sb->speed_mps <= stationary_mps) return;
    const double r = (sb->pos_m - sa->pos_m).norm();
    if (r < best.r_m) best = {t, r};
  };
  for (std::size_t k = 0; k < times.size(); ++k) {
    consider(times[k]);
    if (k + 1 == times.size()) break;
    const double t0 = times[k], t1 = times[k + 1], mid = 0.5 * (t0 + t1);
    if (!a.At(mid, bridge_s) || !b.At(mid, bridge_s)) continue;
    const Vec2 d0 = b.At(t0, bridge_s)->pos_m - a.At(t0, bridge_s)->pos_m;
    const Vec2 d1 = b.At(t1, bridge_s)->pos_m - a.At(t1, bridge_s)->pos_m;
    const Vec2 w = d1 - d0;
    const double ww = w.squaredNorm();
    if (ww <= 0.0) continue;
    const double u = -d0.dot(w) / ww;
    if (u > 0.0 && u < 1.0) consider(t0 + u * (t1 - t0));
  }
  return best;
}

double EnvOr(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::strtod(v, nullptr) : fallback;
}

// Every AIS file to check: tests/data, the shared samples, $ROADTEST_AIS_CHECK_DIR.
std::vector<std::string> AisFilesToCheck() {
  std::vector<std::string> dirs{
      std::string(ROADTEST_SOURCE_DIR) + "/tests/data",
      std::string(ROADTEST_SOURCE_DIR) + "/../shared/data/ais/kystverket"};
  if (const char* d = std::getenv("ROADTEST_AIS_CHECK_DIR"); d != nullptr && *d != '\0')
    dirs.emplace_back(d);
  std::vector<std::string> files;
  for (const std::string& dir : dirs) {
    if (!fs::is_directory(dir)) continue;
    std::vector<std::string> here;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (!e.is_regular_file() || e.path().extension() != ".csv") continue;
      try {
        if (DetectFormat(e.path().string()) == Format::kAis) here.push_back(e.path().string());
      } catch (const common::Error&) {  // a ship register or other CSV: not a log
      }
    }
    std::sort(here.begin(), here.end());
    files.insert(files.end(), here.begin(), here.end());
  }
  return files;
}

TEST(AisGapCheck, EveryCloseApproachIsReported) {
  // The certifier's check: for every pair of moving vessels whose brute-force
  // closest approach (gaps up to 300 s bridged) is under 2 km, an encounter
  // of the pair with r_cpa within max(20 m, 5 %) of it, in both perspectives
  // (same meeting, same r_cpa). Before bridging, the shared samples failed
  // it (e.g. a 4800 m CPA reported where interpolation gives about 360 m).
  const double bridge_s = EnvOr("ROADTEST_AIS_CHECK_MAX_GAP_S", 300.0);
  const EvalConfig config = Preset("ship");
  const std::vector<std::string> files = AisFilesToCheck();
  ASSERT_FALSE(files.empty());
  int pairs_checked = 0;
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    LoadOptions raw;  // the reports as sent: no resampling
    raw.resample_period_s = 0.0;
    const LoadedLog log = LoadAis(path, raw);
    EvaluationRun run;
    run.config = config;
    LoadAndEvaluate({{path, Format::kAis}}, {}, config, &run);
    for (std::size_t i = 0; i < log.tracks.size(); ++i) {
      for (std::size_t j = i + 1; j < log.tracks.size(); ++j) {
        const Track& a = log.tracks[i];
        const Track& b = log.tracks[j];
        const Approach ap = BruteForceCpa(a, b, bridge_s, config.encounter.stationary_speed_mps);
        if (!(ap.r_m < 2000.0)) continue;
        ++pairs_checked;
        const double tol = std::max(20.0, 0.05 * ap.r_m);
        std::string seen;
        const EncounterResult* hit = nullptr;
        for (const auto& r : run.encounters) {
          if (r.vessel != a.info().id || r.contact != b.info().id) continue;
          seen += " #" + std::to_string(r.meeting) + " r_cpa " + std::to_string(r.r_cpa_m) +
                  " m at " + std::to_string(r.t_cpa_s) + " s;";
          if (std::abs(r.r_cpa_m - ap.r_m) <= tol) hit = &r;
        }
        EXPECT_NE(hit, nullptr) << a.info().id << " - " << b.info().id << ": closest approach "
                                << ap.r_m << " m at t=" << ap.t_s << " s; reported:" << seen;
        if (hit == nullptr) continue;
        const EncounterResult* mirror = nullptr;
        for (const auto& r : run.encounters)
          if (r.vessel == hit->contact && r.contact == hit->vessel && r.meeting == hit->meeting)
            mirror = &r;
        ASSERT_NE(mirror, nullptr) << hit->vessel << " - " << hit->contact << " #" << hit->meeting;
        EXPECT_DOUBLE_EQ(mirror->r_cpa_m, hit->r_cpa_m);
        EXPECT_EQ(mirror->cpa_interpolated, hit->cpa_interpolated);
      }
    }
  }
  // tests/data/ais_kystverket_gap.csv alone has one such pair (MeetingAis(1000,
  // 1200): 99.5 m inside a 200 s gap, reported as 1004.9 m before bridging).
  EXPECT_GE(pairs_checked, 1);
  std::printf("AisGapCheck: %zu files, %d pairs under 2 km checked\n", files.size(), pairs_checked);
}

}  // namespace
}  // namespace roadtest::evaluator::io
