#include "proctor/proctor.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <thread>

#include <spdlog/spdlog.h>

#include "common/angles.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/log.h"
#include "common/number_format.h"
#include "evaluator/evaluation.h"
#include "evaluator/explanation.h"
#include "evaluator/fog_signals.h"
#include "evaluator/io/track_csv_writer.h"
#include "evaluator/risk_assessment.h"
#include "idl/participant.h"
#include "idl/roadtest.h"
#include "idl/state.h"
#include "idl/topics.h"
#include "proctor/contact_pilot.h"
#include "proctor/kinematics.h"
#include "proctor/random.h"

namespace roadtest::proctor {
namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using idl::Topic;

namespace {

// Perception is VOLATILE: a Join does not mean the vessel's reader has
// matched yet, so tick 0 waits (bounded) for it.
constexpr int kPerceptionMatchPolls = 100;
constexpr std::chrono::milliseconds kPerceptionMatchPoll{50};
constexpr std::chrono::milliseconds kObserverMatchPoll{20};
// How long a session probe that has matched another proctor waits for its
// announcement (secure discovery and the handshake take a second or two).
constexpr double kSessionProbeMatchedS = 5.0;
// How often the Join and answer loops wake to check deadlines and Stop().
constexpr double kPollS = 0.05;
// A slow evaluator throttles the proctor: TruthFrame writes block up to
// kTruthBlockS per try (docs/dds.md), and give up after kTruthWriteTries.
constexpr double kTruthBlockS = 1.0;
constexpr int kTruthWriteTries = 30;
// How long Run() lets the final announcement and frames reach their readers.
constexpr double kFinalAckS = 3.0;
// Kinematic limits a VUT that declares none is held to, and its acceleration
// (a twentieth of its top speed per second, at least 0.05 m/s^2).
constexpr double kDefaultVutMaxSpeedMps = 10.0;
constexpr double kDefaultVutMaxTurnRateDps = 5.0;
constexpr double kVutAccelPerSpeed = 1.0 / 20.0;
constexpr double kMinVutAccelMps2 = 0.05;
// Scripted contacts: up to twice their speed (at least 2 m/s), 10 deg/s, 0.5 m/s^2.
constexpr double kContactSpeedFactor = 2.0;
constexpr double kContactMinSpeedCapMps = 1.0;
constexpr double kContactMaxTurnRateDps = 10.0;
constexpr double kContactMaxAccelMps2 = 0.5;
// The tick count is floor(time_limit / tick + this), so 600 / 0.5 is 1200, not 1199.
constexpr double kTickCountSlack = 1e-9;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// A vessel's fault text as the outcome shows it: at most 240 characters,
// control characters as spaces, bytes beyond ASCII as '?' (it comes from
// the vessel, unchecked; invalid UTF-8 would stop the JSON writers).
std::string PrintableFault(const std::string& s) {
  constexpr std::size_t kMax = 240;
  std::string out = s.substr(0, kMax);
  for (char& ch : out) {
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u == 0x7f) ch = ' ';
    if (u >= 0x80) ch = '?';
  }
  if (s.size() > kMax) out += "...";
  return out;
}

Clock::duration Wall(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

eprosima::fastrtps::Duration_t DurationOf(double s) {
  if (s < 0) s = 0;
  const auto sec = static_cast<int32_t>(s);
  return eprosima::fastrtps::Duration_t(sec, static_cast<uint32_t>((s - sec) * 1e9));
}

// The state as the proctor records and publishes it: course and speed over
// ground are always given (the water values when the model has none).
evaluator::State WithGroundTrack(evaluator::State s) {
  if (!s.cog_deg) s.cog_deg = s.heading_deg;
  if (!s.sog_mps) s.sog_mps = s.speed_mps;
  return s;
}

// Event log: one JSON object per line, flushed as it goes.
class EventLog {
 public:
  explicit EventLog(const std::string& path) : path_(path), f_(std::fopen(path.c_str(), "w")) {
    if (!f_) throw common::Error("output.302", path + ": cannot write the event log");
  }
  ~EventLog() {
    if (f_) std::fclose(f_);
  }
  EventLog(const EventLog&) = delete;
  EventLog& operator=(const EventLog&) = delete;
  void Write(nlohmann::json e) {
    e["wall_s"] = Seconds(Clock::now() - start_);
    // Checked: a full disk stops the proctor (exit 2) instead of leaving an
    // event log that silently ends early.
    if (std::fputs((e.dump() + "\n").c_str(), f_) < 0 || std::fflush(f_) != 0)
      throw common::Error("output.303", path_ + ": writing the event log failed (" +
                                            std::strerror(errno) + "); the log is incomplete");
  }

 private:
  std::string path_;
  std::FILE* f_;
  Clock::time_point start_ = Clock::now();
};

const char* RoleOrNull(const std::optional<evaluator::Role>& r) {
  return r ? evaluator::RoleName(*r) : nullptr;
}

nlohmann::json RoleChecksJson(const std::vector<RoleCheck>& checks) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : checks) {
    out.push_back({{"contact", c.contact},
                   {"intended_role", c.intended ? nlohmann::json(evaluator::RoleName(*c.intended))
                                                : nlohmann::json()},
                   {"produced_role", c.produced ? nlohmann::json(evaluator::RoleName(*c.produced))
                                                : nlohmann::json()},
                   {"t_s", c.t_s},
                   {"ok", c.ok()}});
  }
  return out;
}

}  // namespace

