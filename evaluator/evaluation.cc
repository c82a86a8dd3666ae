#include "evaluator/evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/angles.h"
#include "evaluator/conduct.h"
#include "evaluator/rules.h"

namespace roadtest::evaluator {
namespace {

double RangeRate(const State& own, const State& contact) {
  const Vec2 d = contact.pos_m - own.pos_m;
  const double r = d.norm();
  if (r <= 0.0) return 0.0;
  return d.dot(GroundVelocity(contact) - GroundVelocity(own)) / r;
}

// Sample times of `own` inside [t0, t1] plus the ends, as a view (no
// allocation): t0, then every sample time in (t0, t1], then t1 when it is
// not a sample time. Just {t0} when t1 <= t0.
class SampleTimes {
 public:
  SampleTimes(const Track& own, double t0, double t1)
      : own_(own), t0_(t0), t1_(t1), in_(own.SamplesIn(t0, t1)) {
    has_end_ = (in_.size() > 0 ? own[in_.end - 1].t_s : t0) < t1;
  }
  std::size_t size() const { return 1 + in_.size() + (has_end_ ? 1 : 0); }
  double operator[](std::size_t k) const {
    if (k == 0) return t0_;
    if (k <= in_.size()) return own_[in_.first + k - 1].t_s;
    return t1_;
  }

