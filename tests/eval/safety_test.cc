// Unit tests of safety.h: the range score S_r (Eq. 3, Fig. 6) in its three
// shapes, the pose score S_Theta (Eq. 4-6, Fig. 7) and the six combinations of
// Table 3 (Eq. 3, 4, 7, 8, 9, 10-11).
// Ship preset: R_col/R_nm/R_min/R_pref = 50/185/926/1852 m scored 0/20/70/100 %.
// Every expectation is computed by hand; the arithmetic is in the comment.
#include "evaluator/safety.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace roadtest::evaluator {
namespace {

constexpr double kTol = 1e-9;
// Hand values used below:
//   cos 10 = 0.98480775, cos 20 = 0.93969262, cos 40 = 0.76604444, cos 60 = 0.5
//   cos 80 = 0.17364818, so 1 - cos 80 = 0.82635182
//   S_alpha(40) = (1 - cos 40)/(1 - cos 80) = 0.23395556/0.82635182 = 0.28311858
constexpr double kFactor40 = 0.2831185828579486;

struct RangeCase {
  double r_m;
  double want_pct;
};

void CheckRangeScores(const std::string& shape, const std::vector<RangeCase>& cases) {
  const EvalConfig cfg = Preset("ship");
  SafetyConfig s = cfg.safety;
  s.range_shape = *kRangeShapeNames.FromName(shape);
  for (const auto& c : cases) {
    SCOPED_TRACE(shape + ": r = " + std::to_string(c.r_m));
    EXPECT_NEAR(RangeScorePct(c.r_m, s, cfg.ranges_m), c.want_pct, kTol);
  }
}

TEST(Safety, PiecewiseLinearRangeScore) {
  // Confirms S_r is linear between thresholds and takes the configured score at each threshold.
  CheckRangeScores("piecewise-linear",
                   {
                       {-1.0, 0.0},      // below collision: 0
                       {0.0, 0.0},       // below collision: 0
                       {50.0, 0.0},      // R_col: 0
                       {117.5, 10.0},    // (50+185)/2: (0+20)/2 = 10
                       {185.0, 20.0},    // R_nm: 20
                       {555.5, 45.0},    // (185+926)/2: (20+70)/2 = 45
                       {926.0, 70.0},    // R_min: 70
                       {1389.0, 85.0},   // (926+1852)/2: (70+100)/2 = 85
                       {1852.0, 100.0},  // R_pref: 100
                       {5000.0, 100.0},  // above preferred: 100
                       // 20 + 50 (500-185)/741 = 20 + 50 x 0.42510121 = 41.25506
                       {500.0, 41.25506072874494},
                   });
}

TEST(Safety, StepRangeScore) {
  // Confirms the step shape holds the lower threshold's score up to the next threshold.
  CheckRangeScores("step", {
                               {10.0, 0.0},      // [R_col, R_nm): 0
                               {50.0, 0.0},      // R_col: 0
                               {100.0, 0.0},     // [R_col, R_nm): 0
                               {185.0, 20.0},    // R_nm: 20
                               {500.0, 20.0},    // [R_nm, R_min): 20
                               {925.9, 20.0},    // just below R_min: 20
                               {926.0, 70.0},    // R_min: 70
                               {1851.0, 70.0},   // just below R_pref: 70
                               {1852.0, 100.0},  // R_pref: 100
                               {9999.0, 100.0},  // above preferred: 100
                           });
}

TEST(Safety, QuadraticRangeScore) {
  // Confirms the quadratic shape S = S_k + (S_k+1 - S_k) u^2 between thresholds.
  CheckRangeScores("quadratic", {
                                    {50.0, 0.0},      // R_col: 0
                                    {117.5, 5.0},     // u = 0.5: 0 + 20 x 0.25 = 5
                                    {185.0, 20.0},    // R_nm: 20
                                    {555.5, 32.5},    // u = 0.5: 20 + 50 x 0.25 = 32.5
                                    {926.0, 70.0},    // R_min: 70
                                    {1389.0, 77.5},   // u = 0.5: 70 + 30 x 0.25 = 77.5
                                    {1852.0, 100.0},  // R_pref: 100
                                    {3000.0, 100.0},  // above preferred: 100
                                });
}

TEST(Safety, UsvPresetRangeScore) {
  // Confirms the usv thresholds 3/10/25/50 m drive S_r: midway R_min-R_pref (37.5 m) -> 85.
  const EvalConfig cfg = Preset("usv");
  EXPECT_NEAR(RangeScorePct(37.5, cfg.safety, cfg.ranges_m), 85.0, kTol);  // (70+100)/2
  EXPECT_NEAR(RangeScorePct(6.5, cfg.safety, cfg.ranges_m), 10.0, kTol);   // (3+10)/2 -> (0+20)/2
  EXPECT_NEAR(RangeScorePct(2.0, cfg.safety, cfg.ranges_m), 0.0, kTol);
}

TEST(Safety, RangeBandsAreHalfOpenAtEachThreshold) {
  // Confirms Table 2 / Fig. 17 bands with the ship preset's thresholds
  // R_col/R_nm/R_min = 50/185/926 m: a threshold itself belongs to the band
  // outside it (r < R is inside), and closer bands compare greater.
  const RangesConfig g = Preset("ship").ranges_m;
  struct Case {
    double r_m;
    RangeBand want;
  };
  for (const Case& c : std::vector<Case>{{0.0, RangeBand::kCollision},
                                         {49.9, RangeBand::kCollision},
                                         {50.0, RangeBand::kNearMiss},
                                         {184.9, RangeBand::kNearMiss},
                                         {185.0, RangeBand::kBelowMinimum},
                                         {925.9, RangeBand::kBelowMinimum},
                                         {926.0, RangeBand::kClear},
                                         {1e6, RangeBand::kClear}}) {
    SCOPED_TRACE(c.r_m);
    EXPECT_EQ(ClassifyRange(c.r_m, g), c.want);
  }
  EXPECT_GT(RangeBand::kCollision, RangeBand::kNearMiss);
  EXPECT_GT(RangeBand::kNearMiss, RangeBand::kBelowMinimum);
  EXPECT_GT(RangeBand::kBelowMinimum, RangeBand::kClear);
}

TEST(Safety, PoseScoreEq4To6) {
  // Confirms S_Theta = S_max S_alpha S_beta, each (1 - cos x)/(1 - cos 80) and 1 beyond 80 deg.
  const SafetyConfig s = Preset("ship").safety;
  struct Case {
    double alpha_deg, beta_deg, want_pct;
  };
  const std::vector<Case> cases = {
      {40.0, 180.0, 100.0 * kFactor40},   // 100 x 0.28311858 x 1 = 28.311858
      {-40.0, 180.0, 100.0 * kFactor40},  // |alpha| is used
      {0.0, 180.0, 0.0},                  // contact pointing its bow: (1 - cos 0) = 0
      {-90.0, 270.0, 100.0},              // port-to-port beam passage: 1 x 1
      {80.0, 90.0, 100.0},                // exactly at the cut-off: 1
      {-80.0, 280.0, 100.0},              // beta 280 -> -80: at the cut-off
      // beta 350 -> -10: (1 - 0.98480775)/0.82635182 = 0.01838472
      {90.0, 350.0, 1.8384720136393175},
      {60.0, 20.0, 4.4158110477264705},  // (0.5/0.82635182) x (0.06030738/0.82635182)
                                         //   = 0.60506916 x 0.07298027 = 0.04415811
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("alpha = " + std::to_string(c.alpha_deg) +
                 ", beta = " + std::to_string(c.beta_deg));
    EXPECT_NEAR(PoseScorePct(Pose{c.alpha_deg, c.beta_deg}, s, 100.0), c.want_pct, 1e-7);
  }
  // max_pct scales it: 20 x 0.28311858 = 5.6623717
  EXPECT_NEAR(PoseScorePct(Pose{40.0, 180.0}, s, 20.0), 20.0 * kFactor40, 1e-7);
}

// Common case for the combinations: r_cpa = 1389 m (S_r = 85) and Theta = <40, 180>
// (S_Theta = 28.311858 % at S_max = 100).
constexpr double kR = 1389.0;
const Pose kPose{40.0, 180.0};

SafetyResult Score(const std::string& function, double r_m, const Pose& pose,
                   double pose_max_pct = 100.0, double weight_range = 0.5) {
  const EvalConfig cfg = Preset("ship");
  SafetyConfig s = cfg.safety;
  s.function = *kSafetyFunctionNames.FromName(function);
  s.pose_max_pct = pose_max_pct;
  s.weight_range = weight_range;
  return SafetyScore(r_m, pose, s, cfg.ranges_m);
}

TEST(Safety, RangeOnlyIsEq3) {
  // Confirms range-only: S = S_r(1389) = 85, whatever the pose.
  const SafetyResult r = Score("range-only", kR, kPose);
  EXPECT_NEAR(r.score_pct, 85.0, kTol);
  EXPECT_NEAR(r.range_pct, 85.0, kTol);
  EXPECT_NEAR(r.r_eff_m, kR, kTol);
  EXPECT_NEAR(Score("range-only", kR, Pose{0.0, 0.0}).score_pct, 85.0, kTol);
  EXPECT_FALSE(r.why.empty());
}

TEST(Safety, PoseOnlyIsEq4) {
  // Confirms pose-only: S = S_Theta = 100 x 0.28311858 = 28.311858, whatever the range.
  const SafetyResult r = Score("pose-only", kR, kPose);
  EXPECT_NEAR(r.score_pct, 28.311858285794862, 1e-7);
  EXPECT_NEAR(r.pose_pct, 28.311858285794862, 1e-7);
  EXPECT_NEAR(Score("pose-only", 10.0, kPose).score_pct, 28.311858285794862, 1e-7);
}

TEST(Safety, WeightedIsEq7) {
  // Confirms weighted: S = s_r S_r + (1 - s_r) S_Theta.
  // s_r = 0.5: 0.5 x 85 + 0.5 x 28.311858 = 42.5 + 14.155929 = 56.655929
  const SafetyResult r = Score("weighted", kR, kPose);
  EXPECT_NEAR(r.score_pct, 56.655929142897435, 1e-7);
  EXPECT_NEAR(r.range_pct, 85.0, kTol);
  EXPECT_NEAR(r.pose_pct, 28.311858285794862, 1e-7);
  // s_r = 0.8: 0.8 x 85 + 0.2 x 28.311858 = 68 + 5.662372 = 73.662372
  EXPECT_NEAR(Score("weighted", kR, kPose, 100.0, 0.8).score_pct, 73.66237165715897, 1e-7);
}

TEST(Safety, MultiplicativeIsEq8WithUnitPoseMax) {
  // Confirms multiplicative: S = S_r x S_Theta with S_Theta^max = 1 (pose_max_pct is ignored).
  // 85 x 0.28311858 = 24.065080
  EXPECT_NEAR(Score("multiplicative", kR, kPose).score_pct, 24.06507954292563, 1e-7);
  const SafetyResult r = Score("multiplicative", kR, kPose, /*pose_max_pct=*/20.0);
  EXPECT_NEAR(r.score_pct, 24.06507954292563, 1e-7);
  EXPECT_NEAR(r.pose_pct, 28.311858285794862, 1e-7);
  // Port-to-port beam passage keeps the full range score: 85 x 1 = 85
  EXPECT_NEAR(Score("multiplicative", kR, Pose{-90.0, 270.0}).score_pct, 85.0, kTol);
}

TEST(Safety, RewardIsEq9CappedAt100) {
  // Confirms reward: S = min(S_r (1 + S_Theta), 100 %) with S_Theta^max = 20 %.
  // S_Theta = 20 x 0.28311858 = 5.6623717 %; 85 x 1.056623717 = 89.813016
  const SafetyResult r = Score("reward", kR, kPose, /*pose_max_pct=*/20.0);
  EXPECT_NEAR(r.score_pct, 89.81301590858513, 1e-7);
  EXPECT_NEAR(r.pose_pct, 5.662371657159725, 1e-7);
  // r = 1800: S_r = 70 + 30 x 874/926 = 98.315335; beam pose S_Theta = 20:
  // 98.315335 x 1.2 = 117.978 -> capped at 100
  EXPECT_NEAR(Score("reward", 1800.0, Pose{-90.0, 270.0}, 20.0).score_pct, 100.0, kTol);
  // A bow-on pose adds nothing: 85 x (1 + 0) = 85
  EXPECT_NEAR(Score("reward", kR, Pose{0.0, 0.0}, 20.0).score_pct, 85.0, kTol);
}

TEST(Safety, EffectiveRangeIsEq10And11) {
  // Confirms effective range: r_eff = r + S_Theta r_Theta (r_Theta = 185 m), S = S_r(r_eff).
  // Beam passage, S_Theta = 1: r_eff = 741 + 185 = 926 = R_min -> 70
  // (plain S_r(741) = 20 + 50 x 556/741 = 57.516869)
  const SafetyResult beam = Score("effective-range", 741.0, Pose{-90.0, 270.0});
  EXPECT_NEAR(beam.r_eff_m, 926.0, kTol);
  EXPECT_NEAR(beam.score_pct, 70.0, kTol);
  EXPECT_NEAR(beam.range_pct, 70.0, kTol);
  EXPECT_NEAR(Score("range-only", 741.0, Pose{-90.0, 270.0}).score_pct, 57.51686909581647, 1e-9);
  // Theta = <40, 180>: r_eff = 1389 + 0.28311858 x 185 = 1389 + 52.376938 = 1441.376938
  //   S = 70 + 30 x (1441.376938 - 926)/926 = 70 + 30 x 0.55656257 = 86.696877
  const SafetyResult part = Score("effective-range", kR, kPose);
  EXPECT_NEAR(part.r_eff_m, 1441.3769378287204, 1e-7);
  EXPECT_NEAR(part.score_pct, 86.6968770354877, 1e-7);
  // Bow-on: no bonus, r_eff = r: S_r(1389) = 85
  EXPECT_NEAR(Score("effective-range", kR, Pose{0.0, 0.0}).score_pct, 85.0, kTol);
}

TEST(Safety, ScoresAreWithinZeroTo100) {
  // Confirms every combination stays within [0, 100] at the extremes.
  for (const char* f :
       {"range-only", "pose-only", "weighted", "multiplicative", "reward", "effective-range"}) {
    SCOPED_TRACE(f);
    for (double r : {0.0, 50.0, 1852.0, 1e6}) {
      for (const Pose& p : {Pose{0.0, 0.0}, Pose{-90.0, 270.0}, Pose{179.0, 180.0}}) {
        const double s = Score(f, r, p).score_pct;
        EXPECT_GE(s, 0.0);
        EXPECT_LE(s, 100.0);
      }
    }
  }
}

}  // namespace
}  // namespace roadtest::evaluator
