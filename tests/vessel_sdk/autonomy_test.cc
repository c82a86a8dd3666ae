// Confirms the reference vessel's decision rules (vessel_sdk/reference/
// autonomy.h) with hand-reasoned geometry, usv preset unless stated:
//   * the parameters derive from the evaluator presets;
//   * the role is classified once, at the first risk, with the certifier's
//     entry criteria; give-way and head-on turn >= 35 deg to starboard and
//     hold the turn until past CPA and opening; stand-on holds course and
//     speed and acts (to starboard) only in extremis;
//   * a contact the certifier's criteria make us stand-on to is held for even
//     when its CPA clears risk_cpa_m; the hold keeps the heading steered for
//     a turn in progress, not the route's, and ends only past CPA, opening
//     beyond release_range_m and opening on the route heading too;
//   * several obligations at once: a give-way duty the certifier's criteria
//     give governs over a stand-on hold even without risk by risk_cpa_m, and
//     the end of a give-way turn keeps the latest stand-on hold, never an
//     earlier one to port (issue 13 item 7);
//   * route following advances past reached and passed waypoints;
//   * each faulty behaviour differs from normal exactly as documented;
//   * closed loop (simple kinematics, contact holding course), the normal
//     vessel keeps every give-way encounter beyond R_pref and passes astern.
//
// Own ship in every case: at the origin, heading 000 (north), 3 m/s, no
// waypoints, cruise 3 m/s, so the route order is (000, 3 m/s).
#include "vessel_sdk/reference/autonomy.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/angles.h"
#include "common/error.h"
#include "evaluator/geometry.h"
#include "vessel_sdk/reference/reference_vessel.h"

namespace roadtest::vessel_sdk::reference {
namespace {

namespace sdk = roadtest::vessel_sdk;
using common::AngleDiff;
using evaluator::Role;

sdk::Assignment HoldNorth(double speed_mps = 3.0) {
  sdk::Assignment a;
  a.scenario_id = "unit";
  a.start = sdk::Pose{0.0, 0.0, 0.0, speed_mps};
  a.cruise_speed_mps = speed_mps;
  return a;
}

sdk::Contact ContactAt(double x, double y, double heading, double speed, double own_x = 0.0,
                       double own_y = 0.0) {
  sdk::Contact c;
  c.id = "c1";
  c.x_m = x;
  c.y_m = y;
  c.heading_deg = heading;
  c.speed_mps = speed;
  c.range_m = std::hypot(x - own_x, y - own_y);
  c.true_bearing_deg = evaluator::TrueBearingDeg({own_x, own_y}, {x, y});
  return c;
}

sdk::TickInput Tick(double t_s, std::vector<sdk::Contact> contacts, double own_heading = 0.0,
                    double own_speed = 3.0, double x = 0.0, double y = 0.0) {
  sdk::TickInput in;
  in.scenario_id = "unit";
  in.tick = static_cast<uint64_t>(t_s * 2.0);
  in.t_s = t_s;
  in.own = sdk::OwnState{x, y, own_heading, own_speed, own_heading, own_speed};
  in.contacts = std::move(contacts);
  return in;
}

// Starboard turn of `order` from north, in (-180, 180].
double TurnFromNorth(const Decision& d) {
  return common::AngleDiff(d.order.desired_heading_deg, 0.0);
}

const AutonomyParams kUsv = ParamsForPreset("usv");

bool Logged(const Decision& d, const std::string& text) {
  for (const std::string& e : d.events)
    if (e.find(text) != std::string::npos) return true;
  return false;
}

// Geometry of the standard encounters against own (0,0) 000 at 3 m/s:
//   crossing from starboard: contact (200, 200) heading 270 at 3 m/s. Both
//     reach (0, 200) at t = 200/3 s: collision course. Range 283 m < 300.
//     beta = 45; own bears 225 from the contact, 315 relative to its bow, so
//     alpha = -45: Alg. 3 lines 19-20 -> crossing give-way.
//   crossing from port: mirror, contact (-200, 200) heading 090: beta = 315,
//     alpha = +45 -> crossing stand-on.
//   head-on: contact (0, 250) heading 180: beta = 0, alpha = 0 -> head-on.
sdk::Contact FromStarboard() { return ContactAt(200, 200, 270, 3); }
sdk::Contact FromPort() { return ContactAt(-200, 200, 90, 3); }
sdk::Contact HeadOn() { return ContactAt(0, 250, 180, 3); }

TEST(Params, DeriveFromTheEvaluatorPresets) {
  // usv: detect 300, preferred 50, minimum 25, near miss 10 (evaluator/config.cc).
  EXPECT_EQ(kUsv.detect_range_m, 300.0);
  EXPECT_EQ(kUsv.risk_cpa_m, 50.0);
  EXPECT_DOUBLE_EQ(kUsv.clear_cpa_m, 60.0);   // 1.2 x 50
  EXPECT_EQ(kUsv.release_range_m, 100.0);     // 2 x 50
  EXPECT_EQ(kUsv.in_extremis_range_m, 25.0);  // stand_on.in_extremis_range_m
  EXPECT_EQ(kUsv.in_extremis_cpa_m, 10.0);
  EXPECT_EQ(kUsv.may_act_range_m, 50.0);  // stand_on.may_act_range_m = R_pref
  EXPECT_EQ(kUsv.may_act_cpa_m, 25.0);    // R_min
  EXPECT_EQ(kUsv.late_range_m, 25.0);
  EXPECT_EQ(kUsv.waypoint_radius_m, 10.0);
  EXPECT_EQ(kUsv.late_step_s, 3.0);
  // ship: 5556 / 1852 / 926 / 185.
  const AutonomyParams ship = ParamsForPreset("ship");
  EXPECT_EQ(ship.detect_range_m, 5556.0);
  EXPECT_EQ(ship.risk_cpa_m, 1852.0);
  EXPECT_DOUBLE_EQ(ship.clear_cpa_m, 2222.4);
  EXPECT_EQ(ship.release_range_m, 3704.0);
  EXPECT_EQ(ship.in_extremis_range_m, 926.0);
  EXPECT_EQ(ship.in_extremis_cpa_m, 185.0);
  EXPECT_EQ(ship.may_act_range_m, 1852.0);
  EXPECT_EQ(ship.may_act_cpa_m, 926.0);
  EXPECT_EQ(ship.late_range_m, 926.0);
  EXPECT_EQ(ship.waypoint_radius_m, 185.0);
  EXPECT_EQ(ship.late_step_s, 60.0);
  EXPECT_EQ(kUsv.min_turn_deg, 35.0);
  EXPECT_THROW(ParamsForPreset("yacht"), common::Error);
}

TEST(Params, FollowTheScaleTheAssignmentAnnounces) {
  // A usv suite that overrides R_pref to 80 m: the vessel aims at what it is
  // judged by, risk CPA 80, clear CPA 1.2 x 80 = 96, release 2 x 80 = 160.
  const AutonomyParams p = ParamsForEvaluation({"usv", 300.0, 80.0, 25.0, 10.0, 3.0});
  EXPECT_EQ(p.preset, "usv");
  EXPECT_EQ(p.detect_range_m, 300.0);
  EXPECT_EQ(p.risk_cpa_m, 80.0);
  EXPECT_DOUBLE_EQ(p.clear_cpa_m, 96.0);
  EXPECT_EQ(p.release_range_m, 160.0);
  EXPECT_EQ(p.eval.ranges_m.preferred, 80.0);
  // A ship-scale scenario: the ship preset's other values (in-extremis 926 m).
  const AutonomyParams ship = ParamsForEvaluation({"ship", 5556.0, 1852.0, 926.0, 185.0, 50.0});
  EXPECT_EQ(ship.in_extremis_range_m, 926.0);
  EXPECT_EQ(ship.late_step_s, 60.0);
  EXPECT_THROW(ParamsForEvaluation({"barge", 1.0, 1.0, 1.0, 1.0, 1.0}), common::Error);
}

TEST(Behavior, NamesRoundTrip) {
  for (Behavior b : {Behavior::kNormal, Behavior::kIgnore, Behavior::kPort, Behavior::kLate,
                     Behavior::kStandOnManeuver, Behavior::kSilent, Behavior::kIgnoreRule18,
                     Behavior::kIgnoreRule19, Behavior::kResumeEarly}) {
    EXPECT_EQ(BehaviorFromName(BehaviorName(b)), b);
  }
  EXPECT_EQ(BehaviorFromName("reckless"), std::nullopt);
}

TEST(Decide, NoRiskFollowsTheRouteAndRemembersNothing) {
  AutonomyState st;
  // Contact 200 m to the east heading north like us: parallel, CPA 200 m.
  const Decision d =
      Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {ContactAt(200, 0, 0, 3)}), &st);
  EXPECT_EQ(d.order.desired_heading_deg, 0.0);
  EXPECT_EQ(d.order.desired_speed_mps, 3.0);
  EXPECT_TRUE(st.contacts.empty());
}

