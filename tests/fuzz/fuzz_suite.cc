// Fuzzes the scenario suite loader (LoadSuiteFile: strict JSON, families,
// grids, random expansion) and ScenarioToJson of every scenario it accepts.
#include "proctor/scenario.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadtest::proctor;
  const std::string& path = roadtest::fuzz::WriteInput(data, size, ".json");
  roadtest::fuzz::Run([&] {
    const Suite s = LoadSuiteFile(path);
    for (const Scenario& sc : s.scenarios) (void)ScenarioToJson(sc).dump();
  });
  return 0;
}
