// Import of DNV's open "maritime schema" Traffic Situation files
// (schemaVersion / version 0.2.x), the format of DNV's Ship Traffic
// Generator and its baseline set of encounters (docs/scenarios.md, "DNV
// traffic situations"). A situation becomes one roadtest scenario:
//
//   * positions (lon/lat, degrees, WGS84) are projected onto the tangent
//     plane at the own ship's start (GeographicLib::LocalCartesian), x east
//     and y north in metres; the scenario keeps that point as its origin;
//   * speeds are knots (1 kn = 1852/3600 m/s); a waypoint's leg is the leg
//     *to* it (the schema: "the first leg (WP0 - WP1) ... in WP1"), and
//     leg.data.sog.value takes priority over leg.sog;
//   * the own ship's start (initial.position or its first waypoint, heading
//     or cog or the course to the next waypoint, initial.sog or the first
//     leg's sog) is the vessel under test's start and its other waypoints
//     its route; each target ship starts where it is and sails its
//     waypoints at their legs' speeds;
//   * static data (name, mmsi, length, width, shipType) and navStatus are
//     carried to the contacts; environment.currentSpeed/currentDirection
//     become the current, visibility (nmi) and conditions are carried;
//   * the title's codes, one per target ship from the own ship's view (HO,
//     CR-GW, CR-SO, OT-GW, OT-SO), are the intended roles;
//   * ship-scale evaluation (the "ship" preset), tick 1 s.
//
// Every file is first validated against DNV's JSON Schema (compiled in from
// proctor/data/maritime-schema/, MIT). Errors are common::Error scenario.62x
// naming the file and the JSON path, e.g. "[roadtest.scenario.621]
// ts.json: $.ownShip.waypoints[1].position.lat = 95 must be <= 90".
//
// Example:
//   ImportedSuite s = ImportTrafficSituations("data/dnv-situations/");
//   Suite suite = ParseSuite(s.suite, s.source);   // what LoadSuiteFile does
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace roadtest::proctor {

/// True when `doc` is meant as a traffic situation (it has ownShip,
/// targetShips or schemaVersion, or version without a roadtest "schema").
bool IsTrafficSituation(const nlohmann::json& doc);

/// One situation as a roadtest scenario document (an entry of a suite's
/// "scenarios"), with id `scenario_id`. `source` names the file in errors;
/// `sha256` (hex, may be empty) is recorded in the description. Throws
/// common::Error scenario.62x.
nlohmann::json ImportTrafficSituation(const nlohmann::json& doc, const std::string& source,
                                      const std::string& scenario_id, const std::string& sha256);

// bugprone-exception-escape flags the implicit noexcept move for nlohmann::json's
// invariant check (JSON_ASSERT), which aborts and never throws.
struct ImportedSuite {   // NOLINT(bugprone-exception-escape)
  nlohmann::json suite;  ///< a roadtest.suite/1 document
  std::string source;    ///< the file or directory
  /// SHA-256 (hex) of the file, or for a directory of the `sha256sum`-style
  /// listing "<hex>  <name>\n" of its situations in name order.
  std::string sha256;
  std::vector<std::string> files;    ///< situation files read, in scenario order
  std::vector<std::string> skipped;  ///< *.json in a directory that are not situations
};

/// A traffic situation file, or every traffic situation (*.json, in name
/// order, not recursing) in a directory, as one suite named after the file's
/// stem or the directory. A directory without any is scenario.626.
ImportedSuite ImportTrafficSituations(const std::string& path);

/// Reads and strictly parses a JSON file (scenario.600 unreadable or not
/// JSON with file:line:column, 611 too deep, 612 duplicate key). `text`
/// receives the bytes when given.
nlohmann::json ReadJsonFile(const std::string& path, std::string* text = nullptr);

}  // namespace roadtest::proctor
