// Sound signals in restricted visibility (COLREGS Rule 35, Annex III):
// which fog signal a vessel sounds, how far it carries, and when it sounds.
// The proctor simulates them for its contacts; the Rule 19 score assumes
// the same model when it asks whether own could have heard a contact
// (rules.h, docs/scoring.md 8.9).
//
// Example:
//   FogSignal s = FogSignalOf(VesselKind::kFishing, 3.0, 0.1);  // kProlongedTwoShort
//   FogSignalAudibleRangeM(12.0);                               // 926 m (0.5 nmi)
//   LastFogSignalS(250.0, 37.0, 120.0);                         // 157: 37, 157, 277, ...
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "common/enum_names.h"
#include "evaluator/responsibility.h"

namespace roadtest::evaluator {

/// The fog signals of Rule 35 (a)-(c), in the order of the IDL's FogSignal.
enum class FogSignal : std::uint8_t {
  kNone,               ///< none (or none heard)
  kOneProlonged,       ///< 35(a): a power-driven vessel making way through the water
  kTwoProlonged,       ///< 35(b): a power-driven vessel under way but stopped
  kProlongedTwoShort,  ///< 35(c): NUC, RAM, CBD, sailing, engaged in fishing
};

inline constexpr common::EnumNames<FogSignal, 4> kFogSignalNames{{{
    {FogSignal::kNone, "none"},
    {FogSignal::kOneProlonged, "one-prolonged"},
    {FogSignal::kTwoProlonged, "two-prolonged"},
    {FogSignal::kProlongedTwoShort, "prolonged-two-short"},
}}};
/// "none", "one-prolonged", "two-prolonged", "prolonged-two-short".
inline const char* FogSignalName(FogSignal s) { return kFogSignalNames.Name(s); }

/// The signal a vessel of kind `kind` sounds at `speed_mps` through the
/// water: 35(c) for every kind but power-driven; a power-driven vessel at or
/// below `stopped_mps` (encounter.stationary_speed_mps) is stopped, 35(b),
/// else making way, 35(a).
FogSignal FogSignalOf(VesselKind kind, double speed_mps, double stopped_mps);

/// Annex III 1(c): the audible range of the whistle of a vessel of length
/// `length_m`, m: 2 nmi from 200 m, 1.5 nmi from 75 m, 1 nmi from 20 m, else
/// 0.5 nmi (also when the length is unknown: heard latest, never blamed early).
double FogSignalAudibleRangeM(std::optional<double> length_m);

/// The latest time <= t_s at which a vessel sounding every `interval_s`
/// (Rule 35: at intervals of not more than 2 minutes) from `phase_s` on has
/// sounded: phase_s + k * interval_s. nullopt before phase_s. interval_s > 0.
std::optional<double> LastFogSignalS(double t_s, double phase_s, double interval_s);

}  // namespace roadtest::evaluator
