#include "evaluator/report.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <set>
#include <tuple>

#include "common/number_format.h"
#include "evaluator/explanation.h"

namespace roadtest::evaluator {
namespace {

using nlohmann::json;

json OrNull(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

// printf's "%.*f" (both round exactly), through std::to_chars because the
// reports of a large file format millions of numbers.
std::string Fixed(double v, int decimals) {
  char buf[64];
  const auto [end, ec] =
      std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (ec == std::errc()) return std::string(buf, end);
  std::snprintf(buf, sizeof buf, "%.*f", decimals,
                v);  // huge values: printf's truncation as before
  return buf;
}
std::string FixedOr(const std::optional<double>& v, int decimals, const char* none) {
  return v ? Fixed(*v, decimals) : none;
}

std::string Count(std::size_t n, const char* one, const char* many) {
  return common::CountOf(static_cast<long long>(n), one, many);
}

// The UTC instant `t_s` seconds after `utc_start` ("2020-01-01T04:19:48Z"),
// to the second, e.g. "2020-01-01T04:28:52Z"; empty when utc_start does not
// parse.
std::string UtcAt(const std::string& utc_start, double t_s) {
  std::tm tm{};
  if (!strptime(utc_start.c_str(), "%Y-%m-%dT%H:%M:%SZ", &tm)) return "";
  const std::time_t t = timegm(&tm) + static_cast<std::time_t>(std::llround(t_s));
  char buf[32];
  std::tm out{};
  gmtime_r(&t, &out);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &out);
  return buf;
}

// A time of the report: "544.5 s", with " (2020-01-01T00:09:04Z)" when the
// input carries absolute time.
std::string TimeOf(const EvaluationRun& run, double t_s) {
  std::string s = Fixed(t_s, 1) + " s";
  if (run.utc_start) {
    const std::string utc = UtcAt(*run.utc_start, t_s);
    if (!utc.empty()) s += " (" + utc + ")";
  }
  return s;
}

// An angle in [lo, lo + 360) printed with `decimals`, wrapped after rounding:
// beta 359.99996 reads "0.0" (not "360.0") and alpha 179.96 reads "-180.0",
// so that the printed value stays in the documented range; no "-0.0".
std::string FixedAngle(double deg, int decimals, double lo) {
  std::string s = Fixed(deg, decimals);
  const std::string hi = Fixed(lo + 360.0, decimals);
  if (s == hi) s = Fixed(lo, decimals);
  if (s.front() == '-' && s.compare(1, std::string::npos, Fixed(0.0, decimals)) == 0)
    s.erase(0, 1);  // alpha -0.00001 reads "0.0"
  return s;
}
std::string Alpha(double deg, int decimals) { return FixedAngle(deg, decimals, -180.0); }
std::string Beta(double deg, int decimals) { return FixedAngle(deg, decimals, 0.0); }

// RFC 4180 quoting where needed.
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

}  // namespace

VesselSummary Summarize(const std::vector<const EncounterResult*>& rs) {
  VesselSummary s;
  double safety = 0.0, compliance = 0.0;
  for (const EncounterResult* r : rs) {
    ++s.encounters;
    safety += r->safety.score_pct;
    s.min_r_cpa_m = std::min(s.min_r_cpa_m.value_or(r->r_cpa_m), r->r_cpa_m);
    if (r->compliance_pct) {
      ++s.judged;
      compliance += *r->compliance_pct;
      s.min_compliance_pct = std::min(s.min_compliance_pct.value_or(100.0), *r->compliance_pct);
    }
  }
  if (s.encounters) s.mean_safety_pct = safety / s.encounters;
  if (s.judged) s.mean_compliance_pct = compliance / s.judged;
  return s;
}

void SortEncounters(std::vector<EncounterResult>* rs) {
  std::stable_sort(rs->begin(), rs->end(), [](const EncounterResult& a, const EncounterResult& b) {
    if (a.vessel != b.vessel) return a.vessel < b.vessel;
    if (a.t_detect_s != b.t_detect_s) return a.t_detect_s < b.t_detect_s;
    return a.contact < b.contact;
  });
}

std::size_t CountEncounters(const std::vector<EncounterResult>& rs) {
  std::set<std::tuple<std::string, std::string, int>> seen;
  for (const auto& r : rs)
    seen.emplace(std::min(r.vessel, r.contact), std::max(r.vessel, r.contact), r.meeting);
  return seen.size();
}

void WriteText(const EvaluationRun& run, int verbosity, std::ostream& out) {
  std::size_t judged = 0;
  for (const auto& r : run.encounters) judged += r.compliance_pct ? 1 : 0;
  out << "roadtest evaluate: " << Count(run.vessels.size(), "vessel", "vessels") << ", "
      << Count(CountEncounters(run.encounters), "encounter", "encounters") << " ("
      << Count(run.encounters.size(), "perspective", "perspectives") << ", " << judged
      << " with a rule), preset " << run.config.preset << "\n";
  if (run.utc_start) out << "time 0 = " << *run.utc_start << " UTC\n";
  if (run.ais_resample_s)
    out << (*run.ais_resample_s > 0.0
                ? "AIS reports resampled every " + Fixed(*run.ais_resample_s, 1) + " s"
                : std::string("AIS reports not resampled"))
        << (run.ships_path ? ", ship register " + *run.ships_path
                           : std::string(", no ship register (names, types and lengths as the "
                                         "AIS reports give them)"))
        << "\n";
  for (const auto& w : run.warnings) out << "warning: " << w << "\n";

  std::vector<const EncounterResult*> all;
  for (const VesselReport& v : run.vessels) {
    std::vector<const EncounterResult*> mine;
    for (const auto& r : run.encounters)
      if (r.vessel == v.info.id) mine.push_back(&r);
    out << "\nvessel " << v.info.id;
    if (!v.info.name.empty() && v.info.name != v.info.id) out << " \"" << v.info.name << "\"";
    out << " (type " << (v.info.type.empty() ? "unknown" : v.info.type) << ", length "
        << (v.info.length_m ? Fixed(*v.info.length_m, 0) + " m" : std::string("unknown")) << ")\n";
    for (const auto& n : v.notes) out << "  note: " << n << "\n";
    for (const EncounterResult* r : mine) {
      all.push_back(r);
      out << "  vs " << r->contact << (r->meeting > 1 ? " #" + std::to_string(r->meeting) : "")
          << "  " << RoleName(r->role) << "  detect " << TimeOf(run, r->t_detect_s) << " at "
          << Fixed(r->r_detect_m, 0) << " m  CPA " << TimeOf(run, r->t_cpa_s) << " "
          << Fixed(r->r_cpa_m, 0) << " m"
          << (r->cpa_estimate       ? " (estimate, max gap " + Fixed(r->max_gap_s, 0) + " s)"
              : r->cpa_interpolated ? " (interpolated, max gap " + Fixed(r->max_gap_s, 0) + " s)"
                                    : std::string())
          << "  pose alpha " << Alpha(r->pose_cpa.alpha_deg, 1) << " beta "
          << Beta(r->pose_cpa.beta_deg, 1) << "  safety " << Fixed(r->safety.score_pct, 1)
          << "  compliance " << FixedOr(r->compliance_pct, 1, "-")
          << (r->complete ? "" : "  (incomplete)") << "\n";
      if (verbosity >= 1) {
        out << "      maneuver: "
            << (r->maneuver.t_maneuver_s
                    ? "first at " + TimeOf(run, *r->maneuver.t_maneuver_s) + ", " +
                          Fixed(r->maneuver.r_maneuver_m.value_or(0), 0) + " m"
                    : std::string("none before CPA"))
            << "; max course change " << Fixed(r->maneuver.max_deviation_deg, 1) << " deg; speed "
            << Fixed(r->maneuver.v0_mps, 2) << " (min " << Fixed(r->maneuver.v_min_mps, 2)
            << ", max " << Fixed(r->maneuver.v_max_mps, 2) << ") m/s; "
            << Count(r->maneuver.turns.size(), "turn", "turns") << "\n";
        out << "      safety: " << r->safety.why << "\n";
        for (const auto& p : r->penalties)
          out << "      - " << p.id << " " << Fixed(p.value, 1) << ": " << p.why << "\n";
        for (const auto& n : r->notes) out << "      note: " << n << "\n";
      }
      if (verbosity >= 2) {
        for (const auto& t : r->maneuver.turns)
          out << "      turn " << Fixed(t.t_start_s, 1) << "-" << Fixed(t.t_end_s, 1)
              << " s: " << Fixed(t.change_deg, 1) << " deg from " << Fixed(t.range_start_m, 0)
              << " m\n";
        out << "      series (t s, heading deg, speed m/s, range m):\n";
        for (const auto& p : r->series)
          out << "        " << Fixed(p.t_s, 1) << " " << Fixed(p.heading_deg, 1) << " "
              << Fixed(p.speed_mps, 2) << " " << Fixed(p.range_m, 0) << "\n";
      }
    }
    const VesselSummary s = Summarize(mine);
    out << "  summary " << v.info.id << ": "
        << Count(static_cast<std::size_t>(s.encounters), "encounter", "encounters") << ", "
        << s.judged << " with a rule, mean safety " << FixedOr(s.mean_safety_pct, 1, "-")
        << ", mean compliance " << FixedOr(s.mean_compliance_pct, 1, "-") << ", min compliance "
        << FixedOr(s.min_compliance_pct, 1, "-") << "\n";
  }
  const VesselSummary s = Summarize(all);
  out << "\noverall: "
      << Count(static_cast<std::size_t>(s.encounters), "perspective", "perspectives") << ", "
      << s.judged << " with a rule, mean safety " << FixedOr(s.mean_safety_pct, 1, "-")
      << ", mean compliance " << FixedOr(s.mean_compliance_pct, 1, "-") << ", min compliance "
      << FixedOr(s.min_compliance_pct, 1, "-") << ", closest CPA "
      << (s.min_r_cpa_m ? Fixed(*s.min_r_cpa_m, 0) + " m" : std::string("-")) << "\n";
}

void WriteCsv(const EvaluationRun& run, std::ostream& out) {
  out << "vessel,contact,meeting,rule,t_detect,r_detect,alpha_0,beta_0,t_cpa,r_cpa,alpha_cpa,beta_"
         "cpa,t_maneuver,"
         "r_maneuver,course_change_deg,v0,v_min,v_max,turns,safety,compliance,complete,penalties,"
         "max_gap,cpa_interpolated,cpa_estimate\n";
  for (const auto& r : run.encounters) {
    std::string ids;
    for (const auto& p : r.penalties)
      ids += (ids.empty() ? "" : ";") + p.id + "=" + Fixed(p.value, 2);
    out << CsvField(r.vessel) << "," << CsvField(r.contact) << "," << r.meeting << ","
        << RoleName(r.role) << "," << Fixed(r.t_detect_s, 3) << "," << Fixed(r.r_detect_m, 2) << ","
        << Alpha(r.pose0.alpha_deg, 3) << "," << Beta(r.pose0.beta_deg, 3) << ","
        << Fixed(r.t_cpa_s, 3) << "," << Fixed(r.r_cpa_m, 2) << ","
        << Alpha(r.pose_cpa.alpha_deg, 3) << "," << Beta(r.pose_cpa.beta_deg, 3) << ","
        << FixedOr(r.maneuver.t_maneuver_s, 3, "") << "," << FixedOr(r.maneuver.r_maneuver_m, 2, "")
        << "," << Fixed(r.maneuver.max_deviation_deg, 3) << "," << Fixed(r.maneuver.v0_mps, 3)
        << "," << Fixed(r.maneuver.v_min_mps, 3) << "," << Fixed(r.maneuver.v_max_mps, 3) << ","
        << r.maneuver.turns.size() << "," << Fixed(r.safety.score_pct, 3) << ","
        << FixedOr(r.compliance_pct, 3, "") << "," << (r.complete ? "true" : "false") << ","
        << CsvField(ids) << "," << Fixed(r.max_gap_s, 3) << ","
        << (r.cpa_interpolated ? "true" : "false") << "," << (r.cpa_estimate ? "true" : "false")
        << "\n";
  }
}

json EncounterToJson(const EncounterResult& r) {
  json pen = json::array();
  for (const auto& p : r.penalties)
    pen.push_back({{"id", p.id}, {"value", p.value}, {"why", p.why}});
  json turns = json::array();
  for (const auto& t : r.maneuver.turns)
    turns.push_back({{"t_start", t.t_start_s},
                     {"t_end", t.t_end_s},
                     {"change_deg", t.change_deg},
                     {"r_start", t.range_start_m}});
  return {
      {"vessel", r.vessel},
      {"contact", r.contact},
      {"meeting", r.meeting},
      {"rule", RoleName(r.role)},
      {"t_detect", r.t_detect_s},
      {"r_detect", r.r_detect_m},
      {"t_rule_entry", r.t_entry_s},
      {"r_rule_entry", r.r_entry_m},
      {"alpha_0", r.pose0.alpha_deg},
      {"beta_0", r.pose0.beta_deg},
      {"predicted_r_cpa_0", r.predicted_r_cpa0_m},
      {"t_cpa", r.t_cpa_s},
      {"r_cpa", r.r_cpa_m},
      {"alpha_cpa", r.pose_cpa.alpha_deg},
      {"beta_cpa", r.pose_cpa.beta_deg},
      {"max_gap_s", r.max_gap_s},
      {"cpa_interpolated", r.cpa_interpolated},
      {"cpa_estimate", r.cpa_estimate},
      {"t_maneuver", OrNull(r.maneuver.t_maneuver_s)},
      {"r_maneuver", OrNull(r.maneuver.r_maneuver_m)},
      {"course_change_deg", r.maneuver.max_deviation_deg},
      {"v0", r.maneuver.v0_mps},
      {"v_min", r.maneuver.v_min_mps},
      {"v_max", r.maneuver.v_max_mps},
      {"turns", turns},
      {"stationary", r.maneuver.stationary},
      {"safety", r.safety.score_pct},
      {"safety_detail",
       {{"range", r.safety.range_pct},
        {"pose", r.safety.pose_pct},
        {"r_eff", r.safety.r_eff_m},
        {"why", r.safety.why}}},
      {"compliance", OrNull(r.compliance_pct)},
      {"penalties", pen},
      {"t_end", r.t_end_s},
      {"complete", r.complete},
      {"notes", r.notes},
  };
}

json ToJson(const EvaluationRun& run) {
  json inputs = json::array();
  for (const auto& f : run.inputs) inputs.push_back({{"file", f.path}, {"format", f.format}});
  json vessels = json::array();
  for (const auto& v : run.vessels) {
    std::vector<const EncounterResult*> mine;
    for (const auto& r : run.encounters)
      if (r.vessel == v.info.id) mine.push_back(&r);
    const VesselSummary s = Summarize(mine);
    vessels.push_back({{"id", v.info.id},
                       {"name", v.info.name},
                       {"type", v.info.type.empty() ? json(nullptr) : json(v.info.type)},
                       {"length_m", OrNull(v.info.length_m)},
                       {"samples", v.samples},
                       {"notes", v.notes},
                       {"summary",
                        {{"encounters", s.encounters},
                         {"judged", s.judged},
                         {"mean_safety", OrNull(s.mean_safety_pct)},
                         {"mean_compliance", OrNull(s.mean_compliance_pct)},
                         {"min_compliance", OrNull(s.min_compliance_pct)}}}});
  }
  json encounters = json::array();
  std::vector<const EncounterResult*> all;
  for (const auto& r : run.encounters) {
    encounters.push_back(EncounterToJson(r));
    all.push_back(&r);
  }
  const VesselSummary s = Summarize(all);
  return {{"schema", "roadtest.evaluation/1"},
          {"inputs", inputs},
          {"utc_start", run.utc_start ? json(*run.utc_start) : json(nullptr)},
          {"options",
           {{"ais_resample_s", OrNull(run.ais_resample_s)},
            {"ships", run.ships_path ? json(*run.ships_path) : json(nullptr)},
            {"vessels", run.vessel_filter}}},
          {"warnings", run.warnings},
          {"config", ToJson(run.config)},
          {"vessels", vessels},
          {"encounters", encounters},
          {"summary",
           {{"perspectives", s.encounters},
            {"judged", s.judged},
            {"mean_safety", OrNull(s.mean_safety_pct)},
            {"mean_compliance", OrNull(s.mean_compliance_pct)},
            {"min_compliance", OrNull(s.min_compliance_pct)}}}};
}

}  // namespace roadtest::evaluator