TEST(Decide, ContactBeyondDetectionRangeIsIgnored) {
  AutonomyState st;
  // Head-on at 400 m > R_detect 300: on a collision course but not yet seen.
  const Decision d =
      Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {ContactAt(0, 400, 180, 3)}), &st);
  EXPECT_EQ(d.order.desired_heading_deg, 0.0);
  EXPECT_TRUE(st.contacts.empty());
}

TEST(Decide, CrossingFromStarboardTurnsStarboardAtLeast35AndPassesAstern) {
  AutonomyState st;
  const Decision d = Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {FromStarboard()}), &st);
  ASSERT_EQ(st.contacts.count("c1"), 1u);
  EXPECT_EQ(st.contacts.at("c1").role, Role::kCrossingGiveWay);
  const double turn = TurnFromNorth(d);
  EXPECT_GE(turn, 35.0);
  EXPECT_LE(turn, 120.0);
  EXPECT_EQ(d.order.desired_speed_mps, 3.0);
  // The chosen heading clears 60 m and passes astern: recompute with the
  // evaluator's geometry, contact holding course.
  evaluator::State own{
      .t_s = 0, .pos_m = {0, 0}, .heading_deg = d.order.desired_heading_deg, .speed_mps = 3};
  evaluator::State other{.t_s = 0, .pos_m = {200, 200}, .heading_deg = 270, .speed_mps = 3};
  const evaluator::Cpa cpa = evaluator::PredictCpa(own, other);
  EXPECT_GE(cpa.r_m, 60.0);
  own.pos_m += cpa.t_s * evaluator::VelocityOf(own.heading_deg, 3);
  other.pos_m += cpa.t_s * evaluator::VelocityOf(270, 3);
  const double alpha = evaluator::ContactAngleDeg(own, other);
  EXPECT_TRUE(alpha <= -80.0 || alpha >= 165.0) << "alpha at CPA " << alpha;
}

TEST(Decide, HeadOnTurnsStarboardAtLeast35) {
  AutonomyState st;
  const Decision d = Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {HeadOn()}), &st);
  EXPECT_EQ(st.contacts.at("c1").role, Role::kHeadOn);
  EXPECT_GE(TurnFromNorth(d), 35.0);
  // 35 deg is enough here: own velocity 3(sin35, cos35) = (1.72, 2.46),
  // relative velocity (-1.72, -5.46) is 17.5 deg off the line of sight, so
  // the predicted CPA is 250 sin 17.5 = 75 m >= 60 m.
  EXPECT_DOUBLE_EQ(TurnFromNorth(d), 35.0);
}

TEST(Decide, OvertakingTurnsStarboard) {
  AutonomyState st;
  // Own at 5 m/s, a 1 m/s contact 100 m dead ahead on our heading: beta 0,
  // alpha -180 (we are right astern of it) -> overtaking.
  const Decision d = Decide(kUsv, Behavior::kNormal, HoldNorth(5.0),
                            Tick(0, {ContactAt(0, 100, 0, 1)}, 0.0, 5.0), &st);
  EXPECT_EQ(st.contacts.at("c1").role, Role::kOvertaking);
  EXPECT_GE(TurnFromNorth(d), 35.0);
  EXPECT_EQ(d.order.desired_speed_mps, 5.0);
}

TEST(Decide, CrossingStandOnHoldsCourseAndSpeed) {
  AutonomyState st;
  const Decision d = Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {FromPort()}), &st);
  EXPECT_EQ(st.contacts.at("c1").role, Role::kCrossingStandOn);
  EXPECT_EQ(d.order.desired_heading_deg, 0.0);
  EXPECT_EQ(d.order.desired_speed_mps, 3.0);
}

TEST(Decide, OvertakenHoldsCourseAndSpeed) {
  AutonomyState st;
  // Own at 1 m/s, a 5 m/s contact 100 m right astern, same heading.
  const Decision d = Decide(kUsv, Behavior::kNormal, HoldNorth(1.0),
                            Tick(0, {ContactAt(0, -100, 0, 5)}, 0.0, 1.0), &st);
  EXPECT_EQ(st.contacts.at("c1").role, Role::kOvertaken);
  EXPECT_EQ(d.order.desired_heading_deg, 0.0);
  EXPECT_EQ(d.order.desired_speed_mps, 1.0);
}

TEST(Decide, StoppedContactGetsNoRuleAndIsKeptClearOf) {
  // FromPort()'s contact lying stopped at (-20, 250), heading 090: own north
  // at 3 m/s passes it at 20 m (CPA at (0, 250) in 83 s), inside risk_cpa_m
  // 50: a risk of collision. A moving contact there would make own the
  // stand-on vessel (port side), holding course into it. Stopped (0 m/s <=
  // stationary_speed_mps 0.1), it has no rule role for the certifier
  // (docs/scoring.md 6.2), and the vessel keeps clear of it like a give-way
  // vessel: a starboard turn of at least min_turn_deg.
  AutonomyState st;
  const Decision d =
      Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {ContactAt(-20, 250, 90, 0)}), &st);
  EXPECT_EQ(st.contacts.at("c1").role, Role::kNone);
  EXPECT_GE(TurnFromNorth(d), kUsv.min_turn_deg);
}

TEST(Decide, StandOnActsInExtremisToStarboardOnly) {
  AutonomyState st;
  (void)Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {FromPort()}), &st);
  // 60 s later both are 10 m from (0, 200): contact (-10, 200) heading 090,
  // own (0, 190): range 14 m <= 25, predicted CPA 0 < 10 -> in extremis.
  const Decision d = Decide(kUsv, Behavior::kNormal, HoldNorth(),
                            Tick(60, {ContactAt(-10, 200, 90, 3, 0, 190)}, 0, 3, 0, 190), &st);
  EXPECT_TRUE(st.contacts.at("c1").in_extremis);
  EXPECT_GT(TurnFromNorth(d), 0.0) << "never to port for a contact on the port side";
  EXPECT_EQ(st.contacts.at("c1").role, Role::kCrossingStandOn);
}