nlohmann::json ToJson(const SuiteOutcome& o) {
  nlohmann::json scen = nlohmann::json::array();
  for (const auto& s : o.scenarios) {
    scen.push_back({{"id", s.id},
                    {"status", s.status},
                    {"reason", s.reason},
                    {"truth_mode", s.truth_mode},
                    {"track_log", s.track_log},
                    {"role_checks", RoleChecksJson(s.role_checks)},
                    {"contacts", s.contacts},
                    {"ticks", s.ticks},
                    {"missed_ticks", s.missed_ticks},
                    {"stale_commands", s.stale_commands},
                    {"risk_assessments", s.assessments},
                    {"ignored_risk_assessments", s.ignored_assessments},
                    {"late_answers", s.late_answers},
                    {"sim_time_s", s.sim_time_s},
                    {"wall_time_s", s.wall_time_s}});
  }
  nlohmann::json vessel = nullptr;
  if (o.vessel) {
    const auto& v = *o.vessel;
    vessel = {{"vessel_id", v.vessel_id},         {"vendor", v.vendor},
              {"vessel_name", v.vessel_name},     {"software_version", v.software_version},
              {"vessel_type", v.vessel_type},     {"length_m", v.length_m},
              {"max_speed_mps", v.max_speed_mps}, {"max_turn_rate_dps", v.max_turn_rate_dps},
              {"control_mode", v.control_mode}};
  }
  return {{"schema", "roadtest.proctor-outcome/1"},
          {"session", o.session},
          {"suite", {{"name", o.suite_name}, {"source", o.suite_source}}},
          {"clock_mode", o.clock_mode},
          {"clock_rate", o.clock_rate},
          {"vessel", vessel},
          {"scenarios", scen},
          {"complete", o.complete}};
}

// Every DDS entity of the proctor, created once.
struct Proctor::Dds {
  explicit Dds(const ProctorOptions& o)
      : participant({.domain_id = o.domain_id,
                     .session = o.session,
                     .name = "roadtest-proctor",
                     .network = o.network,
                     .security = o.security_dir.empty() ? idl::SecurityFiles{}
                                                        : idl::SecurityFilesIn(o.security_dir)}) {
    announce = participant.Writer(Topic::kSessionAnnounce);
    assignment = participant.Writer(Topic::kAssignment);
    tick = participant.Writer(Topic::kClockTick);
    state = participant.Writer(Topic::kVesselState);
    perception = participant.Writer(Topic::kPerception);
    fdds::DataWriterQos truth_qos = idl::WriterQos(Topic::kTruthFrame);
    truth_qos.reliability().max_blocking_time = DurationOf(kTruthBlockS);
    truth = participant.Writer(Topic::kTruthFrame, truth_qos);
    join = participant.Reader(Topic::kJoin);
    helm = participant.Reader(Topic::kHelmCommand);
    assess = participant.Reader(Topic::kRiskAssessment);
    announce_probe = participant.Reader(Topic::kSessionAnnounce);
  }

  // Another proctor's SessionAnnounce writer is matched (ours is matched
  // too, intraprocess, so another makes two; Fast DDS 2.9 does not
  // implement get_matched_publications).
  bool OtherAnnouncerMatched() const {
    fdds::SubscriptionMatchedStatus st;
    announce_probe->get_subscription_matched_status(st);
    return st.current_count > 1;
  }
  // A SessionAnnounce of this session that is not ours has arrived (it is
  // TRANSIENT_LOCAL: a running proctor's last state reaches a newcomer).
  bool OtherAnnouncementSeen() const {
    msg::SessionAnnounce a;
    fdds::SampleInfo info;
    while (announce_probe->take_next_sample(&a, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data) return true;  // we have written nothing yet
    return false;
  }

  // The reader of self-reported VesselStates, created for the first
  // self-reported scenario. Not up front: it would match our own VesselState
  // writer, and Fast DDS would then deliver every truth state we publish
  // (every vessel, every tick) to it within write(), with its reliability
  // traffic, for nothing when the vessel is proctor-simulated (issue 16).
  fdds::DataReader* StateIn() {
    if (state_in == nullptr) state_in = participant.Reader(Topic::kVesselState);
    return state_in;
  }

  idl::Participant participant;
  fdds::DataWriter *announce, *assignment, *tick, *state, *perception, *truth;
  fdds::DataReader *join, *helm, *assess, *announce_probe;
  fdds::DataReader* state_in = nullptr;  // StateIn()
  // The vessel under test's Join and command writers, once bound.
  std::optional<fdds::InstanceHandle_t> join_writer, command_writer, assessment_writer;
};

// One scenario of the road-test protocol (docs/dds.md), one method per
// phase: announce, wait for the vessel, assign, then tick by tick publish
// the picture, wait for the answer, record the truth and integrate.
class Proctor::ScenarioRun {
 public:
  ScenarioRun(Proctor& proctor, const Suite& suite, std::size_t index, SuiteOutcome* suite_outcome)
      : p_(proctor),
        dds_(*proctor.dds_),
        o_(proctor.options_),
        suite_(suite),
        sc_(suite.scenarios[index]),
        cfg_(ScenarioConfig(suite.config, suite.scenarios[index])),
        index_(index),
        so_(*suite_outcome),
        events_(o_.out_dir + "/events-" + sc_.id + ".jsonl") {
    out_.id = sc_.id;
    for (const auto& c : sc_.contacts) out_.contacts.push_back(ContactStaticJson(c));
  }

  ScenarioOutcome Run() {
    Announce(msg::SESSION_STATE_INITIAL);
    if (!AwaitVessel()) return out_;
    SendAssignment();
    Announce(msg::SESSION_STATE_READY);
    AwaitReaders();
    Announce(msg::SESSION_STATE_RUNNING);
    StartVessels();
    const auto n_ticks =
        static_cast<std::uint64_t>(std::floor(sc_.time_limit_s / sc_.tick_s + kTickCountSlack));
    auto next_report = wall0_ + Wall(o_.tick_report_s);
    for (std::uint64_t k = 0; k <= n_ticks && !p_.stop_; ++k) {
      const TickResult r = Tick(k);
      if (p_.ticking_ && Clock::now() >= next_report) {
        next_report = Clock::now() + Wall(o_.tick_report_s);
        p_.ticking_({.index = index_,
                     .count = suite_.scenarios.size(),
                     .scenario_id = sc_.id,
                     .tick = k,
                     .t_s = static_cast<double>(k) * sc_.tick_s,
                     .time_limit_s = sc_.time_limit_s,
                     .wall_s = Seconds(Clock::now() - wall0_)});
      }
      if (r == TickResult::kEnded) return out_;
      if (r == TickResult::kAllPassed) {
        end_reason_ = "every encounter past CPA and opened";
        break;
      }
    }
    // Not checked: within R_detect but never at risk (no role), or never
    // within it (nullopt: never met).
    for (const auto& c : contacts_)
      if (!c.checked)
        out_.role_checks.push_back({c.spec->id, c.spec->intended_role,
                                    c.met ? std::optional(evaluator::Role::kNone) : std::nullopt,
                                    0.0});
    if (p_.stop_) return Finish("inconclusive", "stopped");
    return Finish("completed", end_reason_);
  }

