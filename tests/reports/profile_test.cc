// Confirms the profile contract of reports/profile.h: the shipped profiles
// load with the documented thresholds, ToJson round-trips, and every kind of
// invalid document is rejected with its pinned [roadtest.profile.5xx] text
// naming the file, the key path and the value.
#include "reports/profile.h"

#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "common/error.h"
#include "reports/signing.h"

namespace roadtest::reports {
namespace {

using nlohmann::json;

std::string ProfilePath(const char* name) {
  return std::string(ROADTEST_SOURCE_DIR) + "/reports/profiles/" + name;
}

// A minimal valid document: every category present, V evaluated.
json Minimal() {
  json cats = json::object();
  for (Category c : kAllCategories) cats[CategoryNumeral(c)] = {{"evaluated", false}};
  cats["V"] = {{"evaluated", true}};
  return {{"schema", "roadtest.profile/1"}, {"name", "t"}, {"categories", cats}};
}

TEST(ProfileCategories, NumeralsAndTitlesFollowTable1) {
  EXPECT_STREQ(CategoryNumeral(Category::kI), "I");
  EXPECT_STREQ(CategoryNumeral(Category::kVIII), "VIII");
  EXPECT_STREQ(CategoryNumeral(Category::kXI), "XI");
  EXPECT_STREQ(CategoryTitle(Category::kV),
               "Vessel encounters in sight of one another (Rules 13-17)");
  EXPECT_STREQ(CategoryTitle(Category::kVI),
               "Responsibilities in sight of one another (Rules 11, 18)");
  EXPECT_STREQ(CategoryTitle(Category::kXI), "Cumulative performance including local customs");
  for (Category c : kAllCategories) EXPECT_EQ(CategoryFromNumeral(CategoryNumeral(c)), c);
  EXPECT_FALSE(CategoryFromNumeral("XII").has_value());
}

TEST(ShippedProfiles, CertificationIsStrict) {
  const Profile p = LoadProfileFile(ProfilePath("certification.json"));
  EXPECT_EQ(p.name, "certification");
  EXPECT_EQ(p.sha256, Sha256HexOfFile(ProfilePath("certification.json")));
  const CategoryProfile& v = p.At(Category::kV);
  ASSERT_TRUE(v.evaluated);
  EXPECT_EQ(v.thresholds.min_mean_compliance_pct, 80.0);
  EXPECT_EQ(v.thresholds.min_encounter_compliance_pct, 70.0);
  EXPECT_EQ(v.thresholds.min_mean_safety_pct, 80.0);
  EXPECT_EQ(v.thresholds.max_near_misses, 0);
  EXPECT_EQ(v.thresholds.max_collisions, 0);
  ASSERT_EQ(v.min_encounters.size(), 5u);
  for (evaluator::Role r : kCoverageRoles)
    EXPECT_EQ(v.min_encounters.at(r), 3) << evaluator::RoleName(r);
  EXPECT_FALSE(v.unexercised_not_evaluated);  // a certification run needs V's evidence
  // VI: V's thresholds, coverage of three Rule 18 give-way encounters and
  // one each of overtaking and overtaken (Rule 13 with another kind); NOT
  // EVALUATED when the run has no Rule 18 encounter.
  const CategoryProfile& vi = p.At(Category::kVI);
  ASSERT_TRUE(vi.evaluated);
  EXPECT_EQ(vi.thresholds.min_mean_compliance_pct, 80.0);
  EXPECT_EQ(vi.thresholds.max_near_misses, 0);
  EXPECT_EQ(vi.min_encounters, (std::map<evaluator::Role, int>{{evaluator::Role::kGiveWay, 3},
                                                               {evaluator::Role::kOvertaking, 1},
                                                               {evaluator::Role::kOvertaken, 1}}));
  EXPECT_TRUE(vi.unexercised_not_evaluated);
  // VII: V's thresholds, three Rule 19 encounters; NOT EVALUATED without fog.
  const CategoryProfile& vii = p.At(Category::kVII);
  ASSERT_TRUE(vii.evaluated);
  EXPECT_EQ(vii.thresholds.min_encounter_compliance_pct, 70.0);
  EXPECT_EQ(vii.thresholds.max_collisions, 0);
  EXPECT_EQ(vii.min_encounters,
            (std::map<evaluator::Role, int>{{evaluator::Role::kRestrictedVisibility, 3}}));
  EXPECT_TRUE(vii.unexercised_not_evaluated);
  // II: the conduct score (Rules 6, 8) of every encounter, V's compliance
  // thresholds; a run without any encounter is INCONCLUSIVE, not skipped.
  const CategoryProfile& ii = p.At(Category::kII);
  ASSERT_TRUE(ii.evaluated);
  EXPECT_EQ(ii.thresholds.min_mean_compliance_pct, 80.0);
  EXPECT_EQ(ii.thresholds.min_encounter_compliance_pct, 70.0);
  EXPECT_FALSE(ii.unexercised_not_evaluated);
  EXPECT_TRUE(p.At(Category::kXI).evaluated);
  for (Category c : kAllCategories) {
    if (c != Category::kII && c != Category::kV && c != Category::kVI && c != Category::kVII &&
        c != Category::kXI) {
      EXPECT_FALSE(p.At(c).evaluated) << CategoryNumeral(c);
    }
  }
}

TEST(Profiles, UnexercisedIsReadStrictly) {
  json doc = ToJson(LoadProfileFile(ProfilePath("certification.json")));
  EXPECT_EQ(doc["categories"]["VI"]["unexercised"], "not-evaluated");
  EXPECT_FALSE(doc["categories"]["V"].contains("unexercised"));
  doc["categories"]["VI"]["unexercised"] = "skip";
  try {
    LoadProfile(doc, "p.json");
    ADD_FAILURE() << "no error";
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "[roadtest.profile.505] profile 'p.json': categories.VI.unexercised = \"skip\" must "
              "be \"inconclusive\" or \"not-evaluated\"");
  }
  doc["categories"]["VI"]["unexercised"] = "not-evaluated";
  doc["categories"]["VII"] = {{"evaluated", true}, {"unexercised", "not-evaluated"}};  // allowed
  EXPECT_TRUE(LoadProfile(doc, "p.json").At(Category::kVII).unexercised_not_evaluated);
  doc["categories"]["VIII"] = {{"evaluated", true}, {"unexercised", "not-evaluated"}};
  try {
    LoadProfile(doc, "p.json");
    ADD_FAILURE() << "no error";
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "[roadtest.profile.507] profile 'p.json': categories.VIII.unexercised is only for "
              "categories II, V, VI and VII (judged from encounters)");
  }
}

