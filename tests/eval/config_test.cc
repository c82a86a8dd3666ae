// Unit tests of config.h: presets, strict loading over a preset, validation
// errors with stable ids and exact text, the JSON round trip, and file errors
// with line and column.
#include "evaluator/config.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/number_format.h"

namespace roadtest::evaluator {
namespace {

using nlohmann::json;

struct Caught {
  std::string id;
  std::string what;
};

// Runs `f`, which must throw roadtest::common::Error; returns its id and message.
template <typename F>
Caught CatchError(F&& f) {
  try {
    f();
  } catch (const common::Error& e) {
    return {e.id(), e.what()};
  }
  ADD_FAILURE() << "expected a roadtest::common::Error";
  return {};
}

Caught LoadError(const json& doc) {
  return CatchError([&] { LoadConfig(doc); });
}

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// Writes `text` to a fresh file under the gtest temp dir and returns its path.
std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "roadtest_config_test_" + name;
  std::ofstream out(path, std::ios::trunc);
  out << text;
  return path;
}

TEST(Config, ShipPresetRanges) {
  // Confirms the ship preset's range thresholds 5556/1852/926/185/50 m and it is the default.
  for (const EvalConfig& c : {Preset("ship"), EvalConfig{}, LoadConfig(json::object())}) {
    EXPECT_EQ(c.preset, "ship");
    EXPECT_EQ(c.ranges_m.detect, 5556.0);
    EXPECT_EQ(c.ranges_m.preferred, 1852.0);
    EXPECT_EQ(c.ranges_m.minimum, 926.0);
    EXPECT_EQ(c.ranges_m.near_miss, 185.0);
    EXPECT_EQ(c.ranges_m.collision, 50.0);
  }
}

TEST(Config, UsvPresetRanges) {
  // Confirms the usv preset's range thresholds 300/50/25/10/3 m, by name and through a document.
  for (const EvalConfig& c : {Preset("usv"), LoadConfig(json{{"preset", "usv"}})}) {
    EXPECT_EQ(c.preset, "usv");
    EXPECT_EQ(c.ranges_m.detect, 300.0);
    EXPECT_EQ(c.ranges_m.preferred, 50.0);
    EXPECT_EQ(c.ranges_m.minimum, 25.0);
    EXPECT_EQ(c.ranges_m.near_miss, 10.0);
    EXPECT_EQ(c.ranges_m.collision, 3.0);
    EXPECT_EQ(c.encounter.max_gap_s, 10.0);
    EXPECT_EQ(c.safety.pose_range_bonus_m, 10.0);
  }
}

TEST(Config, PresetsPassValidation) {
  // Confirms both presets satisfy every invariant.
  EXPECT_NO_THROW(Validate(Preset("ship")));
  EXPECT_NO_THROW(Validate(Preset("usv")));
}

TEST(Config, PaperDefaults) {
  // Confirms the defaults the paper states (alpha_crit, minimum/apparent turns, cut-off 80).
  // alpha_crit 45/13/10, apparent turn 30, stand-on md turn 2, give-way md turn 0, md speed 0.2,
  // apparent slow-down 50 %, crossing window (-80, 165).
  const EvalConfig c;
  EXPECT_EQ(c.entry.alpha_crit_13_deg, 45.0);
  EXPECT_EQ(c.entry.alpha_crit_14_deg, 13.0);
  EXPECT_EQ(c.entry.alpha_crit_15_deg, 10.0);
  EXPECT_EQ(c.maneuver.apparent_turn_deg, 30.0);
  EXPECT_EQ(c.maneuver.stand_on_min_turn_deg, 2.0);
  EXPECT_EQ(c.maneuver.give_way_min_turn_deg, 0.0);
  EXPECT_EQ(c.maneuver.min_speed_change_mps, 0.2);
  EXPECT_EQ(c.maneuver.apparent_slowdown_pct, 50.0);
  EXPECT_EQ(c.safety.pose_alpha_cutoff_deg, 80.0);
  EXPECT_EQ(c.crossing.pass_ahead_alpha_min_deg, -80.0);
  EXPECT_EQ(c.crossing.pass_ahead_alpha_max_deg, 165.0);
}

TEST(Config, PartialOverrideKeepsPresetValues) {
  // Confirms a document overrides only the keys it gives; the others keep the preset's values.
  const EvalConfig c = LoadConfig(json::parse(R"({"preset": "usv", "ranges_m": {"minimum": 30},
                                                   "safety": {"function": "weighted"}})"));
  EXPECT_EQ(c.ranges_m.minimum, 30.0);
  EXPECT_EQ(c.ranges_m.preferred, 50.0);  // usv
  EXPECT_EQ(c.ranges_m.detect, 300.0);
  EXPECT_EQ(c.ranges_m.near_miss, 10.0);
  EXPECT_EQ(c.ranges_m.collision, 3.0);
  EXPECT_EQ(c.safety.function, SafetyFunction::kWeighted);
  EXPECT_EQ(c.safety.range_shape, RangeShape::kPiecewiseLinear);
  EXPECT_EQ(c.encounter.hysteresis_m, 30.0);  // usv, untouched section

  const EvalConfig s = LoadConfig(json::parse(R"({"entry": {"alpha_crit_13_deg": 30},
                                                   "encounter": {"vessel_types": ["cargo", "tanker"]},
                                                   "stand_on": {"compensate_other_obligations": false}})"));
  EXPECT_EQ(s.preset, "ship");
  EXPECT_EQ(s.entry.alpha_crit_13_deg, 30.0);
  EXPECT_EQ(s.entry.alpha_crit_14_deg, 13.0);
  EXPECT_EQ(s.encounter.vessel_types, (std::vector<std::string>{"cargo", "tanker"}));
  EXPECT_FALSE(s.stand_on.compensate_other_obligations);
  EXPECT_EQ(s.ranges_m.minimum, 926.0);
}

TEST(Config, RiskCpaDefaultsToDetectRange) {
  // Confirms RiskCpaM() is R_detect unless entry.risk_cpa_m > 0 overrides it.
  EvalConfig c;
  EXPECT_EQ(c.RiskCpaM(), 5556.0);
  c.entry.risk_cpa_m = 1000.0;
  EXPECT_EQ(c.RiskCpaM(), 1000.0);
}

TEST(Config, UnknownKeyNamesTheKeyPath) {
  // Confirms unknown keys are config.101 errors naming the full key path and value.
  struct Case {
    const char* doc;
    const char* want;
  };
  const std::vector<Case> cases = {
      {R"({"ranges_m": {"bogus": 1}})",
       "[roadtest.config.101] config: unknown key ranges_m.bogus (value 1)"},
      {R"({"bogus": true})", "[roadtest.config.101] config: unknown key bogus (value true)"},
      {R"({"safety": {"function": "weighted", "shape": "x"}})",
       "[roadtest.config.101] config: unknown key safety.shape (value \"x\")"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.doc);
    const Caught e = LoadError(json::parse(c.doc));
    EXPECT_EQ(e.id, "roadtest.config.101");
    EXPECT_EQ(e.what, c.want);
  }
}

TEST(Config, WrongTypeIsConfig102) {
  // Confirms wrong JSON types are config.102 errors naming the key path and the value.
  struct Case {
    const char* doc;
    const char* want;
  };
  const std::vector<Case> cases = {
      {R"({"ranges_m": {"minimum": "900"}})",
       "[roadtest.config.102] config: ranges_m.minimum = \"900\" must be a number"},
      {R"({"ranges_m": [1]})", "[roadtest.config.102] config: ranges_m = [1] must be an object"},
      {R"({"safety": {"function": 3}})",
       "[roadtest.config.102] config: safety.function = 3 must be a string"},
      {R"({"stand_on": {"compensate_other_obligations": 1}})",
       "[roadtest.config.102] config: stand_on.compensate_other_obligations = 1 must be true or "
       "false"},
      {R"({"encounter": {"vessel_types": "cargo"}})",
       "[roadtest.config.102] config: encounter.vessel_types = \"cargo\" must be a list of "
       "strings"},
      {R"({"encounter": {"vessel_types": ["cargo", 7]}})",
       "[roadtest.config.102] config: encounter.vessel_types = [\"cargo\",7] must be a list of "
       "strings"},
      {R"({"preset": 3})", "[roadtest.config.102] config: preset = 3 must be a string"},
      {R"([1, 2])",
       "[roadtest.config.102] config: the configuration must be a JSON object, got [1,2]"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.doc);
    const Caught e = LoadError(json::parse(c.doc));
    EXPECT_EQ(e.id, "roadtest.config.102");
    EXPECT_EQ(e.what, c.want);
  }
}

TEST(Config, NonFiniteNumberIsConfig104) {
  // Confirms a NaN or infinite number in a json built in code is config.104 naming the key.
  // (JSON text cannot hold NaN; nlohmann::json(double NaN) can.)
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    SCOPED_TRACE(std::to_string(bad));
    json doc = json::object();
    doc["ranges_m"]["minimum"] = bad;
    const Caught e = LoadError(doc);
    EXPECT_EQ(e.id, "roadtest.config.104");
    EXPECT_TRUE(Contains(e.what, "[roadtest.config.104] config: ranges_m.minimum = ")) << e.what;
    EXPECT_TRUE(Contains(e.what, " must be finite")) << e.what;
  }
}

