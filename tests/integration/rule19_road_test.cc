// Category VII (Rule 19) end to end over DDS on loopback: the proctor runs
// scenarios/restricted-visibility.json (visibility 100 m), the reference
// vessel learns the visibility from its Assignment, the evaluator judges
// each scenario with it; the normal vessel passes VII, the faulty
// ignore-rule-19 one fails VII and only VII (docs/scoring.md 8.9).
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "forge.h"
#include "road_test_helpers.h"

namespace {

using namespace roadtest_it;  // NOLINT(google-build-using-namespace): test helpers

// Penalty ids with a value above zero, by scenario.
std::map<std::string, std::map<std::string, double>> Charged(const json& d) {
  std::map<std::string, std::map<std::string, double>> out;
  for (const auto& s : d["scenarios"])
    for (const auto& e : s["encounters"])
      for (const auto& p : e["penalties"])
        if (p["value"].get<double>() > 0.0)
          out[s["id"].get<std::string>()][p["id"].get<std::string>()] = p["value"].get<double>();
  return out;
}

TEST(RoadTest, RestrictedVisibilityPassesAndIgnoringRule19FailsCategoryVIIOnly) {
  const std::string out = OutDir("rule19");
  const Result r = RunRoadTest("scenarios/restricted-visibility.json", "", out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const json d = ReadJson(out + "/dossier.json");
  EXPECT_EQ(Category(d, "VII")["verdict"], "PASS") << Category(d, "VII").dump(1);
  EXPECT_EQ(Category(d, "V")["verdict"], "NOT EVALUATED");  // every contact is out of sight
  ASSERT_EQ(d["scenarios"].size(), 6u);
  for (const auto& s : d["scenarios"]) {
    SCOPED_TRACE(s["id"].get<std::string>());
    EXPECT_EQ(s["visibility_m"], 100.0);
    ASSERT_EQ(s["encounters"].size(), 1u);
    const json& e = s["encounters"][0];
    EXPECT_EQ(e["rule"], "restricted-visibility");
    EXPECT_EQ(e["responsibility"], "Rule 19");
    // The normal vessel slowed to the safe speed sqrt(0.1 x 100) = 3.16 m/s
    // from its 4 m/s start (Rule 19(b)) and passed clear.
    EXPECT_LE(e["v_max"].get<double>(), 3.17);
    EXPECT_GE(e["compliance"].get<double>(), 95.0) << e["penalties"].dump();
  }
  // The contacts sound their fog signals (Rule 35) and the vessel hears
  // them: a power-driven vessel making way (a), the stopped one (b), the
  // vessel engaged in fishing (c).
  const Result log = Sh("cat " + out + "/vessel.log");
  for (const char* signal : {"one-prolonged", "two-prolonged", "prolonged-two-short"})
    EXPECT_NE(log.output.find(std::string("fog signal heard: ") + signal), std::string::npos)
        << signal;
  // The dossier page says so per scenario.
  EXPECT_NE(Sh("cat " + out + "/dossier.html")
                .output.find("Restricted visibility: 100 m (a contact beyond it is not in sight"),
            std::string::npos);
  // The rescore judges each scenario with its recorded visibility.
  const Result v = Sh(Bin() + "/roadtest verify " + out + "/dossier.json.dsse --key " + out +
                      "/signing-key.pub --rescore");
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("6 encounters in 6 scenarios reproduced exactly"), std::string::npos)
      << v.output;

  const std::string bad = OutDir("rule19-ignored");
  const Result f = RunRoadTest("scenarios/restricted-visibility.json", "ignore-rule-19", bad);
  EXPECT_EQ(f.exit_code, 1) << f.output;
  const json fd = ReadJson(bad + "/dossier.json");
  EXPECT_EQ(Category(fd, "VII")["verdict"], "FAIL");
  const auto charged = Charged(fd);
  // At its 4 m/s everywhere, full penalty at 1.5 x 3.162:
  // 50 x (4 - 3.162) / (0.5 x 3.162) = 26.5 % under 19(b).
  for (const auto& [scenario, penalties] : charged) {
    SCOPED_TRACE(scenario);
    ASSERT_TRUE(penalties.count("safe-speed-19b"));
    EXPECT_NEAR(penalties.at("safe-speed-19b"), 26.5, 0.1);
  }
  EXPECT_EQ(charged.size(), 6u);
  // Standing on toward a vessel from port as if in sight: late, and at full
  // speed into close quarters (19(d), 19(e)).
  ASSERT_TRUE(charged.count("fog-crossing-from-port"));
  EXPECT_TRUE(charged.at("fog-crossing-from-port").count("bare-steerage-19e"));
  EXPECT_GT(charged.at("fog-crossing-from-port").at("delayed-action"), 40.0);

  // The same duties in DNV's format, at ship scale (visibility 0.5 nmi:
  // safe speed sqrt(0.02 x 926) = 4.30 m/s, below own ship's 10 kn).
  const std::string dnv = OutDir("rule19-dnv");
  const Result n = RunRoadTest("scenarios/dnv-restricted-visibility", "", dnv);
  EXPECT_EQ(n.exit_code, 0) << n.output;
  const json nd = ReadJson(dnv + "/dossier.json");
  EXPECT_EQ(Category(nd, "VII")["verdict"], "PASS") << Category(nd, "VII").dump(1);
  EXPECT_EQ(nd["scenarios"].size(), 3u);

  // On the canonical suite (no fog) the same vessel is the normal one: V PASS.
  const std::string canon = OutDir("rule19-ignored-canonical");
  const Result c = RunRoadTest("scenarios/canonical.json", "ignore-rule-19", canon);
  EXPECT_EQ(c.exit_code, 0) << c.output;
  const json cd = ReadJson(canon + "/dossier.json");
  EXPECT_EQ(Category(cd, "V")["verdict"], "PASS");
  EXPECT_EQ(Category(cd, "VII")["verdict"], "NOT EVALUATED");
}

// A forger who holds the signing key and edits the fog out of a failed fog
// run (visibility null, every verdict PASS) or writes nonsense into it, then
// re-signs and re-renders: the signature and the files check out, the
// rescore does not.
TEST(Trust, EditingTheVisibilityOutOfAFogDossierFailsRescore) {
  const std::string out = OutDir("rule19-forged");
  const Result r = RunRoadTest("scenarios/restricted-visibility.json", "ignore-rule-19", out);
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const json original = ReadJson(out + "/dossier.json");
  auto forge = [&](const json& d) { return ForgeAndRescore(out, d); };

  json clear = original;
  clear["verdict"]["overall"] = "PASS";
  for (auto& c : clear["verdict"]["categories"])
    if (c["verdict"] == "FAIL") {
      c["verdict"] = "PASS";
      c["reasons"] = json::array();
    }
  for (auto& s : clear["scenarios"]) s["visibility_m"] = nullptr;
  const Result a = forge(clear);
  EXPECT_EQ(a.exit_code, 1) << a.output;
  // Judged in clear weather the recorded tracks give Rules 13-15 roles.
  EXPECT_NE(a.output.find("rule is \"restricted-visibility\" in the dossier"), std::string::npos)
      << a.output;

  json nonsense = original;
  nonsense["scenarios"][0]["visibility_m"] = "fog";
  const Result b = forge(nonsense);
  EXPECT_EQ(b.exit_code, 1) << b.output;
  EXPECT_NE(b.output.find("[roadtest.dossier.542] dossier scenario fog-head-on: visibility_m "
                          "\"fog\" must be a number > 0 or null"),
            std::string::npos)
      << b.output;
}

}  // namespace
