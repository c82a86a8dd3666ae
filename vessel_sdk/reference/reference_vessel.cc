#include "vessel_sdk/reference/reference_vessel.h"

#include <utility>

namespace roadtest::vessel_sdk::reference {

namespace sdk = roadtest::vessel_sdk;

ReferenceVessel::ReferenceVessel(AutonomyParams params, Behavior behavior, std::ostream* log)
    : params_(std::move(params)), behavior_(behavior), log_(log) {}

void ReferenceVessel::OnAssignment(const sdk::Assignment& assignment) {
  assignment_ = assignment;
  state_ = AutonomyState{};
  ticks_answered_ = 0;
  if (log_ != nullptr) {
    *log_ << "scenario '" << assignment.scenario_id << "' (" << assignment.scenario_index + 1
          << " of " << assignment.scenario_count << "): start (" << assignment.start.x_m << ", "
          << assignment.start.y_m << ") heading " << assignment.start.heading_deg << ", "
          << assignment.waypoints.size() << " waypoints at " << assignment.cruise_speed_mps
          << " m/s; behaviour " << BehaviorName(behavior_) << ", preset " << params_.preset
          << std::endl;
  }
}

std::optional<sdk::HelmOrder> ReferenceVessel::OnTick(const sdk::TickInput& input) {
  if (behavior_ == Behavior::kSilent) return std::nullopt;  // joined, never answers
  Decision d = Decide(params_, behavior_, assignment_, input, &state_);
  if (log_ != nullptr) {
    for (const std::string& e : d.events) *log_ << e << std::endl;
  }
  ++ticks_answered_;
  return d.order;
}

void ReferenceVessel::OnScenarioEnd(const std::string& scenario_id) {
  if (log_ != nullptr) {
    *log_ << "scenario '" << scenario_id << "' ended after " << ticks_answered_ << " answered ticks"
          << std::endl;
  }
}

}  // namespace roadtest::vessel_sdk::reference