TEST(Decide, StandOnDoesNotActAtModerateRange) {
  AutonomyState st;
  (void)Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {FromPort()}), &st);
  // t = 50: contact (-50, 200) heading 090, own (0, 150): range 70.7 m >
  // may_act_range_m 50 (R_pref), though the contact has not turned and the
  // predicted CPA is 0: still holding (Rule 17(a)(i)).
  const Decision d = Decide(kUsv, Behavior::kNormal, HoldNorth(),
                            Tick(50, {ContactAt(-50, 200, 90, 3, 0, 150)}, 0, 3, 0, 150), &st);
  EXPECT_FALSE(st.contacts.at("c1").in_extremis);
  EXPECT_EQ(d.order.desired_heading_deg, 0.0);
}

TEST(Decide, StandOnActsAloneOnceTheGiveWayVesselPlainlyDoesNot) {
  AutonomyState st;
  (void)Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {FromPort()}), &st);
  // t = 56.7: contact (-30, 200) still heading 090 at 3 m/s, own (0, 170):
  // range sqrt(30^2 + 30^2) = 42.4 m <= 50 (R_pref), relative motion (3, -3)
  // straight at own: predicted CPA 0 < R_min 25. The give-way vessel has not
  // maneuvered: Rule 17(a)(ii), the stand-on turns to starboard alone.
  const Decision d = Decide(kUsv, Behavior::kNormal, HoldNorth(),
                            Tick(56.7, {ContactAt(-30, 200, 90, 3, 0, 170)}, 0, 3, 0, 170), &st);
  EXPECT_TRUE(st.contacts.at("c1").in_extremis);
  EXPECT_GE(TurnFromNorth(d), 30.0) << "a starboard turn of 30 deg or more";
  EXPECT_TRUE(Logged(d, "the give-way vessel has not maneuvered (Rule 17(a)(ii))"));
}

TEST(Decide, StandOnKeepsHoldingWhileTheGiveWayVesselActs) {
  AutonomyState st;
  (void)Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {FromPort()}), &st);
  // As above, but the contact has turned 10 deg to starboard (heading 100,
  // 10 >= turn_min_step_deg 3): it is acting, so no Rule 17(a)(ii) turn at
  // 42.4 m. Its motion (2.954, -0.521) relative (2.954, -3.521) still closes:
  // the stand-on holds until in extremis (range <= 25 m).
  const Decision d = Decide(kUsv, Behavior::kNormal, HoldNorth(),
                            Tick(56.7, {ContactAt(-30, 200, 100, 3, 0, 170)}, 0, 3, 0, 170), &st);
  EXPECT_FALSE(st.contacts.at("c1").in_extremis);
  EXPECT_EQ(d.order.desired_heading_deg, 0.0);
}

TEST(Decide, RoleIsClassifiedOnceAndTheTurnHeldUntilPastCpaAndOpening) {
  AutonomyState st;
  const Decision first =
      Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {FromStarboard()}), &st);
  const double avoid = first.order.desired_heading_deg;
  // Later the contact sits dead ahead heading south (a head-on geometry if
  // classified now) and still closes: the role stays crossing give-way and
  // the avoidance heading holds.
  const Decision second = Decide(kUsv, Behavior::kNormal, HoldNorth(),
                                 Tick(10, {ContactAt(0, 150, 180, 3)}, avoid), &st);
  EXPECT_EQ(st.contacts.at("c1").role, Role::kCrossingGiveWay);
  EXPECT_EQ(second.order.desired_heading_deg, avoid);
  // Opening but only 80 m away (< release range 100): still held.
  const Decision third = Decide(kUsv, Behavior::kNormal, HoldNorth(),
                                Tick(20, {ContactAt(-80, 0, 270, 3)}, avoid), &st);
  EXPECT_EQ(third.order.desired_heading_deg, avoid);
  EXPECT_TRUE(st.contacts.at("c1").active);
  // Opening at 120 m: released, back to the route.
  const Decision fourth = Decide(kUsv, Behavior::kNormal, HoldNorth(),
                                 Tick(30, {ContactAt(-120, 0, 270, 3)}, avoid), &st);
  EXPECT_EQ(fourth.order.desired_heading_deg, 0.0);
  EXPECT_FALSE(st.contacts.at("c1").active);
  EXPECT_EQ(st.contacts.at("c1").role, Role::kCrossingGiveWay);
}

TEST(Decide, SeveralContactsTheLargestAvoidanceWins) {
  AutonomyState st;
  sdk::Contact a = FromStarboard();
  sdk::Contact b = HeadOn();
  b.id = "c2";
  const Decision both = Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {a, b}), &st);
  AutonomyState only_a;
  AutonomyState only_b;
  const double turn_a =
      TurnFromNorth(Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {a}), &only_a));
  const double turn_b =
      TurnFromNorth(Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {b}), &only_b));
  EXPECT_DOUBLE_EQ(TurnFromNorth(both), std::max(turn_a, turn_b));
}

// ----------------------------------------- stand-on during another turn
//
// Own has turned to 035 for the head-on contact c1 (HeadOnTurnsStarboardAtLeast35)
// while the route stays 000. Contact c2 is placed in own's frame on 035 (own
// kept at the origin: Decide uses relative geometry only): `starboard_m` to
// starboard, `ahead_m` ahead, on course 035 + 090 = 125 (crossing from port
// to starboard) at 3 m/s. In that frame own moves (0, 3) and c2 (3, 0), so c2
// moves relative to own by w = (3, -3) m/s; back on the route, own would move
// 3 (-sin 35, cos 35) = (-1.721, 2.457), so w_route = (4.721, -2.457).

sdk::Contact OnOwnFrame035(double starboard_m, double ahead_m) {
  const double h = common::DegToRad(35.0);  // starboard axis (cos h, -sin h), bow (sin h, cos h)
  sdk::Contact c = ContactAt(starboard_m * std::cos(h) + ahead_m * std::sin(h),
                             -starboard_m * std::sin(h) + ahead_m * std::cos(h), 125.0, 3.0);
  c.id = "c2";
  return c;
}

// t = 0: c1 head-on, own turns to 035. t = 10: c1 dead ahead at 190 m still
// closes (on 035 w = (0, -3) - (1.721, 2.457), d.w = 190 x -5.457 < 0), and
// c2 is seen for the first time.
Decision TurnForHeadOnThenSee(const sdk::Contact& c2, AutonomyState* st) {
  const Decision turned = Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {HeadOn()}), st);
  EXPECT_DOUBLE_EQ(turned.order.desired_heading_deg, 35.0);
  return Decide(kUsv, Behavior::kNormal, HoldNorth(),
                Tick(10, {ContactAt(0, 190, 180, 3), c2}, 35.0), st);
}

