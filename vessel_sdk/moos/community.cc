#include "vessel_sdk/moos/community.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

#include <arpa/inet.h>
#include <netinet/in.h>

#include "common/error.h"

namespace roadtest::vessel_sdk::moos {
namespace {

std::string HowEnded(const std::string& app, int status) {
  if (WIFEXITED(status)) return app + " exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return app + " was killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return app + " ended (wait status " + std::to_string(status) + ")";
}

}  // namespace

Community::Community(std::string dir, std::string bin_dir)
    : dir_(std::move(dir)), bin_dir_(std::move(bin_dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec)
    throw common::Error("moos.102",
                        dir_ + ": cannot create the community's folder: " + ec.message());
}

Community::~Community() { (void)StopAll(); }

void Community::Start(const std::string& app, const std::vector<std::string>& args) {
  const std::string exe = bin_dir_.empty() ? app : bin_dir_ + "/" + app;
  if (!bin_dir_.empty() && access(exe.c_str(), X_OK) != 0)
    throw common::Error("moos.102", "cannot start " + app + ": " + exe + " is not an executable (" +
                                        std::strerror(errno) +
                                        "); build MOOS-IvP with scripts/build-moos or give "
                                        "--moos-bin");
  // argv[0] is the bare name: a MOOS app takes its ProcessConfig block's
  // name from it.
  std::vector<std::string> argv_s{app};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  argv.reserve(argv_s.size() + 1);
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = dir_ + "/" + app + ".log";
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0)
    throw common::Error("moos.102", "cannot start " + app + ": fork: " + strerror(errno));
  if (pid == 0) {
    // The child: only async-signal-safe calls until exec.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the bridge died before prctl
    // The bridge blocks SIGINT/SIGTERM (its watcher thread takes them) and
    // ignores SIGPIPE; an exec'd app would inherit both and never end on
    // SIGTERM, since MOOS apps do not unblock signals.
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    signal(SIGPIPE, SIG_DFL);
    // No descriptor of the bridge (its DDS sockets) in the app.
    close_range(3, ~0U, 0);
    if (chdir(dir_.c_str()) != 0) _exit(126);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
    }
    const int null_in = open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (null_in >= 0) dup2(null_in, STDIN_FILENO);
    if (bin_dir_.empty())
      execvp(exe.c_str(), argv.data());
    else
      execv(exe.c_str(), argv.data());
    _exit(127);
  }
  children_.push_back({app, pid, std::nullopt});
}

std::optional<std::string> Community::FirstExited() {
  for (auto& c : children_) {
    if (c.ended) return c.ended;
    int status = 0;
    const pid_t r = waitpid(c.pid, &status, WNOHANG);
    if (r == c.pid) {
      c.ended = HowEnded(c.app, status);
      if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
        *c.ended += " (not found: build MOOS-IvP with scripts/build-moos or give --moos-bin)";
      return c.ended;
    }
  }
  return std::nullopt;
}

std::vector<std::string> Community::StopAll() {
  std::vector<std::string> endings;
  for (auto& c : children_)
    if (!c.ended) kill(c.pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  for (auto& c : children_) {
    while (!c.ended) {
      int status = 0;
      const pid_t r = waitpid(c.pid, &status, WNOHANG);
      if (r == c.pid || r < 0) {
        c.ended = HowEnded(c.app, status);
        break;
      }
      if (std::chrono::steady_clock::now() >= deadline) {
        kill(c.pid, SIGKILL);
        waitpid(c.pid, &status, 0);
        c.ended = HowEnded(c.app, status);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    endings.push_back(*c.ended);
  }
  children_.clear();
  return endings;
}

int FreeLocalPort() {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw common::Error("moos.102", std::string("socket: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof(a);
  if (bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    const std::string why = std::strerror(errno);
    close(fd);
    throw common::Error("moos.102", "cannot find a free local port: " + why);
  }
  close(fd);
  return ntohs(a.sin_port);
}

}  // namespace roadtest::vessel_sdk::moos
