#include "service/evaluator_service.h"

#include <chrono>
#include <cstdio>
#include <ctime>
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
#include <ostream>
#include <set>

#include "common/angles.h"
#include "common/error.h"
#include "common/sha256.h"
#include "evaluator/encounter.h"
#include "evaluator/explanation.h"
#include "evaluator/live_feed.h"
#include "idl/roadtest.h"
#include "idl/roadtestPubSubTypes.h"
#include "idl/topics.h"
#include "reports/dossier.h"
#include "reports/profile.h"
#include "reports/signing.h"
#include "reports/verdict.h"
#include "service/rescore.h"

namespace roadtest::service {
namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using idl::Topic;

namespace {

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// Alert levels of Sect. 6.3 / Fig. 17, by range.
enum Level { kNoAlert = 0, kGreen = 1, kYellow = 2, kRed = 3 };

const char* AlertKindName(msg::AlertKind k) {
  switch (k) {
    case msg::ALERT_KIND_RANGE_MINIMUM:
      return "green (range < R_min)";
    case msg::ALERT_KIND_NEAR_MISS:
      return "yellow (range < R_nm)";
    case msg::ALERT_KIND_COLLISION:
      return "red (range < R_col)";
    case msg::ALERT_KIND_COMPLIANCE_LOW:
      return "blue (compliance low)";
    case msg::ALERT_KIND_SAFETY_LOW:
      return "blue (safety low)";
    case msg::ALERT_KIND_STALE_REPORT:
      return "stale report";
  }
  return "?";
}

}  // namespace

struct EvaluatorService::Impl {
  EvaluatorOptions o;
  std::ostream& out;
  std::ostream& err;
  reports::Profile profile;
  evaluator::EvalConfig config;

  fdds::DomainParticipant* participant = nullptr;
  fdds::DataReader *announce = nullptr, *join = nullptr, *assignment = nullptr, *truth = nullptr;
  fdds::DataWriter *alert = nullptr, *result = nullptr;

  struct Scenario {
    std::string id;
    std::uint32_t index = 0, count = 1;
    std::map<std::string, evaluator::Role> intended;
    std::string path;
    std::FILE* log = nullptr;
    std::unique_ptr<evaluator::EncounterEngine> live;
    // Reports to `live` in time order, held alerts.max_report_age_diff_s, so
    // that its frames (and the alerts of the encounters they close) run that
    // far behind the live frame instead of encounter.max_gap_s.
    std::unique_ptr<evaluator::LiveFeed> feed;
    std::map<std::pair<std::string, std::string>, int> level;
    std::set<std::pair<std::string, std::string>> stale;
    std::int64_t last_tick = -1;
    std::uint64_t frames = 0, missing_ticks = 0;
    bool finished = false;
    std::string outcome, reason;
    // FINISHED seen, waiting for the frames published before it (other
    // topics are not ordered with the announcements).
    bool finish_pending = false;
    std::int64_t expected_last_tick = -1;
    Clock::time_point pending_since;
  };
  std::vector<std::unique_ptr<Scenario>> scenarios;
  Scenario* current = nullptr;
  std::string suite_name, suite_sha, vut_id, truth_mode = "proctor-simulated";
  std::optional<reports::VesselIdentity> vessel;
  std::map<std::string, int> tally;
  std::string started_utc;
  bool session_done = false;
  bool last_finished = false;
  std::uint64_t announcements = 0;  // counts as session activity

  Impl(EvaluatorOptions opts, std::ostream& o_, std::ostream& e_)
      : o(std::move(opts)), out(o_), err(e_) {}

  ~Impl() {
    for (auto& s : scenarios)
      if (s->log) std::fclose(s->log);
    if (participant) {
      participant->delete_contained_entities();
      fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    }
  }

