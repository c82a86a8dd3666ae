#include "evaluator/entry_criteria.h"

#include <cmath>

#include "common/angles.h"

namespace roadtest::evaluator {

Role CounterpartRole(Role r) {
  switch (r) {
    case Role::kOvertaking:
      return Role::kOvertaken;
    case Role::kOvertaken:
      return Role::kOvertaking;
    case Role::kCrossingGiveWay:
      return Role::kCrossingStandOn;
    case Role::kCrossingStandOn:
      return Role::kCrossingGiveWay;
    case Role::kGiveWay:
      return Role::kStandOn;
    case Role::kStandOn:
      return Role::kGiveWay;
    default:
      return r;
  }
}

bool IsGiveWay(Role r) {
  return r == Role::kOvertaking || r == Role::kCrossingGiveWay || r == Role::kGiveWay;
}
bool IsStandOn(Role r) {
  return r == Role::kOvertaken || r == Role::kCrossingStandOn || r == Role::kStandOn;
}

Role ClassifyPose(const Pose& p, const EntryConfig& e) {
  const double a = common::Wrap180(p.alpha_deg);  // alpha_0 in [-180, 180)
  const double a360 = common::Wrap360(a);         // alpha_0^360
  const double b = common::Wrap360(p.beta_deg);   // beta_0 in [0, 360)
  const double b180 = common::Wrap180(b);         // beta_0^180
  // Alg. 3 lines 12-13: contact abaft our beam and pointing at us.
  if (b > 112.5 && b < 247.5 && std::abs(a) < e.alpha_crit_13_deg) return Role::kOvertaken;
  // Lines 14-16: we are abaft the contact's beam, contact near our bow.
  if (a360 > 112.5 && a360 < 247.5 && std::abs(b180) < e.alpha_crit_13_deg)
    return Role::kOvertaking;
  // Lines 17-18.
  if (std::abs(b180) < e.alpha_crit_14_deg && std::abs(a) < e.alpha_crit_14_deg)
    return Role::kHeadOn;
  // Lines 19-20: contact on our starboard side, we are on its port side.
  if (b > 0.0 && b < 112.5 && a > -112.5 && a < e.alpha_crit_15_deg) return Role::kCrossingGiveWay;
  // Lines 21-23: mirror image.
  if (a360 > 0.0 && a360 < 112.5 && b180 > -112.5 && b180 < e.alpha_crit_15_deg)
    return Role::kCrossingStandOn;
  return Role::kNone;  // line 25
}

Role ClassifyEncounter(const Pose& pose0, double predicted_r_cpa_m, bool closing,
                       const EvalConfig& config) {
  if (!closing || predicted_r_cpa_m > config.RiskCpaM()) return Role::kNone;  // lines 2-4
  return ClassifyPose(pose0, config.entry);
}

}  // namespace roadtest::evaluator
