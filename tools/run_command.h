// `roadtest evaluator`, `roadtest run`, `roadtest keygen` and
// `roadtest verify` (docs/certification.md).
#pragma once

#include <iosfwd>
#include <string>

#include "idl/network.h"
#include "service/evaluator_service.h"
#include "tools/log_flags.h"
#include "tools/view_command.h"

namespace roadtest::tools {

/// `roadtest evaluator`: exit 0 pass, 1 fail, 3 inconclusive, 2 usage/input.
/// Logs to the console and `log.file` (default OUT/evaluator.log).
int RunEvaluatorService(const service::EvaluatorOptions& options, const LogFlags& log,
                        std::ostream& out, std::ostream& err);

struct RunOptions {
  std::string suite_path;
  std::string vessel_command;  ///< shell command; ROADTEST_SESSION, _DOMAIN, _NETWORK, ... in its
                               ///< environment
  std::string out_dir;
  /// Empty: profiles/development.json of the installed (or build tree's)
  /// share/roadtest folder (tools/data_files.h).
  std::string profile_path;
  std::string key_path;  ///< empty: generate OUT/signing-key.pem (+ .pub beside it)
  std::string session;   ///< empty: "run-<pid>"
  int domain_id = -1;    ///< -1: ROADTEST_DOMAIN or derived from the pid
  bool realtime = false;
  double clock_rate = 1.0;  ///< --rate: with realtime, simulated s per wall s
  double progress_s = 5.0;  ///< the proctor's --progress-s: a progress line this often, s
  double join_timeout_s = 30.0;
  double tick_timeout_s = 5.0;
  int max_missed_ticks = 10;
  LogFlags log;  ///< run's own log (default OUT/run.log); the level goes to the children too
  /// The road-test CA that issues the session's DDS Security credentials
  /// (OUT/security/); empty: tools::DefaultCaDir(), created when missing.
  std::string ca_dir;
  bool insecure = false;  ///< no DDS Security (development only; the dossier says so)
  /// The network of the proctor and the evaluator, handed to the vessel
  /// command as ROADTEST_NETWORK (and, with a discovery server,
  /// ROADTEST_DISCOVERY_SERVER: the address it listens on or uses).
  idl::NetworkOptions network;
  /// --view: the evaluator serves the live browser view (docs/view.md).
  ViewFlags view;
};

/// `roadtest run`: starts the evaluator and the proctor as processes of
/// their own, launches the vessel command, shows progress per scenario,
/// writes the signed dossier and prints the verdict table. Exit 0 when every
/// evaluated category passed, 1 when one failed, 3 when one is inconclusive,
/// 2 for usage errors.
int RunRoadTest(const RunOptions& options, const std::string& self_exe, std::ostream& out,
                std::ostream& err);

/// `roadtest ca init [--dir DIR]`: creates the road-test CA (default
/// tools::DefaultCaDir()). Exit 0, or 2 when one exists or it cannot be written.
int RunCaInit(const std::string& dir, std::ostream& out, std::ostream& err);

/// `roadtest ca issue --session S --out DIR [--dir CA]`: issues the session's
/// credentials for every party (idl::IssueSessionCredentials) ahead of the
/// run, for a vessel on its own computer: DIR/vessel/ goes to that computer
/// (ROADTEST_SECURITY), and `roadtest run --session S` with the same CA
/// issues the proctor's and the evaluator's. Exit 0, or 2 (no CA, bad
/// session id, cannot write).
int RunCaIssue(const std::string& ca_dir, const std::string& session, const std::string& out_dir,
               std::ostream& out, std::ostream& err);

/// `roadtest verify ENVELOPE --key PUB [--rescore]`: 0 valid (and, with
/// --rescore, every score reproduced from the recorded logs), 1 invalid with
/// the reason, 2 usage or unreadable files.
int RunVerifyCommand(const std::string& envelope, const std::string& pub, bool rescore,
                     std::ostream& out, std::ostream& err);

}  // namespace roadtest::tools
