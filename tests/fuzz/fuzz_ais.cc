// Fuzzes the AIS reader (LoadAis); built twice, with MarineCadastre and with
// Kystverket seeds (the two dialects differ only in their header), then
// evaluates what loads and writes its JSON report.
#include "evaluator/encounter.h"
#include "evaluator/io/readers.h"
#include "evaluator/report.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadtest::evaluator;
  const std::string& path = roadtest::fuzz::WriteInput(data, size, ".csv");
  roadtest::fuzz::Run([&] {
    io::LoadOptions options;
    options.max_time_span_s = 3600;  // frames per input stay few
    io::LoadedLog log = io::LoadAis(path, options);
    EvaluationRun run;
    run.config = Preset("ship");
    run.encounters = EvaluateTracks(log.tracks, run.config);
    for (const Track& t : log.tracks) run.vessels.push_back({t.info(), {}, t.size()});
    (void)ToJson(run).dump();
  });
  return 0;
}
