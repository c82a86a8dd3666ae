#include "reports/signing.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include "common/error.h"
#include "common/json_strict.h"
#include "common/sha256.h"

namespace roadtest::reports {

namespace internal {

struct KeyHandle {
  EVP_PKEY* pkey = nullptr;
  bool has_private = false;
  KeyHandle(EVP_PKEY* k, bool priv) : pkey(k), has_private(priv) {}
  KeyHandle(const KeyHandle&) = delete;
  KeyHandle& operator=(const KeyHandle&) = delete;
  ~KeyHandle() { EVP_PKEY_free(pkey); }
};

struct KeyAccess {
  static PublicKey MakePublic(std::shared_ptr<const KeyHandle> h) {
    return PublicKey(std::move(h));
  }
  static PrivateKey MakePrivate(std::shared_ptr<const KeyHandle> h) {
    return PrivateKey(std::move(h));
  }
  static EVP_PKEY* Get(const PublicKey& k) { return k.handle_->pkey; }
  static EVP_PKEY* Get(const PrivateKey& k) { return k.handle_->pkey; }
};

}  // namespace internal

namespace {

using internal::KeyAccess;
using internal::KeyHandle;

// The OpenSSL error queue as text (and cleared), for [roadtest.signing.524].
std::string OpenSslError() {
  std::string all;
  while (unsigned long e = ERR_get_error()) {
    std::array<char, 256> buf{};
    ERR_error_string_n(e, buf.data(), buf.size());
    all += (all.empty() ? "" : "; ") + std::string(buf.data());
  }
  return all.empty() ? "unknown OpenSSL error" : all;
}

[[noreturn]] void CryptoFailure(const std::string& what) {
  throw common::Error("signing.524", what + " failed: " + OpenSslError());
}

struct BioDeleter {
  void operator()(BIO* b) const { BIO_free(b); }
};
using BioPtr = std::unique_ptr<BIO, BioDeleter>;

struct MdCtxDeleter {
  void operator()(EVP_MD_CTX* c) const { EVP_MD_CTX_free(c); }
};
using MdCtxPtr = std::unique_ptr<EVP_MD_CTX, MdCtxDeleter>;

std::string DrainBio(BIO* bio) {
  std::string out(BIO_ctrl_pending(bio), '\0');
  if (!out.empty() &&
      BIO_read(bio, out.data(), static_cast<int>(out.size())) != static_cast<int>(out.size()))
    CryptoFailure("reading a memory BIO");
  return out;
}

// Refuses to prompt for a passphrase: encrypted keys are not supported.
int NoPassphrase(char* /*buf*/, int /*size*/, int /*rwflag*/, void* /*u*/) { return -1; }

const unsigned char* Bytes(std::string_view s) {
  return reinterpret_cast<const unsigned char*>(s.data());
}

void WriteNewFile(const std::string& path, const std::string& text, mode_t mode, const char* what) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) {
    const int err = errno;
    if (err == EEXIST)
      throw common::Error("signing.523", std::string(what) + " '" + path +
                                             "' exists; refusing to overwrite a key file");
    throw common::Error("signing.523", "cannot create " + std::string(what) + " '" + path +
                                           "': " + std::strerror(err));
  }
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(path.c_str());
      throw common::Error("signing.523", "cannot write " + std::string(what) + " '" + path +
                                             "': " + std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(path.c_str());
    throw common::Error("signing.523", "cannot write " + std::string(what) + " '" + path +
                                           "': " + std::strerror(err));
  }
}

bool FileExists(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0;
}

std::shared_ptr<const KeyHandle> ReadPemKey(std::string_view pem, const std::string& source,
                                            bool want_private) {
  BioPtr bio(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())));
  if (!bio) CryptoFailure("BIO_new_mem_buf");
  EVP_PKEY* pkey = want_private ? PEM_read_bio_PrivateKey(bio.get(), nullptr, NoPassphrase, nullptr)
                                : PEM_read_bio_PUBKEY(bio.get(), nullptr, NoPassphrase, nullptr);
  ERR_clear_error();
  const char* kind = want_private ? "private" : "public";
  if (pkey == nullptr) {
    std::string hint;
    if (!want_private && pem.find("PRIVATE KEY-----") != std::string_view::npos)
      hint = " (it holds a private key; pass the public key file, KEY.pub)";
    else if (want_private && pem.find("ENCRYPTED PRIVATE KEY-----") != std::string_view::npos)
      hint = " (encrypted private keys are not supported)";
    else if (want_private && pem.find("PUBLIC KEY-----") != std::string_view::npos)
      hint = " (it holds a public key; pass the private key file)";
    throw common::Error("signing.522",
                        "key file '" + source + "': not a PEM " + kind + " key" + hint);
  }
  auto handle = std::make_shared<const KeyHandle>(pkey, want_private);
  if (EVP_PKEY_get_id(pkey) != EVP_PKEY_ED25519)
    throw common::Error("signing.522", "key file '" + source + "': the " + kind + " key is " +
                                           std::string(OBJ_nid2sn(EVP_PKEY_get_id(pkey))) +
                                           ", expected ED25519");
  return handle;
}

