#include "proctor/scenario.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "common/angles.h"
#include "common/error.h"
#include "common/number_format.h"
#include "common/sha256.h"
#include "proctor/random.h"
#include "proctor/traffic_situation.h"

namespace roadtest::proctor {
namespace {

using nlohmann::json;

constexpr double kMaxSpeedMps = 100.0;
constexpr double kMaxLengthM = 1e7;
constexpr double kMaxTimeS = 1e7;
constexpr double kMaxAngleDeg = 1e6;
// Below this relative speed (m/s) a cpa/tcpa placement has no direction.
constexpr double kNoRelativeMotionMps = 1e-9;

// Strict view of one JSON object: every key must be read, types are checked,
// errors name the scenario, the key path and the value.
class Obj {
 public:
  Obj(const json& j, std::string where, std::string path)
      : j_(j), where_(std::move(where)), path_(std::move(path)) {
    if (!j_.is_object())
      Fail("scenario.602", (path_.empty() ? std::string("the value") : path_) + " = " + j_.dump() +
                               " must be an object");
  }
  // Throws on purpose: leaving the scope of a fully read object is where an
  // unknown key is found (never while another exception unwinds).
  ~Obj() noexcept(false) {  // NOLINT(bugprone-exception-escape)
    if (std::uncaught_exceptions() || done_) return;
    Done();
  }
  // The same check, called before a function returns a value: an exception
  // from a destructor after `return v;` has built the result leaks it (found
  // by fuzz_suite; tests/proctor/scenario_test.cc pins it).
  void Done() {
    done_ = true;
    for (const auto& [k, v] : j_.items())
      if (!used_.count(k))
        Fail("scenario.601", "unknown key " + Key(k) + " (value " + v.dump() + ")");
  }
  bool Has(const std::string& k) const { return j_.contains(k); }
  const json* Raw(const std::string& k) {
    used_.insert(k);
    auto it = j_.find(k);
    return it == j_.end() ? nullptr : &*it;
  }
  // A key in SI units (`*_m` metres, `*_mps` m/s) may be written in
  // nautical units instead (`*_nm` nautical miles, `*_kn` knots), never both;
  // the value is converted (1 nmi = 1852 m, 1 kn = 1852/3600 m/s).
  std::optional<double> Num(const std::string& k) {
    const std::optional<double> si = Plain(k);
    const std::optional<std::pair<std::string, double>> alt = NauticalOf(k);
    if (!alt) return Bounded(k, si);
    const std::optional<double> n = Plain(alt->first);
    if (!n) return Bounded(k, si);
    if (si)
      Fail("scenario.614", "both " + Key(k) + " and " + Key(alt->first) + " are given; give one");
    given_[k] = {alt->first, *n};
    return Bounded(k, *n * alt->second);
  }
  double Num(const std::string& k, double def) { return Num(k).value_or(def); }
  double NumReq(const std::string& k) {
    auto v = Num(k);
    if (!v) Missing(k);
    return *v;
  }
  // scenario.605 for required key k (`what` says more of it), naming any key
  // of this object not read so far that looks like k misspelled.
  [[noreturn]] void Missing(const std::string& k, const std::string& what = "") const {
    std::string hint;
    for (const auto& item : j_.items())
      if (!used_.count(item.key()) && item.key() != k && LooksLike(item.key(), k))
        hint += (hint.empty() ? "" : ", ") + Key(item.key());
    Fail("scenario.605", "missing required key " + Key(k) + what +
                             (hint.empty() ? "" : "; is " + hint + " a misspelling of it?"));
  }
  double Min(const std::string& k, double v, double lo, bool strict) {
    if (strict ? !(v > lo) : !(v >= lo))
      Fail("scenario.604",
           As(k, v) + " must be " + (strict ? "> " : ">= ") + common::FormatNumber(lo));
    return v;
  }
  std::optional<std::string> Str(const std::string& k) {
    const json* v = Raw(k);
    if (!v) return std::nullopt;
    if (!v->is_string()) Fail("scenario.602", Key(k) + " = " + v->dump() + " must be a string");
    return v->get<std::string>();
  }
  std::string Key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  const std::string& where() const { return where_; }
  [[noreturn]] void Fail(const std::string& id, const std::string& msg) const {
    throw common::Error(id, where_ + ": " + msg);
  }

