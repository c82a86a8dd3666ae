#include "evaluator/encounter.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "evaluator/entry_criteria.h"
#include "evaluator/explanation.h"

namespace roadtest::evaluator {

struct EncounterEngine::Vessel {
  Track track;
  bool filtered = false;
  std::vector<int> partners;  // vessels this one has an active encounter with
  struct Obligation {
    int contact;
    double t_detect, t_end;
    Role role;
    double t_entry;  // rule entry: the duty's start
  };
  std::vector<Obligation> obligations;
};

struct EncounterEngine::Active {
  std::uint64_t key;
  int a, b;
  int meeting;
  double t_detect;
  double min_r, t_min;
  double last_r;
  bool opening = false;
  bool done = false;
  Role role_a = Role::kNone;  // a's role toward b (b has the counterpart)
  double t_entry;
  // Both vessels Still (below) at every frame so far: no role is possible,
  // and at Close the pair may be pruned (encounter.prune_stationary_pairs).
  bool still = false;
};

namespace {
// Both perspectives of one closed encounter, a's then b's, sharing what they
// can (SharedEvaluation): on the engine's thread, or a scorer's.
std::array<EncounterResult, 2> ScoreBoth(const Track& a, const Track& b, EncounterWindow w,
                                         OtherDuties duties, const EvalConfig& config,
                                         bool series) {
  SharedEvaluation shared;
  shared.series = series;
  std::array<EncounterResult, 2> out;
  out[0] = EvaluatePerspective(a, b, w, duties, config, &shared);
  std::swap(w.vessel_a, w.vessel_b);
  std::swap(duties.own, duties.contact);
  std::swap(duties.own_stand_on, duties.contact_stand_on);
  std::swap(duties.own_traffic, duties.contact_traffic);
  out[1] = EvaluatePerspective(b, a, w, duties, config, &shared);
  return out;
}
}  // namespace

// Options::threads > 1: closed encounters scored on worker threads. Close
// (the engine's thread) submits a Task holding views of every track the
// scoring reads; Deliver hands finished tasks to the sink in submission
// order; Drain scores what is left (on the engine's thread too) and delivers
// all, before the engine moves a sample a view may hold (InsertSorted), at
// Finish, and at a Trim when more than kMaxBacklog tasks wait or more than
// kMaxRetiredChunks chunks are retired (which bounds the memory both hold).
// Storage a Trim drops is retired until the tasks submitted before it are
// delivered, so that the engine's thread goes on with the frames while the
// workers score.
class EncounterEngine::Scorers {
 public:
  struct Task {
    Track a, b;                // views of the pair's tracks
    std::vector<Track> peers;  // views of the stand-on peers' tracks (OtherDuties)
    EncounterWindow w;
    OtherDuties duties;
    bool series = true;
    std::array<EncounterResult, 2> out;
    std::exception_ptr error;
    std::atomic<bool> done{false};
  };

  Scorers(const EvalConfig& config, int workers) : config_(config) {
    try {
      for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { Work(); });
    } catch (...) {  // a thread could not be started: stop those that were
      Stop();
      throw;
    }
  }
  ~Scorers() { Stop(); }
  Scorers(const Scorers&) = delete;
  Scorers& operator=(const Scorers&) = delete;

  static constexpr std::size_t kMaxBacklog = 256;
  // 8192 chunks of 64 samples of sizeof(State) = 72 bytes: 36 MiB.
  static constexpr std::size_t kMaxRetiredChunks = 8192;

  bool idle() const { return fifo_.empty(); }
  // Whether the engine should Drain before it trims again.
  bool behind() const { return fifo_.size() > kMaxBacklog || retired_chunks_ > kMaxRetiredChunks; }

  void Submit(std::unique_ptr<Task> task) {
    Task* t = task.get();
    fifo_.push_back(std::move(task));
    ++submitted_;
    {
      std::lock_guard<std::mutex> lock(mu_);
      queue_.push_back(t);
    }
    work_cv_.notify_one();
  }

  // Where a Trim puts the storage it drops, which the tasks submitted so far
  // may still read through their views. Owned here, so that whatever way the
  // trim ends (an exception included) the storage outlives those tasks.
  Track::Retired* trimmed() { return &trimmed_; }
  // After a Trim: its storage is handed back for reuse once the tasks
  // submitted so far are delivered, so that the trim need not wait for them.
  void SealTrimmed() {
    if (trimmed_.empty()) return;
    if (fifo_.empty()) {
      trimmed_.Release();
      return;
    }
    const std::size_t n = trimmed_.chunks();
    retired_.emplace_back(submitted_, std::move(trimmed_));  // on bad_alloc, kept in trimmed_
    retired_chunks_ += n;
  }

  // Hands the finished tasks at the head of the queue to the sink.
  void Deliver(const Sink& sink) {
    while (!fifo_.empty() && fifo_.front()->done.load(std::memory_order_acquire)) Pop(sink);
  }

