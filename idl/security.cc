#include "idl/security.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <memory>
#include <vector>

#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include "common/error.h"
#include "idl/participant.h"
#include "idl/topics.h"

namespace roadtest::idl {
namespace {

namespace fs = std::filesystem;

constexpr int kSecondsPerDay = 24 * 3600;
// Certificates and grants start this long before now: clocks of the
// processes of one host agree, but a grant must already hold when read.
constexpr int kBackdateS = 3600;
// Every DDS domain id whose ports fit in 16 bits (vessel_sdk/internal/convert.h).
constexpr int kMaxDomainId = 232;

// ------------------------------------------------------------ OpenSSL

struct Free {
  void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
  void operator()(X509* p) const { X509_free(p); }
  void operator()(BIO* p) const { BIO_free(p); }
  void operator()(PKCS7* p) const { PKCS7_free(p); }
  void operator()(BIGNUM* p) const { BN_free(p); }
  void operator()(X509_EXTENSION* p) const { X509_EXTENSION_free(p); }
};
template <typename T>
using Ptr = std::unique_ptr<T, Free>;

[[noreturn]] void Fail(const std::string& what) {
  std::string detail;
  while (const unsigned long e = ERR_get_error()) {
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    detail += (detail.empty() ? "" : "; ") + std::string(buf);
  }
  throw common::Error("security.703",
                      what + " failed" + (detail.empty() ? "" : " (" + detail + ")"));
}

template <typename T>
T* Check(T* p, const char* what) {
  if (p == nullptr) Fail(what);
  return p;
}
void Check(int ok, const char* what) {
  if (ok != 1) Fail(what);
}

std::string Drain(BIO* bio) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio, &data);
  return std::string(data, static_cast<std::size_t>(n));
}

Ptr<EVP_PKEY> NewKey() { return Ptr<EVP_PKEY>(Check(EVP_EC_gen("P-256"), "EVP_EC_gen(P-256)")); }

void AddExtension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  Ptr<X509_EXTENSION> ext(
      Check(X509V3_EXT_conf_nid(nullptr, &ctx, nid, value), "X509V3_EXT_conf_nid"));
  Check(X509_add_ext(cert, ext.get(), -1), "X509_add_ext");
}

// A certificate of `key` with subject O=roadtest[,OU=ou],CN=cn, signed by
// `issuer` (self-signed when null). The CA's key usage must include
// digitalSignature: it also S/MIME-signs governance and permissions.
Ptr<X509> NewCertificate(EVP_PKEY* key, const std::string& cn, const std::string& ou, X509* issuer,
                         EVP_PKEY* issuer_key, int days, bool ca) {
  Ptr<X509> x(Check(X509_new(), "X509_new"));
  Check(X509_set_version(x.get(), 2), "X509_set_version");
  Ptr<BIGNUM> serial(Check(BN_new(), "BN_new"));
  Check(BN_rand(serial.get(), 64, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY), "BN_rand");
  Check(BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(x.get())) != nullptr ? 1 : 0,
        "BN_to_ASN1_INTEGER");
  Check(X509_gmtime_adj(X509_getm_notBefore(x.get()), -kBackdateS) != nullptr ? 1 : 0,
        "X509_gmtime_adj");
  Check(X509_gmtime_adj(X509_getm_notAfter(x.get()), static_cast<long>(days) * kSecondsPerDay) !=
                nullptr
            ? 1
            : 0,
        "X509_gmtime_adj");
  Check(X509_set_pubkey(x.get(), key), "X509_set_pubkey");
  X509_NAME* name = X509_get_subject_name(x.get());
  auto add = [&](const char* field, const std::string& value) {
    Check(X509_NAME_add_entry_by_txt(name, field, MBSTRING_ASC,
                                     reinterpret_cast<const unsigned char*>(value.c_str()), -1, -1,
                                     0),
          "X509_NAME_add_entry_by_txt");
  };
  add("O", "roadtest");
  if (!ou.empty()) add("OU", ou);
  add("CN", cn);
  X509* signer = issuer != nullptr ? issuer : x.get();
  Check(X509_set_issuer_name(x.get(), X509_get_subject_name(signer)), "X509_set_issuer_name");
  if (ca) {
    AddExtension(x.get(), signer, NID_basic_constraints, "critical,CA:TRUE");
    AddExtension(x.get(), signer, NID_key_usage, "critical,digitalSignature,keyCertSign,cRLSign");
    AddExtension(x.get(), signer, NID_subject_key_identifier, "hash");
  } else {
    AddExtension(x.get(), signer, NID_basic_constraints, "critical,CA:FALSE");
    AddExtension(x.get(), signer, NID_key_usage, "critical,digitalSignature,keyAgreement");
    AddExtension(x.get(), signer, NID_subject_key_identifier, "hash");
    AddExtension(x.get(), signer, NID_authority_key_identifier, "keyid:always");
  }
  if (X509_sign(x.get(), issuer_key != nullptr ? issuer_key : key, EVP_sha256()) <= 0)
    Fail("X509_sign");
  return x;
}

