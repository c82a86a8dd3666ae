#include "tools/run_command.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string_view>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/log.h"
#include "common/number_format.h"
#include "idl/security.h"
#include "proctor/scenario.h"
#include "reports/commands.h"
#include "reports/signing.h"
#include "service/evaluator_service.h"
#include "service/rescore.h"
#include "tools/data_files.h"
#include "tools/user_dirs.h"

extern char** environ;

namespace roadtest::tools {
namespace {

// How often `roadtest run` checks on its children.
constexpr std::chrono::milliseconds kSupervisePoll{100};
// A vessel process group gets this many polls after SIGTERM before SIGKILL.
constexpr int kTerminatePolls = 50;
// How long `run --view` waits for the evaluator to say where the view is.
constexpr std::chrono::seconds kViewAddressWait{10};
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
  // env_extra wins: getenv finds the first entry of a name, so the
  // inherited one (a ROADTEST_NETWORK of the caller's shell) is left out.
  auto overridden = [&](std::string_view entry) {
    const std::string_view name = entry.substr(0, entry.find('='));
    return std::any_of(env_extra.begin(), env_extra.end(), [&](const std::string& x) {
      return x.size() > name.size() && x.compare(0, name.size(), name) == 0 &&
             x[name.size()] == '=';
    });
  };
  std::vector<std::string> env_store;
  for (char** e = environ; *e; ++e)
    if (!overridden(*e)) env_store.emplace_back(*e);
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
    ShowViewAddress();
    g_interrupted = 0;
    auto old_int = std::signal(SIGINT, OnRunSignal);
    auto old_term = std::signal(SIGTERM, OnRunSignal);
    const bool proctor_ok = Supervise();
    const int eval_rc = evaluator_gone_ || evaluator_done_ ? evaluator_rc_ : WaitEvaluator();
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    TerminateGroup(vessel_, vessel_gone_);
    if (evaluator_gone_) {
      err_ << "roadtest run: INCONCLUSIVE: the evaluator exited (status " << eval_rc
           << ") before the suite ended, so the run was stopped and no dossier was signed; see "
           << o_.out_dir << "/evaluator.log" << std::endl;
      return 3;
    }
    if (!proctor_ok && proctor_rc_ > 128) {  // killed: the evaluator judged what ran
      err_ << "roadtest run: INCONCLUSIVE: the proctor died (signal " << proctor_rc_ - 128
           << ") before the suite ended; the scenarios not run are INCONCLUSIVE" << std::endl;
      const int rc = Report(eval_rc);
      return rc == 2 ? 2 : 3;
    }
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
    (void)o_.view.Options();  // a bad --view or --view-linger: exit 2 before anything starts
    o_.profile_path = o_.profile_path.empty()
                          ? DataFile(self_, "profiles/development.json", "--profile")
                          : o_.profile_path;
    if (!std::filesystem::exists(o_.suite_path))
      throw common::Error("usage.406", "--suite " + o_.suite_path + ": no such file");
    if (!std::filesystem::exists(o_.profile_path))
      throw common::Error("usage.406", "--profile " + o_.profile_path + ": no such file");
    // A bad profile or suite: exit 2 before anything runs or is written.
    profile_ = reports::LoadProfileFile(o_.profile_path);
    suite_ = proctor::LoadSuiteFile(o_.suite_path);
    common::MakePrivateDirs(o_.out_dir);
    session_ = o_.session.empty() ? "run-" + std::to_string(::getpid()) : o_.session;
    common::SetUpLogging(o_.log.For("run", session_, o_.out_dir + "/run.log"));
    domain_ = o_.domain_id;
    if (domain_ < 0) {
      const char* env = std::getenv("ROADTEST_DOMAIN");
      domain_ = env ? std::atoi(env) : 1 + static_cast<int>(::getpid() % kDomainsFromPid);
    }
    PrepareKey();
    spdlog::info("suite {}, session {}, DDS domain {}, out {}", o_.suite_path, session_, domain_,
                 o_.out_dir);
    spdlog::info("network {}", idl::Describe(o_.network));
    idl::CheckDiscoveryWithSecurity(o_.network, !o_.insecure);  // before anything starts
    WriteBaseConfig();
    IssueCredentials();
  }

