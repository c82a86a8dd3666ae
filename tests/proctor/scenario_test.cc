#include <unistd.h>

#include <cstdio>
#include <fstream>
// Scenario suites: strict validation with errors naming scenario, key and
// value; deterministic family expansion; contact placement relative to the
// VUT's start; and that every shipped scenario's geometry produces the rule
// role it intends (Alg. 3 at detection), so the road test tests what it says.
#include <gtest/gtest.h>

#include "common/angles.h"
#include "common/error.h"
#include "proctor/kinematics.h"
#include "proctor/random.h"
#include "proctor/scenario.h"
#include "proctor/scenario_check.h"

namespace roadtest::proctor {
namespace {

using nlohmann::json;

json Minimal() {
  return json::parse(R"({
    "schema": "roadtest.suite/1", "name": "t", "evaluation": {"preset": "usv"},
    "scenarios": [{"id": "s1", "vessel": {"start": {"speed_mps": 2}},
                   "contacts": [{"id": "c1", "placement": {"cpa_m": 0, "tcpa_s": 100, "relative_course_deg": 180}}]}]
  })");
}

std::string ErrorOf(const json& doc) {
  try {
    ParseSuite(doc, "suite.json");
  } catch (const common::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Scenario, NegativeSpeedNamesScenarioKeyAndValue) {
  json d = Minimal();
  d["scenarios"][0]["contacts"][0]["speed_mps"] = -3;
  EXPECT_EQ(
      ErrorOf(d),
      "[roadtest.scenario.604] suite.json: scenario 's1': contacts[0].speed_mps = -3 must be >= 0");
}

// Issue 14 item 5: nautical units wherever a suite takes a range or speed.
TEST(Scenario, KnotsAndNauticalMilesAreConverted) {
  json d = Minimal();
  auto& c = d["scenarios"][0]["contacts"][0];
  c["speed_kn"] = 7.0;                                         // 7 x 1852/3600 = 3.6011 m/s
  d["scenarios"][0]["vessel"]["start"] = {{"speed_kn", 4.0}};  // 2.0578 m/s
  c["placement"] = {{"cpa_nm", 0.1}, {"tcpa_s", 100}, {"relative_course_deg", 180}};  // 185.2 m
  d["scenarios"][0]["detection_range_nm"] = 0.5;                                      // 926 m
  const Suite s = ParseSuite(d, "suite.json");
  const Scenario& sc = s.scenarios[0];
  EXPECT_NEAR(*sc.contacts[0].speed_mps, 7.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_NEAR(sc.start.speed_mps, 4.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_NEAR(sc.contacts[0].placement.cpa_m, 185.2, 1e-9);
  EXPECT_NEAR(sc.detection_range_m, 926.0, 1e-9);
}

TEST(Scenario, NauticalUnitsErrorsNameTheKeyAsWritten) {
  json d = Minimal();
  d["scenarios"][0]["contacts"][0]["speed_kn"] = -2;
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.604] suite.json: scenario 's1': contacts[0].speed_kn = -2 "
            "(contacts[0].speed_mps = -1.02888888888889) must be >= 0");
  d = Minimal();
  d["scenarios"][0]["contacts"][0]["speed_kn"] = 2;
  d["scenarios"][0]["contacts"][0]["speed_mps"] = 1;
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.614] suite.json: scenario 's1': both contacts[0].speed_mps and "
            "contacts[0].speed_kn are given; give one");
}

// A collision course from bearing, range and the contact's speed. VUT (0, 0)
// heading 000 at 2 m/s; contact at relative bearing 45, 300 m, 2 m/s: line
// of sight d = (0.7071, 0.7071), the VUT's motion along it 1.4142 and across
// it (-1, 1); the contact matches the across part and closes along d at
// sqrt(4 - 2) = 1.4142: v = (-1, 1) - 1.4142 d = (-2, 0), heading 270. Both
// reach (0, 212.1) at t = 106.07 s (scenario check: CPA 0, crossing give-way).
TEST(Scenario, CollisionCourseFromBearingRangeAndSpeed) {
  json d = Minimal();
  d["scenarios"][0]["contacts"][0]["placement"] = {
      {"bearing_deg", 45}, {"range_m", 300}, {"collision_course", true}};
  const Suite s = ParseSuite(d, "suite.json");
  const evaluator::State c = PlaceContact(s.scenarios[0].contacts[0], s.scenarios[0].start);
  EXPECT_NEAR(c.heading_deg, 270.0, 1e-9);
  const std::vector<ContactCheck> check = CheckScenario(s.scenarios[0], s.config);
  ASSERT_EQ(check.size(), 1u);
  ASSERT_TRUE(check[0].t_detect_s.has_value());
  EXPECT_NEAR(check[0].cpa_m, 0.0, 1e-6);
  EXPECT_NEAR(check[0].tcpa_s, 300.0 / (2.0 * std::sqrt(2.0)), 1e-6);  // closing 2.828 m/s
  EXPECT_EQ(check[0].role, evaluator::Role::kCrossingGiveWay);
}