 private:
  enum class TickResult {
    kNext,       ///< go on with the next tick
    kAllPassed,  ///< every encounter passed CPA and opened: the scenario is complete
    kEnded,      ///< the scenario ended inconclusive during the tick (out_ is final)
  };

  // A scripted contact as the proctor simulates it.
  struct Sim {
    const ContactSpec* spec;
    evaluator::State state;
    std::unique_ptr<ContactPilot> pilot;
    double last_range = std::numeric_limits<double>::infinity();
    bool met = false, done = false, checked = false;
    // Restricted visibility: it sounds its fog signal every interval from
    // fog_phase_s on (Rule 35); the last emission judged, and the last one
    // the VUT heard.
    double fog_phase_s = 0.0;
    double fog_judged_s = -1.0;
    evaluator::FogSignal heard = evaluator::FogSignal::kNone;
    double heard_t_s = -1.0;
  };

  // -------------------------------------------------------------- protocol

  void Announce(msg::SessionState st) {
    msg::SessionAnnounce a;
    a.session_id(o_.session);
    a.scenario_id(sc_.id);
    a.scenario_index(static_cast<uint32_t>(index_));
    a.scenario_count(static_cast<uint32_t>(suite_.scenarios.size()));
    a.state(st);
    a.clock_mode(o_.lockstep ? msg::CLOCK_MODE_LOCK_STEP : msg::CLOCK_MODE_REAL_TIME);
    a.tick_period_s(sc_.tick_s);
    a.clock_rate(o_.lockstep ? 0.0 : o_.clock_rate);
    a.time_limit_s(sc_.time_limit_s);
    a.suite_name(suite_.name);
    a.suite_sha256(suite_.sha256);
    if (so_.vessel) a.vessel_id(so_.vessel->vessel_id);
    for (const auto& c : sc_.contacts)
      if (c.intended_role)
        a.intended_roles().push_back(c.id + "=" + evaluator::RoleName(*c.intended_role));
    // Announced with FINISHED so that observers know when they have every frame.
    a.last_tick(last_truth_tick_);
    // The evaluator judges the scenario with it (every announcement is kept
    // by its reader; the Assignment keeps only the latest per vessel).
    a.visibility_m(cfg_.restricted_visibility.visibility_m);
    if (st == msg::SESSION_STATE_FINISHED) {
      a.outcome(out_.status);
      a.outcome_reason(out_.reason);
    }
    dds_.announce->write(&a);
    events_.Write({{"event", "announce"}, {"scenario", sc_.id}, {"state", static_cast<int>(st)}});
  }

  ScenarioOutcome& Finish(const std::string& status, const std::string& reason) {
    if (tracks_) tracks_->Flush();
    out_.status = status;
    out_.reason = reason;
    out_.wall_time_s = Seconds(Clock::now() - wall0_);
    Announce(msg::SESSION_STATE_FINISHED);
    events_.Write({{"event", "end"}, {"status", status}, {"reason", reason}});
    // The progress line says as much for a completed scenario.
    if (status == "completed")
      spdlog::debug("scenario {}: {} ({})", sc_.id, status, reason);
    else
      spdlog::warn("scenario {}: {} ({})", sc_.id, status, reason);
    return out_;
  }

  // The vessel under test's Join (kept TRANSIENT_LOCAL from earlier scenarios).
  bool AwaitVessel() {
    // After a join timeout in an earlier scenario, a suite whose vessel
    // never came ends after one wait, not one per scenario.
    const auto deadline = p_.join_given_up_ ? wall0_ : wall0_ + Wall(o_.join_timeout_s);
    while (!so_.vessel && !p_.stop_) {
      msg::Join j;
      fdds::SampleInfo info;
      while (!so_.vessel && dds_.join->take_next_sample(&j, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || j.session_id() != o_.session || !idl::IsValidId(j.vessel_id()))
          continue;
        // A vessel that took a scripted contact's id would share its track
        // (and so its kind) in the truth frames: refused.
        if (IsContactId(j.vessel_id())) {
          if (refused_.empty())
            spdlog::warn("join refused: vessel id {} is the id of a contact of suite {}",
                         j.vessel_id(), suite_.name);
          refused_ = "vessel id " + j.vessel_id() + " is a contact's id in the suite";
          continue;
        }
        so_.vessel =
            VesselIdentity{j.vessel_id(),
                           j.vendor(),
                           j.vessel_name(),
                           j.software_version(),
                           j.vessel_type(),
                           j.length_m(),
                           j.max_speed_mps(),
                           j.max_turn_rate_dps(),
                           j.control_mode() == msg::CONTROL_MODE_SELF_REPORTED ? "self-reported"
                                                                               : "helm-commands"};
        dds_.join_writer = info.publication_handle;
        events_.Write({{"event", "join"}, {"vessel", j.vessel_id()}, {"vendor", j.vendor()}});
        spdlog::info("vessel {} ({}) joined as the vessel under test; the session is bound to it",
                     j.vessel_id(), j.vendor());
      }
      if (so_.vessel) break;
      if (Clock::now() >= deadline) {
        if (p_.join_given_up_) {
          Finish("inconclusive", "vessel did not join (not waited for again after an earlier " +
                                     common::FormatNumber(o_.join_timeout_s) + " s join timeout)");
        } else {
          p_.join_given_up_ = true;
          Finish("inconclusive", refused_.empty() ? "vessel did not join"
                                                  : "vessel did not join (" + refused_ + ")");
        }
        return false;
      }
      dds_.join->wait_for_unread_message(DurationOf(kPollS));
    }
    if (!so_.vessel) {
      Finish("inconclusive", "stopped");
      return false;
    }
    if (!p_.intrusion_.empty()) {
      Finish("inconclusive", "session compromised: " + p_.intrusion_);
      return false;
    }
    const VesselIdentity& v = *so_.vessel;
    self_reported_ = v.control_mode == "self-reported";
    // Before the Assignment: the vessel answers tick 0 with a VesselState
    // (TRANSIENT_LOCAL, so even one written before the match arrives).
    if (self_reported_) (void)dds_.StateIn();
    out_.truth_mode = self_reported_ ? "self-reported" : "proctor-simulated";
    const double max_speed = v.max_speed_mps > 0 ? v.max_speed_mps : kDefaultVutMaxSpeedMps;
    vut_limits_ = {max_speed,
                   v.max_turn_rate_dps > 0 ? v.max_turn_rate_dps : kDefaultVutMaxTurnRateDps,
                   std::max(kMinVutAccelMps2, max_speed * kVutAccelPerSpeed)};
    return true;
  }

