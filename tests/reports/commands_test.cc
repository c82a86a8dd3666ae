// Confirms the keygen and verify commands of reports/commands.h: files and
// modes written, exit codes 0 / 1 / 2 and the pinned first line of each
// message, for a real dossier written, signed and then tampered with.
#include "reports/commands.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/sha256.h"
#include "reports/dossier.h"
#include "reports/signing.h"
#include "tests/reports/fixtures.h"

namespace roadtest::reports {
namespace {

namespace fs = std::filesystem;

using testing::TempDir;

struct Ran {
  int rc;
  std::string out, err;
};

Ran Keygen(const std::string& path) {
  std::ostringstream out, err;
  const int rc = RunKeygen(path, out, err);
  return {rc, out.str(), err.str()};
}

Ran VerifyCmd(const std::string& env, const std::string& pub) {
  std::ostringstream out, err;
  const int rc = RunVerify(env, pub, out, err);
  return {rc, out.str(), err.str()};
}

// Writes a dossier into `dir` and signs it: dir/dossier.json.dsse.
std::string SignedDossier(const fs::path& dir, const std::string& key_path) {
  DossierInput in;
  in.session.id = "s1";
  in.profile =
      LoadProfileFile(std::string(ROADTEST_SOURCE_DIR) + "/reports/profiles/certification.json");
  in.config = evaluator::Preset("ship");
  in.vessel = {
      .vessel_id = "own", .vendor = "ACME", .vessel_name = "Trial", .software_version = "2.3.1"};
  in.run = testing::FullCoverage(90.0, 90.0);
  in.tool.version = "0.1.0";
  const DossierFiles f = WriteDossierFiles(dir.string(), in, Judge(in.run, in.profile, in.config));
  const std::string env = f.json.path + ".dsse";
  std::ofstream(env, std::ios::binary)
      << Sign(ReadFileBytes(f.json.path), LoadPrivateKey(key_path));
  return env;
}

TEST(KeygenCommand, WritesPrivateAndPublicKey) {
  const fs::path d = TempDir("keygen");
  const std::string key = (d / "vendor.key").string();
  const Ran r = Keygen(key);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string id = LoadPublicKey(key + ".pub").KeyId();
  EXPECT_EQ(r.out, "wrote private key " + key + " (mode 0600; keep it secret)\nwrote public key " +
                       key + ".pub\nkeyid " + id + "\n");
  EXPECT_EQ(fs::status(key).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(LoadPrivateKey(key).KeyId(), id);
}

TEST(KeygenCommand, NeverOverwritesAndNeedsAPath) {
  const fs::path d = TempDir("keygen2");
  const std::string key = (d / "k").string();
  ASSERT_EQ(Keygen(key).rc, 0);
  const std::string before = ReadFileBytes(key);
  const Ran again = Keygen(key);
  EXPECT_EQ(again.rc, 2);
  EXPECT_EQ(again.err, "roadtest keygen: [roadtest.signing.523] private key file '" + key +
                           "' exists; refusing to overwrite a key file\n");
  EXPECT_EQ(ReadFileBytes(key), before);
  const Ran none = Keygen("");
  EXPECT_EQ(none.rc, 2);
  EXPECT_EQ(none.err, "roadtest keygen: --out KEY is required\n");
}

TEST(VerifyCommand, ValidDossierExitsZero) {
  const fs::path d = TempDir("verify-ok");
  const std::string key = (d / "k").string();
  ASSERT_EQ(Keygen(key).rc, 0);
  const std::string env = SignedDossier(d / "out", key);
  const Ran r = VerifyCmd(env, key + ".pub");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string id = LoadPublicKey(key + ".pub").KeyId();
  const std::string payload = ReadFileBytes((d / "out" / "dossier.json").string());
  EXPECT_EQ(r.out,
            "valid: " + env + " signed by key " + id + "\npayload sha256 " +
                common::Sha256Hex(payload) + " (" + std::to_string(payload.size()) +
                " bytes)\ndossier: session s1, vessel Trial (vendor ACME, software 2.3.1), profile "
                "certification\nverdict: overall PASS; II PASS; V PASS; XI PASS\n" +
                (d / "out" / "dossier.json").string() +
                " is the signed payload\n"
                // encounters.csv, junit.xml; no track log manifest here.
                "2 shipped files match the signed SHA-256\n" +
                (d / "out" / "dossier.html").string() +
                " is the rendering of the signed dossier\n");
}

TEST(VerifyCommand, InvalidCasesExitOne) {
  const fs::path d = TempDir("verify-bad");
  const std::string key = (d / "k").string(), other = (d / "other").string();
  ASSERT_EQ(Keygen(key).rc, 0);
  ASSERT_EQ(Keygen(other).rc, 0);
  const std::string env = SignedDossier(d / "out", key);
  const std::string dossier = (d / "out" / "dossier.json").string();

  // Another vendor's key.
  Ran r = VerifyCmd(env, other + ".pub");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, "invalid: " + env + ": no signature by key " +
                       LoadPublicKey(other + ".pub").KeyId() + "\n");

  // The dossier beside the envelope edited after signing.
  const std::string original = ReadFileBytes(dossier);
  std::string edited = original;
  edited.replace(edited.find("\"FAIL\"") == std::string::npos ? edited.find("\"PASS\"")
                                                              : edited.find("\"FAIL\""),
                 6, "\"PASS\"");
  edited += " ";
  std::ofstream(dossier, std::ios::binary) << edited;
  r = VerifyCmd(env, key + ".pub");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, "invalid: " + dossier + " differs from the signed payload (sha256 " +
                       common::Sha256Hex(edited) + ", signed " + common::Sha256Hex(original) +
                       ")\n");
  std::ofstream(dossier, std::ios::binary) << original;
  EXPECT_EQ(VerifyCmd(env, key + ".pub").rc, 0);

