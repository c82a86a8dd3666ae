// Confirms VesselClient against a fake proctor written here (fake_proctor.h),
// over the loopback UDP transport with intraprocess delivery off, following
// the road-test protocol of docs/dds.md:
//   * Run() joins (Join carries the identity), delivers each scenario's
//     Assignment once, answers each new Perception tick with a HelmCommand
//     carrying that tick (duplicates, other vessels' and unannounced
//     perceptions are not answered), and returns OK only after the LAST
//     scenario's FINISHED, calling OnScenarioEnd for every scenario;
//   * a self-reported vessel publishes its own VesselState for the tick;
//   * a Perception that arrives before its Assignment is answered after it;
//     a TRANSIENT_LOCAL assignment of another scenario never starts the one
//     announced;
//   * returning nullopt leaves a tick unanswered; a throwing handler, an
//     invalid order and a missing OnSelfReportedTick end Run() with a Status;
//   * Stop(), no proctor (join timeout), the proctor going away, a second
//     Run() and an invalid session id are Status values with pinned text.
//
// Every wait is bounded (5 s per step, 10 s per Run()). The domain is
// ROADTEST_DOMAIN or 100 + pid % 100 and session ids carry the pid, so
// another process on the domain cannot disturb a test.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "fake_proctor.h"
#include "idl/roadtest.h"
#include "roadtest/vessel_sdk.h"

namespace roadtest::vessel_sdk {
namespace {

using roadtest::testing::ContactReport;
using roadtest::testing::FakeProctor;
using roadtest::testing::OwnState;
using roadtest::testing::PoseOf;
using roadtest::testing::PrivateSession;
using roadtest::testing::TestDomain;
using namespace std::chrono_literals;

VesselIdentity Identity(const std::string& session, const std::string& vessel = "v1") {
  VesselIdentity id;
  id.session = session;
  id.vessel_id = vessel;
  id.vendor = "Acme";
  id.vessel_name = "Test Vessel";
  id.software_version = "0.0.1";
  id.vessel_type = "usv";
  id.length_m = 4.5;
  id.max_speed_mps = 6.0;
  id.max_turn_rate_dps = 12.0;
  return id;
}

ClientOptions Options(double join_timeout_s = 10.0) {
  ClientOptions o;
  o.domain_id = TestDomain();
  o.join_timeout_s = join_timeout_s;
  return o;
}

// Records every callback; answers ticks with `order` (default: own heading
// + 10 deg, speed 1 + tick).
class Recorder : public Handler {
 public:
  std::function<std::optional<HelmOrder>(const TickInput&)> order = [](const TickInput& in) {
    return HelmOrder{in.own.heading_deg + 10.0, 1.0 + static_cast<double>(in.tick)};
  };

  void OnAssignment(const Assignment& a) override {
    std::lock_guard<std::mutex> lock(mu);
    assignments.push_back(a);
  }
  std::optional<HelmOrder> OnTick(const TickInput& in) override {
    {
      std::lock_guard<std::mutex> lock(mu);
      ticks.push_back(in);
    }
    return order(in);
  }
  void OnScenarioEnd(const std::string& id) override {
    std::lock_guard<std::mutex> lock(mu);
    ends.push_back(id);
  }
  // Rule 7: what the test sets (default: nothing reported).
  std::function<std::vector<RiskAssessment>(const TickInput&)> assess = [](const TickInput&) {
    return std::vector<RiskAssessment>{};
  };
  std::vector<RiskAssessment> OnRiskAssessment(const TickInput& in) override { return assess(in); }
  size_t TickCount() {
    std::lock_guard<std::mutex> lock(mu);
    return ticks.size();
  }
  size_t AssignmentCount() {
    std::lock_guard<std::mutex> lock(mu);
    return assignments.size();
  }

