#include "idl/participant.h"

#include <filesystem>
#include <utility>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "common/enum_names.h"

namespace roadtest::idl {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

DdsSetupError::DdsSetupError(std::string entity)
    : common::Error("dds.102", "cannot create the DDS " + entity), entity_(std::move(entity)) {}

const char* TypeName(Topic topic) {
  static constexpr common::EnumNames<Topic, 12> kTypeNames{{{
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
      {Topic::kRiskAssessment, "RiskAssessment"},
  }}};
  return kTypeNames.Name(topic);
}

SecurityFiles SecurityFilesIn(const std::string& dir) {
  std::error_code ec;
  const std::filesystem::path base = std::filesystem::absolute(dir, ec);
  SecurityFiles f;
  const std::pair<std::string*, const char*> files[] = {
      {&f.identity_ca, kIdentityCaFile}, {&f.identity_certificate, kCertificateFile},
      {&f.private_key, kPrivateKeyFile}, {&f.permissions_ca, kPermissionsCaFile},
      {&f.governance, kGovernanceFile},  {&f.permissions, kPermissionsFile}};
  for (const auto& [path, name] : files) {
    const std::filesystem::path p = base / name;
    if (!std::filesystem::is_regular_file(p, ec))
      throw common::Error("security.704", dir + ": the DDS Security file " + name +
                                              " is missing (issued by roadtest run; see "
                                              "docs/dds.md, \"Security\")");
    *path = p.string();
  }
  return f;
}

namespace {

// The participant properties of Fast DDS's built-in security plugins.
void AddSecurityProperties(const SecurityFiles& f, fdds::DomainParticipantQos* qos) {
  auto& props = qos->properties().properties();
  auto add = [&](const char* name, const std::string& value) { props.emplace_back(name, value); };
  const std::string file = "file://";
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", file + f.identity_ca);
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", file + f.identity_certificate);
  add("dds.sec.auth.builtin.PKI-DH.private_key", file + f.private_key);
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca", file + f.permissions_ca);
  add("dds.sec.access.builtin.Access-Permissions.governance", file + f.governance);
  add("dds.sec.access.builtin.Access-Permissions.permissions", file + f.permissions);
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace

Participant::Participant(const Options& o) {
  // Both validate the session id (dds.101) before anything is created.
  const fdds::PublisherQos pub_qos = SessionPublisherQos(o.session);
  const fdds::SubscriberQos sub_qos = SessionSubscriberQos(o.session);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  CheckDiscoveryWithSecurity(o.network, o.security.enabled());
  fdds::DomainParticipantQos qos = NetworkParticipantQos(o.network, o.name);
  if (o.security.enabled()) AddSecurityProperties(o.security, &qos);
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(o.domain_id), qos);
  // Fast DDS says only "initialization error" when a security document is
  // bad: name the folder to look at.
  if (participant_ == nullptr)
    throw DdsSetupError(o.security.enabled()
                            ? "DomainParticipant (DDS Security: check the files beside " +
                                  o.security.identity_certificate + ")"
                            : "DomainParticipant");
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
