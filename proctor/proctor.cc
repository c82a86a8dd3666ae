#include "proctor/proctor.h"

#include <chrono>
#include <cstdio>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "common/angles.h"
#include "common/error.h"
#include "evaluator/explanation.h"
#include "idl/roadtest.h"
#include "idl/roadtestPubSubTypes.h"
#include "idl/topics.h"
#include "proctor/contact_pilot.h"
#include "proctor/kinematics.h"
#include "proctor/random.h"

namespace roadtest::proctor {
namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using idl::Topic;

// All DDS entities of the proctor, created once.
struct Proctor::Dds {
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  std::map<Topic, fdds::Topic*> topics;
  fdds::DataWriter *announce = nullptr, *assignment = nullptr, *tick = nullptr, *state = nullptr,
                   *perception = nullptr, *truth = nullptr;
  fdds::DataReader *join = nullptr, *helm = nullptr, *state_in = nullptr;

  ~Dds() {
    if (participant) {
      participant->delete_contained_entities();
      fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    }
  }
  template <typename T>
  static void Check(T* p, const char* what) {
    if (!p) throw common::Error("dds.102", std::string("cannot create the DDS ") + what);
  }
};

namespace {

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

eprosima::fastrtps::Duration_t DurationOf(double s) {
  if (s < 0) s = 0;
  const auto sec = static_cast<int32_t>(s);
  return eprosima::fastrtps::Duration_t(sec, static_cast<uint32_t>((s - sec) * 1e9));
}

msg::VesselState ToMsg(const std::string& session, const std::string& scenario,
                       const std::string& id, std::uint64_t tick, const evaluator::State& s,
                       const std::string& type, double length) {
  msg::VesselState m;
  m.session_id(session);
  m.scenario_id(scenario);
  m.vessel_id(id);
  m.tick(tick);
  m.t_s(s.t_s);
  m.x_m(s.pos_m.x());
  m.y_m(s.pos_m.y());
  m.heading_deg(s.heading_deg);
  m.speed_mps(s.speed_mps);
  m.cog_deg(s.cog_deg.value_or(s.heading_deg));
  m.sog_mps(s.sog_mps.value_or(s.speed_mps));
  m.vessel_type(type);
  m.length_m(length);
  return m;
}

evaluator::State FromMsg(const msg::VesselState& m) {
  evaluator::State s;
  s.t_s = m.t_s();
  s.pos_m = {m.x_m(), m.y_m()};
  s.heading_deg = common::Wrap360(m.heading_deg());
  s.speed_mps = m.speed_mps();
  s.cog_deg = common::Wrap360(m.cog_deg());
  s.sog_mps = m.sog_mps();
  return s;
}

// Event log: one JSON object per line, flushed as it goes.
class EventLog {
 public:
  explicit EventLog(const std::string& path) : f_(std::fopen(path.c_str(), "w")) {
    if (!f_) throw common::Error("output.302", path + ": cannot write the event log");
  }
  ~EventLog() {
    if (f_) std::fclose(f_);
  }
  void Write(nlohmann::json e) {
    e["wall_s"] = Seconds(Clock::now() - start_);
    std::fputs((e.dump() + "\n").c_str(), f_);
    std::fflush(f_);
  }

 private:
  std::FILE* f_;
  Clock::time_point start_ = Clock::now();
};

// Truth track log in the track CSV of `roadtest evaluate`.
class TrackLog {
 public:
  explicit TrackLog(const std::string& path) : f_(std::fopen(path.c_str(), "w")) {
    if (!f_) throw common::Error("output.302", path + ": cannot write the track log");
    std::fputs("time,id,x,y,heading,speed,cog,sog,type,length\n", f_);
  }
  ~TrackLog() {
    if (f_) std::fclose(f_);
  }
  void Row(const std::string& id, const evaluator::State& s, const std::string& type,
           double length) {
    std::fprintf(f_, "%.3f,%s,%.3f,%.3f,%.3f,%.4f,%.3f,%.4f,%s,%.2f\n", s.t_s, id.c_str(),
                 s.pos_m.x(), s.pos_m.y(), s.heading_deg, s.speed_mps,
                 s.cog_deg.value_or(s.heading_deg), s.sog_mps.value_or(s.speed_mps), type.c_str(),
                 length);
  }
  void Flush() { std::fflush(f_); }

