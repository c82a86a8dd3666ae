#include "evaluator/track.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <thread>
#include <type_traits>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

#include "common/angles.h"

namespace roadtest::evaluator {

namespace {

// Chunks are raw storage: slots are constructed when pushed and never destroyed.
static_assert(std::is_trivially_destructible_v<State>);

// Process-wide free list of sample chunks, carved from large slabs that are
// advised as transparent huge pages (one page fault per 2 MiB instead of per
// 4 KiB). Slabs are never returned to the system; chunks are reused. While
// Track::PrefaultAhead is held, a helper thread keeps the next slab mapped
// and touched (`spare_`), so that Refill finds it ready.
class ChunkPool {
 public:
  static constexpr std::size_t kChunkBytes = sizeof(State) << 6;  // Track::kChunk samples
  State* Get() {
    std::unique_lock<std::mutex> lock(mu_);
    if (free_.empty()) Refill(lock);
    State* c = free_.back();
    free_.pop_back();
    return c;
  }
  // Hands chunks back for reuse, under one lock.
  void Put(const std::vector<State*>& chunks, std::size_t n) {
    std::lock_guard<std::mutex> lock(mu_);
    free_.insert(free_.end(), chunks.begin(), chunks.begin() + static_cast<std::ptrdiff_t>(n));
  }

  Track::StorageStats stats() {
    std::lock_guard<std::mutex> lock(mu_);
    return stats_;
  }

  void StartAhead() {
    std::lock_guard<std::mutex> control(control_mu_);
    if (ahead_users_++ > 0) return;
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = false;
      helper_running_ = true;
    }
    try {
      helper_ = std::thread([this] { Prepare(); });
    } catch (...) {  // no thread: the pool maps slabs itself, as without
      {
        std::lock_guard<std::mutex> lock(mu_);
        helper_running_ = false;
      }
      cv_.notify_all();  // a Refill may be waiting for the helper
    }
  }
  void StopAhead() {
    std::lock_guard<std::mutex> control(control_mu_);
    if (--ahead_users_ > 0) return;
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
    }
    cv_.notify_all();
    if (helper_.joinable()) helper_.join();
    // A slab prepared and not yet taken stays in spare_ for the next Refill.
  }

 private:
  static constexpr std::size_t kHuge = std::size_t{2} << 20;
  static constexpr std::size_t kSlab = std::size_t{8} << 20;
  static constexpr std::size_t kPage = 4096;

  static std::byte* MapSlab() {
#ifdef __linux__
    void* p =
        ::mmap(nullptr, kSlab + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    const auto aligned = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
    // The huge-page boundary inside the mapping: arithmetic on the address is
    // the point here, so the cast back is intended.
    auto* base = reinterpret_cast<std::byte*>(aligned);  // NOLINT(performance-no-int-to-ptr)
    (void)::madvise(base, kSlab, MADV_HUGEPAGE);         // best effort: THP may be off
    return base;
#else
    return static_cast<std::byte*>(::operator new(kSlab));
#endif
  }

  // Under mu_ (held by `lock`, which may be released while waiting).
  void Refill(std::unique_lock<std::mutex>& lock) {
    cv_.wait(lock, [&] { return !free_.empty() || spare_ != nullptr || !helper_running_; });
    if (!free_.empty()) return;  // chunks came back meanwhile
    std::byte* base = spare_;
    if (base != nullptr) {
      spare_ = nullptr;
      cv_.notify_all();  // the helper prepares the next
    } else {
      base = MapSlab();  // no helper, or it could not map: the error is ours
    }
    ++stats_.slabs;
    // Pushed from the top down, so that they are handed out in address order.
    for (std::size_t off = kSlab / kChunkBytes * kChunkBytes; off >= kChunkBytes;) {
      off -= kChunkBytes;
      free_.push_back(reinterpret_cast<State*>(base + off));
    }
  }

  // The helper thread: keeps one slab mapped and touched in spare_.
  void Prepare() {
    std::unique_lock<std::mutex> lock(mu_);
    for (;;) {
      cv_.wait(lock, [&] { return stop_ || spare_ == nullptr; });
      if (stop_) break;
      lock.unlock();
      std::byte* base = nullptr;
      try {
        base = MapSlab();
        // One write a page makes the kernel back (and zero) all of it now;
        // under THP the first write of each 2 MiB does.
        for (std::size_t off = 0; off < kSlab; off += kPage)
          *reinterpret_cast<volatile std::byte*>(base + off) = std::byte{0};
      } catch (const std::bad_alloc&) {
        lock.lock();
        break;  // stopped: Refill maps (and reports) it itself
      }
      lock.lock();
      spare_ = base;
      ++stats_.prefaulted;
      cv_.notify_all();
    }
    helper_running_ = false;
    lock.unlock();
    cv_.notify_all();
  }

  std::mutex mu_;
  std::condition_variable cv_;
  Track::StorageStats stats_;    // under mu_
  std::vector<State*> free_;     // under mu_
  std::byte* spare_ = nullptr;   // under mu_: a prepared slab, not carved yet
  bool stop_ = false;            // under mu_
  bool helper_running_ = false;  // under mu_
  std::mutex control_mu_;        // serialises StartAhead and StopAhead
  int ahead_users_ = 0;          // under control_mu_
  std::thread helper_;           // under control_mu_
};

ChunkPool& Pool() {
  static ChunkPool* pool = new ChunkPool;  // never destroyed: tracks may outlive statics
  return *pool;
}

}  // namespace