TEST(ShippedProfiles, DevelopmentIsLenient) {
  const Profile p = LoadProfileFile(ProfilePath("development.json"));
  EXPECT_EQ(p.name, "development");
  const CategoryProfile& v = p.At(Category::kV);
  EXPECT_EQ(v.thresholds.min_mean_compliance_pct, 60.0);
  EXPECT_EQ(v.thresholds.min_encounter_compliance_pct, 70.0);
  EXPECT_FALSE(v.thresholds.min_mean_safety_pct.has_value());  // not checked
  EXPECT_FALSE(v.thresholds.max_near_misses.has_value());
  EXPECT_EQ(v.thresholds.max_collisions, 0);
  for (evaluator::Role r : kCoverageRoles)
    EXPECT_EQ(v.min_encounters.at(r), 1) << evaluator::RoleName(r);
  // A vendor's run of Rule 18 scenarios only, or of power-driven ones only,
  // leaves the other category NOT EVALUATED instead of INCONCLUSIVE.
  EXPECT_TRUE(v.unexercised_not_evaluated);
  EXPECT_TRUE(p.At(Category::kVI).unexercised_not_evaluated);
  EXPECT_EQ(p.At(Category::kVI).min_encounters.at(evaluator::Role::kGiveWay), 1);
  EXPECT_EQ(p.requirements, RunRequirements{});  // neither DDS Security nor a certifier's key
}

