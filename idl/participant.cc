#include "idl/participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "common/enum_names.h"

namespace roadtest::idl {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

DdsSetupError::DdsSetupError(std::string entity)
    : common::Error("dds.102", "cannot create the DDS " + entity), entity_(std::move(entity)) {}

const char* TypeName(Topic topic) {
  static constexpr common::EnumNames<Topic, 11> kTypeNames{{{
      {Topic::kSessionAnnounce, "SessionAnnounce"},
      {Topic::kJoin, "Join"},
      {Topic::kAssignment, "Assignment"},
      {Topic::kClockTick, "ClockTick"},
      {Topic::kVesselState, "VesselState"},
      {Topic::kHelmCommand, "HelmCommand"},
      {Topic::kContactReport, "ContactReport"},
      {Topic::kEvaluatorAlert, "EvaluatorAlert"},
      {Topic::kEncounterResult, "EncounterResult"},
      {Topic::kPerception, "Perception"},
      {Topic::kTruthFrame, "TruthFrame"},
  }}};
  return kTypeNames.Name(topic);
}

Participant::Participant(const Options& o) {
  // Both validate the session id (dds.101) before anything is created.
  const fdds::PublisherQos pub_qos = SessionPublisherQos(o.session);
  const fdds::SubscriberQos sub_qos = SessionSubscriberQos(o.session);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (o.loopback) {
    qos = LoopbackParticipantQos(o.name);
  } else {
    // The default QoS reflects FASTRTPS_DEFAULT_PROFILES_FILE only once the
    // XML profiles are loaded, which create_participant would do too late.
    (void)factory->load_profiles();
    qos = factory->get_default_participant_qos();
    qos.name(o.name);
  }
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(o.domain_id), qos);
  if (participant_ == nullptr) throw DdsSetupError("DomainParticipant");
  publisher_ = participant_->create_publisher(pub_qos);
  subscriber_ = participant_->create_subscriber(sub_qos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    const char* what = publisher_ == nullptr ? "Publisher" : "Subscriber";
    Release();  // the destructor does not run for a throwing constructor
    throw DdsSetupError(what);
  }
}

Participant::~Participant() { Release(); }

void Participant::Release() {
  if (participant_ == nullptr) return;
  for (fdds::DataReader* r : readers_) r->set_listener(nullptr);
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  participant_ = nullptr;
}

fdds::Topic* Participant::TopicFor(Topic topic) {
  if (auto it = topics_.find(topic); it != topics_.end()) return it->second;
  fdds::TypeSupport type = MakeTypeSupport(topic);
  fdds::Topic* t = nullptr;
  if (type.register_type(participant_) == ReturnCode_t::RETCODE_OK)
    t = participant_->create_topic(std::string(TopicName(topic)), type.get_type_name(),
                                   fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw DdsSetupError(std::string(TypeName(topic)) + " topic");
  topics_[topic] = t;
  return t;
}

fdds::DataWriter* Participant::Writer(Topic topic) { return Writer(topic, WriterQos(topic)); }

fdds::DataWriter* Participant::Writer(Topic topic, const fdds::DataWriterQos& qos) {
  fdds::DataWriter* w = publisher_->create_datawriter(TopicFor(topic), qos);
  if (w == nullptr) throw DdsSetupError(std::string(TypeName(topic)) + " writer");
  return w;
}

fdds::DataReader* Participant::Reader(Topic topic, fdds::DataReaderListener* listener) {
  return Reader(topic, ReaderQos(topic), listener);
}

fdds::DataReader* Participant::Reader(Topic topic, const fdds::DataReaderQos& qos,
                                      fdds::DataReaderListener* listener) {
  fdds::DataReader* r = subscriber_->create_datareader(TopicFor(topic), qos, listener);
  if (r == nullptr) throw DdsSetupError(std::string(TypeName(topic)) + " reader");
  readers_.push_back(r);
  return r;
}

}  // namespace roadtest::idl
