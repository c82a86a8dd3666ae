#include "tools/evaluate_command.h"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>
#include <unordered_map>

#include <spdlog/spdlog.h>

#include "common/error.h"
#include "common/log.h"
#include "common/number_format.h"
#include "evaluator/config.h"
#include "evaluator/encounter.h"
#include "evaluator/io/driver.h"
#include "evaluator/io/readers.h"
#include "evaluator/report.h"

namespace roadtest::tools {
namespace {

using evaluator::EncounterEngine;
using evaluator::EncounterResult;
using evaluator::EvalConfig;
using evaluator::EvaluationRun;

EvalConfig EffectiveConfig(const EvaluateOptions& o) {
  if (!o.preset.empty() && o.preset != "ship" && o.preset != "usv")
    throw common::Error("usage.401", "--preset " + o.preset + " must be ship or usv");
  if (!o.config_path.empty()) return evaluator::LoadConfigFile(o.config_path, o.preset);
  return evaluator::Preset(o.preset.empty() ? "ship" : o.preset);
}

}  // namespace

namespace {

// Runs `write` on `f`; false when it or the stream failed.
bool WriteThrough(std::ofstream& f, const StagedOutput::Writer& write) {
  try {
    write(f);
  } catch (const std::ios_base::failure&) {
    return false;
  }
  f.close();
  return static_cast<bool>(f);
}

}  // namespace

StagedOutput::StagedOutput(std::string path, Writer write) : path_(std::move(path)) {
  // A special file (/dev/null, a FIFO, a terminal) is written through at
  // Commit, never replaced by a rename: `--csv /dev/null` as root must not
  // destroy the device.
  std::error_code sec;
  const auto st = std::filesystem::status(path_, sec);
  if (!sec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    write_ = std::move(write);
    return;
  }
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  std::ofstream f(tmp_, std::ios::binary | std::ios::trunc);
  if (!f) {
    tmp_.clear();
    throw common::Error("output.301", path_ + ": cannot write the output file");
  }
  if (!WriteThrough(f, write)) {
    Discard();
    throw common::Error("output.301", path_ + ": cannot write the output file");
  }
}

StagedOutput::StagedOutput(std::string path, std::string content)
    : StagedOutput(std::move(path), [c = std::move(content)](std::ostream& f) { f << c; }) {}

StagedOutput::~StagedOutput() { Discard(); }

void StagedOutput::Discard() {
  if (!tmp_.empty()) std::remove(tmp_.c_str());
  tmp_.clear();
}

void StagedOutput::Commit() {
  if (tmp_.empty()) {  // a special file
    std::ofstream f(path_, std::ios::binary);
    if (!f || !WriteThrough(f, write_))
      throw common::Error("output.301", path_ + ": cannot write the output file");
    return;
  }
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    Discard();
    throw common::Error("output.301",
                        path_ + ": cannot write the output file (" + ec.message() + ")");
  }
  tmp_.clear();
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  StagedOutput(path, content).Commit();
}

namespace {

using Inputs = std::vector<std::pair<std::string, evaluator::io::Format>>;

constexpr int kMaxThreads = 256;

// EvaluateOptions::threads, 0 resolved to the CPUs this process may run on
// (its affinity mask: `taskset` and container cpusets count, not the host's
// cores), else the number of cores.
int ThreadsOf(const EvaluateOptions& o) {
  if (o.threads > 0) return o.threads;
  int cores = static_cast<int>(std::thread::hardware_concurrency());
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) cores = CPU_COUNT(&set);
  return std::clamp(cores, 1, kMaxThreads);
}

bool AnyAis(const Inputs& files) {
  return std::any_of(files.begin(), files.end(),
                     [](const auto& f) { return f.second == evaluator::io::Format::kAis; });
}