  // The envelope itself tampered with: a different payload under the old signature.
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(ReadFileBytes(env));
  j["payload"] = Base64Encode(edited);
  std::ofstream(env, std::ios::binary) << j.dump(2);
  r = VerifyCmd(env, key + ".pub");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, "invalid: " + env + ": signature does not verify\n");

  // Validly signed, but not a dossier.
  const std::string not_dossier = (d / "other.json.dsse").string();
  std::ofstream(not_dossier, std::ios::binary)
      << Sign("{\"schema\": \"x/1\"}", LoadPrivateKey(key));
  r = VerifyCmd(not_dossier, key + ".pub");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, "invalid: " + not_dossier +
                       ": the signed payload is not a roadtest dossier (schema \"x/1\", expected "
                       "\"roadtest.dossier/1\")\n");
}

// dossier.html is bound as the rendering of the signed dossier.json: one byte
// changed is invalid, the file restored is valid again, no file is said.
TEST(VerifyCommand, ChecksDossierHtmlIsTheRenderingOfTheSignedDossier) {
  const fs::path d = TempDir("verify-html");
  const std::string key = (d / "k").string();
  ASSERT_EQ(Keygen(key).rc, 0);
  const std::string env = SignedDossier(d / "out", key);
  const std::string html = (d / "out" / "dossier.html").string();
  const std::string original = ReadFileBytes(html);
  ASSERT_EQ(VerifyCmd(env, key + ".pub").rc, 0);

  std::string edited = original;
  const std::size_t at = edited.find("PASS</span>");
  ASSERT_NE(at, std::string::npos);
  edited[at] = 'F';  // "FASS": one byte
  std::ofstream(html, std::ios::binary) << edited;
  Ran r = VerifyCmd(env, key + ".pub");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err, "invalid: " + html +
                       " is not the rendering of the signed dossier.json (sha256 " +
                       common::Sha256Hex(edited) + ", rendering " + common::Sha256Hex(original) +
                       "); `roadtest render dossier.json -o FILE` rebuilds it from the signed "
                       "record\n");

  std::ofstream(html, std::ios::binary) << original;
  r = VerifyCmd(env, key + ".pub");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find(html + " is the rendering of the signed dossier\n"), std::string::npos);

  fs::remove(html);
  r = VerifyCmd(env, key + ".pub");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("no " + html +
                       " present, not checked (`roadtest render` rebuilds it from the signed "
                       "dossier.json)\n"),
            std::string::npos);
}

TEST(VerifyCommand, FileProblemsExitTwo) {
  const fs::path d = TempDir("verify-files");
  const std::string key = (d / "k").string();
  ASSERT_EQ(Keygen(key).rc, 0);
  const std::string env = SignedDossier(d / "out", key);
  const std::string missing = (d / "missing.dsse").string();
  Ran r = VerifyCmd(missing, key + ".pub");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "roadtest verify: [roadtest.signing.521] cannot read file '" + missing +
                       "': No such file or directory\n");
  r = VerifyCmd(env, key);  // the private key given where the public one belongs
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(
      r.err,
      "roadtest verify: [roadtest.signing.522] key file '" + key +
          "': not a PEM public key (it holds a private key; pass the public key file, KEY.pub)\n");
  r = VerifyCmd(env, "");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "roadtest verify: usage: roadtest verify DOSSIER.dsse --key KEY.pub\n");
}

}  // namespace
}  // namespace roadtest::reports
