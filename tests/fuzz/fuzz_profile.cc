// Fuzzes the certification profile loader (LoadProfileFile) and the round
// trip of what it accepts (ToJson -> LoadProfile).
#include "reports/profile.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadtest::reports;
  const std::string& path = roadtest::fuzz::WriteInput(data, size, ".json");
  roadtest::fuzz::Run([&] {
    const Profile p = LoadProfileFile(path);
    (void)LoadProfile(ToJson(p), "round trip");
  });
  return 0;
}
