// Evaluation configuration (paper Sect. 6.2): every threshold, penalty and
// function shape the scoring core uses, as one plain struct with defaults,
// units in the field names, and a strict JSON loader.
//
// The JSON document may give any subset of keys; the others keep the values of
// the preset named by "preset" ("ship" by default, or "usv"). Unknown keys,
// wrong types, NaN/inf, negative ranges and out-of-order thresholds are errors
// ([roadtest.config.1xx], docs/errors.md) naming the key and the value. Every
// key, its unit and default is listed in docs/configuration.md.
//
// Example:
//   EvalConfig c = LoadConfig(nlohmann::json::parse(R"({"preset": "usv",
//                                  "ranges_m": {"minimum": 30}})"));
//   c.ranges_m.minimum;    // 30
//   c.ranges_m.preferred;  // 50, from the usv preset
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/enum_names.h"

namespace roadtest::evaluator {

// ---------------------------------------------------------------- shapes
// The configuration names functions by strings in JSON; they become these
// enums when the configuration loads, so no string is compared while scoring.

/// Combination of range and pose in the safety score (Table 3).
enum class SafetyFunction {
  kRangeOnly,       ///< Eq. 3
  kPoseOnly,        ///< Eq. 4
  kWeighted,        ///< Eq. 7
  kMultiplicative,  ///< Eq. 8
  kReward,          ///< Eq. 9
  kEffectiveRange,  ///< Eq. 10-11
};
inline constexpr common::EnumNames<SafetyFunction, 6> kSafetyFunctionNames{{{
    {SafetyFunction::kRangeOnly, "range-only"},
    {SafetyFunction::kPoseOnly, "pose-only"},
    {SafetyFunction::kWeighted, "weighted"},
    {SafetyFunction::kMultiplicative, "multiplicative"},
    {SafetyFunction::kReward, "reward"},
    {SafetyFunction::kEffectiveRange, "effective-range"},
}}};

/// Shape of S_r between two thresholds (Eq. 3, Fig. 6).
enum class RangeShape { kPiecewiseLinear, kStep, kQuadratic };
inline constexpr common::EnumNames<RangeShape, 3> kRangeShapeNames{{{
    {RangeShape::kPiecewiseLinear, "piecewise-linear"},
    {RangeShape::kStep, "step"},
    {RangeShape::kQuadratic, "quadratic"},
}}};

/// Shape of a penalty between its two ends (Sect. 6.1 "linear and quadratic").
enum class RampShape { kLinear, kQuadratic };
inline constexpr common::EnumNames<RampShape, 2> kRampShapeNames{{{
    {RampShape::kLinear, "linear"},
    {RampShape::kQuadratic, "quadratic"},
}}};

/// Library pose function of Sect. 6.1 (Eq. 14-17), or none (constant 1).
enum class PoseFunctionKind { kPort2, kPort4, kSin2, kStep, kNone };
inline constexpr common::EnumNames<PoseFunctionKind, 5> kPoseFunctionNames{{{
    {PoseFunctionKind::kPort2, "port2"},
    {PoseFunctionKind::kPort4, "port4"},
    {PoseFunctionKind::kSin2, "sin2"},
    {PoseFunctionKind::kStep, "step"},
    {PoseFunctionKind::kNone, "none"},
}}};

/// Range thresholds (paper Table 2). Invariant after validation:
/// 0 < collision < near_miss < minimum < preferred <= detect.
struct RangesConfig {
  double detect = 5556.0;     ///< R_detect: nominal detection range, m
  double preferred = 1852.0;  ///< R_pref: preferred range at CPA, m
  double minimum = 926.0;     ///< R_min: minimum acceptable range at CPA, m
  double near_miss = 185.0;   ///< R_nm: near-miss range, m
  double collision = 50.0;    ///< R_col: range assumed to be a collision, m
};

/// Encounter detection and track handling.
struct EncounterConfig {
  double hysteresis_m = 500.0;  ///< an encounter ends beyond detect + this, opening, past CPA
  double max_gap_s = 60.0;      ///< samples further apart than this are a gap
  /// AIS inputs only: gaps up to this are bridged by linear interpolation
  /// (encounters go on across them, a CPA inside one is marked
  /// cpa_interpolated); beyond it a track has a gap as above and the CPA is
  /// estimated across it (cpa_estimate). Default from the report intervals
  /// of the Kystverket samples (docs/scoring.md, "AIS gaps"). s, >= max_gap_s.
  double ais_max_gap_s = 600.0;
  double step_s = 1.0;                 ///< detection frame period, s
  double stationary_speed_mps = 0.25;  ///< at or below this a vessel is stationary
  /// An encounter between two vessels neither of which moved (every sample
  /// of both from detection to its end at or below stationary_speed_mps:
  /// moored or anchored ships) is counted, not scored or reported: it can
  /// have no role and no other encounter depends on it (docs/scoring.md,
  /// "Stationary pairs").
  bool prune_stationary_pairs = true;
  /// Longest time one input may span (latest - earliest sample, s; default 30
  /// days). A log beyond it is an error (input.233), not hours of frames:
  /// a stray time of 1e18 s or a year-9999 AIS date would otherwise be
  /// stepped through frame by frame. > 0.
  double max_time_span_s = 2592000.0;
  /// Vessel types to consider (Sect. 6.2); empty = every vessel.
  std::vector<std::string> vessel_types;
};

/// Entry criteria (Alg. 3).
struct EntryConfig {
  double alpha_crit_13_deg = 45.0;  ///< overtaking tolerance
  double alpha_crit_14_deg = 13.0;  ///< head-on tolerance (>= alpha_crit_15_deg)
  double alpha_crit_15_deg = 10.0;  ///< crossing aspect limit
  /// Risk of collision is assumed when the predicted CPA at detection is at
  /// most this (Alg. 3 line 2 uses R_detect). Metres; <= 0 means "= R_detect".
  double risk_cpa_m = 0.0;
};

/// Safety score (Sect. 3, Eq. 1-11, Table 3).
struct SafetyConfig {
  /// JSON "range-only" (Eq. 3), "pose-only" (Eq. 4), "weighted" (Eq. 7),
  /// "multiplicative" (Eq. 8), "reward" (Eq. 9), "effective-range" (Eq. 10-11).
  SafetyFunction function = SafetyFunction::kRangeOnly;
  /// Shape of S_r between thresholds: "piecewise-linear", "step", "quadratic".
  RangeShape range_shape = RangeShape::kPiecewiseLinear;
  double score_collision_pct = 0.0;     ///< S_r(R_col) and below
  double score_near_miss_pct = 20.0;    ///< S_r(R_nm)
  double score_minimum_pct = 70.0;      ///< S_r(R_min)
  double score_preferred_pct = 100.0;   ///< S_r(R_pref) and beyond
  double pose_alpha_cutoff_deg = 80.0;  ///< alpha_c (Eq. 5)
  double pose_beta_cutoff_deg = 80.0;   ///< beta_c (Eq. 6)
  double pose_max_pct = 100.0;          ///< S_Theta^max (Eq. 4)
  double weight_range = 0.5;            ///< s_r in Eq. 7; s_Theta = 1 - s_r
  double pose_range_bonus_m = 185.0;    ///< r_Theta in Eq. 11, m
};

/// Maneuver measurement (Sect. 4.2-4.3, Alg. 7, 8, 10, 11).
struct ManeuverConfig {
  double give_way_min_turn_deg = 0.0;   ///< Delta theta_md for give-way / head-on
  double stand_on_min_turn_deg = 2.0;   ///< Delta theta_md for stand-on
  double min_speed_change_mps = 0.2;    ///< Delta v_md
  double apparent_turn_deg = 30.0;      ///< Delta theta_app
  double apparent_slowdown_pct = 50.0;  ///< Delta v_app, percent of v0
  /// Turn segmentation (Rule 8, Sect. 4.5: a series of small turns is not one
  /// readily apparent maneuver). Heading changing faster than this is turning, deg/s.
  double turn_rate_min_dps = 0.2;
  /// Turning periods separated by less than this steady time merge into one turn, s.
  double turn_settle_s = 10.0;
  /// Turns smaller than this are noise and not listed, deg.
  double turn_min_step_deg = 3.0;
  /// Alg. 7 judges the course deviation from rule entry (false, the paper).
  /// true: with several turns, the size judged is the largest single turn in
  /// the deviation's direction (a series of small turns is not one readily
  /// apparent maneuver, Rule 8, Sect. 4.5); see JudgedTurnDeg.
  bool series_judged_by_largest_turn = false;
  /// A course or speed change counts (t_maneuver, max deviation, v_min/v_max)
  /// only when it stays beyond its threshold at least this long, s. 0 (exact
  /// inputs): every sample counts. AIS inputs use ais.persist_s.
  double persist_s = 0.0;
};

/// The noise of AIS input (docs/ais-noise.md): course-over-ground and
/// heading jitter and SOG steps on straight legs. Applied by ForAisInput to
/// every evaluation whose input includes AIS; exact inputs (track CSV, DDS)
/// keep the maneuver thresholds as configured.
struct AisNoiseConfig {
  /// Course changes up to this are noise: the minimum detectable turn of
  /// every role and the minimum listed turn are at least this, deg.
  double heading_noise_deg = 5.0;
  /// Speed changes up to this are noise (min_speed_change_mps at least this), m/s.
  double speed_noise_mps = 0.5;
  /// maneuver.persist_s for AIS input, s (three reports at the usual 10 s).
  double persist_s = 30.0;
};

/// Give-way penalties (Alg. 4-8).
struct GiveWayConfig {
  double delay_max_penalty_pct = 50.0;         ///< Alg. 5 maximum deduction
  RampShape delay_shape = RampShape::kLinear;  ///< "linear" | "quadratic"
  double turn_max_penalty_pct = 50.0;          ///< Alg. 7 maximum
  double speed_max_penalty_pct = 50.0;         ///< Alg. 8 maximum
  double non_apparent_threshold_pct = 30.0;    ///< Alg. 6 "thresh"
  RampShape turn_shape = RampShape::kLinear;   ///< shape of Alg. 7 between md and app
  double hindrance_penalty_pct = 50.0;         ///< stand-on forced to maneuver (Alg. 4 line 6)
  /// Sect. 4.4 "if a maneuver is required": no delayed-action or non-apparent
  /// penalty (nor, when own did not turn to port, head-on non-starboard
  /// penalty) when the CPA predicted at rule entry and the actual CPA are
  /// both at least R_pref.
  /// false: penalise every give-way vessel that does not maneuver.
  bool exempt_clear_passing = true;
};

/// Stand-on penalties (Alg. 9-11).
struct StandOnConfig {
  double course_max_penalty_pct = 50.0;         ///< Alg. 10 maximum
  RampShape course_shape = RampShape::kLinear;  ///< "linear" | "quadratic" (Fig. 9)
  double slowdown_max_penalty_pct = 50.0;       ///< Alg. 11 maximum for slowing
  double in_extremis_range_m = 926.0;           ///< Rule 17(b) compensation range, m
  /// Rule 17(a)(ii): the stand-on vessel may act by her maneuver alone from
  /// this range on, m, when the give-way vessel has made no detectable
  /// maneuver and the predicted CPA is below R_min (R_pref: by then the
  /// give-way vessel's delay is plain). 0 = only the in-extremis range.
  double may_act_range_m = 1852.0;
  double port_turn_penalty_pct = 50.0;       ///< Rule 17(c)
  bool compensate_other_obligations = true;  ///< Alg. 9 line 6, Sect. 4.3
  /// Alg. 11 applies both speed terms once the larger change (v_max - v0 or
  /// v0 - v_min) reaches min_speed_change_mps (false, the paper). true: each
  /// term needs its own change to reach it (roadtest before 2026-12).
  bool speed_terms_gated_separately = false;
};

/// Overtaking (Alg. 12).
struct OvertakingConfig {
  double bow_cross_range_m = 1852.0;  ///< crossing the overtaken bow closer than this is penalised
  double bow_cross_penalty_pct = 50.0;
  /// Overtaking turned into a crossing (ahead of the overtaken beam, still
  /// closing with risk of collision): a failure of Rule 13(d) (Sect. 4.4).
  double became_crossing_penalty_pct = 100.0;
};

/// Head-on (Alg. 14, Eq. 12-13).
struct HeadOnConfig {
  double non_starboard_penalty_pct = 50.0;
  /// Library function (Sect. 6.1) for the pose factor of Eq. 12:
  /// "port2" (Eq. 16, = Eq. 13), "port4" (Eq. 17), "sin2" (Eq. 14), "step" (Eq. 15), "none".
  PoseFunctionKind pose_function = PoseFunctionKind::kPort2;
  double pose_steering_deg = 0.0;  ///< phi_0 of the library function
};

/// Crossing give-way (Alg. 15).
struct CrossingConfig {
  double pass_ahead_alpha_min_deg = -80.0;  ///< window lower bound (exclusive)
  double pass_ahead_alpha_max_deg = 165.0;  ///< window upper bound (exclusive)
  double pass_ahead_penalty_pct = 50.0;
  /// A crossing give-way vessel turning to port for a contact on her
  /// starboard side (wrong way: toward crossing ahead), beyond turn_min_step_deg.
  double give_way_port_turn_penalty_pct = 50.0;
  /// The port-turn penalty is not in the paper; by default it applies only
  /// when the pass-ahead penalty of Alg. 15 did not (the same fault, crossing
  /// toward the bow, is charged once). true: both apply.
  bool port_turn_stacks_on_pass_ahead = false;
};

/// Rule 19, conduct of vessels in restricted visibility (Table 1 category
/// VII; docs/scoring.md 8.9). A contact beyond visibility_m at rule entry is
/// not in sight: own gets Role::kRestrictedVisibility toward it instead of a
/// Rule 13-18 role.
struct RestrictedVisibilityConfig {
  /// The visibility, m; 0 = not restricted (Rule 19 never applies). A road
  /// test sets it per scenario from the suite's environment.visibility_m.
  double visibility_m = 0.0;
  /// Rule 19(b): the safe speed, m/s; 0 = the speed from which own stops
  /// within half the visibility at stop_decel_mps2, sqrt(a * visibility).
  double safe_speed_mps = 0.0;
  /// Deceleration own can hold when stopping or slowing, m/s^2 (> 0): the
  /// derived safe speed, and the time allowed to slow down before (b) and
  /// (e) are judged.
  double stop_decel_mps2 = 0.02;
  double safe_speed_penalty_pct = 50.0;  ///< (b): full at safe_speed_full_at_ratio
  /// (b): the penalty grows linearly from the safe speed to this multiple of
  /// it, where it is full (> 1).
  double safe_speed_full_at_ratio = 1.5;
  double port_turn_penalty_pct = 50.0;    ///< (d)(i): port for a vessel forward of the beam
  double turn_toward_penalty_pct = 50.0;  ///< (d)(ii): toward a vessel abeam or abaft
  /// (e): the minimum speed at which own can be kept on course, m/s (>= 0).
  double bare_steerage_mps = 1.5;
  double bare_steerage_penalty_pct = 50.0;  ///< (e): full when own did not slow at all
  /// Rule 35: a fog signal at intervals of not more than this, s (> 0): a
  /// contact within audible range (Annex III) is heard at the latest this
  /// long after it came within it.
  double fog_signal_interval_s = 120.0;

