// Tests of the real `roadtest` binary (tools/roadtest_main.cc,
// tools/evaluate_command.h): each test runs $ROADTEST_BIN/roadtest in a child
// process and confirms its exit code (0 evaluated, 2 bad input or usage, 3 no
// encounter), what it prints on stdout and stderr, and which output files it
// leaves behind.
//
// Fixtures are in tests/data/cli/ (make_fixtures.py writes the CSVs; the
// numbers of the head-on meeting are worked out there). Golden files pin the
// text report a certifier reads; regenerate them after an intended change with
//   ROADTEST_UPDATE_GOLDEN=1 ctest -R CliGolden
// and review the diff. The shared Kystverket AIS samples
// (../shared/data/ais/kystverket/) are skipped when absent.

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "evaluator/config.h"
#include "evaluator/encounter.h"
#include "evaluator/io/readers.h"

extern char** environ;

namespace roadtest::tools {
namespace {

namespace fs = std::filesystem;

std::string DataDir() { return std::string(ROADTEST_SOURCE_DIR) + "/tests/data/cli"; }
std::string DataPath(const std::string& name) { return DataDir() + "/" + name; }
std::string KystverketDir() {
  return std::string(ROADTEST_SOURCE_DIR) + "/../shared/data/ais/kystverket";
}

std::string RoadtestBinary() {
  const char* dir = std::getenv("ROADTEST_BIN");  // set by roadtest_test (RoadtestHelpers.cmake)
  return std::string(dir != nullptr && *dir != '\0' ? dir : ROADTEST_BINARY_DIR "/bin") +
         "/roadtest";
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

struct Result {
  int exit_code = -1;
  std::string out, err;
  long max_rss_kib = 0;  ///< the child's peak resident set size
};

// A fresh directory per test, removed afterwards; the pid keeps concurrent
// test processes (ctest -j, two build trees) apart.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / ("roadtest_cli_" + std::to_string(::getpid()) + "_" +
                                             info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string Temp(const std::string& name) const { return (dir_ / name).string(); }

  // Runs `roadtest ARGS...` with stdout/stderr captured in files of the test
  // directory (no pipes: nothing can dead-lock on a full pipe).
  Result Roadtest(const std::vector<std::string>& args) const {
    const std::string bin = RoadtestBinary();
    const std::string out_path = (dir_ / ".stdout").string(),
                      err_path = (dir_ / ".stderr").string();
    std::vector<std::string> argv_s{bin};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    argv.reserve(argv_s.size() + 1);
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    pid_t pid = 0;
    Result run;
    const int rc = posix_spawn(&pid, bin.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
      ADD_FAILURE() << "cannot start " << bin << ": " << std::strerror(rc);
      return run;
    }
    int status = 0;
    rusage usage{};
    if (::wait4(pid, &status, 0, &usage) != pid) {
      ADD_FAILURE() << "wait4 failed for " << bin;
      return run;
    }
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    run.max_rss_kib = usage.ru_maxrss;
    run.out = ReadFile(out_path);
    run.err = ReadFile(err_path);
    fs::remove(out_path);
    fs::remove(err_path);
    return run;
  }

  // Files in the test directory (outputs and leftovers such as *.tmp.*).
  std::vector<std::string> Listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

// ---------------------------------------------------------------- happy paths

TEST_F(CliTest, HeadOnFixtureExitsZeroAndReportsTheMeeting) {
  // head_on.csv: one meeting, both perspectives Rule 14 (make_fixtures.py).
  const Result r = Roadtest({"evaluate", DataPath("head_on.csv")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(Contains(r.out, "2 vessels, 1 encounter (2 perspectives, 2 with a rule)")) << r.out;
  EXPECT_TRUE(Contains(r.out, "vs bravo  head-on  detect 203.7 s at 5556 m")) << r.out;
  EXPECT_TRUE(Contains(r.out, "vs alpha  head-on  detect 203.7 s at 5556 m")) << r.out;
}

// `roadtest scenario check` (issue 14 item 5). The VUT at (0, 0) heading 000
// at 2 m/s; c1 placed for a CPA of 0 m in 150 s on the reciprocal course at
// the same speed: closing 4 m/s, start range 4 x 150 = 600 m, within R_detect
// (usv 300 m) at t = 300/4 = 75 s with 75 s to go -> head-on (Alg. 3).
std::string CheckSuite(const std::string& intended) {
  return R"({"schema": "roadtest.suite/1", "name": "check", "evaluation": {"preset": "usv"},
  "defaults": {"tick_s": 0.5, "time_limit_s": 600,
               "vessel": {"start": {"x_m": 0, "y_m": 0, "heading_deg": 0, "speed_mps": 2}}},
  "scenarios": [{"id": "meet", "contacts": [{"id": "c1", "intended_role": ")" +
         intended +
         R"(", "placement": {"cpa_m": 0, "tcpa_s": 150, "relative_course_deg": 180}}]}]})";
}

TEST_F(CliTest, ScenarioCheckPrintsCpaTcpaAndRoleAtDetection) {
  const std::string path = Temp("check.json");
  std::ofstream(path) << CheckSuite("head-on");
  const Result r = Roadtest({"scenario", "check", path});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out,
                       "c1: detected at t=75.0 s, 300 m; predicted CPA 0.0 m in 75.0 s; "
                       "role head-on (as intended)"))
      << r.out;
}

// The same meeting with a sailing vessel: Rule 14 is only between
// power-driven vessels, so Rule 18(a)(iv) makes the VUT give way.
TEST_F(CliTest, ScenarioCheckNamesTheRule18ClauseTowardAnotherKind) {
  const std::string path = Temp("check.json");
  std::string suite = CheckSuite("give-way");
  suite.replace(suite.find(R"("id": "c1",)"), 11, R"("id": "c1", "kind": "sailing",)");
  std::ofstream(path) << suite;
  const Result r = Roadtest({"scenario", "check", path});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out,
                       "c1: detected at t=75.0 s, 300 m; predicted CPA 0.0 m in 75.0 s; "
                       "role give-way toward a sailing vessel, Rule 18(a)(iv) (as intended)"))
      << r.out;
}

TEST_F(CliTest, ScenarioCheckExitsTwoNamingBothRolesWhenTheIntendedOneIsWrong) {
  const std::string path = Temp("check.json");
  std::ofstream(path) << CheckSuite("crossing-give-way");
  const Result r = Roadtest({"scenario", "check", path});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, path + ": scenario meet, contact c1: intended_role "
                                     "crossing-give-way but the geometry gives head-on"))
      << r.err;
  EXPECT_TRUE(Contains(r.err, "1 contact not in their intended role (exit 2)")) << r.err;
}

