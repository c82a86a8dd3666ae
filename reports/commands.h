// The `roadtest keygen` and `roadtest verify` commands as functions, so the
// CLI main stays thin and the commands are testable (docs/certification.md,
// "Signing and verifying").
//
//   roadtest keygen --out KEY              -> RunKeygen("KEY", ...)
//     writes KEY (Ed25519 private key, PKCS#8 PEM, mode 0600) and KEY.pub.
//   roadtest verify dossier.json.dsse --key KEY.pub -> RunVerify(...)
//     checks the DSSE envelope's signature and that its payload is a
//     roadtest dossier; when the dossier.json the envelope was made from lies
//     beside it (same path without ".dsse"), also that it is the signed one;
//     the files the dossier binds; and that dossier.html beside it is the
//     rendering of the signed dossier (RenderHtml), byte for byte.
//   roadtest render dossier.json [-o OUT.html] -> RunRender(...)
//     writes dossier.html from dossier.json alone (stdout without -o); it
//     does not verify anything.
//
// Exit codes: 0 success / valid, 1 invalid (verify; the reason on `err`),
// 2 usage or file errors (unreadable envelope, key not readable or not
// Ed25519, key file already exists).
//
// Example:
//   int rc = RunVerify("out/dossier.json.dsse", "vendor.key.pub", std::cout, std::cerr);
#pragma once

#include <ostream>
#include <string>

namespace roadtest::reports {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInvalid = 1;
inline constexpr int kExitUsage = 2;

/// Generates a key pair into `out_path` and `out_path + ".pub"`; never overwrites.
int RunKeygen(const std::string& out_path, std::ostream& out, std::ostream& err);

/// Renders the dossier document at `dossier_path` as dossier.html into
/// `out_path` ("" or "-": to `out`). 0, or 2 with the reason on `err` (file
/// unreadable, not JSON, not a dossier [roadtest.dossier.543], not writable).
int RunRender(const std::string& dossier_path, const std::string& out_path, std::ostream& out,
              std::ostream& err);

/// Verifies the envelope at `envelope_path` with the public key at `pub_path`.
int RunVerify(const std::string& envelope_path, const std::string& pub_path, std::ostream& out,
              std::ostream& err);

}  // namespace roadtest::reports