  // Scores or waits for every submitted task and delivers them all.
  void Drain(const Sink& sink) {
    while (!fifo_.empty()) {
      Task* front = fifo_.front().get();
      std::unique_lock<std::mutex> lock(mu_);
      while (!front->done.load(std::memory_order_acquire)) {
        if (!queue_.empty()) {
          Task* t = queue_.front();
          queue_.pop_front();
          lock.unlock();
          Run(t);
          lock.lock();
        } else {
          done_cv_.wait(lock);
        }
      }
      lock.unlock();
      Pop(sink);
    }
  }

 private:
  void Pop(const Sink& sink) {
    std::unique_ptr<Task> t = std::move(fifo_.front());
    fifo_.pop_front();
    ++delivered_;
    while (!retired_.empty() && retired_.front().first <= delivered_) {
      retired_chunks_ -= retired_.front().second.chunks();
      retired_.pop_front();
    }
    if (t->error) std::rethrow_exception(t->error);
    sink(std::move(t->out[0]));
    sink(std::move(t->out[1]));
  }

  void Run(Task* t) {
    try {
      t->out = ScoreBoth(t->a, t->b, std::move(t->w), std::move(t->duties), config_, t->series);
    } catch (...) {
      t->error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      t->done.store(true, std::memory_order_release);
    }
    done_cv_.notify_all();
  }

  void Stop() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
    }
    work_cv_.notify_all();
    for (std::thread& t : threads_) t.join();
  }

  void Work() {
    for (;;) {
      Task* t = nullptr;
      {
        std::unique_lock<std::mutex> lock(mu_);
        work_cv_.wait(lock, [&] { return stop_ || !queue_.empty(); });
        if (stop_) return;
        t = queue_.front();
        queue_.pop_front();
      }
      Run(t);
    }
  }

  const EvalConfig& config_;
  // The engine's thread appends every sample: the page faults of fresh
  // sample storage are taken on a helper thread instead (track.h).
  Track::PrefaultAhead prefault_;
  std::deque<std::unique_ptr<Task>> fifo_;       // the engine's thread only, in submission order
  std::uint64_t submitted_ = 0, delivered_ = 0;  // the engine's thread only
  // Retired storage, each with the number of tasks submitted before it was
  // trimmed, and their chunks in all (the engine's thread only). Destroyed
  // after Stop joined the workers.
  std::deque<std::pair<std::uint64_t, Track::Retired>> retired_;
  std::size_t retired_chunks_ = 0;
  Track::Retired trimmed_;  // by a Trim not sealed yet (the engine's thread only)
  std::mutex mu_;
  std::condition_variable work_cv_, done_cv_;
  std::deque<Task*> queue_;  // submitted, not started (under mu_)
  bool stop_ = false;        // under mu_
  std::vector<std::thread> threads_;
};

namespace {
// Grid cell of a coordinate, clamped so that the cast is defined for any
// finite position: vessels beyond +-1e9 cells share the edge cells, where the
// exact range check still tells them apart.
std::int32_t CellIndex(double coord_m, double cell_m) {
  return static_cast<std::int32_t>(std::clamp(std::floor(coord_m / cell_m), -1e9, 1e9));
}

// A sample whose every speed (through the water and over ground) is at or
// below encounter.stationary_speed_mps: every state interpolated between two
// such samples is stationary too (IsStationary), whichever speed it is read by.
bool Still(const State& s, const EvalConfig& c) {
  return std::max(s.speed_mps, s.sog_mps.value_or(0.0)) <= c.encounter.stationary_speed_mps;
}

// True when every sample of `track` from the last at or before t0 to the
// first at or after t1 is Still: the vessel did not move in [t0, t1].
bool StillThroughout(const Track& track, double t0, double t1, const EvalConfig& c) {
  std::size_t i = track.IndexAtOrBefore(t0).value_or(0);
  for (; i < track.size(); ++i) {
    if (!Still(track[i], c)) return false;
    if (track[i].t_s >= t1) break;
  }
  return true;
}

std::uint64_t PairKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}
}  // namespace

EncounterEngine::EncounterEngine(const EvalConfig& config, Sink sink, Options options)
    : config_(config),
      sink_(std::move(sink)),
      options_(options),
      gap_s_(options.max_gap_s > 0.0 ? options.max_gap_s : config.encounter.max_gap_s),
      ordered_(options.time_ordered) {
  if (options.threads < 1)
    throw std::invalid_argument("EncounterEngine: Options::threads = " +
                                std::to_string(options.threads) + " (must be >= 1)");
  if (options.threads > 1) scorers_ = std::make_unique<Scorers>(config_, options.threads - 1);
}
EncounterEngine::~EncounterEngine() = default;

std::vector<VesselInfo> EncounterEngine::vessels() const {
  std::vector<VesselInfo> out;
  for (const auto& v : vessels_) out.push_back(v.track.info());
  return out;
}

int EncounterEngine::Handle(const VesselInfo& info) {
  auto [it, inserted] = index_.try_emplace(info.id, static_cast<int>(vessels_.size()));
  if (inserted) {
    Vessel& v = vessels_.emplace_back();
    frame_.emplace_back();
    brackets_.emplace_back();
    cursors_.emplace_back();
    v.track = Track(info, gap_s_);
    const auto& types = config_.encounter.vessel_types;
    v.filtered = !types.empty() && std::find(types.begin(), types.end(), info.type) == types.end();
    stats_.vessels = vessels_.size();
  }
  return it->second;
}