std::string LineColumn(std::string_view text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

VerifyResult Reject(VerifyResult r, std::string reason) {
  r.ok = false;
  r.reason = std::move(reason);
  r.payload.clear();
  return r;
}

}  // namespace

// --- keys -------------------------------------------------------------------

std::string PublicKey::KeyId() const {
  EVP_PKEY* pkey = KeyAccess::Get(*this);
  const int n = i2d_PUBKEY(pkey, nullptr);
  if (n <= 0) CryptoFailure("i2d_PUBKEY");
  std::string der(static_cast<std::size_t>(n), '\0');
  unsigned char* p = reinterpret_cast<unsigned char*>(der.data());
  if (i2d_PUBKEY(pkey, &p) != n) CryptoFailure("i2d_PUBKEY");
  return common::Sha256Hex(der);
}

std::string PublicKey::Pem() const {
  BioPtr bio(BIO_new(BIO_s_mem()));
  if (!bio || PEM_write_bio_PUBKEY(bio.get(), KeyAccess::Get(*this)) != 1)
    CryptoFailure("PEM_write_bio_PUBKEY");
  return DrainBio(bio.get());
}

PublicKey PrivateKey::Public() const {
  // Round-trip through DER so the public key holds no private material.
  EVP_PKEY* pkey = KeyAccess::Get(*this);
  const int n = i2d_PUBKEY(pkey, nullptr);
  if (n <= 0) CryptoFailure("i2d_PUBKEY");
  std::vector<unsigned char> der(static_cast<std::size_t>(n));
  unsigned char* p = der.data();
  if (i2d_PUBKEY(pkey, &p) != n) CryptoFailure("i2d_PUBKEY");
  const unsigned char* q = der.data();
  EVP_PKEY* pub = d2i_PUBKEY(nullptr, &q, n);
  if (pub == nullptr) CryptoFailure("d2i_PUBKEY");
  return KeyAccess::MakePublic(std::make_shared<const KeyHandle>(pub, false));
}

std::string PrivateKey::Pem() const {
  BioPtr bio(BIO_new(BIO_s_mem()));
  if (!bio || PEM_write_bio_PrivateKey(bio.get(), KeyAccess::Get(*this), nullptr, nullptr, 0,
                                       nullptr, nullptr) != 1)
    CryptoFailure("PEM_write_bio_PrivateKey");
  return DrainBio(bio.get());
}

PrivateKey GenerateKey() {
  EVP_PKEY* pkey = EVP_PKEY_Q_keygen(nullptr, nullptr, "ED25519");
  if (pkey == nullptr) CryptoFailure("Ed25519 key generation");
  return KeyAccess::MakePrivate(std::make_shared<const KeyHandle>(pkey, true));
}

void WriteKeyFiles(const PrivateKey& key, const std::string& private_path,
                   const std::string& public_path) {
  if (private_path == public_path)
    throw common::Error("signing.523",
                        "private and public key file are the same path '" + private_path + "'");
  // Check both first so that a refusal leaves nothing behind.
  if (FileExists(private_path))
    throw common::Error("signing.523", "private key file '" + private_path +
                                           "' exists; refusing to overwrite a key file");
  if (FileExists(public_path))
    throw common::Error("signing.523", "public key file '" + public_path +
                                           "' exists; refusing to overwrite a key file");
  const std::string private_pem = key.Pem();
  const std::string public_pem = key.Public().Pem();
  WriteNewFile(private_path, private_pem, 0600, "private key file");
  try {
    WriteNewFile(public_path, public_pem, 0644, "public key file");
  } catch (...) {
    ::unlink(private_path.c_str());
    throw;
  }
}

