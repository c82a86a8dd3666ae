// Confirms the road test's DDS Security (idl/security.h, idl::Participant)
// by attacking it over DDS on loopback, as a process on the same host would:
//   * the proctor's and the evaluator's credentials of one session exchange
//     a TruthFrame;
//   * a participant without credentials matches no road-test endpoint: its
//     TruthFrames (the "ghost vessel" attack) never reach the evaluator;
//   * the vessel's credentials cannot create a TruthFrame, Assignment or
//     Perception writer (only the proctor writes them), but can write its
//     helm commands;
//   * credentials of another session cannot create endpoints in this
//     session's partition;
//   * the CA is never overwritten, and missing files are named.
// Every wait is bounded; credentials live in a private temporary folder.
#include "idl/security.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <gtest/gtest.h>

#include "common/error.h"
#include "idl/participant.h"
#include "idl/roadtest.h"
#include "idl/topics.h"

namespace roadtest::idl {
namespace {

namespace fs = std::filesystem;
namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::types::ReturnCode_t;

// Authentication takes up to a few seconds on loopback (a dropped handshake
// message is resent on a timer).
constexpr std::chrono::seconds kMatchWait{10};

int Domain() {
  if (const char* env = std::getenv("ROADTEST_DOMAIN")) return std::atoi(env);
  return 1 + static_cast<int>(::getpid() % 100);
}

// One CA and the credentials of sessions A and B, made once per process.
struct Pki {
  fs::path root = fs::path(::testing::TempDir()) / ("rt-sec-" + std::to_string(::getpid()));
  std::string a = "sec-a-" + std::to_string(::getpid());
  std::string b = "sec-b-" + std::to_string(::getpid());
  Pki() {
    fs::remove_all(root);
    CreateCa((root / "ca").string());
    IssueSessionCredentials((root / "ca").string(), a, (root / "a").string());
    IssueSessionCredentials((root / "ca").string(), b, (root / "b").string());
  }
  ~Pki() { fs::remove_all(root); }
  SecurityFiles Of(const std::string& session_dir, Party p) const {
    return SecurityFilesIn((root / session_dir / kPartyNames.Name(p)).string());
  }
};
const Pki& ThePki() {
  static const Pki pki;
  return pki;
}

template <typename Pred>
bool WaitUntil(Pred done, std::chrono::milliseconds limit) {
  const auto deadline = Clock::now() + limit;
  while (!done()) {
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

int32_t MatchedReaders(fdds::DataWriter* w) {
  fdds::PublicationMatchedStatus st;
  w->get_publication_matched_status(st);
  return st.current_count;
}
int32_t MatchedWriters(fdds::DataReader* r) {
  fdds::SubscriptionMatchedStatus st;
  r->get_subscription_matched_status(st);
  return st.current_count;
}

msg::TruthFrame Frame(const std::string& session, const std::string& vessel) {
  msg::TruthFrame f;
  f.session_id(session);
  f.scenario_id("crossing-1");
  f.tick(7);
  f.t_s(3.5);
  msg::VesselState s;
  s.vessel_id(vessel);
  f.vessels().push_back(s);
  return f;
}

// The vessel ids of the frames `r` receives within `window`.
std::vector<std::string> FramesFor(fdds::DataReader* r, std::chrono::milliseconds window) {
  std::vector<std::string> ids;
  const auto deadline = Clock::now() + window;
  while (Clock::now() < deadline) {
    r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 20'000'000));
    msg::TruthFrame f;
    fdds::SampleInfo info;
    while (r->take_next_sample(&f, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data && !f.vessels().empty()) ids.push_back(f.vessels()[0].vessel_id());
  }
  return ids;
}

TEST(DdsSecurity, ProctorTruthReachesTheEvaluatorOfItsSession) {
  const Pki& pki = ThePki();
  Participant proctor({.domain_id = Domain(),
                       .session = pki.a,
                       .name = "p",
                       .security = pki.Of("a", Party::kProctor)});
  Participant evaluator({.domain_id = Domain(),
                         .session = pki.a,
                         .name = "e",
                         .security = pki.Of("a", Party::kEvaluator)});
  fdds::DataWriter* w = proctor.Writer(Topic::kTruthFrame);
  fdds::DataReader* r = evaluator.Reader(Topic::kTruthFrame);
  ASSERT_TRUE(WaitUntil([&] { return MatchedReaders(w) > 0 && MatchedWriters(r) > 0; }, kMatchWait))
      << "the proctor and the evaluator of one session did not match";
  msg::TruthFrame f = Frame(pki.a, "vut");
  ASSERT_TRUE(w->write(&f));
  const auto got = FramesFor(r, std::chrono::milliseconds(1500));
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got.front(), "vut");
}

TEST(DdsSecurity, ParticipantWithoutCredentialsReachesNoRoadTestReader) {
  // The ghost-vessel attack: an open participant publishes TruthFrames with
  // the session id in the session's partition. The secure evaluator's
  // reader never matches it and receives none of its frames, while it still
  // receives the proctor's (the control that shows it listens).
  const Pki& pki = ThePki();
  Participant evaluator({.domain_id = Domain(),
                         .session = pki.a,
                         .name = "e",
                         .security = pki.Of("a", Party::kEvaluator)});
  Participant proctor({.domain_id = Domain(),
                       .session = pki.a,
                       .name = "p",
                       .security = pki.Of("a", Party::kProctor)});
  Participant intruder({.domain_id = Domain(), .session = pki.a, .name = "intruder"});
  fdds::DataReader* r = evaluator.Reader(Topic::kTruthFrame);
  fdds::DataWriter* real = proctor.Writer(Topic::kTruthFrame);
  fdds::DataWriter* ghost = intruder.Writer(Topic::kTruthFrame);
  ASSERT_TRUE(WaitUntil([&] { return MatchedReaders(real) > 0; }, kMatchWait));
  // Give the intruder as long as the real proctor needed, and more.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  EXPECT_EQ(MatchedReaders(ghost), 0) << "an unauthenticated writer matched the evaluator";
  for (int i = 0; i < 20; ++i) {
    msg::TruthFrame g = Frame(pki.a, "ghost");
    ghost->write(&g);
  }
  msg::TruthFrame f = Frame(pki.a, "vut");
  ASSERT_TRUE(real->write(&f));
  const auto got = FramesFor(r, std::chrono::milliseconds(1500));
  EXPECT_NE(std::find(got.begin(), got.end(), "vut"), got.end());
  EXPECT_EQ(std::find(got.begin(), got.end(), "ghost"), got.end())
      << "a frame of the unauthenticated participant reached the evaluator";
}

TEST(DdsSecurity, VesselCredentialsCannotWriteWhatOnlyTheProctorWrites) {
  // Local access control: the vessel's permissions allow its Join, helm
  // commands and self-reported state, nothing the evaluator scores.
  const Pki& pki = ThePki();
  Participant vessel({.domain_id = Domain(),
                      .session = pki.a,
                      .name = "v",
                      .security = pki.Of("a", Party::kVessel)});
  for (Topic t : {Topic::kTruthFrame, Topic::kAssignment, Topic::kPerception,
                  Topic::kSessionAnnounce, Topic::kEncounterResult}) {
    SCOPED_TRACE(TypeName(t));
    EXPECT_THROW(vessel.Writer(t), DdsSetupError);
  }
  EXPECT_NO_THROW(vessel.Writer(Topic::kHelmCommand));
  EXPECT_NO_THROW(vessel.Writer(Topic::kJoin));
  EXPECT_NO_THROW(vessel.Reader(Topic::kPerception));
  EXPECT_THROW(vessel.Reader(Topic::kTruthFrame), DdsSetupError);  // truth is the evaluator's
}

TEST(DdsSecurity, CredentialsOfAnotherSessionAreRefusedInThisSession) {
  // Session B's proctor credentials in session A's partition: its
  // permissions name the partition roadtest/<B> only.
  const Pki& pki = ThePki();
  Participant other({.domain_id = Domain(),
                     .session = pki.a,
                     .name = "other",
                     .security = pki.Of("b", Party::kProctor)});
  EXPECT_THROW(other.Writer(Topic::kTruthFrame), DdsSetupError);
  EXPECT_THROW(other.Writer(Topic::kSessionAnnounce), DdsSetupError);
  EXPECT_THROW(other.Reader(Topic::kJoin), DdsSetupError);
}

TEST(DdsSecurity, PermissionsFollowTheProtocol) {
  // The documents themselves: partition of the session, one rule per topic,
  // default deny; the vessel's has no TruthFrame at all.
  const std::string proctor =
      PermissionsXml(Party::kProctor, "s1", "CN=roadtest-proctor,OU=s1,O=roadtest",
                     "2026-01-01T00:00:00", "2026-01-08T00:00:00");
  EXPECT_NE(proctor.find("<subject_name>CN=roadtest-proctor,OU=s1,O=roadtest</subject_name>"),
            std::string::npos);
  EXPECT_NE(proctor.find("<publish>\n          <topics><topic>rt/roadtest/truth_frame</topic>"
                         "</topics>\n          <partitions><partition>roadtest/s1</partition>"),
            std::string::npos)
      << proctor;
  EXPECT_NE(proctor.find("<default>DENY</default>"), std::string::npos);
  const std::string vessel = PermissionsXml(Party::kVessel, "s1", "CN=v", "a", "b");
  EXPECT_EQ(vessel.find("truth_frame"), std::string::npos) << vessel;
  EXPECT_NE(vessel.find("helm_command"), std::string::npos);
  // An SROS2 vessel's rmw creates ros_discovery_info in every participant: the
  // vessel alone may write and read it, in its session's partition.
  EXPECT_NE(vessel.find("<publish>\n          <topics><topic>ros_discovery_info</topic></topics>\n"
                        "          <partitions><partition>roadtest/s1</partition>"),
            std::string::npos)
      << vessel;
  EXPECT_NE(vessel.find("<subscribe>\n          <topics><topic>ros_discovery_info</topic>"),
            std::string::npos);
  EXPECT_EQ(proctor.find("ros_discovery_info"), std::string::npos);
  EXPECT_NE(GovernanceXml().find(
                "<rtps_protection_kind>SIGN_WITH_ORIGIN_AUTHENTICATION</rtps_protection_kind>"),
            std::string::npos);
  EXPECT_THROW(PermissionsXml(Party::kVessel, "s*", "CN=v", "a", "b"), common::Error);
}

TEST(DdsSecurityFiles, CaIsNeverOverwrittenAndMissingFilesAreNamed) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("rt-ca-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  CreateCa(dir.string());
  EXPECT_TRUE(HasCa(dir.string()));
  EXPECT_EQ(fs::status(dir / kCaKeyFile).permissions() & fs::perms::group_read, fs::perms::none);
  EXPECT_EQ(fs::status(dir / kCaKeyFile).permissions() & fs::perms::others_read, fs::perms::none);
  try {
    CreateCa(dir.string());
    FAIL() << "a second CA overwrote the first";
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "[roadtest.security.702] " + dir.string() +
                  ": a road-test CA is already there; it is never overwritten");
  }
  try {
    IssueSessionCredentials((dir / "none").string(), "s1", (dir / "out").string());
    FAIL() << "credentials issued without a CA";
  } catch (const common::Error& e) {
    EXPECT_EQ(e.id(), "roadtest.security.701");
  }
  IssueSessionCredentials(dir.string(), "s1", (dir / "out").string());
  fs::remove(dir / "out" / "vessel" / kGovernanceFile);
  try {
    SecurityFilesIn((dir / "out" / "vessel").string());
    FAIL() << "an incomplete folder was accepted";
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "[roadtest.security.704] " + (dir / "out" / "vessel").string() +
                  ": the DDS Security file governance.p7s is missing (issued by roadtest run; "
                  "see docs/dds.md, \"Security\")");
  }
  fs::remove_all(dir);
}

