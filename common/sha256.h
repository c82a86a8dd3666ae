// SHA-256 (FIPS 180-4) through OpenSSL: the one digest roadtest uses for
// suites, profiles, track-log manifests and signing key ids.
//
// Example:
//   common::Sha256Hex("abc");
//   // "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
#pragma once

#include <string>
#include <string_view>

namespace roadtest::common {

/// Lower-case hex SHA-256 of `bytes`. Throws Error [roadtest.signing.524] if
/// OpenSSL fails (it does not for a well-formed build).
std::string Sha256Hex(std::string_view bytes);

}  // namespace roadtest::common
