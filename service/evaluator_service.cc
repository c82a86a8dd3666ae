#include "service/evaluator_service.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include <spdlog/spdlog.h>

#include "common/angles.h"
#include "common/atomic_file.h"
#include "common/enum_names.h"
#include "common/error.h"
#include "common/log.h"
#include "common/sha256.h"
#include "evaluator/encounter.h"
#include "evaluator/explanation.h"
#include "evaluator/io/track_csv_writer.h"
#include "evaluator/live_feed.h"
#include "evaluator/report.h"
#include "evaluator/risk_assessment.h"
#include "evaluator/safety.h"
#include "idl/participant.h"
#include "idl/roadtest.h"
#include "idl/state.h"
#include "idl/topics.h"
#include "reports/dossier.h"
#include "reports/profile.h"
#include "reports/signing.h"
#include "reports/verdict.h"
#include "service/rescore.h"
#include "service/view_replay.h"

namespace roadtest::service {
namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using idl::Topic;

namespace {

// A FINISHED announcement waits this long for the frames published before
// it (topics are not ordered with one another) before the scenario closes.
constexpr double kPendingFramesGraceS = 5.0;
// The session-announce reader keeps every state change until taken.
constexpr int32_t kAnnounceHistory = 4096;
// Run() wakes at least this often.
constexpr std::int32_t kWaitNs = 50'000'000;

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// How each alert is named in the console and the tally (Sect. 6.3, Fig. 17).
constexpr common::EnumNames<msg::AlertKind, 6> kAlertKindNames{{{
    {msg::ALERT_KIND_RANGE_MINIMUM, "green (range < R_min)"},
    {msg::ALERT_KIND_NEAR_MISS, "yellow (range < R_nm)"},
    {msg::ALERT_KIND_COLLISION, "red (range < R_col)"},
    {msg::ALERT_KIND_COMPLIANCE_LOW, "blue (compliance low)"},
    {msg::ALERT_KIND_SAFETY_LOW, "blue (safety low)"},
    {msg::ALERT_KIND_STALE_REPORT, "stale report"},
}}};

// How the browser view names each alert kind (service/view_replay.h AlertColour).
constexpr common::EnumNames<msg::AlertKind, 6> kAlertViewKinds{{{
    {msg::ALERT_KIND_RANGE_MINIMUM, "range-minimum"},
    {msg::ALERT_KIND_NEAR_MISS, "near-miss"},
    {msg::ALERT_KIND_COLLISION, "collision"},
    {msg::ALERT_KIND_COMPLIANCE_LOW, "compliance-low"},
    {msg::ALERT_KIND_SAFETY_LOW, "safety-low"},
    {msg::ALERT_KIND_STALE_REPORT, "stale-report"},
}}};

// The view's trails keep a sample per vessel at most this often (sim time, s),
// and are sent in batches at most this often (wall time).
constexpr double kTrailStepS = 1.0;
constexpr std::chrono::milliseconds kTrailFlush{250};

// The range alert of each band (none for kClear), and the limit it crossed.
msg::AlertKind RangeAlertKind(evaluator::RangeBand band) {
  switch (band) {
    case evaluator::RangeBand::kCollision:
      return msg::ALERT_KIND_COLLISION;
    case evaluator::RangeBand::kNearMiss:
      return msg::ALERT_KIND_NEAR_MISS;
    case evaluator::RangeBand::kBelowMinimum:
    case evaluator::RangeBand::kClear:
      break;
  }
  return msg::ALERT_KIND_RANGE_MINIMUM;
}
double BandLimit(evaluator::RangeBand band, const evaluator::RangesConfig& g) {
  return band == evaluator::RangeBand::kCollision  ? g.collision
         : band == evaluator::RangeBand::kNearMiss ? g.near_miss
                                                   : g.minimum;
}

}  // namespace

struct EvaluatorService::Impl {
  // One scenario as the service observes it.
  struct Scenario {
    std::string id;
    std::uint32_t index = 0, count = 1;
    std::map<std::string, evaluator::Role> intended;
    /// Restricted visibility from the proctor's announcements (Rule 19).
    std::optional<double> visibility_m;
    std::string path;
    std::optional<evaluator::io::TrackCsvWriter> log;
    // Rule 7: the vessel under test's assessments as the proctor forwarded
    // them in the truth frames (AssessmentsFileOf), and how many.
    std::string assessments_path;
    std::ofstream assessments;
    std::size_t assessment_rows = 0;
    std::unique_ptr<evaluator::EncounterEngine> live;
    // Reports to `live` in time order, held alerts.max_report_age_diff_s, so
    // that its frames (and the alerts of the encounters they close) run that
    // far behind the live frame instead of encounter.max_gap_s.
    std::unique_ptr<evaluator::LiveFeed> feed;
    std::map<std::pair<std::string, std::string>, evaluator::RangeBand> band;
    std::set<std::string> stale;
    std::set<std::string> unknown_kind;  // vessels whose kind this build does not know (warned)
    std::map<std::string, evaluator::VesselKind> kinds;  // latest, of vessels not power-driven
    std::int64_t last_tick = -1;
    std::uint64_t frames = 0, missing_ticks = 0;
    bool finished = false;
    std::string outcome, reason;
    // FINISHED seen, waiting for the frames published before it.
    bool finish_pending = false;
    std::int64_t expected_last_tick = -1;
    Clock::time_point pending_since;
    // The browser view: the scenario was announced to it; its trail samples
    // not yet sent, and each vessel's last trail sample time.
    double time_limit_s = 0.0;
    bool viewed = false;
    nlohmann::json trail = nlohmann::json::object();
    std::map<std::string, double> trail_t;
    Clock::time_point trail_sent{};
  };

