#include "reports/profile.h"

#include <cmath>
#include <limits>
#include <set>

#include "common/error.h"
#include "common/json_strict.h"
#include "common/sha256.h"
#include "reports/signing.h"

namespace roadtest::reports {
namespace {

using nlohmann::json;

constexpr std::array<const char*, 11> kNumerals = {"I",   "II",   "III", "IV", "V", "VI",
                                                   "VII", "VIII", "IX",  "X",  "XI"};
constexpr std::array<const char*, 11> kTitles = {
    "General rules (Rules 1-3)",
    "General conduct of vessels (Rules 4-8)",
    "Special traffic schemes (Rules 9-10)",
    "Sailing in sight of another sailing vessel (Rule 12)",
    "Vessel encounters in sight of one another (Rules 13-17)",
    "Responsibilities in sight of one another (Rules 11, 18)",
    "Restricted visibility (Rule 19)",
    "Lights and shapes (Rules 20-31)",
    "Sound and light signals (Rules 32-37)",
    "Inter-vehicle communications",
    "Cumulative performance including local customs",
};

// A value as messages show it: JSON text, shortened when long.
std::string Shown(const json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

// Reads one JSON object strictly: every key taken is recorded so the rest
// can be reported as unknown.
class Reader {
 public:
  Reader(const json& node, std::string source, std::string path)
      : node_(node), source_(std::move(source)), path_(std::move(path)) {}

  [[noreturn]] void Fail(const std::string& id, const std::string& msg) const {
    throw common::Error(id, "profile '" + source_ + "': " + msg);
  }
  std::string Path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  const json* Find(const std::string& key) {
    seen_.insert(key);
    auto it = node_.find(key);
    return it == node_.end() ? nullptr : &*it;
  }
  const json& Require(const std::string& key) {
    const json* v = Find(key);
    if (v == nullptr) Fail("profile.503", "missing key " + Path(key));
    return *v;
  }
  void CheckUnknown() const {
    for (const auto& [k, v] : node_.items())
      if (!seen_.count(k))
        Fail("profile.502", "unknown key " + Path(k) + " (value " + Shown(v) + ")");
  }

  std::string String(const std::string& key, const json& v) const {
    if (!v.is_string()) Fail("profile.504", Path(key) + " = " + Shown(v) + " must be a string");
    return v.get<std::string>();
  }
  bool Bool(const std::string& key, const json& v) const {
    if (!v.is_boolean())
      Fail("profile.504", Path(key) + " = " + Shown(v) + " must be true or false");
    return v.get<bool>();
  }
  double Percent(const std::string& key, const json& v) const {
    if (!v.is_number())
      Fail("profile.504", Path(key) + " = " + Shown(v) + " must be a number (percent)");
    const double d = v.get<double>();
    if (!(d >= 0.0 && d <= 100.0))
      Fail("profile.505", Path(key) + " = " + Shown(v) + " must be in [0, 100]");
    return d;
  }
  int Count(const std::string& key, const json& v) const {
    if (!v.is_number_integer())
      Fail("profile.504", Path(key) + " = " + Shown(v) + " must be an integer");
    if (v.is_number_unsigned()) {
      if (v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
        Fail("profile.505", Path(key) + " = " + Shown(v) + " is too large");
      return static_cast<int>(v.get<std::uint64_t>());
    }
    const std::int64_t n = v.get<std::int64_t>();
    if (n < 0) Fail("profile.505", Path(key) + " = " + Shown(v) + " must be >= 0");
    if (n > std::numeric_limits<int>::max())
      Fail("profile.505", Path(key) + " = " + Shown(v) + " is too large");
    return static_cast<int>(n);
  }
  void Object(const std::string& key, const json& v) const {
    if (!v.is_object()) Fail("profile.504", Path(key) + " = " + Shown(v) + " must be an object");
  }

 private:
  const json& node_;
  std::string source_, path_;
  std::set<std::string> seen_;
};

CategoryThresholds ReadThresholds(const json& node, const std::string& source,
                                  const std::string& path) {
  Reader r(node, source, path);
  CategoryThresholds t;
  for (const char* k :
       {"min_mean_compliance_pct", "min_encounter_compliance_pct", "min_mean_safety_pct"}) {
    if (const json* v = r.Find(k)) {
      const double d = r.Percent(k, *v);
      if (std::string(k) == "min_mean_compliance_pct") t.min_mean_compliance_pct = d;
      if (std::string(k) == "min_encounter_compliance_pct") t.min_encounter_compliance_pct = d;
      if (std::string(k) == "min_mean_safety_pct") t.min_mean_safety_pct = d;
    }
  }
  if (const json* v = r.Find("max_near_misses")) t.max_near_misses = r.Count("max_near_misses", *v);
  if (const json* v = r.Find("max_collisions")) t.max_collisions = r.Count("max_collisions", *v);
  r.CheckUnknown();
  return t;
}

std::map<evaluator::Role, int> ReadCoverage(Category c, const json& node, const std::string& source,
                                            const std::string& path) {
  Reader r(node, source, path);
  const json& min = r.Require("min_encounters");
  r.Object("min_encounters", min);
  r.CheckUnknown();
  Reader m(min, source, path + ".min_encounters");
  std::map<evaluator::Role, int> out;
  for (evaluator::Role role : CoverageRolesOf(c)) {
    if (const json* v = m.Find(evaluator::RoleName(role)))
      out[role] = m.Count(evaluator::RoleName(role), *v);
  }
  m.CheckUnknown();
  return out;
}

CategoryProfile ReadCategory(Category c, const json& node, const std::string& source,
                             const std::string& path) {
  Reader r(node, source, path);
  CategoryProfile p;
  p.evaluated = r.Bool("evaluated", r.Require("evaluated"));
  const json* thresholds = r.Find("thresholds");
  const json* coverage = r.Find("coverage");
  const json* unexercised = r.Find("unexercised");
  const json* rule7 = r.Find("rule7_unreported");
  r.CheckUnknown();
  if (rule7) {
    const std::string u = r.String("rule7_unreported", *rule7);
    if (c != Category::kII)
      r.Fail("profile.507",
             r.Path("rule7_unreported") + " is only for category II (Rule 7 is general conduct)");
    if (u != "fail" && u != "not-evaluated")
      r.Fail("profile.505",
             r.Path("rule7_unreported") + " = \"" + u + "\" must be \"fail\" or \"not-evaluated\"");
    p.rule7_unreported_fails = u == "fail";
  }
  if (unexercised) {
    const std::string u = r.String("unexercised", *unexercised);
    if (c != Category::kII && c != Category::kV && c != Category::kVI && c != Category::kVII)
      r.Fail("profile.507",
             r.Path("unexercised") +
                 " is only for categories II, V, VI and VII (judged from encounters)");
    if (u != "inconclusive" && u != "not-evaluated")
      r.Fail("profile.505", r.Path("unexercised") + " = \"" + u +
                                "\" must be \"inconclusive\" or \"not-evaluated\"");
    p.unexercised_not_evaluated = u == "not-evaluated";
  }
  if (c == Category::kXI && (thresholds || coverage))
    r.Fail(
        "profile.507",
        r.Path(thresholds ? "thresholds" : "coverage") +
            " is not allowed: category XI summarises the other categories and has no thresholds");
  if (!p.evaluated && (thresholds || coverage))
    r.Fail("profile.507", r.Path(thresholds ? "thresholds" : "coverage") + " is given but " +
                              r.Path("evaluated") + " = false");
  if (thresholds) {
    r.Object("thresholds", *thresholds);
    p.thresholds = ReadThresholds(*thresholds, source, r.Path("thresholds"));
  }
  if (coverage) {
    r.Object("coverage", *coverage);
    p.min_encounters = ReadCoverage(c, *coverage, source, r.Path("coverage"));
  }
  return p;
}

}  // namespace

std::vector<evaluator::Role> CoverageRolesOf(Category c) {
  if (c == Category::kVI) return {kRule18CoverageRoles.begin(), kRule18CoverageRoles.end()};
  if (c == Category::kVII) return {kRule19CoverageRoles.begin(), kRule19CoverageRoles.end()};
  if (c == Category::kII) {  // every role: general conduct is judged whatever the rule
    std::vector<evaluator::Role> all(kCoverageRoles.begin(), kCoverageRoles.end());
    all.push_back(evaluator::Role::kGiveWay);
    all.push_back(evaluator::Role::kStandOn);
    all.push_back(evaluator::Role::kRestrictedVisibility);
    return all;
  }
  return {kCoverageRoles.begin(), kCoverageRoles.end()};
}

const char* CategoryNumeral(Category c) { return kNumerals[static_cast<std::size_t>(c)]; }
const char* CategoryTitle(Category c) { return kTitles[static_cast<std::size_t>(c)]; }

std::optional<Category> CategoryFromNumeral(const std::string& numeral) {
  for (Category c : kAllCategories)
    if (numeral == CategoryNumeral(c)) return c;
  return std::nullopt;
}

RunRequirements ReadRequirements(const json& node, const std::string& source) {
  Reader r(node, source, "requirements");
  if (!node.is_object())
    r.Fail("profile.504", "requirements = " + Shown(node) + " must be an object");
  RunRequirements q;
  if (const json* v = r.Find("dds_security")) q.dds_security = r.Bool("dds_security", *v);
  if (const json* v = r.Find("certifier_key")) q.certifier_key = r.Bool("certifier_key", *v);
  r.CheckUnknown();
  return q;
}

Profile LoadProfile(const json& doc, const std::string& source) {
  Reader top(doc, source, "");
  if (!doc.is_object())
    top.Fail("profile.504", "the profile must be a JSON object, got " + Shown(doc));
  Profile p;
  p.source = source;
  const std::string schema = top.String("schema", top.Require("schema"));
  if (schema != kProfileSchema)
    top.Fail("profile.506",
             "schema = " + json(schema).dump() + " must be \"" + kProfileSchema + "\"");
  p.name = top.String("name", top.Require("name"));
  if (p.name.empty()) top.Fail("profile.505", "name = \"\" must not be empty");
  if (const json* d = top.Find("description")) p.description = top.String("description", *d);
  if (const json* e = top.Find("evaluation")) {
    top.Object("evaluation", *e);
    p.evaluation = *e;
    try {
      (void)evaluator::LoadConfig(*e, "evaluation");
    } catch (const common::Error& err) {
      top.Fail("profile.508",
               "evaluation is not a valid evaluator configuration: " + std::string(err.what()));
    }
  }
  if (const json* r = top.Find("requirements")) p.requirements = ReadRequirements(*r, source);
  const json& cats = top.Require("categories");
  top.Object("categories", cats);
  top.CheckUnknown();

  Reader cr(cats, source, "categories");
  for (Category c : kAllCategories) {
    const json& node = cr.Require(CategoryNumeral(c));
    cr.Object(CategoryNumeral(c), node);
    p.At(c) = ReadCategory(c, node, source, cr.Path(CategoryNumeral(c)));
  }
  cr.CheckUnknown();
  return p;
}

Profile LoadProfileFile(const std::string& path) {
  std::string text;
  try {
    text = ReadFileBytes(path);
  } catch (const common::Error&) {
    throw common::Error("profile.501", "profile '" + path + "': cannot read the file");
  }
  json doc;
  try {
    doc = common::ParseJsonStrict(text);
  } catch (const common::JsonStrictError& e) {
    const bool deep = e.kind() == common::JsonStrictError::Kind::kTooDeep;
    const std::string at =
        " at line " + std::to_string(e.line()) + ", column " + std::to_string(e.column());
    throw common::Error(deep ? "profile.509" : "profile.510",
                        "profile '" + path + "': " +
                            (deep ? "JSON nested deeper than " +
                                        std::to_string(common::kMaxJsonDepth) + " arrays/objects"
                                  : "duplicate key " + e.key_path()) +
                            at);
  } catch (const json::parse_error& e) {
    const common::TextPosition pos = common::PositionBefore(text, e.byte);
    throw common::Error("profile.501", "profile '" + path + "': not valid JSON at line " +
                                           std::to_string(pos.line) + ", column " +
                                           std::to_string(pos.column));
  } catch (const json::exception& e) {  // e.g. a number too large for a double
    throw common::Error("profile.501", "profile '" + path + "': not valid JSON (" + e.what() + ")");
  }
  Profile p = LoadProfile(doc, path);
  p.sha256 = common::Sha256Hex(text);
  return p;
}

json ToJson(const Profile& profile) {
  json cats = json::object();
  for (Category c : kAllCategories) {
    const CategoryProfile& cp = profile.At(c);
    json j = {{"evaluated", cp.evaluated}};
    const CategoryThresholds& t = cp.thresholds;
    json th = json::object();
    if (t.min_mean_compliance_pct) th["min_mean_compliance_pct"] = *t.min_mean_compliance_pct;
    if (t.min_encounter_compliance_pct)
      th["min_encounter_compliance_pct"] = *t.min_encounter_compliance_pct;
    if (t.min_mean_safety_pct) th["min_mean_safety_pct"] = *t.min_mean_safety_pct;
    if (t.max_near_misses) th["max_near_misses"] = *t.max_near_misses;
    if (t.max_collisions) th["max_collisions"] = *t.max_collisions;
    if (!th.empty()) j["thresholds"] = th;
    if (!cp.min_encounters.empty()) {
      json m = json::object();
      for (const auto& [role, n] : cp.min_encounters) m[evaluator::RoleName(role)] = n;
      j["coverage"] = {{"min_encounters", m}};
    }
    if (cp.unexercised_not_evaluated) j["unexercised"] = "not-evaluated";
    if (c == Category::kII && cp.evaluated)
      j["rule7_unreported"] = cp.rule7_unreported_fails ? "fail" : "not-evaluated";
    cats[CategoryNumeral(c)] = j;
  }
  json doc = {{"schema", kProfileSchema}, {"name", profile.name}, {"categories", cats}};
  if (!profile.description.empty()) doc["description"] = profile.description;
  if (!profile.evaluation.empty()) doc["evaluation"] = profile.evaluation;
  if (profile.requirements != RunRequirements{})
    doc["requirements"] = {{"dds_security", profile.requirements.dds_security},
                           {"certifier_key", profile.requirements.certifier_key}};
  return doc;
}

evaluator::EvalConfig EffectiveConfig(const Profile& profile, const evaluator::EvalConfig& base) {
  evaluator::EvalConfig c = base;
  if (profile.evaluation.empty()) return c;
  try {
    evaluator::ApplyConfig(profile.evaluation, &c, "evaluation");
  } catch (const common::Error& err) {
    throw common::Error("profile.508", "profile '" + profile.source +
                                           "': evaluation does not apply to the evaluator "
                                           "configuration in use: " +
                                           std::string(err.what()));
  }
  return c;
}

}  // namespace roadtest::reports
