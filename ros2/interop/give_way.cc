#include "ros2/interop/give_way.h"

#include <cmath>
#include <numbers>

namespace roadtest::ros2_interop {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// East and north components of a compass heading and speed.
void Velocity(const Kinematics& k, double* vx, double* vy) {
  *vx = k.speed_mps * std::sin(k.heading_deg * kDegToRad);
  *vy = k.speed_mps * std::cos(k.heading_deg * kDegToRad);
}

}  // namespace

double NormalizeHeading(double h) {
  h = std::fmod(h, 360.0);
  if (h < 0) h += 360.0;
  return h >= 360.0 ? 0.0 : h;
}

Cpa PredictCpa(const Kinematics& own, const Kinematics& contact) {
  double ox = 0, oy = 0, cx = 0, cy = 0;
  Velocity(own, &ox, &oy);
  Velocity(contact, &cx, &cy);
  const double px = contact.x_m - own.x_m, py = contact.y_m - own.y_m;
  const double vx = cx - ox, vy = cy - oy;
  const double v2 = vx * vx + vy * vy;
  if (v2 < 1e-12) return {0.0, std::hypot(px, py)};
  const double t = -(px * vx + py * vy) / v2;
  if (t < 0) return {t, std::hypot(px, py)};
  return {t, std::hypot(px + vx * t, py + vy * t)};
}

double GiveWay::Decide(const Kinematics& own, double route_heading_deg,
                       const std::vector<Kinematics>& contacts) {
  Kinematics on_route = own;
  on_route.heading_deg = route_heading_deg;
  bool risk = false;
  bool encounter_over = true;
  for (const Kinematics& c : contacts) {
    const double range = std::hypot(c.x_m - own.x_m, c.y_m - own.y_m);
    Kinematics steered = own;
    steered.heading_deg = NormalizeHeading(route_heading_deg + turn_deg_);
    const Cpa now = PredictCpa(steered, c);
    if (range <= p_.detect_m || now.tcpa_s > 0) encounter_over = false;
    if (range > p_.detect_m) continue;
    const Cpa cpa = PredictCpa(on_route, c);
    if (cpa.tcpa_s > 0 && cpa.dcpa_m < p_.clear_cpa_m) risk = true;
  }
  if (!avoiding_ && risk) {
    // The smallest turn of the ladder that clears every contact in range.
    turn_deg_ = p_.max_turn_deg;
    for (double t = p_.min_turn_deg; t <= p_.max_turn_deg; t += p_.step_deg) {
      Kinematics turned = own;
      turned.heading_deg = NormalizeHeading(route_heading_deg + t);
      bool clear = true;
      for (const Kinematics& c : contacts) {
        if (std::hypot(c.x_m - own.x_m, c.y_m - own.y_m) > p_.detect_m) continue;
        const Cpa cpa = PredictCpa(turned, c);
        if (cpa.tcpa_s > 0 && cpa.dcpa_m < p_.clear_cpa_m) clear = false;
      }
      if (clear) {
        turn_deg_ = t;
        break;
      }
    }
    avoiding_ = true;
  } else if (avoiding_ && encounter_over) {
    avoiding_ = false;
    turn_deg_ = 0;
  }
  return NormalizeHeading(route_heading_deg + (avoiding_ ? turn_deg_ : 0.0));
}

}  // namespace roadtest::ros2_interop