EncounterEngine::AddStatus EncounterEngine::Add(int handle, const VesselInfo& info, const State& s,
                                                VesselKind kind) {
  if (handle < 0 || static_cast<std::size_t>(handle) >= vessels_.size())
    throw std::out_of_range("EncounterEngine::Add: handle " + std::to_string(handle) +
                            " was not returned by Handle()");
  Vessel& v = vessels_[static_cast<std::size_t>(handle)];
  FrameCursor& c = cursors_[static_cast<std::size_t>(handle)];
  VesselInfo& known = v.track.mutable_info();
  if (known.type.empty() && !info.type.empty()) known.type = info.type;
  if (!known.length_m && info.length_m) known.length_m = info.length_m;
  if (known.name.empty() && !info.name.empty()) known.name = info.name;
  if (v.filtered) return AddStatus::kFiltered;
  if (s.t_s <= last_frame_t_ || s.t_s < promised_) return AddStatus::kTooLate;
  // Out of order, though not before the promised time: the frames analysed
  // so far stand (no sample earlier than the promise arrived), the rest lag.
  if (ordered_ && s.t_s < max_t_) StopTimeOrdered();
  // last_t instead of track.back(): the back sample is usually out of cache.
  const bool in_order = s.t_s > c.last_t;
  if (in_order) {
    v.track.Append(s);
    c.last_t = s.t_s;
    if (ordered_) arrivals_.push_back({s.t_s, handle});
  } else {
    // InsertSorted moves later samples, which a scorer's view may hold.
    if (scorers_ && !scorers_->idle()) scorers_->Drain(sink_);
    if (!v.track.InsertSorted(s)) return AddStatus::kDuplicate;
  }
  v.track.SetSampleKind(s.t_s, kind);
  if (c.cur == nullptr) {  // the first sample (index 0)
    c.cur = &v.track[0];
    c.slot = v.track.ChunkSlot(0);
  }
  ++held_samples_;
  stats_.peak_samples = std::max(stats_.peak_samples, held_samples_);
  // The first sample sets the frames' origin; an earlier one moves it while
  // no frame has been analysed yet.
  if (std::isnan(first_t_) || (s.t_s < first_t_ && next_frame_ == 0)) first_t_ = s.t_s;
  max_t_ = std::max(max_t_, s.t_s);
  return in_order ? AddStatus::kOk : AddStatus::kReordered;
}

void EncounterEngine::AdvanceTo(double t_s) {
  if (std::isnan(first_t_)) return;
  const double max_gap = gap_s_;
  if (ordered_ && t_s < max_t_) StopTimeOrdered();  // out of order: the lag from now on
  if (ordered_) {
    // Every later sample is at or after t_s, and every earlier one is at or
    // before it. A frame T < t_s is fixed when each vessel either has a sample
    // at or after T (its bracket of T is complete: a later sample cannot fall
    // inside it) or reported last more than max_gap before t_s (any later
    // sample leaves a gap, as Track::At and the frame loop test it). The oldest
    // latest sample of the vessels still reporting is the first arrival that
    // is still its vessel's latest and not that old.
    promised_ = std::max(promised_, t_s);
    while (!arrivals_.empty()) {
      const Arrival& a = arrivals_.front();
      if (cursors_[static_cast<std::size_t>(a.v)].last_t == a.t && !(t_s - a.t > max_gap)) break;
      arrivals_.pop_front();
    }
    if (!arrivals_.empty()) {
      const double fixed_until = arrivals_.front().t;
      ProcessFramesUpTo(std::min(fixed_until, t_s), fixed_until >= t_s);
      return;
    }
    // No vessel is still reporting: every later frame is fixed, but the lag
    // does not analyse past t_s - max_gap (nor does Finish past the last
    // sample), and the frames must stay the lag's.
  }
  ProcessFramesUpTo(t_s - max_gap, false);
}

void EncounterEngine::StopTimeOrdered() {
  ordered_ = false;
  arrivals_.clear();
}

void EncounterEngine::ProcessFramesUpTo(double target, bool strictly_before) {
  const double step = config_.encounter.step_s;
  for (;;) {
    const double t = first_t_ + static_cast<double>(next_frame_) * step;
    if (strictly_before ? !(t < target) : !(t <= target)) break;
    ProcessFrame(t);
    ++next_frame_;
    if (next_frame_ % 64 == 0) Trim(last_frame_t_);
    if (scorers_) scorers_->Deliver(sink_);
  }
}

void EncounterEngine::Finish() {
  if (std::isnan(first_t_)) return;
  ProcessFramesUpTo(max_t_, false);
  arrivals_.clear();
  if (last_frame_t_ < max_t_) ProcessFrame(max_t_);
  // Close what is still open, in a deterministic order.
  std::sort(active_.begin(), active_.end(),
            [](const Active& x, const Active& y) { return x.key < y.key; });
  std::erase_if(active_, [&](Active& a) { return DropIfInstant(a, last_frame_t_); });
  for (Active& a : active_)
    Close(a, last_frame_t_, false, a.opening ? "end of data, past CPA" : "end of data");
  active_.clear();
  if (scorers_) scorers_->Drain(sink_);
}

