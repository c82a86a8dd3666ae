// Scripted contacts (docs/scenarios.md "Contact behaviours"): decides each
// tick the helm order of one simulated contact from its behaviour, its own
// state and the vessel under test's state.
//
// Example:
//   ContactPilot p(spec, start_state, suite.config);
//   HelmOrder o = p.Decide(contact_state, vut_state);
#pragma once

#include <optional>

#include "evaluator/config.h"
#include "evaluator/entry_criteria.h"
#include "proctor/kinematics.h"
#include "proctor/scenario.h"

namespace roadtest::proctor {

class ContactPilot {
 public:
  ContactPilot(const ContactSpec& spec, const evaluator::State& start,
               const evaluator::EvalConfig& config);

  HelmOrder Decide(const evaluator::State& self, const evaluator::State& vut);

  /// kColregs: the role this contact assumed toward the VUT (kNone before).
  evaluator::Role role() const { return role_; }

 private:
  ContactSpec spec_;
  evaluator::State start_;
  const evaluator::EvalConfig& config_;
  std::size_t next_waypoint_ = 0;
  bool maneuvered_ = false;
  evaluator::Role role_ = evaluator::Role::kNone;
  bool avoiding_ = false;
  bool resumed_ = false;
  double last_range_ = 1e300;
  HelmOrder order_;
};

}  // namespace roadtest::proctor