// The input files with their formats; checks the options that concern them.
Inputs InputsOf(const EvaluateOptions& o, const EvalConfig& config) {
  if (o.files.empty())
    throw common::Error("usage.402", "evaluate needs at least one FILE (or --print-config)");
  const auto forced = evaluator::io::FormatFromName(o.format);
  if (!forced)
    throw common::Error("usage.403", "--format " + o.format + " must be auto, csv, ais or alog");
  constexpr double kMin = evaluator::io::LoadOptions::kMinResamplePeriodS;
  if (!(o.resample_s == 0.0 ||
        (o.resample_s >= kMin && o.resample_s <= config.encounter.max_gap_s)))
    throw common::Error("usage.404", "--resample-s " + common::FormatNumber(o.resample_s) +
                                         " must be 0 (keep every report) or within [" +
                                         common::FormatNumber(kMin) + ", encounter.max_gap_s = " +
                                         common::FormatNumber(config.encounter.max_gap_s) + "]");
  if (o.threads < 0 || o.threads > kMaxThreads)
    throw common::Error("usage.415", "--threads " + std::to_string(o.threads) +
                                         " must be within [1, " + std::to_string(kMaxThreads) +
                                         "] (or 0: every core)");
  Inputs files;
  for (const auto& f : o.files)
    files.emplace_back(
        f, *forced == evaluator::io::Format::kAuto ? evaluator::io::DetectFormat(f) : *forced);
  if (!o.ships_path.empty() && !AnyAis(files))
    throw common::Error("usage.407",
                        "--ships " + o.ships_path +
                            ": a ship register applies to AIS input only, and no input "
                            "file is AIS");
  return files;
}

// A fresh run recording what besides the configuration shaped its results
// (JSON "options").
EvaluationRun StartRun(const EvaluateOptions& o, const EvalConfig& config, const Inputs& files) {
  EvaluationRun r;
  r.config = config;
  for (const auto& [path, fmt] : files) r.inputs.push_back({path, evaluator::io::FormatName(fmt)});
  if (AnyAis(files)) r.ais_resample_s = o.resample_s;
  if (!o.ships_path.empty()) r.ships_path = o.ships_path;
  r.vessel_filter = o.vessels;
  return r;
}

// A single track CSV streams; anything else (or a CSV too far out of
// order to stream) is loaded whole.
EvaluationRun Evaluate(const EvaluateOptions& o, const EvalConfig& config, const Inputs& files) {
  EvaluationRun run = StartRun(o, config, files);
  if (files.size() == 1 && files[0].second == evaluator::io::Format::kTrackCsv) {
    if (evaluator::io::StreamTrackCsv(files[0].first, config, &run, o.verbosity >= 2, ThreadsOf(o)))
      return run;
    run = StartRun(o, config, files);
    run.warnings.push_back(files[0].first +
                           ": rows more than encounter.max_gap_s out of time order; loaded whole");
  }
  evaluator::io::LoadAndEvaluate(files,
                                 {.ais_resample_s = o.resample_s,
                                  .ships_path = o.ships_path,
                                  .series = o.verbosity >= 2,
                                  .threads = ThreadsOf(o)},
                                 config, &run);
  return run;
}

// Notes stationary vessels once each, applies --vessel, orders the encounters.
void Finalize(const EvaluateOptions& o, EvaluationRun* run) {
  std::map<std::string, int> stationary;
  for (const auto& r : run->encounters)
    if (r.maneuver.stationary) ++stationary[r.vessel];
  for (auto& v : run->vessels)
    if (auto it = stationary.find(v.info.id); it != stationary.end())
      v.notes.push_back("stationary in " + common::CountOf(it->second, "encounter", "encounters") +
                        ": heading meaningless, no rule, no maneuver penalties attributed");
  if (!o.vessels.empty()) {
    const std::set<std::string> keep(o.vessels.begin(), o.vessels.end());
    std::erase_if(run->encounters, [&](const EncounterResult& r) { return !keep.count(r.vessel); });
    std::erase_if(run->vessels,
                  [&](const evaluator::VesselReport& v) { return !keep.count(v.info.id); });
  }
  evaluator::SortEncounters(&run->encounters);
}