  void SendAssignment() {
    msg::Assignment a;
    a.session_id(o_.session);
    a.scenario_id(sc_.id);
    a.vessel_id(so_.vessel->vessel_id);
    msg::Pose p;
    p.x_m(sc_.start.pos_m.x());
    p.y_m(sc_.start.pos_m.y());
    p.heading_deg(sc_.start.heading_deg);
    p.speed_mps(sc_.start.speed_mps);
    a.start_pose(p);
    msg::EvaluationRanges ev;
    ev.preset(cfg_.preset);
    ev.detect_m(cfg_.ranges_m.detect);
    ev.preferred_m(cfg_.ranges_m.preferred);
    ev.minimum_m(cfg_.ranges_m.minimum);
    ev.near_miss_m(cfg_.ranges_m.near_miss);
    ev.collision_m(cfg_.ranges_m.collision);
    ev.visibility_m(cfg_.restricted_visibility.visibility_m);
    a.evaluation(ev);
    msg::Route r;
    for (const auto& w : sc_.route_m) {
      msg::Waypoint wp;
      wp.x_m(w.x());
      wp.y_m(w.y());
      r.waypoints().push_back(wp);
    }
    r.cruise_speed_mps(sc_.cruise_speed_mps > 0 ? sc_.cruise_speed_mps : sc_.start.speed_mps);
    a.mission(r);
    a.truth_mode(self_reported_ ? msg::TRUTH_MODE_SELF_REPORTED
                                : msg::TRUTH_MODE_PROCTOR_SIMULATED);
    if (sc_.origin) {
      a.has_origin(true);
      a.origin_lat_deg(sc_.origin->lat_deg);
      a.origin_lon_deg(sc_.origin->lon_deg);
    }
    dds_.assignment->write(&a);
  }

  // The vessel's Perception reader, and the evaluators (bounded).
  void AwaitReaders() {
    for (int i = 0; i < kPerceptionMatchPolls && !p_.stop_; ++i) {
      fdds::PublicationMatchedStatus st;
      dds_.perception->get_publication_matched_status(st);
      if (st.current_count > 0) break;
      std::this_thread::sleep_for(kPerceptionMatchPoll);
    }
    if (o_.observers <= 0) return;
    const auto deadline = Clock::now() + Wall(o_.join_timeout_s);
    while (!p_.stop_ && Clock::now() < deadline) {
      fdds::PublicationMatchedStatus st;
      dds_.truth->get_publication_matched_status(st);
      if (st.current_count >= o_.observers) return;
      std::this_thread::sleep_for(kObserverMatchPoll);
    }
    spdlog::warn("scenario {}: fewer than {} matched within {} s", sc_.id,
                 common::CountOf(o_.observers, "evaluator", "evaluators"), o_.join_timeout_s);
  }

  // Contacts are placed relative to the VUT's actual start: at once when the
  // proctor simulates the VUT, after its first self-reported state otherwise.
  void StartVessels() {
    vut_state_ = sc_.start;
    vut_state_.t_s = 0.0;
    vut_order_ = {sc_.start.heading_deg, sc_.start.speed_mps};
    if (!self_reported_) PlaceContacts();
    out_.track_log = o_.out_dir + "/tracks/" + sc_.id + ".csv";
    tracks_.emplace(out_.track_log);
    r_end_ = cfg_.ranges_m.detect + cfg_.encounter.hysteresis_m;
    run0_ = Clock::now();
  }

  void PlaceContacts() {
    for (const auto& c : sc_.contacts) {
      Sim s{&c, PlaceContact(c, vut_state_), nullptr};
      s.pilot = std::make_unique<ContactPilot>(c, s.state, cfg_);
      // Staggered, so that the contacts do not all sound at once.
      s.fog_phase_s = std::fmod(37.0 * static_cast<double>(contacts_.size() + 1),
                                cfg_.restricted_visibility.fog_signal_interval_s);
      contacts_.push_back(std::move(s));
    }
  }

  // ------------------------------------------------------------------ ticks