Track::Track(VesselInfo info, double max_gap_s) : info_(std::move(info)), max_gap_s_(max_gap_s) {}

Track::~Track() { Release(); }

Track::StorageStats Track::storage_stats() { return Pool().stats(); }

Track::PrefaultAhead::PrefaultAhead() { Pool().StartAhead(); }
Track::PrefaultAhead::~PrefaultAhead() { Pool().StopAhead(); }

void Track::Release() {
  if (owns_) Pool().Put(chunks_, chunks_.size());
  owns_ = true;
  chunks_.clear();
  tail_ = nullptr;
  head_ = size_ = 0;
}

Track::Track(const Track& other)
    : info_(other.info_), max_gap_s_(other.max_gap_s_), kinds_(other.kinds_) {
  for (const State& s : other) PushSlot(s);
}

Track& Track::operator=(const Track& other) {
  if (this == &other) return *this;
  Release();
  info_ = other.info_;
  max_gap_s_ = other.max_gap_s_;
  kinds_ = other.kinds_;
  for (const State& s : other) PushSlot(s);
  return *this;
}

Track::Track(Track&& other) noexcept
    : info_(std::move(other.info_)),
      max_gap_s_(other.max_gap_s_),
      kinds_(std::move(other.kinds_)),
      chunks_(std::move(other.chunks_)),
      tail_(other.tail_),
      head_(other.head_),
      size_(other.size_),
      owns_(other.owns_) {
  other.owns_ = true;
  other.chunks_.clear();
  other.tail_ = nullptr;
  other.head_ = other.size_ = 0;
}

Track& Track::operator=(Track&& other) noexcept {
  if (this == &other) return *this;
  Release();
  info_ = std::move(other.info_);
  max_gap_s_ = other.max_gap_s_;
  kinds_ = std::move(other.kinds_);
  chunks_ = std::move(other.chunks_);
  tail_ = other.tail_;
  head_ = other.head_;
  size_ = other.size_;
  owns_ = other.owns_;
  other.owns_ = true;
  other.chunks_.clear();
  other.tail_ = nullptr;
  other.head_ = other.size_ = 0;
  return *this;
}

Track Track::View() const {
  Track v(info_, max_gap_s_);
  v.kinds_ = kinds_;
  // Only the chunks that hold samples: a later Append of this track may add
  // chunks, which the view does not see.
  const std::size_t used = size_ == 0 ? 0 : ((head_ + size_ - 1) >> kChunkBits) + 1;
  v.chunks_.assign(chunks_.begin(), chunks_.begin() + static_cast<std::ptrdiff_t>(used));
  v.tail_ = v.chunks_.empty() ? nullptr : v.chunks_.back();
  v.head_ = head_;
  v.size_ = size_;
  v.owns_ = false;
  return v;
}

