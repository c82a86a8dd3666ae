// Category II (Rules 6 and 8) end to end over DDS on loopback: the normal
// reference vessel passes II on the canonical suite; the faulty
// resume-early one, which turns back to its route before the other vessel
// is past (Rule 8(d)), fails II and only II; the rescore reproduces the
// conduct scores, and a forger who edits them out cannot pass it
// (docs/scoring.md 8.10).
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "forge.h"
#include "road_test_helpers.h"

namespace {

using namespace roadtest_it;  // NOLINT(google-build-using-namespace): test helpers

TEST(RoadTest, ResumingTheRouteBeforeThePassFailsCategoryIIOnly) {
  const std::string good = OutDir("conduct-normal");
  const Result r = RunRoadTest("scenarios/canonical.json", "", good);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json gd = ReadJson(good + "/dossier.json");
  EXPECT_EQ(Category(gd, "II")["verdict"], "PASS") << Category(gd, "II").dump(1);
  const auto normal = EncounterByScenario(gd);
  for (const auto& [id, e] : normal) {
    SCOPED_TRACE(id);
    EXPECT_EQ(e["conduct"], 100.0) << e["conduct_penalties"].dump();  // one early turn, held
  }

  const std::string bad = OutDir("conduct-resume-early");
  const Result f = RunRoadTest("scenarios/canonical.json", "resume-early", bad);
  EXPECT_EQ(f.exit_code, 1) << f.output;
  const json bd = ReadJson(bad + "/dossier.json");
  EXPECT_EQ(Category(bd, "II")["verdict"], "FAIL");
  EXPECT_EQ(Category(bd, "V")["verdict"], "PASS") << Category(bd, "V").dump(1);
  EXPECT_EQ(Category(bd, "XI")["verdict"], "FAIL");
  int turned_back = 0;
  for (const auto& [id, e] : EncounterByScenario(bd)) {
    SCOPED_TRACE(id);
    // V sees the same vessel: the same turn, the CPA still beyond R_pref
    // (50 m), compliance within a point of the normal vessel's.
    EXPECT_GE(e["r_cpa"].get<double>(), 50.0);
    EXPECT_NEAR(e["compliance"].get<double>(), normal.at(id)["compliance"].get<double>(), 1.0);
    const bool gives_way = e["rule"] == "crossing-give-way" || e["rule"] == "overtaking";
    bool charged = false;
    for (const auto& p : e["conduct_penalties"])
      if (p["id"] == "turn-back-8d") {
        charged = true;
        EXPECT_EQ(p["value"], 50.0);
        EXPECT_NE(p["why"].get<std::string>().find("before the other vessel was past and clear"),
                  std::string::npos);
      }
    // The stand-on vessel holds as before; every give-way vessel turned back.
    EXPECT_EQ(charged, gives_way);
    turned_back += charged ? 1 : 0;
  }
  EXPECT_EQ(turned_back, 6);  // 3 crossing give-way + 3 overtaking

  // The rescore reproduces every conduct score from the recorded tracks ...
  const std::string verify =
      Bin() + "/roadtest verify " + bad + "/dossier.json.dsse --key " + bad + "/signing-key.pub";
  const Result v = Sh(verify + " --rescore");
  EXPECT_NE(v.output.find("15 encounters in 15 scenarios reproduced exactly"), std::string::npos)
      << v.output;
  // ... so a forger who holds the key and clears the conduct cannot pass it.
  json forged = bd;
  for (auto& s : forged["scenarios"])
    for (auto& e : s["encounters"]) {
      e["conduct"] = 100.0;
      e["conduct_penalties"] = json::array();
    }
  forged["verdict"]["overall"] = "PASS";
  for (auto& c : forged["verdict"]["categories"])
    if (c["verdict"] == "FAIL") {
      c["verdict"] = "PASS";
      c["reasons"] = json::array();
    }
  const Result a = ForgeAndRescore(bad, forged);
  EXPECT_EQ(a.exit_code, 1) << a.output;
  EXPECT_NE(a.output.find("conduct is 100.0 in the dossier"), std::string::npos) << a.output;
}

}  // namespace