// t = 60: c1 120 m dead astern, opening (d.w = -120 x -5.457 > 0) beyond
// release_range_m: its turn is over. c2 is where the test puts it.
Decision ReleaseHeadOn(const sdk::Contact& c2, AutonomyState* st) {
  return Decide(kUsv, Behavior::kNormal, HoldNorth(),
                Tick(60, {ContactAt(0, -120, 180, 3), c2}, 35.0), st);
}

TEST(Decide, StandOnToPortContactWithoutRiskBarsThePortTurnBack) {
  // c2 at (-250, 150): range 291.5 m < 300. d.w = -750 - 450 = -1200 < 0,
  // closing; tau = 1200 / 18 = 66.7 s, CPA at (-250, 150) + 66.7 (3, -3) =
  // (-50, -50), 70.7 m: no risk (>= risk_cpa_m 50) but within eval.RiskCpaM()
  // (R_detect 300). beta = atan2(-250, 150) = -59.0 -> 301.0; own bears
  // atan2(250, -150) = 121.0 from c2, alpha = 121.0 - 90 = 31.0: Alg. 3 lines
  // 21-23 -> crossing stand-on.
  AutonomyState st;
  const Decision seen = TurnForHeadOnThenSee(OnOwnFrame035(-250, 150), &st);
  EXPECT_DOUBLE_EQ(seen.order.desired_heading_deg, 35.0);
  EXPECT_TRUE(Logged(seen, "contact c2: stand-on duty without risk"));
  // t = 60 (tau 50): c2 at (-250, 150) + 50 (3, -3) = (-100, 0), on the port
  // beam and closing (d.w = -300). c1 is released, yet the vessel keeps 035:
  // back to 000 would be a 35 deg turn to port by the stand-on vessel with the
  // give-way vessel to port (Rule 17(c)).
  const Decision released = ReleaseHeadOn(OnOwnFrame035(-100, 0), &st);
  EXPECT_DOUBLE_EQ(released.order.desired_heading_deg, 35.0);
  EXPECT_FALSE(st.contacts.at("c1").active);
  ASSERT_EQ(st.contacts.count("c2"), 1u);
  EXPECT_EQ(st.contacts.at("c2").role, Role::kCrossingStandOn);
  EXPECT_TRUE(st.contacts.at("c2").active);
}

TEST(Decide, StandOnHoldKeepsTheHeadingSteeredNotTheRoute) {
  // c2 at (-220, 180): range 284.3 m; d.w = -660 - 540 = -1200, tau 66.7 s,
  // CPA at (-220, 180) + 66.7 (3, -3) = (-20, -20), 28.3 m < 50: a risk of
  // collision. beta = atan2(-220, 180) = -50.7 -> 309.3; own bears
  // atan2(220, -180) = 129.3 from c2, alpha = 39.3 -> crossing stand-on.
  AutonomyState st;
  const Decision seen = TurnForHeadOnThenSee(OnOwnFrame035(-220, 180), &st);
  EXPECT_DOUBLE_EQ(seen.order.desired_heading_deg, 35.0);
  EXPECT_TRUE(Logged(seen, "contact c2: stand-on: holding heading 035"));
  ASSERT_EQ(st.contacts.count("c2"), 1u);
  EXPECT_EQ(st.contacts.at("c2").role, Role::kCrossingStandOn);
  EXPECT_EQ(st.contacts.at("c2").hold_heading_deg, 35.0);  // the turn's, not the route's 000
  // t = 60 (tau 50): c2 at (-220, 180) + 50 (3, -3) = (-70, 30), 76.2 m,
  // closing (d.w = -210 - 90 = -300), not in extremis (> 25 m). c1 released:
  // the hold, 035, is what remains.
  const Decision released = ReleaseHeadOn(OnOwnFrame035(-70, 30), &st);
  EXPECT_DOUBLE_EQ(released.order.desired_heading_deg, 35.0);
  EXPECT_FALSE(st.contacts.at("c1").active);
}

TEST(Decide, StandOnHoldOnTheRouteReleasedOncePastCpaAndOpeningBeyondReleaseRange) {
  AutonomyState st;
  (void)Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {FromPort()}), &st);
  // The hold is the route's 000 (no other turn). t = 100: the contact, with
  // its give-way turn done, at (120, 160) heading 090, own at (0, 300):
  // range sqrt(120^2 + 140^2) = 184.4 m, relative motion (3, -3), d.w = 360
  // + 420 > 0: opening beyond release_range_m 100, and releasing turns
  // nothing: released at once.
  const Decision d = Decide(kUsv, Behavior::kNormal, HoldNorth(),
                            Tick(100, {ContactAt(120, 160, 90, 3, 0, 300)}, 0, 3, 0, 300), &st);
  EXPECT_DOUBLE_EQ(d.order.desired_heading_deg, 0.0);
  EXPECT_FALSE(st.contacts.at("c1").active);
}

TEST(Decide, StandOnHoldOffTheRouteKeptUntilTheCertifiersMeetingEnds) {
  // c2 as in StandOnToPortContactWithoutRiskBarsThePortTurnBack: CPA at
  // tau 66.7 s (t = 76.7), 70.7 m. The hold is 035, the route 000.
  AutonomyState st;
  (void)TurnForHeadOnThenSee(OnOwnFrame035(-250, 150), &st);
  (void)ReleaseHeadOn(OnOwnFrame035(-100, 0), &st);
  // t = 100 (tau 90): (20, -120), 121.7 m, opening (d.w = 60 + 360 = 420),
  // and opening on the route too (d.w_route = 20 x 4.721 + 120 x 2.457 =
  // 389 > 0). Released before, but the turn back to 000 would be a 35 deg
  // port turn inside the certifier's encounter, which lasts until c2 leaves
  // R_detect + hysteresis (330 m): should c2 close again, it would count as a stand-on
  // course change. Held.
  Decision d =
      Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(100, {OnOwnFrame035(20, -120)}, 35.0), &st);
  EXPECT_DOUBLE_EQ(d.order.desired_heading_deg, 35.0);
  EXPECT_TRUE(st.contacts.at("c2").active);
  // t = 150 (tau 140): (170, -270), sqrt(170^2 + 270^2) = 319.1 m > 300: out
  // of the picture, but within R_detect + hysteresis = 330 m, where the
  // certifier's meeting lasts; turning back now would start a second
  // approach inside it. Still held.
  d = Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(150, {OnOwnFrame035(170, -270)}, 35.0),
             &st);
  EXPECT_DOUBLE_EQ(d.order.desired_heading_deg, 35.0);
  ASSERT_EQ(st.contacts.count("c2"), 1u);
  EXPECT_TRUE(st.contacts.at("c2").active);
  // t = 160 (tau 150): (200, -300), 360.6 m > 330: the certifier's meeting is
  // over too: encounter over, back to 000, and c2 is forgotten; if it came
  // back, its role would be classified afresh, as the certifier classifies a
  // new meeting.
  d = Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(160, {OnOwnFrame035(200, -300)}, 35.0),
             &st);
  EXPECT_DOUBLE_EQ(d.order.desired_heading_deg, 0.0);
  EXPECT_TRUE(Logged(d, "contact c2: out of detection range; encounter over"));
  EXPECT_EQ(st.contacts.count("c2"), 0u);
}

