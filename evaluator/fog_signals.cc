#include "evaluator/fog_signals.h"

#include <cmath>

namespace roadtest::evaluator {

FogSignal FogSignalOf(VesselKind kind, double speed_mps, double stopped_mps) {
  if (kind != VesselKind::kPowerDriven) return FogSignal::kProlongedTwoShort;
  return speed_mps <= stopped_mps ? FogSignal::kTwoProlonged : FogSignal::kOneProlonged;
}

double FogSignalAudibleRangeM(std::optional<double> length_m) {
  constexpr double kNmi = 1852.0;
  const double l = length_m.value_or(0.0);
  if (l >= 200.0) return 2.0 * kNmi;
  if (l >= 75.0) return 1.5 * kNmi;
  if (l >= 20.0) return 1.0 * kNmi;
  return 0.5 * kNmi;
}

std::optional<double> LastFogSignalS(double t_s, double phase_s, double interval_s) {
  if (t_s < phase_s) return std::nullopt;
  return phase_s + std::floor((t_s - phase_s) / interval_s) * interval_s;
}

}  // namespace roadtest::evaluator