  EvaluatorOptions o;
  std::ostream& out;
  reports::Profile profile;
  evaluator::EvalConfig config;
  // Before the profile's overrides: the base column of the dossier's threshold table.
  evaluator::EvalConfig base_config;
  std::optional<reports::PrivateKey> key;

  std::optional<idl::Participant> dds;
  fdds::DataReader *announce = nullptr, *join = nullptr, *assignment = nullptr, *truth = nullptr;
  fdds::DataWriter *alert = nullptr, *result = nullptr;

  std::vector<std::unique_ptr<Scenario>> scenarios;
  std::string suite_name, suite_sha, vut_id, truth_mode = "proctor-simulated";
  std::optional<reports::VesselIdentity> vessel;
  std::map<std::string, reports::VesselIdentity> joined;  // first Join per vessel id
  std::vector<std::string> suite_ids;                     // every scenario of --suite, in order
  std::map<std::string, int> tally;
  std::string started_utc;
  bool session_done = false;
  bool stopping = false;  // Stop() was called: conclude without waiting
  bool last_finished = false;
  std::uint64_t announcements = 0;  // counts as session activity
  std::unique_ptr<ViewServer> view;
  std::optional<Clock::time_point> first_frame_wall;  // for the view's ETA

  Impl(EvaluatorOptions opts, std::ostream& o_) : o(std::move(opts)), out(o_) {}

  // ------------------------------------------------------------------ set-up

  // Everything that can fail is checked here, before the first frame: the
  // profile, the configuration, the key, the output folder and DDS.
  void Setup() {
    profile = reports::LoadProfileFile(o.profile_path);
    const evaluator::EvalConfig base =
        !o.config_path.empty() ? evaluator::LoadConfigFile(o.config_path, o.preset)
                               : evaluator::Preset(o.preset.empty() ? "ship" : o.preset);
    config = reports::EffectiveConfig(profile, base);
    base_config = base;
    if (!o.key_path.empty()) key = reports::LoadPrivateKey(o.key_path);
    if (!o.scenario_list_path.empty()) {
      std::istringstream ids(reports::ReadFileBytes(o.scenario_list_path));
      for (std::string id; std::getline(ids, id);)
        if (!id.empty()) suite_ids.push_back(id);
    }
    common::MakePrivateDirs(o.out_dir + "/observed");
    dds.emplace(idl::Participant::Options{.domain_id = o.domain_id,
                                          .session = o.session,
                                          .name = "roadtest-evaluator",
                                          .network = o.network,
                                          .security = o.security_dir.empty()
                                                          ? idl::SecurityFiles{}
                                                          : idl::SecurityFilesIn(o.security_dir)});
    // Keep every state change until taken: a FINISHED carries the outcome.
    fdds::DataReaderQos announce_qos = idl::ReaderQos(Topic::kSessionAnnounce);
    announce_qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    announce_qos.resource_limits().max_samples = kAnnounceHistory;
    announce_qos.resource_limits().max_samples_per_instance = kAnnounceHistory;
    announce = dds->Reader(Topic::kSessionAnnounce, announce_qos, nullptr);
    join = dds->Reader(Topic::kJoin);
    assignment = dds->Reader(Topic::kAssignment);
    truth = dds->Reader(Topic::kTruthFrame);
    alert = dds->Writer(Topic::kEvaluatorAlert);
    result = dds->Writer(Topic::kEncounterResult);
    started_utc = UtcNow();
    if (o.view) {
      if (o.view->title == "roadtest") o.view->title = "road test " + o.session;
      view = std::make_unique<ViewServer>(*o.view);
      spdlog::info("view: {}", view->url());
    }
  }

  // ------------------------------------------------------------ browser view

