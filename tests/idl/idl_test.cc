// Confirms roadtest's DDS data model and its one QoS place (idl/topics.h):
//   * types are registered under ROS 2's mangled names and topics carry the
//     "rt/" prefix;
//   * every sample type round-trips through CDR with every field intact, and
//     keys are exactly the @key members of roadtest.idl;
//   * session ids are validated before they become partitions;
//   * over the loopback-only UDP transport (LoopbackParticipantQos), with
//     intraprocess delivery off so samples really cross the transport, every
//     topic's writer and reader match and carry a sample, a VesselState
//     written in partition roadtest/s1 reaches the s1 reader and never the s2
//     reader, TRANSIENT_LOCAL serves a late joiner, and keyed KEEP_LAST 1
//     keeps one sample per vessel;
//   * idl::Participant (the bundle every service uses) puts its endpoints in
//     its session's partition, creates each topic once, and names what it
//     could not create;
//   * idl/state.h converts msg::VesselState to evaluator::State and back.
//
// Every wait is bounded (kTimeout, 5 s). The domain id comes from
// ROADTEST_DOMAIN when set, else 1 + pid % 100 (ids above ~101 put the well-known ports in the
// ephemeral range), so concurrent test processes rarely share a domain; assertions check sample
// contents (each sample's session_id equals its partition's session), so a process sharing the
// domain cannot make a test pass or fail.
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "idl/participant.h"
#include "idl/roadtest.h"
#include "idl/state.h"
#include "idl/topics.h"