void EncounterEngine::ProcessFrame(double t) {
  ++stats_.frames;
  const double prev_t = last_frame_t_;
  last_frame_t_ = t;
  LocateVessels(t);
  UpdateActive(t, prev_t);
  OpenEncounters(t, prev_t);
}

// Every vessel's position at frame t (frame_, brackets_) and its grid entry (cells_).
void EncounterEngine::LocateVessels(double t) {
  // The loop reads only the compact cursors_ and frame_ and the samples they
  // point to; the next sample of the vessel 8 ahead is prefetched.
  const double cell = config_.ranges_m.detect;
  const double max_gap = gap_s_;
  cells_.clear();
  box_ = {};
  constexpr std::size_t kPrefetch = 8;
  const std::size_t n = vessels_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kPrefetch < n && cursors_[i + kPrefetch].cur != nullptr)
      __builtin_prefetch(cursors_[i + kPrefetch].cur + 1);
    FrameCursor& c = cursors_[i];
    FramePos& f = frame_[i];
    f.prev_valid = f.cur_valid;
    f.prev = f.cur;
    f.cur_valid = false;
    if (c.cur == nullptr) continue;  // no sample yet (or filtered)
    // Forward cursor instead of a binary search per vessel and frame; samples
    // are only ever inserted after it (Add rejects times already analysed),
    // or at index 0 before a first sample no frame has reached yet (the
    // cursor is a position, index 0, so it then holds the new first sample).
    // A next sample exists while the current one is not the last.
    constexpr std::size_t kLastSlot = Track::kSamplesPerChunk - 1;
    auto next = [&]() -> const State* {
      return c.slot != kLastSlot ? c.cur + 1 : &vessels_[i].track[c.index + 1];
    };
    const State* b = c.cur->t_s < c.last_t ? next() : nullptr;
    while (b != nullptr && b->t_s <= t) {
      c.cur = b;
      ++c.index;
      c.slot = (c.slot + 1) & kLastSlot;
      b = c.cur->t_s < c.last_t ? next() : nullptr;
    }
    const State& a = *c.cur;
    if (a.t_s == t) {
      f.cur_valid = true;
      f.cur = a.pos_m;
      f.still = Still(a, config_);
      brackets_[i] = {&a, nullptr};
    } else if (a.t_s < t && b != nullptr && b->t_s - a.t_s <= max_gap) {
      f.cur_valid = true;
      f.cur = InterpolatePos(a, *b, t);
      f.still = Still(a, config_) && Still(*b, config_);
      brackets_[i] = {&a, b};
    }
    if (!f.cur_valid) continue;
    // The grid entry (FindNewPairs sorts them), in vessel order.
    const std::int32_t cx = CellIndex(f.cur.x(), cell), cy = CellIndex(f.cur.y(), cell);
    box_.min_cx = std::min(box_.min_cx, cx);
    box_.max_cx = std::max(box_.max_cx, cx);
    box_.min_cy = std::min(box_.min_cy, cy);
    box_.max_cy = std::max(box_.max_cy, cy);
    cells_.push_back({cx, cy, static_cast<int>(i), f.prev_valid, f.cur, f.prev});
  }
}

