#include "evaluator/maneuver.h"

#include <algorithm>
#include <cmath>

#include "common/angles.h"
#include "evaluator/entry_criteria.h"

namespace roadtest::evaluator {
namespace {

double RangeAt(const Track& a, const Track& b, double t) {
  auto sa = a.At(t), sb = b.At(t);
  if (!sa || !sb) return std::nan("");
  return (sb->pos_m - sa->pos_m).norm();
}

// Exact time in (t0, t1] at which |f| first exceeds `limit` when f varies
// linearly from f0 to f1 (both with the same sign convention).
double CrossingTime(double t0, double f0, double t1, double f1, double limit) {
  if (std::abs(f1 - f0) < 1e-12) return t1;
  const double target = f1 >= f0 ? limit : -limit;
  const double u = std::clamp((target - f0) / (f1 - f0), 0.0, 1.0);
  return t0 + u * (t1 - t0);
}

}  // namespace

ManeuverSummary MeasureManeuver(const Track& own, const Track& contact, double t_detect_s,
                                double t_cpa_s, double min_turn_deg, const EvalConfig& config) {
  const ManeuverConfig& mc = config.maneuver;
  ManeuverSummary m;
  const std::optional<State> s0 = own.At(t_detect_s);
  if (!s0) return m;
  m.course0_deg = s0->heading_deg;
  m.v0_mps = s0->speed_mps;
  m.v_min_mps = m.v_max_mps = s0->speed_mps;
  m.stationary = IsStationary(*s0, config);

  // The samples inside the window plus the interpolated end points, as a
  // view (no copy): s0, the samples in (t_detect, t_cpa], then the
  // interpolated end when t_cpa is not a sample time.
  const Track::Range in = own.SamplesIn(t_detect_s, t_cpa_s);
  const double last_t = in.size() > 0 ? own[in.end - 1].t_s : s0->t_s;
  std::optional<State> end;
  if (last_t < t_cpa_s) end = own.At(t_cpa_s);
  struct Points {
    const State& first;
    const Track& own;
    Track::Range in;
    const std::optional<State>& last;
    std::size_t size() const { return 1 + in.size() + (last ? 1 : 0); }
    const State& operator[](std::size_t k) const {
      if (k == 0) return first;
      if (k <= in.size()) return own[in.first + k - 1];
      return *last;
    }
  } const pts{*s0, own, in, end};

  double prev_dev = 0.0, prev_dv = 0.0;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const State& s = pts[k];
    const double dev = common::AngleDiff(s.heading_deg, m.course0_deg);
    const double dv = s.speed_mps - m.v0_mps;
    m.v_min_mps = std::min(m.v_min_mps, s.speed_mps);
    m.v_max_mps = std::max(m.v_max_mps, s.speed_mps);
    if (std::abs(dev) > std::abs(m.max_deviation_deg)) {
      m.max_deviation_deg = dev;
      m.t_max_deviation_s = s.t_s;
    }
    if (!m.t_maneuver_s) {
      const bool turned = std::abs(dev) > min_turn_deg;
      const bool sped = std::abs(dv) > mc.min_speed_change_mps;
      if (turned || sped) {
        // Sub-sample: where the linear change between samples crosses the limit.
        const double t_turn =
            turned ? CrossingTime(pts[k - 1].t_s, prev_dev, s.t_s, dev, min_turn_deg) : s.t_s;
        const double t_speed =
            sped ? CrossingTime(pts[k - 1].t_s, prev_dv, s.t_s, dv, mc.min_speed_change_mps)
                 : s.t_s;
        m.maneuver_is_turn = turned && (!sped || t_turn <= t_speed);
        m.t_maneuver_s = m.maneuver_is_turn ? t_turn : t_speed;
        m.r_maneuver_m = RangeAt(own, contact, *m.t_maneuver_s);
      }
    }
    prev_dev = dev;
    prev_dv = dv;
  }

  // Turn segmentation: runs of heading rate above turn_rate_min_dps, merged
  // across steady pauses shorter than turn_settle_s.
  struct Run {
    std::size_t i0, i1;
  };
  std::vector<Run> runs;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const double dt = pts[k].t_s - pts[k - 1].t_s;
    if (dt <= 0.0) continue;
    const double rate =
        std::abs(common::AngleDiff(pts[k].heading_deg, pts[k - 1].heading_deg)) / dt;
    if (rate < mc.turn_rate_min_dps) continue;
    if (!runs.empty() && pts[k - 1].t_s - pts[runs.back().i1].t_s < mc.turn_settle_s &&
        std::signbit(common::AngleDiff(pts[k].heading_deg, pts[k - 1].heading_deg)) ==
            std::signbit(common::AngleDiff(pts[runs.back().i1].heading_deg,
                                           pts[runs.back().i0].heading_deg))) {
      runs.back().i1 = k;
    } else {
      runs.push_back({k - 1, k});
    }
  }
  for (const Run& r : runs) {
    const double change = common::AngleDiff(pts[r.i1].heading_deg, pts[r.i0].heading_deg);
    if (std::abs(change) < mc.turn_min_step_deg) continue;
    m.turns.push_back({pts[r.i0].t_s, pts[r.i1].t_s, change, RangeAt(own, contact, pts[r.i0].t_s)});
    if (std::abs(change) > m.largest_turn_deg) {
      m.largest_turn_deg = std::abs(change);
      m.largest_turn_signed_deg = change;
    }
  }
  return m;
}

}  // namespace roadtest::evaluator

namespace roadtest::evaluator {
double JudgedTurnDeg(const ManeuverSummary& m) {
  if (m.turns.size() <= 1)
    return std::abs(m.max_deviation_deg) >= m.largest_turn_deg ? m.max_deviation_deg
                                                               : m.largest_turn_signed_deg;
  // Several turns: the largest one in the direction of the first, so a
  // decisive turn after a hesitant start counts, and a turn back toward the
  // route does not replace the avoiding turn.
  const bool starboard = m.turns.front().change_deg > 0.0;
  double judged = 0.0;
  for (const Turn& t : m.turns)
    if ((t.change_deg > 0.0) == starboard && std::abs(t.change_deg) > std::abs(judged))
      judged = t.change_deg;
  return judged;
}
}  // namespace roadtest::evaluator
