// DDS Security credentials for a road test (OMG DDS Security 1.1 as Fast
// DDS 2.9's built-in plugins implement it: PKI-DH authentication,
// Access-Permissions access control, AES-GCM-GMAC cryptography). A road-test
// certificate authority (CA) issues, per session, an identity and a signed
// permissions document for each party, and one signed governance document:
//
//   CA dir     ca.pem (ECDSA P-256, the identity and the permissions CA), ca.key.pem (0600)
//   session    <dir>/proctor/, <dir>/evaluator/, <dir>/vessel/, each with the six files of
//              idl::SecurityFiles (participant.h)
//
// Permissions follow the road-test protocol (docs/dds.md): in the partition
// of the session only (roadtest/<session>), the proctor alone writes
// announcements, assignments, clock ticks, vessel states, perception and
// truth frames; the vessel under test writes its Join, helm commands and
// self-reported state (and, for a ROS 2 node, its graph topic
// ros_discovery_info); the evaluator writes alerts and results; every
// other write or read is denied. The governance admits only authenticated
// participants, signs discovery and liveliness, and signs every RTPS
// message with origin authentication, so no participant can forge another's.
//
// Example:
//   CreateCa("/home/me/.config/roadtest/ca");
//   IssueSessionCredentials("/home/me/.config/roadtest/ca", "run-42", "OUT/security");
//   idl::Participant dds({.session = "run-42",
//                         .security = SecurityFilesIn("OUT/security/proctor")});
//
// Errors are common::Error [roadtest.security.7xx] naming the file.
#pragma once

#include <string>
#include <string_view>

#include "common/enum_names.h"

namespace roadtest::idl {

/// The parties of a road test, each with its own identity and permissions.
enum class Party { kProctor, kEvaluator, kVessel };
inline constexpr common::EnumNames<Party, 3> kPartyNames{{{
    {Party::kProctor, "proctor"},
    {Party::kEvaluator, "evaluator"},
    {Party::kVessel, "vessel"},
}}};

/// The graph topic every ROS 2 (rmw_fastrtps) participant writes and reads;
/// the vessel's permissions allow it so that an SROS2 node can be the vessel.
inline constexpr const char* kRosDiscoveryInfoTopic = "ros_discovery_info";

/// Files of a CA folder.
inline constexpr const char* kCaCertFile = "ca.pem";
inline constexpr const char* kCaKeyFile = "ca.key.pem";
/// The lock file of a CA folder: creating or checking a CA holds an
/// exclusive flock(2) on it, so concurrent first runs cannot race.
inline constexpr const char* kCaLockFile = "ca.lock";

/// Creates a new CA in `dir` (created, mode 0700): an ECDSA P-256 key
/// (PKCS#8, mode 0600) and a self-signed certificate valid `days` days.
/// Throws [roadtest.security.702] when `dir` already holds a CA (never
/// overwritten), [roadtest.security.703] when a file cannot be written or
/// OpenSSL fails.
void CreateCa(const std::string& dir, int days = 3650);

/// Creates a CA in `dir` as CreateCa does unless both its files are
/// already there; returns true when it created one. The check and the
/// creation hold the folder's lock, so of several processes calling this
/// at once on a fresh host exactly one creates the CA and the others
/// return false once it is complete. Throws [roadtest.security.702] when
/// only one of the two files is there (a CA half made by hand or by a
/// crash is never completed or overwritten), [roadtest.security.703] as
/// CreateCa.
bool EnsureCa(const std::string& dir, int days = 3650);

/// True when `dir` holds both CA files.
bool HasCa(const std::string& dir);

/// Issues the credentials of session `session` (an idl::IsValidId id)
/// from the CA in `ca_dir` into `out_dir`/<party>/ for every Party: key,
/// certificate (CN=roadtest-<party>,OU=<session>,O=roadtest), the CA as
/// identity and permissions CA, the governance and the party's
/// permissions, both S/MIME-signed by the CA. Valid from an hour ago for
/// `valid_days`. Folders are 0700, keys 0600. Throws [roadtest.security.701]
/// for a missing or unreadable CA, [roadtest.dds.101] for an invalid
/// session id, [roadtest.security.703] for a write or OpenSSL failure.
void IssueSessionCredentials(const std::string& ca_dir, const std::string& session,
                             const std::string& out_dir, int valid_days = 7);

/// The permissions document of `party` in `session` for the certificate
/// subject `subject` (RFC 2253), unsigned (for tests and docs).
std::string PermissionsXml(Party party, std::string_view session, std::string_view subject,
                           std::string_view not_before, std::string_view not_after);

/// The governance document, unsigned.
std::string GovernanceXml();

}  // namespace roadtest::idl
