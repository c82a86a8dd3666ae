#include "vessel_sdk/reference/reference_vessel.h"

#include <utility>

#include <spdlog/spdlog.h>

#include "common/error.h"
#include "common/log.h"

namespace roadtest::vessel_sdk::reference {

namespace sdk = roadtest::vessel_sdk;

ReferenceVessel::ReferenceVessel(AutonomyParams params, Behavior behavior)
    : params_(std::move(params)), behavior_(behavior) {}

void ReferenceVessel::OnAssignment(const sdk::Assignment& assignment) {
  assignment_ = assignment;
  // Act at the scale the scenario is judged at (usv or ship ranges); a
  // proctor that announces none leaves the --preset parameters.
  const sdk::EvaluationRanges& ev = assignment.evaluation;
  if (!ev.preset.empty() && ev.detect_m > 0.0) {
    try {
      params_ = ParamsForEvaluation(ev);
    } catch (const common::Error& e) {
      spdlog::warn("scenario {}: the announced evaluation is unusable ({}); keeping preset {}",
                   assignment.scenario_id, e.what(), params_.preset);
    }
  }
  state_ = AutonomyState{};
  ticks_answered_ = 0;
  common::SetLogScenario(assignment.scenario_id);
  spdlog::info(
      "scenario {} of {}: start ({}, {}) heading {}, {} waypoints at {} m/s; behaviour {}, "
      "preset {} (R_detect {} m, R_pref {} m, R_min {} m)",
      assignment.scenario_index + 1, assignment.scenario_count, assignment.start.x_m,
      assignment.start.y_m, assignment.start.heading_deg, assignment.waypoints.size(),
      assignment.cruise_speed_mps, BehaviorName(behavior_), params_.preset,
      params_.eval.ranges_m.detect, params_.eval.ranges_m.preferred, params_.eval.ranges_m.minimum);
}

std::optional<sdk::HelmOrder> ReferenceVessel::OnTick(const sdk::TickInput& input) {
  if (behavior_ == Behavior::kSilent) return std::nullopt;  // joined, never answers
  Decision d = Decide(params_, behavior_, assignment_, input, &state_);
  for (const std::string& e : d.events) spdlog::info("{}", e);
  ++ticks_answered_;
  return d.order;
}

std::vector<sdk::RiskAssessment> ReferenceVessel::OnRiskAssessment(const sdk::TickInput& input) {
  (void)input;
  if (behavior_ == Behavior::kSilent) return {};
  return Assessments(behavior_, state_);
}

void ReferenceVessel::OnScenarioEnd(const std::string& scenario_id) {
  spdlog::info("scenario {} ended after {} answered ticks", scenario_id, ticks_answered_);
  common::SetLogScenario("");
}

}  // namespace roadtest::vessel_sdk::reference
