#include "idl/state.h"

#include "common/angles.h"
#include "evaluator/explanation.h"

namespace roadtest::idl {

msg::VesselState ToVesselStateMsg(const evaluator::State& s, const VesselStateHeader& h) {
  msg::VesselState m;
  m.session_id(h.session);
  m.scenario_id(h.scenario);
  m.vessel_id(h.vessel_id);
  m.tick(h.tick);
  m.t_s(s.t_s);
  m.x_m(s.pos_m.x());
  m.y_m(s.pos_m.y());
  m.heading_deg(s.heading_deg);
  m.speed_mps(s.speed_mps);
  m.cog_deg(s.cog_deg.value_or(s.heading_deg));
  m.sog_mps(s.sog_mps.value_or(s.speed_mps));
  m.vessel_type(h.vessel_type);
  m.length_m(h.length_m);
  m.kind(ToMsgKind(h.kind));
  m.nav_status(h.nav_status);
  return m;
}

msg::EncounterResult ToEncounterResultMsg(const evaluator::EncounterResult& e,
                                          const std::string& session, const std::string& scenario) {
  msg::EncounterResult m;
  m.session_id(session);
  m.scenario_id(scenario);
  m.vessel_id(e.vessel);
  m.contact_id(e.contact);
  m.rule(e.rule.rfind("Rule ", 0) == 0 ? e.rule.substr(5) : e.rule);
  m.t_cpa_s(e.t_cpa_s);
  m.r_cpa_m(e.r_cpa_m);
  m.safety_pct(e.safety.score_pct);
  m.compliance_pct(e.compliance_pct.value_or(-1.0));
  m.summary(evaluator::Sentence(
      "%s toward %s%s: CPA %.1f m, safety %.1f %%", evaluator::RoleName(e.role), e.contact.c_str(),
      e.rule.empty() ? "" : (" (" + e.rule + ")").c_str(), e.r_cpa_m, e.safety.score_pct));
  return m;
}

msg::FogSignal ToMsgFogSignal(evaluator::FogSignal signal) {
  switch (signal) {
    case evaluator::FogSignal::kNone:
      return msg::FOG_SIGNAL_NONE;
    case evaluator::FogSignal::kOneProlonged:
      return msg::FOG_SIGNAL_ONE_PROLONGED;
    case evaluator::FogSignal::kTwoProlonged:
      return msg::FOG_SIGNAL_TWO_PROLONGED;
    case evaluator::FogSignal::kProlongedTwoShort:
      return msg::FOG_SIGNAL_PROLONGED_TWO_SHORT;
  }
  return msg::FOG_SIGNAL_NONE;
}

msg::VesselKind ToMsgKind(evaluator::VesselKind kind) {
  switch (kind) {
    case evaluator::VesselKind::kPowerDriven:
      return msg::VESSEL_KIND_POWER_DRIVEN;
    case evaluator::VesselKind::kSailing:
      return msg::VESSEL_KIND_SAILING;
    case evaluator::VesselKind::kFishing:
      return msg::VESSEL_KIND_FISHING;
    case evaluator::VesselKind::kRestrictedManeuverability:
      return msg::VESSEL_KIND_RESTRICTED_MANEUVERABILITY;
    case evaluator::VesselKind::kNotUnderCommand:
      return msg::VESSEL_KIND_NOT_UNDER_COMMAND;
    case evaluator::VesselKind::kConstrainedByDraught:
      return msg::VESSEL_KIND_CONSTRAINED_BY_DRAUGHT;
  }
  return msg::VESSEL_KIND_POWER_DRIVEN;
}

// The two enumerations list the roles in one order.
static_assert(static_cast<std::uint32_t>(msg::ASSESSED_ROLE_RESTRICTED_VISIBILITY) ==
              static_cast<std::uint32_t>(evaluator::AssessedRole::kRestrictedVisibility));
static_assert(static_cast<std::uint32_t>(msg::ASSESSED_ROLE_HEAD_ON) ==
              static_cast<std::uint32_t>(evaluator::AssessedRole::kHeadOn));

msg::AssessedRole ToMsgAssessedRole(evaluator::AssessedRole role) {
  return static_cast<msg::AssessedRole>(static_cast<std::uint32_t>(role));
}

std::optional<evaluator::AssessedRole> FromMsgAssessedRole(msg::AssessedRole role) {
  const auto v = static_cast<std::uint32_t>(role);
  if (v >= evaluator::kAssessedRoleNames.entries().size()) return std::nullopt;
  return static_cast<evaluator::AssessedRole>(v);
}

std::optional<evaluator::VesselKind> FromMsgKind(msg::VesselKind kind) {
  switch (kind) {
    case msg::VESSEL_KIND_POWER_DRIVEN:
      return evaluator::VesselKind::kPowerDriven;
    case msg::VESSEL_KIND_SAILING:
      return evaluator::VesselKind::kSailing;
    case msg::VESSEL_KIND_FISHING:
      return evaluator::VesselKind::kFishing;
    case msg::VESSEL_KIND_RESTRICTED_MANEUVERABILITY:
      return evaluator::VesselKind::kRestrictedManeuverability;
    case msg::VESSEL_KIND_NOT_UNDER_COMMAND:
      return evaluator::VesselKind::kNotUnderCommand;
    case msg::VESSEL_KIND_CONSTRAINED_BY_DRAUGHT:
      return evaluator::VesselKind::kConstrainedByDraught;
  }
  return std::nullopt;
}

evaluator::State FromVesselStateMsg(const msg::VesselState& m) {
  evaluator::State s;
  s.t_s = m.t_s();
  s.pos_m = {m.x_m(), m.y_m()};
  s.heading_deg = common::Wrap360(m.heading_deg());
  s.speed_mps = m.speed_mps();
  s.cog_deg = common::Wrap360(m.cog_deg());
  s.sog_mps = m.sog_mps();
  return s;
}

}  // namespace roadtest::idl