TEST(Scenario, CollisionCourseImpossibleIsAnErrorWithTheNumbers) {
  // From the starboard beam at the VUT's own 2 m/s the contact could only
  // run alongside (no closing course): scenario.607 naming the values.
  json d = Minimal();
  d["scenarios"][0]["contacts"][0]["placement"] = {
      {"bearing_deg", 90}, {"range_m", 300}, {"collision_course", true}};
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.607] suite.json: scenario 's1': "
            "contacts[0].placement.collision_course: no course at 2 m/s meets the vessel (2 m/s, "
            "heading 0) from bearing 90 deg, range 300 m: too slow to keep the bearing; give a "
            "higher speed");
}

TEST(Scenario, UnknownKeyIsAnError) {
  json d = Minimal();
  d["scenarios"][0]["contacts"][0]["placement"]["bearing"] = 3;
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.601] suite.json: scenario 's1': unknown key "
            "contacts[0].placement.bearing (value 3)");
}

TEST(Scenario, BadRoleAndMissingKeysAreErrors) {
  json d = Minimal();
  d["scenarios"][0]["intended_role"] = "keep-clear";
  EXPECT_NE(ErrorOf(d).find("[roadtest.scenario.606] suite.json: scenario 's1': intended_role = "
                            "\"keep-clear\" must be one of"),
            std::string::npos);
  d = Minimal();
  d["scenarios"][0].erase("vessel");
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.605] suite.json: scenario 's1': missing required key vessel");
  d = Minimal();
  d["scenarios"][0]["contacts"][0]["placement"]["bearing_deg"] = 10;
  EXPECT_NE(ErrorOf(d).find("needs either {cpa_m, tcpa_s} or {bearing_deg, range_m}"),
            std::string::npos);
  d = Minimal();
  d["schema"] = "x";
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.610] suite.json: schema = \"x\" must be \"roadtest.suite/1\"");
}

TEST(Scenario, AMissingKeyNamesTheKeyThatLooksLikeItMisspelled) {
  // One letter dropped, one swapped, and the case changed: each is named;
  // a key that is no near spelling (tcpa_s against "placement") is not.
  json d = Minimal();
  d["scenarios"][0]["contcts"] = d["scenarios"][0]["contacts"];
  d["scenarios"][0].erase("contacts");
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.605] suite.json: scenario 's1': missing required key contacts (a "
            "non-empty list); is contcts a misspelling of it?");
  d = Minimal();
  d["scenarios"][0]["vessel"]["strat"] = d["scenarios"][0]["vessel"]["start"];
  d["scenarios"][0]["vessel"].erase("start");
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.605] suite.json: scenario 's1': missing required key "
            "vessel.start; is vessel.strat a misspelling of it?");
  d = Minimal();
  d["scenarios"][0]["contacts"][0]["placement"]["TCPA_S"] = 100;
  d["scenarios"][0]["contacts"][0]["placement"].erase("tcpa_s");
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.605] suite.json: scenario 's1': missing required key "
            "contacts[0].placement.tcpa_s; is contacts[0].placement.TCPA_S a misspelling of it?");
  // Short keys one letter apart are other keys: no hint.
  d = Minimal();
  d["scenarios"][0]["vessel"]["route"] = json::array({{{"y_m", 5}}});
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.605] suite.json: scenario 's1': missing required key "
            "vessel.route[0].x_m");
  d = Minimal();
  d["scenarios"][0]["contacts"][0]["plcmnt"] = d["scenarios"][0]["contacts"][0]["placement"];
  d["scenarios"][0]["contacts"][0].erase("placement");
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.605] suite.json: scenario 's1': missing required key "
            "contacts[0].placement");
}

