#include "common/sha256.h"

#include <array>

#include <openssl/evp.h>

#include "common/error.h"

namespace roadtest::common {

std::string Sha256Hex(std::string_view bytes) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
  unsigned int n = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), md.data(), &n, EVP_sha256(), nullptr) != 1)
    throw Error("signing.524", "SHA-256 failed in OpenSSL");
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * std::size_t{n});
  for (unsigned int i = 0; i < n; ++i) {
    hex += kDigits[md[i] >> 4];
    hex += kDigits[md[i] & 0x0f];
  }
  return hex;
}

}  // namespace roadtest::common
