// Fuzzes the MOOS-IvP alog reader (LoadAlog) and the JSON of what it loads.
#include "evaluator/encounter.h"
#include "evaluator/io/readers.h"
#include "evaluator/report.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadtest::evaluator;
  const std::string& path = roadtest::fuzz::WriteInput(data, size, ".alog");
  roadtest::fuzz::Run([&] {
    io::LoadOptions options;
    options.max_time_span_s = 3600;  // frames per input stay few
    io::LoadedLog log = io::LoadAlog(path, options);
    EvaluationRun run;
    run.config = Preset("usv");
    run.encounters = EvaluateTracks(log.tracks, run.config);
    for (const Track& t : log.tracks) run.vessels.push_back({t.info(), {}, t.size()});
    (void)ToJson(run).dump();
  });
  return 0;
}
