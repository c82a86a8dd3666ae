// dossier.html: a self-contained page for the person reading the dossier,
// rendered from dossier.json alone (RenderHtml), so that `roadtest render`
// rebuilds it byte for byte and `roadtest verify` can check it.
// No external resource (no links, scripts, fonts or images); inline SVG plots
// without an xmlns URL (HTML5 does not need one); every text escaped.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "common/error.h"
#include "common/number_format.h"
#include "reports/dossier.h"
#include "reports/internal/text.h"

namespace roadtest::reports {
namespace {

using internal::EscapeXml;
using internal::Fixed;
using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string H(std::string_view s) { return EscapeXml(s); }

// ------------------------------------------------------------ reading the document

const json& Empty() {
  static const json e = nullptr;
  return e;
}
// j[k] when j is an object holding k, else null.
const json& Get(const json& j, const char* k) {
  if (!j.is_object()) return Empty();
  const auto it = j.find(k);
  return it == j.end() ? Empty() : *it;
}
// A text member: the string, a number or bool as JSON, "" when absent or null.
std::string Str(const json& j, const char* k) {
  const json& v = Get(j, k);
  if (v.is_null()) return "";
  return v.is_string() ? v.get<std::string>() : v.dump();
}
std::optional<double> Num(const json& j, const char* k) {
  const json& v = Get(j, k);
  if (!v.is_number()) return std::nullopt;
  return v.get<double>();
}
double NumOr(const json& j, const char* k, double d) { return Num(j, k).value_or(d); }
bool Bool(const json& j, const char* k) {
  const json& v = Get(j, k);
  return v.is_boolean() && v.get<bool>();
}
// The array member k, or an empty array.
const json& Arr(const json& j, const char* k) {
  static const json empty = json::array();
  const json& v = Get(j, k);
  return v.is_array() ? v : empty;
}

std::string Distance(double m) {
  return m >= 1000.0 ? common::FormatNumber(m / 1000.0) + " km" : common::FormatNumber(m) + " m";
}
std::string Num0(double v) { return common::FormatNumber(v); }

// CSS class of each verdict in dossier.html.
std::string VerdictClass(const std::string& v) {
  if (v == "PASS") return "pass";
  if (v == "FAIL") return "fail";
  if (v == "INCONCLUSIVE") return "inconclusive";
  return "not-evaluated";
}
std::string VerdictSpan(const std::string& v) {
  return "<span class=\"verdict " + VerdictClass(v) + "\">" + H(v) + "</span>";
}

// Range ring colours of the paper's Fig. 3 / Fig. 17, and the two rings it adds.
constexpr const char* kPrefColour = "#3a86ff";       // R_pref: light blue
constexpr const char* kMinColour = "#2e9d3a";        // R_min: green
constexpr const char* kNearMissColour = "#f08c00";   // R_nm: orange
constexpr const char* kCollisionColour = "#d62828";  // R_col: red
constexpr const char* kDetectColour = "#777777";     // R_detect: grey, dashed
constexpr const char* kOwnColour = "#1f5fbf";
constexpr const char* kManeuverColour = "#c2185b";
constexpr const char* kContactColours[] = {"#444444", "#8e44ad", "#b35c00", "#00838f",
                                           "#6d4c41", "#558b2f", "#ad1457", "#37474f"};

constexpr const char* kStyle = R"(
body { font-family: system-ui, -apple-system, "Segoe UI", sans-serif; margin: 2em; color: #222; max-width: 70em; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: .2em; margin-top: 2em; }
table { border-collapse: collapse; margin: .5em 0; }
th, td { border: 1px solid #ccc; padding: .25em .6em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
.verdict { font-weight: bold; white-space: nowrap; }
.pass { background: #d8f3dc; } .fail { background: #ffd6d6; }
.inconclusive { background: #fff1c2; } .not-evaluated { background: #eeeeee; color: #555; }
.overridden { background: #fff1c2; font-weight: bold; }
.encounter { border: 1px solid #ddd; padding: .5em 1em; margin: 1em 0; }
svg.map, svg.chart { display: block; margin: .5em 0; }
svg text { paint-order: stroke; stroke: #fff; stroke-width: 3px; stroke-linejoin: round; }
.mono { font-family: ui-monospace, "DejaVu Sans Mono", monospace; font-size: .9em; word-break: break-all; }
ul.reasons { margin: 0; padding-left: 1.2em; }
.findings li { color: #8a1c1c; }
)";

// ------------------------------------------------------------ tracks

// One vessel's plotted samples (scenarios[].tracks[id]); NaN where the
// document has null.
struct Track {
  std::vector<double> t, x, y, h, v;
  bool has_heading = false, has_speed = false;
};

std::vector<double> Column(const json& cols, const char* k) {
  std::vector<double> out;
  for (const json& v : Arr(cols, k)) out.push_back(v.is_number() ? v.get<double>() : kNaN);
  return out;
}

Track TrackOf(const json& cols) {
  Track tr{.t = Column(cols, "t_s"),
           .x = Column(cols, "x_m"),
           .y = Column(cols, "y_m"),
           .h = Column(cols, "heading_deg"),
           .v = Column(cols, "speed_mps")};
  const std::size_t n = tr.t.size();
  if (tr.x.size() != n || tr.y.size() != n) return {};
  tr.h.resize(n, kNaN);
  tr.v.resize(n, kNaN);
  tr.has_heading = std::any_of(tr.h.begin(), tr.h.end(), [](double d) { return std::isfinite(d); });
  tr.has_speed = std::any_of(tr.v.begin(), tr.v.end(), [](double d) { return std::isfinite(d); });
  return tr;
}

struct Sample {
  double x, y, h, v;
};

// Heading difference b - a wrapped to [-180, 180).
double AngleDiff(double a, double b) {
  double d = std::fmod(b - a + 180.0, 360.0);
  if (d < 0) d += 360.0;
  return d - 180.0;
}

// The track at t_s, linear between samples (headings the short way round); nullopt outside it.
std::optional<Sample> At(const Track& tr, double t_s) {
  if (tr.t.empty() || !(t_s >= tr.t.front()) || !(t_s <= tr.t.back())) return std::nullopt;
  const auto it = std::lower_bound(tr.t.begin(), tr.t.end(), t_s);
  const std::size_t b = static_cast<std::size_t>(it - tr.t.begin());
  if (b == 0 || tr.t[b] == t_s) return Sample{tr.x[b], tr.y[b], tr.h[b], tr.v[b]};
  const std::size_t a = b - 1;
  const double f = tr.t[b] > tr.t[a] ? (t_s - tr.t[a]) / (tr.t[b] - tr.t[a]) : 0.0;
  double h = tr.h[a] + f * AngleDiff(tr.h[a], tr.h[b]);
  if (h < 0) h += 360.0;
  if (h >= 360.0) h -= 360.0;
  return Sample{tr.x[a] + f * (tr.x[b] - tr.x[a]), tr.y[a] + f * (tr.y[b] - tr.y[a]), h,
                tr.v[a] + f * (tr.v[b] - tr.v[a])};
}

// ------------------------------------------------------------ the run's thresholds

struct Ranges {
  double col = 0, nm = 0, min = 0, pref = 0, detect = 0, risk_cpa = 0;
};

Ranges RangesOf(const json& d) {
  const json& c = Get(d, "evaluator_config");
  const json& r = Get(c, "ranges_m");
  Ranges g{.col = NumOr(r, "collision", 0),
           .nm = NumOr(r, "near_miss", 0),
           .min = NumOr(r, "minimum", 0),
           .pref = NumOr(r, "preferred", 0),
           .detect = NumOr(r, "detect", 0)};
  const double risk = NumOr(Get(c, "entry"), "risk_cpa_m", 0);
  g.risk_cpa = risk > 0 ? risk : g.detect;
  return g;
}

// ------------------------------------------------------------ SVG helpers

constexpr double kMapSizePx = 640.0;  // the scenario plot's square

std::string F(double v) { return Fixed(v, 1); }

// 1, 2 or 5 x 10^k: the smallest such step that cuts `span` into at most `max_steps`.
double NiceStep(double span, int max_steps) {
  const double raw = std::max(span, 1e-9) / max_steps;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

// The time tick interval along the tracks: the smallest of 1, 2, 5, 10, 15, 20, 30 s, 1, 2,
// 3, 5, 10, 15, 20, 30 min, 1 h, ... giving at most 10 intervals (so 4 to 10 ticks).
double TimeTickStep(double span_s) {
  for (double s :
       {1.0,   2.0,   5.0,    10.0,   15.0,   20.0,   30.0,    60.0,    120.0,   180.0,  300.0,
        600.0, 900.0, 1200.0, 1800.0, 3600.0, 7200.0, 10800.0, 21600.0, 43200.0, 86400.0})
    if (span_s / s <= 10.0) return s;
  return NiceStep(span_s, 10);
}

// A round scale bar length (1, 2 or 5 x 10^k metres) near a fifth of `span_m`.
double ScaleBar(double span_m) {
  const double target = span_m / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(std::max(target, 1e-3))));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= target) return m * p;
  return p;
}

// A label `dx` to the right of x, or as far to its left ending there when it would run past
// the map's right edge: the x attribute and text-anchor.
std::string MapLabelAt(double x, double dx, std::size_t chars, double font_px) {
  const double w = 0.6 * font_px * static_cast<double>(chars);
  if (x + dx + w <= kMapSizePx - 2) return "x=\"" + F(x + dx) + "\"";
  return "x=\"" + F(x - dx) + "\" text-anchor=\"end\"";
}

// A polyline per run of finite points (a NaN breaks the line).
void Polylines(const std::vector<std::pair<double, double>>& pts, const std::string& attrs,
               std::ostream& out) {
  std::size_t i = 0;
  while (i < pts.size()) {
    while (i < pts.size() && !(std::isfinite(pts[i].first) && std::isfinite(pts[i].second))) ++i;
    std::size_t j = i;
    while (j < pts.size() && std::isfinite(pts[j].first) && std::isfinite(pts[j].second)) ++j;
    if (j - i >= 2) {
      out << "<polyline fill=\"none\" " << attrs << " points=\"";
      for (std::size_t k = i; k < j; ++k)
        out << (k > i ? " " : "") << F(pts[k].first) << "," << F(pts[k].second);
      out << "\"/>\n";
    }
    i = j;
  }
}

// ------------------------------------------------------------ the scenario plot

struct Encounter {
  std::string vessel, contact, rule;
  int meeting = 1;
  double t_detect = 0, r_detect = 0, t_entry = 0, r_entry = 0, t_cpa = 0, r_cpa = 0, t_end = 0;
  std::optional<double> t_maneuver;
};

Encounter EncounterOf(const json& e) {
  return {.vessel = Str(e, "vessel"),
          .contact = Str(e, "contact"),
          .rule = Str(e, "rule"),
          .meeting = static_cast<int>(NumOr(e, "meeting", 1)),
          .t_detect = NumOr(e, "t_detect", 0),
          .r_detect = NumOr(e, "r_detect", 0),
          .t_entry = NumOr(e, "t_rule_entry", NumOr(e, "t_detect", 0)),
          .r_entry = NumOr(e, "r_rule_entry", 0),
          .t_cpa = NumOr(e, "t_cpa", 0),
          .r_cpa = NumOr(e, "r_cpa", 0),
          .t_end = NumOr(e, "t_end", 0),
          .t_maneuver = Num(e, "t_maneuver")};
}

// The scenario's vessels in plot order (the vessel under test first) with their colours.
std::vector<std::pair<std::string, std::string>> VesselColours(
    const std::map<std::string, Track>& tracks, const std::string& vut) {
  std::vector<std::pair<std::string, std::string>> out;
  if (tracks.count(vut)) out.emplace_back(vut, kOwnColour);
  std::size_t k = 0;
  for (const auto& [id, t] : tracks)
    if (id != vut) out.emplace_back(id, kContactColours[k++ % std::size(kContactColours)]);
  return out;
}

struct Ring {
  const char* cls;
  const char* name;
  double r_m;
  const char* colour;
};

constexpr double kMapSize = kMapSizePx, kMapMargin = 30.0, kLegendWidth = 270.0;

// What the parts of one scenario plot share: its vessels, encounters and the map's frame.
struct Map {
  std::map<std::string, Track> tracks;
  std::vector<Encounter> encs;
  std::vector<std::pair<std::string, std::string>> vessels;  // (id, colour), vut first
  std::string vut;
  const Track* own = nullptr;
  Ranges rg;
  double scale = 1, cx = 0, cy = 0, span = 1, tick_s = 60;
  double X(double x) const { return kMapSize / 2.0 + (x - cx) * scale; }
  double Y(double y) const { return kMapSize / 2.0 - (y - cy) * scale; }  // north up
  std::array<Ring, 4> Rings() const {
    return {{{"r-pref", "R_pref", rg.pref, kPrefColour},
             {"r-min", "R_min", rg.min, kMinColour},
             {"r-nm", "R_nm", rg.nm, kNearMissColour},
             {"r-col", "R_col", rg.col, kCollisionColour}}};
  }
};

// The frame: every track and the R_pref (or R_min, if larger) ring around the vessel under
// test at each CPA fit in the square, with a margin; the tick interval from the time span.
void Frame(Map* m) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  double ta = x0, tb = -x0;
  auto grow = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  };
  for (const auto& [id, t] : m->tracks) {
    for (std::size_t i = 0; i < t.t.size(); ++i) grow(t.x[i], t.y[i]);
    ta = std::min(ta, t.t.front());
    tb = std::max(tb, t.t.back());
  }
  const double ring_m = std::max(m->rg.pref, m->rg.min);
  for (const Encounter& e : m->encs)
    if (const auto p = m->own ? At(*m->own, e.t_cpa) : std::nullopt) {
      grow(p->x - ring_m, p->y - ring_m);
      grow(p->x + ring_m, p->y + ring_m);
    }
  m->span = std::max({x1 - x0, y1 - y0, 1.0});
  m->scale = (kMapSize - 2 * kMapMargin) / m->span;  // SVG units per metre
  m->cx = (x0 + x1) / 2.0;
  m->cy = (y0 + y1) / 2.0;
  m->tick_s = TimeTickStep(tb - ta);
}

// R_detect around the vessel under test at each detection, the others at each CPA.
void MapRings(const Map& m, std::ostream& out) {
  if (!m.own) return;
  for (const Encounter& e : m.encs) {
    if (const auto p = At(*m.own, e.t_detect))
      out << "<circle class=\"ring r-detect\" cx=\"" << F(m.X(p->x)) << "\" cy=\"" << F(m.Y(p->y))
          << "\" r=\"" << F(m.rg.detect * m.scale) << "\" fill=\"none\" stroke=\"" << kDetectColour
          << "\" stroke-width=\"1\" stroke-dasharray=\"8 4\"><title>R_detect "
          << H(Distance(m.rg.detect)) << " around " << H(m.vut) << " when " << H(e.contact)
          << " was detected (" << Fixed(e.t_detect, 1) << " s)</title></circle>\n";
    if (const auto p = At(*m.own, e.t_cpa))
      for (const Ring& g : m.Rings())
        out << "<circle class=\"ring " << g.cls << "\" cx=\"" << F(m.X(p->x)) << "\" cy=\""
            << F(m.Y(p->y)) << "\" r=\"" << F(std::max(g.r_m * m.scale, 0.5)) << "\" fill=\""
            << g.colour << "\" fill-opacity=\"0.08\" stroke=\"" << g.colour
            << "\" stroke-width=\"1.2\""
            << (std::string_view(g.cls) == "r-pref" ? " stroke-dasharray=\"5 3\"" : "")
            << "><title>" << g.name << " " << H(Distance(g.r_m)) << " around " << H(m.vut)
            << " at CPA with " << H(e.contact) << "</title></circle>\n";
  }
}

// Every track with its time ticks and start square, contacts first so that the vessel under
// test is drawn on top.
void MapTracks(const Map& m, std::ostream& out) {
  for (auto it = m.vessels.rbegin(); it != m.vessels.rend(); ++it) {
    const Track& t = m.tracks.at(it->first);
    std::vector<std::pair<double, double>> pts;
    for (std::size_t i = 0; i < t.t.size(); ++i) pts.emplace_back(m.X(t.x[i]), m.Y(t.y[i]));
    const bool is_own = it->first == m.vut;
    Polylines(pts,
              "class=\"track\" data-vessel=\"" + H(it->first) + "\" stroke=\"" + it->second +
                  "\" stroke-width=\"" + (is_own ? "2.5" : "2") + "\"" +
                  (is_own ? "" : " stroke-dasharray=\"7 3\""),
              out);
    for (double s = std::ceil(t.t.front() / m.tick_s) * m.tick_s; s <= t.t.back(); s += m.tick_s)
      if (const auto p = At(t, s))
        out << "<circle class=\"tick\" cx=\"" << F(m.X(p->x)) << "\" cy=\"" << F(m.Y(p->y))
            << "\" r=\"2.5\" fill=\"" << it->second << "\"/><text x=\"" << F(m.X(p->x) + 4)
            << "\" y=\"" << F(m.Y(p->y) - 4) << "\" font-size=\"9\" fill=\"" << it->second << "\">"
            << Num0(s) << " s</text>\n";
    out << "<rect x=\"" << F(m.X(t.x.front()) - 3.5) << "\" y=\"" << F(m.Y(t.y.front()) - 3.5)
        << "\" width=\"7\" height=\"7\" fill=\"" << it->second << "\"/>\n<text "
        << MapLabelAt(m.X(t.x.front()), 7, it->first.size(), 12) << " y=\""
        << F(m.Y(t.y.front()) + 14) << "\" font-size=\"12\" font-weight=\"bold\" fill=\""
        << it->second << "\">" << H(it->first) << "</text>\n";
  }
}

// Per encounter: the positions at CPA joined, and the maneuver onset of the vessel under test.
void MapMarkers(const Map& m, std::ostream& out) {
  for (const Encounter& e : m.encs) {
    const auto c = m.tracks.find(e.contact);
    const auto p = m.own ? At(*m.own, e.t_cpa) : std::nullopt;
    const auto q = c != m.tracks.end() ? At(c->second, e.t_cpa) : std::nullopt;
    if (p && q) {
      out << "<line class=\"cpa\" x1=\"" << F(m.X(p->x)) << "\" y1=\"" << F(m.Y(p->y)) << "\" x2=\""
          << F(m.X(q->x)) << "\" y2=\"" << F(m.Y(q->y))
          << "\" stroke=\"#000\" stroke-width=\"1\" stroke-dasharray=\"2 2\"/>\n";
      for (const Sample& s : {*p, *q})
        out << "<circle cx=\"" << F(m.X(s.x)) << "\" cy=\"" << F(m.Y(s.y))
            << "\" r=\"3.5\" fill=\"#000\"/>\n";
      const std::string label =
          "CPA " + e.contact + " " + Fixed(e.r_cpa, 0) + " m, " + Fixed(e.t_cpa, 0) + " s";
      out << "<text " << MapLabelAt(m.X(q->x), 8, label.size(), 11) << " y=\"" << F(m.Y(q->y) + 4)
          << "\" font-size=\"11\">" << H(label) << "</text>\n";
    }
    if (!e.t_maneuver || !m.own) continue;
    if (const auto v = At(*m.own, *e.t_maneuver)) {
      const double mx = m.X(v->x), my = m.Y(v->y);
      out << "<polygon class=\"maneuver\" points=\"" << F(mx) << "," << F(my - 7) << " "
          << F(mx - 6) << "," << F(my + 4) << " " << F(mx + 6) << "," << F(my + 4) << "\" fill=\""
          << kManeuverColour << "\"><title>maneuver onset of " << H(m.vut) << " toward "
          << H(e.contact) << " at " << Fixed(*e.t_maneuver, 1) << " s</title></polygon>\n<text x=\""
          << F(mx - 8) << "\" y=\"" << F(my - 8)
          << "\" font-size=\"10\" text-anchor=\"end\" fill=\"" << kManeuverColour << "\">maneuver ("
          << H(e.contact) << ") " << Fixed(*e.t_maneuver, 0) << " s</text>\n";
    }
  }
}

// Scale bar and north arrow.
void MapScale(const Map& m, std::ostream& out) {
  const double bar = ScaleBar(m.span);
  out << "<line x1=\"" << F(kMapMargin) << "\" y1=\"" << F(kMapSize - 10) << "\" x2=\""
      << F(kMapMargin + bar * m.scale) << "\" y2=\"" << F(kMapSize - 10)
      << "\" stroke=\"#000\" stroke-width=\"2\"/>\n<text x=\"" << F(kMapMargin) << "\" y=\""
      << F(kMapSize - 14) << "\" font-size=\"11\">" << H(Distance(bar)) << "</text>\n";
  out << "<text x=\"" << F(kMapSize - 20)
      << "\" y=\"20\" font-size=\"13\" font-weight=\"bold\">N</text>\n<line x1=\""
      << F(kMapSize - 16) << "\" y1=\"44\" x2=\"" << F(kMapSize - 16)
      << "\" y2=\"25\" stroke=\"#000\" stroke-width=\"1.5\"/>\n<polygon points=\""
      << F(kMapSize - 16) << ",22 " << F(kMapSize - 20) << ",30 " << F(kMapSize - 12)
      << ",30\" fill=\"#000\"/>\n";
}

// Every vessel, the tick interval, the maneuver and CPA marks and each ring with its radius.
void MapLegend(const Map& m, std::ostream& out) {
  const double lx = kMapSize + 14;
  double ly = 22;
  out << "<g class=\"legend\" font-size=\"12\">\n<text x=\"" << F(lx) << "\" y=\"" << F(ly)
      << "\" font-weight=\"bold\">Legend</text>\n";
  for (const auto& [id, colour] : m.vessels) {
    ly += 18;
    out << "<line x1=\"" << F(lx) << "\" y1=\"" << F(ly - 4) << "\" x2=\"" << F(lx + 28)
        << "\" y2=\"" << F(ly - 4) << "\" stroke=\"" << colour << "\" stroke-width=\"2.5\""
        << (id == m.vut ? "" : " stroke-dasharray=\"7 3\"")
        << "/>\n<text class=\"legend-vessel\" x=\"" << F(lx + 34) << "\" y=\"" << F(ly) << "\">"
        << H(id) << (id == m.vut ? " (vessel under test)" : "") << "</text>\n";
  }
  auto item = [&](const std::string& symbol, const std::string& text) {
    ly += 18;
    out << symbol << "<text x=\"" << F(lx + 34) << "\" y=\"" << F(ly) << "\">" << text
        << "</text>\n";
  };
  const std::string at = F(lx + 14);
  item("<circle cx=\"" + at + "\" cy=\"" + F(ly + 14) + "\" r=\"2.5\" fill=\"#444\"/>",
       "time tick every " + Num0(m.tick_s) + " s");
  item("<polygon points=\"" + at + "," + F(ly + 7) + " " + F(lx + 8) + "," + F(ly + 18) + " " +
           F(lx + 20) + "," + F(ly + 18) + "\" fill=\"" + kManeuverColour + "\"/>",
       "maneuver onset of " + H(m.vut));
  item("<line x1=\"" + F(lx) + "\" y1=\"" + F(ly + 14) + "\" x2=\"" + F(lx + 28) + "\" y2=\"" +
           F(ly + 14) + "\" stroke=\"#000\" stroke-dasharray=\"2 2\"/>",
       "positions at CPA");
  for (const Ring& g : m.Rings())
    item("<circle cx=\"" + at + "\" cy=\"" + F(ly + 14) + "\" r=\"6\" fill=\"" + g.colour +
             "\" fill-opacity=\"0.15\" stroke=\"" + g.colour + "\"/>",
         std::string(g.name) + " " + H(Distance(g.r_m)) + " at CPA");
  item("<circle cx=\"" + at + "\" cy=\"" + F(ly + 14) + "\" r=\"6\" fill=\"none\" stroke=\"" +
           kDetectColour + "\" stroke-dasharray=\"3 2\"/>",
       "R_detect " + H(Distance(m.rg.detect)) + " at detection");
  ly += 18;
  out << "<text x=\"" << F(lx) << "\" y=\"" << F(ly) << "\" font-size=\"10\" fill=\"#555\">rings "
      << "around " << H(m.vut) << "; squares: start</text>\n</g>\n";
}

// One plot of every vessel of the scenario over the whole scenario: tracks with time ticks,
// start squares, the maneuver onset of the vessel under test and the CPA of each of its
// encounters, R_pref, R_min, R_nm and R_col around it at each CPA, R_detect around it at each
// detection; north up, scale bar, legend.
void WriteScenarioMap(const json& scenario, const std::map<std::string, Track>& tracks,
                      const std::string& vut, const Ranges& rg, std::ostream& out) {
  if (tracks.empty()) {
    out << "<p>No track data for a plot of the scenario.</p>\n";
    return;
  }
  Map m{.tracks = tracks, .vessels = VesselColours(tracks, vut), .vut = vut, .rg = rg};
  for (const json& e : Arr(scenario, "encounters")) m.encs.push_back(EncounterOf(e));
  m.own = m.tracks.count(vut) ? &m.tracks.at(vut) : nullptr;
  Frame(&m);
  const std::string title = "Scenario " + Str(scenario, "id") + ": every vessel's track";
  const double height = std::max(kMapSize, 40.0 + 18.0 * static_cast<double>(m.vessels.size() + 9));
  out << "<svg class=\"map\" width=\"" << F(kMapSize + kLegendWidth) << "\" height=\"" << F(height)
      << "\" viewBox=\"0 0 " << F(kMapSize + kLegendWidth) << " " << F(height)
      << "\" role=\"img\" aria-label=\"" << H(title) << "\">\n<title>" << H(title) << "</title>\n";
  // The map in a nested <svg>, which clips what lies outside it (a large R_detect ring).
  out << "<svg x=\"0\" y=\"0\" width=\"" << F(kMapSize) << "\" height=\"" << F(kMapSize)
      << "\" viewBox=\"0 0 " << F(kMapSize) << " " << F(kMapSize) << "\">\n<rect x=\"0\" "
      << "y=\"0\" width=\"" << F(kMapSize) << "\" height=\"" << F(kMapSize)
      << "\" fill=\"#fbfdff\" stroke=\"#ccc\"/>\n";
  MapRings(m, out);
  MapTracks(m, out);
  MapMarkers(m, out);
  MapScale(m, out);
  out << "</svg>\n";
  MapLegend(m, out);
  out << "</svg>\n";
}

// ------------------------------------------------------------ charts over time

struct Marker {
  double t_s;
  std::string label;
  std::string colour;
};

struct Line {
  std::vector<std::pair<double, double>> pts;  // (t s, value)
  std::string colour;
  bool dashed = false;
};

struct Level {
  double value;
  std::string label;
  std::string colour;
};

struct ChartSpec {
  std::string cls, title, y_label;
  double t0 = 0, t1 = 1, y0 = 0, y1 = 1;
  std::vector<Line> lines;
  // Horizontal lines, ascending; with `bands`, the band below each but the last in its colour.
  std::vector<Level> levels;
  bool bands = false;
  std::vector<Marker> markers;
};

constexpr double kChartWidth = 880.0, kLeft = 62.0, kRight = 120.0, kTop = 50.0, kBottom = 38.0;

// A line chart over time with axes, horizontal threshold lines (and bands)
// and vertical instants, each labelled.
void WriteChart(const ChartSpec& c, double height, std::ostream& out) {
  const double pw = kChartWidth - kLeft - kRight, ph = height - kTop - kBottom;
  auto X = [&](double t) { return kLeft + (t - c.t0) / (c.t1 - c.t0) * pw; };
  auto Y = [&](double v) { return kTop + ph - (v - c.y0) / (c.y1 - c.y0) * ph; };
  out << "<svg class=\"chart " << c.cls << "\" width=\"" << F(kChartWidth) << "\" height=\""
      << F(height) << "\" viewBox=\"0 0 " << F(kChartWidth) << " " << F(height)
      << "\" role=\"img\" aria-label=\"" << H(c.title) << "\">\n<title>" << H(c.title)
      << "</title>\n<rect x=\"0\" y=\"0\" width=\"" << F(kChartWidth) << "\" height=\"" << F(height)
      << "\" fill=\"#fff\"/>\n";
  // Bands between consecutive levels, in the colour of the upper one.
  if (c.bands) {
    double below = c.y0;
    for (std::size_t i = 0; i + 1 < c.levels.size(); ++i) {  // none above the last but one
      const Level& l = c.levels[i];
      const double top = std::min(l.value, c.y1);
      if (top > below)
        out << "<rect class=\"band\" x=\"" << F(kLeft) << "\" y=\"" << F(Y(top)) << "\" width=\""
            << F(pw) << "\" height=\"" << F(Y(below) - Y(top)) << "\" fill=\"" << l.colour
            << "\" fill-opacity=\"0.10\"/>\n";
      below = std::max(below, top);
    }
  }
  // Grid and tick labels.
  const double ystep = NiceStep(c.y1 - c.y0, 6);
  for (double v = std::ceil(c.y0 / ystep) * ystep; v <= c.y1 + 1e-9; v += ystep)
    out << "<line x1=\"" << F(kLeft) << "\" y1=\"" << F(Y(v)) << "\" x2=\"" << F(kLeft + pw)
        << "\" y2=\"" << F(Y(v)) << "\" stroke=\"#e4e4e4\"/><text x=\"" << F(kLeft - 5) << "\" y=\""
        << F(Y(v) + 4) << "\" font-size=\"10\" text-anchor=\"end\">"
        << Num0(std::abs(v) < 1e-9 ? 0.0 : v) << "</text>\n";
  const double tstep = NiceStep(c.t1 - c.t0, 10);
  for (double t = std::ceil(c.t0 / tstep) * tstep; t <= c.t1 + 1e-9; t += tstep)
    out << "<line x1=\"" << F(X(t)) << "\" y1=\"" << F(kTop + ph) << "\" x2=\"" << F(X(t))
        << "\" y2=\"" << F(kTop + ph + 4) << "\" stroke=\"#000\"/><text x=\"" << F(X(t))
        << "\" y=\"" << F(kTop + ph + 16) << "\" font-size=\"10\" text-anchor=\"middle\">"
        << Num0(t) << "</text>\n";
  out << "<rect x=\"" << F(kLeft) << "\" y=\"" << F(kTop) << "\" width=\"" << F(pw)
      << "\" height=\"" << F(ph) << "\" fill=\"none\" stroke=\"#000\"/>\n";
  out << "<text x=\"" << F(kLeft + pw / 2) << "\" y=\"" << F(height - 6)
      << "\" font-size=\"11\" text-anchor=\"middle\">time (s)</text>\n<text x=\"12\" y=\""
      << F(kTop + ph / 2) << "\" font-size=\"11\" text-anchor=\"middle\" transform=\"rotate(-90 12 "
      << F(kTop + ph / 2) << ")\">" << H(c.y_label) << "</text>\n";
  // Threshold lines, labels on the right pushed apart so that none overlap.
  double last_label_y = std::numeric_limits<double>::infinity();
  for (const Level& l : c.levels) {
    if (l.value < c.y0 || l.value > c.y1) continue;
    const double y = Y(l.value);
    out << "<line class=\"level\" x1=\"" << F(kLeft) << "\" y1=\"" << F(y) << "\" x2=\""
        << F(kLeft + pw) << "\" y2=\"" << F(y) << "\" stroke=\"" << l.colour
        << "\" stroke-width=\"1.2\" stroke-dasharray=\"6 3\"/>\n";
    const double ly = std::min(y + 4, last_label_y - 11);
    last_label_y = ly;
    out << "<text x=\"" << F(kLeft + pw + 5) << "\" y=\"" << F(ly) << "\" font-size=\"10\" fill=\""
        << l.colour << "\">" << H(l.label) << "</text>\n";
  }
  // Data.
  for (const Line& l : c.lines) {
    std::vector<std::pair<double, double>> pts;
    for (const auto& [t, v] : l.pts) pts.emplace_back(X(t), std::isfinite(v) ? Y(v) : kNaN);
    Polylines(pts,
              "stroke=\"" + l.colour + "\" stroke-width=\"1.8\"" +
                  (l.dashed ? " stroke-dasharray=\"7 3\"" : ""),
              out);
  }
  // Instants: vertical lines, labels in up to three rows above the plot.
  std::vector<double> row_end(3, -std::numeric_limits<double>::infinity());
  for (const Marker& m : c.markers) {
    if (m.t_s < c.t0 || m.t_s > c.t1) continue;
    const double x = X(m.t_s);
    const double w = 5.6 * static_cast<double>(m.label.size());
    // Centred on its line, or starting / ending there near the chart's edges.
    const double from = std::clamp(x - w / 2, 2.0, kChartWidth - 2.0 - w);
    const char* anchor = from > x - w / 2 ? "start" : from < x - w / 2 ? "end" : "middle";
    const double tx = from > x - w / 2 ? from : from < x - w / 2 ? from + w : x;
    std::size_t row = 0;
    while (row + 1 < row_end.size() && row_end[row] > from) ++row;
    row_end[row] = from + w + 6;
    out << "<line class=\"instant\" x1=\"" << F(x) << "\" y1=\"" << F(kTop) << "\" x2=\"" << F(x)
        << "\" y2=\"" << F(kTop + ph) << "\" stroke=\"" << m.colour
        << "\" stroke-width=\"1.2\"/><text x=\"" << F(tx) << "\" y=\""
        << F(kTop - 6 - 13.0 * static_cast<double>(row)) << "\" font-size=\"10\" fill=\""
        << m.colour << "\" text-anchor=\"" << anchor << "\">" << H(m.label) << "</text>\n";
  }
  out << "</svg>\n";
}

// The curves of an encounter's charts over [t0, t1], at the vessel under test's samples, the
// window's ends and the CPA.
struct Curves {
  Line range{.colour = "#000"}, dev_own{.colour = kOwnColour},
      dev_oth{.colour = "#444444", .dashed = true}, v_own{.colour = kOwnColour},
      v_oth{.colour = "#444444", .dashed = true};
  double r_max = 0, dev_max = 10, v_max = 1;
  double h0 = kNaN, hc0 = kNaN;  // headings at t0
};

Curves CurvesOf(const Track& own, const Track& oth, double t0, double t1, double t_cpa) {
  std::set<double> ts = {t0, t1};
  if (t_cpa > t0 && t_cpa < t1) ts.insert(t_cpa);
  for (double t : own.t)
    if (t > t0 && t < t1) ts.insert(t);
  Curves c;
  if (const auto o0 = At(own, t0)) c.h0 = o0->h;
  if (const auto c0 = At(oth, t0)) c.hc0 = c0->h;
  for (double t : ts) {
    const auto a = At(own, t), b = At(oth, t);
    if (!a || !b) continue;
    const double r = std::hypot(b->x - a->x, b->y - a->y);
    c.range.pts.emplace_back(t, r);
    c.r_max = std::max(c.r_max, r);
    const double da = AngleDiff(c.h0, a->h), db = AngleDiff(c.hc0, b->h);
    c.dev_own.pts.emplace_back(t, da);
    c.dev_oth.pts.emplace_back(t, db);
    for (double d : {da, db})
      if (std::isfinite(d)) c.dev_max = std::max(c.dev_max, std::abs(d));
    c.v_own.pts.emplace_back(t, a->v);
    c.v_oth.pts.emplace_back(t, b->v);
    for (double v : {a->v, b->v})
      if (std::isfinite(v)) c.v_max = std::max(c.v_max, v);
  }
  return c;
}

// The detection, rule-entry (one line when they coincide), maneuver-onset and CPA instants.
std::vector<Marker> InstantsOf(const Encounter& enc) {
  std::vector<Marker> markers;
  if (std::abs(enc.t_entry - enc.t_detect) < 1e-6) {
    markers.push_back(
        {enc.t_detect, "detection = rule entry " + Fixed(enc.t_detect, 0) + " s", "#555555"});
  } else {
    markers.push_back({enc.t_detect, "detection " + Fixed(enc.t_detect, 0) + " s", "#555555"});
    markers.push_back({enc.t_entry, "rule entry " + Fixed(enc.t_entry, 0) + " s", "#1b5e20"});
  }
  if (enc.t_maneuver)
    markers.push_back(
        {*enc.t_maneuver, "maneuver " + Fixed(*enc.t_maneuver, 0) + " s", kManeuverColour});
  markers.push_back({enc.t_cpa, "CPA " + Fixed(enc.t_cpa, 0) + " s", "#000000"});
  std::stable_sort(markers.begin(), markers.end(),
                   [](const Marker& a, const Marker& b) { return a.t_s < b.t_s; });
  return markers;
}

// Range, course change and speed over the encounter from the scenario's tracks, with the
// range thresholds and the detection, rule-entry, maneuver-onset and CPA instants.
void WriteEncounterCharts(const json& e, const std::map<std::string, Track>& tracks,
                          const Ranges& rg, std::ostream& out) {
  const Encounter enc = EncounterOf(e);
  const auto oi = tracks.find(enc.vessel), ci = tracks.find(enc.contact);
  if (oi == tracks.end() || ci == tracks.end()) {
    out << "<p>No track data for a plot.</p>\n";
    return;
  }
  const Track &own = oi->second, &oth = ci->second;
  const double t0 = std::max({enc.t_detect, own.t.front(), oth.t.front()});
  const double t1 = std::min({std::max(enc.t_end, enc.t_cpa), own.t.back(), oth.t.back()});
  if (!(t1 > t0)) {
    out << "<p>No track data for a plot.</p>\n";
    return;
  }
  const Curves c = CurvesOf(own, oth, t0, t1, enc.t_cpa);
  const std::vector<Marker> markers = InstantsOf(enc);
  const std::string who = enc.vessel + " vs " + enc.contact;
  ChartSpec rc{.cls = "range",
               .title = who + ": range over time with the range thresholds",
               .y_label = "range (m)",
               .t0 = t0,
               .t1 = t1,
               .y0 = 0,
               .y1 = std::max(c.r_max, rg.detect) * 1.05,
               .lines = {c.range},
               .levels = {{rg.col, "R_col " + Distance(rg.col), kCollisionColour},
                          {rg.nm, "R_nm " + Distance(rg.nm), kNearMissColour},
                          {rg.min, "R_min " + Distance(rg.min), kMinColour},
                          {rg.pref, "R_pref " + Distance(rg.pref), kPrefColour},
                          {rg.detect, "R_detect " + Distance(rg.detect), kDetectColour}},
               .bands = true,
               .markers = markers};
  std::sort(rc.levels.begin(), rc.levels.end(),
            [](const Level& a, const Level& b) { return a.value < b.value; });
  WriteChart(rc, 280, out);
  auto deg = [](double h) { return std::isfinite(h) ? Fixed(h, 0) + " deg" : std::string("?"); };
  if (own.has_heading || oth.has_heading)
    WriteChart({.cls = "heading",
                .title = who + ": course change from the heading at detection (+ starboard)",
                .y_label = "course change (deg)",
                .t0 = t0,
                .t1 = t1,
                .y0 = -c.dev_max * 1.1,
                .y1 = c.dev_max * 1.1,
                .lines = {c.dev_oth, c.dev_own},
                .levels = {{0.0, "0 deg", "#999999"}},
                .markers = markers},
               200, out);
  if (own.has_speed || oth.has_speed)
    WriteChart({.cls = "speed",
                .title = who + ": speed",
                .y_label = "speed (m/s)",
                .t0 = t0,
                .t1 = t1,
                .y0 = 0,
                .y1 = c.v_max * 1.15,
                .lines = {c.v_oth, c.v_own},
                .markers = markers},
               200, out);
  out << "<p class=\"chart-key\"><span style=\"color:" << kOwnColour << "\">&#9644; "
      << H(enc.vessel) << "</span> (heading at detection " << H(deg(c.h0))
      << "), <span style=\"color:#444444\">"
      << "- - " << H(enc.contact) << "</span> (heading at detection " << H(deg(c.hc0))
      << "); range: black.</p>\n";
}

// ------------------------------------------------------------ the page's sections

void Row(std::ostream& out, const std::string& key, const std::string& value_html) {
  out << "<tr><th>" << H(key) << "</th><td>" << value_html << "</td></tr>\n";
}

std::string Or(const json& j, const char* k, int d, const char* unit) {
  const auto v = Num(j, k);
  return v ? Fixed(*v, d) + unit : std::string("-");
}

std::string Sha(const json& j) {
  const std::string s = Str(j, "sha256");
  return s.empty() ? "" : " <span class=\"mono\">sha256 " + H(s) + "</span>";
}

// The document head and the title with the overall verdict.
void WriteHead(const json& d, std::ostream& out) {
  const json& vessel = Get(d, "vessel");
  const json& session = Get(d, "session");
  const std::string name =
      Str(vessel, "vessel_name").empty() ? Str(vessel, "vessel_id") : Str(vessel, "vessel_name");
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>roadtest "
         "dossier "
      << H(Str(session, "id")) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  out << "<h1>COLREGS certification dossier: " << H(name)
      << "</h1>\n<p>Overall verdict: " << VerdictSpan(Str(Get(d, "verdict"), "overall"))
      << " (profile " << H(Str(Get(d, "profile"), "name")) << ", session " << H(Str(session, "id"))
      << ")</p>\n";
}

// One row per Table 1 category: its scope, verdict and every reason.
void WriteCategoryTable(const json& d, std::ostream& out) {
  out << "<h2>Verdict by category (Table "
         "1)</h2>\n<table>\n<tr><th>Category</th><th>Scope</th><th>Verdict</th>"
         "<th>Reasons</th></tr>\n";
  for (const json& v : Arr(Get(d, "verdict"), "categories")) {
    out << "<tr><td>" << H(Str(v, "category")) << "</td><td>" << H(Str(v, "title"))
        << "</td><td class=\"verdict " << VerdictClass(Str(v, "verdict")) << "\">"
        << H(Str(v, "verdict")) << "</td><td>";
    if (!Arr(v, "reasons").empty()) {
      out << "<ul class=\"reasons\">";
      for (const json& s : Arr(v, "reasons"))
        out << "<li>" << H(s.is_string() ? s.get<std::string>() : s.dump()) << "</li>";
      out << "</ul>";
    }
    out << "</td></tr>\n";
  }
  out << "</table>\n";
}

// The run's identification: vessel, session, suite, profile, evaluator, track log and tool.
void WriteRunTable(const json& d, std::ostream& out) {
  out << "<h2>Run</h2>\n<table>\n";
  const json& id = Get(d, "vessel");
  Row(out, "vessel under test", H(Str(id, "vessel_id")));
  Row(out, "vendor", H(Str(id, "vendor")));
  Row(out, "vessel name", H(Str(id, "vessel_name")));
  Row(out, "software version", H(Str(id, "software_version")));
  Row(out, "vessel type", H(Str(id, "vessel_type")));
  Row(out, "length", H(Or(id, "length_m", 1, " m")));
  for (const auto& [k, v] : Get(id, "extra").items())
    Row(out, k, H(v.is_string() ? v.get<std::string>() : v.dump()));
  Row(out, "truth mode", H(Str(d, "truth_mode")));
  const json& s = Get(d, "session");
  Row(out, "session",
      H(Str(s, "id")) + (Str(s, "started_utc").empty() ? "" : ", " + H(Str(s, "started_utc"))) +
          (Str(s, "ended_utc").empty() ? "" : " to " + H(Str(s, "ended_utc"))));
  Row(out, "suite", H(Str(Get(d, "suite"), "name")) + Sha(Get(d, "suite")));
  Row(out, "profile", H(Str(Get(d, "profile"), "name")) + Sha(Get(d, "profile")));
  Row(out, "evaluator preset", H(Str(Get(d, "evaluator_config"), "preset")));
  Row(out, "track log", H(Str(Get(d, "track_log"), "path")) + Sha(Get(d, "track_log")));
  const json& c = Get(d, "conditions");
  Row(out, "DDS Security",
      Bool(c, "dds_security")
          ? std::string("on (authenticated, access-controlled, signed)")
          : std::string("<b>off</b> (--insecure: any process on the host could join)"));
  const std::string key = Str(c, "signing_key"), keyid = Str(c, "signing_key_id");
  Row(out, "signing key",
      H(key == "development" ? "development key (not the certifier's)" : key) +
          (keyid.empty() ? "" : " <span class=\"mono\">keyid " + H(keyid) + "</span>"));
  Row(out, "tool", H(Str(Get(d, "tool"), "name") + " " + Str(Get(d, "tool"), "version")));
  out << "</table>\n";
}

std::string Value(const json& v) {
  if (v.is_null()) return "-";
  if (v.is_number()) return common::FormatNumber(v.get<double>());
  return v.is_string() ? v.get<std::string>() : v.dump();
}

// The thresholds the encounters were scored with: base value, effective value, and where the
// profile overrode it.
void WriteThresholds(const json& d, std::ostream& out) {
  out << "<h2>Effective thresholds</h2>\n<p>The evaluator configuration the encounters were "
         "scored with (preset "
      << H(Str(Get(d, "evaluator_config"), "preset")) << ") after the overrides of profile "
      << H(Str(Get(d, "profile"), "name"))
      << "; the base is the configuration before them (suite or preset).</p>\n<table "
         "class=\"thresholds\">\n<tr><th>threshold</th><th>key</th><th>base</th>"
         "<th>effective</th><th>profile</th></tr>\n";
  const json& rows = Arr(d, "thresholds");
  for (const json& r : rows) {
    const bool over = Bool(r, "overridden");
    const std::string unit = Str(r, "key").rfind("ranges_m.", 0) == 0 ? " m" : "";
    out << "<tr" << (over ? " class=\"overridden\"" : "") << "><td>" << H(Str(r, "name"))
        << "</td><td class=\"mono\">" << H(Str(r, "key")) << "</td><td>"
        << H(Value(Get(r, "base")) + (Get(r, "base").is_null() ? "" : unit)) << "</td><td>"
        << H(Value(Get(r, "effective")) + unit) << "</td><td>" << (over ? "overridden" : "")
        << "</td></tr>\n";
  }
  if (rows.empty()) {
    const Ranges g = RangesOf(d);
    for (const auto& [n, v] : {std::pair<const char*, double>{"R_col", g.col},
                               {"R_nm", g.nm},
                               {"R_min", g.min},
                               {"R_pref", g.pref},
                               {"R_detect", g.detect}})
      out << "<tr><td>" << n << "</td><td></td><td>-</td><td>" << H(Distance(v))
          << "</td><td></td></tr>\n";
  }
  out << "</table>\n";
}

// Every check and note of each category that has any.
void WriteChecks(const json& d, std::ostream& out) {
  out << "<h2>Checks</h2>\n";
  for (const json& v : Arr(Get(d, "verdict"), "categories")) {
    if (Arr(v, "checks").empty() && Arr(v, "notes").empty()) continue;
    out << "<h3>Category " << H(Str(v, "category")) << ": " << VerdictSpan(Str(v, "verdict"))
        << "</h3>\n<table>\n<tr><th>Check</th><th>Outcome</th><th>Finding</th></tr>\n";
    for (const json& c : Arr(v, "checks"))
      out << "<tr><td class=\"mono\">" << H(Str(c, "id")) << "</td><td class=\"verdict "
          << VerdictClass(Str(c, "outcome")) << "\">" << H(Str(c, "outcome")) << "</td><td>"
          << H(Str(c, "sentence")) << "</td></tr>\n";
    out << "</table>\n";
    for (const json& n : Arr(v, "notes"))
      out << "<p>Note: " << H(n.is_string() ? n.get<std::string>() : n.dump()) << "</p>\n";
  }
}

// Every check that is not PASS citing scenario `id` (encounter `index`, or any when nullopt),
// as "V: sentence", in category and check order, each once.
std::vector<std::string> Findings(const json& d, const std::string& id,
                                  std::optional<std::size_t> index) {
  std::vector<std::string> out;
  for (const json& v : Arr(Get(d, "verdict"), "categories"))
    for (const json& c : Arr(v, "checks")) {
      if (Str(c, "outcome") == "PASS") continue;
      bool cites = false;
      for (const json& e : Arr(c, "encounters"))
        cites = cites || (Str(e, "scenario") == id &&
                          (!index || NumOr(e, "index", -1) == static_cast<double>(*index)));
      const std::string s =
          Str(v, "category") + ": " + Str(c, "outcome") + ": " + Str(c, "sentence");
      if (cites && std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
    }
  return out;
}

void WriteFindings(const std::vector<std::string>& f, const char* what, std::ostream& out) {
  if (f.empty()) return;
  out << "<p>" << what << "</p>\n<ul class=\"findings\">\n";
  for (const auto& s : f) out << "<li>" << H(s) << "</li>\n";
  out << "</ul>\n";
}

// A score breakdown of an encounter: the penalties under `key`, or that it
// had none; `title` names the score ("Score breakdown").
void WritePenalties(const json& e, const char* key, const char* title, std::ostream& out) {
  const json& pen = Arr(e, key);
  if (pen.empty()) {
    out << "<p>" << title << ": no penalty.</p>\n";
    return;
  }
  out << "<p>" << title << ":</p>\n<ul>\n";
  for (const json& p : pen)
    out << "<li><span class=\"mono\">" << H(Str(p, "id")) << "</span> "
        << Fixed(NumOr(p, "value", 0), 1) << ": " << H(Str(p, "why")) << "</li>\n";
  out << "</ul>\n";
}

// The intended role of the vessel under test toward `contact`, "" when none is recorded.
std::string IntendedRole(const json& s, const std::string& contact) {
  std::string r = Str(Get(s, "intended_roles"), contact.c_str());
  if (!r.empty()) return r;
  for (const json& c : Arr(Get(s, "proctor"), "contacts"))
    if (Str(c, "id") == contact) return Str(c, "intended_role");
  return "";
}

// One encounter: key figures, the findings that cite it, charts, score breakdown and notes.
void WriteEncounter(const json& d, const json& s, std::size_t index,
                    const std::map<std::string, Track>& tracks, const Ranges& rg,
                    std::ostream& out) {
  const json& e = Arr(s, "encounters")[index];
  const Encounter enc = EncounterOf(e);
  out << "<div class=\"encounter\">\n<h4>" << H(enc.vessel) << " vs " << H(enc.contact)
      << (enc.meeting > 1 ? " #" + std::to_string(enc.meeting) : "") << ": " << H(enc.rule)
      << "</h4>\n<table>\n";
  const std::string intended = IntendedRole(s, enc.contact);
  Row(out, "role",
      "scored " + H(enc.rule) + "; intended " + (intended.empty() ? "none" : H(intended)) +
          (intended.empty() || intended == enc.rule ? "" : " <b>(differs)</b>"));
  Row(out, "detection", Fixed(enc.t_detect, 1) + " s at " + Fixed(enc.r_detect, 0) + " m");
  Row(out, "rule entry",
      Fixed(enc.t_entry, 1) + " s at " + Fixed(enc.r_entry, 0) + " m; alpha " +
          Or(e, "alpha_0", 1, " deg") + ", beta " + Or(e, "beta_0", 1, " deg"));
  if (const auto p = Num(e, "predicted_r_cpa_0"))
    Row(out, "predicted CPA at rule entry",
        Fixed(*p, 0) + " m (risk of collision when below " + H(Distance(rg.risk_cpa)) + ": " +
            (*p < rg.risk_cpa ? "risk" : "no risk") + ")");
  if (enc.t_maneuver)
    Row(out, "maneuver onset",
        Fixed(*enc.t_maneuver, 1) + " s at " + Or(e, "r_maneuver", 0, " m") +
            "; largest course change " + Or(e, "course_change_deg", 1, " deg") + "; speed " +
            Or(e, "v0", 2, "") + " m/s at detection, " + Or(e, "v_min", 2, "") + " to " +
            Or(e, "v_max", 2, "") + " m/s before CPA");
  else
    Row(out, "maneuver onset", "none measured before CPA");
  Row(out, "CPA",
      Fixed(enc.r_cpa, 0) + " m at " + Fixed(enc.t_cpa, 1) + " s; alpha " +
          Or(e, "alpha_cpa", 1, " deg") + ", beta " + Or(e, "beta_cpa", 1, " deg") +
          (Bool(e, "collision")   ? " (collision)"
           : Bool(e, "near_miss") ? " (near miss)"
                                  : ""));
  Row(out, "safety", Or(e, "safety", 1, " %") + ": " + H(Str(Get(e, "safety_detail"), "why")));
  Row(out, "compliance", Num(e, "compliance") ? Or(e, "compliance", 1, " %") : "- (no rule)");
  Row(out, "conduct (Rules 6, 8)", Num(e, "conduct") ? Or(e, "conduct", 1, " %") : "- (no rule)");
  Row(out, "risk assessment (Rule 7)",
      Num(e, "assessment")   ? Or(e, "assessment", 1, " %")
      : Num(e, "compliance") ? std::string("- (the vessel reported no risk assessment)")
                             : std::string("- (no rule)"));
  Row(out, "complete", Bool(e, "complete") ? "yes" : "no (not scored)");
  out << "</table>\n";
  WriteFindings(Findings(d, Str(s, "id"), index), "Findings citing this encounter:", out);
  WriteEncounterCharts(e, tracks, rg, out);
  WritePenalties(e, "penalties", "Score breakdown", out);
  WritePenalties(e, "conduct_penalties", "Conduct breakdown (Rules 6, 8)", out);
  WritePenalties(e, "assessment_penalties", "Risk assessment breakdown (Rule 7)", out);
  for (const json& n : Arr(e, "notes"))
    out << "<p>Note: " << H(n.is_string() ? n.get<std::string>() : n.dump()) << "</p>\n";
  out << "</div>\n";
}

// The proctor's record of the scenario's contacts (its outcome.json): who
// they were, as the suite or traffic situation gave them.
void WriteContacts(const json& s, std::ostream& out) {
  const json& c = Arr(Get(s, "proctor"), "contacts");
  if (c.empty()) return;
  out << "<table class=\"contacts\"><tr><th>contact</th><th>name</th><th>MMSI</th><th>type</th>"
         "<th>ship type</th><th>length x beam (m)</th><th>kind (Rule 18)</th>"
         "<th>navigational status</th></tr>\n";
  for (const json& k : c) {
    if (!k.is_object()) continue;
    const std::string beam = Str(k, "beam_m");
    out << "<tr><td>" << H(Str(k, "id")) << "</td><td>" << H(Str(k, "name")) << "</td><td>"
        << H(Str(k, "mmsi")) << "</td><td>" << H(Str(k, "type")) << "</td><td>"
        << H(Str(k, "ship_type")) << "</td><td>" << H(Str(k, "length_m"))
        << (beam.empty() ? "" : " x " + H(beam)) << "</td><td>" << H(Str(k, "kind")) << "</td><td>"
        << H(Str(k, "nav_status")) << "</td></tr>\n";
  }
  out << "</table>\n";
}

// Per contact: the intended role of the vessel under test toward it and the scored role of
// each of its encounters.
void WriteRoles(const json& s, std::ostream& out) {
  std::vector<std::string> contacts;
  auto add = [&](const std::string& c) {
    if (!c.empty() && std::find(contacts.begin(), contacts.end(), c) == contacts.end())
      contacts.push_back(c);
  };
  for (const json& c : Arr(Get(s, "proctor"), "contacts")) add(Str(c, "id"));
  for (const auto& [c, r] : Get(s, "intended_roles").items()) add(c);
  for (const json& e : Arr(s, "encounters")) add(Str(e, "contact"));
  if (contacts.empty()) return;
  out << "<table class=\"roles\"><tr><th>contact</th><th>intended role of the vessel under "
         "test</th><th>scored role</th><th>as intended</th></tr>\n";
  for (const std::string& c : contacts) {
    const std::string intended = IntendedRole(s, c);
    std::vector<std::string> scored;
    bool differs = false;
    for (const json& e : Arr(s, "encounters"))
      if (Str(e, "contact") == c) {
        const int m = static_cast<int>(NumOr(e, "meeting", 1));
        scored.push_back(Str(e, "rule") + (m > 1 ? " (meeting " + std::to_string(m) + ")" : ""));
        differs = differs || (!intended.empty() && Str(e, "rule") != intended);
      }
    std::string joined;
    for (const auto& r : scored) joined += (joined.empty() ? "" : ", ") + r;
    out << "<tr><td>" << H(c) << "</td><td>" << (intended.empty() ? "-" : H(intended))
        << "</td><td>" << (scored.empty() ? "no encounter" : H(joined)) << "</td><td>"
        << (intended.empty() ? "-"
            : scored.empty() ? "<b>no</b> (no encounter)"
            : differs        ? "<b>no</b>"
                             : "yes")
        << "</td></tr>\n";
  }
  out << "</table>\n";
}

// Scenario `i` of the document: status, findings, roles, contacts, plot and encounters.
void WriteScenario(const json& d, std::size_t i, const Ranges& rg, std::ostream& out) {
  const json& s = Arr(d, "scenarios")[i];
  const std::string id = Str(s, "id"), status = Str(s, "status");
  const std::vector<std::string> findings = Findings(d, id, std::nullopt);
  const bool failed = std::any_of(findings.begin(), findings.end(), [](const std::string& f) {
    return f.find(": FAIL: ") != std::string::npos;
  });
  const std::string cls = status != "COMPLETED" ? "inconclusive"
                          : failed              ? "fail"
                          : findings.empty()    ? "pass"
                                                : "inconclusive";
  out << "<h3 id=\"scenario-" << i << "\">Scenario " << H(id) << ": <span class=\"verdict " << cls
      << "\">" << H(status) << "</span></h3>\n<p>";
  if (!Str(s, "reason").empty()) out << "Reason: " << H(Str(s, "reason")) << ". ";
  if (Get(s, "intended_roles").empty())
    out << "Intended role of the vessel under test: "
        << (Str(s, "intended_role").empty() ? "none" : H(Str(s, "intended_role"))) << ". ";
  const std::string note = Str(Get(s, "role_check"), "note");
  out << "Role check: " << (note.empty() ? std::string("as intended") : H(note)) << ".";
  if (const auto vis = Num(s, "visibility_m"))
    out << " Restricted visibility: " << H(common::FormatNumber(*vis))
        << " m (a contact beyond it is not in sight: Rule 19).";
  out << "</p>\n";
  WriteFindings(findings, "Every finding citing this scenario:", out);
  WriteRoles(s, out);
  WriteContacts(s, out);
  std::map<std::string, Track> tracks;
  for (const auto& [vid, cols] : Get(s, "tracks").items()) {
    Track t = TrackOf(cols);
    if (t.t.size() >= 2) tracks[vid] = std::move(t);
  }
  WriteScenarioMap(s, tracks, Str(Get(d, "vessel"), "vessel_id"), rg, out);
  const json& encs = Arr(s, "encounters");
  if (encs.empty()) out << "<p>No encounter of the vessel under test.</p>\n";
  for (std::size_t j = 0; j < encs.size(); ++j) WriteEncounter(d, s, j, tracks, rg, out);
}

}  // namespace

std::string RenderHtml(const json& d) {
  if (!d.is_object() || Str(d, "schema") != kDossierSchema)
    throw common::Error(
        "dossier.543",
        "not a " + std::string(kDossierSchema) + " document (schema " +
            (d.is_object() && d.contains("schema") ? d["schema"].dump() : std::string("missing")) +
            ")");
  std::ostringstream out;
  const Ranges rg = RangesOf(d);
  WriteHead(d, out);
  WriteCategoryTable(d, out);
  WriteRunTable(d, out);
  WriteThresholds(d, out);
  WriteChecks(d, out);
  out << "<h2>Scenarios</h2>\n";
  for (std::size_t i = 0; i < Arr(d, "scenarios").size(); ++i) WriteScenario(d, i, rg, out);
  out << "<p>Generated by " << H(Str(Get(d, "tool"), "name")) << " "
      << H(Str(Get(d, "tool"), "version"))
      << ". The signed record is dossier.json (DSSE envelope dossier.json.dsse); this page is "
         "its rendering ("
      << H(Str(d, "html_renderer"))
      << "): <span class=\"mono\">roadtest render dossier.json</span> rebuilds it byte for byte "
         "and <span class=\"mono\">roadtest verify</span> checks it.</p>\n";
  out << "</body>\n</html>\n";
  return out.str();
}

}  // namespace roadtest::reports
