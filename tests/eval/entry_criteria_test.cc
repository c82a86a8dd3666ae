// Unit tests of entry_criteria.h: the sectors of Alg. 3 (including every
// boundary, the wrap at 0/360 and at -180), the risk-of-collision gate, the
// pairing of the two vessels' roles, and real vessel states for every role.
// Defaults: alpha_crit_13 = 45, alpha_crit_14 = 13, alpha_crit_15 = 10 deg.
#include "evaluator/entry_criteria.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/angles.h"

namespace roadtest::evaluator {
namespace {

State At(double x_m, double y_m, double heading_deg, double speed_mps) {
  State s;
  s.t_s = 0.0;
  s.pos_m = Vec2(x_m, y_m);
  s.heading_deg = heading_deg;
  s.speed_mps = speed_mps;
  return s;
}

std::string Name(Role r) { return RoleName(r); }

// Range is decreasing: d . w < 0 with d = contact - own, w = v_contact - v_own.
bool Closing(const State& own, const State& contact) {
  return (contact.pos_m - own.pos_m).dot(GroundVelocity(contact) - GroundVelocity(own)) < 0.0;
}

struct SectorCase {
  double alpha_deg;
  double beta_deg;
  Role want;
  const char* why;
};

TEST(EntryCriteria, EverySectorAndBoundary) {
  // Confirms ClassifyPose over every sector of Alg. 3 with its strict boundaries.
  const EntryConfig e;  // 45 / 13 / 10
  const std::vector<SectorCase> cases = {
      // Overtaken (lines 12-13): 112.5 < beta < 247.5 and |alpha| < 45.
      {0.0, 180.0, Role::kOvertaken, "dead astern, pointing at us"},
      {30.0, 200.0, Role::kOvertaken, "port quarter"},
      {0.0, 112.5, Role::kNone, "beta = 112.5 exactly is not abaft the beam (strict)"},
      {0.0, 112.6, Role::kOvertaken, "just abaft the starboard beam sector limit"},
      {0.0, 112.4, Role::kCrossingGiveWay, "just forward of 112.5: starboard side, crossing"},
      {5.0, 247.5, Role::kNone,
       "beta = 247.5 exactly: not overtaken, beta^180 = -112.5 not > -112.5"},
      {5.0, 247.4, Role::kOvertaken, "just inside the overtaken sector on the port side"},
      {5.0, 247.6, Role::kCrossingStandOn, "just forward of 247.5: port side, beta^180 = -112.4"},
      {44.9, 180.0, Role::kOvertaken, "|alpha| = 44.9 < 45"},
      {45.0, 180.0, Role::kNone, "|alpha| = 45 is not < alpha_crit_13"},
      {-44.9, 180.0, Role::kOvertaken, "|alpha| = 44.9 < 45"},
      {-45.0, 180.0, Role::kNone, "|alpha| = 45 is not < alpha_crit_13"},
      // Overtaking (lines 14-16): 112.5 < alpha^360 < 247.5 and |beta^180| < 45.
      {-180.0, 0.0, Role::kOvertaking,
       "alpha = -180: dead astern of the contact, contact dead ahead"},
      {179.9, 0.0, Role::kOvertaking, "alpha = 179.9"},
      {180.0, 0.0, Role::kOvertaking, "alpha = 180 wraps to -180"},
      {-179.9, 0.0, Role::kOvertaking, "alpha = -179.9 -> alpha^360 = 180.1"},
      {112.5, 0.0, Role::kNone, "alpha^360 = 112.5 exactly (strict)"},
      {112.6, 0.0, Role::kOvertaking, "alpha^360 = 112.6"},
      {112.4, 0.0, Role::kCrossingStandOn,
       "alpha^360 = 112.4: we are on the contact's starboard bow"},
      {-112.5, 0.0, Role::kNone, "alpha^360 = 247.5 exactly (strict)"},
      {-112.6, 0.0, Role::kOvertaking, "alpha^360 = 247.4"},
      {-112.4, 0.0, Role::kNone, "alpha^360 = 247.6; beta = 0 is not > 0 for give-way"},
      {180.0, 44.9, Role::kOvertaking, "|beta^180| = 44.9 < 45"},
      {180.0, 45.0, Role::kNone, "|beta^180| = 45 is not < 45"},
      {180.0, 315.1, Role::kOvertaking, "beta^180 = -44.9"},
      {180.0, 315.0, Role::kNone, "beta^180 = -45"},
      // Head-on (lines 17-18): |beta^180| < 13 and |alpha| < 13.
      {0.0, 0.0, Role::kHeadOn, "reciprocal courses"},
      {0.0, 359.9, Role::kHeadOn, "beta = 359.9 -> beta^180 = -0.1"},
      {0.0, 0.1, Role::kHeadOn, "beta = 0.1"},
      {-0.1, 359.9, Role::kHeadOn, "both just to port"},
      {0.1, 0.1, Role::kHeadOn, "both just to starboard"},
      {12.9, 0.0, Role::kHeadOn, "|alpha| = 12.9 < 13"},
      {13.0, 0.0, Role::kCrossingStandOn,
       "|alpha| = 13 exactly is not head-on; alpha^360 = 13, beta^180 = 0"},
      {-12.9, 5.0, Role::kHeadOn, "|alpha| = 12.9"},
      {-13.0, 5.0, Role::kCrossingGiveWay,
       "|alpha| = 13 exactly is not head-on; beta = 5 starboard"},
      {0.0, 12.9, Role::kHeadOn, "|beta^180| = 12.9"},
      {0.0, 13.0, Role::kCrossingGiveWay, "|beta^180| = 13 exactly is not head-on"},
      {5.0, 347.1, Role::kHeadOn, "beta^180 = -12.9"},
      {5.0, 347.0, Role::kCrossingStandOn, "beta^180 = -13 exactly is not head-on"},
      {0.0, 347.0, Role::kNone, "beta^180 = -13, alpha^360 = 0 is not > 0 for stand-on"},
      // Crossing give-way (lines 19-20): 0 < beta < 112.5 and -112.5 < alpha < 10.
      {-90.0, 90.0, Role::kCrossingGiveWay,
       "canonical: contact on our starboard beam, we on its port beam"},
      {0.0, 90.0, Role::kCrossingGiveWay, "contact on our starboard beam pointing at us"},
      {-45.0, 45.0, Role::kCrossingGiveWay, "collision course from the starboard bow"},
      {-100.0, 100.0, Role::kCrossingGiveWay, "wide crossing"},
      {9.9, 45.0, Role::kCrossingGiveWay, "alpha = 9.9 < alpha_crit_15"},
      {10.0, 45.0, Role::kNone, "alpha = 10 exactly is not < alpha_crit_15"},
      {-112.4, 45.0, Role::kCrossingGiveWay, "alpha = -112.4 > -112.5"},
      {-112.5, 45.0, Role::kNone,
       "alpha = -112.5 is not > -112.5; alpha^360 = 247.5 not overtaking"},
      {-112.6, 45.0, Role::kNone, "alpha^360 = 247.4 but |beta^180| = 45 is not < 45"},
      {-112.6, 30.0, Role::kOvertaking, "alpha^360 = 247.4, |beta^180| = 30"},
      // Crossing stand-on (lines 21-23): 0 < alpha^360 < 112.5 and -112.5 < beta^180 < 10.
      {90.0, 270.0, Role::kCrossingStandOn,
       "canonical: contact on our port beam, we on its starboard beam"},
      {45.0, 315.0, Role::kCrossingStandOn, "collision course from the port bow"},
      {45.0, 0.0, Role::kCrossingStandOn, "contact dead ahead, we on its starboard bow"},
      {45.0, 9.9, Role::kCrossingStandOn, "beta^180 = 9.9 < alpha_crit_15"},
      {45.0, 10.0, Role::kNone, "beta^180 = 10 exactly is not < alpha_crit_15"},
      // Neither.
      {90.0, 90.0, Role::kNone, "each on the other's starboard beam"},
      {-90.0, 270.0, Role::kNone, "each on the other's port beam"},
      {180.0, 180.0, Role::kNone, "stern to stern"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("alpha = " + std::to_string(c.alpha_deg) +
                 ", beta = " + std::to_string(c.beta_deg) + ": " + c.why);
    EXPECT_EQ(Name(ClassifyPose(Pose{c.alpha_deg, c.beta_deg}, e)), Name(c.want));
  }
}

TEST(EntryCriteria, StarboardBowIsCrossingGiveWay) {
  // Confirms the header's example: alpha = -45, beta = 45, closing, CPA 100 m -> crossing give-way.
  const EvalConfig cfg;
  EXPECT_EQ(Name(ClassifyEncounter(Pose{-45.0, 45.0}, 100.0, true, cfg)), "crossing-give-way");
}

TEST(EntryCriteria, NoRiskOfCollisionIsNone) {
  // Confirms Alg. 3 lines 2-4: predicted CPA beyond R_detect (5556 m) or an opening pair -> none.
  const EvalConfig cfg;
  const Pose head_on{0.0, 0.0};
  EXPECT_EQ(Name(ClassifyEncounter(head_on, 100.0, true, cfg)), "head-on");
  EXPECT_EQ(Name(ClassifyEncounter(head_on, 5556.0, true, cfg)), "head-on");  // not > R_detect
  EXPECT_EQ(Name(ClassifyEncounter(head_on, 5556.1, true, cfg)), "none");     // > R_detect
  EXPECT_EQ(Name(ClassifyEncounter(head_on, 100.0, false, cfg)), "none");     // opening
  EvalConfig tight;
  tight.entry.risk_cpa_m = 1000.0;  // overrides R_detect as the risk range
  EXPECT_EQ(Name(ClassifyEncounter(head_on, 1000.0, true, tight)), "head-on");
  EXPECT_EQ(Name(ClassifyEncounter(head_on, 1500.0, true, tight)), "none");
}

TEST(EntryCriteria, ConfiguredCriticalAnglesMoveTheBoundaries) {
  // Confirms the alpha_crit values come from the configuration.
  EntryConfig e;
  e.alpha_crit_13_deg = 30.0;
  e.alpha_crit_14_deg = 20.0;
  e.alpha_crit_15_deg = 20.0;
  // |alpha| = 35 >= 30: no longer overtaken; stand-on needs beta^180 < 20, and -180 is not > -112.5
  EXPECT_EQ(Name(ClassifyPose(Pose{35.0, 180.0}, e)), "none");
  EXPECT_EQ(Name(ClassifyPose(Pose{29.9, 180.0}, e)), "overtaken");
  // |alpha|, |beta^180| = 15 < 20: head-on (with defaults it would be crossing give-way)
  EXPECT_EQ(Name(ClassifyPose(Pose{-15.0, 15.0}, e)), "head-on");
  EXPECT_EQ(Name(ClassifyPose(Pose{-15.0, 15.0}, EntryConfig{})), "crossing-give-way");
  // alpha = 15 < alpha_crit_15 = 20 at beta 45: give-way (with defaults: none)
  EXPECT_EQ(Name(ClassifyPose(Pose{15.0, 45.0}, e)), "crossing-give-way");
  EXPECT_EQ(Name(ClassifyPose(Pose{15.0, 45.0}, EntryConfig{})), "none");
}

// Grid of angles for the pairing property: every 2.5 deg plus each boundary and its
// neighbours 0.1 deg either side.
std::vector<double> PairingAngles() {
  std::vector<double> v;
  for (int k = -72; k < 72; ++k) v.push_back(2.5 * k);  // -180 .. 177.5
  for (double b : {112.5, 45.0, 13.0, 10.0, 0.0}) {
    for (double d : {-0.1, 0.0, 0.1}) {
      v.push_back(b + d);
      v.push_back(-(b + d));
    }
  }
  for (double x : {179.9, -179.9, 0.05, -0.05}) v.push_back(x);
  return v;
}

void CheckPairing(const EntryConfig& e) {
  const std::vector<double> angles = PairingAngles();
  int checked = 0;
  for (double a : angles) {
    for (double b : angles) {
      const Pose own{common::Wrap180(a), common::Wrap360(b)};
      // Seen from the contact: alpha' = beta^180, beta' = alpha^360.
      const Pose contact{common::Wrap180(own.beta_deg), common::Wrap360(own.alpha_deg)};
      const Role r_own = ClassifyPose(own, e);
      const Role r_contact = ClassifyPose(contact, e);
      EXPECT_EQ(Name(r_contact), Name(CounterpartRole(r_own)))
          << "own alpha = " << own.alpha_deg << ", beta = " << own.beta_deg;
      ++checked;
    }
  }
  EXPECT_GT(checked, 30000);  // (144 + 34)^2 = 31684 poses
}

TEST(EntryCriteria, RolesPairUpAcrossTheEncounter) {
  // Confirms the contact's role is the counterpart of ours over a dense grid (defaults).
  // The grid is every 2.5 deg plus every boundary value and its 0.1 deg neighbours.
  CheckPairing(EntryConfig{});
}

TEST(EntryCriteria, RolesPairUpForOtherValidConfigurations) {
  // Confirms the pairing property whenever alpha_crit_15 <= alpha_crit_14 (config.109's invariant).
  EntryConfig equal;
  equal.alpha_crit_13_deg = 30.0;
  equal.alpha_crit_14_deg = 20.0;
  equal.alpha_crit_15_deg = 20.0;
  CheckPairing(equal);
  EntryConfig wide;
  wide.alpha_crit_13_deg = 60.0;
  wide.alpha_crit_14_deg = 5.0;
  wide.alpha_crit_15_deg = 0.0;
  CheckPairing(wide);
}

TEST(EntryCriteria, CrossingLimitAboveHeadOnToleranceBreaksPairing) {
  // Confirms why config.109 exists: with alpha_crit_15 > alpha_crit_14 both can be give-way.
  // alpha_crit_15 = 10 > alpha_crit_14 = 5: the pose <7, 7> is its own counterpart.
  EntryConfig bad;
  bad.alpha_crit_14_deg = 5.0;
  bad.alpha_crit_15_deg = 10.0;
  // own: not head-on (7 >= 5), 0 < beta 7 < 112.5 and -112.5 < alpha 7 < 10 -> give-way
  EXPECT_EQ(Name(ClassifyPose(Pose{7.0, 7.0}, bad)), "crossing-give-way");
}

TEST(EntryCriteria, RoleNamesAndCounterparts) {
  // Confirms the role names round-trip and each role's counterpart and give-way/stand-on class.
  struct Case {
    Role role;
    const char* name;
    Role counterpart;
    bool give_way, stand_on;
  };
  const std::vector<Case> cases = {
      {Role::kNone, "none", Role::kNone, false, false},
      {Role::kHeadOn, "head-on", Role::kHeadOn, false, false},
      {Role::kOvertaking, "overtaking", Role::kOvertaken, true, false},
      {Role::kOvertaken, "overtaken", Role::kOvertaking, false, true},
      {Role::kCrossingGiveWay, "crossing-give-way", Role::kCrossingStandOn, true, false},
      {Role::kCrossingStandOn, "crossing-stand-on", Role::kCrossingGiveWay, false, true},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    EXPECT_EQ(Name(c.role), c.name);
    ASSERT_TRUE(RoleFromName(c.name).has_value());
    EXPECT_EQ(Name(*RoleFromName(c.name)), c.name);
    EXPECT_EQ(Name(CounterpartRole(c.role)), Name(c.counterpart));
    EXPECT_EQ(IsGiveWay(c.role), c.give_way);
    EXPECT_EQ(IsStandOn(c.role), c.stand_on);
  }
  EXPECT_FALSE(RoleFromName("head_on").has_value());
}

struct EncounterCase {
  const char* name;
  State own;
  State contact;
  Role want_own;
  Role want_contact;
};

TEST(EntryCriteria, RealStatesGiveTheIntendedRoleToBothVessels) {
  // Confirms PoseOf + PredictCpa + ClassifyEncounter give both vessels of real pairs their role.
  // Ship preset, R_detect = 5556 m.
  const EvalConfig cfg;
  const std::vector<EncounterCase> cases = {
      // Contact 2000 m ahead, 100 m to starboard, reciprocal course:
      // beta = atan(100/2000) = 2.86, alpha = 182.86 - 180 = 2.86 -> head-on; r_cpa = 100.
      {"head-on", At(0, 0, 0, 5), At(100, 2000, 180, 5), Role::kHeadOn, Role::kHeadOn},
      // Contact on the starboard bow heading west: beta = 45, alpha = 225 - 270 = -45 -> give-way;
      // from the contact beta' = 315, alpha' = 45 -> stand-on. Collision course, r_cpa = 0.
      {"crossing, own gives way", At(0, 0, 0, 5), At(2000, 2000, 270, 5), Role::kCrossingGiveWay,
       Role::kCrossingStandOn},
      // Contact on the port bow heading east: beta = 315, alpha = 135 - 90 = 45 -> stand-on.
      {"crossing, own stands on", At(0, 0, 0, 5), At(-2000, 2000, 90, 5), Role::kCrossingStandOn,
       Role::kCrossingGiveWay},
      // Own at 10 m/s behind a 5 m/s contact 1000 m ahead, 100 m to starboard, same course:
      // beta = 5.71, alpha = 185.71 -> -174.29 (alpha^360 = 185.71) -> overtaking;
      // contact: beta' = 185.71, alpha' = 5.71 -> overtaken. r_cpa = 100 at t = 200.
      {"overtaking", At(0, 0, 0, 10), At(100, 1000, 0, 5), Role::kOvertaking, Role::kOvertaken},
      // Mirror: a 10 m/s contact 1000 m astern, 100 m to port, same course.
      {"overtaken", At(0, 0, 0, 5), At(-100, -1000, 0, 10), Role::kOvertaken, Role::kOvertaking},
      // Crossing pose (beta 45, alpha -45) but the slow contact misses by far:
      // d = (8000, 8000), w = (-1, -5): r_cpa^2 = |d|^2 - (d.w)^2/|w|^2
      //   = 128e6 - 48000^2/26 = 128e6 - 88.615e6 = 39.385e6 -> r_cpa = 6275.7 > 5556 -> none.
      {"no risk: CPA beyond R_detect", At(0, 0, 0, 5), At(8000, 8000, 270, 1), Role::kNone,
       Role::kNone},
      // Overtaking pose (contact dead ahead, we dead astern of it) but the contact is faster:
      // w = (0, 5), d = (0, 1000): d.w > 0, opening -> none.
      {"no risk: opening", At(0, 0, 0, 5), At(0, 1000, 0, 10), Role::kNone, Role::kNone},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const Cpa cpa = PredictCpa(c.own, c.contact);
    const Role own =
        ClassifyEncounter(PoseOf(c.own, c.contact), cpa.r_m, Closing(c.own, c.contact), cfg);
    const Cpa cpa2 = PredictCpa(c.contact, c.own);
    const Role other =
        ClassifyEncounter(PoseOf(c.contact, c.own), cpa2.r_m, Closing(c.contact, c.own), cfg);
    EXPECT_EQ(Name(own), Name(c.want_own));
    EXPECT_EQ(Name(other), Name(c.want_contact));
    EXPECT_NEAR(cpa.r_m, cpa2.r_m, 1e-6);  // CPA is symmetric
  }
}

TEST(EntryCriteria, RealStatesCpaValues) {
  // Confirms the hand-computed CPAs the role cases above rely on.
  // Overtaking: d = (100, 1000), w = (0, -5): tau = 5000/25 = 200 s, r = |(100, 0)| = 100.
  Cpa c = PredictCpa(At(0, 0, 0, 10), At(100, 1000, 0, 5));
  EXPECT_NEAR(c.t_s, 200.0, 1e-9);
  EXPECT_NEAR(c.r_m, 100.0, 1e-9);
  // No risk: r = sqrt(128e6 - 48000^2/26) = sqrt(39384615.38) = 6275.716
  c = PredictCpa(At(0, 0, 0, 5), At(8000, 8000, 270, 1));
  EXPECT_NEAR(c.r_m, 6275.71632442189, 1e-6);
  // Head-on with 100 m offset: closing at 10 m/s over 2000 m -> t = 200 s, r = 100.
  c = PredictCpa(At(0, 0, 0, 5), At(100, 2000, 180, 5));
  EXPECT_NEAR(c.t_s, 200.0, 1e-9);
  EXPECT_NEAR(c.r_m, 100.0, 1e-9);
  // The poses the cases rely on: beta = atan2(100, 2000) = 2.8624 deg, alpha = 2.8624 deg.
  const Pose p = PoseOf(At(0, 0, 0, 5), At(100, 2000, 180, 5));
  EXPECT_NEAR(p.beta_deg, 2.862405226111748, 1e-9);
  EXPECT_NEAR(p.alpha_deg, 2.862405226111748, 1e-9);
}

}  // namespace
}  // namespace roadtest::evaluator
