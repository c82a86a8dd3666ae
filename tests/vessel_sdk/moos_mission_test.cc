// The MOOS-IvP bridge's mission handling and process control (no MOOS
// needed): which apps a mission's ANTLER block runs, the bridge's own block,
// the per-scenario copy with the time warp and port, the errors that name
// file, line and value, and how a community process's end is reported.
#include <pthread.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "common/error.h"
#include "vessel_sdk/moos/community.h"
#include "vessel_sdk/moos/mission.h"

namespace {

namespace moos = roadtest::vessel_sdk::moos;

const char kMission[] = R"(// a test mission
ServerHost = localhost
ServerPort = 9001
MOOSTimeWarp = 1
Community = t

ProcessConfig = ANTLER
{
  MSBetweenLaunches = 50
  Run = MOOSDB          @ NewConsole = false
  Run = pContactMgrV20  @ NewConsole = false
  Run = pHelmIvP        @ NewConsole = false   // the helm
  Run = roadtest-moos-bridge @ NewConsole = false
}

ProcessConfig = pHelmIvP
{
  AppTick = 4
  MOOSTimeWarp = 3   // inside a block: not the global, left alone
}

ProcessConfig = roadtest-moos-bridge
{
  Route_Var = MY_ROUTE
  helm_quiet_s = 5
}
)";

std::string ErrorOf(const std::string& text) {
  try {
    moos::ParseMission(text, "m.moos");
  } catch (const roadtest::common::Error& e) {
    return e.what();
  }
  return "";
}

TEST(MoosMission, TheAntlerBlockNamesTheAppsWithoutMoosdbAndTheBridge) {
  const moos::Mission m = moos::ParseMission(kMission, "m.moos");
  EXPECT_EQ(m.apps, (std::vector<std::string>{"pContactMgrV20", "pHelmIvP"}));
  EXPECT_EQ(m.server_host, "localhost");
  EXPECT_EQ(m.server_port, 9001);
  // Keys in lower case, values as written.
  EXPECT_EQ(m.bridge_config.at("route_var"), "MY_ROUTE");
  EXPECT_EQ(m.bridge_config.at("helm_quiet_s"), "5");
  EXPECT_EQ(m.bridge_config.size(), 2u);
}

TEST(MoosMission, TheScenarioCopySetsTheGlobalWarpAndPortAndKeepsTheRest) {
  const moos::Mission m = moos::ParseMission(kMission, "m.moos");
  const std::string copy = m.WithOverrides({.time_warp = 20.0, .server_port = 9123});
  // The new globals come first; the old ones are commented out, once each.
  EXPECT_EQ(copy.find("MOOSTimeWarp = 20\nServerPort = 9123\n"),
            copy.find('\n') + 1);  // right after the header line
  EXPECT_NE(copy.find("// ServerPort = 9001"), std::string::npos);
  EXPECT_NE(copy.find("// MOOSTimeWarp = 1"), std::string::npos);
  // The block's own MOOSTimeWarp line is not a global: unchanged.
  EXPECT_NE(copy.find("\n  MOOSTimeWarp = 3   // inside a block"), std::string::npos);
  // Parsing the copy gives the new port and the same apps.
  const moos::Mission again = moos::ParseMission(copy, "copy.moos");
  EXPECT_EQ(again.server_port, 9123);
  EXPECT_EQ(again.apps, m.apps);
  // Port 0 keeps the file's.
  EXPECT_EQ(moos::ParseMission(m.WithOverrides({.time_warp = 2.5}), "c").server_port, 9001);
}

TEST(MoosMission, AScenarioWithAnOriginSetsLatOriginAndLongOrigin) {
  const moos::Mission m =
      moos::ParseMission(std::string(kMission) + "LatOrigin = 1\nLongOrigin = 2\n", "m.moos");
  const std::string copy =
      m.WithOverrides({.time_warp = 10.0, .origin = roadtest::vessel_sdk::GeoOrigin{63.44, 10.38}});
  EXPECT_NE(copy.find("MOOSTimeWarp = 10\nLatOrigin = 63.44\nLongOrigin = 10.38\n"),
            std::string::npos)
      << copy;
  EXPECT_NE(copy.find("// LatOrigin = 1\n// LongOrigin = 2\n"), std::string::npos) << copy;
  // Without one, the file's stay.
  EXPECT_NE(m.WithOverrides({}).find("\nLatOrigin = 1\n"), std::string::npos);
}