  std::mutex mu;
  std::vector<Assignment> assignments;
  std::vector<TickInput> ticks;
  std::vector<std::string> ends;
};

class SelfReporter : public Recorder {
 public:
  std::optional<vessel_sdk::OwnState> OnSelfReportedTick(const TickInput& in) override {
    {
      std::lock_guard<std::mutex> lock(mu);
      ticks.push_back(in);
    }
    vessel_sdk::OwnState s;
    s.x_m = in.own.x_m + 1.5;
    s.y_m = in.own.y_m - 2.0;
    s.heading_deg = 95.0;
    s.speed_mps = 2.25;
    return s;
  }
};

// Runs client->Run(handler) on its own thread.
class RunningClient {
 public:
  RunningClient(VesselClient* client, Handler* handler)
      : client_(client),
        result_(std::async(std::launch::async, [=] { return client->Run(*handler); })) {}
  ~RunningClient() {
    if (result_.valid()) {
      client_->Stop();
      (void)result_.get();
    }
  }
  bool Finished(std::chrono::milliseconds within) {
    return result_.wait_for(within) == std::future_status::ready;
  }
  // The Status Run() returned; stops it first if it is still running after
  // `within`, so a failing test never hangs.
  Status Result(std::chrono::milliseconds within = 10s) {
    if (!Finished(within)) {
      ADD_FAILURE() << "Run() did not return within " << within.count() << " ms";
      client_->Stop();
    }
    return result_.get();
  }

 private:
  VesselClient* client_;
  std::future<Status> result_;
};

class Loopback : public ::testing::Test {
 protected:
  void SetUp() override { roadtest::testing::IntraprocessOff(); }

  // A proctor and a client for `session`; the client is created last.
  void Start(const std::string& base, const VesselIdentity* identity = nullptr) {
    session_ = PrivateSession(base);
    proctor_ = std::make_unique<FakeProctor>(TestDomain(), session_);
    ASSERT_TRUE(proctor_->ok());
    const VesselIdentity id = identity ? *identity : Identity(session_);
    const Status st = VesselClient::Create(id, Options(), &client_);
    ASSERT_TRUE(st.ok()) << st.ToString();
  }

  // Announces scenario `id` (index of count), waits for the join, assigns,
  // announces READY and RUNNING, and waits until the vessel's readers match.
  void BeginScenario(const std::string& id, uint32_t index, uint32_t count,
                     msg::TruthMode truth = msg::TRUTH_MODE_PROCTOR_SIMULATED) {
    ASSERT_TRUE(proctor_->Announce(id, index, count, msg::SESSION_STATE_INITIAL));
    ASSERT_TRUE(proctor_->WaitJoin("v1").has_value()) << "no Join in 5 s";
    msg::Waypoint w;
    w.x_m(10.0);
    w.y_m(20.0);
    ASSERT_TRUE(proctor_->Assign("v1", id, PoseOf(1, 2, 30, 3), {w}, 4.0, truth));
    ASSERT_TRUE(proctor_->Announce(id, index, count, msg::SESSION_STATE_READY));
    ASSERT_TRUE(proctor_->Announce(id, index, count, msg::SESSION_STATE_RUNNING));
    ASSERT_TRUE(proctor_->WaitVesselReaders());
  }

