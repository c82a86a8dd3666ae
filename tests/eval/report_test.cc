// The report writers (evaluator/report.h): angles printed in their documented
// ranges after rounding, and the encounter count of the text report's header
// when a --vessel filter kept only one perspective of an encounter.
#include "evaluator/report.h"

#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace roadtest::evaluator {
namespace {

EncounterResult Perspective(const std::string& vessel, const std::string& contact, int meeting) {
  EncounterResult r;
  r.vessel = vessel;
  r.contact = contact;
  r.meeting = meeting;
  return r;
}

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(ReportAngles, RoundedAnglesStayInTheirRanges) {
  EvaluationRun run;
  run.vessels.push_back({VesselInfo{.id = "a"}, {}, 10});
  EncounterResult r = Perspective("a", "b", 1);
  // beta 359.99996 rounds to 360.0 (1 decimal) and 360.000 (3 decimals):
  // printed as 0.0 / 0.000, the same bearing inside [0, 360). alpha 179.9996
  // rounds to 180.0 / 180.000: printed as -180.0 / -180.000, inside [-180, 180).
  r.pose_cpa = {.alpha_deg = 179.9996, .beta_deg = 359.99996};
  r.pose0 = {.alpha_deg = -12.34, .beta_deg = 359.9994};  // 359.999 at 3 decimals: unchanged
  run.encounters.push_back(r);

  std::ostringstream text;
  WriteText(run, 0, text);
  EXPECT_TRUE(Contains(text.str(), "pose alpha -180.0 beta 0.0 ")) << text.str();

  std::ostringstream csv;
  WriteCsv(run, csv);
  // alpha_0, beta_0, t_cpa, r_cpa, alpha_cpa, beta_cpa
  EXPECT_TRUE(Contains(csv.str(), ",-12.340,359.999,0.000,0.00,-180.000,0.000,")) << csv.str();
}

TEST(ReportCounts, HeaderCountsEncountersNotHalfThePerspectives) {
  // a-b meets twice (both perspectives each time), a-c once but only a's
  // perspective is kept (a --vessel a filter): 3 encounters, 5 perspectives.
  // Half the perspectives would say 2.
  EvaluationRun run;
  run.vessels.push_back({VesselInfo{.id = "a"}, {}, 10});
  for (const auto& r :
       {Perspective("a", "b", 1), Perspective("b", "a", 1), Perspective("a", "b", 2),
        Perspective("b", "a", 2), Perspective("a", "c", 1)})
    run.encounters.push_back(r);
  EXPECT_EQ(CountEncounters(run.encounters), 3u);
  std::ostringstream text;
  WriteText(run, 0, text);
  EXPECT_TRUE(Contains(text.str(), "1 vessels, 3 encounters (5 perspectives, 0 with a rule)"))
      << text.str();
}

}  // namespace
}  // namespace roadtest::evaluator
