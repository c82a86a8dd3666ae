// DNV traffic situations (proctor/traffic_situation.h): projection, knots,
// roles from the title, the schema's own example, directories, and every
// error naming the file and the JSON path.
#include "proctor/traffic_situation.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/error.h"
#include "common/sha256.h"
#include "proctor/scenario.h"

namespace roadtest::proctor {
namespace {

using nlohmann::json;

const std::string kDir = std::string(ROADTEST_SOURCE_DIR) + "/tests/data/dnv";
constexpr double kKnot = 1852.0 / 3600.0;

json Load(const std::string& name) { return ReadJsonFile(kDir + "/" + name); }

// The error id and message of importing `doc` as "t.json".
std::string ErrorOf(const json& doc) {
  try {
    (void)ImportTrafficSituation(doc, "t.json", "t", "");
  } catch (const common::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrafficSituation, ProjectsKnotsAndTitleRoles) {
  // traffic_situation_07 "HO, CR-GW": own ship BASTO VI at (58.763449 N,
  // 10.490654 E), heading 000, 10 kn. Target 2 starts at (58.79364892 N,
  // 10.53288731 E), heading 263.5, 8 kn. On WGS84 at the mean latitude
  // 58.7785 deg: M = 6382250 m, N cos(phi) = 6393807 x 0.518347 m, so
  // north 6382250 x 0.03019992 deg x pi/180 = 3364.0 m, east
  // 6393807 x 0.518347 x 0.04223331 deg x pi/180 = 2442.9 m: range
  // hypot(2442.9, 3364.0) = 4157.5 m at bearing atan2(2442.9, 3364.0) =
  // 35.99 deg (the tangent plane of LocalCartesian agrees to 0.02 deg).
  const json sc = ImportTrafficSituation(Load("traffic_situation_07.json"),
                                         "traffic_situation_07.json", "ts07", "abc");
  EXPECT_EQ(sc["id"], "ts07");
  EXPECT_EQ(sc["vessel"]["start"]["heading_deg"], 0.0);
  EXPECT_NEAR(sc["vessel"]["start"]["speed_mps"].get<double>(), 10 * kKnot, 1e-12);  // 5.144 m/s
  EXPECT_NEAR(sc["origin"]["lat_deg"].get<double>(), 58.763449, 1e-12);
  const json& c2 = sc["contacts"][1];
  EXPECT_EQ(c2["id"], "target_ship_2");
  EXPECT_NEAR(c2["placement"]["range_m"].get<double>(), 4157.5, 1.0);
  EXPECT_NEAR(c2["placement"]["bearing_deg"].get<double>(), 35.99, 0.05);
  // Course 263.5 relative to 000: 263.5 - 360 = -96.5.
  EXPECT_NEAR(c2["placement"]["relative_course_deg"].get<double>(), -96.5, 1e-9);
  EXPECT_NEAR(c2["speed_mps"].get<double>(), 8 * kKnot, 1e-12);  // 4.116 m/s
  EXPECT_EQ(sc["contacts"][0]["intended_role"], "head-on");
  EXPECT_EQ(c2["intended_role"], "crossing-give-way");
  EXPECT_EQ(c2["length_m"], 50.0);
  EXPECT_EQ(c2["beam_m"], 10.0);
  EXPECT_EQ(c2["ship_type"], "Cargo");
  EXPECT_EQ(c2["nav_status"], "Under way using engine");
  // Its one further waypoint, relative to its start, sailed at 8 kn.
  ASSERT_EQ(c2["behavior"]["waypoints"].size(), 1u);
  EXPECT_NEAR(c2["behavior"]["waypoints"][0]["speed_mps"].get<double>(), 8 * kKnot, 1e-12);
  // The own ship's route: its second waypoint, 0.0831234 deg of latitude
  // north: about 9259 m (10 kn for 30 min is 9260 m).
  ASSERT_EQ(sc["vessel"]["route"].size(), 1u);
  EXPECT_NEAR(sc["vessel"]["route"][0]["y_m"].get<double>(), 9259.3, 1.0);
  EXPECT_NE(sc["description"].get<std::string>().find("BASTO VI (MMSI 257847600)"),
            std::string::npos);
  // Ship scale, and the title's roles checked as intended roles.
  const Suite suite = LoadSuiteFile(kDir + "/traffic_situation_07.json");
  EXPECT_EQ(suite.config.preset, "ship");
  ASSERT_EQ(suite.scenarios.size(), 1u);
  EXPECT_EQ(suite.scenarios[0].contacts[1].mmsi, std::nullopt);
  EXPECT_EQ(suite.scenarios[0].contacts[1].intended_role, evaluator::Role::kCrossingGiveWay);
  ASSERT_TRUE(suite.scenarios[0].origin.has_value());
}

TEST(TrafficSituation, EveryTitleCodeIsARole) {
  const std::pair<const char*, evaluator::Role> cases[] = {
      {"traffic_situation_01.json", evaluator::Role::kHeadOn},
      {"traffic_situation_02.json", evaluator::Role::kCrossingGiveWay},
      {"traffic_situation_03.json", evaluator::Role::kCrossingStandOn},
      {"traffic_situation_04.json", evaluator::Role::kOvertaking},
      {"traffic_situation_05.json", evaluator::Role::kOvertaken}};
  for (const auto& [file, role] : cases) {
    const Suite s = LoadSuiteFile(kDir + "/" + file);
    EXPECT_EQ(s.scenarios.at(0).contacts.at(0).intended_role, role) << file;
  }
}

TEST(TrafficSituation, TheSchemasOwnExampleUsesInitialStateAndLegData) {
  // "version" instead of "schemaVersion"; initial.position/sog/heading; the
  // own ship's legs in leg.data.sog.value (10 kn to WP1, 5 kn to WP2).
  const json doc =
      ReadJsonFile(std::string(ROADTEST_SOURCE_DIR) + "/tests/data/dnv-schema-example.json");
  const json sc = ImportTrafficSituation(doc, "example.json", "example", "");
  EXPECT_NEAR(sc["vessel"]["start"]["speed_mps"].get<double>(), 12 * kKnot, 1e-12);  // initial.sog
  EXPECT_EQ(sc["vessel"]["start"]["heading_deg"], 200.0);  // heading, not cog
  EXPECT_NEAR(sc["vessel"]["cruise_speed_mps"].get<double>(), 10 * kKnot, 1e-12);  // first leg
  EXPECT_EQ(sc["vessel"]["route"].size(), 2u);  // initial.position is WP0
  ASSERT_EQ(sc["contacts"].size(), 2u);
  EXPECT_EQ(sc["contacts"][0]["mmsi"], 257890100);
  EXPECT_EQ(sc["contacts"][0]["id"], "MV_BALTIC_TRADER");
  // The title is words, not codes: no intended roles.
  EXPECT_FALSE(sc["contacts"][0].contains("intended_role"));
  // It parses as a roadtest scenario.
  const json suite = {{"schema", "roadtest.suite/1"}, {"name", "x"}, {"scenarios", {sc}}};
  EXPECT_EQ(ParseSuite(suite, "x").scenarios.at(0).contacts.at(1).name, "PILOT STAR");
}

TEST(TrafficSituation, EnvironmentBecomesCurrentVisibilityAndConditions) {
  json doc = Load("traffic_situation_01.json");
  // 0.5 m/s toward 090; visibility 2 nmi = 3704 m.
  doc["environment"] = {{"currentSpeed", 0.5},
                        {"currentDirection", 90.0},
                        {"visibility", 2.0},
                        {"conditions", "Foggy"}};
  const json sc = ImportTrafficSituation(doc, "t.json", "t", "");
  EXPECT_EQ(sc["current"]["set_deg"], 90.0);
  EXPECT_EQ(sc["current"]["drift_mps"], 0.5);
  EXPECT_NEAR(sc["environment"]["visibility_m"].get<double>(), 3704.0, 1e-9);
  EXPECT_EQ(sc["environment"]["conditions"], "Foggy");
  // 3704 m < the ship preset's R_detect 5556 m: the target is out of sight
  // when the risk begins, so the title's HO is a Rule 19 encounter.
  EXPECT_EQ(sc["contacts"][0]["intended_role"], "restricted-visibility");
  // At 3 nmi (5556 m, not below R_detect) the title decides as in sight.
  doc["environment"]["visibility"] = 3.0;
  EXPECT_EQ(ImportTrafficSituation(doc, "t.json", "t", "")["contacts"][0]["intended_role"],
            "head-on");
  doc["environment"].erase("currentDirection");
  EXPECT_NE(ErrorOf(doc).find("[roadtest.scenario.623] t.json: $.environment gives currentSpeed "
                              "without currentDirection"),
            std::string::npos)
      << ErrorOf(doc);
}

TEST(TrafficSituation, ADirectoryIsOneSuiteInNameOrder) {
  const ImportedSuite s = ImportTrafficSituations(kDir);
  EXPECT_EQ(s.suite["name"], "dnv");
  ASSERT_EQ(s.files.size(), 10u);
  EXPECT_EQ(std::filesystem::path(s.files.front()).filename(), "traffic_situation_01.json");
  EXPECT_EQ(std::filesystem::path(s.files.back()).filename(), "traffic_situation_27.json");
  // The digest covers every file: sha256 of the `sha256sum` listing.
  std::string listing;
  for (const auto& f : s.files) {
    std::ifstream in(f, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    listing += common::Sha256Hex(text) + "  " + std::filesystem::path(f).filename().string() + "\n";
  }
  EXPECT_EQ(s.sha256, common::Sha256Hex(listing));
  EXPECT_EQ(LoadSuiteFile(kDir).sha256, s.sha256);
  EXPECT_EQ(LoadSuiteFile(kDir).scenarios.size(), 10u);
}

TEST(TrafficSituation, ADirectorySkipsOtherJsonAndNeedsOneSituation) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("rt-dnv-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "settings.json") << R"({"classification": {}})";
  try {
    (void)ImportTrafficSituations(dir.string());
    ADD_FAILURE() << "no error";
  } catch (const common::Error& e) {
    EXPECT_EQ(e.id(), "roadtest.scenario.626");
    EXPECT_NE(std::string(e.what()).find("not situations: settings.json"), std::string::npos)
        << e.what();
  }
  std::filesystem::copy_file(kDir + "/traffic_situation_02.json", dir / "a.json");
  const ImportedSuite s = ImportTrafficSituations(dir.string());
  EXPECT_EQ(s.files.size(), 1u);
  ASSERT_EQ(s.skipped.size(), 1u);
  EXPECT_EQ(std::filesystem::path(s.skipped[0]).filename(), "settings.json");
  std::filesystem::remove_all(dir);
}

TEST(TrafficSituation, SchemaViolationsNameTheJsonPath) {
  json doc = Load("traffic_situation_02.json");
  doc["ownShip"]["waypoints"][1]["position"]["lat"] = 95.0;
  EXPECT_EQ(ErrorOf(doc),
            "[roadtest.scenario.621] t.json: $.ownShip.waypoints[1].position.lat = 95.0 must be <= "
            "90");
  doc = Load("traffic_situation_02.json");
  doc["targetShips"][0]["waypoints"][0]["position"]["lon"] = -181;
  EXPECT_EQ(
      ErrorOf(doc),
      "[roadtest.scenario.621] t.json: $.targetShips[0].waypoints[0].position.lon = -181 must "
      "be >= -180");
  doc = Load("traffic_situation_02.json");
  doc["ownShip"].erase("waypoints");
  EXPECT_EQ(ErrorOf(doc),
            "[roadtest.scenario.621] t.json: $.ownShip is missing the required key \"waypoints\"");
  doc = Load("traffic_situation_02.json");
  doc["ownShip"]["waypoints"] = json::array();
  EXPECT_EQ(
      ErrorOf(doc),
      "[roadtest.scenario.621] t.json: $.ownShip.waypoints has 0 items; it must have at least 1");
  doc = Load("traffic_situation_02.json");
  doc["targetShips"][0]["initial"] = {{"sog", -2.0}};
  EXPECT_EQ(ErrorOf(doc),
            "[roadtest.scenario.621] t.json: $.targetShips[0].initial.sog = -2.0 must be >= 0");
  doc = Load("traffic_situation_02.json");
  doc["ownShip"]["initial"]["navStatus"] = "Drifting";
  EXPECT_NE(ErrorOf(doc).find("$.ownShip.initial.navStatus = \"Drifting\" matches none of the 2 "
                              "allowed forms"),
            std::string::npos)
      << ErrorOf(doc);
}

TEST(TrafficSituation, SemanticErrorsNameTheJsonPath) {
  json doc = Load("traffic_situation_02.json");
  doc["targetShips"][0]["waypoints"][1]["leg"]["sog"] = -3.0;  // the schema has no minimum here
  EXPECT_EQ(ErrorOf(doc),
            "[roadtest.scenario.623] t.json: $.targetShips[0].waypoints[1].leg.sog = -3 must be >= "
            "0 (knots)");
  doc = Load("traffic_situation_02.json");
  doc["schemaVersion"] = "0.3.0";
  EXPECT_EQ(ErrorOf(doc),
            "[roadtest.scenario.622] t.json: $.schemaVersion = \"0.3.0\" is not a supported "
            "maritime-schema version (0.2.x)");
  doc.erase("schemaVersion");
  EXPECT_NE(ErrorOf(doc).find("[roadtest.scenario.622] t.json: $ has neither \"schemaVersion\""),
            std::string::npos);
  doc = Load("traffic_situation_02.json");
  doc["title"] = "CR-GW, HO";
  EXPECT_EQ(ErrorOf(doc),
            "[roadtest.scenario.624] t.json: $.title = \"CR-GW, HO\" names 2 encounters but the "
            "file has 1 target ships");
  doc["title"] = "CR-XX";
  EXPECT_EQ(ErrorOf(doc), "no error");  // a title in words holds no codes: nothing to check
  doc["title"] = "HO, CR-XX";
  EXPECT_EQ(ErrorOf(doc),
            "[roadtest.scenario.624] t.json: $.title = \"HO, CR-XX\": \"CR-XX\" is not an "
            "encounter code (HO, CR-GW, CR-SO, OT-GW, OT-SO)");
  doc = Load("traffic_situation_02.json");
  doc["targetShips"][0]["static"]["initDelay"] = 60;
  EXPECT_NE(ErrorOf(doc).find("[roadtest.scenario.625] t.json: $.targetShips[0].static.initDelay "
                              "= 60 s"),
            std::string::npos)
      << ErrorOf(doc);
  doc = Load("traffic_situation_02.json");
  for (auto& wp : doc["targetShips"][0]["waypoints"]) wp.erase("leg");
  EXPECT_NE(ErrorOf(doc).find("[roadtest.scenario.623] t.json: $.targetShips[0] gives no speed"),
            std::string::npos)
      << ErrorOf(doc);
}

TEST(TrafficSituation, AFileThatIsNotJsonNamesLineAndColumn) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("rt-dnv-bad-" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << "{\n  \"ownShip\": ,\n}";
  try {
    (void)LoadSuiteFile(path.string());
    ADD_FAILURE() << "no error";
  } catch (const common::Error& e) {
    EXPECT_EQ(e.id(), "roadtest.scenario.600");
    EXPECT_NE(std::string(e.what()).find(path.string() + ":2:"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace roadtest::proctor
