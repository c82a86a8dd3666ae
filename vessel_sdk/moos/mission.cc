#include "vessel_sdk/moos/mission.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <GeographicLib/LocalCartesian.hpp>

#include "common/error.h"
#include "common/number_format.h"

namespace roadtest::vessel_sdk::moos {
namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// A line as MOOS's own reader (CMOOSFileReader::GetNextValidLine) sees it,
// trimmed: the first "..." section loses its quotes and keeps any // inside
// it; any other // starts a comment.
std::string Content(std::string line) {
  auto c = line.find("//");
  if (const auto q1 = line.find('"'); q1 != std::string::npos) {
    if (const auto q2 = line.find('"', q1 + 1); q2 != std::string::npos) {
      line.erase(q2, 1);
      line.erase(q1, 1);
      // A // that began after the opening quote: the first one past the
      // quoted text (now at q2 - 1) is the comment.
      if (c != std::string::npos && c > q1) c = line.find("//", q2 - 1);
    }
  }
  return Trim(c == std::string::npos ? line : line.substr(0, c));
}

// "Key = value" -> {lower-case key, value}; {"", ""} when the line has no '='.
std::pair<std::string, std::string> KeyValue(const std::string& content) {
  const auto eq = content.find('=');
  if (eq == std::string::npos) return {"", ""};
  return {Lower(Trim(content.substr(0, eq))), Trim(content.substr(eq + 1))};
}

[[noreturn]] void Fail(const std::string& path, std::size_t line, const std::string& what) {
  throw common::Error("moos.101", path + ":" + std::to_string(line) + ": " + what);
}

// Lines "key = value" that set a global (outside every block): the
// replacement for `key` (lower case) is written instead.
bool IsGlobal(const std::string& content, const char* key) {
  return KeyValue(content).first == key;
}

double NumberOf(const Mission& m, const std::string& key, double fallback, double min) {
  const auto it = m.bridge_config.find(key);
  if (it == m.bridge_config.end()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || !std::isfinite(v) || v < min)
    throw common::Error("moos.101", m.path + ": ProcessConfig = " + kBridgeAppName + ": " + key +
                                        " = '" + it->second +
                                        "' must be a number >= " + common::FormatNumber(min));
  return v;
}

std::string TextOf(const Mission& m, const std::string& key, const std::string& fallback) {
  const auto it = m.bridge_config.find(key);
  return it == m.bridge_config.end() ? fallback : it->second;
}

}  // namespace

Mission ParseMission(const std::string& text, const std::string& path) {
  Mission m;
  m.path = path;
  m.text = text;
  std::istringstream in(text);
  std::string raw;
  std::size_t n = 0;
  std::string block;           // the ProcessConfig being read, lower case; "" outside
  std::size_t block_line = 0;  // where it began
  bool pending_block = false;  // "ProcessConfig = X" seen, its "{" not yet
  bool antler_seen = false;
  while (std::getline(in, raw)) {
    ++n;
    const std::string line = Content(raw);
    if (line.empty()) continue;
    if (line.find("$(") != std::string::npos)
      Fail(path, n, "'" + line + "' has an nsplug macro; give the bridge the expanded file");
    if (line.rfind("#include", 0) == 0)
      Fail(path, n, "'" + line + "' is an #include; give the bridge the expanded file");
    if (line[0] == '#') continue;  // #define and the like of nsplug: not for MOOS
    if (pending_block) {
      if (line != "{") Fail(path, n, "expected '{' after ProcessConfig, found '" + line + "'");
      pending_block = false;
      continue;
    }
    const auto [key, value] = KeyValue(line);
    if (block.empty()) {
      if (key == "processconfig") {
        block = Lower(value);
        block_line = n;
        pending_block = true;
        if (block == "antler") antler_seen = true;
      } else if (key == "serverhost") {
        m.server_host = value;
      } else if (key == "serverport") {
        int port = 0;
        const auto r = std::from_chars(value.data(), value.data() + value.size(), port);
        if (r.ec != std::errc() || r.ptr != value.data() + value.size() || port < 1 || port > 65535)
          Fail(path, n, "ServerPort = '" + value + "' must be a port number 1..65535");
        m.server_port = port;
      }
      continue;
    }
    if (line == "}") {
      block.clear();
      continue;
    }
    if (block == "antler" && key == "run") {
      // Run = pHelmIvP @ NewConsole = false [~ alias]
      std::string app = Trim(value.substr(0, value.find('@')));
      if (app.empty()) Fail(path, n, "'" + line + "' names no app to run");
      if (value.find('~') != std::string::npos)
        Fail(path, n,
             "'" + line + "' runs " + app +
                 " under an alias (~), which the bridge "
                 "does not support: give each app its own ProcessConfig block");
      if (app != "MOOSDB" && app != kBridgeAppName) m.apps.push_back(app);
    } else if (block == kBridgeAppName && !key.empty()) {
      m.bridge_config[key] = value;
    }
  }
  if (pending_block || !block.empty())
    Fail(path, block_line, "ProcessConfig = " + block + " has no closing '}'");
  if (!antler_seen) Fail(path, n, "no ProcessConfig = ANTLER block: which apps make the vessel?");
  if (std::find(m.apps.begin(), m.apps.end(), "pHelmIvP") == m.apps.end())
    Fail(path, n, "the ANTLER block runs no pHelmIvP: the bridge answers with its DESIRED_*");
  return m;
}

