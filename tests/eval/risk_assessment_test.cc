// Rule 7 as the vessel reports it (evaluator/risk_assessment.h): each item's
// arithmetic by hand, the role mapping, the assessment log's reader and its
// errors, and the configuration keys.
#include "evaluator/risk_assessment.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "evaluator/config.h"

namespace roadtest::evaluator {
namespace {

// A crossing give-way encounter of "own" with "tgt": rule entry at 100 s,
// CPA at 500 s. Ship preset: lag 60 s, so the report is due by 160 s.
EncounterResult Crossing() {
  EncounterResult e;
  e.vessel = "own";
  e.contact = "tgt";
  e.role = Role::kCrossingGiveWay;
  e.t_detect_s = 100.0;
  e.t_entry_s = 100.0;
  e.t_cpa_s = 500.0;
  return e;
}

RiskReport R(double t, bool risk, AssessedRole role, const char* contact = "tgt") {
  return {.vessel = "own", .contact = contact, .t_s = t, .risk = risk, .role = role};
}

double Score(const EncounterResult& e, const std::vector<RiskReport>& rs, Penalties* p) {
  return ScoreRiskAssessment(e, rs, Preset("ship"), p).value();
}

TEST(RiskAssessment, RolesInTheVesselsWords) {
  EXPECT_EQ(AssessedRoleOf(Role::kOvertaking), AssessedRole::kGiveWay);
  EXPECT_EQ(AssessedRoleOf(Role::kCrossingGiveWay), AssessedRole::kGiveWay);
  EXPECT_EQ(AssessedRoleOf(Role::kGiveWay), AssessedRole::kGiveWay);
  EXPECT_EQ(AssessedRoleOf(Role::kOvertaken), AssessedRole::kStandOn);
  EXPECT_EQ(AssessedRoleOf(Role::kCrossingStandOn), AssessedRole::kStandOn);
  EXPECT_EQ(AssessedRoleOf(Role::kStandOn), AssessedRole::kStandOn);
  EXPECT_EQ(AssessedRoleOf(Role::kHeadOn), AssessedRole::kHeadOn);
  EXPECT_EQ(AssessedRoleOf(Role::kRestrictedVisibility), AssessedRole::kRestrictedVisibility);
  EXPECT_EQ(AssessedRoleOf(Role::kNone), AssessedRole::kNone);
  EXPECT_EQ(std::string(AssessedRoleName(AssessedRole::kRestrictedVisibility)),
            "restricted-visibility");
}

TEST(RiskAssessment, InTimeWithTheRightRoleIsFull) {
  Penalties p;
  // Reported at 150 s <= due 160 s.
  EXPECT_DOUBLE_EQ(Score(Crossing(), {R(150, true, AssessedRole::kGiveWay)}, &p), 100.0);
  EXPECT_TRUE(p.empty());
  // Reported before the rule entry and still in force then: in time too.
  p.clear();
  EXPECT_DOUBLE_EQ(Score(Crossing(), {R(20, true, AssessedRole::kGiveWay)}, &p), 100.0);
  // ... but not when withdrawn before the entry and given again only late:
  // at 340 s, (340 - 160) / (500 - 160) = 0.5294 of 50 % = 26.47 %.
  p.clear();
  EXPECT_NEAR(Score(Crossing(),
                    {R(20, true, AssessedRole::kGiveWay), R(80, false, AssessedRole::kNone),
                     R(340, true, AssessedRole::kGiveWay)},
                    &p),
              100.0 * (1.0 - 0.5 * 180.0 / 340.0), 1e-9);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].id, "late-risk-7");
  EXPECT_NEAR(p[0].value, 50.0 * 180.0 / 340.0, 1e-9);
  // A report said and withdrawn within the window still counts as detected.
  p.clear();
  EXPECT_DOUBLE_EQ(
      Score(Crossing(), {R(120, true, AssessedRole::kGiveWay), R(155, false, AssessedRole::kNone)},
            &p),
      100.0);
}