void Track::PushSlot(const State& s) {
  assert(owns_);
  const std::size_t k = head_ + size_;
  if (k == chunks_.size() * kChunk) chunks_.push_back(tail_ = Pool().Get());
  // Into the last chunk through tail_: no load from chunks_ (often a cache
  // miss when rows of many vessels interleave).
  std::construct_at(tail_ + (k & (kChunk - 1)), s);
  ++size_;
}

void Track::Append(const State& s) {
  assert(empty() || s.t_s > back().t_s);
  PushSlot(s);
}

bool Track::InsertSorted(const State& s) {
  if (empty() || s.t_s > back().t_s) {
    PushSlot(s);
    return true;
  }
  // First sample with t >= s.t_s (binary search over indices).
  std::size_t lo = 0, hi = size_;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if ((*this)[mid].t_s < s.t_s)
      lo = mid + 1;
    else
      hi = mid;
  }
  if ((*this)[lo].t_s == s.t_s) return false;
  PushSlot(back());
  for (std::size_t j = size_ - 2; j > lo; --j) Slot(j) = Slot(j - 1);
  Slot(lo) = s;
  return true;
}

std::optional<VesselKind> Track::FirstNonPowerKind() const {
  for (const KindChange& k : kinds_)
    if (k.kind != VesselKind::kPowerDriven) return k.kind;
  return std::nullopt;
}

VesselKind Track::KindAt(double t_s) const {
  if (kinds_.empty() || t_s < kinds_.front().t_s) return VesselKind::kPowerDriven;
  if (t_s >= kinds_.back().t_s) return kinds_.back().kind;
  const auto it = std::upper_bound(kinds_.begin(), kinds_.end(), t_s,
                                   [](double t, const KindChange& c) { return t < c.t_s; });
  return std::prev(it)->kind;
}

void Track::SetKindFrom(double t_s, VesselKind kind) {
  auto it = std::lower_bound(kinds_.begin(), kinds_.end(), t_s,
                             [](const KindChange& c, double t) { return c.t_s < t; });
  if (it != kinds_.end() && it->t_s == t_s)
    it->kind = kind;
  else
    it = kinds_.insert(it, {t_s, kind});
  // No two changes in a row of one kind, none to power-driven at the start.
  const auto i = static_cast<std::size_t>(it - kinds_.begin());
  if (i + 1 < kinds_.size() && kinds_[i + 1].kind == kind)
    kinds_.erase(kinds_.begin() + static_cast<std::ptrdiff_t>(i + 1));
  const VesselKind before = i == 0 ? VesselKind::kPowerDriven : kinds_[i - 1].kind;
  if (before == kind) kinds_.erase(kinds_.begin() + static_cast<std::ptrdiff_t>(i));
}

void Track::SetSampleKind(double t_s, VesselKind kind) {
  // The common case: at or after the last change, of the kind in force there.
  const bool after_last = kinds_.empty() || t_s >= kinds_.back().t_s;
  if (after_last && kind == (kinds_.empty() ? VesselKind::kPowerDriven : kinds_.back().kind))
    return;
  if (!empty() && t_s < back().t_s) {
    // Keep the next sample's kind: it holds from that sample on.
    const auto i = IndexAtOrBefore(t_s);
    const std::size_t next = i ? *i + 1 : 0;
    if (next < size_) {
      const double t_next = (*this)[next].t_s;
      const VesselKind after = KindAt(t_next);
      SetKindFrom(t_s, kind);
      SetKindFrom(t_next, after);
      return;
    }
  }
  SetKindFrom(t_s, kind);
}

std::optional<std::size_t> Track::IndexAtOrBefore(double t_s) const {
  // Number of samples with t <= t_s (upper bound over indices).
  std::size_t lo = 0, hi = size_;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (t_s < (*this)[mid].t_s)
      hi = mid;
    else
      lo = mid + 1;
  }
  if (lo == 0) return std::nullopt;
  return lo - 1;
}

