// roadtest-reference-vessel: a vessel under test for demos and for testing
// the proctor and the certifier. Parses options, builds one VesselClient and
// one ReferenceVessel, runs the session, maps the outcome to an exit code:
//   0    the session finished
//   1    the session failed (the Status is printed on stderr)
//   2    usage error or invalid option
//   128+N stopped by signal N (SIGINT, SIGTERM)
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <ctime>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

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

// Exit codes (the list at the top of this file).
constexpr int kExitOk = 0;            // the session finished (or --help / --version)
constexpr int kExitFailed = 1;        // the session failed (the Status is logged)
constexpr int kExitUsage = 2;         // usage error or invalid option
constexpr int kExitSignalBase = 128;  // + the signal's number, as shells report a signal's death

// How often the signal watcher looks whether the session has ended: the delay it adds to the
// exit after Run() returns.
constexpr timespec kSignalPoll{0, 200'000'000};  // 0.2 s

// The command-line options, with their defaults.
struct Options {
  std::string session;
  std::string vessel_id = "reference-vessel";
  std::string behavior_name = "normal";
  std::string preset = "usv";
  std::optional<std::string> network_name;  // unset: ROADTEST_NETWORK, else loopback
  std::optional<int> domain;
  double join_timeout_s = 60.0;  // seconds to wait for the proctor (--join-timeout)
  std::string log_level = "info";
  std::string log_file;
};

// Declares every option of `app`, each parsed into its field of `o`.
void DeclareOptions(CLI::App* app, Options* o) {
  app->set_version_flag("--version", std::string(ROADTEST_VERSION));
  app->add_option("--session", o->session,
                  "Session id to join (the proctor's; default ROADTEST_SESSION, which roadtest "
                  "run sets)");
  app->add_option("--vessel-id", o->vessel_id, "This vessel's id in the session")
      ->capture_default_str();
  app->add_option("--behavior", o->behavior_name,
                  "normal | ignore | port | late | standon-maneuver | silent | ignore-rule-18 | "
                  "ignore-rule-19 | resume-early | misreport-risk | no-risk-report")
      ->capture_default_str()
      ->check(CLI::IsMember({"normal", "ignore", "port", "late", "standon-maneuver", "silent",
                             "ignore-rule-18", "ignore-rule-19", "resume-early", "misreport-risk",
                             "no-risk-report"}));
  app->add_option("--preset", o->preset, "Ranges to act on: usv | ship (as the evaluator presets)")
      ->capture_default_str()
      ->check(CLI::IsMember({"usv", "ship"}));
  app->add_option("--domain", o->domain, "DDS domain id (default: ROADTEST_DOMAIN, else 0)");
  app->add_option(
         "--network", o->network_name,
         "loopback | default | udp | shm (default: ROADTEST_NETWORK, else loopback; with udp "
         "also ROADTEST_PEERS and ROADTEST_DISCOVERY_SERVER, docs/dds.md)")
      ->check(CLI::IsMember({"loopback", "default", "udp", "shm"}));
  app->add_option("--join-timeout", o->join_timeout_s, "Seconds to wait for the proctor")
      ->capture_default_str();
  app->add_option("--log-level", o->log_level, "trace | debug | info | warn | error | off")
      ->capture_default_str();
  app->add_option("--log-file", o->log_file, "Log file besides the console (default: none)");
}

// The identity sent in the Join: the options' ids, the behaviour in the name, and the
// particulars of the preset.
sdk::VesselIdentity IdentityFor(const Options& o, ref::Behavior behavior) {
  const Particulars particulars = ParticularsFor(o.preset);
  sdk::VesselIdentity identity;
  identity.session = o.session;
  identity.vessel_id = o.vessel_id;
  identity.vendor = "roadtest";
  identity.vessel_name = std::string("reference vessel (") + ref::BehaviorName(behavior) + ")";
  identity.software_version = ROADTEST_VERSION;
  identity.vessel_type = particulars.vessel_type;
  identity.length_m = particulars.length_m;
  identity.max_speed_mps = particulars.max_speed_mps;
  identity.max_turn_rate_dps = particulars.max_turn_rate_dps;
  return identity;
}