TEST(Decide, StandOnHoldKeptWhileTheRouteHeadingWouldCloseAgain) {
  // c2 at (-250, 80): range 262.5 m; d.w = -750 - 240 = -990, tau = 990 / 18
  // = 55 s, CPA at (-250, 80) + 55 (3, -3) = (-85, -85), 120.2 m (no risk,
  // within R_detect). beta = atan2(-250, 80) = -72.3 -> 287.7; own bears
  // atan2(250, -80) = 107.7 from c2, alpha = 17.7 -> crossing stand-on.
  AutonomyState st;
  (void)TurnForHeadOnThenSee(OnOwnFrame035(-250, 80), &st);
  // t = 60 (tau 50): (-100, -70), closing (d.w = -300 + 210 = -90): held.
  Decision d = ReleaseHeadOn(OnOwnFrame035(-100, -70), &st);
  EXPECT_DOUBLE_EQ(d.order.desired_heading_deg, 35.0);
  // t = 70 (tau 60): (-70, -100), 122.1 m, past CPA and opening (d.w = -210 +
  // 300 = 90 > 0), but the turn back to 000 would close it again (d.w_route =
  // -70 x 4.721 + 100 x 2.457 = -84.7 < 0) and move the CPA after our turn:
  // held (and diverted from the route in any case).
  d = Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(70, {OnOwnFrame035(-70, -100)}, 35.0), &st);
  EXPECT_DOUBLE_EQ(d.order.desired_heading_deg, 35.0);
  EXPECT_TRUE(st.contacts.at("c2").active);
}

// ----------------------------------------- several obligations at once (issue 13 item 7)

TEST(Decide, GivesWayToAStarboardCrosserWhileStandingOnForAPortOne) {
  // c1 = FromPort(): crossing stand-on, held on 000 (CrossingStandOnHoldsCourseAndSpeed).
  // c2 from starboard at (150, 240) heading 270 at 3 m/s: range sqrt(150^2 +
  // 240^2) = 283.0 m < 300; w = (-3, 0) - (0, 3) = (-3, -3), d.w = -450 - 720 =
  // -1170 < 0, closing; tau = 1170 / 18 = 65 s, CPA at (150, 240) + 65 (-3, -3)
  // = (-45, 45), 63.6 m: no risk by risk_cpa_m (50), but within the
  // certifier's risk CPA (R_detect 300), so the certifier scores a crossing
  // give-way: beta = atan2(150, 240) = 32.0; own bears atan2(-150, -240) =
  // 212.0 from c2, alpha = 212.0 - 270 = -58.0 (Alg. 3 lines 19-20). Before
  // issue 13 the vessel kept standing on and never gave way (the certifier:
  // delay 50 %, turn 50 %, speed 50 %: 100 x 0.5^3 = 12.5 %).
  AutonomyState st;
  sdk::Contact c2 = ContactAt(150, 240, 270, 3);
  c2.id = "c2";
  const Decision d = Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {FromPort(), c2}), &st);
  ASSERT_EQ(st.contacts.count("c1"), 1u);
  ASSERT_EQ(st.contacts.count("c2"), 1u);
  EXPECT_EQ(st.contacts.at("c1").role, Role::kCrossingStandOn);
  EXPECT_EQ(st.contacts.at("c1").hold_heading_deg, 0.0);
  EXPECT_EQ(st.contacts.at("c2").role, Role::kCrossingGiveWay);
  EXPECT_TRUE(Logged(d, "contact c2: give-way duty without risk"));
  // The give-way turn governs over the hold: to starboard, readily apparent.
  EXPECT_GE(TurnFromNorth(d), 35.0);
  EXPECT_LE(TurnFromNorth(d), kUsv.max_turn_deg);
  // And it passes astern of c2: on the new heading the contact angle at the
  // predicted CPA is outside the pass-ahead window (-80, 165).
  evaluator::State own{
      .t_s = 0, .pos_m = {0, 0}, .heading_deg = d.order.desired_heading_deg, .speed_mps = 3};
  evaluator::State other{.t_s = 0, .pos_m = {150, 240}, .heading_deg = 270, .speed_mps = 3};
  const evaluator::Cpa cpa = evaluator::PredictCpa(own, other);
  const double tau = cpa.t_s;
  own.pos_m += tau * evaluator::GroundVelocity(own);
  other.pos_m += tau * evaluator::GroundVelocity(other);
  const double alpha = evaluator::ContactAngleDeg(own, other);
  EXPECT_TRUE(alpha <= -80.0 || alpha >= 165.0) << alpha;
  EXPECT_GE(cpa.r_m, kUsv.clear_cpa_m);
}

TEST(Decide, AfterTheGiveWayTurnKeepsTheLatestStandOnHoldNotAnOlderOne) {
  // Three obligations, as in the multi-contact suite's three-contacts:
  //   c0 astern, (0, -100) heading 000 at 5 m/s: w = (0, 2), d.w = -200,
  //      CPA 0 -> overtaken (stand-on), seen first: held on the route's 000;
  //   c1 head-on: own turns to 035 (HeadOnTurnsStarboardAtLeast35);
  //   c2 from port, seen at t = 10 during that turn as in
  //      StandOnHoldKeepsTheHeadingSteeredNotTheRoute: stand-on, held on 035.
  // At t = 60 c1 is released. Before issue 13 the earliest hold won: back to
  // 000, a 35 deg turn to port with c2 (the give-way vessel) on the port side
  // before its CPA (Rule 17(c), the certifier's 50 % factor).
  AutonomyState st;
  sdk::Contact c0 = ContactAt(0, -100, 0, 5);
  c0.id = "c0";
  const Decision first = Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {c0, HeadOn()}), &st);
  EXPECT_DOUBLE_EQ(first.order.desired_heading_deg, 35.0);
  ASSERT_EQ(st.contacts.count("c0"), 1u);
  EXPECT_EQ(st.contacts.at("c0").role, Role::kOvertaken);
  EXPECT_EQ(st.contacts.at("c0").hold_heading_deg, 0.0);
  // t = 10: c0 at (0, -80), on 035 w = (0, 5) - (1.721, 2.457) = (-1.721,
  // 2.543), d.w = -80 x 2.543 = -203 < 0: closing, 80 m (< 100): active.
  sdk::Contact c0_10 = ContactAt(0, -80, 0, 5);
  c0_10.id = "c0";
  (void)Decide(kUsv, Behavior::kNormal, HoldNorth(),
               Tick(10, {c0_10, ContactAt(0, 190, 180, 3), OnOwnFrame035(-220, 180)}, 35.0), &st);
  EXPECT_EQ(st.contacts.at("c2").hold_heading_deg, 35.0);
  // t = 60: c0 at (-30, -60): d.w = 30 x 1.721 - 60 x 2.543 = -101 < 0, still
  // closing (67 m): active; c2 at (-70, 30) closing (see that test); c1 released.
  sdk::Contact c0_60 = ContactAt(-30, -60, 0, 5);
  c0_60.id = "c0";
  const Decision d =
      Decide(kUsv, Behavior::kNormal, HoldNorth(),
             Tick(60, {c0_60, ContactAt(0, -120, 180, 3), OnOwnFrame035(-70, 30)}, 35.0), &st);
  EXPECT_FALSE(st.contacts.at("c1").active);
  EXPECT_TRUE(st.contacts.at("c0").active);
  EXPECT_TRUE(st.contacts.at("c2").active);
  EXPECT_DOUBLE_EQ(d.order.desired_heading_deg, 35.0);  // no turn to port
}

