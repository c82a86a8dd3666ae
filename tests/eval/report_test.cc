// The report writers (evaluator/report.h): angles printed in their documented
// ranges after rounding, and the encounter count of the text report's header
// when a --vessel filter kept only one perspective of an encounter.
#include "evaluator/report.h"

#include <algorithm>
#include <ios>
#include <map>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace roadtest::evaluator {
namespace {

EncounterResult Perspective(const std::string& vessel, const std::string& contact, int meeting) {
  EncounterResult r;
  r.vessel = vessel;
  r.contact = contact;
  r.meeting = meeting;
  return r;
}

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(ReportAngles, RoundedAnglesStayInTheirRanges) {
  EvaluationRun run;
  run.vessels.push_back({VesselInfo{.id = "a"}, {}, 10});
  EncounterResult r = Perspective("a", "b", 1);
  // beta 359.99996 rounds to 360.0 (1 decimal) and 360.000 (3 decimals):
  // printed as 0.0 / 0.000, the same bearing inside [0, 360). alpha 179.9996
  // rounds to 180.0 / 180.000: printed as -180.0 / -180.000, inside [-180, 180).
  r.pose_cpa = {.alpha_deg = 179.9996, .beta_deg = 359.99996};
  r.pose0 = {.alpha_deg = -12.34, .beta_deg = 359.9994};  // 359.999 at 3 decimals: unchanged
  run.encounters.push_back(r);

  std::ostringstream text;
  WriteText(run, 0, text);
  EXPECT_TRUE(Contains(text.str(), "pose alpha -180.0 beta 0.0 ")) << text.str();

  std::ostringstream csv;
  WriteCsv(run, csv);
  // alpha_0, beta_0, t_cpa, r_cpa, alpha_cpa, beta_cpa
  EXPECT_TRUE(Contains(csv.str(), ",-12.340,359.999,0.000,0.00,-180.000,0.000,")) << csv.str();
}

TEST(ReportOrder, SortEncountersIsAStableSortByVesselTimeAndContact) {
  // Confirms the order by (vessel, t_detect, contact), ties kept in their input order (the
  // meeting numbers tell them apart). The permutation applied in place has two cycles of
  // length 2 (positions 0-4, 1-2), one of length 3 (3-6-5) and a fixed point (7).
  auto result = [](const char* vessel, double t, const char* contact, int meeting) {
    EncounterResult r;
    r.vessel = vessel;
    r.t_detect_s = t;
    r.contact = contact;
    r.meeting = meeting;
    return r;
  };
  std::vector<EncounterResult> rs = {
      result("b", 5, "x", 1), result("a", 9, "y", 2),
      result("a", 1, "z", 3), result("b", 5, "x", 4),  // ties with the first
      result("a", 1, "y", 5), result("c", 0, "a", 6),
      result("a", 9, "y", 7), result("d", 0, "a", 8)};
  SortEncounters(&rs);
  // By hand: a@1 y(5), a@1 z(3), a@9 y(2), a@9 y(7), b@5 x(1), b@5 x(4), c@0 a(6), d@0 a(8).
  std::vector<int> meetings;
  for (const auto& r : rs) meetings.push_back(r.meeting);
  EXPECT_EQ(meetings, (std::vector<int>{5, 3, 2, 7, 1, 4, 6, 8}));
  EXPECT_EQ(rs[0].contact, "y");
  EXPECT_EQ(rs[6].vessel, "c");
}

TEST(ReportCounts, HeaderCountsEncountersNotHalfThePerspectives) {
  // a-b meets twice (both perspectives each time), a-c once but only a's
  // perspective is kept (a --vessel a filter): 3 encounters, 5 perspectives.
  // Half the perspectives would say 2.
  EvaluationRun run;
  run.vessels.push_back({VesselInfo{.id = "a"}, {}, 10});
  for (const auto& r :
       {Perspective("a", "b", 1), Perspective("b", "a", 1), Perspective("a", "b", 2),
        Perspective("b", "a", 2), Perspective("a", "c", 1)})
    run.encounters.push_back(r);
  EXPECT_EQ(CountEncounters(run.encounters), 3u);
  std::ostringstream text;
  WriteText(run, 0, text);
  EXPECT_TRUE(Contains(text.str(), "1 vessel, 3 encounters (5 perspectives, 0 with a rule)"))
      << text.str();
}

TEST(ReportCounts, MeansOverNoEncounterAreADashAndNullNotZero) {
  EvaluationRun run;
  run.vessels.push_back({VesselInfo{.id = "a"}, {}, 10});
  std::ostringstream text;
  WriteText(run, 0, text);
  EXPECT_TRUE(Contains(text.str(), "1 vessel, 0 encounters (0 perspectives, 0 with a rule)"))
      << text.str();
  EXPECT_TRUE(Contains(text.str(),
                       "summary a: 0 encounters, 0 with a rule, mean safety -, mean compliance -"))
      << text.str();
  EXPECT_TRUE(Contains(text.str(),
                       "overall: 0 perspectives, 0 with a rule, mean safety -, mean "
                       "compliance -, min compliance -, closest CPA -\n"))
      << text.str();
  const nlohmann::json j = ToJson(run);
  EXPECT_TRUE(j["summary"]["mean_safety"].is_null());
  EXPECT_TRUE(j["vessels"][0]["summary"]["mean_safety"].is_null());
}

TEST(ReportTimes, AbsoluteTimeIsPrintedBesideRelativeSeconds) {
  // time 0 = 23:59:50; detection at 5.4 s rounds to 23:59:55; the CPA at
  // 20.0 s is 00:00:10 of the next day.
  EvaluationRun run;
  run.utc_start = "2020-12-31T23:59:50Z";
  run.vessels.push_back({VesselInfo{.id = "a"}, {}, 10});
  EncounterResult r = Perspective("a", "b", 1);
  r.t_detect_s = 5.4;
  r.t_cpa_s = 20.0;
  run.encounters.push_back(r);
  std::ostringstream text;
  WriteText(run, 0, text);
  EXPECT_TRUE(Contains(text.str(), "detect 5.4 s (2020-12-31T23:59:55Z) at "));
  EXPECT_TRUE(Contains(text.str(), "CPA 20.0 s (2021-01-01T00:00:10Z) ")) << text.str();
  // Without absolute time, relative seconds only.
  run.utc_start.reset();
  std::ostringstream plain;
  WriteText(run, 0, plain);
  EXPECT_TRUE(Contains(plain.str(), "detect 5.4 s at ")) << plain.str();
}

TEST(ReportGaps, EveryWriterCarriesTheGapFields) {
  // Confirms max_gap_s, cpa_interpolated and cpa_estimate reach the text,
  // CSV and JSON reports (docs/formats.md): one perspective interpolated
  // across a 200 s gap, one estimated across an 800 s gap, one plain.
  EvaluationRun run;
  run.vessels.push_back({VesselInfo{.id = "a"}, {}, 10});
  EncounterResult bridged = Perspective("a", "b", 1);
  bridged.max_gap_s = 200.0;
  bridged.cpa_interpolated = true;
  EncounterResult estimated = Perspective("a", "c", 1);
  estimated.max_gap_s = 800.0;
  estimated.cpa_interpolated = estimated.cpa_estimate = true;
  EncounterResult plain = Perspective("a", "d", 1);
  plain.max_gap_s = 10.0;
  run.encounters = {bridged, estimated, plain};

  std::ostringstream text;
  WriteText(run, 0, text);
  EXPECT_TRUE(Contains(text.str(), " 0 m (interpolated, max gap 200 s)  pose")) << text.str();
  EXPECT_TRUE(Contains(text.str(), " 0 m (estimate, max gap 800 s)  pose")) << text.str();
  EXPECT_TRUE(Contains(text.str(), "vs d  none  detect 0.0 s at 0 m  CPA 0.0 s 0 m  pose"))
      << text.str();

  std::ostringstream csv;
  WriteCsv(run, csv);
  EXPECT_TRUE(Contains(csv.str(),
                       ",complete,penalties,max_gap,cpa_interpolated,cpa_estimate,kind,contact_"
                       "kind,responsibility,conduct,conduct_penalties\n"))
      << csv.str();
  EXPECT_TRUE(Contains(csv.str(), ",200.000,true,false,power-driven,power-driven,")) << csv.str();
  EXPECT_TRUE(Contains(csv.str(), ",800.000,true,true,power-driven,power-driven,")) << csv.str();
  EXPECT_TRUE(Contains(csv.str(), ",10.000,false,false,power-driven,power-driven,")) << csv.str();

  const auto json = EncounterToJson(estimated);
  EXPECT_EQ(json.at("max_gap_s"), 800.0);
  EXPECT_EQ(json.at("cpa_interpolated"), true);
  EXPECT_EQ(json.at("cpa_estimate"), true);
  EXPECT_EQ(EncounterToJson(plain).at("cpa_interpolated"), false);
}

// A run of n perspectives whose fields all differ (so that a block written
// twice, dropped or out of order changes the text).
EvaluationRun RunOf(std::size_t n) {
  EvaluationRun run;
  run.vessels.push_back({VesselInfo{.id = "a"}, {"a note"}, 10});
  for (std::size_t i = 0; i < n; ++i) {
    EncounterResult r = Perspective("a", "c" + std::to_string(i), static_cast<int>(i % 3) + 1);
    r.t_detect_s = 10.0 * static_cast<double>(i);
    r.r_cpa_m = 100.0 + 0.25 * static_cast<double>(i);
    if (i % 2 == 0) r.compliance_pct = 50.0 + static_cast<double>(i % 50);
    r.penalties.push_back({.id = "late", .value = 0.5, .why = "p" + std::to_string(i)});
    run.encounters.push_back(r);
  }
  return run;
}

TEST(ReportJson, TwoThreadsWriteTheBytesOfOne) {
  // Confirms WriteJson with threads = 2 (the encounters rendered alternately
  // here and on a helper, in blocks of 256) writes the bytes of threads = 1
  // and of ToJson's dump: below 2 blocks (no helper), exactly 2 and 3
  // blocks, one element past a block, and a short last block written here
  // (1100 = 4 x 256 + 76: 5 blocks, the last even) and by the helper
  // (1300 = 5 x 256 + 20: 6 blocks, the last odd).
  // The helper renders the odd blocks, which proves the two-thread path
  // ran: 512 and 513 and 768 -> block 1 (256); 1100 -> blocks 1 and 3
  // (2 x 256 = 512); 1300 -> blocks 1, 3 and 5 (2 x 256 + 20 = 532).
  const std::map<std::size_t, std::size_t> on_helper = {
      {0, 0}, {1, 0}, {511, 0}, {512, 256}, {513, 256}, {768, 256}, {1100, 512}, {1300, 532}};
  for (const auto& [n, helper] : on_helper) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const EvaluationRun run = RunOf(n);
    std::ostringstream one, two;
    EXPECT_EQ(WriteJson(run, one, 1), 0u);
    EXPECT_EQ(WriteJson(run, two, 2), helper);
    ASSERT_EQ(two.str(), one.str());
    EXPECT_EQ(one.str(), ToJson(run).dump(2) + "\n");
    EXPECT_EQ(nlohmann::json::parse(two.str())["encounters"].size(), n);
  }
}

