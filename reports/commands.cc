#include "reports/commands.h"

#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/sha256.h"
#include "reports/dossier.h"
#include "reports/signing.h"

namespace roadtest::reports {
namespace {

constexpr std::string_view kEnvelopeSuffix = ".dsse";

// One line summarising the signed dossier: who, which profile, which verdicts.
std::string Summary(const nlohmann::json& d) {
  auto str = [](const nlohmann::json& j, const char* k) {
    return j.is_object() && j.contains(k) && j[k].is_string() ? j[k].get<std::string>()
                                                              : std::string("?");
  };
  const nlohmann::json empty = nlohmann::json::object();
  const auto& vessel = d.contains("vessel") ? d["vessel"] : empty;
  const auto& profile = d.contains("profile") ? d["profile"] : empty;
  const auto& session = d.contains("session") ? d["session"] : empty;
  std::string s = "dossier: session " + str(session, "id") + ", vessel " +
                  str(vessel, "vessel_name") + " (vendor " + str(vessel, "vendor") + ", software " +
                  str(vessel, "software_version") + "), profile " + str(profile, "name") + "\n";
  if (d.contains("verdict") && d["verdict"].is_object()) {
    const auto& v = d["verdict"];
    s += "verdict: overall " + str(v, "overall");
    if (v.contains("categories") && v["categories"].is_array())
      for (const auto& c : v["categories"])
        if (str(c, "verdict") != "NOT EVALUATED")
          s += "; " + str(c, "category") + " " + str(c, "verdict");
    s += "\n";
  }
  return s;
}

}  // namespace

int RunKeygen(const std::string& out_path, std::ostream& out, std::ostream& err) {
  if (out_path.empty()) {
    err << "roadtest keygen: --out KEY is required\n";
    return kExitUsage;
  }
  const std::string pub_path = out_path + ".pub";
  try {
    const PrivateKey key = GenerateKey();
    WriteKeyFiles(key, out_path, pub_path);
    out << "wrote private key " << out_path << " (mode 0600; keep it secret)\n"
        << "wrote public key " << pub_path << "\n"
        << "keyid " << key.KeyId() << "\n";
    return kExitOk;
  } catch (const common::Error& e) {
    err << "roadtest keygen: " << e.what() << "\n";
    return kExitUsage;
  }
}

int RunVerify(const std::string& envelope_path, const std::string& pub_path, std::ostream& out,
              std::ostream& err) {
  if (envelope_path.empty() || pub_path.empty()) {
    err << "roadtest verify: usage: roadtest verify DOSSIER.dsse --key KEY.pub\n";
    return kExitUsage;
  }
  std::string envelope;
  std::optional<PublicKey> key;
  try {
    envelope = ReadFileBytes(envelope_path);
    key = LoadPublicKey(pub_path);
  } catch (const common::Error& e) {
    err << "roadtest verify: " << e.what() << "\n";
    return kExitUsage;
  }
  const VerifyResult r = Verify(envelope, *key);
  if (!r.ok) {
    err << "invalid: " << envelope_path << ": " << r.reason << "\n";
    return kExitInvalid;
  }
  nlohmann::json dossier;
  try {
    dossier = nlohmann::json::parse(r.payload);
  } catch (const nlohmann::json::parse_error&) {
    err << "invalid: " << envelope_path << ": the signed payload is not JSON\n";
    return kExitInvalid;
  }
  if (!dossier.is_object() || !dossier.contains("schema") || dossier["schema"] != kDossierSchema) {
    err << "invalid: " << envelope_path << ": the signed payload is not a roadtest dossier (schema "
        << (dossier.is_object() && dossier.contains("schema") ? dossier["schema"].dump()
                                                              : std::string("missing"))
        << ", expected \"" << kDossierSchema << "\")\n";
    return kExitInvalid;
  }
  out << "valid: " << envelope_path << " signed by key " << r.keyid << "\n"
      << "payload sha256 " << common::Sha256Hex(r.payload) << " (" << r.payload.size()
      << " bytes)\n"
      << Summary(dossier);

  // The dossier.json the envelope was made from, when it lies beside it.
  if (envelope_path.size() > kEnvelopeSuffix.size() &&
      envelope_path.compare(envelope_path.size() - kEnvelopeSuffix.size(), kEnvelopeSuffix.size(),
                            kEnvelopeSuffix) == 0) {
    const std::string beside =
        envelope_path.substr(0, envelope_path.size() - kEnvelopeSuffix.size());
    std::error_code ec;
    if (std::filesystem::is_regular_file(beside, ec)) {
      std::string bytes;
      try {
        bytes = ReadFileBytes(beside);
      } catch (const common::Error& e) {
        err << "roadtest verify: " << e.what() << "\n";
        return kExitUsage;
      }
      if (bytes != r.payload) {
        err << "invalid: " << beside << " differs from the signed payload (sha256 "
            << common::Sha256Hex(bytes) << ", signed " << common::Sha256Hex(r.payload) << ")\n";
        return kExitInvalid;
      }
      out << beside << " is the signed payload\n";
    }
  }
  return kExitOk;
}

}  // namespace roadtest::reports