 private:
  const Track& own_;
  double t0_, t1_;
  Track::Range in_;
  bool has_end_ = false;
};

}  // namespace

const Duty* DutyAt(const std::vector<Duty>& duties, double t_s) {
  for (const Duty& d : duties)
    if (d.t_from_s <= t_s && t_s < d.t_to_s) return &d;
  return nullptr;
}

Role RoleAtDetection(const Track& own, const Track& contact, double t_detect_s, const EvalConfig& c,
                     double* predicted_r_cpa_m) {
  const auto so = own.At(t_detect_s), sc = contact.At(t_detect_s);
  if (!so || !sc) return Role::kNone;
  return RoleFromStates(*so, *sc, c, predicted_r_cpa_m,
                        {own.KindAt(t_detect_s), contact.KindAt(t_detect_s)});
}

Role RoleFromStates(const State& so, const State& sc, const EvalConfig& c,
                    double* predicted_r_cpa_m, Kinds kinds) {
  // Rule 18 applies unless both vessels are power-driven (docs/scoring.md 8.8).
  const Rule18Duty duty = Rule18(kinds.own, kinds.contact);
  const bool own_still = IsStationary(so, c), contact_still = IsStationary(sc, c);
  // Between power-driven vessels a stationary vessel has no course to cross,
  // meet or overtake on: no Rule 13-17 role for either vessel (docs/scoring.md
  // 6.2); Alg. 3 keeps re-assessing, so a role follows once both are under way.
  // In restricted visibility a vessel under way meeting a stopped one still
  // has Rule 19's duties (it cannot see that she is stopped).
  const double vis = c.restricted_visibility.visibility_m;
  const bool no_role_still = !duty.applies && vis <= 0.0 && (own_still || contact_still);
  // The frame loop asks this of every approaching pair each frame: what it
  // does not need (the CPA of a stationary pair, the pose of a pair without
  // risk) is not computed, and each velocity is computed once.
  if (no_role_still && predicted_r_cpa_m == nullptr) return Role::kNone;
  const Vec2 vo = GroundVelocity(so), vc = GroundVelocity(sc);
  const Cpa pred = PredictCpa(so, vo, sc, vc);
  if (predicted_r_cpa_m) *predicted_r_cpa_m = pred.r_m;
  if (no_role_still) return Role::kNone;
  // RangeRate's arithmetic on the velocities above.
  const Vec2 d = sc.pos_m - so.pos_m;
  const double r = d.norm();
  const bool closing = r > 0.0 && d.dot(vc - vo) / r < 0.0;
  if (!closing || pred.r_m > c.RiskCpaM()) return Role::kNone;  // Alg. 3 lines 2-4
  // Rule 19 before Rules 11-18: not in sight at rule entry (docs/scoring.md 8.9).
  if (vis > 0.0 && r > vis)
    return own_still && contact_still ? Role::kNone : Role::kRestrictedVisibility;
  if (!duty.applies && (own_still || contact_still)) return Role::kNone;
  if (!duty.applies) return ClassifyEncounter(PoseOf(so, sc), pred.r_m, closing, c);
  // Rule 18: Rule 13 first when both move; then only the vessel that keeps
  // out of the way has to move for a role.
  if (!own_still && !contact_still) {
    const Role geometric = ClassifyPose(PoseOf(so, sc), c.entry);
    if (geometric == Role::kOvertaking || geometric == Role::kOvertaken) return geometric;
  }
  if (duty.own_keeps_out && !own_still) return Role::kGiveWay;
  if (duty.contact_keeps_out && !contact_still) return Role::kStandOn;
  return Role::kNone;
}

std::string RuleOfRole(Role role, Kinds kinds) {
  switch (role) {
    case Role::kNone:
      return "";
    case Role::kOvertaking:
    case Role::kOvertaken:
      return "Rule 13";
    case Role::kHeadOn:
      return "Rule 14";
    case Role::kCrossingGiveWay:
    case Role::kCrossingStandOn:
      return "Rule 15";
    case Role::kGiveWay:
    case Role::kStandOn:
      return "Rule " + Rule18(kinds.own, kinds.contact).clause;
    case Role::kRestrictedVisibility:
      return "Rule 19";
  }
  return "";
}

namespace {

// MeasureManeuver over [t0, t1], reused from the other perspective when it
// measured the same vessel with the same threshold (same window: both
// perspectives share rule entry and CPA).
const ManeuverSummary& Measured(SharedEvaluation* shared, const Track& who, const Track& other,
                                double t0, double t1, double min_turn, const EvalConfig& c) {
  for (const auto& m : shared->maneuvers)
    if (m.own == &who && m.t0_s == t0 && m.t1_s == t1 && m.min_turn_deg == min_turn)
      return m.summary;
  shared->maneuvers.push_back(
      {&who, t0, t1, min_turn, MeasureManeuver(who, other, t0, t1, min_turn, c)});
  return shared->maneuvers.back().summary;
}

// The stand-on vessel's evasive action (Rule 17(a)(ii)/(b)): the start of its
// largest turn, else its first detectable change; where it happened and the
// CPA predicted there. Nullopt when `m` has no maneuver or a track has no
// state at that time.
struct StandOnAction {
  double t_s, range_m, predicted_cpa_m;
  bool other_to_port;  // `other` was on `who`'s port side
};
std::optional<StandOnAction> StandOnActionOf(const Track& who, const Track& other,
                                             const ManeuverSummary& m) {
  if (!m.t_maneuver_s) return std::nullopt;
  double t_act = *m.t_maneuver_s;
  double best = 0.0;
  for (const Turn& tn : m.turns)
    if (std::abs(tn.change_deg) > best) {
      best = std::abs(tn.change_deg);
      t_act = tn.t_start_s;
    }
  const auto a = who.At(t_act), b = other.At(t_act);
  if (!a || !b) return std::nullopt;
  return StandOnAction{t_act, (b->pos_m - a->pos_m).norm(), PredictCpa(*a, *b).r_m,
                       RelativeBearingDeg(*a, *b) > 180.0};
}

std::string DutyWords(const Duty& d) {
  return Sentence("%s duty to %s from t=%.0f s", RoleName(d.role), d.contact.c_str(), d.t_from_s);
}

// Whether `who`'s action at `act` was one Rule 17(a)(ii) or (b) allowed
// toward a third vessel it stood on for (a StandOnPeer in force then): the
// range and predicted CPA to that vessel at the action, and whether that
// vessel had visibly acted by then (GiveWayActionVisibleDeg), under the one
// test StandOnActionAllowed. Its words, or empty.
std::string LicensedTowardPeer(const Track& who, const StandOnAction& act,
                               const std::vector<StandOnPeer>& peers, const EvalConfig& c,
                               SharedEvaluation* shared) {
  for (const StandOnPeer& p : peers) {
    if (p.track == nullptr || act.t_s < p.t_from_s || act.t_s >= p.t_to_s) continue;
    const auto a = who.At(act.t_s), b = p.track->At(act.t_s);
    if (!a || !b) continue;
    const double range_m = (b->pos_m - a->pos_m).norm();
    const double predicted_m = PredictCpa(*a, *b).r_m;
    const ManeuverSummary& m =
        Measured(shared, *p.track, who, p.t_from_s, act.t_s, GiveWayActionVisibleDeg(c), c);
    const bool acted = m.t_maneuver_s && *m.t_maneuver_s < act.t_s;
    const StandOnLicence l = StandOnActionAllowed(range_m, predicted_m, acted, c);
    if (l == StandOnLicence::kNone) continue;
    return Sentence("a Rule 17(%s) action toward %s at t=%.0f s (%.0f m, predicted CPA %.0f m)",
                    l == StandOnLicence::kInExtremis ? "b" : "a)(ii", p.track->info().id.c_str(),
                    act.t_s, range_m, predicted_m);
  }
  return "";
}

// Hindrance (Alg. 4 line 6, Alg. 15 "forcing an in extremis maneuver"): the
// stand-on contact's evasive action is charged to the give-way vessel only
// when it was forced: in extremis by the same test that compensates the
// stand-on vessel (StandOnActionAllowed, rules.h) and not explained by a duty of the
// contact toward a third vessel at that time (docs/scoring.md).
void FindHindrance(const Track& own, const Track& contact, const EncounterResult& r,
                   const std::vector<Duty>& contact_duties,
                   const std::vector<StandOnPeer>& contact_peers, const EvalConfig& c,
                   SharedEvaluation* shared, EncounterFacts* f) {
  const ManeuverSummary& mc =
      Measured(shared, contact, own, r.t_entry_s, std::max(r.t_cpa_s, r.t_entry_s),
               c.maneuver.stand_on_min_turn_deg, c);
  if (mc.stationary) return;
  const std::optional<StandOnAction> act = StandOnActionOf(contact, own, mc);
  if (!act) return;
  // Whether this vessel had acted, by what the stand-on vessel can see
  // (GiveWayActionVisibleDeg), over the window FindStandOnAction uses.
  const ManeuverSummary& mo =
      Measured(shared, own, contact, r.t_entry_s, std::max(r.t_cpa_s, r.t_entry_s),
               GiveWayActionVisibleDeg(c), c);
  const bool acted_before = mo.t_maneuver_s && *mo.t_maneuver_s < act->t_s;
  const StandOnLicence licence =
      StandOnActionAllowed(act->range_m, act->predicted_cpa_m, acted_before, c);
  if (licence == StandOnLicence::kNone) {
    f->no_hindrance_why = Sentence(
        "the stand-on vessel maneuvered at t=%.0f s, %.0f m, predicted CPA %.0f m: not forced "
        "(in extremis is within %.0f m with predicted CPA < R_min %.0f m; within %.0f m if the "
        "give-way vessel has not maneuvered), so no hindrance is charged",
        act->t_s, act->range_m, act->predicted_cpa_m, c.stand_on.in_extremis_range_m,
        c.ranges_m.minimum, c.stand_on.may_act_range_m);
    return;
  }
  if (const Duty* d = DutyAt(contact_duties, act->t_s)) {
    f->no_hindrance_why = Sentence(
        "the stand-on vessel maneuvered at t=%.0f s, %.0f m, while it had a %s: no hindrance "
        "is charged",
        act->t_s, act->range_m, DutyWords(*d).c_str());
    return;
  }
  if (const std::string why = LicensedTowardPeer(contact, *act, contact_peers, c, shared);
      !why.empty()) {
    f->no_hindrance_why = Sentence(
        "the stand-on vessel maneuvered at t=%.0f s, %.0f m, in %s: no hindrance is charged",
        act->t_s, act->range_m, why.c_str());
    return;
  }
  f->hindrance_t_s = act->t_s;
  f->hindrance_range_m = act->range_m;
  f->hindrance_predicted_cpa_m = act->predicted_cpa_m;
  f->hindrance_licence = licence;
}

// Rule 17(a)(ii)/(b) is judged where the stand-on vessel took its evasive
// action (StandOnActionOf), with whether the give-way contact had maneuvered
// by then (measured as its own perspective measures it); a duty toward a
// third vessel in force then compensates the maneuver (Alg. 9 line 6).
void FindStandOnAction(const Track& own, const Track& contact, const EncounterResult& r,
                       const std::vector<Duty>& own_duties,
                       const std::vector<StandOnPeer>& own_peers, const EvalConfig& c,
                       SharedEvaluation* shared, EncounterFacts* f) {
  const std::optional<StandOnAction> act = StandOnActionOf(own, contact, r.maneuver);
  if (!act) return;
  const ManeuverSummary& mc =
      Measured(shared, contact, own, r.t_entry_s, std::max(r.t_cpa_s, r.t_entry_s),
               GiveWayActionVisibleDeg(c), c);
  f->give_way_maneuvered_before_action = mc.t_maneuver_s && *mc.t_maneuver_s < act->t_s;
  f->evasive_range_m = act->range_m;
  f->predicted_cpa_at_maneuver_m = act->predicted_cpa_m;
  f->contact_to_port_at_maneuver = act->other_to_port;
  if (const Duty* d = DutyAt(own_duties, act->t_s)) {
    f->other_obligation = DutyWords(*d);
  } else if (StandOnActionAllowed(act->range_m, act->predicted_cpa_m,
                                  f->give_way_maneuvered_before_action,
                                  c) == StandOnLicence::kNone) {
    // Not allowed toward this contact; perhaps toward another it stood on for.
    f->other_obligation = LicensedTowardPeer(own, *act, own_peers, c, shared);
  }
}

// A speed limit that falls from v0_mps at t0_s at a_mps2 down to floor_mps
// (the fastest a vessel can hold at Rule 19's deceleration), then stays.
struct SlowingLimit {
  double t0_s, v0_mps, floor_mps, a_mps2;
  double At(double t) const { return std::max(floor_mps, v0_mps - a_mps2 * (t - t0_s)); }
};

// The point of `own` over [t0, t1] (its samples and the interpolated ends)
// whose speed most exceeds `limit` by `frac` (the penalty fraction of the
// excess). A speed is the larger of the one reported through the water and
// the mean its positions imply over the last kImpliedSpeedBaselineS (or
// more): a self-reported track cannot hide its motion behind a low speed,
// and in a current the ground speed counts when higher (she closes as
// fast). The baseline keeps position noise (rounding, GPS) out of it; it
// reaches back no earlier than `earliest_s` (the encounter's detection: the
// engine may have dropped older samples, and the result must not depend on
// that).
constexpr double kImpliedSpeedBaselineS = 30.0;
template <typename Frac>
Rule19Speed WorstExcess(const Track& own, double earliest_s, double t0, double t1,
                        const SlowingLimit& limit, Frac frac) {
  Rule19Speed worst;
  double worst_frac = -1.0;
  const double from = std::max(earliest_s, t0 - kImpliedSpeedBaselineS);
  TrackCursor at(own, from);
  const SampleTimes times(own, from, t1);
  std::vector<State> seen;  // the points so far, for the implied speed
  std::size_t base = 0;     // the latest of them at least a baseline back
  for (std::size_t k = 0; k < times.size(); ++k) {
    const auto s = at.At(times[k]);
    if (!s) continue;
    seen.push_back(*s);
    while (base + 1 < seen.size() && s->t_s - seen[base + 1].t_s >= kImpliedSpeedBaselineS) ++base;
    if (s->t_s < t0) continue;
    double v = s->speed_mps;
    if (s->t_s - seen[base].t_s >= kImpliedSpeedBaselineS)
      v = std::max(v, (s->pos_m - seen[base].pos_m).norm() / (s->t_s - seen[base].t_s));
    const double lim = limit.At(s->t_s), f = frac(v, lim);
    if (f > worst_frac) {
      worst_frac = f;
      worst = {s->t_s, v, lim};
    }
  }
  return worst;
}

// The speed for the visibility (Rule 19(b), Rule 6(a)(i)): from rule entry
// to CPA against a limit that falls from the speed at detection at
// stop_decel_mps2 to the safe speed.
Rule19Speed SafeSpeedExcess(const Track& own, const EncounterResult& r, const EvalConfig& c) {
  const RestrictedVisibilityConfig& rv = c.restricted_visibility;
  const double safe = rv.SafeSpeedMps(), ratio = rv.safe_speed_full_at_ratio;
  const double t1 = std::max(r.t_cpa_s, r.t_entry_s);
  const auto sd = own.At(r.t_detect_s);
  const SlowingLimit limit{r.t_detect_s, sd ? sd->speed_mps : r.maneuver.v0_mps, safe,
                           rv.stop_decel_mps2};
  return WorstExcess(own, r.t_detect_s, r.t_entry_s, t1, limit, [&](double s, double lim) {
    return Rule19SafeSpeedFraction(s, lim, safe, ratio);
  });
}

// Rule 19(d): the largest turn to port for a contact forward of the beam
// (not being overtaken by own), and the largest toward a contact abeam or
// abaft, each by the contact's bearing when the turn began. Only turns made
// while a close-quarters situation was developing (closing, predicted CPA
// below R_pref, when the turn began or when it ended) are avoiding action; a
// turn back to the route once clear is not (docs/scoring.md 8.9).
void FindRule19Turns(const Track& own, const Track& contact, const EncounterResult& r,
                     const EvalConfig& c, Rule19Facts* v) {
  auto keep = [](std::optional<Rule19Turn>* slot, const Rule19Turn& t) {
    if (!*slot || std::abs(t.change_deg) > std::abs((*slot)->change_deg)) *slot = t;
  };
  auto close_quarters = [&](const std::optional<State>& a, const std::optional<State>& b) {
    return a && b && RangeRate(*a, *b) < 0.0 && PredictCpa(*a, *b).r_m < c.ranges_m.preferred;
  };
  for (const Turn& turn : r.maneuver.turns) {
    if (std::abs(turn.change_deg) < c.maneuver.turn_min_step_deg) continue;
    const auto so = own.At(turn.t_start_s), sc = contact.At(turn.t_start_s);
    if (!so || !sc) continue;
    if (!close_quarters(so, sc) && !close_quarters(own.At(turn.t_end_s), contact.At(turn.t_end_s)))
      continue;
    const Pose p = PoseOf(*so, *sc);
    const double bearing = common::Wrap180(p.beta_deg);
    const Rule19Turn t{turn.t_start_s, turn.change_deg, bearing, (sc->pos_m - so->pos_m).norm()};
    const bool forward = std::abs(bearing) < 90.0;
    // Rule 13(b): own overtakes her, coming up from more than 22.5 deg
    // abaft her beam (own's bearing from her bow beyond 112.5 deg).
    const bool overtaking = std::abs(common::Wrap180(p.alpha_deg)) > 112.5;
    if (forward && turn.change_deg < 0.0 && !overtaking) keep(&v->port_turn_forward, t);
    // Dead astern (within 0.5 deg) neither turn is toward her.
    if (!forward && std::abs(bearing) < 179.5 && (turn.change_deg > 0.0) == (bearing > 0.0))
      keep(&v->turn_toward_abaft, t);
  }
}

// Rule 19(e): the first time own had to reduce to bare steerage way, and
// the speed judged against it from then to CPA.
void FindRule19Steerage(const Track& own, const Track& contact, const EncounterResult& r,
                        const EvalConfig& c, Rule19Facts* v) {
  const RestrictedVisibilityConfig& rv = c.restricted_visibility;
  const double t0 = r.t_entry_s, t1 = std::max(r.t_cpa_s, r.t_entry_s);
  const double audible = FogSignalAudibleRangeM(contact.info().length_m);
  std::optional<double> t_audible;
  TrackCursor own_at(own, t0), contact_at(contact, t0);
  const SampleTimes times(own, t0, t1);
  for (std::size_t k = 0; k < times.size() && !v->steerage_t_s; ++k) {
    const double t = times[k];
    const auto so = own_at.At(t), sc = contact_at.At(t);
    if (!so || !sc) continue;
    const double range = (sc->pos_m - so->pos_m).norm();
    if (range <= audible && !t_audible) t_audible = t;
    if (std::abs(common::Wrap180(PoseOf(*so, *sc).beta_deg)) >= 90.0) continue;
    const double predicted = PredictCpa(*so, *sc).r_m;
    // Heard: within audible range for one signal interval (Rule 35).
    const bool heard =
        t_audible && t >= *t_audible + rv.fog_signal_interval_s && predicted < c.ranges_m.preferred;
    const bool close = range <= c.ranges_m.preferred && predicted < c.ranges_m.minimum;
    if (!heard && !close) continue;
    v->steerage_t_s = t;
    v->steerage_why =
        heard ? Sentence(
                    "heard the fog signal of a vessel forward of the beam (audible to %.0f m) "
                    "with a close-quarters situation predicted (CPA %.0f m < R_pref)",
                    audible, predicted)
              : Sentence(
                    "close quarters with a vessel forward of the beam not avoided (predicted "
                    "CPA %.0f m < R_min)",
                    predicted);
    v->steerage_range_m = range;
    v->steerage_v0_mps = so->speed_mps;
  }
  if (!v->steerage_t_s) return;
  const double v0 = v->steerage_v0_mps, bare = rv.bare_steerage_mps;
  const SlowingLimit limit{*v->steerage_t_s, v0, bare, rv.stop_decel_mps2};
  v->steerage =
      WorstExcess(own, r.t_detect_s, *v->steerage_t_s, t1, limit,
                  [&](double s, double lim) { return Rule19SteerageFraction(v0, s, lim, bare); });
}

// Rule 19 (Role::kRestrictedVisibility): the facts of Rule19Facts. The safe
// speed is judged from rule entry to CPA against a limit that falls from the
// speed at detection at stop_decel_mps2 to the safe speed.
void FollowRestrictedVisibility(const Track& own, const Track& contact, const EncounterResult& r,
                                const EvalConfig& c, EncounterFacts* f) {
  Rule19Facts& v = f->rule19;
  v.visibility_m = c.restricted_visibility.visibility_m;
  v.safe_speed_mps = c.restricted_visibility.SafeSpeedMps();
  v.speed = SafeSpeedExcess(own, r, c);
  FindRule19Turns(own, contact, r, c, &v);
  FindRule19Steerage(own, contact, r, c, &v);
}

// Rule 8(a): own's first action, the start of her first listed turn or of
// her first detectable change of speed, with the range and the predicted
// time to CPA then.
void FindFirstAction(const Track& own, const Track& contact, const EncounterResult& r,
                     const EvalConfig& c, ConductFacts* f) {
  const ManeuverSummary& m = r.maneuver;
  std::optional<double> t;
  if (!m.turns.empty()) t = m.turns.front().t_start_s;
  // The first change of speed, on its own: a heading trim below the listed
  // turn step may have been the summary's first detectable change. None to
  // seek when the speed stayed within the detectable change of v0.
  const double tol = c.maneuver.min_speed_change_mps;
  const bool speed_changed = m.v_max_mps - m.v0_mps > tol || m.v0_mps - m.v_min_mps > tol;
  const double t1 = speed_changed ? std::max(r.t_cpa_s, r.t_entry_s) : r.t_entry_s;
  TrackCursor own_at(own, r.t_entry_s);
  const SampleTimes times(own, r.t_entry_s, t1);
  for (std::size_t k = 0; k < times.size() && (!t || times[k] < *t); ++k) {
    const auto so = own_at.At(times[k]);
    if (speed_changed && so && std::abs(so->speed_mps - m.v0_mps) > tol) {
      t = times[k];
      break;
    }
  }
  if (!t) return;
  const auto so = own.At(*t), sc = contact.At(*t);
  if (!so || !sc) return;
  f->action_t_s = *t;
  f->action_range_m = (sc->pos_m - so->pos_m).norm();
  f->action_time_to_cpa_s = std::max(0.0, PredictCpa(*so, *sc).t_s - *t);
}

// Rule 8(d): the turn back toward the contact (against own's deviation),
// begun after her first action while still closing, that lowered the
// predicted CPA the most (by more than 2 % of R_pref: not noise) to below
// conduct.turn_back_margin_m.
void FindTurnBack(const Track& own, const Track& contact, const EncounterResult& r,
                  const EvalConfig& c, ConductFacts* f) {
  const ManeuverSummary& m = r.maneuver;
  if (!f->action_t_s || std::abs(m.max_deviation_deg) < c.maneuver.turn_min_step_deg) return;
  const double tol = 0.02 * c.ranges_m.preferred;
  const double margin = c.conduct.TurnBackMarginM(c.ranges_m.preferred);
  for (const Turn& turn : m.turns) {
    if (turn.t_start_s <= *f->action_t_s || turn.t_start_s >= r.t_cpa_s) continue;
    if ((turn.change_deg > 0.0) == (m.max_deviation_deg > 0.0)) continue;
    const auto a0 = own.At(turn.t_start_s), b0 = contact.At(turn.t_start_s);
    const auto a1 = own.At(turn.t_end_s), b1 = contact.At(turn.t_end_s);
    if (!a0 || !b0 || !a1 || !b1 || RangeRate(*a0, *b0) >= 0.0) continue;
    const double before = PredictCpa(*a0, *b0).r_m, after = PredictCpa(*a1, *b1).r_m;
    if (after >= before - tol || after >= margin) continue;
    if (f->turn_back && before - after <= f->turn_back->cpa_before_m - f->turn_back->cpa_after_m)
      continue;
    f->turn_back =
        TurnBack{turn.t_start_s, turn.change_deg, (b0->pos_m - a0->pos_m).norm(), before, after};
  }
}

// Rule 8(e): the first time close quarters were not avoided (within R_min,
// closing, predicted CPA below R_nm), and own's least speed from then to CPA
// (the slow-down is judged from her speed at rule entry, f->slacken_v0_mps:
// slowing early counts).
void FindSlackening(const Track& own, const Track& contact, const EncounterResult& r,
                    const EvalConfig& c, ConductFacts* f) {
  if (r.r_cpa_m >= c.ranges_m.minimum) return;  // passed at a safe distance: not needed
  const double t1 = std::max(r.t_cpa_s, r.t_entry_s);
  TrackCursor own_at(own, r.t_entry_s), contact_at(contact, r.t_entry_s);
  const SampleTimes times(own, r.t_entry_s, t1);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const auto so = own_at.At(times[k]), sc = contact_at.At(times[k]);
    if (!so || !sc) continue;
    if (f->slacken_t_s) {
      f->slacken_v_min_mps = std::min(f->slacken_v_min_mps, so->speed_mps);
      continue;
    }
    const double range = (sc->pos_m - so->pos_m).norm();
    if (range > c.ranges_m.minimum || RangeRate(*so, *sc) >= 0.0 ||
        PredictCpa(*so, *sc).r_m >= c.ranges_m.near_miss)
      continue;
    f->slacken_t_s = times[k];
    f->slacken_range_m = range;
    f->slacken_v_min_mps = so->speed_mps;
  }
}

// Rule 6(a)(ii): from the first time at least dense_traffic_vessels were
// within R_detect of own at once (this contact and own's other encounters),
// her speed against a limit falling from then to dense_traffic_speed_mps.
void FindDenseTraffic(const Track& own, const EncounterResult& r, const std::vector<Duty>& traffic,
                      const EvalConfig& c, ConductFacts* f) {
  const ConductConfig& d = c.conduct;
  if (d.dense_traffic_speed_mps <= 0.0) return;
  const double t1 = std::max(r.t_cpa_s, r.t_entry_s);
  TrackCursor own_at(own, r.t_entry_s);
  const SampleTimes times(own, r.t_entry_s, t1);
  for (std::size_t k = 0; k < times.size(); ++k) {
    int n = 1;
    for (const Duty& other : traffic) n += other.t_from_s <= times[k] && times[k] < other.t_to_s;
    if (n < d.dense_traffic_vessels || f->dense_t_s) continue;
    const auto so = own_at.At(times[k]);
    if (!so) continue;
    f->dense_t_s = times[k];
    f->dense_vessels = n;
    const SlowingLimit limit{times[k], so->speed_mps, d.dense_traffic_speed_mps,
                             c.restricted_visibility.stop_decel_mps2};
    const double safe = d.dense_traffic_speed_mps,
                 ratio = c.restricted_visibility.safe_speed_full_at_ratio;
    f->traffic_speed = WorstExcess(
        own, r.t_detect_s, times[k], t1, limit,
        [&](double s, double lim) { return Rule19SafeSpeedFraction(s, lim, safe, ratio); });
  }
}

// Rules 6 and 8 (conduct.h): the facts of ConductFacts for the perspective `r`.
ConductFacts ConductOf(const Track& own, const Track& contact, const EncounterResult& r,
                       const std::vector<Duty>& traffic, bool maneuver_not_required,
                       const EvalConfig& c) {
  ConductFacts f;
  f.role = r.role;
  if (r.role == Role::kNone) return f;
  const ManeuverSummary& m = r.maneuver;
  f.must_act = MustAct(r.role);
  f.stationary = m.stationary;
  f.predicted_cpa0_m = r.predicted_r_cpa0_m;
  f.r_cpa_m = r.r_cpa_m;
  f.maneuver_not_required = maneuver_not_required;
  // The largest single turn in the direction of the deviation (a turn back
  // is no avoiding action).
  f.largest_turn_deg = std::abs(JudgedTurnDeg(m, /*series_by_largest_turn=*/true));
  f.deviation_deg = m.max_deviation_deg;
  f.turns = m.turns.size();
  f.v0_mps = m.v0_mps;
  f.v_min_mps = m.v_min_mps;
  FindFirstAction(own, contact, r, c, &f);
  // A turn back after an action that was not required is no fault: her
  // course at rule entry was clear (Sect. 4.4).
  if (!maneuver_not_required) FindTurnBack(own, contact, r, c, &f);
  // Rule 19 has its own (b) and (e) (category VII): not charged twice.
  if (r.role != Role::kRestrictedVisibility) {
    f.slacken_v0_mps = m.v0_mps;
    if (!m.stationary) FindSlackening(own, contact, r, c, &f);
    // A stand-on vessel keeps her speed (Rule 17(a)(i)): Rule 6 is not
    // held against her while she stands on.
    if (c.restricted_visibility.visibility_m > 0.0 && !IsStandOn(r.role)) {
      f.visibility_m = c.restricted_visibility.visibility_m;
      f.safe_speed_mps = c.restricted_visibility.SafeSpeedMps();
      f.visibility_speed = SafeSpeedExcess(own, r, c);
    }
  }
  if (!IsStandOn(r.role)) FindDenseTraffic(own, r, traffic, c, &f);
  return f;
}

// The overtaking vessel's track relative to the overtaken one (Alg. 12):
// where it crossed the overtaken bow, and when it became a crossing (Rule 13(d)).
void FollowOvertaking(const Track& own, const Track& contact, const EncounterWindow& w,
                      const EncounterResult& r, const EvalConfig& c, EncounterFacts* f) {
  bool have_prev = false;
  double prev_alpha = 0.0;
  TrackCursor own_at(own, r.t_entry_s), contact_at(contact, r.t_entry_s);
  const SampleTimes times(own, r.t_entry_s, w.t_end_s);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    const auto a = own_at.At(t), b = contact_at.At(t);
    if (!a || !b) {
      have_prev = false;
      continue;
    }
    const double alpha = ContactAngleDeg(*a, *b);  // own's bearing from the overtaken bow
    const double range = (b->pos_m - a->pos_m).norm();
    // Crossing the overtaken bow: alpha changes sign through 0 (not through 180).
    if (have_prev && std::abs(prev_alpha) < 90.0 && std::abs(alpha) < 90.0 &&
        std::signbit(prev_alpha) != std::signbit(alpha)) {
      f->bow_cross_range_m = std::min(f->bow_cross_range_m.value_or(range), range);
    }
    prev_alpha = alpha;
    have_prev = true;
    // Rule 13(d): ahead of the overtaken beam sector, still closing, risk remains.
    if (!f->became_crossing_t_s && t <= r.t_cpa_s && std::abs(alpha) < 67.5 &&
        RangeRate(*a, *b) < -0.1 && PredictCpa(*a, *b).r_m < c.ranges_m.minimum) {
      f->became_crossing_t_s = t;
    }
  }
}

