#include "idl/topics.h"

#include <algorithm>
#include <memory>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "common/error.h"
#include "idl/roadtestPubSubTypes.h"

namespace roadtest::idl {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

fdds::TypeSupport MakeTypeSupport(Topic topic) {
  switch (topic) {
    case Topic::kSessionAnnounce:
      return fdds::TypeSupport(new msg::SessionAnnouncePubSubType());
    case Topic::kJoin:
      return fdds::TypeSupport(new msg::JoinPubSubType());
    case Topic::kAssignment:
      return fdds::TypeSupport(new msg::AssignmentPubSubType());
    case Topic::kClockTick:
      return fdds::TypeSupport(new msg::ClockTickPubSubType());
    case Topic::kVesselState:
      return fdds::TypeSupport(new msg::VesselStatePubSubType());
    case Topic::kHelmCommand:
      return fdds::TypeSupport(new msg::HelmCommandPubSubType());
    case Topic::kContactReport:
      return fdds::TypeSupport(new msg::ContactReportPubSubType());
    case Topic::kEvaluatorAlert:
      return fdds::TypeSupport(new msg::EvaluatorAlertPubSubType());
    case Topic::kEncounterResult:
      return fdds::TypeSupport(new msg::EncounterResultPubSubType());
    case Topic::kPerception:
      return fdds::TypeSupport(new msg::PerceptionPubSubType());
    case Topic::kTruthFrame:
      return fdds::TypeSupport(new msg::TruthFramePubSubType());
    case Topic::kRiskAssessment:
      return fdds::TypeSupport(new msg::RiskAssessmentPubSubType());
  }
  return fdds::TypeSupport();
}

namespace {

// What one topic's writer offers and its reader requests. All topics are
// RELIABLE: a road test must not lose a sample to the network, and the
// proctor's lock-step loop waits for answers rather than guessing.
struct Profile {
  fdds::DurabilityQosPolicyKind durability;
  fdds::HistoryQosPolicyKind history;
  int32_t depth;          // KEEP_LAST: samples kept per instance
  int32_t max_instances;  // 1 for unkeyed topics
  int32_t max_samples;    // KEEP_ALL: samples kept in total
};

constexpr fdds::DurabilityQosPolicyKind kVolatile = fdds::VOLATILE_DURABILITY_QOS;
constexpr fdds::DurabilityQosPolicyKind kTransientLocal = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
constexpr fdds::HistoryQosPolicyKind kKeepLast = fdds::KEEP_LAST_HISTORY_QOS;
constexpr fdds::HistoryQosPolicyKind kKeepAll = fdds::KEEP_ALL_HISTORY_QOS;

// How long a writer ignores NACKs for a sample it has just sent (Fast DDS's
// default: 0). Fast DDS 2.9 restarts this timer for every sample sent to
// every reliable reader, and with 0 it expires at once, so each sample woke
// the participant's event thread for nothing (three times a lock-step tick,
// found with uprobes on ResourceEvent::notify). With 5 ms it is restarted at
// most 200 times a second; a sample really lost is resent at most 5 ms later
// than before, once a NACK asks for it.
const eprosima::fastrtps::Duration_t kNackSuppression{0, 5'000'000};  // 5 ms

// Periodic heartbeat of the per-tick KEEP_LAST writers (IsPerTickKeepLast).
const eprosima::fastrtps::Duration_t kTickHeartbeatPeriod{0, 50'000'000};  // 50 ms

Profile ProfileOf(Topic topic) {
  switch (topic) {
    // The session's state changes. TRANSIENT_LOCAL: a vessel that starts
    // late still receives the state it must act on (the newest sample; older
    // ones come first and are superseded). KEEP_LAST 8 rather than 1: the
    // proctor announces INITIAL, READY, RUNNING and FINISHED in quick
    // succession, and an observer must not miss a FINISHED (with its outcome)
    // because the next scenario's INITIAL replaced it.
    case Topic::kSessionAnnounce:
      return {kTransientLocal, kKeepLast, kSessionAnnounceDepth, 1, kSessionAnnounceDepth};
    // One Join per vessel (keyed), kept for a proctor that starts after the
    // vessel. Keying also gives the proctor per-vessel liveliness: when a
    // vessel's participant goes away its instance becomes NOT_ALIVE.
    // Assignment: each vessel's current assignment, kept for a vessel that
    // (re)starts after it was published.
    case Topic::kJoin:
    case Topic::kAssignment:
      return {kTransientLocal, kKeepLast, 1, kMaxVessels, kMaxVessels};
    // Ticks are events: a late joiner must not act on an old tick (VOLATILE).
    // A small depth keeps reliable delivery without ever blocking the clock.
    case Topic::kClockTick:
      return {kVolatile, kKeepLast, kClockTickDepth, 1, kClockTickDepth};
    // The latest state of every vessel (keyed, depth 1). In lock-step the
    // proctor does not tick again before every vessel answered, so depth 1
    // loses nothing; in real time a newer state supersedes an unsent older
    // one. TRANSIENT_LOCAL lets a reader that matches late start from the
    // current picture (readers filter by scenario_id).
    case Topic::kVesselState:
      return {kTransientLocal, kKeepLast, 1, kMaxVessels, kMaxVessels};
    // The latest order of each vessel; an order answers one tick only, so a
    // late joiner must not receive an old one (VOLATILE).
    case Topic::kHelmCommand:
      return {kVolatile, kKeepLast, 1, kMaxVessels, kMaxVessels};
    // The latest perception of each (observer, contact) pair; staleness is
    // judged from its t_s, so an old report is never replayed (VOLATILE).
    case Topic::kContactReport:
      return {kVolatile, kKeepLast, 1, kMaxContactPairs, kMaxContactPairs};
    // Every alert counts (a collision alert must not be replaced by a later
    // one): KEEP_ALL. Live only (VOLATILE); the record is EncounterResult.
    case Topic::kEvaluatorAlert:
      return {kVolatile, kKeepAll, 0, 1, kMaxPendingAlerts};
    // Every result counts and a report tool that starts late must still get
    // the session's results: KEEP_ALL + TRANSIENT_LOCAL.
    case Topic::kEncounterResult:
      return {kTransientLocal, kKeepAll, 0, 1, kMaxEncounterResults};
    // One sample per tick per vessel under test, answered before the next
    // tick in lock-step: depth 1 per observer loses nothing; a late joiner
    // must not act on an old tick (VOLATILE).
    case Topic::kPerception:
      return {kVolatile, kKeepLast, 1, kMaxVessels, kMaxVessels};
    // Every frame counts for the neutral observer: KEEP_ALL, and a bounded
    // history so that a slow evaluator throttles the proctor instead of
    // losing ticks. Live only (VOLATILE).
    case Topic::kTruthFrame:
      return {kVolatile, kKeepAll, 0, 1, kMaxPendingTruthFrames};
    // Every change of assessment counts (the first "risk" is what Rule 7
    // is judged on). Not KEEP_ALL: a KEEP_ALL writer keeps each sample
    // until the reader acknowledges it, at the next heartbeat, so a vessel
    // that changes its mind about one contact a few times within that
    // time had its write refused and its run ended. KEEP_LAST
    // kAssessmentDepth per contact: the SDK writes at most one change per
    // contact a tick and the proctor takes every tick, so nothing is
    // replaced untaken. One instance per contact id the vessel assesses in
    // the session (Fast DDS 2.9 never frees one). Live only (VOLATILE; the
    // record is the TruthFrame it is forwarded in).
    case Topic::kRiskAssessment:
      return {kVolatile, kKeepLast, kAssessmentDepth, kMaxContactPairs, 0};
  }
  return {kVolatile, kKeepLast, 1, 1, 1};
}

// Applies `p` to the policies a DataWriterQos and a DataReaderQos share.
template <typename Qos>
void Apply(const Profile& p, Qos& qos) {
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = p.durability;
  qos.history().kind = p.history;
  fdds::ResourceLimitsQosPolicy& limits = qos.resource_limits();
  limits.max_instances = p.max_instances;
  if (p.history == kKeepLast) {
    qos.history().depth = p.depth;
    limits.max_samples_per_instance = p.depth;
    limits.max_samples = p.depth * p.max_instances;
  } else {
    limits.max_samples_per_instance = p.max_samples / p.max_instances;
    limits.max_samples = p.max_samples;
  }
  // Preallocate no more than can ever be held.
  limits.allocated_samples = std::min(limits.allocated_samples, limits.max_samples);
}

// The topics written every tick with history KEEP_LAST (the lock-step
// round trip and the truth states): their writers send no heartbeat after
// each sample. Fast DDS 2.9 piggybacks one whenever the sample replaced
// (KEEP_LAST) was not yet acknowledged, which in lock-step is nearly every
// tick, and each one makes the reader answer with an ACKNACK: a message more
// in each direction per tick, each signed and checked under DDS Security.
// The writer's periodic heartbeat, every kTickHeartbeatPeriod (50 ms), still tells a
// reader what it missed, sooner than the 3 s default would; in lock-step the
// answer to the sample is the acknowledgement that matters.
bool IsPerTickKeepLast(Topic topic) {
  return topic == Topic::kPerception || topic == Topic::kHelmCommand ||
         topic == Topic::kVesselState || topic == Topic::kClockTick ||
         topic == Topic::kContactReport || topic == Topic::kRiskAssessment;
}

}  // namespace

fdds::DataWriterQos WriterQos(Topic topic) {
  fdds::DataWriterQos qos;
  Apply(ProfileOf(topic), qos);
  qos.reliable_writer_qos().times.nackSupressionDuration = kNackSuppression;
  if (IsPerTickKeepLast(topic)) {
    qos.reliable_writer_qos().disable_heartbeat_piggyback = true;
    qos.reliable_writer_qos().times.heartbeatPeriod = kTickHeartbeatPeriod;
  }
  return qos;
}

fdds::DataReaderQos ReaderQos(Topic topic) {
  fdds::DataReaderQos qos;
  Apply(ProfileOf(topic), qos);
  return qos;
}

bool IsValidId(std::string_view id) {
  if (id.empty() || id.size() > 64) return false;
  for (char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string PartitionFor(std::string_view session_id) {
  if (!IsValidId(session_id)) {
    throw common::Error("dds.101", "session_id = '" + std::string(session_id) +
                                       "' must be 1..64 characters of [A-Za-z0-9._-]");
  }
  return "roadtest/" + std::string(session_id);
}

fdds::PublisherQos SessionPublisherQos(std::string_view session_id) {
  fdds::PublisherQos qos;
  qos.partition().push_back(PartitionFor(session_id).c_str());
  return qos;
}

fdds::SubscriberQos SessionSubscriberQos(std::string_view session_id) {
  fdds::SubscriberQos qos;
  qos.partition().push_back(PartitionFor(session_id).c_str());
  return qos;
}

fdds::DomainParticipantQos LoopbackParticipantQos(std::string_view participant_name) {
  fdds::DomainParticipantQos qos;
  qos.name(std::string(participant_name));

  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  // Initial peers are tried at the well-known ports of participant ids
  // 0..31, so 32 participants per domain on one host discover each other.
  udp->maxInitialPeersRange = 32;
  qos.transport().use_builtin_transports = false;  // no SHM, no other interfaces
  qos.transport().user_transports.push_back(udp);

  rtps::Locator_t loopback;
  loopback.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(loopback, "127.0.0.1");
  // Port 0: Fast DDS fills in the well-known port of this participant. Giving
  // unicast locators explicitly also drops the default multicast ones, so
  // nothing depends on multicast over `lo` (which has no MULTICAST flag in
  // many containers).
  rtps::BuiltinAttributes& builtin = qos.wire_protocol().builtin;
  builtin.initialPeersList.push_back(loopback);
  builtin.metatrafficUnicastLocatorList.push_back(loopback);
  qos.wire_protocol().default_unicast_locator_list.push_back(loopback);
  return qos;
}

fdds::DomainParticipantQos SharedMemoryParticipantQos(std::string_view participant_name) {
  fdds::DomainParticipantQos qos = LoopbackParticipantQos(participant_name);
  // The SHM transport first: between two participants that both announce a
  // segment of this host, Fast DDS keeps only the SHM locators of the other
  // (ProxyDataFilters), so UDP carries discovery alone. Its defaults (512 KiB
  // segment, 512-descriptor port queue) hold far more than the largest
  // sample of a road test in flight (a TruthFrame of kMaxVessels vessels).
  auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
  qos.transport().user_transports.insert(qos.transport().user_transports.begin(), shm);
  // No explicit user-data locators: each transport then announces its
  // default ones (an SHM port of this host, UDP on the white-listed
  // 127.0.0.1). Metatraffic keeps LoopbackParticipantQos's unicast
  // 127.0.0.1, so discovery never depends on multicast.
  qos.wire_protocol().default_unicast_locator_list.clear();
  return qos;
}

}  // namespace roadtest::idl