TEST(Config, NonFiniteNumberMessageShowsTheValue) {
  // Confirms the config.104 message names the value the way error.h prints numbers ("nan").
  // error.h common::FormatNumber documents "nan"; nlohmann dump() would print "null", which names
  // no value.
  json doc = json::object();
  doc["ranges_m"]["minimum"] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(LoadError(doc).what,
            "[roadtest.config.104] config: ranges_m.minimum = nan must be finite");
  doc["ranges_m"]["minimum"] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(LoadError(doc).what,
            "[roadtest.config.104] config: ranges_m.minimum = inf must be finite");
}

TEST(Config, ThresholdsOutOfOrderAreConfig103) {
  // Confirms 0 < R_col < R_nm < R_min < R_pref <= R_detect, each violation naming key and value.
  // Ship preset: 5556/1852/926/185/50.
  struct Case {
    const char* doc;
    const char* want;
  };
  const std::vector<Case> cases = {
      {R"({"ranges_m": {"collision": -5}})",
       "[roadtest.config.103] config: ranges_m.collision = -5 must be > 0"},
      {R"({"ranges_m": {"collision": 0}})",
       "[roadtest.config.103] config: ranges_m.collision = 0 must be > 0"},
      {R"({"ranges_m": {"near_miss": 50}})",  // equal to R_col = 50
       "[roadtest.config.103] config: ranges_m.near_miss = 50 must be > ranges_m.collision = 50"},
      {R"({"ranges_m": {"minimum": 185}})",  // equal to R_nm = 185
       "[roadtest.config.103] config: ranges_m.minimum = 185 must be > ranges_m.near_miss = 185"},
      {R"({"ranges_m": {"minimum": 2000}})",  // above R_pref = 1852
       "[roadtest.config.103] config: ranges_m.preferred = 1852 must be > ranges_m.minimum = 2000"},
      {R"({"ranges_m": {"detect": 1800.5}})",  // below R_pref = 1852
       "[roadtest.config.103] config: ranges_m.detect = 1800.5 must be >= ranges_m.preferred = "
       "1852"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.doc);
    const Caught e = LoadError(json::parse(c.doc));
    EXPECT_EQ(e.id, "roadtest.config.103");
    EXPECT_EQ(e.what, c.want);
  }
  // R_pref == R_detect is allowed (<=).
  EXPECT_NO_THROW(LoadConfig(json::parse(R"({"ranges_m": {"detect": 1852}})")));
}

