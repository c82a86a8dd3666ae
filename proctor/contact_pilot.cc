#include "proctor/contact_pilot.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"
#include "evaluator/evaluation.h"

namespace roadtest::proctor {

ContactPilot::ContactPilot(const ContactSpec& spec, const evaluator::State& start,
                           const evaluator::EvalConfig& config)
    : spec_(spec), start_(start), config_(config), order_{start.heading_deg, start.speed_mps} {}

HelmOrder ContactPilot::Decide(const evaluator::State& self, const evaluator::State& vut) {
  const double range = (vut.pos_m - self.pos_m).norm();
  const bool opening = range > last_range_;
  last_range_ = range;
  const Behavior& b = spec_.behavior;
  switch (b.kind) {
    case Behavior::Kind::kConstant:
    case Behavior::Kind::kNonCompliant:  // ignores any give-way duty on purpose
      break;
    case Behavior::Kind::kWaypoints: {
      if (next_waypoint_ < b.waypoints_m.size()) {
        const evaluator::Vec2 target = start_.pos_m + b.waypoints_m[next_waypoint_];
        const double arrive = std::max(10.0, 20.0 * start_.speed_mps);
        if ((target - self.pos_m).norm() < arrive) ++next_waypoint_;
        if (next_waypoint_ < b.waypoints_m.size()) {
          order_.heading_deg =
              evaluator::TrueBearingDeg(self.pos_m, start_.pos_m + b.waypoints_m[next_waypoint_]);
          // The leg's own speed, where the suite gives one.
          if (next_waypoint_ < b.waypoint_speeds_mps.size() &&
              b.waypoint_speeds_mps[next_waypoint_])
            order_.speed_mps = *b.waypoint_speeds_mps[next_waypoint_];
        }
      }
      break;
    }
    case Behavior::Kind::kManeuver: {
      const bool due = (b.at_s && self.t_s >= *b.at_s) || (b.at_range_m && range <= *b.at_range_m);
      if (due && !maneuvered_) {
        maneuvered_ = true;
        order_.heading_deg = common::Wrap360(self.heading_deg + b.turn_deg);
        if (b.new_speed_mps) order_.speed_mps = *b.new_speed_mps;
      }
      break;
    }
    case Behavior::Kind::kColregs: {
      // The contact keeps its own lookout: at the first risk of collision it
      // takes its role toward the VUT and acts as a prudent mariner.
      if (role_ == evaluator::Role::kNone && range <= config_.ranges_m.detect && !opening) {
        // The certifier's rule (Alg. 3, Rule 18 by the kinds; the VUT is
        // power-driven).
        role_ = evaluator::RoleFromStates(
            self, vut, config_, nullptr,
            {.own = spec_.kind, .contact = evaluator::VesselKind::kPowerDriven});
        const bool fog = role_ == evaluator::Role::kRestrictedVisibility;
        if (evaluator::IsGiveWay(role_) || role_ == evaluator::Role::kHeadOn || fog) {
          avoiding_ = true;
          // One apparent turn: to starboard (Rules 14, 15, 19(d)(i)); an
          // overtaking vessel may pass either side and turns away from the
          // other, as does one in fog with the VUT abaft the beam (19(d)(ii)).
          double turn = 40.0;
          const double rb0 = evaluator::RelativeBearingDeg(self, vut);
          const bool away =
              role_ == evaluator::Role::kOvertaking || (fog && rb0 > 90.0 && rb0 < 270.0);
          if (away && rb0 < 180.0) turn = -40.0;
          order_.heading_deg = common::Wrap360(start_.heading_deg + turn);
        }
      }
      // Resume only when past and clear: opening, and the VUT abaft our beam.
      const double rb = evaluator::RelativeBearingDeg(self, vut);
      if (avoiding_ && !resumed_ && opening && rb > 90.0 && rb < 270.0 &&
          range > config_.ranges_m.minimum) {
        resumed_ = true;
        order_.heading_deg = start_.heading_deg;
      }
      break;
    }
  }
  return order_;
}

}  // namespace roadtest::proctor