  void Setup() {
    profile = reports::LoadProfileFile(o.profile_path);
    const evaluator::EvalConfig base =
        !o.config_path.empty() ? evaluator::LoadConfigFile(o.config_path, o.preset)
                               : evaluator::Preset(o.preset.empty() ? "ship" : o.preset);
    config = reports::EffectiveConfig(profile, base);
    std::filesystem::create_directories(o.out_dir + "/observed");
    const auto pub_qos = idl::SessionPublisherQos(o.session);
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    participant =
        factory->create_participant(static_cast<fdds::DomainId_t>(o.domain_id),
                                    o.loopback ? idl::LoopbackParticipantQos("roadtest-evaluator")
                                               : fdds::PARTICIPANT_QOS_DEFAULT);
    if (!participant) throw common::Error("dds.102", "cannot create the DDS participant");
    std::map<Topic, fdds::Topic*> topics;
    for (Topic t : {Topic::kSessionAnnounce, Topic::kJoin, Topic::kAssignment, Topic::kTruthFrame,
                    Topic::kEvaluatorAlert, Topic::kEncounterResult}) {
      fdds::TypeSupport ts = idl::MakeTypeSupport(t);
      ts.register_type(participant);
      topics[t] = participant->create_topic(std::string(idl::TopicName(t)), ts.get_type_name(),
                                            fdds::TOPIC_QOS_DEFAULT);
      if (!topics[t])
        throw common::Error("dds.102",
                            "cannot create the DDS topic " + std::string(idl::TopicName(t)));
    }
    auto* sub = participant->create_subscriber(idl::SessionSubscriberQos(o.session));
    auto* pub = participant->create_publisher(pub_qos);
    if (!sub || !pub) throw common::Error("dds.102", "cannot create the DDS publisher/subscriber");
    auto reader = [&](Topic t) {
      auto* r = sub->create_datareader(topics[t], idl::ReaderQos(t));
      if (!r)
        throw common::Error("dds.102",
                            "cannot create the DDS reader " + std::string(idl::TopicName(t)));
      return r;
    };
    auto writer = [&](Topic t) {
      auto* w = pub->create_datawriter(topics[t], idl::WriterQos(t));
      if (!w)
        throw common::Error("dds.102",
                            "cannot create the DDS writer " + std::string(idl::TopicName(t)));
      return w;
    };
    {
      // Keep every state change until taken: a FINISHED carries the outcome.
      fdds::DataReaderQos q = idl::ReaderQos(Topic::kSessionAnnounce);
      q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
      q.resource_limits().max_samples = 4096;
      q.resource_limits().max_samples_per_instance = 4096;
      announce = sub->create_datareader(topics[Topic::kSessionAnnounce], q);
      if (!announce)
        throw common::Error("dds.102", "cannot create the DDS reader for session announcements");
    }
    join = reader(Topic::kJoin);
    assignment = reader(Topic::kAssignment);
    truth = reader(Topic::kTruthFrame);
    alert = writer(Topic::kEvaluatorAlert);
    result = writer(Topic::kEncounterResult);
    started_utc = UtcNow();
  }

  void Alert(const std::string& scenario, const std::string& vessel_id, const std::string& contact,
             msg::AlertKind kind, double t, double value, const std::string& message) {
    msg::EvaluatorAlert a;
    a.session_id(o.session);
    a.scenario_id(scenario);
    a.vessel_id(vessel_id);
    a.contact_id(contact);
    a.kind(kind);
    a.t_s(t);
    a.value(value);
    a.message(message);
    alert->write(&a);
    ++tally[AlertKindName(kind)];
    if (!o.quiet) {
      out << "ALERT " << AlertKindName(kind) << " [" << scenario
          << " t=" << evaluator::Sentence("%.1f", t) << "] " << message << "  tally:";
      for (const auto& [k, n] : tally) out << " " << k.substr(0, k.find(' ')) << "=" << n;
      out << std::endl;
    }
  }

