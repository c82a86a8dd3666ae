// The reference vessel's autonomy: a small, deliberately transparent
// COLREGS-aware helm used to exercise the road test end to end, and a set of
// faulty variants the certifier must catch. Not a product: one pure decision
// function, Decide(), from (own state, perceived contacts, memory) to a helm
// order, so every rule below is unit-tested by hand (tests/vessel_sdk/).
//
// Rules (docs/vessel-sdk.md, "The reference vessel", lists parameters):
//   * Route: steer for the next waypoint at cruise speed (a waypoint counts as
//     reached within waypoint_radius_m or once passed); without waypoints hold
//     the start heading; after the last one hold the last leg's heading.
//   * A contact within detect_range_m that is closing with a predicted CPA
//     below risk_cpa_m is a risk of collision. Its role is classified ONCE, at
//     that first moment, with the certifier's own entry criteria
//     (evaluator::RoleFromStates: Alg. 3, and Rule 18 from the kind the
//     contact shows, own being power-driven), and remembered. A contact those
//     criteria give a rule role (closing, predicted CPA within
//     eval.RiskCpaM(), by default R_detect) is taken up the same way from the
//     first moment they do, even when its CPA clears risk_cpa_m: the
//     certifier judges us by that role all the same (a give-way vessel that
//     does not maneuver, or crosses ahead, is charged whatever the CPA).
//   * Give-way (crossing give-way, overtaking, Rule 18 give-way), head-on, and risk without a
//     rule role: one early, readily apparent turn to starboard of at least
//     min_turn_deg, in steps of turn_step_deg up to max_turn_deg, until the
//     predicted CPA reaches clear_cpa_m (and, crossing, own passes astern of
//     the stand-on vessel: contact angle at CPA outside the evaluator's
//     pass-ahead window). Held until the contact is past CPA, opening and
//     beyond release_range_m; then back to the route.
//   * Stand-on (crossing stand-on, overtaken, Rule 18 stand-on): hold the heading steered when
//     the duty began (the route's, or that of a turn in progress for another
//     contact; never the route's while diverted from it) and the speed.
//     Released once past CPA, opening beyond release_range_m and not closing
//     again on the route heading (so the turn back to the route is never a
//     stand-on course change, e.g. a port turn against Rule 17(c)); while the
//     vessel is diverted from its route, only once the contact leaves the
//     detection range (the certifier's end of the encounter), since a later
//     closer approach would make the turn back a stand-on course change. It
//     acts alone only when Rule 17 allows it: (a)(ii) the give-way contact
//     has made no detectable maneuver (turn below turn_min_step_deg and
//     give_way_min_turn_deg, speed change below min_speed_change_mps) by may_act_range_m with a
//     predicted CPA below may_act_cpa_m; (b) in extremis (range <=
//     in_extremis_range_m and predicted CPA < in_extremis_cpa_m). Then: the
//     starboard turn (30..max_turn_deg), or half speed or all way off on
//     such a heading or the present one (Rule 8(e)), that maximises the
//     predicted CPA.
//   * With several contacts, the active avoidance heading farthest from the
//     route heading wins (a give-way duty governs over stand-on holds); else
//     the stand-on hold farthest to starboard of the route (never back to an
//     earlier hold: a port turn while a later stand-on is before its CPA);
//     else the route. When such a turn ends, holds to port of the heading
//     steered move up to it: the end of a turn is no port turn while
//     standing on; the route comes back only once every hold is released.
//
// Faulty behaviours (Behavior): kIgnore never avoids; kPort turns to port
// wherever kNormal turns to starboard; kLate gives way only within
// late_range_m, with late_turn_deg turns at most every late_step_s; kStandOnManeuver
// gives way correctly but, as stand-on, turns standon_turn_deg to starboard
// at once; kSilent decides as kNormal but the vessel never answers a tick
// (ReferenceVessel); kIgnoreRule18 takes every contact for a power-driven
// vessel (Rules 13-15 only), so it stands on toward a fishing vessel crossing
// from port and fails category VI while passing V; kIgnoreRule19 takes every
// contact for one in sight (Rules 13-18 in fog, at the route's speed), so it
// fails category VII while passing V and VI; kResumeEarly gives way as
// kNormal but turns back to its route as soon as the route would pass at
// clear_cpa_m, before the contact is past (Rule 8(d)): it fails category II
// while passing V. kMisreportRisk and kNoRiskReport steer exactly as
// kNormal (Decide treats them as kNormal) and differ only in the Rule 7
// assessments the vessel reports (ReferenceVessel::OnRiskAssessment):
// kNormal reports every contact it has found a risk or duty toward, with
// its role, and "no risk" once the encounter is over; kMisreportRisk
// reports the same at the same ticks with the counterpart role (give-way
// for stand-on and the reverse, stand-on for head-on, give-way for Rule
// 19), so it
// fails category II's Rule 7 alone; kNoRiskReport reports nothing, so
// Rule 7 is NOT EVALUATED (which the certification profile fails).
//
// Restricted visibility (Rule 19, the assignment's visibility_m): the route's
// speed at most the certifier's safe speed (RestrictedVisibilityConfig::
// SafeSpeedMps); toward a contact not in sight (Role::kRestrictedVisibility)
// the give-way turn, to starboard for a contact forward of the beam and away
// from one abeam or abaft it (19(d)); bare steerage way while such a contact
// forward of the beam is at close quarters (19(e)).
//
// Example:
//   AutonomyParams p = ParamsForPreset("usv");
//   AutonomyState memory;
//   Decision d = Decide(p, Behavior::kNormal, assignment, tick_input, &memory);
//   d.order.desired_heading_deg;  // e.g. 40 after a crossing give-way turn
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/enum_names.h"
#include "evaluator/config.h"
#include "evaluator/entry_criteria.h"
#include "roadtest/vessel_sdk.h"

