// Several road tests on one DDS domain at once stay apart (issue 14,
// section 6): four `roadtest run`s of the same two-scenario suite, each with
// its own reference vessel (vessel ids shared-0..3), all on one domain at
// the same time, in secure mode. Sessions are kept apart by their partitions
// and their per-session credentials (docs/dds.md, docs/trust.md). Confirms
// for each run that the dossier is complete and the solo verdict: both
// scenarios COMPLETED, each with exactly one encounter in its intended role
// against c1, PASS (under tests/data/integration/two-roles-profile.json: the
// development profile with coverage of those two roles only); that the dossier names its own
// vessel; and that its recorded tracks hold only its own vessel and c1, never another session's.
#include <unistd.h>

#include <set>
#include <string>
#include <thread>
#include <vector>

#include "road_test_helpers.h"

namespace {

using namespace roadtest_it;

constexpr int kRuns = 4;

// The vessel ids in a recorded track CSV (first column after the header).
std::set<std::string> TrackIds(const std::string& path) {
  std::ifstream f(path);
  std::set<std::string> ids;
  std::string line;
  std::getline(f, line);  // header
  const std::size_t id_col = [&] {
    std::size_t col = 0;
    std::istringstream h(line);
    for (std::string name; std::getline(h, name, ','); ++col)
      if (name == "id") return col;
    return std::string::npos;
  }();
  EXPECT_NE(id_col, std::string::npos) << path << ": no id column in '" << line << "'";
  while (std::getline(f, line)) {
    std::istringstream row(line);
    std::string cell;
    for (std::size_t c = 0; c <= id_col && std::getline(row, cell, ','); ++c) {
    }
    ids.insert(cell);
  }
  return ids;
}

TEST(SharedDomain, FourConcurrentRoadTestsOnOneDomainStayApart) {
  const std::string domain = std::to_string(1 + ::getpid() % 100);
  std::vector<std::string> outs;
  std::vector<Result> results(kRuns);
  outs.reserve(kRuns);
  for (int i = 0; i < kRuns; ++i) outs.push_back(OutDir("shared-" + std::to_string(i)));
  std::vector<std::thread> runs;
  runs.reserve(kRuns);
  for (int i = 0; i < kRuns; ++i) {
    runs.emplace_back([&, i] {
      const std::string vessel =
          Bin() + "/roadtest-reference-vessel --vessel-id shared-" + std::to_string(i);
      results[i] =
          Sh(Bin() + "/roadtest run --suite " + Src("tests/data/integration/two-scenarios.json") +
             " --vessel '" + vessel + "' --out " + outs[i] + " --session shared-" +
             std::to_string(i) + "-" + std::to_string(::getpid()) + " --domain " + domain +
             " --profile " + Src("tests/data/integration/two-roles-profile.json") +
             " --join-timeout-s 30 --tick-timeout-s 5");
    });
  }
  for (auto& t : runs) t.join();
  for (int i = 0; i < kRuns; ++i) {
    const std::string me = "shared-" + std::to_string(i);
    SCOPED_TRACE(me);
    EXPECT_EQ(results[i].exit_code, 0) << results[i].output;
    const json d = ReadJson(outs[i] + "/dossier.json");
    EXPECT_EQ(Category(d, "V")["verdict"], "PASS");
    EXPECT_EQ(d["vessel"]["vessel_id"], me);
    ASSERT_EQ(d["scenarios"].size(), 2u);
    for (const auto& s : d["scenarios"]) {
      const std::string id = s["id"];
      SCOPED_TRACE(id);
      EXPECT_EQ(s["status"], "COMPLETED");
      ASSERT_EQ(s["encounters"].size(), 1u);
      EXPECT_EQ(s["encounters"][0]["rule"], s["intended_role"]);
      EXPECT_EQ(s["encounters"][0]["contact"], "c1");
      // What the evaluator observed and the proctor simulated: this session only.
      for (const std::string& track :
           {outs[i] + "/observed/" + id + ".csv", outs[i] + "/proctor/tracks/" + id + ".csv"}) {
        ASSERT_TRUE(fs::exists(track)) << track;
        EXPECT_EQ(TrackIds(track), (std::set<std::string>{me, "c1"})) << track;
      }
    }
  }
}

}  // namespace
