// The evaluator service (`roadtest evaluator --session NAME --profile FILE
// --out DIR`): a neutral observer in its own process. Per scenario it
// records every vessel's truth from the TruthFrame topic into its own track
// log (out/observed/<scenario>.csv), raises real-time alerts (Sect. 6.3,
// Fig. 16-17: range below R_min green, R_nm yellow, R_col red; compliance or
// safety below threshold blue; stale reports) on DDS and the console with a
// running tally, and when the session ends scores the observed logs with the
// same code path as `roadtest evaluate`, judges them against the profile and
// writes the dossier (signed when a key is given). The profile, the
// configuration and the key are loaded, and DDS is set up, in the
// constructor: a bad one is an error before the session starts, not an
// unsigned dossier at its end. Alerts and progress are logged through spdlog
// (common/log.h); the verdict table is written to `out`.
//
// Example:
//   EvaluatorService e({.session = "s1", .profile_path = "reports/profiles/development.json",
//                       .out_dir = "out"}, std::cout);
//   int exit_code = e.Run();  // 0 pass, 1 fail, 3 inconclusive
#pragma once

#include <atomic>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "idl/network.h"
#include "service/view_server.h"

namespace roadtest::service {

struct EvaluatorOptions {
  std::string session = "roadtest";
  std::string profile_path;  ///< certification profile JSON (reports/profiles/)
  std::string out_dir = "evaluator-out";
  std::string key_path;  ///< Ed25519 private key PEM; empty = unsigned dossier
  /// Base evaluation configuration (as `roadtest evaluate --config`), e.g. the
  /// suite's "evaluation" block; the profile's "evaluation" overrides it.
  std::string config_path;
  std::string preset;  ///< base preset when no config_path: ship (default) | usv
  int domain_id = 0;
  idl::NetworkOptions network;  ///< transport and discovery; loopback by default
  /// Wall time without any session activity after which the service stops
  /// and writes what it has (the proctor died or never came).
  double idle_timeout_s = 60.0;
  bool quiet = false;  ///< alerts logged at debug level instead of warn (the tally stays)
  /// The evaluator's DDS Security folder; empty: an open participant
  /// (--insecure). The dossier records which.
  std::string security_dir;
  /// The key at key_path is a development key (made by `roadtest run` in the
  /// user's config directory), not the certifier's; the dossier says so.
  bool development_key = false;
  /// The proctor's output folder, inside out_dir (e.g. out/proctor). When
  /// set, the dossier waits for its outcome.json (up to proctor_wait_s) and
  /// binds every file under it (tracks, events, outcome) by SHA-256.
  std::string proctor_dir;
  double proctor_wait_s = 10.0;
  /// A file with the id of every scenario the proctor will run, one per line
  /// (`roadtest run` writes OUT/scenarios.txt from the suite). When set,
  /// every one that never started (the vessel, the proctor or the run stopped
  /// early) is in the dossier as INCONCLUSIVE "not run".
  std::string scenario_list_path;
  /// The browser view (docs/view.md): when set, a web server streams the
  /// session live (vessels, trails, rings, alerts, encounter results,
  /// progress, verdicts). Its address is logged at info level.
  std::optional<ViewOptions> view;
  /// With a view: keep serving this long (wall time, s) after the verdict,
  /// or until Stop(), so that a viewer sees the end.
  double view_linger_s = 0.0;
};

class EvaluatorService {
 public:
  /// Throws common::Error for a bad profile, configuration or key
  /// (profile.5xx, config.1xx, signing.52x), an unwritable output folder, or
  /// DDS set-up (dds.10x).
  EvaluatorService(EvaluatorOptions options, std::ostream& out);
  ~EvaluatorService();
  EvaluatorService(const EvaluatorService&) = delete;
  EvaluatorService& operator=(const EvaluatorService&) = delete;

  /// Observes the session until its last scenario finished (or idle timeout
  /// or Stop()), writes the dossier; returns 0 every evaluated category
  /// passed, 1 one failed, 3 one inconclusive, 2 a usage/input error.
  int Run();
  void Stop() { stop_ = true; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<bool> stop_{false};
};

/// The proctor's final outcome.json, which it writes last, is at `path`
/// ("complete": true). False when absent, unreadable or not final.
bool ProctorOutcomeComplete(const std::string& path);

}  // namespace roadtest::service
