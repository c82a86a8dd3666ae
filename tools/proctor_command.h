// `roadtest proctor` and `roadtest scenario expand|list`.
#pragma once

#include <iosfwd>
#include <string>

#include "proctor/proctor.h"
#include "tools/log_flags.h"

namespace roadtest::tools {

struct ProctorCommandOptions {
  std::string suite_path;
  proctor::ProctorOptions proctor;
  bool realtime = false;
  LogFlags log;  ///< default log file OUT/proctor.log
};

/// Runs the suite; prints progress per scenario. Exit: 0 every scenario
/// completed, 3 one or more inconclusive, 2 bad input or usage.
int RunProctor(const ProctorCommandOptions& options, std::ostream& out, std::ostream& err);

/// `scenario expand FILE` (concrete scenarios as JSON) and `scenario list FILE`
/// (the count and ids). Exit 0, or 2 for a bad file.
int RunScenarioExpand(const std::string& path, std::ostream& out, std::ostream& err);
int RunScenarioList(const std::string& path, std::ostream& out, std::ostream& err);
/// `roadtest scenario import FILE_OR_DIR`: a DNV traffic situation file or a
/// directory of them as the roadtest suite it becomes (JSON on `out`, to
/// save and edit); the suite is parsed before it is printed, so what prints
/// runs. Files in a directory that are not situations are named on `err`.
/// Exit 0, or 2 with the error.
int RunScenarioImport(const std::string& path, std::ostream& out, std::ostream& err);

/// `roadtest scenario check FILE`: per scenario and contact, the predicted
/// CPA, TCPA and Alg. 3 role at detection on straight courses
/// (proctor::CheckScenario); exit 2 when an intended_role disagrees (each
/// named on `err` with both roles) or the suite is invalid, else 0.
int RunScenarioCheck(const std::string& path, std::ostream& out, std::ostream& err);

}  // namespace roadtest::tools
