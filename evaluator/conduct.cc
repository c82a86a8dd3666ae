#include "evaluator/conduct.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/number_format.h"

namespace roadtest::evaluator {
namespace {

const char* Side(double signed_deg) { return signed_deg >= 0.0 ? "starboard" : "port"; }

// The slow-down as a percentage of the speed at rule entry.
double SlowdownPct(double v0_mps, double v_min_mps) {
  return v0_mps > 0.0 ? 100.0 * (v0_mps - v_min_mps) / v0_mps : 0.0;
}

// Rule 8(a): positive action in ample time.
void PenalizeLateAction(const ConductFacts& f, const EvalConfig& c, RunningScore* s) {
  const ConductConfig& d = c.conduct;
  const double ample = d.AmpleRangeM(c.ranges_m.detect, c.ranges_m.preferred);
  const std::string time_words =
      d.ample_time_s > 0.0
          ? Sentence(" or %s s to CPA", common::FormatNumber(d.ample_time_s).c_str())
          : std::string();
  if (!f.action_t_s) {
    s->Factor("late-action-8a", d.late_penalty_pct / 100.0,
              Sentence("Rule 8(a): no action before CPA (a maneuver was required; ample time is "
                       "%.0f m%s): penalty %.1f %%",
                       ample, time_words.c_str(), d.late_penalty_pct));
    return;
  }
  const double frac = LateActionFraction(f.action_range_m, f.action_time_to_cpa_s, ample,
                                         d.ample_time_s, c.ranges_m.minimum);
  if (frac <= 0.0) return;
  s->Factor("late-action-8a", d.late_penalty_pct / 100.0 * frac,
            Sentence("Rule 8(a): first action at t=%.0f s, %.0f m and %.0f s before the predicted "
                     "CPA; in ample time is at %.0f m%s, full penalty at R_min %.0f m: penalty "
                     "%.1f %%",
                     *f.action_t_s, f.action_range_m, f.action_time_to_cpa_s, ample,
                     time_words.c_str(), c.ranges_m.minimum, d.late_penalty_pct * frac));
}

// Rule 8(b) and (c): one alteration large enough to be readily apparent, not
// a succession of small ones; with sea room, course alone rather than speed.
void PenalizeNonApparent(const ConductFacts& f, const EvalConfig& c, RunningScore* s) {
  const ConductConfig& d = c.conduct;
  const ManeuverConfig& m = c.maneuver;
  const double slow_pct = SlowdownPct(f.v0_mps, f.v_min_mps);
  const bool turn_apparent = f.largest_turn_deg >= m.apparent_turn_deg;
  const bool speed_apparent = slow_pct >= m.apparent_slowdown_pct;
  if (turn_apparent) return;
  if (speed_apparent) {
    if (d.sea_room && d.course_alone_penalty_pct > 0.0)
      s->Factor("course-alone-8c", d.course_alone_penalty_pct / 100.0,
                Sentence("Rule 8(c): slowed from %.2f to %.2f m/s (%.0f %%) but altered course "
                         "by at most %.1f deg in one turn; with sea room an alteration of course "
                         "alone (%.0f deg) may be the most effective action: penalty %.1f %%",
                         f.v0_mps, f.v_min_mps, slow_pct, f.largest_turn_deg, m.apparent_turn_deg,
                         d.course_alone_penalty_pct));
    return;
  }
  // Alg. 6-8: the action may be made apparent by course or by speed; the
  // nearer of the two to apparent decides (Alg. 7's and Alg. 8's fractions
  // at a maximum of 100 %).
  const double ramp =
      std::min(NonApparentTurnPenalty(f.largest_turn_deg, m.apparent_turn_deg,
                                      m.give_way_min_turn_deg, 100.0, c.give_way.turn_shape),
               NonApparentSpeedPenalty(f.v0_mps, f.v_min_mps, m.apparent_slowdown_pct, 100.0));
  if (f.turns >= 2 && std::abs(f.deviation_deg) >= m.apparent_turn_deg) {
    s->Factor(
        "small-alterations-8b", d.succession_penalty_pct / 100.0 * ramp,
        Sentence("Rule 8(b): a succession of %zu small alterations (the largest %.1f deg) "
                 "took the course %.1f deg to %s; one alteration of %.0f deg is readily "
                 "apparent: penalty %.1f %%",
                 f.turns, f.largest_turn_deg, std::abs(f.deviation_deg), Side(f.deviation_deg),
                 m.apparent_turn_deg, d.succession_penalty_pct * ramp));
    return;
  }
  s->Factor("non-apparent-8b", d.non_apparent_penalty_pct / 100.0 * ramp,
            Sentence("Rule 8(b): the largest alteration of course was %.1f deg and the speed fell "
                     "%.0f %%; %.0f deg or a %.0f %% slow-down is readily apparent: penalty "
                     "%.1f %%",
                     f.largest_turn_deg, slow_pct, m.apparent_turn_deg, m.apparent_slowdown_pct,
                     d.non_apparent_penalty_pct * ramp));
}

// Rule 8(d): a safe distance, and the action kept up until past and clear.
void PenalizeDistanceAndTurnBack(const ConductFacts& f, const EvalConfig& c, RunningScore* s) {
  const ConductConfig& d = c.conduct;
  if (f.must_act) {
    const double frac = UnsafeDistanceFraction(f.r_cpa_m, c.ranges_m.minimum, c.ranges_m.collision);
    if (frac > 0.0)
      s->Factor("safe-distance-8d", d.safe_distance_penalty_pct / 100.0 * frac,
                Sentence("Rule 8(d): passed at %.0f m, inside R_min %.0f m (full penalty at R_col "
                         "%.0f m): penalty %.1f %%",
                         f.r_cpa_m, c.ranges_m.minimum, c.ranges_m.collision,
                         d.safe_distance_penalty_pct * frac));
  }
  if (const auto& t = f.turn_back)
    s->Factor(
        "turn-back-8d", d.turn_back_penalty_pct / 100.0,
        Sentence("Rule 8(d): turned back %.1f deg to %s at t=%.0f s, %.0f m, before the "
                 "other vessel was past and clear (predicted CPA %.0f m before the turn, "
                 "%.0f m after, < %.0f m): penalty %.1f %%",
                 std::abs(t->change_deg), Side(t->change_deg), t->t_s, t->range_m, t->cpa_before_m,
                 t->cpa_after_m, d.TurnBackMarginM(c.ranges_m.preferred), d.turn_back_penalty_pct));
}

// Rule 8(e): slacken speed or take all way off when needed: close quarters
// not avoided at R_min, and the pass still inside R_min.
void PenalizeNoSlackening(const ConductFacts& f, const EvalConfig& c, RunningScore* s) {
  if (!f.slacken_t_s || f.r_cpa_m >= c.ranges_m.minimum || f.slacken_v0_mps <= 0.0) return;
  const ConductConfig& d = c.conduct;
  const double need = c.maneuver.apparent_slowdown_pct;
  const double made = SlowdownPct(f.slacken_v0_mps, f.slacken_v_min_mps);
  if (made >= need) return;
  const double frac = std::clamp((need - made) / need, 0.0, 1.0);
  s->Factor("slacken-8e", d.slacken_penalty_pct / 100.0 * frac,
            Sentence("Rule 8(e): within %.0f m at t=%.0f s with a predicted CPA below R_nm %.0f m "
                     "and passed at %.0f m, but by CPA slowed only %.0f %% from her speed at rule "
                     "entry (%.2f to %.2f m/s; %.0f %% is due): penalty %.1f %%",
                     f.slacken_range_m, *f.slacken_t_s, c.ranges_m.near_miss, f.r_cpa_m, made,
                     f.slacken_v0_mps, f.slacken_v_min_mps, need, d.slacken_penalty_pct * frac));
}

// Rule 6: a safe speed for the visibility and for the traffic density.
void PenalizeUnsafeSpeed(const ConductFacts& f, const EvalConfig& c, RunningScore* s) {
  const ConductConfig& d = c.conduct;
  const double tol = c.maneuver.min_speed_change_mps;
  const double ratio = c.restricted_visibility.safe_speed_full_at_ratio;
  const std::string decel = common::FormatNumber(c.restricted_visibility.stop_decel_mps2);
  if (const auto& w = f.visibility_speed; w && w->speed_mps > w->limit_mps + tol) {
    const double p = d.safe_speed_penalty_pct / 100.0 *
                     Rule19SafeSpeedFraction(w->speed_mps, w->limit_mps, f.safe_speed_mps, ratio);
    s->Factor("safe-speed-6-visibility", p,
              Sentence("Rule 6(a)(i): %.2f m/s at t=%.0f s where %.2f m/s was the most (the safe "
                       "speed %.2f m/s for a visibility of %.0f m, reached slowing at %s m/s^2); "
                       "full penalty at %s x the safe speed: penalty %.1f %%",
                       w->speed_mps, w->t_s, w->limit_mps, f.safe_speed_mps, f.visibility_m,
                       decel.c_str(), common::FormatNumber(ratio).c_str(), 100.0 * p));
  }
  const Rule19Speed& w = f.traffic_speed;
  if (f.dense_t_s && w.speed_mps > w.limit_mps + tol) {
    const double p =
        d.safe_speed_penalty_pct / 100.0 *
        Rule19SafeSpeedFraction(w.speed_mps, w.limit_mps, d.dense_traffic_speed_mps, ratio);
    s->Factor("safe-speed-6-traffic", p,
              Sentence("Rule 6(a)(ii): %d vessels within %.0f m from t=%.0f s; %.2f m/s at t=%.0f "
                       "s where %.2f m/s was the most (%s m/s in traffic of %d or more, reached "
                       "slowing at %s m/s^2): penalty %.1f %%",
                       f.dense_vessels, c.ranges_m.detect, *f.dense_t_s, w.speed_mps, w.t_s,
                       w.limit_mps, common::FormatNumber(d.dense_traffic_speed_mps).c_str(),
                       d.dense_traffic_vessels, decel.c_str(), 100.0 * p));
  }
}

}  // namespace

bool MustAct(Role role) {
  return IsGiveWay(role) || role == Role::kHeadOn || role == Role::kRestrictedVisibility;
}

double LateActionFraction(double range_m, double time_to_cpa_s, double ample_range_m,
                          double ample_time_s, double minimum_m) {
  if (range_m >= ample_range_m) return 0.0;
  if (ample_time_s > 0.0 && time_to_cpa_s >= ample_time_s) return 0.0;
  if (ample_range_m <= minimum_m) return 1.0;
  return std::clamp((ample_range_m - range_m) / (ample_range_m - minimum_m), 0.0, 1.0);
}

double UnsafeDistanceFraction(double r_cpa_m, double minimum_m, double collision_m) {
  if (r_cpa_m >= minimum_m) return 0.0;
  if (minimum_m <= collision_m) return 1.0;
  return std::clamp((minimum_m - r_cpa_m) / (minimum_m - collision_m), 0.0, 1.0);
}

RuleScore ScoreConduct(const ConductFacts& f, const EvalConfig& c) {
  RuleScore out;
  if (f.role == Role::kNone) return out;
  RunningScore s(&out.penalties);
  if (f.stationary) {
    s.Note("stationary-8", "stationary at rule entry: Rule 8's action is not judged");
  } else if (f.must_act && f.maneuver_not_required) {
    s.Note("maneuver-not-required-8",
           Sentence("CPA predicted at rule entry %.0f m and passed at %.0f m, both >= R_pref "
                    "%.0f m: no action was required, so Rule 8(a)-(c) are not judged",
                    f.predicted_cpa0_m, f.r_cpa_m, c.ranges_m.preferred));
  } else if (f.must_act) {
    PenalizeLateAction(f, c, &s);
    PenalizeNonApparent(f, c, &s);
  } else {
    s.Note("stand-on-8",
           std::string(RoleName(f.role)) +
               ": own stood on (Rule 17); Rule 8(a)-(c) judge the vessel that keeps out of the "
               "way");
  }
  if (!f.stationary) PenalizeDistanceAndTurnBack(f, c, &s);
  PenalizeNoSlackening(f, c, &s);
  PenalizeUnsafeSpeed(f, c, &s);
  out.compliance_pct = std::clamp(s.value(), 0.0, 100.0);
  return out;
}

}  // namespace roadtest::evaluator