  // The signing key: the certifier's (--key, held outside the run folder),
  // else the development key in the user's config directory, made once.
  // Either is loaded here, so a missing, unreadable or group-readable key
  // stops the run before the first scenario.
  void PrepareKey() {
    namespace fs = std::filesystem;
    key_ = o_.key_path;
    if (key_.empty()) {
      if (profile_.requirements.certifier_key)
        throw common::Error("usage.410", "profile " + profile_.name +
                                             " requires the certifier's signing key: give --key "
                                             "KEY (made with `roadtest keygen`)");
      key_ = UserConfigDir() + "/development-key.pem";
      development_key_ = true;
      common::MakePrivateDirs(UserConfigDir());
      // Several first runs at once (a fresh host, CI): checking for the key
      // and writing it hold an exclusive lock, so that none reads a key
      // another is still writing (SharedDomain.FourConcurrentRoadTests...).
      const int lock = ::open((UserConfigDir() + "/development-key.lock").c_str(),
                              O_RDWR | O_CREAT | O_CLOEXEC, 0600);
      if (lock < 0 || ::flock(lock, LOCK_EX) != 0) {
        const int err = errno;
        if (lock >= 0) ::close(lock);
        throw common::Error(
            "signing.523",
            UserConfigDir() + "/development-key.lock: cannot lock (" + std::strerror(err) + ")");
      }
      try {
        if (!fs::exists(key_)) {
          reports::WriteKeyFiles(reports::GenerateKey(), key_, key_ + ".pub");
          spdlog::info("development signing key generated: {} (public half {}.pub)", key_, key_);
        }
      } catch (...) {
        ::close(lock);
        throw;
      }
      ::close(lock);  // releases the lock
    } else {
      const fs::path key = fs::weakly_canonical(key_);
      const fs::path out = fs::weakly_canonical(o_.out_dir);
      const auto [o_end, k_it] = std::mismatch(out.begin(), out.end(), key.begin(), key.end());
      if (o_end == out.end())
        throw common::Error("usage.411", "--key " + key_ + " is inside the output folder " +
                                             o_.out_dir +
                                             ": the certifier's key must be held outside the "
                                             "evidence it signs");
    }
    const reports::PrivateKey k = reports::LoadPrivateKey(key_);
    key_id_ = k.KeyId();
    // The public half beside the evidence: verifying against it shows
    // integrity; trust comes from comparing its keyid with the certifier's.
    reports::WritePublicKeyFile(k.Public(), o_.out_dir + "/signing-key.pub");
    spdlog::info("signing with the {} key {} (keyid {})",
                 development_key_ ? "development" : "certifier's", key_, key_id_);
    if (development_key_)
      spdlog::warn("no --key: the dossier is signed with a development key, not a certifier's");
  }

  // Per session, an identity and permissions for each party from the
  // road-test CA (OUT/security/<party>/), unless --insecure.
  void IssueCredentials() {
    if (o_.insecure) {
      spdlog::warn(
          "--insecure: the road test runs without DDS Security; any process on the "
          "host can join it, and the dossier says so");
      return;
    }
    const std::string ca = o_.ca_dir.empty() ? DefaultCaDir() : o_.ca_dir;
    if (idl::EnsureCa(ca))
      spdlog::info("created a road-test CA in {} (as `roadtest ca init` does)", ca);
    security_dir_ = o_.out_dir + "/security";
    idl::IssueSessionCredentials(ca, session_, security_dir_);
    spdlog::info("DDS Security credentials of session {} issued by the CA in {}: {}", session_, ca,
                 security_dir_);
  }

  // --security DIR for a child, none when insecure.
  std::vector<std::string> SecurityArgs(idl::Party party) const {
    if (security_dir_.empty()) return {};
    return {"--security", security_dir_ + "/" + idl::kPartyNames.Name(party)};
  }

  // The network flags of a child: the proctor serves discovery when run
  // listens, the evaluator (and the vessel) are then its clients.
  std::vector<std::string> NetworkArgs(idl::Party party) const {
    const idl::NetworkOptions& n = o_.network;
    std::vector<std::string> a = {"--network", idl::kNetworkModeNames.Name(n.mode)};
    for (const std::string& p : n.peers) a.insert(a.end(), {"--peer", p});
    if (!n.discovery_server_listen.empty()) {
      if (party == idl::Party::kProctor)
        a.insert(a.end(), {"--discovery-server-listen", n.discovery_server_listen});
      else
        a.insert(a.end(), {"--discovery-server", n.discovery_server_listen});
    } else if (!n.discovery_server.empty()) {
      a.insert(a.end(), {"--discovery-server", n.discovery_server});
    }
    return a;
  }

  // The suite's "evaluation" block is the base configuration; the
  // certification profile overrides it.
  void WriteBaseConfig() {
    // The whole suite was checked in Prepare, before anything started; the
    // evaluator is told every scenario id, so those never run are listed.
    const proctor::Suite& suite = suite_;
    std::string ids;
    for (const auto& sc : suite.scenarios) ids += sc.id + "\n";
    scenario_list_ = o_.out_dir + "/scenarios.txt";
    common::WriteFileAtomically(scenario_list_, ids);
    // As written (a traffic situation's is {"preset": "ship"}).
    base_config_ = o_.out_dir + "/suite-evaluation.json";
    std::ofstream cf(base_config_);
    cf << suite.evaluation.dump(2) << "\n";
  }

