#include "proctor/scenario_check.h"

#include "evaluator/evaluation.h"
#include "evaluator/geometry.h"

namespace roadtest::proctor {

std::vector<ContactCheck> CheckScenario(const Scenario& scenario,
                                        const evaluator::EvalConfig& suite_config) {
  const evaluator::EvalConfig config = ScenarioConfig(suite_config, scenario);
  std::vector<ContactCheck> out;
  out.reserve(scenario.contacts.size());
  for (const ContactSpec& c : scenario.contacts) {
    ContactCheck check{.contact = c.id, .intended = c.intended_role, .kind = c.kind};
    evaluator::State vut = scenario.start;
    evaluator::State con = PlaceContact(c, vut);
    const evaluator::Vec2 v_vut = evaluator::VelocityOf(vut.heading_deg, vut.speed_mps);
    const evaluator::Vec2 v_con = evaluator::VelocityOf(con.heading_deg, con.speed_mps);
    // Integer steps (no accumulated rounding): t = k * tick.
    for (long k = 0;; ++k) {
      const double t = static_cast<double>(k) * scenario.tick_s;
      if (t > scenario.time_limit_s) break;
      vut.t_s = con.t_s = t;
      vut.pos_m = scenario.start.pos_m + t * v_vut;
      con.pos_m = PlaceContact(c, scenario.start).pos_m + t * v_con;
      const double range = (con.pos_m - vut.pos_m).norm();
      if (range > config.ranges_m.detect) continue;
      const evaluator::Cpa cpa = evaluator::PredictCpa(vut, con);
      check.t_detect_s = t;
      check.range_m = range;
      check.cpa_m = cpa.r_m;
      check.tcpa_s = cpa.t_s - t;
      // The vessel under test is power-driven (docs/scenarios.md).
      check.role = evaluator::RoleFromStates(
          vut, con, config, nullptr,
          {.own = evaluator::VesselKind::kPowerDriven, .contact = c.kind});
      break;
    }
    out.push_back(check);
  }
  return out;
}

}  // namespace roadtest::proctor
