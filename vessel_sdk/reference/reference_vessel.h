// ReferenceVessel: the vessel SDK Handler of roadtest-reference-vessel. It
// wraps the pure decision function of autonomy.h: resets the memory for each
// assignment, answers each tick with Decide()'s order (or, for
// Behavior::kSilent, never answers), and logs every change of mind through
// spdlog (the program sets the log up, common/log.h), naming the scenario.
//
// Example:
//   ReferenceVessel vessel(ParamsForPreset("usv"), Behavior::kNormal);
//   Status st = client->Run(vessel);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "roadtest/vessel_sdk.h"
#include "vessel_sdk/reference/autonomy.h"

namespace roadtest::vessel_sdk::reference {

class ReferenceVessel : public vessel_sdk::Handler {
 public:
  /// Logs one info line per assignment, decision event and scenario end.
  ReferenceVessel(AutonomyParams params, Behavior behavior);

  void OnAssignment(const vessel_sdk::Assignment& assignment) override;
  std::optional<vessel_sdk::HelmOrder> OnTick(const vessel_sdk::TickInput& input) override;
  /// Assessments(behavior, state()): every contact it found a risk or duty toward.
  std::vector<vessel_sdk::RiskAssessment> OnRiskAssessment(
      const vessel_sdk::TickInput& input) override;
  void OnScenarioEnd(const std::string& scenario_id) override;

  /// The memory of the scenario in play (roles per contact).
  const AutonomyState& state() const { return state_; }
  /// Ticks answered in the scenario in play.
  int ticks_answered() const { return ticks_answered_; }

 private:
  AutonomyParams params_;
  Behavior behavior_;
  vessel_sdk::Assignment assignment_;
  AutonomyState state_;
  int ticks_answered_ = 0;
};

}  // namespace roadtest::vessel_sdk::reference
