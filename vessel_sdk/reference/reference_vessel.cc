#include "vessel_sdk/reference/reference_vessel.h"

#include <utility>

#include <spdlog/spdlog.h>

#include "common/log.h"

namespace roadtest::vessel_sdk::reference {

namespace sdk = roadtest::vessel_sdk;

ReferenceVessel::ReferenceVessel(AutonomyParams params, Behavior behavior)
    : params_(std::move(params)), behavior_(behavior) {}

void ReferenceVessel::OnAssignment(const sdk::Assignment& assignment) {
  assignment_ = assignment;
  state_ = AutonomyState{};
  ticks_answered_ = 0;
  common::SetLogScenario(assignment.scenario_id);
  spdlog::info(
      "scenario {} of {}: start ({}, {}) heading {}, {} waypoints at {} m/s; behaviour {}, "
      "preset {}",
      assignment.scenario_index + 1, assignment.scenario_count, assignment.start.x_m,
      assignment.start.y_m, assignment.start.heading_deg, assignment.waypoints.size(),
      assignment.cruise_speed_mps, BehaviorName(behavior_), params_.preset);
}

std::optional<sdk::HelmOrder> ReferenceVessel::OnTick(const sdk::TickInput& input) {
  if (behavior_ == Behavior::kSilent) return std::nullopt;  // joined, never answers
  Decision d = Decide(params_, behavior_, assignment_, input, &state_);
  for (const std::string& e : d.events) spdlog::info("{}", e);
  ++ticks_answered_;
  return d.order;
}

void ReferenceVessel::OnScenarioEnd(const std::string& scenario_id) {
  spdlog::info("scenario {} ended after {} answered ticks", scenario_id, ticks_answered_);
  common::SetLogScenario("");
}

}  // namespace roadtest::vessel_sdk::reference
