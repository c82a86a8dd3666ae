// Live reports to an EncounterEngine with prompt frames (paper Sect. 6.3,
// real-time analysis). A live observer sees each vessel's latest report in
// every frame: repeated while a vessel is silent, and sometimes a little late.
// EncounterEngine::Options::time_ordered needs its samples in time order
// across vessels; LiveFeed holds new reports for `window_s` and hands them to
// the engine sorted, so frames run about `window_s` behind the live frame
// instead of encounter.max_gap_s. The frames, and so the results, are those
// of the lag as long as no report comes more than `window_s` late; such a
// report (stale by the same limit) is left out of the live analysis and
// counted (the recorded log still has it). Leaving out a vessel's first
// reports can also move the frame grid, which starts at the first report the
// engine receives. A vessel that stops reporting holds the frames back for up
// to encounter.max_gap_s, as in the engine (its next report could still
// bracket them).
//
// Example:
//   EncounterEngine engine(cfg, sink, {.time_ordered = true});
//   LiveFeed feed(&engine, cfg.alerts.max_report_age_diff_s);
//   for each frame: for each vessel: feed.Offer(info, state); feed.FrameDone(frame_t);
//   feed.Finish();
#pragma once

#include <cstddef>
#include <vector>

#include "evaluator/encounter.h"

namespace roadtest::evaluator {

class LiveFeed {
 public:
  /// `engine` must outlive the feed and be built with Options::time_ordered.
  /// `window_s` >= 0: how late a report may come, s.
  LiveFeed(EncounterEngine* engine, double window_s);

  /// One vessel's report as seen in the current frame. A report at the time
  /// of the vessel's latest one offered is a repeat: ignored. An older one
  /// (frames out of order) is held like a new one.
  /// `kind` is the vessel's kind at `s` (Rule 18; EncounterEngine::Add).
  void Offer(const VesselInfo& info, const State& s, VesselKind kind = VesselKind::kPowerDriven);

  /// The frame at `frame_t_s` is complete: the reports up to frame_t_s -
  /// window_s go to the engine in time order, and the engine is advanced to
  /// that time.
  void FrameDone(double frame_t_s);

  /// Hands every held report to the engine and finishes it.
  void Finish();

  /// Reports older than the time already handed to the engine (the previous
  /// frame's cut: about window_s late or more), left out of the live
  /// analysis. Counts reports of vessel types the engine filters out too.
  std::size_t late() const { return late_; }

 private:
  struct Held {
    double t_s;
    std::size_t order;  // arrival order: ties keep it
    int handle;
    State s;
    VesselKind kind;
  };
  void Release(double up_to_t_s, bool all);

  EncounterEngine* engine_;
  double window_s_;
  std::vector<Held> held_;          // a min-heap by (t_s, order)
  std::vector<VesselInfo> infos_;   // by engine handle
  std::vector<double> latest_t_s_;  // by engine handle: the latest report offered
  double released_until_s_;         // every report at or before it went to the engine
  std::size_t arrivals_ = 0, late_ = 0;
};

}  // namespace roadtest::evaluator
