// Ed25519 keys and DSSE envelopes (docs/certification.md, "Signing"): the
// dossier's bytes are signed as the payload of a Dead Simple Signing Envelope
//
//   {"payloadType": "application/vnd.roadtest.dossier+json",
//    "payload": base64(body),
//    "signatures": [{"keyid": hex SHA-256 of the DER public key, "sig": base64(sig)}]}
//
// where the signature is Ed25519 over PAE(type, body) =
// "DSSEv1" SP LEN(type) SP type SP LEN(body) SP body (LEN: ASCII decimal byte count).
//
// Loading and writing keys throws roadtest::common::Error ([roadtest.signing.5xx],
// naming the file); Verify never throws and says why an envelope is rejected.
//
// Example:
//   PrivateKey key = GenerateKey();
//   WriteKeyFiles(key, "vendor.key", "vendor.key.pub");
//   std::string envelope = Sign(dossier_bytes, key);
//   VerifyResult v = Verify(envelope, LoadPublicKey("vendor.key.pub"));
//   v.ok;       // true
//   v.payload;  // == dossier_bytes
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace roadtest::reports {

/// The payloadType of a signed dossier.
inline constexpr std::string_view kDossierPayloadType = "application/vnd.roadtest.dossier+json";

namespace internal {
struct KeyHandle;  // owns an OpenSSL EVP_PKEY; defined in signing.cc
struct KeyAccess;  // signing.cc's access to the handle
}  // namespace internal

/// An Ed25519 public key. Cheap to copy (shared, immutable).
class PublicKey {
 public:
  /// Hex SHA-256 (64 lower-case digits) of the DER SubjectPublicKeyInfo: the DSSE keyid.
  std::string KeyId() const;
  /// SubjectPublicKeyInfo PEM ("-----BEGIN PUBLIC KEY-----").
  std::string Pem() const;

 private:
  explicit PublicKey(std::shared_ptr<const internal::KeyHandle> h) : handle_(std::move(h)) {}
  std::shared_ptr<const internal::KeyHandle> handle_;
  friend struct internal::KeyAccess;
};

/// An Ed25519 private key. Cheap to copy (shared, immutable).
class PrivateKey {
 public:
  PublicKey Public() const;
  std::string KeyId() const { return Public().KeyId(); }
  /// Unencrypted PKCS#8 PEM ("-----BEGIN PRIVATE KEY-----").
  std::string Pem() const;

 private:
  explicit PrivateKey(std::shared_ptr<const internal::KeyHandle> h) : handle_(std::move(h)) {}
  std::shared_ptr<const internal::KeyHandle> handle_;
  friend struct internal::KeyAccess;
};

/// A fresh key from the operating system's random source. Throws [roadtest.signing.524].
PrivateKey GenerateKey();

/// Writes the private key (PKCS#8 PEM, file mode 0600) and the public key
/// (PEM, 0644). Refuses to overwrite either file: [roadtest.signing.523].
void WriteKeyFiles(const PrivateKey& key, const std::string& private_path,
                   const std::string& public_path);

/// Reads a PEM Ed25519 key. Errors name the file: cannot read
/// [roadtest.signing.521], not a PEM key of the expected kind or not Ed25519
/// [roadtest.signing.522].
/// Loads a private key. Throws [roadtest.signing.525] when group or others
/// may read the file (mode & 077), [roadtest.signing.521/522] when it is
/// unreadable or not an Ed25519 PKCS#8 PEM.
PrivateKey LoadPrivateKey(const std::string& path);
/// A private key from PEM text held in memory (no file, so no mode check);
/// `source` names it in messages. Throws [roadtest.signing.522].
PrivateKey PrivateKeyFromPem(std::string_view pem, const std::string& source);
/// Writes (or replaces) a public key PEM file, mode 0644.
void WritePublicKeyFile(const PublicKey& key, const std::string& path);
PublicKey LoadPublicKey(const std::string& path);
/// `source` names the text in messages.
PublicKey PublicKeyFromPem(std::string_view pem, const std::string& source);

/// The DSSE pre-authentication encoding of (type, body).
std::string Pae(std::string_view payload_type, std::string_view body);

/// Signs `body` and returns the envelope's JSON text (ends with a newline).
std::string Sign(std::string_view body, const PrivateKey& key,
                 std::string_view payload_type = kDossierPayloadType);

struct VerifyResult {
  bool ok = false;
  /// Empty when ok, else one of (exact texts, docs/certification.md):
  /// "not JSON: ...", "not a DSSE envelope: ...", "payloadType is X, expected Y",
  /// "payload is not base64", "no signature by key <keyid>",
  /// "signature by key <keyid> is not base64", "signature does not verify".
  std::string reason;
  std::string payload;  ///< the verified body; empty unless ok
  std::string keyid;    ///< the key that was looked for
};

/// Checks that `envelope_text` is a DSSE envelope of `expected_type` with a
/// valid signature by `key`. Strict: unknown or missing members, wrong types
/// and non-canonical base64 are rejected, so any change to a significant byte
/// of the envelope fails (JSON whitespace between tokens is not significant).
VerifyResult Verify(std::string_view envelope_text, const PublicKey& key,
                    std::string_view expected_type = kDossierPayloadType);

/// Lower-case hex SHA-256 of a file's bytes. Throws [roadtest.signing.521].
std::string Sha256HexOfFile(const std::string& path);

/// Standard base64 (RFC 4648 section 4) with padding.
std::string Base64Encode(std::string_view bytes);
/// Strict decode: standard alphabet, padding required, length a multiple of 4,
/// no whitespace, unused trailing bits zero (so every text decodes to one
/// value and every value has one text). nullopt when not canonical base64.
std::optional<std::string> Base64Decode(std::string_view text);

/// Reads a whole file as bytes. Throws [roadtest.signing.521] naming it.
std::string ReadFileBytes(const std::string& path);

}  // namespace roadtest::reports
