#include "service/view_replay.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "common/error.h"
#include "common/json_strict.h"
#include "evaluator/io/readers.h"
#include "evaluator/safety.h"

namespace roadtest::service {
namespace {

using nlohmann::json;

std::string ReadText(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw common::Error("view.803", path + ": cannot read the file");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Parsed as every input file is (common/json_strict.h): a document nested too
// deep or with a repeated key is an error, not a crash or a lost value.
json ParseJsonFile(const std::string& path) {
  const std::string text = ReadText(path);
  try {
    return common::ParseJsonStrict(text);
  } catch (const common::JsonStrictError& e) {
    throw common::Error("view.803", path + ":" + std::to_string(e.line()) + ":" +
                                        std::to_string(e.column()) + ": " + e.what());
  } catch (const json::exception& e) {  // syntax errors, number overflow
    const auto* pe = dynamic_cast<const json::parse_error*>(&e);
    const auto p = common::PositionBefore(text, pe ? pe->byte : 0);
    throw common::Error("view.803", path + ":" + std::to_string(p.line) + ":" +
                                        std::to_string(p.column) + ": not JSON");
  }
}

// doc[key] of the expected kind, or view.803 naming the file and the field.
const json& Field(const json& doc, const std::string& key, json::value_t kind,
                  const std::string& file, const std::string& where) {
  if (!doc.is_object() || !doc.contains(key) || doc.at(key).type() != kind) {
    const std::string what = kind == json::value_t::array    ? "an array"
                             : kind == json::value_t::object ? "an object"
                                                             : "a string";
    throw common::Error(
        "view.803",
        file + ": " + where + "." + key + " must be " + what +
            (doc.is_object() && doc.contains(key) ? ", not " + doc.at(key).dump() : " (missing)"));
  }
  return doc.at(key);
}

double Num(const json& e, const char* key, double fallback = 0.0) {
  return e.contains(key) && e.at(key).is_number() ? e.at(key).get<double>() : fallback;
}

std::optional<double> OptNum(const json& e, const char* key) {
  if (e.contains(key) && e.at(key).is_number()) return e.at(key).get<double>();
  return std::nullopt;
}

const evaluator::Track* FindTrack(const std::vector<evaluator::Track>& tracks,
                                  const std::string& id) {
  for (const auto& t : tracks)
    if (t.info().id == id) return &t;
  return nullptr;
}

// One scenario of the replay from its tracks and encounter records.
json ScenarioJson(const std::string& id, const std::vector<evaluator::Track>& tracks,
                  const json& encounters, const evaluator::EvalConfig& config,
                  const std::string& file) {
  json s = {{"id", id},
            {"rings", RingsJson(config)},
            {"thresholds",
             {{"compliance", config.alerts.compliance_threshold_pct},
              {"safety", config.alerts.safety_threshold_pct}}},
            {"intended", json::object()},
            {"names", json::object()},
            {"kinds", json::object()},
            {"tracks", json::object()},
            {"encounters", json::array()}};
  double t0 = 0.0, t1 = 0.0;
  bool any = false;
  for (const auto& t : tracks) {
    if (t.empty()) continue;
    s["tracks"][t.info().id] = TrackJson(t);
    if (!t.info().name.empty()) s["names"][t.info().id] = t.info().name;
    // A vessel of another kind than power-driven at any time (Rule 18).
    if (auto k = t.FirstNonPowerKind()) s["kinds"][t.info().id] = evaluator::VesselKindName(*k);
    t0 = any ? std::min(t0, t.front().t_s) : t.front().t_s;
    t1 = any ? std::max(t1, t.back().t_s) : t.back().t_s;
    any = true;
  }
  s["t0"] = t0;
  s["t1"] = t1;
  for (std::size_t i = 0; i < encounters.size(); ++i) {
    json e = encounters[i];
    const std::string where = "encounters[" + std::to_string(i) + "]";
    const std::string own = Field(e, "vessel", json::value_t::string, file, where);
    const std::string other = Field(e, "contact", json::value_t::string, file, where);
    const evaluator::Track* a = FindTrack(tracks, own);
    const evaluator::Track* b = FindTrack(tracks, other);
    if (!a || !b)
      throw common::Error("view.804", file + ": " + where + " is between " + own + " and " + other +
                                          ", but the tracks have no vessel " + (a ? other : own) +
                                          " (are the tracks those the evaluation was run on?)");
    e["alerts"] = EncounterAlerts(e, *a, *b, config);
    s["encounters"].push_back(std::move(e));
  }
  return s;
}

}  // namespace

json RingsJson(const evaluator::EvalConfig& c) {
  const auto& g = c.ranges_m;
  return {{"detect", g.detect},
          {"pref", g.preferred},
          {"min", g.minimum},
          {"nm", g.near_miss},
          {"col", g.collision}};
}

const char* AlertColour(const std::string& kind) {
  if (kind == "range-minimum") return "green";
  if (kind == "near-miss") return "yellow";
  if (kind == "collision") return "red";
  if (kind == "compliance-low" || kind == "safety-low") return "blue";
  return "grey";
}

json TrackJson(const evaluator::Track& track) {
  json pts = json::array();
  const std::size_t n = track.size();
  double last_t = -std::numeric_limits<double>::infinity();
  auto round = [](double v, double q) { return std::round(v * q) / q; };
  for (std::size_t i = 0; i < n; ++i) {
    const evaluator::State& s = track[i];
    if (i + 1 < n && i > 0 && s.t_s - last_t < kReplayStepS) continue;
    last_t = s.t_s;
    pts.push_back({round(s.t_s, 1000.0), round(s.pos_m.x(), 100.0), round(s.pos_m.y(), 100.0),
                   round(s.heading_deg, 100.0), round(s.speed_mps, 1000.0)});
  }
  return pts;
}

json EncounterAlerts(const json& e, const evaluator::Track& own, const evaluator::Track& contact,
                     const evaluator::EvalConfig& config) {
  json alerts = json::array();
  const double t_begin = Num(e, "t_detect"), t_cpa = Num(e, "t_cpa");
  const double t_end = std::max(Num(e, "t_end", t_cpa), t_cpa);
  // Sample times of either track in the encounter, in order.
  std::vector<double> times;
  for (const auto* t : {&own, &contact})
    for (const auto& s : *t)
      if (s.t_s >= t_begin && s.t_s <= t_end) times.push_back(s.t_s);
  std::sort(times.begin(), times.end());
  evaluator::RangeBand worst = evaluator::RangeBand::kClear;
  const auto& g = config.ranges_m;
  for (double t : times) {
    const auto a = own.At(t), b = contact.At(t);
    if (!a || !b) continue;
    const double r = (b->pos_m - a->pos_m).norm();
    const evaluator::RangeBand band = evaluator::ClassifyRange(r, g);
    if (band <= worst) continue;
    worst = band;
    const bool col = band == evaluator::RangeBand::kCollision;
    const bool nm = band == evaluator::RangeBand::kNearMiss;
    const std::string kind = col ? "collision" : nm ? "near-miss" : "range-minimum";
    const double limit = col ? g.collision : nm ? g.near_miss : g.minimum;
    std::ostringstream m;
    m.precision(1);
    m << std::fixed << own.info().id << " and " << contact.info().id << " at " << r << " m (< "
      << std::setprecision(0) << limit << " m)";
    alerts.push_back(
        {{"t", t}, {"kind", kind}, {"colour", AlertColour(kind)}, {"message", m.str()}});
  }
  const auto& th = config.alerts;
  if (const auto c = OptNum(e, "compliance"); c && *c < th.compliance_threshold_pct)
    alerts.push_back({{"t", t_cpa},
                      {"kind", "compliance-low"},
                      {"colour", "blue"},
                      {"message", "compliance below the alert threshold"}});
  if (const auto s = OptNum(e, "safety"); s && *s < th.safety_threshold_pct)
    alerts.push_back({{"t", t_cpa},
                      {"kind", "safety-low"},
                      {"colour", "blue"},
                      {"message", "safety below the alert threshold"}});
  return alerts;
}

json RunReplay(const std::string& run_dir) {
  namespace fs = std::filesystem;
  const std::string dossier_path = (fs::path(run_dir) / "dossier.json").string();
  const json d = ParseJsonFile(dossier_path);
  const evaluator::EvalConfig config =
      evaluator::LoadConfig(Field(d, "evaluator_config", json::value_t::object, dossier_path, "$"),
                            dossier_path + ": evaluator_config");
  const json& scenarios = Field(d, "scenarios", json::value_t::array, dossier_path, "$");
  std::string vut;
  if (d.contains("vessel") && d["vessel"].is_object())
    vut = d["vessel"].value("vessel_id", std::string());
  json out = {{"mode", "replay"},
              {"title", "road test " + (d.contains("session") && d["session"].is_object()
                                            ? d["session"].value("id", std::string())
                                            : std::string())},
              {"utc_start", nullptr},
              {"scenarios", json::array()},
              {"verdicts", d.contains("verdict") ? d["verdict"] : json(nullptr)}};
  evaluator::io::LoadOptions lo;
  lo.max_gap_s = config.encounter.max_gap_s;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::string where = "$.scenarios[" + std::to_string(i) + "]";
    const json& sc = scenarios[i];
    const std::string id = Field(sc, "id", json::value_t::string, dossier_path, where);
    const std::string log = (fs::path(run_dir) / "observed" / (id + ".csv")).string();
    std::vector<evaluator::Track> tracks;
    if (fs::exists(log)) tracks = evaluator::io::LoadTrackCsv(log, lo).tracks;
    json s =
        ScenarioJson(id, tracks, Field(sc, "encounters", json::value_t::array, dossier_path, where),
                     config, dossier_path);
    s["index"] = i;
    s["count"] = scenarios.size();
    s["vut"] = vut;
    s["status"] = sc.value("status", std::string());
    s["reason"] = sc.contains("reason") ? sc["reason"] : json(nullptr);
    if (sc.contains("proctor") && sc["proctor"].is_object() && sc["proctor"].contains("contacts") &&
        sc["proctor"]["contacts"].is_array())
      for (const auto& c : sc["proctor"]["contacts"]) {
        if (!c.is_object() || !c.contains("id") || !c["id"].is_string()) continue;
        const std::string cid = c["id"];
        if (c.contains("name") && c["name"].is_string()) s["names"][cid] = c["name"];
        if (c.contains("intended_role") && c["intended_role"].is_string())
          s["intended"][cid] = c["intended_role"];
      }
    // The dossier's own per-contact roles (every contact's, since dossier.html/2).
    if (sc.contains("intended_roles") && sc["intended_roles"].is_object())
      for (const auto& [cid, role] : sc["intended_roles"].items())
        if (role.is_string()) s["intended"][cid] = role;
    if (!fs::exists(log)) s["note"] = "no observed track log " + log;
    out["scenarios"].push_back(std::move(s));
  }
  return out;
}

json EvaluationReplay(const std::vector<std::string>& tracks, const std::string& evaluation_json) {
  const json ev = ParseJsonFile(evaluation_json);
  if (!ev.is_object() || ev.value("schema", std::string()) != "roadtest.evaluation/1")
    throw common::Error("view.803", evaluation_json +
                                        ": $.schema must be \"roadtest.evaluation/1\" (the "
                                        "output of `roadtest evaluate --json`)");
  const evaluator::EvalConfig config =
      evaluator::LoadConfig(Field(ev, "config", json::value_t::object, evaluation_json, "$"),
                            evaluation_json + ": config");
  evaluator::io::LoadOptions lo;
  lo.max_gap_s = config.encounter.max_gap_s;
  lo.bridge_max_gap_s = config.encounter.ais_max_gap_s;
  lo.max_time_span_s = config.encounter.max_time_span_s;
  const json opts = ev.value("options", json::object());
  if (opts.contains("ais_resample_s") && opts["ais_resample_s"].is_number())
    lo.resample_period_s = opts["ais_resample_s"].get<double>();
  if (opts.contains("ships") && opts["ships"].is_string()) lo.ships_path = opts["ships"];
  std::vector<std::pair<std::string, evaluator::io::Format>> files;
  files.reserve(tracks.size());
  for (const auto& f : tracks) files.emplace_back(f, evaluator::io::DetectFormat(f));
  evaluator::io::LoadedLog log;
  const bool all_ais = std::all_of(files.begin(), files.end(), [](const auto& f) {
    return f.second == evaluator::io::Format::kAis;
  });
  if (all_ais && files.size() > 1) {
    log = evaluator::io::LoadAis(tracks, lo);
  } else {
    for (const auto& [path, fmt] : files) {
      evaluator::io::LoadedLog one = evaluator::io::Load(path, fmt, lo);
      if (!log.utc_start) log.utc_start = one.utc_start;
      for (auto& t : one.tracks) log.tracks.push_back(std::move(t));
    }
  }
  std::string title = "evaluation of";
  for (const auto& f : tracks) title += " " + std::filesystem::path(f).filename().string();
  json s = ScenarioJson("evaluation", log.tracks,
                        Field(ev, "encounters", json::value_t::array, evaluation_json, "$"), config,
                        evaluation_json);
  s["index"] = 0;
  s["count"] = 1;
  s["vut"] = s["encounters"].empty() ? json("") : s["encounters"][0]["vessel"];
  return {{"mode", "replay"},
          {"title", title},
          {"utc_start", log.utc_start ? json(*log.utc_start) : json(nullptr)},
          {"scenarios", json::array({s})},
          {"verdicts", nullptr}};
}

}  // namespace roadtest::service