void WritePublicKeyFile(const PublicKey& key, const std::string& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);  // a public key may be replaced
  WriteNewFile(path, key.Pem(), 0644, "public key file");
}

PrivateKey PrivateKeyFromPem(std::string_view pem, const std::string& source) {
  return KeyAccess::MakePrivate(ReadPemKey(pem, source, /*want_private=*/true));
}

PrivateKey LoadPrivateKey(const std::string& path) {
  PrivateKey key = PrivateKeyFromPem(ReadFileBytes(path), path);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && (st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    throw common::Error("signing.525", "private key file '" + path + "' has mode " + mode +
                                           ": others on the host could read it and sign "
                                           "anything; chmod 600 it (or make a new key)");
  }
  return key;
}

PublicKey LoadPublicKey(const std::string& path) {
  const std::string pem = ReadFileBytes(path);
  return PublicKeyFromPem(pem, path);
}

PublicKey PublicKeyFromPem(std::string_view pem, const std::string& source) {
  return KeyAccess::MakePublic(ReadPemKey(pem, source, /*want_private=*/false));
}

// --- DSSE -------------------------------------------------------------------

std::string Pae(std::string_view payload_type, std::string_view body) {
  std::string s = "DSSEv1 ";
  s += std::to_string(payload_type.size());
  s += ' ';
  s += payload_type;
  s += ' ';
  s += std::to_string(body.size());
  s += ' ';
  s += body;
  return s;
}

std::string Sign(std::string_view body, const PrivateKey& key, std::string_view payload_type) {
  const std::string pae = Pae(payload_type, body);
  MdCtxPtr ctx(EVP_MD_CTX_new());
  if (!ctx || EVP_DigestSignInit(ctx.get(), nullptr, nullptr, nullptr, KeyAccess::Get(key)) != 1)
    CryptoFailure("EVP_DigestSignInit");
  std::size_t sig_len = 0;
  if (EVP_DigestSign(ctx.get(), nullptr, &sig_len, Bytes(pae), pae.size()) != 1)
    CryptoFailure("EVP_DigestSign");
  std::string sig(sig_len, '\0');
  if (EVP_DigestSign(ctx.get(), reinterpret_cast<unsigned char*>(sig.data()), &sig_len, Bytes(pae),
                     pae.size()) != 1)
    CryptoFailure("EVP_DigestSign");
  sig.resize(sig_len);

  nlohmann::ordered_json env;
  env["payloadType"] = std::string(payload_type);
  env["payload"] = Base64Encode(body);
  env["signatures"] =
      nlohmann::ordered_json::array({{{"keyid", key.KeyId()}, {"sig", Base64Encode(sig)}}});
  return env.dump(2) + "\n";
}