  void ViewScenario(Scenario& s) {
    if (!view || s.viewed || vut_id.empty()) return;
    s.viewed = true;
    nlohmann::json intended = nlohmann::json::object();
    for (const auto& [contact, role] : s.intended) intended[contact] = evaluator::RoleName(role);
    nlohmann::json names = nlohmann::json::object();
    if (vessel && !vessel->vessel_name.empty()) names[vut_id] = vessel->vessel_name;
    view->Event("scenario", {{"id", s.id},
                             {"index", s.index},
                             {"count", s.count},
                             {"vut", vut_id},
                             {"time_limit", s.time_limit_s},
                             {"rings", RingsJson(config)},
                             {"thresholds",
                              {{"compliance", config.alerts.compliance_threshold_pct},
                               {"safety", config.alerts.safety_threshold_pct}}},
                             {"intended", intended},
                             {"names", names}});
  }

  void FlushTrail(Scenario& s) {
    if (!view || s.trail.empty()) return;
    view->Event("trail", {{"scenario", s.id}, {"points", s.trail}});
    s.trail = nlohmann::json::object();
    s.trail_sent = Clock::now();
  }

  // Each frame: the vessels now, progress and ETA; every kTrailStepS a trail sample.
  void ViewFrame(Scenario& s, const msg::TruthFrame& f,
                 const std::vector<std::pair<std::string, evaluator::State>>& states) {
    if (!view) return;
    ViewScenario(s);
    if (!s.viewed) return;
    const auto now = Clock::now();
    if (!first_frame_wall) first_frame_wall = now;
    nlohmann::json vessels = nlohmann::json::array();
    for (const auto& [id, st] : states) {
      vessels.push_back({{"id", id},
                         {"x", st.pos_m.x()},
                         {"y", st.pos_m.y()},
                         {"hdg", st.heading_deg},
                         {"sog", st.speed_mps}});
      if (auto k = s.kinds.find(id); k != s.kinds.end())
        vessels.back()["kind"] = evaluator::VesselKindName(k->second);
      auto it = s.trail_t.find(id);
      if (it == s.trail_t.end() || st.t_s - it->second >= kTrailStepS) {
        s.trail_t[id] = st.t_s;
        s.trail[id].push_back({st.t_s, st.pos_m.x(), st.pos_m.y(), st.heading_deg, st.speed_mps});
      }
    }
    if (now - s.trail_sent >= kTrailFlush) FlushTrail(s);
    const double within =
        s.time_limit_s > 0.0 ? std::clamp(f.t_s() / s.time_limit_s, 0.0, 1.0) : 0.0;
    const double done = (s.index + within) / std::max<std::uint32_t>(s.count, 1);
    const double elapsed = std::chrono::duration<double>(now - *first_frame_wall).count();
    view->Frame({{"scenario", s.id},
                 {"tick", f.tick()},
                 {"t", f.t_s()},
                 {"vessels", vessels},
                 {"progress",
                  {{"index", s.index},
                   {"count", s.count},
                   {"scenario_fraction", within},
                   {"elapsed_s", elapsed},
                   {"eta_s", done > 0.0 ? nlohmann::json(elapsed * (1.0 - done) / done)
                                        : nlohmann::json(nullptr)}}}});
  }

  // ------------------------------------------------------------------ alerts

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
    ++tally[kAlertKindNames.Name(kind)];
    if (view) {
      const std::string k = kAlertViewKinds.Name(kind);
      view->Event("alert", {{"scenario", scenario},
                            {"vessel", vessel_id},
                            {"contact", contact},
                            {"kind", k},
                            {"colour", AlertColour(k)},
                            {"t", t},
                            {"value", value},
                            {"message", message}});
    }
    std::string counts;
    for (const auto& [k, n] : tally)
      counts += " " + k.substr(0, k.find(' ')) + "=" + std::to_string(n);
    spdlog::log(o.quiet ? spdlog::level::debug : spdlog::level::warn,
                "ALERT {} [t={}] {}  tally:{}", kAlertKindNames.Name(kind),
                evaluator::Sentence("%.1f", t), message, counts);
  }

  // Blue alerts (Sect. 6.3) of an encounter the live engine closed.
  void OnLiveResult(const Scenario& s, const evaluator::EncounterResult& r) {
    if (!vut_id.empty() && r.vessel != vut_id) return;
    if (view) {
      nlohmann::json e = evaluator::EncounterToJson(r);
      e["scenario"] = s.id;
      view->Event("encounter", e);
    }
    const auto& a = config.alerts;
    if (r.compliance_pct && *r.compliance_pct < a.compliance_threshold_pct)
      Alert(s.id, r.vessel, r.contact, msg::ALERT_KIND_COMPLIANCE_LOW, r.t_cpa_s, *r.compliance_pct,
            evaluator::Sentence("%s toward %s: compliance %.1f %% < %.0f %%",
                                evaluator::RoleName(r.role), r.contact.c_str(), *r.compliance_pct,
                                a.compliance_threshold_pct));
    if (r.safety.score_pct < a.safety_threshold_pct)
      Alert(s.id, r.vessel, r.contact, msg::ALERT_KIND_SAFETY_LOW, r.t_cpa_s, r.safety.score_pct,
            evaluator::Sentence("safety %.1f %% < %.0f %% (CPA %.1f m to %s)", r.safety.score_pct,
                                a.safety_threshold_pct, r.r_cpa_m, r.contact.c_str()));
  }