namespace roadtest::idl {
namespace {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::types::ReturnCode_t;

constexpr std::chrono::milliseconds kTimeout{5000};

// ------------------------------------------------------------ samples
// One sample per topic with a distinct, non-default value in every field.

msg::SessionAnnounce MakeAnnounce(const std::string& session) {
  msg::SessionAnnounce s;
  s.session_id(session);
  s.scenario_id("crossing-45");
  s.scenario_index(2);
  s.scenario_count(7);
  s.state(msg::SESSION_STATE_RUNNING);
  s.clock_mode(msg::CLOCK_MODE_REAL_TIME);
  s.tick_period_s(0.25);
  s.time_limit_s(1800.0);
  return s;
}

msg::Join MakeJoin(const std::string& session) {
  msg::Join s;
  s.session_id(session);
  s.vessel_id("usv-7");
  s.vendor("Acme Marine");
  s.vessel_name("Sea Trial 7");
  s.software_version("3.1.4-rc2");
  s.vessel_type("usv");
  s.length_m(12.5);
  s.max_speed_mps(9.75);
  s.max_turn_rate_dps(6.5);
  s.control_mode(msg::CONTROL_MODE_SELF_REPORTED);
  return s;
}

msg::Assignment MakeAssignment(const std::string& session) {
  msg::Assignment s;
  s.session_id(session);
  s.scenario_id("crossing-45");
  s.vessel_id("usv-7");
  msg::Pose start;
  start.x_m(-1200.5);
  start.y_m(300.25);
  start.heading_deg(45.0);
  start.speed_mps(5.5);
  s.start_pose(start);
  msg::Route route;
  // 500 waypoints: more than the 100 elements fastddsgen sizes an unbounded
  // sequence for, so this also confirms that such samples still travel.
  for (int i = 0; i < 500; ++i) {
    msg::Waypoint w;
    w.x_m(10.0 * i);
    w.y_m(-5.0 * i + 0.5);
    route.waypoints().push_back(w);
  }
  route.cruise_speed_mps(6.0);
  s.mission(route);
  s.truth_mode(msg::TRUTH_MODE_SELF_REPORTED);
  return s;
}

msg::ClockTick MakeTick(const std::string& session) {
  msg::ClockTick s;
  s.session_id(session);
  s.scenario_id("crossing-45");
  s.tick(123456789012ULL);  // > 2^32: the field is 64-bit
  s.t_s(30864197253.0);
  return s;
}

msg::VesselState MakeState(const std::string& session, const std::string& vessel) {
  msg::VesselState s;
  s.session_id(session);
  s.scenario_id("crossing-45");
  s.vessel_id(vessel);
  s.tick(42);
  s.t_s(10.5);
  s.x_m(-350.125);
  s.y_m(1852.0);
  s.heading_deg(359.5);
  s.speed_mps(4.25);
  s.cog_deg(2.75);
  s.sog_mps(4.5);
  s.vessel_type("usv");
  s.length_m(12.5);
  return s;
}

msg::HelmCommand MakeHelm(const std::string& session) {
  msg::HelmCommand s;
  s.session_id(session);
  s.scenario_id("crossing-45");
  s.vessel_id("usv-7");
  s.tick(43);
  s.desired_heading_deg(75.5);
  s.desired_speed_mps(3.0);
  return s;
}

msg::ContactReport MakeContact(const std::string& session, const std::string& observer,
                               const std::string& contact) {
  msg::ContactReport s;
  s.session_id(session);
  s.scenario_id("crossing-45");
  s.observer_id(observer);
  s.contact_id(contact);
  s.tick(44);
  s.t_s(11.0);
  s.x_m(900.5);
  s.y_m(-120.0);
  s.heading_deg(270.0);
  s.speed_mps(7.5);
  s.range_m(1501.25);
  s.true_bearing_deg(101.5);
  return s;
}

msg::EvaluatorAlert MakeAlert(const std::string& session) {
  msg::EvaluatorAlert s;
  s.session_id(session);
  s.scenario_id("crossing-45");
  s.vessel_id("usv-7");
  s.contact_id("target-1");
  s.kind(msg::ALERT_KIND_NEAR_MISS);
  s.t_s(612.5);
  s.value(45.5);
  // Longer than the 255 characters fastddsgen sizes an unbounded string for.
  s.message("range " + std::string(1000, 'x'));
  return s;
}

msg::EncounterResult MakeResult(const std::string& session) {
  msg::EncounterResult s;
  s.session_id(session);
  s.scenario_id("crossing-45");
  s.vessel_id("usv-7");
  s.contact_id("target-1");
  s.rule("15");
  s.t_cpa_s(640.25);
  s.r_cpa_m(812.5);
  s.safety_pct(93.5);
  s.compliance_pct(71.25);
  s.summary("gave way to starboard in time; turn 35 deg was apparent");
  return s;
}

// Serializes `in` with the type support of `topic` and deserializes it again.
template <typename T>
T RoundTrip(Topic topic, const T& in) {
  fdds::TypeSupport type = MakeTypeSupport(topic);
  T copy = in;  // serialize() takes a non-const pointer
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type->getSerializedSizeProvider(&copy)());
  EXPECT_TRUE(type->serialize(&copy, &payload));
  T out;
  EXPECT_TRUE(type->deserialize(&payload, &out));
  return out;
}

// The instance handle the type support computes for `sample`.
template <typename T>
eprosima::fastrtps::rtps::InstanceHandle_t KeyOf(Topic topic, const T& sample) {
  fdds::TypeSupport type = MakeTypeSupport(topic);
  T copy = sample;
  eprosima::fastrtps::rtps::InstanceHandle_t handle;
  EXPECT_TRUE(type->getKey(&copy, &handle, false));
  return handle;
}

// ------------------------------------------------------- names and CDR

TEST(Names, TypesUseRos2ManglingAndTopicsTheRtPrefix) {
  struct Case {
    Topic topic;
    const char* type_name;
    const char* topic_name;
  };
  const Case cases[] = {
      {Topic::kSessionAnnounce, "roadtest::msg::dds_::SessionAnnounce_",
       "rt/roadtest/session_announce"},
      {Topic::kJoin, "roadtest::msg::dds_::Join_", "rt/roadtest/join"},
      {Topic::kAssignment, "roadtest::msg::dds_::Assignment_", "rt/roadtest/assignment"},
      {Topic::kClockTick, "roadtest::msg::dds_::ClockTick_", "rt/roadtest/clock_tick"},
      {Topic::kVesselState, "roadtest::msg::dds_::VesselState_", "rt/roadtest/vessel_state"},
      {Topic::kHelmCommand, "roadtest::msg::dds_::HelmCommand_", "rt/roadtest/helm_command"},
      {Topic::kContactReport, "roadtest::msg::dds_::ContactReport_", "rt/roadtest/contact_report"},
      {Topic::kEvaluatorAlert, "roadtest::msg::dds_::EvaluatorAlert_",
       "rt/roadtest/evaluator_alert"},
      {Topic::kEncounterResult, "roadtest::msg::dds_::EncounterResult_",
       "rt/roadtest/encounter_result"},
      {Topic::kPerception, "roadtest::msg::dds_::Perception_", "rt/roadtest/perception"},
      {Topic::kTruthFrame, "roadtest::msg::dds_::TruthFrame_", "rt/roadtest/truth_frame"},
      {Topic::kRiskAssessment, "roadtest::msg::dds_::RiskAssessment_",
       "rt/roadtest/risk_assessment"},
  };
  ASSERT_EQ(std::size(cases), kAllTopics.size());
  for (std::size_t i = 0; i < kAllTopics.size(); ++i) {
    SCOPED_TRACE(cases[i].topic_name);
    EXPECT_EQ(kAllTopics[i], cases[i].topic);
    EXPECT_EQ(MakeTypeSupport(cases[i].topic).get_type_name(), cases[i].type_name);
    EXPECT_EQ(TopicName(cases[i].topic), cases[i].topic_name);
  }
  static_assert(TopicOf<msg::VesselState>::value == Topic::kVesselState);
  static_assert(TopicOf<msg::ContactReport>::value == Topic::kContactReport);
}

TEST(Cdr, EverySampleTypeRoundTripsEveryField) {
  EXPECT_EQ(RoundTrip(Topic::kSessionAnnounce, MakeAnnounce("s1")), MakeAnnounce("s1"));
  EXPECT_EQ(RoundTrip(Topic::kJoin, MakeJoin("s1")), MakeJoin("s1"));
  EXPECT_EQ(RoundTrip(Topic::kAssignment, MakeAssignment("s1")), MakeAssignment("s1"));
  EXPECT_EQ(RoundTrip(Topic::kClockTick, MakeTick("s1")), MakeTick("s1"));
  EXPECT_EQ(RoundTrip(Topic::kVesselState, MakeState("s1", "v1")), MakeState("s1", "v1"));
  EXPECT_EQ(RoundTrip(Topic::kHelmCommand, MakeHelm("s1")), MakeHelm("s1"));
  EXPECT_EQ(RoundTrip(Topic::kContactReport, MakeContact("s1", "v1", "v2")),
            MakeContact("s1", "v1", "v2"));
  EXPECT_EQ(RoundTrip(Topic::kEvaluatorAlert, MakeAlert("s1")), MakeAlert("s1"));
  EXPECT_EQ(RoundTrip(Topic::kEncounterResult, MakeResult("s1")), MakeResult("s1"));
}

TEST(Keys, KeyedTopicsAreExactlyThoseOfTheIdl) {
  const std::set<Topic> keyed = {Topic::kJoin,          Topic::kAssignment,    Topic::kVesselState,
                                 Topic::kHelmCommand,   Topic::kContactReport, Topic::kPerception,
                                 Topic::kRiskAssessment};
  for (Topic t : kAllTopics) {
    SCOPED_TRACE(std::string(TopicName(t)));
    EXPECT_EQ(MakeTypeSupport(t)->m_isGetKeyDefined, keyed.count(t) == 1);
  }
}

TEST(Keys, VesselStateInstanceIsTheVesselId) {
  msg::VesselState later = MakeState("s1", "v1");
  later.tick(99);
  later.x_m(0.0);
  EXPECT_EQ(KeyOf(Topic::kVesselState, MakeState("s1", "v1")), KeyOf(Topic::kVesselState, later));
  EXPECT_NE(KeyOf(Topic::kVesselState, MakeState("s1", "v1")),
            KeyOf(Topic::kVesselState, MakeState("s1", "v2")));
}

TEST(Keys, ContactReportInstanceIsTheOrderedPair) {
  const auto key = [](const char* observer, const char* contact) {
    return KeyOf(Topic::kContactReport, MakeContact("s1", observer, contact));
  };
  msg::ContactReport later = MakeContact("s1", "v1", "v2");
  later.tick(1000);
  EXPECT_EQ(key("v1", "v2"), KeyOf(Topic::kContactReport, later));
  EXPECT_NE(key("v1", "v2"), key("v2", "v1"));  // each observer has its own picture
  EXPECT_NE(key("ab", "c"), key("a", "bc"));    // strings are length-prefixed in the key
}

// ---------------------------------------------------------- partitions

TEST(Partition, IsRoadtestSlashSession) {
  EXPECT_EQ(PartitionFor("s1"), "roadtest/s1");
  EXPECT_EQ(PartitionFor("2024-06-01_acme.v3"), "roadtest/2024-06-01_acme.v3");
  EXPECT_EQ(PartitionFor(std::string(64, 'a')), "roadtest/" + std::string(64, 'a'));
  const fdds::PublisherQos pub = SessionPublisherQos("s1");
  EXPECT_EQ(pub.partition().names(), std::vector<std::string>{"roadtest/s1"});
  const fdds::SubscriberQos sub = SessionSubscriberQos("s2");
  EXPECT_EQ(sub.partition().names(), std::vector<std::string>{"roadtest/s2"});
}

TEST(Partition, RejectsIdsThatAreEmptyTooLongOrWildcards) {
  // '*', '?', '[' would make Fast DDS match other sessions' partitions.
  const std::string bad[] = {"", std::string(65, 'a'), "s*", "s?", "[s]", "a/b", "a b", "s\\1"};
  for (const std::string& id : bad) {
    SCOPED_TRACE(id);
    EXPECT_FALSE(IsValidId(id));
    try {
      PartitionFor(id);
      ADD_FAILURE() << "no error for '" << id << "'";
    } catch (const common::Error& e) {
      EXPECT_EQ(e.id(), "roadtest.dds.101");
      EXPECT_EQ(std::string(e.what()), "[roadtest.dds.101] session_id = '" + id +
                                           "' must be 1..64 characters of [A-Za-z0-9._-]");
    }
  }
  EXPECT_THROW(SessionPublisherQos("s*"), common::Error);
  EXPECT_THROW(SessionSubscriberQos(""), common::Error);
}

TEST(Qos, ReaderRequestsWhatWriterOffersAndLimitsAreConsistent) {
  for (Topic t : kAllTopics) {
    SCOPED_TRACE(std::string(TopicName(t)));
    const fdds::DataWriterQos w = WriterQos(t);
    const fdds::DataReaderQos r = ReaderQos(t);
    EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(r.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(w.durability().kind, r.durability().kind);
    EXPECT_EQ(w.history().kind, r.history().kind);
    const fdds::ResourceLimitsQosPolicy& l = w.resource_limits();
    EXPECT_GE(l.max_samples, l.max_instances * l.max_samples_per_instance);
    if (w.history().kind == fdds::KEEP_LAST_HISTORY_QOS) {
      EXPECT_LE(w.history().depth, l.max_samples_per_instance);
    }
    const bool keyed = MakeTypeSupport(t)->m_isGetKeyDefined;
    EXPECT_EQ(l.max_instances > 1, keyed);
  }
}

// The writers of the topics sent every tick with KEEP_LAST send no heartbeat
// with each sample (which would make the reader answer with an ACKNACK each
// tick) and a periodic one every 50 ms instead of Fast DDS's 3 s; the others
// keep Fast DDS's defaults (piggyback on, 3 s).
TEST(Qos, PerTickKeepLastWritersHeartbeatEvery50msAndNoWriterWakesPerSample) {
  for (Topic t : kAllTopics) {
    SCOPED_TRACE(std::string(TopicName(t)));
    const fdds::DataWriterQos w = WriterQos(t);
    const bool per_tick = t == Topic::kPerception || t == Topic::kHelmCommand ||
                          t == Topic::kVesselState || t == Topic::kClockTick ||
                          t == Topic::kContactReport || t == Topic::kRiskAssessment;
    EXPECT_EQ(w.reliable_writer_qos().disable_heartbeat_piggyback, per_tick);
    const eprosima::fastrtps::Duration_t period = w.reliable_writer_qos().times.heartbeatPeriod;
    EXPECT_EQ(period.seconds, per_tick ? 0 : 3);
    EXPECT_EQ(period.nanosec, per_tick ? 50'000'000u : 0u);
    if (per_tick) {
      EXPECT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
    }
    // Every writer: NACKs for a sample just sent are ignored for 5 ms, not
    // Fast DDS's 0 (which woke the event thread for each sample).
    const eprosima::fastrtps::Duration_t nack =
        w.reliable_writer_qos().times.nackSupressionDuration;
    EXPECT_EQ(nack.seconds, 0);
    EXPECT_EQ(nack.nanosec, 5'000'000u);
  }
}

// ----------------------------------------------------------- loopback

int DomainId() {
  if (const char* env = std::getenv("ROADTEST_DOMAIN")) {
    int id = -1;
    const std::string_view s(env);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), id);
    // 232 is the largest domain id whose UDP ports fit in 16 bits.
    if (ec == std::errc() && end == s.data() + s.size() && id >= 0 && id <= 232) return id;
    ADD_FAILURE() << "ROADTEST_DOMAIN = '" << s << "' must be an integer in [0, 232]";
  }
  return 1 + static_cast<int>(getpid() % 100);
}