  TickResult Tick(std::uint64_t k) {
    const double t = static_cast<double>(k) * sc_.tick_s;
    out_.ticks = k + 1;
    out_.sim_time_s = t;
    PublishPicture(k, t);
    const bool answered = AwaitAnswer(k, t);
    CheckJoins();
    if (!p_.intrusion_.empty()) {
      Finish("inconclusive", p_.intrusion_);
      return TickResult::kEnded;
    }
    if (!vut_fault_.empty()) {
      events_.Write({{"event", "vessel_fault"}, {"tick", k}, {"reason", vut_fault_}});
      spdlog::warn("scenario {}: the vessel abandoned it at tick {}: {}", sc_.id, k, vut_fault_);
      Finish("inconclusive", "vessel abandoned the scenario: " + vut_fault_);
      return TickResult::kEnded;
    }
    if (self_reported_ && k == 0 && answered) PlaceContacts();
    TakeAssessments(k, t);  // after PlaceContacts: tick 0's reports name its contacts
    if (answered) {
      consecutive_missed_ = 0;
    } else {
      ++out_.missed_ticks;
      ++consecutive_missed_;
      events_.Write({{"event", "tick_missed"}, {"tick", k}});
      spdlog::debug("scenario {}: tick {} unanswered", sc_.id, k);
      if (consecutive_missed_ > static_cast<std::uint64_t>(o_.max_missed_ticks)) {
        Finish("inconclusive",
               evaluator::Sentence("vessel unresponsive: %llu consecutive ticks unanswered",
                                   static_cast<unsigned long long>(consecutive_missed_)));
        return TickResult::kEnded;
      }
      if (self_reported_ && k == 0) return TickResult::kNext;  // nothing placed yet
    }
    evaluator::State vut_now = vut_state_;
    vut_now.t_s = t;
    const bool all_done = RecordTruth(k, vut_now);
    PublishTruth(k, t, vut_now);
    if (all_done && k > 0) return TickResult::kAllPassed;
    Integrate(vut_now);
    return TickResult::kNext;
  }

  // Truth of every vessel, the VUT's perception, then the tick.
  void PublishPicture(std::uint64_t k, double t) {
    for (auto& c : contacts_) {
      auto m = StateMsg(c, k);
      dds_.state->write(&m);
    }
    const VesselIdentity& vut = *so_.vessel;
    if (!self_reported_) {
      auto m = StateMsg(vut.vessel_id, k, vut_state_, vut.vessel_type, vut.length_m);
      dds_.state->write(&m);
    }
    msg::Perception p;
    p.session_id(o_.session);
    p.scenario_id(sc_.id);
    p.observer_id(vut.vessel_id);
    p.tick(k);
    p.t_s(t);
    evaluator::State own = vut_state_;
    own.t_s = t;
    p.own(StateMsg(vut.vessel_id, k, own, vut.vessel_type, vut.length_m));
    for (auto& c : contacts_) {
      const double range = (c.state.pos_m - vut_state_.pos_m).norm();
      Hear(c, t, range);
      if (range <= sc_.detection_range_m) p.contacts().push_back(Report(c, k, t));
    }
    dds_.perception->write(&p);
    msg::ClockTick ct;
    ct.session_id(o_.session);
    ct.scenario_id(sc_.id);
    ct.tick(k);
    ct.t_s(t);
    dds_.tick->write(&ct);
  }

  // In restricted visibility: whether the VUT hears the signal `c` sounded
  // last (Rule 35: its kind and whether it makes way), judged once, at the
  // first tick at or after it, within Annex III's audible range for its
  // length. Sound travels in no time here (docs/scenarios.md).
  void Hear(Sim& c, double t, double range_m) {
    const evaluator::RestrictedVisibilityConfig& rv = cfg_.restricted_visibility;
    if (rv.visibility_m <= 0.0) return;
    const std::optional<double> last =
        evaluator::LastFogSignalS(t, c.fog_phase_s, rv.fog_signal_interval_s);
    if (!last || *last <= c.fog_judged_s) return;
    c.fog_judged_s = *last;
    if (range_m > evaluator::FogSignalAudibleRangeM(c.spec->length_m)) return;
    c.heard = evaluator::FogSignalOf(c.spec->kind, c.state.speed_mps,
                                     cfg_.encounter.stationary_speed_mps);
    c.heard_t_s = *last;
  }

  // What the VUT perceives of a contact: its truth plus the scenario's noise.
  msg::ContactReport Report(const Sim& c, std::uint64_t k, double t) {
    msg::ContactReport r;
    r.session_id(o_.session);
    r.scenario_id(sc_.id);
    r.observer_id(so_.vessel->vessel_id);
    r.contact_id(c.spec->id);
    r.tick(k);
    r.t_s(t);
    const double nx = sc_.noise_position_m > 0 ? sc_.noise_position_m * noise_.Normal() : 0.0;
    const double ny = sc_.noise_position_m > 0 ? sc_.noise_position_m * noise_.Normal() : 0.0;
    const double nh = sc_.noise_heading_deg > 0 ? sc_.noise_heading_deg * noise_.Normal() : 0.0;
    const evaluator::Vec2 pos = c.state.pos_m + evaluator::Vec2{nx, ny};
    r.x_m(pos.x());
    r.y_m(pos.y());
    r.heading_deg(common::Wrap360(c.state.heading_deg + nh));
    r.speed_mps(c.state.speed_mps);
    r.range_m((pos - vut_state_.pos_m).norm());
    r.true_bearing_deg(evaluator::TrueBearingDeg(vut_state_.pos_m, pos));
    // Its AIS, and in sight its lights and shapes, show what it is.
    r.kind(idl::ToMsgKind(c.spec->kind));
    r.nav_status(static_cast<std::uint32_t>(NavStatusOf(*c.spec)));
    // In restricted visibility a contact beyond the visibility is detected
    // by radar only: not in sight (Rule 3(k), Rule 19(a)).
    const double vis = cfg_.restricted_visibility.visibility_m;  // the scenario's, or the suite's
    r.in_sight(vis <= 0.0 || (c.state.pos_m - vut_state_.pos_m).norm() <= vis);
    r.fog_signal(idl::ToMsgFogSignal(c.heard));
    r.fog_signal_t_s(c.heard_t_s);
    return r;
  }

