// Time-ordered vessel tracks with gap-aware interpolation, and the actual CPA
// of two tracks with sub-sample accuracy.
//
// A Track is a sequence of States (geometry.h) in strictly increasing time.
// Between two samples less than `max_gap_s` apart the vessel moves linearly
// (position, speed) and turns the short way round (heading, COG). Across a
// longer gap the track has no value: it is never interpolated.
//
// Example:
//   Track t({.id = "alpha"}, /*max_gap_s=*/30);
//   t.Append({.t_s = 0, .pos_m = {0, 0}, .heading_deg = 350, .speed_mps = 5});
//   t.Append({.t_s = 10, .pos_m = {0, 50}, .heading_deg = 10, .speed_mps = 5});
//   t.At(5)->heading_deg;  // 0: interpolated through north, not through 180
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "evaluator/geometry.h"

namespace roadtest::eval {

/// Static description of a vessel, from the log or a ship register.
struct VesselInfo {
  std::string id;                  ///< unique id in the log (name, MMSI, ...)
  std::string name;                ///< human-readable name, may be empty
  std::string type;                ///< vessel type as recorded ("cargo", "usv", ...), may be empty
  std::optional<double> length_m;  ///< overall length, metres
};

class Track {
 public:
  /// `max_gap_s`: samples further apart than this are a gap (> 0).
  explicit Track(VesselInfo info = {}, double max_gap_s = 60.0);

  const VesselInfo& info() const { return info_; }
  VesselInfo& mutable_info() { return info_; }
  double max_gap_s() const { return max_gap_s_; }

  /// Appends a sample. Precondition: s.t_s > back().t_s (callers sort first).
  void Append(const State& s);

  /// Inserts a sample in time order; false (and nothing changes) when a
  /// sample with the same time exists.
  bool InsertSorted(const State& s);

  bool empty() const { return size() == 0; }
  std::size_t size() const { return samples_.size() - head_; }
  const State& operator[](std::size_t i) const { return samples_[head_ + i]; }
  const State& front() const { return samples_[head_]; }
  const State& back() const { return samples_.back(); }
  /// The samples in time order (contiguous; invalidated by Append,
  /// InsertSorted and TrimBefore).
  std::span<const State> samples() const { return {samples_.data() + head_, size()}; }

  /// State at time t (interpolated), or nullopt outside the track or in a gap.
  std::optional<State> At(double t_s) const;

  /// Index of the last sample with time <= t_s, or nullopt when t_s < front.
  std::optional<std::size_t> IndexAtOrBefore(double t_s) const;

  /// Drops samples that are no longer needed to interpolate at times >= t_s
  /// (keeps the last sample at or before t_s). Used to bound streaming memory.
  void TrimBefore(double t_s);

 private:
  VesselInfo info_;
  double max_gap_s_;
  // samples_[head_..] are the track; the dropped prefix is compacted away
  // once it is at least half the buffer (amortised O(1) per sample, and the
  // buffer is reused instead of freed and reallocated as a deque would).
  std::vector<State> samples_;
  std::size_t head_ = 0;
};

/// Interpolates between two states at t (a.t_s <= t <= b.t_s); headings and
/// COG the short way round.
State Interpolate(const State& a, const State& b, double t_s);

/// Forward-only reader of a track: the values of Track::At at non-decreasing
/// times in amortised O(1) instead of a binary search per call. Valid while
/// the track is not modified.
class TrackCursor {
 public:
  /// Starts at the sample at or before t0_s (or the first).
  TrackCursor(const Track& tr, double t0_s);

  /// Track::At(t_s). Precondition: t_s >= every earlier argument to At,
  /// PosAt, Seek and NextAfter.
  std::optional<State> At(double t_s);
  /// The position of Track::At(t_s) only (cheaper); false where At is nullopt.
  bool PosAt(double t_s, Vec2* pos_m);
  /// True when the current sample and the next bracket t_s without a gap.
  bool Spans(double t_s) const;
  /// Moves to the last sample at or before t_s.
  void Seek(double t_s);
  /// Time of the first sample after t_s, or +inf.
  double NextAfter(double t_s);

 private:
  const Track& tr_;
  std::size_t i_;
};

/// Actual closest approach of two tracks over [t0_s, t1_s]: the minimum range
/// over every interval between consecutive sample times of either track where
/// both are defined, solved exactly on each interval (both move linearly
/// there). nullopt when the two tracks never overlap in the window.
std::optional<Cpa> ActualCpa(const Track& a, const Track& b, double t0_s, double t1_s);

}  // namespace roadtest::eval