// `roadtest scenario import` (issue 14 item 4): a directory of DNV traffic
// situations prints the suite `run` would run; other JSON in it is named and
// skipped; a bad file exits 2 naming the file and the JSON path.
TEST_F(CliTest, ScenarioImportPrintsTheSuiteAndNamesSkippedFiles) {
  const fs::path dir(Temp("dnv"));
  fs::create_directories(dir);
  fs::copy_file(std::string(ROADTEST_SOURCE_DIR) + "/tests/data/dnv/traffic_situation_03.json",
                dir / "ts03.json");
  std::ofstream(dir / "encounter_settings.json") << R"({"situationLength": 30.0})";
  const Result r = Roadtest({"scenario", "import", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto suite = nlohmann::json::parse(r.out);
  EXPECT_EQ(suite["schema"], "roadtest.suite/1");
  EXPECT_EQ(suite["name"], "dnv");
  ASSERT_EQ(suite["scenarios"].size(), 1u);
  EXPECT_EQ(suite["scenarios"][0]["id"], "ts03");
  EXPECT_EQ(suite["scenarios"][0]["contacts"][0]["intended_role"], "crossing-stand-on");
  EXPECT_TRUE(Contains(r.err,
                       "encounter_settings.json: not a traffic situation (no ownShip), "
                       "skipped"))
      << r.err;
  // The same directory as a suite: `scenario list` names the scenario and role.
  const Result l = Roadtest({"scenario", "list", dir.string()});
  EXPECT_EQ(l.exit_code, 0) << l.err;
  EXPECT_TRUE(Contains(l.out, "dnv: 1 scenarios\n  ts03  target_ship_1=crossing-stand-on"))
      << l.out;
}

TEST_F(CliTest, ScenarioImportOfABadFileExitsTwoNamingTheJsonPath) {
  std::ifstream in(std::string(ROADTEST_SOURCE_DIR) + "/tests/data/dnv/traffic_situation_01.json");
  auto doc = nlohmann::json::parse(in);
  doc["targetShips"][0]["waypoints"][0]["position"]["lat"] = -91;
  const std::string path = Temp("bad.json");
  std::ofstream(path) << doc.dump();
  const Result r = Roadtest({"scenario", "import", path});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "[roadtest.scenario.621] " + path +
                       ": $.targetShips[0].waypoints[0].position.lat = -91 must be >= -90\n");
}

TEST_F(CliTest, NoEncounterExitsThree) {
  // far_apart.csv: 50 km apart on parallel courses, never within R_detect = 5556 m.
  const Result r = Roadtest({"evaluate", DataPath("far_apart.csv")});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, "roadtest evaluate: no encounter found: nothing to judge (exit 3)\n");
  EXPECT_TRUE(Contains(r.out, "2 vessels, 0 encounters")) << r.out;
}

