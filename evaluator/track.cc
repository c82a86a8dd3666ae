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
  if (empty() || s.t_s > samples_.back().t_s) {
    samples_.push_back(s);
    return true;
  }
  auto it = std::lower_bound(samples_.begin() + static_cast<std::ptrdiff_t>(head_), samples_.end(),
                             s.t_s, [](const State& a, double t) { return a.t_s < t; });
  if (it != samples_.end() && it->t_s == s.t_s) return false;
  samples_.insert(it, s);
  return true;
}

std::optional<std::size_t> Track::IndexAtOrBefore(double t_s) const {
  const auto first = samples_.begin() + static_cast<std::ptrdiff_t>(head_);
  auto it = std::upper_bound(first, samples_.end(), t_s,
                             [](double t, const State& s) { return t < s.t_s; });
  if (it == first) return std::nullopt;
  return static_cast<std::size_t>(std::distance(first, it) - 1);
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
  const State& a = (*this)[*i];
  if (a.t_s == t_s) return a;
  if (*i + 1 >= size()) return std::nullopt;
  const State& b = (*this)[*i + 1];
  if (b.t_s - a.t_s > max_gap_s_) return std::nullopt;
  return Interpolate(a, b, t_s);
}

void Track::TrimBefore(double t_s) {
  const auto i = IndexAtOrBefore(t_s);
  if (!i || *i == 0) return;
  head_ += *i;
  if (head_ >= 32 && head_ * 2 >= samples_.size()) {
    samples_.erase(samples_.begin(), samples_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
}

TrackCursor::TrackCursor(const Track& tr, double t0_s)
    : tr_(tr), i_(tr.IndexAtOrBefore(t0_s).value_or(0)) {}

std::optional<State> TrackCursor::At(double t_s) {
  if (tr_.empty()) return std::nullopt;
  Seek(t_s);
  const State& s = tr_[i_];
  if (s.t_s == t_s) return s;
  if (!Spans(t_s)) return std::nullopt;
  return Interpolate(s, tr_[i_ + 1], t_s);
}

bool TrackCursor::PosAt(double t_s, Vec2* p) {
  if (tr_.empty()) return false;
  Seek(t_s);
  const State& s = tr_[i_];
  if (s.t_s == t_s) {
    *p = s.pos_m;
    return true;
  }
  if (!Spans(t_s)) return false;
  const State& b = tr_[i_ + 1];
  const double u = (t_s - s.t_s) / (b.t_s - s.t_s);  // as Interpolate()
  *p = s.pos_m + u * (b.pos_m - s.pos_m);
  return true;
}

bool TrackCursor::Spans(double t_s) const {
  return !tr_.empty() && tr_[i_].t_s <= t_s && i_ + 1 < tr_.size() &&
         tr_[i_ + 1].t_s - tr_[i_].t_s <= tr_.max_gap_s();
}

void TrackCursor::Seek(double t_s) {
  while (i_ + 1 < tr_.size() && tr_[i_ + 1].t_s <= t_s) ++i_;
}

double TrackCursor::NextAfter(double t_s) {
  Seek(t_s);
  return i_ + 1 < tr_.size() ? tr_[i_ + 1].t_s : std::numeric_limits<double>::infinity();
}

std::optional<Cpa> ActualCpa(const Track& a, const Track& b, double t0_s, double t1_s) {
  if (a.empty() || b.empty()) return std::nullopt;
  t0_s = std::max({t0_s, a.front().t_s, b.front().t_s});
  t1_s = std::min({t1_s, a.back().t_s, b.back().t_s});
  if (t1_s < t0_s) return std::nullopt;
  // Breakpoints: window ends plus every sample time of either track inside,
  // visited in order by merging the two tracks (no sort, no binary search).
  TrackCursor ca(a, t0_s), cb(b, t0_s);
  std::optional<Cpa> best;
  auto consider = [&best](const Cpa& c) {
    if (!best || c.r_m < best->r_m) best = c;
  };
  double t = t0_s;
  Vec2 pa, pb, qa, qb;
  bool have_p = ca.PosAt(t, &pa) && cb.PosAt(t, &pb);
  if (have_p) consider({t, (pb - pa).norm()});
  while (t < t1_s) {
    const double next = std::min({ca.NextAfter(t), cb.NextAfter(t), t1_s});
    // Both must be defined at both ends and the interval must not be a gap
    // in either track (no sample lies strictly inside (t, next)).
    const bool spans = ca.Spans(t) && cb.Spans(t);
    const bool have_q = ca.PosAt(next, &qa) && cb.PosAt(next, &qb);
    if (have_p && have_q && spans) {
      consider(SegmentCpa(t, pb - pa, next, qb - qa));
    } else if (have_q) {
      consider({next, (qb - qa).norm()});
    }
    have_p = have_q;
    pa = qa;
    pb = qb;
    t = next;
  }
  return best;
}

}  // namespace roadtest::eval