  Scenario& Open(const std::string& id) {
    for (auto& s : scenarios)
      if (s->id == id) return *s;
    auto s = std::make_unique<Scenario>();
    s->id = id;
    s->path = o.out_dir + "/observed/" + id + ".csv";
    s->log = std::fopen(s->path.c_str(), "w");
    if (!s->log)
      throw common::Error("output.302", s->path + ": cannot write the observed track log");
    std::fputs("time,id,x,y,heading,speed,cog,sog,type,length\n", s->log);
    Scenario* raw = s.get();
    s->live = std::make_unique<evaluator::EncounterEngine>(
        config,
        [this, raw](evaluator::EncounterResult&& r) {
          if (!vut_id.empty() && r.vessel != vut_id) return;
          if (r.compliance_pct && *r.compliance_pct < config.alerts.compliance_threshold_pct)
            Alert(raw->id, r.vessel, r.contact, msg::ALERT_KIND_COMPLIANCE_LOW, r.t_cpa_s,
                  *r.compliance_pct,
                  evaluator::Sentence("%s toward %s: compliance %.1f %% < %.0f %%",
                                      evaluator::RoleName(r.role), r.contact.c_str(),
                                      *r.compliance_pct, config.alerts.compliance_threshold_pct));
          if (r.safety.score_pct < config.alerts.safety_threshold_pct)
            Alert(raw->id, r.vessel, r.contact, msg::ALERT_KIND_SAFETY_LOW, r.t_cpa_s,
                  r.safety.score_pct,
                  evaluator::Sentence("safety %.1f %% < %.0f %% (CPA %.1f m to %s)",
                                      r.safety.score_pct, config.alerts.safety_threshold_pct,
                                      r.r_cpa_m, r.contact.c_str()));
        },
        evaluator::EncounterEngine::Options{.time_ordered = true});
    s->feed =
        std::make_unique<evaluator::LiveFeed>(s->live.get(), config.alerts.max_report_age_diff_s);
    scenarios.push_back(std::move(s));
    return *scenarios.back();
  }

  void OnFrame(const msg::TruthFrame& f) {
    Scenario& s = Open(f.scenario_id());
    if (s.finished) return;
    current = &s;
    ++s.frames;
    const auto tick = static_cast<std::int64_t>(f.tick());
    if (tick > s.last_tick + 1)
      s.missing_ticks += static_cast<std::uint64_t>(tick - s.last_tick - 1);
    s.last_tick = std::max(s.last_tick, tick);
    std::vector<std::pair<std::string, evaluator::State>> states;
    for (const auto& v : f.vessels()) {
      evaluator::State st;
      st.t_s = v.t_s();
      st.pos_m = {v.x_m(), v.y_m()};
      st.heading_deg = common::Wrap360(v.heading_deg());
      st.speed_mps = v.speed_mps();
      st.cog_deg = common::Wrap360(v.cog_deg());
      st.sog_mps = v.sog_mps();
      // Full precision, so that rescoring the log reproduces every score.
      std::fprintf(s.log, "%.17g,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s,%.17g\n", st.t_s,
                   v.vessel_id().c_str(), st.pos_m.x(), st.pos_m.y(), st.heading_deg, st.speed_mps,
                   *st.cog_deg, *st.sog_mps, v.vessel_type().c_str(), v.length_m());
      s.feed->Offer({.id = v.vessel_id(), .type = v.vessel_type(), .length_m = v.length_m()}, st);
      states.emplace_back(v.vessel_id(), st);
      // Stale: a vessel's report older than the frame by more than the limit.
      if (f.t_s() - st.t_s > config.alerts.max_report_age_diff_s &&
          !s.stale.count({v.vessel_id(), ""})) {
        s.stale.insert({v.vessel_id(), ""});
        Alert(s.id, v.vessel_id(), "", msg::ALERT_KIND_STALE_REPORT, f.t_s(), f.t_s() - st.t_s,
              evaluator::Sentence("report of %s is %.1f s older than the frame",
                                  v.vessel_id().c_str(), f.t_s() - st.t_s));
      }
    }
    std::fflush(s.log);
    // Range alerts for every pair (green < R_min, yellow < R_nm, red < R_col).
    const auto& g = config.ranges_m;
    for (std::size_t i = 0; i < states.size(); ++i)
      for (std::size_t j = i + 1; j < states.size(); ++j) {
        const double r = (states[j].second.pos_m - states[i].second.pos_m).norm();
        const int lvl = r < g.collision   ? kRed
                        : r < g.near_miss ? kYellow
                        : r < g.minimum   ? kGreen
                                          : kNoAlert;
        int& seen = s.level[{states[i].first, states[j].first}];
        if (lvl > seen) {
          seen = lvl;
          const msg::AlertKind kind = lvl == kRed      ? msg::ALERT_KIND_COLLISION
                                      : lvl == kYellow ? msg::ALERT_KIND_NEAR_MISS
                                                       : msg::ALERT_KIND_RANGE_MINIMUM;
          const double limit = lvl == kRed ? g.collision : lvl == kYellow ? g.near_miss : g.minimum;
          Alert(s.id, states[i].first, states[j].first, kind, f.t_s(), r,
                evaluator::Sentence("%s and %s at %.1f m (< %.0f m)", states[i].first.c_str(),
                                    states[j].first.c_str(), r, limit));
        }
      }
    s.feed->FrameDone(f.t_s());
  }

