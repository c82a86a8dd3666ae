#include "evaluator/safety.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/angles.h"
#include "evaluator/explanation.h"

namespace roadtest::evaluator {

RangeBand ClassifyRange(double r_m, const RangesConfig& g) {
  if (r_m < g.collision) return RangeBand::kCollision;
  if (r_m < g.near_miss) return RangeBand::kNearMiss;
  if (r_m < g.minimum) return RangeBand::kBelowMinimum;
  return RangeBand::kClear;
}

double RangeScorePct(double r_m, const SafetyConfig& s, const RangesConfig& g) {
  const std::array<double, 4> r{g.collision, g.near_miss, g.minimum, g.preferred};
  const std::array<double, 4> v{s.score_collision_pct, s.score_near_miss_pct, s.score_minimum_pct,
                                s.score_preferred_pct};
  if (r_m <= r[0]) return v[0];
  if (r_m >= r[3]) return v[3];
  std::size_t k = 0;
  while (r_m >= r[k + 1]) ++k;  // r[k] <= r_m < r[k+1]
  if (s.range_shape == RangeShape::kStep) return v[k];
  double u = (r_m - r[k]) / (r[k + 1] - r[k]);
  if (s.range_shape == RangeShape::kQuadratic) u *= u;
  return v[k] + (v[k + 1] - v[k]) * u;
}

namespace {
// Eq. 5 / Eq. 6: (1 - cos x) / (1 - cos x_c) inside the cut-off, 1 beyond.
double CutoffFactor(double angle_deg, double cutoff_deg) {
  const double a = std::abs(common::Wrap180(angle_deg));
  if (a >= cutoff_deg) return 1.0;
  return (1.0 - std::cos(common::DegToRad(a))) / (1.0 - std::cos(common::DegToRad(cutoff_deg)));
}
}  // namespace

double PoseScorePct(const Pose& p, const SafetyConfig& s, double max_pct) {
  return max_pct * CutoffFactor(p.alpha_deg, s.pose_alpha_cutoff_deg) *
         CutoffFactor(p.beta_deg, s.pose_beta_cutoff_deg);
}

SafetyResult SafetyScore(double r_cpa_m, const Pose& pose, const SafetyConfig& s,
                         const RangesConfig& g) {
  SafetyResult out;
  out.r_eff_m = r_cpa_m;
  switch (s.function) {
    case SafetyFunction::kRangeOnly:  // Eq. 3
      out.range_pct = RangeScorePct(r_cpa_m, s, g);
      out.score_pct = out.range_pct;
      out.why = Sentence("range at CPA %.0f m: range score %.1f %%", r_cpa_m, out.range_pct);
      break;
    case SafetyFunction::kPoseOnly:  // Eq. 4
      out.pose_pct = PoseScorePct(pose, s, s.pose_max_pct);
      out.score_pct = out.pose_pct;
      out.why = Sentence("pose at CPA alpha %.1f deg, beta %.1f deg: pose score %.1f %%",
                         pose.alpha_deg, pose.beta_deg, out.pose_pct);
      break;
    case SafetyFunction::kWeighted:  // Eq. 7, s_r + s_Theta = 1
      out.range_pct = RangeScorePct(r_cpa_m, s, g);
      out.pose_pct = PoseScorePct(pose, s, s.pose_max_pct);
      out.score_pct = s.weight_range * out.range_pct + (1.0 - s.weight_range) * out.pose_pct;
      out.why =
          Sentence("%.2f x range score %.1f %% (%.0f m) + %.2f x pose score %.1f %%",
                   s.weight_range, out.range_pct, r_cpa_m, 1.0 - s.weight_range, out.pose_pct);
      break;
    case SafetyFunction::kMultiplicative:  // Eq. 8 with S_Theta^max = 1
      out.range_pct = RangeScorePct(r_cpa_m, s, g);
      out.pose_pct = PoseScorePct(pose, s, 100.0);
      out.score_pct = out.range_pct * out.pose_pct / 100.0;
      out.why = Sentence("range score %.1f %% (%.0f m) x pose score %.1f %%", out.range_pct,
                         r_cpa_m, out.pose_pct);
      break;
    case SafetyFunction::kReward:  // Eq. 9: the printed max() caps at 100 %
      out.range_pct = RangeScorePct(r_cpa_m, s, g);
      out.pose_pct = PoseScorePct(pose, s, s.pose_max_pct);
      out.score_pct = std::min(out.range_pct * (1.0 + out.pose_pct / 100.0), 100.0);
      out.why =
          Sentence("range score %.1f %% (%.0f m) x (1 + pose reward %.1f %%), capped at 100 %%",
                   out.range_pct, r_cpa_m, out.pose_pct);
      break;
    case SafetyFunction::kEffectiveRange:  // Eq. 10-11
      out.pose_pct = PoseScorePct(pose, s, s.pose_max_pct);
      out.r_eff_m = r_cpa_m + out.pose_pct / 100.0 * s.pose_range_bonus_m;
      out.range_pct = RangeScorePct(out.r_eff_m, s, g);
      out.score_pct = out.range_pct;
      out.why =
          Sentence("effective range %.0f m = %.0f m + pose %.1f %% x %.0f m: range score %.1f %%",
                   out.r_eff_m, r_cpa_m, out.pose_pct, s.pose_range_bonus_m, out.range_pct);
      break;
  }
  out.score_pct = std::clamp(out.score_pct, 0.0, 100.0);
  return out;
}

}  // namespace roadtest::evaluator
