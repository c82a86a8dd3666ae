// Confirms the DSSE/Ed25519 contract of reports/signing.h: PAE bytes, strict
// base64, key files, sign/verify round trip, and that changing any single
// significant byte of an envelope makes verification fail, each with the
// pinned reason; JSON whitespace between tokens is not significant.
#include "reports/signing.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/sha256.h"
#include "tests/reports/fixtures.h"

namespace roadtest::reports {
namespace {

namespace fs = std::filesystem;

using testing::TempDir;

void WriteText(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

// A body of ~1 KB so the envelope stays under 4 KB and every byte can be flipped.
std::string SampleBody() {
  std::string b = "{\"schema\": \"roadtest.dossier/1\", \"lines\": [";
  for (int i = 0; i < 30; ++i)
    b += (i ? ", " : "") + std::string("\"line ") + std::to_string(i) + " of the dossier\"";
  return b + "]}\n";
}

TEST(DssePae, MatchesTheDsseDefinition) {
  // "DSSEv1" SP LEN(type) SP type SP LEN(body) SP body; LEN in ASCII decimal bytes.
  EXPECT_EQ(Pae("http://example.com/HelloWorld", "hello world"),
            "DSSEv1 29 http://example.com/HelloWorld 11 hello world");
  EXPECT_EQ(Pae("", ""), "DSSEv1 0  0 ");
  // The dossier type is 37 bytes.
  EXPECT_EQ(Pae(kDossierPayloadType, "{}"), "DSSEv1 37 application/vnd.roadtest.dossier+json 2 {}");
}

TEST(SigningBase64, EncodesRfc4648Vectors) {
  EXPECT_EQ(Base64Encode(""), "");
  EXPECT_EQ(Base64Encode("f"), "Zg==");
  EXPECT_EQ(Base64Encode("fo"), "Zm8=");
  EXPECT_EQ(Base64Encode("foo"), "Zm9v");
  EXPECT_EQ(Base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64Encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64Encode(std::string("\xff\xfe\x00", 3)), "//4A");
}

TEST(SigningBase64, DecodesCanonicalTextOnly) {
  EXPECT_EQ(Base64Decode("Zm9vYmE="), "fooba");
  EXPECT_EQ(Base64Decode("//4A"), std::string("\xff\xfe\x00", 3));
  EXPECT_EQ(Base64Decode(""), "");
  for (const char* bad : {"Zm9", "Zm9vY", "Zg", "Zh==", "Zm9=", "Zm 9v", "Zm9v\n", "Z===", "=Zm9",
                          "Zg==Zg==", "Zm-v", "Zm_v", "Zm9v===="}) {
    SCOPED_TRACE(bad);
    EXPECT_FALSE(Base64Decode(bad).has_value());
  }
}

TEST(SigningSha256, HexOfKnownInputs) {
  EXPECT_EQ(common::Sha256Hex(""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(common::Sha256Hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  const fs::path d = TempDir("sha");
  WriteText(d / "abc.txt", "abc");
  EXPECT_EQ(Sha256HexOfFile((d / "abc.txt").string()), common::Sha256Hex("abc"));
  try {
    Sha256HexOfFile((d / "missing.txt").string());
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_EQ(e.id(), "roadtest.signing.521");
    EXPECT_NE(std::string(e.what()).find("missing.txt"), std::string::npos) << e.what();
  }
}

TEST(SigningKeys, WriteAndLoadRoundTripKeepsTheKeyId) {
  const fs::path d = TempDir("keys");
  const PrivateKey key = GenerateKey();
  const std::string priv = (d / "k").string(), pub = (d / "k.pub").string();
  WriteKeyFiles(key, priv, pub);
  EXPECT_EQ(fs::status(priv).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(ReadFileBytes(priv).rfind("-----BEGIN PRIVATE KEY-----\n", 0), 0u);  // PKCS#8
  EXPECT_EQ(ReadFileBytes(pub).rfind("-----BEGIN PUBLIC KEY-----\n", 0), 0u);
  const PrivateKey loaded = LoadPrivateKey(priv);
  const PublicKey loaded_pub = LoadPublicKey(pub);
  EXPECT_EQ(loaded.KeyId(), key.KeyId());
  EXPECT_EQ(loaded_pub.KeyId(), key.KeyId());
  EXPECT_EQ(key.KeyId().size(), 64u);
  // keyid = hex SHA-256 of the DER SubjectPublicKeyInfo: the PEM body, base64-decoded.
  std::string pem = loaded_pub.Pem(), b64;
  std::size_t a = pem.find('\n') + 1, z = pem.find("-----END");
  for (char c : pem.substr(a, z - a))
    if (c != '\n') b64 += c;
  const auto der = Base64Decode(b64);
  ASSERT_TRUE(der.has_value());
  EXPECT_EQ(der->size(), 44u);  // Ed25519 SPKI: 12-byte header + 32-byte key
  EXPECT_EQ(common::Sha256Hex(*der), key.KeyId());
}

TEST(SigningKeys, RefusesToOverwrite) {
  const fs::path d = TempDir("overwrite");
  WriteText(d / "k.pub", "old");
  try {
    WriteKeyFiles(GenerateKey(), (d / "k").string(), (d / "k.pub").string());
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()), "[roadtest.signing.523] public key file '" +
                                         (d / "k.pub").string() +
                                         "' exists; refusing to overwrite a key file");
  }
  EXPECT_FALSE(fs::exists(d / "k"));  // nothing left behind
  EXPECT_EQ(ReadFileBytes((d / "k.pub").string()), "old");
}

TEST(SigningKeys, LoadErrorsNameTheFile) {
  const fs::path d = TempDir("load");
  const PrivateKey key = GenerateKey();
  WriteText(d / "priv.pem", key.Pem());
  WriteText(d / "pub.pem", key.Public().Pem());
  WriteText(d / "junk.pem", "not a key\n");
  const std::string missing = (d / "none.pem").string();
  struct Case {
    std::function<void()> load;
    std::string text;
  } cases[] = {
      {[&] { LoadPublicKey(missing); },
       "[roadtest.signing.521] cannot read file '" + missing + "': No such file or directory"},
      {[&] { LoadPublicKey((d / "junk.pem").string()); },
       "[roadtest.signing.522] key file '" + (d / "junk.pem").string() + "': not a PEM public key"},
      {[&] { LoadPublicKey((d / "priv.pem").string()); },
       "[roadtest.signing.522] key file '" + (d / "priv.pem").string() +
           "': not a PEM public key (it holds a private key; pass the public key file, KEY.pub)"},
      {[&] { LoadPrivateKey((d / "pub.pem").string()); },
       "[roadtest.signing.522] key file '" + (d / "pub.pem").string() +
           "': not a PEM private key (it holds a public key; pass the private key file)"},
      // WriteText leaves the umask's mode (0644 here): others could read it.
      {[&] {
         fs::permissions(d / "priv.pem", fs::perms::group_read | fs::perms::others_read,
                         fs::perm_options::add);
         LoadPrivateKey((d / "priv.pem").string());
       },
       "[roadtest.signing.525] private key file '" + (d / "priv.pem").string() +
           "' has mode 0644: others on the host could read it and sign anything; chmod 600 it (or "
           "make a new key)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    try {
      c.load();
      ADD_FAILURE() << "no error";
    } catch (const common::Error& e) {
      EXPECT_EQ(std::string(e.what()), c.text);
    }
  }
}

TEST(SigningKeys, RejectsKeysOfAnotherAlgorithm) {
  // An X25519 public key: valid PEM, not Ed25519.
  const std::string x25519 =
      "-----BEGIN PUBLIC KEY-----\n"
      "MCowBQYDK2VuAyEAkp+DJaiQpLmfsSLuiFIJ5fId5NmKdls6UYNEdd6yhVg=\n"
      "-----END PUBLIC KEY-----\n";
  try {
    PublicKeyFromPem(x25519, "x.pub");
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "[roadtest.signing.522] key file 'x.pub': the public key is X25519, expected ED25519");
  }
}

TEST(DsseEnvelope, SignVerifyRoundTrip) {
  const PrivateKey key = GenerateKey();
  const std::string body = SampleBody();
  const std::string env = Sign(body, key);
  const nlohmann::json j = nlohmann::json::parse(env);
  EXPECT_EQ(j["payloadType"], "application/vnd.roadtest.dossier+json");
  EXPECT_EQ(j["payload"], Base64Encode(body));
  ASSERT_EQ(j["signatures"].size(), 1u);
  EXPECT_EQ(j["signatures"][0]["keyid"], key.KeyId());
  EXPECT_EQ(Base64Decode(j["signatures"][0]["sig"].get<std::string>())->size(), 64u);  // Ed25519
  EXPECT_EQ(env.substr(0, 20), "{\n  \"payloadType\": \"");  // member order as DSSE writes it

  const VerifyResult v = Verify(env, key.Public());
  EXPECT_TRUE(v.ok) << v.reason;
  EXPECT_EQ(v.reason, "");
  EXPECT_EQ(v.payload, body);
  EXPECT_EQ(v.keyid, key.KeyId());

  // Empty and binary bodies.
  for (const std::string& b : {std::string(), std::string("\x00\xff\n\"", 4)}) {
    const VerifyResult w = Verify(Sign(b, key), key.Public());
    EXPECT_TRUE(w.ok) << w.reason;
    EXPECT_EQ(w.payload, b);
  }
}

TEST(DsseEnvelope, SignatureIsOverThePae) {
  // Re-verify the signature by hand with another envelope built around it: a
  // signature made over the PAE of another type must not verify as a dossier.
  const PrivateKey key = GenerateKey();
  const std::string other = Sign("{}", key, "application/vnd.other+json");
  const VerifyResult v = Verify(other, key.Public());
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.reason,
            "payloadType is \"application/vnd.other+json\", expected "
            "\"application/vnd.roadtest.dossier+json\"");
  EXPECT_TRUE(Verify(other, key.Public(), "application/vnd.other+json").ok);
  // Swap the payloadType to the dossier type: the PAE changes, the signature fails.
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(other);
  j["payloadType"] = std::string(kDossierPayloadType);
  EXPECT_EQ(Verify(j.dump(), key.Public()).reason, "signature does not verify");
}

TEST(DsseEnvelope, WrongKeyFails) {
  const PrivateKey key = GenerateKey(), other = GenerateKey();
  const VerifyResult v = Verify(Sign("{}", key), other.Public());
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.reason, "no signature by key " + other.KeyId());
  EXPECT_EQ(v.payload, "");

  // Same keyid claimed, other key's signature: does not verify.
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(Sign("{}", other));
  j["signatures"][0]["keyid"] = key.KeyId();
  EXPECT_EQ(Verify(j.dump(), key.Public()).reason, "signature does not verify");
}

TEST(DsseEnvelope, MalformedEnvelopesHavePinnedReasons) {
  const PrivateKey key = GenerateKey();
  const std::string id = key.KeyId();
  const std::string good_sig = nlohmann::json::parse(Sign("{}", key))["signatures"][0]["sig"];
  const std::string t = "\"application/vnd.roadtest.dossier+json\"";
  const struct {
    std::string text, reason;
  } cases[] = {
      {"", "not JSON: syntax error at line 1, column 1"},
      {"{\n  \"payloadType\": 1,", "not JSON: syntax error at line 2, column 20"},
      {"[]", "not a DSSE envelope: not a JSON object"},
      {"{\"payloadType\": " + t + ", \"payload\": \"e30=\", \"signatures\": [], \"x\": 1}",
       "not a DSSE envelope: unknown member \"x\""},
      {"{\"payloadType\": " + t + ", \"signatures\": []}",
       "not a DSSE envelope: missing member \"payload\""},
      {"{\"payloadType\": " + t +
           ", \"payload\": \"e30=\", \"payload\": \"e30=\", \"signatures\": []}",
       "not a DSSE envelope: duplicate member \"payload\""},
      {"{\"payloadType\": 7, \"payload\": \"e30=\", \"signatures\": []}",
       "not a DSSE envelope: payloadType is not a string"},
      // Found by fuzzing (tests/fuzz/regressions/dsse): nlohmann's number
      // overflow used to escape Verify, which never throws.
      {"666666666e6666",
       "not JSON: [json.exception.out_of_range.406] number overflow parsing '666666666e6666'"},
      // 65 nested arrays: one more than common::kMaxJsonDepth.
      {std::string(65, '[') + std::string(65, ']'),
       "not a DSSE envelope: nested deeper than 64 levels at line 1, column 65"},
      {"{\"payloadType\": \"text/plain\", \"payload\": \"e30=\", \"signatures\": []}",
       "payloadType is \"text/plain\", expected \"application/vnd.roadtest.dossier+json\""},
      {"{\"payloadType\": " + t + ", \"payload\": \"e30\", \"signatures\": []}",
       "payload is not base64"},
      {"{\"payloadType\": " + t + ", \"payload\": \"e30=\", \"signatures\": []}",
       "not a DSSE envelope: signatures is not a non-empty array"},
      {"{\"payloadType\": " + t + ", \"payload\": \"e30=\", \"signatures\": [{\"sig\": \"\"}]}",
       "not a DSSE envelope: signatures[0].keyid is missing or not a string"},
      {"{\"payloadType\": " + t + ", \"payload\": \"e30=\", \"signatures\": [{\"keyid\": \"" + id +
           "\", \"sig\": \"" + good_sig + "\", \"cert\": null}]}",
       "not a DSSE envelope: unknown member signatures[0].\"cert\""},
      {"{\"payloadType\": " + t + ", \"payload\": \"e30=\", \"signatures\": [{\"keyid\": \"" + id +
           "\", \"sig\": \"%%\"}]}",
       "signature by key " + id + " is not base64"},
      {"{\"payloadType\": " + t + ", \"payload\": \"e30=\", \"signatures\": [{\"keyid\": \"" + id +
           "\", \"sig\": \"" + good_sig + "\"}]}",
       ""},  // e30= is "{}": the valid envelope, as a control
      {"{\"payloadType\": " + t + ", \"payload\": \"e31=\", \"signatures\": [{\"keyid\": \"" + id +
           "\", \"sig\": \"" + good_sig + "\"}]}",
       "payload is not base64"},  // non-zero trailing bits
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    const VerifyResult v = Verify(c.text, key.Public());
    EXPECT_EQ(v.ok, c.reason.empty());
    EXPECT_EQ(v.reason, c.reason);
  }
}

// Flips every byte of the envelope (about 1.4 KB) with each of three masks and
// verifies each copy. XOR 0x01 keeps letters letters and digits digits (the
// hardest case for base64 and hex), 0x20 swaps letter case, 0x80 makes the
// byte non-ASCII. None of these is whitespace-neutral: ' ' becomes '!', 0x00
// or 0xa0 and '\n' becomes 0x0b, '*' or 0x8a, none of which JSON allows
// between tokens. So every flip must fail.
TEST(DsseEnvelope, EveryByteFlipFailsVerification) {
  const PrivateKey key = GenerateKey();
  const PublicKey pub = key.Public();
  const std::string env = Sign(SampleBody(), key);
  ASSERT_LT(env.size(), 4096u);
  const char* const kKinds[] = {"not JSON: syntax error at ", "not a DSSE envelope: unknown member",
                                "payloadType is \"",          "payload is not base64",
                                "no signature by key ",       "signature does not verify"};
  std::map<std::string, int> reasons;
  for (int mask : {0x01, 0x20, 0x80}) {
    for (std::size_t i = 0; i < env.size(); ++i) {
      std::string bad = env;
      bad[i] = static_cast<char>(static_cast<unsigned char>(bad[i]) ^ mask);
      const VerifyResult v = Verify(bad, pub);
      if (v.ok)
        ADD_FAILURE() << "flip of byte " << i << " ('" << env[i] << "') with mask " << mask
                      << " verified";
      for (const char* kind : kKinds)
        if (v.reason.rfind(kind, 0) == 0) {
          ++reasons[kind];
          break;
        }
    }
  }
  // Every kind of rejection occurs (a check that the flips reach each layer).
  for (const char* kind : kKinds) {
    SCOPED_TRACE(kind);
    EXPECT_GT(reasons[kind], 0);
  }
}

// Whitespace between JSON tokens carries no meaning, so re-indenting the
// envelope keeps it valid with the same payload: the signature covers the
// payload, not the envelope's layout (DSSE). Whitespace inside a string is
// not neutral and fails.
TEST(DsseEnvelope, WhitespaceBetweenTokensIsNotSignificant) {
  const PrivateKey key = GenerateKey();
  const std::string body = SampleBody();
  const std::string env = Sign(body, key);
  std::string tabs = env;
  for (char& c : tabs)
    if (c == ' ' && &c > tabs.data() && *(&c - 1) == ':') c = '\t';
  ASSERT_NE(tabs, env);
  const VerifyResult a = Verify(tabs, key.Public());
  EXPECT_TRUE(a.ok) << a.reason;
  EXPECT_EQ(a.payload, body);
  const VerifyResult b = Verify(nlohmann::json::parse(env).dump(), key.Public());  // compact
  EXPECT_TRUE(b.ok) << b.reason;
  EXPECT_EQ(b.payload, body);

  // A space inside the base64 payload is a change of the payload text.
  std::string inner = env;
  const std::size_t p = inner.find("\"payload\": \"") + 13;
  inner.insert(p, " ");
  EXPECT_EQ(Verify(inner, key.Public()).reason, "payload is not base64");
}

}  // namespace
}  // namespace roadtest::reports