TEST(Scenario, ACpaPlacementWithoutRelativeMotionIsRefused) {
  // Course 0 at the vessel's speed (ratio 1), or both at rest: the relative
  // velocity is 0, so no start meets the vessel at tcpa_s (PlaceContact would
  // put the contact on the vessel itself).
  json d = Minimal();
  d["scenarios"][0]["contacts"][0]["placement"]["relative_course_deg"] = 0;
  d["scenarios"][0]["contacts"][0]["placement"]["cpa_m"] = 20;
  const std::string same =
      "[roadtest.scenario.607] suite.json: scenario 's1': contacts[0].placement: cpa_m/tcpa_s "
      "needs motion relative to the vessel, and contacts[0].placement.relative_course_deg = 0 at "
      "2 m/s matches the vessel's 2 m/s: the range would never change; place it by bearing_deg "
      "and range_m";
  EXPECT_EQ(ErrorOf(d), same);
  d["scenarios"][0]["contacts"][0]["placement"]["relative_course_deg"] = 360;  // the same course
  EXPECT_EQ(ErrorOf(d).substr(0, 40), same.substr(0, 40));
  d = Minimal();
  d["scenarios"][0]["vessel"]["start"]["speed_mps"] = 0;
  EXPECT_NE(ErrorOf(d).find("relative_course_deg = 180 at 0 m/s matches the vessel's 0 m/s"),
            std::string::npos);
  // A contact slightly faster than the vessel on its course is a real
  // (slow) overtaking: accepted.
  d = Minimal();
  d["scenarios"][0]["contacts"][0]["placement"]["relative_course_deg"] = 0;
  d["scenarios"][0]["contacts"][0]["speed_ratio"] = 1.5;
  EXPECT_EQ(ErrorOf(d), "no error");
}

TEST(Scenario, ValuesBeyondThePhysicalBoundsAreScenario604) {
  // 1e300 m/s overflowed to inf in the simulated states, and the evaluator
  // refused its own observed log; a speed is at most 100 m/s, a length or
  // position 1e7 m, a time 1e7 s, an angle 1e6 deg.
  json d = Minimal();
  d["scenarios"][0]["contacts"][0]["speed_mps"] = 1e300;
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.604] suite.json: scenario 's1': contacts[0].speed_mps = 1e+300 "
            "must be within +-100");
  d = Minimal();
  d["scenarios"][0]["contacts"][0]["speed_kn"] = 200;  // 200 x 1852 / 3600 = 102.9 m/s
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.604] suite.json: scenario 's1': contacts[0].speed_kn = 200 "
            "(contacts[0].speed_mps = 102.888888888889) must be within +-100");
  d = Minimal();
  d["scenarios"][0]["contacts"][0]["speed_ratio"] = 60;  // 60 x 2 m/s = 120 m/s
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.604] suite.json: scenario 's1': contacts[0].speed_ratio = 60 gives "
            "the contact 120 m/s, beyond 100");
  d = Minimal();
  d["scenarios"][0]["contacts"][0]["placement"]["tcpa_s"] = 1e300;
  EXPECT_NE(ErrorOf(d).find("contacts[0].placement.tcpa_s = 1e+300 must be within +-10000000"),
            std::string::npos);
  d = Minimal();
  d["scenarios"][0]["vessel"]["start"]["x_m"] = -2e7;
  EXPECT_NE(ErrorOf(d).find("vessel.start.x_m = -20000000 must be within +-10000000"),
            std::string::npos);
  d = Minimal();
  d["scenarios"][0]["current"] = {{"set_deg", 90}, {"drift_mps", 1e300}};
  EXPECT_NE(ErrorOf(d).find("current.drift_mps = 1e+300 must be within +-100"), std::string::npos);
  // At the bounds: accepted.
  d = Minimal();
  d["scenarios"][0]["contacts"][0]["speed_mps"] = 100;
  d["scenarios"][0]["vessel"]["start"]["x_m"] = 1e7;
  EXPECT_EQ(ErrorOf(d), "no error");
}