 private:
  // "key = value" as the suite wrote it (nautical units with the SI value).
  std::string As(const std::string& k, double v) const {
    auto g = given_.find(k);
    return g == given_.end()
               ? Key(k) + " = " + common::FormatNumber(v)
               : Key(g->second.first) + " = " + common::FormatNumber(g->second.second) + " (" +
                     Key(k) + " = " + common::FormatNumber(v) + ")";
  }
  // The largest magnitude of a value by its unit (docs/scenarios.md, "Units"):
  // beyond these a simulation loses its precision or overflows, and no
  // scenario needs them. A speed above 100 m/s (194 kn) is no vessel's.
  std::optional<double> Bounded(const std::string& k, std::optional<double> v) const {
    if (!v) return v;
    auto ends = [&](const char* suffix) {
      const std::size_t n = std::char_traits<char>::length(suffix);
      return k.size() > n && k.compare(k.size() - n, n, suffix) == 0;
    };
    const double max = ends("_mps")   ? kMaxSpeedMps
                       : ends("_m")   ? kMaxLengthM
                       : ends("_s")   ? kMaxTimeS
                       : ends("_deg") ? kMaxAngleDeg
                                      : std::numeric_limits<double>::infinity();
    if (std::abs(*v) > max)
      Fail("scenario.604", As(k, *v) + " must be within +-" + common::FormatNumber(max));
    return v;
  }
  // Whether `a` could be `b` misspelled: the same but for case, or, for
  // keys longer than 3 characters, one edit (a letter more, less, changed,
  // or two neighbours swapped) apart (x_m and y_m are two keys, not one).
  static bool LooksLike(const std::string& a, const std::string& b) {
    auto lower = [](std::string x) {
      for (char& c : x) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return x;
    };
    const std::string x = lower(a), y = lower(b);
    if (x == y) return true;
    if (std::min(x.size(), y.size()) <= 3) return false;
    if (x.size() == y.size()) {
      std::size_t i = 0;
      while (x[i] == y[i]) ++i;
      if (x.compare(i + 1, std::string::npos, y, i + 1) == 0) return true;  // changed
      return i + 1 < x.size() && x[i] == y[i + 1] && x[i + 1] == y[i] &&
             x.compare(i + 2, std::string::npos, y, i + 2) == 0;  // swapped
    }
    const std::string& longer = x.size() > y.size() ? x : y;
    const std::string& shorter = x.size() > y.size() ? y : x;
    if (longer.size() != shorter.size() + 1) return false;
    std::size_t i = 0;
    while (i < shorter.size() && longer[i] == shorter[i]) ++i;
    return longer.compare(i + 1, std::string::npos, shorter, i) == 0;  // one more
  }
  std::optional<double> Plain(const std::string& k) {
    const json* v = Raw(k);
    if (!v) return std::nullopt;
    if (!v->is_number()) Fail("scenario.602", Key(k) + " = " + v->dump() + " must be a number");
    const double d = v->get<double>();
    if (!std::isfinite(d))
      Fail("scenario.603", Key(k) + " = " + common::FormatNumber(d) + " must be finite");
    return d;
  }
  // The nautical spelling of an SI key and its factor to SI, if it has one.
  static std::optional<std::pair<std::string, double>> NauticalOf(const std::string& k) {
    auto ends = [&](const std::string& suffix) {
      return k.size() > suffix.size() &&
             k.compare(k.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (ends("_mps")) return std::make_pair(k.substr(0, k.size() - 4) + "_kn", 1852.0 / 3600.0);
    if (ends("_m")) return std::make_pair(k.substr(0, k.size() - 2) + "_nm", 1852.0);
    return std::nullopt;
  }

  const json& j_;
  std::string where_, path_;
  std::set<std::string> used_;
  std::map<std::string, std::pair<std::string, double>> given_;  // SI key -> (nautical key, value)
  bool done_ = false;
};

// 1-64 of [A-Za-z0-9._-], not beginning with a dot: ids name files of the
// output folder (tracks, events), which "." and ".." must not be, nor hidden.
bool ValidId(const std::string& id) {
  if (id.empty() || id.size() > 64 || id.front() == '.') return false;
  for (char c : id)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      return false;
  return true;
}

// A list of {x_m, y_m}; with `speeds`, each point may also give the speed
// on the leg to it ({x_m, y_m, speed_mps}).
std::vector<evaluator::Vec2> Points(Obj& o, const std::string& key,
                                    std::vector<std::optional<double>>* speeds = nullptr) {
  std::vector<evaluator::Vec2> pts;
  const json* v = o.Raw(key);
  if (!v) return pts;
  if (!v->is_array())
    o.Fail("scenario.602", o.Key(key) + " = " + v->dump() + " must be a list of {x_m, y_m}");
  for (std::size_t i = 0; i < v->size(); ++i) {
    Obj p((*v)[i], o.where(), o.Key(key) + "[" + std::to_string(i) + "]");
    const double x = p.NumReq("x_m");  // x first: a missing key is named in order
    pts.emplace_back(x, p.NumReq("y_m"));
    if (speeds) {
      std::optional<double> sp = p.Num("speed_mps");
      if (sp) p.Min("speed_mps", *sp, 0.0, false);
      speeds->push_back(sp);
    }
    p.Done();
  }
  return pts;
}

std::optional<std::uint32_t> Mmsi(Obj& o) {
  const json* v = o.Raw("mmsi");
  if (!v) return std::nullopt;
  if (!v->is_number_integer() || v->get<double>() < 0 || v->get<double>() > 999999999)
    o.Fail("scenario.602", o.Key("mmsi") + " = " + v->dump() + " must be an integer 0-999999999");
  return static_cast<std::uint32_t>(v->get<std::int64_t>());
}

evaluator::Role RoleOf(Obj& o, const std::string& key, const std::string& name) {
  auto r = evaluator::RoleFromName(name);
  if (!r)
    o.Fail("scenario.606", o.Key(key) + " = \"" + name +
                               "\" must be one of head-on, overtaking, overtaken, "
                               "crossing-give-way, crossing-stand-on, give-way, stand-on, "
                               "restricted-visibility, none");
  return *r;
}

// A contact's `kind` and `nav_status` (Rule 18): the status as a name or
// 0-15; the kind by name, else the one the status declares. A status that
// declares another kind than the one given contradicts it, unless it is 15
// (undefined: an AIS set that was never configured).
void ParseKind(Obj& o, ContactSpec* c) {
  if (const json* v = o.Raw("nav_status")) {
    if (v->is_string()) {
      c->nav_status = evaluator::AisNavStatusFromName(v->get<std::string>());
    } else if (v->is_number_integer() && v->get<std::int64_t>() >= 0 &&
               v->get<std::int64_t>() <= 15) {
      c->nav_status = static_cast<int>(v->get<std::int64_t>());
    }
    if (!c->nav_status)
      o.Fail("scenario.606",
             o.Key("nav_status") + " = " + v->dump() +
                 " must be an AIS navigational status, an integer 0-15, or its name "
                 "(\"Under way using engine\", \"Engaged in fishing\", ...)");
  }
  // The kind the status declares (power-driven for none).
  const evaluator::VesselKind declared =
      c->nav_status ? evaluator::KindFromAisNavStatus(*c->nav_status).value_or(c->kind) : c->kind;
  c->kind = declared;
  if (auto k = o.Str("kind")) {
    auto kind = evaluator::VesselKindFromName(*k);
    if (!kind)
      o.Fail("scenario.606", o.Key("kind") + " = \"" + *k +
                                 "\" must be one of power-driven, sailing, fishing, "
                                 "restricted-maneuverability, not-under-command, "
                                 "constrained-by-draught");
    if (c->nav_status && *c->nav_status != 15 && declared != *kind)
      o.Fail("scenario.607", o.Key("kind") + " = \"" + *k + "\" contradicts " +
                                 o.Key("nav_status") + " = \"" +
                                 evaluator::AisNavStatusName(*c->nav_status) +
                                 "\", which declares " + evaluator::VesselKindName(declared));
    c->kind = *kind;
  }
}

Behavior ParseBehavior(const json& j, const std::string& where, const std::string& path) {
  Obj o(j, where, path);
  Behavior b;
  const std::string kind = o.Str("kind").value_or("constant");
  static const std::map<std::string, Behavior::Kind> kinds = {
      {"constant", Behavior::Kind::kConstant},
      {"waypoints", Behavior::Kind::kWaypoints},
      {"maneuver", Behavior::Kind::kManeuver},
      {"colregs", Behavior::Kind::kColregs},
      {"non-compliant", Behavior::Kind::kNonCompliant}};
  auto it = kinds.find(kind);
  if (it == kinds.end())
    o.Fail("scenario.606",
           o.Key("kind") + " = \"" + kind +
               "\" must be one of constant, waypoints, maneuver, colregs, non-compliant");
  b.kind = it->second;
  if (b.kind == Behavior::Kind::kWaypoints) {
    b.waypoints_m = Points(o, "waypoints", &b.waypoint_speeds_mps);
    if (b.waypoints_m.empty()) o.Missing("waypoints");
  }
  if (b.kind == Behavior::Kind::kManeuver) {
    b.at_s = o.Num("at_s");
    b.at_range_m = o.Num("at_range_m");
    if (!b.at_s == !b.at_range_m)
      o.Fail("scenario.607",
             o.Key("kind") + " = \"maneuver\" needs exactly one of at_s, at_range_m");
    if (b.at_s) o.Min("at_s", *b.at_s, 0.0, false);
    if (b.at_range_m) o.Min("at_range_m", *b.at_range_m, 0.0, true);
    b.turn_deg = o.Num("turn_deg", 0.0);
    b.new_speed_mps = o.Num("speed_mps");
    if (b.new_speed_mps) o.Min("speed_mps", *b.new_speed_mps, 0.0, false);
  }
  o.Done();
  return b;
}

Placement ParsePlacement(const json& j, const std::string& where, const std::string& path) {
  Obj o(j, where, path);
  Placement p;
  const bool cpa = o.Has("cpa_m") || o.Has("cpa_nm") || o.Has("tcpa_s");
  const bool br = o.Has("bearing_deg") || o.Has("range_m") || o.Has("range_nm");
  if (cpa == br)
    o.Fail("scenario.607", path + " needs either {cpa_m, tcpa_s} or {bearing_deg, range_m}");
  p.relative_course_deg = o.Num("relative_course_deg");
  p.contact_angle_deg = o.Num("contact_angle_deg");
  if (cpa) {
    p.mode = Placement::Mode::kCpa;
    p.cpa_m = o.NumReq("cpa_m");
    p.tcpa_s = o.Min("tcpa_s", o.NumReq("tcpa_s"), 0.0, true);
    if (!p.relative_course_deg) o.Missing("relative_course_deg");
    if (p.contact_angle_deg)
      o.Fail("scenario.607",
             o.Key("contact_angle_deg") + " cannot be used with cpa_m (give relative_course_deg)");
  } else {
    p.mode = Placement::Mode::kBearingRange;
    p.bearing_deg = o.NumReq("bearing_deg");
    p.range_m = o.Min("range_m", o.NumReq("range_m"), 0.0, true);
    if (const json* cc = o.Raw("collision_course")) {
      if (!cc->is_boolean())
        o.Fail("scenario.602",
               o.Key("collision_course") + " = " + cc->dump() + " must be true or false");
      p.collision_course = cc->get<bool>();
    }
    const int courses = (p.relative_course_deg ? 1 : 0) + (p.contact_angle_deg ? 1 : 0) +
                        (p.collision_course ? 1 : 0);
    if (courses != 1)
      o.Fail("scenario.607", path +
                                 " needs exactly one of relative_course_deg, contact_angle_deg, "
                                 "collision_course: true");
  }
  o.Done();
  return p;
}

// contacts[i] of scenario `s` (its start already parsed); `ids` the ids so far.
ContactSpec ParseContact(const json& j, const std::string& where, const std::string& path,
                         const Scenario& s, std::set<std::string>* ids_so_far) {
  std::set<std::string>& ids = *ids_so_far;
  Obj co(j, where, path);
  ContactSpec c;
  c.id = co.Str("id").value_or("");
  if (!ValidId(c.id))
    co.Fail("scenario.608",
            co.Key("id") + " = \"" + c.id +
                "\" must be 1-64 characters of [A-Za-z0-9._-], not beginning with '.'");
  if (!ids.insert(c.id).second || c.id == "vut")
    co.Fail("scenario.608", co.Key("id") + " = \"" + c.id +
                                "\" is not unique in the scenario (\"vut\" is reserved)");
  c.type = co.Str("type").value_or("power");
  c.length_m = co.Min("length_m", co.Num("length_m", 10.0), 0.0, true);
  c.beam_m = co.Num("beam_m");
  if (c.beam_m) co.Min("beam_m", *c.beam_m, 0.0, true);
  c.name = co.Str("name").value_or("");
  c.mmsi = Mmsi(co);
  c.ship_type = co.Str("ship_type").value_or("");
  ParseKind(co, &c);
  const json* pl = co.Raw("placement");
  if (!pl) co.Missing("placement");
  c.placement = ParsePlacement(*pl, where, path + ".placement");
  c.speed_mps = co.Num("speed_mps");
  if (c.speed_mps) co.Min("speed_mps", *c.speed_mps, 0.0, false);
  c.speed_ratio = co.Min("speed_ratio", co.Num("speed_ratio", 1.0), 0.0, false);
  const double speed = c.speed_mps.value_or(c.speed_ratio * s.start.speed_mps);
  if (!c.speed_mps && speed > kMaxSpeedMps)
    co.Fail("scenario.604", co.Key("speed_ratio") + " = " + common::FormatNumber(c.speed_ratio) +
                                " gives the contact " + common::FormatNumber(speed) +
                                " m/s, beyond " + common::FormatNumber(kMaxSpeedMps));
  if (c.placement.mode == Placement::Mode::kCpa) {
    // The same velocities as PlaceContact: with none relative to the vessel
    // the range never changes, and no start meets the vessel at tcpa_s.
    const evaluator::Vec2 w =
        evaluator::VelocityOf(s.start.heading_deg + *c.placement.relative_course_deg, speed) -
        evaluator::VelocityOf(s.start.heading_deg, s.start.speed_mps);
    if (w.norm() <= kNoRelativeMotionMps)
      co.Fail("scenario.607",
              co.Key("placement") + ": cpa_m/tcpa_s needs motion relative to the vessel, and " +
                  co.Key("placement.relative_course_deg") + " = " +
                  common::FormatNumber(*c.placement.relative_course_deg) + " at " +
                  common::FormatNumber(speed) + " m/s matches the vessel's " +
                  common::FormatNumber(s.start.speed_mps) +
                  " m/s: the range would never change; place it by bearing_deg and range_m");
  }
  if (c.placement.collision_course) {
    const evaluator::Vec2 at =
        s.start.pos_m +
        c.placement.range_m *
            evaluator::VelocityOf(s.start.heading_deg + c.placement.bearing_deg, 1.0);
    if (!CollisionCourseDeg(s.start, at, speed))
      co.Fail("scenario.607", co.Key("placement.collision_course") + ": no course at " +
                                  common::FormatNumber(speed) + " m/s meets the vessel (" +
                                  common::FormatNumber(s.start.speed_mps) + " m/s, heading " +
                                  common::FormatNumber(s.start.heading_deg) + ") from bearing " +
                                  common::FormatNumber(c.placement.bearing_deg) + " deg, range " +
                                  common::FormatNumber(c.placement.range_m) +
                                  " m: too slow to keep the bearing; give a higher speed");
  }
  if (const json* b = co.Raw("behavior")) c.behavior = ParseBehavior(*b, where, path + ".behavior");
  if (auto r = co.Str("intended_role")) c.intended_role = RoleOf(co, "intended_role", *r);
  co.Done();
  return c;
}

// The scenario's noise, current, environment and origin.
void ParseConditions(Obj& o, const std::string& where, Scenario* sc) {
  Scenario& s = *sc;
  if (const json* n = o.Raw("noise")) {
    Obj no(*n, where, "noise");
    s.noise_position_m = no.Min("position_m", no.Num("position_m", 0.0), 0.0, false);
    s.noise_heading_deg = no.Min("heading_deg", no.Num("heading_deg", 0.0), 0.0, false);
    const double seed = no.Min("seed", no.Num("seed", 1.0), 0.0, false);
    s.noise_seed = static_cast<std::uint64_t>(seed);
  }
  if (const json* c = o.Raw("current")) {
    Obj co(*c, where, "current");
    s.current_set_deg = common::Wrap360(co.Num("set_deg", 0.0));
    s.current_drift_mps = co.Min("drift_mps", co.Num("drift_mps", 0.0), 0.0, false);
  }
  if (const json* e = o.Raw("environment")) {
    Obj eo(*e, where, "environment");
    s.visibility_m = eo.Num("visibility_m");
    if (s.visibility_m) eo.Min("visibility_m", *s.visibility_m, 0.0, false);
    s.conditions = eo.Str("conditions").value_or("");
  }
  if (const json* g = o.Raw("origin")) {
    Obj go(*g, where, "origin");
    GeoOrigin origin{go.NumReq("lat_deg"), go.NumReq("lon_deg")};
    if (std::abs(origin.lat_deg) > 90.0 || std::abs(origin.lon_deg) > 180.0)
      go.Fail("scenario.604", "origin = (" + common::FormatNumber(origin.lat_deg) + ", " +
                                  common::FormatNumber(origin.lon_deg) +
                                  ") must have |lat_deg| <= 90 and |lon_deg| <= 180");
    s.origin = origin;
  }
}

Scenario ParseScenario(const json& j, const std::string& source) {
  std::string id =
      j.is_object() && j.contains("id") && j["id"].is_string() ? j["id"].get<std::string>() : "";
  const std::string where = source + ": scenario '" + id + "'";
  Obj o(j, where, "");
  Scenario s;
  s.id = o.Str("id").value_or("");
  if (!ValidId(s.id))
    o.Fail(
        "scenario.608",
        "id = \"" + s.id + "\" must be 1-64 characters of [A-Za-z0-9._-], not beginning with '.'");
  s.description = o.Str("description").value_or("");
  s.tick_s = o.Min("tick_s", o.Num("tick_s", 1.0), 0.0, true);
  if (s.tick_s > 10.0)
    o.Fail("scenario.604", "tick_s = " + common::FormatNumber(s.tick_s) + " must be <= 10");
  s.time_limit_s = o.Min("time_limit_s", o.Num("time_limit_s", 600.0), 0.0, true);
  if (s.time_limit_s / s.tick_s > 1e6)
    o.Fail("scenario.604", "time_limit_s / tick_s must be <= 1e6 ticks");
  if (s.time_limit_s < s.tick_s)
    o.Fail("scenario.604",
           "time_limit_s = " + common::FormatNumber(s.time_limit_s) +
               " must be at least one tick (tick_s = " + common::FormatNumber(s.tick_s) + ")");
  // Not given: 0 here, the suite's default below (ParseSuite).
  if (const auto d = o.Num("detection_range_m"))
    s.detection_range_m = o.Min("detection_range_m", *d, 0.0, true);
  ParseConditions(o, where, &s);
  {
    const json* v = o.Raw("vessel");
    if (!v) o.Missing("vessel");
    Obj vo(*v, where, "vessel");
    const json* st = vo.Raw("start");
    if (!st) vo.Missing("start");
    Obj so(*st, where, "vessel.start");
    s.start.pos_m = {so.Num("x_m", 0.0), so.Num("y_m", 0.0)};
    s.start.heading_deg = common::Wrap360(so.Num("heading_deg", 0.0));
    s.start.speed_mps = so.Min("speed_mps", so.NumReq("speed_mps"), 0.0, false);
    s.route_m = Points(vo, "route");
    s.cruise_speed_mps = vo.Min("cruise_speed_mps", vo.Num("cruise_speed_mps", 0.0), 0.0, false);
  }
  std::optional<evaluator::Role> scenario_role;
  if (auto r = o.Str("intended_role")) scenario_role = RoleOf(o, "intended_role", *r);
  const json* cs = o.Raw("contacts");
  if (!cs) o.Missing("contacts", " (a non-empty list)");
  if (!cs->is_array() || cs->empty())
    o.Fail("scenario.605", "contacts must be a non-empty list (got " + cs->dump() + ")");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < cs->size(); ++i) {
    const std::string path = "contacts[" + std::to_string(i) + "]";
    ContactSpec c = ParseContact((*cs)[i], where, path, s, &ids);
    if (i == 0 && !c.intended_role) c.intended_role = scenario_role;
    s.contacts.push_back(std::move(c));
  }
  o.Done();
  return s;
}

// How many scenarios a family expands to (grid sizes times random.count),
// counted before anything is expanded: a grid of 400 x 400 values must fail
// at once, not after building 160,000 documents. Malformed parts count as 1
// (ExpandFamily reports them).
void CheckFamilySize(const json& fam, const Obj& o) {
  double n = 1.0;
  if (auto g = fam.find("grid"); g != fam.end() && g->is_object())
    for (const auto& [ptr, values] : g->items())
      if (values.is_array() && !values.empty()) n *= static_cast<double>(values.size());
  if (auto r = fam.find("random"); r != fam.end() && r->is_object())
    if (auto c = r->find("count"); c != r->end() && c->is_number() && c->get<double>() > 1.0)
      n *= std::floor(c->get<double>());
  if (n > static_cast<double>(kMaxSuiteScenarios))
    o.Fail("scenario.613", "expands to " + common::FormatNumber(n) +
                               " scenarios (grid x random.count); a suite may expand to at most " +
                               std::to_string(kMaxSuiteScenarios));
}

// Expands one family into concrete scenario documents.
std::vector<json> ExpandFamily(const json& fam, const std::string& source) {
  const std::string fid = fam.is_object() && fam.contains("id") && fam["id"].is_string()
                              ? fam["id"].get<std::string>()
                              : "";
  const std::string where = source + ": family '" + fid + "'";
  Obj o(fam, where, "family");
  o.Str("id");
  if (!ValidId(fid))
    o.Fail("scenario.608",
           "family.id = \"" + fid +
               "\" must be 1-64 characters of [A-Za-z0-9._-], not beginning with '.'");
  const json* tmpl = o.Raw("template");
  if (!tmpl || !tmpl->is_object())
    o.Fail("scenario.605", "missing required key family.template (an object)");
  CheckFamilySize(fam, o);
  std::vector<json> combos{*tmpl};
  if (const json* grid = o.Raw("grid")) {
    if (!grid->is_object())
      o.Fail("scenario.602",
             "family.grid = " + grid->dump() + " must be an object of JSON pointers to lists");
    for (const auto& [ptr, values] : grid->items()) {
      if (!values.is_array() || values.empty())
        o.Fail("scenario.602",
               "family.grid[\"" + ptr + "\"] = " + values.dump() + " must be a non-empty list");
      std::vector<json> next;
      for (const json& base : combos)
        for (const json& v : values) {
          json c = base;
          try {
            c[json::json_pointer(ptr)] = v;
          } catch (const json::exception& e) {
            o.Fail("scenario.609", "family.grid key \"" + ptr +
                                       "\" is not a usable JSON pointer (" + e.what() + ")");
          }
          next.push_back(std::move(c));
        }
      combos = std::move(next);
    }
  }
  if (const json* rnd = o.Raw("random")) {
    Obj ro(*rnd, where, "family.random");
    const double count = ro.Min("count", ro.NumReq("count"), 1.0, false);
    if (count > 10000)
      ro.Fail("scenario.604",
              "family.random.count = " + common::FormatNumber(count) + " must be <= 10000");
    SplitMix64 rng(static_cast<std::uint64_t>(ro.Min("seed", ro.NumReq("seed"), 0.0, false)));
    const json* ranges = ro.Raw("ranges");
    if (!ranges || !ranges->is_object())
      ro.Fail("scenario.605", "missing required key family.random.ranges (pointer -> [lo, hi])");
    std::vector<json> next;
    for (const json& base : combos)
      for (int k = 0; k < static_cast<int>(count); ++k) {
        json c = base;
        for (const auto& [ptr, lohi] : ranges->items()) {
          if (!lohi.is_array() || lohi.size() != 2 || !lohi[0].is_number() || !lohi[1].is_number())
            ro.Fail("scenario.602",
                    "family.random.ranges[\"" + ptr + "\"] = " + lohi.dump() + " must be [lo, hi]");
          const double v = rng.Uniform(lohi[0].get<double>(), lohi[1].get<double>());
          try {
            c[json::json_pointer(ptr)] =
                std::round(v * 1e6) / 1e6;  // printable, still deterministic
          } catch (const json::exception& e) {
            ro.Fail("scenario.609", "family.random key \"" + ptr +
                                        "\" is not a usable JSON pointer (" + e.what() + ")");
          }
        }
        next.push_back(std::move(c));
      }
    combos = std::move(next);
  }
  for (std::size_t i = 0; i < combos.size(); ++i) combos[i]["id"] = fid + "-" + std::to_string(i);
  o.Done();
  return combos;
}

}  // namespace

Suite ParseSuite(const json& doc, const std::string& source) {
  Obj o(doc, source, "");
  Suite suite;
  suite.source = source;
  const std::optional<std::string> given = o.Str("schema");
  if (!given) o.Missing("schema", " (\"roadtest.suite/1\")");
  const std::string& schema = *given;
  if (schema != "roadtest.suite/1")
    o.Fail("scenario.610", "schema = \"" + schema + "\" must be \"roadtest.suite/1\"");
  suite.name = o.Str("name").value_or("");
  if (!ValidId(suite.name))
    o.Fail("scenario.608",
           "name = \"" + suite.name +
               "\" must be 1-64 characters of [A-Za-z0-9._-], not beginning with '.'");
  suite.evaluation = json::object();
  if (const json* ev = o.Raw("evaluation")) suite.evaluation = *ev;
  suite.config = evaluator::LoadConfig(suite.evaluation, source + ": evaluation");
  json defaults = json::object();
  if (const json* d = o.Raw("defaults")) {
    if (!d->is_object()) o.Fail("scenario.602", "defaults = " + d->dump() + " must be an object");
    defaults = *d;
  }
  const json* list = o.Raw("scenarios");
  if (!list) o.Missing("scenarios", " (a non-empty list)");
  if (!list->is_array() || list->empty())
    o.Fail("scenario.605", "scenarios must be a non-empty list");
  std::set<std::string> ids;
  for (const json& entry : *list) {
    std::vector<json> docs;
    if (entry.is_object() && entry.contains("family")) {
      if (entry.size() != 1)
        o.Fail("scenario.601",
               "a family entry holds only the key \"family\", got " + entry.dump().substr(0, 120));
      docs = ExpandFamily(entry["family"], source);
    } else {
      docs.push_back(entry);
    }
    if (suite.scenarios.size() + docs.size() > kMaxSuiteScenarios)
      throw common::Error("scenario.613", source + ": the suite expands to " +
                                              std::to_string(suite.scenarios.size() + docs.size()) +
                                              " scenarios or more; a suite may expand to at most " +
                                              std::to_string(kMaxSuiteScenarios));
    for (const json& d : docs) {
      json merged = defaults;
      merged.merge_patch(d);
      Scenario s = ParseScenario(merged, source);
      if (!ids.insert(s.id).second)
        throw common::Error("scenario.608", source + ": scenario id '" + s.id + "' appears twice");
      // Default: as far as the certifier's meetings last (R_detect +
      // hysteresis), so a vessel can see a contact until its meeting ends
      // and tell a return from a new meeting (docs/scenarios.md).
      if (s.detection_range_m == 0.0)
        s.detection_range_m = suite.config.ranges_m.detect + suite.config.encounter.hysteresis_m;
      suite.scenarios.push_back(std::move(s));
    }
  }
  o.Done();
  return suite;
}

Suite LoadSuiteFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec)) {
    std::string text;
    const json doc = ReadJsonFile(path, &text);
    if (!IsTrafficSituation(doc)) {
      Suite s = ParseSuite(doc, path);
      s.sha256 = common::Sha256Hex(text);
      return s;
    }
  }
  const ImportedSuite imported = ImportTrafficSituations(path);
  Suite s = ParseSuite(imported.suite, path);
  s.sha256 = imported.sha256;
  return s;
}

