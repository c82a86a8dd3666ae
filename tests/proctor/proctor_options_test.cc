// ProctorOptions checked by the Proctor itself, before any DDS entity is
// created: a program that builds a Proctor in code gets the value named
// (usage.416), not a division by a zero clock rate.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "common/error.h"
#include "proctor/proctor.h"

namespace roadtest::proctor {
namespace {

// The message of the error the constructor throws for `rate` on the
// real-time clock, or "" when it constructs.
std::string ErrorFor(double rate, bool lockstep = false) {
  ProctorOptions o;
  o.lockstep = lockstep;
  o.clock_rate = rate;
  o.out_dir = ::testing::TempDir() + "/proctor-options-test";
  try {
    Proctor p(o);
    return "";
  } catch (const common::Error& e) {
    return e.what();
  }
}

TEST(ProctorOptions, ARealTimeClockRateOutsideTheRangeIsRefusedWithItsValue) {
  EXPECT_EQ(ErrorFor(0.0),
            "[roadtest.usage.416] ProctorOptions::clock_rate 0 must be a finite number in "
            "(0, 1e6] on the real-time clock");
  EXPECT_EQ(ErrorFor(-2.5),
            "[roadtest.usage.416] ProctorOptions::clock_rate -2.5 must be a finite number in "
            "(0, 1e6] on the real-time clock");
  EXPECT_NE(ErrorFor(std::numeric_limits<double>::quiet_NaN()).find("clock_rate nan "),
            std::string::npos);
  EXPECT_NE(ErrorFor(std::numeric_limits<double>::infinity()).find("clock_rate inf "),
            std::string::npos);
  // Just above the largest rate, 1e6 + 1.
  EXPECT_NE(ErrorFor(1000001.0).find("clock_rate 1000001 "), std::string::npos);
}

TEST(ProctorOptions, TheLargestRateAndAnyRateInLockStepAreAccepted) {
  EXPECT_EQ(ErrorFor(kMaxClockRate), "");
  EXPECT_EQ(ErrorFor(0.5), "");
  // Lock-step ignores the rate (its ticks are not paced), so 0 is no error.
  EXPECT_EQ(ErrorFor(0.0, /*lockstep=*/true), "");
}

TEST(RoleCheck, NeverMetPassesNoIntendedRole) {
  // As the dossier and `roadtest scenario check` judge it: a contact that
  // never came within R_detect did not produce the intended situation, not
  // even an intended none (a contact met without risk produces kNone).
  using evaluator::Role;
  EXPECT_FALSE((RoleCheck{"c", Role::kNone, std::nullopt, 0.0}.ok()));
  EXPECT_TRUE((RoleCheck{"c", Role::kNone, Role::kNone, 0.0}.ok()));
  EXPECT_FALSE((RoleCheck{"c", Role::kHeadOn, std::nullopt, 0.0}.ok()));
  EXPECT_TRUE((RoleCheck{"c", Role::kHeadOn, Role::kHeadOn, 10.0}.ok()));
  EXPECT_FALSE((RoleCheck{"c", Role::kNone, Role::kHeadOn, 10.0}.ok()));
  EXPECT_TRUE((RoleCheck{"c", std::nullopt, std::nullopt, 0.0}.ok()));
}

}  // namespace
}  // namespace roadtest::proctor