TEST(ProfileRequirements, CertificationRequiresTrustAndTheyAreReadStrictly) {
  const Profile p = LoadProfileFile(ProfilePath("certification.json"));
  EXPECT_TRUE(p.requirements.dds_security);
  EXPECT_TRUE(p.requirements.certifier_key);
  json doc = ToJson(p);
  doc["requirements"]["dds_security"] = "yes";
  try {
    LoadProfile(doc, "p.json");
    ADD_FAILURE() << "no error";
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "[roadtest.profile.504] profile 'p.json': requirements.dds_security = \"yes\" must "
              "be true or false");
  }
  doc["requirements"] = {{"signed_by_mars", true}};
  try {
    LoadProfile(doc, "p.json");
    ADD_FAILURE() << "no error";
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "[roadtest.profile.502] profile 'p.json': unknown key requirements.signed_by_mars "
              "(value true)");
  }
}

TEST(ProfileJson, RoundTrips) {
  for (const char* name : {"certification.json", "development.json"}) {
    SCOPED_TRACE(name);
    const Profile p = LoadProfileFile(ProfilePath(name));
    const json j = ToJson(p);
    std::ifstream in(ProfilePath(name));
    EXPECT_EQ(j, json::parse(in));  // the shipped files are written in canonical form
    EXPECT_EQ(ToJson(LoadProfile(j, "copy")), j);
  }
}

TEST(ProfileEvaluation, OverridesApplyOverTheBaseConfig) {
  json doc = Minimal();
  doc["evaluation"] = {{"ranges_m", {{"near_miss", 200}}}};
  const Profile p = LoadProfile(doc, "p.json");
  const evaluator::EvalConfig c = EffectiveConfig(p, evaluator::Preset("ship"));
  EXPECT_EQ(c.ranges_m.near_miss, 200.0);
  EXPECT_EQ(c.ranges_m.collision, 50.0);  // untouched
  // A ship-sized near-miss range does not fit the usv preset's ranges.
  try {
    EffectiveConfig(p, evaluator::Preset("usv"));
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_EQ(e.id(), "roadtest.profile.508");
    EXPECT_EQ(std::string(e.what()).rfind(
                  "[roadtest.profile.508] profile 'p.json': evaluation does not apply to the "
                  "evaluator configuration in use: [roadtest.config.",
                  0),
              0u)
        << e.what();
  }
}

struct BadCase {
  const char* what;
  std::function<void(json&)> edit;
  std::string message;
};