// Four first runs on a fresh host (tests/integration/shared_domain_test.cc
// once failed this way): every one must get the same complete CA, and
// exactly one of them makes it.
TEST(DdsSecurityFiles, ConcurrentFirstRunsShareOneCa) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("rt-ca-race-" + std::to_string(::getpid()));
  for (int round = 0; round < 5; ++round) {
    fs::remove_all(dir);
    constexpr int kRuns = 6;
    std::vector<int> created(kRuns, -1);
    std::vector<std::string> errors(kRuns);
    std::vector<std::thread> runs;
    for (int i = 0; i < kRuns; ++i)
      runs.emplace_back([&, i] {
        try {
          created[i] = EnsureCa(dir.string()) ? 1 : 0;
          // What run does next: read the CA it was given.
          IssueSessionCredentials(dir.string(), "s" + std::to_string(i),
                                  (dir / ("out" + std::to_string(i))).string());
        } catch (const common::Error& e) {
          errors[i] = e.what();
        }
      });
    for (auto& t : runs) t.join();
    int makers = 0;
    for (int i = 0; i < kRuns; ++i) {
      EXPECT_EQ(errors[i], "") << "round " << round << " run " << i;
      makers += created[i] == 1 ? 1 : 0;
    }
    EXPECT_EQ(makers, 1) << "round " << round;
    EXPECT_TRUE(HasCa(dir.string()));
  }
  EXPECT_FALSE(EnsureCa(dir.string()));  // present: nothing made
  // Half a CA (a crash, or a hand that removed one file) is never completed.
  fs::remove(dir / kCaCertFile);
  try {
    EnsureCa(dir.string());
    FAIL() << "half a CA was completed";
  } catch (const common::Error& e) {
    EXPECT_EQ(e.id(), "roadtest.security.702");
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace roadtest::idl
