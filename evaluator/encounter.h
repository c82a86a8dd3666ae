// Encounter detection for every pair of vessels, streaming (paper Sect. 3:
// an encounter runs from first detection until past CPA, opening and no
// longer a risk). Samples are fed in time order (per vessel strictly; across
// vessels within `encounter.max_gap_s`); frames every `encounter.step_s`
// find pairs within R_detect through a uniform spatial grid (cell = R_detect),
// so cost grows about linearly with the number of vessels at fixed density.
//
// An encounter starts at the first time range <= R_detect (refined inside the
// frame by solving the linear relative motion), and ends when past CPA,
// opening and beyond R_detect + hysteresis; so it neither flickers nor merges
// two meetings, and a pair may meet more than once. When it ends, both
// perspectives are evaluated (evaluation.h) and handed to the sink; an
// encounter seen at a single instant (no motion to judge) is dropped and
// counted (Stats::instants). Memory is
// bounded by the active state: track samples older than the frame time and
// than every active encounter of their vessel are dropped.
//
// Example:
//   std::vector<EncounterResult> out;
//   EncounterEngine e(cfg, [&](EncounterResult&& r) { out.push_back(std::move(r)); });
//   e.Add(info_a, state_a0); e.Add(info_b, state_b0); ...
//   e.Finish();
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "evaluator/config.h"
#include "evaluator/entry_criteria.h"
#include "evaluator/evaluation.h"
#include "evaluator/track.h"

namespace roadtest::evaluator {

class EncounterEngine {
 public:
  using Sink = std::function<void(EncounterResult&&)>;

  struct Options {
    /// Fill EncounterResult::series (only the -vv text report prints it;
    /// keeping it for every encounter of a large file costs memory).
    bool series = true;
    /// The caller adds samples in time order (non-decreasing across all
    /// vessels, as a time-sorted log) and passes AdvanceTo the time of the
    /// latest row it has read (a filtered vessel's rows included). Frames
    /// are then analysed as soon as no later sample can change them, instead
    /// of encounter.max_gap_s behind, so the frame loop reads samples still
    /// in cache. The frames and so the results are the
    /// same either way. Once the input is out of order (a sample earlier
    /// than one already added, or AdvanceTo(t) with t below one), the engine
    /// falls back to the lag for good; an Add earlier than a time already
    /// passed to AdvanceTo is kTooLate (a caller can then start again with
    /// time_ordered false, as `roadtest evaluate` does).
    bool time_ordered = false;
    /// Gap limit of the engine's tracks, s: samples further apart are a gap
    /// (frames have no position there, so an encounter ends "data gap"); 0 =
    /// encounter.max_gap_s. `roadtest evaluate` passes
    /// encounter.ais_max_gap_s for AIS inputs, which bridges their report
    /// gaps by linear interpolation (docs/scoring.md, "AIS gaps"); it is also
    /// the lag of AdvanceTo. >= 0.
    double max_gap_s = 0.0;
    /// An encounter ended by a gap beyond the limit still gets a CPA across
    /// it: the window for the CPA runs on to the first sample after the gap
    /// (both vessels moving linearly across it) when that sample has been
    /// added (EvaluateTracks adds every sample first), and the result says
    /// cpa_estimate. false: the CPA is the closest approach before the gap.
    bool estimate_across_gaps = false;
    /// Threads that score closed encounters: 1 scores each on the calling
    /// thread as it closes; N > 1 adds N - 1 worker threads, to which a
    /// closed encounter is handed with read-only views of the tracks it
    /// reads (Track::View), while the calling thread goes on with the
    /// frames (and scores too whenever it waits for them). The sink is still
    /// called on the calling thread, in the order the encounters closed, so
    /// the results are the same, in the same order, for every N. A sink call
    /// may come later than the Add, AdvanceTo or Finish that closed it;
    /// Finish delivers every result. N > 1 also holds a
    /// Track::PrefaultAhead (one more thread, which faults in sample storage
    /// ahead of need). >= 1.
    int threads = 1;
  };
  EncounterEngine(const EvalConfig& config, Sink sink, Options options);
  EncounterEngine(const EvalConfig& config, Sink sink)
      : EncounterEngine(config, std::move(sink), Options{}) {}
  ~EncounterEngine();
  EncounterEngine(const EncounterEngine&) = delete;
  EncounterEngine& operator=(const EncounterEngine&) = delete;

