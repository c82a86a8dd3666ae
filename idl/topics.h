// The one place that names roadtest's DDS topics and sets their QoS
// (STYLE practice 10). The sample types are generated at build time from
// idl/roadtest.idl into "idl/roadtest.h" and "idl/roadtestPubSubTypes.h";
// this header adds what the IDL cannot say: topic names, type support, the
// reliability / durability / history of each topic, the per-session
// partition and a loopback-only participant configuration.
// docs/dds.md explains every choice; the code here is the record.
//
// Every service creates its entities the same way:
//
//   namespace fdds = eprosima::fastdds::dds;
//   using roadtest::idl::Topic;
//   fdds::TypeSupport type = roadtest::idl::MakeTypeSupport(Topic::kVesselState);
//   type.register_type(participant);
//   fdds::Topic* topic = participant->create_topic(
//       std::string(roadtest::idl::TopicName(Topic::kVesselState)), type.get_type_name(),
//       fdds::TOPIC_QOS_DEFAULT);
//   fdds::Publisher* pub =
//       participant->create_publisher(roadtest::idl::SessionPublisherQos(session_id));
//   fdds::DataWriter* writer =
//       pub->create_datawriter(topic, roadtest::idl::WriterQos(Topic::kVesselState));
//
// Nothing here throws except PartitionFor and the Session*Qos helpers, which
// validate the session id (a loading boundary, STYLE practice 5).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "common/enum_names.h"
#include "idl/roadtest.h"