  // Wall time of `ticks` ticks on the real-time clock (tick_s / clock_rate each).
  Clock::duration WallTicks(double ticks) const { return Wall(ticks * sc_.tick_s / o_.clock_rate); }

  // Waits for the answer to tick k (lock-step) or for the next wall-clock
  // tick (real time); true when tick k was answered. On the real-time
  // clock, tick 0 waits for its answer like a join (join_timeout_s), and the
  // clock starts when it arrives: a vessel that sets up its autonomy on the
  // Assignment (a MOOS-IvP community) is not counted unresponsive for that.
  bool AwaitAnswer(std::uint64_t k, double t) {
    const bool first_real_time = !o_.lockstep && k == 0;
    const auto deadline = o_.lockstep       ? Clock::now() + Wall(o_.tick_timeout_s)
                          : first_real_time ? Clock::now() + Wall(o_.join_timeout_s)
                                            : run0_ + WallTicks(static_cast<double>(k + 1));
    fdds::DataReader* reader = self_reported_ ? dds_.StateIn() : dds_.helm;
    bool answered = false;
    while (!p_.stop_) {
      answered |= self_reported_ ? TakeStates(k, t) : TakeHelmCommands(k);
      if (answered && (o_.lockstep || first_real_time)) break;
      const auto now = Clock::now();
      if (now >= deadline) break;
      reader->wait_for_unread_message(DurationOf(std::min(kPollS, Seconds(deadline - now))));
    }
    // Tick 1 is published now and due one wall tick later.
    if (first_real_time) run0_ = Clock::now() - WallTicks(1.0);
    return answered;
  }

  // Marks the session compromised (once; the first reason stays).
  void Intrude(const std::string& why) {
    if (!p_.intrusion_.empty()) return;
    p_.intrusion_ = why;
    events_.Write({{"event", "intrusion"}, {"reason", why}});
    spdlog::error("scenario {}: {}", sc_.id, why);
  }

  // Any Join after the binding one: the same writer repeating the same
  // vessel id is harmless; anything else is a second vessel.
  void CheckJoins() {
    msg::Join j;
    fdds::SampleInfo info;
    while (dds_.join->take_next_sample(&j, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || j.session_id() != o_.session) continue;
      if (dds_.join_writer && info.publication_handle == *dds_.join_writer &&
          j.vessel_id() == so_.vessel->vessel_id)
        continue;
      Intrude("a second vessel joined the session: '" + j.vessel_id() + "' (vendor '" + j.vendor() +
              "') from another writer, while the session is bound to '" + so_.vessel->vessel_id +
              "'");
    }
  }

  // The first command writer of the vessel under test binds; another one
  // sending commands for it is an intruder (false: ignore the sample).
  bool FromBoundWriter(const fdds::SampleInfo& info, const char* what) {
    if (!dds_.command_writer) dds_.command_writer = info.publication_handle;
    if (info.publication_handle == *dds_.command_writer) return true;
    Intrude(std::string("a second writer of ") + what + " for vessel '" + so_.vessel->vessel_id +
            "' (two processes claim to be the vessel under test)");
    return false;
  }

  bool TakeStates(std::uint64_t k, double t) {
    bool answered = false;
    msg::VesselState m;
    fdds::SampleInfo info;
    while (dds_.StateIn()->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || m.vessel_id() != so_.vessel->vessel_id || m.scenario_id() != sc_.id)
        continue;
      if (!FromBoundWriter(info, "self-reported states")) continue;
      if (m.tick() == k) {
        vut_state_ = idl::FromVesselStateMsg(m);
        vut_state_.t_s = t;
        answered = true;
      } else if (m.tick() < k) {
        ++out_.stale_commands;
      }
    }
    return answered;
  }

  bool TakeHelmCommands(std::uint64_t k) {
    bool answered = false;
    msg::HelmCommand cmd;
    fdds::SampleInfo info;
    while (dds_.helm->take_next_sample(&cmd, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || cmd.vessel_id() != so_.vessel->vessel_id ||
          cmd.scenario_id() != sc_.id)
        continue;
      if (!FromBoundWriter(info, "helm commands")) continue;
      const HelmOrder order{common::Wrap360(cmd.desired_heading_deg()),
                            std::max(0.0, cmd.desired_speed_mps())};
      if (!cmd.fault().empty() && cmd.tick() <= k && vut_fault_.empty())
        vut_fault_ = PrintableFault(cmd.fault());
      if (cmd.tick() == k) {
        vut_order_ = order;
        answered = true;
      } else if (!o_.lockstep && cmd.tick() + 1 == k) {
        vut_order_ = order;
        ++out_.late_answers;  // answered the previous tick after this one was published
      } else {
        ++out_.stale_commands;
      }
    }
    return answered;
  }

  // The vessel under test's Rule 7 assessments that have arrived, for this
  // tick's truth frame. Each is credited to tick k, at which the proctor
  // took it, never to the tick the vessel claims: a vessel cannot date an
  // assessment back. Only contacts of this scenario, and per contact only
  // the last report of the tick and only when it changes what was
  // forwarded before (a vessel cannot grow the frames at will).
  void TakeAssessments(std::uint64_t k, double t) {
    msg::RiskAssessment a;
    fdds::SampleInfo info;
    const std::string& vut = so_.vessel->vessel_id;
    while (dds_.assess->take_next_sample(&a, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || a.session_id() != o_.session || a.observer_id() != vut ||
          a.scenario_id() != sc_.id)
        continue;
      if (!dds_.assessment_writer) dds_.assessment_writer = info.publication_handle;
      if (info.publication_handle != *dds_.assessment_writer) {
        Intrude("a second writer of risk assessments for vessel '" + vut +
                "' (two processes claim to be the vessel under test)");
        continue;
      }
      const bool known = std::any_of(contacts_.begin(), contacts_.end(),
                                     [&](const Sim& c) { return c.spec->id == a.contact_id(); });
      const auto role = idl::FromMsgAssessedRole(a.role());
      if (!known || !role) {
        ++out_.ignored_assessments;
        spdlog::debug("scenario {}: risk assessment of '{}' (role {}) ignored: {}", sc_.id,
                      a.contact_id(), static_cast<std::uint32_t>(a.role()),
                      known ? "unknown role" : "not a contact of this scenario");
        continue;
      }
      a.tick(k);
      a.t_s(t);
      pending_assessments_[a.contact_id()] = a;  // the last of the tick
    }
  }

