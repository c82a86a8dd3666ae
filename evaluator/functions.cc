#include "evaluator/functions.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"

namespace roadtest::evaluator {

double SinSquared(double phi_deg, double phi0_deg) {
  const double s = std::sin(common::DegToRad(phi_deg + phi0_deg));
  return s * s;
}

double PortStep(double phi_deg, double phi0_deg) {
  return common::Wrap180(phi_deg + phi0_deg) < 0.0 ? 1.0 : 0.0;
}

double PortSquared(double phi_deg, double phi0_deg) {
  const double h = (std::sin(common::DegToRad(phi_deg + phi0_deg)) - 1.0) / 2.0;
  return h * h;
}

double PortFourth(double phi_deg, double phi0_deg) {
  const double h = PortSquared(phi_deg, phi0_deg);
  return h * h;
}

double NoPoseFunction(double /*phi_deg*/, double /*phi0_deg*/) { return 1.0; }

PoseFunction PoseFunctionOf(PoseFunctionKind kind) {
  switch (kind) {
    case PoseFunctionKind::kSin2:
      return SinSquared;
    case PoseFunctionKind::kStep:
      return PortStep;
    case PoseFunctionKind::kPort2:
      return PortSquared;
    case PoseFunctionKind::kPort4:
      return PortFourth;
    case PoseFunctionKind::kNone:
      break;
  }
  return NoPoseFunction;
}

double LinearRamp(double u) { return std::clamp(u, 0.0, 1.0); }
double QuadraticRamp(double u) {
  const double c = std::clamp(u, 0.0, 1.0);
  return c * c;
}

Ramp RampOf(RampShape shape) { return shape == RampShape::kQuadratic ? QuadraticRamp : LinearRamp; }

double Normalize(double x, double x0, double x1) {
  if (x1 == x0) return x < x1 ? 0.0 : 1.0;
  return std::clamp((x - x0) / (x1 - x0), 0.0, 1.0);
}

}  // namespace roadtest::evaluator