struct ParticipantDeleter {
  void operator()(fdds::DomainParticipant* p) const {
    p->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(p);
  }
};
using ParticipantPtr = std::unique_ptr<fdds::DomainParticipant, ParticipantDeleter>;

// Polls `done` until it holds or kTimeout passes.
template <typename Pred>
bool WaitUntil(Pred done) {
  const auto deadline = Clock::now() + kTimeout;
  while (!done()) {
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

bool Matched(fdds::DataWriter* w) {
  fdds::PublicationMatchedStatus st;
  return w->get_publication_matched_status(st) == ReturnCode_t::RETCODE_OK && st.current_count > 0;
}
bool Matched(fdds::DataReader* r) {
  fdds::SubscriptionMatchedStatus st;
  return r->get_subscription_matched_status(st) == ReturnCode_t::RETCODE_OK && st.current_count > 0;
}

// Takes every valid sample `r` receives for `window`.
template <typename T>
std::vector<T> TakeFor(fdds::DataReader* r, std::chrono::milliseconds window) {
  std::vector<T> out;
  const auto deadline = Clock::now() + window;
  while (Clock::now() < deadline) {
    r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 20'000'000));
    T data;
    fdds::SampleInfo info;
    while (r->take_next_sample(&data, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) out.push_back(data);
    }
  }
  return out;
}

