#include "proctor/traffic_situation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include <GeographicLib/LocalCartesian.hpp>

#include "common/angles.h"
#include "common/error.h"
#include "common/json_schema.h"
#include "common/json_strict.h"
#include "common/number_format.h"
#include "common/sha256.h"
#include "evaluator/config.h"
#include "evaluator/geometry.h"
#include "evaluator/responsibility.h"

namespace roadtest::proctor {
namespace internal {
// proctor/data/maritime-schema/traffic_situation.json, compiled in by CMake.
extern const char kTrafficSituationSchema[];
}  // namespace internal

namespace {

using nlohmann::json;

constexpr double kMpsPerKnot = 1852.0 / 3600.0;
constexpr double kMetresPerNmi = 1852.0;
// A start position this close to the first waypoint is that waypoint.
constexpr double kSamePointM = 1.0;
// The time limit: this many times the longest sailing time of any ship's
// route, and at least kMinTimeLimitS.
constexpr double kTimeLimitFactor = 3.0;
constexpr double kMinTimeLimitS = 600.0;

const common::JsonSchema& Schema() {
  static const common::JsonSchema schema(json::parse(internal::kTrafficSituationSchema));
  return schema;
}

[[noreturn]] void Fail(const std::string& id, const std::string& source, const std::string& path,
                       const std::string& msg) {
  throw common::Error(id, source + ": " + path + " " + msg);
}

const json* Find(const json& j, const char* key) {
  if (!j.is_object()) return nullptr;
  auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

struct Ship {
  std::string path;  // "$.ownShip", "$.targetShips[1]"
  evaluator::Vec2 start_m{0.0, 0.0};
  double heading_deg = 0.0;
  double speed_mps = 0.0;
  // Waypoints after the start, with the speed on the leg to each (m/s).
  std::vector<evaluator::Vec2> route_m;
  std::vector<std::optional<double>> leg_speed_mps;
  std::string name, ship_type, nav_status;
  std::optional<std::uint32_t> mmsi;
  std::optional<double> length_m, beam_m;
  double sailing_time_s = 0.0;  // along the route at the legs' speeds
};

// The speed (kn) of a waypoint's leg: leg.data.sog.value, else leg.sog.
std::optional<double> LegSogKn(const json& wp, const std::string& path, const std::string& src) {
  const json* leg = Find(wp, "leg");
  if (!leg) return std::nullopt;
  std::optional<double> kn;
  std::string at = path + ".leg.sog";
  if (const json* data = Find(*leg, "data"))
    if (const json* sog = Find(*data, "sog"))
      if (const json* v = Find(*sog, "value")) {
        kn = v->get<double>();
        at = path + ".leg.data.sog.value";
      }
  if (!kn)
    if (const json* v = Find(*leg, "sog")) kn = v->get<double>();
  if (kn && !(*kn >= 0.0))
    Fail("scenario.623", src, at, "= " + common::FormatNumber(*kn) + " must be >= 0 (knots)");
  return kn;
}

Ship ReadShip(const json& j, const std::string& path, const std::string& src,
              const GeographicLib::LocalCartesian& frame) {
  Ship s;
  s.path = path;
  auto local = [&](const json& pos) {
    double x = 0, y = 0, z = 0;
    frame.Forward(pos.at("lat").get<double>(), pos.at("lon").get<double>(), 0.0, x, y, z);
    return evaluator::Vec2{x, y};
  };
  const json& wps = j.at("waypoints");
  const json* initial = Find(j, "initial");
  const json* init_pos = initial ? Find(*initial, "position") : nullptr;
  s.start_m = local(init_pos ? *init_pos : wps[0]["position"]);
  // The first waypoint is the start unless initial.position lies elsewhere.
  const std::size_t first = (s.start_m - local(wps[0]["position"])).norm() <= kSamePointM ? 1 : 0;
  std::optional<double> last_kn;
  for (std::size_t i = first; i < wps.size(); ++i) {
    const std::string at = path + ".waypoints[" + std::to_string(i) + "]";
    s.route_m.push_back(local(wps[i]["position"]));
    const std::optional<double> kn = LegSogKn(wps[i], at, src);
    if (kn) last_kn = kn;
    s.leg_speed_mps.push_back(kn ? std::optional<double>(*kn * kMpsPerKnot) : std::nullopt);
  }
  // Start speed: initial.sog, else the first waypoint's leg (the
  // generator's files give every waypoint one), else the first leg's.
  std::optional<double> kn;
  if (initial)
    if (const json* v = Find(*initial, "sog")) kn = v->get<double>();
  if (!kn) kn = LegSogKn(wps[0], path + ".waypoints[0]", src);
  if (!kn)
    for (const auto& sp : s.leg_speed_mps)
      if (sp) {
        kn = *sp / kMpsPerKnot;
        break;
      }
  if (!kn)
    Fail("scenario.623", src, path,
         "gives no speed: neither initial.sog nor any waypoint's leg.sog or leg.data.sog.value");
  s.speed_mps = *kn * kMpsPerKnot;
  // Start heading: initial.heading, else initial.cog, else the course to the
  // first waypoint of the route.
  std::optional<double> hdg;
  if (initial) {
    if (const json* v = Find(*initial, "heading"))
      hdg = v->get<double>();
    else if (const json* c = Find(*initial, "cog"))
      hdg = c->get<double>();
  }
  if (!hdg) {
    if (s.route_m.empty() || (s.route_m[0] - s.start_m).norm() <= kSamePointM)
      Fail("scenario.623", src, path,
           "gives no heading: neither initial.heading nor initial.cog, and no second waypoint "
           "to steer for");
    hdg = evaluator::TrueBearingDeg(s.start_m, s.route_m[0]);
  }
  s.heading_deg = common::Wrap360(*hdg);
  // Sailing time along the route (legs without a speed keep the last one).
  evaluator::Vec2 from = s.start_m;
  double speed = s.speed_mps;
  for (std::size_t i = 0; i < s.route_m.size(); ++i) {
    if (s.leg_speed_mps[i]) speed = *s.leg_speed_mps[i];
    if (speed > 0.0) s.sailing_time_s += (s.route_m[i] - from).norm() / speed;
    from = s.route_m[i];
  }
  if (initial)
    if (const json* ns = Find(*initial, "navStatus"))
      s.nav_status =
          ns->is_string() ? ns->get<std::string>() : evaluator::AisNavStatusName(ns->get<int>());
  const json& st = j.at("static");
  if (const json* v = Find(st, "name")) s.name = v->get<std::string>();
  if (const json* v = Find(st, "mmsi")) s.mmsi = static_cast<std::uint32_t>(v->get<double>());
  if (const json* v = Find(st, "shipType"))
    s.ship_type = v->is_string() ? v->get<std::string>() : std::to_string(v->get<int>());
  if (const json* d = Find(st, "dimensions")) {
    if (const json* v = Find(*d, "length")) s.length_m = v->get<double>();
    if (const json* v = Find(*d, "width")) s.beam_m = v->get<double>();
  }
  if (const json* v = Find(st, "initDelay"); v && v->get<double>() > 0.0)
    Fail("scenario.625", src, path + ".static.initDelay",
         "= " + common::FormatNumber(v->get<double>()) +
             " s: a ship that appears after the start is not supported (every ship is present "
             "from the first tick); give 0");
  return s;
}

// The role a title code gives the own ship (power-driven) toward a target
// whose navigational status is `nav_status` (a name; empty = none). The
// codes describe the geometry as between power-driven vessels; toward a
// vessel of another kind (Rule 18) every head-on or crossing code is a
// give-way duty, while overtaking stays under Rule 13.
std::string RoleForKind(const std::string& role, const std::string& nav_status) {
  const std::optional<int> status = evaluator::AisNavStatusFromName(nav_status);
  const evaluator::VesselKind kind =
      status
          ? evaluator::KindFromAisNavStatus(*status).value_or(evaluator::VesselKind::kPowerDriven)
          : evaluator::VesselKind::kPowerDriven;
  if (kind == evaluator::VesselKind::kPowerDriven || role == "overtaking" || role == "overtaken")
    return role;
  return "give-way";
}

// Title codes -> roles, one per target ship; nullopt when the title holds
// no codes at all (then nothing is checked).
std::optional<std::vector<std::string>> TitleRoles(const json& doc, std::size_t targets,
                                                   const std::string& src) {
  const json* t = Find(doc, "title");
  if (!t || !t->is_string()) return std::nullopt;
  static const std::map<std::string, std::string> codes = {{"HO", "head-on"},
                                                           {"CR-GW", "crossing-give-way"},
                                                           {"CR-SO", "crossing-stand-on"},
                                                           {"OT-GW", "overtaking"},
                                                           {"OT-SO", "overtaken"}};
  const std::string title = t->get<std::string>();
  std::vector<std::string> tokens, roles, unknown;
  std::stringstream ss(title);
  for (std::string tok; std::getline(ss, tok, ',');) {
    const auto b = tok.find_first_not_of(" \t");
    const auto e = tok.find_last_not_of(" \t");
    tokens.push_back(b == std::string::npos ? "" : tok.substr(b, e - b + 1));
  }
  for (const auto& tok : tokens) {
    auto it = codes.find(tok);
    if (it == codes.end())
      unknown.push_back(tok);
    else
      roles.push_back(it->second);
  }
  if (roles.empty()) return std::nullopt;  // a title in words
  if (!unknown.empty())
    Fail("scenario.624", src, "$.title",
         "= " + json(title).dump() + ": \"" + unknown[0] +
             "\" is not an encounter code (HO, CR-GW, CR-SO, OT-GW, OT-SO)");
  if (roles.size() != targets)
    Fail("scenario.624", src, "$.title",
         "= " + json(title).dump() + " names " + std::to_string(roles.size()) +
             " encounters but the file has " + std::to_string(targets) + " target ships");
  return roles;
}

std::string Sanitized(const std::string& s) {
  std::string out;
  for (char c : s)
    out +=
        std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ? c : '_';
  if (out.size() > 64) out.resize(64);
  return out;
}

std::string ReadVersion(const json& doc, const std::string& src) {
  const json* sv = Find(doc, "schemaVersion");
  const json* v = Find(doc, "version");
  if (!sv && !v)
    Fail("scenario.622", src, "$",
         "has neither \"schemaVersion\" (the generator's files) nor \"version\" (the schema's): "
         "which maritime-schema version is this?");
  for (const json* x : {sv, v})
    if (x && !x->is_string())
      Fail("scenario.621", src, x == sv ? "$.schemaVersion" : "$.version",
           "= " + x->dump() + " must be of type string");
  if (sv && v && *sv != *v)
    Fail("scenario.622", src, "$",
         "gives schemaVersion " + sv->dump() + " and version " + v->dump() + "; they differ");
  std::string ver = (sv ? sv : v)->get<std::string>();
  if (ver != "0.2" && ver.rfind("0.2.", 0) != 0)
    Fail("scenario.622", src, sv ? "$.schemaVersion" : "$.version",
         "= " + json(ver).dump() + " is not a supported maritime-schema version (0.2.x)");
  return ver;
}

// A target ship as a roadtest contact with id `id`, placed from the own ship.
json ContactOf(const Ship& t, const Ship& own, const std::string& id, const std::string& src) {
  const evaluator::Vec2 rel = t.start_m - own.start_m;
  if (rel.norm() <= kSamePointM)
    Fail("scenario.623", src, t.path,
         "starts " + common::FormatNumber(rel.norm()) +
             " m from the own ship: the ships must start apart");
  json c = {{"id", id},
            {"type", "power"},
            {"placement",
             {{"bearing_deg", common::Wrap180(evaluator::TrueBearingDeg(own.start_m, t.start_m) -
                                              own.heading_deg)},
              {"range_m", rel.norm()},
              {"relative_course_deg", common::Wrap180(t.heading_deg - own.heading_deg)}}},
            {"speed_mps", t.speed_mps}};
  if (t.length_m) c["length_m"] = *t.length_m;
  if (t.beam_m) c["beam_m"] = *t.beam_m;
  if (!t.name.empty()) c["name"] = t.name;
  if (t.mmsi) c["mmsi"] = *t.mmsi;
  if (!t.ship_type.empty()) c["ship_type"] = t.ship_type;
  if (!t.nav_status.empty()) c["nav_status"] = t.nav_status;
  if (t.route_m.empty()) {
    c["behavior"] = {{"kind", "constant"}};
  } else {
    json wps = json::array();
    for (std::size_t k = 0; k < t.route_m.size(); ++k) {
      const evaluator::Vec2 w = t.route_m[k] - t.start_m;  // relative to its start
      json wj = {{"x_m", w.x()}, {"y_m", w.y()}};
      if (t.leg_speed_mps[k]) wj["speed_mps"] = *t.leg_speed_mps[k];
      wps.push_back(wj);
    }
    c["behavior"] = {{"kind", "waypoints"}, {"waypoints", wps}};
  }
  return c;
}

// The scenario's description: the file's own, then where it came from.
std::string DescriptionOf(const json& doc, const std::string& src, const std::string& version,
                          const std::string& sha256, const Ship& own) {
  std::string description;
  if (const json* d = Find(doc, "description"); d && d->is_string())
    description = d->get<std::string>() + " ";
  description += "DNV traffic situation";
  if (const json* t = Find(doc, "title"); t && t->is_string())
    description += " \"" + t->get<std::string>() + "\"";
  description += " from " + std::filesystem::path(src).filename().string() + " (maritime-schema " +
                 version + (sha256.empty() ? "" : ", sha256 " + sha256) + "); own ship " +
                 (own.name.empty() ? std::string("unnamed") : own.name);
  if (own.mmsi) description += " (MMSI " + std::to_string(*own.mmsi) + ")";
  if (own.length_m) description += ", " + common::FormatNumber(*own.length_m) + " m";
  description += ".";
  return description;
}

// environment: the current, and visibility and conditions carried.
void AddEnvironment(const json& doc, const std::string& src, json* scenario) {
  json& sc = *scenario;
  if (const json* env = Find(doc, "environment")) {
    json e = json::object();
    if (const json* v = Find(*env, "visibility"))
      e["visibility_m"] = v->get<double>() * kMetresPerNmi;
    if (const json* v = Find(*env, "conditions")) e["conditions"] = v->get<std::string>();
    if (!e.empty()) sc["environment"] = e;
    const json* cs = Find(*env, "currentSpeed");
    const json* cd = Find(*env, "currentDirection");
    if (cs || cd) {
      if (!cs || !cd)
        Fail("scenario.623", src, "$.environment",
             std::string("gives ") + (cs ? "currentSpeed" : "currentDirection") + " without " +
                 (cs ? "currentDirection" : "currentSpeed") + ": a current needs both");
      sc["current"] = {{"set_deg", cd->get<double>()}, {"drift_mps", cs->get<double>()}};
    }
  }
}

}  // namespace

bool IsTrafficSituation(const json& doc) {
  return doc.is_object() &&
         (doc.contains("ownShip") || doc.contains("targetShips") || doc.contains("schemaVersion") ||
          (doc.contains("version") && !doc.contains("schema")));
}

json ImportTrafficSituation(const json& doc, const std::string& src, const std::string& scenario_id,
                            const std::string& sha256) {
  if (!doc.is_object())
    Fail("scenario.621", src, "$", "= " + doc.dump().substr(0, 80) + " must be of type object");
  const std::string version = ReadVersion(doc, src);
  {
    json checked = doc;  // the schema requires "version"; the generator writes schemaVersion
    if (!checked.contains("version")) checked["version"] = version;
    if (auto v = Schema().Validate(checked)) Fail("scenario.621", src, v->path, v->message);
  }
  const json& own_j = doc.at("ownShip");
  const json& own_start_pos = Find(own_j, "initial") && Find(own_j.at("initial"), "position")
                                  ? own_j.at("initial").at("position")
                                  : own_j.at("waypoints")[0].at("position");
  const double lat0 = own_start_pos.at("lat").get<double>();
  const double lon0 = own_start_pos.at("lon").get<double>();
  const GeographicLib::LocalCartesian frame(lat0, lon0, 0.0);
  const Ship own = ReadShip(own_j, "$.ownShip", src, frame);
  std::vector<Ship> targets;
  if (const json* ts = Find(doc, "targetShips"))
    for (std::size_t i = 0; i < ts->size(); ++i)
      targets.push_back(ReadShip((*ts)[i], "$.targetShips[" + std::to_string(i) + "]", src, frame));
  if (targets.empty())
    Fail("scenario.623", src, "$.targetShips",
         "is missing or empty: a situation needs a target ship");
  const auto roles = TitleRoles(doc, targets.size(), src);

  double longest_s = own.sailing_time_s;
  for (const Ship& t : targets) longest_s = std::max(longest_s, t.sailing_time_s);
  const double time_limit_s =
      std::max(kMinTimeLimitS, std::ceil(kTimeLimitFactor * longest_s / 60.0) * 60.0);

  json route = json::array();
  for (const auto& w : own.route_m) route.push_back({{"x_m", w.x()}, {"y_m", w.y()}});
  double cruise = own.speed_mps;
  for (const auto& sp : own.leg_speed_mps)
    if (sp) {
      cruise = *sp;
      break;
    }
  // In restricted visibility below the ship preset's R_detect a target is
  // out of sight when the risk begins: every code is a Rule 19 encounter.
  bool fog = false;
  if (const json* env = Find(doc, "environment"))
    if (const json* v = Find(*env, "visibility"))
      fog = v->get<double>() * kMetresPerNmi < evaluator::Preset("ship").ranges_m.detect;
  json contacts = json::array();
  std::set<std::string> ids;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Ship& t = targets[i];
    std::string id = Sanitized(t.name);
    if (id.empty() || id == "vut" || !ids.insert(id).second) {
      id = "target-" + std::to_string(i + 1);
      ids.insert(id);
    }
    json c = ContactOf(t, own, id, src);
    if (roles)
      c["intended_role"] =
          fog ? std::string("restricted-visibility") : RoleForKind((*roles)[i], t.nav_status);
    contacts.push_back(c);
  }

