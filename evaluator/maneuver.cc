#include "evaluator/maneuver.h"

#include <algorithm>
#include <cmath>
#include <vector>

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

// What the measurement reads of each point of a window (the state at its
// start, the samples inside it, the interpolated end when that is not a
// sample), copied once so that every pass below reads contiguous values.
struct Point {
  double t_s, heading_deg, speed_mps;
};

// The part of a change f (deviation or speed change) that persists
// (maneuver.persist_s) at each point: the value of smallest magnitude over
// [t_k, t_k + persist], 0 when the sign changes there. The window is cut at
// the last point (CPA), so a change just before CPA still counts.
std::vector<double> Held(const std::vector<Point>& pts, const std::vector<double>& f,
                         double persist) {
  std::vector<double> out(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    double v = f[k];
    for (std::size_t j = k + 1; j < f.size() && pts[j].t_s <= pts[k].t_s + persist; ++j) {
      if (std::signbit(f[j]) != std::signbit(v) || f[j] == 0.0) {
        v = 0.0;
        break;
      }
      if (std::abs(f[j]) < std::abs(v)) v = f[j];
    }
    out[k] = v;
  }
  return out;
}

// Turn segmentation of `heading` (one value per point): runs of heading rate
// above turn_rate_min_dps, merged across steady pauses shorter than
// turn_settle_s; runs smaller than turn_min_step_deg are noise.
void SegmentTurns(const std::vector<Point>& pts, const std::vector<double>& heading,
                  const Track& own, const Track& contact, const ManeuverConfig& mc,
                  ManeuverSummary* m) {
  struct Run {
    std::size_t i0, i1;
  };
  std::vector<Run> runs;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const double dt = pts[k].t_s - pts[k - 1].t_s;
    if (dt <= 0.0) continue;
    const double step = common::AngleDiff(heading[k], heading[k - 1]);
    if (std::abs(step) / dt < mc.turn_rate_min_dps) continue;
    if (!runs.empty() && pts[k - 1].t_s - pts[runs.back().i1].t_s < mc.turn_settle_s &&
        std::signbit(step) ==
            std::signbit(common::AngleDiff(heading[runs.back().i1], heading[runs.back().i0]))) {
      runs.back().i1 = k;
    } else {
      runs.push_back({k - 1, k});
    }
  }
  for (const Run& r : runs) {
    const double change = common::AngleDiff(heading[r.i1], heading[r.i0]);
    if (std::abs(change) < mc.turn_min_step_deg) continue;
    m->turns.push_back(
        {pts[r.i0].t_s, pts[r.i1].t_s, change, RangeAt(own, contact, pts[r.i0].t_s)});
    if (std::abs(change) > m->largest_turn_deg) {
      m->largest_turn_deg = std::abs(change);
      m->largest_turn_signed_deg = change;
    }
  }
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
  std::vector<Point> pts;
  pts.reserve(1 + in.size() + (end ? 1 : 0));
  auto add = [&pts](const State& x) { pts.push_back({x.t_s, x.heading_deg, x.speed_mps}); };
  add(*s0);
  for (std::size_t i = in.first; i < in.end; ++i) add(own[i]);
  if (end) add(*end);

  // Deviation and speed change at every point.
  const std::size_t n = pts.size();
  std::vector<double> dev(n), dv(n);
  for (std::size_t k = 0; k < n; ++k) {
    dev[k] = common::AngleDiff(pts[k].heading_deg, m.course0_deg);
    dv[k] = pts[k].speed_mps - m.v0_mps;
  }
  // Held values (maneuver.persist_s; with 0 every point stands as measured),
  // and the headings segmentation sees: course0 plus the held deviation, so
  // a spike and its return are no turns.
  const double persist = mc.persist_s;
  std::vector<double> held_dev, held_dv;
  if (persist > 0.0) {
    held_dev = Held(pts, dev, persist);
    held_dv = Held(pts, dv, persist);
  }
  const std::vector<double>& hdev = persist > 0.0 ? held_dev : dev;
  const std::vector<double>& hdv = persist > 0.0 ? held_dv : dv;
  std::vector<double> heading(n);
  for (std::size_t k = 0; k < n; ++k)
    heading[k] =
        persist > 0.0 && k > 0 ? common::Wrap360(m.course0_deg + hdev[k]) : pts[k].heading_deg;
  for (std::size_t k = 1; k < n; ++k) {
    const Point& s = pts[k];
    const double sdev = hdev[k], sdv = hdv[k];
    const double speed = persist > 0.0 ? m.v0_mps + sdv : s.speed_mps;
    m.v_min_mps = std::min(m.v_min_mps, speed);
    m.v_max_mps = std::max(m.v_max_mps, speed);
    if (std::abs(sdev) > std::abs(m.max_deviation_deg)) {
      m.max_deviation_deg = sdev;
      m.t_max_deviation_s = s.t_s;
    }
    if (!m.t_maneuver_s) {
      const bool turned = std::abs(sdev) > min_turn_deg;
      const bool sped = std::abs(sdv) > mc.min_speed_change_mps;
      if (turned || sped) {
        // Sub-sample: where the linear change between samples crosses the limit.
        const double t_turn =
            turned ? CrossingTime(pts[k - 1].t_s, dev[k - 1], s.t_s, dev[k], min_turn_deg) : s.t_s;
        const double t_speed =
            sped ? CrossingTime(pts[k - 1].t_s, dv[k - 1], s.t_s, dv[k], mc.min_speed_change_mps)
                 : s.t_s;
        m.maneuver_is_turn = turned && (!sped || t_turn <= t_speed);
        m.t_maneuver_s = m.maneuver_is_turn ? t_turn : t_speed;
        m.r_maneuver_m = RangeAt(own, contact, *m.t_maneuver_s);
      }
    }
  }

  SegmentTurns(pts, heading, own, contact, mc, &m);
  return m;
}

}  // namespace roadtest::evaluator

namespace roadtest::evaluator {
double JudgedTurnDeg(const ManeuverSummary& m, bool series_by_largest_turn) {
  const double dev = m.max_deviation_deg;
  if (!series_by_largest_turn || m.turns.size() <= 1 || dev == 0.0) return dev;
  // Rule 8 reading (option): the largest single turn in the direction of the
  // deviation, never more than the deviation itself.
  double largest = 0.0;
  for (const Turn& t : m.turns)
    if ((t.change_deg > 0.0) == (dev > 0.0)) largest = std::max(largest, std::abs(t.change_deg));
  return std::copysign(std::min(largest, std::abs(dev)), dev);
}
}  // namespace roadtest::evaluator
