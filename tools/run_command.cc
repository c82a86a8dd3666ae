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
#include <ostream>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "common/error.h"
#include "common/log.h"
#include "reports/commands.h"
#include "reports/signing.h"
#include "service/rescore.h"
#include "tools/data_files.h"

extern char** environ;

namespace roadtest::tools {
namespace {

// How often `roadtest run` checks on its children.
constexpr std::chrono::milliseconds kSupervisePoll{100};
// A vessel process group gets this many polls after SIGTERM before SIGKILL.
constexpr int kTerminatePolls = 50;
// The evaluator concludes after this long without session activity: at
// least a minute, and longer than the longest silence the proctor allows.
constexpr double kMinIdleTimeoutS = 60.0;
constexpr double kIdleMarginS = 10.0;
// Without --domain or ROADTEST_DOMAIN, the domain is 1 + pid % 100: ids up
// to 101 keep the well-known ports below the ephemeral range.
constexpr int kDomainsFromPid = 100;

service::EvaluatorService* g_service = nullptr;
void OnSignal(int) {
  if (g_service) g_service->Stop();
}

// roadtest run: SIGINT/SIGTERM ask the run to stop its children and finish.
volatile std::sig_atomic_t g_interrupted = 0;
void OnRunSignal(int) { g_interrupted = 1; }

// Starts argv[0] with argv, stdout/stderr to `log` (empty = inherit). With
// `own_group` the child leads a process group of its own, so that everything
// a shell command starts can be ended together (TerminateGroup).
pid_t Spawn(const std::vector<std::string>& args, const std::string& log,
            const std::vector<std::string>& env_extra, bool own_group = false) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
  }
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> env_store;
  for (char** e = environ; *e; ++e) env_store.emplace_back(*e);
  for (const auto& e : env_extra) env_store.push_back(e);
  std::vector<char*> envp;
  envp.reserve(env_store.size() + 1);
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

int ExitCodeOf(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

int WaitExit(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return ExitCodeOf(status);
}

// Ends a process group led by `pid` (Spawn with own_group) politely, then
// firmly; `reaped` says the leader was already waited for.
void TerminateGroup(pid_t pid, bool reaped) {
  if (pid <= 0) return;
  ::kill(-pid, SIGTERM);
  for (int i = 0; i < kTerminatePolls && !reaped; ++i) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid)
      reaped = true;
    else
      std::this_thread::sleep_for(kSupervisePoll);
  }
  ::kill(-pid, SIGKILL);  // whatever of the group is left (a shell's children)
  if (!reaped) waitpid(pid, nullptr, 0);
}

// One `roadtest run`: prepare the run folder, start the three processes,
// supervise them, then report the evaluator's verdict.
class RoadTest {
 public:
  RoadTest(RunOptions options, std::string self, std::ostream& out, std::ostream& err)
      : o_(std::move(options)), self_(std::move(self)), out_(out), err_(err) {}

  int Run() {
    Prepare();
    StartChildren();
    const bool proctor_ok = Supervise();
    const int eval_rc = WaitExit(evaluator_);
    TerminateGroup(vessel_, vessel_gone_);
    if (!proctor_ok) {
      err_ << "roadtest run: the proctor failed (exit " << proctor_rc_ << ")" << std::endl;
      return 2;
    }
    return Report(eval_rc);
  }

 private:
  void Prepare() {
    if (o_.suite_path.empty() || o_.vessel_command.empty() || o_.out_dir.empty())
      throw common::Error("usage.406", "run needs --suite, --vessel and --out");
    o_.profile_path = o_.profile_path.empty()
                          ? DataFile(self_, "profiles/development.json", "--profile")
                          : o_.profile_path;
    if (!std::filesystem::exists(o_.suite_path))
      throw common::Error("usage.406", "--suite " + o_.suite_path + ": no such file");
    if (!std::filesystem::exists(o_.profile_path))
      throw common::Error("usage.406", "--profile " + o_.profile_path + ": no such file");
    std::filesystem::create_directories(o_.out_dir);
    session_ = o_.session.empty() ? "run-" + std::to_string(::getpid()) : o_.session;
    common::SetUpLogging(o_.log.For("run", session_, o_.out_dir + "/run.log"));
    domain_ = o_.domain_id;
    if (domain_ < 0) {
      const char* env = std::getenv("ROADTEST_DOMAIN");
      domain_ = env ? std::atoi(env) : 1 + static_cast<int>(::getpid() % kDomainsFromPid);
    }
    key_ = o_.key_path;
    if (key_.empty()) {
      key_ = o_.out_dir + "/signing-key.pem";
      reports::WriteKeyFiles(reports::GenerateKey(), key_, key_ + ".pub");
      spdlog::info("signing key generated: {} (public half {}.pub)", key_, key_);
    }
    spdlog::info("suite {}, session {}, DDS domain {}, out {}", o_.suite_path, session_, domain_,
                 o_.out_dir);
    WriteBaseConfig();
  }

  // The suite's "evaluation" block is the base configuration; the
  // certification profile overrides it.
  void WriteBaseConfig() {
    base_config_ = o_.out_dir + "/suite-evaluation.json";
    std::ifstream sf(o_.suite_path);
    nlohmann::json suite;
    try {
      suite = nlohmann::json::parse(sf);
    } catch (const nlohmann::json::exception& e) {
      throw common::Error("scenario.600", o_.suite_path + ": not valid JSON (" + e.what() + ")");
    }
    std::ofstream cf(base_config_);
    cf << (suite.is_object() && suite.contains("evaluation") ? suite["evaluation"]
                                                             : nlohmann::json::object())
              .dump(2)
       << "\n";
  }