State Interpolate(const State& a, const State& b, double t_s) {
  const double span = b.t_s - a.t_s;
  const double u = span > 0.0 ? (t_s - a.t_s) / span : 0.0;
  State s;
  s.t_s = t_s;
  s.pos_m = InterpolatePos(a, b, t_s);
  s.heading_deg =
      common::Wrap360(a.heading_deg + u * common::AngleDiff(b.heading_deg, a.heading_deg));
  s.speed_mps = a.speed_mps + u * (b.speed_mps - a.speed_mps);
  if (a.cog_deg && b.cog_deg)
    s.cog_deg = common::Wrap360(*a.cog_deg + u * common::AngleDiff(*b.cog_deg, *a.cog_deg));
  if (a.sog_mps && b.sog_mps) s.sog_mps = *a.sog_mps + u * (*b.sog_mps - *a.sog_mps);
  return s;
}

Track::Range Track::SamplesIn(double after_s, double up_to_s) const {
  // Samples after `after_s` start just past the last one at or before it;
  // those up to `up_to_s` end just past the last one at or before that.
  const auto a = IndexAtOrBefore(after_s), b = IndexAtOrBefore(up_to_s);
  const std::size_t first = a ? *a + 1 : 0;
  return {first, std::max(first, b ? *b + 1 : 0)};
}

std::optional<State> Track::At(double t_s, double max_gap_s) const {
  const auto i = IndexAtOrBefore(t_s);
  if (!i) return std::nullopt;
  const State& a = (*this)[*i];
  if (a.t_s == t_s) return a;
  if (*i + 1 >= size()) return std::nullopt;
  const State& b = (*this)[*i + 1];
  if (b.t_s - a.t_s > max_gap_s) return std::nullopt;
  return Interpolate(a, b, t_s);
}

double Track::IntervalAt(double t_s) const {
  const auto i = IndexAtOrBefore(t_s);
  if (!i) return 0.0;
  const State& a = (*this)[*i];
  if (a.t_s == t_s || *i + 1 >= size()) return 0.0;  // on a sample, or after the last
  return (*this)[*i + 1].t_s - a.t_s;
}

double Track::LongestInterval(double t0_s, double t1_s) const {
  if (size_ < 2 || t1_s < t0_s) return 0.0;
  // Intervals [s_k, s_k+1] with s_k+1 > t0 and s_k < t1: from the last
  // sample at or before t0 (or the first) to the first sample at or after t1.
  std::size_t k = IndexAtOrBefore(t0_s).value_or(0);
  double longest = 0.0;
  for (double t = (*this)[k].t_s; k + 1 < size_ && t < t1_s; ++k) {
    const double next = (*this)[k + 1].t_s;  // each sample read once
    longest = std::max(longest, next - t);
    t = next;
  }
  return longest;
}

void Track::TrimBefore(double t_s) { TrimBefore(t_s, nullptr); }

Track::Retired::Retired(Retired&& other) noexcept : chunks_(std::move(other.chunks_)) {
  other.chunks_.clear();
}

Track::Retired& Track::Retired::operator=(Retired&& other) noexcept {
  if (this != &other) {
    Release();
    chunks_ = std::move(other.chunks_);
    other.chunks_.clear();
  }
  return *this;
}

void Track::Retired::Release() {
  Pool().Put(chunks_, chunks_.size());
  chunks_.clear();
}

void Track::TrimBefore(double t_s, Retired* retired) {
  assert(owns_);
  const auto i = IndexAtOrBefore(t_s);
  if (!i || *i == 0) return;
  const std::size_t drop = (head_ + *i) >> kChunkBits;
  // The one step that can throw (bad_alloc) comes first, before the track
  // changes: a chunk is never owned by both the track and *retired.
  if (retired != nullptr)
    retired->chunks_.insert(retired->chunks_.end(), chunks_.begin(),
                            chunks_.begin() + static_cast<std::ptrdiff_t>(drop));
  // Changes before the new first sample: the last of them still holds there.
  const double t_front = (*this)[*i].t_s;
  std::size_t before = 0;
  while (before < kinds_.size() && kinds_[before].t_s <= t_front) ++before;
  if (before > 1)
    kinds_.erase(kinds_.begin(), kinds_.begin() + static_cast<std::ptrdiff_t>(before - 1));
  head_ += *i;
  size_ -= *i;
  if (drop == 0) return;
  if (retired == nullptr) Pool().Put(chunks_, drop);
  chunks_.erase(chunks_.begin(), chunks_.begin() + static_cast<std::ptrdiff_t>(drop));
  head_ &= kChunk - 1;
}

