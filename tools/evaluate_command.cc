#include "tools/evaluate_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <unordered_map>

#include "evaluator/config.h"
#include "evaluator/encounter.h"
#include "evaluator/error.h"
#include "evaluator/io/readers.h"
#include "evaluator/report.h"

namespace roadtest::cli {
namespace {

using eval::EncounterEngine;
using eval::EncounterResult;
using eval::EvalConfig;
using eval::EvaluationRun;

EvalConfig EffectiveConfig(const EvaluateOptions& o) {
  if (!o.preset.empty() && o.preset != "ship" && o.preset != "usv")
    throw Error("usage.401", "--preset " + o.preset + " must be ship or usv");
  if (!o.config_path.empty()) return eval::LoadConfigFile(o.config_path, o.preset);
  return eval::Preset(o.preset.empty() ? "ship" : o.preset);
}

}  // namespace

namespace {

// Moored vessels reporting every few minutes are seen only at such instants
// under the default gap limit: the message says which limit bridges them.
std::string InstantsWarning(std::uint64_t n, double max_gap_s) {
  return std::to_string(n) + (n == 1 ? " encounter" : " encounters") +
         " seen at a single instant only (a vessel with one sample, or samples isolated by gaps "
         "> encounter.max_gap_s = " +
         FormatNumber(max_gap_s) + " s): not evaluated";
}

// One pass of StreamTrackCsv. `time_ordered`: EncounterEngine's prompt frames
// (Options::time_ordered); nullopt when a row comes too late for them.
std::optional<StreamStats> StreamPass(const std::string& path, const EvalConfig& config,
                                      EvaluationRun* run, bool series, bool time_ordered) {
  eval::io::TrackCsvReader reader(path);
  std::vector<EncounterResult> results;
  EncounterEngine engine(
      config, [&](EncounterResult&& r) { results.push_back(std::move(r)); },
      EncounterEngine::Options{.series = series, .time_ordered = time_ordered});
  // Per vessel, indexed by the reader's dense vessel index: the engine handle
  // and counters, with no string or hash lookup per row.
  struct PerVessel {
    int handle = -1;
    std::size_t samples = 0, duplicates = 0;
  };
  std::vector<PerVessel> per;
  std::size_t reordered = 0, n = 0;
  eval::io::Row row;
  while (reader.Next(&row)) {
    if (row.vessel_index >= per.size()) per.resize(row.vessel_index + 1);
    PerVessel& pv = per[row.vessel_index];
    if (pv.handle < 0) pv.handle = engine.Handle(*row.info);
    switch (engine.Add(pv.handle, *row.info, row.state)) {
      case EncounterEngine::AddStatus::kTooLate:
        return std::nullopt;
      case EncounterEngine::AddStatus::kDuplicate:
        ++pv.duplicates;
        break;
      case EncounterEngine::AddStatus::kReordered:
        ++reordered;
        [[fallthrough]];
      default:
        ++pv.samples;
    }
    if ((++n & 1023) == 0) engine.AdvanceTo(row.state.t_s);
  }
  engine.Finish();
  if (n == 0) throw Error("input.215", path + ": no data rows after the header");
  if (const auto n_instants = engine.stats().instants)
    run->warnings.push_back(path + ": " + InstantsWarning(n_instants, config.encounter.max_gap_s));
  if (reordered)  // prefixed with the file, as LoadWhole's warnings are
    run->warnings.push_back(path + ": " + std::to_string(reordered) +
                            (reordered == 1 ? " row" : " rows") + " out of time order, sorted");
  for (const auto& [id, vi] : reader.vessels()) {
    const PerVessel& pv = per.at(reader.vessel_index(id));
    eval::VesselReport v{vi, {}, pv.samples};
    if (pv.duplicates)
      v.notes.push_back(std::to_string(pv.duplicates) +
                        (pv.duplicates == 1 ? " duplicate timestamp" : " duplicate timestamps") +
                        " dropped (first kept)");
    if (pv.samples == 1) v.notes.push_back("one sample: not evaluated");
    run->vessels.push_back(std::move(v));
  }
  run->encounters = std::move(results);
  return StreamStats{n, engine.stats().peak_samples, engine.stats().pair_checks};
}

}  // namespace

std::optional<StreamStats> StreamTrackCsv(const std::string& path, const EvalConfig& config,
                                          EvaluationRun* run, bool series) {
  // A time-sorted file (the usual case: our own recordings) streams with
  // prompt frames. A file a little out of order is read again with frames
  // encounter.max_gap_s behind, which lets such rows catch up: the same
  // results, at the cost of reading it twice. (StreamPass fills *run only
  // when it succeeds.)
  if (auto st = StreamPass(path, config, run, series, /*time_ordered=*/true)) return st;
  return StreamPass(path, config, run, series, /*time_ordered=*/false);
}

namespace {

void LoadWhole(const std::vector<std::pair<std::string, eval::io::Format>>& files,
               const EvaluateOptions& o, const EvalConfig& config, EvaluationRun* run) {
  eval::io::LoadOptions lo;
  lo.max_gap_s = config.encounter.max_gap_s;
  lo.resample_period_s = o.resample_s;
  lo.ships_path = o.ships_path;
  std::vector<eval::Track> tracks;
  std::set<std::string> ids;
  std::string names;  // every file, for messages about the whole set
  for (const auto& f : files) names += (names.empty() ? "" : ", ") + f.first;
  // Several AIS files are one data set: one load, one time base and origin.
  const bool all_ais = std::all_of(
      files.begin(), files.end(), [](const auto& f) { return f.second == eval::io::Format::kAis; });
  std::vector<std::pair<std::string, eval::io::LoadedLog>> logs;
  if (all_ais && files.size() > 1) {
    std::vector<std::string> paths;
    for (const auto& f : files) paths.push_back(f.first);
    logs.emplace_back(names, eval::io::LoadAis(paths, lo));
  } else {
    for (const auto& [path, fmt] : files) logs.emplace_back(path, eval::io::Load(path, fmt, lo));
  }
  for (auto& [path, log] : logs) {
    // Each alog or lat/lon file has its own time zero and map origin:
    // merging them with other files would put vessels in different frames.
    if (logs.size() > 1 && (log.utc_start || log.origin_lat_lon))
      throw Error("input.231",
                  path +
                      ": has its own time base or lat/lon origin; evaluate alog and lat/lon "
                      "files one at a time (several AIS files, and nothing else, are one data "
                      "set)");
    for (auto& w : log.warnings) run->warnings.push_back(path + ": " + w);
    if (log.utc_start && !run->utc_start) run->utc_start = log.utc_start;
    for (auto& t : log.tracks) {
      if (!ids.insert(t.info().id).second)
        throw Error("input.230", path + ": vessel id '" + t.info().id +
                                     "' also appears in an earlier input file");
      eval::VesselReport v{t.info(), {}, t.size()};
      if (auto it = log.vessel_notes.find(t.info().id); it != log.vessel_notes.end())
        v.notes = it->second;
      run->vessels.push_back(std::move(v));
      tracks.push_back(std::move(t));
    }
  }
  EncounterEngine::Stats stats;
  run->encounters = eval::EvaluateTracks(tracks, config, &stats);
  if (stats.instants)
    run->warnings.push_back(names + ": " +
                            InstantsWarning(stats.instants, config.encounter.max_gap_s));
}

}  // namespace

StagedOutput::StagedOutput(std::string path, std::string content) : path_(std::move(path)) {
  // A special file (/dev/null, a FIFO, a terminal) is written through at
  // Commit, never replaced by a rename: `--csv /dev/null` as root must not
  // destroy the device.
  std::error_code sec;
  const auto st = std::filesystem::status(path_, sec);
  if (!sec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    content_ = std::move(content);
    return;
  }
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  std::ofstream f(tmp_, std::ios::binary | std::ios::trunc);
  if (!f) {
    tmp_.clear();
    throw Error("output.301", path_ + ": cannot write the output file");
  }
  f << content;
  f.close();
  if (!f) {
    Discard();
    throw Error("output.301", path_ + ": cannot write the output file");
  }
}

StagedOutput::~StagedOutput() { Discard(); }

void StagedOutput::Discard() {
  if (!tmp_.empty()) std::remove(tmp_.c_str());
  tmp_.clear();
}

void StagedOutput::Commit() {
  if (tmp_.empty()) {  // a special file
    std::ofstream f(path_, std::ios::binary);
    f << content_;
    if (!f) throw Error("output.301", path_ + ": cannot write the output file");
    return;
  }
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    Discard();
    throw Error("output.301", path_ + ": cannot write the output file (" + ec.message() + ")");
  }
  tmp_.clear();
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  StagedOutput(path, content).Commit();
}