  /// safe_speed_mps, or the derived speed. 0 when visibility is not restricted.
  double SafeSpeedMps() const;
};

/// Rules 6 and 8, general conduct (Table 1 category II; docs/scoring.md
/// 8.10): how every action to avoid collision is taken, judged per
/// encounter beside its Rule 13-19 score (EncounterResult::conduct_pct).
struct ConductConfig {
  /// Rule 8(a): an action begun at this range or farther is in ample time,
  /// m; 0 = halfway from R_pref to R_detect, (R_pref + R_detect) / 2.
  double ample_range_m = 0.0;
  /// Rule 8(a): ... or with at least this time to the CPA predicted when it
  /// began, s (ship 600, usv 60); 0 = no time criterion (the range alone).
  double ample_time_s = 600.0;
  /// (a): grows linearly from the ample range to R_min, where it is full;
  /// full also when a maneuver was required and none was made.
  double late_penalty_pct = 50.0;
  /// (b): the largest single alteration below the apparent turn
  /// (maneuver.apparent_turn_deg) and no apparent slow-down
  /// (maneuver.apparent_slowdown_pct); the ramp of Alg. 7 over the single
  /// turn. succession_penalty_pct when the turns together reached the
  /// apparent size: a succession of small alterations.
  double non_apparent_penalty_pct = 50.0;
  double succession_penalty_pct = 50.0;
  /// (c): with sea room, own's only apparent action was a change of speed
  /// where an alteration of course alone may be the most effective action.
  bool sea_room = true;
  double course_alone_penalty_pct = 20.0;
  /// (d): passed inside R_min; linear from R_min to R_col, full there.
  double safe_distance_penalty_pct = 50.0;
  /// (d): a turn back that lowered the predicted CPA below
  /// turn_back_margin_m, begun after own's avoiding action and before the
  /// contact was past CPA.
  double turn_back_penalty_pct = 50.0;
  /// (d): m; 0 = 1.5 x R_pref (the straight-line prediction is no promise:
  /// a pass predicted this wide is past and clear enough to resume).
  double turn_back_margin_m = 0.0;
  /// (e): within R_min with a predicted CPA below R_nm and own did not
  /// slacken her speed by maneuver.apparent_slowdown_pct before CPA; scaled
  /// by the share of that reduction not made.
  double slacken_penalty_pct = 50.0;
  /// Rule 6 in restricted visibility, for a contact in sight (Rule 19 has
  /// its own (b)): restricted_visibility's safe speed, the same limit.
  double safe_speed_penalty_pct = 50.0;
  /// Rule 6 in dense traffic: with at least dense_traffic_vessels vessels
  /// (this contact included) within R_detect of own at once, own at most
  /// dense_traffic_speed_mps; 0 = no traffic criterion.
  int dense_traffic_vessels = 3;
  double dense_traffic_speed_mps = 0.0;

