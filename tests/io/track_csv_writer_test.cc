// Confirms the one track CSV writer (evaluator/io/track_csv_writer.h): what
// it writes reads back through TrackCsvReader as the very same doubles (the
// precision rule behind rescoring), empty fields stand for unknown values,
// and a failed write (a full disk, here /dev/full) is [roadtest.output.303]
// instead of a log that silently ends early.
#include "evaluator/io/track_csv_writer.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "common/error.h"
#include "evaluator/io/readers.h"

namespace roadtest::evaluator::io {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "roadtest_writer_" + std::to_string(::getpid()) + "_" + name;
}

std::string ReadAll(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(TrackCsvWriter, FullRowsReadBackBitForBit) {
  // Values with no short decimal (1/3, 0.1 + 0.2) and a tiny negative (the
  // proctor's -3.67e-14 m from sin(180 deg)) come back exactly.
  const std::string path = TempPath("full.csv");
  State a;
  a.t_s = 0.5;
  a.pos_m = {-3.6739403974420595e-14, 1.0 / 3.0};
  a.heading_deg = 0.1 + 0.2;
  a.speed_mps = 2.0;
  a.cog_deg = 359.99999999999994;
  a.sog_mps = 1.9999999999999998;
  State b = a;
  b.t_s = 1.0;
  b.cog_deg.reset();  // unknown: written empty, read back unknown
  b.sog_mps.reset();
  {
    TrackCsvWriter w(path);
    w.Row("vut", a, "usv", 5.0);
    w.Row("vut", b, "usv", std::nullopt, VesselKind::kFishing);
    w.Close();
  }
  // Power-driven is written empty (the reader's default), other kinds by name.
  EXPECT_EQ(ReadAll(path),
            "time,id,x,y,heading,speed,cog,sog,type,length,kind\n"
            "0.5,vut,-3.6739403974420595e-14,0.3333333333333333,0.30000000000000004,2,"
            "359.99999999999994,1.9999999999999998,usv,5,\n"
            "1,vut,-3.6739403974420595e-14,0.3333333333333333,0.30000000000000004,2,,,usv,,"
            "fishing\n");
  TrackCsvReader r(path);
  Row row;
  ASSERT_TRUE(r.Next(&row));
  EXPECT_EQ(row.state.t_s, a.t_s);
  EXPECT_EQ(row.state.pos_m, a.pos_m);
  EXPECT_EQ(row.state.heading_deg, a.heading_deg);
  EXPECT_EQ(row.state.speed_mps, a.speed_mps);
  EXPECT_EQ(row.state.cog_deg, a.cog_deg);
  EXPECT_EQ(row.state.sog_mps, a.sog_mps);
  EXPECT_EQ(row.kind, VesselKind::kPowerDriven);
  ASSERT_TRUE(r.Next(&row));
  EXPECT_FALSE(row.state.cog_deg.has_value());
  EXPECT_FALSE(row.state.sog_mps.has_value());
  EXPECT_EQ(row.kind, VesselKind::kFishing);
  EXPECT_FALSE(r.Next(&row));
  EXPECT_EQ(r.vessels().at("vut").length_m, 5.0);
  std::remove(path.c_str());
}

TEST(TrackCsvWriter, CoreColumnsForStreams) {
  // The benchmark traffic's layout: six columns, to a stream the caller owns.
  const std::string path = TempPath("core.csv");
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  {
    TrackCsvWriter w(f, "traffic", TrackCsvWriter::Columns::kCore);
    State s;
    s.t_s = 12;
    s.pos_m = {123.4, -0.5};
    s.heading_deg = 359.9;
    s.speed_mps = 7.25;
    w.Row("v00001", s);
    w.Close();
  }
  std::fclose(f);
  EXPECT_EQ(ReadAll(path), "time,id,x,y,heading,speed\n12,v00001,123.4,-0.5,359.9,7.25\n");
  std::remove(path.c_str());
}

TEST(TrackCsvWriter, FailedWriteIsOutput303) {
  // /dev/full accepts the open and refuses every write with ENOSPC, as a
  // full disk does: Flush reports it, and so does every later Row.
  TrackCsvWriter w("/dev/full");
  State s;
  w.Row("vut", s, "usv", 5.0);
  try {
    w.Flush();
    FAIL() << "no error from a write to /dev/full";
  } catch (const common::Error& e) {
    EXPECT_STREQ(e.what(),
                 "[roadtest.output.303] /dev/full: writing the track log failed (No space left on "
                 "device); the log is incomplete");
  }
  EXPECT_THROW(w.Row("vut", s), common::Error);
}

TEST(TrackCsvWriter, UncreatableFileIsOutput302) {
  // The folder does not exist: the writer fails before any row.
  try {
    TrackCsvWriter w("/nonexistent-roadtest-dir/t.csv");
    FAIL() << "no error for an uncreatable log";
  } catch (const common::Error& e) {
    EXPECT_STREQ(e.what(),
                 "[roadtest.output.302] /nonexistent-roadtest-dir/t.csv: cannot write the track "
                 "log (No such file or directory)");
  }
}

}  // namespace
}  // namespace roadtest::evaluator::io
