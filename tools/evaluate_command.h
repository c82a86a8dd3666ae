// `roadtest evaluate`: post-mission analysis of recorded logs (paper Sect. 6.4).
// Reads track CSV, AIS or MOOS-IvP alog files, evaluates every pair with the
// scoring core, prints the text report and writes the CSV/JSON reports.
//
// Exit codes: 0 evaluated; 2 bad input or usage (nothing written); 3 no
// encounter found (nothing to judge is not a pass).
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "evaluator/config.h"
#include "evaluator/report.h"

namespace roadtest::tools {

struct EvaluateOptions {
  std::vector<std::string> files;
  std::string format = "auto";      ///< auto | csv | ais | alog
  std::string config_path;          ///< optional eval.json
  std::string preset;               ///< optional: ship | usv
  std::string ships_path;           ///< optional full_shipdata.csv
  std::string json_path, csv_path;  ///< optional outputs
  int verbosity = 0;
  std::vector<std::string> vessels;  ///< report only these (all pairs are still evaluated)
  double resample_s = 10.0;          ///< AIS resampling grid
  bool print_config = false;
  /// Warnings go to stderr through the log at this level or finer
  /// (common::kLogLevelNames); the text report lists them whatever it is.
  std::string log_level = "info";
  /// Threads to evaluate with (io::StreamTrackCsv, EncounterEngine::
  /// Options::threads); 0 = every core this process may run on (its CPU
  /// affinity, so `taskset` and container cpusets count).
  /// The report is the same for every value.
  int threads = 0;
};

/// The run `roadtest evaluate` reports for `options`: the effective
/// configuration, the inputs read and scored, the --vessel filter applied
/// and the encounters ordered; nothing logged or written. RunEvaluate prints
/// and writes exactly this run, and the Python module (docs/python.md)
/// returns its ToJson, so both give the same records. `print_config` is not
/// looked at. Throws common::Error (usage.4xx, config.1xx, input.2xx) for bad
/// options or input.
evaluator::EvaluationRun EvaluateForReport(const EvaluateOptions& options);

/// Runs the command; returns the exit code. Messages go to `err`.
int RunEvaluate(const EvaluateOptions& options, std::ostream& out, std::ostream& err);

/// An output file written in two steps, so that several outputs replace
/// their targets only when all of them could be written: the constructor
/// writes the content beside `path` (PATH.tmp.PID), streamed by `write`,
/// Commit() renames it over `path`. Destroyed uncommitted, it removes the
/// staged file and leaves `path` as it was. A special file (/dev/null, a
/// FIFO, a terminal) is written through at Commit() instead (`write` is
/// called then, so what it refers to must still exist), never replaced.
/// Throws common::Error("output.301") naming `path`.
class StagedOutput {
 public:
  using Writer = std::function<void(std::ostream&)>;
  StagedOutput(std::string path, Writer write);
  StagedOutput(std::string path, std::string content);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  void Commit();

 private:
  void Discard();
  std::string path_;
  std::string tmp_;  // staged file; empty for a special file or once committed
  Writer write_;     // a special file's content, written at Commit()
};

/// Writes `content` to `path` atomically (StagedOutput, then Commit), so a
/// failure never leaves a partial output file. Throws common::Error("output.301").
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace roadtest::tools