// The facts the rule algorithms (rules.h) judge, for the perspective `r`.
EncounterFacts FactsOf(const EncounterResult& r) {
  EncounterFacts f;
  f.role = r.role;
  f.own_kind = r.kinds.own;
  f.contact_kind = r.kinds.contact;
  f.r_detect_m = r.r_entry_m;  // Alg. 5: range when the risk was first assessed
  f.pose0 = r.pose0;
  f.r_cpa_m = r.r_cpa_m;
  f.t_cpa_s = r.t_cpa_s;
  f.pose_cpa = r.pose_cpa;
  f.safety = r.safety;
  f.predicted_cpa0_m = r.predicted_r_cpa0_m;
  f.own = r.maneuver;
  return f;
}

// Notes that explain the result. `so`, `sc`: the states when the role was
// assessed, from which the maneuver is also measured
// (r.maneuver.stationary == IsStationary(so, c)).
void AddNotes(const EncounterWindow& w, const State& so, const State& sc, const EvalConfig& c,
              EncounterResult* r) {
  if (!w.complete)
    r->notes.push_back("encounter truncated (" + w.end_reason +
                       ") before it opened beyond R_detect");
  if (w.end_reason == "risk of collision began")
    r->notes.push_back(Sentence(
        "an approach without risk of collision (closest %.0f m at t=%.1f s), ended at t=%.1f s "
        "where the pair closed again with a risk: that meeting follows as meeting %d",
        r->r_cpa_m, r->t_cpa_s, w.t_end_s, w.meeting + 1));
  if (r->t_entry_s > w.t_detect_s)
    r->notes.push_back(Sentence("no risk of collision at detection; rule entry at t=%.1f s, %.0f m",
                                r->t_entry_s, r->r_entry_m));
  if (r->r_detect_m < c.ranges_m.detect - 1.0)
    r->notes.push_back(Sentence("already inside R_detect (%.0f m) when first observed at %.0f m",
                                c.ranges_m.detect, r->r_detect_m));
  // (Under Rule 18 a stationary privileged vessel still has a role, 8.8;
  // under Rule 19 a stopped vessel in fog, 8.9.)
  const char* rule =
      r->role == Role::kNone ? "no rule, no maneuver penalties"
      : r->role == Role::kRestrictedVisibility
          ? "Rule 19 still applies: no delay or non-apparent penalty, but Rule 19(b), (d) and "
            "(e) once under way"
          : "rule still applies (Rule 18), no maneuver penalties";
  if (IsStationary(so, c))
    r->notes.push_back(
        Sentence("stationary (%.2f m/s <= %.2f m/s) when assessed: heading "
                 "meaningless, %s",
                 GroundSpeedMps(so), c.encounter.stationary_speed_mps, rule));
  else if (IsStationary(sc, c))
    r->notes.push_back(Sentence("contact stationary (%.2f m/s <= %.2f m/s) when assessed: %s",
                                GroundSpeedMps(sc), c.encounter.stationary_speed_mps, rule));
  if (r->maneuver.turns.size() > 1)
    r->notes.push_back(
        Sentence("series of %zu turns before CPA (Rule 8 asks for one readily apparent maneuver)",
                 r->maneuver.turns.size()));
}

