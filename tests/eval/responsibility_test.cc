// Rule 18 (category VI): the hierarchy of responsibilities, the roles it
// gives, the kinds a track carries, and an encounter scored under it.
#include "evaluator/responsibility.h"

#include <algorithm>
#include <array>

#include <gtest/gtest.h>

#include "evaluator/encounter.h"
#include "evaluator/evaluation.h"
#include "synthetic.h"

namespace roadtest::evaluator {
namespace {

using testing::At;
using K = VesselKind;

constexpr std::array<K, 6> kAll = {K::kPowerDriven,     K::kSailing,
                                   K::kFishing,         K::kRestrictedManeuverability,
                                   K::kNotUnderCommand, K::kConstrainedByDraught};

TEST(Rule18, HierarchyNamesTheClause) {
  struct Case {
    K own, contact;
    bool own_keeps_out, contact_keeps_out;
    const char* clause;
  };
  const Case cases[] = {
      {K::kPowerDriven, K::kNotUnderCommand, true, false, "18(a)(i)"},
      {K::kPowerDriven, K::kRestrictedManeuverability, true, false, "18(a)(ii)"},
      {K::kPowerDriven, K::kFishing, true, false, "18(a)(iii)"},
      {K::kPowerDriven, K::kSailing, true, false, "18(a)(iv)"},
      {K::kSailing, K::kNotUnderCommand, true, false, "18(b)(i)"},
      {K::kSailing, K::kRestrictedManeuverability, true, false, "18(b)(ii)"},
      {K::kSailing, K::kFishing, true, false, "18(b)(iii)"},
      {K::kFishing, K::kNotUnderCommand, true, false, "18(c)(i)"},
      {K::kFishing, K::kRestrictedManeuverability, true, false, "18(c)(ii)"},
      // (d)(i): everyone but NUC and RAM avoids impeding a CBD vessel.
      {K::kPowerDriven, K::kConstrainedByDraught, true, false, "18(d)(i)"},
      {K::kSailing, K::kConstrainedByDraught, true, false, "18(d)(i)"},
      {K::kFishing, K::kConstrainedByDraught, true, false, "18(d)(i)"},
      // A CBD vessel is power-driven toward NUC and RAM: (a).
      {K::kConstrainedByDraught, K::kNotUnderCommand, true, false, "18(a)(i)"},
      {K::kConstrainedByDraught, K::kRestrictedManeuverability, true, false, "18(a)(ii)"},
      // The privileged side.
      {K::kFishing, K::kPowerDriven, false, true, "18(a)(iii)"},
      {K::kConstrainedByDraught, K::kSailing, false, true, "18(d)(i)"},
      // Equals: Rule 18 applies and sets no duty.
      {K::kSailing, K::kSailing, false, false, ""},
      {K::kNotUnderCommand, K::kRestrictedManeuverability, false, false, ""},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(VesselKindName(c.own)) + " vs " + VesselKindName(c.contact));
    const Rule18Duty d = Rule18(c.own, c.contact);
    EXPECT_TRUE(d.applies);
    EXPECT_EQ(d.own_keeps_out, c.own_keeps_out);
    EXPECT_EQ(d.contact_keeps_out, c.contact_keeps_out);
    EXPECT_EQ(d.clause, c.clause);
  }
}

TEST(Rule18, PowerDrivenPairsAreLeftToRules14And15) {
  EXPECT_FALSE(Rule18(K::kPowerDriven, K::kPowerDriven).applies);
  EXPECT_FALSE(Rule18(K::kConstrainedByDraught, K::kConstrainedByDraught).applies);
  EXPECT_FALSE(Rule18(K::kFishing, K::kFishing).applies);  // both power-driven, Rule 3(b)
}

TEST(Rule18, IsSymmetricAndNeverGivesBothADuty) {
  for (K a : kAll)
    for (K b : kAll) {
      const Rule18Duty ab = Rule18(a, b), ba = Rule18(b, a);
      SCOPED_TRACE(std::string(VesselKindName(a)) + " vs " + VesselKindName(b));
      EXPECT_EQ(ab.applies, ba.applies);
      EXPECT_EQ(ab.own_keeps_out, ba.contact_keeps_out);
      EXPECT_EQ(ab.contact_keeps_out, ba.own_keeps_out);
      EXPECT_EQ(ab.clause, ba.clause);
      EXPECT_FALSE(ab.own_keeps_out && ab.contact_keeps_out);
    }
}

TEST(VesselKind, FromAisNavStatusAndText) {
  EXPECT_EQ(KindFromAisNavStatus(0), K::kPowerDriven);  // under way using engine
  EXPECT_EQ(KindFromAisNavStatus(1), K::kPowerDriven);  // at anchor
  EXPECT_EQ(KindFromAisNavStatus(2), K::kNotUnderCommand);
  EXPECT_EQ(KindFromAisNavStatus(3), K::kRestrictedManeuverability);
  EXPECT_EQ(KindFromAisNavStatus(4), K::kConstrainedByDraught);
  EXPECT_EQ(KindFromAisNavStatus(5), K::kPowerDriven);  // moored
  EXPECT_EQ(KindFromAisNavStatus(7), K::kFishing);
  EXPECT_EQ(KindFromAisNavStatus(8), K::kSailing);
  EXPECT_EQ(KindFromAisNavStatus(15), K::kPowerDriven);  // undefined
  EXPECT_EQ(KindFromAisNavStatus(16), std::nullopt);
  EXPECT_EQ(KindFromAisNavStatus(-1), std::nullopt);
  EXPECT_EQ(ParseVesselKind("fishing"), K::kFishing);
  EXPECT_EQ(ParseVesselKind("constrained-by-draught"), K::kConstrainedByDraught);
  EXPECT_EQ(ParseVesselKind("8"), K::kSailing);
  EXPECT_EQ(ParseVesselKind("8.0"), K::kSailing);  // a float column of a table
  EXPECT_EQ(ParseVesselKind("8.5"), std::nullopt);
  EXPECT_EQ(ParseVesselKind("nan"), std::nullopt);
  EXPECT_EQ(ParseVesselKind("Fishing"), std::nullopt);  // names are exact
  EXPECT_EQ(ParseVesselKind(""), std::nullopt);
  EXPECT_EQ(ParseVesselKind("16"), std::nullopt);
}

// Geometries at 5 m/s, own at the origin heading north; every contact is on
// a collision course (predicted CPA 0 m, inside the default risk range).
const EvalConfig kConfig;
// A contact 3000 m west and 3000 m north heading east: both reach (0, 3000)
// at t = 600 s; it is on own's port bow (beta 315 deg), so Rule 15 makes own
// the stand-on vessel.
const State kOwn = At(0, 0, 0, 0, 5);
const State kFromPort = At(0, -3000, 3000, 90, 5);
const State kHeadOn = At(0, 0, 4000, 180, 5);

Role RoleOf(const State& own, const State& contact, K own_kind, K contact_kind) {
  return RoleFromStates(own, contact, kConfig, nullptr, {own_kind, contact_kind});
}

TEST(Rule18Roles, FishingVesselCrossingFromPortHasTheRightOfWay) {
  EXPECT_EQ(RoleOf(kOwn, kFromPort, K::kPowerDriven, K::kPowerDriven), Role::kCrossingStandOn);
  EXPECT_EQ(RoleOf(kOwn, kFromPort, K::kPowerDriven, K::kFishing), Role::kGiveWay);
  EXPECT_EQ(RoleOf(kFromPort, kOwn, K::kFishing, K::kPowerDriven), Role::kStandOn);
}

TEST(Rule18Roles, HeadOnIsOnlyBetweenPowerDrivenVessels) {
  EXPECT_EQ(RoleOf(kOwn, kHeadOn, K::kPowerDriven, K::kPowerDriven), Role::kHeadOn);
  EXPECT_EQ(RoleOf(kOwn, kHeadOn, K::kPowerDriven, K::kSailing), Role::kGiveWay);
  EXPECT_EQ(RoleOf(kHeadOn, kOwn, K::kSailing, K::kPowerDriven), Role::kStandOn);
  // Two sailing vessels: Rule 12, not evaluated; no role.
  EXPECT_EQ(RoleOf(kOwn, kHeadOn, K::kSailing, K::kSailing), Role::kNone);
}

TEST(Rule18Roles, OvertakingStaysWithRule13WhateverTheKinds) {
  // Own at 8 m/s 2000 m astern of a vessel not under command making 2 m/s on
  // the same course: own overtakes (Rule 13) and keeps out of the way.
  const State slow = At(0, 0, 2000, 0, 2);
  const State fast = At(0, 0, 0, 0, 8);
  EXPECT_EQ(RoleOf(fast, slow, K::kPowerDriven, K::kNotUnderCommand), Role::kOvertaking);
  EXPECT_EQ(RoleOf(slow, fast, K::kNotUnderCommand, K::kPowerDriven), Role::kOvertaken);
  // A vessel not under command overtaking a power-driven one still keeps out.
  EXPECT_EQ(RoleOf(fast, slow, K::kNotUnderCommand, K::kPowerDriven), Role::kOvertaking);
}

TEST(Rule18Roles, OnlyAMovingVesselIsGivenTheDutyToKeepOut) {
  const State stopped = At(0, 0, 3000, 90, 0.0);
  // Power-driven pairs: a stationary vessel gives no role (Alg. 3 as before).
  EXPECT_EQ(RoleOf(kOwn, stopped, K::kPowerDriven, K::kPowerDriven), Role::kNone);
  // A vessel not under command lying stopped ahead: own keeps out of her way.
  EXPECT_EQ(RoleOf(kOwn, stopped, K::kPowerDriven, K::kNotUnderCommand), Role::kGiveWay);
  EXPECT_EQ(RoleOf(stopped, kOwn, K::kNotUnderCommand, K::kPowerDriven), Role::kStandOn);
  // The vessel that would keep out is the stopped one: no role.
  EXPECT_EQ(RoleOf(kOwn, stopped, K::kFishing, K::kPowerDriven), Role::kNone);
}

TEST(Rule18Roles, NoRoleWithoutARiskOfCollision) {
  // The fishing vessel 3000 m to port heading 300 deg: relative velocity
  // (-4.33, -2.5) m/s against relative position (-3000, 3000) m, a range
  // rate of (12990 - 7500) / 4243 = +1.3 m/s: opening.
  EXPECT_EQ(RoleOf(kOwn, At(0, -3000, 3000, 300, 5), K::kPowerDriven, K::kFishing), Role::kNone);
}

TEST(RuleOfRole, NamesRulesAndClauses) {
  EXPECT_EQ(RuleOfRole(Role::kGiveWay, {K::kPowerDriven, K::kFishing}), "Rule 18(a)(iii)");
  EXPECT_EQ(RuleOfRole(Role::kStandOn, {K::kFishing, K::kPowerDriven}), "Rule 18(a)(iii)");
  EXPECT_EQ(RuleOfRole(Role::kOvertaking, {K::kPowerDriven, K::kSailing}), "Rule 13");
  EXPECT_EQ(RuleOfRole(Role::kHeadOn, {}), "Rule 14");
  EXPECT_EQ(RuleOfRole(Role::kCrossingGiveWay, {}), "Rule 15");
  EXPECT_EQ(RuleOfRole(Role::kNone, {}), "");
  EXPECT_EQ(CounterpartRole(Role::kGiveWay), Role::kStandOn);
  EXPECT_EQ(CounterpartRole(Role::kStandOn), Role::kGiveWay);
  EXPECT_TRUE(IsGiveWay(Role::kGiveWay));
  EXPECT_TRUE(IsStandOn(Role::kStandOn));
  EXPECT_EQ(RoleFromName("give-way"), Role::kGiveWay);
  EXPECT_EQ(RoleFromName("stand-on"), Role::kStandOn);
}

// --- Kinds on a track -------------------------------------------------------

Track Straight(int n, double dt) {
  Track t(VesselInfo{.id = "v"}, 60.0);
  for (int i = 0; i < n; ++i) t.Append(At(i * dt, 0, 5 * i * dt, 0, 5));
  return t;
}

TEST(TrackKinds, ChangesFollowTheSamples) {
  Track t = Straight(10, 1.0);  // samples at t = 0, 1, ..., 9
  EXPECT_EQ(t.KindAt(3), K::kPowerDriven);
  EXPECT_TRUE(t.kind_changes().empty());
  EXPECT_EQ(t.FirstNonPowerKind(), std::nullopt);
  for (int i = 0; i < 10; ++i) t.SetSampleKind(i, i < 5 ? K::kPowerDriven : K::kFishing);
  EXPECT_EQ(t.FirstNonPowerKind(), K::kFishing);
  ASSERT_EQ(t.kind_changes().size(), 1u);  // one change, at the first fishing sample
  EXPECT_EQ(t.kind_changes()[0].t_s, 5.0);
  EXPECT_EQ(t.KindAt(4.9), K::kPowerDriven);
  EXPECT_EQ(t.KindAt(5.0), K::kFishing);
  EXPECT_EQ(t.KindAt(1e9), K::kFishing);
}

TEST(TrackKinds, AnInsertedSampleChangesOnlyItsOwnInterval) {
  Track t(VesselInfo{.id = "v"}, 60.0);
  for (double s : {0.0, 10.0, 20.0}) {
    t.Append(At(s, 0, 0, 0, 5));
    t.SetSampleKind(s, K::kFishing);
  }
  ASSERT_TRUE(t.InsertSorted(At(5, 0, 0, 0, 5)));
  t.SetSampleKind(5, K::kPowerDriven);
  // Fishing on [0, 5), power-driven on [5, 10), fishing again from 10 on.
  ASSERT_EQ(t.kind_changes().size(), 3u);
  EXPECT_EQ(t.KindAt(4), K::kFishing);
  EXPECT_EQ(t.KindAt(7), K::kPowerDriven);
  EXPECT_EQ(t.KindAt(10), K::kFishing);
  // Setting it back to fishing leaves one change again.
  t.SetSampleKind(5, K::kFishing);
  ASSERT_EQ(t.kind_changes().size(), 1u);
  EXPECT_EQ(t.kind_changes()[0].t_s, 0.0);
}

TEST(TrackKinds, TrimCopyAndViewKeepTheKindInForce) {
  Track t = Straight(200, 1.0);
  t.SetKindFrom(10, K::kSailing);
  t.SetKindFrom(100, K::kFishing);
  t.TrimBefore(150);  // the first sample is now t = 150 (a whole chunk dropped)
  ASSERT_EQ(t.kind_changes().size(), 1u);
  EXPECT_EQ(t.KindAt(150), K::kFishing);
  const Track copy = t;
  EXPECT_EQ(copy.KindAt(160), K::kFishing);
  const Track view = t.View();
  EXPECT_EQ(view.KindAt(160), K::kFishing);
}

// --- An encounter scored under Rule 18 --------------------------------------

TEST(Rule18Encounter, PowerDrivenVesselHoldingOnForAFishingVesselIsChargedAsGiveWay) {
  // kOwn and kFromPort as tracks: straight for 1200 s (CPA 0 m at t = 600 s).
  testing::Script own{.id = "own", .x_m = 0, .y_m = 0, .heading_deg = 0, .speed_mps = 5};
  testing::Script fisher{
      .id = "fisher", .x_m = -3000, .y_m = 3000, .heading_deg = 90, .speed_mps = 5};
  std::vector<Track> tracks = {testing::Simulate(own, 1200), testing::Simulate(fisher, 1200)};
  tracks[1].SetKindFrom(0, K::kFishing);
  const auto results = EvaluateTracks(tracks, kConfig);
  ASSERT_EQ(results.size(), 2u);
  const EncounterResult& o = results[0].vessel == "own" ? results[0] : results[1];
  const EncounterResult& f = results[0].vessel == "own" ? results[1] : results[0];
  EXPECT_EQ(o.role, Role::kGiveWay);
  EXPECT_EQ(o.rule, "Rule 18(a)(iii)");
  EXPECT_EQ(o.kinds.own, K::kPowerDriven);
  EXPECT_EQ(o.kinds.contact, K::kFishing);
  EXPECT_EQ(f.role, Role::kStandOn);
  EXPECT_EQ(f.rule, "Rule 18(a)(iii)");
  auto find = [](const EncounterResult& r, const std::string& id) {
    return std::find_if(r.penalties.begin(), r.penalties.end(),
                        [&](const Penalty& p) { return p.id == id; });
  };
  const auto note = find(o, "rule-18");
  ASSERT_NE(note, o.penalties.end());
  EXPECT_EQ(note->why,
            "Rule 18(a)(iii): a power-driven vessel keeps out of the way of a vessel engaged in "
            "fishing (Rule 16 applies)");
  // Own never maneuvered: the full delayed-action penalty of Alg. 5 (50 %).
  const auto delay = find(o, "delayed-action");
  ASSERT_NE(delay, o.penalties.end());
  EXPECT_DOUBLE_EQ(delay->value, kConfig.give_way.delay_max_penalty_pct);
  // Rule 15's pass-ahead check is not Rule 18's: no such penalty.
  EXPECT_EQ(find(o, "pass-ahead"), o.penalties.end());
  // The fishing vessel held course and speed as Rule 17 asks: nothing but
  // the rule note and the safety factor (CPA 0 m: safety 0 %).
  ASSERT_NE(find(f, "rule-18"), f.penalties.end());
  EXPECT_EQ(find(f, "rule-18")->why,
            "Rule 18(a)(iii): a power-driven vessel keeps out of the way of own, a vessel engaged "
            "in fishing (Rule 17 applies)");
  for (const Penalty& p : f.penalties) EXPECT_TRUE(p.id == "rule-18" || p.id == "safety") << p.id;

  // The same two power-driven vessels: own stands on under Rule 15.
  tracks[1] = testing::Simulate(fisher, 1200);
  const auto power = EvaluateTracks(tracks, kConfig);
  ASSERT_EQ(power.size(), 2u);
  const EncounterResult& po = power[0].vessel == "own" ? power[0] : power[1];
  EXPECT_EQ(po.role, Role::kCrossingStandOn);
  EXPECT_EQ(po.rule, "Rule 15");
}

TEST(Rule18Encounter, KindsReachTheEngineThroughAdd) {
  // The same encounter streamed sample by sample with the kind on Add.
  testing::Script own{.id = "own", .heading_deg = 0, .speed_mps = 5};
  testing::Script fisher{.id = "fisher", .x_m = -3000, .y_m = 3000, .heading_deg = 90};
  const Track a = testing::Simulate(own, 1200), b = testing::Simulate(fisher, 1200);
  std::vector<EncounterResult> out;
  EncounterEngine e(kConfig, [&](EncounterResult&& r) { out.push_back(std::move(r)); });
  for (std::size_t i = 0; i < a.size(); ++i) {
    e.Add(a.info(), a[i]);
    e.Add(b.info(), b[i], K::kFishing);
  }
  e.Finish();
  ASSERT_EQ(out.size(), 2u);
  for (const EncounterResult& r : out)
    EXPECT_EQ(r.role, r.vessel == "own" ? Role::kGiveWay : Role::kStandOn) << r.vessel;
}

}  // namespace
}  // namespace roadtest::evaluator
