#include "evaluator/config.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/json_strict.h"
#include "common/number_format.h"

namespace roadtest::evaluator {
namespace {

using nlohmann::json;

// The penalties of the rule algorithms (Alg. 4-15) and Rule 19's.
template <typename Archive>
void VisitRules(EvalConfig& c, Archive& a) {
  a.Section("give_way", [&] {
    a.Field("delay_max_penalty_pct", c.give_way.delay_max_penalty_pct);
    a.Field("delay_shape", c.give_way.delay_shape, kRampShapeNames);
    a.Field("turn_max_penalty_pct", c.give_way.turn_max_penalty_pct);
    a.Field("speed_max_penalty_pct", c.give_way.speed_max_penalty_pct);
    a.Field("non_apparent_threshold_pct", c.give_way.non_apparent_threshold_pct);
    a.Field("turn_shape", c.give_way.turn_shape, kRampShapeNames);
    a.Field("hindrance_penalty_pct", c.give_way.hindrance_penalty_pct);
    a.Field("exempt_clear_passing", c.give_way.exempt_clear_passing);
  });
  a.Section("stand_on", [&] {
    a.Field("course_max_penalty_pct", c.stand_on.course_max_penalty_pct);
    a.Field("course_shape", c.stand_on.course_shape, kRampShapeNames);
    a.Field("slowdown_max_penalty_pct", c.stand_on.slowdown_max_penalty_pct);
    a.Field("in_extremis_range_m", c.stand_on.in_extremis_range_m);
    a.Field("may_act_range_m", c.stand_on.may_act_range_m);
    a.Field("port_turn_penalty_pct", c.stand_on.port_turn_penalty_pct);
    a.Field("compensate_other_obligations", c.stand_on.compensate_other_obligations);
    a.Field("speed_terms_gated_separately", c.stand_on.speed_terms_gated_separately);
  });
  a.Section("overtaking", [&] {
    a.Field("bow_cross_range_m", c.overtaking.bow_cross_range_m);
    a.Field("bow_cross_penalty_pct", c.overtaking.bow_cross_penalty_pct);
    a.Field("became_crossing_penalty_pct", c.overtaking.became_crossing_penalty_pct);
  });
  a.Section("head_on", [&] {
    a.Field("non_starboard_penalty_pct", c.head_on.non_starboard_penalty_pct);
    a.Field("pose_function", c.head_on.pose_function, kPoseFunctionNames);
    a.Field("pose_steering_deg", c.head_on.pose_steering_deg);
  });
  a.Section("crossing", [&] {
    a.Field("pass_ahead_alpha_min_deg", c.crossing.pass_ahead_alpha_min_deg);
    a.Field("pass_ahead_alpha_max_deg", c.crossing.pass_ahead_alpha_max_deg);
    a.Field("pass_ahead_penalty_pct", c.crossing.pass_ahead_penalty_pct);
    a.Field("give_way_port_turn_penalty_pct", c.crossing.give_way_port_turn_penalty_pct);
    a.Field("port_turn_stacks_on_pass_ahead", c.crossing.port_turn_stacks_on_pass_ahead);
  });
  a.Section("restricted_visibility", [&] {
    RestrictedVisibilityConfig& v = c.restricted_visibility;
    a.Field("visibility_m", v.visibility_m);
    a.Field("safe_speed_mps", v.safe_speed_mps);
    a.Field("stop_decel_mps2", v.stop_decel_mps2);
    a.Field("safe_speed_penalty_pct", v.safe_speed_penalty_pct);
    a.Field("safe_speed_full_at_ratio", v.safe_speed_full_at_ratio);
    a.Field("port_turn_penalty_pct", v.port_turn_penalty_pct);
    a.Field("turn_toward_penalty_pct", v.turn_toward_penalty_pct);
    a.Field("bare_steerage_mps", v.bare_steerage_mps);
    a.Field("bare_steerage_penalty_pct", v.bare_steerage_penalty_pct);
    a.Field("fog_signal_interval_s", v.fog_signal_interval_s);
  });
  a.Section("conduct", [&] {
    ConductConfig& d = c.conduct;
    a.Field("ample_range_m", d.ample_range_m);
    a.Field("ample_time_s", d.ample_time_s);
    a.Field("late_penalty_pct", d.late_penalty_pct);
    a.Field("non_apparent_penalty_pct", d.non_apparent_penalty_pct);
    a.Field("succession_penalty_pct", d.succession_penalty_pct);
    a.Field("sea_room", d.sea_room);
    a.Field("course_alone_penalty_pct", d.course_alone_penalty_pct);
    a.Field("safe_distance_penalty_pct", d.safe_distance_penalty_pct);
    a.Field("turn_back_penalty_pct", d.turn_back_penalty_pct);
    a.Field("turn_back_margin_m", d.turn_back_margin_m);
    a.Field("slacken_penalty_pct", d.slacken_penalty_pct);
    a.Field("safe_speed_penalty_pct", d.safe_speed_penalty_pct);
    a.Field("dense_traffic_vessels", d.dense_traffic_vessels);
    a.Field("dense_traffic_speed_mps", d.dense_traffic_speed_mps);
  });
  a.Section("risk_assessment", [&] {
    RiskAssessmentConfig& r = c.risk_assessment;
    a.Field("lag_s", r.lag_s);
    a.Field("late_penalty_pct", r.late_penalty_pct);
    a.Field("missed_penalty_pct", r.missed_penalty_pct);
    a.Field("role_penalty_pct", r.role_penalty_pct);
  });
}

// The one place that lists every key. Each archive (reader, writer) walks it.
template <typename Archive>
void VisitAll(EvalConfig& c, Archive& a) {
  a.Section("ranges_m", [&] {
    a.Field("detect", c.ranges_m.detect);
    a.Field("preferred", c.ranges_m.preferred);
    a.Field("minimum", c.ranges_m.minimum);
    a.Field("near_miss", c.ranges_m.near_miss);
    a.Field("collision", c.ranges_m.collision);
  });
  a.Section("encounter", [&] {
    a.Field("hysteresis_m", c.encounter.hysteresis_m);
    a.Field("max_gap_s", c.encounter.max_gap_s);
    a.Field("ais_max_gap_s", c.encounter.ais_max_gap_s);
    a.Field("step_s", c.encounter.step_s);
    a.Field("stationary_speed_mps", c.encounter.stationary_speed_mps);
    a.Field("prune_stationary_pairs", c.encounter.prune_stationary_pairs);
    a.Field("max_time_span_s", c.encounter.max_time_span_s);
    a.Field("vessel_types", c.encounter.vessel_types);
  });
  a.Section("entry", [&] {
    a.Field("alpha_crit_13_deg", c.entry.alpha_crit_13_deg);
    a.Field("alpha_crit_14_deg", c.entry.alpha_crit_14_deg);
    a.Field("alpha_crit_15_deg", c.entry.alpha_crit_15_deg);
    a.Field("risk_cpa_m", c.entry.risk_cpa_m);
  });
  a.Section("safety", [&] {
    a.Field("function", c.safety.function, kSafetyFunctionNames);
    a.Field("range_shape", c.safety.range_shape, kRangeShapeNames);
    a.Field("score_collision_pct", c.safety.score_collision_pct);
    a.Field("score_near_miss_pct", c.safety.score_near_miss_pct);
    a.Field("score_minimum_pct", c.safety.score_minimum_pct);
    a.Field("score_preferred_pct", c.safety.score_preferred_pct);
    a.Field("pose_alpha_cutoff_deg", c.safety.pose_alpha_cutoff_deg);
    a.Field("pose_beta_cutoff_deg", c.safety.pose_beta_cutoff_deg);
    a.Field("pose_max_pct", c.safety.pose_max_pct);
    a.Field("weight_range", c.safety.weight_range);
    a.Field("pose_range_bonus_m", c.safety.pose_range_bonus_m);
  });
  a.Section("maneuver", [&] {
    a.Field("give_way_min_turn_deg", c.maneuver.give_way_min_turn_deg);
    a.Field("stand_on_min_turn_deg", c.maneuver.stand_on_min_turn_deg);
    a.Field("min_speed_change_mps", c.maneuver.min_speed_change_mps);
    a.Field("apparent_turn_deg", c.maneuver.apparent_turn_deg);
    a.Field("apparent_slowdown_pct", c.maneuver.apparent_slowdown_pct);
    a.Field("turn_rate_min_dps", c.maneuver.turn_rate_min_dps);
    a.Field("turn_settle_s", c.maneuver.turn_settle_s);
    a.Field("turn_min_step_deg", c.maneuver.turn_min_step_deg);
    a.Field("series_judged_by_largest_turn", c.maneuver.series_judged_by_largest_turn);
    a.Field("persist_s", c.maneuver.persist_s);
  });
  VisitRules(c, a);
  a.Section("ais", [&] {
    a.Field("heading_noise_deg", c.ais.heading_noise_deg);
    a.Field("speed_noise_mps", c.ais.speed_noise_mps);
    a.Field("persist_s", c.ais.persist_s);
  });
  a.Section("alerts", [&] {
    a.Field("compliance_threshold_pct", c.alerts.compliance_threshold_pct);
    a.Field("safety_threshold_pct", c.alerts.safety_threshold_pct);
    a.Field("max_report_age_diff_s", c.alerts.max_report_age_diff_s);
  });
}

std::string Shown(const json& v) { return v.dump(); }

// Strict reader: unknown keys and wrong types are errors naming the key path.
class Reader {
 public:
  Reader(const json& root, std::string source) : node_(&root), source_(std::move(source)) {}