// Updates the active encounters at frame t and closes the finished ones
// (in pair-key order: deterministic).
void EncounterEngine::UpdateActive(double t, double prev_t) {
  const double r_end = config_.ranges_m.detect + config_.encounter.hysteresis_m;
  std::vector<Active*> done;
  // Rule entry after an earlier approach without risk (docs/scoring.md 4.3):
  // that approach ends here and the rule's encounter starts as a new meeting.
  struct Split {
    Active* a;
    Role role;
    double r;
  };
  std::vector<Split> splits;
  for (Active& a : active_) {
    const FramePos& fa = frame_[static_cast<std::size_t>(a.a)];
    const FramePos& fb = frame_[static_cast<std::size_t>(a.b)];
    if (!fa.cur_valid || !fb.cur_valid) {
      done.push_back(&a);
      continue;
    }
    const double r = (fb.cur - fa.cur).norm();
    a.opening = r > a.last_r;
    a.last_r = r;
    if (r < a.min_r) {
      a.min_r = r;
      a.t_min = t;
    }
    a.still = a.still && fa.still && fb.still;
    if (a.opening && t > a.t_min && r > r_end) {
      done.push_back(&a);
    } else if (a.role_a == Role::kNone && !a.opening && !a.still) {
      // (A Still pair has no role: RoleFromStates would say kNone.)
      // Alg. 3: keep tracking and evaluate subsequent rule entry.
      const Track& ta = vessels_[static_cast<std::size_t>(a.a)].track;
      const Track& tb = vessels_[static_cast<std::size_t>(a.b)].track;
      const Role role = RoleFromStates(brackets_[static_cast<std::size_t>(a.a)].At(t),
                                       brackets_[static_cast<std::size_t>(a.b)].At(t), config_,
                                       nullptr, {ta.KindAt(t), tb.KindAt(t)});
      // The pair came closer after detection and opened since, by more than
      // r_cpa's accuracy (max(20 m, 5 %)): the CPA from rule entry on would
      // hide that approach. (A minimum at detection is where the pair was
      // first seen, not an approach.)
      if (role != Role::kNone && a.t_min > a.t_detect &&
          r - a.min_r > std::max(20.0, 0.05 * a.min_r)) {
        splits.push_back({&a, role, r});
        continue;
      }
      a.role_a = role;
      if (a.role_a != Role::kNone) {
        a.t_entry = t;
        SetObligation(a.a, a.b, a.t_detect, a.role_a, t);
        SetObligation(a.b, a.a, a.t_detect, CounterpartRole(a.role_a), t);
      }
    }
  }
  // Splits first (no encounter of the batch is both): each earlier approach
  // closes here, and its pair's rule encounter opens at this frame.
  std::vector<Active> fresh;
  fresh.reserve(splits.size());
  std::sort(splits.begin(), splits.end(),
            [](const Split& x, const Split& y) { return x.a->key < y.a->key; });
  for (const Split& sp : splits) fresh.push_back(ReopenAtRuleEntry(*sp.a, t, sp.role, sp.r));
  if (done.empty() && fresh.empty()) return;
  std::sort(done.begin(), done.end(),
            [](const Active* x, const Active* y) { return x->key < y->key; });
  auto gap = [&](const Active* a) {
    return !frame_[static_cast<std::size_t>(a->a)].cur_valid ||
           !frame_[static_cast<std::size_t>(a->b)].cur_valid;
  };
  // Instants first: their duties must be gone before any encounter of the
  // batch looks for other duties (DutiesOf).
  for (Active* a : done) a->done = gap(a) && DropIfInstant(*a, prev_t);
  for (Active* a : done) {
    if (a->done) continue;
    if (gap(a))
      CloseAtGap(*a, prev_t);
    else
      Close(*a, t, true, "opened");
    a->done = true;
  }
  std::erase_if(active_, [](const Active& a) { return a.done; });
  active_.insert(active_.end(), fresh.begin(), fresh.end());
}

// Closes an encounter whose pair is no longer seen together at the frame
// after prev_t. With Options::estimate_across_gaps its CPA is sought on across
// the gap, to the first time both vessels report again (when both do).
void EncounterEngine::CloseAtGap(Active& a, double prev_t) {
  double cpa_until = std::numeric_limits<double>::quiet_NaN();
  if (options_.estimate_across_gaps) {
    const double until = std::max(NextSampleAfter(a.a, prev_t), NextSampleAfter(a.b, prev_t));
    if (std::isfinite(until)) cpa_until = until;
  }
  Close(a, prev_t, false, a.opening ? "data gap, past CPA" : "data gap", cpa_until);
}

// Ends the approach without risk `a` at frame t (docs/scoring.md 4.3) and
// returns the pair's next meeting, with `role` from this frame (range r).
EncounterEngine::Active EncounterEngine::ReopenAtRuleEntry(Active& a, double t, Role role,
                                                           double r) {
  Close(a, t, true, "risk of collision began");
  a.done = true;
  Active n;
  n.key = a.key;
  n.a = a.a;
  n.b = a.b;
  n.meeting = ++meetings_[a.key];
  n.t_detect = n.t_entry = t;
  n.min_r = n.last_r = r;
  n.t_min = t;
  n.role_a = role;
  Vessel& va = vessels_[static_cast<std::size_t>(a.a)];
  Vessel& vb = vessels_[static_cast<std::size_t>(a.b)];
  constexpr double kOpen = std::numeric_limits<double>::infinity();
  va.obligations.push_back({a.b, t, kOpen, role, t});
  vb.obligations.push_back({a.a, t, kOpen, CounterpartRole(role), t});
  va.partners.push_back(a.b);
  vb.partners.push_back(a.a);
  ++stats_.encounters;
  return n;
}

// New encounters at frame t: pairs within R_detect found through the grid.
void EncounterEngine::OpenEncounters(double t, double prev_t) {
  std::vector<std::pair<int, int>> fresh_pairs;
  FindNewPairs(&fresh_pairs);
  std::sort(fresh_pairs.begin(), fresh_pairs.end());
  for (auto [i, j] : fresh_pairs) {
    Vessel& vi = vessels_[static_cast<std::size_t>(i)];
    Vessel& vj = vessels_[static_cast<std::size_t>(j)];
    const FramePos& fi = frame_[static_cast<std::size_t>(i)];
    const FramePos& fj = frame_[static_cast<std::size_t>(j)];
    double t_detect = t;
    if (fi.prev_valid && fj.prev_valid && std::isfinite(prev_t)) {
      const double cand = DetectionTime(fi, fj, t, prev_t);
      if (!std::isnan(cand) && vi.track.At(cand) && vj.track.At(cand)) t_detect = cand;
    }
    const std::uint64_t key = PairKey(i, j);
    Active& a = active_.emplace_back();
    a.key = key;
    a.a = i;
    a.b = j;
    a.meeting = ++meetings_[key];
    a.t_detect = t_detect;
    const double r = (fj.cur - fi.cur).norm();
    a.min_r = a.last_r = r;
    a.t_min = t;
    const Role ri = RoleAtDetection(vi.track, vj.track, t_detect, config_);
    a.role_a = ri;
    a.still = fi.still && fj.still;
    a.t_entry = t_detect;
    constexpr double kOpen = std::numeric_limits<double>::infinity();
    vi.obligations.push_back({j, t_detect, kOpen, ri, t_detect});
    vj.obligations.push_back({i, t_detect, kOpen, CounterpartRole(ri), t_detect});
    vi.partners.push_back(j);
    vj.partners.push_back(i);
    ++stats_.encounters;
  }
}