std::string KeyPem(EVP_PKEY* key) {
  Ptr<BIO> b(Check(BIO_new(BIO_s_mem()), "BIO_new"));
  Check(PEM_write_bio_PrivateKey(b.get(), key, nullptr, nullptr, 0, nullptr, nullptr),
        "PEM_write_bio_PrivateKey");
  return Drain(b.get());
}

std::string CertPem(X509* x) {
  Ptr<BIO> b(Check(BIO_new(BIO_s_mem()), "BIO_new"));
  Check(PEM_write_bio_X509(b.get(), x), "PEM_write_bio_X509");
  return Drain(b.get());
}

// The subject as Fast DDS compares it with a grant's subject_name: RFC 2253.
std::string Rfc2253(X509* x) {
  Ptr<BIO> b(Check(BIO_new(BIO_s_mem()), "BIO_new"));
  if (X509_NAME_print_ex(b.get(), X509_get_subject_name(x), 0,
                         XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB) < 0)
    Fail("X509_NAME_print_ex");
  return Drain(b.get());
}

// S/MIME signature (text/plain, detached), as Fast DDS verifies documents.
std::string SmimeSign(const std::string& document, X509* ca, EVP_PKEY* ca_key) {
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  Ptr<BIO> in(Check(BIO_new_mem_buf(document.data(), static_cast<int>(document.size())),
                    "BIO_new_mem_buf"));
  Ptr<PKCS7> p7(Check(PKCS7_sign(ca, ca_key, nullptr, in.get(), flags), "PKCS7_sign"));
  Ptr<BIO> out(Check(BIO_new(BIO_s_mem()), "BIO_new"));
  Check(SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags), "SMIME_write_PKCS7");
  return Drain(out.get());
}

// ------------------------------------------------------------ files

void MakePrivateDir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || ::chmod(dir.c_str(), 0700) != 0)
    throw common::Error("security.703", dir.string() + ": cannot create a private folder (" +
                                            (ec ? ec.message() : std::strerror(errno)) + ")");
}

// Creates `path` anew with `mode` (never follows or reuses an existing file).
void WriteNew(const fs::path& path, const std::string& text, mode_t mode) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  bool ok = fd >= 0;
  for (std::size_t done = 0; ok && done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) done += static_cast<std::size_t>(n);
  }
  const int err = errno;
  if (fd >= 0 && ::close(fd) != 0) ok = false;
  if (!ok) {
    if (fd >= 0) ::unlink(path.c_str());
    throw common::Error("security.703",
                        path.string() + ": cannot write (" + std::strerror(err) + ")");
  }
}

// Replaces `path` (the session's credentials are issued anew each run).
void WriteFresh(const fs::path& path, const std::string& text, mode_t mode) {
  std::error_code ec;
  fs::remove(path, ec);
  WriteNew(path, text, mode);
}

template <typename T, typename Reader>
Ptr<T> ReadPem(const fs::path& path, Reader read) {
  Ptr<BIO> b(BIO_new_file(path.c_str(), "r"));
  if (!b)
    throw common::Error("security.701", path.string() +
                                            ": cannot read the road-test CA (create one with "
                                            "`roadtest ca init`)");
  T* p = read(b.get(), nullptr, nullptr, nullptr);
  if (p == nullptr) throw common::Error("security.701", path.string() + ": not a PEM file");
  return Ptr<T>(p);
}