  // The assessments of TakeAssessments that change what was forwarded, in
  // contact order, recorded in the event log; the pending ones are cleared.
  std::vector<msg::RiskAssessment> ForwardAssessments() {
    std::vector<msg::RiskAssessment> out;
    for (auto& [contact, a] : pending_assessments_) {
      const std::pair<bool, evaluator::AssessedRole> now{a.risk_of_collision(),
                                                         *idl::FromMsgAssessedRole(a.role())};
      auto [last, fresh] = last_assessment_.try_emplace(contact, now);
      if (!fresh && last->second == now) continue;
      last->second = now;
      ++out_.assessments;
      events_.Write({{"event", "risk_assessment"},
                     {"contact", contact},
                     {"risk", now.first},
                     {"role", evaluator::AssessedRoleName(now.second)},
                     {"tick", a.tick()},
                     {"t_s", a.t_s()}});
      out.push_back(std::move(a));
    }
    pending_assessments_.clear();
    return out;
  }

  // Records truth at t and checks roles (Alg. 3, judged like the evaluator)
  // and the end condition; true when every encounter is past CPA and opened.
  bool RecordTruth(std::uint64_t k, const evaluator::State& vut_now) {
    const double t = vut_now.t_s;
    const VesselIdentity& vut = *so_.vessel;
    tracks_->Row(vut.vessel_id, WithGroundTrack(vut_now), vut.vessel_type, vut.length_m);
    bool all_done = !contacts_.empty();
    for (auto& c : contacts_) {
      c.state.t_s = t;
      tracks_->Row(c.spec->id, WithGroundTrack(c.state), c.spec->type, c.spec->length_m,
                   c.spec->kind);
      const double range = (c.state.pos_m - vut_now.pos_m).norm();
      const bool opening = range > c.last_range;
      if (range <= cfg_.ranges_m.detect) c.met = true;
      if (c.met && !c.checked && !opening) CheckRole(t, vut_now, range, c);
      // Done while it is beyond R_detect + hysteresis and not closing: not
      // once and for all, since a contact that turns back (a colregs contact
      // resuming its course) starts a new meeting the evaluator must see
      // open too, or it is judged incomplete.
      if (range > r_end_ && (c.met || k > 0)) {
        if (opening) c.done = true;
        if (range < c.last_range) c.done = false;
      } else {
        c.done = false;
      }
      c.last_range = range;
      all_done = all_done && c.done;
    }
    tracks_->Flush();
    return all_done;
  }

  void CheckRole(double t, const evaluator::State& vut_now, double range, Sim& c) {
    const evaluator::Role r = evaluator::RoleFromStates(
        vut_now, c.state, cfg_, nullptr,
        {.own = evaluator::VesselKind::kPowerDriven, .contact = c.spec->kind});
    if (r == evaluator::Role::kNone && range > cfg_.ranges_m.minimum) return;
    c.checked = true;
    out_.role_checks.push_back({c.spec->id, c.spec->intended_role, r, t});
    events_.Write(
        {{"event", "role_check"},
         {"contact", c.spec->id},
         {"produced", evaluator::RoleName(r)},
         {"intended", RoleOrNull(c.spec->intended_role) ? RoleOrNull(c.spec->intended_role) : ""},
         {"t_s", t}});
    if (c.spec->intended_role && *c.spec->intended_role != r)
      spdlog::warn("scenario {}: contact {} produced {} where the suite intends {}", sc_.id,
                   c.spec->id, evaluator::RoleName(r), evaluator::RoleName(*c.spec->intended_role));
  }

  // Blocks (kTruthBlockS per try) while an evaluator is behind; never forever.
  void PublishTruth(std::uint64_t k, double t, const evaluator::State& vut_now) {
    const VesselIdentity& vut = *so_.vessel;
    msg::TruthFrame f;
    f.session_id(o_.session);
    f.scenario_id(sc_.id);
    f.tick(k);
    f.t_s(t);
    f.vessels().push_back(StateMsg(vut.vessel_id, k, vut_now, vut.vessel_type, vut.length_m));
    for (const auto& c : contacts_) f.vessels().push_back(StateMsg(c, k));
    f.assessments(ForwardAssessments());
    bool written = false;
    for (int attempt = 0; attempt < kTruthWriteTries && !p_.stop_ && !written; ++attempt)
      written = dds_.truth->write(&f);
    if (!written) spdlog::warn("scenario {}: truth frame of tick {} not delivered", sc_.id, k);
    last_truth_tick_ = static_cast<std::int64_t>(k);
  }

  void Integrate(const evaluator::State& vut_now) {
    if (!self_reported_)
      vut_state_ = proctor::Integrate(vut_now, vut_order_, vut_limits_, sc_.current_set_deg,
                                      sc_.current_drift_mps, sc_.tick_s);
    for (auto& c : contacts_) {
      const HelmOrder o = c.pilot->Decide(c.state, vut_now);
      const KinematicLimits lim{
          std::max(c.state.speed_mps, kContactMinSpeedCapMps) * kContactSpeedFactor,
          kContactMaxTurnRateDps, kContactMaxAccelMps2};
      c.state = proctor::Integrate(c.state, o, lim, sc_.current_set_deg, sc_.current_drift_mps,
                                   sc_.tick_s);
    }
  }

