#include "evaluator/track.h"

#include <algorithm>
#include <cassert>
#include <limits>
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
  if (a.cog_deg && b.cog_deg)
    s.cog_deg = Wrap360(*a.cog_deg + u * AngleDiff(*b.cog_deg, *a.cog_deg));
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

namespace {

// Forward-only cursor over a track: the state at non-decreasing times in
// amortised O(1) (Track::At is a binary search per call).
class Cursor {
 public:
  Cursor(const Track& tr, double t0_s) : tr_(tr), i_(tr.IndexAtOrBefore(t0_s).value_or(0)) {}
  // Precondition: t_s >= every earlier argument and >= tr.front().t_s.
  std::optional<State> At(double t_s) {
    Seek(t_s);
    const State& s = tr_[i_];
    if (s.t_s == t_s) return s;
    if (!Spans(t_s)) return std::nullopt;
    return Interpolate(s, tr_[i_ + 1], t_s);
  }
  // True when (sample i, sample i+1) is an interval (not a gap) around t_s.
  bool Spans(double t_s) const {
    return tr_[i_].t_s <= t_s && i_ + 1 < tr_.size() &&
           tr_[i_ + 1].t_s - tr_[i_].t_s <= tr_.max_gap_s();
  }
  void Seek(double t_s) {
    while (i_ + 1 < tr_.size() && tr_[i_ + 1].t_s <= t_s) ++i_;
  }
  // Time of the first sample after t_s, or +inf.
  double NextAfter(double t_s) {
    Seek(t_s);
    return i_ + 1 < tr_.size() ? tr_[i_ + 1].t_s : std::numeric_limits<double>::infinity();
  }

 private:
  const Track& tr_;
  std::size_t i_;
};

}  // namespace

std::optional<Cpa> ActualCpa(const Track& a, const Track& b, double t0_s, double t1_s) {
  if (a.empty() || b.empty()) return std::nullopt;
  t0_s = std::max({t0_s, a.front().t_s, b.front().t_s});
  t1_s = std::min({t1_s, a.back().t_s, b.back().t_s});
  if (t1_s < t0_s) return std::nullopt;
  // Breakpoints: window ends plus every sample time of either track inside,
  // visited in order by merging the two tracks (no sort, no binary search).
  Cursor ca(a, t0_s), cb(b, t0_s);
  std::optional<Cpa> best;
  auto consider = [&best](const Cpa& c) {
    if (!best || c.r_m < best->r_m) best = c;
  };
  double t = t0_s;
  std::optional<State> pa = ca.At(t), pb = cb.At(t);
  if (pa && pb) consider({t, (pb->pos_m - pa->pos_m).norm()});
  while (t < t1_s) {
    const double next = std::min({ca.NextAfter(t), cb.NextAfter(t), t1_s});
    // Both must be defined at both ends and the interval must not be a gap
    // in either track (no sample lies strictly inside (t, next)).
    const bool spans = ca.Spans(t) && cb.Spans(t);
    std::optional<State> qa = ca.At(next), qb = cb.At(next);
    if (pa && pb && qa && qb && spans) {
      consider(SegmentCpa(t, pb->pos_m - pa->pos_m, next, qb->pos_m - qa->pos_m));
    } else if (qa && qb) {
      consider({next, (qb->pos_m - qa->pos_m).norm()});
    }
    pa = std::move(qa);
    pb = std::move(qb);
    t = next;
  }
  return best;
}

}  // namespace roadtest::eval
