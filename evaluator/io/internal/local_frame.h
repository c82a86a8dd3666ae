// Internal to roadtest::io: geodetic latitude/longitude to the local
// east/north tangent plane (metres) around a fixed origin, via
// GeographicLib::LocalCartesian on the WGS84 ellipsoid at height 0.
#pragma once

#include <GeographicLib/LocalCartesian.hpp>

#include "evaluator/geometry.h"

namespace roadtest::evaluator::io::internal {

class LocalFrame {
 public:
  LocalFrame(double lat0_deg, double lon0_deg)
      : lat0_(lat0_deg), lon0_(lon0_deg), lc_(lat0_deg, lon0_deg, 0.0) {}
  /// (east, north) metres of (lat, lon) from the origin. `up_m`, if given,
  /// receives the point's height above the tangent plane, m (< 0 away from
  /// the origin; see PlaneShortening).
  Vec2 ToLocal(double lat_deg, double lon_deg, double* up_m = nullptr) const {
    double x = 0, y = 0, z = 0;
    lc_.Forward(lat_deg, lon_deg, 0.0, x, y, z);
    if (up_m != nullptr) *up_m = z;
    return {x, y};
  }
  double lat0_deg() const { return lat0_; }
  double lon0_deg() const { return lon0_; }

 private:
  double lat0_, lon0_;
  GeographicLib::LocalCartesian lc_;
};

/// The earth's mean radius (IUGG), m: for the extent of a projection and
/// the spikes of a track, where the ellipsoid's detail does not matter.
inline constexpr double kMeanEarthRadiusM = 6371008.8;

/// The fraction by which the tangent plane shortens a range near a point
/// `up_m` above it (ToLocal), at worst (along the line to the origin): the
/// plane keeps x and y and drops the height, which scales the radial
/// direction by cos(angle from the origin) = 1 + up_m / R on a sphere of
/// the earth's mean radius R. 0 at the origin, 0.001 at ~285 km, 1 at 90 deg.
inline double PlaneShortening(double up_m) { return -up_m / kMeanEarthRadiusM; }

}  // namespace roadtest::evaluator::io::internal