  // Range alerts for every pair: each band at most once per pair, closer first.
  void RangeAlerts(Scenario& s, double t,
                   const std::vector<std::pair<std::string, evaluator::State>>& states) {
    const auto& g = config.ranges_m;
    for (std::size_t i = 0; i < states.size(); ++i)
      for (std::size_t j = i + 1; j < states.size(); ++j) {
        const double r = (states[j].second.pos_m - states[i].second.pos_m).norm();
        const evaluator::RangeBand band = evaluator::ClassifyRange(r, g);
        auto [it, fresh] =
            s.band.try_emplace({states[i].first, states[j].first}, evaluator::RangeBand::kClear);
        if (band <= it->second) continue;
        it->second = band;
        Alert(s.id, states[i].first, states[j].first, RangeAlertKind(band), t, r,
              evaluator::Sentence("%s and %s at %.1f m (< %.0f m)", states[i].first.c_str(),
                                  states[j].first.c_str(), r, BandLimit(band, g)));
      }
  }

  // --------------------------------------------------------------- scenarios

  Scenario& Open(const std::string& id) {
    for (auto& s : scenarios)
      if (s->id == id) return *s;
    auto s = std::make_unique<Scenario>();
    s->id = id;
    s->path = o.out_dir + "/observed/" + id + ".csv";
    s->log.emplace(s->path);
    s->assessments_path = o.out_dir + "/" + AssessmentsFileOf(id);
    s->assessments.open(s->assessments_path, std::ios::binary | std::ios::trunc);
    s->assessments << evaluator::kRiskReportsCsvHeader << "\n" << std::flush;
    if (!s->assessments)
      throw common::Error("output.302",
                          s->assessments_path + ": cannot create the risk assessment log");
    scenarios.push_back(std::move(s));
    return *scenarios.back();
  }

  // The configuration scenario `s` is judged with: the profile's, with the
  // visibility the proctor assigned (proctor::ScenarioConfig).
  evaluator::EvalConfig ConfigFor(const Scenario& s) const {
    return evaluator::WithVisibility(config, s.visibility_m);
  }

  // The live engine, started at the scenario's first frame: by then its
  // announcement (READY, before the first tick) has told the visibility.
  void StartLive(Scenario& s) {
    Scenario* raw = &s;
    s.live = std::make_unique<evaluator::EncounterEngine>(
        ConfigFor(s), [this, raw](evaluator::EncounterResult&& r) { OnLiveResult(*raw, r); },
        evaluator::EncounterEngine::Options{.time_ordered = true});
    s.feed =
        std::make_unique<evaluator::LiveFeed>(s.live.get(), config.alerts.max_report_age_diff_s);
  }

  // A vessel's kind in a truth frame (Rule 18). A value this build does not
  // know (a proctor built from a newer IDL) is scored as power-driven, with
  // one warning per vessel naming it.
  static evaluator::VesselKind KindOf(Scenario& s, const msg::VesselState& v) {
    if (auto k = idl::FromMsgKind(v.kind())) return *k;
    if (s.unknown_kind.insert(v.vessel_id()).second)
      spdlog::warn(
          "scenario {}: vessel {} has kind {}, unknown to this evaluator; scored as "
          "power-driven",
          s.id, v.vessel_id(), static_cast<std::uint32_t>(v.kind()));
    return evaluator::VesselKind::kPowerDriven;
  }

