// Rule 18 in suites (docs/scenarios.md, "Kinds of vessel"): a contact's
// `kind` and `nav_status`, their errors, what the proctor sends for them, the
// DNV import of navStatus, and that scenarios/responsibilities.json produces
// the roles it intends where Rules 14 and 15 alone would give other ones.
#include <gtest/gtest.h>

#include "common/error.h"
#include "proctor/scenario.h"
#include "proctor/scenario_check.h"
#include "proctor/traffic_situation.h"

namespace roadtest::proctor {
namespace {

using evaluator::Role;
using evaluator::VesselKind;
using nlohmann::json;

// VUT (0, 0) heading 000 at 2 m/s; the contact meets it with CPA 0 after
// 200 s on course 090 (crossing from the port bow, 45 deg off the bow).
json Crossing(const json& extra) {
  json c = {{"id", "c1"},
            {"placement", {{"cpa_m", 0}, {"tcpa_s", 200}, {"relative_course_deg", 90}}}};
  c.update(extra);
  return {{"schema", "roadtest.suite/1"},
          {"name", "t"},
          {"evaluation", {{"preset", "usv"}}},
          {"scenarios",
           {{{"id", "s1"}, {"vessel", {{"start", {{"speed_mps", 2}}}}}, {"contacts", {c}}}}}};
}

std::string ErrorOf(const json& doc) {
  try {
    ParseSuite(doc, "suite.json");
  } catch (const common::Error& e) {
    return e.what();
  }
  return "no error";
}

ContactSpec ContactOf(const json& extra) {
  return ParseSuite(Crossing(extra), "suite.json").scenarios.at(0).contacts.at(0);
}

TEST(KindsInSuites, KindNavStatusAndWhatTheProctorSends) {
  // No key: power-driven, under way using engine (status 0).
  ContactSpec c = ContactOf(json::object());
  EXPECT_EQ(c.kind, VesselKind::kPowerDriven);
  EXPECT_FALSE(c.nav_status.has_value());
  EXPECT_EQ(NavStatusOf(c), 0);
  // A kind alone: the status of that kind (fishing 7).
  c = ContactOf({{"kind", "fishing"}});
  EXPECT_EQ(c.kind, VesselKind::kFishing);
  EXPECT_EQ(NavStatusOf(c), 7);
  // A status alone, by name or number: the kind it declares.
  c = ContactOf({{"nav_status", "Restricted maneuverability"}});
  EXPECT_EQ(c.kind, VesselKind::kRestrictedManeuverability);
  EXPECT_EQ(NavStatusOf(c), 3);
  c = ContactOf({{"nav_status", 8}});
  EXPECT_EQ(c.kind, VesselKind::kSailing);
  // At anchor (1) declares a power-driven vessel; 15 (undefined) goes with
  // any kind, as an AIS set never configured.
  c = ContactOf({{"nav_status", 1}});
  EXPECT_EQ(c.kind, VesselKind::kPowerDriven);
  EXPECT_EQ(NavStatusOf(c), 1);
  c = ContactOf({{"nav_status", "Undefined (default)"}, {"kind", "not-under-command"}});
  EXPECT_EQ(c.kind, VesselKind::kNotUnderCommand);
  EXPECT_EQ(NavStatusOf(c), 15);
  // The dossier's static data and the expanded scenario carry both.
  EXPECT_EQ(ContactStaticJson(c)["kind"], "not-under-command");
  EXPECT_EQ(ContactStaticJson(c)["nav_status"], "Undefined (default)");
  const Suite s = ParseSuite(Crossing({{"kind", "sailing"}}), "suite.json");
  const json expanded = ScenarioToJson(s.scenarios[0]);
  EXPECT_EQ(expanded["contacts"][0]["kind"], "sailing");
}

TEST(KindsInSuites, BadKindsAndContradictionsAreErrors) {
  EXPECT_EQ(ErrorOf(Crossing({{"kind", "trawler"}})),
            "[roadtest.scenario.606] suite.json: scenario 's1': contacts[0].kind = \"trawler\" "
            "must be one of power-driven, sailing, fishing, restricted-maneuverability, "
            "not-under-command, constrained-by-draught");
  EXPECT_EQ(ErrorOf(Crossing({{"nav_status", 16}})),
            "[roadtest.scenario.606] suite.json: scenario 's1': contacts[0].nav_status = 16 must "
            "be an AIS navigational status, an integer 0-15, or its name (\"Under way using "
            "engine\", \"Engaged in fishing\", ...)");
  // 7.0 is a number, not an integer: JSON suites are written by hand or by
  // tools that keep integers (the track CSV accepts 7.0 for Python's floats).
  EXPECT_NE(ErrorOf(Crossing({{"nav_status", 7.0}})).find("nav_status = 7.0 must be"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Crossing({{"nav_status", "Fishing"}})).find("nav_status = \"Fishing\" must"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(Crossing({{"kind", "sailing"}, {"nav_status", 7}})),
            "[roadtest.scenario.607] suite.json: scenario 's1': contacts[0].kind = \"sailing\" "
            "contradicts contacts[0].nav_status = \"Engaged in fishing\", which declares fishing");
}

TEST(KindsInSuites, ScenarioCheckAppliesRule18) {
  // The same crossing from port: Rule 15 makes the VUT stand on toward a
  // power-driven vessel; toward a vessel engaged in fishing, Rule 18(a)(iii)
  // makes it keep out of the way.
  const evaluator::EvalConfig cfg = evaluator::Preset("usv");
  Suite s = ParseSuite(Crossing(json::object()), "suite.json");
  EXPECT_EQ(CheckScenario(s.scenarios[0], cfg).at(0).role, Role::kCrossingStandOn);
  s = ParseSuite(Crossing({{"kind", "fishing"}, {"intended_role", "give-way"}}), "suite.json");
  const ContactCheck check = CheckScenario(s.scenarios[0], cfg).at(0);
  EXPECT_EQ(check.role, Role::kGiveWay);
  EXPECT_TRUE(check.ok());
}

// Each shipped Rule 18 scenario: the role intended, the role Rules 13-15
// alone would give (the contact taken for power-driven), both by hand from
// the geometry: crossing from port = stand-on, reciprocal = head-on, from
// astern = overtaking / overtaken (Rule 13 stays above Rule 18).
TEST(ShippedSuites, ResponsibilitiesProduceRule18RolesWhereRule15WouldNot) {
  const Suite suite =
      LoadSuiteFile(std::string(ROADTEST_SOURCE_DIR) + "/scenarios/responsibilities.json");
  struct Want {
    const char* prefix;
    VesselKind kind;
    Role role;
    Role power_role;
  };
  const Want wants[] = {
      {"fishing-crossing-from-port", VesselKind::kFishing, Role::kGiveWay, Role::kCrossingStandOn},
      {"sailing-head-on", VesselKind::kSailing, Role::kGiveWay, Role::kHeadOn},
      {"ram-crossing-from-port", VesselKind::kRestrictedManeuverability, Role::kGiveWay,
       Role::kCrossingStandOn},
      {"nuc-crossing-from-port", VesselKind::kNotUnderCommand, Role::kGiveWay,
       Role::kCrossingStandOn},
      {"cbd-crossing-from-port", VesselKind::kConstrainedByDraught, Role::kGiveWay,
       Role::kCrossingStandOn},
      {"nuc-overtaken", VesselKind::kNotUnderCommand, Role::kOvertaking, Role::kOvertaking},
      {"sailing-overtaking", VesselKind::kSailing, Role::kOvertaken, Role::kOvertaken},
  };
  ASSERT_EQ(suite.scenarios.size(), 11u);  // 3 + 3 fishing and sailing courses, 5 single
  for (const Scenario& sc : suite.scenarios) {
    SCOPED_TRACE(sc.id);
    const Want* want = nullptr;
    for (const Want& w : wants)
      if (sc.id.rfind(w.prefix, 0) == 0) want = &w;
    ASSERT_NE(want, nullptr);
    ASSERT_EQ(sc.contacts.size(), 1u);
    EXPECT_EQ(sc.contacts[0].kind, want->kind);
    const ContactCheck check = CheckScenario(sc, suite.config).at(0);
    EXPECT_TRUE(check.ok());
    EXPECT_EQ(check.role, want->role);
    EXPECT_GT(check.range_m, suite.config.ranges_m.detect - 5.0) << "starts inside R_detect";
    Scenario power = sc;
    power.contacts[0].kind = VesselKind::kPowerDriven;
    EXPECT_EQ(CheckScenario(power, suite.config).at(0).role, want->power_role);
  }
}

TEST(ShippedSuites, DnvResponsibilitiesImportTheirNavStatus) {
  // The title codes describe the geometry between power-driven vessels:
  // CR-SO toward a vessel engaged in fishing and HO toward a vessel
  // restricted in her ability to manoeuvre become give-way duties; OT-SO
  // (a sailing target) and OT-GW (a NUC target) stay under Rule 13.
  const Suite suite =
      LoadSuiteFile(std::string(ROADTEST_SOURCE_DIR) + "/scenarios/dnv-responsibilities");
  ASSERT_EQ(suite.scenarios.size(), 4u);
  std::map<VesselKind, Role> got;
  for (const Scenario& sc : suite.scenarios) {
    ASSERT_EQ(sc.contacts.size(), 1u) << sc.id;
    ASSERT_TRUE(sc.contacts[0].intended_role.has_value()) << sc.id;
    got[sc.contacts[0].kind] = *sc.contacts[0].intended_role;
    for (const ContactCheck& c : CheckScenario(sc, suite.config))
      EXPECT_TRUE(c.ok()) << sc.id << ": " << evaluator::RoleName(c.role);
  }
  EXPECT_EQ(got,
            (std::map<VesselKind, Role>{{VesselKind::kFishing, Role::kGiveWay},
                                        {VesselKind::kSailing, Role::kOvertaken},
                                        {VesselKind::kRestrictedManeuverability, Role::kGiveWay},
                                        {VesselKind::kNotUnderCommand, Role::kOvertaking}}));
}

}  // namespace
}  // namespace roadtest::proctor