// When the range crossed R_detect between frames prev_t and t, moving
// linearly: the first u in [0, 1] with |d0 + u (d1 - d0)| = R_detect. NaN
// when it was inside R_detect already at prev_t or did not move.
double EncounterEngine::DetectionTime(const FramePos& fi, const FramePos& fj, double t,
                                      double prev_t) const {
  const double r_detect = config_.ranges_m.detect;
  const Vec2 d0 = fj.prev - fi.prev, d1 = fj.cur - fi.cur, w = d1 - d0;
  const double qa = w.squaredNorm(), qb = 2.0 * d0.dot(w),
               qc = d0.squaredNorm() - r_detect * r_detect;
  if (!(qc > 0.0 && qa > 1e-12)) return std::numeric_limits<double>::quiet_NaN();
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc < 0.0) return std::numeric_limits<double>::quiet_NaN();
  const double u = std::clamp((-qb - std::sqrt(disc)) / (2.0 * qa), 0.0, 1.0);
  return prev_t + u * (t - prev_t);
}

void EncounterEngine::FindNewPairs(std::vector<std::pair<int, int>>* fresh) {
  const double cell = config_.ranges_m.detect;
  const double r2 = cell * cell;
  // cells_ holds this frame's vessels in vessel order (the frame loop built
  // it); order it by (cx, cy, v). Where the occupied cells' bounding box is
  // not much larger than the number of vessels (traffic at any useful
  // density), a counting sort over the box does it in O(n + cells): stable,
  // so equal cells keep vessel order. A sparse box (a few vessels spread far
  // apart) uses std::sort. Either way the order, and so every pair check, is
  // the same.
  const std::int64_t min_cx = box_.min_cx, max_cx = box_.max_cx;
  const std::int64_t min_cy = box_.min_cy, max_cy = box_.max_cy;
  const std::size_t n = cells_.size();
  // Box size in double: the int64 product could overflow.
  const double box = (static_cast<double>(max_cx) - static_cast<double>(min_cx) + 1.0) *
                     (static_cast<double>(max_cy) - static_cast<double>(min_cy) + 1.0);
  if (n > 0 && box <= 4.0 * static_cast<double>(n) + 1024.0) {
    const auto rows = static_cast<std::size_t>(max_cy - min_cy + 1);
    auto slot = [&](const GridEntry& g) {
      return static_cast<std::size_t>(g.cx - min_cx) * rows +
             static_cast<std::size_t>(g.cy - min_cy);
    };
    cell_start_.assign(static_cast<std::size_t>(box) + 1, 0);
    for (const GridEntry& g : cells_) ++cell_start_[slot(g) + 1];
    for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
    grid_.resize(n);
    for (const GridEntry& g : cells_) grid_[cell_start_[slot(g)]++] = g;
  } else {
    std::sort(cells_.begin(), cells_.end(), [](const GridEntry& x, const GridEntry& y) {
      if (x.cx != y.cx) return x.cx < y.cx;
      if (x.cy != y.cy) return x.cy < y.cy;
      return x.v < y.v;
    });
    grid_.swap(cells_);
  }

  auto consider = [&](const GridEntry& ga, const GridEntry& gb) {
    ++stats_.pair_checks;
    if ((gb.pos - ga.pos).squaredNorm() > r2) return;
    // Within range at the previous frame too: the pair became active then
    // (every pair found within range does) and cannot have closed since
    // (closing needs a gap or a range beyond R_detect + hysteresis), so the
    // partner lookup below, a cache miss per pair, is not needed.
    if (ga.prev_valid && gb.prev_valid && (gb.prev - ga.prev).squaredNorm() <= r2) return;
    const int i = std::min(ga.v, gb.v), j = std::max(ga.v, gb.v);
    const Vessel& vi = vessels_[static_cast<std::size_t>(i)];
    if (std::find(vi.partners.begin(), vi.partners.end(), j) != vi.partners.end()) return;
    fresh->emplace_back(i, j);
  };
  // Half stencil: every pair of neighbouring cells is visited once, from the
  // cell with the smaller (dx, dy) offset: (0, +1) and (+1, -1..+1). In the
  // sorted grid, (0, +1) is the next run and the three (+1, *) cells are one
  // contiguous range found by a pointer that only moves forward.
  auto before = [](const GridEntry& g, std::int64_t cx, std::int64_t cy) {
    return g.cx < cx || (g.cx == cx && g.cy < cy);
  };
  std::size_t right = 0;  // first entry at or after (cx + 1, cy - 1)
  for (std::size_t r0 = 0; r0 < n;) {
    const std::int64_t cx = grid_[r0].cx, cy = grid_[r0].cy;
    std::size_t r1 = r0 + 1;
    while (r1 < n && grid_[r1].cx == cx && grid_[r1].cy == cy) ++r1;
    for (std::size_t i = r0; i < r1; ++i)
      for (std::size_t j = i + 1; j < r1; ++j) consider(grid_[i], grid_[j]);
    for (std::size_t j = r1; j < n && grid_[j].cx == cx && grid_[j].cy == cy + 1; ++j)
      for (std::size_t i = r0; i < r1; ++i) consider(grid_[i], grid_[j]);
    while (right < n && before(grid_[right], cx + 1, cy - 1)) ++right;
    for (std::size_t j = right; j < n && grid_[j].cx == cx + 1 && grid_[j].cy <= cy + 1; ++j)
      for (std::size_t i = r0; i < r1; ++i) consider(grid_[i], grid_[j]);
    r0 = r1;
  }
}