// The measured series (heading, speed, range), decimated to at most about
// kSeriesPoints points, for -vv reports.
constexpr std::size_t kSeriesPoints = 60;
void FillSeries(const Track& own, const Track& contact, const EncounterWindow& w,
                EncounterResult* r) {
  const SampleTimes ts(own, w.t_detect_s, r->t_cpa_s);
  const std::size_t stride = std::max<std::size_t>(1, ts.size() / kSeriesPoints);
  r->series.reserve((ts.size() + stride - 1) / stride);
  TrackCursor own_at(own, w.t_detect_s), contact_at(contact, w.t_detect_s);
  for (std::size_t i = 0; i < ts.size(); i += stride) {
    const auto a = own_at.At(ts[i]), b = contact_at.At(ts[i]);
    if (a && b)
      r->series.push_back({ts[i], a->heading_deg, a->speed_mps, (b->pos_m - a->pos_m).norm()});
  }
}

// The sample intervals of the encounter (EncounterResult::max_gap_s,
// cpa_interpolated, cpa_estimate). The tracks' own limit (the engine's) is
// the bridging limit; encounter.max_gap_s is what exact input splits at.
void MarkGaps(const Track& own, const Track& contact, const EncounterWindow& w, const EvalConfig& c,
              EncounterResult* r) {
  const double t1 = std::max(w.t_end_s, r->t_cpa_s);
  r->max_gap_s =
      std::max(own.LongestInterval(w.t_detect_s, t1), contact.LongestInterval(w.t_detect_s, t1));
  const double at_cpa = std::max(own.IntervalAt(r->t_cpa_s), contact.IntervalAt(r->t_cpa_s));
  r->cpa_interpolated = at_cpa > c.encounter.max_gap_s;
  r->cpa_estimate = at_cpa > std::max(own.max_gap_s(), contact.max_gap_s());
}

