// Fuzzes the evaluation configuration loader (LoadConfigFile) and the
// round trip of what it accepts (ToJson -> LoadConfig).
#include <nlohmann/json.hpp>

#include "evaluator/config.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadtest::evaluator;
  const std::string& path = roadtest::fuzz::WriteInput(data, size, ".json");
  roadtest::fuzz::Run([&] {
    const EvalConfig c = LoadConfigFile(path);
    (void)LoadConfig(ToJson(c), "round trip");
  });
  roadtest::fuzz::Run([&] { (void)LoadConfigFile(path, "usv"); });
  return 0;
}
