// The road test end to end: `roadtest run` starts the evaluator and the
// proctor as processes of their own and the reference vessel as the vessel
// under test, over DDS on loopback. These golden runs confirm the verdicts a
// certifier would see: the reference vessel passes category V, each faulty
// behaviour fails or is inconclusive for the right reason, two lock-step runs
// give identical scores, and the signed dossier survives verify --rescore
// while a tampered log does not.
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "road_test_helpers.h"

namespace {

using namespace roadtest_it;  // NOLINT(google-build-using-namespace): test helpers

// Every encounter of the vessel under test, as (scenario, rule, compliance).
std::vector<std::tuple<std::string, std::string, double>> Scores(const json& d) {
  std::vector<std::tuple<std::string, std::string, double>> out;
  for (const auto& s : d["scenarios"])
    for (const auto& e : s["encounters"])
      out.emplace_back(s["id"], e["rule"],
                       e["compliance"].is_null() ? -1.0 : e["compliance"].get<double>());
  return out;
}

TEST(RoadTest, ARefusedSuiteWritesNoOutputFolder) {
  // Checked before anything is written: the output folder was created with
  // a run.log and the signing key for a suite that never ran.
  const std::string out = OutDir("refused");
  const std::string suite = roadtest_test::Scratch(out + "-suite.json");
  {
    std::ofstream f(suite);
    f << R"({"schema": "roadtest.suite/1", "name": "r", "evaluation": {"preset": "usv"},
  "scenarios": [{"id": "s", "detection_range_m": 0, "vessel": {"start": {"speed_mps": 2}},
    "contacts": [{"id": "c", "placement": {"cpa_m": 0, "tcpa_s": 100,
                                           "relative_course_deg": 180}}]}]})";
  }
  const Result r =
      Sh(Bin() + "/roadtest run --suite " + suite + " --vessel true --out " + out + " --insecure");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("[roadtest.scenario.604] " + suite +
                          ": scenario 's': detection_range_m = 0 must be > 0"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RoadTest, ReferenceVesselPassesCategoryVAndTheDossierVerifies) {
  const std::string out = OutDir("reference");
  const Result r = RunRoadTest("scenarios/canonical.json", "", out);
  const json d = ReadJson(out + "/dossier.json");
  ASSERT_EQ(r.exit_code, 0) << r.output << Category(d, "V").dump(1);
  EXPECT_EQ(Category(d, "V")["verdict"], "PASS");
  EXPECT_EQ(Category(d, "XI")["verdict"], "PASS");
  EXPECT_EQ(Category(d, "I")["verdict"], "NOT EVALUATED");
  EXPECT_EQ(d["vessel"]["vendor"], "roadtest");
  EXPECT_EQ(d["truth_mode"], "proctor-simulated");
  ASSERT_EQ(d["scenarios"].size(), 15u);
  for (const auto& s : d["scenarios"]) {
    SCOPED_TRACE(s["id"].get<std::string>());
    EXPECT_EQ(s["status"], "COMPLETED");
    EXPECT_TRUE(s["role_check"]["ok"].get<bool>());  // the geometry produced the intended role
    ASSERT_EQ(s["encounters"].size(), 1u);
    const json& e = s["encounters"][0];
    EXPECT_EQ(e["rule"], s["intended_role"]);
    // Give-way and head-on: one readily apparent turn to starboard (>= 30 deg).
    if (e["rule"] == "head-on" || e["rule"] == "crossing-give-way") {
      EXPECT_GE(e["course_change_deg"].get<double>(), 30.0);
    }
    // Stand-on: held course (within the 2 deg minimum detectable turn).
    if (e["rule"] == "crossing-stand-on" || e["rule"] == "overtaken") {
      EXPECT_LT(std::abs(e["course_change_deg"].get<double>()), 2.0);
    }
  }
  // The proctor's own record agrees: every contact met the vessel as intended.
  const json outcome = ReadJson(out + "/proctor/outcome.json");
  for (const auto& s : outcome["scenarios"])
    for (const auto& c : s["role_checks"]) EXPECT_TRUE(c["ok"].get<bool>()) << s["id"];
  // Signed, and every score reproduces from the recorded logs.
  const Result v = Sh(Bin() + "/roadtest verify " + out + "/dossier.json.dsse --key " + out +
                      "/signing-key.pub --rescore");
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("reproduced exactly"), std::string::npos) << v.output;
  // Offline files for people and CI systems.
  for (const char* f : {"dossier.html", "encounters.csv", "junit.xml"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;

  // A tampered track log no longer verifies (the manifest the signature binds
  // has its hash).
  {
    std::fstream f(out + "/observed/head-on-0.csv",
                   std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(200);
    const char was = static_cast<char>(f.get());
    f.seekp(200);
    f.put(was == '9' ? '8' : '9');  // always a change
  }
  const Result t = Sh(Bin() + "/roadtest verify " + out + "/dossier.json.dsse --key " + out +
                      "/signing-key.pub --rescore");
  EXPECT_EQ(t.exit_code, 1) << t.output;
  EXPECT_NE(t.output.find(out + "/observed/head-on-0.csv differs from the SHA-256 the signed "
                                "dossier binds"),
            std::string::npos)
      << t.output;
}

// The Assignment carries the scale the scenario is judged at (issue 14): a
// reference vessel started for ships (--preset ship: R_detect 5556 m, ...)
// acts at the usv suite's scale it is told, and passes as the usv one does.
TEST(RoadTest, TheVesselIsToldTheEvaluationScale) {
  const std::string out = OutDir("scale");
  const Result r =
      Sh(Bin() + "/roadtest run --suite " + Src("scenarios/canonical.json") + " --vessel '" +
         Bin() + "/roadtest-reference-vessel --preset ship' --out " + out + " --profile " +
         Src("reports/profiles/development.json") + " --join-timeout-s 20 --tick-timeout-s 3");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream log(out + "/vessel.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("preset usv (R_detect 300 m, R_pref 50 m, R_min 25 m)"), std::string::npos)
      << text.substr(0, 2000);
}

TEST(RoadTest, TwoLockStepRunsGiveIdenticalScores) {
  const std::string a = OutDir("det-a"), b = OutDir("det-b");
  ASSERT_EQ(RunRoadTest("scenarios/multi-contact.json", "", a).exit_code != 2, true);
  ASSERT_EQ(RunRoadTest("scenarios/multi-contact.json", "", b).exit_code != 2, true);
  const json da = ReadJson(a + "/dossier.json"), db = ReadJson(b + "/dossier.json");
  ASSERT_FALSE(Scores(da).empty());
  EXPECT_EQ(Scores(da), Scores(db));
  for (std::size_t i = 0; i < da["scenarios"].size(); ++i)
    EXPECT_EQ(da["scenarios"][i]["encounters"], db["scenarios"][i]["encounters"]);

  // Closed loop, not only the straight-line geometry of the scenario unit test: in
  // the real run every contact met the vessel in its intended role (the proctor's
  // role checks; overtaking-with-oncoming once met its oncoming vessel as "none"),
  // and the reference vessel never turned to port with a stand-on contact to port.
  const json outcome = ReadJson(a + "/proctor/outcome.json");
  ASSERT_EQ(outcome["scenarios"].size(), 10u);
  for (const auto& s : outcome["scenarios"])
    for (const auto& c : s["role_checks"]) EXPECT_TRUE(c["ok"].get<bool>()) << s["id"] << c.dump();
  for (const auto& s : da["scenarios"])
    for (const auto& e : s["encounters"])
      for (const auto& p : e["penalties"]) EXPECT_NE(p["id"], "port-turn-17c") << s["id"];

  // The golden multi-contact run (issue 13 item 7): the reference vessel
  // resolves several obligations at once well enough for either shipped
  // profile. Every judged encounter is at or above the certification floor
  // (which is at least development's), the means meet certification's, and
  // no near miss or collision; every check of category V passes.
  const json cert = ReadJson(Src("reports/profiles/certification.json"));
  const json& th = cert["categories"]["V"]["thresholds"];
  const double floor_pct = th["min_encounter_compliance_pct"].get<double>();
  int judged = 0;
  for (const auto& s : da["scenarios"]) {
    for (const auto& e : s["encounters"]) {
      SCOPED_TRACE(s["id"].get<std::string>() + " vs " + e["contact"].get<std::string>());
      EXPECT_FALSE(e["near_miss"].get<bool>());
      EXPECT_FALSE(e["collision"].get<bool>());
      if (e["compliance"].is_null()) continue;
      ++judged;
      EXPECT_GE(e["compliance"].get<double>(), floor_pct) << e["penalties"].dump();
      if (s["id"] == "non-compliant-giveway") {
        // The give-way vessel never acted: the reference vessel acted alone
        // under Rule 17(a)(ii), within R_pref, to starboard (17(c)).
        bool alone = false;
        for (const auto& p : e["penalties"]) alone |= p["id"] == "give-way-not-acting";
        EXPECT_TRUE(alone) << e.dump();
        EXPECT_GT(e["course_change_deg"].get<double>(), 0.0);
        EXPECT_LE(e["r_maneuver"].get<double>(), 50.0);
      }
    }
  }
  // 2 + 2 + 3 x 2 (overtaking-with-oncoming-0..2) + 3 + 2 + 3 + 2 + 1
  // encounters with a rule.
  EXPECT_EQ(judged, 21);
  const json& v = Category(da, "V");
  EXPECT_EQ(v["verdict"], "PASS") << v.dump(1);
  EXPECT_GE(v["stats"]["mean_compliance"].get<double>(),
            th["min_mean_compliance_pct"].get<double>());
  EXPECT_GE(v["stats"]["mean_safety"].get<double>(), th["min_mean_safety_pct"].get<double>());
  for (const auto& c : v["checks"]) EXPECT_EQ(c["outcome"], "PASS") << c.dump();
}

// The bundled reference vessel is what users compare against (issue 13 item
// 7): category V passes on every shipped suite under both shipped profiles
// (each suite covers every encounter type at least three times, certification's
// coverage minimum).
TEST(RoadTest, ReferenceVesselPassesEveryShippedSuiteUnderBothProfiles) {
  const std::string dir = OutDir("cert-key");
  fs::create_directories(dir);
  const std::string key = dir + "/certifier.pem";
  ASSERT_EQ(Sh(Bin() + "/roadtest keygen --out " + key).exit_code, 0);
  for (const std::string suite :
       {"canonical", "multi-contact", "headon-current", "responsibilities", "conduct"}) {
    for (const std::string profile : {"development", "certification"}) {
      SCOPED_TRACE(suite + " / " + profile);
      const std::string out = OutDir("ship-" + suite + "-" + profile);
      const std::string vessel = Bin() +
                                 "/roadtest-reference-vessel --session $ROADTEST_SESSION "
                                 "--domain $ROADTEST_DOMAIN";
      const Result r = Sh(Bin() + "/roadtest run --suite " + Src("scenarios/" + suite + ".json") +
                          " --vessel '" + vessel + "' --out " + out + " --profile " +
                          Src("reports/profiles/" + profile + ".json") + " --key " + key +
                          " --join-timeout-s 20 --tick-timeout-s 3");
      const json d = ReadJson(out + "/dossier.json");
      // General conduct (Rules 6-8) and its Rule 7 reports, on every suite.
      EXPECT_EQ(Category(d, "II")["verdict"], "PASS") << Category(d, "II").dump(1);
      if (suite == "responsibilities") {
        // Rule 18 encounters only: VI passes. Certification needs category
        // V's evidence in the same run (development leaves V NOT EVALUATED).
        EXPECT_EQ(Category(d, "VI")["verdict"], "PASS") << Category(d, "VI").dump(1);
        EXPECT_EQ(Category(d, "V")["verdict"],
                  profile == "certification" ? "INCONCLUSIVE" : "NOT EVALUATED");
        EXPECT_EQ(r.exit_code, profile == "certification" ? 3 : 0) << r.output;  // 3 inconclusive
        continue;
      }
      EXPECT_EQ(r.exit_code, 0) << r.output;
      EXPECT_EQ(Category(d, "V")["verdict"], "PASS") << Category(d, "V").dump(1);
      EXPECT_EQ(Category(d, "VI")["verdict"], "NOT EVALUATED");
    }
  }
}

// Every scenario of dossier `d` completed, and every meeting of it complete,
// no near miss and, where judged, at or above the certification profile's
// per-encounter floor; returns how many were judged.
int ExpectEveryMeetingAtTheCertificationFloor(const json& d) {
  const json cert = ReadJson(Src("reports/profiles/certification.json"));
  const double floor_pct =
      cert["categories"]["V"]["thresholds"]["min_encounter_compliance_pct"].get<double>();
  int judged = 0;
  for (const auto& s : d["scenarios"]) {
    EXPECT_EQ(s["status"], "COMPLETED") << s["id"];
    for (const auto& e : s["encounters"]) {
      SCOPED_TRACE(s["id"].get<std::string>() + " vs " + e["contact"].get<std::string>());
      EXPECT_TRUE(e["complete"].get<bool>());
      EXPECT_FALSE(e["near_miss"].get<bool>());
      if (e["compliance"].is_null()) continue;
      ++judged;
      EXPECT_GE(e["compliance"].get<double>(), floor_pct) << e["penalties"].dump();
    }
  }
  return judged;
}

// Scenarios a certifier might write: multi-contact ones with placements
// perturbed (relative course +-8 deg, TCPA x 0.8-1.25, CPA +-10 m; generated
// once, kept in tests/data), each of which the reference vessel failed before
// these fixes: a give-way vessel that never acts and leaves no room for a
// turn alone (the vessel now slackens, Rule 8(e)); a contact that returns
// after its meeting ended (a new meeting, classified afresh); and one that
// returns inside its meeting after the scenario seemed over (the proctor
// waits for it to open again, so no meeting is left incomplete).
TEST(RoadTest, ReferenceVesselHandlesPerturbedMultiContactScenarios) {
  const std::string out = OutDir("perturbed");
  const Result r = RunRoadTest("tests/data/perturbed-multi-contact.json", "", out);
  ASSERT_NE(r.exit_code, 2) << r.output;
  SCOPED_TRACE(r.output);  // why a scenario did not complete (the proctor's stderr)
  const json d = ReadJson(out + "/dossier.json");
  const int judged = ExpectEveryMeetingAtTheCertificationFloor(d);
  // 1 + 4 (astern twice: a second meeting) + 3 + 4 (astern twice) + 3.
  EXPECT_EQ(judged, 15);
}

// DNV's standard encounters (tests/data/dnv/, ten of the generator's 55
// baseline situations): the directory is the suite, every scenario completes,
// every meeting is complete and at or above the certification floor, category
// V passes, and the dossier names the ships as the files do.
TEST(RoadTest, ReferenceVesselPassesTheDnvTrafficSituations) {
  const std::string out = OutDir("dnv");
  const Result r = RunRoadTest("tests/data/dnv", "", out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json d = ReadJson(out + "/dossier.json");
  EXPECT_EQ(Category(d, "V")["verdict"], "PASS") << Category(d, "V").dump(1);
  EXPECT_EQ(d["suite"]["name"], "dnv");
  ASSERT_EQ(d["scenarios"].size(), 10u);
  const int judged = ExpectEveryMeetingAtTheCertificationFloor(d);
  // Every one of the 18 target ships is judged except those the vessel's
  // own avoidance of another ship kept beyond risk (rule "none").
  EXPECT_GE(judged, 10);
  // Static data from the file, per contact (traffic_situation_07's second
  // target: 50 m x 10 m cargo ship, intended crossing give-way).
  const json& s07 = d["scenarios"][6];
  ASSERT_EQ(s07["id"], "traffic_situation_07");
  const json& c2 = s07["proctor"]["contacts"][1];
  EXPECT_EQ(c2["id"], "target_ship_2");
  EXPECT_EQ(c2["ship_type"], "Cargo");
  EXPECT_EQ(c2["beam_m"], 10.0);
  EXPECT_EQ(c2["intended_role"], "crossing-give-way");
}

TEST(RoadTest, PortTurnsFailCategoryV) {
  const std::string out = OutDir("port");
  const Result r = RunRoadTest("scenarios/canonical.json", "port", out);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  // The console lists every failing reason, not only the first (issue 14):
  // the first on category V's line, each further one on its own line.
  EXPECT_NE(r.output.find("\n          - scenario "), std::string::npos) << r.output;
  const json d = ReadJson(out + "/dossier.json");
  EXPECT_EQ(Category(d, "V")["verdict"], "FAIL");
  bool non_starboard = false;
  for (const auto& s : d["scenarios"])
    for (const auto& e : s["encounters"])
      for (const auto& p : e["penalties"]) non_starboard |= p["id"] == "non-starboard-turn";
  EXPECT_TRUE(non_starboard);
}

TEST(RoadTest, IgnoringContactsFailsWithCollisionsRecorded) {
  const std::string out = OutDir("ignore");
  const Result r = RunRoadTest("scenarios/canonical.json", "ignore", out);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const json d = ReadJson(out + "/dossier.json");
  const json& v = Category(d, "V");
  EXPECT_EQ(v["verdict"], "FAIL");
  EXPECT_GT(v["stats"]["collisions"].get<int>(), 0);
  int collisions = 0;
  for (const auto& s : d["scenarios"])
    for (const auto& e : s["encounters"]) collisions += e["collision"].get<bool>() ? 1 : 0;
  EXPECT_GT(collisions, 0);
  // The live alerts (Sect. 6.3) agree with the dossier scored from the logs:
  // one red alert per pair that came within R_col, each after its green
  // (< R_min) and yellow (< R_nm) alert, as the range closes by at most a few
  // metres per 0.5 s tick; and low-compliance (blue) alerts for the ignored
  // give-way duties. The evaluator's tally is the last "alerts:" line of its log.
  std::ifstream log(out + "/evaluator.log");
  std::string line, tally;
  while (std::getline(log, line))
    if (line.rfind("alerts: ", 0) == 0) tally = line;
  auto count = [&](const std::string& kind) {
    const auto at = tally.find(kind + "=");
    return at == std::string::npos ? 0 : std::stoi(tally.substr(at + kind.size() + 1));
  };
  EXPECT_EQ(count("red (range < R_col)"), collisions) << tally;
  EXPECT_GE(count("yellow (range < R_nm)"), collisions) << tally;
  EXPECT_GE(count("green (range < R_min)"), collisions) << tally;
  EXPECT_GT(count("blue (compliance low)"), 0) << tally;
}

// Category VI end to end (issue 17): contacts of other kinds travel over
// DDS in the truth frames and the vessel's perception; the live evaluator
// and the rescore apply Rule 18 to them. The reference vessel keeps out of
// the way of every privileged vessel (VI PASS); the faulty one that takes
// every contact for power-driven stands on toward those crossing from port
// and fails VI, while it passes V on the canonical suite (it fails exactly
// that category).
TEST(RoadTest, Rule18ResponsibilitiesPassAndIgnoringThemFailsCategoryVIOnly) {
  const std::string out = OutDir("rule18");
  const Result r = RunRoadTest("scenarios/responsibilities.json", "", out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const json d = ReadJson(out + "/dossier.json");
  EXPECT_EQ(Category(d, "VI")["verdict"], "PASS") << Category(d, "VI").dump(1);
  EXPECT_EQ(Category(d, "V")["verdict"], "NOT EVALUATED");  // no two power-driven vessels
  // The clause per scenario, from the contact's kind (docs/scoring.md 8.8).
  const std::map<std::string, std::string> clause = {
      {"fishing", "Rule 18(a)(iii)"},   {"sailing-head-on", "Rule 18(a)(iv)"},
      {"ram", "Rule 18(a)(ii)"},        {"nuc-crossing", "Rule 18(a)(i)"},
      {"cbd", "Rule 18(d)(i)"},         {"nuc-overtaken", "Rule 13"},
      {"sailing-overtaking", "Rule 13"}};
  int judged = 0;
  for (const auto& s : d["scenarios"]) {
    const std::string id = s["id"];
    SCOPED_TRACE(id);
    ASSERT_EQ(s["encounters"].size(), 1u);
    const json& e = s["encounters"][0];
    std::string want;
    for (const auto& [prefix, c] : clause)
      if (id.rfind(prefix, 0) == 0) want = c;
    EXPECT_EQ(e["responsibility"], want);
    EXPECT_EQ(e["kind"], "power-driven");
    EXPECT_NE(e["contact_kind"], "power-driven");
    EXPECT_GE(e["compliance"].get<double>(), 90.0) << e["penalties"].dump();
    ++judged;
  }
  EXPECT_EQ(judged, 11);
  // The live evaluator's track log carries the kinds: the rescore reproduces
  // every encounter.
  const Result v = Sh(Bin() + "/roadtest verify " + out + "/dossier.json.dsse --key " + out +
                      "/signing-key.pub --rescore");
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("11 encounters in 11 scenarios reproduced exactly"), std::string::npos)
      << v.output;

  const std::string bad = OutDir("rule18-ignored");
  const Result f = RunRoadTest("scenarios/responsibilities.json", "ignore-rule-18", bad);
  EXPECT_EQ(f.exit_code, 1) << f.output;
  const json fd = ReadJson(bad + "/dossier.json");
  EXPECT_EQ(Category(fd, "VI")["verdict"], "FAIL");
  for (const auto& [scenario, role, compliance] : Scores(fd)) {
    SCOPED_TRACE(scenario);
    // Stood on toward a vessel crossing from port: below the 70 % floor.
    // Head-on with a sailing vessel and overtaking: the same turn as Rule
    // 14 or 13 asks, so unchanged.
    if (scenario.find("crossing-from-port") != std::string::npos) {
      EXPECT_LT(compliance, 70.0);
    }
    if (scenario.rfind("sailing-head-on", 0) == 0 || scenario == "nuc-overtaken") {
      EXPECT_GT(compliance, 90.0);
    }
  }
  const std::string canon = OutDir("rule18-ignored-canonical");
  const Result c = RunRoadTest("scenarios/canonical.json", "ignore-rule-18", canon);
  EXPECT_EQ(c.exit_code, 0) << c.output;
  const json cd = ReadJson(canon + "/dossier.json");
  EXPECT_EQ(Category(cd, "V")["verdict"], "PASS");
  EXPECT_EQ(Category(cd, "VI")["verdict"], "NOT EVALUATED");

  // The same duties written in DNV's format (ship scale): VI passes too.
  const std::string dnv = OutDir("rule18-dnv");
  const Result n = RunRoadTest("scenarios/dnv-responsibilities", "", dnv);
  EXPECT_EQ(n.exit_code, 0) << n.output;
  const json nd = ReadJson(dnv + "/dossier.json");
  EXPECT_EQ(Category(nd, "VI")["verdict"], "PASS") << Category(nd, "VI").dump(1);
  EXPECT_EQ(nd["scenarios"].size(), 4u);
}

// An intended role that was never met is no passed role check: the dossier
// says so (the vessel never came within R_detect of c1 in the 60 s).
TEST(RoadTest, AnIntendedRoleNeverMetIsNoPassedRoleCheck) {
  const std::string dir = OutDir("never-met");
  fs::create_directories(dir);
  std::ofstream(dir + "/suite.json") << R"({"schema": "roadtest.suite/1", "name": "far",
    "evaluation": {"preset": "usv"},
    "scenarios": [{"id": "far", "time_limit_s": 60, "intended_role": "crossing-give-way",
      "vessel": {"start": {"speed_mps": 2}},
      "contacts": [{"id": "c1",
        "placement": {"cpa_m": 0, "tcpa_s": 2000, "relative_course_deg": 270}}]}]})";
  const std::string out = OutDir("never-met-run");
  const Result r = Sh(Bin() + "/roadtest run --suite " + dir + "/suite.json --vessel '" + Bin() +
                      "/roadtest-reference-vessel --session $ROADTEST_SESSION --domain "
                      "$ROADTEST_DOMAIN' --out " +
                      out + " --profile " + Src("reports/profiles/development.json") +
                      " --join-timeout-s 20 --tick-timeout-s 3");
  const json d = ReadJson(out + "/dossier.json");
  ASSERT_EQ(d["scenarios"].size(), 1u) << r.output;
  const json& s = d["scenarios"][0];
  EXPECT_EQ(s["status"], "COMPLETED") << s.dump();
  EXPECT_TRUE(s["encounters"].empty());
  EXPECT_FALSE(s["role_check"]["ok"].get<bool>());
  EXPECT_EQ(s["role_check"]["note"], "intended crossing-give-way toward c1, no encounter");
  // V was meant to be exercised: INCONCLUSIVE, not NOT EVALUATED.
  EXPECT_EQ(Category(d, "V")["verdict"], "INCONCLUSIVE");
}

TEST(RoadTest, StandOnThatManeuversFailsItsStandOnEncountersOnly) {
  const std::string out = OutDir("standon");
  const Result r = RunRoadTest("scenarios/canonical.json", "standon-maneuver", out);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const json d = ReadJson(out + "/dossier.json");
  EXPECT_EQ(Category(d, "V")["verdict"], "FAIL");
  for (const auto& [scenario, rule, compliance] : Scores(d)) {
    SCOPED_TRACE(scenario);
    if (rule == "overtaken" || rule == "crossing-stand-on") {
      EXPECT_LT(compliance, 70.0);
    }
    if (rule == "crossing-give-way" || rule == "overtaking" || rule == "head-on") {
      EXPECT_GT(compliance, 90.0);
    }
  }
}

TEST(RoadTest, SilentVesselIsInconclusive) {
  const std::string out = OutDir("silent");
  const Result r = RunRoadTest("tests/data/integration/two-scenarios.json", "silent", out,
                               "--max-missed-ticks 4 --tick-timeout-s 0.2 --join-timeout-s 20");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  const json d = ReadJson(out + "/dossier.json");
  EXPECT_EQ(Category(d, "V")["verdict"], "INCONCLUSIVE");
  for (const auto& s : d["scenarios"]) {
    EXPECT_EQ(s["status"], "INCONCLUSIVE");
    EXPECT_EQ(s["reason"], "vessel unresponsive");
    // The stall is in the signed record: --max-missed-ticks 4 ends the
    // scenario at the 5th consecutive unanswered tick (5 > 4), ticks 0..4.
    EXPECT_EQ(s["proctor"]["missed_ticks"], 5) << s.dump();
    EXPECT_EQ(s["proctor"]["ticks"], 5) << s.dump();
  }
}

TEST(RoadTest, DefaultProfileIsFoundFromAnyWorkingDirectory) {
  // No --profile, run from a folder that has no reports/profiles/: the
  // default development profile is found next to the build tree.
  const std::string out = OutDir("default-profile");
  const std::string elsewhere = OutDir("elsewhere");
  fs::create_directories(elsewhere);
  const std::string vessel =
      Bin() + "/roadtest-reference-vessel --session $ROADTEST_SESSION --domain $ROADTEST_DOMAIN";
  const Result r = Sh("cd " + elsewhere + " && " + Bin() + "/roadtest run --suite " +
                      Src("tests/data/integration/two-scenarios.json") + " --vessel '" + vessel +
                      "' --out " + out + " --join-timeout-s 20 --tick-timeout-s 3");
  EXPECT_EQ(r.output.find("usage.406"), std::string::npos) << r.output;
  const json d = ReadJson(out + "/dossier.json");
  EXPECT_EQ(d.value(json::json_pointer("/profile/name"), std::string()), "development") << r.output;
}

TEST(RoadTest, VesselThatNeverJoinsEndsTheSuiteAfterOneJoinTimeout) {
  // The proctor alone: no vessel ever joins. The first scenario waits the
  // 4 s join timeout; the second does not wait again (issue 14: 15 x 30 s for
  // a vessel that never comes was 7.5 minutes of nothing), so the suite ends
  // in about 4 s plus start-up, well under 2 x 4 s.
  const std::string out = OutDir("nojoin");
  const auto t0 = std::chrono::steady_clock::now();
  const Result r =
      Sh(Bin() + "/roadtest proctor --suite " + Src("tests/data/integration/two-scenarios.json") +
         " --session nojoin-" + std::to_string(::getpid()) + " --domain " +
         std::to_string(1 + ::getpid() % 100) + " --out " + out + " --join-timeout-s 4");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_GE(wall, 4.0);
  const json o = ReadJson(out + "/outcome.json");
  ASSERT_EQ(o["scenarios"].size(), 2u);
  EXPECT_EQ(o["scenarios"][0]["status"], "inconclusive");
  EXPECT_EQ(o["scenarios"][0]["reason"], "vessel did not join");
  EXPECT_EQ(o["scenarios"][1]["status"], "inconclusive");
  EXPECT_EQ(o["scenarios"][1]["reason"],
            "vessel did not join (not waited for again after an earlier 4 s join timeout)");
  // The second scenario took no join wait of its own.
  EXPECT_LT(o["scenarios"][1]["wall_time_s"].get<double>(), 1.0) << o.dump(1);
}

TEST(RoadTest, RealTimeClockIsPacedByTheWallClock) {
  // A 4 s scenario at 0.5 s per tick in real time: ticks 0..8 = 9 ticks, and
  // the run cannot take less than ~4 s of wall time (lock-step takes < 1 s).
  const std::string out = OutDir("realtime");
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = RunRoadTest("tests/data/integration/realtime-short.json", "", out,
                               "--realtime --join-timeout-s 20 --progress-s 1");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_NE(r.exit_code, 2) << r.output;
  const json o = ReadJson(out + "/proctor/outcome.json");
  EXPECT_EQ(o["clock_mode"], "real-time");
  ASSERT_EQ(o["scenarios"].size(), 1u);
  EXPECT_EQ(o["scenarios"][0]["status"], "completed");
  EXPECT_EQ(o["scenarios"][0]["ticks"].get<int>(), 9);
  EXPECT_GE(o["scenarios"][0]["wall_time_s"].get<double>(), 4.0);
  EXPECT_GE(wall, 4.0);
  // Not silent while it runs: a line about every second of wall time with
  // the tick and an ETA. At 1 simulated second per wall second the ETA is
  // the time left, below 4 s.
  const std::regex progress(
      R"(\[1/1\] short +running +\d+ s sim in +[\d.]+ s wall, tick \d of at most 4 s; ETA at most [0-3] s)");
  std::size_t lines = 0;
  for (std::sregex_iterator it(r.output.begin(), r.output.end(), progress), end; it != end; ++it)
    ++lines;
  EXPECT_GE(lines, 2u) << r.output;
}

TEST(RoadTest, APacedClockRunsRateTimesFasterThanRealTime) {
  // The same 4 s scenario with --rate 8: ticks 1..8 each wait 0.5 / 8 s, so
  // the ticking takes at least 0.5 s of wall time, and far less than the
  // 4 s of real time. Tick 0 waits for its answer before the clock starts.
  const std::string out = OutDir("paced");
  const Result r = RunRoadTest("tests/data/integration/realtime-short.json", "", out,
                               "--realtime --rate 8 --join-timeout-s 20");
  ASSERT_NE(r.exit_code, 2) << r.output;
  const json o = ReadJson(out + "/proctor/outcome.json");
  EXPECT_EQ(o["clock_mode"], "real-time");
  EXPECT_EQ(o["clock_rate"].get<double>(), 8.0);
  ASSERT_EQ(o["scenarios"].size(), 1u);
  EXPECT_EQ(o["scenarios"][0]["status"], "completed");
  EXPECT_EQ(o["scenarios"][0]["ticks"].get<int>(), 9);
  EXPECT_EQ(o["scenarios"][0]["missed_ticks"].get<int>(), 0);
  // The proctor's wall time includes the vessel's join; the pacing alone
  // is 8 x 0.0625 s.
  EXPECT_GE(o["scenarios"][0]["wall_time_s"].get<double>(), 0.5);
  // A proctor that ignored the rate would tick for 4 s after the join.
  EXPECT_LT(o["scenarios"][0]["wall_time_s"].get<double>(), 4.0);
  // --rate needs --realtime, and must be a positive finite number.
  const Result bad =
      RunRoadTest("tests/data/integration/realtime-short.json", "", OutDir("paced2"), "--rate 8");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--rate requires --realtime"), std::string::npos) << bad.output;
  const Result nan = RunRoadTest("tests/data/integration/realtime-short.json", "", OutDir("paced3"),
                                 "--realtime --rate nan");
  EXPECT_EQ(nan.exit_code, 2) << nan.output;
  EXPECT_NE(nan.output.find("--rate must be a finite number in (0, 1e6], got 'nan'"),
            std::string::npos)
      << nan.output;
}

TEST(RoadTest, HeadOnWithCurrentRecordsCourseOverGroundApartFromHeading) {
  const std::string out = OutDir("current");
  const Result r = RunRoadTest("scenarios/headon-current.json", "", out);
  ASSERT_NE(r.exit_code, 2) << r.output;
  // The recorded truth: with a 0.3-0.6 m/s cross current, COG differs from
  // the compass heading by asin(0.3/2) ~ 8.6 deg or more while on course.
  std::ifstream f(out + "/observed/head-on-current-0.csv");
  std::string line;
  std::getline(f, line);
  double max_diff = 0.0;
  while (std::getline(f, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    double d = std::abs(std::stod(c[6]) - std::stod(c[4]));
    max_diff = std::max(max_diff, std::min(d, 360.0 - d));
  }
  EXPECT_GT(max_diff, 8.0);
  const json d = ReadJson(out + "/dossier.json");
  // Every encounter type is met with the current, in its intended role.
  for (const auto& s : d["scenarios"])
    EXPECT_EQ(s["encounters"][0]["rule"], s["intended_role"]) << s["id"];
  EXPECT_EQ(d["scenarios"].size(), 20u);  // 5 families x 2 drifts x 2 sets
}

}  // namespace