  std::string session_;
  std::unique_ptr<FakeProctor> proctor_;
  std::unique_ptr<VesselClient> client_;
};

TEST_F(Loopback, HelmCommandsAnswerEachTickUntilTheLastScenarioFinishes) {
  ASSERT_NO_FATAL_FAILURE(Start("helm"));
  Recorder vessel;
  RunningClient run(client_.get(), &vessel);

  ASSERT_TRUE(proctor_->Announce("a", 0, 2, msg::SESSION_STATE_INITIAL));
  const std::optional<msg::Join> join = proctor_->WaitJoin("v1");
  ASSERT_TRUE(join.has_value());
  EXPECT_EQ(join->session_id(), session_);
  EXPECT_EQ(join->vendor(), "Acme");
  EXPECT_EQ(join->vessel_name(), "Test Vessel");
  EXPECT_EQ(join->software_version(), "0.0.1");
  EXPECT_EQ(join->vessel_type(), "usv");
  EXPECT_EQ(join->length_m(), 4.5);
  EXPECT_EQ(join->max_speed_mps(), 6.0);
  EXPECT_EQ(join->max_turn_rate_dps(), 12.0);
  EXPECT_EQ(join->control_mode(), msg::CONTROL_MODE_HELM_COMMANDS);
  ASSERT_NO_FATAL_FAILURE(BeginScenario("a", 0, 2));

  const std::vector<msg::ContactReport> contacts = {
      ContactReport("v1", "c1", 100, 0, 270, 2, 99, 90)};
  // Own heading 340, 345, 355: orders 350, 355, 5 (365 wrapped).
  const double headings[] = {340.0, 345.0, 355.0};
  for (uint64_t k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    ASSERT_TRUE(proctor_->Perceive("v1", "a", k, OwnState("v1", 1, 2, headings[k], 3), contacts));
    const std::optional<msg::HelmCommand> cmd = proctor_->WaitHelm("v1", "a", k);
    ASSERT_TRUE(cmd.has_value()) << "no HelmCommand for tick " << k;
    EXPECT_EQ(cmd->session_id(), session_);
    EXPECT_DOUBLE_EQ(cmd->desired_heading_deg(), std::fmod(headings[k] + 10.0, 360.0));
    EXPECT_EQ(cmd->desired_speed_mps(), 1.0 + static_cast<double>(k));
  }
  // Not answered: tick 2 again, and another vessel's tick 3.
  ASSERT_TRUE(proctor_->Perceive("v1", "a", 2, OwnState("v1", 1, 2, 0, 3), contacts));
  ASSERT_TRUE(proctor_->Perceive("v2", "a", 3, OwnState("v2", 1, 2, 0, 3), {}));
  EXPECT_TRUE(proctor_->HelmsDuring(300ms).empty());
  EXPECT_EQ(vessel.TickCount(), 3u);

  // Scenario a of 2 finishes: Run() goes on.
  ASSERT_TRUE(proctor_->Announce("a", 0, 2, msg::SESSION_STATE_FINISHED));
  EXPECT_FALSE(run.Finished(300ms));
  ASSERT_NO_FATAL_FAILURE(BeginScenario("b", 1, 2));
  ASSERT_TRUE(proctor_->Perceive("v1", "b", 0, OwnState("v1", 5, 6, 90, 3), {}));
  const std::optional<msg::HelmCommand> b0 = proctor_->WaitHelm("v1", "b", 0);
  ASSERT_TRUE(b0.has_value());
  EXPECT_DOUBLE_EQ(b0->desired_heading_deg(), 100.0);
  ASSERT_TRUE(proctor_->Announce("b", 1, 2, msg::SESSION_STATE_FINISHED));

  const Status st = run.Result();
  EXPECT_TRUE(st.ok()) << st.ToString();
  std::lock_guard<std::mutex> lock(vessel.mu);
  ASSERT_EQ(vessel.assignments.size(), 2u);
  const Assignment& a = vessel.assignments[0];
  EXPECT_EQ(a.scenario_id, "a");
  EXPECT_EQ(a.scenario_index, 0u);
  EXPECT_EQ(a.scenario_count, 2u);
  EXPECT_EQ(a.clock_mode, ClockMode::kLockStep);
  EXPECT_EQ(a.tick_period_s, 0.5);
  EXPECT_EQ(a.time_limit_s, 120.0);
  EXPECT_EQ(a.start.heading_deg, 30.0);
  ASSERT_EQ(a.waypoints.size(), 1u);
  EXPECT_EQ(a.waypoints[0].y_m, 20.0);
  EXPECT_EQ(a.cruise_speed_mps, 4.0);
  EXPECT_EQ(a.truth_mode, TruthMode::kProctorSimulated);
  EXPECT_EQ(vessel.assignments[1].scenario_id, "b");
  EXPECT_EQ(vessel.assignments[1].scenario_index, 1u);
  ASSERT_EQ(vessel.ticks.size(), 4u);
  EXPECT_EQ(vessel.ticks[1].tick, 1u);
  EXPECT_EQ(vessel.ticks[1].t_s, 0.5);
  ASSERT_EQ(vessel.ticks[1].contacts.size(), 1u);
  EXPECT_EQ(vessel.ticks[1].contacts[0].id, "c1");
  EXPECT_EQ(vessel.ticks[1].contacts[0].range_m, 99.0);
  EXPECT_EQ(vessel.ends, (std::vector<std::string>{"a", "b"}));
}

TEST_F(Loopback, SelfReportedVesselPublishesItsOwnState) {
  session_ = PrivateSession("self");
  VesselIdentity id = Identity(session_);
  id.control_mode = ControlMode::kSelfReported;
  ASSERT_NO_FATAL_FAILURE(Start("self", &id));
  SelfReporter vessel;
  RunningClient run(client_.get(), &vessel);
  ASSERT_NO_FATAL_FAILURE(BeginScenario("a", 0, 1, msg::TRUTH_MODE_SELF_REPORTED));
  ASSERT_TRUE(proctor_->Perceive("v1", "a", 4, OwnState("v1", 10, 20, 90, 2), {}));
  const std::optional<msg::VesselState> s = proctor_->WaitState("v1", "a", 4);
  ASSERT_TRUE(s.has_value()) << "no VesselState for tick 4";
  EXPECT_EQ(s->session_id(), session_);
  EXPECT_EQ(s->t_s(), 2.0);
  EXPECT_EQ(s->x_m(), 11.5);
  EXPECT_EQ(s->y_m(), 18.0);
  EXPECT_EQ(s->heading_deg(), 95.0);
  EXPECT_EQ(s->speed_mps(), 2.25);
  EXPECT_EQ(s->cog_deg(), 95.0);
  EXPECT_EQ(s->sog_mps(), 2.25);
  EXPECT_EQ(s->vessel_type(), "usv");
  EXPECT_EQ(s->length_m(), 4.5);
  EXPECT_TRUE(proctor_->HelmsDuring(100ms).empty()) << "a self-reported vessel sends no helm";
  ASSERT_TRUE(proctor_->Announce("a", 0, 1, msg::SESSION_STATE_FINISHED));
  const Status st = run.Result();
  EXPECT_TRUE(st.ok()) << st.ToString();
}

TEST_F(Loopback, PerceptionBeforeItsAssignmentIsAnsweredAfterIt) {
  ASSERT_NO_FATAL_FAILURE(Start("order"));
  Recorder vessel;
  RunningClient run(client_.get(), &vessel);
  // A TRANSIENT_LOCAL assignment of scenario "old" is still published while
  // scenario "new" is announced: it must not start anything.
  ASSERT_TRUE(proctor_->Assign("v1", "old", PoseOf(0, 0, 0, 1), {}, 1.0));
  ASSERT_TRUE(proctor_->Announce("new", 1, 2, msg::SESSION_STATE_INITIAL));
  ASSERT_TRUE(proctor_->WaitJoin("v1").has_value());
  ASSERT_TRUE(proctor_->WaitVesselReaders());
  ASSERT_TRUE(proctor_->Perceive("v1", "new", 0, OwnState("v1", 0, 0, 0, 1), {}));
  EXPECT_TRUE(proctor_->HelmsDuring(300ms).empty());
  EXPECT_EQ(vessel.AssignmentCount(), 0u);
  ASSERT_TRUE(proctor_->Assign("v1", "new", PoseOf(0, 0, 0, 1), {}, 1.0));
  ASSERT_TRUE(proctor_->WaitHelm("v1", "new", 0).has_value()) << "pending tick not answered";
  ASSERT_TRUE(proctor_->Announce("new", 1, 2, msg::SESSION_STATE_FINISHED));
  EXPECT_TRUE(run.Result().ok());
  std::lock_guard<std::mutex> lock(vessel.mu);
  ASSERT_EQ(vessel.assignments.size(), 1u);
  EXPECT_EQ(vessel.assignments[0].scenario_id, "new");
}

TEST_F(Loopback, UnansweredTickSendsNothingAndTheNextIsAnswered) {
  ASSERT_NO_FATAL_FAILURE(Start("skip"));
  Recorder vessel;
  vessel.order = [](const TickInput& in) -> std::optional<HelmOrder> {
    if (in.tick == 0) return std::nullopt;
    return HelmOrder{45.0, 2.0};
  };
  RunningClient run(client_.get(), &vessel);
  ASSERT_NO_FATAL_FAILURE(BeginScenario("a", 0, 1));
  ASSERT_TRUE(proctor_->Perceive("v1", "a", 0, OwnState("v1", 0, 0, 0, 1), {}));
  EXPECT_FALSE(proctor_->WaitHelm("v1", "a", 0, 500ms).has_value());
  ASSERT_TRUE(proctor_->Perceive("v1", "a", 1, OwnState("v1", 0, 0, 0, 1), {}));
  const std::optional<msg::HelmCommand> c = proctor_->WaitHelm("v1", "a", 1);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->desired_heading_deg(), 45.0);
  ASSERT_TRUE(proctor_->Announce("a", 0, 1, msg::SESSION_STATE_FINISHED));
  EXPECT_TRUE(run.Result().ok());
}

TEST_F(Loopback, ThrowingHandlerEndsRunWithInternal) {
  ASSERT_NO_FATAL_FAILURE(Start("throw"));
  Recorder vessel;
  vessel.order = [](const TickInput&) -> std::optional<HelmOrder> {
    throw std::runtime_error("autonomy crashed");
  };
  RunningClient run(client_.get(), &vessel);
  ASSERT_NO_FATAL_FAILURE(BeginScenario("a", 0, 1));
  ASSERT_TRUE(proctor_->Perceive("v1", "a", 7, OwnState("v1", 0, 0, 0, 1), {}));
  const Status st = run.Result();
  EXPECT_EQ(st.code(), StatusCode::kInternal);
  EXPECT_EQ(st.message(), "[roadtest.sdk.106] session '" + session_ +
                              "': Handler::OnTick threw for tick 7 of scenario 'a': "
                              "autonomy crashed");
}

TEST_F(Loopback, InvalidOrderEndsRunWithInvalidArgument) {
  ASSERT_NO_FATAL_FAILURE(Start("nan"));
  Recorder vessel;
  vessel.order = [](const TickInput&) -> std::optional<HelmOrder> {
    return HelmOrder{10.0, std::nan("")};
  };
  RunningClient run(client_.get(), &vessel);
  ASSERT_NO_FATAL_FAILURE(BeginScenario("a", 0, 1));
  ASSERT_TRUE(proctor_->Perceive("v1", "a", 0, OwnState("v1", 0, 0, 0, 1), {}));
  const Status st = run.Result();
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(st.message(),
            "[roadtest.sdk.107] Handler::OnTick for tick 0 of scenario 'a' returned "
            "desired_speed_mps = nan, which must be finite and >= 0");
  EXPECT_TRUE(proctor_->HelmsDuring(100ms).empty());
}

// Rule 7: the handler's whole picture every tick; only changes go out, each
// stamped with the tick it answers, before the tick's helm command.
TEST_F(Loopback, RiskAssessmentsAreSentWhenTheyChange) {
  ASSERT_NO_FATAL_FAILURE(Start("assess"));
  Recorder vessel;
  vessel.assess = [](const TickInput& in) {
    // c1: no risk at ticks 0-1, risk as give-way from tick 2; c2: stand-on throughout.
    return std::vector<RiskAssessment>{
        {.contact_id = "c1",
         .risk_of_collision = in.tick >= 2,
         .role = in.tick >= 2 ? AssessedRole::kGiveWay : AssessedRole::kNone},
        {.contact_id = "c2", .risk_of_collision = true, .role = AssessedRole::kStandOn}};
  };
  RunningClient run(client_.get(), &vessel);
  ASSERT_NO_FATAL_FAILURE(BeginScenario("a", 0, 1));
  for (uint64_t k = 0; k < 4; ++k) {
    ASSERT_TRUE(proctor_->Perceive("v1", "a", k, OwnState("v1", 0, 0, 0, 1), {}));
    ASSERT_TRUE(proctor_->WaitHelm("v1", "a", k).has_value()) << k;
  }
  std::vector<msg::RiskAssessment> got = proctor_->AssessmentsDuring(300ms);
  // A keyed reader hands samples out instance by instance: order by contact, then tick.
  std::stable_sort(got.begin(), got.end(), [](const auto& a, const auto& b) {
    return std::pair(a.contact_id(), a.tick()) < std::pair(b.contact_id(), b.tick());
  });
  // Tick 0: c1 none, c2 stand-on; tick 2: c1 give-way. Ticks 1 and 3 change nothing.
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].contact_id(), "c1");
  EXPECT_EQ(got[0].tick(), 0u);
  EXPECT_FALSE(got[0].risk_of_collision());
  EXPECT_EQ(got[1].contact_id(), "c1");
  EXPECT_EQ(got[1].tick(), 2u);
  EXPECT_TRUE(got[1].risk_of_collision());
  EXPECT_EQ(got[1].role(), msg::ASSESSED_ROLE_GIVE_WAY);
  EXPECT_EQ(got[1].observer_id(), "v1");
  EXPECT_EQ(got[1].scenario_id(), "a");
  EXPECT_EQ(got[2].contact_id(), "c2");
  EXPECT_EQ(got[2].tick(), 0u);
  EXPECT_EQ(got[2].role(), msg::ASSESSED_ROLE_STAND_ON);
  ASSERT_TRUE(proctor_->Announce("a", 0, 1, msg::SESSION_STATE_FINISHED));
  EXPECT_TRUE(run.Result().ok());
}

