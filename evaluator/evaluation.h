// Scores one encounter of two tracks from one vessel's perspective (paper
// Alg. 1-2): pose at detection and entry criteria, actual CPA, safety, the
// maneuver measurement, the derived checks the rules need, and the rule score.
//
// Example:
//   EncounterWindow w{.vessel_a = "own", .vessel_b = "tgt", .t_detect_s = 0, .t_end_s = 900};
//   EncounterResult r = EvaluatePerspective(own, tgt, w, /*duties=*/{}, cfg);
//   r.role;            // Role::kHeadOn
//   r.compliance_pct;  // e.g. 96.0
#pragma once

#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "evaluator/config.h"
#include "evaluator/entry_criteria.h"
#include "evaluator/explanation.h"
#include "evaluator/geometry.h"
#include "evaluator/maneuver.h"
#include "evaluator/responsibility.h"
#include "evaluator/safety.h"
#include "evaluator/track.h"

namespace roadtest::evaluator {

/// The time window of one meeting of a pair (from encounter detection).
struct EncounterWindow {
  std::string vessel_a, vessel_b;
  int meeting = 1;          ///< 1 for the pair's first meeting, 2 for the second, ...
  double t_detect_s = 0.0;  ///< first time range <= R_detect (sub-frame)
  /// Rule entry (Alg. 3): when a risk of collision first existed. Equals
  /// t_detect_s unless the pair had no risk at detection and one developed
  /// later ("continue tracking ... and evaluate subsequent rule entry").
  /// NaN = t_detect_s.
  double t_entry_s = std::numeric_limits<double>::quiet_NaN();
  double t_end_s = 0.0;  ///< past CPA, opening, beyond R_detect + hysteresis
  /// false: ended by a data gap or the end of a track before the pair was
  /// past CPA and opening (a cut after CPA still judges a complete passage).
  bool complete = true;
  std::string end_reason;  ///< "opened", "data gap", "end of data"
  /// Ended by a gap beyond the tracks' gap limit (EncounterEngine::Options::
  /// estimate_across_gaps): the CPA is sought up to this time instead of
  /// t_end_s, interpolating linearly across the gap (cpa_estimate). NaN: up
  /// to t_end_s, never across a gap.
  double t_cpa_until_s = std::numeric_limits<double>::quiet_NaN();
};

/// One measured point of the series around the maneuver (-vv reports).
struct SeriesPoint {
  double t_s, heading_deg, speed_mps, range_m;
};

struct EncounterResult {
  std::string vessel, contact;
  int meeting = 1;
  Role role = Role::kNone;
  Kinds kinds;  ///< at rule entry
  /// The rule that gave the role (RuleOfRole): "Rule 15", "Rule 18(a)(iii)", ...
  std::string rule;
  double t_detect_s = 0.0, r_detect_m = 0.0;  ///< encounter start
  double t_entry_s = 0.0, r_entry_m = 0.0;    ///< rule entry (= detection unless later)
  Pose pose0;                                 ///< pose at rule entry (determines the rule)
  double predicted_r_cpa0_m = 0.0;            ///< predicted CPA at rule entry
  double t_cpa_s = 0.0, r_cpa_m = 0.0;
  Pose pose_cpa;
  double t_end_s = 0.0;
  bool complete = true;
  /// Longest interval between consecutive samples of either vessel over the
  /// encounter (intervals overlapping [t_detect_s, max(t_end_s, t_cpa_s)]), s.
  double max_gap_s = 0.0;
  /// The CPA time lies strictly inside an interval between samples longer
  /// than encounter.max_gap_s: r_cpa is interpolated across a bridged gap
  /// (AIS, encounter.ais_max_gap_s) rather than measured near reports.
  bool cpa_interpolated = false;
  /// The CPA lies inside a gap beyond the tracks' gap limit, across which it
  /// was estimated (EncounterWindow::t_cpa_until_s); implies cpa_interpolated.
  bool cpa_estimate = false;
  ManeuverSummary maneuver;
  SafetyResult safety;
  std::optional<double> compliance_pct;  ///< nullopt for role "none"
  Penalties penalties;
  /// Rules 6 and 8, general conduct (category II, conduct.h): nullopt for
  /// role "none". Its penalties name the clause ("turn-back-8d", ...).
  std::optional<double> conduct_pct;
  Penalties conduct_penalties;
  /// Rule 7 as the vessel reported it (category II, risk_assessment.h):
  /// nullopt for role "none" and when the vessel reported no assessment in
  /// the run. Its penalties: "late-risk-7", "missed-risk-7", "role-7".
  std::optional<double> assessment_pct;
  Penalties assessment_penalties;
  std::vector<std::string> notes;
  std::vector<SeriesPoint> series;
};

/// Role of `own` toward `contact` from the states at t_detect_s (Alg. 3),
/// with the tracks' kinds then (Track::KindAt, Rule 18). Also returns the
/// predicted CPA range used.
Role RoleAtDetection(const Track& own, const Track& contact, double t_detect_s,
                     const EvalConfig& config, double* predicted_r_cpa_m = nullptr);

/// The same from the two states at one time (both at the same t_s). Between
/// two power-driven vessels: Alg. 3, kNone when either is stationary
/// (IsStationary, entry_criteria.h). Otherwise, with a risk of collision:
/// overtaking and overtaken by Rule 13 when both move, else kGiveWay or
/// kStandOn as Rule 18 says (Rule18) when the vessel that keeps out of the
/// way moves, else kNone (docs/scoring.md, "Rule 18").
Role RoleFromStates(const State& own, const State& contact, const EvalConfig& config,
                    double* predicted_r_cpa_m = nullptr, Kinds kinds = {});

/// The rule that gives `role` between vessels of `kinds`, for reports:
/// "Rule 13", "Rule 14", "Rule 15", "Rule 18(a)(iii)", ...; empty for kNone.
std::string RuleOfRole(Role role, Kinds kinds);

/// Work both perspectives of one encounter share: the actual CPA over the
/// same window, and each vessel's maneuver measured with the same threshold
/// (the give-way side measures the stand-on vessel's for hindrance). Pass
/// the same object to both EvaluatePerspective calls of a window; it is
/// filled on first use. Results are identical with or without it.
struct SharedEvaluation {
  bool series = true;  ///< fill EncounterResult::series (false: left empty)
  std::optional<Cpa> cpa;
  bool have_cpa = false;
  struct Measured {
    const Track* own;
    double t0_s, t1_s, min_turn_deg;
    ManeuverSummary summary;
  };
  std::deque<Measured> maneuvers;  // a deque: references stay valid as it grows
};

/// A give-way or head-on duty of one vessel toward a third vessel (Alg. 9
/// line 6, Sect. 4.3): it explains a stand-on maneuver made while it lasted.
struct Duty {
  std::string contact;  ///< the third vessel's id
  Role role = Role::kNone;
  double t_from_s = 0.0;                                    ///< rule entry of that encounter, s
  double t_to_s = std::numeric_limits<double>::infinity();  ///< its end (+inf while open), s
};

/// A stand-on role of one vessel toward a third vessel, with that vessel's
/// track: a maneuver that Rule 17(a)(ii) or (b) allowed toward it
/// (StandOnActionAllowed) explains a stand-on maneuver toward the window's
/// contact made at the same time (docs/scoring.md 8.2, "several give-way
/// vessels that do not act").
struct StandOnPeer {
  const Track* track = nullptr;                             ///< the third vessel (the give-way one)
  double t_from_s = 0.0;                                    ///< rule entry of that encounter, s
  double t_to_s = std::numeric_limits<double>::infinity();  ///< its end (+inf while open), s
};

/// The other duties of the two vessels of one window, each toward vessels
/// other than the window's pair.
struct OtherDuties {
  std::vector<Duty> own;      ///< compensate own's stand-on maneuvers (Alg. 9 line 6)
  std::vector<Duty> contact;  ///< explain the contact's, so they are no hindrance (Alg. 4 line 6)
  std::vector<StandOnPeer> own_stand_on;      ///< the same, for a licensed action of own
  std::vector<StandOnPeer> contact_stand_on;  ///< the same, for the contact's
  /// Every other encounter of own (any role; t_from_s its detection), and of
  /// the contact: the traffic around each vessel for Rule 6 (conduct.h).
  std::vector<Duty> own_traffic;
  std::vector<Duty> contact_traffic;
};

/// The first duty in `duties` in force at `t_s` (t_from <= t < t_to), or null.
const Duty* DutyAt(const std::vector<Duty>& duties, double t_s);

/// Evaluates `own`'s conduct toward `contact` in window `w`.
/// `duties`: give-way or head-on duties either vessel had toward third
/// vessels meanwhile. A stand-on maneuver made while such a duty was in
/// force is compensated (own) and is no hindrance charged to the give-way
/// vessel (contact).
/// `shared`: optional, see SharedEvaluation.
/// Precondition: both tracks are defined at w.t_detect_s.
EncounterResult EvaluatePerspective(const Track& own, const Track& contact,
                                    const EncounterWindow& w, const OtherDuties& duties,
                                    const EvalConfig& config, SharedEvaluation* shared = nullptr);

}  // namespace roadtest::evaluator