  /// ample_range_m, or the derived range.
  double AmpleRangeM(double detect_m, double preferred_m) const {
    return ample_range_m > 0.0 ? ample_range_m : 0.5 * (detect_m + preferred_m);
  }
  /// turn_back_margin_m, or the derived margin.
  double TurnBackMarginM(double preferred_m) const {
    return turn_back_margin_m > 0.0 ? turn_back_margin_m : 1.5 * preferred_m;
  }
};

/// Rule 7, risk of collision as the vessel reports it (category II;
/// docs/scoring.md 8.11, risk_assessment.h): judged only for a vessel that
/// reported at all.
struct RiskAssessmentConfig {
  /// The vessel must deem a risk of collision to exist this long after the
  /// evaluator's rule entry at the latest, s (ship 60, usv 10): the time a
  /// systematic observation (radar plotting) needs to establish the risk.
  double lag_s = 60.0;
  /// Reported later than that: linear from the due time to the CPA.
  double late_penalty_pct = 50.0;
  /// Not reported by the CPA at all.
  double missed_penalty_pct = 100.0;
  /// The role of the assessment that counts is not the evaluator's.
  double role_penalty_pct = 50.0;
};

/// Real-time alert thresholds (Sect. 6.2-6.3).
struct AlertsConfig {
  double compliance_threshold_pct = 50.0;
  double safety_threshold_pct = 50.0;
  double max_report_age_diff_s = 5.0;
};

struct EvalConfig {
  std::string preset = "ship";
  RangesConfig ranges_m;
  EncounterConfig encounter;
  EntryConfig entry;
  SafetyConfig safety;
  ManeuverConfig maneuver;
  GiveWayConfig give_way;
  StandOnConfig stand_on;
  OvertakingConfig overtaking;
  HeadOnConfig head_on;
  CrossingConfig crossing;
  RestrictedVisibilityConfig restricted_visibility;
  ConductConfig conduct;
  RiskAssessmentConfig risk_assessment;
  AlertsConfig alerts;
  AisNoiseConfig ais;