// More contacts than vessels in a session (kMaxVessels = 64): a vessel may
// report on its own tracker's ids; a review found the 65th write failing.
TEST_F(Loopback, ARiskAssessmentOfEveryOneOfAHundredContactsGoesOut) {
  ASSERT_NO_FATAL_FAILURE(Start("assess-many"));
  Recorder vessel;
  vessel.assess = [](const TickInput&) {
    std::vector<RiskAssessment> all;
    for (int i = 0; i < 100; ++i)
      all.push_back({.contact_id = "t" + std::to_string(i), .risk_of_collision = true});
    return all;
  };
  RunningClient run(client_.get(), &vessel);
  ASSERT_NO_FATAL_FAILURE(BeginScenario("a", 0, 1));
  ASSERT_TRUE(proctor_->Perceive("v1", "a", 0, OwnState("v1", 0, 0, 0, 1), {}));
  ASSERT_TRUE(proctor_->WaitHelm("v1", "a", 0).has_value());
  EXPECT_EQ(proctor_->AssessmentsDuring(300ms).size(), 100u);
  ASSERT_TRUE(proctor_->Announce("a", 0, 1, msg::SESSION_STATE_FINISHED));
  EXPECT_TRUE(run.Result().ok());
}

TEST_F(Loopback, InvalidRiskAssessmentEndsRunWithInvalidArgument) {
  ASSERT_NO_FATAL_FAILURE(Start("assess-bad"));
  Recorder vessel;
  vessel.assess = [](const TickInput&) {
    return std::vector<RiskAssessment>{{.contact_id = "c 1", .risk_of_collision = true}};
  };
  RunningClient run(client_.get(), &vessel);
  ASSERT_NO_FATAL_FAILURE(BeginScenario("a", 0, 1));
  ASSERT_TRUE(proctor_->Perceive("v1", "a", 3, OwnState("v1", 0, 0, 0, 1), {}));
  const Status st = run.Result();
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(st.message(),
            "[roadtest.sdk.107] Handler::OnRiskAssessment for tick 3 of scenario 'a' returned "
            "contact_id = 'c 1', which must be 1..64 characters of [A-Za-z0-9._-]");
  // Nothing is published for that tick: neither the assessment nor the order.
  EXPECT_TRUE(proctor_->AssessmentsDuring(100ms).empty());
  EXPECT_TRUE(proctor_->HelmsDuring(100ms).empty());
}

