// Safety score of an encounter from range and pose at CPA (paper Sect. 3):
// the range score S_r (Eq. 3, Fig. 6) in three shapes, the pose score S_Theta
// (Eq. 4-6, Fig. 7), and the six combinations of Table 3 (Eq. 3, 4, 7-11).
// All scores are percent in [0, 100].
//
// Example (ship preset, piecewise linear, range-only):
//   SafetyResult s = SafetyScore(1389.0, Pose{-90, 270}, config.safety, config.ranges_m);
//   s.score_pct;  // 85: halfway between R_min (70 %) and R_pref (100 %)
#pragma once

#include <string>

#include "evaluator/config.h"
#include "evaluator/geometry.h"

namespace roadtest::evaluator {

/// S_r(r) in percent (Eq. 3) through the thresholds of `ranges` with the scores
/// and shape of `safety`.
double RangeScorePct(double r_m, const SafetyConfig& safety, const RangesConfig& ranges);

/// S_Theta in percent (Eq. 4): pose_max_pct * S_alpha (Eq. 5) * S_beta (Eq. 6).
/// `max_pct` overrides safety.pose_max_pct (Eq. 8 requires it to be 100).
double PoseScorePct(const Pose& pose_cpa, const SafetyConfig& safety, double max_pct);

struct SafetyResult {
  double score_pct = 0.0;  ///< S, the combined safety score
  double range_pct = 0.0;  ///< S_r at r_cpa (or at r_eff for effective-range)
  double pose_pct = 0.0;   ///< S_Theta as used by the combination
  double r_eff_m = 0.0;    ///< effective range (Eq. 11); = r_cpa for other functions
  std::string why;         ///< sentence with the numbers
};

/// The range bands of Table 2 and Fig. 3 / Fig. 17, outermost first, so that
/// a closer band compares greater: r >= R_min is kClear, R_nm <= r < R_min
/// kBelowMinimum (the green ring), R_col <= r < R_nm kNearMiss (yellow),
/// r < R_col kCollision (red).
enum class RangeBand { kClear, kBelowMinimum, kNearMiss, kCollision };

/// The band of a range `r_m` (at CPA, or at any instant) against `ranges`.
RangeBand ClassifyRange(double r_m, const RangesConfig& ranges);

/// S(r_cpa, Theta_cpa) by safety.function (Table 3).
SafetyResult SafetyScore(double r_cpa_m, const Pose& pose_cpa, const SafetyConfig& safety,
                         const RangesConfig& ranges);

}  // namespace roadtest::evaluator