// The explanation of a CPA inside a gap: which vessel was silent, for how
// long, and what that makes of r_cpa.
void AddGapNotes(const Track& own, const Track& contact, const EvalConfig& c, EncounterResult* r) {
  if (!r->cpa_interpolated) return;
  const double g_own = own.IntervalAt(r->t_cpa_s), g_contact = contact.IntervalAt(r->t_cpa_s);
  const Track& silent = g_own >= g_contact ? own : contact;
  const double gap = std::max(g_own, g_contact);
  const auto i = silent.IndexAtOrBefore(r->t_cpa_s);
  const double from = i ? silent[*i].t_s : r->t_cpa_s;
  if (r->cpa_estimate) {
    r->notes.push_back(Sentence(
        "CPA estimate: %s sent no report for %.0f s (t=%.1f-%.1f s), beyond the bridging limit of "
        "%.0f s; the closest approach %.0f m at t=%.1f s assumes both vessels moved in straight "
        "lines across that gap and may be wrong",
        silent.info().id.c_str(), gap, from, from + gap, silent.max_gap_s(), r->r_cpa_m,
        r->t_cpa_s));
  } else {
    r->notes.push_back(Sentence(
        "CPA interpolated: %s sent no report for %.0f s (t=%.1f-%.1f s, longer than "
        "encounter.max_gap_s = %.0f s, bridged up to %.0f s); the closest approach %.0f m at "
        "t=%.1f s lies inside that gap, on the straight line between the reports",
        silent.info().id.c_str(), gap, from, from + gap, c.encounter.max_gap_s, silent.max_gap_s(),
        r->r_cpa_m, r->t_cpa_s));
  }
}

}  // namespace

