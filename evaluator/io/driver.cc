#include "evaluator/io/driver.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <set>
#include <thread>

#include "common/error.h"
#include "common/number_format.h"
#include "evaluator/encounter.h"

namespace roadtest::evaluator::io {
namespace {

// Moored vessels reporting every few minutes are seen only at such instants
// under the default gap limit: the message says which limit bridges them.
std::string InstantsWarning(std::uint64_t n, const char* key, double max_gap_s) {
  return std::to_string(n) + (n == 1 ? " encounter" : " encounters") +
         " seen at a single instant only (a vessel with one sample, or samples isolated by gaps "
         "> " +
         std::string(key) + " = " + common::FormatNumber(max_gap_s) + " s): not evaluated";
}

// Rows of a TrackCsvReader, read and parsed ahead on a thread of their own
// (StreamTrackCsv with threads >= 2), in batches through a short queue. The
// reader's VesselInfo records change as rows fill in type, name and length,
// so a row carries a copy of its vessel's record whenever that changed since
// the vessel's previous row: the consumer sees each row with the record as
// the reader had it then, as a caller of Next does. A read error ends the
// stream and is rethrown where it happened: after every earlier row.
class ReadAhead {
 public:
  struct Item {
    std::size_t vessel_index;
    int info;  // index into Batch::infos, or -1: unchanged
    VesselKind kind;
    State state;
  };
  struct Batch {
    std::vector<Item> items;
    std::vector<VesselInfo> infos;
    std::exception_ptr error;  // the read failed after `items`
    bool last = false;         // the end of the file or an error
  };

  explicit ReadAhead(TrackCsvReader* reader) : reader_(reader), thread_([this] { Produce(); }) {}
  ~ReadAhead() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      cancel_ = true;
    }
    space_cv_.notify_all();
    thread_.join();
  }
  ReadAhead(const ReadAhead&) = delete;
  ReadAhead& operator=(const ReadAhead&) = delete;

  // The next batch (blocks); after one with `last`, none.
  Batch Next() {
    std::unique_lock<std::mutex> lock(mu_);
    ready_cv_.wait(lock, [&] { return !queue_.empty(); });
    Batch b = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    space_cv_.notify_one();
    return b;
  }

 private:
  static constexpr std::size_t kBatch = 4096, kQueued = 16;

  // Which fields of a vessel's record were set when it was last handed on.
  struct Published {
    bool seen = false, type = false, name = false, length = false;
  };

  void Produce() {
    std::vector<Published> published;
    Batch b;
    b.items.reserve(kBatch);
    Row row;
    try {
      for (;;) {
        if (!reader_->Next(&row)) {
          b.last = true;
          break;
        }
        if (row.vessel_index >= published.size()) published.resize(row.vessel_index + 1);
        Published& p = published[row.vessel_index];
        const VesselInfo& info = *row.info;
        int info_at = -1;
        if (!p.seen || p.type != !info.type.empty() || p.name != !info.name.empty() ||
            p.length != info.length_m.has_value()) {
          p = {true, !info.type.empty(), !info.name.empty(), info.length_m.has_value()};
          info_at = static_cast<int>(b.infos.size());
          b.infos.push_back(info);
        }
        b.items.push_back({row.vessel_index, info_at, row.kind, row.state});
        if (b.items.size() == kBatch) {
          if (!Push(std::move(b))) return;
          b = Batch{};
          b.items.reserve(kBatch);
        }
      }
    } catch (...) {
      b.error = std::current_exception();
      b.last = true;
    }
    Push(std::move(b));
  }

  // Queues `b`, waiting for room; false once cancelled.
  bool Push(Batch&& b) {
    std::unique_lock<std::mutex> lock(mu_);
    space_cv_.wait(lock, [&] { return cancel_ || queue_.size() < kQueued; });
    if (cancel_) return false;
    queue_.push_back(std::move(b));
    lock.unlock();
    ready_cv_.notify_one();
    return true;
  }

  TrackCsvReader* reader_;
  std::mutex mu_;
  std::condition_variable ready_cv_, space_cv_;
  std::deque<Batch> queue_;  // under mu_
  bool cancel_ = false;      // under mu_
  std::thread thread_;       // last: starts once the rest is built
};

