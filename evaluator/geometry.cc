#include "evaluator/geometry.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"

namespace roadtest::evaluator {

Vec2 VelocityOf(double course_deg, double speed_mps) {
  const double h = common::DegToRad(course_deg);
  return {speed_mps * std::sin(h), speed_mps * std::cos(h)};
}

Vec2 GroundVelocity(const State& s) {
  if (s.cog_deg && s.sog_mps) return VelocityOf(*s.cog_deg, *s.sog_mps);
  return VelocityOf(s.heading_deg, s.speed_mps);
}

double TrueBearingDeg(const Vec2& from, const Vec2& to) {
  const Vec2 d = to - from;
  return common::Wrap360(common::RadToDeg(std::atan2(d.x(), d.y())));
}

double RelativeBearingDeg(const State& own, const State& contact) {
  return common::Wrap360(TrueBearingDeg(own.pos_m, contact.pos_m) - own.heading_deg);
}

double ContactAngleDeg(const State& own, const State& contact) {
  return common::Wrap180(TrueBearingDeg(contact.pos_m, own.pos_m) - contact.heading_deg);
}

Pose PoseOf(const State& own, const State& contact) {
  return {ContactAngleDeg(own, contact), RelativeBearingDeg(own, contact)};
}

Cpa PredictCpa(const State& own, const State& contact) {
  return PredictCpa(own, GroundVelocity(own), contact, GroundVelocity(contact));
}

Cpa PredictCpa(const State& own, const Vec2& own_velocity_mps, const State& contact,
               const Vec2& contact_velocity_mps) {
  const Vec2 d = contact.pos_m - own.pos_m;
  const Vec2 w = contact_velocity_mps - own_velocity_mps;
  const double w2 = w.squaredNorm();
  double tau = 0.0;
  if (w2 > 1e-12) tau = std::max(0.0, -d.dot(w) / w2);
  return {own.t_s + tau, (d + tau * w).norm()};
}

Cpa SegmentCpa(double t0_s, const Vec2& d0, double t1_s, const Vec2& d1) {
  const Vec2 delta = d1 - d0;
  const double dd = delta.squaredNorm();
  double u = 0.0;
  if (dd > 1e-18) u = std::clamp(-d0.dot(delta) / dd, 0.0, 1.0);
  return {t0_s + u * (t1_s - t0_s), (d0 + u * delta).norm()};
}

}  // namespace roadtest::evaluator