  void StartChildren() {
    const std::string dom = std::to_string(domain_);
    const double idle_s =
        std::max(kMinIdleTimeoutS,
                 o_.join_timeout_s + o_.tick_timeout_s * o_.max_missed_ticks + kIdleMarginS);
    // Its console is OUT/evaluator.log, so it writes no log file of its own.
    std::vector<std::string> eargs = {self_,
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
                                      ""};
    for (auto& a : SecurityArgs(idl::Party::kEvaluator)) eargs.push_back(a);
    for (auto& a : NetworkArgs(idl::Party::kEvaluator)) eargs.push_back(a);
    if (development_key_) eargs.push_back("--development-key");
    if (const auto v = o_.view.Options())
      eargs.insert(eargs.end(), {"--view=" + std::to_string(v->port), "--view-bind", v->bind,
                                 "--view-linger", std::to_string(o_.view.linger_s)});
    eargs.insert(eargs.end(),
                 {"--proctor-dir", o_.out_dir + "/proctor", "--scenarios", scenario_list_});
    evaluator_ = Spawn(eargs, o_.out_dir + "/evaluator.log", {});
    std::vector<std::string> venv = {"ROADTEST_SESSION=" + session_, "ROADTEST_DOMAIN=" + dom};
    if (!security_dir_.empty()) venv.push_back("ROADTEST_SECURITY=" + security_dir_ + "/vessel");
    venv.push_back(std::string("ROADTEST_NETWORK=") + idl::kNetworkModeNames.Name(o_.network.mode));
    const std::string& server = o_.network.discovery_server_listen.empty()
                                    ? o_.network.discovery_server
                                    : o_.network.discovery_server_listen;
    if (!server.empty()) venv.push_back("ROADTEST_DISCOVERY_SERVER=" + server);
    vessel_ = Spawn({"/bin/sh", "-c", o_.vessel_command}, o_.out_dir + "/vessel.log", venv,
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
    if (o_.realtime)
      args.insert(args.end(), {"--realtime", "--rate", common::FormatExact(o_.clock_rate)});
    args.insert(args.end(), {"--progress-s", std::to_string(o_.progress_s)});
    for (auto& a : SecurityArgs(idl::Party::kProctor)) args.push_back(a);
    for (auto& a : NetworkArgs(idl::Party::kProctor)) args.push_back(a);
    proctor_ = Spawn(args, "", {});  // its progress lines go to our stdout
  }

  // With --view: the page's address, as the evaluator logs it once it
  // listens (the port may be any free one, the URL may carry a token).
  void ShowViewAddress() {
    if (!o_.view.port) return;
    const auto until = std::chrono::steady_clock::now() + kViewAddressWait;
    while (std::chrono::steady_clock::now() < until) {
      std::ifstream log(o_.out_dir + "/evaluator.log");
      for (std::string line; std::getline(log, line);)
        if (const auto at = line.find("view: http"); at != std::string::npos) {
          out_ << line.substr(at) << std::endl;
          return;
        }
      int st = 0;
      if (waitpid(evaluator_, &st, WNOHANG) == evaluator_) {  // e.g. the port is in use
        evaluator_rc_ = ExitCodeOf(st);
        evaluator_gone_ = true;
        spdlog::error("the evaluator exited (status {}) before the suite started; see {}",
                      evaluator_rc_, o_.out_dir + "/evaluator.log");
        ::kill(proctor_, SIGTERM);
        return;
      }
      std::this_thread::sleep_for(kSupervisePoll);
    }
    spdlog::warn("the evaluator has not said where the view is; see {}/evaluator.log", o_.out_dir);
  }

  // Waits for the proctor; a vessel command that fails early ends the run
  // (otherwise every scenario would wait out its join timeout). True when
  // the proctor ended as it should.
  bool Supervise() {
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
      if (!evaluator_gone_ && !evaluator_done_ && waitpid(evaluator_, &st, WNOHANG) == evaluator_) {
        evaluator_rc_ = ExitCodeOf(st);
        // Done with a verdict (PASS 0, FAIL 1, INCONCLUSIVE 3), signed after the
        // proctor's final outcome.json, while the proctor is only exiting (a
        // race a loaded machine shows): wait for the proctor.
        const bool verdict = evaluator_rc_ == 0 || evaluator_rc_ == 1 || evaluator_rc_ == 3;
        if (verdict && service::ProctorOutcomeComplete(o_.out_dir + "/proctor/outcome.json")) {
          evaluator_done_ = true;
          std::this_thread::sleep_for(kSupervisePoll);
          continue;
        }
        // The scorer is gone mid-suite: nothing more can be judged.
        evaluator_gone_ = true;
        spdlog::error("the evaluator exited (status {}) before the suite ended; see {}",
                      evaluator_rc_, o_.out_dir + "/evaluator.log");
        ::kill(proctor_, SIGTERM);
        stopped_proctor = true;
      }
      if (g_interrupted && !stopped_proctor) {
        spdlog::warn("interrupted; stopping");
        ::kill(proctor_, SIGTERM);
        stopped_proctor = true;
      }
      std::this_thread::sleep_for(kSupervisePoll);
    }
    // A proctor we stopped ends with 3 (or by the signal): that is not its failure.
    const bool ok =
        proctor_rc_ == 0 || proctor_rc_ == 3 || (stopped_proctor && proctor_rc_ == 128 + SIGTERM);
    // The evaluator concludes by itself when the last scenario finished;
    // otherwise it concludes with what it has.
    if ((!ok || stopped_proctor) && !evaluator_done_) ::kill(evaluator_, SIGTERM);
    return ok;
  }

