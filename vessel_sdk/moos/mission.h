// A MOOS mission file (.moos) as the MOOS-IvP bridge uses it: which apps its
// ANTLER block launches, the settings of one ProcessConfig block, and a copy
// with the time warp and server port of one road-test scenario; and what the
// helm's COLREGS modes mean as Rule 7 assessments. Plain text handling, no
// MOOS code: this part builds and is tested without MOOS-IvP.
//
// The file must be plain MOOS (after nsplug): `$(MACRO)` and `#include` are
// not expanded; the error names the line.
//
// Example:
//   Mission m = LoadMission("vessel_sdk/moos/mission/roadtest.moos");
//   m.apps;                              // {"pHelmIvP", "pContactMgrV20"}
//   std::string text = m.WithOverrides({.time_warp = 20, .server_port = 9123});
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "roadtest/vessel_sdk.h"

namespace roadtest::vessel_sdk::moos {

/// The bridge's own name: its ProcessConfig block, and the ANTLER entry it
/// skips (it is already running).
inline constexpr const char* kBridgeAppName = "roadtest-moos-bridge";

struct MissionOverrides {
  double time_warp = 1.0;  ///< MOOSTimeWarp: simulated s per wall s, > 0
  int server_port = 0;     ///< ServerPort; 0 keeps the file's
  /// LatOrigin / LongOrigin: the scenario's origin; unset keeps the file's.
  std::optional<GeoOrigin> origin;
};

struct Mission {
  std::string path;  ///< as loaded
  std::string text;  ///< the whole file
  std::string server_host = "localhost";
  int server_port = 9000;
  /// The apps the ANTLER block runs, in order, without MOOSDB and the bridge
  /// (the bridge starts MOOSDB itself, first).
  std::vector<std::string> apps;
  /// ProcessConfig = roadtest-moos-bridge: key (lower case) -> value.
  std::map<std::string, std::string> bridge_config;

  /// The file with MOOSTimeWarp, ServerPort and (with an origin) LatOrigin
  /// and LongOrigin replaced (or added at the top), every other line
  /// unchanged.
  std::string WithOverrides(const MissionOverrides& o) const;
};

/// Settings of the mission's `ProcessConfig = roadtest-moos-bridge` block
/// (every key optional; docs/vessel-sdk.md).
struct BridgeConfig {
  std::string route_var = "WPT_UPDATE";  ///< the waypoint behaviour's `updates` variable
  std::string contact_type = "ship";     ///< TYPE= of the contacts' NODE_REPORTs
  double contact_length_m = 12.0;        ///< LENGTH= of the contacts' NODE_REPORTs
  double helm_quiet_s = 10.0;            ///< simulated s without a helm iteration: quiet
  double helm_quiet_min_wall_s = 3.0;    ///< ... and at least this much wall time
  /// Posted, in order, once pHelmIvP is up: "VAR=value" pairs separated by
  /// commas (values true/false/numbers as doubles or strings as MOOS does).
  std::string deploy = "MOOS_MANUAL_OVERRIDE=false,DEPLOY=true,RETURN=false";
  /// Apps of the ANTLER block not started (comma-separated): the proctor
  /// is the vessel's simulator and the bridge its navigation, so a standard
  /// mission's simulator and PID controller would fight them.
  std::vector<std::string> skip_apps = {"uSimMarine", "uSimMarineV22", "pMarinePID",
                                        "pMarinePIDV22", "iM300"};
};

/// Reads the bridge's block of `mission`. Throws common::Error
/// [roadtest.moos.101] naming the mission file, the key and the value.
BridgeConfig ConfigOf(const Mission& mission);

/// Reads and checks `path`. Throws common::Error [roadtest.moos.101] naming
/// the file, the line and the value: unreadable, an unexpanded macro or
/// #include, a ServerPort that is not 1..65535, a block without its closing
/// brace, or no ANTLER block with a pHelmIvP.
Mission LoadMission(const std::string& path);

/// Parses `text` as LoadMission does (`path` only names it in errors).
Mission ParseMission(const std::string& text, const std::string& path);

/// WGS84 latitude and longitude (degrees) of the point x_m east and y_m north
/// of `origin` on its tangent plane (GeographicLib::LocalCartesian at height
/// 0, as the evaluator's readers and the DNV import project), for NAV_LAT /
/// NAV_LONG and a NODE_REPORT's LAT / LON.
GeoOrigin GeoOf(const GeoOrigin& origin, double x_m, double y_m);

/// The Rule 7 assessment that a BHV_AvdColregsV22 avoid mode stands for:
/// headon -> risk, head-on; giveway and overtaking -> risk, give-way;
/// standon and standon_ot -> risk, stand-on; cpa (avoiding without a
/// COLREGS role) -> risk, no role; none, complete and anything else -> no
/// risk. `contact_id` is copied.
RiskAssessment ModeToAssessment(const std::string& contact_id, const std::string& mode);

}  // namespace roadtest::vessel_sdk::moos
