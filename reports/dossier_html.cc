// dossier.html: a self-contained page for the person reading the dossier.
// No external resource (no links, scripts, fonts or images); inline SVG plots
// without an xmlns URL (HTML5 does not need one); every text escaped.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/error.h"
#include "common/number_format.h"
#include "reports/dossier.h"
#include "reports/internal/text.h"

namespace roadtest::reports {
namespace {

using internal::EscapeXml;
using internal::Fixed;

std::string H(std::string_view s) { return EscapeXml(s); }

// CSS class of each verdict in dossier.html.
constexpr common::EnumNames<Verdict, 4> kVerdictClasses{{{
    {Verdict::kPass, "pass"},
    {Verdict::kFail, "fail"},
    {Verdict::kInconclusive, "inconclusive"},
    {Verdict::kNotEvaluated, "not-evaluated"},
}}};
const char* VerdictClass(Verdict v) { return kVerdictClasses.Name(v); }

// Range ring colours of the paper's Fig. 3 / Fig. 17.
constexpr const char* kMinColour = "#2e9d3a";        // R_min: green
constexpr const char* kNearMissColour = "#f08c00";   // R_nm: orange
constexpr const char* kCollisionColour = "#d62828";  // R_col: red
constexpr const char* kOwnColour = "#1f5fbf";
constexpr const char* kContactColour = "#444444";

constexpr const char* kStyle = R"(
body { font-family: system-ui, -apple-system, "Segoe UI", sans-serif; margin: 2em; color: #222; max-width: 70em; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: .2em; margin-top: 2em; }
table { border-collapse: collapse; margin: .5em 0; }
th, td { border: 1px solid #ccc; padding: .25em .6em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
.verdict { font-weight: bold; white-space: nowrap; }
.pass { background: #d8f3dc; } .fail { background: #ffd6d6; }
.inconclusive { background: #fff1c2; } .not-evaluated { background: #eeeeee; color: #555; }
.encounter { border: 1px solid #ddd; padding: .5em 1em; margin: 1em 0; }
.plot { float: right; margin: 0 0 1em 1em; }
.clear { clear: both; }
.mono { font-family: ui-monospace, "DejaVu Sans Mono", monospace; font-size: .9em; word-break: break-all; }
ul.reasons { margin: 0; padding-left: 1.2em; }
)";

std::optional<TrackPoint> At(const std::vector<TrackPoint>& track, double t_s) {
  if (track.empty() || t_s < track.front().t_s || t_s > track.back().t_s) return std::nullopt;
  auto it = std::lower_bound(track.begin(), track.end(), t_s,
                             [](const TrackPoint& p, double t) { return p.t_s < t; });
  if (it == track.begin()) return *it;
  const TrackPoint& b = *it;
  const TrackPoint& a = *(it - 1);
  const double f = b.t_s > a.t_s ? (t_s - a.t_s) / (b.t_s - a.t_s) : 0.0;
  return TrackPoint{t_s, a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m)};
}

// Points of `track` in [t0, t1], with interpolated end points.
std::vector<TrackPoint> Window(const std::vector<TrackPoint>& track, double t0, double t1) {
  std::vector<TrackPoint> w;
  if (auto p = At(track, t0)) w.push_back(*p);
  for (const TrackPoint& p : track)
    if (p.t_s > t0 && p.t_s < t1) w.push_back(p);
  if (auto p = At(track, t1)) w.push_back(*p);
  if (w.size() < 2) w = track;
  return w;
}

// A round scale bar length (1, 2 or 5 x 10^k metres) near a fifth of `span_m`.
double ScaleBar(double span_m) {
  const double target = span_m / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(std::max(target, 1e-3))));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= target) return m * p;
  return p;
}

std::string Distance(double m) {
  return m >= 1000.0 ? common::FormatNumber(m / 1000.0) + " km" : common::FormatNumber(m) + " m";
}

void WritePlot(const evaluator::EncounterResult& r, const TrackSet& tracks,
               const evaluator::EvalConfig& cfg, std::ostream& out) {
  auto own_it = tracks.find(r.vessel), other_it = tracks.find(r.contact);
  if (own_it == tracks.end() || other_it == tracks.end() || own_it->second.empty() ||
      other_it->second.empty()) {
    out << "<p class=\"plot\">No track data for a plot.</p>\n";
    return;
  }
  const std::vector<TrackPoint> own = Window(own_it->second, r.t_detect_s, r.t_end_s);
  const std::vector<TrackPoint> other = Window(other_it->second, r.t_detect_s, r.t_end_s);
  const std::optional<TrackPoint> own_cpa = At(own_it->second, r.t_cpa_s);
  const std::optional<TrackPoint> other_cpa = At(other_it->second, r.t_cpa_s);

  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  auto grow = [&](double x, double y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  };
  for (const auto& p : own) grow(p.x_m, p.y_m);
  for (const auto& p : other) grow(p.x_m, p.y_m);
  const double ring = cfg.ranges_m.minimum;
  if (own_cpa) {
    grow(own_cpa->x_m - ring, own_cpa->y_m - ring);
    grow(own_cpa->x_m + ring, own_cpa->y_m + ring);
  }
  constexpr double kSize = 480.0, kMargin = 24.0;
  const double span = std::max({x1 - x0, y1 - y0, 1.0});
  const double scale = (kSize - 2 * kMargin) / span;
  const double cx = (x0 + x1) / 2.0, cy = (y0 + y1) / 2.0;
  auto X = [&](double x) { return kSize / 2.0 + (x - cx) * scale; };
  auto Y = [&](double y) { return kSize / 2.0 - (y - cy) * scale; };  // north up
  auto F = [](double v) { return Fixed(v, 1); };
  auto px = [&](double x) { return F(X(x)); };
  auto py = [&](double y) { return F(Y(y)); };
  auto polyline = [&](const std::vector<TrackPoint>& pts, const char* colour, const char* dash) {
    out << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\"" << dash
        << " points=\"";
    for (std::size_t i = 0; i < pts.size(); ++i)
      out << (i ? " " : "") << px(pts[i].x_m) << "," << py(pts[i].y_m);
    out << "\"/>\n";
  };

  const std::string title =
      r.vessel + " vs " + r.contact + ": tracks from detection to the end of the encounter";
  out << "<svg class=\"plot\" width=\"" << kSize << "\" height=\"" << kSize << "\" viewBox=\"0 0 "
      << kSize << " " << kSize << "\" role=\"img\" aria-label=\"" << H(title) << "\">\n<title>"
      << H(title) << "</title>\n";
  out << "<rect x=\"0\" y=\"0\" width=\"" << kSize << "\" height=\"" << kSize
      << "\" fill=\"#fbfdff\" stroke=\"#ccc\"/>\n";
  if (own_cpa) {
    const struct {
      double r_m;
      const char* colour;
      const char* name;
    } rings[] = {{cfg.ranges_m.minimum, kMinColour, "R_min"},
                 {cfg.ranges_m.near_miss, kNearMissColour, "R_nm"},
                 {cfg.ranges_m.collision, kCollisionColour, "R_col"}};
    for (const auto& g : rings)
      out << "<circle cx=\"" << px(own_cpa->x_m) << "\" cy=\"" << py(own_cpa->y_m) << "\" r=\""
          << Fixed(std::max(g.r_m * scale, 0.5), 1) << "\" fill=\"" << g.colour
          << "\" fill-opacity=\"0.12\" stroke=\"" << g.colour << "\" stroke-width=\"1.5\"><title>"
          << g.name << " " << H(Distance(g.r_m)) << "</title></circle>\n";
  }
  polyline(other, kContactColour, " stroke-dasharray=\"6 3\"");
  polyline(own, kOwnColour, "");
  // Start markers and labels.
  for (const auto* t : {&own, &other}) {
    const TrackPoint& s = t->front();
    const char* colour = t == &own ? kOwnColour : kContactColour;
    const std::string& name = t == &own ? r.vessel : r.contact;
    out << "<rect x=\"" << F(X(s.x_m) - 3) << "\" y=\"" << F(Y(s.y_m) - 3)
        << "\" width=\"6\" height=\"6\" fill=\"" << colour << "\"/>\n";
    out << "<text x=\"" << F(X(s.x_m) + 6) << "\" y=\"" << F(Y(s.y_m) - 6)
        << "\" font-size=\"12\" fill=\"" << colour << "\">" << H(name) << "</text>\n";
  }
  if (own_cpa && other_cpa) {
    out << "<line x1=\"" << px(own_cpa->x_m) << "\" y1=\"" << py(own_cpa->y_m) << "\" x2=\""
        << px(other_cpa->x_m) << "\" y2=\"" << py(other_cpa->y_m)
        << "\" stroke=\"#000\" stroke-width=\"1\" stroke-dasharray=\"2 2\"/>\n";
    for (const auto& p : {*own_cpa, *other_cpa})
      out << "<circle cx=\"" << px(p.x_m) << "\" cy=\"" << py(p.y_m)
          << "\" r=\"4\" fill=\"#000\"/>\n";
    out << "<text x=\"" << F(X(own_cpa->x_m) + 8) << "\" y=\"" << F(Y(own_cpa->y_m) + 16)
        << "\" font-size=\"12\">CPA " << Fixed(r.r_cpa_m, 0) << " m at " << Fixed(r.t_cpa_s, 1)
        << " s</text>\n";
  }
  // Scale bar and north arrow.
  const double bar = ScaleBar(span);
  out << "<line x1=\"" << kMargin << "\" y1=\"" << kSize - 10 << "\" x2=\""
      << Fixed(kMargin + bar * scale, 1) << "\" y2=\"" << kSize - 10
      << "\" stroke=\"#000\" stroke-width=\"2\"/>\n<text x=\"" << kMargin << "\" y=\"" << kSize - 14
      << "\" font-size=\"11\">" << H(Distance(bar)) << "</text>\n";
  out << "<text x=\"" << kSize - 20
      << "\" y=\"20\" font-size=\"13\" font-weight=\"bold\">N</text>\n<line x1=\"" << kSize - 16
      << "\" y1=\"44\" x2=\"" << kSize - 16
      << "\" y2=\"25\" stroke=\"#000\" stroke-width=\"1.5\"/>\n<polygon points=\"" << kSize - 16
      << ",22 " << kSize - 20 << ",30 " << kSize - 12 << ",30\" fill=\"#000\"/>\n";
  out << "</svg>\n";
}

void Row(std::ostream& out, const std::string& key, const std::string& value_html) {
  out << "<tr><th>" << H(key) << "</th><td>" << value_html << "</td></tr>\n";
}

std::string Or(const std::optional<double>& v, int d, const char* unit) {
  return v ? Fixed(*v, d) + unit : std::string("-");
}

// The document head and the title with the overall verdict.
void WriteHead(const DossierInput& in, const RunVerdict& verdict, std::ostream& out) {
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>roadtest "
         "dossier "
      << H(in.session.id) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  out << "<h1>COLREGS certification dossier: "
      << H(in.vessel.vessel_name.empty() ? in.vessel.vessel_id : in.vessel.vessel_name)
      << "</h1>\n<p>Overall verdict: <span class=\"verdict " << VerdictClass(verdict.overall)
      << "\">" << VerdictName(verdict.overall) << "</span> (profile " << H(in.profile.name)
      << ", session " << H(in.session.id) << ")</p>\n";
}

// One row per Table 1 category: its scope, verdict and reasons.
void WriteCategoryTable(const RunVerdict& verdict, std::ostream& out) {
  out << "<h2>Verdict by category (Table "
         "1)</h2>\n<table>\n<tr><th>Category</th><th>Scope</th><th>Verdict</th>"
         "<th>Reasons</th></tr>\n";
  for (const CategoryVerdict& v : verdict.categories) {
    out << "<tr><td>" << CategoryNumeral(v.category) << "</td><td>" << H(CategoryTitle(v.category))
        << "</td><td class=\"verdict " << VerdictClass(v.verdict) << "\">" << VerdictName(v.verdict)
        << "</td><td>";
    if (!v.reasons.empty()) {
      out << "<ul class=\"reasons\">";
      for (const auto& s : v.reasons) out << "<li>" << H(s) << "</li>";
      out << "</ul>";
    }
    out << "</td></tr>\n";
  }
  out << "</table>\n";
}

// The run's identification: vessel, session, suite, profile, evaluator, track log and tool.
void WriteRunTable(const DossierInput& in, std::ostream& out) {
  out << "<h2>Run</h2>\n<table>\n";
  const VesselIdentity& id = in.vessel;
  Row(out, "vessel under test", H(id.vessel_id));
  Row(out, "vendor", H(id.vendor));
  Row(out, "vessel name", H(id.vessel_name));
  Row(out, "software version", H(id.software_version));
  Row(out, "vessel type", H(id.vessel_type));
  Row(out, "length", H(Or(id.length_m, 1, " m")));
  for (const auto& [k, v] : id.extra) Row(out, k, H(v));
  Row(out, "truth mode", H(in.truth_mode));
  Row(out, "session",
      H(in.session.id) + (in.session.started_utc.empty() ? "" : ", " + H(in.session.started_utc)) +
          (in.session.ended_utc.empty() ? "" : " to " + H(in.session.ended_utc)));
  Row(out, "suite",
      H(in.suite.name) + " <span class=\"mono\">sha256 " + H(in.suite.sha256) + "</span>");
  Row(out, "profile",
      H(in.profile.name) + " <span class=\"mono\">sha256 " + H(in.profile.sha256) + "</span>");
  Row(out, "evaluator preset",
      H(in.config.preset) + "; R_min " + H(common::FormatNumber(in.config.ranges_m.minimum)) +
          " m, R_nm " + H(common::FormatNumber(in.config.ranges_m.near_miss)) + " m, R_col " +
          H(common::FormatNumber(in.config.ranges_m.collision)) + " m");
  Row(out, "track log",
      H(in.track_log.path) + " <span class=\"mono\">sha256 " + H(in.track_log.sha256) + "</span>");
  Row(out, "DDS Security",
      in.run.conditions.dds_security
          ? std::string("on (authenticated, access-controlled, signed)")
          : std::string("<b>off</b> (--insecure: any process on the host could join)"));
  Row(out, "signing key",
      H(in.signing_key == "development" ? "development key (not the certifier's)"
                                        : in.signing_key) +
          (in.signing_key_id.empty()
               ? ""
               : " <span class=\"mono\">keyid " + H(in.signing_key_id) + "</span>"));
  Row(out, "tool", H(in.tool.name + " " + in.tool.version));
  out << "</table>\n";
}

// Every check and note of each category that has any.
void WriteChecks(const RunVerdict& verdict, std::ostream& out) {
  out << "<h2>Checks</h2>\n";
  for (const CategoryVerdict& v : verdict.categories) {
    if (v.checks.empty() && v.notes.empty()) continue;
    out << "<h3>Category " << CategoryNumeral(v.category) << ": <span class=\"verdict "
        << VerdictClass(v.verdict) << "\">" << VerdictName(v.verdict)
        << "</span></h3>\n<table>\n<tr><th>Check</th><th>Outcome</th><th>"
           "Finding</th></tr>\n";
    for (const Check& c : v.checks)
      out << "<tr><td class=\"mono\">" << H(c.id) << "</td><td class=\"verdict "
          << VerdictClass(c.outcome) << "\">" << VerdictName(c.outcome) << "</td><td>"
          << H(c.sentence) << "</td></tr>\n";
    out << "</table>\n";
    for (const auto& n : v.notes) out << "<p>Note: " << H(n) << "</p>\n";
  }
}

// The score breakdown of an encounter: its penalties, or that it had none.
void WritePenalties(const evaluator::EncounterResult& r, std::ostream& out) {
  if (!r.penalties.empty()) {
    out << "<p>Score breakdown:</p>\n<ul>\n";
    for (const auto& p : r.penalties)
      out << "<li><span class=\"mono\">" << H(p.id) << "</span> " << Fixed(p.value, 1) << ": "
          << H(p.why) << "</li>\n";
    out << "</ul>\n";
  } else {
    out << "<p>No penalty.</p>\n";
  }
}

// One encounter: its plot (when the scenario has `tracks`, else nullptr), key figures, score
// breakdown and notes.
void WriteEncounter(const evaluator::EncounterResult& r, const TrackSet* tracks,
                    const evaluator::EvalConfig& config, std::ostream& out) {
  out << "<div class=\"encounter\">\n<h4>" << H(r.vessel) << " vs " << H(r.contact)
      << (r.meeting > 1 ? " #" + std::to_string(r.meeting) : "") << ": "
      << evaluator::RoleName(r.role) << "</h4>\n";
  if (tracks)
    WritePlot(r, *tracks, config, out);
  else
    out << "<p class=\"plot\">No track data for a plot.</p>\n";
  out << "<table>\n";
  Row(out, "detection", Fixed(r.t_detect_s, 1) + " s at " + Fixed(r.r_detect_m, 0) + " m");
  Row(out, "rule entry",
      Fixed(r.t_entry_s, 1) + " s at " + Fixed(r.r_entry_m, 0) + " m; alpha " +
          Fixed(r.pose0.alpha_deg, 1) + " deg, beta " + Fixed(r.pose0.beta_deg, 1) + " deg");
  Row(out, "CPA",
      Fixed(r.r_cpa_m, 0) + " m at " + Fixed(r.t_cpa_s, 1) + " s; alpha " +
          Fixed(r.pose_cpa.alpha_deg, 1) + " deg, beta " + Fixed(r.pose_cpa.beta_deg, 1) + " deg" +
          (IsCollision(r.r_cpa_m, config)  ? " (collision)"
           : IsNearMiss(r.r_cpa_m, config) ? " (near miss)"
                                           : ""));
  Row(out, "safety", Fixed(r.safety.score_pct, 1) + " %: " + H(r.safety.why));
  Row(out, "compliance",
      r.compliance_pct ? Fixed(*r.compliance_pct, 1) + " %" : std::string("- (no rule)"));
  Row(out, "complete", r.complete ? "yes" : "no (not scored)");
  out << "</table>\n";
  WritePenalties(r, out);
  for (const auto& n : r.notes) out << "<p>Note: " << H(n) << "</p>\n";
  out << "<div class=\"clear\"></div>\n</div>\n";
}

// The proctor's record of the scenario's contacts (ScenarioOutcome::contacts
// in outcome.json): who they were, as the suite or traffic situation gave them.
void WriteContacts(const DossierInput& in, const std::string& scenario_id, std::ostream& out) {
  const auto it = in.proctor_stats.find(scenario_id);
  if (it == in.proctor_stats.end() || !it->second.is_object()) return;
  const auto c = it->second.find("contacts");
  if (c == it->second.end() || !c->is_array() || c->empty()) return;
  auto text = [](const nlohmann::json& j, const char* k) -> std::string {
    const auto v = j.find(k);
    if (v == j.end() || v->is_null()) return "";
    return v->is_string() ? v->get<std::string>() : v->dump();
  };
  out << "<table class=\"contacts\"><tr><th>contact</th><th>name</th><th>MMSI</th><th>type</th>"
         "<th>ship type</th><th>length x beam (m)</th><th>navigational status</th>"
         "<th>intended role of the vessel under test</th></tr>\n";
  for (const auto& k : *c) {
    if (!k.is_object()) continue;
    const std::string beam = text(k, "beam_m");
    out << "<tr><td>" << H(text(k, "id")) << "</td><td>" << H(text(k, "name")) << "</td><td>"
        << H(text(k, "mmsi")) << "</td><td>" << H(text(k, "type")) << "</td><td>"
        << H(text(k, "ship_type")) << "</td><td>" << H(text(k, "length_m"))
        << (beam.empty() ? "" : " x " + H(beam)) << "</td><td>" << H(text(k, "nav_status"))
        << "</td><td>" << H(text(k, "intended_role")) << "</td></tr>\n";
  }
  out << "</table>\n";
}

// Scenario `i` of the run: its status, intended role, role check and encounters.
void WriteScenario(const DossierInput& in, std::size_t i, std::ostream& out) {
  const ScenarioOutcome& s = in.run.scenarios[i];
  const Verdict sv =
      s.status == ScenarioStatus::kCompleted ? Verdict::kPass : Verdict::kInconclusive;
  out << "<h3 id=\"scenario-" << i << "\">Scenario " << H(s.scenario_id)
      << ": <span class=\"verdict " << VerdictClass(sv) << "\">" << ScenarioStatusName(s.status)
      << "</span></h3>\n<p>";
  if (!s.reason.empty()) out << "Reason: " << H(s.reason) << ". ";
  out << "Intended role of the vessel under test: "
      << (s.intended_role ? evaluator::RoleName(*s.intended_role) : "none")
      << ". Role check: " << (s.role_mismatch ? H(*s.role_mismatch) : std::string("as intended"))
      << ".</p>\n";
  WriteContacts(in, s.scenario_id, out);
  if (s.encounters.empty()) out << "<p>No encounter of the vessel under test.</p>\n";
  const auto tracks = in.tracks.find(s.scenario_id);
  for (const evaluator::EncounterResult& r : s.encounters)
    WriteEncounter(r, tracks != in.tracks.end() ? &tracks->second : nullptr, in.config, out);
}

}  // namespace

void WriteHtml(const DossierInput& in, const RunVerdict& verdict, std::ostream& out) {
  WriteHead(in, verdict, out);
  WriteCategoryTable(verdict, out);
  WriteRunTable(in, out);
  WriteChecks(verdict, out);
  out << "<h2>Scenarios</h2>\n";
  for (std::size_t i = 0; i < in.run.scenarios.size(); ++i) WriteScenario(in, i, out);
  out << "<p>Generated by " << H(in.tool.name) << " " << H(in.tool.version)
      << ". The signed record is dossier.json (DSSE envelope dossier.json.dsse); this page is a "
         "view of it.</p>\n";
  out << "</body>\n</html>\n";
}

}  // namespace roadtest::reports
