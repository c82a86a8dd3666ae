// General conduct (Table 1 category II): Rule 8, action to avoid collision,
// and Rule 6, safe speed, judged per encounter beside the encounter's Rule
// 13-19 score (docs/scoring.md 8.10). The paper leaves category II to future
// work (Sect. 5.3); the clauses are scored in the style of Alg. 4-8: R^max =
// 100, one factor per clause, each recorded as a Penalty naming the clause.
//
// ScoreConduct is a pure function of measured facts (ConductFacts) and the
// configuration; evaluation.cc measures the facts from the tracks.
//
// Example:
//   ConductFacts f = ...;                 // a give-way vessel's encounter
//   RuleScore s = ScoreConduct(f, cfg);
//   s.compliance_pct;                     // e.g. 75.0
//   s.penalties[0].id;                    // "turn-back-8d"
#pragma once

#include <cstddef>
#include <optional>

#include "evaluator/config.h"
#include "evaluator/entry_criteria.h"
#include "evaluator/rules.h"

namespace roadtest::evaluator {

/// Rule 8(d): a turn of own back toward the contact (opposite to her
/// avoiding deviation) begun after her first action and before CPA that
/// lowered the predicted CPA (straight-line, m, at the turn's start and end)
/// below conduct.turn_back_margin_m.
struct TurnBack {
  double t_s = 0.0;
  double change_deg = 0.0;  ///< signed, + = starboard
  double range_m = 0.0;     ///< when it began
  double cpa_before_m = 0.0;
  double cpa_after_m = 0.0;
};

/// What Rules 6 and 8 are judged on in one encounter from own's view. Ranges
/// m, speeds through the water m/s, times s, angles deg.
struct ConductFacts {
  Role role = Role::kNone;
  /// Own had to act to avoid collision: give-way, head-on, overtaking, Rule
  /// 18 give-way, Rule 19. A stand-on vessel is judged on (e) only, and on
  /// (d)'s turn back when she acted (Rule 17 has her keep her speed, so
  /// Rule 6 is not held against her).
  bool must_act = false;
  bool stationary = false;             ///< own stationary at rule entry (Sect. 6.2)
  bool maneuver_not_required = false;  ///< ManeuverNotRequired (Sect. 4.4)
  double predicted_cpa0_m = 0.0;
  double r_cpa_m = 0.0;
  /// (a): own's first action: the start of her first listed turn
  /// (>= maneuver.turn_min_step_deg), else of her first detectable change
  /// of speed; unset when she made neither before CPA.
  std::optional<double> action_t_s;
  double action_range_m = 0.0;
  double action_time_to_cpa_s = 0.0;  ///< predicted then, straight-line
  /// (b), (c): the largest single turn in the direction of the deviation
  /// (a turn back is no avoiding action), the deviation from the course at
  /// rule entry with the largest magnitude (signed), how many turns, and
  /// the slow-down (speed at rule entry, least speed before CPA).
  double largest_turn_deg = 0.0;
  double deviation_deg = 0.0;
  std::size_t turns = 0;
  double v0_mps = 0.0;
  double v_min_mps = 0.0;
  std::optional<TurnBack> turn_back;  ///< (d): the one that lowered the CPA most
  /// (e): when the range first came within R_min with a predicted CPA below
  /// R_nm, own's speed at rule entry (the slow-down is judged from it, so
  /// slowing early counts) and her least speed from then to CPA.
  std::optional<double> slacken_t_s;
  double slacken_range_m = 0.0;
  double slacken_v0_mps = 0.0;
  double slacken_v_min_mps = 0.0;
  /// Rule 6 in restricted visibility (a contact in sight; Rule 19 encounters
  /// have 19(b) instead): the speed that most exceeded the limit falling
  /// from the speed at detection to the safe speed. Unset: not judged.
  std::optional<Rule19Speed> visibility_speed;
  double visibility_m = 0.0;
  double safe_speed_mps = 0.0;
  /// Rule 6 in dense traffic: when at least conduct.dense_traffic_vessels
  /// were within R_detect at once, how many at most, and the speed that most
  /// exceeded the limit falling from then to dense_traffic_speed_mps.
  std::optional<double> dense_t_s;
  int dense_vessels = 0;
  Rule19Speed traffic_speed;
};

/// Roles whose vessel must act to avoid collision (ConductFacts::must_act).
bool MustAct(Role role);

/// Rule 8(a): the fraction of the late-action penalty, in [0, 1]: 0 at or
/// beyond `ample_range_m` or with at least `ample_time_s` (> 0) to CPA,
/// growing linearly to 1 at R_min `minimum_m`.
double LateActionFraction(double range_m, double time_to_cpa_s, double ample_range_m,
                          double ample_time_s, double minimum_m);

/// Rule 8(d): the fraction of the safe-distance penalty, in [0, 1]: 0 at or
/// beyond R_min, growing linearly to 1 at R_col.
double UnsafeDistanceFraction(double r_cpa_m, double minimum_m, double collision_m);

/// Scores Rules 6 and 8 for `facts` (nullopt compliance for Role::kNone).
RuleScore ScoreConduct(const ConductFacts& facts, const EvalConfig& config);

}  // namespace roadtest::evaluator
