// Fuzzes the DSSE envelope parser and verifier (reports/signing.h Verify),
// in memory, against a fixed test key (tests/fuzz/dsse_test_key.pem, used
// nowhere else), so that a mutated but well-formed envelope reaches the
// signature check. Verify never throws: any exception is a crash.
// With ROADTEST_FUZZ_WRITE_SEED=FILE set, writes a signed envelope there
// (how seeds/dsse/ was made) and exits.
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "reports/signing.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

const roadtest::reports::PrivateKey& Key() {
  // From memory: a checked-out file has the umask's mode, which
  // LoadPrivateKey refuses for a private key (signing.525).
  static const roadtest::reports::PrivateKey key = [] {
    std::ifstream f(ROADTEST_SOURCE_DIR "/tests/fuzz/dsse_test_key.pem", std::ios::binary);
    const std::string pem((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    return roadtest::reports::PrivateKeyFromPem(pem, "tests/fuzz/dsse_test_key.pem");
  }();
  return key;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  if (const char* out = std::getenv("ROADTEST_FUZZ_WRITE_SEED")) {
    std::ofstream(out, std::ios::binary)
        << roadtest::reports::Sign(R"({"schema":"roadtest.dossier/1","verdict":"pass"})", Key());
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const roadtest::reports::PublicKey public_key = Key().Public();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)roadtest::reports::Verify(text, public_key);
  return 0;
}