 private:
  std::FILE* f_;
};

const char* RoleOrNull(const std::optional<evaluator::Role>& r) {
  return r ? evaluator::RoleName(*r) : nullptr;
}

}  // namespace

nlohmann::json ToJson(const SuiteOutcome& o) {
  nlohmann::json scen = nlohmann::json::array();
  for (const auto& s : o.scenarios) {
    nlohmann::json checks = nlohmann::json::array();
    for (const auto& c : s.role_checks) {
      checks.push_back(
          {{"contact", c.contact},
           {"intended_role",
            c.intended ? nlohmann::json(evaluator::RoleName(*c.intended)) : nlohmann::json()},
           {"produced_role",
            c.produced ? nlohmann::json(evaluator::RoleName(*c.produced)) : nlohmann::json()},
           {"t_s", c.t_s},
           {"ok", c.ok()}});
    }
    scen.push_back({{"id", s.id},
                    {"status", s.status},
                    {"reason", s.reason},
                    {"truth_mode", s.truth_mode},
                    {"track_log", s.track_log},
                    {"role_checks", checks},
                    {"ticks", s.ticks},
                    {"missed_ticks", s.missed_ticks},
                    {"stale_commands", s.stale_commands},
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
          {"vessel", vessel},
          {"scenarios", scen}};
}

Proctor::Proctor(ProctorOptions options)
    : options_(std::move(options)), dds_(std::make_unique<Dds>()) {
  const auto part =
      idl::SessionPublisherQos(options_.session);  // validates the session id (dds.101)
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos pqos = options_.loopback
                                        ? idl::LoopbackParticipantQos("roadtest-proctor")
                                        : fdds::PARTICIPANT_QOS_DEFAULT;
  dds_->participant =
      factory->create_participant(static_cast<fdds::DomainId_t>(options_.domain_id), pqos);
  Dds::Check(dds_->participant, "participant");
  for (Topic t : idl::kAllTopics) {
    fdds::TypeSupport ts = idl::MakeTypeSupport(t);
    ts.register_type(dds_->participant);
    auto* topic = dds_->participant->create_topic(std::string(idl::TopicName(t)),
                                                  ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    Dds::Check(topic, "topic");
    dds_->topics[t] = topic;
  }
  dds_->publisher = dds_->participant->create_publisher(part);
  Dds::Check(dds_->publisher, "publisher");
  dds_->subscriber =
      dds_->participant->create_subscriber(idl::SessionSubscriberQos(options_.session));
  Dds::Check(dds_->subscriber, "subscriber");
  auto writer = [&](Topic t) {
    auto* w = dds_->publisher->create_datawriter(dds_->topics[t], idl::WriterQos(t));
    Dds::Check(w, "writer");
    return w;
  };
  auto reader = [&](Topic t) {
    auto* r = dds_->subscriber->create_datareader(dds_->topics[t], idl::ReaderQos(t));
    Dds::Check(r, "reader");
    return r;
  };
  dds_->announce = writer(Topic::kSessionAnnounce);
  dds_->assignment = writer(Topic::kAssignment);
  dds_->tick = writer(Topic::kClockTick);
  dds_->state = writer(Topic::kVesselState);
  dds_->perception = writer(Topic::kPerception);
  {
    // A slow evaluator throttles the proctor (write blocks) rather than
    // losing frames; see docs/dds.md.
    fdds::DataWriterQos q = idl::WriterQos(Topic::kTruthFrame);
    q.reliability().max_blocking_time = DurationOf(1.0);
    dds_->truth = dds_->publisher->create_datawriter(dds_->topics[Topic::kTruthFrame], q);
    Dds::Check(dds_->truth, "writer");
  }
  dds_->join = reader(Topic::kJoin);
  dds_->helm = reader(Topic::kHelmCommand);
  dds_->state_in = reader(Topic::kVesselState);
  std::filesystem::create_directories(options_.out_dir + "/tracks");
}

Proctor::~Proctor() = default;

SuiteOutcome Proctor::Run(const Suite& suite,
                          const std::function<void(const ScenarioOutcome&)>& progress) {
  SuiteOutcome out;
  out.session = options_.session;
  out.suite_name = suite.name;
  out.suite_source = suite.source;
  out.clock_mode = options_.lockstep ? "lock-step" : "real-time";
  for (std::size_t i = 0; i < suite.scenarios.size(); ++i) {
    if (stop_) break;
    out.scenarios.push_back(RunScenario(suite, i, &out));
    if (progress) progress(out.scenarios.back());
    std::ofstream f(options_.out_dir + "/outcome.json");
    f << ToJson(out).dump(2) << "\n";
  }
  // Let vessels and evaluators receive the final FINISHED before we vanish.
  dds_->announce->wait_for_acknowledgments(DurationOf(3.0));
  dds_->truth->wait_for_acknowledgments(DurationOf(3.0));
  return out;
}

ScenarioOutcome Proctor::RunScenario(const Suite& suite, std::size_t index, SuiteOutcome* so) {
  const Scenario& sc = suite.scenarios[index];
  const evaluator::EvalConfig& cfg = suite.config;
  const auto wall0 = Clock::now();
  ScenarioOutcome out;
  out.id = sc.id;
  EventLog events(options_.out_dir + "/events-" + sc.id + ".jsonl");
  std::int64_t last_truth_tick =
      -1;  // announced with FINISHED so observers know when they have all
  const std::string& session = options_.session;

  auto announce = [&](msg::SessionState st) {
    msg::SessionAnnounce a;
    a.session_id(session);
    a.scenario_id(sc.id);
    a.scenario_index(static_cast<uint32_t>(index));
    a.scenario_count(static_cast<uint32_t>(suite.scenarios.size()));
    a.state(st);
    a.clock_mode(options_.lockstep ? msg::CLOCK_MODE_LOCK_STEP : msg::CLOCK_MODE_REAL_TIME);
    a.tick_period_s(sc.tick_s);
    a.time_limit_s(sc.time_limit_s);
    a.suite_name(suite.name);
    a.suite_sha256(suite.sha256);
    if (so->vessel) a.vessel_id(so->vessel->vessel_id);
    for (const auto& c : sc.contacts)
      if (c.intended_role)
        a.intended_roles().push_back(c.id + "=" + evaluator::RoleName(*c.intended_role));
    a.last_tick(last_truth_tick);
    if (st == msg::SESSION_STATE_FINISHED) {
      a.outcome(out.status);
      a.outcome_reason(out.reason);
    }
    dds_->announce->write(&a);
    events.Write({{"event", "announce"}, {"scenario", sc.id}, {"state", static_cast<int>(st)}});
  };
  auto finish = [&](const std::string& status, const std::string& reason) {
    out.status = status;
    out.reason = reason;
    out.wall_time_s = Seconds(Clock::now() - wall0);
    announce(msg::SESSION_STATE_FINISHED);
    events.Write({{"event", "end"}, {"status", status}, {"reason", reason}});
    return out;
  };

  announce(msg::SESSION_STATE_INITIAL);

  // 1. Wait for the VUT's Join (kept TRANSIENT_LOCAL from earlier scenarios).
  const auto join_deadline = wall0 + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(options_.join_timeout_s));
  while (!so->vessel && !stop_) {
    msg::Join j;
    fdds::SampleInfo info;
    while (dds_->join->take_next_sample(&j, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || j.session_id() != session || !idl::IsValidId(j.vessel_id())) continue;
      so->vessel = VesselIdentity{
          j.vessel_id(),
          j.vendor(),
          j.vessel_name(),
          j.software_version(),
          j.vessel_type(),
          j.length_m(),
          j.max_speed_mps(),
          j.max_turn_rate_dps(),
          j.control_mode() == msg::CONTROL_MODE_SELF_REPORTED ? "self-reported" : "helm-commands"};
      events.Write({{"event", "join"}, {"vessel", j.vessel_id()}, {"vendor", j.vendor()}});
      break;
    }
    if (so->vessel) break;
    if (Clock::now() >= join_deadline) return finish("inconclusive", "vessel did not join");
    dds_->join->wait_for_unread_message(DurationOf(0.05));
  }
  if (!so->vessel) return finish("inconclusive", "stopped");
  const VesselIdentity& vut = *so->vessel;
  const bool self_reported = vut.control_mode == "self-reported";
  out.truth_mode = self_reported ? "self-reported" : "proctor-simulated";
  const KinematicLimits vut_limits{
      vut.max_speed_mps > 0 ? vut.max_speed_mps : 10.0,
      vut.max_turn_rate_dps > 0 ? vut.max_turn_rate_dps : 5.0,
      std::max(0.05, (vut.max_speed_mps > 0 ? vut.max_speed_mps : 10.0) / 20.0)};

  // 2. Assignment.
  {
    msg::Assignment a;
    a.session_id(session);
    a.scenario_id(sc.id);
    a.vessel_id(vut.vessel_id);
    msg::Pose p;
    p.x_m(sc.start.pos_m.x());
    p.y_m(sc.start.pos_m.y());
    p.heading_deg(sc.start.heading_deg);
    p.speed_mps(sc.start.speed_mps);
    a.start_pose(p);
    msg::Route r;
    for (const auto& w : sc.route_m) {
      msg::Waypoint wp;
      wp.x_m(w.x());
      wp.y_m(w.y());
      r.waypoints().push_back(wp);
    }
    r.cruise_speed_mps(sc.cruise_speed_mps > 0 ? sc.cruise_speed_mps : sc.start.speed_mps);
    a.mission(r);
    a.truth_mode(self_reported ? msg::TRUTH_MODE_SELF_REPORTED : msg::TRUTH_MODE_PROCTOR_SIMULATED);
    dds_->assignment->write(&a);
  }
  announce(msg::SESSION_STATE_READY);
  // Perception is VOLATILE: a Join does not mean the vessel's reader has
  // matched yet. Wait (bounded) so that tick 0 is not lost.
  for (int i = 0; i < 100 && !stop_; ++i) {
    fdds::PublicationMatchedStatus st;
    dds_->perception->get_publication_matched_status(st);
    if (st.current_count > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (options_.observers > 0) {
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(options_.join_timeout_s));
    while (!stop_ && Clock::now() < deadline) {
      fdds::PublicationMatchedStatus st;
      dds_->truth->get_publication_matched_status(st);
      if (st.current_count >= options_.observers) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  announce(msg::SESSION_STATE_RUNNING);

  // 3. Vessels. Contacts are placed relative to the VUT's actual start.
  evaluator::State vut_state = sc.start;
  vut_state.t_s = 0.0;
  HelmOrder vut_order{sc.start.heading_deg, sc.start.speed_mps};
  struct Sim {
    const ContactSpec* spec;
    evaluator::State state;
    std::unique_ptr<ContactPilot> pilot;
    double last_range = 1e300;
    bool met = false, done = false;
    std::optional<evaluator::Role> produced;
    bool checked = false;
  };
  std::vector<Sim> contacts;
  auto place = [&]() {
    for (const auto& c : sc.contacts) {
      Sim s{&c, PlaceContact(c, vut_state), nullptr};
      s.pilot = std::make_unique<ContactPilot>(c, s.state, cfg);
      contacts.push_back(std::move(s));
    }
  };
  if (!self_reported) place();

  out.track_log = options_.out_dir + "/tracks/" + sc.id + ".csv";
  TrackLog tracks(out.track_log);
  SplitMix64 noise(sc.noise_seed);
  const double r_end = cfg.ranges_m.detect + cfg.encounter.hysteresis_m;
  const auto n_ticks = static_cast<std::uint64_t>(std::floor(sc.time_limit_s / sc.tick_s + 1e-9));
  std::uint64_t consecutive_missed = 0;
  const auto run0 = Clock::now();
  std::string end_reason = "time limit";

  for (std::uint64_t k = 0; k <= n_ticks && !stop_; ++k) {
    const double t = static_cast<double>(k) * sc.tick_s;
    out.ticks = k + 1;
    out.sim_time_s = t;
    // Publish truth, the VUT's perception, then the tick.
    for (auto& c : contacts) {
      auto m = ToMsg(session, sc.id, c.spec->id, k, c.state, c.spec->type, c.spec->length_m);
      dds_->state->write(&m);
    }
    if (!self_reported || k > 0) {
      auto m = ToMsg(session, sc.id, vut.vessel_id, k, vut_state, vut.vessel_type, vut.length_m);
      if (!self_reported) dds_->state->write(&m);
    }
    {
      msg::Perception p;
      p.session_id(session);
      p.scenario_id(sc.id);
      p.observer_id(vut.vessel_id);
      p.tick(k);
      p.t_s(t);
      evaluator::State own = vut_state;
      own.t_s = t;
      p.own(ToMsg(session, sc.id, vut.vessel_id, k, own, vut.vessel_type, vut.length_m));
      for (auto& c : contacts) {
        const double range = (c.state.pos_m - vut_state.pos_m).norm();
        if (range > sc.detection_range_m) continue;
        msg::ContactReport r;
        r.session_id(session);
        r.scenario_id(sc.id);
        r.observer_id(vut.vessel_id);
        r.contact_id(c.spec->id);
        r.tick(k);
        r.t_s(t);
        const double nx = sc.noise_position_m > 0 ? sc.noise_position_m * noise.Normal() : 0.0;
        const double ny = sc.noise_position_m > 0 ? sc.noise_position_m * noise.Normal() : 0.0;
        const double nh = sc.noise_heading_deg > 0 ? sc.noise_heading_deg * noise.Normal() : 0.0;
        const evaluator::Vec2 pos = c.state.pos_m + evaluator::Vec2{nx, ny};
        r.x_m(pos.x());
        r.y_m(pos.y());
        r.heading_deg(common::Wrap360(c.state.heading_deg + nh));
        r.speed_mps(c.state.speed_mps);
        r.range_m((pos - vut_state.pos_m).norm());
        r.true_bearing_deg(evaluator::TrueBearingDeg(vut_state.pos_m, pos));
        p.contacts().push_back(r);
      }
      dds_->perception->write(&p);
    }
    {
      msg::ClockTick ct;
      ct.session_id(session);
      ct.scenario_id(sc.id);
      ct.tick(k);
      ct.t_s(t);
      dds_->tick->write(&ct);
    }

    // Wait for the answer (lock-step) or for the next wall-clock tick.
    bool answered = false;
    const auto tick_deadline =
        options_.lockstep
            ? Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(options_.tick_timeout_s))
            : run0 + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(static_cast<double>(k + 1) * sc.tick_s));
    while (!stop_) {
      if (self_reported) {
        msg::VesselState m;
        fdds::SampleInfo info;
        while (dds_->state_in->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
          if (!info.valid_data || m.vessel_id() != vut.vessel_id || m.scenario_id() != sc.id)
            continue;
          if (m.tick() == k) {
            vut_state = FromMsg(m);
            vut_state.t_s = t;
            answered = true;
          } else if (m.tick() < k) {
            ++out.stale_commands;
          }
        }
      } else {
        msg::HelmCommand cmd;
        fdds::SampleInfo info;
        while (dds_->helm->take_next_sample(&cmd, &info) == ReturnCode_t::RETCODE_OK) {
          if (!info.valid_data || cmd.vessel_id() != vut.vessel_id || cmd.scenario_id() != sc.id)
            continue;
          if (cmd.tick() == k) {
            vut_order = {common::Wrap360(cmd.desired_heading_deg()),
                         std::max(0.0, cmd.desired_speed_mps())};
            answered = true;
          } else if (!options_.lockstep && cmd.tick() + 1 == k) {
            vut_order = {common::Wrap360(cmd.desired_heading_deg()),
                         std::max(0.0, cmd.desired_speed_mps())};
            ++out.late_answers;  // answered the previous tick after this one was published
          } else {
            ++out.stale_commands;
          }
        }
      }
      if (answered && options_.lockstep) break;
      const auto now = Clock::now();
      if (now >= tick_deadline) break;
      (self_reported ? dds_->state_in : dds_->helm)
          ->wait_for_unread_message(DurationOf(std::min(0.05, Seconds(tick_deadline - now))));
    }
    if (self_reported && k == 0 && answered) place();
    if (answered) {
      consecutive_missed = 0;
    } else {
      ++out.missed_ticks;
      ++consecutive_missed;
      events.Write({{"event", "tick_missed"}, {"tick", k}});
      if (static_cast<int>(consecutive_missed) > options_.max_missed_ticks) {
        tracks.Flush();
        return finish("inconclusive",
                      evaluator::Sentence("vessel unresponsive: %llu consecutive ticks unanswered",
                                          static_cast<unsigned long long>(consecutive_missed)));
      }
      if (self_reported && k == 0) continue;  // nothing placed yet
    }

    // Record truth at t, check roles and the end condition.
    evaluator::State vut_now = vut_state;
    vut_now.t_s = t;
    tracks.Row(vut.vessel_id, vut_now, vut.vessel_type, vut.length_m);
    bool all_done = !contacts.empty();
    for (auto& c : contacts) {
      c.state.t_s = t;
      tracks.Row(c.spec->id, c.state, c.spec->type, c.spec->length_m);
      const double range = (c.state.pos_m - vut_now.pos_m).norm();
      const bool opening = range > c.last_range;
      if (range <= cfg.ranges_m.detect) c.met = true;
      if (c.met && !c.checked && !opening) {
        // The geometry the scenario produced, judged like the evaluator (Alg. 3).
        const evaluator::Role r =
            evaluator::IsStationary(vut_now, cfg) || evaluator::IsStationary(c.state, cfg)
                ? evaluator::Role::kNone
                : evaluator::ClassifyEncounter(evaluator::PoseOf(vut_now, c.state),
                                               evaluator::PredictCpa(vut_now, c.state).r_m, true,
                                               cfg);
        if (r != evaluator::Role::kNone || range <= cfg.ranges_m.minimum) {
          c.checked = true;
          c.produced = r;
          out.role_checks.push_back({c.spec->id, c.spec->intended_role, r, t});
          events.Write(
              {{"event", "role_check"},
               {"contact", c.spec->id},
               {"produced", evaluator::RoleName(r)},
               {"intended",
                RoleOrNull(c.spec->intended_role) ? RoleOrNull(c.spec->intended_role) : ""},
               {"t_s", t}});
        }
      }
      if (opening && range > r_end && (c.met || k > 0)) c.done = true;
      c.last_range = range;
      all_done = all_done && c.done;
    }
    tracks.Flush();
    {
      msg::TruthFrame f;
      f.session_id(session);
      f.scenario_id(sc.id);
      f.tick(k);
      f.t_s(t);
      f.vessels().push_back(
          ToMsg(session, sc.id, vut.vessel_id, k, vut_now, vut.vessel_type, vut.length_m));
      for (const auto& c : contacts)
        f.vessels().push_back(
            ToMsg(session, sc.id, c.spec->id, k, c.state, c.spec->type, c.spec->length_m));
      // Blocks (1 s per try) while an evaluator is behind; never forever.
      for (int attempt = 0; attempt < 30 && !stop_; ++attempt)
        if (dds_->truth->write(&f)) break;
      last_truth_tick = static_cast<std::int64_t>(k);
    }
    if (all_done && k > 0) {
      end_reason = "every encounter passed and opened";
      break;
    }

    // Integrate one tick.
    if (!self_reported)
      vut_state = Integrate(vut_now, vut_order, vut_limits, sc.current_set_deg,
                            sc.current_drift_mps, sc.tick_s);
    for (auto& c : contacts) {
      const HelmOrder o = c.pilot->Decide(c.state, vut_now);
      const KinematicLimits lim{std::max(c.state.speed_mps, 1.0) * 2.0, 10.0, 0.5};
      c.state = Integrate(c.state, o, lim, sc.current_set_deg, sc.current_drift_mps, sc.tick_s);
    }
  }
  for (const auto& c : contacts)
    if (!c.checked)
      out.role_checks.push_back({c.spec->id, c.spec->intended_role, std::nullopt, 0.0});
  if (stop_) return finish("inconclusive", "stopped");
  return finish("completed", end_reason);
}

}  // namespace roadtest::proctor