namespace roadtest::vessel_sdk::reference {

enum class Behavior {
  kNormal,
  kIgnore,
  kPort,
  kLate,
  kStandOnManeuver,
  kSilent,
  kIgnoreRule18,
  kIgnoreRule19,
  kResumeEarly,
  kMisreportRisk,
  kNoRiskReport,
};

inline constexpr common::EnumNames<Behavior, 11> kBehaviorNames{{{
    {Behavior::kNormal, "normal"},
    {Behavior::kIgnore, "ignore"},
    {Behavior::kPort, "port"},
    {Behavior::kLate, "late"},
    {Behavior::kStandOnManeuver, "standon-maneuver"},
    {Behavior::kSilent, "silent"},
    {Behavior::kIgnoreRule18, "ignore-rule-18"},
    {Behavior::kIgnoreRule19, "ignore-rule-19"},
    {Behavior::kResumeEarly, "resume-early"},
    {Behavior::kMisreportRisk, "misreport-risk"},
    {Behavior::kNoRiskReport, "no-risk-report"},
}}};
/// "normal", "ignore", "port", "late", "standon-maneuver", "silent",
/// "ignore-rule-18", "ignore-rule-19", "resume-early", "misreport-risk",
/// "no-risk-report".
inline const char* BehaviorName(Behavior b) { return kBehaviorNames.Name(b); }
inline std::optional<Behavior> BehaviorFromName(std::string_view name) {
  return kBehaviorNames.FromName(name);
}

/// Every threshold of the autonomy. ParamsForPreset derives them from the
/// evaluator preset of the same name, so the reference vessel aims at what
/// the certifier scores.
struct AutonomyParams {
  std::string preset = "usv";
  double detect_range_m = 300.0;      ///< contacts farther away are ignored (= R_detect)
  double risk_cpa_m = 50.0;           ///< risk: closing and predicted CPA below this (= R_pref)
  double clear_cpa_m = 60.0;          ///< a give-way turn aims for this predicted CPA (1.2 R_pref)
  double release_range_m = 100.0;     ///< hold the turn until opening beyond this (2 R_pref)
  double min_turn_deg = 35.0;         ///< smallest give-way / head-on turn
  double max_turn_deg = 120.0;        ///< largest turn considered
  double turn_step_deg = 5.0;         ///< search step between the two
  double in_extremis_range_m = 25.0;  ///< stand-on may act only this close (= R_min)
  double in_extremis_cpa_m = 10.0;    ///< ... and with a predicted CPA below this (= R_nm)
  /// Rule 17(a)(ii): a stand-on vessel acts alone from this range on when the
  /// give-way contact has not maneuvered (= eval stand_on.may_act_range_m) ...
  double may_act_range_m = 50.0;
  double may_act_cpa_m = 25.0;      ///< ... and the predicted CPA is below this (= R_min)
  double late_range_m = 25.0;       ///< kLate acts only this close (= R_min)
  double late_turn_deg = 10.0;      ///< kLate's turn
  double late_step_s = 3.0;         ///< kLate's minimum time between two turns
  double standon_turn_deg = 20.0;   ///< kStandOnManeuver's wrong early turn
  double waypoint_radius_m = 10.0;  ///< a waypoint is reached within this (= R_nm)
  /// The certifier's configuration: entry criteria for the classification
  /// and the crossing pass-ahead window.
  evaluator::EvalConfig eval = evaluator::Preset("usv");
};

/// The parameters for "usv" or "ship" (docs/vessel-sdk.md has the table).
/// Throws roadtest::common::Error [roadtest.config.110] for another name.
AutonomyParams ParamsForPreset(const std::string& preset);

/// The parameters for the certifier's configuration `config` (its preset
/// and ranges; ParamsForPreset is this for Preset(name)).
AutonomyParams ParamsForConfig(const evaluator::EvalConfig& config);

/// The parameters for the scale an Assignment announces: the preset with
/// the announced ranges. Throws roadtest::common::Error [roadtest.config.110]
/// for an unknown preset.
AutonomyParams ParamsForEvaluation(const vessel_sdk::EvaluationRanges& evaluation);

/// What the autonomy remembers about one contact.
struct ContactMemory {
  evaluator::Role role =
      evaluator::Role::kNone;  ///< classified once, at the first risk or stand-on duty
  bool active = true;          ///< the encounter is in progress
  double risk_t_s = 0.0;       ///< when the (latest) risk or stand-on duty was found
  /// Absolute heading ordered for this contact while active (a give-way
  /// turn, an in-extremis turn, a faulty turn); unset = no maneuver.
  std::optional<double> order_heading_deg;
  /// Speed ordered for this contact while active (a stand-on vessel's Rule
  /// 17 action that slackens, m/s); unset = the route's speed.
  std::optional<double> order_speed_mps;
  /// Stand-on: the heading held while active (what the vessel steered when
  /// the duty began, not necessarily the route heading).
  std::optional<double> hold_heading_deg;
  bool in_extremis = false;    ///< the stand-on turn of Rule 17(a)(ii) or (b) was taken
  bool bare_steerage = false;  ///< Rule 19(e): slowed to bare steerage way for this contact
  bool resumed_early = false;  ///< kResumeEarly: turned back to the route before the contact passed
  /// Stand-on: the contact's heading (deg) and speed (m/s) when the duty
  /// began, to tell whether the give-way vessel has maneuvered since.
  double contact_heading0_deg = 0.0;
  double contact_speed0_mps = 0.0;
  std::optional<double> last_late_turn_t_s;  ///< kLate: time of its last turn
  /// Where the contact was last perceived (to dead-reckon it once unseen).
  std::optional<evaluator::State> last_seen;
};

/// Memory across the ticks of one scenario; reset it for every assignment.
struct AutonomyState {
  std::size_t next_waypoint = 0;                  ///< index into Assignment::waypoints
  std::map<std::string, ContactMemory> contacts;  ///< by contact id
  /// When each contact's last fog signal was heard (logged once each).
  std::map<std::string, double> fog_heard_t_s;
};

struct Decision {
  vessel_sdk::HelmOrder order;
  /// One line per change of mind at this tick ("contact c1: crossing-give-way
  /// ..."), for the vessel's log.
  std::vector<std::string> events;
};

/// The Rule 7 assessments `behavior` reports from `state` (see above): one
/// per remembered contact, in id order; none for kNoRiskReport.
std::vector<vessel_sdk::RiskAssessment> Assessments(Behavior behavior, const AutonomyState& state);

/// The helm order for `input`, updating `*state`. Deterministic; no I/O.
Decision Decide(const AutonomyParams& params, Behavior behavior,
                const vessel_sdk::Assignment& assignment, const vessel_sdk::TickInput& input,
                AutonomyState* state);

}  // namespace roadtest::vessel_sdk::reference