TEST(Config, SourceNameAppearsInTheMessage) {
  // Confirms the `source` argument prefixes the message.
  const Caught e = CatchError(
      [] { LoadConfig(json::parse(R"({"ranges_m": {"near_miss": 40}})"), "ships.json"); });
  EXPECT_EQ(e.what,
            "[roadtest.config.103] ships.json: ranges_m.near_miss = 40 must be > "
            "ranges_m.collision = 50");
}

TEST(Config, BadEnumNameListsTheAllowedNames) {
  // Confirms an unknown function/shape name is config.105 listing every allowed name.
  struct Case {
    const char* doc;
    const char* want;
  };
  const std::vector<Case> cases = {
      {R"({"safety": {"function": "bogus"}})",
       "[roadtest.config.105] config: safety.function = \"bogus\" must be one of \"range-only\", "
       "\"pose-only\", \"weighted\", \"multiplicative\", \"reward\", \"effective-range\""},
      {R"({"safety": {"range_shape": "cubic"}})",
       "[roadtest.config.105] config: safety.range_shape = \"cubic\" must be one of "
       "\"piecewise-linear\", \"step\", \"quadratic\""},
      {R"({"head_on": {"pose_function": "port3"}})",
       "[roadtest.config.105] config: head_on.pose_function = \"port3\" must be one of \"port2\", "
       "\"port4\", \"sin2\", \"step\", \"none\""},
      {R"({"give_way": {"delay_shape": "cubic"}})",
       "[roadtest.config.105] config: give_way.delay_shape = \"cubic\" must be one of \"linear\", "
       "\"quadratic\""},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.doc);
    const Caught e = LoadError(json::parse(c.doc));
    EXPECT_EQ(e.id, "roadtest.config.105");
    EXPECT_EQ(e.what, c.want);
  }
}

