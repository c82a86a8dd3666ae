// Rule 18, responsibilities between vessels (Table 1 category VI): what a
// vessel is for the purposes of Part B Section II, and which of two vessels
// keeps out of the way of the other when Rules 14 and 15 (power-driven
// vessels only) do not decide it. Rule 13 (overtaking) stays above Rule 18
// ("except where Rules 9, 10 and 13 otherwise require"); Rules 9 and 10 need
// charts and are not evaluated. Decisions and their reasons:
// docs/scoring.md, "Rule 18".
//
// Example:
//   Rule18Duty d = Rule18(VesselKind::kPowerDriven, VesselKind::kFishing);
//   d.own_keeps_out == true;  d.clause == "18(a)(iii)"
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "common/enum_names.h"

namespace roadtest::evaluator {

/// What a vessel is under Rule 3 and Rule 18. Tracks without the information
/// are power-driven, which Rules 13-17 already assume (category V).
enum class VesselKind : std::uint8_t {
  kPowerDriven,                ///< Rule 3(b); also at anchor, moored, aground
  kSailing,                    ///< Rule 3(c): under sail, no engine in use
  kFishing,                    ///< Rule 3(d): engaged in fishing, gear restricting her
  kRestrictedManeuverability,  ///< Rule 3(g): restricted in her ability to manoeuvre (RAM)
  kNotUnderCommand,            ///< Rule 3(f): not under command (NUC)
  kConstrainedByDraught,       ///< Rule 3(h): constrained by her draught (CBD)
};

inline constexpr common::EnumNames<VesselKind, 6> kVesselKindNames{{{
    {VesselKind::kPowerDriven, "power-driven"},
    {VesselKind::kSailing, "sailing"},
    {VesselKind::kFishing, "fishing"},
    {VesselKind::kRestrictedManeuverability, "restricted-maneuverability"},
    {VesselKind::kNotUnderCommand, "not-under-command"},
    {VesselKind::kConstrainedByDraught, "constrained-by-draught"},
}}};
/// "power-driven", "sailing", "fishing", "restricted-maneuverability",
/// "not-under-command", "constrained-by-draught".
inline const char* VesselKindName(VesselKind k) { return kVesselKindNames.Name(k); }
inline std::optional<VesselKind> VesselKindFromName(std::string_view name) {
  return kVesselKindNames.FromName(name);
}
/// Words for sentences: "a vessel engaged in fishing", "a sailing vessel", ...
const char* VesselKindWords(VesselKind k);

/// The kind an AIS navigational status (ITU-R M.1371 message 1-3 field, 0-15)
/// declares: 2 not under command, 3 restricted manoeuvrability, 4 constrained
/// by her draught, 7 engaged in fishing, 8 under way sailing; every other
/// value in 0..15 (under way using engine, at anchor, moored, aground,
/// reserved, undefined) is power-driven. nullopt outside 0..15.
std::optional<VesselKind> KindFromAisNavStatus(int status);

/// The AIS navigational status names (ITU-R M.1371-5, Table 45) as DNV's
/// traffic-situation schema spells them: 0 "Under way using engine" ...
/// 8 "Under way sailing" ... 15 "Undefined (default)". nullptr outside 0..15.
const char* AisNavStatusName(int status);
/// The status a name from AisNavStatusName stands for (exact spelling);
/// nullopt for any other text.
std::optional<int> AisNavStatusFromName(std::string_view name);
/// The status a vessel of kind `k` under way broadcasts: 0 power-driven
/// (under way using engine), 2 NUC, 3 RAM, 4 CBD, 7 fishing, 8 sailing
/// (KindFromAisNavStatus(AisNavStatusOfKind(k)) == k).
int AisNavStatusOfKind(VesselKind k);

/// A kind in a track file or suite: its name (kVesselKindNames) or an AIS
/// navigational status number 0..15 ("7" or "7.0"). nullopt for anything else.
std::optional<VesselKind> ParseVesselKind(std::string_view text);

/// Own's and a contact's kinds (one perspective of an encounter).
struct Kinds {
  VesselKind own = VesselKind::kPowerDriven;
  VesselKind contact = VesselKind::kPowerDriven;
};

/// Who keeps out of whose way between two vessels under Rule 18 when neither
/// overtakes the other (Rule 13 decides overtaking for every kind).
struct Rule18Duty {
  /// False when both are power-driven, both constrained by their draught or
  /// both engaged in fishing (Rules 14 and 15 apply, not Rule 18).
  bool applies = false;
  bool own_keeps_out = false;      ///< own gives way to the contact
  bool contact_keeps_out = false;  ///< the contact gives way to own
  /// The clause that sets the duty, e.g. "18(a)(iii)" or "18(d)(i)"; when
  /// Rule 18 applies but sets no duty (two sailing vessels, two vessels
  /// engaged in fishing, ...), empty.
  std::string clause;
};
/// The Rule 18 duty between `own` and `contact` (symmetric: swapping the two
/// swaps own_keeps_out and contact_keeps_out, the clause stays).
Rule18Duty Rule18(VesselKind own, VesselKind contact);

}  // namespace roadtest::evaluator
