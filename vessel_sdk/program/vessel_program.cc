#include "vessel_sdk/program/vessel_program.h"

#include <pthread.h>

#include <atomic>
#include <ctime>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/error.h"
#include "common/log.h"

namespace roadtest::vessel_sdk::program {
namespace {

// How often the signal watcher looks whether the session has ended: the
// delay it adds to the exit after Run() returns.
constexpr timespec kSignalPoll{0, 200'000'000};  // 0.2 s

}  // namespace

sigset_t BlockStopSignals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

void DeclareCommonFlags(CLI::App* app, CommonFlags* f) {
  app->add_option("--session", f->session,
                  "Session id to join (the proctor's; default ROADTEST_SESSION, which roadtest "
                  "run sets)");
  app->add_option("--domain", f->domain, "DDS domain id (default: ROADTEST_DOMAIN, else 0)");
  app->add_option(
         "--network", f->network_name,
         "loopback | default | udp | shm (default: ROADTEST_NETWORK, else loopback; with udp "
         "also ROADTEST_PEERS and ROADTEST_DISCOVERY_SERVER, docs/dds.md)")
      ->check(CLI::IsMember({"loopback", "default", "udp", "shm"}));
  app->add_option("--join-timeout", f->join_timeout_s, "Seconds to wait for the proctor")
      ->capture_default_str();
  app->add_option("--log-level", f->log_level, "trace | debug | info | warn | error | off")
      ->capture_default_str();
  app->add_option("--log-file", f->log_file, "Log file besides the console (default: none)");
}

std::optional<int> Parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  return std::nullopt;
}

int SetUpLogging(const std::string& program, const std::string& component, const CommonFlags& f) {
  try {
    common::SetUpLogging(
        {.component = component, .level = f.log_level, .file = f.log_file, .session = f.session});
  } catch (const common::Error& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return kExitUsage;
  }
  return kExitOk;
}

int ClientOptionsFrom(const CommonFlags& f, ClientOptions* out) {
  out->domain_id = f.domain;
  out->join_timeout_s = f.join_timeout_s;
  if (f.network_name) {
    Network network = Network::kLoopback;
    if (Status st = ParseNetwork(*f.network_name, &network); !st.ok()) {
      spdlog::error("{}", st.ToString());
      return kExitUsage;
    }
    out->network = network;
  }
  return kExitOk;
}

int CreateClient(const VesselIdentity& identity, const ClientOptions& options,
                 std::unique_ptr<VesselClient>* client) {
  if (Status st = VesselClient::Create(identity, options, client); !st.ok()) {
    spdlog::error("{}", st.ToString());
    return st.code() == StatusCode::kInvalidArgument ? kExitUsage : kExitFailed;
  }
  return kExitOk;
}

int RunUntilDone(VesselClient* client, Handler& handler, const sigset_t& signals) {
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
  const Status st = client->Run(handler);
  done.store(true);
  watcher.join();
  if (stopped_by.load() != 0 && st.code() == StatusCode::kCancelled) {
    spdlog::warn("stopped by signal {}", stopped_by.load());
    return kExitSignalBase + stopped_by.load();
  }
  if (!st.ok()) {
    spdlog::error("{}", st.ToString());
    return kExitFailed;
  }
  spdlog::info("session finished");
  common::FlushLogs();
  return kExitOk;
}

}  // namespace roadtest::vessel_sdk::program