  void StartChildren() {
    const std::string dom = std::to_string(domain_);
    const double idle_s =
        std::max(kMinIdleTimeoutS,
                 o_.join_timeout_s + o_.tick_timeout_s * o_.max_missed_ticks + kIdleMarginS);
    // Its console is OUT/evaluator.log, so it writes no log file of its own.
    evaluator_ = Spawn({self_,
                        "evaluator",
                        "--session",
                        session_,
                        "--profile",
                        o_.profile_path,
                        "--out",
                        o_.out_dir,
                        "--key",
                        key_,
                        "--domain",
                        dom,
                        "--config",
                        base_config_,
                        "--quiet",
                        "--idle-timeout-s",
                        std::to_string(idle_s),
                        "--log-level",
                        o_.log.level,
                        "--log-file",
                        ""},
                       o_.out_dir + "/evaluator.log", {});
    vessel_ = Spawn({"/bin/sh", "-c", o_.vessel_command}, o_.out_dir + "/vessel.log",
                    {"ROADTEST_SESSION=" + session_, "ROADTEST_DOMAIN=" + dom},
                    /*own_group=*/true);
    std::vector<std::string> args = {self_,
                                     "proctor",
                                     "--suite",
                                     o_.suite_path,
                                     "--session",
                                     session_,
                                     "--out",
                                     o_.out_dir + "/proctor",
                                     "--domain",
                                     dom,
                                     "--join-timeout-s",
                                     std::to_string(o_.join_timeout_s),
                                     "--tick-timeout-s",
                                     std::to_string(o_.tick_timeout_s),
                                     "--max-missed-ticks",
                                     std::to_string(o_.max_missed_ticks),
                                     "--observers",
                                     "1",
                                     "--log-level",
                                     o_.log.level};
    if (o_.realtime) args.push_back("--realtime");
    proctor_ = Spawn(args, "", {});  // its progress lines go to our stdout
  }

  // Waits for the proctor; a vessel command that fails early ends the run
  // (otherwise every scenario would wait out its join timeout). True when
  // the proctor ended as it should.
  bool Supervise() {
    g_interrupted = 0;
    auto old_int = std::signal(SIGINT, OnRunSignal);
    auto old_term = std::signal(SIGTERM, OnRunSignal);
    bool stopped_proctor = false;
    for (;;) {
      int st = 0;
      if (waitpid(proctor_, &st, WNOHANG) == proctor_) {
        proctor_rc_ = ExitCodeOf(st);
        break;
      }
      if (!vessel_gone_ && waitpid(vessel_, &st, WNOHANG) == vessel_) {
        vessel_gone_ = true;
        // Exit 0: the vessel saw the session end (the proctor is finishing).
        // Anything else: it failed; the remaining scenarios are INCONCLUSIVE.
        if (const int vrc = ExitCodeOf(st); vrc != 0) {
          spdlog::error("the vessel command exited (status {}) before the suite ended; see {}", vrc,
                        o_.out_dir + "/vessel.log");
          ::kill(proctor_, SIGTERM);
          stopped_proctor = true;
        }
      }
      if (g_interrupted && !stopped_proctor) {
        spdlog::warn("interrupted; stopping");
        ::kill(proctor_, SIGTERM);
        stopped_proctor = true;
      }
      std::this_thread::sleep_for(kSupervisePoll);
    }
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    // A proctor we stopped ends with 3 (or by the signal): that is not its failure.
    const bool ok =
        proctor_rc_ == 0 || proctor_rc_ == 3 || (stopped_proctor && proctor_rc_ == 128 + SIGTERM);
    // The evaluator concludes by itself when the last scenario finished;
    // otherwise it concludes with what it has.
    if (!ok || stopped_proctor) ::kill(evaluator_, SIGTERM);
    return ok;
  }

  // The verdict table: the last lines the evaluator printed.
  int Report(int eval_rc) {
    std::ifstream log(o_.out_dir + "/evaluator.log");
    std::string line;
    bool table = false;
    while (std::getline(log, line)) {
      if (line.rfind("verdict per Table 1 category", 0) == 0) table = true;
      if (table) out_ << line << "\n";
    }
    if (!table) {
      err_ << "roadtest run: the evaluator wrote no verdict (exit " << eval_rc << "); see "
           << o_.out_dir << "/evaluator.log\n";
      return 2;
    }
    out_ << "verify with: roadtest verify " << o_.out_dir << "/dossier.json.dsse --key " << key_
         << ".pub --rescore" << std::endl;
    return eval_rc == 0 || eval_rc == 1 || eval_rc == 3 ? eval_rc : 2;
  }

  RunOptions o_;
  const std::string self_;
  std::ostream& out_;
  std::ostream& err_;
  std::string session_, key_, base_config_;
  int domain_ = 0;
  pid_t evaluator_ = -1, vessel_ = -1, proctor_ = -1;
  int proctor_rc_ = -1;
  bool vessel_gone_ = false;
};

}  // namespace

int RunEvaluatorService(const service::EvaluatorOptions& options, const LogFlags& log,
                        std::ostream& out, std::ostream& err) {
  try {
    common::SetUpLogging(log.For("evaluator", options.session, options.out_dir + "/evaluator.log"));
    service::EvaluatorService s(options, out);
    g_service = &s;
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    const int rc = s.Run();
    g_service = nullptr;
    common::FlushLogs();
    return rc;
  } catch (const common::Error& e) {
    g_service = nullptr;
    err << e.what() << "\n";
    return 2;
  }
}

int RunRoadTest(const RunOptions& options, const std::string& self, std::ostream& out,
                std::ostream& err) {
  try {
    return RoadTest(options, self, out, err).Run();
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
