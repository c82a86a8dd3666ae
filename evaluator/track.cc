#include "evaluator/track.h"

#include <algorithm>
#include <cassert>
#include <vector>

#include "evaluator/angles.h"

namespace roadtest::eval {

Track::Track(VesselInfo info, double max_gap_s) : info_(std::move(info)), max_gap_s_(max_gap_s) {}

void Track::Append(const State& s) {
  assert(samples_.empty() || s.t_s > samples_.back().t_s);
  samples_.push_back(s);
}

bool Track::InsertSorted(const State& s) {
  if (samples_.empty() || s.t_s > samples_.back().t_s) {
    samples_.push_back(s);
    return true;
  }
  auto it = std::lower_bound(samples_.begin(), samples_.end(), s.t_s,
                             [](const State& a, double t) { return a.t_s < t; });
  if (it != samples_.end() && it->t_s == s.t_s) return false;
  samples_.insert(it, s);
  return true;
}

std::optional<std::size_t> Track::IndexAtOrBefore(double t_s) const {
  auto it = std::upper_bound(samples_.begin(), samples_.end(), t_s,
                             [](double t, const State& s) { return t < s.t_s; });
  if (it == samples_.begin()) return std::nullopt;
  return static_cast<std::size_t>(std::distance(samples_.begin(), it) - 1);
}

State Interpolate(const State& a, const State& b, double t_s) {
  const double span = b.t_s - a.t_s;
  const double u = span > 0.0 ? (t_s - a.t_s) / span : 0.0;
  State s;
  s.t_s = t_s;
  s.pos_m = a.pos_m + u * (b.pos_m - a.pos_m);
  s.heading_deg = Wrap360(a.heading_deg + u * AngleDiff(b.heading_deg, a.heading_deg));
  s.speed_mps = a.speed_mps + u * (b.speed_mps - a.speed_mps);
  if (a.cog_deg && b.cog_deg) s.cog_deg = Wrap360(*a.cog_deg + u * AngleDiff(*b.cog_deg, *a.cog_deg));
  if (a.sog_mps && b.sog_mps) s.sog_mps = *a.sog_mps + u * (*b.sog_mps - *a.sog_mps);
  return s;
}

std::optional<State> Track::At(double t_s) const {
  const auto i = IndexAtOrBefore(t_s);
  if (!i) return std::nullopt;
  const State& a = samples_[*i];
  if (a.t_s == t_s) return a;
  if (*i + 1 >= samples_.size()) return std::nullopt;
  const State& b = samples_[*i + 1];
  if (b.t_s - a.t_s > max_gap_s_) return std::nullopt;
  return Interpolate(a, b, t_s);
}

void Track::TrimBefore(double t_s) {
  const auto i = IndexAtOrBefore(t_s);
  if (!i || *i == 0) return;
  samples_.erase(samples_.begin(), samples_.begin() + static_cast<std::ptrdiff_t>(*i));
}

std::optional<Cpa> ActualCpa(const Track& a, const Track& b, double t0_s, double t1_s) {
  if (a.empty() || b.empty()) return std::nullopt;
  t0_s = std::max({t0_s, a.front().t_s, b.front().t_s});
  t1_s = std::min({t1_s, a.back().t_s, b.back().t_s});
  if (t1_s < t0_s) return std::nullopt;
  // Breakpoints: window ends plus every sample time of either track inside.
  std::vector<double> times{t0_s, t1_s};
  for (const Track* tr : {&a, &b}) {
    for (auto i = tr->IndexAtOrBefore(t0_s).value_or(0); i < tr->size(); ++i) {
      const double t = (*tr)[i].t_s;
      if (t > t1_s) break;
      if (t > t0_s) times.push_back(t);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());

  std::optional<Cpa> best;
  std::optional<State> pa = a.At(times[0]), pb = b.At(times[0]);
  auto consider = [&best](const Cpa& c) {
    if (!best || c.r_m < best->r_m) best = c;
  };
  if (pa && pb) consider({times[0], (pb->pos_m - pa->pos_m).norm()});
  for (std::size_t k = 1; k < times.size(); ++k) {
    std::optional<State> qa = a.At(times[k]), qb = b.At(times[k]);
    // Both must be defined at both ends and the interval must not be a gap
    // in either track (midpoint check: a gap has no value inside it).
    const double mid = 0.5 * (times[k - 1] + times[k]);
    if (pa && pb && qa && qb && a.At(mid) && b.At(mid)) {
      consider(SegmentCpa(times[k - 1], pb->pos_m - pa->pos_m, times[k], qb->pos_m - qa->pos_m));
    } else if (qa && qb) {
      consider({times[k], (qb->pos_m - qa->pos_m).norm()});
    }
    pa = std::move(qa);
    pb = std::move(qb);
  }
  return best;
}

}  // namespace roadtest::eval
