// roadtest-full: every roadtest command (the road test over DDS, the trust
// commands, the view, evaluate too). `roadtest` (tools/roadtest_main.cc) runs
// `evaluate` itself and hands every other command line to this binary
// unchanged. Parses options, runs one command, maps failures to exit codes
// (2 = usage or bad input). Each subcommand's options are declared by one
// function below; the commands themselves live in tools/*_command.h.
#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "common/error.h"
#include "reports/commands.h"
#include "tools/evaluate_cli.h"
#include "tools/evaluate_command.h"
#include "tools/log_flags.h"
#include "tools/network_flags.h"
#include "tools/proctor_command.h"
#include "tools/run_command.h"
#include "tools/view_command.h"

namespace {

using roadtest::tools::LogFlags;
using roadtest::tools::NetworkFlags;

// --network, --peer, --discovery-server and (proctor, run) --discovery-server-listen.
void AddNetworkFlags(CLI::App* cmd, NetworkFlags* net, bool server) {
  cmd->add_option("--network", net->mode,
                  "loopback | shm | default | udp (default: ROADTEST_NETWORK, else loopback); "
                  "shm: loopback plus shared memory, faster on one host; udp: every "
                  "interface, for a vessel on another computer (docs/dds.md)");
  cmd->add_option("--peer", net->peers,
                  "udp: IPv4 address of another host to discover by unicast instead of "
                  "multicast, repeatable (default: ROADTEST_PEERS=ip[,ip])");
  auto* client = cmd->add_option("--discovery-server", net->discovery_server,
                                 "udp: IPv4[:PORT] of the Fast DDS Discovery Server to use "
                                 "(default: ROADTEST_DISCOVERY_SERVER; port 11811)");
  if (server) {
    cmd->add_option("--discovery-server-listen", net->discovery_server_listen,
                    "udp: be the Discovery Server on IPv4[:PORT] (port 11811) for networks "
                    "without multicast; clients use ROADTEST_DISCOVERY_SERVER=IPv4:PORT")
        ->excludes(client);
  }
}

// The network of a command, or the error (exit 2) on `err`.
bool ResolveNetwork(const NetworkFlags& flags, roadtest::idl::NetworkOptions* out) {
  try {
    *out = flags.Resolve();
    return true;
  } catch (const roadtest::common::Error& e) {
    std::cerr << e.what() << "\n";
    return false;
  }
}

// --view[=PORT], --view-bind, --view-linger of `run` and `evaluator`.
void AddViewFlags(CLI::App* cmd, roadtest::tools::ViewFlags* v) {
  cmd->add_option("--view", v->port,
                  "Serve the live browser view on 127.0.0.1:PORT (--view alone: 8088; 0: any "
                  "free port); the address is printed (docs/view.md)")
      ->expected(0, 1)
      ->default_str("8088");
  cmd->add_option("--view-bind", v->bind,
                  "Address the view listens on; other than loopback the URL carries an access "
                  "token")
      ->capture_default_str();
  cmd->add_option("--view-linger", v->linger_s,
                  "Keep the view up this many seconds after the verdict")
      ->capture_default_str();
}

void AddLogFlags(CLI::App* cmd, LogFlags* log, const std::string& default_file) {
  cmd->add_option("--log-level", log->level, "trace | debug | info | warn | error | off")
      ->capture_default_str();
  cmd->add_option("--log-file", log->file,
                  "Log file besides the console (default " + default_file + "; '' for none)");
}

// --rate R (with --realtime): a paced clock, R simulated seconds per wall
// second; for vessels whose autonomy runs on the wall clock with a time
// warp (docs/vessel-sdk.md, "MOOS-IvP vessels").
void AddClockRate(CLI::App* c, double* rate, CLI::Option* realtime) {
  c->add_option("--rate", *rate,
                "With --realtime: simulated seconds per wall-clock second (a paced clock; "
                "1 = real time)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(s.c_str(), &end);
            if (end == s.c_str() || *end != '\0' || !std::isfinite(v) || v <= 0.0 ||
                v > roadtest::proctor::kMaxClockRate)
              return "--rate must be a finite number in (0, 1e6], got '" + s + "'";
            return "";
          },
          "RATE"))
      ->needs(realtime);
}

