// Maneuver measurement of one vessel during one encounter (paper Alg. 2
// lines 9-10, Sect. 4.2-4.5): course and speed at detection, the first change
// beyond the minimum detectable turn or speed change (t_maneuver, r_maneuver),
// the maximum course deviation (wrapped at +-180), v_min/v_max before CPA, and
// the individual turns, so that a series of small turns is visible as such.
//
// Courses are compass headings (Rule 14 judges the compass course, Sect. 4.5).
//
// Example:
//   ManeuverSummary m = MeasureManeuver(own, contact, t_detect, t_cpa, 0.0, cfg.maneuver);
//   m.max_deviation_deg;  // +35: largest deviation, to starboard
#pragma once

#include <optional>
#include <vector>

#include "evaluator/config.h"
#include "evaluator/track.h"

namespace roadtest::evaluator {

/// One turn: a period of continuous heading change.
struct Turn {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  double change_deg = 0.0;     ///< signed, + = starboard
  double range_start_m = 0.0;  ///< range to the contact when the turn began
};

struct ManeuverSummary {
  double course0_deg = 0.0;  ///< heading at detection
  double v0_mps = 0.0;       ///< speed at detection
  bool stationary = false;   ///< v0 <= stationary speed: heading meaningless
  /// First time in (t_detect, t_cpa] the heading deviates beyond the minimum
  /// detectable turn or the speed beyond the minimum detectable change.
  std::optional<double> t_maneuver_s;
  std::optional<double> r_maneuver_m;  ///< range to the contact at t_maneuver
  bool maneuver_is_turn = false;       ///< the first change was a course change
  /// Signed deviation from course0 with the largest magnitude before CPA.
  double max_deviation_deg = 0.0;
  std::optional<double> t_max_deviation_s;
  double v_min_mps = 0.0;   ///< before CPA
  double v_max_mps = 0.0;   ///< before CPA
  std::vector<Turn> turns;  ///< turns before CPA, in time order
  /// Largest single turn magnitude (deg); the "one readily apparent maneuver".
  double largest_turn_deg = 0.0;
  double largest_turn_signed_deg = 0.0;
};

/// Measures `own` over [t_detect_s, t_cpa_s] using `contact` for ranges.
/// `min_turn_deg` is the role's minimum detectable turn (give-way 0, stand-on 2).
/// Precondition: both tracks are defined at t_detect_s.
ManeuverSummary MeasureManeuver(const Track& own, const Track& contact, double t_detect_s,
                                double t_cpa_s, double min_turn_deg, const EvalConfig& config);

}  // namespace roadtest::evaluator

namespace roadtest::evaluator {
/// The turn that Alg. 7 judges (|Delta theta|, the absolute course
/// deviation) with its direction: the deviation from the course at rule
/// entry with the largest magnitude before CPA (max_deviation_deg), signed,
/// + = starboard. A small turn that a larger one follows never decides the
/// direction or the size; a series of turns is judged by where it took the
/// course (docs/scoring.md, "Judged turn").
/// `series_by_largest_turn` (maneuver.series_judged_by_largest_turn): with
/// several turns, the size is the largest single turn in the deviation's
/// direction, at most |deviation| (a stricter reading of Rule 8's "series of
/// small alterations"); the direction stays the deviation's.
double JudgedTurnDeg(const ManeuverSummary& m, bool series_by_largest_turn = false);
}  // namespace roadtest::evaluator
