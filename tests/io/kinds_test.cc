// Rule 18 kinds from recorded data: the AIS navigational status (Kystverket
// and MarineCadastre), the ship type when a report has none, and the track
// CSV's `kind` column, with their error paths.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/error.h"
#include "evaluator/io/readers.h"
#include "tests/common/scratch.h"

namespace roadtest::evaluator::io {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  std::string path = roadtest_test::ScratchPath("roadtest_kinds_", name);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

const Track& TrackOf(const LoadedLog& log, const std::string& id) {
  for (const Track& t : log.tracks)
    if (t.info().id == id) return t;
  throw std::runtime_error("no track " + id);
}

bool HasNote(const LoadedLog& log, const std::string& id, const std::string& note) {
  const auto it = log.vessel_notes.find(id);
  if (it == log.vessel_notes.end()) return false;
  for (const std::string& n : it->second)
    if (n == note) return true;
  return false;
}

TEST(AisKinds, KystverketNavStatusSetsTheKindPerReport) {
  // Vessel 2 is engaged in fishing (7) for its first two reports, then under
  // way using engine (0); vessel 3 reports -99 (not available) and 'x'.
  const std::string path = WriteTemp("kyst.csv",
                                     "mmsi;date_time_utc;sog;cog;true_heading;nav_status;lon;lat\n"
                                     "257000001;2020-01-01 00:00:00;10;0;0;0;10.0;63.0\n"
                                     "257000002;2020-01-01 00:00:00;5;90;90;7;9.9;63.01\n"
                                     "257000003;2020-01-01 00:00:00;5;90;90;-99;9.8;63.01\n"
                                     "257000001;2020-01-01 00:01:00;10;0;0;0;10.0;63.005\n"
                                     "257000002;2020-01-01 00:01:00;5;90;90;7;9.905;63.01\n"
                                     "257000003;2020-01-01 00:01:00;5;90;90;x;9.805;63.01\n"
                                     "257000002;2020-01-01 00:02:00;5;90;90;0;9.91;63.01\n");
  const LoadedLog log = LoadAis(path, LoadOptions{});
  const Track& fisher = TrackOf(log, "257000002");
  EXPECT_EQ(fisher.KindAt(0), VesselKind::kFishing);
  EXPECT_EQ(fisher.KindAt(119), VesselKind::kFishing);
  EXPECT_EQ(fisher.KindAt(120), VesselKind::kPowerDriven);
  EXPECT_TRUE(HasNote(log, "257000002", "Rule 18: a vessel engaged in fishing in 2 reports of 3"));
  const Track& other = TrackOf(log, "257000003");
  EXPECT_TRUE(other.kind_changes().empty());
  EXPECT_TRUE(HasNote(log, "257000003",
                      "navigational status not an integer in 0..15 in 1 report (first " + path +
                          ":7:6 'x'): taken as not available"))
      << ::testing::PrintToString(log.vessel_notes.at("257000003"));
  EXPECT_TRUE(TrackOf(log, "257000001").kind_changes().empty());
}

TEST(AisKinds, MarineCadastreStatusAndShipTypeWithoutStatus) {
  // Status 8 (under way sailing); an empty status with VesselType 36
  // (sailing: a Class B transponder sends no status); 3 (RAM).
  const std::string path =
      WriteTemp("mc.csv",
                "MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,VesselName,VesselType,Status\n"
                "367000001,2023-01-01T00:00:00,40.0,-70.0,5,90,90,A,70,8\n"
                "367000001,2023-01-01T00:01:00,40.0,-69.998,5,90,90,A,70,8\n"
                "367000002,2023-01-01T00:00:00,40.01,-70.0,5,90,90,B,36,\n"
                "367000002,2023-01-01T00:01:00,40.01,-69.998,5,90,90,B,36,\n"
                "367000003,2023-01-01T00:00:00,40.02,-70.0,5,90,90,C,70,3\n"
                "367000003,2023-01-01T00:01:00,40.02,-69.998,5,90,90,C,70,3\n");
  const LoadedLog log = LoadAis(path, LoadOptions{});
  EXPECT_EQ(TrackOf(log, "367000001").KindAt(30), VesselKind::kSailing);
  EXPECT_EQ(TrackOf(log, "367000002").KindAt(30), VesselKind::kSailing);
  EXPECT_TRUE(HasNote(log, "367000002",
                      "no navigational status in 2 reports: kind from the ship type 'sailing'"));
  EXPECT_EQ(TrackOf(log, "367000003").KindAt(30), VesselKind::kRestrictedManeuverability);
}

TEST(TrackCsvKinds, KindColumnTakesNamesAndStatusNumbers) {
  const std::string path = WriteTemp("kinds.csv",
                                     "time,id,x,y,heading,speed,kind\n"
                                     "0,a,0,0,0,5,fishing\n"
                                     "0,b,100,0,0,5,2\n"
                                     "0,c,200,0,0,5,\n"
                                     "10,a,0,50,0,5,power-driven\n"
                                     "10,b,100,50,0,5,2\n"
                                     "10,c,200,50,0,5,\n");
  const LoadedLog log = LoadTrackCsv(path, LoadOptions{});
  EXPECT_EQ(TrackOf(log, "a").KindAt(0), VesselKind::kFishing);
  EXPECT_EQ(TrackOf(log, "a").KindAt(10), VesselKind::kPowerDriven);
  EXPECT_EQ(TrackOf(log, "b").KindAt(5), VesselKind::kNotUnderCommand);
  EXPECT_TRUE(TrackOf(log, "c").kind_changes().empty());
}

TEST(TrackCsvKinds, RowsOutOfOrderKeepTheirKinds) {
  // b's rows come 10, 0, 20: sorted, the kinds go with their rows.
  const std::string path = WriteTemp("kinds_unsorted.csv",
                                     "time,id,x,y,heading,speed,kind\n"
                                     "10,b,0,50,0,5,sailing\n"
                                     "0,b,0,0,0,5,7\n"
                                     "20,b,0,100,0,5,sailing\n");
  const LoadedLog log = LoadTrackCsv(path, LoadOptions{});
  const Track& b = TrackOf(log, "b");
  EXPECT_EQ(b.KindAt(0), VesselKind::kFishing);
  EXPECT_EQ(b.KindAt(10), VesselKind::kSailing);
  EXPECT_EQ(b.KindAt(20), VesselKind::kSailing);
}

TEST(TrackCsvKinds, UnknownKindIsInput235) {
  const std::string path = WriteTemp("kinds_bad.csv",
                                     "time,id,x,y,heading,speed,kind\n"
                                     "0,a,0,0,0,5,fishing\n"
                                     "10,a,0,50,0,5,trawling\n");
  try {
    LoadTrackCsv(path, LoadOptions{});
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "[roadtest.input.235] " + path +
                  ":3:7: field 'kind' = 'trawling' is not a vessel kind (power-driven, sailing, "
                  "fishing, restricted-maneuverability, not-under-command, "
                  "constrained-by-draught, or an AIS navigational status 0-15)");
  }
}

}  // namespace
}  // namespace roadtest::evaluator::io
