// A MOOS-IvP vessel takes the road test (issue 18): MOOSDB, pHelmIvP with
// BHV_Waypoint and BHV_AvdColregsV22, and pContactMgrV20 from the shipped
// mission vessel_sdk/moos/mission/roadtest.moos, joined through
// roadtest-moos-bridge, over DDS with DDS Security, on the paced clock
// (`roadtest run --realtime --rate R`; ROADTEST_MOOS_RATE, default 20).
//
// What is asserted is the bridge, not the helm: every scenario of the
// canonical suite completes with its encounter scored and a verdict, and in
// the crossing give-way scenarios the helm's first alteration is to
// starboard. The helm's scores are printed (docs/moos-ivp.md records them).
// The faults: MOOSDB killed, the helm stopped (SIGSTOP), and a lock-step
// clock each end their scenario INCONCLUSIVE with the reason, and the next
// scenario starts a fresh community.
#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/angles.h"
#include "tests/integration/road_test_helpers.h"

namespace {

using namespace roadtest_it;

std::string Rate() {
  const char* r = std::getenv("ROADTEST_MOOS_RATE");
  return r && *r ? r : "20";
}

std::string BridgeCommand(const std::string& out, const std::string& mission) {
  return Bin() + "/roadtest-moos-bridge --mission " + mission +
         " --moos-bin " ROADTEST_MOOS_BIN_DIR " --work-dir " + out +
         "/moos --session $ROADTEST_SESSION --domain $ROADTEST_DOMAIN";
}

Result RunMoosRoadTest(const std::string& suite, const std::string& out, const std::string& clock,
                       const std::string& mission = Src("vessel_sdk/moos/mission/roadtest.moos")) {
  return Sh(Bin() + "/roadtest run --suite " + suite + " --vessel '" + BridgeCommand(out, mission) +
            "' --out " + out + " --profile " + Src("reports/profiles/development.json") +
            " --join-timeout-s 60 " + clock);
}

// The track CSV's rows of `vessel`: (t, heading).
std::vector<std::pair<double, double>> Headings(const std::string& csv, const std::string& vessel) {
  std::vector<std::pair<double, double>> out;
  std::ifstream f(csv);
  std::string line;
  std::getline(f, line);  // time,id,x,y,heading,...
  while (std::getline(f, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    if (c.size() > 4 && c[1] == vessel) out.emplace_back(std::stod(c[0]), std::stod(c[4]));
  }
  return out;
}

// "delayed-action=25.6 ..." of an encounter's penalties.
std::string PenaltyIds(const json& e, const char* key = "penalties") {
  std::string s;
  char buf[64];
  if (!e.contains(key)) return s;
  for (const auto& p : e[key]) {
    std::snprintf(buf, sizeof buf, "%s=%.1f ", p["id"].get<std::string>().c_str(),
                  p["value"].get<double>());
    s += buf;
  }
  return s;
}

TEST(MoosBridge, TheHelmTakesTheCanonicalSuiteOnThePacedClock) {
  const std::string out = OutDir("moos-canonical");
  const auto t0 = std::chrono::steady_clock::now();
  const Result r =
      RunMoosRoadTest(Src("scenarios/canonical.json"), out, "--realtime --rate " + Rate());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_NE(r.exit_code, 2) << r.output;
  const json o = ReadJson(out + "/proctor/outcome.json");
  EXPECT_EQ(o["clock_mode"], "real-time");
  EXPECT_EQ(o["clock_rate"].get<double>(), std::stod(Rate()));
  EXPECT_EQ(o["vessel"]["vendor"], "MOOS-IvP");
  ASSERT_EQ(o["scenarios"].size(), 15u) << r.output;
  double sim = 0.0;
  for (const auto& s : o["scenarios"]) {
    EXPECT_EQ(s["status"], "completed") << s.dump(1);
    sim += s["sim_time_s"].get<double>();
  }
  const json d = ReadJson(out + "/dossier.json");
  // A verdict for every category, and each scenario's encounter scored.
  EXPECT_EQ(d["verdict"]["categories"].size(), 11u);
  const auto by_scenario = EncounterByScenario(d);
  EXPECT_EQ(by_scenario.size(), 15u);
  int crossings = 0;
  std::printf("MOOS-IvP helm, canonical suite at rate %s: %.0f s simulated in %.0f s wall\n",
              Rate().c_str(), sim, wall);
  for (const auto& [id, e] : by_scenario) {
    EXPECT_TRUE(e["scored"].get<bool>()) << id << ": " << e.dump(1);
    // The helm's own avoid modes reached the evaluator as Rule 7 reports.
    EXPECT_TRUE(e["assessment"].is_number()) << id << ": no Rule 7 score";
    const auto number = [&](const char* key) {
      return e[key].is_number() ? e[key].get<double>() : -1.0;
    };
    std::printf(
        "  %-22s %-18s safety %6.2f compliance %6.2f conduct %6.2f rule-7 %6.2f r_cpa %5.1f m  "
        "%s\n",
        id.c_str(), e["rule"].get<std::string>().c_str(), number("safety"), number("compliance"),
        number("conduct"), number("assessment"), number("r_cpa"),
        (PenaltyIds(e) + PenaltyIds(e, "conduct_penalties") + PenaltyIds(e, "assessment_penalties"))
            .c_str());
    if (id.rfind("crossing-give-way", 0) != 0) continue;
    ++crossings;
    // The first alteration of more than 5 degrees from the start heading,
    // before the CPA, is to starboard.
    const auto track = Headings(out + "/proctor/tracks/" + id + ".csv", "moos-ivp");
    ASSERT_FALSE(track.empty()) << id;
    const double h0 = track.front().second;
    std::optional<double> first;
    for (const auto& [t, h] : track) {
      if (t > e["t_cpa"].get<double>()) break;
      if (std::abs(roadtest::common::AngleDiff(h, h0)) > 5.0) {
        first = roadtest::common::AngleDiff(h, h0);  // > 0: to starboard
        break;
      }
    }
    ASSERT_TRUE(first.has_value()) << id << ": the helm did not alter course before the CPA";
    EXPECT_GT(*first, 0.0) << id << ": the first alteration was to port (" << *first << " deg)";
  }
  EXPECT_EQ(crossings, 3);
  for (const char* c : {"II", "V", "XI"})
    std::printf("category %s: %s\n", c, Category(d, c)["verdict"].get<std::string>().c_str());
  const json& stats = Category(d, "V")["stats"];
  std::printf("V: mean safety %.2f, mean compliance %.2f, min compliance %.2f\n",
              stats["mean_safety"].get<double>(), stats["mean_compliance"].get<double>(),
              stats["min_compliance"].get<double>());
}

// The pids of `app` running in `dir` (its working directory).
std::vector<pid_t> PidsIn(const std::string& dir, const std::string& app) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (const auto& p : fs::directory_iterator("/proc", ec)) {
    const std::string name = p.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream comm(p.path() / "comm");
    std::string c;
    std::getline(comm, c);
    if (c != app) continue;
    std::error_code e2;
    if (fs::read_symlink(p.path() / "cwd", e2) == fs::path(dir)) out.push_back(std::stoi(name));
  }
  return out;
}

// Waits up to 60 s for `app` to run in `dir` and for 2 more seconds (the
// helm deployed and driving), then sends it `sig`.
bool SignalWhenRunning(const std::string& dir, const std::string& app, int sig) {
  for (int i = 0; i < 600; ++i) {
    const auto pids = PidsIn(dir, app);
    if (!pids.empty() && fs::exists(dir + "/pHelmIvP.log")) {
      std::this_thread::sleep_for(std::chrono::seconds(2));
      for (pid_t p : pids) kill(p, sig);
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

TEST(MoosBridge, ADeadMoosdbAndAQuietHelmEndTheirScenariosInconclusiveWithTheReason) {
  const std::string out = OutDir("moos-faults");
  const std::string suite = roadtest_test::Scratch(out + "-suite.json");
  {
    std::ofstream f(suite);
    f << R"({"schema": "roadtest.suite/1", "name": "moos-faults", "evaluation": {"preset": "usv"},
  "defaults": {"tick_s": 0.5, "time_limit_s": 400,
               "vessel": {"start": {"x_m": 0, "y_m": 0, "heading_deg": 0, "speed_mps": 2}}},
  "scenarios": [
    {"id": "moosdb-dies", "intended_role": "head-on", "contacts": [{"id": "c1",
      "placement": {"cpa_m": 0, "tcpa_s": 150, "relative_course_deg": 180}}]},
    {"id": "helm-stops", "intended_role": "head-on", "contacts": [{"id": "c1",
      "placement": {"cpa_m": 0, "tcpa_s": 150, "relative_course_deg": 180}}]},
    {"id": "after-the-faults", "time_limit_s": 20, "contacts": [{"id": "c1",
      "placement": {"cpa_m": 0, "tcpa_s": 150, "relative_course_deg": 180}}]}]})";
  }
  // A vehicle's mission with its simulator and controller in the ANTLER
  // block: the bridge does not start them (skip_apps; they are not even
  // built here, so starting one would abandon every scenario).
  fs::create_directories(out + "-mission");
  roadtest_test::Scratch(out + "-mission");
  const std::string mission = out + "-mission/vehicle.moos";
  {
    std::ifstream in(Src("vessel_sdk/moos/mission/roadtest.moos"));
    std::ofstream f(mission);
    for (std::string line; std::getline(in, line);) {
      f << line << "\n";
      if (line.find("Run = pHelmIvP") != std::string::npos)
        f << "  Run = uSimMarineV22 @ NewConsole = false\n"
          << "  Run = pMarinePIDV22 @ NewConsole = false\n";
    }
  }
  fs::copy_file(Src("vessel_sdk/moos/mission/roadtest.bhv"), out + "-mission/roadtest.bhv",
                fs::copy_options::overwrite_existing);
  Result r;
  std::thread run([&] { r = RunMoosRoadTest(suite, out, "--realtime --rate 10", mission); });
  const bool killed = SignalWhenRunning(out + "/moos/0-moosdb-dies", "MOOSDB", SIGKILL);
  const bool stopped = SignalWhenRunning(out + "/moos/1-helm-stops", "pHelmIvP", SIGSTOP);
  run.join();
  ASSERT_TRUE(killed && stopped) << r.output;
  ASSERT_NE(r.exit_code, 2) << r.output;
  const json o = ReadJson(out + "/proctor/outcome.json");
  ASSERT_EQ(o["scenarios"].size(), 3u) << r.output;
  EXPECT_EQ(o["scenarios"][0]["status"], "inconclusive");
  // (Killed during start-up under load, the reason says so after this.)
  EXPECT_EQ(o["scenarios"][0]["reason"].get<std::string>().rfind(
                "vessel abandoned the scenario: MOOSDB was killed by signal 9 (Killed)", 0),
            0u)
      << o["scenarios"][0]["reason"];
  EXPECT_EQ(o["scenarios"][1]["status"], "inconclusive");
  EXPECT_EQ(o["scenarios"][1]["reason"].get<std::string>().rfind(
                "vessel abandoned the scenario: pHelmIvP went quiet: no helm iteration for ", 0),
            0u)
      << o["scenarios"][1]["reason"];
  // A fresh community for the next scenario: it runs to its time limit.
  EXPECT_EQ(o["scenarios"][2]["status"], "completed") << o["scenarios"][2].dump(1);
  EXPECT_EQ(o["scenarios"][2]["reason"], "time limit");
  // The dossier names the reasons.
  const json d = ReadJson(out + "/dossier.json");
  EXPECT_NE(d.dump().find("MOOSDB was killed by signal 9"), std::string::npos);
  // No MOOS process outlives the run.
  for (const char* dir : {"0-moosdb-dies", "1-helm-stops", "2-after-the-faults"})
    for (const char* app : {"MOOSDB", "pHelmIvP", "pContactMgrV20"})
      EXPECT_TRUE(PidsIn(out + "/moos/" + dir, app).empty()) << dir << " " << app;
}

TEST(MoosBridge, OnALockStepClockOrARateBeyondMoosEveryScenarioIsAbandonedWithTheReason) {
  const std::string out = OutDir("moos-lockstep");
  const Result r =
      RunMoosRoadTest(Src("tests/data/integration/realtime-short.json"), out, "--tick-timeout-s 5");
  ASSERT_NE(r.exit_code, 2) << r.output;
  const json o = ReadJson(out + "/proctor/outcome.json");
  ASSERT_EQ(o["scenarios"].size(), 1u);
  EXPECT_EQ(o["scenarios"][0]["status"], "inconclusive");
  EXPECT_EQ(o["scenarios"][0]["reason"],
            "vessel abandoned the scenario: MOOS-IvP runs on the wall clock and cannot follow a "
            "lock-step clock: run the road test with --realtime --rate R (R = the MOOSTimeWarp "
            "the machine sustains)");
  // Beyond MOOS's largest time warp (400) the helm could not follow either.
  const std::string fast = OutDir("moos-rate-500");
  const Result r500 = RunMoosRoadTest(Src("tests/data/integration/realtime-short.json"), fast,
                                      "--realtime --rate 500");
  ASSERT_NE(r500.exit_code, 2) << r500.output;
  const json o500 = ReadJson(fast + "/proctor/outcome.json");
  ASSERT_EQ(o500["scenarios"].size(), 1u);
  EXPECT_EQ(o500["scenarios"][0]["reason"],
            "vessel abandoned the scenario: the clock rate 500 is beyond MOOS's largest "
            "MOOSTimeWarp (400): run the road test with --rate 400 or less");
}

}  // namespace