  void Section(const char* name, const std::function<void()>& body) {
    auto it = node_->find(name);
    if (it == node_->end()) return;
    if (!it->is_object())
      Fail("config.102", Path(name) + " = " + Shown(*it) + " must be an object");
    const json* parent = node_;
    std::string parent_path = path_;
    std::set<std::string> parent_seen = std::move(seen_);
    seen_.clear();
    node_ = &*it;
    path_ = Path(name);
    body();
    CheckUnknown();
    node_ = parent;
    path_ = std::move(parent_path);
    seen_ = std::move(parent_seen);
    seen_.insert(name);
  }

  void Field(const char* key, double& out) {
    const json* v = Take(key);
    if (!v) return;
    if (!v->is_number()) Fail("config.102", Path(key) + " = " + Shown(*v) + " must be a number");
    const double d = v->get<double>();
    if (!std::isfinite(d))
      Fail("config.104", Path(key) + " = " + common::FormatNumber(d) + " must be finite");
    out = d;
  }
  void Field(const char* key, int& out) {
    const json* v = Take(key);
    if (!v) return;
    // A whole number however written (3, 3.0, 1e2), read as a double so
    // that no unsigned or huge value wraps.
    const double d = v->is_number() ? v->get<double>() : std::nan("");
    if (!v->is_number() || !std::isfinite(d) || d != std::floor(d))
      Fail("config.102", Path(key) + " = " + Shown(*v) + " must be a whole number");
    if (d < 0.0 || d > 1000000.0)
      Fail("config.106", Path(key) + " = " + Shown(*v) + " must be within [0, 1000000]");
    out = static_cast<int>(d);
  }
  void Field(const char* key, std::string& out) {
    const json* v = Take(key);
    if (!v) return;
    if (!v->is_string()) Fail("config.102", Path(key) + " = " + Shown(*v) + " must be a string");
    out = v->get<std::string>();
  }
  template <typename E, std::size_t N>
  void Field(const char* key, E& out, const common::EnumNames<E, N>& names) {
    const json* v = Take(key);
    if (!v) return;
    if (!v->is_string()) Fail("config.102", Path(key) + " = " + Shown(*v) + " must be a string");
    const std::string name = v->get<std::string>();
    const std::optional<E> e = names.FromName(name);
    if (!e) {
      std::string list;
      for (const auto& entry : names.entries())
        list += std::string(list.empty() ? "" : ", ") + "\"" + entry.name + "\"";
      Fail("config.105", Path(key) + " = \"" + name + "\" must be one of " + list);
    }
    out = *e;
  }
  void Field(const char* key, bool& out) {
    const json* v = Take(key);
    if (!v) return;
    if (!v->is_boolean())
      Fail("config.102", Path(key) + " = " + Shown(*v) + " must be true or false");
    out = v->get<bool>();
  }
  void Field(const char* key, std::vector<std::string>& out) {
    const json* v = Take(key);
    if (!v) return;
    if (!v->is_array())
      Fail("config.102", Path(key) + " = " + Shown(*v) + " must be a list of strings");
    std::vector<std::string> r;
    for (const auto& e : *v) {
      if (!e.is_string())
        Fail("config.102", Path(key) + " = " + Shown(*v) + " must be a list of strings");
      r.push_back(e.get<std::string>());
    }
    out = std::move(r);
  }

