// The proctor's kinematic vessel model (docs/scenarios.md): what "the
// proctor integrates the vessel's motion" means in proctor-simulated truth
// mode. First order: heading turns toward the ordered heading at no more than
// max_turn_rate_dps (the short way round), speed moves toward the ordered
// speed at no more than max_accel_mps2 and never above max_speed_mps; the
// position follows the mean water velocity over the step plus the current
// (set = direction it flows toward, drift = its speed). Course and speed over
// ground are the resulting ground velocity, so with a current they differ
// from heading and speed (paper Sect. 4.5).
//
// Example:
//   State next = Integrate(s, {.heading_deg = 90, .speed_mps = 2},
//                          {.max_speed_mps = 3, .max_turn_rate_dps = 10, .max_accel_mps2 = 0.2},
//                          /*set_deg=*/0, /*drift_mps=*/0.5, /*dt_s=*/1.0);
#pragma once

#include "evaluator/geometry.h"

namespace roadtest::proctor {

struct HelmOrder {
  double heading_deg = 0.0;  ///< ordered compass heading
  double speed_mps = 0.0;    ///< ordered speed through the water, >= 0
};

struct KinematicLimits {
  double max_speed_mps = 10.0;
  double max_turn_rate_dps = 5.0;
  double max_accel_mps2 = 0.2;
};

/// One step of dt_s from `s` under `order`. Result time = s.t_s + dt_s.
evaluator::State Integrate(const evaluator::State& s, const HelmOrder& order,
                           const KinematicLimits& limits, double set_deg, double drift_mps,
                           double dt_s);

}  // namespace roadtest::proctor
