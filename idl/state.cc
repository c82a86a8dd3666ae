#include "idl/state.h"

#include "common/angles.h"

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
  return m;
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