TEST(Scenario, DetectionRangeGivenMustBePositiveAndAbsentIsTheDefault) {
  // It was read as "not given" at 0, silently the default.
  json d = Minimal();
  d["scenarios"][0]["detection_range_m"] = 0;
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.604] suite.json: scenario 's1': detection_range_m = 0 must be > 0");
  d["scenarios"][0]["detection_range_m"] = 1;
  EXPECT_DOUBLE_EQ(ParseSuite(d, "suite.json").scenarios[0].detection_range_m, 1.0);
  d = Minimal();  // usv: R_detect 300 m + hysteresis (docs/configuration.md)
  const Suite suite = ParseSuite(d, "suite.json");
  EXPECT_DOUBLE_EQ(suite.scenarios[0].detection_range_m,
                   suite.config.ranges_m.detect + suite.config.encounter.hysteresis_m);
}

TEST(Scenario, IdsBeginningWithADotAreRefused) {
  // "." and ".." became hidden files of the output folder (tracks/..csv).
  for (const char* id : {".", "..", ".hidden"}) {
    SCOPED_TRACE(id);
    json d = Minimal();
    d["scenarios"][0]["id"] = id;
    EXPECT_NE(ErrorOf(d).find("[roadtest.scenario.608]"), std::string::npos);
    d = Minimal();
    d["scenarios"][0]["contacts"][0]["id"] = id;
    EXPECT_EQ(ErrorOf(d), std::string("[roadtest.scenario.608] suite.json: scenario 's1': "
                                      "contacts[0].id = \"") +
                              id +
                              "\" must be 1-64 characters of [A-Za-z0-9._-], not beginning "
                              "with '.'");
  }
  json d = Minimal();
  d["scenarios"][0]["id"] = "a.b..c";  // dots inside: still fine
  EXPECT_EQ(ErrorOf(d), "no error");
}

TEST(Scenario, NoSchemaIsAMissingKeyAndATimeLimitBelowOneTickIsRefused) {
  json d = Minimal();
  d.erase("schema");
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.605] suite.json: missing required key schema "
            "(\"roadtest.suite/1\")");
  // 10 s ticks in a 5 s scenario simulated nothing and said "completed".
  d = Minimal();
  d["scenarios"][0]["tick_s"] = 10;
  d["scenarios"][0]["time_limit_s"] = 5;
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.604] suite.json: scenario 's1': time_limit_s = 5 must be at least "
            "one tick (tick_s = 10)");
  d["scenarios"][0]["time_limit_s"] = 10;
  EXPECT_EQ(ErrorOf(d), "no error");
}