void EncounterEngine::SetObligation(int v, int contact, double t_detect, Role role,
                                    double t_entry) {
  for (auto& ob : vessels_[static_cast<std::size_t>(v)].obligations)
    if (ob.contact == contact && ob.t_detect == t_detect) {
      ob.role = role;
      ob.t_entry = t_entry;
    }
}

std::vector<StandOnPeer> EncounterEngine::StandOnPeersOf(int v, int contact, double t0,
                                                         double t1) const {
  std::vector<StandOnPeer> out;
  for (const auto& ob : vessels_[static_cast<std::size_t>(v)].obligations) {
    if (ob.contact == contact || !IsStandOn(ob.role)) continue;
    if (ob.t_entry < t1 && ob.t_end > t0)
      out.push_back({&vessels_[static_cast<std::size_t>(ob.contact)].track, ob.t_entry, ob.t_end});
  }
  return out;
}

std::vector<Duty> EncounterEngine::DutiesOf(int v, int contact, double t0, double t1) const {
  std::vector<Duty> out;
  for (const auto& ob : vessels_[static_cast<std::size_t>(v)].obligations) {
    if (ob.contact == contact) continue;
    if (!(IsGiveWay(ob.role) || ob.role == Role::kHeadOn)) continue;
    if (ob.t_entry < t1 && ob.t_end > t0)
      out.push_back({vessels_[static_cast<std::size_t>(ob.contact)].track.info().id, ob.role,
                     ob.t_entry, ob.t_end});
  }
  return out;
}

std::vector<Duty> EncounterEngine::TrafficOf(int v, int contact, double t0, double t1) const {
  std::vector<Duty> out;
  if (config_.conduct.dense_traffic_speed_mps <= 0.0) return out;  // Rule 6's traffic unjudged
  for (const auto& ob : vessels_[static_cast<std::size_t>(v)].obligations)
    if (ob.contact != contact && ob.t_detect < t1 && ob.t_end > t0)
      out.push_back({vessels_[static_cast<std::size_t>(ob.contact)].track.info().id, ob.role,
                     ob.t_detect, ob.t_end});
  return out;
}

bool EncounterEngine::DropIfInstant(Active& a, double t_end) {
  if (t_end > a.t_detect) return false;
  // Both vessels were seen together at one instant only (a vessel with a
  // single sample, or isolated samples between gaps): no motion, no CPA, no
  // maneuver to judge. Not evaluated, and its duties never compensate another
  // encounter (DutiesOf).
  Vessel& va = vessels_[static_cast<std::size_t>(a.a)];
  Vessel& vb = vessels_[static_cast<std::size_t>(a.b)];
  std::erase(va.partners, a.b);
  std::erase(vb.partners, a.a);
  auto this_one = [&](int contact) {
    return [&, contact](const Vessel::Obligation& ob) {
      return ob.contact == contact && ob.t_detect == a.t_detect;
    };
  };
  std::erase_if(va.obligations, this_one(a.b));
  std::erase_if(vb.obligations, this_one(a.a));
  --meetings_[a.key];  // the pair's next meeting takes this number
  ++stats_.instants;
  return true;
}

double EncounterEngine::NextSampleAfter(int v, double t_s) const {
  const Track& tr = vessels_[static_cast<std::size_t>(v)].track;
  const auto i = tr.IndexAtOrBefore(t_s);
  const std::size_t next = i ? *i + 1 : 0;
  return next < tr.size() ? tr[next].t_s : std::numeric_limits<double>::infinity();
}

