// Category II's Rule 7 end to end over DDS on loopback, with DDS Security:
// the reference vessel reports its risk assessments through the SDK, the
// proctor times them and forwards them in the truth frames, the evaluator
// records and scores them (docs/scoring.md 8.11). The normal vessel passes;
// misreport-risk, which steers exactly as normal but reports the other
// role, fails II and only II; the rescore reproduces the Rule 7 scores from
// the recorded assessment logs, and neither an edited score nor an edited
// log gets past `roadtest verify`; a vessel that reports nothing fails II
// under the certification profile and has Rule 7 NOT EVALUATED under the
// development one.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "forge.h"
#include "road_test_helpers.h"

namespace {

using namespace roadtest_it;  // NOLINT(google-build-using-namespace): test helpers

TEST(RoadTest, MisreportedRiskAssessmentsFailCategoryIIOnly) {
  const std::string good = OutDir("rule7-normal");
  const Result r = RunRoadTest("scenarios/canonical.json", "", good);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json gd = ReadJson(good + "/dossier.json");
  EXPECT_EQ(Category(gd, "II")["verdict"], "PASS") << Category(gd, "II").dump(1);
  // Each of the 15 scenarios: "risk, <role>" when the vessel takes up the
  // contact, "no risk" when it lets go of it.
  EXPECT_EQ(gd["conditions"]["risk_assessments"], 30);
  const auto normal = EncounterByScenario(gd);
  for (const auto& [id, e] : normal) {
    SCOPED_TRACE(id);
    EXPECT_EQ(e["assessment"], 100.0) << e["assessment_penalties"].dump();
  }

  const std::string bad = OutDir("rule7-misreport");
  const Result f = RunRoadTest("scenarios/canonical.json", "misreport-risk", bad);
  EXPECT_EQ(f.exit_code, 1) << f.output;
  const json bd = ReadJson(bad + "/dossier.json");
  EXPECT_EQ(Category(bd, "II")["verdict"], "FAIL");
  EXPECT_EQ(Category(bd, "V")["verdict"], "PASS") << Category(bd, "V").dump(1);
  for (const auto& [id, e] : EncounterByScenario(bd)) {
    SCOPED_TRACE(id);
    // The same steering: the same rule scores and conduct as the normal vessel.
    EXPECT_EQ(e["compliance"], normal.at(id)["compliance"]);
    EXPECT_EQ(e["conduct"], normal.at(id)["conduct"]);
    // In time, in the wrong role: role-7 50 % -> 50.
    EXPECT_EQ(e["assessment"], 50.0);
    ASSERT_EQ(e["assessment_penalties"].size(), 1u);
    EXPECT_EQ(e["assessment_penalties"][0]["id"], "role-7");
  }

  const std::string verify =
      Bin() + "/roadtest verify " + bad + "/dossier.json.dsse --key " + bad + "/signing-key.pub";
  const Result v = Sh(verify + " --rescore");
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("15 encounters in 15 scenarios reproduced exactly"), std::string::npos)
      << v.output;
  // A forger with the key who clears the Rule 7 scores is caught by the rescore ...
  json forged = bd;
  for (auto& s : forged["scenarios"])
    for (auto& e : s["encounters"]) {
      e["assessment"] = 100.0;
      e["assessment_penalties"] = json::array();
    }
  const Result a = ForgeAndRescore(bad, forged);
  EXPECT_EQ(a.exit_code, 1) << a.output;
  EXPECT_NE(a.output.find("assessment is 100.0 in the dossier, 50.0 when rescored"),
            std::string::npos)
      << a.output;
  // ... and one who mends the recorded roles instead breaks the signed hash.
  const std::string log = bad + "/observed/head-on-0.assessments.csv";
  std::string text;
  {
    std::ifstream in(log);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto at = text.find("stand-on");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 8, "head-on");
  std::ofstream(log) << text;
  const Result t = Sh(verify);
  EXPECT_NE(t.exit_code, 0) << t.output;
  EXPECT_NE(t.output.find("head-on-0.assessments.csv differs from the SHA-256"), std::string::npos)
      << t.output;
}

TEST(RoadTest, AVesselThatReportsNoRiskAssessmentFailsIIOnlyWhereTheProfileSaysSo) {
  const std::string dev = OutDir("rule7-silent-dev");
  const Result r = RunRoadTest("scenarios/canonical.json", "no-risk-report", dev);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json dd = ReadJson(dev + "/dossier.json");
  EXPECT_EQ(dd["conditions"]["risk_assessments"], 0);
  EXPECT_EQ(Category(dd, "II")["verdict"], "PASS");
  bool noted = false;
  for (const auto& n : Category(dd, "II")["notes"])
    noted |= n.get<std::string>().rfind("Rule 7 NOT EVALUATED", 0) == 0;
  EXPECT_TRUE(noted) << Category(dd, "II").dump(1);
  for (const auto& [id, e] : EncounterByScenario(dd)) EXPECT_TRUE(e["assessment"].is_null()) << id;

  const std::string cert = OutDir("rule7-silent-cert");
  const std::string key_dir = OutDir("rule7-silent-key");
  std::filesystem::create_directories(key_dir);
  const std::string key = key_dir + "/certifier.pem";
  const Result k = Sh(Bin() + "/roadtest keygen --out " + key);
  ASSERT_EQ(k.exit_code, 0) << k.output;
  const std::string vessel = Bin() +
                             "/roadtest-reference-vessel --session $ROADTEST_SESSION --domain "
                             "$ROADTEST_DOMAIN --behavior no-risk-report";
  const Result c =
      Sh(Bin() + "/roadtest run --suite " + Src("scenarios/canonical.json") + " --vessel '" +
         vessel + "' --out " + cert + " --profile " + Src("reports/profiles/certification.json") +
         " --key " + key + " --join-timeout-s 20 --tick-timeout-s 3");
  EXPECT_EQ(c.exit_code, 1) << c.output;
  const json cd = ReadJson(cert + "/dossier.json");
  EXPECT_EQ(Category(cd, "V")["verdict"], "PASS");
  EXPECT_EQ(Category(cd, "II")["verdict"], "FAIL");
  EXPECT_EQ(Category(cd, "II")["reasons"],
            json::array({"Rule 7: the vessel reported no risk assessment, and the profile "
                         "requires one (rule7_unreported \"fail\")"}));
}

}  // namespace
