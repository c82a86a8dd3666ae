#include "vessel_sdk/program/vessel_program.h"

#include <pthread.h>

#include <atomic>
#include <ctime>
#include <thread>

#include <spdlog/spdlog.h>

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

int ClientOptionsFrom(std::optional<int> domain, double join_timeout_s,
                      const std::optional<std::string>& network_name, ClientOptions* out) {
  out->domain_id = domain;
  out->join_timeout_s = join_timeout_s;
  if (network_name) {
    Network network = Network::kLoopback;
    if (Status st = ParseNetwork(*network_name, &network); !st.ok()) {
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
