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

#include <cstddef>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "evaluator/geometry.h"
#include "evaluator/responsibility.h"

namespace roadtest::evaluator {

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
  ~Track();
  Track(const Track& other);
  Track& operator=(const Track& other);
  Track(Track&& other) noexcept;
  Track& operator=(Track&& other) noexcept;

  const VesselInfo& info() const { return info_; }
  VesselInfo& mutable_info() { return info_; }
  double max_gap_s() const { return max_gap_s_; }

  /// Appends a sample. Precondition: s.t_s > back().t_s (callers sort first).
  void Append(const State& s);

  /// Inserts a sample in time order; false (and nothing changes) when a
  /// sample with the same time exists.
  bool InsertSorted(const State& s);

  static constexpr std::size_t kSamplesPerChunk = std::size_t{1} << 6;

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  const State& operator[](std::size_t i) const {
    const std::size_t k = head_ + i;
    return chunks_[k >> kChunkBits][k & (kChunk - 1)];
  }
  /// Samples are stored in chunks of kSamplesPerChunk. ChunkSlot(i) is the
  /// place of sample i in its chunk: sample i + 1 is at &(*this)[i] + 1 unless
  /// ChunkSlot(i) == kSamplesPerChunk - 1, so a reader stepping by pointer
  /// needs operator[] once per chunk. The address and slot of a position stay
  /// fixed: Append adds after the last, InsertSorted shifts the later samples
  /// by one position within the same storage, TrimBefore drops whole chunks
  /// and renumbers (index i becomes i - dropped, at the same address).
  std::size_t ChunkSlot(std::size_t i) const { return (head_ + i) & (kChunk - 1); }
  const State& front() const { return (*this)[0]; }
  const State& back() const { return (*this)[size_ - 1]; }

  /// Forward iterator over the samples in time order (invalidated by Append,
  /// InsertSorted and TrimBefore).
  class const_iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = State;
    using difference_type = std::ptrdiff_t;
    using pointer = const State*;
    using reference = const State&;
    const_iterator() = default;
    const_iterator(const Track* t, std::size_t i) : t_(t), i_(i) {}
    reference operator*() const { return (*t_)[i_]; }
    pointer operator->() const { return &(*t_)[i_]; }
    const_iterator& operator++() {
      ++i_;
      return *this;
    }
    const_iterator operator++(int) {
      const_iterator c = *this;
      ++i_;
      return c;
    }
    bool operator==(const const_iterator& o) const { return i_ == o.i_; }

