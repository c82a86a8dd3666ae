// Confirms, over DDS on loopback (Fast DDS 2.9, two participants, intraprocess
// delivery off), what decides whether a ROS 2 node's endpoint matches the road
// test's:
//   * the keyed ROS-side type (roadtest_ros2.idl with @key) matches a road-test
//     keyed writer and receives its sample intact;
//   * the same type made unkeyed, exactly what rmw_fastrtps registers for a .msg
//     type in Humble, Iron and Jazzy (its TypeSupport sets m_isGetKeyDefined =
//     false), never matches the keyed topic, although name, type name, QoS,
//     partition and bytes are the same;
//   * an unkeyed topic (ClockTick) matches the .msg-style reader;
//   * a reader outside the session partition (ROS 2's default, no partition)
//     never matches.
// "Never" is 2 s here, while a real match takes about 10 ms on loopback.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

#include "idl/roadtest.h"
#include "idl/roadtestPubSubTypes.h"
#include "idl/topics.h"
#include "ros2/interop/roadtest_ros2.h"
#include "ros2/interop/roadtest_ros2PubSubTypes.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace ros = roadtest::msg::dds_;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::types::ReturnCode_t;
using roadtest::idl::Topic;

// What rmw_fastrtps_cpp (Humble .. Jazzy) registers for a .msg type: the
// same name and serialization, no key.
template <typename Keyed>
class Unkeyed : public Keyed {
 public:
  Unkeyed() { this->m_isGetKeyDefined = false; }
};

int DomainId() {
  if (const char* env = std::getenv("ROADTEST_DOMAIN")) return std::atoi(env);
  return 1 + static_cast<int>(getpid() % 100);
}

struct ParticipantDeleter {
  void operator()(fdds::DomainParticipant* p) const {
    p->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(p);
  }
};
using ParticipantPtr = std::unique_ptr<fdds::DomainParticipant, ParticipantDeleter>;

std::string Session() { return "ros2-match-" + std::to_string(getpid()); }

class Ros2Match : public ::testing::Test {
 protected:
  void SetUp() override {
    eprosima::fastrtps::LibrarySettingsAttributes settings;
    settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
    auto* f = fdds::DomainParticipantFactory::get_instance();
    road_.reset(f->create_participant(DomainId(), roadtest::idl::LoopbackParticipantQos("road")));
    node_.reset(
        f->create_participant(DomainId(), roadtest::idl::LoopbackParticipantQos("ros2-node")));
    ASSERT_NE(road_, nullptr);
    ASSERT_NE(node_, nullptr);
  }

