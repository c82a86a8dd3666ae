// The evaluation function library (paper Sect. 6.1): pose functions of an
// angle phi (a contact angle alpha or a relative bearing beta) with a steering
// angle phi_0 (Eq. 14-17), and linear/quadratic ramps of range and speed.
// Rule and safety evaluators look their shapes up here by the enums of
// config.h (names are resolved once, when the configuration loads).
//
// Every function returns a fraction in [0, 1].
//
// Example:
//   PoseFunction f = PoseFunctionOf(PoseFunctionKind::kPort2);   // Eq. 16
//   f(-90.0, 0.0);   // 1.0: a port aspect is preferred
//   f(+90.0, 0.0);   // 0.0
//   Ramp r = RampOf(RampShape::kQuadratic);
//   r(0.5);          // 0.25
#pragma once

#include "evaluator/config.h"

namespace roadtest::evaluator {

/// f(phi_deg, phi0_deg) -> [0, 1].
using PoseFunction = double (*)(double, double);
/// f(u) -> [0, 1] for u in [0, 1] (u is clamped first).
using Ramp = double (*)(double);

/// Eq. 14: sin^2(phi + phi0).
double SinSquared(double phi_deg, double phi0_deg);
/// Eq. 15: step(phi) - step(phi0), read as a step that is 1 on the port half
/// [-180, 0) of (phi + phi0) and 0 on the starboard half (docs/scoring.md).
double PortStep(double phi_deg, double phi0_deg);
/// Eq. 16: ((sin(phi + phi0) - 1) / 2)^2.
double PortSquared(double phi_deg, double phi0_deg);
/// Eq. 17: ((sin(phi + phi0) - 1) / 2)^4.
double PortFourth(double phi_deg, double phi0_deg);

/// The constant 1: the "none" pose function.
double NoPoseFunction(double phi_deg, double phi0_deg);

/// sin2 (Eq. 14), step (Eq. 15), port2 (Eq. 16), port4 (Eq. 17), none (1).
PoseFunction PoseFunctionOf(PoseFunctionKind kind);

/// Linear ramp clamp(u, 0, 1) and quadratic ramp clamp(u, 0, 1)^2.
double LinearRamp(double u);
double QuadraticRamp(double u);
/// LinearRamp or QuadraticRamp.
Ramp RampOf(RampShape shape);

/// Normalised position of x between x0 and x1, clamped to [0, 1]
/// (0 when x1 == x0 and x < x1, else 1). Used with a Ramp for range/speed.
double Normalize(double x, double x0, double x1);

}  // namespace roadtest::evaluator