   private:
    const Track* t_ = nullptr;
    std::size_t i_ = 0;
  };
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size_}; }
  /// The samples in time order, for `for (const State& s : t.samples())`.
  const Track& samples() const { return *this; }

  /// State at time t (interpolated), or nullopt outside the track or in a gap.
  std::optional<State> At(double t_s) const { return At(t_s, max_gap_s_); }
  /// The same with another gap limit (s, > 0; +inf: interpolate across any
  /// gap), for the CPA estimated across a gap beyond the limit (encounter.h).
  std::optional<State> At(double t_s, double max_gap_s) const;

  /// Length, s, of the interval between consecutive samples that contains
  /// t_s strictly inside; 0 at a sample time and outside the track. Tells
  /// whether a CPA lies in a bridged gap (EncounterResult::cpa_interpolated).
  double IntervalAt(double t_s) const;

  /// The longest interval between consecutive samples among those that
  /// overlap [t0_s, t1_s] (0 when none does), s.
  double LongestInterval(double t0_s, double t1_s) const;

  /// Index of the last sample with time <= t_s, or nullopt when t_s < front.
  std::optional<std::size_t> IndexAtOrBefore(double t_s) const;

  /// Indices [first, end) of the samples with after_s < t <= up_to_s (empty
  /// when up_to_s <= after_s).
  struct Range {
    std::size_t first = 0, end = 0;
    std::size_t size() const { return end - first; }
  };
  Range SamplesIn(double after_s, double up_to_s) const;

  /// Drops samples that are no longer needed to interpolate at times >= t_s
  /// (keeps the last sample at or before t_s). Used to bound streaming memory.
  void TrimBefore(double t_s);

  /// Storage that tracks dropped while views made before may still read it.
  /// It is handed back for reuse when the Retired is destroyed or released:
  /// until then every sample in it stays as it was.
  class Retired {
   public:
    Retired() = default;
    ~Retired() { Release(); }
    Retired(Retired&& other) noexcept;
    Retired& operator=(Retired&& other) noexcept;
    Retired(const Retired&) = delete;
    Retired& operator=(const Retired&) = delete;
    bool empty() const { return chunks_.empty(); }
    /// Chunks of kSamplesPerChunk samples held.
    std::size_t chunks() const { return chunks_.size(); }
    void Release();

   private:
    friend class Track;
    std::vector<State*> chunks_;
  };
  /// TrimBefore(t_s), except that the storage dropped goes to *retired
  /// instead of back for reuse: a view made before stays valid until
  /// *retired is released (EncounterEngine trims while closed encounters are
  /// being scored from views).
  void TrimBefore(double t_s, Retired* retired);

  /// A read-only view of the samples held now, without copying them: it
  /// shares this track's storage and reads exactly what this track reads
  /// today. Valid until storage of this track is handed back for reuse
  /// (TrimBefore without a Retired, the release of the Retired given to
  /// TrimBefore, assignment, destruction) or a sample the view holds moves
  /// (InsertSorted before the view's last sample); Append, which writes past
  /// the view's samples, is allowed. EncounterEngine hands views to the
  /// threads that evaluate closed encounters (Options::threads). The view's
  /// own Append, InsertSorted and TrimBefore are not allowed; a copy of a
  /// view is an ordinary track with its own samples.
  Track View() const;
  bool is_view() const { return !owns_; }

  /// While at least one PrefaultAhead lives (in the whole process), a thread
  /// of its own maps and touches the next slab of the process-wide sample
  /// storage before any track needs it, so that the first-touch page faults
  /// (the kernel zeroing fresh memory) are paid on that thread, not on the
  /// one that appends. EncounterEngine holds one when Options::threads > 1;
  /// while none is held, a track faults its storage in itself. At most one
  /// slab (8 MiB) is prepared ahead of need, and none is ever returned.
  class PrefaultAhead {
   public:
    PrefaultAhead();
    ~PrefaultAhead();
    PrefaultAhead(const PrefaultAhead&) = delete;
    PrefaultAhead& operator=(const PrefaultAhead&) = delete;
  };
  /// The process-wide sample storage so far: 8 MiB slabs carved into chunks,
  /// and how many of them a PrefaultAhead helper prepared.
  struct StorageStats {
    std::size_t slabs = 0, prefaulted = 0;
  };
  static StorageStats storage_stats();

  /// What the vessel is under Rule 18 (responsibility.h), as it changes over
  /// the track: each change holds from its time to the next. Before the first
  /// (and in a track without any) the vessel is power-driven.
  struct KindChange {
    double t_s;
    VesselKind kind;
  };
  /// The kind of the sample at t_s, which lies in [front, back] (a sample
  /// appended or inserted there): it holds from t_s to the next sample, and
  /// the kind from the next sample on is unchanged. O(1) for the last sample.
  void SetSampleKind(double t_s, VesselKind kind);
  VesselKind KindAt(double t_s) const;
  const std::vector<KindChange>& kind_changes() const { return kinds_; }
  /// The first kind other than power-driven the track takes; nullopt when
  /// it is power-driven throughout (Rule 18 does not concern it).
  std::optional<VesselKind> FirstNonPowerKind() const;
  /// Sets the kind from t_s to the next change (replacing one at t_s).
  void SetKindFrom(double t_s, VesselKind kind);

 private:
  // Samples live in fixed chunks of kChunk from a process-wide pool
  // (track.cc): appending never copies earlier samples, trimming hands whole
  // chunks back for reuse, and the pool backs them with transparent huge
  // pages where the kernel allows: otherwise first-touch page faults dominate
  // the cost of streaming a large file (docs/performance.md).
  static constexpr std::size_t kChunkBits = 6;
  static constexpr std::size_t kChunk = std::size_t{1} << kChunkBits;
  static_assert(kChunk == kSamplesPerChunk);
  State& Slot(std::size_t i) {
    const std::size_t k = head_ + i;
    return chunks_[k >> kChunkBits][k & (kChunk - 1)];
  }
  void PushSlot(const State& s);  // appends without checks
  void Release();

  VesselInfo info_;
  double max_gap_s_;
  std::vector<KindChange> kinds_;  // time order, no two in a row of one kind
  std::vector<State*> chunks_;
  State* tail_ = nullptr;  // chunks_.back()
  std::size_t head_ = 0;   // index of the first sample in chunks_[0]
  std::size_t size_ = 0;
  bool owns_ = true;  // false for View(): the chunks belong to another track
};

