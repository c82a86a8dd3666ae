// roadtest: the command-line entry point. Parses options, runs one command,
// maps failures to exit codes (2 = usage or bad input).
#include <CLI/CLI.hpp>
#include <iostream>

#include "tools/evaluate_command.h"

int main(int argc, char** argv) {
  CLI::App app{"roadtest: a COLREGS certification road test for autonomous vessels"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(ROADTEST_VERSION));

  roadtest::cli::EvaluateOptions ev;
  CLI::App* evaluate = app.add_subcommand("evaluate", "Score recorded logs (track CSV, AIS, MOOS-IvP alog)");
  evaluate->add_option("FILE", ev.files, "Log files; all vessels of all files are evaluated together");
  evaluate->add_option("--format", ev.format, "auto | csv | ais | alog")->capture_default_str();
  evaluate->add_option("--config", ev.config_path, "Evaluation configuration JSON (docs/configuration.md)");
  evaluate->add_option("--preset", ev.preset, "ship (default) | usv");
  evaluate->add_option("--ships", ev.ships_path, "AIS ship register (full_shipdata.csv layout)");
  evaluate->add_option("--json", ev.json_path, "Write the roadtest.evaluation/1 JSON report here");
  evaluate->add_option("--csv", ev.csv_path, "Write one CSV row per encounter and perspective here");
  evaluate->add_flag("-v", ev.verbosity, "-v: every penalty with its sentence; -vv: also the measured series");
  evaluate->add_option("--vessel", ev.vessels, "Report only this vessel id (repeatable)");
  evaluate->add_option("--resample-s", ev.resample_s, "AIS resampling grid, s")->capture_default_str();
  evaluate->add_flag("--print-config", ev.print_config, "Print the effective configuration (every key) and exit");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (evaluate->parsed()) return roadtest::cli::RunEvaluate(ev, std::cout, std::cerr);
  return 2;
}
