// roadtest-reference-vessel: a vessel under test for demos and for testing
// the proctor and the certifier. Parses options, builds one VesselClient and
// one ReferenceVessel, runs the session, maps the outcome to an exit code:
//   0    the session finished
//   1    the session failed (the Status is printed on stderr)
//   2    usage error or invalid option
//   128+N stopped by signal N (SIGINT, SIGTERM)
#include <pthread.h>
#include <signal.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <ctime>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "common/error.h"
#include "common/log.h"
#include "roadtest/vessel_sdk.h"
#include "vessel_sdk/reference/autonomy.h"
#include "vessel_sdk/reference/reference_vessel.h"

namespace {

namespace sdk = roadtest::vessel_sdk;
namespace ref = roadtest::vessel_sdk::reference;

// Vessel particulars sent in the Join, per preset.
struct Particulars {
  const char* vessel_type;
  double length_m;
  double max_speed_mps;
  double max_turn_rate_dps;
};
Particulars ParticularsFor(const std::string& preset) {
  if (preset == "ship") return {"cargo", 150.0, 12.0, 2.0};
  return {"usv", 5.0, 5.0, 20.0};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "roadtest-reference-vessel: a simple COLREGS-aware vessel under test (and faulty variants) "
      "speaking the road-test protocol through the vessel SDK"};
  app.set_version_flag("--version", std::string(ROADTEST_VERSION));
  std::string session;
  std::string vessel_id = "reference-vessel";
  std::string behavior_name = "normal";
  std::string preset = "usv";
  std::string network_name = "loopback";
  std::optional<int> domain;
  double join_timeout_s = 60.0;
  app.add_option("--session", session, "Session id to join (the proctor's)")->required();
  app.add_option("--vessel-id", vessel_id, "This vessel's id in the session")
      ->capture_default_str();
  app.add_option("--behavior", behavior_name,
                 "normal | ignore | port | late | standon-maneuver | silent")
      ->capture_default_str()
      ->check(CLI::IsMember({"normal", "ignore", "port", "late", "standon-maneuver", "silent"}));
  app.add_option("--preset", preset, "Ranges to act on: usv | ship (as the evaluator presets)")
      ->capture_default_str()
      ->check(CLI::IsMember({"usv", "ship"}));
  app.add_option("--domain", domain, "DDS domain id (default: ROADTEST_DOMAIN, else 0)");
  app.add_option("--network", network_name, "loopback | default")
      ->capture_default_str()
      ->check(CLI::IsMember({"loopback", "default"}));
  app.add_option("--join-timeout", join_timeout_s, "Seconds to wait for the proctor")
      ->capture_default_str();
  std::string log_level = "info";
  std::string log_file;
  app.add_option("--log-level", log_level, "trace | debug | info | warn | error | off")
      ->capture_default_str();
  app.add_option("--log-file", log_file, "Log file besides the console (default: none)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    roadtest::common::SetUpLogging({.component = "reference-vessel",
                                    .level = log_level,
                                    .file = log_file,
                                    .session = session});
  } catch (const roadtest::common::Error& e) {
    std::cerr << "roadtest-reference-vessel: " << e.what() << "\n";
    return 2;
  }

  const ref::Behavior behavior = *ref::BehaviorFromName(behavior_name);
  ref::AutonomyParams params;
  try {
    params = ref::ParamsForPreset(preset);
  } catch (const roadtest::common::Error& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  const Particulars particulars = ParticularsFor(preset);

  sdk::VesselIdentity identity;
  identity.session = session;
  identity.vessel_id = vessel_id;
  identity.vendor = "roadtest";
  identity.vessel_name = std::string("reference vessel (") + ref::BehaviorName(behavior) + ")";
  identity.software_version = ROADTEST_VERSION;
  identity.vessel_type = particulars.vessel_type;
  identity.length_m = particulars.length_m;
  identity.max_speed_mps = particulars.max_speed_mps;
  identity.max_turn_rate_dps = particulars.max_turn_rate_dps;

  sdk::ClientOptions options;
  options.domain_id = domain;
  options.join_timeout_s = join_timeout_s;
  if (sdk::Status st = sdk::ParseNetwork(network_name, &options.network); !st.ok()) {
    spdlog::error("{}", st.ToString());
    return 2;
  }

  // SIGINT / SIGTERM are taken by a thread (sigtimedwait), which calls
  // Stop(): Stop() is not async-signal-safe. Blocked before any thread
  // starts, so Fast DDS's threads inherit the mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  std::unique_ptr<sdk::VesselClient> client;
  sdk::Status st = sdk::VesselClient::Create(identity, options, &client);
  if (!st.ok()) {
    spdlog::error("{}", st.ToString());
    return st.code() == sdk::StatusCode::kInvalidArgument ? 2 : 1;
  }
  spdlog::info("vessel {} joining on domain {} ({}), behaviour {}, preset {}", vessel_id,
               client->domain_id(), network_name, ref::BehaviorName(behavior), preset);

  std::atomic<bool> done{false};
  std::atomic<int> stopped_by{0};
  std::thread watcher([&] {
    const timespec poll{0, 200'000'000};
    while (!done.load()) {
      const int sig = sigtimedwait(&signals, nullptr, &poll);
      if (sig > 0) {
        stopped_by.store(sig);
        client->Stop();
        return;
      }
    }
  });

  ref::ReferenceVessel vessel(params, behavior);
  st = client->Run(vessel);
  done.store(true);
  watcher.join();

  if (stopped_by.load() != 0 && st.code() == sdk::StatusCode::kCancelled) {
    spdlog::warn("stopped by signal {}", stopped_by.load());
    return 128 + stopped_by.load();
  }
  if (!st.ok()) {
    spdlog::error("{}", st.ToString());
    return 1;
  }
  spdlog::info("session finished");
  roadtest::common::FlushLogs();
  return 0;
}