TEST(Scenario, SyntaxErrorNamesLineAndColumn) {
  const std::string path =
      ::testing::TempDir() + "/bad-suite-" + std::to_string(::getpid()) + ".json";
  {
    std::ofstream f(path);
    f << "{\n  \"schema\": \"roadtest.suite/1\",\n  \"name\" \"x\"\n}\n";
  }
  try {
    LoadSuiteFile(path);
    FAIL() << "no error";
  } catch (const common::Error& e) {
    // line 3, column 12: the last byte of the unexpected token, as the JSON
    // parser reports it: 2 spaces + `"name"` (6) + 1 space + `"x"` (3) = 12.
    EXPECT_NE(std::string(e.what()).find(path + ":3:12: not valid JSON"), std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

TEST(Scenario, NumberTooLargeForADoubleIsAnErrorNotACrash) {
  const std::string path =
      ::testing::TempDir() + "/huge-suite-" + std::to_string(::getpid()) + ".json";
  {
    std::ofstream f(path);
    f << "{\"schema\": 1e999}\n";
  }
  try {
    LoadSuiteFile(path);
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("[roadtest.scenario.600] " + path + ": not valid JSON (", 0),
        0u)
        << e.what();
  }
  std::remove(path.c_str());
}

std::string WriteSuite(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "/" + name + "-" + std::to_string(::getpid()) + ".json";
  std::ofstream(path) << text;
  return path;
}

std::string LoadError(const std::string& path) {
  try {
    LoadSuiteFile(path);
  } catch (const common::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Scenario, DeeplyNestedSuiteIsScenario611NotACrash) {
  // Confirms 100,000 nested arrays are rejected at the 65th '[' instead of
  // overflowing the stack (common::kMaxJsonDepth = 64).
  const std::string path =
      WriteSuite("deep-suite", std::string(100000, '[') + std::string(100000, ']'));
  EXPECT_EQ(LoadError(path),
            "[roadtest.scenario.611] " + path + ":1:65: JSON nested deeper than 64 arrays/objects");
  std::remove(path.c_str());
}

TEST(Scenario, DuplicateKeyIsScenario612) {
  // Confirms a repeated key names file:line:column (closing quote of the
  // second "name": column 50) and the key, instead of the last one winning.
  const std::string path =
      WriteSuite("dup-suite", R"({"schema": "roadtest.suite/1", "name": "a", "name": "b"})");
  EXPECT_EQ(LoadError(path), "[roadtest.scenario.612] " + path + ":1:50: duplicate key name");
  std::remove(path.c_str());
}

TEST(Scenario, FamilyOfMoreThan10000ScenariosIsScenario613BeforeExpanding) {
  // Confirms a 400 x 400 grid (160,000 scenarios) fails at once, naming the
  // suite, the family and the count, and that the whole suite is capped too
  // (two families of 6,000 = 12,000 > kMaxSuiteScenarios = 10,000).
  json d = Minimal();
  json tmpl = d["scenarios"][0];
  tmpl.erase("id");
  json values = json::array();
  for (int i = 0; i < 400; ++i) values.push_back(i);
  d["scenarios"] = json::array({{{"family",
                                  {{"id", "big"},
                                   {"template", tmpl},
                                   {"grid",
                                    {{"/contacts/0/placement/tcpa_s", values},
                                     {"/contacts/0/placement/cpa_m", values}}}}}}});
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.613] suite.json: family 'big': expands to 160000 scenarios (grid x "
            "random.count); a suite may expand to at most 10000");

  auto family = [&](const std::string& id) {
    return json{{"family",
                 {{"id", id},
                  {"template", tmpl},
                  {"random",
                   {{"count", 6000},
                    {"seed", 1},
                    {"ranges", {{"/contacts/0/placement/cpa_m", {-10, 10}}}}}}}}};
  };
  d["scenarios"] = json::array({family("a"), family("b")});
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.613] suite.json: the suite expands to 12000 scenarios or more; a "
            "suite may expand to at most 10000");
}

TEST(Scenario, UnknownKeyInAFamilyTemplateIsAnErrorWithoutLeaking) {
  // Regression (fuzz_suite, tests/fuzz/regressions/suite/): the unknown-key
  // check ran in a destructor after `return s;` had built the result, which
  // leaked it (LeakSanitizer in build-sanitize). Same error, no leak.
  json d = Minimal();
  json tmpl = d["scenarios"][0];
  tmpl.erase("id");
  tmpl["de-cription"] = "x";
  d["scenarios"] = json::array({{{"family", {{"id", "f"}, {"template", tmpl}}}}});
  EXPECT_EQ(ErrorOf(d),
            "[roadtest.scenario.601] suite.json: scenario 'f-0': unknown key de-cription (value "
            "\"x\")");
}

TEST(Scenario, FamiliesExpandGridsAndSeededRandomDeterministically) {
  json d = Minimal();
  json tmpl = d["scenarios"][0];
  tmpl.erase("id");
  d["scenarios"] =
      json::array({{{"family",
                     {{"id", "f"},
                      {"template", tmpl},
                      {"grid", {{"/contacts/0/placement/relative_course_deg", {170, 180}}}},
                      {"random",
                       {{"count", 3},
                        {"seed", 7},
                        {"ranges", {{"/contacts/0/placement/cpa_m", {-10, 10}}}}}}}}}});
  const Suite a = ParseSuite(d, "s"), b = ParseSuite(d, "s");
  ASSERT_EQ(a.scenarios.size(), 6u);  // 2 grid values x 3 random draws
  EXPECT_EQ(a.scenarios[0].id, "f-0");
  EXPECT_EQ(a.scenarios[5].id, "f-5");
  EXPECT_EQ(*a.scenarios[3].contacts[0].placement.relative_course_deg, 180.0);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(a.scenarios[i].contacts[0].placement.cpa_m,
              b.scenarios[i].contacts[0].placement.cpa_m);
    EXPECT_GE(a.scenarios[i].contacts[0].placement.cpa_m, -10.0);
    EXPECT_LT(a.scenarios[i].contacts[0].placement.cpa_m, 10.0);
  }
  // The first draw of SplitMix64(7), rounded to 1e-6: fixed on every platform.
  SplitMix64 rng(7);
  EXPECT_DOUBLE_EQ(a.scenarios[0].contacts[0].placement.cpa_m,
                   std::round(rng.Uniform(-10, 10) * 1e6) / 1e6);
}