TEST(Config, CrossingLimitAboveHeadOnToleranceIsConfig109) {
  // Confirms alpha_crit_15 > alpha_crit_14 is config.109 and equality is allowed.
  const Caught e = LoadError(json::parse(R"({"entry": {"alpha_crit_15_deg": 20}})"));
  EXPECT_EQ(e.id, "roadtest.config.109");
  EXPECT_EQ(
      e.what,
      "[roadtest.config.109] config: entry.alpha_crit_15_deg = 20 must be <= "
      "entry.alpha_crit_14_deg = 13 (otherwise both vessels of one pair can be crossing give-way)");
  EXPECT_NO_THROW(LoadConfig(json::parse(R"({"entry": {"alpha_crit_15_deg": 13}})")));
}

TEST(Config, AisGapLimitBelowMaxGapIsConfig113) {
  // Confirms encounter.ais_max_gap_s < encounter.max_gap_s (60 s) is
  // config.113 naming both, and equality is allowed.
  const Caught e = LoadError(json::parse(R"({"encounter": {"ais_max_gap_s": 30}})"));
  EXPECT_EQ(e.id, "roadtest.config.113");
  EXPECT_EQ(e.what,
            "[roadtest.config.113] config: encounter.ais_max_gap_s = 30 must be >= "
            "encounter.max_gap_s = 60 (AIS gaps are bridged up to it, never split sooner than "
            "exact input)");
  EXPECT_NO_THROW(LoadConfig(json::parse(R"({"encounter": {"ais_max_gap_s": 60}})")));
  EXPECT_DOUBLE_EQ(Preset("ship").encounter.ais_max_gap_s, 600.0);
}

