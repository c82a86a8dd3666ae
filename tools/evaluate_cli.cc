#include "tools/evaluate_cli.h"

namespace roadtest::tools {

CLI::App* AddEvaluateCommand(CLI::App& app, EvaluateOptions* ev) {
  CLI::App* c =
      app.add_subcommand("evaluate", "Score recorded logs (track CSV, AIS, MOOS-IvP alog)");
  c->add_option("FILE", ev->files, "Log files; all vessels of all files are evaluated together");
  c->add_option("--format", ev->format, "auto | csv | ais | alog")->capture_default_str();
  c->add_option("--config", ev->config_path,
                "Evaluation configuration JSON (docs/configuration.md)");
  c->add_option("--preset", ev->preset, "ship (default) | usv");
  c->add_option("--ships", ev->ships_path, "AIS ship register (full_shipdata.csv layout)");
  c->add_option("--json", ev->json_path, "Write the roadtest.evaluation/1 JSON report here");
  c->add_option("--csv", ev->csv_path, "Write one CSV row per encounter and perspective here");
  c->add_flag("-v", ev->verbosity,
              "-v: every penalty with its sentence; -vv: also the measured series");
  c->add_option("--vessel", ev->vessels, "Report only this vessel id (repeatable)");
  c->add_option("--resample-s", ev->resample_s, "AIS resampling grid, s")->capture_default_str();
  c->add_option("--threads", ev->threads,
                "Threads to evaluate with (0: every core); the report is the same for any")
      ->capture_default_str();
  c->add_flag("--print-config", ev->print_config,
              "Print the effective configuration (every key) and exit");
  c->add_option("--log-level", ev->log_level,
                "Warnings on stderr: trace | debug | info | warn | error | off")
      ->capture_default_str();
  return c;
}

}  // namespace roadtest::tools