  void CheckUnknown() {
    for (const auto& [k, v] : node_->items()) {
      if (!seen_.count(k))
        Fail("config.101", "unknown key " + Path(k) + " (value " + Shown(v) + ")");
    }
  }
  void See(const std::string& k) { seen_.insert(k); }

 private:
  const json* Take(const char* key) {
    seen_.insert(key);
    auto it = node_->find(key);
    return it == node_->end() ? nullptr : &*it;
  }
  std::string Path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void Fail(const std::string& id, const std::string& msg) const {
    throw common::Error(id, source_ + ": " + msg);
  }

  const json* node_;
  std::string source_;
  std::string path_;
  std::set<std::string> seen_;
};

class Writer {
 public:
  void Section(const char* name, const std::function<void()>& body) {
    json* parent = node_;
    node_ = &(*node_)[name];
    *node_ = json::object();
    body();
    node_ = parent;
  }
  template <typename T>
  void Field(const char* key, T& v) {
    (*node_)[key] = v;
  }
  template <typename E, std::size_t N>
  void Field(const char* key, E& v, const common::EnumNames<E, N>& names) {
    (*node_)[key] = names.Name(v);
  }
  json result = json::object();

 private:
  json* node_ = &result;
};

[[noreturn]] void Invalid(const std::string& source, const std::string& id,
                          const std::string& msg) {
  throw common::Error(id, source + ": " + msg);
}

}  // namespace

EvalConfig WithVisibility(const EvalConfig& config, std::optional<double> visibility_m) {
  EvalConfig c = config;
  if (visibility_m) c.restricted_visibility.visibility_m = *visibility_m;
  return c;
}

EvalConfig ForAisInput(const EvalConfig& config) {
  EvalConfig c = config;
  ManeuverConfig& m = c.maneuver;
  const double h = c.ais.heading_noise_deg;
  m.give_way_min_turn_deg = std::max(m.give_way_min_turn_deg, h);
  m.stand_on_min_turn_deg = std::max(m.stand_on_min_turn_deg, h);
  m.turn_min_step_deg = std::max(m.turn_min_step_deg, h);
  m.min_speed_change_mps = std::max(m.min_speed_change_mps, c.ais.speed_noise_mps);
  m.persist_s = c.ais.persist_s;
  return c;
}

EvalConfig Preset(const std::string& name) {
  EvalConfig c;  // in-class defaults are the ship preset
  if (name == "ship") return c;
  if (name == "usv") {
    c.preset = "usv";
    c.ranges_m = {
        .detect = 300.0, .preferred = 50.0, .minimum = 25.0, .near_miss = 10.0, .collision = 3.0};
    c.encounter.hysteresis_m = 30.0;
    c.encounter.max_gap_s = 10.0;
    c.encounter.step_s = 0.5;
    c.encounter.stationary_speed_mps = 0.1;
    c.safety.pose_range_bonus_m = 10.0;
    c.stand_on.in_extremis_range_m = 25.0;
    c.stand_on.may_act_range_m = 50.0;
    c.overtaking.bow_cross_range_m = 50.0;
    c.alerts.max_report_age_diff_s = 2.0;
    c.restricted_visibility.stop_decel_mps2 = 0.1;
    c.restricted_visibility.bare_steerage_mps = 0.3;
    c.conduct.ample_time_s = 60.0;
    c.risk_assessment.lag_s = 10.0;
    return c;
  }
  throw common::Error("config.110", "preset = \"" + name + "\" must be \"ship\" or \"usv\"");
}

void ApplyConfig(const json& doc, EvalConfig* config, const std::string& source) {
  if (!doc.is_object())
    throw common::Error("config.102",
                        source + ": the configuration must be a JSON object, got " + doc.dump());
  Reader r(doc, source);
  r.See("preset");
  if (auto it = doc.find("preset");
      it != doc.end() && (!it->is_string() || it->get<std::string>() != config->preset))
    throw common::Error("config.110", source + ": preset = " + it->dump() +
                                          " does not match the preset in use \"" + config->preset +
                                          "\"");
  VisitAll(*config, r);
  r.CheckUnknown();
  Validate(*config, source);
}

EvalConfig LoadConfig(const json& doc, const std::string& source) {
  std::string preset = "ship";
  if (doc.is_object()) {
    if (auto it = doc.find("preset"); it != doc.end()) {
      if (!it->is_string())
        throw common::Error("config.102",
                            source + ": preset = " + it->dump() + " must be a string");
      preset = it->get<std::string>();
    }
  }
  EvalConfig c;
  try {
    c = Preset(preset);
  } catch (const common::Error& e) {
    throw common::Error("config.110",
                        source + ": preset = \"" + preset + "\" must be \"ship\" or \"usv\"");
  }
  ApplyConfig(doc, &c, source);
  return c;
}

EvalConfig LoadConfigFile(const std::string& path, const std::string& preset_override) {
  std::ifstream in(path);
  if (!in) throw common::Error("config.100", path + ": cannot open the configuration file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  json doc;
  try {
    doc = common::ParseJsonStrict(text);
  } catch (const common::JsonStrictError& e) {
    throw common::Error(
        e.kind() == common::JsonStrictError::Kind::kTooDeep ? "config.111" : "config.112",
        path + ":" + e.what());
  } catch (const json::out_of_range& e) {
    throw common::Error("config.100", path + ": not valid JSON (" + e.what() + ")");
  } catch (const json::parse_error& e) {
    const common::TextPosition pos = common::PositionBefore(text, e.byte);
    throw common::Error("config.100", path + ":" + std::to_string(pos.line) + ":" +
                                          std::to_string(pos.column) + ": not valid JSON (" +
                                          e.what() + ")");
  }
  if (!preset_override.empty()) {
    if (doc.is_object() && doc.contains("preset") && doc["preset"] != preset_override)
      throw common::Error("config.110", path + ": preset = " + doc["preset"].dump() +
                                            " contradicts --preset " + preset_override);
    if (doc.is_object()) doc["preset"] = preset_override;
  }
  return LoadConfig(doc, path);
}

json ToJson(const EvalConfig& config) {
  EvalConfig copy = config;
  Writer w;
  w.result["preset"] = copy.preset;
  VisitAll(copy, w);
  return w.result;
}

namespace {

// The invariants of each section, checked in the order docs/configuration.md
// lists the keys, so that the first broken one is reported.
class Checker {
 public:
  explicit Checker(const std::string& source) : s_(source) {}

  [[noreturn]] void Fail(const char* id, const std::string& msg) const { Invalid(s_, id, msg); }
  static std::string Num(double v) { return common::FormatNumber(v); }

  void Positive(const char* key, double v) const {
    if (!(v > 0.0)) Fail("config.106", std::string(key) + " = " + Num(v) + " must be > 0");
  }
  void NonNegative(const char* key, double v) const {
    if (!(v >= 0.0)) Fail("config.106", std::string(key) + " = " + Num(v) + " must be >= 0");
  }
  void Percent(const char* key, double v) const {
    if (!(v >= 0.0 && v <= 100.0))
      Fail("config.107", std::string(key) + " = " + Num(v) + " must be within [0, 100]");
  }
  void Angle(const char* key, double v, double lo, double hi) const {
    if (!(v >= lo && v <= hi))
      Fail("config.108", std::string(key) + " = " + Num(v) + " must be within [" + Num(lo) + ", " +
                             Num(hi) + "] deg");
  }

 private:
  const std::string& s_;
};

// 0 < R_col < R_nm < R_min < R_pref <= R_detect (Table 2).
void CheckRanges(const RangesConfig& r, const Checker& k) {
  if (!(r.collision > 0.0))
    k.Fail("config.103", "ranges_m.collision = " + k.Num(r.collision) + " must be > 0");
  if (!(r.collision < r.near_miss))
    k.Fail("config.103", "ranges_m.near_miss = " + k.Num(r.near_miss) +
                             " must be > ranges_m.collision = " + k.Num(r.collision));
  if (!(r.near_miss < r.minimum))
    k.Fail("config.103", "ranges_m.minimum = " + k.Num(r.minimum) +
                             " must be > ranges_m.near_miss = " + k.Num(r.near_miss));
  if (!(r.minimum < r.preferred))
    k.Fail("config.103", "ranges_m.preferred = " + k.Num(r.preferred) +
                             " must be > ranges_m.minimum = " + k.Num(r.minimum));
  if (!(r.preferred <= r.detect))
    k.Fail("config.103", "ranges_m.detect = " + k.Num(r.detect) +
                             " must be >= ranges_m.preferred = " + k.Num(r.preferred));
}

void CheckEncounterAndEntry(const EvalConfig& c, const Checker& k) {
  k.NonNegative("encounter.hysteresis_m", c.encounter.hysteresis_m);
  k.Positive("encounter.max_gap_s", c.encounter.max_gap_s);
  if (!(c.encounter.ais_max_gap_s >= c.encounter.max_gap_s))
    k.Fail("config.113",
           "encounter.ais_max_gap_s = " + k.Num(c.encounter.ais_max_gap_s) +
               " must be >= encounter.max_gap_s = " + k.Num(c.encounter.max_gap_s) +
               " (AIS gaps are bridged up to it, never split sooner than exact input)");
  k.Positive("encounter.step_s", c.encounter.step_s);
  k.NonNegative("encounter.stationary_speed_mps", c.encounter.stationary_speed_mps);
  k.Positive("encounter.max_time_span_s", c.encounter.max_time_span_s);

  k.Angle("entry.alpha_crit_13_deg", c.entry.alpha_crit_13_deg, 0, 90);
  k.Angle("entry.alpha_crit_14_deg", c.entry.alpha_crit_14_deg, 0, 90);
  k.Angle("entry.alpha_crit_15_deg", c.entry.alpha_crit_15_deg, 0, 112.5);
  if (c.entry.alpha_crit_15_deg > c.entry.alpha_crit_14_deg)
    k.Fail("config.109",
           "entry.alpha_crit_15_deg = " + k.Num(c.entry.alpha_crit_15_deg) +
               " must be <= entry.alpha_crit_14_deg = " + k.Num(c.entry.alpha_crit_14_deg) +
               " (otherwise both vessels of one pair can be crossing give-way)");
  k.NonNegative("entry.risk_cpa_m", c.entry.risk_cpa_m);
}

void CheckSafety(const SafetyConfig& s, const Checker& k) {
  k.Percent("safety.score_collision_pct", s.score_collision_pct);
  k.Percent("safety.score_near_miss_pct", s.score_near_miss_pct);
  k.Percent("safety.score_minimum_pct", s.score_minimum_pct);
  k.Percent("safety.score_preferred_pct", s.score_preferred_pct);
  if (!(s.score_collision_pct <= s.score_near_miss_pct &&
        s.score_near_miss_pct <= s.score_minimum_pct &&
        s.score_minimum_pct <= s.score_preferred_pct))
    k.Fail("config.103", "safety scores must not decrease with range: score_collision_pct = " +
                             k.Num(s.score_collision_pct) +
                             ", score_near_miss_pct = " + k.Num(s.score_near_miss_pct) +
                             ", score_minimum_pct = " + k.Num(s.score_minimum_pct) +
                             ", score_preferred_pct = " + k.Num(s.score_preferred_pct));
  k.Angle("safety.pose_alpha_cutoff_deg", s.pose_alpha_cutoff_deg, 1, 180);
  k.Angle("safety.pose_beta_cutoff_deg", s.pose_beta_cutoff_deg, 1, 180);
  k.Percent("safety.pose_max_pct", s.pose_max_pct);
  if (!(s.weight_range >= 0.0 && s.weight_range <= 1.0))
    k.Fail("config.107",
           "safety.weight_range = " + k.Num(s.weight_range) + " must be within [0, 1]");
  k.NonNegative("safety.pose_range_bonus_m", s.pose_range_bonus_m);
}

void CheckManeuver(const ManeuverConfig& m, const Checker& k) {
  k.Angle("maneuver.give_way_min_turn_deg", m.give_way_min_turn_deg, 0, 180);
  k.Angle("maneuver.stand_on_min_turn_deg", m.stand_on_min_turn_deg, 0, 180);
  k.Angle("maneuver.apparent_turn_deg", m.apparent_turn_deg, 0, 180);
  if (!(m.apparent_turn_deg > m.give_way_min_turn_deg &&
        m.apparent_turn_deg > m.stand_on_min_turn_deg))
    k.Fail("config.103", "maneuver.apparent_turn_deg = " + k.Num(m.apparent_turn_deg) +
                             " must be > give_way_min_turn_deg and stand_on_min_turn_deg");
  k.NonNegative("maneuver.min_speed_change_mps", m.min_speed_change_mps);
  if (!(m.apparent_slowdown_pct > 0.0 && m.apparent_slowdown_pct <= 100.0))
    k.Fail("config.107", "maneuver.apparent_slowdown_pct = " + k.Num(m.apparent_slowdown_pct) +
                             " must be within (0, 100]");
  k.Positive("maneuver.turn_rate_min_dps", m.turn_rate_min_dps);
  k.NonNegative("maneuver.turn_settle_s", m.turn_settle_s);
  k.Positive("maneuver.turn_min_step_deg", m.turn_min_step_deg);
  k.NonNegative("maneuver.persist_s", m.persist_s);
}

// The penalties of the rule algorithms and the alert thresholds.
void CheckRulesAndAlerts(const EvalConfig& c, const Checker& k) {
  k.Percent("give_way.delay_max_penalty_pct", c.give_way.delay_max_penalty_pct);
  k.Percent("give_way.turn_max_penalty_pct", c.give_way.turn_max_penalty_pct);
  k.Percent("give_way.speed_max_penalty_pct", c.give_way.speed_max_penalty_pct);
  k.Percent("give_way.non_apparent_threshold_pct", c.give_way.non_apparent_threshold_pct);
  k.Percent("give_way.hindrance_penalty_pct", c.give_way.hindrance_penalty_pct);

  k.Percent("stand_on.course_max_penalty_pct", c.stand_on.course_max_penalty_pct);
  k.Percent("stand_on.slowdown_max_penalty_pct", c.stand_on.slowdown_max_penalty_pct);
  k.NonNegative("stand_on.in_extremis_range_m", c.stand_on.in_extremis_range_m);
  k.NonNegative("stand_on.may_act_range_m", c.stand_on.may_act_range_m);
  k.Percent("stand_on.port_turn_penalty_pct", c.stand_on.port_turn_penalty_pct);

  k.NonNegative("overtaking.bow_cross_range_m", c.overtaking.bow_cross_range_m);
  k.Percent("overtaking.bow_cross_penalty_pct", c.overtaking.bow_cross_penalty_pct);
  k.Percent("overtaking.became_crossing_penalty_pct", c.overtaking.became_crossing_penalty_pct);

  k.Percent("head_on.non_starboard_penalty_pct", c.head_on.non_starboard_penalty_pct);
  k.Angle("head_on.pose_steering_deg", c.head_on.pose_steering_deg, -180, 180);

  k.Angle("crossing.pass_ahead_alpha_min_deg", c.crossing.pass_ahead_alpha_min_deg, -180, 180);
  k.Angle("crossing.pass_ahead_alpha_max_deg", c.crossing.pass_ahead_alpha_max_deg, -180, 180);
  if (!(c.crossing.pass_ahead_alpha_min_deg < c.crossing.pass_ahead_alpha_max_deg))
    k.Fail("config.103",
           "crossing.pass_ahead_alpha_min_deg = " + k.Num(c.crossing.pass_ahead_alpha_min_deg) +
               " must be < crossing.pass_ahead_alpha_max_deg = " +
               k.Num(c.crossing.pass_ahead_alpha_max_deg));
  k.Percent("crossing.pass_ahead_penalty_pct", c.crossing.pass_ahead_penalty_pct);
  k.Percent("crossing.give_way_port_turn_penalty_pct", c.crossing.give_way_port_turn_penalty_pct);

  k.Percent("alerts.compliance_threshold_pct", c.alerts.compliance_threshold_pct);
  k.Percent("alerts.safety_threshold_pct", c.alerts.safety_threshold_pct);
  k.NonNegative("alerts.max_report_age_diff_s", c.alerts.max_report_age_diff_s);
  k.NonNegative("ais.speed_noise_mps", c.ais.speed_noise_mps);
  k.NonNegative("ais.persist_s", c.ais.persist_s);
  // The AIS noise floor must leave room for a readily apparent turn (Alg. 7).
  if (!(c.ais.heading_noise_deg >= 0.0 && c.ais.heading_noise_deg < c.maneuver.apparent_turn_deg))
    k.Fail("config.103", "ais.heading_noise_deg = " + k.Num(c.ais.heading_noise_deg) +
                             " must be within [0, maneuver.apparent_turn_deg = " +
                             k.Num(c.maneuver.apparent_turn_deg) + ")");
}

// Rule 19 (restricted_visibility).
void CheckRestrictedVisibility(const RestrictedVisibilityConfig& v, const Checker& k) {
  k.NonNegative("restricted_visibility.visibility_m", v.visibility_m);
  k.NonNegative("restricted_visibility.safe_speed_mps", v.safe_speed_mps);
  k.Positive("restricted_visibility.stop_decel_mps2", v.stop_decel_mps2);
  k.Percent("restricted_visibility.safe_speed_penalty_pct", v.safe_speed_penalty_pct);
  if (!(v.safe_speed_full_at_ratio > 1.0))
    k.Fail("config.103", "restricted_visibility.safe_speed_full_at_ratio = " +
                             k.Num(v.safe_speed_full_at_ratio) + " must be > 1");
  if (v.safe_speed_mps > 0.0 && !(v.bare_steerage_mps < v.safe_speed_mps))
    k.Fail("config.103",
           "restricted_visibility.bare_steerage_mps = " + k.Num(v.bare_steerage_mps) +
               " must be < restricted_visibility.safe_speed_mps = " + k.Num(v.safe_speed_mps));
  k.Percent("restricted_visibility.port_turn_penalty_pct", v.port_turn_penalty_pct);
  k.Percent("restricted_visibility.turn_toward_penalty_pct", v.turn_toward_penalty_pct);
  k.NonNegative("restricted_visibility.bare_steerage_mps", v.bare_steerage_mps);
  k.Percent("restricted_visibility.bare_steerage_penalty_pct", v.bare_steerage_penalty_pct);
  k.Positive("restricted_visibility.fog_signal_interval_s", v.fog_signal_interval_s);
}

// Rules 6 and 8 (conduct).
void CheckConduct(const EvalConfig& c, const Checker& k) {
  const ConductConfig& d = c.conduct;
  k.NonNegative("conduct.ample_range_m", d.ample_range_m);
  if (d.ample_range_m > 0.0 && !(d.ample_range_m > c.ranges_m.minimum))
    k.Fail("config.103", "conduct.ample_range_m = " + k.Num(d.ample_range_m) +
                             " must be > ranges_m.minimum = " + k.Num(c.ranges_m.minimum));
  k.NonNegative("conduct.ample_time_s", d.ample_time_s);
  k.NonNegative("conduct.turn_back_margin_m", d.turn_back_margin_m);
  for (const auto& [key, v] : {std::pair{"late_penalty_pct", d.late_penalty_pct},
                               {"non_apparent_penalty_pct", d.non_apparent_penalty_pct},
                               {"succession_penalty_pct", d.succession_penalty_pct},
                               {"course_alone_penalty_pct", d.course_alone_penalty_pct},
                               {"safe_distance_penalty_pct", d.safe_distance_penalty_pct},
                               {"turn_back_penalty_pct", d.turn_back_penalty_pct},
                               {"slacken_penalty_pct", d.slacken_penalty_pct},
                               {"safe_speed_penalty_pct", d.safe_speed_penalty_pct}})
    k.Percent((std::string("conduct.") + key).c_str(), v);
  if (d.dense_traffic_vessels < 2)
    k.Fail("config.103",
           "conduct.dense_traffic_vessels = " + std::to_string(d.dense_traffic_vessels) +
               " must be >= 2 (own's contact and at least one more)");
  k.NonNegative("conduct.dense_traffic_speed_mps", d.dense_traffic_speed_mps);
}

// Rule 7 (risk_assessment).
void CheckRiskAssessment(const RiskAssessmentConfig& r, const Checker& k) {
  k.NonNegative("risk_assessment.lag_s", r.lag_s);
  k.Percent("risk_assessment.late_penalty_pct", r.late_penalty_pct);
  k.Percent("risk_assessment.missed_penalty_pct", r.missed_penalty_pct);
  k.Percent("risk_assessment.role_penalty_pct", r.role_penalty_pct);
}

}  // namespace

double RestrictedVisibilityConfig::SafeSpeedMps() const {
  if (visibility_m <= 0.0) return 0.0;
  if (safe_speed_mps > 0.0) return safe_speed_mps;
  // Stopping distance v^2 / (2a) = visibility / 2.
  return std::sqrt(stop_decel_mps2 * visibility_m);
}

void Validate(const EvalConfig& c, const std::string& s) {
  const Checker k(s);
  CheckRanges(c.ranges_m, k);
  CheckEncounterAndEntry(c, k);
  CheckSafety(c.safety, k);
  CheckManeuver(c.maneuver, k);
  CheckRulesAndAlerts(c, k);
  CheckRestrictedVisibility(c.restricted_visibility, k);
  CheckConduct(c, k);
  CheckRiskAssessment(c.risk_assessment, k);
}

}  // namespace roadtest::evaluator
