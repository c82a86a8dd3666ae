// roadtest-moos-bridge: a MOOS-IvP vessel (pHelmIvP and the apps of a
// mission file) takes the road test as the vessel under test, through the
// vessel SDK (docs/vessel-sdk.md, "MOOS-IvP vessels"). Exit codes as every
// vessel program's (vessel_sdk/program/vessel_program.h); 2 also for a
// mission file the bridge cannot use.
//
// This executable links MOOS-IvP (GPLv3 / LGPLv3, ../shared/vendor/moos-ivp);
// nothing else in roadtest does.
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/error.h"
#include "common/log.h"
#include "roadtest/vessel_sdk.h"
#include "vessel_sdk/moos/moos_bridge.h"
#include "vessel_sdk/program/vessel_program.h"

namespace {

namespace sdk = roadtest::vessel_sdk;
namespace moos = roadtest::vessel_sdk::moos;

namespace program = roadtest::vessel_sdk::program;
using program::kExitFailed;
using program::kExitOk;
using program::kExitUsage;

struct Options {
  std::string mission;
  std::string moos_bin = ROADTEST_MOOS_BIN_DIR;  // the MOOS-IvP build CMake found
  std::string work_dir;
  int moos_port = 0;
  double startup_timeout_s = 30.0;
  program::CommonFlags common;  // --session, --domain, --network, --join-timeout, --log-*
  sdk::VesselIdentity identity;
};

void DeclareOptions(CLI::App* app, Options* o) {
  app->set_version_flag("--version", std::string(ROADTEST_VERSION));
  app->add_option("--mission", o->mission,
                  "MOOS mission file (plain, after nsplug) whose ANTLER block names the apps: "
                  "pHelmIvP and its contact manager; vessel_sdk/moos/mission/roadtest.moos is one")
      ->required();
  app->add_option("--moos-bin", o->moos_bin, "Folder of MOOSDB, pHelmIvP, ... (empty: PATH)")
      ->capture_default_str();
  app->add_option("--work-dir", o->work_dir,
                  "Folder for each scenario's mission copy and app logs (default: a new folder "
                  "under $TMPDIR)");
  app->add_option("--moos-port", o->moos_port,
                  "The community's ServerPort (0: a free port for each scenario)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  app->add_option("--startup-timeout-s", o->startup_timeout_s,
                  "Wall time for MOOSDB and pHelmIvP to come up in each scenario")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  program::DeclareCommonFlags(app, &o->common);
  sdk::VesselIdentity& id = o->identity;
  id.vessel_id = "moos-ivp";
  id.vendor = "MOOS-IvP";
  id.vessel_name = "pHelmIvP through roadtest-moos-bridge";
  id.length_m = 4.0;
  id.max_speed_mps = 5.0;
  id.max_turn_rate_dps = 20.0;
  app->add_option("--vessel-id", id.vessel_id, "This vessel's id")->capture_default_str();
  app->add_option("--vessel-name", id.vessel_name, "Shown in the dossier")->capture_default_str();
  app->add_option("--vessel-type", id.vessel_type, "usv, cargo, ...")->capture_default_str();
  app->add_option("--length-m", id.length_m, "Overall length, m")->capture_default_str();
  app->add_option("--max-speed-mps", id.max_speed_mps, "m/s")->capture_default_str();
  app->add_option("--max-turn-rate-dps", id.max_turn_rate_dps, "deg/s")->capture_default_str();
}

int Main(int argc, char** argv) {
  CLI::App app{"roadtest-moos-bridge: a MOOS-IvP vessel (pHelmIvP) takes the road test"};
  Options o;
  DeclareOptions(&app, &o);
  if (auto code = program::Parse(app, argc, argv)) return *code;
  if (int code = program::SetUpLogging("roadtest-moos-bridge", "moos-bridge", o.common);
      code != kExitOk)
    return code;
  std::unique_ptr<moos::MoosBridge> bridge;
  try {
    moos::Mission mission = moos::LoadMission(o.mission);
    if (o.work_dir.empty()) {
      const char* tmp = getenv("TMPDIR");
      std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/roadtest-moos-XXXXXX";
      if (!mkdtemp(templ.data()))
        throw roadtest::common::Error("moos.102", templ + ": cannot create the work folder");
      o.work_dir = templ;
    }
    o.work_dir = std::filesystem::absolute(o.work_dir).string();
    spdlog::info("mission {}: apps {}; work folder {}", o.mission, fmt::join(mission.apps, ", "),
                 o.work_dir);
    bridge = std::make_unique<moos::MoosBridge>(
        moos::BridgeOptions{.moos_bin = o.moos_bin,
                            .work_dir = o.work_dir,
                            .moos_port = o.moos_port,
                            .startup_timeout_s = o.startup_timeout_s},
        std::move(mission));
  } catch (const roadtest::common::Error& e) {
    spdlog::error("{}", e.what());
    return kExitUsage;
  }

  o.identity.session = o.common.session;
  o.identity.software_version = ROADTEST_VERSION;
  sdk::ClientOptions options;
  if (int code = program::ClientOptionsFrom(o.common, &options); code != kExitOk) return code;
  const sigset_t signals = program::BlockStopSignals();
  // MOOS writes to a closed MOOSDB socket when a community dies. (The
  // community's apps get both back: Community::Start.)
  signal(SIGPIPE, SIG_IGN);
  std::unique_ptr<sdk::VesselClient> client;
  if (int code = program::CreateClient(o.identity, options, &client); code != kExitOk) return code;
  const int code = program::RunUntilDone(client.get(), *bridge, signals);
  bridge.reset();  // stops the last community
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const std::exception& e) {  // a bug or exhausted memory: say so, never abort
    std::cerr << "roadtest-moos-bridge: internal error: " << e.what() << "\n";
    return kExitFailed;
  }
}
