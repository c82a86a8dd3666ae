#include "proctor/kinematics.h"

#include <algorithm>
#include <cmath>

#include "evaluator/angles.h"

namespace roadtest::proctor {

eval::State Integrate(const eval::State& s, const HelmOrder& order, const KinematicLimits& l,
                      double set_deg, double drift_mps, double dt) {
  eval::State n = s;
  n.t_s = s.t_s + dt;
  const double max_turn = l.max_turn_rate_dps * dt;
  const double turn =
      std::clamp(eval::AngleDiff(order.heading_deg, s.heading_deg), -max_turn, max_turn);
  n.heading_deg = eval::Wrap360(s.heading_deg + turn);
  const double want = std::clamp(order.speed_mps, 0.0, l.max_speed_mps);
  const double max_dv = l.max_accel_mps2 * dt;
  n.speed_mps = s.speed_mps + std::clamp(want - s.speed_mps, -max_dv, max_dv);
  const eval::Vec2 water = 0.5 * (eval::VelocityOf(s.heading_deg, s.speed_mps) +
                                  eval::VelocityOf(n.heading_deg, n.speed_mps));
  const eval::Vec2 ground = water + eval::VelocityOf(set_deg, drift_mps);
  n.pos_m = s.pos_m + dt * ground;
  const eval::Vec2 g_now =
      eval::VelocityOf(n.heading_deg, n.speed_mps) + eval::VelocityOf(set_deg, drift_mps);
  n.sog_mps = g_now.norm();
  n.cog_deg = g_now.norm() > 1e-9 ? eval::TrueBearingDeg({0.0, 0.0}, g_now) : n.heading_deg;
  return n;
}

}  // namespace roadtest::proctor