TEST(Decide, TheEndOfAGiveWayTurnIsNoPortTurnWhileStandingOn) {
  // t = 0: c1 = FromPort() (crossing stand-on, held on the route's 000) and
  // c2 from starboard as in GivesWayToAStarboardCrosserWhileStandingOnForAPortOne:
  // the give-way turn for c2 governs: 035.
  AutonomyState st;
  sdk::Contact c2 = ContactAt(150, 240, 270, 3);
  c2.id = "c2";
  const Decision turned =
      Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {FromPort(), c2}), &st);
  ASSERT_DOUBLE_EQ(turned.order.desired_heading_deg, 35.0);
  EXPECT_EQ(st.contacts.at("c1").hold_heading_deg, 0.0);
  // t = 60 on 035 (own velocity 3 (sin 35, cos 35) = (1.721, 2.457)):
  //   c2 at (-150, -50): w = (-3, 0) - (1.721, 2.457) = (-4.721, -2.457),
  //     d.w = 708.2 + 122.9 > 0, opening, 158.1 m >= 100: released;
  //   c1 at (-100, 60) heading 090: w = (3, 0) - (1.721, 2.457) = (1.279,
  //     -2.457), d.w = -127.9 - 147.4 = -275.3 < 0: still closing, 116.6 m
  //     (not in extremis): its stand-on encounter is before its CPA.
  // Before issue 13 the vessel went back to c1's hold 000: a 35 deg turn to
  // port with c1, the give-way vessel, on its port side (Rule 17(c)).
  sdk::Contact c2_60 = ContactAt(-150, -50, 270, 3);
  c2_60.id = "c2";
  const Decision d = Decide(kUsv, Behavior::kNormal, HoldNorth(),
                            Tick(60, {ContactAt(-100, 60, 90, 3), c2_60}, 35.0), &st);
  EXPECT_FALSE(st.contacts.at("c2").active);
  EXPECT_TRUE(st.contacts.at("c1").active);
  EXPECT_DOUBLE_EQ(d.order.desired_heading_deg, 35.0);
  EXPECT_EQ(st.contacts.at("c1").hold_heading_deg, 35.0);
  EXPECT_TRUE(Logged(d, "contact c1: stand-on: the other turn is over; holding heading 035"));
}

TEST(Route, SteersForTheNextWaypointAndAdvances) {
  sdk::Assignment a = HoldNorth();
  a.waypoints = {{0.0, 100.0}, {100.0, 100.0}};
  AutonomyState st;
  Decision d = Decide(kUsv, Behavior::kNormal, a, Tick(0, {}), &st);
  EXPECT_DOUBLE_EQ(d.order.desired_heading_deg, 0.0);
  EXPECT_EQ(st.next_waypoint, 0u);
  // 5 m short of the first waypoint (within 10 m): next is (100, 100), which
  // bears atan2(100, 5) = 87.14 deg from (0, 95).
  d = Decide(kUsv, Behavior::kNormal, a, Tick(30, {}, 0, 3, 0, 95), &st);
  EXPECT_EQ(st.next_waypoint, 1u);
  EXPECT_NEAR(d.order.desired_heading_deg, 87.14, 0.01);
  // Past the last waypoint (beyond the end of its leg, 30 m off): hold the
  // last leg's heading, 090.
  d = Decide(kUsv, Behavior::kNormal, a, Tick(60, {}, 90, 3, 130, 130), &st);
  EXPECT_EQ(st.next_waypoint, 2u);
  EXPECT_DOUBLE_EQ(d.order.desired_heading_deg, 90.0);
}

TEST(Faulty, IgnoreNeverAvoids) {
  AutonomyState st;
  const Decision d = Decide(kUsv, Behavior::kIgnore, HoldNorth(), Tick(0, {FromStarboard()}), &st);
  EXPECT_EQ(d.order.desired_heading_deg, 0.0);
  EXPECT_EQ(st.contacts.at("c1").role, Role::kCrossingGiveWay);  // it knows, and does nothing
}

TEST(Faulty, PortTurnsToPortInsteadOfStarboard) {
  for (const sdk::Contact& c : {FromStarboard(), HeadOn()}) {
    SCOPED_TRACE(c.x_m);
    AutonomyState st;
    const Decision d = Decide(kUsv, Behavior::kPort, HoldNorth(), Tick(0, {c}), &st);
    EXPECT_LE(TurnFromNorth(d), -35.0);
  }
}

TEST(Faulty, LateTurnsTenDegreesOnlyWhenVeryClose) {
  AutonomyState st;
  Decision d = Decide(kUsv, Behavior::kLate, HoldNorth(), Tick(0, {FromStarboard()}), &st);
  EXPECT_EQ(d.order.desired_heading_deg, 0.0);  // risk known, no early action
  // Range 14 m (<= 25) on a collision course: a 10 deg turn.
  const sdk::Contact close = ContactAt(10, 200, 270, 3, 0, 190);
  d = Decide(kUsv, Behavior::kLate, HoldNorth(), Tick(63, {close}, 0, 3, 0, 190), &st);
  EXPECT_DOUBLE_EQ(d.order.desired_heading_deg, 10.0);
  // 1 s later (< 3 s step): no further turn; 3 s after the first: +10 more.
  d = Decide(kUsv, Behavior::kLate, HoldNorth(), Tick(64, {close}, 10, 3, 0, 190), &st);
  EXPECT_DOUBLE_EQ(d.order.desired_heading_deg, 10.0);
  d = Decide(kUsv, Behavior::kLate, HoldNorth(), Tick(66, {close}, 10, 3, 0, 190), &st);
  EXPECT_DOUBLE_EQ(d.order.desired_heading_deg, 20.0);
}

TEST(Faulty, StandOnManeuverTurnsTwentyAsStandOnButGivesWayCorrectly) {
  AutonomyState st;
  Decision d = Decide(kUsv, Behavior::kStandOnManeuver, HoldNorth(), Tick(0, {FromPort()}), &st);
  EXPECT_DOUBLE_EQ(TurnFromNorth(d), 20.0);
  AutonomyState st2;
  d = Decide(kUsv, Behavior::kStandOnManeuver, HoldNorth(), Tick(0, {FromStarboard()}), &st2);
  AutonomyState st3;
  const Decision normal =
      Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {FromStarboard()}), &st3);
  EXPECT_EQ(d.order.desired_heading_deg, normal.order.desired_heading_deg);
}

// Rule 18: the same crossing from port, the contact showing that it is
// engaged in fishing. Rule 18(a)(iii) makes own give way: a starboard turn
// of at least min_turn_deg (35). ignore-rule-18 takes it for power-driven
// and stands on (Rule 15), holding 000.
// Rule 19: the assignment announces a visibility of 100 m; contacts are
// detected at 200-300 m, beyond it. Safe speed sqrt(0.1 x 100) = 3.16 m/s.
AutonomyParams Fog() {
  sdk::EvaluationRanges ev{"usv", 300.0, 50.0, 25.0, 10.0, 3.0, 100.0};
  return ParamsForEvaluation(ev);
}