TEST_F(CliTest, HelpExitsZeroAndMentionsEveryOption) {
  const Result r = Roadtest({"evaluate", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* option :
       {"FILE", "--help", "--format", "--config", "--preset", "--ships", "--json", "--csv", "-v",
        "--vessel", "--resample-s", "--print-config", "--threads"}) {
    SCOPED_TRACE(option);
    EXPECT_TRUE(Contains(r.out, option)) << r.out;
  }
  const Result top = Roadtest({"--help"});
  EXPECT_EQ(top.exit_code, 0) << top.err;
  EXPECT_TRUE(Contains(top.out, "evaluate")) << top.out;
  EXPECT_TRUE(Contains(top.out, "--version")) << top.out;
}

// `roadtest run --help` names the variables the vessel command gets and the
// network options (issue 14: a first road test, the vessel on its own computer).
TEST_F(CliTest, RunHelpNamesTheVesselVariablesAndTheNetworkOptions) {
  const Result r = Roadtest({"run", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* text : {"ROADTEST_SESSION", "ROADTEST_DOMAIN", "ROADTEST_NETWORK",
                           "ROADTEST_SECURITY", "ROADTEST_DISCOVERY_SERVER", "ROADTEST_PEERS",
                           "--network", "--peer", "--discovery-server-listen"}) {
    SCOPED_TRACE(text);
    EXPECT_TRUE(Contains(r.out, text)) << r.out;
  }
}

// Bad network values stop a command before anything starts (exit 2), naming
// the option or variable and the value.
TEST_F(CliTest, BadNetworkValuesAreUsageErrorsNamingTheValue) {
  const Result mode = Roadtest({"proctor", "--suite", "x.json", "--network", "lan"});
  EXPECT_EQ(mode.exit_code, 2);
  EXPECT_EQ(mode.err,
            "[roadtest.dds.104] --network = 'lan' must be loopback, default, udp or shm\n");
  const Result peer = Roadtest({"evaluator", "--session", "s", "--profile", "p", "--out", Temp("o"),
                                "--network", "udp", "--peer", "vessel-host"});
  EXPECT_EQ(peer.exit_code, 2);
  EXPECT_EQ(peer.err,
            "[roadtest.dds.104] --peer = 'vessel-host' must be IPv4 addresses separated by commas "
            "('vessel-host' is not one)\n");
  const Result loop =
      Roadtest({"proctor", "--suite", "x.json", "--discovery-server-listen", "127.0.0.1:11811"});
  EXPECT_EQ(loop.exit_code, 2);
  EXPECT_EQ(loop.err,
            "[roadtest.dds.104] peers and a discovery server need network udp (the network is "
            "loopback)\n");
}

// AIS without --ships: a ship register beside the input is named with the
// option that would use it; with --ships, the register used is named.
// `roadtest evaluate` is the lean binary (tools/roadtest_main.cc): while it
// waits to read its input (a FIFO nobody has opened yet), its address space
// holds no Fast DDS, OpenSSL, SQLite or cpp-httplib library.
TEST_F(CliTest, EvaluateMapsNoDdsOpenSslOrSqlite) {
  const std::string fifo = Temp("input.csv");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  const std::string bin = RoadtestBinary();
  std::vector<std::string> argv_s{bin, "evaluate", fifo};
  std::vector<char*> argv;
  argv.reserve(argv_s.size() + 1);
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, Temp(".stderr").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, bin.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  // Opening the FIFO for writing waits for the reader: from then on the
  // child is in main, its libraries all loaded.
  const int w = ::open(fifo.c_str(), O_WRONLY);
  ASSERT_GE(w, 0) << std::strerror(errno);
  const std::string maps = ReadFile("/proc/" + std::to_string(pid) + "/maps");
  ::close(w);  // an empty input: exit 2, "file is empty"
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_TRUE(Contains(ReadFile(Temp(".stderr")), "file is empty"));
  EXPECT_TRUE(Contains(maps, "libc.so")) << maps;  // the maps were read
  for (const char* lib :
       {"libfastrtps", "libfastcdr", "libssl", "libcrypto", "libsqlite3", "libcpp-httplib"})
    EXPECT_FALSE(Contains(maps, lib)) << lib << " is mapped:\n" << maps;
}

// Every command but evaluate runs in roadtest-full beside roadtest; without
// it, the error names the path and says what to do.
TEST_F(CliTest, CommandsOtherThanEvaluateNeedRoadtestFullBesideRoadtest) {
  const std::string alone = Temp("roadtest");
  fs::copy_file(RoadtestBinary(), alone);
  const std::string out = Temp(".out"), err = Temp(".err");
  const std::string cmd = alone + " scenario list x.json > " + out + " 2> " + err;
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string msg = ReadFile(err);
  EXPECT_TRUE(Contains(msg, "[roadtest.internal.901] " + Temp("roadtest-full") +
                                ": cannot start (No such file or directory)"))
      << msg;
  // With it (the build's), the same command line is handed over unchanged.
  const Result listed = Roadtest(
      {"scenario", "list", std::string(ROADTEST_SOURCE_DIR) + "/scenarios/canonical.json"});
  EXPECT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_TRUE(Contains(listed.out, "canonical: 15 scenarios")) << listed.out;
}

TEST_F(CliTest, AisReportNamesTheRegisterAndSuggestsOneBesideTheInput) {
  const std::string dir = std::string(ROADTEST_SOURCE_DIR) + "/tests/data";
  fs::copy_file(dir + "/ais_kystverket_gap.csv", Temp("day.csv"));
  fs::copy_file(dir + "/ais_ships.csv", Temp("full_shipdata.csv"));
  const Result r = Roadtest({"evaluate", Temp("day.csv")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out,
                       "no ship register (names, types and lengths as the AIS reports "
                       "give them)"))
      << r.out;
  EXPECT_TRUE(Contains(r.out, "hint: " + Temp("full_shipdata.csv") +
                                  " looks like a ship register (mmsi;imo;name;callsign;...); add "
                                  "--ships " +
                                  Temp("full_shipdata.csv")))
      << r.out;
  const Result with = Roadtest({"evaluate", Temp("day.csv"), "--ships", Temp("full_shipdata.csv")});
  EXPECT_EQ(with.exit_code, 0) << with.err;
  EXPECT_TRUE(Contains(with.out, ", ship register " + Temp("full_shipdata.csv") + "\n"))
      << with.out;
  EXPECT_FALSE(Contains(with.out, "hint:")) << with.out;
}

// `roadtest view` and the --view flags: every bad use exits 2 naming the
// value or the file, before anything is served or run.
TEST_F(CliTest, ViewErrorsNameTheOptionOrTheFile) {
  const Result none = Roadtest({"view"});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_EQ(none.err,
            "[roadtest.usage.413] view needs either RUN_DIR (a `roadtest run --out` folder) or "
            "--tracks FILE --evaluation JSON\n");
  const Result no_tracks = Roadtest({"view", "--evaluation", "e.json"});
  EXPECT_EQ(no_tracks.exit_code, 2);
  EXPECT_EQ(no_tracks.err,
            "[roadtest.usage.413] --evaluation e.json needs --tracks FILE (the tracks it was run "
            "on)\n");
  const Result missing = Roadtest({"view", Temp("no-run"), "--port", "0"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err,
            "[roadtest.view.803] " + Temp("no-run") + "/dossier.json: cannot read the file\n");
  const Result port = Roadtest(
      {"evaluator", "--session", "s", "--profile", "p", "--out", Temp("o"), "--view=http"});
  EXPECT_EQ(port.exit_code, 2);
  EXPECT_EQ(port.err, "[roadtest.usage.414] --view=http must be a TCP port in [0, 65535]\n");
  const Result linger = Roadtest({"run", "--suite", "s.json", "--vessel", "true", "--out",
                                  Temp("o"), "--view", "--view-linger", "-1"});
  EXPECT_EQ(linger.exit_code, 2);
  EXPECT_EQ(linger.err, "[roadtest.usage.412] --view-linger -1 must be >= 0 s\n");
  EXPECT_FALSE(fs::exists(Temp("o")));  // nothing was started or written
}

// `roadtest ca issue` issues a session's credentials ahead of the run, for a
// vessel on its own computer; without a CA it says where it looked.
TEST_F(CliTest, CaIssueWritesTheThreePartiesFolders) {
  const std::string ca = Temp("ca"), out = Temp("creds");
  const Result none = Roadtest({"ca", "issue", "--dir", ca, "--session", "s1", "--out", out});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_TRUE(Contains(none.err, "[roadtest.security.701]")) << none.err;
  ASSERT_EQ(Roadtest({"ca", "init", "--dir", ca}).exit_code, 0);
  const Result r = Roadtest({"ca", "issue", "--dir", ca, "--session", "s1", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* party : {"proctor", "evaluator", "vessel"})
    for (const char* file : {"cert.pem", "key.pem", "identity_ca.pem", "permissions_ca.pem",
                             "governance.p7s", "permissions.p7s"}) {
      SCOPED_TRACE(std::string(party) + "/" + file);
      EXPECT_TRUE(fs::is_regular_file(out + "/" + party + "/" + file));
    }
  EXPECT_TRUE(Contains(r.out, "set ROADTEST_SECURITY")) << r.out;
  const Result bad = Roadtest({"ca", "issue", "--dir", ca, "--session", "s*", "--out", out});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, "[roadtest.dds.101] session_id = 's*'")) << bad.err;
}

TEST_F(CliTest, PrintConfigPrintsJsonWithEverySection) {
  const Result r = Roadtest({"evaluate", "--print-config"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("preset"), "ship");
  for (const char* section : {"ranges_m", "encounter", "entry", "safety", "maneuver", "give_way",
                              "stand_on", "overtaking", "head_on", "crossing", "alerts"}) {
    SCOPED_TRACE(section);
    ASSERT_TRUE(j.contains(section));
    EXPECT_TRUE(j.at(section).is_object());
    EXPECT_FALSE(j.at(section).empty());
  }
  EXPECT_EQ(j.at("ranges_m").at("detect"), 5556.0);  // the ship preset's R_detect
  const Result usv = Roadtest({"evaluate", "--print-config", "--preset", "usv"});
  ASSERT_EQ(usv.exit_code, 0) << usv.err;
  EXPECT_EQ(nlohmann::json::parse(usv.out).at("preset"), "usv");
}

TEST_F(CliTest, VerbosePrintsPenaltySentences) {
  // Both vessels turned at 5312 m, after detection at 5556 m: a delayed-action
  // penalty with its sentence, printed only with -v.
  const Result quiet = Roadtest({"evaluate", DataPath("head_on.csv")});
  const Result verbose = Roadtest({"evaluate", "-v", DataPath("head_on.csv")});
  ASSERT_EQ(verbose.exit_code, 0) << verbose.err;
  const std::string sentence =
      "- delayed-action 5.6: first maneuvered at 5312 m (detected at 5556 m, CPA 3365 m): "
      "delayed-action penalty 5.6 %";
  EXPECT_TRUE(Contains(verbose.out, sentence)) << verbose.out;
  EXPECT_TRUE(Contains(verbose.out, "- head-on-pose")) << verbose.out;
  EXPECT_FALSE(Contains(quiet.out, "delayed-action")) << quiet.out;
}

TEST_F(CliTest, CsvHasHeaderAndOneRowPerEncounterAndPerspective) {
  const Result r = Roadtest({"evaluate", DataPath("head_on.csv"), "--csv", Temp("out.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = Lines(ReadFile(Temp("out.csv")));
  ASSERT_EQ(lines.size(), 3u);  // header + 1 encounter x 2 perspectives
  EXPECT_EQ(
      lines[0],
      "vessel,contact,meeting,rule,t_detect,r_detect,alpha_0,beta_0,t_cpa,r_cpa,alpha_cpa,beta_cpa,"
      "t_maneuver,"
      "r_maneuver,course_change_deg,v0,v_min,v_max,turns,safety,compliance,complete,penalties,"
      "max_gap,cpa_interpolated,cpa_estimate,kind,contact_kind,responsibility,conduct,"
      "conduct_penalties");
  // Reports every 1 s, no gap: max_gap 1 s, CPA neither interpolated nor estimated;
  // two power-driven vessels head-on; one early 40 deg turn: conduct 100 %, no penalty.
  EXPECT_TRUE(lines[1].ends_with(",1.000,false,false,power-driven,power-driven,Rule 14,100.000,"))
      << lines[1];
  EXPECT_EQ(lines[1].rfind("alpha,bravo,1,head-on,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("bravo,alpha,1,head-on,", 0), 0u) << lines[2];
  EXPECT_EQ(Listing(), std::vector<std::string>{"out.csv"});  // no temporary file left
}

TEST_F(CliTest, JsonHasSchemaAndRequiredKeysPerEncounter) {
  const Result r = Roadtest({"evaluate", DataPath("head_on.csv"), "--json", Temp("out.json")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(ReadFile(Temp("out.json")));
  EXPECT_EQ(j.at("schema"), "roadtest.evaluation/1");
  // A track CSV is exact input: the paper's thresholds, no persistence.
  EXPECT_EQ(j["config"]["maneuver"]["give_way_min_turn_deg"], 0.0);
  EXPECT_EQ(j["config"]["maneuver"]["persist_s"], 0.0);
  ASSERT_EQ(j.at("encounters").size(), 2u);
  for (const auto& e : j.at("encounters")) {
    for (const char* key : {"vessel",     "contact",
                            "rule",       "t_detect",
                            "r_detect",   "alpha_0",
                            "beta_0",     "t_cpa",
                            "r_cpa",      "alpha_cpa",
                            "beta_cpa",   "t_maneuver",
                            "r_maneuver", "course_change_deg",
                            "v0",         "v_min",
                            "v_max",      "safety",
                            "compliance", "penalties"}) {
      SCOPED_TRACE(key);
      EXPECT_TRUE(e.contains(key)) << e.dump(1);
    }
    EXPECT_EQ(e.at("rule"), "head-on");
    EXPECT_TRUE(e.at("penalties").is_array());
  }
}

TEST_F(CliTest, SharedKystverketSamplesEvaluate) {
  // The three real AIS extracts: each has at least one encounter, so exit 0;
  // every encounter line of the report reads "vs <mmsi>".
  if (!fs::is_directory(KystverketDir())) GTEST_SKIP() << KystverketDir() << " absent";
  int samples = 0;
  for (const auto& e : fs::directory_iterator(KystverketDir())) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".csv" || name == "full_shipdata.csv")
      continue;  // the register is not a log
    SCOPED_TRACE(name);
    ++samples;
    const Result r = Roadtest({"evaluate", e.path().string(), "--csv", Temp("out.csv")});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(Contains(r.out, "\n  vs ")) << r.out;
    EXPECT_TRUE(Contains(r.out, "time 0 = 20")) << r.out;  // AIS carries absolute time
    // "N encounter(s) (M perspective(s)": M CSV rows after the header.
    auto at = r.out.find(" encounters (");
    std::size_t skip = 13;
    if (at == std::string::npos) {
      at = r.out.find(" encounter (");
      skip = 12;
    }
    ASSERT_NE(at, std::string::npos) << r.out;
    int perspectives = 0;
    std::from_chars(r.out.data() + at + skip, r.out.data() + r.out.size(), perspectives);
    EXPECT_GT(perspectives, 0);
    EXPECT_EQ(Lines(ReadFile(Temp("out.csv"))).size(), static_cast<std::size_t>(perspectives) + 1);
  }
  if (samples == 0) GTEST_SKIP() << "no AIS samples in " << KystverketDir();
  EXPECT_EQ(samples, 3);
}

// ------------------------------------------------------------------ bad input

TEST_F(CliTest, MalformedRowNamesFileLineAndColumn) {
  WriteFile(Temp("bad.csv"),
            "time,id,x,y,heading,speed\n0,a,0,0,0,5\n0,b,0,1000,180,5\n1,a,0,5,0,abc\n");
  const Result r = Roadtest({"evaluate", Temp("bad.csv")});
  EXPECT_EQ(r.exit_code, 2);
  // Line 4, column 6 = the 'speed' field.
  EXPECT_EQ(r.err, "[roadtest.input.209] " + Temp("bad.csv") +
                       ":4:6: field 'speed' = 'abc' is not a number\n");
  EXPECT_EQ(r.out, "");
}

TEST_F(CliTest, EmptyFileExitsTwo) {
  WriteFile(Temp("empty.csv"), "");
  const Result r = Roadtest({"evaluate", Temp("empty.csv")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "[roadtest.input.202] " + Temp("empty.csv") + ": file is empty\n");
}

TEST_F(CliTest, BinaryFileExitsTwo) {
  WriteFile(Temp("data.bin"), std::string("time,id\0\x01\x02\xff", 11));
  const Result r = Roadtest({"evaluate", Temp("data.bin")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "[roadtest.input.203] " + Temp("data.bin") +
                       ": binary data (byte 0x00 at offset 7); expected a text log\n");
}

TEST_F(CliTest, ControlByteInAVesselIdPastTheSniffedHeadIsAnError) {
  // 300 clean rows (~5 KiB, past the 4 KiB binary sniff), then an id with a
  // NUL: input.217 naming line 302 (header = line 1), column 2 ('id').
  std::string text = "time,id,x,y,heading,speed\n";
  for (int t = 0; t < 300; ++t)
    text += std::to_string(t) + ",alpha,0," + std::to_string(5 * t) + ",0,5\n";
  text += std::string("0,o\0wn,100,0,0,5\n", 17);
  WriteFile(Temp("nul.csv"), text);
  const Result r = Roadtest({"evaluate", Temp("nul.csv"), "--csv", Temp("out.csv")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "[roadtest.input.217] " + Temp("nul.csv") +
                       ":302:2: field 'id' contains control byte 0x00; expected text (binary "
                       "data in the file?)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(Temp("out.csv")));

  // The same rows with the NUL in a number instead: not a number (input.209).
  text.resize(text.size() - 17);
  text += std::string("0,own,1\0000,0,0,5\n", 16);
  WriteFile(Temp("nul_number.csv"), text);
  const Result n = Roadtest({"evaluate", Temp("nul_number.csv")});
  EXPECT_EQ(n.exit_code, 2);
  EXPECT_TRUE(
      Contains(n.err, "[roadtest.input.209] " + Temp("nul_number.csv") + ":302:3: field 'x'"))
      << n.err;
}

TEST_F(CliTest, ShipRegisterWithoutAisInputIsAUsageError) {
  const Result r = Roadtest({"evaluate", DataPath("head_on.csv"), "--ships", Temp("ships.csv"),
                             "--json", Temp("out.json")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "[roadtest.usage.407] --ships " + Temp("ships.csv") +
                       ": a ship register applies to AIS input only, and no input file is AIS\n");
  EXPECT_FALSE(fs::exists(Temp("out.json")));
}

TEST_F(CliTest, OneSampleVesselIsNotEvaluated) {
  // b reports once, 100 m east of a: the engine meets the pair at t = 0, but
  // a vessel with one sample has no motion to judge. Its note says so, no
  // encounter is reported, and with nothing else to judge the exit code is 3.
  std::string text = "time,id,x,y,heading,speed\n0,b,100,0,0,5\n";
  for (int t = 0; t <= 100; ++t)
    text += std::to_string(t) + ",a,0," + std::to_string(5 * t) + ",0,5\n";
  WriteFile(Temp("lone.csv"), text);
  const Result r = Roadtest({"evaluate", Temp("lone.csv"), "--json", Temp("out.json")});
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_TRUE(Contains(r.out, "2 vessels, 0 encounters (0 perspectives")) << r.out;
  EXPECT_TRUE(Contains(r.out,
                       "vessel b (type unknown, length unknown)\n  note: one sample: not "
                       "evaluated\n"))
      << r.out;
  const auto doc = nlohmann::json::parse(ReadFile(Temp("out.json")));
  EXPECT_TRUE(doc["encounters"].empty());
  ASSERT_EQ(doc["vessels"].size(), 2u);
  for (const auto& v : doc["vessels"])
    EXPECT_EQ(v["samples"], v["id"] == "a" ? 101 : 1) << v.dump();
}

TEST_F(CliTest, VesselFilterCountsTheEncountersItKeeps) {
  // head_on.csv has one meeting; --vessel alpha keeps one of its two
  // perspectives: still 1 encounter (not 1/2 = 0), and the filter is recorded.
  const Result r = Roadtest(
      {"evaluate", DataPath("head_on.csv"), "--vessel", "alpha", "--json", Temp("out.json")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "1 vessel, 1 encounter (1 perspective, 1 with a rule)")) << r.out;
  const auto doc = nlohmann::json::parse(ReadFile(Temp("out.json")));
  EXPECT_EQ(doc["options"]["vessels"], nlohmann::json::array({"alpha"}));
  EXPECT_TRUE(doc["options"]["ais_resample_s"].is_null());  // no AIS input
  EXPECT_TRUE(doc["options"]["ships"].is_null());
}

TEST_F(CliTest, AisResamplingGridAndShipRegisterAreRecorded) {
  // The grid changes the results, so the JSON and the text report say which
  // one was used (tests/data/ais_marinecadastre.csv: two vessels).
  const std::string ais = std::string(ROADTEST_SOURCE_DIR) + "/tests/data/ais_marinecadastre.csv";
  const std::string ships = std::string(ROADTEST_SOURCE_DIR) + "/tests/data/ais_ships.csv";
  const Result r = Roadtest(
      {"evaluate", ais, "--resample-s", "5", "--ships", ships, "--json", Temp("out.json")});
  // 367000004 (moored) reports at t = 0 and 100 s: a gap beyond
  // encounter.max_gap_s (60 s) but bridged for AIS (encounter.ais_max_gap_s
  // = 600 s), so it and 367000001 (reports 0-40 s) are seen together over
  // 0-40 s: one encounter, exit 0 (before AIS gaps were bridged: t = 0
  // only, nothing to judge, exit 3). 367000002 has a single usable report:
  // its meetings with the other two are instants.
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out,
                       ": 2 encounters seen at a single instant only (a vessel with one "
                       "sample, or samples isolated by gaps > encounter.ais_max_gap_s = 600 s): "
                       "not evaluated\n"))
      << r.out;
  EXPECT_TRUE(Contains(r.out, "1 encounter (2 perspectives, 0 with a rule)")) << r.out;
  EXPECT_TRUE(Contains(r.out, "\nAIS reports resampled every 5.0 s, ship register " + ships + "\n"))
      << r.out;
  const auto doc = nlohmann::json::parse(ReadFile(Temp("out.json")));
  EXPECT_EQ(doc["options"]["ais_resample_s"], 5.0);
  EXPECT_EQ(doc["options"]["ships"], ships);
  // AIS input is measured above its noise floor (docs/ais-noise.md), and the
  // report's configuration shows the thresholds used: max(0, 5), max(2, 5),
  // max(3, 5) deg, max(0.2, 0.5) m/s, persist 30 s.
  const auto& m = doc["config"]["maneuver"];
  EXPECT_EQ(m["give_way_min_turn_deg"], 5.0);
  EXPECT_EQ(m["stand_on_min_turn_deg"], 5.0);
  EXPECT_EQ(m["turn_min_step_deg"], 5.0);
  EXPECT_EQ(m["min_speed_change_mps"], 0.5);
  EXPECT_EQ(m["persist_s"], 30.0);
}

TEST_F(CliTest, AisCpaInAGapIsInterpolatedInEveryReport) {
  // tests/data/ais_kystverket_gap.csv (docs/ais-samples.md): B is silent from
  // t = 1000 s to 1200 s and the CPA, 99.5 m at t = 1100 s, lies in that gap.
  // Bridged (encounter.ais_max_gap_s = 600 s), the text, CSV and JSON reports
  // all say so; before, the encounter ended at the gap at 1005 m.
  const std::string ais = std::string(ROADTEST_SOURCE_DIR) + "/tests/data/ais_kystverket_gap.csv";
  const Result r =
      Roadtest({"evaluate", ais, "-v", "--csv", Temp("out.csv"), "--json", Temp("out.json")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(
      r.out, "  CPA 1100.0 s (2020-01-01T00:18:20Z) 100 m (interpolated, max gap 200 s)  pose"))
      << r.out;
  EXPECT_TRUE(Contains(r.out, "      note: CPA interpolated: 222222222 sent no report for 200 s "))
      << r.out;
  const std::vector<std::string> lines = Lines(ReadFile(Temp("out.csv")));
  ASSERT_EQ(lines.size(), 3u);  // one encounter, two perspectives
  EXPECT_TRUE(Contains(lines[1], ",200.000,true,false,power-driven,power-driven,Rule 14,"))
      << lines[1];
  EXPECT_TRUE(Contains(lines[2], ",200.000,true,false,power-driven,power-driven,Rule 14,"))
      << lines[2];
  const auto doc = nlohmann::json::parse(ReadFile(Temp("out.json")));
  ASSERT_EQ(doc["encounters"].size(), 2u);
  for (const auto& e : doc["encounters"]) {
    EXPECT_EQ(e["max_gap_s"], 200.0);
    EXPECT_EQ(e["cpa_interpolated"], true);
    EXPECT_EQ(e["cpa_estimate"], false);
    EXPECT_NEAR(e["r_cpa"].get<double>(), 99.517, 0.3);
  }
  EXPECT_EQ(doc["config"]["encounter"]["ais_max_gap_s"], 600.0);
}

TEST_F(CliTest, SeveralAisFilesAreOneDataSet) {
  // Two vessels crossing at 10 kn (MarineCadastre layout, a report every 10 s
  // for 1200 s), split by time into two files, with the t = 600 s reports in
  // both (received twice). Evaluated together they must give exactly the
  // report of the whole file: one track per MMSI across the files, the same
  // time 0 and origin (the earliest report), the duplicate receptions dropped.
  const std::string header =
      "MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,VesselName,IMO,CallSign,VesselType,Status,"
      "Length,Width,Draft,Cargo,TransceiverClass\n";
  auto row = [](const char* mmsi, int t, double lat, double lon, int course) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "%s,2023-01-01T00:%02d:%02d,%.6f,%.6f,10.0,%d.0,%d,,,,70,0,,,,,A\n", mmsi, t / 60,
                  t % 60, lat, lon, course, course);
    return std::string(buf);
  };
  // 10 kn for 10 s = 51.44 m: 51.44 / 111320 deg of latitude, and
  // 51.44 / (111320 cos 40 deg) of longitude at 40 N.
  const double dlat = 51.44 / 111320.0, dlon = 51.44 / (111320.0 * std::cos(40.0 * M_PI / 180.0));
  std::string whole = header, first = header, second = header;
  for (int k = 0; k < 120; ++k) {
    const int t = 10 * k;
    const std::string rows = row("367000011", t, 40.0 + k * dlat, -70.0, 0) +
                             row("367000022", t, 40.04, -69.96 - k * dlon, 270);
    whole += rows;
    if (t <= 600) first += rows;
    if (t >= 600) second += rows;
  }
  WriteFile(Temp("whole.csv"), whole);
  WriteFile(Temp("first.csv"), first);
  WriteFile(Temp("second.csv"), second);
  const Result one = Roadtest({"evaluate", Temp("whole.csv"), "--csv", Temp("whole.out.csv")});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  // The second file first: the order of the files does not matter either.
  const Result two =
      Roadtest({"evaluate", Temp("second.csv"), Temp("first.csv"), "--csv", Temp("split.out.csv")});
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(ReadFile(Temp("split.out.csv")), ReadFile(Temp("whole.out.csv")));
  EXPECT_TRUE(Contains(two.out, "time 0 = 2023-01-01T00:00:00Z UTC")) << two.out;
  EXPECT_TRUE(Contains(two.out, "1 duplicate reception dropped")) << two.out;
  // Each file is in time order: the order of the files is not reported as
  // reports out of time order.
  EXPECT_FALSE(Contains(two.out, "out of time order")) << two.out;
  EXPECT_TRUE(Contains(one.out, "crossing-give-way")) << one.out;
}

TEST_F(CliTest, UnknownFormatExitsTwo) {
  const Result r = Roadtest({"evaluate", "--format", "xml", DataPath("head_on.csv")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "[roadtest.usage.403] --format xml must be auto, csv, ais or alog\n");
}

TEST_F(CliTest, ResamplingPeriodBelowATenthOfASecondIsAUsageError) {
  // --resample-s 1e-9 ran until memory was gone; 0 (keep every report) and
  // 0.1 to encounter.max_gap_s (60 s by default) are accepted.
  const std::string ais = std::string(ROADTEST_SOURCE_DIR) + "/tests/data/ais_marinecadastre.csv";
  const Result r = Roadtest({"evaluate", ais, "--resample-s", "1e-9"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "[roadtest.usage.404] --resample-s 1e-09 must be 0 (keep every report) or within "
            "[0.1, encounter.max_gap_s = 60]\n");
  EXPECT_NE(Roadtest({"evaluate", ais, "--resample-s", "0.1"}).exit_code, 2);
  EXPECT_NE(Roadtest({"evaluate", ais, "--resample-s", "0"}).exit_code, 2);
}

TEST_F(CliTest, ThreadCountOutOfRangeIsAUsageError) {
  for (const char* n : {"-1", "257"}) {
    const Result r = Roadtest({"evaluate", "--threads", n, DataPath("head_on.csv")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, std::string("[roadtest.usage.415] --threads ") + n +
                         " must be within [1, 256] (or 0: every core)\n");
  }
  EXPECT_EQ(Roadtest({"evaluate", "--threads", "two", DataPath("head_on.csv")}).exit_code, 2);
}

// --threads changes no byte of any report: the text, the JSON and the CSV of
// the bundled demo log (streamed) and of real AIS (loaded whole) are the same
// with 1, 2 and 3 threads (tests/io/threads_test.cc compares the results on
// dense traffic).
TEST_F(CliTest, ReportsAreTheSameForEveryThreadCount) {
  std::vector<std::vector<std::string>> inputs{
      {std::string(ROADTEST_SOURCE_DIR) + "/scenarios/data/canonical-encounters.csv"}};
  if (fs::exists(KystverketDir()))
    inputs.push_back({KystverketDir() + "/2020-01-01_1324_E4BG1.csv", "--ships",
                      KystverketDir() + "/full_shipdata.csv"});
  for (const auto& input : inputs) {
    SCOPED_TRACE(input[0]);
    std::string text, json, csv;
    for (const char* threads : {"1", "2", "3"}) {
      std::vector<std::string> args{"evaluate"};
      args.insert(args.end(), input.begin(), input.end());
      args.insert(args.end(), {"-v", "--threads", threads, "--json", Temp("out.json"), "--csv",
                               Temp("out.csv")});
      const Result r = Roadtest(args);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      if (text.empty()) {
        text = r.out;
        json = ReadFile(Temp("out.json"));
        csv = ReadFile(Temp("out.csv"));
        EXPECT_GT(Lines(csv).size(), 2u);  // header and encounters
        continue;
      }
      EXPECT_EQ(r.out, text) << "threads " << threads;
      EXPECT_EQ(ReadFile(Temp("out.json")), json) << "threads " << threads;
      EXPECT_EQ(ReadFile(Temp("out.csv")), csv) << "threads " << threads;
    }
  }
}

// Recorded data in fog: a configured visibility makes the head-on pair of
// head_on.csv (both at 6 m/s, alpha turning 40 deg to starboard at 224 s) a
// Rule 19 encounter. Safe speed sqrt(0.02 x 1000) = 4.472 m/s, the limit
// down to it from 6 m/s at detection (203.7 s) by 280 s; 6 m/s after that,
// full penalty at 1.5 x 4.472: 50 x (6 - 4.472) / (0.5 x 4.472) = 34.2 %;
// delay 50 x (5556 - 5312) / (5556 - 3365) = 5.6 %; compliance
// 100 x 0.658 x 0.944 = 62.1 %.
TEST_F(CliTest, AConfiguredVisibilityScoresRecordedDataUnderRule19) {
  WriteFile(Temp("fog.json"), R"({"restricted_visibility": {"visibility_m": 1000}})");
  const Result r = Roadtest({"evaluate", "--config", Temp("fog.json"), DataPath("head_on.csv"),
                             "--json", Temp("fog-out.json")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(ReadFile(Temp("fog-out.json")));
  const nlohmann::json& e = j.at("encounters").at(0);
  EXPECT_EQ(e.at("rule"), "restricted-visibility");
  EXPECT_EQ(e.at("responsibility"), "Rule 19");
  EXPECT_NEAR(e.at("compliance").get<double>(), 62.1, 0.1);
  std::map<std::string, double> pen;
  for (const auto& p : e.at("penalties")) pen[p.at("id")] = p.at("value").get<double>();
  EXPECT_NEAR(pen.at("safe-speed-19b"), 34.17, 0.02);
  EXPECT_NEAR(pen.at("delayed-action"), 5.57, 0.01);
  EXPECT_EQ(pen.count("rule-19"), 1u);
  // Without the visibility the same file is Rule 14.
  const Result clear =
      Roadtest({"evaluate", DataPath("head_on.csv"), "--json", Temp("clear.json")});
  EXPECT_EQ(nlohmann::json::parse(ReadFile(Temp("clear.json"))).at("encounters").at(0).at("rule"),
            "head-on");
}

TEST_F(CliTest, UnknownConfigKeyIsNamed) {
  WriteFile(Temp("eval.json"), R"({"encounter": {"step_s": 1, "bogus_key": 3}})");
  const Result r = Roadtest({"evaluate", "--config", Temp("eval.json"), DataPath("head_on.csv")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "[roadtest.config.101] " + Temp("eval.json") +
                       ": unknown key encounter.bogus_key (value 3)\n");
}

TEST_F(CliTest, UnknownOptionAndMissingFileAreUsageErrors) {
  EXPECT_EQ(Roadtest({"evaluate", "--bogus", "x"}).exit_code, 2);
  const Result none = Roadtest({"evaluate"});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_EQ(none.err,
            "[roadtest.usage.402] evaluate needs at least one FILE (or --print-config)\n");
  const Result missing = Roadtest({"evaluate", Temp("missing.csv")});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(Contains(missing.err, "[roadtest.input.201] " + Temp("missing.csv"))) << missing.err;
}

TEST_F(CliTest, FailingRunsLeaveNoOutputFiles) {
  // Every failure, early (usage, config, sniffing) or late (a bad row after
  // 2000 good ones, mid-stream): exit 2, and neither --json nor --csv path
  // exists afterwards, nor any temporary file beside them.
  std::string late = "time,id,x,y,heading,speed\n";
  for (int t = 0; t < 1000; ++t)
    late += std::to_string(t) + ",a,0," + std::to_string(5 * t) + ",0,5\n" + std::to_string(t) +
            ",b,0," + std::to_string(8000 - 5 * t) + ",180,5\n";
  late += "1000,a,0,5000,0,-5\n";
  WriteFile(Temp("late.csv"), late);
  WriteFile(Temp("empty.csv"), "");
  WriteFile(Temp("data.bin"), std::string("\0\0\0\0", 4));
  WriteFile(Temp("eval.json"), R"({"bogus": 1})");
  struct Case {
    const char* name;
    std::vector<std::string> args;
  };
  const std::vector<Case> cases = {
      {"late bad row", {Temp("late.csv")}},
      {"empty file", {Temp("empty.csv")}},
      {"binary file", {Temp("data.bin")}},
      {"unknown format", {"--format", "xml", DataPath("head_on.csv")}},
      {"unknown config key", {"--config", Temp("eval.json"), DataPath("head_on.csv")}},
      {"missing input", {Temp("missing.csv")}},
  };
  const std::vector<std::string> inputs = {"data.bin", "empty.csv", "eval.json", "late.csv"};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    std::vector<std::string> args{"evaluate"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    args.insert(args.end(), {"--json", Temp("out.json"), "--csv", Temp("out.csv")});
    const Result r = Roadtest(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(Listing(), inputs);
  }
  EXPECT_TRUE(Contains(Roadtest({"evaluate", Temp("late.csv")}).err,
                       "late.csv:2002:6: field 'speed' = '-5'"));
}

// A run that fails writing its second output (the JSON, into a missing
// directory) after the first (the CSV) was written: exit 2, the CSV is
// removed again, and the text report is not printed either.
TEST_F(CliTest, FailedSecondOutputLeavesNoFirstOutput) {
  const Result r = Roadtest({"evaluate", DataPath("head_on.csv"), "--csv", Temp("out.csv"),
                             "--json", Temp("no/such/dir/out.json")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "[roadtest.output.301]")) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(Listing().empty()) << "left behind: " << Listing().front();
}

TEST_F(CliTest, FailedSecondOutputKeepsTheEarlierFirstOutput) {
  // out.csv is a previous run's report: the failed JSON write must leave it
  // as it was (both outputs are staged before either replaces its target).
  WriteFile(Temp("out.csv"), "previous report\n");
  const Result r = Roadtest({"evaluate", DataPath("head_on.csv"), "--csv", Temp("out.csv"),
                             "--json", Temp("no/such/dir/out.json")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(ReadFile(Temp("out.csv")), "previous report\n");
  EXPECT_EQ(Listing(), std::vector<std::string>{"out.csv"});  // no staged file left
}

// Outputs are staged as PATH.tmp.PID and renamed over PATH, which would
// replace a special file by a regular one: as root, `--csv /dev/null` once
// replaced the /dev/null device (while measuring docs/performance.md). Special
// files are written through instead. Tested on a FIFO in the test directory,
// never on /dev/null.
TEST_F(CliTest, CsvToSpecialFileWritesThroughIt) {
  const std::string fifo = Temp("out.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  // Reader first, non-blocking: the child's open for writing then succeeds and
  // its few hundred bytes fit in the pipe buffer, so nothing can hang.
  const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(fd, 0) << std::strerror(errno);
  const Result r = Roadtest({"evaluate", DataPath("head_on.csv"), "--csv", fifo});
  std::string got(4096, '\0');
  const ssize_t n = ::read(fd, got.data(), got.size());
  ::close(fd);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_fifo(fifo)) << "the FIFO was replaced by a regular file";
  got.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  EXPECT_EQ(got.rfind("vessel,contact,meeting,rule,", 0), 0u) << got;
}

// ------------------------------------------------------------------- golden

// The text report as a certifier reads it, pinned byte for byte.
void ExpectGolden(const std::string& actual, const std::string& golden_name) {
  const std::string path = DataPath(golden_name);
  const char* update = std::getenv("ROADTEST_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    WriteFile(path, actual);
    std::cout << "updated " << path << "\n";
    return;
  }
  ASSERT_TRUE(fs::exists(path)) << path
                                << " missing; run with ROADTEST_UPDATE_GOLDEN=1 to create it";
  EXPECT_EQ(actual, ReadFile(path))
      << "text report differs from " << path
      << "; if intended, rerun with ROADTEST_UPDATE_GOLDEN=1 and review the diff";
}

TEST_F(CliTest, GoldenTextReportHeadOn) {
  const Result r = Roadtest({"evaluate", DataPath("head_on.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectGolden(r.out, "head_on.txt");
}

TEST_F(CliTest, GoldenTextReportHeadOnVerbose) {
  const Result r = Roadtest({"evaluate", "-v", DataPath("head_on.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectGolden(r.out, "head_on_v.txt");
}

// ---------------------------------------------------------------- streaming

// 200 vessels for `ticks` s at 1 s, in pairs 20 km apart: in each pair one
// vessel heads north from y = 0, the other south from y = 40 km, 1 km to the
// east, both at 5 m/s, so each pair meets once (CPA 1 km at t = 4000 s) and
// pairs never see each other. Rows sorted by time, then id.
std::string WriteLanes(const std::string& path, int ticks) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  std::string buf = "time,id,x,y,heading,speed\n";
  char num[32];
  auto append = [&](long v) { buf.append(num, std::to_chars(num, num + sizeof num, v).ptr); };
  for (int t = 0; t < ticks; ++t) {
    for (int i = 0; i < 200; ++i) {
      const long lane_x = 20000L * (i / 2);
      const bool north = i % 2 == 0;
      append(t);
      buf += ",v";
      append(1000 + i);
      buf += ',';
      append(north ? lane_x : lane_x + 1000);
      buf += ',';
      append(north ? 5L * t : 40000L - 5L * t);
      buf += north ? ",0,5\n" : ",180,5\n";
    }
    if (buf.size() > (1u << 20)) {
      out << buf;
      buf.clear();
    }
  }
  out << buf;
  return path;
}

// Head-on of A (0, -5000 + 5 t) north and B (100, 5000 - 5 t) south at 1 Hz for
// t = 0..1999 s (4000 rows, A then B at each time): CPA 100 m at t = 1000 s. With
// `delay_b`, B's row of t = 509 is written after A's row of t = 515.
std::string WriteHeadOnRows(const std::string& path, bool delay_b) {
  std::vector<std::pair<double, std::string>> rows;  // (sort time, line)
  for (int t = 0; t < 2000; ++t) {
    rows.emplace_back(t, std::to_string(t) + ",A,0," + std::to_string(-5000 + 5 * t) + ",0,5");
    const double at = delay_b && t == 509 ? 515.5 : t + 0.1;
    rows.emplace_back(at, std::to_string(t) + ",B,100," + std::to_string(5000 - 5 * t) + ",180,5");
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << "time,id,x,y,heading,speed\n";
  for (const auto& r : rows) out << r.second << '\n';
  return path;
}

TEST_F(CliTest, RowsLateAcrossVesselsStreamWithTheSameResults) {
  // Confirms the two streaming passes: a time-sorted file streams with prompt frames.
  // In the other file the first pass advances at its 1024th row, A's row of t = 512
  // (rows 1..1018 are t = 0..508, then A509 A510 B510 A511 B511 A512), promising that
  // nothing earlier follows; B's row of 509 comes after A515 and breaks the promise, so
  // the file is streamed again with frames max_gap_s behind, where that row is only one
  // out of order for B. Both give the same encounters, field for field, and neither is
  // loaded whole. By hand: CPA at t = 1000 s, r_cpa = 100 m.
  const Result sorted = Roadtest(
      {"evaluate", WriteHeadOnRows(Temp("sorted.csv"), false), "--json", Temp("sorted.json")});
  const Result late =
      Roadtest({"evaluate", WriteHeadOnRows(Temp("late.csv"), true), "--json", Temp("late.json")});
  ASSERT_EQ(sorted.exit_code, 0) << sorted.err;
  ASSERT_EQ(late.exit_code, 0) << late.err;
  const nlohmann::json a = nlohmann::json::parse(ReadFile(Temp("sorted.json")));
  const nlohmann::json b = nlohmann::json::parse(ReadFile(Temp("late.json")));
  ASSERT_EQ(a.at("encounters").size(), 2u);
  EXPECT_EQ(a.at("encounters"), b.at("encounters"));
  EXPECT_NEAR(a.at("encounters")[0].at("t_cpa").get<double>(), 1000.0, 1e-6);
  EXPECT_NEAR(a.at("encounters")[0].at("r_cpa").get<double>(), 100.0, 1e-6);
  EXPECT_EQ(late.out.find("loaded whole"), std::string::npos) << late.out;
  EXPECT_EQ(late.err.find("loaded whole"), std::string::npos) << late.err;
  EXPECT_EQ(a.at("warnings"), nlohmann::json::array());
  EXPECT_EQ(b.at("warnings"),
            nlohmann::json::array({Temp("late.csv") + ": 1 row out of time order, sorted"}));
}

TEST_F(CliTest, LargeInputStreamsInBoundedMemory) {
  // The "2 GB file" case without a 2 GB file: 2e6 rows (~45 MB) stream
  // through TrackCsvReader -> EncounterEngine. Holding them all would take
  // > 2e6 x sizeof(State) = 144 MB; the engine holds per vessel only the
  // samples since the older of (analysed frame - 64 s trim period - 60 s
  // max_gap lag) and its active encounter's t_detect. Each pair's encounter
  // lasts from range 5556 m (t = 3445 s) until past CPA and beyond 6056 m
  // (t = 4596 s), so about 200 x (1151 + 130) = 256200 samples are held at most (measured:
  // 243288).
  const std::string path = WriteLanes(Temp("lanes.csv"), 10000);

  // Library: the engine's own count of held samples.
  evaluator::io::TrackCsvReader reader(path);
  std::size_t results = 0;
  evaluator::EncounterEngine engine(evaluator::Preset("ship"),
                                    [&](evaluator::EncounterResult&&) { ++results; });
  evaluator::io::Row row;
  std::size_t n = 0;
  while (reader.Next(&row)) {
    engine.Add(evaluator::VesselInfo{.id = row.vessel_id}, row.state);
    if ((++n & 1023) == 0) engine.AdvanceTo(row.state.t_s);
  }
  engine.Finish();
  EXPECT_EQ(n, 2'000'000u);
  EXPECT_EQ(results, 200u);  // 100 meetings x 2 perspectives
  EXPECT_LE(engine.stats().peak_samples,
            400'000u);  // the estimate with 50 % slack, 20 % of the rows
  RecordProperty("peak_samples", std::to_string(engine.stats().peak_samples));

  // The binary: peak RSS of the child, far below what loading whole would need.
  const Result r = Roadtest({"evaluate", path, "--csv", Temp("out.csv")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Lines(ReadFile(Temp("out.csv"))).size(), 201u);
#if !defined(__SANITIZE_ADDRESS__)
  // (Under AddressSanitizer its shadow memory and quarantine add tens of MiB;
  // the plain build checks the bound.)
  EXPECT_LT(r.max_rss_kib, 96 * 1024) << "peak RSS " << r.max_rss_kib << " KiB";
#endif
  RecordProperty("peak_rss_kib", std::to_string(r.max_rss_kib));
}

}  // namespace
}  // namespace roadtest::tools