TEST(MoosMission, LocalMetresBecomeLatitudeAndLongitudeOnTheTangentPlane) {
  const roadtest::vessel_sdk::GeoOrigin o{63.4, 10.4};
  // 1000 m north: the meridian's radius of curvature at 63.4 deg is
  // M = a (1 - e2) / (1 - e2 sin^2 phi)^1.5 = 6335439.3 / 0.994648^1.5 = 6386645 m
  // (a = 6378137, e2 = 0.00669438, sin^2 63.4 = 0.799512), so
  // dphi = 1000 / M = 1.56577e-4 rad = 0.0089712 deg.
  const auto north = moos::GeoOf(o, 0.0, 1000.0);
  EXPECT_NEAR(north.lat_deg, 63.4 + 0.0089712, 2e-7);
  EXPECT_NEAR(north.lon_deg, 10.4, 1e-9);
  // 1000 m east: the prime vertical's radius N = a / (1 - e2 sin^2 phi)^0.5
  // = 6378137 / 0.997321 = 6395274 m, the parallel's radius N cos phi =
  // 6395274 x 0.447759 = 2863542 m, so dlambda = 1000 / 2863542 rad = 0.0200087 deg.
  const auto east = moos::GeoOf(o, 1000.0, 0.0);
  EXPECT_NEAR(east.lon_deg, 10.4 + 0.0200087, 2e-7);
  // The plane leaves the parallel: its point is dr = x^2 / (2 N cos phi) =
  // 1e6 / 5727084 = 0.174608 m farther from the axis at the same height
  // above the equator, which lowers the latitude by (dr / (N cos phi)) sin phi
  // cos phi = 6.09765e-8 x 0.400366 = 2.44130e-8 rad = 1.39876e-6 deg.
  EXPECT_NEAR(east.lat_deg, 63.4 - 1.39876e-6, 5e-9);
}

TEST(MoosMission, ErrorsNameTheFileTheLineAndTheValue) {
  EXPECT_EQ(ErrorOf("ServerPort = 70000\n"),
            "[roadtest.moos.101] m.moos:1: ServerPort = '70000' must be a port number 1..65535");
  EXPECT_EQ(ErrorOf("ServerPort = $(PORT)\n"),
            "[roadtest.moos.101] m.moos:1: 'ServerPort = $(PORT)' has an nsplug macro; give the "
            "bridge the expanded file");
  EXPECT_EQ(ErrorOf("\n#include plugs.moos\n"),
            "[roadtest.moos.101] m.moos:2: '#include plugs.moos' is an #include; give the bridge "
            "the expanded file");
  EXPECT_EQ(ErrorOf("ProcessConfig = ANTLER\n{\n  Run = pHelmIvP\n"),
            "[roadtest.moos.101] m.moos:1: ProcessConfig = antler has no closing '}'");
  EXPECT_EQ(ErrorOf("ProcessConfig = ANTLER\nRun = x\n"),
            "[roadtest.moos.101] m.moos:2: expected '{' after ProcessConfig, found 'Run = x'");
  EXPECT_EQ(ErrorOf("ServerPort = 9000\n"),
            "[roadtest.moos.101] m.moos:1: no ProcessConfig = ANTLER block: which apps make the "
            "vessel?");
  EXPECT_EQ(ErrorOf("ProcessConfig = ANTLER\n{\n  Run = MOOSDB\n}\n"),
            "[roadtest.moos.101] m.moos:4: the ANTLER block runs no pHelmIvP: the bridge answers "
            "with its DESIRED_*");
  EXPECT_EQ(
      ErrorOf("ProcessConfig = ANTLER\n{\n  Run = pHelmIvP @ NewConsole = false ~ helm2\n}\n"),
      "[roadtest.moos.101] m.moos:3: 'Run = pHelmIvP @ NewConsole = false ~ helm2' runs "
      "pHelmIvP under an alias (~), which the bridge does not support: give each app its "
      "own ProcessConfig block");
  EXPECT_EQ(ErrorOf("ProcessConfig = ANTLER\n{\n  Run = @ NewConsole = false\n}\n"),
            "[roadtest.moos.101] m.moos:3: 'Run = @ NewConsole = false' names no app to run");
  try {
    moos::LoadMission("/nonexistent/m.moos");
    ADD_FAILURE() << "no error";
  } catch (const roadtest::common::Error& e) {
    EXPECT_STREQ(e.what(), "[roadtest.moos.101] /nonexistent/m.moos: cannot read the mission file");
  }
}