// Takes samples until one satisfies `want` (returned) or kTimeout passes.
template <typename T, typename Pred>
std::optional<T> TakeUntil(fdds::DataReader* r, Pred want) {
  const auto deadline = Clock::now() + kTimeout;
  while (Clock::now() < deadline) {
    r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 20'000'000));
    T data;
    fdds::SampleInfo info;
    while (r->take_next_sample(&data, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && want(data)) return data;
    }
  }
  return std::nullopt;
}

// A session id private to this process ("late-12345"), for tests whose
// assertions a process sharing the domain could otherwise disturb.
std::string Private(const std::string& base) { return base + "-" + std::to_string(getpid()); }

// Two participants on one domain over LoopbackParticipantQos: `pub_` writes,
// `sub_` reads. Intraprocess delivery is off so that samples between them go
// through the UDP transport, as between two processes.
class Loopback : public ::testing::Test {
 protected:
  void SetUp() override {
    eprosima::fastrtps::LibrarySettingsAttributes settings;
    settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    const int domain = DomainId();
    pub_.reset(factory->create_participant(domain, PubQos()));
    sub_.reset(factory->create_participant(domain, SubQos()));
    ASSERT_NE(pub_, nullptr) << "domain " << domain;
    ASSERT_NE(sub_, nullptr) << "domain " << domain;
  }