TEST_F(Loopback, SelfReportedAssignmentNeedsOnSelfReportedTick) {
  ASSERT_NO_FATAL_FAILURE(Start("noself"));
  Recorder vessel;  // helm commands only
  RunningClient run(client_.get(), &vessel);
  ASSERT_NO_FATAL_FAILURE(BeginScenario("a", 0, 1, msg::TRUTH_MODE_SELF_REPORTED));
  ASSERT_TRUE(proctor_->Perceive("v1", "a", 0, OwnState("v1", 0, 0, 0, 1), {}));
  const Status st = run.Result();
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(st.message(), "[roadtest.sdk.107] session '" + session_ +
                              "': tick 0 of scenario 'a' is self-reported "
                              "(TRUTH_MODE_SELF_REPORTED) but the Handler does not override "
                              "OnSelfReportedTick");
}

TEST_F(Loopback, ProctorGoingAwayEndsRunWithUnavailable) {
  ASSERT_NO_FATAL_FAILURE(Start("gone"));
  Recorder vessel;
  RunningClient run(client_.get(), &vessel);
  ASSERT_NO_FATAL_FAILURE(BeginScenario("a", 0, 1));
  ASSERT_TRUE(roadtest::testing::WaitUntil([&] { return vessel.AssignmentCount() == 1; }));
  proctor_.reset();  // the proctor's participant leaves the domain
  const Status st = run.Result();
  EXPECT_EQ(st.code(), StatusCode::kUnavailable);
  EXPECT_EQ(st.message(), "[roadtest.sdk.105] session '" + session_ +
                              "': the proctor went away during scenario 'a' before the "
                              "session finished");
}

