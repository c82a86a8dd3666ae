// Rule 19, restricted visibility (Table 1 category VII): the role, the
// configuration, the penalty arithmetic of each clause, and whole encounters
// measured from tracks (docs/scoring.md 8.9).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "evaluator/config.h"
#include "evaluator/encounter.h"
#include "evaluator/evaluation.h"
#include "evaluator/rules.h"
#include "tests/eval/synthetic.h"

namespace roadtest::evaluator {
namespace {

using testing::At;
using testing::Order;
using testing::Script;
using testing::Simulate;

EvalConfig Fog(double visibility_m) {
  EvalConfig c = Preset("ship");
  c.restricted_visibility.visibility_m = visibility_m;
  return c;
}

const Penalty* Find(const Penalties& ps, const std::string& id) {
  for (const Penalty& p : ps)
    if (p.id == id) return &p;
  return nullptr;
}

// --- Configuration ----------------------------------------------------------

TEST(Rule19Config, SafeSpeedStopsWithinHalfTheVisibility) {
  EvalConfig c = Fog(1852.0);
  // v^2 / (2 * 0.02) = 1852 / 2  ->  v = sqrt(0.02 * 1852) = sqrt(37.04) = 6.086 m/s.
  EXPECT_NEAR(c.restricted_visibility.SafeSpeedMps(), 6.086, 1e-3);
  c.restricted_visibility.safe_speed_mps = 3.0;  // a configured limit wins
  EXPECT_EQ(c.restricted_visibility.SafeSpeedMps(), 3.0);
  EXPECT_EQ(Fog(0.0).restricted_visibility.SafeSpeedMps(), 0.0);  // not restricted
  // The usv preset brakes harder: sqrt(0.1 * 160) = 4 m/s.
  EvalConfig u = Preset("usv");
  u.restricted_visibility.visibility_m = 160.0;
  EXPECT_NEAR(u.restricted_visibility.SafeSpeedMps(), 4.0, 1e-12);
}

TEST(Rule19Config, ReadStrictlyWithErrorsNamingTheKey) {
  const EvalConfig c = LoadConfig(nlohmann::json::parse(
      R"({"restricted_visibility": {"visibility_m": 1000, "bare_steerage_mps": 1.0}})"));
  EXPECT_EQ(c.restricted_visibility.visibility_m, 1000.0);
  EXPECT_EQ(c.restricted_visibility.bare_steerage_mps, 1.0);
  EXPECT_EQ(ToJson(c)["restricted_visibility"]["fog_signal_interval_s"], 120.0);
  try {
    (void)LoadConfig(nlohmann::json::parse(R"({"restricted_visibility": {"visibility_m": -5}})"),
                     "fog.json");
    FAIL() << "negative visibility accepted";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("fog.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("restricted_visibility.visibility_m = -5"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)LoadConfig(
                   nlohmann::json::parse(R"({"restricted_visibility": {"stop_decel_mps2": 0}})")),
               common::Error);
  EXPECT_THROW((void)LoadConfig(nlohmann::json::parse(R"({"restricted_visibility": {"fog": 1}})")),
               common::Error);
  for (const char* bad :
       {R"({"fog_signal_interval_s": 0})", R"({"bare_steerage_mps": -1})",
        R"({"safe_speed_mps": -2})", R"({"turn_toward_penalty_pct": 101})",
        R"({"safe_speed_full_at_ratio": 1})", R"({"safe_speed_mps": 1, "bare_steerage_mps": 1})"}) {
    nlohmann::json doc = {{"restricted_visibility", nlohmann::json::parse(bad)}};
    EXPECT_THROW((void)LoadConfig(doc), common::Error) << bad;
  }
  try {
    (void)LoadConfig(nlohmann::json::parse(
        R"({"restricted_visibility": {"safe_speed_mps": 1, "bare_steerage_mps": 1.5}})"));
    FAIL() << "bare steerage above the safe speed accepted";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("restricted_visibility.bare_steerage_mps = 1.5 must be < "
                                         "restricted_visibility.safe_speed_mps = 1"),
              std::string::npos)
        << e.what();
  }
}

TEST(Rule19, FogSignalsCarryAsAnnexIIISays) {
  EXPECT_EQ(FogSignalAudibleRangeM(250.0), 3704.0);  // 2 nmi
  EXPECT_EQ(FogSignalAudibleRangeM(200.0), 3704.0);
  EXPECT_EQ(FogSignalAudibleRangeM(100.0), 2778.0);  // 1.5 nmi
  EXPECT_EQ(FogSignalAudibleRangeM(50.0), 1852.0);   // 1 nmi
  EXPECT_EQ(FogSignalAudibleRangeM(10.0), 926.0);    // 0.5 nmi
  EXPECT_EQ(FogSignalAudibleRangeM(std::nullopt), 926.0);
  // Rule 35 (a)-(c).
  EXPECT_EQ(FogSignalOf(VesselKind::kPowerDriven, 3.0, 0.25), FogSignal::kOneProlonged);
  EXPECT_EQ(FogSignalOf(VesselKind::kPowerDriven, 0.2, 0.25), FogSignal::kTwoProlonged);
  for (VesselKind k : {VesselKind::kSailing, VesselKind::kFishing, VesselKind::kNotUnderCommand,
                       VesselKind::kRestrictedManeuverability, VesselKind::kConstrainedByDraught})
    EXPECT_EQ(FogSignalOf(k, 0.0, 0.25), FogSignal::kProlongedTwoShort) << VesselKindName(k);
  EXPECT_STREQ(FogSignalName(FogSignal::kTwoProlonged), "two-prolonged");
  // Every 120 s from 37 s: 37, 157, 277.
  EXPECT_EQ(LastFogSignalS(36.9, 37.0, 120.0), std::nullopt);
  EXPECT_EQ(LastFogSignalS(37.0, 37.0, 120.0), 37.0);
  EXPECT_EQ(LastFogSignalS(276.9, 37.0, 120.0), 157.0);
  EXPECT_EQ(LastFogSignalS(277.0, 37.0, 120.0), 277.0);
}

// --- Role -------------------------------------------------------------------

TEST(Rule19Roles, AContactBeyondTheVisibilityIsNotInSight) {
  const State own = At(0, 0, 0, 0, 8);
  const State far = At(0, 0, 5000, 180, 8), near = At(0, 0, 1500, 180, 8);
  // Head-on at 5000 m in a visibility of 1852 m: Rule 19 for both vessels.
  EXPECT_EQ(RoleFromStates(own, far, Fog(1852.0)), Role::kRestrictedVisibility);
  EXPECT_EQ(RoleFromStates(far, own, Fog(1852.0)), Role::kRestrictedVisibility);
  // Within the visibility, or visibility not restricted: Rule 14.
  EXPECT_EQ(RoleFromStates(own, near, Fog(1852.0)), Role::kHeadOn);
  EXPECT_EQ(RoleFromStates(own, far, Fog(0.0)), Role::kHeadOn);
  // Whatever the kinds: a vessel engaged in fishing in fog has no right of way.
  EXPECT_EQ(RoleFromStates(own, far, Fog(1852.0), nullptr,
                           {VesselKind::kPowerDriven, VesselKind::kFishing}),
            Role::kRestrictedVisibility);
  // No risk of collision: no role (the contact 5000 m ahead, drawing away at 10 m/s).
  EXPECT_EQ(RoleFromStates(own, At(0, 0, 5000, 0, 10), Fog(1852.0)), Role::kNone);
}

TEST(Rule19Roles, AStoppedVesselInFogStillHasToBeAvoided) {
  const State own = At(0, 0, 0, 0, 8), stopped = At(0, 0, 5000, 90, 0.0);
  // In sight a stationary power-driven vessel gives no role (docs/scoring.md
  // 6.2); out of sight own cannot tell that she is stopped.
  EXPECT_EQ(RoleFromStates(own, stopped, Fog(0.0)), Role::kNone);
  EXPECT_EQ(RoleFromStates(own, stopped, Fog(1852.0)), Role::kRestrictedVisibility);
  EXPECT_EQ(RoleFromStates(stopped, own, Fog(1852.0)), Role::kRestrictedVisibility);
  EXPECT_EQ(RuleOfRole(Role::kRestrictedVisibility, {}), "Rule 19");
  EXPECT_EQ(CounterpartRole(Role::kRestrictedVisibility), Role::kRestrictedVisibility);
  EXPECT_FALSE(IsGiveWay(Role::kRestrictedVisibility));
  EXPECT_FALSE(IsStandOn(Role::kRestrictedVisibility));
  EXPECT_EQ(RoleFromName("restricted-visibility"), Role::kRestrictedVisibility);
}

// --- Penalty arithmetic -----------------------------------------------------

// A Rule 19 encounter with full safety whose avoiding action was at once and
// readily apparent (no delay or non-apparent penalty), so each clause's
// factor shows alone.
EncounterFacts Facts(const EvalConfig& c) {
  EncounterFacts f;
  f.role = Role::kRestrictedVisibility;
  f.r_detect_m = 5556.0;
  f.r_cpa_m = 2000.0;
  f.predicted_cpa0_m = 0.0;
  f.safety.score_pct = 100.0;
  f.own.v0_mps = 6.0;
  f.own.v_min_mps = 6.0;
  f.own.v_max_mps = 6.0;
  f.own.t_maneuver_s = 10.0;
  f.own.r_maneuver_m = 5556.0;
  f.own.max_deviation_deg = 40.0;
  f.own.turns = {Turn{10.0, 50.0, 40.0, 5556.0}};
  f.rule19.visibility_m = c.restricted_visibility.visibility_m;
  f.rule19.safe_speed_mps = 6.0;
  f.rule19.speed = {10.0, 6.0, 6.0};  // at the safe speed
  return f;
}

TEST(Rule19Score, EachClauseChargesItsOwnFactor) {
  const EvalConfig c = Fog(1800.0);
  EncounterFacts f = Facts(c);
  RuleScore s = ScoreRule(f, c);
  ASSERT_TRUE(s.compliance_pct);
  EXPECT_NEAR(*s.compliance_pct, 100.0, 1e-9);
  ASSERT_NE(Find(s.penalties, "rule-19"), nullptr);  // the note naming the rule

  // (b) 7.5 m/s against a safe speed of 6 (the limit down to it), full at
  // 1.5 x 6 = 9: (7.5 - 6) / (0.5 x 6) = 0.5 of 50 % = 25 %.
  f.rule19.speed = {120.0, 7.5, 6.0};
  // (d)(i) a port turn for a vessel fine on the starboard bow: 50 %.
  f.rule19.port_turn_forward = Rule19Turn{100.0, -30.0, 10.0, 4000.0};
  // (e) due down to 1.5 m/s, kept up to 3.75 from 6:
  // (3.75 - 1.5) / max(6 - 1.5, 1.5) = 0.5 of 50 % = 25 %.
  f.rule19.steerage_t_s = 300.0;
  f.rule19.steerage_why = "close quarters";
  f.rule19.steerage_v0_mps = 6.0;
  f.rule19.steerage = {500.0, 3.75, 1.5};
  s = ScoreRule(f, c);
  ASSERT_NE(Find(s.penalties, "safe-speed-19b"), nullptr);
  EXPECT_NEAR(Find(s.penalties, "safe-speed-19b")->value, 25.0, 1e-9);
  ASSERT_NE(Find(s.penalties, "port-turn-19d-i"), nullptr);
  EXPECT_NEAR(Find(s.penalties, "port-turn-19d-i")->value, 50.0, 1e-9);
  ASSERT_NE(Find(s.penalties, "bare-steerage-19e"), nullptr);
  EXPECT_NEAR(Find(s.penalties, "bare-steerage-19e")->value, 25.0, 1e-9);
  // 100 x 0.75 x 0.5 x 0.75 = 28.125.
  EXPECT_NEAR(*s.compliance_pct, 28.125, 1e-9);

  // (d)(ii) instead of (d)(i): toward a vessel abaft the starboard beam, 50 %.
  f = Facts(c);
  f.rule19.turn_toward_abaft = Rule19Turn{100.0, 35.0, 120.0, 1500.0};
  s = ScoreRule(f, c);
  ASSERT_NE(Find(s.penalties, "turn-toward-19d-ii"), nullptr);
  EXPECT_NE(Find(s.penalties, "turn-toward-19d-ii")->why.find("abaft"), std::string::npos);
  EXPECT_NEAR(*s.compliance_pct, 50.0, 1e-9);
}

TEST(Rule19Score, BareSteerageKeptIsANoteAndNoStandOnVesselIsHindered) {
  const EvalConfig c = Fog(1800.0);
  EncounterFacts f = Facts(c);
  f.rule19.steerage_t_s = 300.0;
  f.rule19.steerage_v0_mps = 6.0;
  // Within min_speed_change_mps (0.2 m/s ship preset) of the due speed.
  f.rule19.steerage = {500.0, 1.6, 1.5};
  f.hindrance_t_s = 200.0;  // a "hindrance" is no Rule 19 notion: never charged
  const RuleScore s = ScoreRule(f, c);
  ASSERT_NE(Find(s.penalties, "bare-steerage-19e"), nullptr);
  EXPECT_EQ(Find(s.penalties, "bare-steerage-19e")->value, 0.0);
  EXPECT_EQ(Find(s.penalties, "hindrance"), nullptr);
  EXPECT_NEAR(*s.compliance_pct, 100.0, 1e-9);
}

// --- Whole encounters from tracks --------------------------------------------

// Own's perspective of the encounter of `tracks` (vessels "own" and "tgt").
EncounterResult OwnEncounter(const std::vector<Track>& tracks, const EvalConfig& c) {
  for (EncounterResult& r : EvaluateTracks(tracks, c))
    if (r.vessel == "own") return r;
  ADD_FAILURE() << "no encounter of own";
  return {};
}

// Own northbound at 8 m/s from the origin, the contact southbound at 8 m/s
// from 12 km north: head-on, detected at R_detect 5556 m at t = (12000 -
// 5556) / 16 = 402.75 s. Visibility 1000 m: safe speed sqrt(0.02 * 1000) =
// 4.472 m/s.
struct HeadOnInFog {
  Script own{.id = "own", .x_m = 0, .y_m = 0, .heading_deg = 0, .speed_mps = 8};
  Script contact{.id = "tgt", .x_m = 0, .y_m = 12000, .heading_deg = 180, .speed_mps = 8};
  EncounterResult Run() const {
    return OwnEncounter({Simulate(own, 1800.0), Simulate(contact, 1800.0)}, Fog(1000.0));
  }
};

TEST(Rule19Encounter, SlowAndStarboardEarlyPassesEveryClause) {
  HeadOnInFog e;
  // Slows to 4 m/s at once (closing at 12 m/s: detected at t = 6444 / 12 =
  // 537 s) and alters 60 deg to starboard 23 s after detection.
  e.own.orders = {{0.0, std::nullopt, 4.0}, {560.0, 60.0, std::nullopt}};
  const EncounterResult r = e.Run();
  EXPECT_EQ(r.role, Role::kRestrictedVisibility);
  EXPECT_EQ(r.rule, "Rule 19");
  ASSERT_TRUE(r.compliance_pct);
  EXPECT_EQ(Find(r.penalties, "safe-speed-19b"), nullptr);
  EXPECT_EQ(Find(r.penalties, "port-turn-19d-i"), nullptr);
  EXPECT_EQ(Find(r.penalties, "turn-toward-19d-ii"), nullptr);
  const Penalty* e19 = Find(r.penalties, "bare-steerage-19e");
  EXPECT_TRUE(e19 == nullptr || e19->value == 0.0);
  // What is left is Alg. 4's: safety at a CPA of about 1670 m (94 %) and a
  // small delay (first change at 5202 m of 5556 m: 50 x 354 / 3889 = 4.6 %).
  for (const Penalty& p : r.penalties)
    EXPECT_TRUE(p.id == "rule-19" || p.id == "safety" || p.id == "delayed-action") << p.id;
  EXPECT_GT(*r.compliance_pct, 85.0);
}

TEST(Rule19Encounter, FastAndToPortIsChargedUnderBAndDi) {
  HeadOnInFog e;
  e.own.orders = {{420.0, 320.0, std::nullopt}};  // 40 deg to port, 8 m/s throughout
  const EncounterResult r = e.Run();
  ASSERT_EQ(r.role, Role::kRestrictedVisibility);
  // (b): the limit falls from 8 m/s at detection (402.75 s) at 0.02 m/s^2
  // to the safe speed by 402.75 + (8 - 4.472) / 0.02 = 579 s; 8 m/s then is
  // (8 - 4.472) / (0.5 x 4.472) = 1.58 times the span to the full penalty:
  // 50 %.
  const Penalty* b = Find(r.penalties, "safe-speed-19b");
  ASSERT_NE(b, nullptr);
  EXPECT_NEAR(b->value, 50.0, 1e-9);
  const Penalty* di = Find(r.penalties, "port-turn-19d-i");
  ASSERT_NE(di, nullptr);
  EXPECT_NEAR(di->value, 50.0, 1e-9);
  EXPECT_NE(di->why.find("to port"), std::string::npos) << di->why;
}

TEST(Rule19Encounter, HoldingOnIntoCloseQuartersFailsE) {
  HeadOnInFog e;  // own holds 8 m/s and her course to CPA
  const EncounterResult r = e.Run();
  ASSERT_EQ(r.role, Role::kRestrictedVisibility);
  // Close quarters at R_pref 1852 m with a predicted CPA of 0 < R_min; CPA
  // 1852 / 16 = 116 s later, before the (8 - 1.5) / 0.02 = 325 s it takes to
  // slow down: 8 - 0.02 x 116 = 5.68 m/s was due at CPA, 8 held:
  // (8 - 5.68) / max(8 - 5.68, 1.5) = 1, the full 50 %.
  const Penalty* p = Find(r.penalties, "bare-steerage-19e");
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR(p->value, 50.0, 1e-6);
  EXPECT_NE(p->why.find("close quarters"), std::string::npos) << p->why;
  EXPECT_NE(Find(r.penalties, "delayed-action"), nullptr);
}

TEST(Rule19Encounter, BrakingJustBeforeCpaIsNoSafeSpeed) {
  // Visibility 100 m: safe speed sqrt(0.02 x 100) = 1.414 m/s. Own holds 8
  // m/s to t = 720 s, then stops hard (0.5 m/s^2), to about 0 by CPA
  // (about 750 s). At 720 s, 317 s after detection, the limit is 8 - 0.02 x
  // 317 = 1.66 m/s: (8 - 1.66) / (0.5 x 1.414) > 1, the full 50 %; judging the
  // speed at CPA alone would have charged nothing.
  HeadOnInFog e;
  e.own.accel_mps2 = 0.5;
  e.own.orders = {{720.0, std::nullopt, 0.0}};
  const EvalConfig c = Fog(100.0);
  const EncounterResult r = OwnEncounter({Simulate(e.own, 1800.0), Simulate(e.contact, 1800.0)}, c);
  ASSERT_EQ(r.role, Role::kRestrictedVisibility);
  const Penalty* b = Find(r.penalties, "safe-speed-19b");
  ASSERT_NE(b, nullptr);
  EXPECT_NEAR(b->value, 50.0, 1e-9);
}

TEST(Rule19Encounter, StoppedAtRuleEntryStillAnswersForWhatFollows) {
  // Own lies stopped heading 000; the contact closes from 12 km north at 8
  // m/s (detected at (12000 - 5556) / 8 = 805.5 s). At 850 s own gets under
  // way to port (320 deg) at 6 m/s: a port turn for a vessel dead ahead
  // (19(d)(i), 50 %) above the safe speed sqrt(0.02 x 1000) = 4.472 (the
  // limit is the safe speed from detection, own then at 0):
  // 50 x (6 - 4.472) / (0.5 x 4.472) = 34.2 %.
  Script own{.id = "own", .x_m = 0, .y_m = 0, .heading_deg = 0, .speed_mps = 0};
  own.orders = {{850.0, 320.0, 6.0}};
  Script tgt{.id = "tgt", .x_m = 0, .y_m = 12000, .heading_deg = 180, .speed_mps = 8};
  const EncounterResult r =
      OwnEncounter({Simulate(own, 2400.0), Simulate(tgt, 2400.0)}, Fog(1000.0));
  ASSERT_EQ(r.role, Role::kRestrictedVisibility);
  EXPECT_NE(Find(r.penalties, "stationary"), nullptr);
  ASSERT_NE(Find(r.penalties, "port-turn-19d-i"), nullptr);
  EXPECT_NEAR(Find(r.penalties, "port-turn-19d-i")->value, 50.0, 1e-9);
  ASSERT_NE(Find(r.penalties, "safe-speed-19b"), nullptr);
  EXPECT_NEAR(Find(r.penalties, "safe-speed-19b")->value,
              50.0 * (6.0 - std::sqrt(20.0)) / (0.5 * std::sqrt(20.0)), 0.1);
}

TEST(Rule19Encounter, PortForAVesselBeingOvertakenAndBackToTheRouteAreNotCharged) {
  // Own at 8 m/s comes up on a vessel 3 km ahead making 2 m/s on the same
  // course: overtaking (Rule 13(b)), so a port turn for her is allowed
  // (19(d)(i)). 40 deg to port at 100 s, back to 000 at 500 s once past.
  Script own{.id = "own", .x_m = 0, .y_m = 0, .heading_deg = 0, .speed_mps = 4};
  own.orders = {{100.0, 320.0, std::nullopt}, {900.0, 0.0, std::nullopt}};
  Script tgt{.id = "tgt", .x_m = 0, .y_m = 3000, .heading_deg = 0, .speed_mps = 1};
  const EncounterResult r =
      OwnEncounter({Simulate(own, 2400.0), Simulate(tgt, 2400.0)}, Fog(1000.0));
  ASSERT_EQ(r.role, Role::kRestrictedVisibility);
  EXPECT_GE(r.maneuver.turns.size(), 1u);
  EXPECT_EQ(Find(r.penalties, "port-turn-19d-i"), nullptr);
  EXPECT_EQ(Find(r.penalties, "turn-toward-19d-ii"), nullptr);
}

TEST(Rule19Encounter, AFogSignalHeardWithCloseQuartersPredictedCallsForBareSteerage) {
  // A 250 m vessel (audible to 2 nmi, 3704 m) on a reciprocal course 1200 m
  // to starboard: predicted CPA 1200 m, below R_pref 1852 m but never below
  // R_min 926 m, so only the fog signal sets 19(e) off: within 3704 m at
  // t = (12000 - sqrt(3704^2 - 1200^2)) / 16 = 531 s, heard by 531 + 120 =
  // 651 s. Own keeps 8 m/s to CPA at 750 s, where 8 - 0.02 x 99 = 6.02 was
  // due: (8 - 6.02) / max(8 - 6.02, 1.5) = 1, the full 50 %.
  HeadOnInFog e;
  e.contact.x_m = 1200;
  Track tgt = Simulate(e.contact, 1800.0);
  Track own = Simulate(e.own, 1800.0);
  Track big(VesselInfo{.id = "tgt", .length_m = 250.0}, 60.0);
  for (std::size_t i = 0; i < tgt.size(); ++i) big.Append(tgt[i]);
  const EncounterResult r = OwnEncounter({own, big}, Fog(1000.0));
  ASSERT_EQ(r.role, Role::kRestrictedVisibility);
  const Penalty* p = Find(r.penalties, "bare-steerage-19e");
  ASSERT_NE(p, nullptr);
  EXPECT_NE(p->why.find("heard the fog signal"), std::string::npos) << p->why;
  EXPECT_NE(p->why.find("at t=651 s"), std::string::npos) << p->why;
  EXPECT_NEAR(p->value, 50.0, 1e-6);
}

TEST(Rule19Encounter, TurningTowardAVesselAbaftTheBeamFailsDii) {
  // A faster vessel closing from the starboard quarter, own turning to
  // starboard toward her. Own 4 m/s north; the contact 5000 m east and
  // 3000 m south, making 10 m/s on 315 deg... it closes on a collision
  // course from 120 deg relative.
  Script own{.id = "own", .x_m = 0, .y_m = 0, .heading_deg = 0, .speed_mps = 4};
  own.orders = {{60.0, 60.0, std::nullopt}};
  // Collision at t = 600 s at (0, 2400): the contact starts 600 s x 10 m/s
  // back along 315 deg from there: (0 + 4243, 2400 - 4243) = (4243, -1843).
  Script tgt{.id = "tgt", .x_m = 4243, .y_m = -1843, .heading_deg = 315, .speed_mps = 10};
  const EncounterResult r =
      OwnEncounter({Simulate(own, 1200.0), Simulate(tgt, 1200.0)}, Fog(1000.0));
  ASSERT_EQ(r.role, Role::kRestrictedVisibility);
  const Penalty* p = Find(r.penalties, "turn-toward-19d-ii");
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR(p->value, 50.0, 1e-9);
  EXPECT_EQ(Find(r.penalties, "port-turn-19d-i"), nullptr);
}

}  // namespace
}  // namespace roadtest::evaluator
