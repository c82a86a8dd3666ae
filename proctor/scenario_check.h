// What a suite's geometry produces before anyone acts: for each contact, the
// first moment it is within R_detect on straight courses, the CPA and TCPA
// predicted then and the role the evaluator gives the vessel under test
// (evaluator::RoleFromStates: Alg. 3, and Rule 18 for the contact's kind; the
// certifier's own entry criteria). Used by
// `roadtest scenario check` to catch a suite whose intended_role is wrong
// before a road test is run on it.
//
// Example:
//   const Suite s = LoadSuiteFile("scenarios/canonical.json");
//   for (const ContactCheck& c : CheckScenario(s.scenarios[0], s.config))
//     if (!c.ok()) ...;  // c.role differs from c.intended
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "evaluator/config.h"
#include "evaluator/entry_criteria.h"
#include "proctor/scenario.h"

namespace roadtest::proctor {

struct ContactCheck {
  std::string contact;                                               ///< ContactSpec::id
  std::optional<evaluator::Role> intended;                           ///< ContactSpec::intended_role
  evaluator::VesselKind kind = evaluator::VesselKind::kPowerDriven;  ///< ContactSpec::kind
  /// Unset: never within R_detect before the time limit on straight courses.
  std::optional<double> t_detect_s;               ///< s since the scenario started
  double range_m = 0.0;                           ///< range at t_detect_s, m
  double cpa_m = 0.0;                             ///< CPA predicted at t_detect_s, m
  double tcpa_s = 0.0;                            ///< time from t_detect_s to that CPA, s
  evaluator::Role role = evaluator::Role::kNone;  ///< RoleFromStates at t_detect_s

  /// No intended role, or the one produced; an intended role that is never
  /// detected is not ok.
  bool ok() const { return !intended || (t_detect_s && role == *intended); }
};

/// Moves the vessel under test from its start pose and each contact from its
/// placement in straight lines at their start speeds, in steps of the
/// scenario's tick, until the contact is first within `config.ranges_m.detect`
/// (at most to the time limit), and classifies the encounter there.
std::vector<ContactCheck> CheckScenario(const Scenario& scenario,
                                        const evaluator::EvalConfig& config);

}  // namespace roadtest::proctor