json ScenarioToJson(const Scenario& s) {
  json contacts = json::array();
  for (const auto& c : s.contacts) {
    json pl;
    if (c.placement.mode == Placement::Mode::kCpa) {
      pl = {{"cpa_m", c.placement.cpa_m}, {"tcpa_s", c.placement.tcpa_s}};
    } else {
      pl = {{"bearing_deg", c.placement.bearing_deg}, {"range_m", c.placement.range_m}};
    }
    if (c.placement.relative_course_deg)
      pl["relative_course_deg"] = *c.placement.relative_course_deg;
    if (c.placement.collision_course) pl["collision_course"] = true;
    if (c.placement.contact_angle_deg) pl["contact_angle_deg"] = *c.placement.contact_angle_deg;
    static const char* kinds[] = {"constant", "waypoints", "maneuver", "colregs", "non-compliant"};
    json b = {{"kind", kinds[static_cast<int>(c.behavior.kind)]}};
    if (!c.behavior.waypoints_m.empty()) {
      b["waypoints"] = json::array();
      for (std::size_t i = 0; i < c.behavior.waypoints_m.size(); ++i) {
        const auto& w = c.behavior.waypoints_m[i];
        json wj = {{"x_m", w.x()}, {"y_m", w.y()}};
        if (i < c.behavior.waypoint_speeds_mps.size() && c.behavior.waypoint_speeds_mps[i])
          wj["speed_mps"] = *c.behavior.waypoint_speeds_mps[i];
        b["waypoints"].push_back(wj);
      }
    }
    if (c.behavior.at_s) b["at_s"] = *c.behavior.at_s;
    if (c.behavior.at_range_m) b["at_range_m"] = *c.behavior.at_range_m;
    if (c.behavior.kind == Behavior::Kind::kManeuver) b["turn_deg"] = c.behavior.turn_deg;
    if (c.behavior.new_speed_mps) b["speed_mps"] = *c.behavior.new_speed_mps;
    json cj = {{"id", c.id},
               {"type", c.type},
               {"length_m", c.length_m},
               {"placement", pl},
               {"behavior", b}};
    if (c.speed_mps)
      cj["speed_mps"] = *c.speed_mps;
    else
      cj["speed_ratio"] = c.speed_ratio;
    if (c.intended_role) cj["intended_role"] = evaluator::RoleName(*c.intended_role);
    if (!c.name.empty()) cj["name"] = c.name;
    if (c.mmsi) cj["mmsi"] = *c.mmsi;
    if (c.beam_m) cj["beam_m"] = *c.beam_m;
    if (!c.ship_type.empty()) cj["ship_type"] = c.ship_type;
    if (c.nav_status) cj["nav_status"] = evaluator::AisNavStatusName(*c.nav_status);
    cj["kind"] = evaluator::VesselKindName(c.kind);
    contacts.push_back(cj);
  }
  json route = json::array();
  for (const auto& w : s.route_m) route.push_back({{"x_m", w.x()}, {"y_m", w.y()}});
  json out = {{"id", s.id},
              {"description", s.description},
              {"tick_s", s.tick_s},
              {"time_limit_s", s.time_limit_s},
              {"detection_range_m", s.detection_range_m},
              {"noise",
               {{"position_m", s.noise_position_m},
                {"heading_deg", s.noise_heading_deg},
                {"seed", s.noise_seed}}},
              {"current", {{"set_deg", s.current_set_deg}, {"drift_mps", s.current_drift_mps}}},
              {"vessel",
               {{"start",
                 {{"x_m", s.start.pos_m.x()},
                  {"y_m", s.start.pos_m.y()},
                  {"heading_deg", s.start.heading_deg},
                  {"speed_mps", s.start.speed_mps}}},
                {"route", route},
                {"cruise_speed_mps", s.cruise_speed_mps}}},
              {"contacts", contacts}};
  if (s.visibility_m || !s.conditions.empty()) {
    json env = json::object();
    if (s.visibility_m) env["visibility_m"] = *s.visibility_m;
    if (!s.conditions.empty()) env["conditions"] = s.conditions;
    out["environment"] = env;
  }
  if (s.origin) out["origin"] = {{"lat_deg", s.origin->lat_deg}, {"lon_deg", s.origin->lon_deg}};
  return out;
}