TEST(MoosMission, TheBridgesBlockSetsItsOptionsAndBadValuesAreNamed) {
  // kMission's block: route_var and helm_quiet_s; the rest default.
  const moos::BridgeConfig c = moos::ConfigOf(moos::ParseMission(kMission, "m.moos"));
  EXPECT_EQ(c.route_var, "MY_ROUTE");
  EXPECT_EQ(c.helm_quiet_s, 5.0);
  EXPECT_EQ(c.contact_type, "ship");
  EXPECT_EQ(c.skip_apps, (std::vector<std::string>{"uSimMarine", "uSimMarineV22", "pMarinePID",
                                                   "pMarinePIDV22", "iM300"}));
  const auto with = [](const std::string& lines) {
    return moos::ParseMission(
        "ProcessConfig = ANTLER\n{\n  Run = pHelmIvP\n}\nProcessConfig = "
        "roadtest-moos-bridge\n{\n" +
            lines + "}\n",
        "b.moos");
  };
  EXPECT_EQ(moos::ConfigOf(with("  skip_apps = uSimMarineV22 , pLogger\n")).skip_apps,
            (std::vector<std::string>{"uSimMarineV22", "pLogger"}));
  EXPECT_TRUE(moos::ConfigOf(with("  skip_apps =\n")).skip_apps.empty());  // start every app
  try {
    moos::ConfigOf(with("  helm_quiet_s = soon\n"));
    ADD_FAILURE() << "no error";
  } catch (const roadtest::common::Error& e) {
    EXPECT_STREQ(e.what(),
                 "[roadtest.moos.101] b.moos: ProcessConfig = roadtest-moos-bridge: "
                 "helm_quiet_s = 'soon' must be a number >= 0.1");
  }
}

TEST(MoosMission, QuotesKeepADoubleSlashAndAreRemovedAsMoosRemovesThem) {
  const moos::Mission m = moos::ParseMission(
      "ProcessConfig = ANTLER\n{\n  Run = pHelmIvP\n}\nProcessConfig = roadtest-moos-bridge\n{\n"
      "  route_var = \"MY//ROUTE\"  // a comment after the quotes\n"
      "  contact_type = \"a b\"\n"
      "  deploy = DEPLOY=true // \"quoted in a comment\"\n"
      "}\n",
      "q.moos");
  // MOOS's CMOOSFileReader: the first "..." section loses its quotes, a //
  // inside it is text, the first // after it is the comment; a // before
  // the first quote is the comment as usual.
  EXPECT_EQ(m.bridge_config.at("route_var"), "MY//ROUTE");
  EXPECT_EQ(m.bridge_config.at("contact_type"), "a b");
  EXPECT_EQ(m.bridge_config.at("deploy"), "DEPLOY=true");
}

TEST(MoosMission, TheShippedMissionRunsTheHelmAndTheContactManager) {
  const moos::Mission m =
      moos::LoadMission(ROADTEST_SOURCE_DIR "/vessel_sdk/moos/mission/roadtest.moos");
  EXPECT_EQ(m.apps, (std::vector<std::string>{"pContactMgrV20", "pHelmIvP"}));
  EXPECT_EQ(m.bridge_config.at("route_var"), "WPT_UPDATE");
}