  void OnFrame(const msg::TruthFrame& f) {
    Scenario& s = Open(f.scenario_id());
    if (s.finished) return;
    if (!s.live) StartLive(s);
    ++s.frames;
    const auto tick = static_cast<std::int64_t>(f.tick());
    if (tick > s.last_tick + 1)
      s.missing_ticks += static_cast<std::uint64_t>(tick - s.last_tick - 1);
    s.last_tick = std::max(s.last_tick, tick);
    std::vector<std::pair<std::string, evaluator::State>> states;
    for (const auto& v : f.vessels()) {
      const evaluator::State st = idl::FromVesselStateMsg(v);
      const evaluator::VesselKind kind = KindOf(s, v);
      if (kind != evaluator::VesselKind::kPowerDriven)
        s.kinds[v.vessel_id()] = kind;
      else
        s.kinds.erase(v.vessel_id());
      s.log->Row(v.vessel_id(), st, v.vessel_type(),
                 v.length_m() > 0 ? std::optional<double>(v.length_m()) : std::nullopt, kind);
      s.feed->Offer({.id = v.vessel_id(), .type = v.vessel_type(), .length_m = v.length_m()}, st,
                    kind);
      states.emplace_back(v.vessel_id(), st);
      // Stale: a vessel's report older than the frame by more than the limit.
      if (f.t_s() - st.t_s > config.alerts.max_report_age_diff_s &&
          s.stale.insert(v.vessel_id()).second)
        Alert(s.id, v.vessel_id(), "", msg::ALERT_KIND_STALE_REPORT, f.t_s(), f.t_s() - st.t_s,
              evaluator::Sentence("report of %s is %.1f s older than the frame",
                                  v.vessel_id().c_str(), f.t_s() - st.t_s));
    }
    s.log->Flush();
    RecordAssessments(s, f);
    ViewFrame(s, f, states);
    RangeAlerts(s, f.t_s(), states);
    s.feed->FrameDone(f.t_s());
  }

  // The vessel under test's Rule 7 assessments in frame `f`, at the tick and
  // time the proctor credited (never the vessel's own), into the scenario's
  // assessment log. One of another vessel, or with a role this build does
  // not know, is left out with a warning.
  void RecordAssessments(Scenario& s, const msg::TruthFrame& f) {
    if (f.assessments().empty() || !s.assessments.is_open()) return;
    for (const msg::RiskAssessment& a : f.assessments()) {
      const auto role = idl::FromMsgAssessedRole(a.role());
      if ((!vut_id.empty() && a.observer_id() != vut_id) || !role ||
          !idl::IsValidId(a.observer_id()) || !idl::IsValidId(a.contact_id()) ||
          !std::isfinite(a.t_s()) || a.t_s() < 0.0) {
        spdlog::warn("scenario {}: a risk assessment of {} about {} (role {}, t {}) left out", s.id,
                     a.observer_id(), a.contact_id(), static_cast<std::uint32_t>(a.role()),
                     a.t_s());
        continue;
      }
      s.assessments << evaluator::RiskReportCsvRow({.vessel = a.observer_id(),
                                                    .contact = a.contact_id(),
                                                    .t_s = a.t_s(),
                                                    .risk = a.risk_of_collision(),
                                                    .role = *role});
      ++s.assessment_rows;
      spdlog::info("scenario {} [t={}]: {} reports {} with {}: {}", s.id,
                   evaluator::Sentence("%.1f", a.t_s()), a.observer_id(),
                   a.risk_of_collision() ? "risk of collision" : "no risk", a.contact_id(),
                   evaluator::AssessedRoleName(*role));
    }
    s.assessments.flush();
    if (!s.assessments)
      throw common::Error("output.303", s.assessments_path +
                                            ": writing the risk assessment log failed; the log "
                                            "is incomplete");
  }

  void Finish(Scenario& s, const std::string& outcome, const std::string& reason) {
    if (s.finished) return;
    s.finished = true;
    s.outcome = outcome;
    s.reason = reason;
    if (s.log) {
      s.log->Close();
      s.log.reset();
    }
    if (s.assessments.is_open()) s.assessments.close();
    if (s.feed) s.feed->Finish();
    if (view && s.viewed) {
      FlushTrail(s);
      view->Event("scenario_end", {{"id", s.id}, {"outcome", outcome}, {"reason", reason}});
    }
  }

