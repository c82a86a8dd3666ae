// A road test over shared memory records what one over UDP records (issue 16,
// item 4): the canonical suite, lock-step, with the reference vessel and DDS
// Security on, run once with `--network loopback` (UDP on 127.0.0.1, the
// default) and once with `--network shm` (Fast DDS's shared-memory
// transport, docs/dds.md "Transport: shared memory"). Confirms that both
// dossiers are complete and that every scenario has the same status and the
// same encounters, field for field (scores, CPA, turns, penalties): lock-step
// and seeded noise make the road test deterministic, so the transport must
// not show in the results. Also confirms that the shm run used that network
// and that the two verdicts agree.
#include <string>

#include "road_test_helpers.h"

namespace {

using namespace roadtest_it;

TEST(SharedMemoryRoadTest, CanonicalSuiteScoresAsOverUdp) {
  const std::string udp_out = OutDir("shm-eq-udp");
  const std::string shm_out = OutDir("shm-eq-shm");
  const std::string flags = "--join-timeout-s 20 --tick-timeout-s 3 --network ";
  const Result udp = RunRoadTest("scenarios/canonical.json", "", udp_out, flags + "loopback");
  const Result shm = RunRoadTest("scenarios/canonical.json", "", shm_out, flags + "shm");
  // Exit 0 (pass) or 1 (a certification verdict other than pass): both are
  // complete road tests; anything else is a failure of the run itself.
  ASSERT_TRUE(udp.exit_code == 0 || udp.exit_code == 1) << udp.output;
  ASSERT_TRUE(shm.exit_code == 0 || shm.exit_code == 1) << shm.output;
  EXPECT_EQ(udp.exit_code, shm.exit_code);
  EXPECT_NE(shm.output.find("network shm"), std::string::npos) << shm.output;

  const json a = ReadJson(udp_out + "/dossier.json");
  const json b = ReadJson(shm_out + "/dossier.json");
  ASSERT_TRUE(a.contains("scenarios") && b.contains("scenarios"));
  // canonical.json expands to 15 scenarios (docs/performance.md).
  ASSERT_EQ(a["scenarios"].size(), 15u);
  ASSERT_EQ(b["scenarios"].size(), a["scenarios"].size());
  std::size_t encounters = 0;
  for (std::size_t i = 0; i < a["scenarios"].size(); ++i) {
    const json& sa = a["scenarios"][i];
    const json& sb = b["scenarios"][i];
    SCOPED_TRACE(sa.value("id", "?"));
    EXPECT_EQ(sb["id"], sa["id"]);
    EXPECT_EQ(sb["status"], sa["status"]);
    EXPECT_EQ(sb["encounters"], sa["encounters"]);
    encounters += sa["encounters"].size();
  }
  // Every canonical scenario has at least one contact the vessel meets, so
  // an empty comparison cannot pass for an equal one.
  EXPECT_GE(encounters, 15u);
  EXPECT_EQ(b["verdict"], a["verdict"]);
}

}  // namespace