VerifyResult Verify(std::string_view envelope_text, const PublicKey& key,
                    std::string_view expected_type) {
  VerifyResult r;
  r.keyid = key.KeyId();
  nlohmann::json env;
  // Duplicate members are rejected (nlohmann keeps the last one, which would
  // let a second "payload" hide behind the first), and so is deep nesting.
  try {
    env = common::ParseJsonStrict(envelope_text);
  } catch (const nlohmann::json::parse_error& e) {
    return Reject(r, "not JSON: syntax error at " + LineColumn(envelope_text, e.byte));
  } catch (const common::JsonStrictError& e) {
    if (e.kind() == common::JsonStrictError::Kind::kDuplicateKey)
      return Reject(r, "not a DSSE envelope: duplicate member \"" + e.key_path() + "\"");
    return Reject(r, "not a DSSE envelope: nested deeper than " +
                         std::to_string(common::kMaxJsonDepth) + " levels at line " +
                         std::to_string(e.line()) + ", column " + std::to_string(e.column()));
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double
    return Reject(r, std::string("not JSON: ") + e.what());
  }
  if (!env.is_object()) return Reject(r, "not a DSSE envelope: not a JSON object");
  for (const auto& [k, v] : env.items())
    if (k != "payloadType" && k != "payload" && k != "signatures")
      return Reject(r, "not a DSSE envelope: unknown member \"" + k + "\"");
  for (const char* k : {"payloadType", "payload", "signatures"})
    if (!env.contains(k))
      return Reject(r, std::string("not a DSSE envelope: missing member \"") + k + "\"");

  const auto& type = env["payloadType"];
  if (!type.is_string()) return Reject(r, "not a DSSE envelope: payloadType is not a string");
  if (type.get<std::string>() != expected_type)
    return Reject(
        r, "payloadType is " + type.dump() + ", expected \"" + std::string(expected_type) + "\"");

  const auto& payload_text = env["payload"];
  if (!payload_text.is_string()) return Reject(r, "not a DSSE envelope: payload is not a string");
  const std::optional<std::string> body = Base64Decode(payload_text.get<std::string>());
  if (!body) return Reject(r, "payload is not base64");

  const auto& sigs = env["signatures"];
  if (!sigs.is_array() || sigs.empty())
    return Reject(r, "not a DSSE envelope: signatures is not a non-empty array");
  std::vector<std::string> mine;
  for (std::size_t i = 0; i < sigs.size(); ++i) {
    const auto& s = sigs[i];
    const std::string where = "signatures[" + std::to_string(i) + "]";
    if (!s.is_object()) return Reject(r, "not a DSSE envelope: " + where + " is not an object");
    for (const auto& [k, v] : s.items())
      if (k != "keyid" && k != "sig")
        return Reject(r, "not a DSSE envelope: unknown member " + where + ".\"" + k + "\"");
    if (!s.contains("keyid") || !s["keyid"].is_string())
      return Reject(r, "not a DSSE envelope: " + where + ".keyid is missing or not a string");
    if (!s.contains("sig") || !s["sig"].is_string())
      return Reject(r, "not a DSSE envelope: " + where + ".sig is missing or not a string");
    if (s["keyid"].get<std::string>() == r.keyid) mine.push_back(s["sig"].get<std::string>());
  }
  if (mine.empty()) return Reject(r, "no signature by key " + r.keyid);

  const std::string pae = Pae(expected_type, *body);
  for (const std::string& sig_text : mine) {
    const std::optional<std::string> sig = Base64Decode(sig_text);
    if (!sig) return Reject(r, "signature by key " + r.keyid + " is not base64");
    MdCtxPtr ctx(EVP_MD_CTX_new());
    if (!ctx ||
        EVP_DigestVerifyInit(ctx.get(), nullptr, nullptr, nullptr, KeyAccess::Get(key)) != 1) {
      ERR_clear_error();
      return Reject(r, "signature does not verify");
    }
    const int rc = EVP_DigestVerify(ctx.get(), Bytes(*sig), sig->size(), Bytes(pae), pae.size());
    ERR_clear_error();
    if (rc == 1) {
      r.ok = true;
      r.reason.clear();
      r.payload = *body;
      return r;
    }
  }
  return Reject(r, "signature does not verify");
}

// --- hashing, base64, files -------------------------------------------------

std::string Sha256HexOfFile(const std::string& path) {
  return common::Sha256Hex(ReadFileBytes(path));
}

std::string Base64Encode(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest == 1) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (rest == 2) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::optional<std::string> Base64Decode(std::string_view text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  if (text.size() % 4 != 0) return std::nullopt;
  std::string out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    int pad = 0;
    if (last && text[i + 3] == '=') pad = text[i + 2] == '=' ? 2 : 1;
    std::array<int, 4> v{};
    for (int j = 0; j < 4 - pad; ++j) {
      v[j] = value(text[i + j]);
      if (v[j] < 0) return std::nullopt;
    }
    const unsigned bits = (static_cast<unsigned>(v[0]) << 18) |
                          (static_cast<unsigned>(v[1]) << 12) | (static_cast<unsigned>(v[2]) << 6) |
                          static_cast<unsigned>(v[3]);
    // Canonical: the bits below the last encoded byte must be zero.
    if (pad == 2 && (bits & 0xffff) != 0) return std::nullopt;
    if (pad == 1 && (bits & 0xff) != 0) return std::nullopt;
    out += static_cast<char>((bits >> 16) & 0xff);
    if (pad < 2) out += static_cast<char>((bits >> 8) & 0xff);
    if (pad < 1) out += static_cast<char>(bits & 0xff);
  }
  return out;
}

std::string ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw common::Error("signing.521", "cannot read file '" + path + "': " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw common::Error("signing.521", "cannot read file '" + path + "'");
  return ss.str();
}

}  // namespace roadtest::reports
