// Confirms the roadtest-reference-vessel program as the proctor sees it: a
// separate process speaking the road-test protocol, driven here by the fake
// proctor (fake_proctor.h) over the loopback transport.
//   * bad arguments exit 2 with the reason on stderr (an invalid session id
//     with the [roadtest.dds.101] text);
//   * it joins with its identity, answers the first tick of a crossing from
//     starboard as its --behavior documents (normal: >= 35 deg to starboard,
//     port: >= 35 deg to port, ignore and late: hold 000), and exits 0 after
//     the last scenario's FINISHED;
//   * silent joins but never answers, and SIGTERM stops it with 128 + 15.
// Every wait is bounded; a child still running at the end is killed.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "common/angles.h"
#include "fake_proctor.h"

extern char** environ;

namespace roadtest::testing {
namespace {

using namespace std::chrono_literals;

std::string VesselBinary() {
  const char* bin = std::getenv("ROADTEST_BIN");
  return std::string(bin != nullptr ? bin : ROADTEST_BINARY_DIR "/bin") +
         "/roadtest-reference-vessel";
}

// One child process with stdout and stderr captured in a file.
class Child {
 public:
  explicit Child(const std::vector<std::string>& args, const std::string& log_name) {
    log_path_ = ::testing::TempDir() + log_name + "-" + std::to_string(getpid()) + ".log";
    std::vector<std::string> argv_s = {VesselBinary()};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    if (posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Child() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    // The log stays behind only when it can explain a failure.
    if (!::testing::Test::HasFailure()) std::remove(log_path_.c_str());
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  bool started() const { return pid_ > 0; }
  void Signal(int sig) const { kill(pid_, sig); }

  /// The exit code (128 + N when killed by signal N), or nullopt if the
  /// child still runs after `limit`.
  std::optional<int> Wait(std::chrono::milliseconds limit = kWait) {
    const auto deadline = Clock::now() + limit;
    while (Clock::now() < deadline) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        if (WIFEXITED(status)) return WEXITSTATUS(status);
        if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
        return -1;
      }
      std::this_thread::sleep_for(5ms);
    }
    return std::nullopt;
  }

  std::string Log() const {
    std::ifstream in(log_path_);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

 private:
  pid_t pid_ = -1;
  std::string log_path_;
};

TEST(ReferenceVesselProgram, BadArgumentsExitTwoWithTheReason) {
  ::unsetenv("ROADTEST_SESSION");  // the children inherit the environment
  struct Case {
    std::vector<std::string> args;
    const char* expect_in_log;
  };
  const Case cases[] = {
      {{"--session", "s*", "--domain", "0"},
       "[roadtest.dds.101] session_id = 's*' must be 1..64 characters of [A-Za-z0-9._-]"},
      // No --session and no ROADTEST_SESSION (roadtest run sets it).
      {{}, "[roadtest.sdk.101] VesselIdentity.session is empty and ROADTEST_SESSION is not set"},
      {{"--session", "x", "--behavior", "reckless"}, "reckless"},
      {{"--session", "x", "--preset", "yacht"}, "yacht"},
      {{"--session", "x", "--domain", "300"}, "[roadtest.sdk.102] ClientOptions.domain_id = 300"},
  };
  int n = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.expect_in_log);
    Child child(c.args, "bad-args-" + std::to_string(n++));
    ASSERT_TRUE(child.started()) << VesselBinary();
    EXPECT_EQ(child.Wait(), 2);
    EXPECT_NE(child.Log().find(c.expect_in_log), std::string::npos) << child.Log();
  }
}

class ReferenceVesselOverDds : public ::testing::Test {
 protected:
  void SetUp() override { IntraprocessOff(); }

