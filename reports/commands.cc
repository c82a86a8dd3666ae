#include "reports/commands.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/number_format.h"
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

namespace {

// Every file the signed dossier binds (its "files", the track log manifest
// and the logs the manifest lists) that is present in `dir` must have its
// recorded SHA-256; a file not shipped is listed, not an error.
int CheckShippedFiles(const nlohmann::json& dossier, const std::string& keyid,
                      const std::string& dir, const std::string& envelope_path, std::ostream& out,
                      std::ostream& err) {
  std::vector<std::pair<std::string, std::string>> bound;  // (relative path, sha256)
  try {
    if (dossier.contains("conditions")) {
      const std::string signer = dossier["conditions"].value("signing_key_id", "");
      if (!signer.empty() && signer != keyid) {
        err << "invalid: " << envelope_path << ": the dossier names signing key " << signer
            << " but is signed by " << keyid << "\n";
        return kExitInvalid;
      }
    }
    if (dossier.contains("files"))
      for (const auto& f : dossier["files"])
        bound.emplace_back(f.at("path").get<std::string>(), f.at("sha256").get<std::string>());
    const auto& tl = dossier.at("track_log");
    const std::string manifest_rel = tl.at("path").get<std::string>();
    if (!manifest_rel.empty()) bound.emplace_back(manifest_rel, tl.at("sha256").get<std::string>());
    std::error_code ec;
    if (!manifest_rel.empty() && std::filesystem::is_regular_file(dir + "/" + manifest_rel, ec)) {
      std::istringstream ms(ReadFileBytes(dir + "/" + manifest_rel));
      const std::string base = std::filesystem::path(manifest_rel).parent_path().string();
      for (std::string line; std::getline(ms, line);) {
        const auto sp = line.find("  ");
        if (sp == std::string::npos) continue;
        const std::string rel = line.substr(sp + 2);
        bound.emplace_back(
            (base.empty() ? "" : base + "/") + std::filesystem::path(rel).filename().string(),
            line.substr(0, sp));
      }
    }
  } catch (const std::exception& e) {
    err << "invalid: " << envelope_path << ": the dossier's file list is malformed (" << e.what()
        << ")\n";
    return kExitInvalid;
  }
  int bad = 0, checked = 0;
  std::vector<std::string> absent;
  for (const auto& [rel, sha] : bound) {
    const std::filesystem::path rp(rel);
    if (rel.empty() || rp.is_absolute() ||
        std::any_of(rp.begin(), rp.end(), [](const auto& part) { return part == ".."; })) {
      err << "invalid: " << envelope_path << ": file path " << rel
          << " leaves the dossier folder\n";
      return kExitInvalid;
    }
    const std::string path = dir + "/" + rel;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      absent.push_back(rel);
      continue;
    }
    ++checked;
    if (Sha256HexOfFile(path) != sha) {
      err << "invalid: " << path << " differs from the SHA-256 the signed dossier binds (" << sha
          << ")\n";
      ++bad;
    }
  }
  if (bad > 0) return kExitInvalid;
  out << common::CountOf(static_cast<long long>(checked), "shipped file matches",
                         "shipped files match")
      << " the signed SHA-256";
  if (!absent.empty()) {
    out << "; not present, not checked:";
    for (const auto& a : absent) out << " " << a;
  }
  out << "\n";
  return kExitOk;
}

// dossier.html beside the envelope must be the rendering of the signed
// dossier (RenderHtml), unless the dossier binds it by hash in its "files"
// (dossiers written before dossier.html was rendered from dossier.json) or
// was rendered by another renderer than this one.
int CheckHtml(const nlohmann::json& dossier, const std::string& dir, std::ostream& out,
              std::ostream& err) {
  const std::string path = dir + "/dossier.html";
  if (dossier.contains("files") && dossier["files"].is_array())
    for (const auto& f : dossier["files"])
      if (f.is_object() && f.value("path", "") == "dossier.html") return kExitOk;  // hash-checked
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    out << "no " << path
        << " present, not checked (`roadtest render` rebuilds it from the signed dossier.json)\n";
    return kExitOk;
  }
  const std::string renderer =
      dossier.contains("html_renderer") && dossier["html_renderer"].is_string()
          ? dossier["html_renderer"].get<std::string>()
          : std::string("(none recorded)");
  if (renderer != kDossierHtmlRenderer) {
    out << path << " not checked: the dossier was rendered by " << renderer
        << ", this roadtest renders " << kDossierHtmlRenderer
        << " (verify with the roadtest that wrote it)\n";
    return kExitOk;
  }
  std::string rendering, bytes;
  try {
    rendering = RenderHtml(dossier);
    bytes = ReadFileBytes(path);
  } catch (const common::Error& e) {
    err << "roadtest verify: " << e.what() << "\n";
    return kExitUsage;
  }
  if (bytes != rendering) {
    err << "invalid: " << path << " is not the rendering of the signed dossier.json (sha256 "
        << common::Sha256Hex(bytes) << ", rendering " << common::Sha256Hex(rendering)
        << "); `roadtest render dossier.json -o FILE` rebuilds it from the signed record\n";
    return kExitInvalid;
  }
  out << path << " is the rendering of the signed dossier\n";
  return kExitOk;
}

}  // namespace

int RunRender(const std::string& dossier_path, const std::string& out_path, std::ostream& out,
              std::ostream& err) {
  if (dossier_path.empty()) {
    err << "roadtest render: usage: roadtest render DOSSIER_JSON [-o OUT.html]\n";
    return kExitUsage;
  }
  try {
    const std::string text = ReadFileBytes(dossier_path);
    const nlohmann::json d = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (d.is_discarded()) {
      err << "roadtest render: [roadtest.dossier.543] " << dossier_path << ": not JSON\n";
      return kExitUsage;
    }
    const std::string html = RenderHtml(d);
    if (out_path.empty() || out_path == "-") {
      out << html;
    } else {
      common::WriteFileAtomically(out_path, html);
      out << "wrote " << out_path << " (sha256 " << common::Sha256Hex(html) << ")\n";
    }
    return kExitOk;
  } catch (const common::Error& e) {
    err << "roadtest render: " << dossier_path << ": " << e.what() << "\n";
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
  const std::string dir = std::filesystem::path(envelope_path).parent_path().string();
  const int rc =
      CheckShippedFiles(dossier, r.keyid, dir.empty() ? "." : dir, envelope_path, out, err);
  if (rc != kExitOk) return rc;
  return CheckHtml(dossier, dir.empty() ? "." : dir, out, err);
}

}  // namespace roadtest::reports
