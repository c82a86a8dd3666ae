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
  /// (east, north) metres of (lat, lon) from the origin.
  Vec2 ToLocal(double lat_deg, double lon_deg) const {
    double x = 0, y = 0, z = 0;
    lc_.Forward(lat_deg, lon_deg, 0.0, x, y, z);
    return {x, y};
  }
  double lat0_deg() const { return lat0_; }
  double lon0_deg() const { return lon0_; }

 private:
  double lat0_, lon0_;
  GeographicLib::LocalCartesian lc_;
};

}  // namespace roadtest::evaluator::io::internal