// A stream buffer that accepts `limit` bytes and then fails.
class FailingAfter : public std::streambuf {
 public:
  explicit FailingAfter(std::size_t limit) : left_(limit) {}

 protected:
  int_type overflow(int_type c) override {
    if (left_ == 0) return traits_type::eof();
    --left_;
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* /*s*/, std::streamsize n) override {
    const auto k = std::min(left_, static_cast<std::size_t>(n));
    left_ -= k;
    return static_cast<std::streamsize>(k);
  }

 private:
  std::size_t left_;
};

TEST(ReportJson, AStreamThatFailsMidwayThrowsWithTwoThreads) {
  // Confirms a write error in the middle of the encounters throws std::ios_base::failure with
  // either thread count, whether the stream throws at once (exceptions enabled: the helper is
  // stopped and joined, not left waiting) or only records the error (Finish reports it).
  const EvaluationRun run = RunOf(3000);
  // Half way through the document: the helper has rendered blocks ahead and
  // may be waiting for room when this side fails.
  std::ostringstream whole;
  WriteJson(run, whole);
  const std::size_t limit = whole.str().size() / 2;
  ASSERT_GT(limit, 256u * 1024u);  // beyond the first blocks
  for (bool throwing : {true, false})
    for (int threads : {1, 2}) {
      SCOPED_TRACE("threads = " + std::to_string(threads) + (throwing ? ", throwing" : ""));
      FailingAfter buf(limit);
      std::ostream out(&buf);
      if (throwing) out.exceptions(std::ios::badbit | std::ios::failbit);
      EXPECT_THROW(WriteJson(run, out, threads), std::ios_base::failure);
    }
}

}  // namespace
}  // namespace roadtest::evaluator
