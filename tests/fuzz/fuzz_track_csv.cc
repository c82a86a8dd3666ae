// Fuzzes the track CSV reader: the whole-file loader, and the streaming path
// of `roadtest evaluate` (StreamTrackCsv -> EncounterEngine -> JSON report),
// so that what a reader accepts can also be scored and written as JSON.
#include <sstream>

#include "evaluator/io/driver.h"
#include "evaluator/io/readers.h"
#include "evaluator/report.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadtest::evaluator;
  const std::string& path = roadtest::fuzz::WriteInput(data, size, ".csv");
  roadtest::fuzz::Run([&] { io::LoadTrackCsv(path, io::LoadOptions{}); });
  roadtest::fuzz::Run([&] {
    EvaluationRun run;
    run.config = Preset("usv");
    run.config.encounter.max_time_span_s = 600;  // frames per input stay few
    if (io::StreamTrackCsv(path, run.config, &run)) {
      (void)ToJson(run).dump();
      std::ostringstream text;
      WriteText(run, 2, text);
      WriteCsv(run, text);
    }
  });
  return 0;
}