// SIGINT / SIGTERM are taken by a thread (sigtimedwait), which calls
// Stop(): Stop() is not async-signal-safe. Blocked before any thread
// starts, so Fast DDS's threads inherit the mask.
sigset_t BlockStopSignals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

// How the session ended: Run()'s status, and the signal that stopped it (0: none).
struct RunOutcome {
  sdk::Status status;
  int stopped_by = 0;
};

// Runs the session with the reference vessel while a thread waits for `signals` and stops the
// client on the first one.
RunOutcome RunWithSignalWatcher(sdk::VesselClient* client, const sigset_t& signals,
                                const ref::AutonomyParams& params, ref::Behavior behavior) {
  std::atomic<bool> done{false};
  std::atomic<int> stopped_by{0};
  std::thread watcher([&] {
    while (!done.load()) {
      const int sig = sigtimedwait(&signals, nullptr, &kSignalPoll);
      if (sig > 0) {
        stopped_by.store(sig);
        client->Stop();
        return;
      }
    }
  });

  ref::ReferenceVessel vessel(params, behavior);
  RunOutcome outcome;
  outcome.status = client->Run(vessel);
  done.store(true);
  watcher.join();
  outcome.stopped_by = stopped_by.load();
  return outcome;
}

// The exit code of a session that ran, logging how it ended.
int ExitCodeOf(const RunOutcome& outcome) {
  const sdk::Status& st = outcome.status;
  if (outcome.stopped_by != 0 && st.code() == sdk::StatusCode::kCancelled) {
    spdlog::warn("stopped by signal {}", outcome.stopped_by);
    return kExitSignalBase + outcome.stopped_by;
  }
  if (!st.ok()) {
    spdlog::error("{}", st.ToString());
    return kExitFailed;
  }
  spdlog::info("session finished");
  roadtest::common::FlushLogs();
  return kExitOk;
}

int Main(int argc, char** argv) {
  CLI::App app{
      "roadtest-reference-vessel: a simple COLREGS-aware vessel under test (and faulty variants) "
      "speaking the road-test protocol through the vessel SDK"};
  Options o;
  DeclareOptions(&app, &o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  try {
    roadtest::common::SetUpLogging({.component = "reference-vessel",
                                    .level = o.log_level,
                                    .file = o.log_file,
                                    .session = o.session});
  } catch (const roadtest::common::Error& e) {
    std::cerr << "roadtest-reference-vessel: " << e.what() << "\n";
    return kExitUsage;
  }

  const ref::Behavior behavior = *ref::BehaviorFromName(o.behavior_name);
  ref::AutonomyParams params;
  try {
    params = ref::ParamsForPreset(o.preset);
  } catch (const roadtest::common::Error& e) {
    spdlog::error("{}", e.what());
    return kExitUsage;
  }
  const sdk::VesselIdentity identity = IdentityFor(o, behavior);

  sdk::ClientOptions options;
  options.domain_id = o.domain;
  options.join_timeout_s = o.join_timeout_s;
  if (o.network_name) {
    sdk::Network network = sdk::Network::kLoopback;
    if (sdk::Status st = sdk::ParseNetwork(*o.network_name, &network); !st.ok()) {
      spdlog::error("{}", st.ToString());
      return kExitUsage;
    }
    options.network = network;
  }

  const sigset_t signals = BlockStopSignals();
  std::unique_ptr<sdk::VesselClient> client;
  if (sdk::Status st = sdk::VesselClient::Create(identity, options, &client); !st.ok()) {
    spdlog::error("{}", st.ToString());
    return st.code() == sdk::StatusCode::kInvalidArgument ? kExitUsage : kExitFailed;
  }
  spdlog::info("vessel {} joining on domain {} ({}), behaviour {}, preset {}", o.vessel_id,
               client->domain_id(), client->network(), ref::BehaviorName(behavior), o.preset);
  return ExitCodeOf(RunWithSignalWatcher(client.get(), signals, params, behavior));
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const std::exception& e) {  // a bug or exhausted memory: say so, never abort
    std::cerr << "roadtest-reference-vessel: internal error: " << e.what() << "\n";
    return kExitFailed;
  }
}
