// Confirms the ROS 2 wire vessel's helm (ros2/interop/give_way.h): the CPA
// prediction, the one starboard turn taken at the first risk (the smallest of
// the ladder that clears), no action for distant or opening contacts, and the
// return to the route once the encounter is over. Expectations by hand.
#include "ros2/interop/give_way.h"

#include <gtest/gtest.h>

namespace {

using roadtest::ros2_interop::GiveWay;
using roadtest::ros2_interop::GiveWayParams;
using roadtest::ros2_interop::Kinematics;
using roadtest::ros2_interop::NormalizeHeading;
using roadtest::ros2_interop::PredictCpa;

TEST(Ros2GiveWay, CpaOfAHeadOnAndACrossingCollisionCourse) {
  // Head-on: 300 m ahead, closing at 2 + 2 = 4 m/s -> CPA 0 m in 300 / 4 = 75 s.
  const auto h = PredictCpa({0, 0, 0, 2}, {0, 300, 180, 2});
  EXPECT_NEAR(h.tcpa_s, 75.0, 1e-9);
  EXPECT_NEAR(h.dcpa_m, 0.0, 1e-9);
  // Crossing from starboard: contact at (212, 212) heading west at 2 m/s, own
  // north at 2 m/s: relative velocity (-2, -2), t = 848 / 8 = 106 s, CPA 0 m.
  const auto c = PredictCpa({0, 0, 0, 2}, {212, 212, 270, 2});
  EXPECT_NEAR(c.tcpa_s, 106.0, 1e-9);
  EXPECT_NEAR(c.dcpa_m, 0.0, 1e-9);
  // Opening: a contact astern going away is past its CPA (t < 0), at its present range.
  const auto o = PredictCpa({0, 0, 0, 2}, {0, -50, 180, 2});
  EXPECT_LT(o.tcpa_s, 0.0);
  EXPECT_NEAR(o.dcpa_m, 50.0, 1e-9);
}

TEST(Ros2GiveWay, HeadingsAreNormalisedToCompass) {
  EXPECT_DOUBLE_EQ(NormalizeHeading(370.0), 10.0);
  EXPECT_DOUBLE_EQ(NormalizeHeading(-30.0), 330.0);
  EXPECT_DOUBLE_EQ(NormalizeHeading(360.0), 0.0);
}

TEST(Ros2GiveWay, TurnsOnceToStarboardByTheSmallestTurnThatClears) {
  GiveWay helm({.detect_m = 300, .clear_cpa_m = 100, .min_turn_deg = 30});
  // Head-on at 300 m. Turn 30: own v = (1, 1.732), relative v = (-1, -3.732),
  // t = 1119.6 / 14.93 = 75.0 s, CPA (-75.0, 20.1) -> 77.6 m < 100: not enough.
  // Turn 40: own v = (1.286, 1.532), relative v = (-1.286, -3.532),
  // t = 1059.6 / 14.13 = 75.0 s, CPA (-96.4, 35.1) -> 102.6 m >= 100: chosen.
  EXPECT_DOUBLE_EQ(helm.Decide({0, 0, 0, 2}, 0.0, {{0, 300, 180, 2}}), 40.0);
  EXPECT_TRUE(helm.avoiding());
  // Held while the contact is in range, even once the turn has cleared it.
  EXPECT_DOUBLE_EQ(helm.Decide({20, 30, 40, 2}, 0.0, {{0, 200, 180, 2}}), 40.0);
  // Contact gone from the perception (beyond R_detect): back to the route.
  EXPECT_DOUBLE_EQ(helm.Decide({90, 140, 40, 2}, 0.0, {}), 0.0);
  EXPECT_FALSE(helm.avoiding());
}

TEST(Ros2GiveWay, NoActionForDistantPassingOrOpeningContacts) {
  GiveWay helm({.detect_m = 300, .clear_cpa_m = 100});
  EXPECT_DOUBLE_EQ(helm.Decide({0, 0, 0, 2}, 10.0, {{0, 400, 180, 2}}), 10.0);  // beyond 300 m
  EXPECT_DOUBLE_EQ(helm.Decide({0, 0, 0, 2}, 0.0, {{150, 250, 180, 2}}), 0.0);  // CPA 150 m
  EXPECT_DOUBLE_EQ(helm.Decide({0, 0, 0, 2}, 0.0, {{0, -50, 180, 2}}), 0.0);    // opening
  EXPECT_FALSE(helm.avoiding());
}

TEST(Ros2GiveWay, TakesTheLargestTurnWhenNoneClears) {
  // A contact 60 m ahead closing fast: no turn up to 90 deg gives 100 m.
  GiveWay helm({.detect_m = 300, .clear_cpa_m = 100, .min_turn_deg = 40, .max_turn_deg = 90});
  EXPECT_DOUBLE_EQ(helm.Decide({0, 0, 350, 2}, 350.0, {{0, 60, 180, 5}}), 80.0);  // 350 + 90
}

}  // namespace
