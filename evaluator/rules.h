// Rule evaluators for Rules 13-17 (paper Sect. 4, Alg. 4-15) built from the
// penalty functions of Alg. 5-11. They are pure functions of measured facts
// (EncounterFacts) and the configuration; measuring the facts from tracks is
// evaluation.h's job. Every deduction or factor is recorded as a Penalty with
// its sentence. Scores are percent in [0, 100], R^max = 100.
//
// Example:
//   EncounterFacts f = ...;            // role kCrossingGiveWay, measured
//   RuleScore s = ScoreRule(f, cfg);
//   s.compliance_pct;                  // e.g. 83.4
//   s.penalties[0].why;                // "keep well clear: safety 100.0 % ..."
#pragma once

#include <optional>
#include <string>

#include "evaluator/config.h"
#include "evaluator/entry_criteria.h"
#include "evaluator/explanation.h"
#include "evaluator/fog_signals.h"
#include "evaluator/geometry.h"
#include "evaluator/maneuver.h"
#include "evaluator/responsibility.h"
#include "evaluator/safety.h"

namespace roadtest::evaluator {

/// What the rule evaluators need about one encounter from one vessel's view.
/// Which clause of Rule 17 allowed a stand-on vessel to act
/// (StandOnActionAllowed): none, (a)(ii) the give-way vessel plainly not
/// acting, or (b) in extremis.
enum class StandOnLicence { kNone, kGiveWayNotActing, kInExtremis };

/// A turn of own judged under Rule 19(d): when it began, its signed size
/// (+ = starboard), and the contact's relative bearing (signed, [-180, 180),
/// + = starboard) and range then.
struct Rule19Turn {
  double t_s = 0.0;
  double change_deg = 0.0;
  double bearing_deg = 0.0;
  double range_m = 0.0;
};

/// A speed judged under Rule 19: where own most exceeded the limit (the
/// fastest she could hold slowing at stop_decel_mps2), m/s.
struct Rule19Speed {
  double t_s = 0.0;
  double speed_mps = 0.0;  ///< reported, or implied by her positions when higher
  double limit_mps = 0.0;
};

/// Rule 19(b)'s fraction: (speed - limit) / ((full_ratio - 1) x safe), in
/// [0, 1]: 1 at full_ratio times the safe speed once the limit is down to it.
double Rule19SafeSpeedFraction(double speed_mps, double limit_mps, double safe_mps,
                               double full_ratio);
/// Rule 19(e)'s fraction: the share of the reduction due by then that was
/// not made, (speed - limit) / max(v0 - limit, bare), in [0, 1].
double Rule19SteerageFraction(double v0_mps, double speed_mps, double limit_mps, double bare_mps);

/// What Rule 19 (Role::kRestrictedVisibility) is judged on, measured from
/// own's track (evaluation.cc; docs/scoring.md 8.9). Speeds are through the
/// water, m/s.
struct Rule19Facts {
  double visibility_m = 0.0;
  double safe_speed_mps = 0.0;  ///< RestrictedVisibilityConfig::SafeSpeedMps
  /// (b): from rule entry to CPA, against a limit falling from the speed at
  /// detection to the safe speed.
  Rule19Speed speed;
  /// (d)(i): the largest turn to port begun while the contact bore forward
  /// of the beam and own was not overtaking it. (d)(ii): the largest turn
  /// toward the contact's side begun while it bore abeam or abaft the beam.
  std::optional<Rule19Turn> port_turn_forward;
  std::optional<Rule19Turn> turn_toward_abaft;
  /// (e): when own had to reduce to bare steerage way (the fog signal of a
  /// contact forward of the beam heard, or close quarters with it not
  /// avoided; either with a close-quarters situation still predicted), why
  /// in words, the range and own's speed then. Unset: (e) never applied.
  std::optional<double> steerage_t_s;
  std::string steerage_why;
  double steerage_range_m = 0.0;
  double steerage_v0_mps = 0.0;
  /// (e): from then to CPA, against a limit falling from steerage_v0_mps to
  /// bare steerage way.
  Rule19Speed steerage;
};

struct EncounterFacts {
  Role role = Role::kNone;
  /// Own's and the contact's kinds at rule entry (Rule 18, responsibility.h):
  /// they name the clause behind kGiveWay and kStandOn.
  VesselKind own_kind = VesselKind::kPowerDriven;
  VesselKind contact_kind = VesselKind::kPowerDriven;
  double r_detect_m = 0.0;
  Pose pose0;
  double r_cpa_m = 0.0;
  double t_cpa_s = 0.0;
  Pose pose_cpa;
  SafetyResult safety;
  /// CPA predicted at rule entry from straight-line motion, m: at or beyond
  /// R_pref no maneuver is required (Sect. 4.4).
  std::optional<double> predicted_cpa0_m;
  ManeuverSummary own;  ///< measured with the role's minimum detectable turn
  /// Give-way: the contact (stand-on) was forced to an evasive action before
  /// CPA: in extremis (InExtremis) and not for a duty toward a third vessel
  /// (Alg. 4 line 6 "hindrance", Alg. 15). Time, range and predicted CPA then.
  std::optional<double> hindrance_t_s;
  std::optional<double> hindrance_range_m;
  std::optional<double> hindrance_predicted_cpa_m;
  StandOnLicence hindrance_licence = StandOnLicence::kNone;  ///< which clause allowed it
  /// Give-way: why a maneuver of the stand-on contact was not charged as
  /// hindrance (explanation only). Empty when it did not maneuver.
  std::string no_hindrance_why;
  /// Stand-on: predicted CPA and range where own took its evasive action
  /// (start of its largest turn, else its first detectable change), for the
  /// in-extremis test.
  std::optional<double> predicted_cpa_at_maneuver_m;
  std::optional<double> evasive_range_m;
  /// Stand-on: the give-way contact had made a detectable maneuver (its own
  /// role's threshold) before own's evasive action (Rule 17(a)(ii) test).
  bool give_way_maneuvered_before_action = true;
  /// Stand-on: the contact was on own's port side when own maneuvered.
  bool contact_to_port_at_maneuver = false;
  /// Overtaking: closest range while crossing ahead of the overtaken bow.
  std::optional<double> bow_cross_range_m;
  /// Overtaking: time the geometry turned into a crossing with risk.
  std::optional<double> became_crossing_t_s;
  /// Stand-on: a give-way/head-on duty toward another contact was in force
  /// when own took its evasive action (Alg. 9 line 6, Sect. 4.3), in words.
  /// Empty when none.
  std::string other_obligation;
  /// Role::kRestrictedVisibility only.
  Rule19Facts rule19;
};

struct RuleScore {
  std::optional<double> compliance_pct;  ///< nullopt for Role::kNone (CPA and safety only)
  Penalties penalties;
};

// --- Penalty functions (fractions in [0, 1]) -------------------------------

/// Alg. 5: delay fraction of the maximum deduction. r_maneuver nullopt = no
/// maneuver before CPA (full penalty). Normalised over [r_cpa, r_detect].
double DelayFraction(double r_detect_m, std::optional<double> r_maneuver_m, double r_cpa_m,
                     RampShape shape);
/// Alg. 7: non-apparent course change penalty fraction (0 .. max/100).
double NonApparentTurnPenalty(double abs_turn_deg, double apparent_deg, double md_deg,
                              double max_pct, RampShape shape);
/// Alg. 8: non-apparent speed change penalty fraction (0 .. max/100).
double NonApparentSpeedPenalty(double v0_mps, double v_min_mps, double apparent_pct,
                               double max_pct);
/// Alg. 10: course change deduction in points (0 .. max_pct).
double CourseChangeDeduction(double abs_dev_deg, double md_deg, double apparent_deg, double max_pct,
                             RampShape shape);

/// Rule 17(b): a stand-on vessel acting at `range_m` with a predicted CPA of
/// `predicted_cpa_m` is in extremis: range <= stand_on.in_extremis_range_m
/// and predicted CPA < R_min.
bool InExtremis(double range_m, double predicted_cpa_m, const EvalConfig& config);

/// Rule 17(a)(ii): the give-way vessel is plainly not taking appropriate
/// action: it has made no detectable maneuver (`give_way_maneuvered` false),
/// the range is at most stand_on.may_act_range_m and the predicted CPA is
/// below R_min.
bool GiveWayFailureApparent(double range_m, double predicted_cpa_m, bool give_way_maneuvered,
                            const EvalConfig& config);

/// The smallest turn (deg) that counts as the give-way vessel's maneuver
/// when Rule 17(a)(ii) asks whether it has acted: the larger of
/// maneuver.give_way_min_turn_deg and maneuver.stand_on_min_turn_deg. With
/// the paper's default of 0 for the give-way vessel, a heading settling by a
/// thousandth of a degree on its first leg would otherwise count as "acting"
/// (docs/scoring.md 8.2). Speed changes count from maneuver.min_speed_change_mps.
double GiveWayActionVisibleDeg(const EvalConfig& config);

/// Why the stand-on vessel's action at `range_m` was allowed (Rule 17(a)(ii)
/// or (b)); kNone when it was not. The one test for compensating the stand-on
/// vessel (Alg. 9 lines 7-8) and for charging hindrance (Alg. 4 line 6,
/// Alg. 15), so the two perspectives always agree.
StandOnLicence StandOnActionAllowed(double range_m, double predicted_cpa_m,
                                    bool give_way_maneuvered, const EvalConfig& config);

/// True when Sect. 4.4's "if a maneuver is required" does not hold: the CPA
/// predicted at rule entry and the actual CPA are both at least R_pref
/// (give_way.exempt_clear_passing).
bool ManeuverNotRequired(const EncounterFacts& facts, const EvalConfig& config);

/// Scores the encounter for `facts.role` (Alg. 4, 9, 12-15).
RuleScore ScoreRule(const EncounterFacts& facts, const EvalConfig& config);

}  // namespace roadtest::evaluator