  virtual fdds::DomainParticipantQos PubQos() const {
    return LoopbackParticipantQos("idl_test_pub");
  }
  virtual fdds::DomainParticipantQos SubQos() const {
    return LoopbackParticipantQos("idl_test_sub");
  }

  // The topic of `t` in participant `p`, registering its type on first use.
  static fdds::Topic* TopicIn(fdds::DomainParticipant* p, Topic t) {
    const std::string name(TopicName(t));
    if (fdds::TopicDescription* d = p->lookup_topicdescription(name)) {
      return dynamic_cast<fdds::Topic*>(d);
    }
    fdds::TypeSupport type = MakeTypeSupport(t);
    if (type.register_type(p) != ReturnCode_t::RETCODE_OK) return nullptr;
    return p->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  }

  fdds::DataWriter* Writer(Topic t, const std::string& session) {
    fdds::Topic* topic = TopicIn(pub_.get(), t);
    fdds::Publisher* pub = pub_->create_publisher(SessionPublisherQos(session));
    return topic && pub ? pub->create_datawriter(topic, WriterQos(t)) : nullptr;
  }

  fdds::DataReader* Reader(Topic t, const std::string& session) {
    fdds::Topic* topic = TopicIn(sub_.get(), t);
    fdds::Subscriber* sub = sub_->create_subscriber(SessionSubscriberQos(session));
    return topic && sub ? sub->create_datareader(topic, ReaderQos(t)) : nullptr;
  }

  // Writes `sample` on `t` in `session` and expects it back intact.
  template <typename T>
  void ExpectCarried(Topic t, const std::string& session, const T& sample) {
    SCOPED_TRACE(std::string(TopicName(t)));
    fdds::DataWriter* w = Writer(t, session);
    fdds::DataReader* r = Reader(t, session);
    ASSERT_NE(w, nullptr) << "writer QoS rejected";
    ASSERT_NE(r, nullptr) << "reader QoS rejected";
    ASSERT_TRUE(WaitUntil([&] { return Matched(w) && Matched(r); })) << "no match in 5 s";
    T copy = sample;
    ASSERT_TRUE(w->write(&copy));
    const std::optional<T> got = TakeUntil<T>(r, [&](const T& s) { return s == sample; });
    EXPECT_TRUE(got.has_value()) << "sample not received intact in 5 s";
  }

  ParticipantPtr pub_;
  ParticipantPtr sub_;
};

TEST_F(Loopback, EveryTopicMatchesAndCarriesItsSample) {
  const std::string c = Private("carry");
  ExpectCarried(Topic::kSessionAnnounce, c, MakeAnnounce(c));
  ExpectCarried(Topic::kJoin, c, MakeJoin(c));
  ExpectCarried(Topic::kAssignment, c, MakeAssignment(c));
  ExpectCarried(Topic::kClockTick, c, MakeTick(c));
  ExpectCarried(Topic::kVesselState, c, MakeState(c, "v1"));
  ExpectCarried(Topic::kHelmCommand, c, MakeHelm(c));
  ExpectCarried(Topic::kContactReport, c, MakeContact(c, "v1", "v2"));
  ExpectCarried(Topic::kEvaluatorAlert, c, MakeAlert(c));
  ExpectCarried(Topic::kEncounterResult, c, MakeResult(c));
}

