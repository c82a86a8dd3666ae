// The helm of the ROS 2 wire vessel (ros2_wire_vessel.cc): a deliberately
// small COLREGS give-way rule, enough to pass head-on and crossing give-way
// encounters, written against plain numbers so that it needs neither the
// road test's types nor the ROS 2 ones and is unit-tested by hand
// (tests/ros2/give_way_test.cc). Not the reference vessel's autonomy
// (vessel_sdk/reference/autonomy.h), which handles every role.
//
// Rule: a contact within detect_m whose predicted closest point of approach
// (CPA), with own ship on its route heading, is ahead in time and closer than
// clear_cpa_m is a risk of collision. At the first such moment own ship turns
// once to starboard by the smallest of min_turn_deg, min_turn_deg + step_deg,
// ... max_turn_deg that clears it (predicted CPA >= clear_cpa_m), max_turn_deg
// if none does, and holds that heading (Rule 16: early and substantial
// action; Rule 8(b): a turn large enough to be readily apparent). It
// returns to the route heading once every contact is opening (past its CPA)
// and beyond detect_m, that is when the encounter is over for the certifier.
//
// Frames and units: positions x_m east / y_m north of the scenario origin,
// headings compass degrees [0, 360) (0 = north, clockwise), speeds m/s.
//
// Example:
//   GiveWay helm({.detect_m = 300, .clear_cpa_m = 100});
//   double heading = helm.Decide(own, 0.0, contacts);  // 0 = route heading north
#pragma once

#include <vector>

namespace roadtest::ros2_interop {

/// Position and motion of a vessel: metres, compass degrees, m/s.
struct Kinematics {
  double x_m = 0;
  double y_m = 0;
  double heading_deg = 0;
  double speed_mps = 0;
};

/// Closest point of approach of two vessels holding course and speed.
struct Cpa {
  double tcpa_s = 0;  ///< time to CPA from now, s; < 0 when already past it (opening)
  double dcpa_m = 0;  ///< range at CPA, m (the present range when tcpa_s < 0)
};

/// The CPA of `contact` from `own`, both at constant velocity. Vessels with
/// no relative motion have tcpa_s = 0 and dcpa_m = the present range.
Cpa PredictCpa(const Kinematics& own, const Kinematics& contact);

/// Compass heading `h` in [0, 360).
double NormalizeHeading(double h);

struct GiveWayParams {
  double detect_m = 300;     ///< R_detect: contacts beyond it are no risk, m (> 0)
  double clear_cpa_m = 100;  ///< a predicted CPA below it is a risk, m (> 0)
  double min_turn_deg = 40;  ///< smallest starboard turn, deg
  double max_turn_deg = 90;  ///< largest starboard turn, deg (>= min_turn_deg)
  double step_deg = 10;      ///< turns tried between them, deg (> 0)
};

class GiveWay {
 public:
  explicit GiveWay(const GiveWayParams& params) : p_(params) {}

  /// The heading to steer now, compass degrees: `route_heading_deg` unless
  /// a contact in `contacts` (perceived, not truth) is a risk of collision
  /// (see the file comment). `own.heading_deg` is not used: risk is always
  /// judged on the route heading, so that the decision does not chase the
  /// turn in progress.
  double Decide(const Kinematics& own, double route_heading_deg,
                const std::vector<Kinematics>& contacts);

  /// True while the starboard turn is held.
  bool avoiding() const { return avoiding_; }

 private:
  GiveWayParams p_;
  bool avoiding_ = false;
  double turn_deg_ = 0;
};

}  // namespace roadtest::ros2_interop