void EncounterEngine::Close(Active& a, double t_end, bool complete, const std::string& reason,
                            double cpa_until_s) {
  Vessel& va = vessels_[static_cast<std::size_t>(a.a)];
  Vessel& vb = vessels_[static_cast<std::size_t>(a.b)];
  std::erase(va.partners, a.b);
  std::erase(vb.partners, a.a);
  for (auto& ob : va.obligations)
    if (ob.contact == a.b && ob.t_detect == a.t_detect) ob.t_end = t_end;
  for (auto& ob : vb.obligations)
    if (ob.contact == a.a && ob.t_detect == a.t_detect) ob.t_end = t_end;
  // Two vessels that did not move from detection to the end (and to the CPA
  // sought across a gap): no role, nothing to judge, and nothing another
  // encounter reads (no duty, no stand-on role). Counted, not scored.
  if (config_.encounter.prune_stationary_pairs && a.still && a.role_a == Role::kNone) {
    const double t1 = std::isnan(cpa_until_s) ? t_end : std::max(t_end, cpa_until_s);
    if (StillThroughout(va.track, a.t_detect, t1, config_) &&
        StillThroughout(vb.track, a.t_detect, t1, config_)) {
      ++stats_.pruned_stationary;
      return;
    }
  }
  EncounterWindow w{va.track.info().id,
                    vb.track.info().id,
                    a.meeting,
                    a.t_detect,
                    a.t_entry,
                    t_end,
                    complete || reason.find("past CPA") != std::string::npos,
                    reason,
                    cpa_until_s};
  OtherDuties duties{
      DutiesOf(a.a, a.b, a.t_detect, t_end),       DutiesOf(a.b, a.a, a.t_detect, t_end),
      StandOnPeersOf(a.a, a.b, a.t_detect, t_end), StandOnPeersOf(a.b, a.a, a.t_detect, t_end),
      TrafficOf(a.a, a.b, a.t_detect, t_end),      TrafficOf(a.b, a.a, a.t_detect, t_end)};
  if (scorers_) {
    auto task = std::make_unique<Scorers::Task>();
    task->a = va.track.View();
    task->b = vb.track.View();
    // One view per peer vessel, however many lists name it.
    std::map<const Track*, std::size_t> peer_index;
    for (const auto* list : {&duties.own_stand_on, &duties.contact_stand_on})
      for (const StandOnPeer& p : *list) peer_index.try_emplace(p.track, peer_index.size());
    task->peers.resize(peer_index.size());
    for (const auto& [track, i] : peer_index) task->peers[i] = track->View();
    for (auto* list : {&duties.own_stand_on, &duties.contact_stand_on})
      for (StandOnPeer& p : *list) p.track = &task->peers[peer_index.at(p.track)];
    task->w = std::move(w);
    task->duties = std::move(duties);
    task->series = options_.series;
    scorers_->Submit(std::move(task));
    return;
  }
  auto out =
      ScoreBoth(va.track, vb.track, std::move(w), std::move(duties), config_, options_.series);
  sink_(std::move(out[0]));
  sink_(std::move(out[1]));
}

void EncounterEngine::Trim(double t) {
  // Storage a scorer's view may still read is retired, not handed back, until
  // the tasks submitted so far are delivered (Scorers::SealTrimmed).
  if (scorers_ && scorers_->behind()) scorers_->Drain(sink_);
  std::vector<double> keep(vessels_.size(), t);
  for (const Active& a : active_) {
    keep[static_cast<std::size_t>(a.a)] = std::min(keep[static_cast<std::size_t>(a.a)], a.t_detect);
    keep[static_cast<std::size_t>(a.b)] = std::min(keep[static_cast<std::size_t>(a.b)], a.t_detect);
  }
  held_samples_ = 0;
  for (std::size_t i = 0; i < vessels_.size(); ++i) {
    Vessel& v = vessels_[i];
    const std::size_t before = v.track.size();
    v.track.TrimBefore(keep[i], scorers_ ? scorers_->trimmed() : nullptr);
    const std::size_t removed = before - v.track.size();
    FrameCursor& c = cursors_[i];
    if (c.index >= removed) {
      c.index -= removed;  // the sample itself did not move
    } else if (!v.track.empty()) {
      c.index = 0;  // (not reached: the trim keeps the cursor's sample)
      c.cur = &v.track[0];
      c.slot = v.track.ChunkSlot(0);
    }
    held_samples_ += v.track.size();
    std::erase_if(v.obligations, [&](const Vessel::Obligation& ob) { return ob.t_end < keep[i]; });
  }
  if (scorers_) scorers_->SealTrimmed();
}

std::vector<EncounterResult> EvaluateTracks(const std::vector<Track>& tracks,
                                            const EvalConfig& config,
                                            EncounterEngine::Stats* stats) {
  return EvaluateTracks(tracks, config, EncounterEngine::Options{}, stats);
}

std::vector<EncounterResult> EvaluateTracks(const std::vector<Track>& tracks,
                                            const EvalConfig& config,
                                            const EncounterEngine::Options& options,
                                            EncounterEngine::Stats* stats) {
  std::vector<EncounterResult> out;
  // The engine re-buffers the samples with its gap limit (Options::max_gap_s,
  // else encounter.max_gap_s); the input tracks' own limit is not used.
  EncounterEngine engine(
      config, [&](EncounterResult&& r) { out.push_back(std::move(r)); }, options);
  for (const Track& tr : tracks)
    for (const State& s : tr.samples()) engine.Add(tr.info(), s, tr.KindAt(s.t_s));
  engine.Finish();
  if (stats != nullptr) *stats = engine.stats();
  return out;
}

}  // namespace roadtest::evaluator