namespace roadtest::idl {

/// Every roadtest topic. The comment gives direction and key.
enum class Topic {
  kSessionAnnounce,  ///< proctor -> all; unkeyed
  kJoin,             ///< vessel -> proctor; key vessel_id
  kAssignment,       ///< proctor -> vessel; key vessel_id
  kClockTick,        ///< proctor -> all; unkeyed
  kVesselState,      ///< proctor (or self-reporting vessel) -> all; key vessel_id
  kHelmCommand,      ///< vessel -> proctor; key vessel_id
  kContactReport,    ///< vessel -> evaluator; key (observer_id, contact_id)
  kEvaluatorAlert,   ///< evaluator -> all; unkeyed
  kEncounterResult,  ///< evaluator -> all; unkeyed
  kPerception,       ///< proctor -> vessel under test; key observer_id
  kTruthFrame,       ///< proctor -> evaluators; unkeyed, KEEP_ALL
  kRiskAssessment,   ///< vessel -> proctor; key (observer_id, contact_id)
};

inline constexpr std::array<Topic, 12> kAllTopics = {
    Topic::kSessionAnnounce, Topic::kJoin,        Topic::kAssignment,    Topic::kClockTick,
    Topic::kVesselState,     Topic::kHelmCommand, Topic::kContactReport, Topic::kEvaluatorAlert,
    Topic::kEncounterResult, Topic::kPerception,  Topic::kTruthFrame,    Topic::kRiskAssessment,
};

/// DDS topic names. "rt/" is the prefix ROS 2 gives its topics, so the ROS 2
/// topic "/roadtest/vessel_state" is the DDS topic "rt/roadtest/vessel_state".
inline constexpr common::EnumNames<Topic, 12> kTopicNames{{{
    {Topic::kSessionAnnounce, "rt/roadtest/session_announce"},
    {Topic::kJoin, "rt/roadtest/join"},
    {Topic::kAssignment, "rt/roadtest/assignment"},
    {Topic::kClockTick, "rt/roadtest/clock_tick"},
    {Topic::kVesselState, "rt/roadtest/vessel_state"},
    {Topic::kHelmCommand, "rt/roadtest/helm_command"},
    {Topic::kContactReport, "rt/roadtest/contact_report"},
    {Topic::kEvaluatorAlert, "rt/roadtest/evaluator_alert"},
    {Topic::kEncounterResult, "rt/roadtest/encounter_result"},
    {Topic::kPerception, "rt/roadtest/perception"},
    {Topic::kTruthFrame, "rt/roadtest/truth_frame"},
    {Topic::kRiskAssessment, "rt/roadtest/risk_assessment"},
}}};

/// The DDS topic name of `topic`.
constexpr std::string_view TopicName(Topic topic) { return kTopicNames.Name(topic); }

inline constexpr std::string_view kSessionAnnounceTopicName = TopicName(Topic::kSessionAnnounce);
inline constexpr std::string_view kJoinTopicName = TopicName(Topic::kJoin);
inline constexpr std::string_view kAssignmentTopicName = TopicName(Topic::kAssignment);
inline constexpr std::string_view kClockTickTopicName = TopicName(Topic::kClockTick);
inline constexpr std::string_view kVesselStateTopicName = TopicName(Topic::kVesselState);
inline constexpr std::string_view kHelmCommandTopicName = TopicName(Topic::kHelmCommand);
inline constexpr std::string_view kContactReportTopicName = TopicName(Topic::kContactReport);
inline constexpr std::string_view kEvaluatorAlertTopicName = TopicName(Topic::kEvaluatorAlert);
inline constexpr std::string_view kEncounterResultTopicName = TopicName(Topic::kEncounterResult);
inline constexpr std::string_view kPerceptionTopicName = TopicName(Topic::kPerception);
inline constexpr std::string_view kTruthFrameTopicName = TopicName(Topic::kTruthFrame);
inline constexpr std::string_view kRiskAssessmentTopicName = TopicName(Topic::kRiskAssessment);

/// The sample type carried by each topic: `TopicOf<msg::VesselState>::value`
/// is Topic::kVesselState. Lets typed wrappers pick the right topic and QoS.
template <typename T>
struct TopicOf;
template <>
struct TopicOf<msg::SessionAnnounce> {
  static constexpr Topic value = Topic::kSessionAnnounce;
};
template <>
struct TopicOf<msg::Join> {
  static constexpr Topic value = Topic::kJoin;
};
template <>
struct TopicOf<msg::Assignment> {
  static constexpr Topic value = Topic::kAssignment;
};
template <>
struct TopicOf<msg::ClockTick> {
  static constexpr Topic value = Topic::kClockTick;
};
template <>
struct TopicOf<msg::VesselState> {
  static constexpr Topic value = Topic::kVesselState;
};
template <>
struct TopicOf<msg::HelmCommand> {
  static constexpr Topic value = Topic::kHelmCommand;
};
template <>
struct TopicOf<msg::TruthFrame> {
  static constexpr Topic value = Topic::kTruthFrame;
};
template <>
struct TopicOf<msg::Perception> {
  static constexpr Topic value = Topic::kPerception;
};
template <>
struct TopicOf<msg::ContactReport> {
  static constexpr Topic value = Topic::kContactReport;
};
template <>
struct TopicOf<msg::RiskAssessment> {
  static constexpr Topic value = Topic::kRiskAssessment;
};
template <>
struct TopicOf<msg::EvaluatorAlert> {
  static constexpr Topic value = Topic::kEvaluatorAlert;
};
template <>
struct TopicOf<msg::EncounterResult> {
  static constexpr Topic value = Topic::kEncounterResult;
};

/// A new type support for the sample type of `topic`, registered under the
/// ROS 2 mangled name, e.g. "roadtest::msg::dds_::VesselState_".
eprosima::fastdds::dds::TypeSupport MakeTypeSupport(Topic topic);

// ------------------------------------------------------------------ QoS
//
// Sizing bounds behind the resource limits below. Fast DDS's default of 10
// instances per writer/reader would silently cap keyed topics, so every
// topic sets its limits explicitly.

/// Vessels (under test and simulated contacts) in one session. Bounds the
/// instances of Join, Assignment, VesselState and HelmCommand.
inline constexpr int32_t kMaxVessels = 64;
/// (observer, contact) pairs: bounds the instances of ContactReport.
inline constexpr int32_t kMaxContactPairs = kMaxVessels * kMaxVessels;
/// Alerts a reader may hold untaken before the writer blocks (KEEP_ALL).
inline constexpr int32_t kMaxPendingAlerts = 1000;
/// Encounter results one evaluator writer keeps for late joiners (KEEP_ALL).
inline constexpr int32_t kMaxEncounterResults = 5000;
/// ClockTick history depth: absorbs jitter in real-time mode; vessels act on
/// the newest tick they hold.
inline constexpr int32_t kClockTickDepth = 4;
/// SessionAnnounce history: enough state changes that none is lost between
/// two takes of a busy reader (a scenario announces four).
inline constexpr int32_t kSessionAnnounceDepth = 8;
/// RiskAssessment history per contact (KEEP_LAST): a vessel sends one per
/// contact when its assessment changes, at most one a tick.
inline constexpr int32_t kAssessmentDepth = 16;
/// TruthFrames a writer holds unacknowledged before write() blocks.
inline constexpr int32_t kMaxPendingTruthFrames = 256;

/// The DataWriter QoS of `topic`. Always RELIABLE; durability, history and
/// resource limits per topic as documented in topics.cc and docs/dds.md.
eprosima::fastdds::dds::DataWriterQos WriterQos(Topic topic);

/// The DataReader QoS of `topic`: requests exactly what WriterQos(topic)
/// offers, so every roadtest writer and reader of a topic match.
eprosima::fastdds::dds::DataReaderQos ReaderQos(Topic topic);

// ----------------------------------------------------------- partitions

/// True when `id` can name a session, scenario or vessel: 1..64 characters,
/// each one of [A-Za-z0-9._-]. Such ids contain none of the wildcard
/// characters Fast DDS matches partitions with (* ? [ ] \).
bool IsValidId(std::string_view id);

/// The DDS partition of a session: "roadtest/<session_id>". Every publisher
/// and subscriber of a road test lives in it, so several road tests can share
/// one DDS domain without seeing each other's samples.
/// Throws roadtest::common::Error "roadtest.dds.101" when !IsValidId(session_id).
std::string PartitionFor(std::string_view session_id);

/// Publisher / Subscriber QoS with the partition PartitionFor(session_id).
/// Throws as PartitionFor.
eprosima::fastdds::dds::PublisherQos SessionPublisherQos(std::string_view session_id);
eprosima::fastdds::dds::SubscriberQos SessionSubscriberQos(std::string_view session_id);

// ------------------------------------------------------------ transport

/// Participant QoS that talks over the loopback interface only: the builtin
/// transports (UDPv4 on every interface + shared memory) are replaced by one
/// UDPv4 transport restricted to 127.0.0.1, discovery is unicast to the
/// initial peer 127.0.0.1 (no multicast), and up to 32 participants per
/// domain on the host find each other. Used by tests and single-host runs.
eprosima::fastdds::dds::DomainParticipantQos LoopbackParticipantQos(
    std::string_view participant_name);

/// LoopbackParticipantQos plus Fast DDS's shared-memory transport
/// (SharedMemTransportDescriptor, segments in /dev/shm): for participants
/// that all share one host and trust its local users (docs/dds.md,
/// "Transport: shared memory"). Discovery, and so the DDS Security handshake,
/// stays unicast UDP on 127.0.0.1; user data goes through shared memory
/// between participants that announce a segment of this host, and over UDP
/// 127.0.0.1 to any that do not (a loopback-only peer still matches).
eprosima::fastdds::dds::DomainParticipantQos SharedMemoryParticipantQos(
    std::string_view participant_name);

}  // namespace roadtest::idl