// Local time "YYYY-MM-DDTHH:MM:SS", the format Fast DDS parses grants with.
std::string LocalTime(std::time_t t) {
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

// ------------------------------------------------------------ documents

// What each party may publish and subscribe (docs/dds.md, "Security").
struct Access {
  std::vector<Topic> publish, subscribe;
};
Access AccessOf(Party party) {
  switch (party) {
    case Party::kProctor:
      return {{Topic::kSessionAnnounce, Topic::kAssignment, Topic::kClockTick, Topic::kVesselState,
               Topic::kPerception, Topic::kTruthFrame},
              // SessionAnnounce: to find another proctor of the session (dds.103).
              {Topic::kJoin, Topic::kHelmCommand, Topic::kVesselState, Topic::kSessionAnnounce,
               Topic::kRiskAssessment}};
    case Party::kEvaluator:
      return {{Topic::kEvaluatorAlert, Topic::kEncounterResult},
              {Topic::kSessionAnnounce, Topic::kJoin, Topic::kAssignment, Topic::kTruthFrame}};
    case Party::kVessel:
      break;
  }
  return {{Topic::kJoin, Topic::kHelmCommand, Topic::kVesselState, Topic::kRiskAssessment},
          {Topic::kSessionAnnounce, Topic::kAssignment, Topic::kClockTick, Topic::kPerception}};
}

std::string Domains() {
  return "<domains><id_range><min>0</min><max>" + std::to_string(kMaxDomainId) +
         "</max></id_range></domains>";
}

// One allow_rule per topic: Fast DDS pools the blocks of one rule.
std::string Rule(const char* verb, std::string_view topic, std::string_view partition) {
  return "      <allow_rule>\n        " + Domains() + "\n        <" + verb +
         ">\n          <topics><topic>" + std::string(topic) +
         "</topic></topics>\n          <partitions><partition>" + std::string(partition) +
         "</partition></partitions>\n        </" + verb + ">\n      </allow_rule>\n";
}

constexpr const char* kXmlHead =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"";

}  // namespace

std::string GovernanceXml() {
  // Only authenticated participants; every RTPS message signed with origin
  // authentication (receiver-specific MACs), discovery and liveliness
  // signed, every topic under read and write access control.
  return std::string(kXmlHead) +
         " xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-Security/20170901/"
         "omg_shared_ca_governance.xsd\">\n"
         "  <domain_access_rules>\n"
         "    <domain_rule>\n"
         "      " +
         Domains() +
         "\n"
         "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>SIGN</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>SIGN</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>SIGN_WITH_ORIGIN_AUTHENTICATION</rtps_protection_kind>\n"
         "      <topic_access_rules>\n"
         "        <topic_rule>\n"
         "          <topic_expression>*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>NONE</metadata_protection_kind>\n"
         "          <data_protection_kind>NONE</data_protection_kind>\n"
         "        </topic_rule>\n"
         "      </topic_access_rules>\n"
         "    </domain_rule>\n"
         "  </domain_access_rules>\n"
         "</dds>\n";
}

std::string PermissionsXml(Party party, std::string_view session, std::string_view subject,
                           std::string_view not_before, std::string_view not_after) {
  const std::string partition = PartitionFor(session);
  const Access access = AccessOf(party);
  std::string rules;
  for (Topic t : access.publish) rules += Rule("publish", TopicName(t), partition);
  for (Topic t : access.subscribe) rules += Rule("subscribe", TopicName(t), partition);
  // A vessel may be a ROS 2 node, and rmw_fastrtps creates a writer and a
  // reader of its graph topic in every participant, which no option turns
  // off; without these two rules an SROS2 node cannot start at all
  // (docs/dds.md, "Security: what an SROS2 node does"). No road-test party
  // reads it, so the grant gives the vessel nothing to forge.
  if (party == Party::kVessel) {
    rules += Rule("publish", kRosDiscoveryInfoTopic, partition);
    rules += Rule("subscribe", kRosDiscoveryInfoTopic, partition);
  }
  return std::string(kXmlHead) +
         " xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-Security/20170901/"
         "omg_shared_ca_permissions.xsd\">\n"
         "  <permissions>\n"
         "    <grant name=\"roadtest-" +
         kPartyNames.Name(party) + "-" + std::string(session) +
         "\">\n"
         "      <subject_name>" +
         std::string(subject) +
         "</subject_name>\n"
         "      <validity>\n"
         "        <not_before>" +
         std::string(not_before) +
         "</not_before>\n"
         "        <not_after>" +
         std::string(not_after) + "</not_after>\n      </validity>\n" + rules +
         "      <default>DENY</default>\n"
         "    </grant>\n"
         "  </permissions>\n"
         "</dds>\n";
}

