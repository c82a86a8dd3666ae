// Scenario suites (docs/scenarios.md): strictly validated JSON describing the
// encounters the proctor scripts against the vessel under test (VUT).
// Contacts are placed relative to the VUT's actual start pose, so the
// encounter happens where the vessel really is. Families (parameter grids and
// seeded random variation) expand deterministically into concrete scenarios.
//
// Errors: roadtest::common::Error "scenario.6xx" naming the scenario, the key and the
// value, e.g. "[roadtest.scenario.604] scenario 'crossing-45':
// contacts[1].speed_mps = -3 must be >= 0".
//
// Example:
//   Suite s = LoadSuiteFile("scenarios/canonical.json");
//   for (const Scenario& sc : s.scenarios) { ... sc.contacts[0].placement ... }
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluator/config.h"
#include "evaluator/entry_criteria.h"
#include "evaluator/geometry.h"
#include "evaluator/responsibility.h"

namespace roadtest::proctor {

/// Where a contact starts, relative to the VUT's start pose.
struct Placement {
  enum class Mode { kBearingRange, kCpa };
  Mode mode = Mode::kCpa;
  // kBearingRange: relative bearing (deg, from the VUT bow) and range (m).
  double bearing_deg = 0.0;
  double range_m = 0.0;
  // The contact's course: relative to the VUT heading (deg), or given by the
  // contact angle (deg, [-180,180): the VUT's bearing from the contact's bow).
  std::optional<double> relative_course_deg;
  std::optional<double> contact_angle_deg;
  // kBearingRange only, instead of a course: the course on which the contact,
  // at its speed, meets the VUT (both holding course and speed) with CPA 0,
  // heading toward it (CollisionCourseDeg).
  bool collision_course = false;
  // kCpa: the contact meets the VUT (both holding course and speed) at time
  // tcpa_s with signed CPA cpa_m: + = the contact is on the VUT's starboard
  // side at CPA (ahead of it when the relative track runs along the beam),
  // - = port side (astern).
  double cpa_m = 0.0;
  double tcpa_s = 0.0;
};

/// What a scripted contact does.
struct Behavior {
  enum class Kind {
    kConstant,      ///< holds course and speed
    kWaypoints,     ///< steers through waypoints (relative to its start, m, compass frame)
    kManeuver,      ///< one scripted change at a time or a range
    kColregs,       ///< follows COLREGS toward the VUT itself (Alg. 3 roles)
    kNonCompliant,  ///< holds course and speed even as give-way (tests stand-on in extremis)
  };
  Kind kind = Kind::kConstant;
  std::vector<evaluator::Vec2> waypoints_m;
  std::optional<double> at_s;
  std::optional<double> at_range_m;
  double turn_deg = 0.0;                ///< kManeuver: heading change, + = starboard
  std::optional<double> new_speed_mps;  ///< kManeuver: new speed
  /// kWaypoints: the speed (m/s) on the leg to waypoints_m[i]; unset = the
  /// speed it had. Same size as waypoints_m.
  std::vector<std::optional<double>> waypoint_speeds_mps;
};

struct ContactSpec {
  std::string id;
  std::string type = "power";
  double length_m = 10.0;
  Placement placement;
  std::optional<double> speed_mps;
  double speed_ratio = 1.0;  ///< used when speed_mps is absent: x VUT start speed
  Behavior behavior;
  /// The role the VUT should have toward this contact (checked at detection).
  std::optional<evaluator::Role> intended_role;
  // Static data, carried into the proctor's outcome and the dossier (an
  // imported traffic situation fills them from the ship's AIS-style record).
  std::string name;                   ///< ship name; empty = none
  std::optional<std::uint32_t> mmsi;  ///< Maritime Mobile Service Identity
  std::optional<double> beam_m;       ///< width, m
  std::string ship_type;              ///< AIS ship type, e.g. "Cargo"; empty = unknown
  /// AIS navigational status 0-15 as given (a name from
  /// evaluator::AisNavStatusName or the number); unset = not given, and the
  /// proctor sends AisNavStatusOfKind(kind).
  std::optional<int> nav_status;
  /// What the contact is under Rule 18 (category VI): the suite's `kind`, or
  /// the kind its `nav_status` declares, else power-driven.
  evaluator::VesselKind kind = evaluator::VesselKind::kPowerDriven;
};

/// The navigational status the proctor sends for `c`: as given, or the one
/// of its kind.
inline int NavStatusOf(const ContactSpec& c) {
  return c.nav_status.value_or(evaluator::AisNavStatusOfKind(c.kind));
}

/// Where the scenario's local frame lies on the earth (an imported traffic
/// situation has one): x east and y north, metres, on the tangent plane at
/// this point (WGS84).
struct GeoOrigin {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

struct Scenario {
  std::string id;
  std::string description;
  double tick_s = 1.0;
  double time_limit_s = 600.0;
  double detection_range_m = 0.0;  ///< contacts perceived within this range; 0 = R_detect
  double noise_position_m = 0.0;   ///< std. deviation of perceived position
  double noise_heading_deg = 0.0;  ///< std. deviation of perceived heading
  std::uint64_t noise_seed = 1;
  double current_set_deg = 0.0;    ///< direction the current flows toward, compass
  double current_drift_mps = 0.0;  ///< current speed
  /// Visibility (m): a contact farther away is perceived by radar only
  /// (ContactReport.in_sight false); not yet scored (Rule 19). Unset = not
  /// restricted.
  std::optional<double> visibility_m;
  std::string conditions;  ///< weather, e.g. "Foggy"; carried, not scored
  std::optional<GeoOrigin> origin;
  evaluator::State start;                ///< VUT start pose (x, y, heading, speed)
  std::vector<evaluator::Vec2> route_m;  ///< VUT mission waypoints (absolute, m)
  double cruise_speed_mps = 0.0;         ///< 0 = start speed
  std::vector<ContactSpec> contacts;
};

struct Suite {
  std::string name;
  std::string source;  ///< file it came from
  std::string sha256;  ///< SHA-256 (hex) of the file's bytes; empty when parsed from memory
  evaluator::EvalConfig config;     ///< ranges for detection, role checks and the end condition
  nlohmann::json evaluation;        ///< the suite's "evaluation" overrides as written
  std::vector<Scenario> scenarios;  ///< expanded, in order
};

/// Most scenarios one suite may expand to (its entries plus every family's
/// grid x random expansion); more is scenario.613, checked before expanding.
inline constexpr std::size_t kMaxSuiteScenarios = 10000;

/// Parses and expands a suite document. Throws common::Error scenario.6xx.
Suite ParseSuite(const nlohmann::json& doc, const std::string& source);
/// Reads a suite: a roadtest suite file, a DNV traffic situation file, or a
/// directory of traffic situations (imported by ImportTrafficSituations,
/// proctor/traffic_situation.h). JSON syntax errors name file:line:column;
/// nesting deeper than common::kMaxJsonDepth is scenario.611, a repeated key
/// in one object scenario.612. `sha256` is that of the file's bytes, or for
/// a directory that of its situations' `sha256sum` listing.
Suite LoadSuiteFile(const std::string& path);

/// The static data of a contact as the proctor's outcome and the dossier
/// record it: {"id", "type", "kind", "length_m", and, when set, "name",
/// "mmsi", "beam_m", "ship_type", "nav_status" (the status name),
/// "intended_role"}.
nlohmann::json ContactStaticJson(const ContactSpec& c);

/// The concrete JSON of one expanded scenario (for `roadtest scenario expand`).
nlohmann::json ScenarioToJson(const Scenario& s);

/// The course (compass deg) on which a vessel at `contact_pos_m` sailing at
/// `speed_mps` meets `vut` (holding its course and speed) with CPA 0: its
/// velocity across the line of sight equals the VUT's, and it closes. Of the
/// two such courses, the one toward the VUT (the faster closing). Unset when
/// none exists (too slow to match the VUT's motion across the line of
/// sight, or closing by less than 1 mm/s).
std::optional<double> CollisionCourseDeg(const evaluator::State& vut,
                                         const evaluator::Vec2& contact_pos_m, double speed_mps);

/// The configuration scenario `s` is judged with: the suite's, with the
/// scenario's environment.visibility_m, when it sets one, as
/// restricted_visibility.visibility_m, so that Rule 19 applies to contacts
/// beyond it. The proctor, `scenario check` and the evaluator do the same.
evaluator::EvalConfig ScenarioConfig(const evaluator::EvalConfig& suite_config, const Scenario& s);

/// A contact's start state given the VUT's actual start state.
evaluator::State PlaceContact(const ContactSpec& c, const evaluator::State& vut_start);

}  // namespace roadtest::proctor
