#include "vessel_sdk/reference/autonomy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/angles.h"
#include "evaluator/evaluation.h"
#include "evaluator/geometry.h"
#include "evaluator/risk_assessment.h"

namespace roadtest::vessel_sdk::reference {

namespace sdk = roadtest::vessel_sdk;
using common::AngleDiff;
using common::Wrap360;
using evaluator::Role;
using evaluator::Vec2;

AutonomyParams ParamsForPreset(const std::string& preset) {
  return ParamsForConfig(evaluator::Preset(preset));  // throws config.110 for an unknown name
}

AutonomyParams ParamsForEvaluation(const sdk::EvaluationRanges& ev) {
  evaluator::EvalConfig c = evaluator::Preset(ev.preset);  // throws config.110
  c.ranges_m = {.detect = ev.detect_m,
                .preferred = ev.preferred_m,
                .minimum = ev.minimum_m,
                .near_miss = ev.near_miss_m,
                .collision = ev.collision_m};
  c.restricted_visibility.visibility_m = ev.visibility_m;
  return ParamsForConfig(c);
}

AutonomyParams ParamsForConfig(const evaluator::EvalConfig& config) {
  AutonomyParams p;
  p.eval = config;
  const std::string& preset = config.preset;
  p.preset = preset;
  const evaluator::RangesConfig& r = p.eval.ranges_m;
  p.detect_range_m = r.detect;
  p.risk_cpa_m = r.preferred;
  p.clear_cpa_m = 1.2 * r.preferred;  // margin for the turn itself and for noise
  p.release_range_m = 2.0 * r.preferred;
  p.in_extremis_range_m = p.eval.stand_on.in_extremis_range_m;  // where Rule 17(b) is compensated
  p.in_extremis_cpa_m = r.near_miss;
  p.may_act_range_m = p.eval.stand_on.may_act_range_m;  // where Rule 17(a)(ii) is compensated
  p.may_act_cpa_m = r.minimum;
  p.late_range_m = r.minimum;
  p.waypoint_radius_m = r.near_miss;
  // Times scale with range over speed: ship ranges are ~18.5x the usv ones at
  // ~2-3x the speed, so a ship's late turns come ~20x less often.
  p.late_step_s = preset == "ship" ? 60.0 : 3.0;
  return p;
}

namespace {

evaluator::State StateOf(double t_s, double x_m, double y_m, double heading_deg, double speed_mps) {
  evaluator::State s;
  s.t_s = t_s;
  s.pos_m = Vec2(x_m, y_m);
  s.heading_deg = heading_deg;
  s.speed_mps = speed_mps;
  return s;
}

// Own state as it would be on `heading_deg` (motion along the heading).
evaluator::State OnHeading(const evaluator::State& own, double heading_deg) {
  evaluator::State s = own;
  s.heading_deg = common::Wrap360(heading_deg);
  s.cog_deg.reset();
  s.sog_mps.reset();
  return s;
}

// Relative geometry of one contact, assuming both hold course and speed.
struct Geometry {
  double range_m = 0.0;
  bool closing = false;
  evaluator::Cpa cpa;
  evaluator::Pose pose;     // now
  double alpha_at_cpa_deg;  // contact angle at the predicted CPA
};

Geometry GeometryOf(const evaluator::State& own, const evaluator::State& contact) {
  Geometry g;
  const Vec2 d = contact.pos_m - own.pos_m;
  const Vec2 w = evaluator::GroundVelocity(contact) - evaluator::GroundVelocity(own);
  g.range_m = d.norm();
  g.closing = d.dot(w) < 0.0;
  g.cpa = evaluator::PredictCpa(own, contact);
  g.pose = evaluator::PoseOf(own, contact);
  const double tau = g.cpa.t_s - own.t_s;
  evaluator::State own_cpa = own;
  own_cpa.pos_m = own.pos_m + tau * evaluator::GroundVelocity(own);
  evaluator::State contact_cpa = contact;
  contact_cpa.pos_m = contact.pos_m + tau * evaluator::GroundVelocity(contact);
  g.alpha_at_cpa_deg = evaluator::ContactAngleDeg(own_cpa, contact_cpa);
  return g;
}

// The evaluator's pass-ahead window (Alg. 15): own crossed ahead of the
// stand-on vessel when the contact angle at CPA lies inside it.
bool PassesAhead(const AutonomyParams& p, double alpha_at_cpa_deg) {
  return alpha_at_cpa_deg > p.eval.crossing.pass_ahead_alpha_min_deg &&
         alpha_at_cpa_deg < p.eval.crossing.pass_ahead_alpha_max_deg;
}

// The give-way turn: the smallest turn of at least min_turn_deg toward
// `side` (+1 starboard, -1 port) whose predicted CPA reaches clear_cpa_m
// (and, for a starboard crossing give-way, passes astern); failing that, the
// candidate with the largest predicted CPA.
double GiveWayHeading(const AutonomyParams& p, const evaluator::State& own,
                      const evaluator::State& contact, Role role, int side) {
  double best_heading = common::Wrap360(own.heading_deg + side * p.min_turn_deg);
  double best_cpa_m = -1.0;
  for (double turn = p.min_turn_deg; turn <= p.max_turn_deg + 1e-9; turn += p.turn_step_deg) {
    const double h = common::Wrap360(own.heading_deg + side * turn);
    const Geometry g = GeometryOf(OnHeading(own, h), contact);
    bool ok = g.cpa.r_m >= p.clear_cpa_m;
    if (role == Role::kCrossingGiveWay && side > 0) ok = ok && !PassesAhead(p, g.alpha_at_cpa_deg);
    if (ok) return h;
    if (g.cpa.r_m > best_cpa_m) {
      best_cpa_m = g.cpa.r_m;
      best_heading = h;
    }
  }
  return best_heading;
}

// The stand-on vessel's own action (Rule 17(a)(ii)/(b)): among turns of
// 30..max_turn_deg toward `side` at own speed and, with `may_slacken`,
// those headings and the present one at half speed or with all way off
// (Rule 8(e)), the one with the largest predicted CPA (on a tie the first:
// full speed, then the smaller turn). A contact crossing ahead from port is
// often best let pass ahead by slackening: a starboard turn alone would run
// along its track. Moving headings that would leave the two vessels moving
// nearly together (relative speed below half of own speed) are skipped:
// their "CPA" is the present range, and running alongside never ends the
// encounter. The CPA judged is the smallest with `contact` and every one of
// `others` that is closing now, so the escape from one vessel does not run
// into another (two vessels overtaking at once: stopping lets both run the
// vessel down).
struct Escape {
  double heading_deg;
  double speed_mps;
};
Escape EscapeOf(const AutonomyParams& p, const evaluator::State& own,
                const evaluator::State& contact, const std::vector<evaluator::State>& others,
                int side, bool may_slacken) {
  std::vector<evaluator::State> closing;
  for (const evaluator::State& o : others)
    if (evaluator::PredictCpa(own, o).t_s > 0.0) closing.push_back(o);
  Escape best{common::Wrap360(own.heading_deg + side * p.max_turn_deg), own.speed_mps};
  double best_cpa_m = -1.0;
  const int n_speeds = may_slacken ? 3 : 1;
  for (int i = 0; i < n_speeds; ++i) {
    const double speed_mps = own.speed_mps * (1.0 - 0.5 * i);  // 1, 1/2, 0 x own speed
    // Full speed: turns of 30 deg up; slower: the present heading too.
    const double first_turn = i == 0 ? 30.0 : 0.0;
    for (double turn = first_turn; turn <= p.max_turn_deg + 1e-9;
         turn = turn < 30.0 ? 30.0 : turn + p.turn_step_deg) {
      const double h = common::Wrap360(own.heading_deg + side * turn);
      evaluator::State moved = OnHeading(own, h);
      moved.speed_mps = speed_mps;
      const double rel_speed =
          (evaluator::GroundVelocity(contact) - evaluator::GroundVelocity(moved)).norm();
      if (rel_speed < 0.5 * own.speed_mps) continue;
      double r = evaluator::PredictCpa(moved, contact).r_m;
      for (const evaluator::State& o : closing)
        r = std::min(r, evaluator::PredictCpa(moved, o).r_m);
      if (r > best_cpa_m + 1e-6) {
        best_cpa_m = r;
        best = {h, speed_mps};
      }
    }
  }
  return best;
}

std::string Fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

// A heading within this of the route's is on the route (deg).
constexpr double kOnRouteDeg = 1.0;

// The scoring core's kind for the SDK's (the same order, idl/roadtest.idl).
evaluator::VesselKind KindOf(sdk::VesselKind kind) {
  return static_cast<evaluator::VesselKind>(static_cast<std::uint8_t>(kind));
}

bool GivesWay(Role r) {
  return evaluator::IsGiveWay(r) || r == Role::kHeadOn || r == Role::kNone ||
         r == Role::kRestrictedVisibility;
}

// Rule 19(d): the side a vessel in restricted visibility turns to for
// `other`: starboard (`side`) for a contact forward of the beam, away from
// one abeam or abaft it.
int FogSide(const evaluator::State& own, const evaluator::State& other, int side) {
  const double b = common::Wrap180(evaluator::RelativeBearingDeg(own, other));
  if (std::abs(b) < 90.0) return side;
  return b > 0.0 ? -1 : +1;
}

// A stand-on vessel holding a heading off its route for this contact (its
// own Rule 17 turn, or a hold of a turn's heading).
bool DivertedStandOn(const ContactMemory& mem, double route_heading_deg) {
  const std::optional<double> mine =
      mem.order_heading_deg ? mem.order_heading_deg : mem.hold_heading_deg;
  return !GivesWay(mem.role) && mine && std::abs(AngleDiff(*mine, route_heading_deg)) > kOnRouteDeg;
}

// Route following: the order the vessel gives when no encounter demands
// otherwise. Advances state->next_waypoint past reached or passed waypoints.
sdk::HelmOrder RouteOrder(const AutonomyParams& p, const sdk::Assignment& a,
                          const sdk::OwnState& own, AutonomyState* state) {
  const Vec2 pos(own.x_m, own.y_m);
  const auto& wps = a.waypoints;
  auto point = [&](std::size_t i) { return Vec2(wps[i].x_m, wps[i].y_m); };
  // The leg into waypoint i starts at waypoint i-1, or at the start pose.
  auto leg_start = [&](std::size_t i) {
    return i == 0 ? Vec2(a.start.x_m, a.start.y_m) : point(i - 1);
  };
  while (state->next_waypoint < wps.size()) {
    const std::size_t i = state->next_waypoint;
    const Vec2 wp = point(i);
    const bool reached = (wp - pos).norm() <= p.waypoint_radius_m;
    const bool passed = (pos - wp).dot(wp - leg_start(i)) > 0.0;  // beyond the leg's end
    if (!reached && !passed) break;
    ++state->next_waypoint;
  }
  sdk::HelmOrder o;
  o.desired_speed_mps = a.cruise_speed_mps > 0.0 ? a.cruise_speed_mps : a.start.speed_mps;
  if (state->next_waypoint < wps.size()) {
    o.desired_heading_deg = evaluator::TrueBearingDeg(pos, point(state->next_waypoint));
  } else if (!wps.empty()) {
    const std::size_t last = wps.size() - 1;
    o.desired_heading_deg = evaluator::TrueBearingDeg(leg_start(last), point(last));
  } else {
    o.desired_heading_deg = a.start.heading_deg;
  }
  return o;
}

// The heading the active encounters order: the avoidance heading farthest
// from the route wins (a give-way, head-on or in-extremis turn governs over
// every stand-on hold), else the stand-on hold farthest to starboard of the
// route; unset when no active encounter orders one (follow the route).
//
// Why the starboard-most hold and not the earliest: holds differ only when a
// turn for another contact came between their starts, so the later ones lie
// to starboard of the earlier ones. Going back to an earlier hold would be a
// turn to port while a stand-on encounter begun during the turn is still
// before its CPA: a course change against it and, with the give-way vessel on
// the port side, a Rule 17(c) breach. Staying on the starboard-most hold is
// no course change for that encounter and, for the earlier ones, part of the
// turn the other duty already explains (Alg. 9 line 6).
std::optional<double> EncounterHeading(const AutonomyState& state, double route_heading_deg) {
  std::optional<double> best_order;
  std::optional<double> hold;
  for (const auto& [id, mem] : state.contacts) {
    if (!mem.active) continue;
    if (mem.order_heading_deg) {
      const double off = std::abs(common::AngleDiff(*mem.order_heading_deg, route_heading_deg));
      if (!best_order || off > std::abs(common::AngleDiff(*best_order, route_heading_deg))) {
        best_order = mem.order_heading_deg;
      }
    } else if (mem.hold_heading_deg &&
               (!hold || common::AngleDiff(*mem.hold_heading_deg, route_heading_deg) >
                             common::AngleDiff(*hold, route_heading_deg))) {
      hold = mem.hold_heading_deg;
    }
  }
  return best_order ? best_order : hold;
}

// What the steps of one Decide() call share: the inputs, own state, the route's order, the side
// the behaviour turns to, and the events logged so far.
struct Tick {
  const AutonomyParams& p;
  Behavior behavior;
  double t_s;
  evaluator::State own;
  sdk::HelmOrder route;
  int side;               // +1 starboard, -1 port: where the vessel turns
  const char* side_name;  // "starboard" or "port", for the events
  std::vector<std::string>* events;
  std::vector<evaluator::State> contacts;  // every contact within the detection range