  void Finish(Scenario& s, const std::string& outcome, const std::string& reason) {
    if (s.finished) return;
    s.finished = true;
    s.outcome = outcome;
    s.reason = reason;
    if (s.log) {
      std::fclose(s.log);
      s.log = nullptr;
    }
    s.feed->Finish();
  }

  void OnAnnounce(const msg::SessionAnnounce& a) {
    ++announcements;
    if (!a.suite_name().empty()) suite_name = a.suite_name();
    if (!a.suite_sha256().empty()) suite_sha = a.suite_sha256();
    if (!a.vessel_id().empty()) vut_id = a.vessel_id();
    Scenario& s = Open(a.scenario_id());
    s.index = a.scenario_index();
    s.count = a.scenario_count();
    for (const auto& ir : a.intended_roles()) {
      const auto eq = ir.find('=');
      if (eq == std::string::npos) continue;
      if (auto r = evaluator::RoleFromName(ir.substr(eq + 1))) s.intended[ir.substr(0, eq)] = *r;
    }
    if (a.state() == msg::SESSION_STATE_FINISHED && !s.finished && !s.finish_pending) {
      s.finish_pending = true;
      s.expected_last_tick = a.last_tick();
      s.pending_since = Clock::now();
      s.outcome = a.outcome().empty() ? "completed" : a.outcome();
      s.reason = a.outcome_reason();
    }
  }

  // Completes pending scenarios once their last frame arrived (or after 5 s).
  void CompletePending() {
    for (auto& sp : scenarios) {
      Scenario& s = *sp;
      if (!s.finish_pending || s.finished) continue;
      const bool all = s.last_tick >= s.expected_last_tick;
      if (!all && std::chrono::duration<double>(Clock::now() - s.pending_since).count() < 5.0)
        continue;
      // Frames announced but never received are missing data too.
      if (s.expected_last_tick > s.last_tick)
        s.missing_ticks += static_cast<std::uint64_t>(s.expected_last_tick - s.last_tick);
      Finish(s, s.outcome, s.reason);
      out << "scenario " << s.id << " (" << s.index + 1 << "/" << s.count << "): " << s.outcome
          << (s.reason.empty() ? "" : " - " + s.reason) << ", " << s.frames << " frames observed"
          << (s.feed->late() == 0
                  ? std::string()
                  : evaluator::Sentence(", %zu reports more than %.1f s late left out of the live "
                                        "analysis (the log has them)",
                                        s.feed->late(), config.alerts.max_report_age_diff_s))
          << std::endl;
      if (s.index + 1 >= s.count) last_finished = true;
    }
    // Done when the last scenario finished and none is still waiting for frames.
    bool pending = false;
    for (const auto& sp : scenarios) pending |= sp->finish_pending && !sp->finished;
    if (last_finished && !pending) session_done = true;
  }