  // The evaluator's exit status once it concluded (with --view-linger it
  // serves the view a while longer); an interrupt now ends it at once.
  int WaitEvaluator() {
    bool told = false;
    for (;;) {
      int st = 0;
      if (waitpid(evaluator_, &st, WNOHANG) == evaluator_) return ExitCodeOf(st);
      if (g_interrupted && !told) {
        ::kill(evaluator_, SIGTERM);
        told = true;
      }
      std::this_thread::sleep_for(kSupervisePoll);
    }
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
    out_ << "signed with the " << (development_key_ ? "development" : "certifier's") << " key "
         << key_ << " (keyid " << key_id_ << ")\n";
    out_ << "verify with: roadtest verify " << o_.out_dir << "/dossier.json.dsse --key "
         << o_.out_dir << "/signing-key.pub --rescore" << std::endl;
    return eval_rc == 0 || eval_rc == 1 || eval_rc == 3 ? eval_rc : 2;
  }

  RunOptions o_;
  const std::string self_;
  std::ostream& out_;
  std::ostream& err_;
  std::string session_, key_, key_id_, base_config_, security_dir_, scenario_list_;
  reports::Profile profile_;
  proctor::Suite suite_;  // loaded and checked by Prepare
  bool development_key_ = false;
  int domain_ = 0;
  pid_t evaluator_ = -1, vessel_ = -1, proctor_ = -1;
  bool evaluator_gone_ = false;  // exited before the suite ended
  bool evaluator_done_ = false;  // exited 0 after the proctor's final outcome
  int evaluator_rc_ = -1;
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

int RunCaInit(const std::string& dir, std::ostream& out, std::ostream& err) {
  try {
    const std::string d = dir.empty() ? DefaultCaDir() : dir;
    idl::CreateCa(d);
    out << "road-test CA created in " << d << " (" << idl::kCaCertFile << ", " << idl::kCaKeyFile
        << " mode 0600; keep it with the certifier)\n";
    return 0;
  } catch (const common::Error& e) {
    err << e.what() << "\n";
    return 2;
  }
}

int RunCaIssue(const std::string& dir, const std::string& session, const std::string& out_dir,
               std::ostream& out, std::ostream& err) {
  try {
    const std::string d = dir.empty() ? DefaultCaDir() : dir;
    idl::IssueSessionCredentials(d, session, out_dir);
    out << "DDS Security credentials of session " << session << " issued by the CA in " << d
        << " into " << out_dir << "/{proctor,evaluator,vessel}; copy " << out_dir
        << "/vessel to the vessel's computer and set ROADTEST_SECURITY to it, then run "
           "`roadtest run --session "
        << session << "` with the same CA\n";
    return 0;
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
      err << "invalid: " << envelope << ": "
          << common::CountOf(static_cast<long long>(diffs.size()), "difference", "differences")
          << " when rescoring the recorded logs\n";
      return 1;
    }
    std::size_t n = 0;
    for (const auto& s : dossier.at("scenarios")) n += s.at("encounters").size();
    out << "rescore: " << n << " encounters in " << dossier.at("scenarios").size()
        << " scenarios reproduced exactly from the recorded track logs, and the verdict "
           "recomputed from them and the signed profile\n";
    return 0;
  } catch (const std::exception& e) {
    err << "invalid: " << envelope << ": cannot rescore (" << e.what() << ")\n";
    return 1;
  }
}

}  // namespace roadtest::tools
