// What every roadtest vessel program (roadtest-reference-vessel,
// roadtest-moos-bridge) does around its Handler: the client options from
// the common flags, SIGINT/SIGTERM taken by a watcher thread that calls
// Stop(), and the exit codes
//   0    the session finished
//   1    the session failed (the Status is logged)
//   2    usage error or invalid option
//   128+N stopped by signal N (SIGINT, SIGTERM)
// Logging goes through spdlog (common/log.h, set up by the program).
//
// Example:
//   const sigset_t signals = BlockStopSignals();   // before any thread starts
//   std::unique_ptr<sdk::VesselClient> client;
//   if (int code = CreateClient(identity, options, &client); code != kExitOk) return code;
//   return RunUntilDone(client.get(), handler, signals);
#pragma once

#include <signal.h>

#include <memory>
#include <optional>
#include <string>

#include "roadtest/vessel_sdk.h"

namespace roadtest::vessel_sdk::program {

inline constexpr int kExitOk = 0;            ///< the session finished (or --help / --version)
inline constexpr int kExitFailed = 1;        ///< the session failed (the Status is logged)
inline constexpr int kExitUsage = 2;         ///< usage error or invalid option
inline constexpr int kExitSignalBase = 128;  ///< + the signal's number

/// Blocks SIGINT and SIGTERM in the calling thread and every thread it
/// starts afterwards (Fast DDS's too), and returns that set for
/// RunUntilDone. Call it before the client is created.
sigset_t BlockStopSignals();

/// Client options from the common flags: `--domain`, `--join-timeout` and
/// `--network` (unset: the SDK's environment defaults). kExitUsage, with the
/// Status logged, for an unknown network name; kExitOk otherwise.
int ClientOptionsFrom(std::optional<int> domain, double join_timeout_s,
                      const std::optional<std::string>& network_name, ClientOptions* out);

/// VesselClient::Create; kExitUsage (invalid identity or options) or
/// kExitFailed (DDS), with the Status logged, when it fails.
int CreateClient(const VesselIdentity& identity, const ClientOptions& options,
                 std::unique_ptr<VesselClient>* client);

/// Runs the session with `handler` while a thread waits for `signals` and
/// stops the client on the first one; returns the exit code, having logged
/// how the session ended.
int RunUntilDone(VesselClient* client, Handler& handler, const sigset_t& signals);

}  // namespace roadtest::vessel_sdk::program
