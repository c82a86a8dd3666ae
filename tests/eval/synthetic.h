// Scripted synthetic tracks for tests: a vessel that starts at a pose and
// follows timed orders (new heading and/or speed) with a bounded turn rate
// and acceleration, sampled every dt. Deterministic, no noise.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "common/angles.h"
#include "evaluator/track.h"

namespace roadtest::evaluator::testing {

/// A state at time t_s, position (x_m, y_m), heading and speed (no COG/SOG).
inline State At(double t_s, double x_m, double y_m, double heading_deg, double speed_mps) {
  State s;
  s.t_s = t_s;
  s.pos_m = Vec2(x_m, y_m);
  s.heading_deg = heading_deg;
  s.speed_mps = speed_mps;
  return s;
}

struct Order {
  double t_s;  ///< when the order is given
  std::optional<double> heading_deg;
  std::optional<double> speed_mps;
};

struct Script {
  std::string id;
  double x_m = 0, y_m = 0, heading_deg = 0, speed_mps = 5;
  std::vector<Order> orders;
  double turn_rate_dps = 3.0;
  double accel_mps2 = 0.1;
};

/// Integrates the script from t = 0 to t_end_s, one sample every dt_s.
inline Track Simulate(const Script& s, double t_end_s, double dt_s = 1.0, double max_gap_s = 60.0) {
  Track tr(VesselInfo{.id = s.id, .name = s.id, .type = "power", .length_m = 50.0}, max_gap_s);
  double x = s.x_m, y = s.y_m, h = s.heading_deg, v = s.speed_mps;
  double want_h = h, want_v = v;
  std::size_t next = 0;
  const auto n = static_cast<long>(std::llround(t_end_s / dt_s));
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * dt_s;
    while (next < s.orders.size() && s.orders[next].t_s <= t) {
      if (s.orders[next].heading_deg) want_h = common::Wrap360(*s.orders[next].heading_deg);
      if (s.orders[next].speed_mps) want_v = *s.orders[next].speed_mps;
      ++next;
    }
    tr.Append(State{.t_s = t, .pos_m = {x, y}, .heading_deg = h, .speed_mps = v});
    const double dh =
        std::clamp(common::AngleDiff(want_h, h), -s.turn_rate_dps * dt_s, s.turn_rate_dps * dt_s);
    h = common::Wrap360(h + dh);
    v += std::clamp(want_v - v, -s.accel_mps2 * dt_s, s.accel_mps2 * dt_s);
    x += v * std::sin(common::DegToRad(h)) * dt_s;
    y += v * std::cos(common::DegToRad(h)) * dt_s;
  }
  return tr;
}

}  // namespace roadtest::evaluator::testing