  const std::string description = DescriptionOf(doc, src, version, sha256, own);

  json sc = {{"id", scenario_id},
             {"description", description},
             {"tick_s", 1.0},
             {"time_limit_s", time_limit_s},
             {"origin", {{"lat_deg", lat0}, {"lon_deg", lon0}}},
             {"vessel",
              {{"start",
                {{"x_m", 0.0},
                 {"y_m", 0.0},
                 {"heading_deg", own.heading_deg},
                 {"speed_mps", own.speed_mps}}},
               {"route", route},
               {"cruise_speed_mps", cruise}}},
             {"contacts", contacts}};
  AddEnvironment(doc, src, &sc);
  return sc;
}

json ReadJsonFile(const std::string& path, std::string* text_out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw common::Error("scenario.600", path + ": cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text_out) *text_out = text;
  try {
    return common::ParseJsonStrict(text);
  } catch (const common::JsonStrictError& e) {
    throw common::Error(
        e.kind() == common::JsonStrictError::Kind::kTooDeep ? "scenario.611" : "scenario.612",
        path + ":" + e.what());
  } catch (const json::parse_error& e) {
    const common::TextPosition pos = common::PositionBefore(text, e.byte);
    throw common::Error("scenario.600", path + ":" + std::to_string(pos.line) + ":" +
                                            std::to_string(pos.column) + ": not valid JSON (" +
                                            e.what() + ")");
  } catch (const json::exception& e) {  // e.g. a number too large for a double
    throw common::Error("scenario.600", path + ": not valid JSON (" + e.what() + ")");
  }
}

ImportedSuite ImportTrafficSituations(const std::string& path) {
  namespace fs = std::filesystem;
  ImportedSuite out;
  out.source = path;
  std::error_code ec;
  const bool dir = fs::is_directory(path, ec);
  std::vector<std::string> files;
  if (dir) {
    for (const auto& e : fs::directory_iterator(path, ec))
      if (e.is_regular_file() && e.path().extension() == ".json")
        files.push_back(e.path().string());
    if (ec)
      throw common::Error("scenario.600",
                          path + ": cannot list the directory (" + ec.message() + ")");
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(path);
  }
  json scenarios = json::array();
  std::string listing;
  for (const std::string& f : files) {
    std::string text;
    const json doc = ReadJsonFile(f, &text);
    if (!IsTrafficSituation(doc)) {
      if (!dir)
        throw common::Error("scenario.621", f + ": $ is not a traffic situation (no ownShip)");
      out.skipped.push_back(f);
      continue;
    }
    const std::string sha = common::Sha256Hex(text);
    std::string id = Sanitized(fs::path(f).stem().string());
    if (id.empty()) id = "situation";
    scenarios.push_back(ImportTrafficSituation(doc, f, id, sha));
    out.files.push_back(f);
    listing += sha + "  " + fs::path(f).filename().string() + "\n";
    if (!dir) out.sha256 = sha;
  }
  if (scenarios.empty()) {
    std::string skipped;
    for (const auto& s : out.skipped) skipped += " " + fs::path(s).filename().string();
    throw common::Error("scenario.626", path +
                                            ": no traffic situation (a *.json with ownShip) in "
                                            "the directory" +
                                            (skipped.empty() ? "" : "; not situations:" + skipped));
  }
  if (dir) out.sha256 = common::Sha256Hex(listing);
  fs::path named = fs::path(path).lexically_normal();
  if (named.filename().empty()) named = named.parent_path();  // "dir/"
  std::string name = Sanitized(dir ? named.filename().string() : named.stem().string());
  if (name.empty() || name == "." || name == "..") name = "traffic-situations";
  out.suite = {{"schema", "roadtest.suite/1"},
               {"name", name},
               {"evaluation", {{"preset", "ship"}}},
               {"scenarios", scenarios}};
  return out;
}

}  // namespace roadtest::proctor