TEST(Config, OtherRangeChecks) {
  // Confirms percent, weight, positive and angle checks carry their ids (106/107/108).
  struct Case {
    const char* doc;
    const char* id;
    const char* want;
  };
  const std::vector<Case> cases = {
      {R"({"encounter": {"max_gap_s": 0}})", "roadtest.config.106",
       "[roadtest.config.106] config: encounter.max_gap_s = 0 must be > 0"},
      {R"({"give_way": {"delay_max_penalty_pct": 150}})", "roadtest.config.107",
       "[roadtest.config.107] config: give_way.delay_max_penalty_pct = 150 must be within [0, "
       "100]"},
      {R"({"safety": {"weight_range": 1.5}})", "roadtest.config.107",
       "[roadtest.config.107] config: safety.weight_range = 1.5 must be within [0, 1]"},
      {R"({"entry": {"alpha_crit_13_deg": 95}})", "roadtest.config.108",
       "[roadtest.config.108] config: entry.alpha_crit_13_deg = 95 must be within [0, 90] deg"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.doc);
    const Caught e = LoadError(json::parse(c.doc));
    EXPECT_EQ(e.id, c.id);
    EXPECT_EQ(e.what, c.want);
  }
}

TEST(Config, UnknownPresetIsConfig110) {
  // Confirms an unknown preset name, and a document whose preset contradicts the one in use.
  EXPECT_EQ(LoadError(json{{"preset", "boat"}}).what,
            "[roadtest.config.110] config: preset = \"boat\" must be \"ship\" or \"usv\"");
  EXPECT_EQ(CatchError([] { Preset("boat"); }).id, "roadtest.config.110");
  EvalConfig ship;
  const Caught e = CatchError([&] { ApplyConfig(json{{"preset", "usv"}}, &ship); });
  EXPECT_EQ(e.id, "roadtest.config.110");
}

TEST(Config, ApplyConfigOverlaysWithoutPresetReset) {
  // Confirms ApplyConfig changes only the given keys of an existing configuration.
  EvalConfig c = Preset("usv");
  c.ranges_m.minimum = 30.0;
  ApplyConfig(json::parse(R"({"ranges_m": {"near_miss": 12}})"), &c);
  EXPECT_EQ(c.ranges_m.minimum, 30.0);
  EXPECT_EQ(c.ranges_m.near_miss, 12.0);
  EXPECT_EQ(c.ranges_m.preferred, 50.0);
}

TEST(Config, ToJsonRoundTrips) {
  // Confirms LoadConfig(ToJson(c)) reproduces the same JSON, for both presets and an override.
  EvalConfig custom = LoadConfig(json::parse(R"({"preset": "usv", "ranges_m": {"minimum": 30},
      "safety": {"function": "reward", "pose_max_pct": 20},
      "encounter": {"vessel_types": ["usv", "cargo"]}, "head_on": {"pose_steering_deg": 12.5}})"));
  for (const EvalConfig& c : {Preset("ship"), Preset("usv"), custom}) {
    SCOPED_TRACE(c.preset);
    const json j = ToJson(c);
    EXPECT_EQ(ToJson(LoadConfig(j)), j);
  }
  const json j = ToJson(custom);
  EXPECT_EQ(j.at("preset"), "usv");
  EXPECT_EQ(j.at("ranges_m").at("minimum"), 30.0);
  EXPECT_EQ(j.at("ranges_m").at("preferred"), 50.0);
  EXPECT_EQ(j.at("safety").at("pose_max_pct"), 20.0);
  EXPECT_EQ(j.at("encounter").at("vessel_types"), json::parse(R"(["usv", "cargo"])"));
  for (const char* section : {"ranges_m", "encounter", "entry", "safety", "maneuver", "give_way",
                              "stand_on", "overtaking", "head_on", "crossing", "alerts"}) {
    EXPECT_TRUE(j.contains(section)) << section;
  }
}

TEST(Config, LoadConfigFileSyntaxErrorReportsLineAndColumn) {
  // Confirms a JSON syntax error in a file is config.100 naming file:line:col.
  // The trailing comma makes the '}' on line 4 ("  }") unexpected: line 4, column 3.
  const std::string path =
      WriteTemp("syntax.json", "{\n  \"ranges_m\": {\n    \"minimum\": 900,\n  }\n}\n");
  const Caught e = CatchError([&] { LoadConfigFile(path); });
  EXPECT_EQ(e.id, "roadtest.config.100");
  EXPECT_TRUE(e.what.starts_with("[roadtest.config.100] " + path + ":4:3: not valid JSON ("))
      << e.what;
  std::filesystem::remove(path);
}

