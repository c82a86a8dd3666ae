// Angle conventions used everywhere in roadtest. Spelled once, here.
//
//   * Compass frame: x east, y north (metres); heading/course 0 deg = north,
//     increasing clockwise. Velocity of a vessel = v * (sin h, cos h).
//   * Relative bearing beta: bearing of the contact from ownship's bow,
//     clockwise, in [0, 360).
//   * Contact angle alpha: ownship's relative bearing as seen from the
//     contact, in [-180, 180); positive to the contact's starboard.
//     A true port-to-port passage is beta = 270, alpha = -90 (paper Fig. 2, 11).
//
// Example:
//   double b = Wrap360(-10.0);   // 350
//   double a = Wrap180(190.0);   // -170
#pragma once

#include <cmath>
#include <numbers>

namespace roadtest::common {

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

inline double DegToRad(double deg) { return deg / kDegPerRad; }
inline double RadToDeg(double rad) { return rad * kDegPerRad; }

/// Maps any finite angle (deg) to [0, 360). The paper's "angle^360" operator.
inline double Wrap360(double deg) {
  // Fast paths with fmod's exact results (x - 360 is exact for x in
  // [360, 720), Sterbenz): wrapping is in every frame's inner loop.
  if (deg >= 0.0 && deg < 360.0) return deg;
  if (deg >= 360.0 && deg < 720.0) return deg - 360.0;
  double w = deg >= -360.0 && deg < 0.0 ? deg : std::fmod(deg, 360.0);
  if (w < 0.0) w += 360.0;
  if (w >= 360.0) w -= 360.0;  // fmod rounding of tiny negatives
  return w;
}

/// Maps any finite angle (deg) to [-180, 180). The paper's "angle^180" operator.
inline double Wrap180(double deg) {
  double w = Wrap360(deg + 180.0) - 180.0;
  return w;
}

/// Signed smallest rotation (deg) from `from_deg` to `to_deg`, in [-180, 180);
/// positive = clockwise (to starboard).
inline double AngleDiff(double to_deg, double from_deg) { return Wrap180(to_deg - from_deg); }

}  // namespace roadtest::common
