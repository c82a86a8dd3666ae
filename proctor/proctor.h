// The proctor service (`roadtest proctor`): runs a scenario suite against one
// vessel under test (VUT) over DDS, following the road-test protocol of
// docs/dds.md. Entities are created in the constructor (it throws
// roadtest::common::Error when one cannot be); Run() executes the suite; Stop() (from
// a signal handler thread or another thread) ends it at the next tick.
//
// It records, per scenario, the truth track log as our track CSV
// (out_dir/tracks/<scenario>.csv, flushed every tick, so a crash loses at most
// the last tick; a failed write throws [roadtest.output.303]), an event log
// (out_dir/events-<scenario>.jsonl) and the suite outcome (out_dir/outcome.json).
// It logs through spdlog (common/log.h): joins, scenario ends, role checks
// that miss the suite's intent, unanswered ticks (debug).
//
// Example:
//   Proctor p(ProctorOptions{.session = "s1", .out_dir = "out"});
//   SuiteOutcome o = p.Run(LoadSuiteFile("scenarios/canonical.json"), nullptr);
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluator/entry_criteria.h"
#include "idl/network.h"
#include "proctor/scenario.h"

namespace roadtest::proctor {

/// The largest real-time clock rate (ProctorOptions::clock_rate, --rate).
inline constexpr double kMaxClockRate = 1e6;

struct ProctorOptions {
  std::string session = "roadtest";
  bool lockstep = true;  ///< false: real time, ticks paced by the wall clock
  /// Real time only: simulated seconds per wall-clock second (finite, > 0).
  /// 1 is real time; 10 a paced clock ten times faster, for autonomy stacks
  /// that run on the wall clock with a time warp (MOOS-IvP's MOOSTimeWarp).
  /// Checked by the constructor (usage.416) when lockstep is false.
  double clock_rate = 1.0;
  int domain_id = 0;
  idl::NetworkOptions network;   ///< transport and discovery; loopback by default
  double join_timeout_s = 30.0;  ///< wall time to wait for the VUT's Join per scenario
  double tick_timeout_s = 5.0;   ///< lock-step: wall time to wait for one answer
  int max_missed_ticks = 10;     ///< consecutive unanswered ticks before "vessel unresponsive"
  /// Evaluators (TruthFrame readers) to wait for before tick 0, bounded by
  /// join_timeout_s; frames published before an observer matched are lost
  /// to it (TruthFrame is VOLATILE).
  int observers = 0;
  std::string out_dir = "proctor-out";
  /// The proctor's DDS Security folder (roadtest run issues it); empty:
  /// an open participant (--insecure).
  std::string security_dir;
  /// Before the first scenario, wall time to look for another proctor
  /// announcing this session on the domain; one found: dds.103, nothing runs.
  double session_probe_s = 2.0;
  /// While a scenario runs, Run's `ticking` callback is called about this
  /// often (wall time, s; > 0), so that a long real-time scenario is not
  /// silent until it ends.
  double tick_report_s = 5.0;
};

/// Where a running scenario is, for progress reports.
struct TickProgress {
  std::size_t index = 0, count = 1;  ///< 0-based scenario index; scenarios in the suite
  std::string scenario_id;
  std::uint64_t tick = 0;
  double t_s = 0.0;           ///< simulated time of the tick
  double time_limit_s = 0.0;  ///< the scenario ends by this simulated time
  double wall_s = 0.0;        ///< wall time since the scenario started
};

/// The VUT's identity from its Join.
struct VesselIdentity {
  std::string vessel_id, vendor, vessel_name, software_version, vessel_type;
  double length_m = 0, max_speed_mps = 0, max_turn_rate_dps = 0;
  std::string control_mode;  ///< "helm-commands" | "self-reported"
};

struct RoleCheck {
  std::string contact;
  std::optional<evaluator::Role> intended;
  /// The role at the first approach within R_detect that had one, else
  /// kNone (came within R_detect, never at risk); nullopt: never within R_detect.
  std::optional<evaluator::Role> produced;
  double t_s = 0.0;
  /// No role intended, or the one produced. Never met is no pass, not even
  /// for an intended none: the scenario did not produce its situation (as
  /// the dossier and `roadtest scenario check` judge it).
  bool ok() const { return !intended || (produced && *produced == *intended); }
};

struct ScenarioOutcome {
  std::string id;
  std::string status = "completed";  ///< "completed" | "inconclusive"
  std::string reason;                ///< why inconclusive / how it ended
  std::string track_log;             ///< path of the truth track CSV
  std::string truth_mode;            ///< "proctor-simulated" | "self-reported"
  std::vector<RoleCheck> role_checks;
  /// Each contact's static data (ContactStaticJson), for the dossier.
  nlohmann::json contacts = nlohmann::json::array();
  std::uint64_t ticks = 0, missed_ticks = 0, stale_commands = 0, late_answers = 0;
  /// Rule 7 assessments of the vessel under test forwarded to the
  /// evaluator, and those ignored (not a contact of the scenario, or a role
  /// this build does not know).
  std::uint64_t assessments = 0, ignored_assessments = 0;
  double sim_time_s = 0.0, wall_time_s = 0.0;
};

struct SuiteOutcome {
  std::string session, suite_name, suite_source, clock_mode;
  double clock_rate = 0.0;  ///< real time: simulated s per wall s; 0 in lock-step
  std::optional<VesselIdentity> vessel;
  std::vector<ScenarioOutcome> scenarios;
  /// false while the suite runs (outcome.json is rewritten after each
  /// scenario), true in the final outcome.json.
  bool complete = false;
};

nlohmann::json ToJson(const SuiteOutcome& o);

class Proctor {
 public:
  explicit Proctor(ProctorOptions options);
  ~Proctor();
  Proctor(const Proctor&) = delete;
  Proctor& operator=(const Proctor&) = delete;

  /// Runs every scenario of `suite`; `progress` (may be null) is called after
  /// each scenario. Writes outcome.json before returning. Throws
  /// common::Error [roadtest.dds.103] before the first scenario when another
  /// proctor already announces this session on the domain.
  ///
  /// One vessel per session: the first valid Join binds the session to that
  /// vessel id and that Join writer, the first helm-command (or self-reported
  /// state) writer of that vessel binds too. A Join from any other writer or
  /// with another id, or a second command writer for the vessel, ends the
  /// scenario INCONCLUSIVE with the reason named; the session stays
  /// compromised, so every later scenario is INCONCLUSIVE as well.
  /// `ticking` (may be null) is called every tick_report_s of wall time while
  /// a scenario runs.
  SuiteOutcome Run(const Suite& suite, const std::function<void(const ScenarioOutcome&)>& progress,
                   const std::function<void(const TickProgress&)>& ticking = nullptr);

  void Stop() { stop_ = true; }

 private:
  struct Dds;
  class ScenarioRun;  // one scenario, one method per protocol phase

  /// out_dir/outcome.json, atomically (common::WriteFileAtomically).
  void WriteOutcome(const SuiteOutcome& out) const;

  /// dds.103 when a SessionAnnounce writer of another participant matches
  /// within options_.session_probe_s.
  void RefuseSessionInUse() const;

  ProctorOptions options_;
  std::function<void(const TickProgress&)> ticking_;
  std::unique_ptr<Dds> dds_;
  std::atomic<bool> stop_{false};
  /// Why the session no longer has one vessel (a second Join or writer);
  /// empty while it has.
  std::string intrusion_;
  // No vessel joined within join_timeout_s in an earlier scenario: later
  // scenarios take a Join already sent but do not wait again.
  bool join_given_up_ = false;
};

}  // namespace roadtest::proctor