TEST(Client, InvalidSessionIsAStatusNotAnException) {
  std::unique_ptr<VesselClient> client;
  const Status st = VesselClient::Create(Identity("s*"), Options(), &client);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(st.message(),
            "[roadtest.dds.101] session_id = 's*' must be 1..64 characters of [A-Za-z0-9._-]");
  EXPECT_EQ(client, nullptr);
}

// `roadtest run` hands the session over in ROADTEST_SESSION; an identity
// without one takes it (issue 14: a bare `--vessel ./bin` joins).
TEST(Client, EmptySessionIsTakenFromRoadtestSession) {
  const char* saved = std::getenv("ROADTEST_SESSION");
  const std::string restore = saved ? saved : "";
  ::unsetenv("ROADTEST_SESSION");
  std::unique_ptr<VesselClient> client;
  Status st = VesselClient::Create(Identity(""), Options(), &client);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(st.message(),
            "[roadtest.sdk.101] VesselIdentity.session is empty and ROADTEST_SESSION is not set: "
            "give the proctor's session id (roadtest run sets ROADTEST_SESSION for the vessel it "
            "starts)");
  EXPECT_EQ(client, nullptr);
  const std::string session = PrivateSession("from-env");
  ::setenv("ROADTEST_SESSION", session.c_str(), 1);
  st = VesselClient::Create(Identity(""), Options(), &client);
  ASSERT_TRUE(st.ok()) << st.ToString();
  EXPECT_EQ(client->identity().session, session);
  // A bad value names the variable's value as any session id would be.
  ::setenv("ROADTEST_SESSION", "s*", 1);
  client.reset();
  st = VesselClient::Create(Identity(""), Options(), &client);
  EXPECT_EQ(st.message(),
            "[roadtest.dds.101] session_id = 's*' must be 1..64 characters of [A-Za-z0-9._-]");
  if (saved) {
    ::setenv("ROADTEST_SESSION", restore.c_str(), 1);
  } else {
    ::unsetenv("ROADTEST_SESSION");
  }
}