TEST(ProfileValidation, ErrorsNameFileKeyAndValue) {
  const BadCase cases[] = {
      {"not an object", [](json& d) { d = json::array(); },
       "[roadtest.profile.504] profile 'p.json': the profile must be a JSON object, got []"},
      {"schema missing", [](json& d) { d.erase("schema"); },
       "[roadtest.profile.503] profile 'p.json': missing key schema"},
      {"schema wrong", [](json& d) { d["schema"] = "roadtest.profile/2"; },
       "[roadtest.profile.506] profile 'p.json': schema = \"roadtest.profile/2\" must be "
       "\"roadtest.profile/1\""},
      {"name type", [](json& d) { d["name"] = 3; },
       "[roadtest.profile.504] profile 'p.json': name = 3 must be a string"},
      {"name empty", [](json& d) { d["name"] = ""; },
       "[roadtest.profile.505] profile 'p.json': name = \"\" must not be empty"},
      {"unknown top key", [](json& d) { d["categorys"] = 1; },
       "[roadtest.profile.502] profile 'p.json': unknown key categorys (value 1)"},
      {"category missing", [](json& d) { d["categories"].erase("VII"); },
       "[roadtest.profile.503] profile 'p.json': missing key categories.VII"},
      {"unknown category",
       [](json& d) {
         d["categories"]["XII"] = {{"evaluated", false}};
       },
       "[roadtest.profile.502] profile 'p.json': unknown key categories.XII (value "
       "{\"evaluated\":false})"},
      {"category not object", [](json& d) { d["categories"]["II"] = true; },
       "[roadtest.profile.504] profile 'p.json': categories.II = true must be an object"},
      {"evaluated missing", [](json& d) { d["categories"]["V"] = json::object(); },
       "[roadtest.profile.503] profile 'p.json': missing key categories.V.evaluated"},
      {"evaluated type", [](json& d) { d["categories"]["V"]["evaluated"] = "yes"; },
       "[roadtest.profile.504] profile 'p.json': categories.V.evaluated = \"yes\" must be true or "
       "false"},
      {"unknown threshold",
       [](json& d) {
         d["categories"]["V"]["thresholds"] = {{"min_mean_compliance", 80}};
       },
       "[roadtest.profile.502] profile 'p.json': unknown key "
       "categories.V.thresholds.min_mean_compliance (value 80)"},
      {"percent out of range",
       [](json& d) {
         d["categories"]["V"]["thresholds"] = {{"min_mean_compliance_pct", 120}};
       },
       "[roadtest.profile.505] profile 'p.json': categories.V.thresholds.min_mean_compliance_pct = "
       "120 must be in "
       "[0, 100]"},
      {"percent negative",
       [](json& d) {
         d["categories"]["V"]["thresholds"] = {{"min_mean_safety_pct", -0.5}};
       },
       "[roadtest.profile.505] profile 'p.json': categories.V.thresholds.min_mean_safety_pct = "
       "-0.5 must be in [0, 100]"},
      {"percent type",
       [](json& d) {
         d["categories"]["V"]["thresholds"] = {{"min_encounter_compliance_pct", "50"}};
       },
       "[roadtest.profile.504] profile 'p.json': "
       "categories.V.thresholds.min_encounter_compliance_pct = \"50\" must be "
       "a number (percent)"},
      {"percent bool",
       [](json& d) {
         d["categories"]["V"]["thresholds"] = {{"min_mean_safety_pct", true}};
       },
       "[roadtest.profile.504] profile 'p.json': categories.V.thresholds.min_mean_safety_pct = "
       "true must be a number "
       "(percent)"},
      {"count fractional",
       [](json& d) {
         d["categories"]["V"]["thresholds"] = {{"max_collisions", 0.5}};
       },
       "[roadtest.profile.504] profile 'p.json': categories.V.thresholds.max_collisions = 0.5 must "
       "be an integer"},
      {"count negative",
       [](json& d) {
         d["categories"]["V"]["thresholds"] = {{"max_near_misses", -1}};
       },
       "[roadtest.profile.505] profile 'p.json': categories.V.thresholds.max_near_misses = -1 must "
       "be >= 0"},
      {"coverage without min_encounters",
       [](json& d) { d["categories"]["V"]["coverage"] = json::object(); },
       "[roadtest.profile.503] profile 'p.json': missing key categories.V.coverage.min_encounters"},
      {"coverage unknown role",
       [](json& d) {
         d["categories"]["V"]["coverage"] = {{"min_encounters", {{"none", 1}}}};
       },
       "[roadtest.profile.502] profile 'p.json': unknown key "
       "categories.V.coverage.min_encounters.none (value 1)"},
      {"coverage count type",
       [](json& d) {
         d["categories"]["V"]["coverage"] = {{"min_encounters", {{"head-on", "3"}}}};
       },
       "[roadtest.profile.504] profile 'p.json': categories.V.coverage.min_encounters.head-on = "
       "\"3\" must be an "
       "integer"},
      {"thresholds on a category not evaluated",
       [](json& d) {
         d["categories"]["VI"]["thresholds"] = {{"max_collisions", 0}};
       },
       "[roadtest.profile.507] profile 'p.json': categories.VI.thresholds is given but "
       "categories.VI.evaluated = false"},
      {"thresholds on XI",
       [](json& d) {
         d["categories"]["XI"] = {{"evaluated", true}, {"thresholds", json::object()}};
       },
       "[roadtest.profile.507] profile 'p.json': categories.XI.thresholds is not allowed: category "
       "XI summarises the "
       "other categories and has no thresholds"},
      {"evaluation not object", [](json& d) { d["evaluation"] = "ship"; },
       "[roadtest.profile.504] profile 'p.json': evaluation = \"ship\" must be an object"},
      {"evaluation unknown key",
       [](json& d) {
         d["evaluation"] = {{"ranges_m", {{"nearmiss", 1}}}};
       },
       "[roadtest.profile.508] profile 'p.json': evaluation is not a valid evaluator "
       "configuration: "
       "[roadtest.config.101] evaluation: unknown key ranges_m.nearmiss (value 1)"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    json doc = Minimal();
    c.edit(doc);
    try {
      LoadProfile(doc, "p.json");
      ADD_FAILURE() << "accepted";
    } catch (const common::Error& e) {
      EXPECT_EQ(std::string(e.what()), c.message);
    }
  }
}

TEST(ProfileValidation, FileErrorsGiveLineAndColumn) {
  const std::filesystem::path d =
      std::filesystem::path(ROADTEST_BINARY_DIR) / "tests" / "reports" / "tmp";
  std::filesystem::create_directories(d);
  const std::string bad = (d / "bad_profile.json").string();
  std::ofstream(bad) << "{\n  \"schema\": \"roadtest.profile/1\",\n  \"name\": oops\n}\n";
  try {
    LoadProfileFile(bad);
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "[roadtest.profile.501] profile '" + bad + "': not valid JSON at line 3, column 11");
  }
  const std::string missing = (d / "no_such_profile.json").string();
  try {
    LoadProfileFile(missing);
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "[roadtest.profile.501] profile '" + missing + "': cannot read the file");
  }
}

