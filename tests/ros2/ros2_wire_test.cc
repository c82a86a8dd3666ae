// Confirms that the types a ROS 2 node puts on the wire (ros2/interop/
// roadtest_ros2.idl, compiled without -typeros2) are those of the road test:
// the registered names are exactly "roadtest::msg::dds_::X_" and equal the
// names fastddsgen -typeros2 gives idl/roadtest.idl's types, and a sample
// serializes to the same bytes (and, keyed, the same instance handle) in both
// type sets. No DDS entity is created: label unit.
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include "idl/roadtest.h"
#include "idl/roadtestPubSubTypes.h"
#include "idl/topics.h"
#include "ros2/interop/roadtest_ros2.h"
#include "ros2/interop/roadtest_ros2PubSubTypes.h"

namespace {

namespace ros = roadtest::msg::dds_;
namespace rt = roadtest::msg;
using roadtest::idl::Topic;

TEST(Ros2Wire, TypeNamesAreTheRosMangledOnes) {
  const std::vector<std::pair<std::string, std::string>> names = {
      {ros::Waypoint_PubSubType().getName(), "roadtest::msg::dds_::Waypoint_"},
      {ros::Pose_PubSubType().getName(), "roadtest::msg::dds_::Pose_"},
      {ros::Route_PubSubType().getName(), "roadtest::msg::dds_::Route_"},
      {ros::EvaluationRanges_PubSubType().getName(), "roadtest::msg::dds_::EvaluationRanges_"},
      {ros::SessionAnnounce_PubSubType().getName(), "roadtest::msg::dds_::SessionAnnounce_"},
      {ros::Join_PubSubType().getName(), "roadtest::msg::dds_::Join_"},
      {ros::Assignment_PubSubType().getName(), "roadtest::msg::dds_::Assignment_"},
      {ros::ClockTick_PubSubType().getName(), "roadtest::msg::dds_::ClockTick_"},
      {ros::VesselState_PubSubType().getName(), "roadtest::msg::dds_::VesselState_"},
      {ros::HelmCommand_PubSubType().getName(), "roadtest::msg::dds_::HelmCommand_"},
      {ros::ContactReport_PubSubType().getName(), "roadtest::msg::dds_::ContactReport_"},
      {ros::Perception_PubSubType().getName(), "roadtest::msg::dds_::Perception_"},
      {ros::TruthFrame_PubSubType().getName(), "roadtest::msg::dds_::TruthFrame_"},
      {ros::EvaluatorAlert_PubSubType().getName(), "roadtest::msg::dds_::EvaluatorAlert_"},
      {ros::EncounterResult_PubSubType().getName(), "roadtest::msg::dds_::EncounterResult_"},
  };
  for (const auto& [got, want] : names) EXPECT_EQ(got, want);
}

TEST(Ros2Wire, TopicTypeNamesEqualTheRoadTestsOwn) {
  const std::vector<std::pair<Topic, std::string>> topics = {
      {Topic::kSessionAnnounce, ros::SessionAnnounce_PubSubType().getName()},
      {Topic::kJoin, ros::Join_PubSubType().getName()},
      {Topic::kAssignment, ros::Assignment_PubSubType().getName()},
      {Topic::kClockTick, ros::ClockTick_PubSubType().getName()},
      {Topic::kVesselState, ros::VesselState_PubSubType().getName()},
      {Topic::kHelmCommand, ros::HelmCommand_PubSubType().getName()},
      {Topic::kContactReport, ros::ContactReport_PubSubType().getName()},
      {Topic::kEvaluatorAlert, ros::EvaluatorAlert_PubSubType().getName()},
      {Topic::kEncounterResult, ros::EncounterResult_PubSubType().getName()},
      {Topic::kPerception, ros::Perception_PubSubType().getName()},
      {Topic::kTruthFrame, ros::TruthFrame_PubSubType().getName()},
      {Topic::kRiskAssessment, ros::RiskAssessment_PubSubType().getName()},
  };
  ASSERT_EQ(topics.size(), roadtest::idl::kAllTopics.size());
  for (const auto& [topic, name] : topics) {
    SCOPED_TRACE(std::string(roadtest::idl::TopicName(topic)));
    EXPECT_EQ(roadtest::idl::MakeTypeSupport(topic).get_type_name(), name);
  }
}

TEST(Ros2Wire, KeyedExactlyWhereTheRoadTestIs) {
  // The keyed ROS-side types (the variant with @key, ROS 2 Kilted on).
  EXPECT_TRUE(ros::Join_PubSubType().m_isGetKeyDefined);
  EXPECT_TRUE(ros::Assignment_PubSubType().m_isGetKeyDefined);
  EXPECT_TRUE(ros::VesselState_PubSubType().m_isGetKeyDefined);
  EXPECT_TRUE(ros::HelmCommand_PubSubType().m_isGetKeyDefined);
  EXPECT_TRUE(ros::ContactReport_PubSubType().m_isGetKeyDefined);
  EXPECT_TRUE(ros::Perception_PubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(ros::SessionAnnounce_PubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(ros::ClockTick_PubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(ros::TruthFrame_PubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(ros::EvaluatorAlert_PubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(ros::EncounterResult_PubSubType().m_isGetKeyDefined);
}

// ------------------------------------------------------------ samples
// One filler per type, written once against the accessors both generated
// type sets share (same member names), so both get identical values.

template <typename S>
void FillState(S& s, const std::string& id, double x) {
  s.session_id("session-1");
  s.scenario_id("crossing");
  s.vessel_id(id);
  s.tick(42);
  s.t_s(21.0);
  s.x_m(x);
  s.y_m(-7.25);
  s.heading_deg(359.5);
  s.speed_mps(2.0);
  s.cog_deg(1.5);
  s.sog_mps(2.1);
  s.vessel_type("usv");
  s.length_m(4.0);
}

template <typename C>
void FillContact(C& c, const std::string& contact, double range) {
  c.session_id("session-1");
  c.scenario_id("crossing");
  c.observer_id("own");
  c.contact_id(contact);
  c.tick(42);
  c.t_s(21.0);
  c.x_m(100.0);
  c.y_m(200.0);
  c.heading_deg(270.0);
  c.speed_mps(2.0);
  c.range_m(range);
  c.true_bearing_deg(26.565);
}

template <typename P>
P MakePerception() {
  P p;
  p.session_id("session-1");
  p.scenario_id("crossing");
  p.observer_id("own");
  p.tick(42);
  p.t_s(21.0);
  FillState(p.own(), "own", 0.5);
  using C = typename std::decay_t<decltype(p.contacts())>::value_type;
  for (const auto& [id, r] : {std::pair<std::string, double>{"c1", 223.6}, {"contact-two", 80.0}}) {
    C c;
    FillContact(c, id, r);
    p.contacts().push_back(c);
  }
  return p;
}

template <typename H>
H MakeHelm() {
  H h;
  h.session_id("s1");
  h.scenario_id("sc");
  h.vessel_id("v");
  h.tick(7);
  h.desired_heading_deg(40.0);
  h.desired_speed_mps(2.0);
  return h;
}

template <typename F>
F MakeTruthFrame() {
  F f;
  f.session_id("session-1");
  f.scenario_id("crossing");
  f.tick(42);
  f.t_s(21.0);
  using S = typename std::decay_t<decltype(f.vessels())>::value_type;
  for (const auto& [id, x] :
       {std::pair<std::string, double>{"own", 0.5}, {"c1", 100.0}, {"c2", -3.0}}) {
    S s;
    FillState(s, id, x);
    f.vessels().push_back(s);
  }
  return f;
}

template <typename A>
A MakeAssignment() {
  A a;
  a.session_id("session-1");
  a.scenario_id("head-on");
  a.vessel_id("own");
  a.start_pose().x_m(1.0);
  a.start_pose().y_m(2.0);
  a.start_pose().heading_deg(90.0);
  a.start_pose().speed_mps(2.0);
  using W = typename std::decay_t<decltype(a.mission().waypoints())>::value_type;
  for (double x : {10.0, 20.0}) {
    W w;
    w.x_m(x);
    w.y_m(-x);
    a.mission().waypoints().push_back(w);
  }
  a.mission().cruise_speed_mps(2.5);
  a.evaluation().preset("usv");
  a.evaluation().detect_m(300);
  a.evaluation().preferred_m(50);
  a.evaluation().minimum_m(25);
  a.evaluation().near_miss_m(10);
  a.evaluation().collision_m(5);
  a.has_origin(true);
  a.origin_lat_deg(63.4);
  a.origin_lon_deg(10.4);
  return a;
}

template <typename PubSub, typename T>
std::vector<uint8_t> Bytes(T& sample) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return std::vector<uint8_t>(payload.data, payload.data + payload.length);
}

template <typename PubSub, typename T>
eprosima::fastrtps::rtps::InstanceHandle_t Key(T& sample) {
  PubSub type;
  eprosima::fastrtps::rtps::InstanceHandle_t h;
  EXPECT_TRUE(type.getKey(&sample, &h, false));
  return h;
}

TEST(Ros2Wire, HelmCommandBytesAreIdenticalAndSizedByHand) {
  auto a = MakeHelm<rt::HelmCommand>();
  auto b = MakeHelm<ros::HelmCommand_>();
  a.scenario_id("sc");
  const auto ba = Bytes<rt::HelmCommandPubSubType>(a);
  const auto bb = Bytes<ros::HelmCommand_PubSubType>(b);
  EXPECT_EQ(ba, bb);
  // 4 encapsulation + CDR body (offsets from the body's start):
  //   "s1": 4 length + 3 = 7; pad to 8; "sc": 4 + 3 -> 15; pad to 16; "v": 4 + 2 -> 22;
  //   uint64 tick: pad to 24, -> 32; two float64 -> 48; fault "": 4 length + 1 -> 53.
  //   4 + 53 = 57.
  EXPECT_EQ(ba.size(), 57u);
  ASSERT_GE(ba.size(), 4u);
  EXPECT_EQ(ba[1], 0x01);  // CDR_LE encapsulation {0x00, 0x01}
  EXPECT_EQ(Key<rt::HelmCommandPubSubType>(a), Key<ros::HelmCommand_PubSubType>(b));
}

TEST(Ros2Wire, PerceptionBytesAreIdentical) {
  auto a = MakePerception<rt::Perception>();
  auto b = MakePerception<ros::Perception_>();
  const auto ba = Bytes<rt::PerceptionPubSubType>(a);
  EXPECT_EQ(ba, (Bytes<ros::Perception_PubSubType>(b)));
  EXPECT_GT(ba.size(), 300u);  // two contact reports and the own state really are in it
  EXPECT_EQ(Key<rt::PerceptionPubSubType>(a), Key<ros::Perception_PubSubType>(b));
  // And back: the ROS-side type reads the road test's bytes field for field.
  ros::Perception_PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(ba.size()));
  std::copy(ba.begin(), ba.end(), payload.data);
  payload.length = static_cast<uint32_t>(ba.size());
  ros::Perception_ back;
  ASSERT_TRUE(type.deserialize(&payload, &back));
  EXPECT_EQ(back, b);
  EXPECT_EQ(back.contacts().at(1).contact_id(), "contact-two");
}

TEST(Ros2Wire, TruthFrameBytesAreIdentical) {
  auto a = MakeTruthFrame<rt::TruthFrame>();
  auto b = MakeTruthFrame<ros::TruthFrame_>();
  EXPECT_EQ(Bytes<rt::TruthFramePubSubType>(a), (Bytes<ros::TruthFrame_PubSubType>(b)));
}

TEST(Ros2Wire, AssignmentAndEnumsAsUint32BytesAreIdentical) {
  auto a = MakeAssignment<rt::Assignment>();
  auto b = MakeAssignment<ros::Assignment_>();
  a.truth_mode(rt::TRUTH_MODE_SELF_REPORTED);
  b.truth_mode(ros::Assignment_Constants::TRUTH_MODE_SELF_REPORTED);
  EXPECT_EQ(Bytes<rt::AssignmentPubSubType>(a), (Bytes<ros::Assignment_PubSubType>(b)));
  rt::SessionAnnounce sa;
  ros::SessionAnnounce_ sb;
  sa.state(rt::SESSION_STATE_FINISHED);
  sb.state(ros::SessionAnnounce_Constants::SESSION_STATE_FINISHED);
  sa.clock_mode(rt::CLOCK_MODE_REAL_TIME);
  sb.clock_mode(ros::SessionAnnounce_Constants::CLOCK_MODE_REAL_TIME);
  sa.intended_roles({"c1=head-on"});
  sb.intended_roles({"c1=head-on"});
  sa.last_tick(-1);
  sb.last_tick(-1);
  EXPECT_EQ(Bytes<rt::SessionAnnouncePubSubType>(sa), (Bytes<ros::SessionAnnounce_PubSubType>(sb)));
}

// The comparison can fail: one field of another value changes the bytes.
TEST(Ros2Wire, ADifferentValueGivesDifferentBytes) {
  auto a = MakeHelm<rt::HelmCommand>();
  auto b = MakeHelm<ros::HelmCommand_>();
  b.desired_heading_deg(40.5);
  EXPECT_NE(Bytes<rt::HelmCommandPubSubType>(a), (Bytes<ros::HelmCommand_PubSubType>(b)));
}

}  // namespace