EncounterResult EvaluatePerspective(const Track& own, const Track& contact,
                                    const EncounterWindow& w, const OtherDuties& duties,
                                    const EvalConfig& c, SharedEvaluation* shared) {
  SharedEvaluation local;
  if (shared == nullptr) shared = &local;
  EncounterResult r;
  r.vessel = own.info().id;
  r.contact = contact.info().id;
  r.meeting = w.meeting;
  r.t_detect_s = w.t_detect_s;
  r.t_end_s = w.t_end_s;
  r.complete = w.complete;
  const State sd = *own.At(w.t_detect_s), cd = *contact.At(w.t_detect_s);
  r.r_detect_m = (cd.pos_m - sd.pos_m).norm();
  double t_ref = std::isnan(w.t_entry_s) ? w.t_detect_s : w.t_entry_s;
  if (!own.At(t_ref) || !contact.At(t_ref)) t_ref = w.t_detect_s;
  const State so = *own.At(t_ref), sc = *contact.At(t_ref);
  r.t_entry_s = t_ref;
  r.r_entry_m = (sc.pos_m - so.pos_m).norm();
  r.pose0 = PoseOf(so, sc);
  // RoleAtDetection on the states at t_ref already at hand.
  r.kinds = {own.KindAt(t_ref), contact.KindAt(t_ref)};
  r.role = RoleFromStates(so, sc, c, &r.predicted_r_cpa0_m, r.kinds);
  r.rule = RuleOfRole(r.role, r.kinds);

  // The encounter judged is the one from rule entry on: its CPA is the closest
  // approach after the risk of collision began (never before it).
  // Past a gap beyond the tracks' limit (t_cpa_until_s), both vessels are
  // taken to move linearly across it: an estimate (docs/scoring.md, "AIS gaps").
  const bool across = !std::isnan(w.t_cpa_until_s) && w.t_cpa_until_s > w.t_end_s;
  const double inf = std::numeric_limits<double>::infinity();
  if (!shared->have_cpa) {
    // Symmetric in own and contact.
    shared->cpa = across ? ActualCpa(own, contact, t_ref, w.t_cpa_until_s, inf)
                         : ActualCpa(own, contact, t_ref, w.t_end_s);
    shared->have_cpa = true;
  }
  const Cpa cpa = shared->cpa.value_or(Cpa{t_ref, r.r_entry_m});
  r.t_cpa_s = cpa.t_s;
  r.r_cpa_m = cpa.r_m;
  const State oc = own.At(cpa.t_s, across ? inf : own.max_gap_s()).value_or(so),
              cc = contact.At(cpa.t_s, across ? inf : contact.max_gap_s()).value_or(sc);
  MarkGaps(own, contact, w, c, &r);
  r.pose_cpa = PoseOf(oc, cc);
  r.safety = SafetyScore(r.r_cpa_m, r.pose_cpa, c.safety, c.ranges_m);

  const double md =
      IsStandOn(r.role) ? c.maneuver.stand_on_min_turn_deg : c.maneuver.give_way_min_turn_deg;
  r.maneuver = Measured(shared, own, contact, t_ref, std::max(r.t_cpa_s, t_ref), md, c);

  EncounterFacts f = FactsOf(r);
  if (IsGiveWay(r.role))
    FindHindrance(own, contact, r, duties.contact, duties.contact_stand_on, c, shared, &f);
  if (IsStandOn(r.role))
    FindStandOnAction(own, contact, r, duties.own, duties.own_stand_on, c, shared, &f);
  if (r.role == Role::kOvertaking) FollowOvertaking(own, contact, w, r, c, &f);
  if (r.role == Role::kRestrictedVisibility) FollowRestrictedVisibility(own, contact, r, c, &f);

  const RuleScore score = ScoreRule(f, c);
  r.compliance_pct = score.compliance_pct;
  r.penalties = score.penalties;
  RuleScore conduct =
      ScoreConduct(ConductOf(own, contact, r, duties.own_traffic, ManeuverNotRequired(f, c), c), c);
  r.conduct_pct = conduct.compliance_pct;
  r.conduct_penalties = std::move(conduct.penalties);
  AddNotes(w, so, sc, c, &r);
  AddGapNotes(own, contact, c, &r);
  if (shared->series) FillSeries(own, contact, w, &r);
  return r;
}

}  // namespace roadtest::evaluator
