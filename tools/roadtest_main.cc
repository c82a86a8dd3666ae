// roadtest: the command-line entry point. Parses options, runs one command,
// maps failures to exit codes (2 = usage or bad input). Each subcommand's
// options are declared by one function below; the commands themselves live
// in tools/*_command.h.
#include <sys/stat.h>

#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "reports/commands.h"
#include "tools/evaluate_command.h"
#include "tools/log_flags.h"
#include "tools/proctor_command.h"
#include "tools/run_command.h"

namespace {

using roadtest::tools::LogFlags;

void AddLogFlags(CLI::App* cmd, LogFlags* log, const std::string& default_file) {
  cmd->add_option("--log-level", log->level, "trace | debug | info | warn | error | off")
      ->capture_default_str();
  cmd->add_option("--log-file", log->file,
                  "Log file besides the console (default " + default_file + "; '' for none)");
}

CLI::App* AddEvaluate(CLI::App& app, roadtest::tools::EvaluateOptions* ev) {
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
  c->add_flag("--print-config", ev->print_config,
              "Print the effective configuration (every key) and exit");
  c->add_option("--log-level", ev->log_level,
                "Warnings on stderr: trace | debug | info | warn | error | off")
      ->capture_default_str();
  return c;
}

CLI::App* AddProctor(CLI::App& app, roadtest::tools::ProctorCommandOptions* pr) {
  CLI::App* c =
      app.add_subcommand("proctor", "Run a scenario suite against the vessel under test over DDS");
  c->add_option("--suite", pr->suite_path,
                "Scenario suite JSON, a DNV traffic situation JSON, or a directory of those "
                "(docs/scenarios.md)")
      ->required();
  c->add_option("--session", pr->proctor.session, "Session name (DDS partition)")
      ->capture_default_str();
  static bool lockstep = false;  // the default; the flag only excludes --realtime
  auto* lock =
      c->add_flag("--lockstep", lockstep, "Next tick only after the vessel answered (default)");
  c->add_flag("--realtime", pr->realtime, "Ticks paced by the wall clock")->excludes(lock);
  c->add_option("--out", pr->proctor.out_dir, "Output folder (tracks, events, outcome.json)")
      ->capture_default_str();
  c->add_option("--domain", pr->proctor.domain_id, "DDS domain id")->capture_default_str();
  c->add_flag("!--network", pr->proctor.loopback,
              "Use all network interfaces (default: loopback only)");
  c->add_option("--join-timeout-s", pr->proctor.join_timeout_s,
                "Wall time to wait for the vessel to join")
      ->capture_default_str();
  c->add_option("--tick-timeout-s", pr->proctor.tick_timeout_s,
                "Lock-step: wall time to wait for an answer")
      ->capture_default_str();
  c->add_option("--observers", pr->proctor.observers,
                "Evaluators to wait for before each scenario's first tick")
      ->capture_default_str();
  c->add_option("--max-missed-ticks", pr->proctor.max_missed_ticks,
                "Consecutive unanswered ticks before 'vessel unresponsive'")
      ->capture_default_str();
  c->add_option("--security", pr->proctor.security_dir,
                "DDS Security folder of the proctor (issued by roadtest run); none: open");
  AddLogFlags(c, &pr->log, "OUT/proctor.log");
  return c;
}

CLI::App* AddEvaluator(CLI::App& app, roadtest::service::EvaluatorOptions* es, LogFlags* log) {
  CLI::App* c = app.add_subcommand("evaluator",
                                   "Observe a session on DDS, score it live and write the dossier");
  c->add_option("--session", es->session, "Session name (DDS partition)")->required();
  c->add_option("--profile", es->profile_path, "Certification profile (reports/profiles/)")
      ->required();
  c->add_option("--out", es->out_dir, "Output folder (observed logs, dossier)")->required();
  c->add_option("--key", es->key_path, "Ed25519 private key (PEM) to sign the dossier");
  c->add_option("--config", es->config_path,
                "Base evaluation configuration JSON (the profile overrides it)");
  c->add_option("--preset", es->preset, "Base preset when no --config: ship (default) | usv");
  c->add_option("--domain", es->domain_id, "DDS domain id")->capture_default_str();
  c->add_flag("!--network", es->loopback, "Use all network interfaces (default: loopback only)");
  c->add_option("--idle-timeout-s", es->idle_timeout_s,
                "Conclude after this long without session activity")
      ->capture_default_str();
  c->add_flag("--quiet", es->quiet, "Log each alert at debug level only (the tally stays)");
  c->add_option("--security", es->security_dir,
                "DDS Security folder of the evaluator (issued by roadtest run); none: open");
  c->add_flag("--development-key", es->development_key,
              "--key is a development key, not the certifier's (the dossier says so)");
  c->add_option("--scenarios", es->scenario_list_path,
                "File of the scenario ids the proctor runs, one per line: those never started "
                "are INCONCLUSIVE 'not run'");
  c->add_option("--proctor-dir", es->proctor_dir,
                "The proctor's output folder inside --out: its files are bound into the dossier");
  AddLogFlags(c, log, "OUT/evaluator.log");
  return c;
}

CLI::App* AddRun(CLI::App& app, roadtest::tools::RunOptions* ro) {
  CLI::App* c =
      app.add_subcommand("run", "The one-command road test: evaluator, proctor and your vessel");
  c->add_option("--suite", ro->suite_path,
                "Scenario suite JSON, a DNV traffic situation JSON, or a directory of those "
                "(docs/scenarios.md)")
      ->required();
  c->add_option("--vessel", ro->vessel_command,
                "Shell command that starts the vessel under test; it runs with ROADTEST_SESSION, "
                "ROADTEST_DOMAIN and ROADTEST_SECURITY set, which the vessel SDK reads, so a "
                "bare binary joins")
      ->required();
  c->add_option("--out", ro->out_dir, "Output folder")->required();
  c->add_option("--profile", ro->profile_path,
                "Certification profile (default: development.json of the installed profiles)");
  c->add_option("--key", ro->key_path, "Ed25519 private key (PEM); generated when absent");
  c->add_option("--session", ro->session, "Session name (default run-<pid>)");
  c->add_option("--domain", ro->domain_id,
                "DDS domain id (default ROADTEST_DOMAIN or from the pid)");
  c->add_flag("--realtime", ro->realtime, "Real-time clock instead of lock-step");
  c->add_option("--join-timeout-s", ro->join_timeout_s, "Wall time to wait for the vessel to join")
      ->capture_default_str();
  c->add_option("--tick-timeout-s", ro->tick_timeout_s, "Lock-step answer timeout")
      ->capture_default_str();
  c->add_option("--max-missed-ticks", ro->max_missed_ticks,
                "Unanswered ticks before 'vessel unresponsive'")
      ->capture_default_str();
  c->add_option("--ca", ro->ca_dir,
                "Road-test CA issuing the session's DDS Security credentials (default "
                "~/.config/roadtest/ca, created when missing)");
  c->add_flag("--insecure", ro->insecure,
              "No DDS Security (development only: any process on the host can join)");
  AddLogFlags(c, &ro->log, "OUT/run.log");
  return c;
}

int Main(int argc, char** argv) {
  CLI::App app{"roadtest: a COLREGS certification road test for autonomous vessels"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(ROADTEST_VERSION));

  roadtest::tools::EvaluateOptions ev;
  CLI::App* evaluate = AddEvaluate(app, &ev);
  roadtest::tools::ProctorCommandOptions pr;
  CLI::App* proctor = AddProctor(app, &pr);

  std::string scenario_file;
  CLI::App* scenario = app.add_subcommand("scenario", "Inspect scenario suites");
  scenario->require_subcommand(1);
  CLI::App* expand =
      scenario->add_subcommand("expand", "Print the concrete scenarios of a suite as JSON");
  expand
      ->add_option("FILE", scenario_file,
                   "Suite JSON, traffic situation JSON or a directory of those")
      ->required();
  CLI::App* list = scenario->add_subcommand("list", "Count and list the scenarios of a suite");
  list->add_option("FILE", scenario_file,
                   "Suite JSON, traffic situation JSON or a directory of those")
      ->required();
  CLI::App* check = scenario->add_subcommand(
      "check",
      "Per scenario and contact: predicted CPA, TCPA and role at detection; exit 2 when an "
      "intended_role disagrees");
  check
      ->add_option("FILE", scenario_file,
                   "Suite JSON, traffic situation JSON or a directory of those")
      ->required();
  CLI::App* import_ = scenario->add_subcommand(
      "import",
      "Print the roadtest suite a DNV traffic situation file, or a directory of them, becomes "
      "(what `run --suite` runs)");
  import_->add_option("FILE_OR_DIR", scenario_file, "Traffic situation JSON or a directory")
      ->required();

  roadtest::service::EvaluatorOptions es;
  LogFlags es_log;
  CLI::App* evaluator = AddEvaluator(app, &es, &es_log);
  roadtest::tools::RunOptions ro;
  CLI::App* run = AddRun(app, &ro);

  std::string ca_dir;
  CLI::App* ca = app.add_subcommand("ca", "The road-test certificate authority (DDS Security)");
  ca->require_subcommand(1);
  CLI::App* ca_init = ca->add_subcommand("init", "Create the road-test CA");
  ca_init->add_option("--dir", ca_dir, "Folder (default ~/.config/roadtest/ca)");

  std::string keygen_out;
  CLI::App* keygen =
      app.add_subcommand("keygen", "Generate an Ed25519 signing key (KEY and KEY.pub)");
  keygen->add_option("--out", keygen_out, "Private key path; the public key goes to PATH.pub")
      ->required();

  std::string verify_envelope, verify_key;
  bool verify_rescore = false;
  CLI::App* verify =
      app.add_subcommand("verify", "Verify a signed dossier (exit 0 valid, 1 invalid)");
  verify->add_option("DOSSIER", verify_envelope, "dossier.json.dsse")->required();
  verify->add_option("--key", verify_key, "Public key PEM")->required();
  verify->add_flag("--rescore", verify_rescore,
                   "Also recompute every score from the recorded track logs");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  namespace tools = roadtest::tools;
  const std::string self = std::filesystem::canonical("/proc/self/exe").string();
  // A road test's evidence, keys and credentials are the certifier's: every
  // file and folder it creates is private, whatever the caller's umask.
  if (proctor->parsed() || evaluator->parsed() || run->parsed() || ca_init->parsed() ||
      keygen->parsed())
    ::umask(077);
  if (evaluate->parsed()) return tools::RunEvaluate(ev, std::cout, std::cerr);
  if (proctor->parsed()) return tools::RunProctor(pr, std::cout, std::cerr);
  if (expand->parsed()) return tools::RunScenarioExpand(scenario_file, std::cout, std::cerr);
  if (list->parsed()) return tools::RunScenarioList(scenario_file, std::cout, std::cerr);
  if (check->parsed()) return tools::RunScenarioCheck(scenario_file, std::cout, std::cerr);
  if (import_->parsed()) return tools::RunScenarioImport(scenario_file, std::cout, std::cerr);
  if (evaluator->parsed()) return tools::RunEvaluatorService(es, es_log, std::cout, std::cerr);
  if (run->parsed()) return tools::RunRoadTest(ro, self, std::cout, std::cerr);
  if (ca_init->parsed()) return tools::RunCaInit(ca_dir, std::cout, std::cerr);
  if (keygen->parsed()) return roadtest::reports::RunKeygen(keygen_out, std::cout, std::cerr);
  if (verify->parsed())
    return tools::RunVerifyCommand(verify_envelope, verify_key, verify_rescore, std::cout,
                                   std::cerr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const std::exception& e) {  // a bug or exhausted memory: say so, never abort
    std::cerr << "[roadtest.internal.900] " << e.what() << "\n";
    return 2;
  }
}
