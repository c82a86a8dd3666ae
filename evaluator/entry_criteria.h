// Entry criteria (paper Alg. 3): which rule set applies to ownship for one
// contact, from the pose at detection and the predicted CPA.
//
// Pairing property (tested): seen from the contact, beta' = alpha^360 and
// alpha' = beta^180, so crossing give-way pairs with crossing stand-on,
// overtaking with overtaken, head-on with head-on, none with none. It holds
// whenever alpha_crit_15 <= alpha_crit_14 (enforced by config validation).
//
// Example:
//   Role r = ClassifyEncounter(Pose{.alpha_deg = -45, .beta_deg = 45},
//                              /*predicted_r_cpa_m=*/100, /*closing=*/true, cfg);
//   r == Role::kCrossingGiveWay
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "common/enum_names.h"
#include "evaluator/config.h"
#include "evaluator/geometry.h"

namespace roadtest::evaluator {

enum class Role {
  kNone,             ///< R^cpa: CPA and safety only
  kHeadOn,           ///< Rule 14
  kOvertaking,       ///< Rules 13/16, give-way
  kOvertaken,        ///< Rules 13/17, stand-on
  kCrossingGiveWay,  ///< Rules 15/16
  kCrossingStandOn,  ///< Rules 15/17
  /// Rule 18 (responsibility.h): keeps out of the way of a vessel higher in
  /// the hierarchy; scored as Rule 16 (Alg. 4) without Rule 15's extras.
  kGiveWay,
  kStandOn,  ///< Rule 18: the other vessel keeps out of the way; scored as Rule 17 (Alg. 9)
  /// Rule 19: the contact is not in sight (beyond restricted_visibility.
  /// visibility_m at rule entry); neither vessel stands on, each avoids a
  /// close-quarters situation (Alg. 4 with Rule 19(b), (d) and (e)).
  kRestrictedVisibility,
};

inline constexpr common::EnumNames<Role, 9> kRoleNames{{{
    {Role::kNone, "none"},
    {Role::kHeadOn, "head-on"},
    {Role::kOvertaking, "overtaking"},
    {Role::kOvertaken, "overtaken"},
    {Role::kCrossingGiveWay, "crossing-give-way"},
    {Role::kCrossingStandOn, "crossing-stand-on"},
    {Role::kGiveWay, "give-way"},
    {Role::kStandOn, "stand-on"},
    {Role::kRestrictedVisibility, "restricted-visibility"},
}}};
/// "none", "head-on", "overtaking", "overtaken", "crossing-give-way", "crossing-stand-on",
/// "give-way", "stand-on", "restricted-visibility".
inline const char* RoleName(Role r) { return kRoleNames.Name(r); }
inline std::optional<Role> RoleFromName(std::string_view name) { return kRoleNames.FromName(name); }
/// The role the contact has toward ownship when ownship has `r`.
Role CounterpartRole(Role r);
bool IsGiveWay(Role r);  ///< overtaking, crossing give-way, give-way (Rule 18)
bool IsStandOn(Role r);  ///< overtaken, crossing stand-on, stand-on (Rule 18)

/// Geometric sector test of Alg. 3 lines 12-23 (risk of collision assumed).
Role ClassifyPose(const Pose& pose0, const EntryConfig& entry);

/// Speed over ground, m/s: sog_mps when known, else speed_mps.
inline double GroundSpeedMps(const State& s) { return s.sog_mps.value_or(s.speed_mps); }

/// True when `s` moves over ground (GroundSpeedMps) at or below
/// encounter.stationary_speed_mps: its heading says nothing about where it
/// goes, and it has no course on which to cross, meet or overtake. Every
/// caller of ClassifyEncounter gives such a pair no role (docs/scoring.md 6.2).
inline bool IsStationary(const State& s, const EvalConfig& config) {
  return GroundSpeedMps(s) <= config.encounter.stationary_speed_mps;
}

/// Full Alg. 3: kNone when there is no risk of collision (predicted CPA beyond
/// the risk range, or the pair is opening), else ClassifyPose.
Role ClassifyEncounter(const Pose& pose0, double predicted_r_cpa_m, bool closing,
                       const EvalConfig& config);

}  // namespace roadtest::evaluator