// Both files are staged beside their targets before either replaces one: a
// failure while writing either leaves every earlier file at those paths as
// it was and no partial output (the staged files are removed).
// The CSV and JSON files (staged, then committed together: FailingRuns...
// in cli_test), then the text report on `out`. With more than one thread
// the JSON is staged on a thread of its own while this one stages the CSV
// and renders the text: the same bytes, and the same error (the CSV's first)
// when a file cannot be written.
void WriteReports(const EvaluateOptions& o, const EvaluationRun& run, std::ostream& out) {
  std::optional<StagedOutput> csv_out, json_out;
  auto stage_json = [&] {
    json_out.emplace(o.json_path,
                     [&](std::ostream& f) { evaluator::WriteJson(run, f, ThreadsOf(o)); });
  };
  const bool parallel = ThreadsOf(o) > 1 && !o.json_path.empty();
  std::exception_ptr json_error;
  std::thread json_thread;
  if (parallel)
    json_thread = std::thread([&] {
      try {
        stage_json();
      } catch (...) {
        json_error = std::current_exception();
      }
    });
  std::ostringstream text;
  try {
    if (!o.csv_path.empty())
      csv_out.emplace(o.csv_path, [&](std::ostream& f) { evaluator::WriteCsv(run, f); });
    if (parallel) evaluator::WriteText(run, o.verbosity, text);
  } catch (...) {
    if (json_thread.joinable()) json_thread.join();
    throw;
  }
  if (json_thread.joinable()) json_thread.join();
  if (json_error) std::rethrow_exception(json_error);
  if (!parallel && !o.json_path.empty()) stage_json();
  if (csv_out) csv_out->Commit();
  if (json_out) json_out->Commit();
  if (parallel)
    out << text.view();
  else
    evaluator::WriteText(run, o.verbosity, out);
}

// A file whose first line is the Kystverket ship register's header.
bool LooksLikeShipRegister(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::string head;
  std::getline(f, head);
  return head.rfind("mmsi;imo;name;callsign", 0) == 0;
}

// Without --ships: the ship registers in the folders of the AIS inputs (at
// most kRegisterScan files looked at per folder), so that the report can
// suggest them.
constexpr int kRegisterScan = 200;
std::vector<std::string> RegistersBeside(const EvaluateOptions& o, const Inputs& files) {
  namespace fs = std::filesystem;
  std::vector<std::string> found;
  if (!o.ships_path.empty()) return found;
  std::set<fs::path> dirs;
  for (const auto& [path, fmt] : files)
    if (fmt == evaluator::io::Format::kAis) {
      const fs::path parent = fs::path(path).parent_path();  // as the user wrote it
      dirs.insert(parent.empty() ? fs::path(".") : parent);
    }
  for (const fs::path& d : dirs) {
    std::error_code ec;
    int looked = 0;
    for (const auto& e : fs::directory_iterator(d, ec)) {
      if (++looked > kRegisterScan) break;
      if (!e.is_regular_file(ec) || e.path().extension() != ".csv") continue;
      const bool input = std::any_of(files.begin(), files.end(), [&](const auto& f) {
        return fs::equivalent(f.first, e.path(), ec);
      });
      if (!input && LooksLikeShipRegister(e.path())) found.push_back(e.path().string());
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

EvaluationRun EvaluateForReport(const EvaluateOptions& o) {
  const EvalConfig config = EffectiveConfig(o);
  const Inputs files = InputsOf(o, config);
  EvaluationRun run = Evaluate(o, config, files);
  Finalize(o, &run);
  return run;
}

int RunEvaluate(const EvaluateOptions& o, std::ostream& out, std::ostream& err) {
  try {
    common::SetUpLogging({.component = "evaluate", .level = o.log_level, .short_console = true});
    if (o.print_config) {
      out << evaluator::ToJson(EffectiveConfig(o)).dump(2) << "\n";
      return 0;
    }
    EvaluationRun run = EvaluateForReport(o);
    for (const auto& w : run.warnings) spdlog::warn("{}", w);
    WriteReports(o, run, out);
    for (const std::string& reg : RegistersBeside(o, InputsOf(o, run.config)))
      out << "hint: " << reg
          << " looks like a ship register (mmsi;imo;name;callsign;...); add --ships " << reg
          << " for the vessels' names, types and lengths\n";
    if (run.encounters.empty()) {
      err << "roadtest evaluate: no encounter found: nothing to judge (exit 3)\n";
      return 3;
    }
    return 0;
  } catch (const common::Error& e) {
    err << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "[roadtest.internal.900] " << e.what() << "\n";
    return 2;
  }
}

}  // namespace roadtest::tools