Mission LoadMission(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw common::Error("moos.101", path + ": cannot read the mission file");
  std::ostringstream s;
  s << f.rdbuf();
  return ParseMission(s.str(), path);
}

std::string Mission::WithOverrides(const MissionOverrides& o) const {
  std::ostringstream out;
  out << "// written by " << kBridgeAppName << " from " << path << " for one scenario\n";
  out << "MOOSTimeWarp = " << common::FormatExact(o.time_warp) << "\n";
  if (o.server_port > 0) out << "ServerPort = " << o.server_port << "\n";
  if (o.origin) {
    out << "LatOrigin = " << common::FormatExact(o.origin->lat_deg) << "\n";
    out << "LongOrigin = " << common::FormatExact(o.origin->lon_deg) << "\n";
  }
  std::istringstream in(text);
  std::string raw;
  int depth = 0;
  while (std::getline(in, raw)) {
    const std::string line = Content(raw);
    if (line == "{") ++depth;
    if (line == "}") --depth;
    if (depth == 0 &&
        (IsGlobal(line, "moostimewarp") || (o.server_port > 0 && IsGlobal(line, "serverport")) ||
         (o.origin && (IsGlobal(line, "latorigin") || IsGlobal(line, "longorigin"))))) {
      out << "// " << raw << "\n";
      continue;
    }
    out << raw << "\n";
  }
  return out.str();
}

BridgeConfig ConfigOf(const Mission& m) {
  BridgeConfig c;
  c.route_var = TextOf(m, "route_var", c.route_var);
  c.contact_type = TextOf(m, "contact_type", c.contact_type);
  c.contact_length_m = NumberOf(m, "contact_length_m", c.contact_length_m, 0.0);
  c.helm_quiet_s = NumberOf(m, "helm_quiet_s", c.helm_quiet_s, 0.1);
  c.helm_quiet_min_wall_s = NumberOf(m, "helm_quiet_min_wall_s", c.helm_quiet_min_wall_s, 0.1);
  c.deploy = TextOf(m, "deploy", c.deploy);
  if (const auto it = m.bridge_config.find("skip_apps"); it != m.bridge_config.end()) {
    c.skip_apps.clear();
    std::istringstream apps(it->second);
    for (std::string app; std::getline(apps, app, ',');) {
      const auto b = app.find_first_not_of(" \t"), e = app.find_last_not_of(" \t");
      if (b != std::string::npos) c.skip_apps.push_back(app.substr(b, e - b + 1));
    }
  }
  for (const std::string& key : {std::string("route_var"), std::string("contact_type")})
    if (TextOf(m, key, "x").empty())
      throw common::Error("moos.101", m.path + ": ProcessConfig = " + kBridgeAppName + ": " + key +
                                          " must not be empty");
  return c;
}

GeoOrigin GeoOf(const GeoOrigin& origin, double x_m, double y_m) {
  const GeographicLib::LocalCartesian frame(origin.lat_deg, origin.lon_deg, 0.0);
  GeoOrigin out;
  double h = 0.0;
  frame.Reverse(x_m, y_m, 0.0, out.lat_deg, out.lon_deg, h);
  return out;
}

RiskAssessment ModeToAssessment(const std::string& contact_id, const std::string& mode) {
  RiskAssessment a{contact_id, true, AssessedRole::kNone};
  if (mode == "headon")
    a.role = AssessedRole::kHeadOn;
  else if (mode == "giveway" || mode == "overtaking")
    a.role = AssessedRole::kGiveWay;
  else if (mode == "standon" || mode == "standon_ot")
    a.role = AssessedRole::kStandOn;
  else if (mode != "cpa")
    a.risk_of_collision = false;
  return a;
}

}  // namespace roadtest::vessel_sdk::moos