json ContactStaticJson(const ContactSpec& c) {
  json j = {{"id", c.id},
            {"type", c.type},
            {"kind", evaluator::VesselKindName(c.kind)},
            {"length_m", c.length_m}};
  if (!c.name.empty()) j["name"] = c.name;
  if (c.mmsi) j["mmsi"] = *c.mmsi;
  if (c.beam_m) j["beam_m"] = *c.beam_m;
  if (!c.ship_type.empty()) j["ship_type"] = c.ship_type;
  if (c.nav_status) j["nav_status"] = evaluator::AisNavStatusName(*c.nav_status);
  if (c.intended_role) j["intended_role"] = evaluator::RoleName(*c.intended_role);
  return j;
}

std::optional<double> CollisionCourseDeg(const evaluator::State& vut,
                                         const evaluator::Vec2& contact_pos_m, double speed_mps) {
  const evaluator::Vec2 los = contact_pos_m - vut.pos_m;  // VUT -> contact
  if (los.norm() <= 0.0) return std::nullopt;
  const evaluator::Vec2 d = los / los.norm();
  const evaluator::Vec2 v_own = evaluator::VelocityOf(vut.heading_deg, vut.speed_mps);
  // Relative velocity along -d only: the contact's velocity is the VUT's
  // across the line of sight plus `a` along it, |v| = speed.
  const double along_own = v_own.dot(d);
  const evaluator::Vec2 across = v_own - along_own * d;
  const double a2 = speed_mps * speed_mps - across.squaredNorm();
  if (a2 < 0.0) return std::nullopt;
  const double a = -std::sqrt(a2);  // toward the VUT
  // Closing along -d, by at least 1 mm/s (below that, rounding only).
  if (!(a - along_own < -1e-3)) return std::nullopt;
  const evaluator::Vec2 v = across + a * d;
  if (v.norm() <= 1e-12) return std::nullopt;
  return evaluator::TrueBearingDeg({0.0, 0.0}, v);
}

