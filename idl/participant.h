// One DDS participant of a road-test process with the entities it needs in
// its session's partition: the bundle that the proctor, the evaluator
// service, the vessel SDK and the tests' fake proctor would otherwise each
// declare. Topics are created once each, with the type support, QoS and
// partition of topics.h; every entity is checked when it is created.
//
// Example:
//   idl::Participant dds({.domain_id = 7, .session = "s1", .name = "roadtest-proctor"});
//   fdds::DataWriter* announce = dds.Writer(idl::Topic::kSessionAnnounce);
//   fdds::DataReader* join = dds.Reader(idl::Topic::kJoin);
//
// Errors (a set-up boundary, so they throw): common::Error [roadtest.dds.101]
// for an invalid session id, [roadtest.dds.104] for an invalid network,
// [roadtest.dds.105] for a discovery server with security; idl::DdsSetupError [roadtest.dds.102]
// naming the entity that could not be created. Never throws after construction except from
// Writer()/Reader().
#pragma once

#include <map>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "common/error.h"
#include "idl/network.h"
#include "idl/topics.h"

namespace roadtest::idl {

/// [roadtest.dds.102]: a DDS entity could not be created. entity() says which
/// ("participant", "SessionAnnounce writer", ...), for callers that report
/// it their own way (the SDK's Status).
class DdsSetupError : public common::Error {
 public:
  explicit DdsSetupError(std::string entity);
  const std::string& entity() const { return entity_; }

 private:
  std::string entity_;
};

/// One participant's DDS Security documents (idl/security.h issues them):
/// absolute paths. Empty identity_ca: no security (an open participant).
struct SecurityFiles {
  std::string identity_ca;           ///< CA of the identities (PEM)
  std::string identity_certificate;  ///< this participant's certificate (PEM)
  std::string private_key;           ///< its private key (PEM, PKCS#8)
  std::string permissions_ca;        ///< CA that signed governance and permissions (PEM)
  std::string governance;            ///< the domain's governance, S/MIME-signed
  std::string permissions;           ///< this participant's permissions, S/MIME-signed
  bool enabled() const { return !identity_ca.empty(); }
};

/// File names of a participant's security folder.
inline constexpr const char* kIdentityCaFile = "identity_ca.pem";
inline constexpr const char* kCertificateFile = "cert.pem";
inline constexpr const char* kPrivateKeyFile = "key.pem";
inline constexpr const char* kPermissionsCaFile = "permissions_ca.pem";
inline constexpr const char* kGovernanceFile = "governance.p7s";
inline constexpr const char* kPermissionsFile = "permissions.p7s";

/// The six files of the security folder `dir`, as absolute paths. Throws
/// common::Error [roadtest.security.704] naming the first file missing.
SecurityFiles SecurityFilesIn(const std::string& dir);

class Participant {
 public:
  struct Options {
    int domain_id = 0;
    std::string session;  ///< its partition holds every publisher and subscriber (dds.101)
    std::string name;     ///< participant name, e.g. "roadtest-proctor"
    /// Transport and discovery (idl/network.h); loopback by default.
    NetworkOptions network;
    /// DDS Security (authentication, access control, cryptography) when
    /// enabled; an open participant otherwise (`--insecure`).
    SecurityFiles security;
  };

  /// Creates the participant, one publisher and one subscriber.
  explicit Participant(const Options& options);
  /// Detaches every reader listener, then deletes every entity.
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// A writer of `topic` with WriterQos(topic), or with `qos`.
  eprosima::fastdds::dds::DataWriter* Writer(Topic topic);
  eprosima::fastdds::dds::DataWriter* Writer(Topic topic,
                                             const eprosima::fastdds::dds::DataWriterQos& qos);
  /// A reader of `topic` with ReaderQos(topic), or with `qos`; `listener`
  /// (optional, not owned) must outlive this Participant.
  eprosima::fastdds::dds::DataReader* Reader(
      Topic topic, eprosima::fastdds::dds::DataReaderListener* listener = nullptr);
  eprosima::fastdds::dds::DataReader* Reader(Topic topic,
                                             const eprosima::fastdds::dds::DataReaderQos& qos,
                                             eprosima::fastdds::dds::DataReaderListener* listener);

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }

 private:
  eprosima::fastdds::dds::Topic* TopicFor(Topic topic);
  void Release();

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<Topic, eprosima::fastdds::dds::Topic*> topics_;
  std::vector<eprosima::fastdds::dds::DataReader*> readers_;
};

/// The short name of a topic's sample type, for messages: "SessionAnnounce".
const char* TypeName(Topic topic);

}  // namespace roadtest::idl