  enum class AddStatus {
    kOk,
    kReordered,  ///< arrived out of order but inside the open window: inserted in order
    kDuplicate,  ///< same vessel and time as an earlier sample: dropped
    kTooLate,    ///< earlier than frames already analysed: rejected
    kFiltered,   ///< vessel type not in encounter.vessel_types: ignored
  };

  /// Adds one sample of vessel `info.id`. `info` (type, length, name) is
  /// recorded the first time the id is seen and updated when fields are new.
  /// `kind`: what the vessel is at this sample under Rule 18 (Track::
  /// SetSampleKind; AIS navigational status, a track file's kind column).
  AddStatus Add(const VesselInfo& info, const State& s,
                VesselKind kind = VesselKind::kPowerDriven) {
    return Add(Handle(info), info, s, kind);
  }

  /// The engine's handle for vessel `info.id`, registering it on first use.
  /// Handles are dense (0, 1, 2, ... in order of first appearance), so a
  /// caller that streams rows can keep them in a vector and skip the id
  /// lookup of Add(info, s) on every row.
  int Handle(const VesselInfo& info);

  /// Add(info, s) for a handle from Handle(info) (same vessel id). Throws
  /// std::out_of_range for a handle Handle() never returned.
  AddStatus Add(int handle, const VesselInfo& info, const State& s,
                VesselKind kind = VesselKind::kPowerDriven);

  /// Analyses every frame up to `t_s - encounter.max_gap_s` (the lag lets
  /// slightly out-of-order vessels catch up). Call as the input advances.
  /// With Options::time_ordered, `t_s` is also a promise that no later Add
  /// is earlier than it, and the frames analysed are those before `t_s` at
  /// which every vessel that reported within encounter.max_gap_s of `t_s`
  /// already has a sample at or after the frame.
  void AdvanceTo(double t_s);

  /// Analyses all remaining frames and closes every active encounter.
  void Finish();

  /// The latest frame time analysed (-inf before the first).
  double analysed_until() const { return last_frame_t_; }

  struct Stats {
    std::uint64_t frames = 0;
    std::uint64_t pair_checks = 0;
    std::uint64_t encounters = 0;  ///< opened, instants included
    /// Encounters whose two vessels were seen together at one instant only
    /// (a vessel with one sample, or samples isolated by gaps): dropped,
    /// not evaluated.
    std::uint64_t instants = 0;
    /// Encounters between two vessels that did not move (every sample of
    /// both, detection to end, at or below encounter.stationary_speed_mps):
    /// pruned, not scored (encounter.prune_stationary_pairs).
    std::uint64_t pruned_stationary = 0;
    std::size_t peak_samples = 0;  ///< most track samples held at once
    std::size_t vessels = 0;
  };
  const Stats& stats() const { return stats_; }

  /// Vessels seen so far (including filtered ones), by id.
  std::vector<VesselInfo> vessels() const;

 private:
  struct Vessel;
  struct Active;
  class Scorers;  // Options::threads > 1
  void ProcessFrame(double t);
  void LocateVessels(double t);
  void UpdateActive(double t, double prev_t);
  void OpenEncounters(double t, double prev_t);
  void ProcessFramesUpTo(double target, bool strictly_before);
  void StopTimeOrdered();  // Options::time_ordered no longer holds: back to the lag
  void FindNewPairs(std::vector<std::pair<int, int>>* fresh);
  void CloseAtGap(Active& a, double prev_t);
  Active ReopenAtRuleEntry(Active& a, double t, Role role, double r);
  // cpa_until_s: EncounterWindow::t_cpa_until_s (NaN: none).
  void Close(Active& a, double t_end, bool complete, const std::string& reason,
             double cpa_until_s = std::numeric_limits<double>::quiet_NaN());
  // An encounter ending at t_end <= its t_detect was seen at one instant:
  // dropped (Stats::instants) with its obligations. True when dropped.
  bool DropIfInstant(Active& a, double t_end);
  void Trim(double t);
  // v's give-way and head-on duties toward vessels other than `contact`
  // that overlap [t0, t1].
  // Every other encounter of vessel v overlapping [t0, t1] (Rule 6's traffic).
  std::vector<Duty> TrafficOf(int v, int contact, double t0, double t1) const;
  std::vector<Duty> DutiesOf(int v, int contact, double t0, double t1) const;
  // v's stand-on roles toward vessels other than `contact` that overlap [t0, t1].
  std::vector<StandOnPeer> StandOnPeersOf(int v, int contact, double t0, double t1) const;
  void SetObligation(int v, int contact, double t_detect, Role role, double t_entry);

  // The first sample after t_s of vessel v, +inf when none has been added.
  double NextSampleAfter(int v, double t_s) const;