evaluator::EvalConfig ScenarioConfig(const evaluator::EvalConfig& suite_config, const Scenario& s) {
  return evaluator::WithVisibility(suite_config, s.visibility_m);
}

evaluator::State PlaceContact(const ContactSpec& c, const evaluator::State& vut) {
  const double speed = c.speed_mps.value_or(c.speed_ratio * vut.speed_mps);
  evaluator::State s;
  s.t_s = vut.t_s;
  s.speed_mps = speed;
  const Placement& p = c.placement;
  if (p.mode == Placement::Mode::kBearingRange) {
    s.pos_m = vut.pos_m + p.range_m * evaluator::VelocityOf(vut.heading_deg + p.bearing_deg, 1.0);
    if (p.collision_course) {
      // Checked when the suite was parsed; the VUT's own start holds it.
      s.heading_deg = CollisionCourseDeg(vut, s.pos_m, speed).value_or(0.0);
    } else if (p.relative_course_deg) {
      s.heading_deg = common::Wrap360(vut.heading_deg + *p.relative_course_deg);
    } else {
      // alpha = bearing(contact -> vut) - contact heading.
      const double back = evaluator::TrueBearingDeg(s.pos_m, vut.pos_m);
      s.heading_deg = common::Wrap360(back - *p.contact_angle_deg);
    }
    return s;
  }
  // kCpa: both hold course and speed; at tcpa the relative position is
  // cpa_m * n with n perpendicular to the relative velocity w.
  s.heading_deg = common::Wrap360(vut.heading_deg + *p.relative_course_deg);
  const evaluator::Vec2 v_own = evaluator::VelocityOf(vut.heading_deg, vut.speed_mps);
  const evaluator::Vec2 v_c = evaluator::VelocityOf(s.heading_deg, speed);
  const evaluator::Vec2 w = v_c - v_own;
  evaluator::Vec2 n{0.0, 0.0};
  if (w.norm() > kNoRelativeMotionMps) {
    n = evaluator::Vec2{w.y(), -w.x()} / w.norm();  // perpendicular to w
    // Sign: + puts the contact on the VUT's starboard side at CPA (ahead when
    // the relative track runs along the VUT's beam).
    const evaluator::Vec2 stbd = evaluator::VelocityOf(vut.heading_deg + 90.0, 1.0);
    const evaluator::Vec2 ahead = evaluator::VelocityOf(vut.heading_deg, 1.0);
    const double side = n.dot(stbd);
    if (side < -1e-9 || (std::abs(side) <= 1e-9 && n.dot(ahead) < 0.0)) n = -n;
  }
  const evaluator::Vec2 own_at_cpa = vut.pos_m + p.tcpa_s * v_own;
  s.pos_m = own_at_cpa + p.cpa_m * n - p.tcpa_s * v_c;
  return s;
}

}  // namespace roadtest::proctor