  void OnAnnounce(const msg::SessionAnnounce& a) {
    ++announcements;
    if (!a.suite_name().empty()) suite_name = a.suite_name();
    if (!a.suite_sha256().empty()) suite_sha = a.suite_sha256();
    if (!a.vessel_id().empty()) vut_id = a.vessel_id();
    Scenario& s = Open(a.scenario_id());
    s.index = a.scenario_index();
    s.count = a.scenario_count();
    if (a.time_limit_s() > 0.0) s.time_limit_s = a.time_limit_s();
    if (a.visibility_m() > 0.0) {
      if (s.live && s.visibility_m != a.visibility_m())
        spdlog::warn(
            "scenario {}: its visibility ({} m) came after its first frame; the live "
            "results ignore it, the dossier does not",
            s.id, a.visibility_m());
      s.visibility_m = a.visibility_m();
    }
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

  // Frames announced but never received are missing data too.
  static void CountUnreceived(Scenario& s) {
    if (s.expected_last_tick > s.last_tick)
      s.missing_ticks += static_cast<std::uint64_t>(s.expected_last_tick - s.last_tick);
  }

  // Completes pending scenarios once their last frame arrived (or after the grace).
  void CompletePending() {
    for (auto& sp : scenarios) {
      Scenario& s = *sp;
      if (!s.finish_pending || s.finished) continue;
      const bool all = s.last_tick >= s.expected_last_tick;
      if (!all && std::chrono::duration<double>(Clock::now() - s.pending_since).count() <
                      kPendingFramesGraceS)
        continue;
      CountUnreceived(s);
      Finish(s, s.outcome, s.reason);
      spdlog::info("scenario {} ({}/{}): {}{}, {} frames observed{}", s.id, s.index + 1, s.count,
                   s.outcome, s.reason.empty() ? "" : " - " + s.reason, s.frames,
                   !s.feed || s.feed->late() == 0
                       ? std::string()
                       : evaluator::Sentence(", %zu reports more than %.1f s late left out of the "
                                             "live analysis (the log has them)",
                                             s.feed->late(), config.alerts.max_report_age_diff_s));
      if (s.index + 1 >= s.count) last_finished = true;
    }
    // Done when the last scenario finished and none is still waiting for frames.
    bool pending = false;
    for (const auto& sp : scenarios) pending |= sp->finish_pending && !sp->finished;
    if (last_finished && !pending) session_done = true;
  }

  // Every vessel that joined, first Join per id; the vessel under test is
  // the one the proctor assigned (the proctor binds the session to the first
  // Join), so both name the same vessel whoever joins later.
  void TakeJoins() {
    msg::Join j;
    fdds::SampleInfo info;
    while (join->take_next_sample(&j, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || j.session_id() != o.session || joined.count(j.vessel_id())) continue;
      reports::VesselIdentity v{.vessel_id = j.vessel_id(),
                                .vendor = j.vendor(),
                                .vessel_name = j.vessel_name(),
                                .software_version = j.software_version(),
                                .vessel_type = j.vessel_type(),
                                .length_m = j.length_m(),
                                .max_speed_mps = j.max_speed_mps()};
      v.extra["max_turn_rate_dps"] = evaluator::Sentence("%g", j.max_turn_rate_dps());
      v.extra["control_mode"] =
          j.control_mode() == msg::CONTROL_MODE_SELF_REPORTED ? "self-reported" : "helm-commands";
      joined.emplace(j.vessel_id(), std::move(v));
    }
    if (!vut_id.empty() && joined.count(vut_id)) vessel = joined.at(vut_id);
  }

  void Drain() {
    msg::SessionAnnounce a;
    fdds::SampleInfo info;
    while (announce->take_next_sample(&a, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data && a.session_id() == o.session) OnAnnounce(a);
    TakeJoins();
    msg::Assignment as;
    while (assignment->take_next_sample(&as, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data && as.session_id() == o.session) {
        truth_mode = as.truth_mode() == msg::TRUTH_MODE_SELF_REPORTED ? "self-reported"
                                                                      : "proctor-simulated";
        if (vut_id.empty()) vut_id = as.vessel_id();  // the proctor's binding
      }
    TakeJoins();  // names the assigned vessel once both are known
    msg::TruthFrame f;
    while (truth->take_next_sample(&f, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data && f.session_id() == o.session) OnFrame(f);
    CompletePending();
  }

  // --------------------------------------------------------------- the dossier

  // The scenario as the dossier records it: scored from the observed log.
  reports::ScenarioOutcome Outcome(const Scenario& s, ScenarioScore* score, bool assessed) const {
    *score =
        ScoreObservedLog(s.path, vut_id, ConfigFor(s),
                         assessed ? std::optional<std::string>(s.assessments_path) : std::nullopt);
    reports::ScenarioOutcome so;
    so.scenario_id = s.id;
    so.visibility_m = s.visibility_m;
    so.rule18_contacts = score->rule18_vessels;
    for (const auto& [contact, role] : s.intended) {
      if (!so.intended_role) so.intended_role = role;
      so.intended_roles[contact] = role;
      bool met = false;
      auto note = [&so](const std::string& m) {
        so.role_mismatch = so.role_mismatch ? *so.role_mismatch + "; " + m : m;
      };
      for (const auto& e : score->encounters) {
        if (e.contact != contact) continue;
        met = true;
        if (e.role != role)
          note("intended " + std::string(evaluator::RoleName(role)) + " toward " + contact +
               ", evaluated " + evaluator::RoleName(e.role));
      }
      // An intended role never met is no role check passed (the proctor's
      // outcome.json says so too).
      if (!met && s.outcome == "completed")
        note("intended " + std::string(evaluator::RoleName(role)) + " toward " + contact +
             ", no encounter");
    }
    const bool completed = s.outcome == "completed";
    so.status =
        completed ? reports::ScenarioStatus::kCompleted : reports::ScenarioStatus::kInconclusive;
    so.reason = completed
                    ? ""
                    : (s.reason.rfind("vessel unresponsive", 0) == 0 ? reports::kReasonUnresponsive
                                                                     : s.reason);
    if (completed && (s.missing_ticks > 0 || s.frames == 0)) {
      so.status = reports::ScenarioStatus::kInconclusive;
      so.reason = reports::kReasonDataGaps;
    }
    so.encounters = score->encounters;
    return so;
  }

  void PublishResults(const Scenario& s, const std::vector<evaluator::EncounterResult>& rs) {
    for (const auto& e : rs) {
      msg::EncounterResult m = idl::ToEncounterResultMsg(e, o.session, s.id);
      result->write(&m);
    }
  }

  // The proctor's files (tracks, events, outcome.json; not its log, which it
  // writes until it exits), relative to out_dir, once its outcome.json is
  // there: the proctor writes it last.
  std::vector<reports::FileRef> ProctorFiles() const {
    namespace fs = std::filesystem;
    std::vector<reports::FileRef> files;
    if (o.proctor_dir.empty()) return files;
    const fs::path outcome = fs::path(o.proctor_dir) / "outcome.json";
    // Stopped (the run saw the proctor die): bind what is there at once.
    const auto deadline =
        Clock::now() + std::chrono::duration<double>(stopping ? 0.0 : o.proctor_wait_s);
    while (!ProctorOutcomeComplete(outcome.string()) && Clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!ProctorOutcomeComplete(outcome.string()))
      spdlog::warn("{} is not final after {} s; the proctor's files are bound as they are",
                   outcome.string(), o.proctor_wait_s);
    std::error_code ec;
    for (const auto& e : fs::recursive_directory_iterator(o.proctor_dir, ec)) {
      if (!e.is_regular_file() || e.path().extension() == ".log") continue;
      if (e.path().string().find(".tmp.") != std::string::npos) continue;
      files.push_back({fs::relative(e.path(), o.out_dir).string(),
                       reports::Sha256HexOfFile(e.path().string())});
    }
    std::sort(files.begin(), files.end(),
              [](const auto& a, const auto& b) { return a.path < b.path; });
    return files;
  }

  // Per scenario, the proctor's tick accounting from its outcome.json.
  std::map<std::string, nlohmann::json> ProctorStats() const {
    std::map<std::string, nlohmann::json> stats;
    if (o.proctor_dir.empty()) return stats;
    std::ifstream f(o.proctor_dir + "/outcome.json");
    const nlohmann::json j = nlohmann::json::parse(f, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object() || !j.contains("scenarios") || !j["scenarios"].is_array()) return stats;
    for (const auto& sc : j["scenarios"]) {
      if (!sc.is_object() || !sc.contains("id") || !sc["id"].is_string()) continue;
      nlohmann::json e = nlohmann::json::object();
      for (const char* k :
           {"ticks", "missed_ticks", "late_answers", "stale_commands", "wall_time_s", "contacts"})
        if (sc.contains(k)) e[k] = sc[k];
      stats[sc["id"].get<std::string>()] = e;
    }
    return stats;
  }

  reports::DossierInput DossierInputOf() {
    reports::DossierInput in;
    in.session = {o.session, started_utc, UtcNow()};
    in.suite = {suite_name, suite_sha};
    in.profile = profile;
    in.config = config;
    in.base_config = base_config;
    if (vessel) in.vessel = *vessel;
    in.truth_mode = truth_mode;
    in.tool = {"roadtest", ROADTEST_VERSION};
    std::string manifest;
    // Rule 7 is scored when the vessel reported anywhere in the run.
    for (const auto& s : scenarios) in.run.risk_assessments += s->assessment_rows;
    for (auto& s : scenarios) {
      ScenarioScore score;
      in.run.scenarios.push_back(Outcome(*s, &score, in.run.risk_assessments > 0));
      PublishResults(*s, score.encounters);
      in.tracks[s->id] = score.tracks;
      manifest += score.sha256 + "  observed/" + s->id + ".csv\n";
      if (std::filesystem::exists(s->assessments_path))
        manifest +=
            reports::Sha256HexOfFile(s->assessments_path) + "  " + AssessmentsFileOf(s->id) + "\n";
    }
    common::WriteFileAtomically(o.out_dir + "/observed/manifest.sha256", manifest);
    in.track_log = {"observed/manifest.sha256", common::Sha256Hex(manifest)};
    in.run.conditions.dds_security = !o.security_dir.empty();
    in.run.conditions.certifier_key = key.has_value() && !o.development_key;
    in.signing_key = !key ? "none" : o.development_key ? "development" : "certifier";
    if (key) in.signing_key_id = key->KeyId();
    in.files = ProctorFiles();
    in.proctor_stats = ProctorStats();
    return in;
  }

  static nlohmann::json ViewVerdict(const reports::RunVerdict& verdict) {
    nlohmann::json cats = nlohmann::json::array();
    for (reports::Category c : reports::kAllCategories) {
      const auto& cv = verdict.At(c);
      cats.push_back({{"category", reports::CategoryNumeral(c)},
                      {"title", reports::CategoryTitle(c)},
                      {"verdict", reports::VerdictName(cv.verdict)},
                      {"reasons", cv.reasons}});
    }
    return {{"overall", reports::VerdictName(verdict.overall)}, {"categories", cats}};
  }

  // The verdict table on stdout; the exit status of the session.
  int PrintVerdict(const reports::RunVerdict& verdict) {
    out << "\nverdict per Table 1 category (" << profile.name << "):\n";
    bool fail = false, inconclusive = false;
    for (reports::Category c : reports::kAllCategories) {
      const auto& cv = verdict.At(c);
      out << evaluator::Sentence("  %-5s %-14s %s", reports::CategoryNumeral(c),
                                 reports::VerdictName(cv.verdict), reports::CategoryTitle(c));
      // Every reason: the first on the category's line, the rest below it.
      for (std::size_t i = 0; i < cv.reasons.size(); ++i)
        out << (i == 0 ? "  - " : "\n          - ") << cv.reasons[i];
      out << "\n";
      fail |= cv.verdict == reports::Verdict::kFail;
      inconclusive |= cv.verdict == reports::Verdict::kInconclusive;
    }
    out << "alerts:";
    for (const auto& [k, n] : tally) out << " " << k << "=" << n;
    out << (tally.empty() ? " none" : "") << "\n";
    out << "dossier: " << o.out_dir << "/dossier.json"
        << (key ? " (signed: dossier.json.dsse)" : " (unsigned)") << std::endl;
    return fail ? 1 : inconclusive ? 3 : 0;
  }

  int Conclude() {
    for (auto& s : scenarios) {
      if (s->finished) continue;
      if (s->finish_pending) {  // its FINISHED arrived: keep the announced outcome
        CountUnreceived(*s);
        Finish(*s, s->outcome, s->reason);
      } else {
        Finish(*s, "inconclusive", "session ended before the scenario finished");
      }
    }
    for (const std::string& id : suite_ids) {
      const bool started = std::any_of(scenarios.begin(), scenarios.end(),
                                       [&](const auto& s) { return s->id == id; });
      if (!started)
        Finish(Open(id), "inconclusive", "not run: the session ended before this scenario started");
    }
    const reports::DossierInput in = DossierInputOf();
    const reports::RunVerdict verdict = reports::Judge(in.run, profile, config);
    reports::WriteDossierFiles(o.out_dir, in, verdict);
    if (view) view->Event("verdict", ViewVerdict(verdict));
    if (key) {
      const std::string body = reports::ReadFileBytes(o.out_dir + "/dossier.json");
      common::WriteFileAtomically(o.out_dir + "/dossier.json.dsse",
                                  reports::Sign(body, *key) + "\n");
    }
    return PrintVerdict(verdict);
  }
};

EvaluatorService::EvaluatorService(EvaluatorOptions options, std::ostream& out)
    : impl_(std::make_unique<Impl>(std::move(options), out)) {
  impl_->Setup();
}

EvaluatorService::~EvaluatorService() = default;

int EvaluatorService::Run() {
  auto last_activity = Clock::now();
  std::uint64_t seen = 0;
  while (!stop_ && !impl_->session_done) {
    impl_->truth->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, kWaitNs));
    impl_->Drain();
    std::uint64_t now_seen = impl_->announcements;
    for (const auto& s : impl_->scenarios) now_seen += s->frames + (s->finished ? 1 : 0);
    if (now_seen != seen) {
      last_activity = Clock::now();
      seen = now_seen;
    }
    if (std::chrono::duration<double>(Clock::now() - last_activity).count() >
        impl_->o.idle_timeout_s) {
      spdlog::warn("no session activity for {} s; concluding", impl_->o.idle_timeout_s);
      break;
    }
  }
  impl_->Drain();
  impl_->stopping = stop_;
  const int rc = impl_->Conclude();
  if (impl_->view && impl_->o.view_linger_s > 0.0) {
    spdlog::info("view: serving {} for {} s more (Ctrl-C ends it)", impl_->view->url(),
                 impl_->o.view_linger_s);
    const auto until = Clock::now() + std::chrono::duration<double>(impl_->o.view_linger_s);
    while (!stop_ && Clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return rc;
}

bool ProctorOutcomeComplete(const std::string& path) {
  std::ifstream f(path);
  if (!f) return false;
  const nlohmann::json j = nlohmann::json::parse(f, nullptr, /*allow_exceptions=*/false);
  return j.is_object() && j.value("complete", false);
}

}  // namespace roadtest::service