  EvalConfig config_;
  Sink sink_;
  Options options_;
  double gap_s_;  // Options::max_gap_s, or encounter.max_gap_s
  // Contiguous, indexed by handle: the frame loop walks them every frame.
  std::vector<Vessel> vessels_;
  std::unordered_map<std::string, int> index_;
  std::vector<Active> active_;  // unordered; sorted by pair key where order matters
  std::unordered_map<std::uint64_t, int> meetings_;
  double first_t_ = std::numeric_limits<double>::quiet_NaN();
  double max_t_ = -std::numeric_limits<double>::infinity();
  double last_frame_t_ = -std::numeric_limits<double>::infinity();
  std::int64_t next_frame_ = 0;
  std::size_t held_samples_ = 0;
  // Options::time_ordered: still in order, the promised time, and the
  // (time, vessel) of every sample in arrival (= time) order, from which the
  // oldest latest sample of the vessels still reporting is read.
  bool ordered_ = false;
  double promised_ = -std::numeric_limits<double>::infinity();
  struct Arrival {
    double t;
    int v;
  };
  std::deque<Arrival> arrivals_;
  // Spatial grid: one entry per vessel with a frame position, sorted by cell
  // (then vessel), rebuilt every frame (FindNewPairs).
  struct GridEntry {
    std::int32_t cx, cy;
    int v;
    bool prev_valid;
    Vec2 pos;   // copy of the vessel's frame position: pair checks stay in the grid
    Vec2 prev;  // and of its previous frame position
  };
  std::vector<GridEntry> grid_;
  std::vector<GridEntry> cells_;  // this frame's entries in vessel order (the frame loop)
  struct CellBox {                // bounding box of cells_; empty (min > max) until the first
    std::int32_t min_cx = std::numeric_limits<std::int32_t>::max();
    std::int32_t max_cx = std::numeric_limits<std::int32_t>::min();
    std::int32_t min_cy = std::numeric_limits<std::int32_t>::max();
    std::int32_t max_cy = std::numeric_limits<std::int32_t>::min();
  } box_;
  std::vector<std::size_t> cell_start_;  // counting sort: first grid_ index per cell
  // Per vessel (same index as vessels_), the interpolated position at the
  // latest and the previous frame: small and contiguous, as the frame loops
  // read it for every vessel and every active pair.
  struct FramePos {
    Vec2 cur{0.0, 0.0}, prev{0.0, 0.0};
    bool cur_valid = false, prev_valid = false;
    bool still = false;  // the samples bracketing the latest frame do not move
  };
  std::vector<FramePos> frame_;
  double DetectionTime(const FramePos& fi, const FramePos& fj, double t, double prev_t) const;
  // Per vessel with cur_valid, the samples bracketing the latest frame time
  // (b null when a is at it). Valid only inside the ProcessFrame that set
  // them: Add may move samples.
  struct Bracket {
    const State* a = nullptr;
    const State* b = nullptr;
    State At(double t) const { return b == nullptr ? *a : Interpolate(*a, *b, t); }
  };
  std::vector<Bracket> brackets_;
  // Per vessel, the frame loop's view of its track: the last sample at or
  // before the latest frame (frames only move forward) by pointer and index,
  // and the time of the last sample. Kept apart from Vessel so the loop reads
  // 32 contiguous bytes per vessel instead of the record and its chunk table.
  struct FrameCursor {
    const State* cur = nullptr;  // &track[index]; null until the first sample
    std::size_t index = 0;
    double last_t = -std::numeric_limits<double>::infinity();  // track.back().t_s
    std::size_t slot = 0;                                      // track.ChunkSlot(index)
  };
  std::vector<FrameCursor> cursors_;
  Stats stats_;
  // Last member: destroyed first, so that no worker still reads a track.
  std::unique_ptr<Scorers> scorers_;
};

/// Convenience for whole tracks (tests, AIS, alog): every encounter of every
/// pair, both perspectives, in the order they ended.
std::vector<EncounterResult> EvaluateTracks(const std::vector<Track>& tracks,
                                            const EvalConfig& config,
                                            EncounterEngine::Stats* stats = nullptr);
/// The same with engine options (Options::max_gap_s, estimate_across_gaps).
std::vector<EncounterResult> EvaluateTracks(const std::vector<Track>& tracks,
                                            const EvalConfig& config,
                                            const EncounterEngine::Options& options,
                                            EncounterEngine::Stats* stats = nullptr);

}  // namespace roadtest::evaluator
