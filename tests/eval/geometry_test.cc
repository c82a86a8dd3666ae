// Unit tests of angles.h and geometry.h: angle wrapping, compass velocity,
// relative bearing / contact angle (paper Fig. 2), predicted and segment CPA.
// Every expectation is computed by hand; the arithmetic is in the comment.
#include "evaluator/geometry.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/angles.h"
#include "tests/eval/synthetic.h"

namespace roadtest::evaluator {
namespace {

constexpr double kAngleTol = 1e-9;  // deg
constexpr double kLenTol = 1e-9;    // m, m/s, s

using testing::At;

struct AngleCase {
  double in_deg;
  double want_deg;
};

TEST(Angles, Wrap360MapsIntoZeroTo360) {
  // Confirms common::Wrap360 maps every angle into [0, 360), including -0, 360 and 540.
  const std::vector<AngleCase> cases = {
      {0.0, 0.0},       // already in range
      {-0.0, 0.0},      // negative zero
      {360.0, 0.0},     // 360 - 360 = 0
      {540.0, 180.0},   // 540 - 360 = 180
      {720.0, 0.0},     // 720 - 720 = 0
      {-180.0, 180.0},  // -180 + 360 = 180
      {-10.0, 350.0},   // -10 + 360 = 350
      {-360.0, 0.0},    // -360 + 360 = 0
      {-370.0, 350.0},  // -370 + 720 = 350
      {359.5, 359.5},   // already in range
      {1e-12, 1e-12},   // tiny positive stays
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("in = " + std::to_string(c.in_deg));
    const double w = common::Wrap360(c.in_deg);
    EXPECT_NEAR(w, c.want_deg, kAngleTol);
    EXPECT_GE(w, 0.0);
    EXPECT_LT(w, 360.0);
  }
}

TEST(Angles, Wrap360OfTinyNegativeStaysBelow360) {
  // Confirms the fmod rounding case: -1e-15 + 360 rounds to 360.0, which must map to 0, not 360.
  const double w = common::Wrap360(-1e-15);
  EXPECT_GE(w, 0.0);
  EXPECT_LT(w, 360.0);
}

TEST(Angles, Wrap180MapsIntoMinus180To180) {
  // Confirms common::Wrap180 maps into [-180, 180): both -180 and +180 give -180.
  const std::vector<AngleCase> cases = {
      {0.0, 0.0},        // already in range
      {-0.0, 0.0},       // negative zero
      {-180.0, -180.0},  // lower end is inside the domain
      {180.0, -180.0},   // upper end is outside: 180 - 360 = -180
      {190.0, -170.0},   // 190 - 360 = -170
      {-190.0, 170.0},   // -190 + 360 = 170
      {359.0, -1.0},     // 359 - 360 = -1
      {360.0, 0.0},      // 360 - 360 = 0
      {540.0, -180.0},   // 540 - 720 = -180
      {179.9, 179.9},    // just below the upper end
      {-179.9, -179.9},  // just above the lower end
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("in = " + std::to_string(c.in_deg));
    const double w = common::Wrap180(c.in_deg);
    EXPECT_NEAR(w, c.want_deg, kAngleTol);
    EXPECT_GE(w, -180.0);
    EXPECT_LT(w, 180.0);
  }
}

TEST(Angles, AngleDiffIsSignedShortestRotation) {
  // Confirms common::AngleDiff(to, from) is the shortest rotation, positive clockwise, in [-180,
  // 180).
  struct Case {
    double to_deg, from_deg, want_deg;
  };
  const std::vector<Case> cases = {
      {10.0, 350.0, 20.0},    // 350 -> 10 through north: +20
      {350.0, 10.0, -20.0},   // 10 -> 350 through north: -20
      {90.0, 0.0, 90.0},      // quarter turn to starboard
      {0.0, 90.0, -90.0},     // quarter turn to port
      {180.0, 0.0, -180.0},   // half turn: common::Wrap180(180) = -180
      {0.0, 180.0, -180.0},   // common::Wrap180(-180) = -180
      {270.0, 90.0, -180.0},  // common::Wrap180(180) = -180
      {45.0, 45.0, 0.0},      // no turn
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("to = " + std::to_string(c.to_deg) + ", from = " + std::to_string(c.from_deg));
    EXPECT_NEAR(common::AngleDiff(c.to_deg, c.from_deg), c.want_deg, kAngleTol);
  }
}

TEST(Angles, DegRadRoundTrip) {
  // Confirms 180 deg = pi rad and back.
  EXPECT_NEAR(common::DegToRad(180.0), std::numbers::pi, 1e-15);
  EXPECT_NEAR(common::RadToDeg(std::numbers::pi / 2.0), 90.0, 1e-12);
}

TEST(Geometry, VelocityOfUsesCompassConvention) {
  // Confirms velocity = v * (sin h, cos h): north is +y, east is +x, clockwise.
  struct Case {
    double course_deg, speed_mps, vx, vy;
  };
  const std::vector<Case> cases = {
      {0.0, 2.0, 0.0, 2.0},                                   // north
      {90.0, 2.0, 2.0, 0.0},                                  // east
      {180.0, 2.0, 0.0, -2.0},                                // south
      {270.0, 2.0, -2.0, 0.0},                                // west
      {30.0, 10.0, 5.0, 8.660254037844386},                   // 10 sin 30 = 5, 10 cos 30 = 8.660254
      {-45.0, 1.0, -0.7071067811865476, 0.7071067811865476},  // north-west
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("course = " + std::to_string(c.course_deg));
    const Vec2 v = VelocityOf(c.course_deg, c.speed_mps);
    EXPECT_NEAR(v.x(), c.vx, 1e-12);
    EXPECT_NEAR(v.y(), c.vy, 1e-12);
  }
}

TEST(Geometry, GroundVelocityPrefersCogSogWhenBothKnown) {
  // Confirms COG/SOG drive the ground velocity when both are set, else heading/speed.
  State s = At(0, 0, 0, /*heading=*/0, /*speed=*/5);
  Vec2 v = GroundVelocity(s);  // heading 0 at 5 m/s: (0, 5)
  EXPECT_NEAR(v.x(), 0.0, 1e-12);
  EXPECT_NEAR(v.y(), 5.0, 1e-12);

  s.cog_deg = 90.0;  // only COG known: still heading/speed
  v = GroundVelocity(s);
  EXPECT_NEAR(v.x(), 0.0, 1e-12);
  EXPECT_NEAR(v.y(), 5.0, 1e-12);

  s.sog_mps = 2.0;  // COG 90 at 2 m/s: (2, 0)
  v = GroundVelocity(s);
  EXPECT_NEAR(v.x(), 2.0, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
}

TEST(Geometry, TrueBearingIsCompass) {
  // Confirms the compass bearing of one point from another, in [0, 360).
  struct Case {
    double x, y, want_deg;
  };
  const std::vector<Case> cases = {
      {0, 1, 0.0},    {1, 1, 45.0},    {1, 0, 90.0},   {1, -1, 135.0},
      {0, -1, 180.0}, {-1, -1, 225.0}, {-1, 0, 270.0}, {-1, 1, 315.0},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("to = (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")");
    EXPECT_NEAR(TrueBearingDeg(Vec2(10, 20), Vec2(10 + c.x, 20 + c.y)), c.want_deg, kAngleTol);
  }
}

TEST(Geometry, Fig2aOwnPointingTheContact) {
  // Confirms paper Fig. 2a (own far west pointing the contact, contact north): alpha -90, beta 0.
  const State own = At(0, -10000, 0, /*heading=*/90, 5);  // heading east, at the contact
  const State contact = At(0, 0, 0, /*heading=*/0, 5);
  // beta = bearing own->contact (90) - own heading (90) = 0
  EXPECT_NEAR(RelativeBearingDeg(own, contact), 0.0, kAngleTol);
  // alpha = bearing contact->own (270) - contact heading (0) = 270 -> common::Wrap180 = -90
  EXPECT_NEAR(ContactAngleDeg(own, contact), -90.0, kAngleTol);
  const Pose p = PoseOf(own, contact);
  EXPECT_NEAR(p.alpha_deg, -90.0, kAngleTol);
  EXPECT_NEAR(p.beta_deg, 0.0, kAngleTol);
}

TEST(Geometry, Fig2bParallelTracks) {
  // Confirms paper Fig. 2b: same positions, both heading north: alpha = -90 (unchanged), beta = 90.
  const State own = At(0, -10000, 0, /*heading=*/0, 5);
  const State contact = At(0, 0, 0, /*heading=*/0, 5);
  const Pose p = PoseOf(own, contact);
  // beta = 90 - 0 = 90; alpha = 270 - 0 -> -90
  EXPECT_NEAR(p.alpha_deg, -90.0, kAngleTol);
  EXPECT_NEAR(p.beta_deg, 90.0, kAngleTol);
}

TEST(Geometry, RelativeBearingAndContactAngleWrap) {
  // Confirms beta lands in [0, 360) and alpha in [-180, 180) across north.
  const State own = At(0, 0, 0, /*heading=*/350, 5);
  const State ahead = At(0, 0, 1000, /*heading=*/0, 5);
  // beta = 0 - 350 = -350 -> 10
  EXPECT_NEAR(RelativeBearingDeg(own, ahead), 10.0, kAngleTol);
  // own is due south (180) of `ahead`, which heads 0: alpha = 180 -> common::Wrap180 = -180
  EXPECT_NEAR(ContactAngleDeg(own, ahead), -180.0, kAngleTol);
  const State ahead10 = At(0, 0, 1000, /*heading=*/10, 5);
  // alpha = 180 - 10 = 170
  EXPECT_NEAR(ContactAngleDeg(own, ahead10), 170.0, kAngleTol);
}

TEST(Geometry, PoseSeenFromTheContactSwapsAlphaAndBeta) {
  // Confirms PoseOf(contact, own) = (alpha' = common::Wrap180(beta), beta' =
  // common::Wrap360(alpha)). (The premise of the entry-criteria pairing property.)
  const std::vector<std::pair<State, State>> pairs = {
      {At(0, 0, 0, 0, 5), At(0, 2000, 2000, 270, 5)},
      {At(0, 0, 0, 37, 5), At(0, -300, 1200, 201, 3)},
      {At(0, 50, -20, 350, 5), At(0, -1000, -4000, 12, 8)},
  };
  for (const auto& [own, contact] : pairs) {
    const Pose p = PoseOf(own, contact);
    const Pose q = PoseOf(contact, own);
    SCOPED_TRACE("alpha = " + std::to_string(p.alpha_deg) +
                 ", beta = " + std::to_string(p.beta_deg));
    EXPECT_NEAR(q.alpha_deg, common::Wrap180(p.beta_deg), kAngleTol);
    EXPECT_NEAR(q.beta_deg, common::Wrap360(p.alpha_deg), kAngleTol);
  }
  // One by hand: own (0,0) heading 0, contact (2000,2000) heading 270.
  // beta = 45 - 0 = 45; alpha = 225 - 270 = -45. From the contact: beta' = 315, alpha' = 45.
  const Pose q = PoseOf(pairs[0].second, pairs[0].first);
  EXPECT_NEAR(q.alpha_deg, 45.0, kAngleTol);
  EXPECT_NEAR(q.beta_deg, 315.0, kAngleTol);
}

TEST(Geometry, PredictCpaHeadOn) {
  // Confirms head-on 1000 m apart at 5 m/s each meet after 100 s at zero range.
  const State own = At(50, 0, 0, 0, 5);
  const State contact = At(50, 0, 1000, 180, 5);
  // closing speed 10 m/s, 1000 m / 10 m/s = 100 s after t = 50 -> t = 150, r = 0
  const Cpa c = PredictCpa(own, contact);
  EXPECT_NEAR(c.t_s, 150.0, kLenTol);
  EXPECT_NEAR(c.r_m, 0.0, 1e-9);
}

TEST(Geometry, PredictCpaCrossing) {
  // Confirms a crossing CPA: own north at 5 m/s, contact west at 5 m/s from (1000, 1200).
  const State own = At(0, 0, 0, 0, 5);
  const State contact = At(0, 1000, 1200, 270, 5);
  // d = (1000, 1200), w = (-5, 0) - (0, 5) = (-5, -5), |w|^2 = 50
  // tau = -d.w / |w|^2 = (5000 + 6000) / 50 = 220 s
  // d + tau w = (1000 - 1100, 1200 - 1100) = (-100, 100), r = 100 sqrt 2 = 141.421356
  const Cpa c = PredictCpa(own, contact);
  EXPECT_NEAR(c.t_s, 220.0, 1e-9);
  EXPECT_NEAR(c.r_m, 141.42135623730951, 1e-9);
}

TEST(Geometry, PredictCpaOpeningPairIsNow) {
  // Confirms an opening pair has its CPA now, at the current range.
  const State own = At(30, 0, 0, 180, 5);       // going south
  const State contact = At(30, 0, 1000, 0, 5);  // astern of own, going north
  // d = (0, 1000), w = (0, 5) - (0, -5) = (0, 10): d.w > 0, opening -> tau = 0
  const Cpa c = PredictCpa(own, contact);
  EXPECT_NEAR(c.t_s, 30.0, kLenTol);
  EXPECT_NEAR(c.r_m, 1000.0, kLenTol);
}

TEST(Geometry, PredictCpaIdenticalVelocitiesIsNow) {
  // Confirms zero relative velocity gives CPA now at the current range.
  const State own = At(7, 0, 0, 45, 3);
  const State contact = At(7, 300, 400, 45, 3);
  // w = 0; r = |(300, 400)| = 500
  const Cpa c = PredictCpa(own, contact);
  EXPECT_NEAR(c.t_s, 7.0, kLenTol);
  EXPECT_NEAR(c.r_m, 500.0, kLenTol);
}

TEST(Geometry, PredictCpaUsesGroundVelocity) {
  // Confirms CPA prediction follows COG/SOG (set and drift), not heading.
  State own = At(0, 0, 0, /*heading=*/0, 5);
  own.cog_deg = 90.0;  // actually moving east
  own.sog_mps = 5.0;
  const State buoy = At(0, 1000, 0, 0, 0);  // stationary, 1000 m east
  // w = (0,0) - (5,0) = (-5,0), d = (1000,0): tau = 5000/25 = 200 s, r = 0
  // (by heading the contact would stay abeam: tau = 0, r = 1000)
  const Cpa c = PredictCpa(own, buoy);
  EXPECT_NEAR(c.t_s, 200.0, kLenTol);
  EXPECT_NEAR(c.r_m, 0.0, 1e-9);
}

TEST(Geometry, SegmentCpaFindsMinimumInsideSegment) {
  // Confirms the exact sub-sample minimum of a linear relative motion.
  // d0 = (-100, 50) at t = 10, d1 = (100, 50) at t = 20: delta = (200, 0)
  // u = -d0.delta / |delta|^2 = 20000 / 40000 = 0.5 -> t = 15, r = |(0, 50)| = 50
  const Cpa c = SegmentCpa(10, Vec2(-100, 50), 20, Vec2(100, 50));
  EXPECT_NEAR(c.t_s, 15.0, kLenTol);
  EXPECT_NEAR(c.r_m, 50.0, kLenTol);
  // Off-centre: d0 = (-150, 50), d1 = (50, 50): u = 30000/40000 = 0.75 -> t = 17.5, r = 50
  const Cpa c2 = SegmentCpa(10, Vec2(-150, 50), 20, Vec2(50, 50));
  EXPECT_NEAR(c2.t_s, 17.5, kLenTol);
  EXPECT_NEAR(c2.r_m, 50.0, kLenTol);
}

TEST(Geometry, SegmentCpaClampsToTheSegmentEnds) {
  // Confirms a minimum outside [t0, t1] is clamped to the nearer end.
  // Opening: d0 = (100, 50), d1 = (300, 50): u = -20000/40000 = -0.5 -> 0: t = 10, r = sqrt(12500)
  const Cpa open = SegmentCpa(10, Vec2(100, 50), 20, Vec2(300, 50));
  EXPECT_NEAR(open.t_s, 10.0, kLenTol);
  EXPECT_NEAR(open.r_m, 111.80339887498948, 1e-9);  // sqrt(100^2 + 50^2)
  // Still closing at t1: d0 = (-300, 50), d1 = (-100, 50): u = 60000/40000 = 1.5 -> 1: t = 20
  const Cpa closing = SegmentCpa(10, Vec2(-300, 50), 20, Vec2(-100, 50));
  EXPECT_NEAR(closing.t_s, 20.0, kLenTol);
  EXPECT_NEAR(closing.r_m, 111.80339887498948, 1e-9);
  // No relative motion: t0 and |d0| = 5
  const Cpa still = SegmentCpa(10, Vec2(3, 4), 20, Vec2(3, 4));
  EXPECT_NEAR(still.t_s, 10.0, kLenTol);
  EXPECT_NEAR(still.r_m, 5.0, kLenTol);
}

}  // namespace
}  // namespace roadtest::evaluator