TrackCursor::TrackCursor(const Track& tr, double t0_s) : TrackCursor(tr, t0_s, tr.max_gap_s()) {}

TrackCursor::TrackCursor(const Track& tr, double t0_s, double max_gap_s)
    : tr_(tr), max_gap_s_(max_gap_s), i_(tr.IndexAtOrBefore(t0_s).value_or(0)) {
  if (!tr_.empty()) cur_ = &tr_[i_];
  if (i_ + 1 < tr_.size()) next_ = &tr_[i_ + 1];
}

std::optional<State> TrackCursor::At(double t_s) {
  if (cur_ == nullptr) return std::nullopt;
  Seek(t_s);
  if (cur_->t_s == t_s) return *cur_;
  if (!Spans(t_s)) return std::nullopt;
  return Interpolate(*cur_, *next_, t_s);
}

bool TrackCursor::PosAt(double t_s, Vec2* p) {
  if (cur_ == nullptr) return false;
  Seek(t_s);
  if (cur_->t_s == t_s) {
    *p = cur_->pos_m;
    return true;
  }
  if (!Spans(t_s)) return false;
  *p = InterpolatePos(*cur_, *next_, t_s);
  return true;
}

std::optional<Cpa> ActualCpa(const Track& a, const Track& b, double t0_s, double t1_s) {
  if (a.empty() || b.empty()) return std::nullopt;
  // Each track with its own limit (they are the same in the engine).
  return ActualCpa(a, b, t0_s, t1_s, std::numeric_limits<double>::quiet_NaN());
}

std::optional<Cpa> ActualCpa(const Track& a, const Track& b, double t0_s, double t1_s,
                             double max_gap_s) {
  if (a.empty() || b.empty()) return std::nullopt;
  t0_s = std::max({t0_s, a.front().t_s, b.front().t_s});
  t1_s = std::min({t1_s, a.back().t_s, b.back().t_s});
  if (t1_s < t0_s) return std::nullopt;
  // Breakpoints: window ends plus every sample time of either track inside,
  // visited in order by merging the two tracks (no sort, no binary search).
  // NaN: each track's own limit (the two-argument overload).
  const double gap_a = std::isnan(max_gap_s) ? a.max_gap_s() : max_gap_s;
  const double gap_b = std::isnan(max_gap_s) ? b.max_gap_s() : max_gap_s;
  TrackCursor ca(a, t0_s, gap_a), cb(b, t0_s, gap_b);
  std::optional<Cpa> best;
  auto consider = [&best](const Cpa& c) {
    if (!best || c.r_m < best->r_m) best = c;
  };
  double t = t0_s;
  Vec2 pa, pb, qa, qb;
  bool have_p = ca.PosAt(t, &pa) && cb.PosAt(t, &pb);
  if (have_p) consider({t, (pb - pa).norm()});
  while (t < t1_s) {
    // The usual case, both tracks sampled at t and next at the same time
    // within the window: that interval without seeking or interpolating.
    // The same values as the general step below, which this skips (its
    // NextAfter and PosAt land exactly on the two following samples).
    if (const State* na = ca.following(), *nb = cb.following();
        have_p && na != nullptr && nb != nullptr && na->t_s == nb->t_s && na->t_s <= t1_s &&
        ca.current()->t_s == t && cb.current()->t_s == t) {
      const double next = na->t_s;
      qa = na->pos_m;
      qb = nb->pos_m;
      if (next - t <= ca.max_gap_s() && next - t <= cb.max_gap_s()) {
        consider(SegmentCpa(t, pb - pa, next, qb - qa));
      } else {
        consider({next, (qb - qa).norm()});
      }
      ca.Advance();
      cb.Advance();
      pa = qa;
      pb = qb;
      t = next;
      continue;
    }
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

}  // namespace roadtest::evaluator