TEST(RiskAssessment, LateMissedAndWrongRole) {
  Penalties p;
  // Late at 330 s: (330 - 160) / 340 = 0.5 of 50 % = 25 % -> 75.
  EXPECT_DOUBLE_EQ(Score(Crossing(), {R(330, true, AssessedRole::kGiveWay)}, &p), 75.0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].id, "late-risk-7");
  EXPECT_DOUBLE_EQ(p[0].value, 25.0);
  EXPECT_EQ(p[0].why,
            "risk of collision with tgt reported at t=330.0 s, 170.0 s after the rule entry "
            "t=100.0 s + lag 60 s = 160.0 s (CPA at t=500.0 s)");
  // Only "no risk", a report about another contact, and one after the CPA:
  // missed, 100 % -> 0.
  p.clear();
  EXPECT_DOUBLE_EQ(
      Score(Crossing(),
            {R(150, false, AssessedRole::kNone), R(150, true, AssessedRole::kGiveWay, "other"),
             R(510, true, AssessedRole::kGiveWay)},
            &p),
      0.0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].id, "missed-risk-7");
  // In time, but as the stand-on vessel: role-7 50 % -> 50.
  p.clear();
  EXPECT_DOUBLE_EQ(Score(Crossing(), {R(150, true, AssessedRole::kStandOn)}, &p), 50.0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].id, "role-7");
  EXPECT_EQ(p[0].why,
            "reported role stand-on toward tgt at t=150.0 s; the evaluator's is give-way "
            "(crossing-give-way)");
  // Late and in the wrong role: 75 % x 50 % = 37.5.
  p.clear();
  EXPECT_DOUBLE_EQ(Score(Crossing(), {R(330, true, AssessedRole::kHeadOn)}, &p), 37.5);
  EXPECT_EQ(p.size(), 2u);
}

TEST(RiskAssessment, DueNoLaterThanTheCpaAndNothingToJudgeWithoutARole) {
  // A short encounter: entry 71.2 s, CPA 75.5 s, usv lag 10 s -> due at the
  // CPA; the report at 71.5 s is in time although "no risk" follows at the CPA.
  EncounterResult e = Crossing();
  e.role = Role::kOvertaken;
  e.t_entry_s = 71.2;
  e.t_cpa_s = 75.5;
  Penalties p;
  EXPECT_DOUBLE_EQ(
      *ScoreRiskAssessment(
          e, {R(71.5, true, AssessedRole::kStandOn), R(75.5, false, AssessedRole::kNone)},
          Preset("usv"), &p),
      100.0);
  e.role = Role::kNone;
  EXPECT_FALSE(ScoreRiskAssessment(e, {}, Preset("usv"), &p).has_value());
}

TEST(RiskAssessment, ApplySortsByTimeAndTouchesOnlyTheVessel) {
  EncounterResult mine = Crossing();
  EncounterResult theirs = Crossing();
  theirs.vessel = "tgt";
  theirs.contact = "own";
  std::vector<EncounterResult> rs = {mine, theirs};
  // Out of order: the in-time report comes second in the list.
  ApplyRiskAssessments({R(400, false, AssessedRole::kNone), R(150, true, AssessedRole::kGiveWay)},
                       "own", Preset("ship"), &rs);
  EXPECT_DOUBLE_EQ(*rs[0].assessment_pct, 100.0);
  EXPECT_FALSE(rs[1].assessment_pct.has_value());
}

// A review found both: an assessment of the pair's first meeting must not
// stand for the second, and the role judged is the vessel's view at `due`.
TEST(RiskAssessment, AnEarlierMeetingsReportIsNoneOfThisOneAndTheRoleIsTheOneAtDue) {
  EncounterResult first = Crossing();  // entry 100, CPA 500
  first.t_end_s = 700.0;
  EncounterResult second = Crossing();
  second.meeting = 2;
  second.role = Role::kCrossingStandOn;
  second.t_detect_s = second.t_entry_s = 1000.0;
  second.t_cpa_s = 1400.0;
  second.t_end_s = 1600.0;
  std::vector<EncounterResult> rs = {first, second};
  // Meeting 1: give-way at 150 (never withdrawn); meeting 2: stand-on at 1005 (<= due 1060).
  ApplyRiskAssessments(
      {R(150, true, AssessedRole::kGiveWay), R(1005, true, AssessedRole::kStandOn)}, "own",
      Preset("ship"), &rs);
  EXPECT_DOUBLE_EQ(*rs[0].assessment_pct, 100.0);
  EXPECT_DOUBLE_EQ(*rs[1].assessment_pct, 100.0) << rs[1].assessment_penalties[0].why;
  // Nothing new for meeting 2: the give-way of meeting 1 does not carry over.
  rs = {first, second};
  ApplyRiskAssessments({R(150, true, AssessedRole::kGiveWay)}, "own", Preset("ship"), &rs);
  ASSERT_EQ(rs[1].assessment_penalties.size(), 1u);
  EXPECT_EQ(rs[1].assessment_penalties[0].id, "missed-risk-7");
  // Within one meeting: risk without a role before the entry, then give-way
  // at 105 (entry 100): the view at due is give-way, no role-7.
  Penalties p;
  EXPECT_DOUBLE_EQ(
      Score(Crossing(), {R(50, true, AssessedRole::kNone), R(105, true, AssessedRole::kGiveWay)},
            &p),
      100.0);
  EXPECT_TRUE(p.empty());
}

