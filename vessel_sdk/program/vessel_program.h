// What every roadtest vessel program (roadtest-reference-vessel,
// roadtest-moos-bridge) does around its Handler: the common flags (--session,
// --domain, --network, --join-timeout, --log-level, --log-file), parsing and
// logging set-up, the client options from those flags, SIGINT/SIGTERM taken by a watcher thread
// that calls Stop(), and the exit codes
//   0    the session finished
//   1    the session failed (the Status is logged)
//   2    usage error or invalid option
//   128+N stopped by signal N (SIGINT, SIGTERM)
// Logging goes through spdlog (common/log.h, set up by the program).
//
// Example:
//   CommonFlags flags;
//   DeclareCommonFlags(&app, &flags);               // beside the program's own
//   if (auto code = Parse(app, argc, argv)) return *code;
//   if (int code = SetUpLogging("roadtest-x", "x", flags); code != kExitOk) return code;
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

namespace CLI {
class App;
}

namespace roadtest::vessel_sdk::program {

inline constexpr int kExitOk = 0;            ///< the session finished (or --help / --version)
inline constexpr int kExitFailed = 1;        ///< the session failed (the Status is logged)
inline constexpr int kExitUsage = 2;         ///< usage error or invalid option
inline constexpr int kExitSignalBase = 128;  ///< + the signal's number

/// The flags every vessel program has, with their defaults.
struct CommonFlags {
  std::string session;                      ///< empty: ROADTEST_SESSION
  std::optional<int> domain;                ///< unset: ROADTEST_DOMAIN, else 0
  std::optional<std::string> network_name;  ///< unset: ROADTEST_NETWORK, else loopback
  double join_timeout_s = 60.0;             ///< seconds to wait for the proctor
  std::string log_level = "info";
  std::string log_file;  ///< empty: the console only
};

/// Declares --session, --domain, --network, --join-timeout, --log-level and
/// --log-file on `app`, each parsed into its field of `flags`.
void DeclareCommonFlags(CLI::App* app, CommonFlags* flags);

/// Parses the command line: nullopt to go on, else the exit code (kExitOk
/// after --help or --version, kExitUsage for a bad option; CLI11 printed it).
std::optional<int> Parse(CLI::App& app, int argc, char** argv);

/// common::SetUpLogging for `component` with the flags' level, file and
/// session; kExitUsage, with "<program>: <error>" on stderr, when it fails.
int SetUpLogging(const std::string& program, const std::string& component,
                 const CommonFlags& flags);

/// Blocks SIGINT and SIGTERM in the calling thread and every thread it
/// starts afterwards (Fast DDS's too), and returns that set for
/// RunUntilDone. Call it before the client is created.
sigset_t BlockStopSignals();

/// Client options from the common flags: `--domain`, `--join-timeout` and
/// `--network` (unset: the SDK's environment defaults). kExitUsage, with the
/// Status logged, for an unknown network name; kExitOk otherwise.
int ClientOptionsFrom(const CommonFlags& flags, ClientOptions* out);

/// VesselClient::Create; kExitUsage (invalid identity or options) or
/// kExitFailed (DDS), with the Status logged, when it fails.
int CreateClient(const VesselIdentity& identity, const ClientOptions& options,
                 std::unique_ptr<VesselClient>* client);

/// Runs the session with `handler` while a thread waits for `signals` and
/// stops the client on the first one; returns the exit code, having logged
/// how the session ended.
int RunUntilDone(VesselClient* client, Handler& handler, const sigset_t& signals);

}  // namespace roadtest::vessel_sdk::program