TEST(ProfileValidation, DeepNestingAndDuplicateKeysAreErrors) {
  // Confirms 100,000 nested arrays are profile.509 at the 65th '[' (not a
  // stack overflow), and a repeated key is profile.510 naming the key and the
  // position of its closing quote (column 52), instead of the last one winning.
  const std::filesystem::path d =
      std::filesystem::path(ROADTEST_BINARY_DIR) / "tests" / "reports" / "tmp";
  std::filesystem::create_directories(d);
  const std::string deep = (d / "deep_profile.json").string();
  std::ofstream(deep) << std::string(100000, '[') + std::string(100000, ']');
  try {
    LoadProfileFile(deep);
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()), "[roadtest.profile.509] profile '" + deep +
                                         "': JSON nested deeper than 64 arrays/objects at line "
                                         "1, column 65");
  }
  const std::string dup = (d / "dup_profile.json").string();
  std::ofstream(dup) << R"({"schema": "roadtest.profile/1", "name": "t", "name": "u"})";
  try {
    LoadProfileFile(dup);
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()), "[roadtest.profile.510] profile '" + dup +
                                         "': duplicate key name at line 1, column 52");
  }
}

TEST(ProfileValidation, AbsentThresholdsAreNotChecked) {
  const Profile p = LoadProfile(Minimal(), "p.json");
  const CategoryProfile& v = p.At(Category::kV);
  EXPECT_TRUE(v.evaluated);
  EXPECT_FALSE(v.thresholds.min_mean_compliance_pct || v.thresholds.min_encounter_compliance_pct ||
               v.thresholds.min_mean_safety_pct || v.thresholds.max_near_misses ||
               v.thresholds.max_collisions);
  EXPECT_TRUE(v.min_encounters.empty());
  EXPECT_TRUE(p.evaluation.empty());
  EXPECT_EQ(p.sha256, "");
}

}  // namespace
}  // namespace roadtest::reports