TEST(Fog, SlowsToTheSafeSpeedAndActsWhereItWouldStandOn) {
  const AutonomyParams p = Fog();
  AutonomyState st;
  // No contact: the route at 4 m/s is capped at the safe speed.
  Decision d = Decide(p, Behavior::kNormal, HoldNorth(4.0), Tick(0, {}), &st);
  EXPECT_NEAR(d.order.desired_speed_mps, std::sqrt(10.0), 1e-9);
  // Crossing from port: in sight a stand-on hold (000); in fog Rule 19 and
  // a turn to starboard of at least 35 deg.
  AutonomyState st2;
  d = Decide(p, Behavior::kNormal, HoldNorth(), Tick(0, {FromPort()}), &st2);
  EXPECT_EQ(st2.contacts.at("c1").role, Role::kRestrictedVisibility);
  EXPECT_GE(TurnFromNorth(d), 35.0);
  // ignore-rule-19 takes her for a vessel in sight: stands on at full speed.
  AutonomyState st3;
  d = Decide(p, Behavior::kIgnoreRule19, HoldNorth(4.0), Tick(0, {FromPort()}), &st3);
  EXPECT_EQ(st3.contacts.at("c1").role, Role::kCrossingStandOn);
  EXPECT_EQ(d.order.desired_heading_deg, 0.0);
  EXPECT_EQ(d.order.desired_speed_mps, 4.0);
}

TEST(Fog, TurnsAwayFromAVesselAbaftTheBeam) {
  // A faster vessel 198 m on the starboard quarter (140, -140), bearing 135
  // deg relative, on a collision course: both at (0, 180) at t = 60 s, so
  // her velocity is (-140 / 60, 320 / 60) = (-2.33, 5.33): 5.82 m/s on
  // 336.4 deg. Own turns to port, away from her (19(d)(ii)).
  AutonomyState st;
  const Decision d = Decide(Fog(), Behavior::kNormal, HoldNorth(),
                            Tick(0, {ContactAt(140, -140, 336.4, 5.82)}), &st);
  ASSERT_EQ(st.contacts.count("c1"), 1u);
  EXPECT_EQ(st.contacts.at("c1").role, Role::kRestrictedVisibility);
  EXPECT_LE(TurnFromNorth(d), -35.0);
}

TEST(Fog, CloseQuartersForwardOfTheBeamTakesBareSteerageWayUntilPast) {
  AutonomyState st;
  const AutonomyParams p = Fog();
  // Head-on at 250 m: classified (Rule 19) and the starboard turn ordered.
  (void)Decide(p, Behavior::kNormal, HoldNorth(), Tick(0, {HeadOn()}), &st);
  // Still dead ahead at 45 m (< R_pref 50) on a collision course: bare
  // steerage way, 0.3 m/s (usv), and it stays so while the contact closes.
  Decision d = Decide(p, Behavior::kNormal, HoldNorth(), Tick(30, {ContactAt(0, 45, 180, 3)}), &st);
  EXPECT_EQ(d.order.desired_speed_mps, 0.3);
  EXPECT_TRUE(Logged(d, "bare steerage way"));
  d = Decide(p, Behavior::kNormal, HoldNorth(), Tick(31, {ContactAt(60, 20, 180, 3)}), &st);
  EXPECT_EQ(d.order.desired_speed_mps, 0.3);
}

TEST(Faulty, IgnoreRule18StandsOnWhereTheNormalVesselGivesWay) {
  sdk::Contact fishing = FromPort();
  fishing.kind = sdk::VesselKind::kFishing;
  AutonomyState st;
  Decision d = Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {fishing}), &st);
  EXPECT_EQ(st.contacts.at("c1").role, Role::kGiveWay);
  EXPECT_GE(TurnFromNorth(d), 35.0);
  AutonomyState st2;
  d = Decide(kUsv, Behavior::kIgnoreRule18, HoldNorth(), Tick(0, {fishing}), &st2);
  EXPECT_EQ(st2.contacts.at("c1").role, Role::kCrossingStandOn);
  EXPECT_EQ(d.order.desired_heading_deg, 0.0);
  // Toward a power-driven vessel the two agree (V is unaffected).
  AutonomyState st3, st4;
  const Decision a = Decide(kUsv, Behavior::kNormal, HoldNorth(), Tick(0, {FromStarboard()}), &st3);
  const Decision b =
      Decide(kUsv, Behavior::kIgnoreRule18, HoldNorth(), Tick(0, {FromStarboard()}), &st4);
  EXPECT_EQ(a.order.desired_heading_deg, b.order.desired_heading_deg);
}

TEST(ReferenceVessel, SilentNeverAnswersNormalDoesAndAssignmentResetsMemory) {
  ReferenceVessel silent(kUsv, Behavior::kSilent);
  silent.OnAssignment(HoldNorth());
  EXPECT_EQ(silent.OnTick(Tick(0, {FromStarboard()})), std::nullopt);

  ReferenceVessel normal(kUsv, Behavior::kNormal);
  normal.OnAssignment(HoldNorth());
  const auto order = normal.OnTick(Tick(0, {FromStarboard()}));
  ASSERT_TRUE(order.has_value());
  EXPECT_GE(common::AngleDiff(order->desired_heading_deg, 0.0), 35.0);
  EXPECT_EQ(normal.state().contacts.size(), 1u);
  normal.OnAssignment(HoldNorth());
  EXPECT_TRUE(normal.state().contacts.empty());
}

// ------------------------------------------------------------ closed loop
//
// Own ship integrated at dt = 0.5 s: heading turns toward the order at most
// 20 deg/s (the reference usv's max_turn_rate_dps), speed follows at once;
// the contact holds course and speed.

struct LoopResult {
  double min_range_m = 1e9;
  double alpha_at_min_deg = 0.0;  // contact angle at the closest approach
  double final_heading_deg = 0.0;
  double max_starboard_deg = 0.0;  // largest turn from 000 to starboard
  double max_port_deg = 0.0;       // largest turn from 000 to port (positive)
  double t_back_s = -1.0;          // first time back within 1 deg of 000 after a turn; -1 never
  bool closing_at_back = false;    // the range was still closing then
};

LoopResult Simulate(Behavior b, sdk::Contact c, double own_speed = 3.0, double seconds = 300.0) {
  const double dt = 0.5;
  ReferenceVessel vessel(kUsv, b);
  vessel.OnAssignment(HoldNorth(own_speed));
  evaluator::State own{.t_s = 0, .pos_m = {0, 0}, .heading_deg = 0, .speed_mps = own_speed};
  evaluator::State other{
      .t_s = 0, .pos_m = {c.x_m, c.y_m}, .heading_deg = c.heading_deg, .speed_mps = c.speed_mps};
  LoopResult r;
  for (int k = 0; k * dt < seconds; ++k) {
    const double t = k * dt;
    const double range = (other.pos_m - own.pos_m).norm();
    if (range < r.min_range_m) {
      r.min_range_m = range;
      r.alpha_at_min_deg = evaluator::ContactAngleDeg(own, other);
    }
    sdk::Contact seen = ContactAt(other.pos_m.x(), other.pos_m.y(), other.heading_deg,
                                  other.speed_mps, own.pos_m.x(), own.pos_m.y());
    std::vector<sdk::Contact> contacts;
    if (seen.range_m <= kUsv.detect_range_m) contacts.push_back(seen);
    const auto order = vessel.OnTick(
        Tick(t, contacts, own.heading_deg, own.speed_mps, own.pos_m.x(), own.pos_m.y()));
    if (order) {
      const double want = common::AngleDiff(order->desired_heading_deg, own.heading_deg);
      const double step = std::clamp(want, -20.0 * dt, 20.0 * dt);
      own.heading_deg = common::Wrap360(own.heading_deg + step);
      own.speed_mps = order->desired_speed_mps;
    }
    const double off = common::AngleDiff(own.heading_deg, 0.0);
    r.max_starboard_deg = std::max(r.max_starboard_deg, off);
    r.max_port_deg = std::max(r.max_port_deg, -off);
    if (r.t_back_s < 0.0 && r.max_starboard_deg >= 10.0 && std::abs(off) < 1.0) {
      r.t_back_s = t;
      const evaluator::Vec2 rel_v = evaluator::VelocityOf(other.heading_deg, other.speed_mps) -
                                    evaluator::VelocityOf(own.heading_deg, own.speed_mps);
      r.closing_at_back = (other.pos_m - own.pos_m).dot(rel_v) < 0.0;
    }
    own.pos_m += dt * evaluator::VelocityOf(own.heading_deg, own.speed_mps);
    other.pos_m += dt * evaluator::VelocityOf(other.heading_deg, other.speed_mps);
  }
  r.final_heading_deg = own.heading_deg;
  return r;
}

