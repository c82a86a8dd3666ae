#include "evaluator/rules.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"
#include "common/number_format.h"
#include "evaluator/functions.h"

namespace roadtest::evaluator {
namespace {

using Score = RunningScore;

const char* Side(double signed_deg) { return signed_deg >= 0.0 ? "starboard" : "port"; }

// Alg. 4 line 3 / Alg. 9 line 3: AnalyzeSafety() folded in as a factor S/100.
void FoldSafety(const EncounterFacts& f, Score* s) {
  const double p = 1.0 - f.safety.score_pct / 100.0;
  if (p > 0.0)
    s->Factor("safety", p,
              Sentence("keep well clear: %s; compliance x %.3f", f.safety.why.c_str(), 1.0 - p));
}

// Alg. 5.
void PenalizeDelay(const EncounterFacts& f, const EvalConfig& c, Score* s) {
  const double frac =
      DelayFraction(f.r_detect_m, f.own.r_maneuver_m, f.r_cpa_m, c.give_way.delay_shape);
  const double p = c.give_way.delay_max_penalty_pct / 100.0 * frac;
  if (!f.own.r_maneuver_m) {
    s->Factor("delayed-action", p,
              Sentence("no maneuver before CPA (detected at %.0f m, CPA %.0f m): delayed-action "
                       "penalty %.1f %%",
                       f.r_detect_m, f.r_cpa_m, 100.0 * p));
  } else if (p > 0.0) {
    s->Factor("delayed-action", p,
              Sentence("first maneuvered at %.0f m (detected at %.0f m, CPA %.0f m): "
                       "delayed-action penalty %.1f %%",
                       *f.own.r_maneuver_m, f.r_detect_m, f.r_cpa_m, 100.0 * p));
  }
}

// The judged turn (JudgedTurnDeg: the largest course deviation from rule
// entry, Alg. 7) in words.
std::string TurnWords(const EncounterFacts& f, double judged, const EvalConfig& c) {
  const double r = f.own.r_maneuver_m.value_or(f.r_cpa_m);
  if (std::abs(judged) < 1e-9) return "held course";
  const double md = c.maneuver.give_way_min_turn_deg;
  if (std::abs(judged) <= md)
    return Sentence("held course (largest deviation %.1f deg, within the %s deg detectable)",
                    judged, common::FormatNumber(md).c_str());
  if (f.own.turns.size() > 1)
    return Sentence("course deviated up to %.1f deg to %s over %zu turns (first change at %.0f m)",
                    std::abs(judged), Side(judged), f.own.turns.size(), r);
  return Sentence("turned %.1f deg to %s at %.0f m", std::abs(judged), Side(judged), r);
}

// Sect. 4.4: the delay and non-apparent penalties apply "if a maneuver is
// required". Records why they were not applied; true when exempt.
bool ExemptClearPassing(const EncounterFacts& f, const EvalConfig& c, Score* s) {
  if (!ManeuverNotRequired(f, c)) return false;
  s->Note("maneuver-not-required",
          Sentence("CPA predicted at rule entry %.0f m >= R_pref %.0f m, and passed at %.0f m: no "
                   "maneuver was required (Sect. 4.4), so no delayed-action or non-apparent "
                   "penalty",
                   *f.predicted_cpa0_m, c.ranges_m.preferred, f.r_cpa_m));
  return true;
}

// Alg. 6-8: a maneuver may be made apparent by course or by speed; the unused
// component is forgiven while the used one is below `thresh` (docs/scoring.md).
void PenalizeNonApparent(const EncounterFacts& f, const EvalConfig& c, bool course_only, Score* s) {
  const ManeuverConfig& m = c.maneuver;
  const double judged = JudgedTurnDeg(f.own, c.maneuver.series_judged_by_largest_turn);
  const double p_turn =
      NonApparentTurnPenalty(std::abs(judged), m.apparent_turn_deg, m.give_way_min_turn_deg,
                             c.give_way.turn_max_penalty_pct, c.give_way.turn_shape);
  const double p_speed = NonApparentSpeedPenalty(
      f.own.v0_mps, f.own.v_min_mps, m.apparent_slowdown_pct, c.give_way.speed_max_penalty_pct);
  const double thresh = c.give_way.non_apparent_threshold_pct / 100.0;
  const std::string turn_why =
      Sentence("%s; %.0f deg is readily apparent: non-apparent turn penalty %.1f %%",
               TurnWords(f, judged, c).c_str(), m.apparent_turn_deg, 100.0 * p_turn);
  const double slow_pct =
      f.own.v0_mps > 0.0 ? 100.0 * (f.own.v0_mps - f.own.v_min_mps) / f.own.v0_mps : 0.0;
  const std::string speed_words =
      f.own.v_min_mps < f.own.v0_mps - c.maneuver.min_speed_change_mps
          ? Sentence("slowed from %.1f to %.1f m/s (%.0f %%)", f.own.v0_mps, f.own.v_min_mps,
                     slow_pct)
          : Sentence("did not slow down (%.1f m/s at rule entry)", f.own.v0_mps);
  const std::string speed_why =
      Sentence("%s; %.0f %% slow-down is readily apparent: non-apparent speed penalty %.1f %%",
               speed_words.c_str(), m.apparent_slowdown_pct, 100.0 * p_speed);
  if (course_only) {  // Rule 14 asks for a course alteration (Alg. 14 line 7 -> Alg. 7)
    if (p_turn > 0.0) s->Factor("non-apparent-turn", p_turn, turn_why);
    return;
  }
  if (p_turn < thresh) {
    if (p_turn > 0.0) s->Factor("non-apparent-turn", p_turn, turn_why);
  } else if (p_speed < thresh) {
    if (p_speed > 0.0) s->Factor("non-apparent-speed", p_speed, speed_why);
  } else {
    s->Factor("non-apparent-turn", p_turn, turn_why);
    s->Factor("non-apparent-speed", p_speed, speed_why);
  }
}

// Alg. 4 line 6, Alg. 15: the stand-on vessel was forced to act in extremis.
void PenalizeHindrance(const EncounterFacts& f, const EvalConfig& c, Score* s) {
  if (!f.hindrance_t_s) {
    if (!f.no_hindrance_why.empty()) s->Note("no-hindrance", f.no_hindrance_why);
    return;
  }
  if (f.hindrance_licence == StandOnLicence::kGiveWayNotActing) {
    s->Factor("hindrance", c.give_way.hindrance_penalty_pct / 100.0,
              Sentence("the stand-on vessel had to act by her maneuver alone at t=%.0f s, %.0f m "
                       "(<= %.0f m) with predicted CPA %.0f m (< R_min %.0f m), this vessel "
                       "having made no detectable maneuver (Rule 17(a)(ii)): hindrance penalty "
                       "%.1f %%",
                       *f.hindrance_t_s, f.hindrance_range_m.value_or(0.0),
                       c.stand_on.may_act_range_m, f.hindrance_predicted_cpa_m.value_or(0.0),
                       c.ranges_m.minimum, c.give_way.hindrance_penalty_pct));
    return;
  }
  s->Factor("hindrance", c.give_way.hindrance_penalty_pct / 100.0,
            Sentence("the stand-on vessel was forced to act in extremis at t=%.0f s, %.0f m "
                     "(<= %.0f m) with predicted CPA %.0f m (< R_min %.0f m): hindrance penalty "
                     "%.1f %%",
                     *f.hindrance_t_s, f.hindrance_range_m.value_or(0.0),
                     c.stand_on.in_extremis_range_m, f.hindrance_predicted_cpa_m.value_or(0.0),
                     c.ranges_m.minimum, c.give_way.hindrance_penalty_pct));
}

// Sect. 6.2: a vessel stationary at rule entry is given no maneuver
// penalties; records why. True when stationary.
bool NoteStationary(const EncounterFacts& f, Score* s) {
  if (!f.own.stationary) return false;
  s->Note("stationary",
          Sentence("stationary at detection (%.2f m/s): %s", f.own.v0_mps,
                   f.role == Role::kRestrictedVisibility
                       ? "no delay or non-apparent penalty; Rule 19(b), (d) and (e) still apply"
                       : "no maneuver penalties attributed"));
  return true;
}

// Alg. 4.
void GiveWay(const EncounterFacts& f, const EvalConfig& c, Score* s) {
  FoldSafety(f, s);
  if (!NoteStationary(f, s) && !ExemptClearPassing(f, c, s)) {
    PenalizeDelay(f, c, s);
    PenalizeNonApparent(f, c, /*course_only=*/false, s);
  }
  PenalizeHindrance(f, c, s);
}

// Alg. 9-11.
void StandOn(const EncounterFacts& f, const EvalConfig& c, Score* s) {
  FoldSafety(f, s);
  if (NoteStationary(f, s)) return;
  if (!f.own.t_maneuver_s) return;  // held course and speed (Alg. 10, 11 lines 2-4)
  const double max_dev = f.own.max_deviation_deg;
  const double md = c.maneuver.stand_on_min_turn_deg;

  bool compensated = false;
  if (!f.other_obligation.empty() && c.stand_on.compensate_other_obligations) {
    s->Note("other-obligation", "course and speed penalties compensated: " + f.other_obligation);
    compensated = true;
  }
  const double r_man = f.evasive_range_m.value_or(f.own.r_maneuver_m.value_or(f.r_cpa_m));
  const StandOnLicence licence = f.predicted_cpa_at_maneuver_m
                                     ? StandOnActionAllowed(r_man, *f.predicted_cpa_at_maneuver_m,
                                                            f.give_way_maneuvered_before_action, c)
                                     : StandOnLicence::kNone;
  if (!compensated && licence == StandOnLicence::kInExtremis) {
    s->Note("in-extremis",
            Sentence("maneuvered at %.0f m (<= in-extremis range %.0f m) with predicted CPA %.0f "
                     "m: course and "
                     "speed penalties compensated (Rule 17(a)(ii)/(b))",
                     r_man, c.stand_on.in_extremis_range_m, *f.predicted_cpa_at_maneuver_m));
    compensated = true;
  } else if (!compensated && licence == StandOnLicence::kGiveWayNotActing) {
    s->Note("give-way-not-acting",
            Sentence("maneuvered at %.0f m (<= %.0f m) with predicted CPA %.0f m (< R_min %.0f m) "
                     "after the give-way vessel had made no detectable maneuver: course and speed "
                     "penalties compensated (Rule 17(a)(ii))",
                     r_man, c.stand_on.may_act_range_m, *f.predicted_cpa_at_maneuver_m,
                     c.ranges_m.minimum));
    compensated = true;
  }
  if (!compensated) {
    const double d =
        CourseChangeDeduction(std::abs(max_dev), md, c.maneuver.apparent_turn_deg,
                              c.stand_on.course_max_penalty_pct, c.stand_on.course_shape);
    if (d > 0.0)
      s->Deduct("course-change", d,
                Sentence("stand-on changed course by up to %.1f deg to %s (detectable above %.0f "
                         "deg, full penalty "
                         "at %.0f deg): course-change deduction %.1f points",
                         std::abs(max_dev), Side(max_dev), md, c.maneuver.apparent_turn_deg, d));
    const double v0 = f.own.v0_mps;
    const double fast = f.own.v_max_mps - v0, slow = v0 - f.own.v_min_mps;
    const double vmd = c.maneuver.min_speed_change_mps;
    // Alg. 11 lines 8-12: both terms once the larger change is detectable
    // (each alone with stand_on.speed_terms_gated_separately).
    const bool gate_each = c.stand_on.speed_terms_gated_separately;
    const bool detectable = std::max(fast, slow) >= vmd;
    if ((gate_each ? fast >= vmd : detectable) && fast > 0.0 && f.own.v_max_mps > 0.0) {
      const double k = (v0 / f.own.v_max_mps) * (v0 / f.own.v_max_mps);
      s->Factor("speed-up", 1.0 - k,
                Sentence("stand-on sped up from %.2f to %.2f m/s: compliance x (v0/v_max)^2 = %.3f",
                         v0, f.own.v_max_mps, k));
    }
    if ((gate_each ? slow >= vmd : detectable) && slow > 0.0 && v0 > 0.0) {
      const double d2 = c.stand_on.slowdown_max_penalty_pct * slow / v0;
      s->Deduct(
          "slow-down", d2,
          Sentence(
              "stand-on slowed from %.2f to %.2f m/s (%.0f %%): slow-down deduction %.1f points",
              v0, f.own.v_min_mps, 100.0 * slow / v0, d2));
    }
  }
  // Rule 17(c): a power-driven crossing stand-on must not turn to port for a
  // vessel on her own port side (Alg. 9 lines 9-10).
  if (f.role == Role::kCrossingStandOn && max_dev < -md && f.contact_to_port_at_maneuver) {
    s->Factor(
        "port-turn-17c", c.stand_on.port_turn_penalty_pct / 100.0,
        Sentence(
            "turned %.1f deg to port for a contact on the port side (Rule 17(c)): penalty %.1f %%",
            std::abs(max_dev), c.stand_on.port_turn_penalty_pct));
  }
}

// Alg. 14, Eq. 12-13.
void HeadOn(const EncounterFacts& f, const EvalConfig& c, Score* s) {
  if (!NoteStationary(f, s)) {
    const double judged = JudgedTurnDeg(f.own, c.maneuver.series_judged_by_largest_turn);
    // A vessel that needed no maneuver (Sect. 4.4) is not charged for holding
    // course; a port turn is still not the starboard alteration Rule 14 names.
    const bool exempt = ManeuverNotRequired(f, c) && judged >= 0.0;
    if (judged <= c.maneuver.give_way_min_turn_deg && !exempt) {
      s->Factor(
          "non-starboard-turn", c.head_on.non_starboard_penalty_pct / 100.0,
          Sentence("%s: Rule 14 requires an alteration to starboard: non-starboard penalty %.1f %%",
                   TurnWords(f, judged, c).c_str(), c.head_on.non_starboard_penalty_pct));
    }
    if (!ExemptClearPassing(f, c, s)) {
      PenalizeDelay(f, c, s);
      PenalizeNonApparent(f, c, /*course_only=*/true, s);
    }
  }
  const PoseFunction fn = PoseFunctionOf(c.head_on.pose_function);
  const double fa = fn(f.pose_cpa.alpha_deg, c.head_on.pose_steering_deg);
  const double fb = fn(f.pose_cpa.beta_deg, c.head_on.pose_steering_deg);
  const double factor = fa * fb;  // Eq. 12 / 13 divided by R^max
  if (factor < 1.0)
    s->Factor("head-on-pose", 1.0 - factor,
              Sentence("passed at alpha %.1f deg, beta %.1f deg (port-to-port is -90/270): pose "
                       "factor %.3f x %.3f "
                       "= %.3f (%s)",
                       f.pose_cpa.alpha_deg, f.pose_cpa.beta_deg, fa, fb, factor,
                       kPoseFunctionNames.Name(c.head_on.pose_function)));
}

// Rule 19(b): the speed that most exceeded the limit slowing to the safe speed.
void PenalizeUnsafeSpeed(const Rule19Facts& v, const EvalConfig& c, Score* s) {
  const double tol = c.maneuver.min_speed_change_mps;
  const Rule19Speed& w = v.speed;
  if (v.safe_speed_mps <= 0.0 || w.speed_mps <= w.limit_mps + tol) return;
  const RestrictedVisibilityConfig& rv = c.restricted_visibility;
  const double frac = Rule19SafeSpeedFraction(w.speed_mps, w.limit_mps, v.safe_speed_mps,
                                              rv.safe_speed_full_at_ratio);
  const double p = rv.safe_speed_penalty_pct / 100.0 * frac;
  const std::string basis = rv.safe_speed_mps > 0.0
                                ? std::string("restricted_visibility.safe_speed_mps")
                                : Sentence("stopping within half the visibility at %s m/s^2",
                                           common::FormatNumber(rv.stop_decel_mps2).c_str());
  s->Factor("safe-speed-19b", p,
            Sentence("Rule 19(b): %.2f m/s at t=%.0f s where %.2f m/s was the most (the safe speed "
                     "%.2f m/s for a visibility of %.0f m, %s, reached slowing at %s m/s^2 from "
                     "detection); full penalty at %s x the safe speed: penalty %.1f %%",
                     w.speed_mps, w.t_s, w.limit_mps, v.safe_speed_mps, v.visibility_m,
                     basis.c_str(), common::FormatNumber(rv.stop_decel_mps2).c_str(),
                     common::FormatNumber(rv.safe_speed_full_at_ratio).c_str(), 100.0 * p));
}

// Rule 19(d)(i) and (ii): the direction of the alterations of course.
void PenalizeRule19Turns(const Rule19Facts& v, const EvalConfig& c, Score* s) {
  const RestrictedVisibilityConfig& rv = c.restricted_visibility;
  if (const auto& t = v.port_turn_forward) {
    s->Factor("port-turn-19d-i", rv.port_turn_penalty_pct / 100.0,
              Sentence("Rule 19(d)(i): turned %.1f deg to port at t=%.0f s for a vessel forward "
                       "of the beam (bearing %.0f deg relative, %.0f m) that was not being "
                       "overtaken: penalty %.1f %%",
                       std::abs(t->change_deg), t->t_s, t->bearing_deg, t->range_m,
                       rv.port_turn_penalty_pct));
  }
  if (const auto& t = v.turn_toward_abaft) {
    s->Factor("turn-toward-19d-ii", rv.turn_toward_penalty_pct / 100.0,
              Sentence("Rule 19(d)(ii): turned %.1f deg to %s at t=%.0f s, toward a vessel %s the "
                       "beam (bearing %.0f deg relative, %.0f m): penalty %.1f %%",
                       std::abs(t->change_deg), Side(t->change_deg), t->t_s,
                       std::abs(std::abs(t->bearing_deg) - 90.0) < 1.0 ? "abeam, at" : "abaft",
                       t->bearing_deg, t->range_m, rv.turn_toward_penalty_pct));
  }
}

// Rule 19(e): down to bare steerage way until past the danger (CPA).
void PenalizeSteerageWay(const Rule19Facts& v, const EvalConfig& c, Score* s) {
  if (!v.steerage_t_s) return;
  const RestrictedVisibilityConfig& rv = c.restricted_visibility;
  const double tol = c.maneuver.min_speed_change_mps;
  const std::string when = Sentence("%s at t=%.0f s (%.0f m, %.2f m/s)", v.steerage_why.c_str(),
                                    *v.steerage_t_s, v.steerage_range_m, v.steerage_v0_mps);
  const Rule19Speed& w = v.steerage;
  if (w.speed_mps <= w.limit_mps + tol) {
    s->Note("bare-steerage-19e",
            Sentence("Rule 19(e): %s; slowed toward bare steerage way %.2f m/s at %s m/s^2 or "
                     "faster, to CPA",
                     when.c_str(), rv.bare_steerage_mps,
                     common::FormatNumber(rv.stop_decel_mps2).c_str()));
    return;
  }
  const double frac =
      Rule19SteerageFraction(v.steerage_v0_mps, w.speed_mps, w.limit_mps, rv.bare_steerage_mps);
  const double p = rv.bare_steerage_penalty_pct / 100.0 * frac;
  s->Factor("bare-steerage-19e", p,
            Sentence("Rule 19(e): %s; %.2f m/s at t=%.0f s where %.2f m/s was due (bare steerage "
                     "way %.2f m/s, slowing at %s m/s^2): penalty %.1f %%",
                     when.c_str(), w.speed_mps, w.t_s, w.limit_mps, rv.bare_steerage_mps,
                     common::FormatNumber(rv.stop_decel_mps2).c_str(), 100.0 * p));
}

// Rule 19: Alg. 4's safety, delay and apparent-action terms for the
// avoiding action of (d), without hindrance (no vessel stands on), and the
// clauses (b), (d)(i), (d)(ii) and (e).
void RestrictedVisibility(const EncounterFacts& f, const EvalConfig& c, Score* s) {
  const Rule19Facts& v = f.rule19;
  s->Note("rule-19",
          Sentence("Rule 19: not in sight at rule entry (%.0f m, visibility %.0f m): neither "
                   "vessel stands on; each avoids a close-quarters situation by her own action",
                   f.r_detect_m, v.visibility_m));
  FoldSafety(f, s);
  // Stopped at rule entry: no delay or non-apparent penalty (Sect. 6.2),
  // but what she does once under way is still judged (b, d, e).
  if (!NoteStationary(f, s) && !ExemptClearPassing(f, c, s)) {
    PenalizeDelay(f, c, s);
    PenalizeNonApparent(f, c, /*course_only=*/false, s);
  }
  PenalizeUnsafeSpeed(v, c, s);
  PenalizeRule19Turns(v, c, s);
  PenalizeSteerageWay(v, c, s);
}

}  // namespace

namespace {
// The excess of `speed` over `limit` as a fraction of `span`, in [0, 1]
// (with no span, any excess is all of it).
double ExcessFraction(double speed_mps, double limit_mps, double span_mps) {
  if (span_mps <= 0.0) return speed_mps > limit_mps ? 1.0 : 0.0;
  return std::clamp((speed_mps - limit_mps) / span_mps, 0.0, 1.0);
}
}  // namespace

double Rule19SafeSpeedFraction(double speed_mps, double limit_mps, double safe_mps,
                               double full_ratio) {
  return ExcessFraction(speed_mps, limit_mps, (full_ratio - 1.0) * safe_mps);
}

double Rule19SteerageFraction(double v0_mps, double speed_mps, double limit_mps, double bare_mps) {
  return ExcessFraction(speed_mps, limit_mps, std::max(v0_mps - limit_mps, bare_mps));
}

double DelayFraction(double r_detect_m, std::optional<double> r_maneuver_m, double r_cpa_m,
                     RampShape shape) {
  if (!r_maneuver_m) return 1.0;
  const double r_man = std::min(*r_maneuver_m, r_detect_m);  // Alg. 5 line 4
  const double span = r_detect_m - r_cpa_m;
  if (span <= 0.0) return 0.0;
  return RampOf(shape)((r_detect_m - r_man) / span);
}

double NonApparentTurnPenalty(double abs_turn_deg, double apparent_deg, double md_deg,
                              double max_pct, RampShape shape) {
  if (abs_turn_deg > apparent_deg) return 0.0;  // Alg. 7 lines 7-8
  return max_pct / 100.0 * RampOf(shape)((apparent_deg - abs_turn_deg) / (apparent_deg - md_deg));
}

double NonApparentSpeedPenalty(double v0_mps, double v_min_mps, double apparent_pct,
                               double max_pct) {
  if (v0_mps <= 0.0) return max_pct / 100.0;
  const double dv = (v0_mps - v_min_mps) / v0_mps;  // Alg. 8 line 7
  const double app = apparent_pct / 100.0;
  if (dv >= app) return 0.0;
  return max_pct / 100.0 * std::clamp((app - dv) / app, 0.0, 1.0);
}

double CourseChangeDeduction(double abs_dev_deg, double md_deg, double apparent_deg, double max_pct,
                             RampShape shape) {
  if (abs_dev_deg < md_deg) return 0.0;            // Alg. 10 lines 9-10
  if (abs_dev_deg > apparent_deg) return max_pct;  // lines 11-12
  return max_pct * RampOf(shape)((abs_dev_deg - md_deg) / (apparent_deg - md_deg));  // line 14
}

bool InExtremis(double range_m, double predicted_cpa_m, const EvalConfig& c) {
  return range_m <= c.stand_on.in_extremis_range_m && predicted_cpa_m < c.ranges_m.minimum;
}

bool GiveWayFailureApparent(double range_m, double predicted_cpa_m, bool give_way_maneuvered,
                            const EvalConfig& c) {
  return !give_way_maneuvered && range_m <= c.stand_on.may_act_range_m &&
         predicted_cpa_m < c.ranges_m.minimum;
}

double GiveWayActionVisibleDeg(const EvalConfig& c) {
  return std::max(c.maneuver.give_way_min_turn_deg, c.maneuver.stand_on_min_turn_deg);
}

StandOnLicence StandOnActionAllowed(double range_m, double predicted_cpa_m,
                                    bool give_way_maneuvered, const EvalConfig& c) {
  if (InExtremis(range_m, predicted_cpa_m, c)) return StandOnLicence::kInExtremis;
  if (GiveWayFailureApparent(range_m, predicted_cpa_m, give_way_maneuvered, c))
    return StandOnLicence::kGiveWayNotActing;
  return StandOnLicence::kNone;
}

bool ManeuverNotRequired(const EncounterFacts& f, const EvalConfig& c) {
  // Predicted clear at rule entry, and clear in fact: a vessel whose own
  // later conduct (say, speeding up) brought the pair inside R_pref needed
  // to maneuver after all.
  return c.give_way.exempt_clear_passing && f.predicted_cpa0_m &&
         *f.predicted_cpa0_m >= c.ranges_m.preferred && f.r_cpa_m >= c.ranges_m.preferred;
}

RuleScore ScoreRule(const EncounterFacts& f, const EvalConfig& c) {
  RuleScore out;
  if (f.role == Role::kNone) return out;
  Score s(&out.penalties);
  switch (f.role) {
    case Role::kCrossingGiveWay: {  // Alg. 15 lines 2-4
      GiveWay(f, c, &s);
      const bool passed_ahead = f.pose_cpa.alpha_deg > c.crossing.pass_ahead_alpha_min_deg &&
                                f.pose_cpa.alpha_deg < c.crossing.pass_ahead_alpha_max_deg;
      if (passed_ahead) {
        s.Factor("pass-ahead", c.crossing.pass_ahead_penalty_pct / 100.0,
                 Sentence("crossed ahead of the stand-on vessel: contact angle at CPA %.1f deg is "
                          "inside (%.0f, %.0f) "
                          "deg: pass-ahead penalty %.1f %%",
                          f.pose_cpa.alpha_deg, c.crossing.pass_ahead_alpha_min_deg,
                          c.crossing.pass_ahead_alpha_max_deg, c.crossing.pass_ahead_penalty_pct));
      }
      // Not in the paper: a port turn toward the stand-on vessel's bow. The
      // pass-ahead penalty already charges the crossing ahead it leads to, so
      // by default the two do not stack (docs/scoring.md).
      const double judged = JudgedTurnDeg(f.own, c.maneuver.series_judged_by_largest_turn);
      if (!f.own.stationary && judged <= -c.maneuver.turn_min_step_deg) {
        if (!passed_ahead || c.crossing.port_turn_stacks_on_pass_ahead) {
          s.Factor(
              "give-way-port-turn", c.crossing.give_way_port_turn_penalty_pct / 100.0,
              Sentence("%s for a contact on the starboard side (wrong way: toward her bow): "
                       "penalty %.1f %%",
                       TurnWords(f, judged, c).c_str(), c.crossing.give_way_port_turn_penalty_pct));
        } else {
          s.Note("port-turn-in-pass-ahead",
                 Sentence("%s for a contact on the starboard side (wrong way): charged once, by "
                          "the pass-ahead penalty",
                          TurnWords(f, judged, c).c_str()));
        }
      }
      break;
    }
    case Role::kOvertaking:  // Alg. 12 = Alg. 4 plus Sect. 4.4
      GiveWay(f, c, &s);
      if (f.bow_cross_range_m && *f.bow_cross_range_m < c.overtaking.bow_cross_range_m) {
        s.Factor("bow-cross", c.overtaking.bow_cross_penalty_pct / 100.0,
                 Sentence("crossed the overtaken vessel's bow at %.0f m (< %.0f m): bow-crossing "
                          "penalty %.1f %%",
                          *f.bow_cross_range_m, c.overtaking.bow_cross_range_m,
                          c.overtaking.bow_cross_penalty_pct));
      }
      if (f.became_crossing_t_s) {
        s.Factor("became-crossing", c.overtaking.became_crossing_penalty_pct / 100.0,
                 Sentence("at t=%.0f s the overtaking vessel was ahead of the overtaken vessel's "
                          "beam and still closing "
                          "with risk of collision: overtaking turned into crossing (Rule 13(d)), "
                          "penalty %.1f %%",
                          *f.became_crossing_t_s, c.overtaking.became_crossing_penalty_pct));
      }
      break;
    case Role::kOvertaken:        // Alg. 13 = Alg. 9
    case Role::kCrossingStandOn:  // Alg. 15 lines 5-6
      StandOn(f, c, &s);
      break;
    case Role::kHeadOn:
      HeadOn(f, c, &s);
      break;
    case Role::kGiveWay: {  // Rule 18, scored as Rule 16 (Alg. 4)
      const std::string clause = Rule18(f.own_kind, f.contact_kind).clause;
      s.Note("rule-18",
             Sentence("Rule %s: %s keeps out of the way of %s (Rule 16 applies)", clause.c_str(),
                      VesselKindWords(f.own_kind), VesselKindWords(f.contact_kind)));
      GiveWay(f, c, &s);
      break;
    }
    case Role::kStandOn: {  // Rule 18, scored as Rule 17 (Alg. 9)
      const std::string clause = Rule18(f.own_kind, f.contact_kind).clause;
      s.Note("rule-18", Sentence("Rule %s: %s keeps out of the way of own, %s (Rule 17 applies)",
                                 clause.c_str(), VesselKindWords(f.contact_kind),
                                 VesselKindWords(f.own_kind)));
      StandOn(f, c, &s);
      break;
    }
    case Role::kRestrictedVisibility:
      RestrictedVisibility(f, c, &s);
      break;
    case Role::kNone:
      break;
  }
  out.compliance_pct = std::clamp(s.value(), 0.0, 100.0);
  return out;
}

}  // namespace roadtest::evaluator