TEST(SplitMix64, KnownFirstOutputs) {
  // Reference values of SplitMix64 seeded with 0 (Vigna's splitmix64.c).
  SplitMix64 r(0);
  EXPECT_EQ(r.Next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(r.Next(), 0x6e789e6aa1b965f4ULL);
}

TEST(Placement, CpaPlacementMeetsAtTheIntendedTimeAndRange) {
  // VUT north at 2 m/s from the origin; contact crossing (relative course 270
  // = heading west) at 2 m/s, CPA 0 at t = 100 s: the VUT is at (0, 200)
  // then, so the contact starts at (0, 200) - 100 * (-2, 0) = (200, 200).
  evaluator::State vut;
  vut.speed_mps = 2;
  ContactSpec c;
  c.placement.mode = Placement::Mode::kCpa;
  c.placement.tcpa_s = 100;
  c.placement.relative_course_deg = 270;
  const evaluator::State s = PlaceContact(c, vut);
  EXPECT_NEAR(s.pos_m.x(), 200.0, 1e-9);
  EXPECT_NEAR(s.pos_m.y(), 200.0, 1e-9);
  EXPECT_NEAR(s.heading_deg, 270.0, 1e-9);
  // Signed CPA of +30 m on a head-on: the contact passes 30 m to starboard.
  c.placement.relative_course_deg = 180;
  c.placement.cpa_m = 30;
  const evaluator::State h = PlaceContact(c, vut);
  const evaluator::Cpa cpa = evaluator::PredictCpa(vut, h);
  EXPECT_NEAR(cpa.r_m, 30.0, 1e-9);
  EXPECT_NEAR(cpa.t_s, 100.0, 1e-9);
  EXPECT_NEAR(h.pos_m.x(), 30.0, 1e-9);  // east of the VUT's track = its starboard side
}

TEST(Placement, BearingRangeWithContactAngle) {
  // Contact 500 m on the VUT's starboard beam (beta 90); contact angle -90
  // means the VUT is on the contact's port beam: the contact heads north.
  evaluator::State vut;
  vut.speed_mps = 2;
  ContactSpec c;
  c.placement.mode = Placement::Mode::kBearingRange;
  c.placement.bearing_deg = 90;
  c.placement.range_m = 500;
  c.placement.contact_angle_deg = -90;
  const evaluator::State s = PlaceContact(c, vut);
  EXPECT_NEAR(s.pos_m.x(), 500.0, 1e-9);
  EXPECT_NEAR(s.pos_m.y(), 0.0, 1e-9);
  EXPECT_NEAR(common::Wrap180(s.heading_deg), 0.0, 1e-9);
}

TEST(Kinematics, TurnRateAccelerationAndCurrent) {
  // Heading 0 ordered to 90 at 10 deg/s: 10 deg after 1 s. Speed 2 -> 3 at
  // 0.2 m/s^2: 2.2. Current 0.5 m/s toward east adds 0.5 m east.
  evaluator::State s;
  s.speed_mps = 2;
  const evaluator::State n = Integrate(s, {90, 3}, {5, 10, 0.2}, 90, 0.5, 1.0);
  EXPECT_NEAR(n.heading_deg, 10.0, 1e-9);
  EXPECT_NEAR(n.speed_mps, 2.2, 1e-9);
  // mean water velocity 0.5 * ((0,2) + 2.2 (sin 10, cos 10)) = (0.191013, 2.083289)
  EXPECT_NEAR(n.pos_m.x(), 0.5 * 2.2 * std::sin(common::DegToRad(10)) + 0.5, 1e-9);
  EXPECT_NEAR(n.pos_m.y(), 0.5 * (2.0 + 2.2 * std::cos(common::DegToRad(10))), 1e-9);
  EXPECT_GT(*n.cog_deg, n.heading_deg);  // set to the east: COG to starboard of heading
}

// Straight-line check of a shipped suite: at the first time the contact is
// within R_detect and there is a risk of collision, the VUT's role is the
// intended one.
void ExpectIntendedRoles(const std::string& file) {
  const Suite suite = LoadSuiteFile(std::string(ROADTEST_SOURCE_DIR) + "/scenarios/" + file);
  for (const Scenario& sc : suite.scenarios) {
    for (const ContactSpec& c : sc.contacts) {
      if (!c.intended_role) continue;
      SCOPED_TRACE(sc.id + "/" + c.id);
      evaluator::State vut = sc.start;
      evaluator::State con = PlaceContact(c, vut);
      std::optional<evaluator::Role> got;
      for (double t = 0; t < sc.time_limit_s && !got; t += sc.tick_s) {
        vut.t_s = con.t_s = t;
        const evaluator::Cpa cpa = evaluator::PredictCpa(vut, con);
        const double range = (con.pos_m - vut.pos_m).norm();
        if (range <= suite.config.ranges_m.detect) {
          got = evaluator::ClassifyEncounter(evaluator::PoseOf(vut, con), cpa.r_m, cpa.t_s > t,
                                             suite.config);
          EXPECT_GT(range, suite.config.ranges_m.detect - 5.0) << "starts inside R_detect";
        }
        vut.pos_m += sc.tick_s * evaluator::VelocityOf(vut.heading_deg, vut.speed_mps);
        con.pos_m += sc.tick_s * evaluator::VelocityOf(con.heading_deg, con.speed_mps);
      }
      ASSERT_TRUE(got.has_value()) << "never within detection range";
      EXPECT_EQ(evaluator::RoleName(*got), std::string(evaluator::RoleName(*c.intended_role)));
    }
  }
}

TEST(ShippedSuites, CanonicalScenariosProduceTheirIntendedRoles) {
  ExpectIntendedRoles("canonical.json");
}
TEST(ShippedSuites, MultiContactScenariosProduceTheirIntendedRoles) {
  ExpectIntendedRoles("multi-contact.json");
}
TEST(ShippedSuites, CurrentSuiteProducesItsIntendedRoles) {
  ExpectIntendedRoles("headon-current.json");
}

// Every scenario of the fog suite is a Rule 19 encounter only because of its
// visibility: in clear weather the same geometry gives a Rule 13-15 role, or
// none (the stopped vessel, docs/scoring.md 6.2).
TEST(ShippedSuites, FogSuiteIsRule19OnlyBecauseOfTheVisibility) {
  const Suite suite =
      LoadSuiteFile(std::string(ROADTEST_SOURCE_DIR) + "/scenarios/restricted-visibility.json");
  ASSERT_EQ(suite.scenarios.size(), 6u);
  std::map<std::string, evaluator::Role> clear;
  for (Scenario sc : suite.scenarios) {
    ASSERT_EQ(sc.visibility_m, 100.0) << sc.id;
    for (const ContactCheck& c : CheckScenario(sc, suite.config))
      EXPECT_EQ(c.role, evaluator::Role::kRestrictedVisibility) << sc.id;
    sc.visibility_m.reset();
    clear[sc.id] = CheckScenario(sc, suite.config).at(0).role;
  }
  using evaluator::Role;
  EXPECT_EQ(clear,
            (std::map<std::string, Role>{{"fog-head-on", Role::kHeadOn},
                                         {"fog-crossing-from-starboard", Role::kCrossingGiveWay},
                                         {"fog-crossing-from-port", Role::kCrossingStandOn},
                                         {"fog-overtaken", Role::kOvertaken},
                                         {"fog-overtaking", Role::kOvertaking},
                                         {"fog-stopped-vessel-ahead", Role::kNone}}));
}

// `roadtest scenario check`'s function agrees on every shipped suite.
TEST(ShippedSuites, ScenarioCheckPassesEveryShippedSuite) {
  for (const char* file : {"canonical.json", "multi-contact.json", "headon-current.json",
                           "restricted-visibility.json"}) {
    const Suite suite = LoadSuiteFile(std::string(ROADTEST_SOURCE_DIR) + "/scenarios/" + file);
    for (const Scenario& sc : suite.scenarios)
      for (const ContactCheck& c : CheckScenario(sc, suite.config))
        EXPECT_TRUE(c.ok()) << file << " " << sc.id << " " << c.contact << ": "
                            << evaluator::RoleName(c.role);
  }
}

}  // namespace
}  // namespace roadtest::proctor
