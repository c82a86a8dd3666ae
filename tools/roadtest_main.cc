// roadtest: the command-line entry point. Parses options, runs one command,
// maps failures to exit codes (2 = usage or bad input).
#include <CLI/CLI.hpp>
#include <iostream>

#include "tools/evaluate_command.h"
#include "tools/proctor_command.h"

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

  roadtest::cli::ProctorCommandOptions pr;
  CLI::App* proctor = app.add_subcommand("proctor", "Run a scenario suite against the vessel under test over DDS");
  proctor->add_option("--suite", pr.suite_path, "Scenario suite JSON (docs/scenarios.md)")->required();
  proctor->add_option("--session", pr.proctor.session, "Session name (DDS partition)")->capture_default_str();
  bool lockstep_flag = false;
  auto* lock = proctor->add_flag("--lockstep", lockstep_flag, "Next tick only after the vessel answered (default)");
  proctor->add_flag("--realtime", pr.realtime, "Ticks paced by the wall clock")->excludes(lock);
  proctor->add_option("--out", pr.proctor.out_dir, "Output folder (tracks, events, outcome.json)")->capture_default_str();
  proctor->add_option("--domain", pr.proctor.domain_id, "DDS domain id")->capture_default_str();
  proctor->add_flag("!--network", pr.proctor.loopback, "Use all network interfaces (default: loopback only)");
  proctor->add_option("--join-timeout-s", pr.proctor.join_timeout_s, "Wall time to wait for the vessel to join")
      ->capture_default_str();
  proctor->add_option("--tick-timeout-s", pr.proctor.tick_timeout_s, "Lock-step: wall time to wait for an answer")
      ->capture_default_str();
  proctor->add_option("--max-missed-ticks", pr.proctor.max_missed_ticks,
                      "Consecutive unanswered ticks before 'vessel unresponsive'")->capture_default_str();

  std::string scenario_file;
  CLI::App* scenario = app.add_subcommand("scenario", "Inspect scenario suites");
  scenario->require_subcommand(1);
  CLI::App* expand = scenario->add_subcommand("expand", "Print the concrete scenarios of a suite as JSON");
  expand->add_option("FILE", scenario_file, "Suite JSON")->required();
  CLI::App* list = scenario->add_subcommand("list", "Count and list the scenarios of a suite");
  list->add_option("FILE", scenario_file, "Suite JSON")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (evaluate->parsed()) return roadtest::cli::RunEvaluate(ev, std::cout, std::cerr);
  if (proctor->parsed()) return roadtest::cli::RunProctor(pr, std::cout, std::cerr);
  if (expand->parsed()) return roadtest::cli::RunScenarioExpand(scenario_file, std::cout, std::cerr);
  if (list->parsed()) return roadtest::cli::RunScenarioList(scenario_file, std::cout, std::cerr);
  return 2;
}
