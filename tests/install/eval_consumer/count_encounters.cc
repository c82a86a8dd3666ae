// Scores a track CSV with the installed scoring library and prints how many
// encounter perspectives it found and how many have a rule:
//   count_encounters LOG.csv   ->  "perspectives 30 judged 30"
#include <cstdio>
#include <exception>

#include "evaluator/config.h"
#include "evaluator/io/driver.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: count_encounters LOG.csv\n");
    return 2;
  }
  namespace ev = roadtest::evaluator;
  try {
    ev::EvaluationRun run;
    run.config = ev::Preset("ship");
    if (!ev::io::StreamTrackCsv(argv[1], run.config, &run)) return 1;
    std::size_t judged = 0;
    for (const ev::EncounterResult& r : run.encounters) judged += r.compliance_pct ? 1 : 0;
    std::printf("perspectives %zu judged %zu\n", run.encounters.size(), judged);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