  /// R_detect unless entry.risk_cpa_m overrides it.
  double RiskCpaM() const { return entry.risk_cpa_m > 0.0 ? entry.risk_cpa_m : ranges_m.detect; }
};

/// The named preset: "ship" (default) or "usv". Throws [roadtest.config.110].
EvalConfig Preset(const std::string& name);

/// `config` with the AIS noise floor applied (AisNoiseConfig): each maneuver
/// threshold raised to at least the noise, maneuver.persist_s = ais.persist_s.
EvalConfig ForAisInput(const EvalConfig& config);

/// `config` judged in a visibility of `visibility_m` (a scenario's, Rule 19:
/// restricted_visibility.visibility_m); nullopt keeps config's own.
EvalConfig WithVisibility(const EvalConfig& config, std::optional<double> visibility_m);

/// Loads a configuration document strictly over its preset and validates it.
/// `source` names the document in messages (a file name). Throws common::Error.
EvalConfig LoadConfig(const nlohmann::json& doc, const std::string& source = "config");

/// Overlays `doc` onto an existing configuration (no preset reset), validates.
void ApplyConfig(const nlohmann::json& doc, EvalConfig* config,
                 const std::string& source = "config");

/// Reads and loads a JSON file; parse errors name file, line and column.
EvalConfig LoadConfigFile(const std::string& path, const std::string& preset_override = "");

/// Every key and value (the effective configuration).
nlohmann::json ToJson(const EvalConfig& config);

/// Checks every invariant; throws common::Error naming the key and value.
void Validate(const EvalConfig& config, const std::string& source = "config");

}  // namespace roadtest::evaluator
