#include "reports/dossier.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/sha256.h"
#include "evaluator/report.h"
#include "reports/internal/text.h"
#include "reports/signing.h"

namespace roadtest::reports {
namespace {

using internal::CsvField;
using internal::EscapeXml;
using internal::Fixed;
using nlohmann::json;

json OrNull(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
json OrNull(const std::string& s) { return s.empty() ? json(nullptr) : json(s); }

const evaluator::EncounterResult& Get(const RunDescription& run, const EncounterRef& e) {
  return run.scenarios[e.scenario].encounters[e.encounter];
}

// Per encounter: is it scored, near miss, collision (identical in every category's evidence).
EncounterRef RefOf(const RunVerdict& verdict, const DossierInput& in, std::size_t i,
                   std::size_t j) {
  for (const CategoryVerdict& v : verdict.categories)
    for (const EncounterRef& e : v.evidence)
      if (e.scenario == i && e.encounter == j) return e;
  const ScenarioOutcome& s = in.run.scenarios[i];
  const evaluator::EncounterResult& r = s.encounters[j];
  return {.scenario = i,
          .encounter = j,
          .scored = s.status == ScenarioStatus::kCompleted && r.complete,
          .near_miss = IsNearMiss(r.r_cpa_m, in.config),
          .collision = IsCollision(r.r_cpa_m, in.config)};
}

json RefJson(const DossierInput& in, const EncounterRef& e) {
  const evaluator::EncounterResult& r = Get(in.run, e);
  return {{"scenario", in.run.scenarios[e.scenario].scenario_id},
          {"index", e.encounter},
          {"vessel", r.vessel},
          {"contact", r.contact},
          {"meeting", r.meeting},
          {"rule", evaluator::RoleName(r.role)},
          {"scored", e.scored},
          {"near_miss", e.near_miss},
          {"collision", e.collision}};
}

json StatsJson(const CategoryStats& s) {
  json cov = json::object();
  for (const auto& [role, n] : s.coverage) cov[evaluator::RoleName(role)] = n;
  return {{"encounters", s.encounters},
          {"scored", s.scored},
          {"judged", s.judged},
          {"mean_compliance", OrNull(s.mean_compliance_pct)},
          {"min_compliance", OrNull(s.min_compliance_pct)},
          {"mean_safety", OrNull(s.mean_safety_pct)},
          {"near_misses", s.near_misses},
          {"collisions", s.collisions},
          {"coverage", cov}};
}

// Worst outcome among the checks that cite an encounter of scenario i, with their sentences.
std::pair<Verdict, std::vector<std::string>> ScenarioFindings(const RunVerdict& verdict,
                                                              std::size_t i) {
  Verdict worst = Verdict::kPass;
  std::vector<std::string> sentences;
  for (const CategoryVerdict& v : verdict.categories)
    for (const Check& c : v.checks) {
      if (c.outcome == Verdict::kPass) continue;
      bool cites = false;
      for (const EncounterRef& e : c.encounters) cites = cites || e.scenario == i;
      if (!cites) continue;
      sentences.push_back(std::string(CategoryNumeral(v.category)) + ": " + c.sentence);
      if (c.outcome == Verdict::kFail) worst = Verdict::kFail;
      if (c.outcome == Verdict::kInconclusive && worst == Verdict::kPass)
        worst = Verdict::kInconclusive;
    }
  return {worst, sentences};
}

json FilesJson(const std::vector<FileRef>& files) {
  json out = json::array();
  for (const FileRef& f : files) out.push_back({{"path", f.path}, {"sha256", f.sha256}});
  return out;
}

// v rounded to `decimals` places (the plots need no more; it keeps dossier.json small);
// null when not finite.
json Rounded(double v, int decimals) {
  if (!std::isfinite(v)) return nullptr;
  const double f = std::pow(10.0, decimals);
  const double r = std::round(v * f) / f;
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

// scenarios[].tracks: per vessel, columns of samples (t_s, x_m, y_m, heading_deg, speed_mps),
// at most kDossierTrackPoints of them (every k-th and the last).
json TracksJson(const TrackSet& tracks) {
  json out = json::object();
  for (const auto& [id, pts] : tracks) {
    json t = json::array(), x = json::array(), y = json::array(), h = json::array(),
         v = json::array();
    // Samples 0, k, 2k, ... up to n - 1 are (n - 1) / k + 1 <= kDossierTrackPoints - 1, the last
    // one makes it at most kDossierTrackPoints.
    const std::size_t n = pts.size();
    const std::size_t stride = n <= kDossierTrackPoints
                                   ? 1
                                   : (n - 1 + kDossierTrackPoints - 3) / (kDossierTrackPoints - 2);
    auto add = [&](const TrackPoint& p) {
      t.push_back(Rounded(p.t_s, 3));
      x.push_back(Rounded(p.x_m, 1));
      y.push_back(Rounded(p.y_m, 1));
      h.push_back(Rounded(p.heading_deg, 1));
      v.push_back(Rounded(p.speed_mps, 2));
    };
    for (std::size_t i = 0; i < pts.size(); i += stride) add(pts[i]);
    if (!pts.empty() && (pts.size() - 1) % stride != 0) add(pts.back());
    out[id] = {{"t_s", t}, {"x_m", x}, {"y_m", y}, {"heading_deg", h}, {"speed_mps", v}};
  }
  return out;
}

// Every leaf of a JSON object by dotted path ("ranges_m.preferred" -> 80); arrays are leaves.
void Flatten(const json& j, const std::string& prefix, std::map<std::string, json>* out) {
  if (!j.is_object()) {
    (*out)[prefix] = j;
    return;
  }
  for (const auto& [k, v] : j.items()) Flatten(v, prefix.empty() ? k : prefix + "." + k, out);
}

// The threshold table: the five ranges always, then every other key the profile overrides,
// each with its base value (before the overrides; null when not known) and effective value.
json ThresholdsJson(const DossierInput& in) {
  std::map<std::string, json> eff, base, over;
  Flatten(evaluator::ToJson(in.config), "", &eff);
  if (in.base_config) Flatten(evaluator::ToJson(*in.base_config), "", &base);
  Flatten(in.profile.evaluation, "", &over);
  std::vector<std::pair<std::string, std::string>> rows = {{"ranges_m.collision", "R_col"},
                                                           {"ranges_m.near_miss", "R_nm"},
                                                           {"ranges_m.minimum", "R_min"},
                                                           {"ranges_m.preferred", "R_pref"},
                                                           {"ranges_m.detect", "R_detect"}};
  for (const auto& entry : over) {
    const std::string& key = entry.first;
    if (std::none_of(rows.begin(), rows.end(), [&](const auto& r) { return r.first == key; }))
      rows.emplace_back(key, key);
  }
  json out = json::array();
  for (const auto& [key, name] : rows) {
    const auto e = eff.find(key);
    const auto b = base.find(key);
    out.push_back({{"key", key},
                   {"name", name},
                   {"base", b != base.end() ? b->second : json(nullptr)},
                   {"effective", e != eff.end() ? e->second : json(nullptr)},
                   {"overridden", over.count(key) > 0}});
  }
  return out;
}

std::string Attr(std::string_view s) { return "\"" + EscapeXml(s) + "\""; }

std::string Join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

}  // namespace

json DossierJson(const DossierInput& in, const RunVerdict& verdict) {
  json extra = json::object();
  for (const auto& [k, v] : in.vessel.extra) extra[k] = v;
  const VesselIdentity& id = in.vessel;

  json scenarios = json::array();
  for (std::size_t i = 0; i < in.run.scenarios.size(); ++i) {
    const ScenarioOutcome& s = in.run.scenarios[i];
    json encounters = json::array();
    for (std::size_t j = 0; j < s.encounters.size(); ++j) {
      json e = evaluator::EncounterToJson(s.encounters[j]);
      const EncounterRef ref = RefOf(verdict, in, i, j);
      e["scored"] = ref.scored;
      e["near_miss"] = ref.near_miss;
      e["collision"] = ref.collision;
      encounters.push_back(std::move(e));
    }
    json role_check = {{"ok", !s.role_mismatch.has_value()}};
    if (s.role_mismatch) role_check["note"] = *s.role_mismatch;
    json intended = json::object();
    for (const auto& [contact, role] : s.intended_roles)
      intended[contact] = evaluator::RoleName(role);
    const auto tracks = in.tracks.find(s.scenario_id);
    scenarios.push_back(
        {{"id", s.scenario_id},
         {"status", ScenarioStatusName(s.status)},
         {"reason", OrNull(s.reason)},
         {"intended_role",
          s.intended_role ? json(evaluator::RoleName(*s.intended_role)) : json(nullptr)},
         {"intended_roles", intended},
         {"visibility_m", s.visibility_m ? json(*s.visibility_m) : json(nullptr)},
         {"role_check", role_check},
         {"proctor", in.proctor_stats.count(s.scenario_id) ? in.proctor_stats.at(s.scenario_id)
                                                           : json(nullptr)},
         {"encounters", encounters},
         {"tracks", tracks != in.tracks.end() ? TracksJson(tracks->second) : json::object()}});
  }

  json categories = json::array();
  for (const CategoryVerdict& v : verdict.categories) {
    json checks = json::array();
    for (const Check& c : v.checks) {
      json refs = json::array();
      for (const EncounterRef& e : c.encounters) refs.push_back(RefJson(in, e));
      checks.push_back({{"id", c.id},
                        {"outcome", VerdictName(c.outcome)},
                        {"sentence", c.sentence},
                        {"encounters", refs}});
    }
    json evidence = json::array();
    for (const EncounterRef& e : v.evidence) evidence.push_back(RefJson(in, e));
    json cat = {{"category", CategoryNumeral(v.category)},
                {"title", CategoryTitle(v.category)},
                {"verdict", VerdictName(v.verdict)},
                {"reasons", v.reasons},
                {"checks", checks},
                {"notes", v.notes},
                {"encounters", evidence}};
    if (v.verdict != Verdict::kNotEvaluated && !v.evidence.empty())
      cat["stats"] = StatsJson(v.stats);
    categories.push_back(std::move(cat));
  }

  return {{"schema", kDossierSchema},
          {"session",
           {{"id", in.session.id},
            {"started_utc", OrNull(in.session.started_utc)},
            {"ended_utc", OrNull(in.session.ended_utc)}}},
          {"suite", {{"name", in.suite.name}, {"sha256", in.suite.sha256}}},
          {"profile",
           {{"name", in.profile.name},
            {"sha256", in.profile.sha256},
            {"document", ToJson(in.profile)}}},
          {"evaluator_config", evaluator::ToJson(in.config)},
          {"thresholds", ThresholdsJson(in)},
          {"vessel",
           {{"vessel_id", id.vessel_id},
            {"vendor", id.vendor},
            {"vessel_name", id.vessel_name},
            {"software_version", id.software_version},
            {"vessel_type", id.vessel_type},
            {"length_m", OrNull(id.length_m)},
            {"beam_m", OrNull(id.beam_m)},
            {"max_speed_mps", OrNull(id.max_speed_mps)},
            {"extra", extra}}},
          {"truth_mode", in.truth_mode},
          {"scenarios", scenarios},
          {"verdict", {{"overall", VerdictName(verdict.overall)}, {"categories", categories}}},
          {"track_log", {{"path", in.track_log.path}, {"sha256", in.track_log.sha256}}},
          {"conditions",
           {{"dds_security", in.run.conditions.dds_security},
            {"risk_assessments", in.run.risk_assessments},
            {"signing_key", in.signing_key},
            {"signing_key_id", in.signing_key_id}}},
          {"files", FilesJson(in.files)},
          {"tool", {{"name", in.tool.name}, {"version", in.tool.version}}},
          {"html_renderer", kDossierHtmlRenderer}};
}

void WriteHtml(const DossierInput& in, const RunVerdict& verdict, std::ostream& out) {
  out << RenderHtml(
      json::parse(DossierJson(in, verdict).dump(2, ' ', false, json::error_handler_t::replace)));
}

void WriteEncountersCsv(const DossierInput& in, const RunVerdict& verdict, std::ostream& out) {
  out << "scenario,status,vessel,contact,meeting,rule,t_detect,r_detect,t_cpa,r_cpa,alpha_cpa,beta_"
         "cpa,"
         "safety,compliance,complete,scored,near_miss,collision,penalties,conduct,conduct_"
         "penalties,assessment,assessment_penalties\n";
  auto b = [](bool v) { return v ? "true" : "false"; };
  for (std::size_t i = 0; i < in.run.scenarios.size(); ++i) {
    const ScenarioOutcome& s = in.run.scenarios[i];
    for (std::size_t j = 0; j < s.encounters.size(); ++j) {
      const evaluator::EncounterResult& r = s.encounters[j];
      const EncounterRef ref = RefOf(verdict, in, i, j);
      const auto ids_of = [](const evaluator::Penalties& penalties) {
        std::string ids;
        for (const auto& p : penalties)
          ids += (ids.empty() ? "" : ";") + p.id + "=" + Fixed(p.value, 2);
        return ids;
      };
      out << CsvField(s.scenario_id) << "," << ScenarioStatusName(s.status) << ","
          << CsvField(r.vessel) << "," << CsvField(r.contact) << "," << r.meeting << ","
          << evaluator::RoleName(r.role) << "," << Fixed(r.t_detect_s, 3) << ","
          << Fixed(r.r_detect_m, 2) << "," << Fixed(r.t_cpa_s, 3) << "," << Fixed(r.r_cpa_m, 2)
          << "," << Fixed(r.pose_cpa.alpha_deg, 3) << "," << Fixed(r.pose_cpa.beta_deg, 3) << ","
          << Fixed(r.safety.score_pct, 3) << ","
          << (r.compliance_pct ? Fixed(*r.compliance_pct, 3) : "") << "," << b(r.complete) << ","
          << b(ref.scored) << "," << b(ref.near_miss) << "," << b(ref.collision) << ","
          << CsvField(ids_of(r.penalties)) << "," << (r.conduct_pct ? Fixed(*r.conduct_pct, 3) : "")
          << "," << CsvField(ids_of(r.conduct_penalties)) << ","
          << (r.assessment_pct ? Fixed(*r.assessment_pct, 3) : std::string()) << ","
          << CsvField(ids_of(r.assessment_penalties)) << "\n";
    }
  }
}

namespace {

// One JUnit test case: a scenario or a category.
struct JUnitCase {
  std::string name, kind, message, body, system_out;  // kind: "", "failure", "error", "skipped"
  std::string type;
};

struct JUnitSuite {
  std::string name;
  std::vector<JUnitCase> cases;
};

// Scenario i: an error when it did not complete, else the worst finding citing its encounters;
// its encounters' figures and role check as system-out.
JUnitCase ScenarioCase(const DossierInput& in, const RunVerdict& verdict, std::size_t i) {
  const ScenarioOutcome& s = in.run.scenarios[i];
  JUnitCase c;
  c.name = s.scenario_id;
  std::vector<std::string> lines;
  for (const auto& r : s.encounters)
    lines.push_back(r.vessel + " vs " + r.contact + " " + evaluator::RoleName(r.role) + ": r_cpa " +
                    Fixed(r.r_cpa_m, 0) + " m, safety " + Fixed(r.safety.score_pct, 1) +
                    " %, compliance " +
                    (r.compliance_pct ? Fixed(*r.compliance_pct, 1) + " %" : std::string("-")));
  if (s.role_mismatch) lines.push_back("role check: " + *s.role_mismatch);
  c.system_out = Join(lines, "\n");
  if (s.status != ScenarioStatus::kCompleted) {
    c.kind = "error";
    c.type = ScenarioStatusName(s.status);
    c.message =
        std::string(ScenarioStatusName(s.status)) + (s.reason.empty() ? "" : ": " + s.reason);
  } else {
    const auto [worst, sentences] = ScenarioFindings(verdict, i);
    if (worst != Verdict::kPass) {
      c.kind = worst == Verdict::kFail ? "failure" : "error";
      c.type = VerdictName(worst);
      c.message = sentences.front();
      c.body = Join(sentences, "\n");
    }
  }
  return c;
}

// A category: FAIL is a failure, INCONCLUSIVE an error, NOT EVALUATED skipped; its checks and
// notes as system-out.
JUnitCase CategoryCase(const CategoryVerdict& v) {
  JUnitCase c;
  c.name = std::string(CategoryNumeral(v.category)) + " " + CategoryTitle(v.category);
  std::vector<std::string> lines;
  for (const Check& k : v.checks)
    lines.push_back(std::string(VerdictName(k.outcome)) + ": " + k.sentence);
  for (const auto& n : v.notes) lines.push_back("note: " + n);
  c.system_out = Join(lines, "\n");
  const std::string first =
      v.reasons.empty() ? std::string(VerdictName(v.verdict)) : v.reasons.front();
  switch (v.verdict) {
    case Verdict::kPass:
      break;
    case Verdict::kFail:
      c.kind = "failure";
      break;
    case Verdict::kInconclusive:
      c.kind = "error";
      break;
    case Verdict::kNotEvaluated:
      c.kind = "skipped";
      break;
  }
  if (!c.kind.empty()) {
    c.type = VerdictName(v.verdict);
    c.message = first;
    if (v.verdict != Verdict::kNotEvaluated) c.body = Join(v.reasons, "\n");
  }
  return c;
}

int CountKind(const std::vector<JUnitCase>& cs, const char* kind) {
  int n = 0;
  for (const JUnitCase& c : cs) n += c.kind == kind ? 1 : 0;
  return n;
}

// The tests / failures / errors / skipped attributes of a <testsuite> or <testsuites>.
std::string CountAttrs(const std::vector<JUnitCase>& cs) {
  return " tests=\"" + std::to_string(cs.size()) + "\" failures=\"" +
         std::to_string(CountKind(cs, "failure")) + "\" errors=\"" +
         std::to_string(CountKind(cs, "error")) + "\" skipped=\"" +
         std::to_string(CountKind(cs, "skipped")) + "\"";
}

// One <testcase> of the suite named `suite`.
void WriteTestCase(const std::string& suite, const JUnitCase& c, std::ostream& out) {
  out << "    <testcase classname=" << Attr("roadtest." + suite) << " name=" << Attr(c.name)
      << ">\n";
  if (!c.kind.empty()) {
    out << "      <" << c.kind << " message=" << Attr(c.message) << " type=" << Attr(c.type);
    if (c.body.empty()) {
      out << "/>\n";
    } else {
      out << ">" << EscapeXml(c.body) << "</" << c.kind << ">\n";
    }
  }
  if (!c.system_out.empty())
    out << "      <system-out>" << EscapeXml(c.system_out) << "</system-out>\n";
  out << "    </testcase>\n";
}

}  // namespace

void WriteJUnit(const DossierInput& in, const RunVerdict& verdict, std::ostream& out) {
  std::vector<JUnitSuite> suites(2);
  suites[0].name = "scenarios";
  suites[1].name = "categories";
  for (std::size_t i = 0; i < in.run.scenarios.size(); ++i)
    suites[0].cases.push_back(ScenarioCase(in, verdict, i));
  for (const CategoryVerdict& v : verdict.categories) suites[1].cases.push_back(CategoryCase(v));

  std::vector<JUnitCase> all;
  for (const JUnitSuite& s : suites) all.insert(all.end(), s.cases.begin(), s.cases.end());

  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites name=" << Attr("roadtest " + in.session.id) << CountAttrs(all) << ">\n";
  for (const JUnitSuite& s : suites) {
    out << "  <testsuite name=" << Attr(s.name) << CountAttrs(s.cases) << ">\n";
    for (const JUnitCase& c : s.cases) WriteTestCase(s.name, c, out);
    out << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
}

DossierFiles WriteDossierFiles(const std::string& dir, const DossierInput& in,
                               const RunVerdict& verdict) {
  namespace fs = std::filesystem;
  const fs::path base(dir);
  DossierFiles files;
  auto emit = [&](const char* name, const std::string& text, FileRef* ref) {
    const fs::path p = base / name;
    try {
      common::WriteFileAtomically(p.string(), text);
    } catch (const common::Error& e) {
      throw common::Error("dossier.541", std::string("cannot write the dossier: ") + e.what());
    }
    *ref = {p.string(), common::Sha256Hex(text)};
  };
  try {
    common::MakePrivateDirs(dir);
  } catch (const common::Error& e) {
    throw common::Error("dossier.541", std::string("cannot create the folder: ") + e.what());
  }
  std::ostringstream csv, junit;
  WriteEncountersCsv(in, verdict, csv);
  emit("encounters.csv", csv.str(), &files.csv);
  WriteJUnit(in, verdict, junit);
  emit("junit.xml", junit.str(), &files.junit);
  // dossier.json binds the two above by hash; dossier.html is its rendering,
  // made from the bytes just written, exactly as `roadtest render` makes it.
  DossierInput bound = in;
  for (const FileRef* f : {&files.csv, &files.junit})
    bound.files.push_back({fs::path(f->path).filename().string(), f->sha256});
  const std::string text =
      DossierJson(bound, verdict).dump(2, ' ', false, json::error_handler_t::replace) + "\n";
  emit("dossier.json", text, &files.json);
  emit("dossier.html", RenderHtml(json::parse(text)), &files.html);
  return files;
}

}  // namespace roadtest::reports