  // Starts the program with `behavior` and plays one scenario up to its
  // first tick: own ship at the origin heading 000 at 3 m/s, a contact
  // crossing from starboard on a collision course ((200, 200) heading 270 at
  // 3 m/s, see autonomy_test.cc). Returns the answer to tick 0, if any.
  std::optional<msg::HelmCommand> FirstCrossingTick(const std::string& behavior,
                                                    std::chrono::milliseconds wait = kWait) {
    const std::string session = PrivateSession("ref-" + behavior);
    proctor_ = std::make_unique<FakeProctor>(TestDomain(), session);
    EXPECT_TRUE(proctor_->ok());
    child_ = std::make_unique<Child>(
        std::vector<std::string>{"--session", session, "--vessel-id", "ref", "--behavior", behavior,
                                 "--domain", std::to_string(TestDomain()), "--join-timeout", "10"},
        "ref-" + behavior);
    EXPECT_TRUE(child_->started());
    EXPECT_TRUE(proctor_->Announce("crossing", 0, 1, msg::SESSION_STATE_INITIAL));
    join_ = proctor_->WaitJoin("ref");
    if (!join_) {
      ADD_FAILURE() << "no Join from the reference vessel:\n" << child_->Log();
      return std::nullopt;
    }
    EXPECT_TRUE(proctor_->Assign("ref", "crossing", PoseOf(0, 0, 0, 3), {}, 3.0));
    EXPECT_TRUE(proctor_->Announce("crossing", 0, 1, msg::SESSION_STATE_RUNNING));
    EXPECT_TRUE(proctor_->WaitVesselReaders());
    EXPECT_TRUE(proctor_->Perceive(
        "ref", "crossing", 0, OwnState("ref", 0, 0, 0, 3),
        {ContactReport("ref", "c1", 200, 200, 270, 3, std::hypot(200.0, 200.0), 45)}));
    return proctor_->WaitHelm("ref", "crossing", 0, wait);
  }

  // Announces the end of the (only) scenario and expects a clean exit.
  void FinishAndExpectExitZero() {
    ASSERT_TRUE(proctor_->Announce("crossing", 0, 1, msg::SESSION_STATE_FINISHED));
    EXPECT_EQ(child_->Wait(), 0) << child_->Log();
  }

  std::unique_ptr<FakeProctor> proctor_;
  std::unique_ptr<Child> child_;
  std::optional<msg::Join> join_;
};

TEST_F(ReferenceVesselOverDds, NormalJoinsGivesWayToStarboardAndExitsZero) {
  const std::optional<msg::HelmCommand> cmd = FirstCrossingTick("normal");
  ASSERT_TRUE(cmd.has_value()) << child_->Log();
  EXPECT_GE(common::AngleDiff(cmd->desired_heading_deg(), 0.0), 35.0);
  EXPECT_EQ(cmd->desired_speed_mps(), 3.0);
  ASSERT_TRUE(join_.has_value());
  EXPECT_EQ(join_->vendor(), "roadtest");
  EXPECT_EQ(join_->vessel_name(), "reference vessel (normal)");
  EXPECT_EQ(join_->vessel_type(), "usv");
  EXPECT_EQ(join_->control_mode(), msg::CONTROL_MODE_HELM_COMMANDS);
  FinishAndExpectExitZero();
  EXPECT_NE(child_->Log().find("crossing-give-way"), std::string::npos) << child_->Log();
}

TEST_F(ReferenceVesselOverDds, PortTurnsToPort) {
  const std::optional<msg::HelmCommand> cmd = FirstCrossingTick("port");
  ASSERT_TRUE(cmd.has_value()) << child_->Log();
  EXPECT_LE(common::AngleDiff(cmd->desired_heading_deg(), 0.0), -35.0);
  FinishAndExpectExitZero();
}

TEST_F(ReferenceVesselOverDds, IgnoreAndLateHoldCourseAtFirstRisk) {
  for (const char* behavior : {"ignore", "late"}) {
    SCOPED_TRACE(behavior);
    const std::optional<msg::HelmCommand> cmd = FirstCrossingTick(behavior);
    ASSERT_TRUE(cmd.has_value()) << child_->Log();
    EXPECT_EQ(cmd->desired_heading_deg(), 0.0);
    FinishAndExpectExitZero();
  }
}

TEST_F(ReferenceVesselOverDds, SilentNeverAnswersAndStopsOnSigterm) {
  EXPECT_FALSE(FirstCrossingTick("silent", 1000ms).has_value());
  ASSERT_TRUE(join_.has_value()) << "silent still joins";
  child_->Signal(SIGTERM);
  EXPECT_EQ(child_->Wait(), 128 + SIGTERM) << child_->Log();
}

}  // namespace
}  // namespace roadtest::testing