// Both participants over SharedMemoryParticipantQos (--network shm): the
// samples of a road test go through /dev/shm, discovery over UDP 127.0.0.1.
class SharedMemory : public Loopback {
 protected:
  fdds::DomainParticipantQos PubQos() const override {
    return SharedMemoryParticipantQos("idl_test_shm_pub");
  }
  fdds::DomainParticipantQos SubQos() const override {
    return SharedMemoryParticipantQos("idl_test_shm_sub");
  }
};

TEST_F(SharedMemory, TheLockStepTopicsCarryTheirSamples) {
  const std::string c = Private("shm");
  ExpectCarried(Topic::kSessionAnnounce, c, MakeAnnounce(c));
  ExpectCarried(Topic::kVesselState, c, MakeState(c, "v1"));
  ExpectCarried(Topic::kHelmCommand, c, MakeHelm(c));
}

// A proctor on shm and a vessel left on the default loopback still meet: the
// shm participant also announces UDP 127.0.0.1, which the other one uses.
class SharedMemoryToLoopback : public Loopback {
 protected:
  fdds::DomainParticipantQos PubQos() const override {
    return SharedMemoryParticipantQos("idl_test_shm_pub");
  }
};

TEST_F(SharedMemoryToLoopback, SamplesCrossOverUdp) {
  const std::string c = Private("shm-udp");
  ExpectCarried(Topic::kVesselState, c, MakeState(c, "v1"));
  ExpectCarried(Topic::kHelmCommand, c, MakeHelm(c));
}

TEST_F(Loopback, VesselStateReachesOnlyReadersOfItsSession) {
  fdds::DataWriter* w1 = Writer(Topic::kVesselState, "s1");
  fdds::DataWriter* w2 = Writer(Topic::kVesselState, "s2");
  fdds::DataReader* r1 = Reader(Topic::kVesselState, "s1");
  fdds::DataReader* r2 = Reader(Topic::kVesselState, "s2");
  ASSERT_TRUE(w1 && w2 && r1 && r2);
  // Each reader matches the writer of its own session; w2 and r2 are the
  // control that shows r2 works, so r2 not receiving s1's sample means
  // something.
  ASSERT_TRUE(WaitUntil([&] { return Matched(w1) && Matched(w2) && Matched(r1) && Matched(r2); }));

  msg::VesselState s1 = MakeState("s1", "v1");
  msg::VesselState s2 = MakeState("s2", "v1");
  s2.x_m(777.0);
  ASSERT_TRUE(w1->write(&s1));
  ASSERT_TRUE(w2->write(&s2));

  // Every field of the s1 sample arrives unchanged in s1.
  const std::optional<msg::VesselState> got = TakeUntil<msg::VesselState>(
      r1, [](const msg::VesselState& s) { return s.session_id() == "s1"; });
  ASSERT_TRUE(got.has_value()) << "s1 reader got nothing in 5 s";
  EXPECT_EQ(got->session_id(), "s1");
  EXPECT_EQ(got->scenario_id(), "crossing-45");
  EXPECT_EQ(got->vessel_id(), "v1");
  EXPECT_EQ(got->tick(), 42u);
  EXPECT_EQ(got->t_s(), 10.5);
  EXPECT_EQ(got->x_m(), -350.125);
  EXPECT_EQ(got->y_m(), 1852.0);
  EXPECT_EQ(got->heading_deg(), 359.5);
  EXPECT_EQ(got->speed_mps(), 4.25);
  EXPECT_EQ(got->cog_deg(), 2.75);
  EXPECT_EQ(got->sog_mps(), 4.5);
  EXPECT_EQ(got->vessel_type(), "usv");
  EXPECT_EQ(got->length_m(), 12.5);

  const std::optional<msg::VesselState> control = TakeUntil<msg::VesselState>(
      r2, [](const msg::VesselState& s) { return s.session_id() == "s2"; });
  ASSERT_TRUE(control.has_value()) << "s2 reader got nothing from the s2 writer in 5 s";
  EXPECT_EQ(control->x_m(), 777.0);

  // Give a wrongly routed sample time to arrive, then check none did.
  for (const msg::VesselState& s : TakeFor<msg::VesselState>(r2, std::chrono::milliseconds(300))) {
    EXPECT_EQ(s.session_id(), "s2") << "an s1 sample reached the s2 reader";
  }
  for (const msg::VesselState& s : TakeFor<msg::VesselState>(r1, std::chrono::milliseconds(50))) {
    EXPECT_EQ(s.session_id(), "s1") << "an s2 sample reached the s1 reader";
  }
}