// One pass of StreamTrackCsv. `time_ordered`: EncounterEngine's prompt frames
// (Options::time_ordered); nullopt when a row comes too late for them.
std::optional<StreamStats> StreamPass(const std::string& path, const EvalConfig& config,
                                      EvaluationRun* run, bool series, bool time_ordered,
                                      int threads) {
  TrackCsvReader reader(path, config.encounter.max_time_span_s);
  std::vector<EncounterResult> results;
  EncounterEngine engine(
      config, [&](EncounterResult&& r) { results.push_back(std::move(r)); },
      EncounterEngine::Options{.series = series, .time_ordered = time_ordered, .threads = threads});
  // Per vessel, indexed by the reader's dense vessel index: the engine handle
  // and counters, with no string or hash lookup per row.
  struct PerVessel {
    int handle = -1;
    std::size_t samples = 0, duplicates = 0;
  };
  std::vector<PerVessel> per;
  std::size_t reordered = 0, n = 0;
  // One row into the engine; false when it came too late (see above).
  auto add = [&](std::size_t vessel_index, const VesselInfo& info, const State& state,
                 VesselKind kind) {
    if (vessel_index >= per.size()) per.resize(vessel_index + 1);
    PerVessel& pv = per[vessel_index];
    if (pv.handle < 0) pv.handle = engine.Handle(info);
    switch (engine.Add(pv.handle, info, state, kind)) {
      case EncounterEngine::AddStatus::kTooLate:
        return false;
      case EncounterEngine::AddStatus::kDuplicate:
        ++pv.duplicates;
        break;
      case EncounterEngine::AddStatus::kReordered:
        ++reordered;
        [[fallthrough]];
      default:
        ++pv.samples;
    }
    if ((++n & 1023) == 0) engine.AdvanceTo(state.t_s);
    return true;
  };
  if (threads > 1) {
    ReadAhead ahead(&reader);
    std::vector<VesselInfo> infos;  // the reader's records as of the latest row
    for (bool last = false; !last;) {
      ReadAhead::Batch b = ahead.Next();
      for (const ReadAhead::Item& it : b.items) {
        if (it.vessel_index >= infos.size()) infos.resize(it.vessel_index + 1);
        if (it.info >= 0) infos[it.vessel_index] = b.infos[static_cast<std::size_t>(it.info)];
        if (!add(it.vessel_index, infos[it.vessel_index], it.state, it.kind)) return std::nullopt;
      }
      if (b.error) std::rethrow_exception(b.error);
      last = b.last;
    }
  } else {
    Row row;
    while (reader.Next(&row))
      if (!add(row.vessel_index, *row.info, row.state, row.kind)) return std::nullopt;
  }
  engine.Finish();
  if (n == 0) throw common::Error("input.215", path + ": no data rows after the header");
  if (const auto n_instants = engine.stats().instants)
    run->warnings.push_back(
        path + ": " +
        InstantsWarning(n_instants, "encounter.max_gap_s", config.encounter.max_gap_s));
  if (reordered)  // prefixed with the file, as LoadAndEvaluate's warnings are
    run->warnings.push_back(path + ": " + std::to_string(reordered) +
                            (reordered == 1 ? " row" : " rows") + " out of time order, sorted");
  for (const auto& [id, vi] : reader.vessels()) {
    const PerVessel& pv = per.at(reader.vessel_index(id));
    VesselReport v{vi, {}, pv.samples};
    if (pv.duplicates)
      v.notes.push_back(std::to_string(pv.duplicates) +
                        (pv.duplicates == 1 ? " duplicate timestamp" : " duplicate timestamps") +
                        " dropped (first kept)");
    if (pv.samples == 1) v.notes.push_back("one sample: not evaluated");
    run->vessels.push_back(std::move(v));
  }
  run->encounters = std::move(results);
  run->pruned_stationary = engine.stats().pruned_stationary;
  return StreamStats{n, engine.stats().peak_samples, engine.stats().pair_checks};
}

}  // namespace

std::optional<StreamStats> StreamTrackCsv(const std::string& path, const EvalConfig& config,
                                          EvaluationRun* run, bool series, int threads) {
  // A time-sorted file (the usual case: our own recordings) streams with
  // prompt frames. A file a little out of order is read again with frames
  // encounter.max_gap_s behind, which lets such rows catch up: the same
  // results, at the cost of reading it twice. (StreamPass fills *run only
  // when it succeeds.)
  if (auto st = StreamPass(path, config, run, series, /*time_ordered=*/true, threads)) return st;
  return StreamPass(path, config, run, series, /*time_ordered=*/false, threads);
}