  // The road test's own writer of `t`, as the proctor creates it.
  fdds::DataWriter* RoadWriter(Topic t) {
    fdds::TypeSupport type = roadtest::idl::MakeTypeSupport(t);
    EXPECT_EQ(type.register_type(road_.get()), ReturnCode_t::RETCODE_OK);
    fdds::Topic* topic = road_->create_topic(std::string(roadtest::idl::TopicName(t)),
                                             type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::Publisher* pub = road_->create_publisher(roadtest::idl::SessionPublisherQos(Session()));
    return topic && pub ? pub->create_datawriter(topic, roadtest::idl::WriterQos(t)) : nullptr;
  }

  // The node's reader: `type` on `topic_name`, in the session partition
  // unless `partition` is false, with ROS 2 QoS reliable / volatile / keep last 1.
  fdds::DataReader* NodeReader(fdds::TopicDataType* type, const std::string& topic_name,
                               bool partition = true) {
    fdds::TypeSupport ts(type);
    EXPECT_EQ(ts.register_type(node_.get()), ReturnCode_t::RETCODE_OK);
    fdds::Topic* topic =
        node_->create_topic(topic_name, ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::SubscriberQos sq;
    if (partition) sq = roadtest::idl::SessionSubscriberQos(Session());
    fdds::Subscriber* sub = node_->create_subscriber(sq);
    fdds::DataReaderQos rq;
    rq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    rq.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    rq.history().depth = 1;
    return topic && sub ? sub->create_datareader(topic, rq) : nullptr;
  }

  static bool MatchedWithin(fdds::DataReader* r, std::chrono::milliseconds limit) {
    const auto deadline = Clock::now() + limit;
    fdds::SubscriptionMatchedStatus st;
    while (Clock::now() < deadline) {
      if (r->get_subscription_matched_status(st) == ReturnCode_t::RETCODE_OK &&
          st.current_count > 0)
        return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }

  static bool WriterMatchedWithin(fdds::DataWriter* w, std::chrono::milliseconds limit) {
    const auto deadline = Clock::now() + limit;
    fdds::PublicationMatchedStatus st;
    while (Clock::now() < deadline) {
      if (w->get_publication_matched_status(st) == ReturnCode_t::RETCODE_OK && st.current_count > 0)
        return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }

  ParticipantPtr road_;
  ParticipantPtr node_;
};

TEST_F(Ros2Match, KeyedRosTypeMatchesAKeyedTopicAndGetsTheSample) {
  fdds::DataWriter* w = RoadWriter(Topic::kHelmCommand);
  fdds::DataReader* r = NodeReader(new ros::HelmCommand_PubSubType(), "rt/roadtest/helm_command");
  ASSERT_NE(w, nullptr);
  ASSERT_NE(r, nullptr);
  ASSERT_TRUE(MatchedWithin(r, std::chrono::seconds(5)));
  // VOLATILE: write only once the writer has matched the reader too (matching
  // is not symmetric in time).
  ASSERT_TRUE(WriterMatchedWithin(w, std::chrono::seconds(5)));
  roadtest::msg::HelmCommand cmd;
  cmd.session_id(Session());
  cmd.scenario_id("head-on");
  cmd.vessel_id("v1");
  cmd.tick(12);
  cmd.desired_heading_deg(40.0);
  cmd.desired_speed_mps(2.0);
  ASSERT_TRUE(w->write(&cmd));
  ASSERT_TRUE(r->wait_for_unread_message(eprosima::fastrtps::Duration_t(5, 0)));
  ros::HelmCommand_ got;
  fdds::SampleInfo info;
  ASSERT_EQ(r->take_next_sample(&got, &info), ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(got.vessel_id(), "v1");
  EXPECT_EQ(got.tick(), 12u);
  EXPECT_EQ(got.desired_heading_deg(), 40.0);
}

TEST_F(Ros2Match, UnkeyedRosTypeNeverMatchesAKeyedTopic) {
  fdds::DataWriter* w = RoadWriter(Topic::kPerception);
  fdds::DataReader* r =
      NodeReader(new Unkeyed<ros::Perception_PubSubType>(), "rt/roadtest/perception");
  ASSERT_NE(w, nullptr);
  ASSERT_NE(r, nullptr) << "the reader is created: the mismatch shows only in matching";
  EXPECT_FALSE(MatchedWithin(r, std::chrono::seconds(2)));
  fdds::PublicationMatchedStatus st;
  ASSERT_EQ(w->get_publication_matched_status(st), ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(st.total_count, 0);
}

TEST_F(Ros2Match, UnkeyedTopicMatchesTheMsgStyleReader) {
  fdds::DataWriter* w = RoadWriter(Topic::kClockTick);
  fdds::DataReader* r =
      NodeReader(new Unkeyed<ros::ClockTick_PubSubType>(), "rt/roadtest/clock_tick");
  ASSERT_NE(w, nullptr);
  ASSERT_NE(r, nullptr);
  EXPECT_TRUE(MatchedWithin(r, std::chrono::seconds(5)));
}

TEST_F(Ros2Match, AReaderOutsideTheSessionPartitionNeverMatches) {
  fdds::DataWriter* w = RoadWriter(Topic::kClockTick);
  fdds::DataReader* r =
      NodeReader(new ros::ClockTick_PubSubType(), "rt/roadtest/clock_tick", /*partition=*/false);
  ASSERT_NE(w, nullptr);
  ASSERT_NE(r, nullptr);
  EXPECT_FALSE(MatchedWithin(r, std::chrono::seconds(2)));
}

}  // namespace