TEST(MoosMission, TheHelmsAvoidModesAreItsRule7Assessments) {
  using roadtest::vessel_sdk::AssessedRole;
  struct Case {
    const char* mode;
    bool risk;
    AssessedRole role;
  };
  for (const Case& c :
       {Case{"headon", true, AssessedRole::kHeadOn}, Case{"giveway", true, AssessedRole::kGiveWay},
        Case{"overtaking", true, AssessedRole::kGiveWay},  // Rule 13 keeps out
        Case{"standon", true, AssessedRole::kStandOn},
        Case{"standon_ot", true, AssessedRole::kStandOn},  // being overtaken
        Case{"cpa", true, AssessedRole::kNone},            // avoiding, no COLREGS role
        Case{"none", false, AssessedRole::kNone}, Case{"complete", false, AssessedRole::kNone},
        Case{"", false, AssessedRole::kNone}}) {
    const auto a = moos::ModeToAssessment("c1", c.mode);
    EXPECT_EQ(a.contact_id, "c1");
    EXPECT_EQ(a.risk_of_collision, c.risk) << c.mode;
    EXPECT_EQ(a.role, c.role) << c.mode;
  }
}

std::string Dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/moos-community-" + name;
  std::filesystem::remove_all(d);
  return d;
}

// Polls FirstExited for up to 5 s.
std::optional<std::string> AwaitExit(moos::Community& c) {
  for (int i = 0; i < 500; ++i) {
    if (auto e = c.FirstExited()) return e;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::nullopt;
}

TEST(MoosCommunity, AProcessThatEndsIsNamedWithItsStatusOrSignal) {
  moos::Community c(Dir("status"), "/bin");
  c.Start("sh", {"-c", "echo started; exit 3"});
  EXPECT_EQ(AwaitExit(c), "sh exited with status 3");
  // It ran in the community's folder with its output in <app>.log.
  std::ifstream log(c.dir() + "/sh.log");
  std::string line;
  std::getline(log, line);
  EXPECT_EQ(line, "started");

  moos::Community k(Dir("signal"), "/bin");
  k.Start("sleep", {"30"});
  EXPECT_EQ(k.FirstExited(), std::nullopt);  // still running
  EXPECT_EQ(k.StopAll(), (std::vector<std::string>{"sleep was killed by signal 15 (Terminated)"}));
  moos::Community s(Dir("kill"), "/bin");
  s.Start("sh", {"-c", "kill -9 $$"});
  EXPECT_EQ(AwaitExit(s), "sh was killed by signal 9 (Killed)");
}

TEST(MoosCommunity, AppsEndOnSigtermThoughTheBridgeBlocksIt) {
  // The bridge blocks SIGTERM in its threads (a watcher takes it); its apps
  // must not inherit that, or StopAll could only SIGKILL them after 2 s.
  sigset_t term, old;
  sigemptyset(&term);
  sigaddset(&term, SIGTERM);
  ASSERT_EQ(pthread_sigmask(SIG_BLOCK, &term, &old), 0);
  moos::Community c(Dir("blocked"), "/bin");
  c.Start("sleep", {"30"});
  EXPECT_EQ(c.StopAll(), (std::vector<std::string>{"sleep was killed by signal 15 (Terminated)"}));
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
}

TEST(MoosCommunity, AMissingExecutableIsAnErrorNamingIt) {
  moos::Community c(Dir("missing"), "/nonexistent-moos/bin");
  try {
    c.Start("pHelmIvP", {"mission.moos"});
    ADD_FAILURE() << "no error";
  } catch (const roadtest::common::Error& e) {
    EXPECT_EQ(e.id(), "roadtest.moos.102");
    EXPECT_NE(std::string(e.what()).find("/nonexistent-moos/bin/pHelmIvP is not an executable"),
              std::string::npos)
        << e.what();
  }
}

TEST(MoosCommunity, AFreeLocalPortIsAPortNumber) {
  const int p = moos::FreeLocalPort();
  EXPECT_GT(p, 0);
  EXPECT_LE(p, 65535);
}

}  // namespace
