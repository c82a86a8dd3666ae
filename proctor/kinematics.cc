#include "proctor/kinematics.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"

namespace roadtest::proctor {

evaluator::State Integrate(const evaluator::State& s, const HelmOrder& order,
                           const KinematicLimits& l, double set_deg, double drift_mps, double dt) {
  evaluator::State n = s;
  n.t_s = s.t_s + dt;
  const double max_turn = l.max_turn_rate_dps * dt;
  const double turn =
      std::clamp(common::AngleDiff(order.heading_deg, s.heading_deg), -max_turn, max_turn);
  n.heading_deg = common::Wrap360(s.heading_deg + turn);
  const double want = std::clamp(order.speed_mps, 0.0, l.max_speed_mps);
  const double max_dv = l.max_accel_mps2 * dt;
  n.speed_mps = s.speed_mps + std::clamp(want - s.speed_mps, -max_dv, max_dv);
  const evaluator::Vec2 water = 0.5 * (evaluator::VelocityOf(s.heading_deg, s.speed_mps) +
                                       evaluator::VelocityOf(n.heading_deg, n.speed_mps));
  const evaluator::Vec2 ground = water + evaluator::VelocityOf(set_deg, drift_mps);
  n.pos_m = s.pos_m + dt * ground;
  const evaluator::Vec2 g_now =
      evaluator::VelocityOf(n.heading_deg, n.speed_mps) + evaluator::VelocityOf(set_deg, drift_mps);
  n.sog_mps = g_now.norm();
  n.cog_deg = g_now.norm() > 1e-9 ? evaluator::TrueBearingDeg({0.0, 0.0}, g_now) : n.heading_deg;
  return n;
}

}  // namespace roadtest::proctor