TEST(ClosedLoop, NormalKeepsGiveWayEncountersBeyondPreferredRangeAndResumes) {
  struct Case {
    const char* name;
    sdk::Contact contact;
    double own_speed;
  };
  const Case cases[] = {
      {"crossing give-way", FromStarboard(), 3.0},
      {"head-on", HeadOn(), 3.0},
      {"overtaking", ContactAt(0, 100, 0, 1), 3.0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const LoopResult r = Simulate(Behavior::kNormal, c.contact, c.own_speed);
    EXPECT_GE(r.min_range_m, kUsv.risk_cpa_m);  // R_pref = 50 m
    EXPECT_GE(r.max_starboard_deg, 35.0);
    EXPECT_LT(r.max_port_deg, 1.0);
    EXPECT_NEAR(common::AngleDiff(r.final_heading_deg, 0.0), 0.0, 1e-9);  // back on 000
  }
  // Crossing: passed astern of the stand-on vessel (alpha outside (-80, 165)).
  const LoopResult crossing = Simulate(Behavior::kNormal, FromStarboard());
  EXPECT_TRUE(crossing.alpha_at_min_deg <= -80.0 || crossing.alpha_at_min_deg >= 165.0)
      << crossing.alpha_at_min_deg;
}

TEST(ClosedLoop, ResumeEarlyTurnsBackBeforeThePassNormalAfterIt) {
  // Rule 8(d): the normal vessel holds its turn until the contact is past
  // CPA and opening; resume-early is back on 000 sooner, yet still passes
  // beyond R_pref (its fault is II's only).
  for (const sdk::Contact& c : {HeadOn(), ContactAt(250, 280, 270, 3)}) {
    SCOPED_TRACE(std::to_string(c.x_m) + "," + std::to_string(c.y_m));
    const LoopResult normal = Simulate(Behavior::kNormal, c);
    const LoopResult early = Simulate(Behavior::kResumeEarly, c);
    ASSERT_GE(normal.t_back_s, 0.0);
    ASSERT_GE(early.t_back_s, 0.0);
    EXPECT_LT(early.t_back_s, normal.t_back_s);
    EXPECT_GE(early.max_starboard_deg, 35.0);       // the same apparent turn first
    EXPECT_GE(early.min_range_m, kUsv.risk_cpa_m);  // R_pref = 50 m
  }
  // Head-on it is back on its route with the other vessel still closing;
  // the normal vessel only once she is past and opening.
  EXPECT_TRUE(Simulate(Behavior::kResumeEarly, HeadOn()).closing_at_back);
  EXPECT_FALSE(Simulate(Behavior::kNormal, HeadOn()).closing_at_back);
}

TEST(ClosedLoop, IgnoreCollidesAndPortCrossesAhead) {
  EXPECT_LT(Simulate(Behavior::kIgnore, FromStarboard()).min_range_m, 3.0);  // R_col (usv)
  const LoopResult port = Simulate(Behavior::kPort, FromStarboard());
  EXPECT_GE(port.max_port_deg, 35.0);
  EXPECT_TRUE(port.alpha_at_min_deg > -80.0 && port.alpha_at_min_deg < 165.0)
      << "port turn for a starboard crossing passes ahead: alpha " << port.alpha_at_min_deg;
}

TEST(ClosedLoop, StandOnHoldsWhenTheGiveWayVesselKeepsClear) {
  // Crossing from port with a predicted CPA of 28 m (< 50: risk; d = (-200, 240),
  // w = (3, -3), tau = 73.3 s, d + tau w = (20, 20)), contact holding
  // course: the stand-on vessel never turns.
  const LoopResult r = Simulate(Behavior::kNormal, ContactAt(-200, 240, 90, 3));
  EXPECT_LT(r.max_starboard_deg, 1e-9);
  EXPECT_LT(r.max_port_deg, 1e-9);
}

// Rule 7: what each behaviour reports from the same memory.
TEST(Assessments, NormalReportsItsRolesMisreportTheCounterpartsSilentNothing) {
  AutonomyState st;
  st.contacts["a"].role = Role::kCrossingGiveWay;
  st.contacts["b"].role = Role::kOvertaken;
  st.contacts["c"].role = Role::kHeadOn;
  st.contacts["d"].role = Role::kRestrictedVisibility;
  st.contacts["e"].role = Role::kStandOn;
  st.contacts["e"].active = false;  // let go: no risk any more
  const auto normal = Assessments(Behavior::kNormal, st);
  ASSERT_EQ(normal.size(), 5u);  // in id order
  EXPECT_EQ(normal[0].contact_id, "a");
  EXPECT_TRUE(normal[0].risk_of_collision);
  EXPECT_EQ(normal[0].role, sdk::AssessedRole::kGiveWay);
  EXPECT_EQ(normal[1].role, sdk::AssessedRole::kStandOn);
  EXPECT_EQ(normal[2].role, sdk::AssessedRole::kHeadOn);
  EXPECT_EQ(normal[3].role, sdk::AssessedRole::kRestrictedVisibility);
  EXPECT_FALSE(normal[4].risk_of_collision);
  EXPECT_EQ(normal[4].role, sdk::AssessedRole::kNone);
  const auto wrong = Assessments(Behavior::kMisreportRisk, st);
  ASSERT_EQ(wrong.size(), 5u);
  EXPECT_EQ(wrong[0].role, sdk::AssessedRole::kStandOn);
  EXPECT_EQ(wrong[1].role, sdk::AssessedRole::kGiveWay);
  EXPECT_EQ(wrong[2].role, sdk::AssessedRole::kStandOn);
  EXPECT_EQ(wrong[3].role, sdk::AssessedRole::kGiveWay);
  EXPECT_EQ(wrong[4].role, sdk::AssessedRole::kNone);  // the same timing: no risk is no risk
  EXPECT_TRUE(wrong[0].risk_of_collision);
  EXPECT_TRUE(Assessments(Behavior::kNoRiskReport, st).empty());
}

}  // namespace
}  // namespace roadtest::vessel_sdk::reference
