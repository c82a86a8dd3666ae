// roadtest: the command-line entry point.
//
// `roadtest evaluate ...` runs here, in a binary that links only the scoring
// core, the log readers and the reports: no Fast DDS, OpenSSL or SQLite is
// loaded, so scoring a small file costs milliseconds, not the tens of
// milliseconds a DDS-linked binary spends loading and relocating its
// libraries (docs/performance.md, "Real AIS"). Every other command line
// (`run`, `proctor`, `verify`, `--help`, ...) is handed unchanged, argv[0]
// included, to `roadtest-full` beside this binary (tools/roadtest_full_main.cc),
// which has every command, evaluate too.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "tools/evaluate_cli.h"
#include "tools/evaluate_command.h"

namespace {

// `roadtest evaluate ...` with the options of tools/evaluate_cli.h.
int RunEvaluateHere(int argc, char** argv) {
  CLI::App app{"roadtest: a COLREGS certification road test for autonomous vessels"};
  app.require_subcommand(1);
  roadtest::tools::EvaluateOptions ev;
  roadtest::tools::AddEvaluateCommand(app, &ev);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return roadtest::tools::RunEvaluate(ev, std::cout, std::cerr);
}

// Replaces this process with roadtest-full (same arguments); returns only
// when that binary cannot be started.
int HandOver(char** argv) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::canonical("/proc/self/exe", ec);
  const fs::path full = (ec ? fs::path("roadtest") : self).parent_path() / "roadtest-full";
  ::execv(full.c_str(), argv);
  const int err = errno;
  std::cerr << "[roadtest.internal.901] " << full.string() << ": cannot start ("
            << std::strerror(err)
            << "): every command but evaluate runs in roadtest-full, installed beside "
               "roadtest; reinstall roadtest\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc >= 2 && std::string_view(argv[1]) == "evaluate") return RunEvaluateHere(argc, argv);
    return HandOver(argv);
  } catch (const std::exception& e) {  // a bug or exhausted memory: say so, never abort
    std::cerr << "[roadtest.internal.900] " << e.what() << "\n";
    return 2;
  }
}