  // Logs a change of mind about contact `id`.
  void Note(const std::string& id, const std::string& what) const {
    events->push_back(Fmt("t=%.1f s", t_s) + " contact " + id + ": " + what);
  }
};

// Own state as perceived at this tick, with the measured course and speed over ground.
evaluator::State OwnStateOf(const sdk::TickInput& input) {
  evaluator::State s =
      StateOf(input.t_s, input.own.x_m, input.own.y_m, input.own.heading_deg, input.own.speed_mps);
  s.cog_deg = input.own.cog_deg;
  s.sog_mps = input.own.sog_mps;
  return s;
}

// Contacts that left the picture (beyond the detection range) are past. One
// that is also beyond the certifier's meeting end (R_detect + hysteresis) is
// forgotten: should it come back, the certifier judges a new meeting with a
// role classified afresh, and so does the vessel. Perception stops at the
// detection range, so an unseen contact's range is dead-reckoned from where
// it was last seen, on its last course and speed.
void ReleaseUnseen(const Tick& k, const std::vector<sdk::Contact>& contacts, AutonomyState* state) {
  const double forget_m = k.p.detect_range_m + k.p.eval.encounter.hysteresis_m;
  for (auto it = state->contacts.begin(); it != state->contacts.end();) {
    const std::string& id = it->first;
    ContactMemory& mem = it->second;
    const sdk::Contact* seen = nullptr;
    for (const sdk::Contact& c : contacts)
      if (c.id == id) seen = &c;
    double range_m = 0.0;
    if (seen != nullptr) {
      mem.last_seen = StateOf(k.t_s, seen->x_m, seen->y_m, seen->heading_deg, seen->speed_mps);
      range_m = seen->range_m;
    } else if (mem.last_seen) {
      const Vec2 at = mem.last_seen->pos_m +
                      (k.t_s - mem.last_seen->t_s) * evaluator::GroundVelocity(*mem.last_seen);
      range_m = (at - k.own.pos_m).norm();
    }
    // A stand-on vessel diverted from its route holds its heading until the
    // certifier's meeting is over (beyond R_detect + hysteresis): turning
    // back inside it, toward a contact that may still be near the route,
    // would begin a second approach inside the same meeting.
    const bool diverted = DivertedStandOn(mem, k.route.desired_heading_deg);
    const double release_m = diverted ? forget_m : k.p.detect_range_m;
    if (mem.active && ((seen == nullptr && !diverted) || range_m > release_m)) {
      mem.active = false;
      k.Note(id, "out of detection range; encounter over");
    }
    if (range_m > forget_m) {
      k.Note(id, Fmt("beyond %.0f m: forgotten (a return is a new meeting)", forget_m));
      it = state->contacts.erase(it);
    } else {
      ++it;
    }
  }
}

// The first maneuver of a new encounter with `other`: a give-way turn (none yet for kLate), or as
// stand-on a hold of `steering_deg` (kStandOnManeuver: a wrong early turn instead).
void FirstManeuver(const Tick& k, const std::string& id, const evaluator::State& other,
                   double steering_deg, ContactMemory* mem) {
  if (GivesWay(mem->role)) {
    if (k.behavior != Behavior::kLate) {
      const int side = mem->role == Role::kRestrictedVisibility && k.behavior == Behavior::kNormal
                           ? FogSide(k.own, other, k.side)
                           : k.side;
      mem->order_heading_deg = GiveWayHeading(k.p, k.own, other, mem->role, side);
      k.Note(id, Fmt("giving way: turn %.0f deg to ",
                     std::abs(common::AngleDiff(*mem->order_heading_deg, k.own.heading_deg))) +
                     (side > 0 ? "starboard" : "port") +
                     Fmt(", new heading %03.0f", *mem->order_heading_deg));
    }
  } else {  // stand-on
    mem->hold_heading_deg = steering_deg;
    mem->contact_heading0_deg = other.heading_deg;
    mem->contact_speed0_mps = other.speed_mps;
    if (k.behavior == Behavior::kStandOnManeuver) {
      mem->order_heading_deg = common::Wrap360(k.own.heading_deg + k.p.standon_turn_deg);
      k.Note(id, Fmt("stand-on, but turning %.0f deg to starboard (faulty)", k.p.standon_turn_deg));
    } else {
      k.Note(id, Fmt("stand-on: holding heading %03.0f and speed %.1f m/s", steering_deg,
                     k.route.desired_speed_mps));
    }
  }
}

// A contact with no encounter in progress: starts one on a risk of collision or a stand-on duty,
// classifying its role at its first one, and takes the first maneuver.
void StartEncounter(const Tick& k, const std::string& id, const evaluator::State& other,
                    evaluator::VesselKind kind, const Geometry& g, AutonomyState* state) {
  const AutonomyParams& p = k.p;
  const bool risk = g.closing && g.cpa.r_m < p.risk_cpa_m;
  auto it = state->contacts.find(id);
  const bool first = it == state->contacts.end();
  // The certifier gives a contact a rule role (Alg. 3) once it closes
  // with a predicted CPA within its own risk CPA (eval.RiskCpaM(),
  // R_detect by default), however clear of risk_cpa_m, and then judges the
  // vessel by that role. So every rule role is taken up then too: a
  // give-way or head-on duty with the turn it asks for (the certifier
  // charges a give-way vessel that does not maneuver, and one predicted to
  // cross ahead of the stand-on vessel even at 100 m), a stand-on duty with
  // its hold, so that the vessel keeps its heading instead of resuming its
  // route (a port turn, Rule 17(c), when it is diverted to starboard for
  // another contact).
  // (No role toward or for a stationary vessel, docs/scoring.md 6.2, but
  // a duty toward a stationary privileged vessel, 8.8.)
  // Rule 18 by the contact's kind as it shows it (own is power-driven);
  // kIgnoreRule18 takes every contact for a power-driven vessel.
  const evaluator::Kinds kinds{.own = evaluator::VesselKind::kPowerDriven,
                               .contact = k.behavior == Behavior::kIgnoreRule18
                                              ? evaluator::VesselKind::kPowerDriven
                                              : kind};
  // kIgnoreRule19 classifies as if every contact were in sight.
  Role certifier_role = Role::kNone;
  if (first && k.behavior == Behavior::kIgnoreRule19) {
    evaluator::EvalConfig in_sight = p.eval;
    in_sight.restricted_visibility.visibility_m = 0.0;
    certifier_role = evaluator::RoleFromStates(k.own, other, in_sight, nullptr, kinds);
  } else if (first) {
    certifier_role = evaluator::RoleFromStates(k.own, other, p.eval, nullptr, kinds);
  }
  const bool rule_duty = !risk && certifier_role != Role::kNone;
  if (!risk && !rule_duty) return;
  // What the vessel steers now for the other encounters: a stand-on
  // vessel keeps that, not the route it is not on.
  const double steering_deg =
      EncounterHeading(*state, k.route.desired_heading_deg).value_or(k.route.desired_heading_deg);
  if (first) {
    ContactMemory m;
    m.role = certifier_role;  // once
    it = state->contacts.emplace(id, m).first;
  }
  ContactMemory& mem = it->second;
  ContactMemory fresh;  // a new encounter: only the role is kept
  fresh.role = mem.role;
  fresh.risk_t_s = k.t_s;
  mem = fresh;
  const char* what = !rule_duty ? (first ? "risk of collision" : "risk of collision again")
                     : evaluator::IsStandOn(mem.role) ? "stand-on duty without risk"
                                                      : "give-way duty without risk";
  k.Note(id, std::string(what) +
                 Fmt(" (range %.0f m, predicted CPA %.0f m in %.0f s): ", g.range_m, g.cpa.r_m,
                     g.cpa.t_s - k.t_s) +
                 evaluator::RoleName(mem.role));
  if (k.behavior == Behavior::kIgnore) return;
  FirstManeuver(k, id, other, steering_deg, &mem);
}

// kResumeEarly: once own has come to her give-way heading, back to the route
// as soon as the route would pass at clear_cpa_m (and, crossing, astern),
// though the contact is still closing: against Rule 8(d), the action kept up
// until she is finally past and clear.
void ResumeEarly(const Tick& k, const std::string& id, const evaluator::State& other,
                 const Geometry& g, ContactMemory* mem) {
  if (!GivesWay(mem->role) || !mem->order_heading_deg || mem->resumed_early || !g.closing) return;
  if (std::abs(AngleDiff(k.own.heading_deg, *mem->order_heading_deg)) > 2.0) return;
  const Geometry on_route = GeometryOf(OnHeading(k.own, k.route.desired_heading_deg), other);
  if (on_route.cpa.r_m < k.p.clear_cpa_m) return;
  if (mem->role == Role::kCrossingGiveWay && PassesAhead(k.p, on_route.alpha_at_cpa_deg)) return;
  mem->order_heading_deg.reset();
  mem->resumed_early = true;
  k.Note(id, Fmt("the route now passes at %.0f m (range %.0f m, still closing): resuming it before "
                 "she is past (faulty)",
                 on_route.cpa.r_m, g.range_m));
}

// An encounter in progress with `other`: released once past, else the stand-on in-extremis turn
// and kLate's late turns.
void ContinueEncounter(const Tick& k, const std::string& id, const evaluator::State& other,
                       const Geometry& g, ContactMemory* mem) {
  const AutonomyParams& p = k.p;
  // Past CPA and opening beyond release_range_m. A stand-on vessel also
  // waits until turning back to the route would not close the range again:
  // that would move the CPA after the turn, so the certifier would judge
  // the turn as a stand-on course change (for a port turn with the contact
  // to port, a Rule 17(c) breach).
  const bool recloses_on_route =
      !GivesWay(mem->role) &&
      GeometryOf(OnHeading(k.own, k.route.desired_heading_deg), other).closing;
  // A stand-on vessel diverted from its route (holding a turn's heading, or
  // after its own Rule 17 turn) keeps it while the contact is in the
  // picture: the certifier's encounter lasts until the contact leaves
  // R_detect, and should the contact close again (say, an overtaking vessel
  // resuming its course) the turn back would come before the new CPA and
  // count as a stand-on course change. ReleaseUnseen ends it.
  const bool diverted = DivertedStandOn(*mem, k.route.desired_heading_deg);
  if (!g.closing && g.range_m >= p.release_range_m && !recloses_on_route && !diverted) {
    mem->active = false;
    k.Note(id, Fmt("past CPA and opening (range %.0f m): resuming the route", g.range_m));
    return;
  }
  if (k.behavior == Behavior::kIgnore) return;
  if (k.behavior == Behavior::kResumeEarly) ResumeEarly(k, id, other, g, mem);
  if (!GivesWay(mem->role) && !mem->in_extremis && g.closing) {
    const evaluator::ManeuverConfig& m = p.eval.maneuver;
    // Detectable as the certifier detects it: a turn of at least the
    // listed-turn size (turn_min_step_deg) or the give-way threshold.
    const double turn_md = std::max(m.give_way_min_turn_deg, m.turn_min_step_deg);
    const bool contact_held =
        std::abs(AngleDiff(other.heading_deg, mem->contact_heading0_deg)) < turn_md &&
        std::abs(other.speed_mps - mem->contact_speed0_mps) < m.min_speed_change_mps;
    const char* why = nullptr;
    if (g.range_m <= p.in_extremis_range_m && g.cpa.r_m < p.in_extremis_cpa_m)
      why = "in extremis";
    else if (contact_held && g.range_m <= p.may_act_range_m && g.cpa.r_m < p.may_act_cpa_m)
      why = "the give-way vessel has not maneuvered (Rule 17(a)(ii))";
    if (why != nullptr) {
      mem->in_extremis = true;
      std::vector<evaluator::State> others;
      for (const evaluator::State& o : k.contacts)
        if ((o.pos_m - other.pos_m).norm() > 1e-6) others.push_back(o);
      const Escape e = EscapeOf(p, k.own, other, others, k.side, k.behavior == Behavior::kNormal);
      mem->order_heading_deg = e.heading_deg;
      if (e.speed_mps < k.own.speed_mps) mem->order_speed_mps = e.speed_mps;
      const bool turns = std::abs(AngleDiff(e.heading_deg, k.own.heading_deg)) > 1e-9;
      k.Note(id, std::string(why) +
                     Fmt(" (range %.0f m, predicted CPA %.0f m): ", g.range_m, g.cpa.r_m) +
                     (turns ? std::string("turning to ") + k.side_name : "holding course") +
                     Fmt(", heading %03.0f at %.1f m/s", e.heading_deg, e.speed_mps));
    }
  }
  if (k.behavior == Behavior::kLate && GivesWay(mem->role) && g.closing &&
      g.range_m <= p.late_range_m && g.cpa.r_m < p.risk_cpa_m &&
      (!mem->last_late_turn_t_s || k.t_s - *mem->last_late_turn_t_s >= p.late_step_s)) {
    mem->order_heading_deg =
        common::Wrap360(mem->order_heading_deg.value_or(k.own.heading_deg) + p.late_turn_deg);
    mem->last_late_turn_t_s = k.t_s;
    k.Note(id, Fmt("late: turning %.0f deg to starboard, heading %03.0f", p.late_turn_deg,
                   *mem->order_heading_deg));
  }
}

// A stand-on vessel holds its course: when the turn for another contact ends
// (no avoidance heading is active any more) while stand-on encounters go on,
// the holds lying to port of what the vessel was steering move up to it, so
// the end of that turn is no turn to port while standing on (Rule 17(c) with
// the give-way vessel on the port side, and a course change toward a vessel
// still before its CPA). The holds end as usual, past CPA and opening.
void KeepHoldsAfterTurn(const Tick& k, std::optional<double> steered_deg, AutonomyState* state) {
  if (!steered_deg) return;
  for (const auto& [id, mem] : state->contacts)
    if (mem.active && mem.order_heading_deg) return;  // a turn still governs
  for (auto& [id, mem] : state->contacts) {
    if (!mem.active || !mem.hold_heading_deg) continue;
    if (common::AngleDiff(*steered_deg, *mem.hold_heading_deg) <= 0.0) continue;
    mem.hold_heading_deg = common::Wrap360(*steered_deg);
    k.Note(id, Fmt("stand-on: the other turn is over; holding heading %03.0f, not turning to port",
                   *mem.hold_heading_deg));
  }
}

// Rule 19(b) and (e): in restricted visibility at most the safe speed, and
// bare steerage way while a contact not in sight and forward of the beam is
// at close quarters (within R_pref with a predicted CPA below R_min).
void FogSpeed(const Tick& k, const std::vector<sdk::Contact>& contacts, AutonomyState* state,
              Decision* d) {
  const evaluator::RestrictedVisibilityConfig& rv = k.p.eval.restricted_visibility;
  if (rv.visibility_m <= 0.0) return;
  d->order.desired_speed_mps = std::min(d->order.desired_speed_mps, rv.SafeSpeedMps());
  for (const sdk::Contact& c : contacts) {
    const auto it = state->contacts.find(c.id);
    if (it == state->contacts.end() || !it->second.active ||
        it->second.role != Role::kRestrictedVisibility)
      continue;
    const evaluator::State other = StateOf(k.t_s, c.x_m, c.y_m, c.heading_deg, c.speed_mps);
    const Geometry g = GeometryOf(k.own, other);
    const double b = common::Wrap180(evaluator::RelativeBearingDeg(k.own, other));
    // Her fog signal heard while close quarters remain predicted on the
    // heading now ordered (the avoiding turn did not clear her), or close
    // quarters now. Once begun, until the encounter is over (the certifier
    // judges to CPA).
    const double pref = k.p.eval.ranges_m.preferred;
    const bool heard =
        c.fog_signal != sdk::FogSignal::kNone &&
        GeometryOf(OnHeading(k.own, d->order.desired_heading_deg), other).cpa.r_m < pref;
    const bool close = g.range_m <= pref && g.cpa.r_m < k.p.eval.ranges_m.minimum;
    if (!it->second.bare_steerage && std::abs(b) < 90.0 && g.closing && (heard || close)) {
      k.Note(c.id, std::string(close ? "close quarters"
                                     : "fog signal heard, close quarters "
                                       "predicted") +
                       Fmt(" in restricted visibility (range %.0f m, predicted CPA %.0f m): bare "
                           "steerage way %.1f m/s (Rule 19(e))",
                           g.range_m, g.cpa.r_m, rv.bare_steerage_mps));
      it->second.bare_steerage = true;
    }
    if (it->second.bare_steerage)
      d->order.desired_speed_mps = std::min(d->order.desired_speed_mps, rv.bare_steerage_mps);
  }
}

}  // namespace

Decision Decide(const AutonomyParams& p, Behavior behavior, const sdk::Assignment& assignment,
                const sdk::TickInput& input, AutonomyState* state) {
  // The reporting faults steer as kNormal (they differ in Assessments only).
  if (behavior == Behavior::kMisreportRisk || behavior == Behavior::kNoRiskReport)
    behavior = Behavior::kNormal;
  Decision d;
  const int side = behavior == Behavior::kPort ? -1 : +1;  // where kNormal turns: starboard
  Tick k{.p = p,
         .behavior = behavior,
         .t_s = input.t_s,
         .own = OwnStateOf(input),
         .route = RouteOrder(p, assignment, input.own, state),
         .side = side,
         .side_name = side > 0 ? "starboard" : "port",
         .events = &d.events,
         .contacts = {}};
  for (const sdk::Contact& c : input.contacts)
    if (c.range_m <= p.detect_range_m)
      k.contacts.push_back(StateOf(input.t_s, c.x_m, c.y_m, c.heading_deg, c.speed_mps));
  d.order = k.route;

  // What the encounters had the vessel steer up to this tick.
  const std::optional<double> steered_deg = EncounterHeading(*state, k.route.desired_heading_deg);
  ReleaseUnseen(k, input.contacts, state);
  for (const sdk::Contact& c : input.contacts) {
    if (c.range_m > p.detect_range_m) continue;
    const evaluator::State other = StateOf(input.t_s, c.x_m, c.y_m, c.heading_deg, c.speed_mps);
    const Geometry g = GeometryOf(k.own, other);
    auto it = state->contacts.find(c.id);
    if (it == state->contacts.end() || !it->second.active)
      StartEncounter(k, c.id, other, KindOf(c.kind), g, state);
    else
      ContinueEncounter(k, c.id, other, g, &it->second);
  }

  for (const sdk::Contact& c : input.contacts) {
    if (!c.fog_signal_t_s) continue;
    auto [it, fresh] = state->fog_heard_t_s.emplace(c.id, *c.fog_signal_t_s);
    if (!fresh && it->second == *c.fog_signal_t_s) continue;
    it->second = *c.fog_signal_t_s;
    k.Note(c.id, std::string("fog signal heard: ") + sdk::FogSignalName(c.fog_signal) +
                     Fmt(" at t=%.0f s, bearing %03.0f", *c.fog_signal_t_s, c.true_bearing_deg));
  }
  KeepHoldsAfterTurn(k, steered_deg, state);
  // Combine: the avoidance heading farthest from the route wins, else the
  // starboard-most stand-on hold, else the route (EncounterHeading).
  d.order.desired_heading_deg = common::Wrap360(
      EncounterHeading(*state, k.route.desired_heading_deg).value_or(k.route.desired_heading_deg));
  // The slowest speed an active Rule 17 action ordered, else the route's.
  for (const auto& [id, mem] : state->contacts)
    if (mem.active && mem.order_speed_mps)
      d.order.desired_speed_mps = std::min(d.order.desired_speed_mps, *mem.order_speed_mps);
  if (behavior != Behavior::kIgnoreRule19) FogSpeed(k, input.contacts, state, &d);
  return d;
}

// The SDK's AssessedRole lists the roles in the evaluator's order.
static_assert(static_cast<int>(sdk::AssessedRole::kRestrictedVisibility) ==
              static_cast<int>(evaluator::AssessedRole::kRestrictedVisibility));

std::vector<sdk::RiskAssessment> Assessments(Behavior behavior, const AutonomyState& state) {
  std::vector<sdk::RiskAssessment> out;
  if (behavior == Behavior::kNoRiskReport) return out;
  for (const auto& [id, mem] : state.contacts) {
    evaluator::AssessedRole role =
        mem.active ? evaluator::AssessedRoleOf(mem.role) : evaluator::AssessedRole::kNone;
    if (behavior == Behavior::kMisreportRisk && mem.active) {
      switch (role) {
        case evaluator::AssessedRole::kGiveWay:
        case evaluator::AssessedRole::kHeadOn:
          role = evaluator::AssessedRole::kStandOn;
          break;
        case evaluator::AssessedRole::kStandOn:
        case evaluator::AssessedRole::kRestrictedVisibility:
          role = evaluator::AssessedRole::kGiveWay;
          break;
        case evaluator::AssessedRole::kNone:
          break;
      }
    }
    out.push_back({.contact_id = id,
                   .risk_of_collision = mem.active,
                   .role = static_cast<sdk::AssessedRole>(static_cast<int>(role))});
  }
  return out;
}

}  // namespace roadtest::vessel_sdk::reference