TEST(Config, LoadConfigFileMissingFile) {
  // Confirms an unreadable file is config.100 naming the path.
  const std::string path = ::testing::TempDir() + "roadtest_config_test_does_not_exist.json";
  EXPECT_EQ(CatchError([&] { LoadConfigFile(path); }).what,
            "[roadtest.config.100] " + path + ": cannot open the configuration file");
}

TEST(Config, LoadConfigFileValidationNamesTheFile) {
  // Confirms errors found after parsing carry the file name as the source.
  const std::string path = WriteTemp("bad_key.json", R"({"ranges_m": {"bogus": 2}})");
  EXPECT_EQ(CatchError([&] { LoadConfigFile(path); }).what,
            "[roadtest.config.101] " + path + ": unknown key ranges_m.bogus (value 2)");
  std::filesystem::remove(path);
}

TEST(Config, LoadConfigFilePresetOverride) {
  // Confirms --preset selects the preset under a file that names none, and contradicts loudly.
  const std::string path = WriteTemp("override.json", R"({"ranges_m": {"minimum": 30}})");
  const EvalConfig c = LoadConfigFile(path, "usv");
  EXPECT_EQ(c.preset, "usv");
  EXPECT_EQ(c.ranges_m.minimum, 30.0);
  EXPECT_EQ(c.ranges_m.preferred, 50.0);
  std::filesystem::remove(path);

  const std::string ship = WriteTemp("ship.json", R"({"preset": "ship"})");
  EXPECT_EQ(CatchError([&] { LoadConfigFile(ship, "usv"); }).id, "roadtest.config.110");
  std::filesystem::remove(ship);
}

TEST(Config, DeeplyNestedFileIsConfig111NotACrash) {
  // Confirms 100,000 nested arrays (a stack overflow before the depth limit)
  // are rejected at the 65th '[' (common::kMaxJsonDepth = 64).
  const std::string path =
      WriteTemp("deep.json", std::string(100000, '[') + std::string(100000, ']'));
  EXPECT_EQ(CatchError([&] { LoadConfigFile(path); }).what,
            "[roadtest.config.111] " + path + ":1:65: JSON nested deeper than 64 arrays/objects");
  std::filesystem::remove(path);
}

TEST(Config, DuplicateKeyIsConfig112) {
  // Confirms a repeated key is an error naming file:line:column (its closing
  // quote: column 39) and the key path, instead of the last value winning.
  const std::string path =
      WriteTemp("dup.json", "{\"ranges_m\": {\"minimum\": 900, \"minimum\": 800}}");
  EXPECT_EQ(CatchError([&] { LoadConfigFile(path); }).what,
            "[roadtest.config.112] " + path + ":1:39: duplicate key ranges_m.minimum");
  std::filesystem::remove(path);
}

TEST(Config, MaxTimeSpanIsAKeyAndMustBePositive) {
  // Confirms encounter.max_time_span_s defaults to 30 days (2592000 s), is
  // read and written, and must be > 0 (config.106).
  EXPECT_EQ(Preset("ship").encounter.max_time_span_s, 2592000.0);
  EXPECT_EQ(Preset("usv").encounter.max_time_span_s, 2592000.0);
  EXPECT_EQ(ToJson(Preset("ship"))["encounter"]["max_time_span_s"], 2592000.0);
  EXPECT_EQ(LoadConfig(json{{"encounter", {{"max_time_span_s", 60}}}}).encounter.max_time_span_s,
            60.0);
  EXPECT_EQ(LoadError(json{{"encounter", {{"max_time_span_s", 0}}}}).what,
            "[roadtest.config.106] config: encounter.max_time_span_s = 0 must be > 0");
}

}  // namespace
}  // namespace roadtest::evaluator