TEST(RiskAssessment, LogRoundTripsAndBadRowsAreNamed) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "rt-risk-log";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.assessments.csv").string();
  {
    std::ofstream f(path);
    f << kRiskReportsCsvHeader << "\n"
      << RiskReportCsvRow(R(12.5, true, AssessedRole::kGiveWay))
      << RiskReportCsvRow(R(0.1 + 0.2, false, AssessedRole::kNone));
  }
  const std::vector<RiskReport> back = LoadRiskReportsCsv(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].t_s, 12.5);
  EXPECT_TRUE(back[0].risk);
  EXPECT_EQ(back[0].role, AssessedRole::kGiveWay);
  EXPECT_EQ(back[1].t_s, 0.1 + 0.2);  // every digit written
  EXPECT_TRUE(LoadRiskReportsCsv((dir / "none.csv").string()).empty());
  {
    std::ofstream crlf(path, std::ios::binary);
    crlf << kRiskReportsCsvHeader << "\r\n1.5,own,tgt,true,stand-on\r\n";
  }
  ASSERT_EQ(LoadRiskReportsCsv(path).size(), 1u);  // CRLF is read as LF
  EXPECT_EQ(LoadRiskReportsCsv(path)[0].role, AssessedRole::kStandOn);
  auto error_of = [&](const std::string& body) {
    std::ofstream(path) << body;
    try {
      LoadRiskReportsCsv(path);
    } catch (const common::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string h = std::string(kRiskReportsCsvHeader) + "\n";
  EXPECT_EQ(error_of(""), "[roadtest.input.236] " + path +
                              ": empty or unreadable; expected the header "
                              "'t_s,vessel,contact,risk,role'");
  EXPECT_EQ(error_of(h + "1,own,tgt,tr\x01ue,none\n"),
            "[roadtest.input.236] " + path + ":2: field 'risk' = 'tr\\x01ue' is not true or false");
  EXPECT_EQ(error_of("t,vessel\n"), "[roadtest.input.236] " + path +
                                        ":1: header 't,vessel' is not 't_s,vessel,contact,risk,"
                                        "role'");
  EXPECT_EQ(error_of(h + "-1,own,tgt,true,give-way\n"),
            "[roadtest.input.236] " + path + ":2: field 't_s' = '-1' is not a finite number >= 0");
  EXPECT_EQ(error_of(h + "1,own,tgt,yes,give-way\n"),
            "[roadtest.input.236] " + path + ":2: field 'risk' = 'yes' is not true or false");
  EXPECT_EQ(error_of(h + "1,own,tgt,true,keep-clear\n"),
            "[roadtest.input.236] " + path +
                ":2: field 'role' = 'keep-clear' is not a role (none, give-way, stand-on, "
                "head-on, restricted-visibility)");
  EXPECT_EQ(error_of(h + "1,own,,true,none\n"),
            "[roadtest.input.236] " + path + ":2: field 'contact' = '' is not an id");
  EXPECT_EQ(
      error_of(h + "1,own,tgt\n"),
      "[roadtest.input.236] " + path + ":2: 3 fields; expected 5 (t_s,vessel,contact,risk,role)");
}

TEST(RiskAssessment, ConfigKeysAndPresets) {
  EXPECT_DOUBLE_EQ(Preset("ship").risk_assessment.lag_s, 60.0);
  EXPECT_DOUBLE_EQ(Preset("usv").risk_assessment.lag_s, 10.0);
  const EvalConfig c = LoadConfig(
      nlohmann::json::parse(R"({"risk_assessment": {"lag_s": 30, "role_penalty_pct": 25}})"),
      "t.json");
  EXPECT_DOUBLE_EQ(c.risk_assessment.lag_s, 30.0);
  EXPECT_DOUBLE_EQ(c.risk_assessment.role_penalty_pct, 25.0);
  try {
    LoadConfig(nlohmann::json::parse(R"({"risk_assessment": {"missed_penalty_pct": 120}})"),
               "t.json");
    FAIL() << "a penalty above 100 % was accepted";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("risk_assessment.missed_penalty_pct"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace roadtest::evaluator
