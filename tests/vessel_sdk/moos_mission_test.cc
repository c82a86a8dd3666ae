// The MOOS-IvP bridge's mission handling and process control (no MOOS
// needed): which apps a mission's ANTLER block runs, the bridge's own block,
// the per-scenario copy with the time warp and port, the errors that name
// file, line and value, and how a community process's end is reported.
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
  EXPECT_EQ(ErrorOf("ProcessConfig = ANTLER\n{\n  Run = @ NewConsole = false\n}\n"),
            "[roadtest.moos.101] m.moos:3: 'Run = @ NewConsole = false' names no app to run");
  try {
    moos::LoadMission("/nonexistent/m.moos");
    ADD_FAILURE() << "no error";
  } catch (const roadtest::common::Error& e) {
    EXPECT_STREQ(e.what(), "[roadtest.moos.101] /nonexistent/m.moos: cannot read the mission file");
  }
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
  k.StopAll();                               // SIGTERM: ends at once
  moos::Community s(Dir("kill"), "/bin");
  s.Start("sh", {"-c", "kill -9 $$"});
  EXPECT_EQ(AwaitExit(s), "sh was killed by signal 9 (Killed)");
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
