// Pruning of encounters between two vessels that did not move
// (encounter.prune_stationary_pairs), on real AIS: every other result is
// unchanged, and what is pruned is exactly the still pairs. Also that the
// streamed JSON report is byte for byte the tree's dump.
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "evaluator/config.h"
#include "evaluator/io/driver.h"
#include "evaluator/report.h"

namespace roadtest::evaluator::io {
namespace {

namespace fs = std::filesystem;

const std::string kShared = std::string(ROADTEST_SOURCE_DIR) + "/../shared/data/ais/kystverket";

EvaluationRun Evaluate(const std::vector<std::string>& paths, bool prune) {
  EvaluationRun run;
  run.config = EvalConfig{};
  run.config.encounter.prune_stationary_pairs = prune;
  std::vector<std::pair<std::string, Format>> files;
  files.reserve(paths.size());
  for (const auto& p : paths) files.emplace_back(p, Format::kAis);
  LoadAndEvaluate(files, {.ships_path = kShared + "/full_shipdata.csv"}, run.config, &run);
  SortEncounters(&run.encounters);
  return run;
}

using Key = std::tuple<std::string, std::string, int>;
std::map<Key, nlohmann::json> ByKey(const EvaluationRun& run) {
  std::map<Key, nlohmann::json> m;
  for (const auto& r : run.encounters) m[{r.vessel, r.contact, r.meeting}] = EncounterToJson(r);
  return m;
}

class PruneOnRealAis : public ::testing::TestWithParam<std::vector<std::string>> {
 protected:
  void SetUp() override {
    if (!fs::exists(kShared)) GTEST_SKIP() << kShared << " not present";
  }
};

TEST_P(PruneOnRealAis, EveryOtherResultIsUnchangedAndOnlyStillPairsArePruned) {
  std::vector<std::string> paths;
  for (const auto& f : GetParam()) paths.push_back(kShared + "/" + f);
  const EvaluationRun pruned = Evaluate(paths, true), whole = Evaluate(paths, false);
  EXPECT_EQ(whole.pruned_stationary, 0u);
  const auto kept = ByKey(pruned), all = ByKey(whole);
  // Each pruned encounter had two perspectives.
  EXPECT_EQ(all.size() - kept.size(), 2 * pruned.pruned_stationary);
  for (const auto& [key, j] : kept) {
    ASSERT_TRUE(all.count(key)) << std::get<0>(key) << " vs " << std::get<1>(key);
    EXPECT_EQ(j, all.at(key)) << std::get<0>(key) << " vs " << std::get<1>(key);
  }
  for (const auto& [key, j] : all) {
    if (kept.count(key)) continue;
    // What went: no rule, and both perspectives measured a stationary vessel.
    EXPECT_EQ(j["rule"], "none") << std::get<0>(key);
    EXPECT_EQ(j["stationary"], true) << std::get<0>(key);
    EXPECT_EQ(j["compliance"], nullptr);
  }
  EXPECT_EQ(pruned.vessels.size(), whole.vessels.size());
}

// E4BG1: 9 vessels, 2 of them moored (MMSI 257921330 and 257938490: sog 0.0
// kn in every one of their 4 and 5 reports) within R_detect of each other:
// their one encounter is pruned, 11 of the file's 12 encounters stay.
TEST(PruneOnE4bg1, OneStillPairOfTwelveEncounters) {
  if (!fs::exists(kShared)) GTEST_SKIP() << kShared << " not present";
  const EvaluationRun run = Evaluate({kShared + "/2020-01-01_1324_E4BG1.csv"}, true);
  EXPECT_EQ(run.pruned_stationary, 1u);
  EXPECT_EQ(CountEncounters(run.encounters), 11u);
}

TEST_P(PruneOnRealAis, StreamedJsonIsTheTreesDump) {
  std::vector<std::string> paths;
  for (const auto& f : GetParam()) paths.push_back(kShared + "/" + f);
  const EvaluationRun run = Evaluate(paths, true);
  std::ostringstream streamed;
  WriteJson(run, streamed);
  EXPECT_EQ(streamed.str(), ToJson(run).dump(2) + "\n");
  EXPECT_EQ(nlohmann::json::parse(streamed.str())["summary"]["pruned_stationary"],
            run.pruned_stationary);
}

INSTANTIATE_TEST_SUITE_P(
    Samples, PruneOnRealAis,
    ::testing::Values(std::vector<std::string>{"2020-01-01_1324_E4BG1.csv"},
                      std::vector<std::string>{"2020-01-01_0419_5OBHP_head-on.csv"},
                      std::vector<std::string>{"2020-01-01_0419_5OBHP_head-on.csv",
                                               "2020-01-01_1324_E4BG1.csv"},
                      std::vector<std::string>{"2021-08-01_0821_AQ5VM_two-ships-60s.csv"}));

}  // namespace
}  // namespace roadtest::evaluator::io