bool HasCa(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir) / kCaCertFile, ec) &&
         fs::is_regular_file(fs::path(dir) / kCaKeyFile, ec);
}

namespace {

// Holds an exclusive flock(2) on DIR/ca.lock for its lifetime, so that two
// first runs on one host (or `ca init` beside a run) cannot interleave the
// writing of one CA with the checking or reading of it.
class CaLock {
 public:
  explicit CaLock(const fs::path& dir) {
    const fs::path path = dir / kCaLockFile;
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
    int rc = fd_ < 0 ? -1 : 0;
    while (rc == 0 && (rc = ::flock(fd_, LOCK_EX)) != 0 && errno == EINTR) rc = 0;
    if (rc != 0) {
      const int err = errno;
      if (fd_ >= 0) ::close(fd_);
      throw common::Error("security.703", path.string() + ": cannot lock the CA folder (" +
                                              std::strerror(err) + ")");
    }
  }
  ~CaLock() { ::close(fd_); }  // closing releases the lock
  CaLock(const CaLock&) = delete;
  CaLock& operator=(const CaLock&) = delete;

 private:
  int fd_ = -1;
};

// Writes a new CA into `base`; the caller holds its lock.
void CreateCaLocked(const fs::path& base, int days) {
  std::error_code ec;
  if (fs::exists(base / kCaCertFile, ec) || fs::exists(base / kCaKeyFile, ec))
    throw common::Error("security.702", base.string() +
                                            ": a road-test CA is already there; it is never "
                                            "overwritten");
  const Ptr<EVP_PKEY> key = NewKey();
  const Ptr<X509> cert =
      NewCertificate(key.get(), "roadtest CA", "", nullptr, nullptr, days, /*ca=*/true);
  WriteNew(base / kCaKeyFile, KeyPem(key.get()), 0600);
  WriteNew(base / kCaCertFile, CertPem(cert.get()), 0644);
}

}  // namespace

void CreateCa(const std::string& dir, int days) {
  const fs::path base(dir);
  MakePrivateDir(base);
  const CaLock lock(base);
  CreateCaLocked(base, days);
}

bool EnsureCa(const std::string& dir, int days) {
  const fs::path base(dir);
  MakePrivateDir(base);
  const CaLock lock(base);
  if (HasCa(dir)) return false;
  CreateCaLocked(base, days);
  return true;
}

void IssueSessionCredentials(const std::string& ca_dir, const std::string& session,
                             const std::string& out_dir, int valid_days) {
  (void)PartitionFor(session);  // validates the id (dds.101)
  const fs::path ca_base(ca_dir);
  const Ptr<X509> ca = ReadPem<X509>(ca_base / kCaCertFile, PEM_read_bio_X509);
  const Ptr<EVP_PKEY> ca_key = ReadPem<EVP_PKEY>(ca_base / kCaKeyFile, PEM_read_bio_PrivateKey);
  const std::string ca_pem = CertPem(ca.get());
  const std::string governance = SmimeSign(GovernanceXml(), ca.get(), ca_key.get());
  const std::time_t now = std::time(nullptr);
  const std::string not_before = LocalTime(now - kBackdateS);
  const std::string not_after =
      LocalTime(now + static_cast<std::time_t>(valid_days) * kSecondsPerDay);
  MakePrivateDir(out_dir);
  for (const auto& entry : kPartyNames.entries()) {
    const fs::path dir = fs::path(out_dir) / entry.name;
    MakePrivateDir(dir);
    const Ptr<EVP_PKEY> key = NewKey();
    const Ptr<X509> cert = NewCertificate(key.get(), std::string("roadtest-") + entry.name, session,
                                          ca.get(), ca_key.get(), valid_days, false);
    const std::string permissions =
        PermissionsXml(entry.value, session, Rfc2253(cert.get()), not_before, not_after);
    WriteFresh(dir / kPrivateKeyFile, KeyPem(key.get()), 0600);
    WriteFresh(dir / kCertificateFile, CertPem(cert.get()), 0600);
    WriteFresh(dir / kIdentityCaFile, ca_pem, 0600);
    WriteFresh(dir / kPermissionsCaFile, ca_pem, 0600);
    WriteFresh(dir / kGovernanceFile, governance, 0600);
    WriteFresh(dir / kPermissionsFile, SmimeSign(permissions, ca.get(), ca_key.get()), 0600);
  }
}

}  // namespace roadtest::idl