/// Interpolates between two states at t (a.t_s <= t <= b.t_s); headings and
/// COG the short way round.
State Interpolate(const State& a, const State& b, double t_s);

/// Interpolate(a, b, t_s).pos_m alone, for the loops that need only positions.
inline Vec2 InterpolatePos(const State& a, const State& b, double t_s) {
  const double span = b.t_s - a.t_s;
  const double u = span > 0.0 ? (t_s - a.t_s) / span : 0.0;
  return a.pos_m + u * (b.pos_m - a.pos_m);
}

/// Forward-only reader of a track: the values of Track::At at non-decreasing
/// times in amortised O(1) instead of a binary search per call. Valid while
/// the track is not modified.
class TrackCursor {
 public:
  /// Starts at the sample at or before t0_s (or the first). Gaps are
  /// intervals longer than `max_gap_s` (default: the track's own limit).
  TrackCursor(const Track& tr, double t0_s);
  TrackCursor(const Track& tr, double t0_s, double max_gap_s);

  /// Track::At(t_s). Precondition: t_s >= every earlier argument to At,
  /// PosAt, Seek and NextAfter.
  std::optional<State> At(double t_s);
  /// The position of Track::At(t_s) only (cheaper); false where At is nullopt.
  bool PosAt(double t_s, Vec2* pos_m);
  /// True when the current sample (where the last At, PosAt, Seek or
  /// NextAfter left the cursor; Spans itself does not move it) and the next
  /// one bracket t_s without a gap.
  bool Spans(double t_s) const {
    return cur_ != nullptr && cur_->t_s <= t_s && next_ != nullptr &&
           next_->t_s - cur_->t_s <= max_gap_s_;
  }
  /// Moves to the last sample at or before t_s.
  void Seek(double t_s) {
    while (next_ != nullptr && next_->t_s <= t_s) Step();
  }
  /// Time of the first sample after t_s, or +inf.
  double NextAfter(double t_s) {
    Seek(t_s);
    return next_ != nullptr ? next_->t_s : std::numeric_limits<double>::infinity();
  }
  /// The current sample and the one after it (nullptr past the ends), for
  /// loops that walk two tracks sample by sample (ActualCpa).
  const State* current() const { return cur_; }
  const State* following() const { return next_; }
  /// Moves to the following sample. Precondition: following() != nullptr.
  void Advance() { Step(); }
  /// The gap limit: an interval longer than this is a gap.
  double max_gap_s() const { return max_gap_s_; }

 private:
  void Step() {
    ++i_;
    cur_ = next_;
    next_ = i_ + 1 < tr_.size() ? &tr_[i_ + 1] : nullptr;
  }
  const Track& tr_;
  double max_gap_s_;
  std::size_t i_;
  // &tr_[i_] and &tr_[i_ + 1] (nullptr past the end): samples do not move
  // while the track is unchanged, so they are looked up once per step.
  const State* cur_ = nullptr;
  const State* next_ = nullptr;
};

/// Actual closest approach of two tracks over [t0_s, t1_s]: the minimum range
/// over every interval between consecutive sample times of either track where
/// both are defined, solved exactly on each interval (both move linearly
/// there). nullopt when the two tracks never overlap in the window.
std::optional<Cpa> ActualCpa(const Track& a, const Track& b, double t0_s, double t1_s);
/// The same with another gap limit for both tracks (s; +inf bridges every
/// gap linearly: the CPA estimated across a gap, encounter.h).
std::optional<Cpa> ActualCpa(const Track& a, const Track& b, double t0_s, double t1_s,
                             double max_gap_s);

}  // namespace roadtest::evaluator