int RunEvaluate(const EvaluateOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const EvalConfig config = EffectiveConfig(o);
    if (o.print_config) {
      out << eval::ToJson(config).dump(2) << "\n";
      return 0;
    }
    if (o.files.empty())
      throw Error("usage.402", "evaluate needs at least one FILE (or --print-config)");
    const auto forced = eval::io::FormatFromName(o.format);
    if (!forced)
      throw Error("usage.403", "--format " + o.format + " must be auto, csv, ais or alog");
    if (!(o.resample_s >= 0.0 && o.resample_s <= config.encounter.max_gap_s))
      throw Error("usage.404", "--resample-s " + FormatNumber(o.resample_s) +
                                   " must be within [0, encounter.max_gap_s = " +
                                   FormatNumber(config.encounter.max_gap_s) + "]");
    std::vector<std::pair<std::string, eval::io::Format>> files;
    for (const auto& f : o.files)
      files.emplace_back(f,
                         *forced == eval::io::Format::kAuto ? eval::io::DetectFormat(f) : *forced);

    const bool any_ais = std::any_of(files.begin(), files.end(), [](const auto& f) {
      return f.second == eval::io::Format::kAis;
    });
    if (!o.ships_path.empty() && !any_ais)
      throw Error("usage.407", "--ships " + o.ships_path +
                                   ": a ship register applies to AIS input only, and no input "
                                   "file is AIS");
    // What the run records besides the configuration (JSON "options").
    auto start_run = [&](EvaluationRun* r) {
      *r = EvaluationRun{};
      r->config = config;
      for (const auto& [path, fmt] : files) r->inputs.push_back({path, eval::io::FormatName(fmt)});
      if (any_ais) r->ais_resample_s = o.resample_s;
      if (!o.ships_path.empty()) r->ships_path = o.ships_path;
      r->vessel_filter = o.vessels;
    };
    EvaluationRun run;
    start_run(&run);
    bool streamed = false;
    if (files.size() == 1 && files[0].second == eval::io::Format::kTrackCsv) {
      streamed = StreamTrackCsv(files[0].first, config, &run, o.verbosity >= 2).has_value();
      if (!streamed) {
        start_run(&run);
        run.warnings.push_back(
            files[0].first +
            ": rows more than encounter.max_gap_s out of time order; loaded whole");
      }
    }
    if (!streamed) LoadWhole(files, o, config, &run);

    // Stationary vessels: say so once per vessel.
    std::map<std::string, int> stationary;
    for (const auto& r : run.encounters)
      if (r.maneuver.stationary) ++stationary[r.vessel];
    for (auto& v : run.vessels)
      if (auto it = stationary.find(v.info.id); it != stationary.end())
        v.notes.push_back("stationary in " + std::to_string(it->second) +
                          " encounter(s): heading meaningless, no rule, no maneuver penalties "
                          "attributed");

    if (!o.vessels.empty()) {
      const std::set<std::string> keep(o.vessels.begin(), o.vessels.end());
      std::erase_if(run.encounters,
                    [&](const EncounterResult& r) { return !keep.count(r.vessel); });
      std::erase_if(run.vessels,
                    [&](const eval::VesselReport& v) { return !keep.count(v.info.id); });
    }
    eval::SortEncounters(&run.encounters);

    // Both files are staged beside their targets before either replaces
    // one: a failure while writing either leaves every earlier file at those
    // paths as it was and no partial output (the staged files are removed).
    std::optional<StagedOutput> csv_out, json_out;
    if (!o.csv_path.empty()) {
      std::ostringstream csv;
      eval::WriteCsv(run, csv);
      csv_out.emplace(o.csv_path, csv.str());
    }
    if (!o.json_path.empty()) json_out.emplace(o.json_path, eval::ToJson(run).dump(2) + "\n");
    if (csv_out) csv_out->Commit();
    if (json_out) json_out->Commit();
    eval::WriteText(run, o.verbosity, out);
    if (run.encounters.empty()) {
      err << "roadtest evaluate: no encounter found: nothing to judge (exit 3)\n";
      return 3;
    }
    return 0;
  } catch (const Error& e) {
    err << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "[roadtest.internal.900] " << e.what() << "\n";
    return 2;
  }
}

}  // namespace roadtest::cli