TEST_F(Loopback, SessionAnnounceReachesALateJoiner) {
  const std::string session = Private("late");
  fdds::DataWriter* w = Writer(Topic::kSessionAnnounce, session);
  ASSERT_NE(w, nullptr);
  msg::SessionAnnounce first = MakeAnnounce(session);
  first.state(msg::SESSION_STATE_READY);
  msg::SessionAnnounce current = MakeAnnounce(session);  // RUNNING
  ASSERT_TRUE(w->write(&first));
  ASSERT_TRUE(w->write(&current));

  // The reader is created after both writes: TRANSIENT_LOCAL + KEEP_LAST 8
  // hands it the recent state changes in order, the current one last.
  fdds::DataReader* r = Reader(Topic::kSessionAnnounce, session);
  ASSERT_NE(r, nullptr);
  std::vector<msg::SessionAnnounce> got;
  WaitUntil([&] {
    for (auto& a : TakeFor<msg::SessionAnnounce>(r, std::chrono::milliseconds(20)))
      got.push_back(a);
    return got.size() >= 2;
  });
  ASSERT_EQ(got.size(), 2u) << "late joiner did not get both state changes in 5 s";
  EXPECT_EQ(got.front(), first);
  EXPECT_EQ(got.back(), current);
}

TEST_F(Loopback, KeyedVesselStateKeepsTheLatestOfEveryVessel) {
  const std::string session = Private("keys");
  fdds::DataWriter* w = Writer(Topic::kVesselState, session);
  fdds::DataReader* r = Reader(Topic::kVesselState, session);
  ASSERT_TRUE(w && r);
  ASSERT_TRUE(WaitUntil([&] { return Matched(w) && Matched(r); }));
  // Written back to back: with depth 1 per instance none replaces another.
  const std::vector<std::string> vessels = {
      "v1", "v2", "v3", "v4",  "v5",  "v6",
      "v7", "v8", "v9", "v10", "v11", "v12"};  // > Fast DDS's default 10
  for (const std::string& v : vessels) {
    msg::VesselState s = MakeState(session, v);
    ASSERT_TRUE(w->write(&s));
  }
  std::set<std::string> seen;
  WaitUntil([&] {
    for (const msg::VesselState& s : TakeFor<msg::VesselState>(r, std::chrono::milliseconds(20))) {
      seen.insert(s.vessel_id());
    }
    return seen.size() == vessels.size();
  });
  EXPECT_EQ(seen, std::set<std::string>(vessels.begin(), vessels.end()));
}

TEST_F(Loopback, ParticipantsOfOneSessionTalkAndOthersDoNot) {
  // Two idl::Participant of session A and one of session B: the sample of
  // A's writer reaches A's reader and never B's, and each topic is created
  // once per participant however many endpoints use it.
  const int domain = DomainId();
  const std::string a = Private("part-a"), b = Private("part-b");
  Participant writer_side({.domain_id = domain, .session = a, .name = "pa-w"});
  Participant reader_side({.domain_id = domain, .session = a, .name = "pa-r"});
  Participant other({.domain_id = domain, .session = b, .name = "pb-r"});
  fdds::DataWriter* w = writer_side.Writer(Topic::kVesselState);
  fdds::DataWriter* w_again = writer_side.Writer(Topic::kVesselState);  // same topic, reused
  fdds::DataReader* r = reader_side.Reader(Topic::kVesselState);
  fdds::DataReader* r_other = other.Reader(Topic::kVesselState);
  EXPECT_NE(w, w_again);
  EXPECT_EQ(w->get_topic(), w_again->get_topic());
  ASSERT_TRUE(WaitUntil([&] { return Matched(w) && Matched(r); }));
  msg::VesselState sample = MakeState(a, "v1");
  ASSERT_TRUE(w->write(&sample));
  EXPECT_TRUE(
      TakeUntil<msg::VesselState>(r, [&](const msg::VesselState& s) { return s == sample; }));
  for (const msg::VesselState& s :
       TakeFor<msg::VesselState>(r_other, std::chrono::milliseconds(300)))
    EXPECT_NE(s.session_id(), a) << "a sample of session A reached session B";
}

TEST(ParticipantErrors, InvalidSessionIsDds101BeforeAnythingIsCreated) {
  // Confirms the session id is checked first, with PartitionFor's message.
  try {
    Participant p({.domain_id = 0, .session = "s*", .name = "bad"});
    FAIL() << "no error for session 's*'";
  } catch (const DdsSetupError&) {
    FAIL() << "a DDS entity was attempted before the session was checked";
  } catch (const common::Error& e) {
    EXPECT_STREQ(e.what(),
                 "[roadtest.dds.101] session_id = 's*' must be 1..64 characters of "
                 "[A-Za-z0-9._-]");
  }
  const DdsSetupError e("Join writer");
  EXPECT_EQ(e.entity(), "Join writer");
  EXPECT_STREQ(e.what(), "[roadtest.dds.102] cannot create the DDS Join writer");
  EXPECT_STREQ(TypeName(Topic::kTruthFrame), "TruthFrame");
}

