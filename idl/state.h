// The one conversion between the DDS vessel state (msg::VesselState) and the
// scoring core's evaluator::State, used by the proctor (publishing truth and
// reading self-reported vessels) and the evaluator service (recording truth
// frames). Frames and units are the same on both sides (common/angles.h):
// metres east/north, compass degrees, m/s.
//
// Example:
//   msg::VesselState m = ToVesselStateMsg(state, {.session = "s1", .scenario = "head-on-0",
//                                                 .vessel_id = "vut", .tick = 12});
//   evaluator::State back = FromVesselStateMsg(m);  // == state, cog/sog filled
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "evaluator/evaluation.h"
#include "evaluator/fog_signals.h"
#include "evaluator/responsibility.h"
#include "evaluator/risk_assessment.h"
#include "evaluator/track.h"
#include "idl/roadtest.h"

namespace roadtest::idl {

/// What a VesselState carries besides the state itself.
struct VesselStateHeader {
  std::string session;
  std::string scenario;
  std::string vessel_id;
  std::uint64_t tick = 0;
  std::string vessel_type;
  double length_m = 0.0;  ///< 0 when unknown (the IDL has no optional)
  evaluator::VesselKind kind = evaluator::VesselKind::kPowerDriven;
  std::uint32_t nav_status = 0;  ///< AIS navigational status 0-15
};

/// The wire value of a kind (the IDL's VesselKind lists the kinds in
/// evaluator::VesselKind's order).
msg::VesselKind ToMsgKind(evaluator::VesselKind kind);
/// The kind a wire value stands for; nullopt for a value this build does
/// not know (a sender built from a newer IDL).
std::optional<evaluator::VesselKind> FromMsgKind(msg::VesselKind kind);

/// The wire value of an assessed role (the IDL's AssessedRole lists them in
/// evaluator::AssessedRole's order), and back: nullopt for a value this
/// build does not know.
msg::AssessedRole ToMsgAssessedRole(evaluator::AssessedRole role);
std::optional<evaluator::AssessedRole> FromMsgAssessedRole(msg::AssessedRole role);

/// The wire value of a fog signal (the IDL's FogSignal lists them in
/// evaluator::FogSignal's order).
msg::FogSignal ToMsgFogSignal(evaluator::FogSignal signal);

/// The sample for `state`. Unknown course/speed over ground are sent as the
/// heading and speed through the water (the IDL fields are not optional).
msg::VesselState ToVesselStateMsg(const evaluator::State& state, const VesselStateHeader& header);

/// The wire result of one scored encounter (topic encounter_result): the
/// rule as the IDL spells it ("15", "13", "18(a)(iii)"; empty for role
/// none), CPA, scores (compliance -1 when not scored) and a one-line summary.
msg::EncounterResult ToEncounterResultMsg(const evaluator::EncounterResult& e,
                                          const std::string& session, const std::string& scenario);

/// The state a sample describes: t_s, position, heading and cog wrapped to
/// [0, 360), speed, cog and sog (always set).
evaluator::State FromVesselStateMsg(const msg::VesselState& m);

}  // namespace roadtest::idl