CLI::App* AddProctor(CLI::App& app, roadtest::tools::ProctorCommandOptions* pr, NetworkFlags* net) {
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
  auto* rt =
      c->add_flag("--realtime", pr->realtime, "Ticks paced by the wall clock")->excludes(lock);
  AddClockRate(c, &pr->proctor.clock_rate, rt);
  c->add_option("--out", pr->proctor.out_dir, "Output folder (tracks, events, outcome.json)")
      ->capture_default_str();
  c->add_option("--domain", pr->proctor.domain_id, "DDS domain id")->capture_default_str();
  AddNetworkFlags(c, net, /*server=*/true);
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
  c->add_option("--progress-s", pr->proctor.tick_report_s,
                "While a scenario runs, print its progress and ETA this often (wall time)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  AddLogFlags(c, &pr->log, "OUT/proctor.log");
  return c;
}

CLI::App* AddEvaluator(CLI::App& app, roadtest::service::EvaluatorOptions* es, LogFlags* log,
                       NetworkFlags* net, roadtest::tools::ViewFlags* view) {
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
  AddNetworkFlags(c, net, /*server=*/false);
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
  AddViewFlags(c, view);
  AddLogFlags(c, log, "OUT/evaluator.log");
  return c;
}

CLI::App* AddRun(CLI::App& app, roadtest::tools::RunOptions* ro, NetworkFlags* net) {
  CLI::App* c =
      app.add_subcommand("run", "The one-command road test: evaluator, proctor and your vessel");
  c->add_option("--suite", ro->suite_path,
                "Scenario suite JSON, a DNV traffic situation JSON, or a directory of those "
                "(docs/scenarios.md)")
      ->required();
  c->add_option("--vessel", ro->vessel_command,
                "Shell command that starts the vessel under test; it runs with ROADTEST_SESSION, "
                "ROADTEST_DOMAIN, ROADTEST_NETWORK (run's --network), ROADTEST_SECURITY and, "
                "with a discovery server, ROADTEST_DISCOVERY_SERVER set, which the vessel SDK "
                "reads, so a bare binary joins")
      ->required();
  c->add_option("--out", ro->out_dir, "Output folder")->required();
  c->add_option("--profile", ro->profile_path,
                "Certification profile (default: development.json of the installed profiles)");
  c->add_option("--key", ro->key_path, "Ed25519 private key (PEM); generated when absent");
  c->add_option("--session", ro->session, "Session name (default run-<pid>)");
  c->add_option("--domain", ro->domain_id,
                "DDS domain id (default ROADTEST_DOMAIN or from the pid)");
  auto* rt = c->add_flag("--realtime", ro->realtime, "Real-time clock instead of lock-step");
  AddClockRate(c, &ro->clock_rate, rt);
  c->add_option("--progress-s", ro->progress_s,
                "While a scenario runs, print its progress and ETA this often (wall time)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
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
  AddNetworkFlags(c, net, /*server=*/true);
  AddViewFlags(c, &ro->view);
  AddLogFlags(c, &ro->log, "OUT/run.log");
  return c;
}

CLI::App* AddView(CLI::App& app, roadtest::tools::ViewCommandOptions* v) {
  CLI::App* c = app.add_subcommand(
      "view",
      "Replay a finished road test, or recorded tracks with their evaluation, in the browser");
  c->add_option("RUN_DIR", v->run_dir, "Output folder of `roadtest run` (dossier.json, observed/)");
  c->add_option("--tracks", v->tracks, "Track files (CSV, AIS, alog) that --evaluation was run on");
  c->add_option("--evaluation", v->evaluation, "`roadtest evaluate --json` output");
  c->add_option("--port", v->port, "TCP port (0: any free port)")->capture_default_str();
  c->add_option("--bind", v->bind,
                "Address to listen on; other than loopback the URL carries an access token")
      ->capture_default_str();
  c->add_option("--serve-s", v->serve_s, "Stop after this many seconds (0: until Ctrl-C)")
      ->capture_default_str();
  return c;
}

// `roadtest scenario expand|list|check|import FILE`.
struct ScenarioCommands {
  std::string file;
  CLI::App* expand = nullptr;
  CLI::App* list = nullptr;
  CLI::App* check = nullptr;
  CLI::App* import_ = nullptr;
};

void AddScenario(CLI::App& app, ScenarioCommands* c) {
  CLI::App* scenario = app.add_subcommand("scenario", "Inspect scenario suites");
  scenario->require_subcommand(1);
  c->expand = scenario->add_subcommand("expand", "Print the concrete scenarios of a suite as JSON");
  c->expand
      ->add_option("FILE", c->file, "Suite JSON, traffic situation JSON or a directory of those")
      ->required();
  c->list = scenario->add_subcommand("list", "Count and list the scenarios of a suite");
  c->list->add_option("FILE", c->file, "Suite JSON, traffic situation JSON or a directory of those")
      ->required();
  c->check = scenario->add_subcommand(
      "check",
      "Per scenario and contact: predicted CPA, TCPA and role at detection; exit 2 when an "
      "intended_role disagrees");
  c->check
      ->add_option("FILE", c->file, "Suite JSON, traffic situation JSON or a directory of those")
      ->required();
  c->import_ = scenario->add_subcommand(
      "import",
      "Print the roadtest suite a DNV traffic situation file, or a directory of them, becomes "
      "(what `run --suite` runs)");
  c->import_->add_option("FILE_OR_DIR", c->file, "Traffic situation JSON or a directory")
      ->required();
}

// The exit status of the scenario command that was parsed, if one was.
std::optional<int> RunScenario(const ScenarioCommands& c) {
  namespace tools = roadtest::tools;
  if (c.expand->parsed()) return tools::RunScenarioExpand(c.file, std::cout, std::cerr);
  if (c.list->parsed()) return tools::RunScenarioList(c.file, std::cout, std::cerr);
  if (c.check->parsed()) return tools::RunScenarioCheck(c.file, std::cout, std::cerr);
  if (c.import_->parsed()) return tools::RunScenarioImport(c.file, std::cout, std::cerr);
  return std::nullopt;
}

// `roadtest ca init|issue`, `keygen`, `verify` and `render`: the certifier's
// keys, credentials and the dossier's checks.
struct TrustCommands {
  std::string ca_dir, issue_session, issue_out, keygen_out;
  std::string verify_envelope, verify_key, render_dossier, render_out;
  bool verify_rescore = false;
  CLI::App *ca_init = nullptr, *ca_issue = nullptr, *keygen = nullptr, *verify = nullptr,
           *render = nullptr;
};

void AddTrust(CLI::App& app, TrustCommands* t) {
  CLI::App* ca = app.add_subcommand("ca", "The road-test certificate authority (DDS Security)");
  ca->require_subcommand(1);
  t->ca_init = ca->add_subcommand("init", "Create the road-test CA");
  t->ca_init->add_option("--dir", t->ca_dir, "Folder (default ~/.config/roadtest/ca)");
  t->ca_issue = ca->add_subcommand(
      "issue",
      "Issue a session's DDS Security credentials ahead of `roadtest run --session S`, for a "
      "vessel on its own computer (copy OUT/vessel there, ROADTEST_SECURITY=that folder)");
  t->ca_issue->add_option("--dir", t->ca_dir, "The CA's folder (default ~/.config/roadtest/ca)");
  t->ca_issue->add_option("--session", t->issue_session, "Session id of the coming run")
      ->required();
  t->ca_issue->add_option("--out", t->issue_out, "Folder for proctor/, evaluator/ and vessel/")
      ->required();

  t->keygen = app.add_subcommand("keygen", "Generate an Ed25519 signing key (KEY and KEY.pub)");
  t->keygen->add_option("--out", t->keygen_out, "Private key path; the public key goes to PATH.pub")
      ->required();

  t->verify = app.add_subcommand("verify", "Verify a signed dossier (exit 0 valid, 1 invalid)");
  t->verify->add_option("DOSSIER", t->verify_envelope, "dossier.json.dsse")->required();
  t->verify->add_option("--key", t->verify_key, "Public key PEM")->required();
  t->verify->add_flag("--rescore", t->verify_rescore,
                      "Also recompute every score from the recorded track logs");

  t->render = app.add_subcommand(
      "render", "Render dossier.html from a dossier.json alone (byte for byte what run wrote)");
  t->render->add_option("DOSSIER_JSON", t->render_dossier, "dossier.json")->required();
  t->render->add_option("-o,--out", t->render_out, "Output HTML file (default: stdout)");
}

// The exit status of the trust command that was parsed, if one was.
std::optional<int> RunTrust(const TrustCommands& t) {
  namespace tools = roadtest::tools;
  if (t.ca_init->parsed()) return tools::RunCaInit(t.ca_dir, std::cout, std::cerr);
  if (t.ca_issue->parsed())
    return tools::RunCaIssue(t.ca_dir, t.issue_session, t.issue_out, std::cout, std::cerr);
  if (t.keygen->parsed()) return roadtest::reports::RunKeygen(t.keygen_out, std::cout, std::cerr);
  if (t.render->parsed())
    return roadtest::reports::RunRender(t.render_dossier, t.render_out, std::cout, std::cerr);
  if (t.verify->parsed())
    return tools::RunVerifyCommand(t.verify_envelope, t.verify_key, t.verify_rescore, std::cout,
                                   std::cerr);
  return std::nullopt;
}

// `roadtest evaluator`: its network and --view flags resolved, then the service.
int RunEvaluatorCommand(roadtest::service::EvaluatorOptions es, const LogFlags& log,
                        const NetworkFlags& net, const roadtest::tools::ViewFlags& view) {
  if (!ResolveNetwork(net, &es.network)) return 2;
  try {
    es.view = view.Options();
    es.view_linger_s = view.linger_s;
  } catch (const roadtest::common::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return roadtest::tools::RunEvaluatorService(es, log, std::cout, std::cerr);
}

int Main(int argc, char** argv) {
  CLI::App app{"roadtest: a COLREGS certification road test for autonomous vessels"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(ROADTEST_VERSION));

  roadtest::tools::EvaluateOptions ev;
  CLI::App* evaluate = roadtest::tools::AddEvaluateCommand(app, &ev);
  roadtest::tools::ProctorCommandOptions pr;
  NetworkFlags pr_net, es_net, ro_net;
  CLI::App* proctor = AddProctor(app, &pr, &pr_net);

  ScenarioCommands sc;
  AddScenario(app, &sc);

  roadtest::service::EvaluatorOptions es;
  LogFlags es_log;
  roadtest::tools::ViewFlags es_view;
  CLI::App* evaluator = AddEvaluator(app, &es, &es_log, &es_net, &es_view);
  roadtest::tools::RunOptions ro;
  CLI::App* run = AddRun(app, &ro, &ro_net);

  roadtest::tools::ViewCommandOptions vw;
  CLI::App* view = AddView(app, &vw);

  TrustCommands tc;
  AddTrust(app, &tc);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  namespace tools = roadtest::tools;
  // The processes `run` starts are `roadtest proctor|evaluator ...` (the
  // lean roadtest beside this binary hands them back here): what ps, pkill
  // and the logs show is the command users type.
  const std::filesystem::path exe = std::filesystem::canonical("/proc/self/exe");
  const std::filesystem::path entry = exe.parent_path() / "roadtest";
  const std::string self = (std::filesystem::exists(entry) ? entry : exe).string();
  // A road test's evidence, keys and credentials are the certifier's: every
  // file and folder it creates is private, whatever the caller's umask.
  if (proctor->parsed() || evaluator->parsed() || run->parsed() || tc.ca_init->parsed() ||
      tc.ca_issue->parsed() || tc.keygen->parsed())
    ::umask(077);
  if (evaluate->parsed()) return tools::RunEvaluate(ev, std::cout, std::cerr);
  if (proctor->parsed())
    return ResolveNetwork(pr_net, &pr.proctor.network) ? tools::RunProctor(pr, std::cout, std::cerr)
                                                       : 2;
  if (const std::optional<int> rc = RunScenario(sc)) return *rc;
  if (evaluator->parsed()) return RunEvaluatorCommand(es, es_log, es_net, es_view);
  if (view->parsed()) return tools::RunView(vw, std::cout, std::cerr);
  if (run->parsed())
    return ResolveNetwork(ro_net, &ro.network) ? tools::RunRoadTest(ro, self, std::cout, std::cerr)
                                               : 2;
  if (const std::optional<int> rc = RunTrust(tc)) return *rc;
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