TEST(State, ConversionKeepsEveryFieldAndWrapsAngles) {
  // A state goes out and comes back with its values; headings of 360 and
  // -10 come back in [0, 360) (350); unknown cog/sog are sent as the water
  // values (heading 45, speed 3).
  evaluator::State s;
  s.t_s = 12.5;
  s.pos_m = {-350.125, 1852.0};
  s.heading_deg = 45.0;
  s.speed_mps = 3.0;
  const msg::VesselState m = ToVesselStateMsg(s, {.session = "s1",
                                                  .scenario = "head-on-0",
                                                  .vessel_id = "vut",
                                                  .tick = 25,
                                                  .vessel_type = "usv",
                                                  .length_m = 5.0});
  EXPECT_EQ(m.session_id(), "s1");
  EXPECT_EQ(m.scenario_id(), "head-on-0");
  EXPECT_EQ(m.vessel_id(), "vut");
  EXPECT_EQ(m.tick(), 25u);
  EXPECT_EQ(m.vessel_type(), "usv");
  EXPECT_EQ(m.length_m(), 5.0);
  EXPECT_EQ(m.cog_deg(), 45.0);
  EXPECT_EQ(m.sog_mps(), 3.0);
  const evaluator::State back = FromVesselStateMsg(m);
  EXPECT_EQ(back.t_s, 12.5);
  EXPECT_EQ(back.pos_m, s.pos_m);
  EXPECT_EQ(back.heading_deg, 45.0);
  EXPECT_EQ(back.speed_mps, 3.0);
  EXPECT_EQ(back.cog_deg, 45.0);
  EXPECT_EQ(back.sog_mps, 3.0);
  msg::VesselState odd = m;
  odd.heading_deg(360.0);
  odd.cog_deg(-10.0);
  const evaluator::State wrapped = FromVesselStateMsg(odd);
  EXPECT_EQ(wrapped.heading_deg, 0.0);
  EXPECT_EQ(wrapped.cog_deg, 350.0);
  // The kind and status travel as given; power-driven, status 0 by default.
  EXPECT_EQ(m.kind(), msg::VESSEL_KIND_POWER_DRIVEN);
  EXPECT_EQ(m.nav_status(), 0u);
  const msg::VesselState f = ToVesselStateMsg(
      s, {.vessel_id = "c1", .kind = evaluator::VesselKind::kFishing, .nav_status = 7});
  EXPECT_EQ(f.kind(), msg::VESSEL_KIND_FISHING);
  EXPECT_EQ(f.nav_status(), 7u);
}

TEST(StateConversion, EveryKindRoundTripsAndAnUnknownWireValueIsNone) {
  for (int i = 0; i < 6; ++i) {
    const auto k = static_cast<evaluator::VesselKind>(i);
    EXPECT_EQ(FromMsgKind(ToMsgKind(k)), k) << evaluator::VesselKindName(k);
    EXPECT_EQ(static_cast<int>(ToMsgKind(k)), i);  // the IDL keeps evaluator's order
  }
  EXPECT_EQ(FromMsgKind(static_cast<msg::VesselKind>(6)), std::nullopt);
}

TEST(StateConversion, EncounterResultNamesTheRuleAsTheIdlSpellsIt) {
  evaluator::EncounterResult e;
  e.vessel = "vut";
  e.contact = "c1";
  e.role = evaluator::Role::kGiveWay;
  e.rule = "Rule 18(a)(iii)";
  e.t_cpa_s = 150.0;
  e.r_cpa_m = 89.5;
  e.safety.score_pct = 100.0;
  e.compliance_pct = 99.5;
  msg::EncounterResult m = ToEncounterResultMsg(e, "s1", "fishing-0");
  EXPECT_EQ(m.session_id(), "s1");
  EXPECT_EQ(m.scenario_id(), "fishing-0");
  EXPECT_EQ(m.rule(), "18(a)(iii)");
  EXPECT_EQ(m.compliance_pct(), 99.5);
  EXPECT_EQ(m.summary(), "give-way toward c1 (Rule 18(a)(iii)): CPA 89.5 m, safety 100.0 %");
  e.role = evaluator::Role::kNone;  // no rule, no compliance
  e.rule.clear();
  e.compliance_pct.reset();
  m = ToEncounterResultMsg(e, "s1", "x");
  EXPECT_EQ(m.rule(), "");
  EXPECT_EQ(m.compliance_pct(), -1.0);
  EXPECT_EQ(m.summary(), "none toward c1: CPA 89.5 m, safety 100.0 %");
}

}  // namespace
}  // namespace roadtest::idl
