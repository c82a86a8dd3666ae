#include "tools/run_command.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <thread>
#include <vector>

#include "common/error.h"
#include "reports/commands.h"
#include "reports/signing.h"
#include "service/rescore.h"

extern char** environ;

namespace roadtest::tools {
namespace {

service::EvaluatorService* g_service = nullptr;
void OnSignal(int) {
  if (g_service) g_service->Stop();
}

// roadtest run: SIGINT/SIGTERM ask the run to stop its children and finish.
volatile std::sig_atomic_t g_interrupted = 0;
void OnRunSignal(int) { g_interrupted = 1; }

// Starts argv[0] with argv, stdout/stderr to `log` (empty = inherit). With
// `own_group` the child leads a process group of its own, so that everything
// a shell command starts can be ended together (Terminate).
pid_t Spawn(const std::vector<std::string>& args, const std::string& log,
            const std::vector<std::string>& env_extra, bool own_group = false) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
  }
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> env_store;
  for (char** e = environ; *e; ++e) env_store.emplace_back(*e);
  for (const auto& e : env_extra) env_store.push_back(e);
  std::vector<char*> envp;
  for (auto& e : env_store) envp.push_back(e.data());
  envp.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  if (own_group) {
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
  }
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, &attr, argv.data(), envp.data());
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0)
    throw common::Error("usage.405", "cannot start " + args[0] + ": " + std::strerror(rc));
  return pid;
}

int WaitExit(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// Ends a process group led by `pid` (Spawn with own_group) politely, then
// firmly; `reaped` says the leader was already waited for.
void TerminateGroup(pid_t pid, bool reaped) {
  if (pid <= 0) return;
  ::kill(-pid, SIGTERM);
  for (int i = 0; i < 50 && !reaped; ++i) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid)
      reaped = true;
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ::kill(-pid, SIGKILL);  // whatever of the group is left (a shell's children)
  if (!reaped) waitpid(pid, nullptr, 0);
}

}  // namespace

int RunEvaluatorService(const service::EvaluatorOptions& options, std::ostream& out,
                        std::ostream& err) {
  try {
    service::EvaluatorService s(options, out, err);
    g_service = &s;
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    const int rc = s.Run();
    g_service = nullptr;
    return rc;
  } catch (const common::Error& e) {
    g_service = nullptr;
    err << e.what() << "\n";
    return 2;
  }
}

namespace {

// The default profile path is relative to the repository root (where the
// docs run commands from). Run from elsewhere, the profile is looked up next
// to the build tree of this binary (build/bin/roadtest -> reports/profiles/)
// before giving up; a --profile given by the user is taken as written.
std::string ResolveProfile(const std::string& given, const std::string& self) {
  namespace fs = std::filesystem;
  if (fs::exists(given) || given != RunOptions{}.profile_path) return given;
  std::error_code ec;
  const fs::path exe = fs::weakly_canonical(fs::path(self), ec);
  if (!ec) {
    const fs::path beside = exe.parent_path().parent_path().parent_path() / given;
    if (fs::exists(beside)) return beside.string();
  }
  throw common::Error("usage.406",
                      "--profile " + given +
                          ": no such file (the default is relative to the repository root; "
                          "run from there or pass --profile PATH)");
}

}  // namespace