  void Drain() {
    msg::SessionAnnounce a;
    fdds::SampleInfo info;
    while (announce->take_next_sample(&a, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data && a.session_id() == o.session) OnAnnounce(a);
    msg::Join j;
    while (join->take_next_sample(&j, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || j.session_id() != o.session) continue;
      vessel = reports::VesselIdentity{.vessel_id = j.vessel_id(),
                                       .vendor = j.vendor(),
                                       .vessel_name = j.vessel_name(),
                                       .software_version = j.software_version(),
                                       .vessel_type = j.vessel_type(),
                                       .length_m = j.length_m(),
                                       .max_speed_mps = j.max_speed_mps()};
      vessel->extra["max_turn_rate_dps"] = evaluator::Sentence("%g", j.max_turn_rate_dps());
      vessel->extra["control_mode"] =
          j.control_mode() == msg::CONTROL_MODE_SELF_REPORTED ? "self-reported" : "helm-commands";
      if (vut_id.empty()) vut_id = j.vessel_id();
    }
    msg::Assignment as;
    while (assignment->take_next_sample(&as, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data && as.session_id() == o.session)
        truth_mode = as.truth_mode() == msg::TRUTH_MODE_SELF_REPORTED ? "self-reported"
                                                                      : "proctor-simulated";
    msg::TruthFrame f;
    while (truth->take_next_sample(&f, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data && f.session_id() == o.session) OnFrame(f);
    CompletePending();
  }

  int Conclude() {
    for (auto& s : scenarios) {
      if (s->finished) continue;
      if (s->finish_pending) {  // its FINISHED arrived: keep the announced outcome
        if (s->expected_last_tick > s->last_tick)
          s->missing_ticks += static_cast<std::uint64_t>(s->expected_last_tick - s->last_tick);
        Finish(*s, s->outcome, s->reason);
      } else {
        Finish(*s, "inconclusive", "session ended before the scenario finished");
      }
    }
    reports::DossierInput in;
    in.session = {o.session, started_utc, UtcNow()};
    in.suite = {suite_name, suite_sha};
    in.profile = profile;
    in.config = config;
    if (vessel) in.vessel = *vessel;
    in.truth_mode = truth_mode;
    in.tool = {"roadtest", ROADTEST_VERSION};
    std::string manifest;
    std::vector<ScenarioScore> scored;
    for (auto& s : scenarios) {
      ScenarioScore sc = ScoreObservedLog(s->path, vut_id, config);
      reports::ScenarioOutcome so;
      so.scenario_id = s->id;
      for (const auto& [contact, role] : s->intended) {
        if (!so.intended_role) so.intended_role = role;
        for (const auto& e : sc.encounters)
          if (e.contact == contact && e.role != role) {
            const std::string m = "intended " + std::string(evaluator::RoleName(role)) +
                                  " toward " + contact + ", evaluated " +
                                  evaluator::RoleName(e.role);
            so.role_mismatch = so.role_mismatch ? *so.role_mismatch + "; " + m : m;
          }
      }
      so.status = s->outcome == "completed" ? reports::ScenarioStatus::kCompleted
                                            : reports::ScenarioStatus::kInconclusive;
      so.reason = s->outcome == "completed" ? ""
                                            : (s->reason.rfind("vessel unresponsive", 0) == 0
                                                   ? reports::kReasonUnresponsive
                                                   : s->reason);
      if (so.status == reports::ScenarioStatus::kCompleted &&
          (s->missing_ticks > 0 || s->frames == 0)) {
        so.status = reports::ScenarioStatus::kInconclusive;
        so.reason = reports::kReasonDataGaps;
      }
      so.encounters = sc.encounters;
      for (const auto& e : so.encounters) {
        msg::EncounterResult m;
        m.session_id(o.session);
        m.scenario_id(s->id);
        m.vessel_id(e.vessel);
        m.contact_id(e.contact);
        m.rule(evaluator::RoleName(e.role));
        m.t_cpa_s(e.t_cpa_s);
        m.r_cpa_m(e.r_cpa_m);
        m.safety_pct(e.safety.score_pct);
        m.compliance_pct(e.compliance_pct.value_or(-1.0));
        m.summary(evaluator::Sentence("%s toward %s: CPA %.1f m, safety %.1f %%",
                                      evaluator::RoleName(e.role), e.contact.c_str(), e.r_cpa_m,
                                      e.safety.score_pct));
        result->write(&m);
      }
      in.run.scenarios.push_back(std::move(so));
      in.tracks[s->id] = sc.tracks;
      manifest += sc.sha256 + "  observed/" + s->id + ".csv\n";
    }
    {
      std::ofstream mf(o.out_dir + "/observed/manifest.sha256");
      mf << manifest;
    }
    in.track_log = {"observed/manifest.sha256", common::Sha256Hex(manifest)};
    const reports::RunVerdict verdict = reports::Judge(in.run, profile, config);
    reports::WriteDossierFiles(o.out_dir, in, verdict);
    if (!o.key_path.empty()) {
      const reports::PrivateKey key = reports::LoadPrivateKey(o.key_path);
      const std::string body = reports::ReadFileBytes(o.out_dir + "/dossier.json");
      std::ofstream env(o.out_dir + "/dossier.json.dsse");
      env << reports::Sign(body, key) << "\n";
    }
    out << "\nverdict per Table 1 category (" << profile.name << "):\n";
    bool fail = false, inconclusive = false;
    for (reports::Category c : reports::kAllCategories) {
      const auto& cv = verdict.At(c);
      out << evaluator::Sentence("  %-5s %-14s %s", reports::CategoryNumeral(c),
                                 reports::VerdictName(cv.verdict), reports::CategoryTitle(c));
      if (!cv.reasons.empty()) out << "  - " << cv.reasons.front();
      out << "\n";
      fail |= cv.verdict == reports::Verdict::kFail;
      inconclusive |= cv.verdict == reports::Verdict::kInconclusive;
    }
    out << "alerts:";
    for (const auto& [k, n] : tally) out << " " << k << "=" << n;
    out << (tally.empty() ? " none" : "") << "\n";
    out << "dossier: " << o.out_dir << "/dossier.json"
        << (o.key_path.empty() ? " (unsigned)" : " (signed: dossier.json.dsse)") << std::endl;
    return fail ? 1 : inconclusive ? 3 : 0;
  }
};

EvaluatorService::EvaluatorService(EvaluatorOptions options, std::ostream& out, std::ostream& err)
    : impl_(std::make_unique<Impl>(std::move(options), out, err)) {
  impl_->Setup();
}

EvaluatorService::~EvaluatorService() = default;

int EvaluatorService::Run() {
  auto last_activity = Clock::now();
  std::uint64_t seen = 0;
  while (!stop_ && !impl_->session_done) {
    impl_->truth->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 50'000'000));
    impl_->Drain();
    std::uint64_t now_seen = 0;
    for (const auto& s : impl_->scenarios) now_seen += s->frames + (s->finished ? 1 : 0);
    now_seen += impl_->announcements;
    if (now_seen != seen || impl_->scenarios.empty()) {
      if (now_seen != seen) last_activity = Clock::now();
      seen = now_seen;
    }
    if (std::chrono::duration<double>(Clock::now() - last_activity).count() >
        impl_->o.idle_timeout_s) {
      impl_->out << "evaluator: no session activity for " << impl_->o.idle_timeout_s
                 << " s; concluding" << std::endl;
      break;
    }
  }
  impl_->Drain();
  return impl_->Conclude();
}

}  // namespace roadtest::service