TEST(Client, NoProctorIsDeadlineExceeded) {
  roadtest::testing::IntraprocessOff();
  const std::string session = PrivateSession("nobody");
  std::unique_ptr<VesselClient> client;
  ASSERT_TRUE(VesselClient::Create(Identity(session), Options(0.3), &client).ok());
  Recorder vessel;
  const auto t0 = std::chrono::steady_clock::now();
  RunningClient run(client.get(), &vessel);
  const Status st = run.Result(5s);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 3s);
  EXPECT_EQ(st.code(), StatusCode::kDeadlineExceeded);
  EXPECT_EQ(st.message(), "[roadtest.sdk.104] session '" + session +
                              "': no SessionAnnounce within join_timeout_s = 0.3 s on domain " +
                              std::to_string(TestDomain()) +
                              " (network loopback); is the proctor running this session on this "
                              "domain?");
}

TEST(Client, StopEndsRunPromptlyAndRunIsOncePerClient) {
  roadtest::testing::IntraprocessOff();
  const std::string session = PrivateSession("stop");
  std::unique_ptr<VesselClient> client;
  ASSERT_TRUE(VesselClient::Create(Identity(session), Options(), &client).ok());
  Recorder vessel;
  RunningClient run(client.get(), &vessel);
  std::this_thread::sleep_for(100ms);
  client->Stop();
  ASSERT_TRUE(run.Finished(2s)) << "Run() still running 2 s after Stop()";
  const Status st = run.Result();
  EXPECT_EQ(st.code(), StatusCode::kCancelled);
  EXPECT_EQ(st.message(),
            "[roadtest.sdk.110] session '" + session + "': stopped by VesselClient::Stop()");
  const Status again = client->Run(vessel);
  EXPECT_EQ(again.code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(again.message(), "[roadtest.sdk.109] session '" + session +
                                 "': VesselClient::Run() was already called; a client plays "
                                 "one session");
}

TEST(Client, StopBeforeRunMakesRunReturnAtOnce) {
  roadtest::testing::IntraprocessOff();
  std::unique_ptr<VesselClient> client;
  ASSERT_TRUE(VesselClient::Create(Identity(PrivateSession("early")), Options(), &client).ok());
  EXPECT_EQ(client->domain_id(), TestDomain());
  EXPECT_EQ(client->identity().vessel_id, "v1");
  client->Stop();
  Recorder vessel;
  EXPECT_EQ(client->Run(vessel).code(), StatusCode::kCancelled);
}

}  // namespace
}  // namespace roadtest::vessel_sdk