int RunRoadTest(const RunOptions& options, const std::string& self, std::ostream& out,
                std::ostream& err) {
  try {
    RunOptions o = options;
    o.profile_path = ResolveProfile(o.profile_path, self);
    if (o.suite_path.empty() || o.vessel_command.empty() || o.out_dir.empty())
      throw common::Error("usage.406", "run needs --suite, --vessel and --out");
    if (!std::filesystem::exists(o.suite_path))
      throw common::Error("usage.406", "--suite " + o.suite_path + ": no such file");
    if (!std::filesystem::exists(o.profile_path))
      throw common::Error("usage.406", "--profile " + o.profile_path + ": no such file");
    std::filesystem::create_directories(o.out_dir);
    const std::string session = o.session.empty() ? "run-" + std::to_string(::getpid()) : o.session;
    int domain = o.domain_id;
    if (domain < 0) {
      const char* env = std::getenv("ROADTEST_DOMAIN");
      domain =
          env ? std::atoi(env)
              : 1 + static_cast<int>(::getpid() %
                                     100);  // <= 101: well-known ports below the ephemeral range
    }
    std::string key = o.key_path;
    if (key.empty()) {
      key = o.out_dir + "/signing-key.pem";
      const reports::PrivateKey k = reports::GenerateKey();
      reports::WriteKeyFiles(k, key, key + ".pub");
      out << "signing key generated: " << key << " (public half " << key << ".pub)\n";
    }
    const std::string dom = std::to_string(domain);
    out << "roadtest run: suite " << o.suite_path << ", session " << session << ", DDS domain "
        << dom << ", out " << o.out_dir << std::endl;

    // The suite's "evaluation" block is the base configuration; the
    // certification profile overrides it.
    const std::string base_config = o.out_dir + "/suite-evaluation.json";
    {
      std::ifstream sf(o.suite_path);
      nlohmann::json suite;
      try {
        suite = nlohmann::json::parse(sf);
      } catch (const nlohmann::json::exception& e) {
        throw common::Error("scenario.600", o.suite_path + ": not valid JSON (" + e.what() + ")");
      }
      std::ofstream cf(base_config);
      cf << (suite.is_object() && suite.contains("evaluation") ? suite["evaluation"]
                                                               : nlohmann::json::object())
                .dump(2)
         << "\n";
    }
    const pid_t evaluator = Spawn(
        {self, "evaluator", "--session", session, "--profile", o.profile_path, "--out", o.out_dir,
         "--key", key, "--domain", dom, "--config", base_config, "--quiet", "--idle-timeout-s",
         std::to_string(
             std::max(60.0, o.join_timeout_s + o.tick_timeout_s * o.max_missed_ticks + 10.0))},
        o.out_dir + "/evaluator.log", {});
    const pid_t vessel = Spawn({"/bin/sh", "-c", o.vessel_command}, o.out_dir + "/vessel.log",
                               {"ROADTEST_SESSION=" + session, "ROADTEST_DOMAIN=" + dom},
                               /*own_group=*/true);
    g_interrupted = 0;
    auto old_int = std::signal(SIGINT, OnRunSignal);
    auto old_term = std::signal(SIGTERM, OnRunSignal);
    std::vector<std::string> pargs = {self,
                                      "proctor",
                                      "--suite",
                                      o.suite_path,
                                      "--session",
                                      session,
                                      "--out",
                                      o.out_dir + "/proctor",
                                      "--domain",
                                      dom,
                                      "--join-timeout-s",
                                      std::to_string(o.join_timeout_s),
                                      "--tick-timeout-s",
                                      std::to_string(o.tick_timeout_s),
                                      "--max-missed-ticks",
                                      std::to_string(o.max_missed_ticks),
                                      "--observers",
                                      "1"};
    if (o.realtime) pargs.push_back("--realtime");
    const pid_t proctor = Spawn(pargs, "", {});  // its progress lines go to our stdout
    // Wait for the proctor; a vessel command that exits early ends the run
    // (otherwise every scenario would wait out its join timeout).
    int proctor_rc = -1;
    bool vessel_gone = false, stopped_proctor = false;
    for (;;) {
      int st = 0;
      if (waitpid(proctor, &st, WNOHANG) == proctor) {
        proctor_rc = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
        break;
      }
      if (!vessel_gone && waitpid(vessel, &st, WNOHANG) == vessel) {
        vessel_gone = true;
        const int vrc =
            WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
        // Exit 0: the vessel saw the session end (the proctor is finishing).
        // Anything else: it failed; stop the proctor rather than let every
        // remaining scenario wait out its join timeout.
        if (vrc != 0) {
          err << "roadtest run: the vessel command exited (status " << vrc
              << ") before the suite ended; see " << o.out_dir << "/vessel.log" << std::endl;
          ::kill(proctor, SIGTERM);  // remaining scenarios are INCONCLUSIVE
          stopped_proctor = true;
        }
      }
      if (g_interrupted && !stopped_proctor) {
        err << "roadtest run: interrupted; stopping" << std::endl;
        ::kill(proctor, SIGTERM);
        stopped_proctor = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    // A proctor we stopped ends with 3 (or by the signal): that is not its failure.
    const bool proctor_ok =
        proctor_rc == 0 || proctor_rc == 3 || (stopped_proctor && proctor_rc == 128 + SIGTERM);
    if (!proctor_ok || stopped_proctor)
      ::kill(evaluator, SIGTERM);  // it concludes with what it has
    // Otherwise the evaluator concludes when the last scenario finished.
    const int eval_rc = WaitExit(evaluator);
    TerminateGroup(vessel, vessel_gone);
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    if (!proctor_ok) {
      err << "roadtest run: the proctor failed (exit " << proctor_rc << ")" << std::endl;
      return 2;
    }

    // Verdict table from the evaluator's log (its last lines).
    std::ifstream log(o.out_dir + "/evaluator.log");
    std::string line;
    bool table = false;
    while (std::getline(log, line)) {
      if (line.rfind("verdict per Table 1 category", 0) == 0) table = true;
      if (table) out << line << "\n";
    }
    if (!table) {
      err << "roadtest run: the evaluator wrote no verdict (exit " << eval_rc << "); see "
          << o.out_dir << "/evaluator.log\n";
      return 2;
    }
    out << "verify with: roadtest verify " << o.out_dir << "/dossier.json.dsse --key " << key
        << ".pub --rescore" << std::endl;
    return eval_rc == 0 || eval_rc == 1 || eval_rc == 3 ? eval_rc : 2;
  } catch (const common::Error& e) {
    err << e.what() << "\n";
    return 2;
  }
}

int RunVerifyCommand(const std::string& envelope, const std::string& pub, bool rescore,
                     std::ostream& out, std::ostream& err) {
  const int rc = reports::RunVerify(envelope, pub, out, err);
  if (rc != 0 || !rescore) return rc;
  try {
    const reports::VerifyResult v =
        reports::Verify(reports::ReadFileBytes(envelope), reports::LoadPublicKey(pub));
    const nlohmann::json dossier = nlohmann::json::parse(v.payload);
    const std::string dir = std::filesystem::path(envelope).parent_path().string();
    const auto diffs = service::Rescore(dossier, dir.empty() ? "." : dir);
    if (!diffs.empty()) {
      for (const auto& d : diffs) err << "rescore: " << d << "\n";
      err << "invalid: " << envelope << ": " << diffs.size()
          << " difference(s) when rescoring the recorded logs\n";
      return 1;
    }
    std::size_t n = 0;
    for (const auto& s : dossier.at("scenarios")) n += s.at("encounters").size();
    out << "rescore: " << n << " encounters in " << dossier.at("scenarios").size()
        << " scenarios reproduced exactly from the recorded track logs\n";
    return 0;
  } catch (const std::exception& e) {
    err << "invalid: " << envelope << ": cannot rescore (" << e.what() << ")\n";
    return 1;
  }
}

}  // namespace roadtest::tools
