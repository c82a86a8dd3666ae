// Unit tests of functions.h: the pose function library of paper Sect. 6.1
// (Eq. 14-17) with a steering angle, the ramps and Normalize.
// Every expectation is computed by hand; the arithmetic is in the comment.
#include "evaluator/functions.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace roadtest::evaluator {
namespace {

constexpr double kTol = 1e-12;

struct PoseCase {
  double phi_deg;
  double phi0_deg;
  double want;
};

void CheckPoseFunction(const char* name, double (*f)(double, double),
                       const std::vector<PoseCase>& cases) {
  const PoseFunction by_name = PoseFunctionOf(*kPoseFunctionNames.FromName(name));
  for (const auto& c : cases) {
    SCOPED_TRACE(std::string(name) + ": phi = " + std::to_string(c.phi_deg) +
                 ", phi0 = " + std::to_string(c.phi0_deg));
    EXPECT_NEAR(f(c.phi_deg, c.phi0_deg), c.want, kTol);
    EXPECT_NEAR(by_name(c.phi_deg, c.phi0_deg), c.want, kTol);
  }
}

TEST(Functions, SinSquaredIsEq14) {
  // Confirms Eq. 14, sin^2(phi + phi0).
  CheckPoseFunction("sin2", SinSquared,
                    {
                        {0.0, 0.0, 0.0},      // sin 0 = 0
                        {90.0, 0.0, 1.0},     // sin 90 = 1
                        {-90.0, 0.0, 1.0},    // (-1)^2 = 1
                        {30.0, 0.0, 0.25},    // 0.5^2
                        {45.0, 0.0, 0.5},     // (sqrt2/2)^2
                        {180.0, 0.0, 0.0},    // sin 180 = 0
                        {30.0, 60.0, 1.0},    // sin(30 + 60) = 1: the steering angle shifts phi
                        {90.0, -60.0, 0.25},  // sin(90 - 60) = 0.5 -> 0.25
                    });
}

TEST(Functions, PortStepIsEq15) {
  // Confirms Eq. 15 as documented: 1 on the port half [-180, 0) of (phi + phi0), 0 on starboard.
  CheckPoseFunction("step", PortStep,
                    {
                        {-90.0, 0.0, 1.0},   // port beam
                        {90.0, 0.0, 0.0},    // starboard beam
                        {0.0, 0.0, 0.0},     // 0 belongs to the starboard half
                        {-0.1, 0.0, 1.0},    // just to port
                        {-180.0, 0.0, 1.0},  // -180 is in [-180, 0)
                        {180.0, 0.0, 1.0},   // 180 wraps to -180
                        {270.0, 0.0, 1.0},   // 270 wraps to -90
                        {179.9, 0.0, 0.0},   // starboard quarter
                        {10.0, -20.0, 1.0},  // 10 - 20 = -10: port after steering
                        {-10.0, 20.0, 0.0},  // -10 + 20 = 10: starboard after steering
                    });
}

TEST(Functions, PortSquaredIsEq16) {
  // Confirms Eq. 16, ((sin(phi + phi0) - 1) / 2)^2: 1 at port beam, 0 at starboard beam.
  CheckPoseFunction("port2", PortSquared,
                    {
                        {-90.0, 0.0, 1.0},     // ((-1 - 1)/2)^2 = 1
                        {90.0, 0.0, 0.0},      // ((1 - 1)/2)^2 = 0
                        {0.0, 0.0, 0.25},      // ((0 - 1)/2)^2 = 0.25
                        {180.0, 0.0, 0.25},    // sin 180 = 0 -> 0.25
                        {30.0, 0.0, 0.0625},   // ((0.5 - 1)/2)^2 = 0.0625
                        {-30.0, 0.0, 0.5625},  // ((-0.5 - 1)/2)^2 = 0.5625
                        {270.0, 0.0, 1.0},     // sin 270 = -1
                        {0.0, 90.0, 0.0},      // steering: sin(0 + 90) = 1 -> 0
                        {90.0, 180.0, 1.0},  // starboard-to-starboard agreement: sin 270 = -1 -> 1
                    });
}

TEST(Functions, PortFourthIsEq17) {
  // Confirms Eq. 17, ((sin(phi + phi0) - 1) / 2)^4 = (Eq. 16)^2.
  CheckPoseFunction("port4", PortFourth,
                    {
                        {-90.0, 0.0, 1.0},          // 1^4
                        {90.0, 0.0, 0.0},           // 0^4
                        {0.0, 0.0, 0.0625},         // 0.5^4
                        {30.0, 0.0, 0.00390625},    // 0.25^4 = 0.0625^2
                        {-30.0, 0.0, 0.31640625},   // 0.75^4 = 0.5625^2
                        {60.0, -90.0, 0.31640625},  // sin(-30) = -0.5 -> 0.75^4
                    });
}

TEST(Functions, NoneIsConstantOne) {
  // Confirms "none" scores every pose 1.
  const PoseFunction f = PoseFunctionOf(*kPoseFunctionNames.FromName("none"));
  for (double phi : {-180.0, -90.0, 0.0, 45.0, 179.9}) EXPECT_EQ(f(phi, 0.0), 1.0);
}

TEST(Functions, UnknownPoseFunctionNameIsRefused) {
  // Confirms an unknown name is not a pose function (the configuration
  // loader turns that into config.105, tested in config_test).
  EXPECT_FALSE(kPoseFunctionNames.FromName("port3"));
  EXPECT_FALSE(kPoseFunctionNames.FromName(""));
}

TEST(Functions, RampsClampAndShape) {
  // Confirms the linear ramp clamp(u, 0, 1) and the quadratic ramp clamp(u, 0, 1)^2.
  struct Case {
    double u, linear, quadratic;
  };
  const std::vector<Case> cases = {
      {-0.5, 0.0, 0.0},  // clamped to 0
      {0.0, 0.0, 0.0},   // 0^2 = 0
      {0.3, 0.3, 0.09},  // 0.3^2 = 0.09
      {0.5, 0.5, 0.25},  // 0.5^2 = 0.25
      {1.0, 1.0, 1.0},   // 1^2 = 1
      {1.5, 1.0, 1.0},   // clamped to 1
  };
  const Ramp lin = RampOf(*kRampShapeNames.FromName("linear"));
  const Ramp quad = RampOf(*kRampShapeNames.FromName("quadratic"));
  for (const auto& c : cases) {
    SCOPED_TRACE("u = " + std::to_string(c.u));
    EXPECT_NEAR(LinearRamp(c.u), c.linear, kTol);
    EXPECT_NEAR(QuadraticRamp(c.u), c.quadratic, kTol);
    EXPECT_NEAR(lin(c.u), c.linear, kTol);
    EXPECT_NEAR(quad(c.u), c.quadratic, kTol);
  }
  EXPECT_FALSE(kRampShapeNames.FromName("cubic"));
}

TEST(Functions, NormalizeIsClampedPosition) {
  // Confirms Normalize(x, x0, x1) = clamp((x - x0) / (x1 - x0), 0, 1), and the x0 == x1 case.
  struct Case {
    double x, x0, x1, want;
  };
  const std::vector<Case> cases = {
      {5.0, 0.0, 10.0, 0.5},         // 5/10
      {-1.0, 0.0, 10.0, 0.0},        // below: clamped
      {11.0, 0.0, 10.0, 1.0},        // above: clamped
      {1389.0, 926.0, 1852.0, 0.5},  // (1389 - 926) / 926 = 0.5
      {3.0, 10.0, 0.0, 0.7},         // decreasing: (3 - 10) / (0 - 10) = 0.7
      {4.0, 5.0, 5.0, 0.0},          // x0 == x1, x < x1
      {5.0, 5.0, 5.0, 1.0},          // x0 == x1, x == x1
      {6.0, 5.0, 5.0, 1.0},          // x0 == x1, x > x1
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("x = " + std::to_string(c.x) + " in [" + std::to_string(c.x0) + ", " +
                 std::to_string(c.x1) + "]");
    EXPECT_NEAR(Normalize(c.x, c.x0, c.x1), c.want, kTol);
  }
}

}  // namespace
}  // namespace roadtest::evaluator