  // The vessel under test is power-driven, under way using engine, whatever
  // a self-reporting vessel claims (docs/scenarios.md, "Kinds of vessel").
  msg::VesselState StateMsg(const std::string& id, std::uint64_t k, const evaluator::State& s,
                            const std::string& type, double length_m) const {
    return idl::ToVesselStateMsg(s, {.session = o_.session,
                                     .scenario = sc_.id,
                                     .vessel_id = id,
                                     .tick = k,
                                     .vessel_type = type,
                                     .length_m = length_m,
                                     .kind = evaluator::VesselKind::kPowerDriven,
                                     .nav_status = 0});
  }
  msg::VesselState StateMsg(const Sim& c, std::uint64_t k) const {
    msg::VesselState m = StateMsg(c.spec->id, k, c.state, c.spec->type, c.spec->length_m);
    m.kind(idl::ToMsgKind(c.spec->kind));
    m.nav_status(static_cast<std::uint32_t>(NavStatusOf(*c.spec)));
    return m;
  }

  bool IsContactId(const std::string& id) const {
    for (const Scenario& sc : suite_.scenarios)
      for (const ContactSpec& c : sc.contacts)
        if (c.id == id) return true;
    return false;
  }

  Proctor& p_;
  Dds& dds_;
  const ProctorOptions& o_;
  const Suite& suite_;
  const Scenario& sc_;
  const evaluator::EvalConfig cfg_;  // the suite's, with this scenario's visibility
  std::string refused_;              // why a Join was refused, for the outcome
  const std::size_t index_;
  SuiteOutcome& so_;
  const Clock::time_point wall0_ = Clock::now();
  ScenarioOutcome out_;
  EventLog events_;
  std::optional<evaluator::io::TrackCsvWriter> tracks_;
  std::int64_t last_truth_tick_ = -1;
  // The last assessment forwarded per contact, and those taken for this
  // tick's truth frame (TakeAssessments, ForwardAssessments).
  std::map<std::string, std::pair<bool, evaluator::AssessedRole>> last_assessment_;
  std::map<std::string, msg::RiskAssessment> pending_assessments_;
  bool self_reported_ = false;
  KinematicLimits vut_limits_;
  evaluator::State vut_state_;
  HelmOrder vut_order_;
  std::vector<Sim> contacts_;
  SplitMix64 noise_{sc_.noise_seed};
  double r_end_ = 0.0;
  std::uint64_t consecutive_missed_ = 0;
  std::string vut_fault_;  // the vessel's own reason to abandon the scenario (HelmCommand.fault)
  Clock::time_point run0_;
  std::string end_reason_ = "time limit";
};

namespace {

// The options a program may get wrong that the CLI checks itself (--rate):
// checked before any DDS entity exists, so that a Proctor built in code
// fails with the value named instead of dividing by it.
ProctorOptions Checked(ProctorOptions o) {
  if (!o.lockstep &&
      !(std::isfinite(o.clock_rate) && o.clock_rate > 0.0 && o.clock_rate <= kMaxClockRate))
    throw common::Error("usage.416", "ProctorOptions::clock_rate " +
                                         common::FormatNumber(o.clock_rate) +
                                         " must be a finite number in (0, 1e6] on the "
                                         "real-time clock");
  return o;
}

}  // namespace

Proctor::Proctor(ProctorOptions options)
    : options_(Checked(std::move(options))), dds_(std::make_unique<Dds>(options_)) {
  common::MakePrivateDirs(options_.out_dir + "/tracks");
}

Proctor::~Proctor() = default;

void Proctor::WriteOutcome(const SuiteOutcome& out) const {
  common::WriteFileAtomically(options_.out_dir + "/outcome.json", ToJson(out).dump(2) + "\n");
}

void Proctor::RefuseSessionInUse() const {
  // A proctor that is running has announced its state; one that is still
  // probing has not, so of two proctors only the newcomer refuses. Two that
  // start within the probe window of each other both go on (warned).
  const auto now = Clock::now();
  const auto quiet_deadline = now + Wall(options_.session_probe_s);
  const auto matched_deadline = now + Wall(kSessionProbeMatchedS);
  bool matched = false;
  while (!stop_) {
    if (dds_->OtherAnnouncementSeen())
      throw common::Error("dds.103",
                          "session " + options_.session + " is already in use on DDS domain " +
                              std::to_string(options_.domain_id) +
                              " (another proctor announces it); choose another --session");
    matched |= dds_->OtherAnnouncerMatched();
    const auto t = Clock::now();
    if (t >= (matched ? matched_deadline : quiet_deadline)) break;
    std::this_thread::sleep_for(kObserverMatchPoll);
  }
  if (matched)
    spdlog::warn(
        "another proctor of session {} started at the same time; the two runs may "
        "interfere",
        options_.session);
}

SuiteOutcome Proctor::Run(const Suite& suite,
                          const std::function<void(const ScenarioOutcome&)>& progress,
                          const std::function<void(const TickProgress&)>& ticking) {
  ticking_ = ticking;
  RefuseSessionInUse();
  SuiteOutcome out;
  out.session = options_.session;
  out.suite_name = suite.name;
  out.suite_source = suite.source;
  out.clock_mode = options_.lockstep ? "lock-step" : "real-time";
  out.clock_rate = options_.lockstep ? 0.0 : options_.clock_rate;
  for (std::size_t i = 0; i < suite.scenarios.size() && !stop_; ++i) {
    common::SetLogScenario(suite.scenarios[i].id);
    out.scenarios.push_back(ScenarioRun(*this, suite, i, &out).Run());
    common::SetLogScenario("");
    if (progress) progress(out.scenarios.back());
    WriteOutcome(out);
  }
  out.complete = true;
  WriteOutcome(out);
  // Let vessels and evaluators receive the final FINISHED before we vanish.
  dds_->announce->wait_for_acknowledgments(DurationOf(kFinalAckS));
  dds_->truth->wait_for_acknowledgments(DurationOf(kFinalAckS));
  return out;
}

}  // namespace roadtest::proctor