void LoadAndEvaluate(const std::vector<std::pair<std::string, Format>>& files,
                     const LoadRunOptions& o, const EvalConfig& config, EvaluationRun* run) {
  LoadOptions lo;
  lo.max_gap_s = config.encounter.max_gap_s;
  lo.resample_period_s = o.ais_resample_s;
  lo.ships_path = o.ships_path;
  lo.max_time_span_s = config.encounter.max_time_span_s;
  std::vector<Track> tracks;
  std::set<std::string> ids;
  std::string names;  // every file, for messages about the whole set
  for (const auto& f : files) names += (names.empty() ? "" : ", ") + f.first;
  // Several AIS files are one data set: one load, one time base and origin.
  const bool all_ais = std::all_of(files.begin(), files.end(),
                                   [](const auto& f) { return f.second == Format::kAis; });
  // AIS report gaps are bridged up to encounter.ais_max_gap_s (docs/scoring.md,
  // "AIS gaps"); exact inputs keep encounter.max_gap_s. One engine has one gap
  // limit, so a run that mixes AIS with exact input keeps the exact one.
  const bool bridge = all_ais && config.encounter.ais_max_gap_s > config.encounter.max_gap_s;
  if (bridge) lo.bridge_max_gap_s = config.encounter.ais_max_gap_s;
  std::vector<std::pair<std::string, LoadedLog>> logs;
  if (all_ais && files.size() > 1) {
    std::vector<std::string> paths;
    paths.reserve(files.size());
    for (const auto& f : files) paths.push_back(f.first);
    logs.emplace_back(names, LoadAis(paths, lo));
  } else {
    for (const auto& [path, fmt] : files) logs.emplace_back(path, Load(path, fmt, lo));
  }
  for (auto& [path, log] : logs) {
    // Each alog or lat/lon file has its own time zero and map origin:
    // merging them with other files would put vessels in different frames.
    if (logs.size() > 1 && (log.utc_start || log.origin_lat_lon))
      throw common::Error(
          "input.231", path +
                           ": has its own time base or lat/lon origin; evaluate alog and lat/lon "
                           "files one at a time (several AIS files, and nothing else, are one data "
                           "set)");
    for (auto& w : log.warnings) run->warnings.push_back(path + ": " + w);
    if (log.utc_start && !run->utc_start) run->utc_start = log.utc_start;
    for (auto& t : log.tracks) {
      if (!ids.insert(t.info().id).second)
        throw common::Error("input.230", path + ": vessel id '" + t.info().id +
                                             "' also appears in an earlier input file");
      VesselReport v{t.info(), {}, t.size()};
      if (auto it = log.vessel_notes.find(t.info().id); it != log.vessel_notes.end())
        v.notes = it->second;
      run->vessels.push_back(std::move(v));
      tracks.push_back(std::move(t));
    }
  }
  // AIS courses and speeds jitter (docs/ais-noise.md): their maneuvers are
  // measured above the AIS noise floor. Exact inputs keep the thresholds.
  const bool any_ais = std::any_of(files.begin(), files.end(),
                                   [](const auto& f) { return f.second == Format::kAis; });
  const EvalConfig effective = any_ais ? ForAisInput(config) : config;
  // The report records the thresholds used.
  if (any_ais) run->config = effective;
  if (any_ais && !all_ais)
    run->warnings.push_back(
        names +
        ": AIS gaps are not bridged (encounter.ais_max_gap_s) in a run mixed with exact "
        "input; gaps > encounter.max_gap_s = " +
        common::FormatNumber(config.encounter.max_gap_s) + " s split the tracks");
  EncounterEngine::Options engine_options;
  engine_options.series = o.series;
  engine_options.threads = o.threads;
  if (all_ais) {
    engine_options.max_gap_s = lo.bridge_max_gap_s;  // 0 (= max_gap_s) when not bridging
    engine_options.estimate_across_gaps = true;
  }
  EncounterEngine::Stats stats;
  run->encounters = EvaluateTracks(tracks, effective, engine_options, &stats);
  run->pruned_stationary = stats.pruned_stationary;
  if (stats.instants)
    run->warnings.push_back(
        names + ": " +
        InstantsWarning(stats.instants, bridge ? "encounter.ais_max_gap_s" : "encounter.max_gap_s",
                        bridge ? config.encounter.ais_max_gap_s : config.encounter.max_gap_s));
}

}  // namespace roadtest::evaluator::io
