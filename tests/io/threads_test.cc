// Evaluation on several threads (StreamTrackCsv / LoadAndEvaluate `threads`,
// EncounterEngine::Options::threads) gives the very results of one thread,
// in the same order: dense synthetic traffic with multi-contact duties, rows
// a little out of order, vessel records filled in by later rows, a read
// error half way, and real AIS.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bench/traffic.h"
#include "common/error.h"
#include "evaluator/config.h"
#include "evaluator/encounter.h"
#include "evaluator/io/driver.h"
#include "evaluator/report.h"

namespace roadtest::evaluator::io {
namespace {

namespace fs = std::filesystem;

fs::path TempDir() {
  const fs::path dir =
      fs::path(::testing::TempDir()) /
      ("threads_test_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::create_directories(dir);
  return dir;
}

// Dense traffic (bench/traffic.h): 80 vessels at ten times the benchmark
// density, 900 s, so that most vessels meet several others at once.
std::string WriteTraffic(const fs::path& dir) {
  const std::string path = (dir / "traffic.csv").string();
  std::FILE* f = std::fopen(path.c_str(), "w");
  EXPECT_NE(f, nullptr);
  EXPECT_TRUE(bench::WriteTrafficCsv({.vessels = 80, .rows = 72'000, .density_per_km2 = 0.4}, f));
  std::fclose(f);
  return path;
}

struct Outcome {
  bool streamed = false;
  EvaluationRun run;
};

Outcome Stream(const std::string& path, int threads) {
  Outcome o;
  o.run.config = EvalConfig{};
  o.streamed = StreamTrackCsv(path, o.run.config, &o.run, /*series=*/true, threads).has_value();
  return o;
}

// Every result in the order produced (not sorted: the order is part of
// "the same"), the vessels with their notes, the warnings and the counts.
std::vector<std::string> Dump(const EvaluationRun& run) {
  std::vector<std::string> out;
  for (const auto& r : run.encounters) out.push_back(EncounterToJson(r).dump());
  for (const auto& v : run.vessels) {
    std::string line = v.info.id + "|" + v.info.type + "|" + v.info.name + "|" +
                       (v.info.length_m ? std::to_string(*v.info.length_m) : "-") + "|" +
                       std::to_string(v.samples);
    for (const auto& n : v.notes) line += "|" + n;
    out.push_back(line);
  }
  for (const auto& w : run.warnings) out.push_back("warning " + w);
  out.push_back("pruned " + std::to_string(run.pruned_stationary));
  return out;
}

TEST(Threads, DenseStreamedTrafficGivesTheSameResultsInTheSameOrder) {
  const std::string path = WriteTraffic(TempDir());
  const Outcome one = Stream(path, 1);
  ASSERT_TRUE(one.streamed);
  // 80 vessels in a square of 80 / 0.4 = 200 km^2, with R_detect = 5.556 km
  // (97 km^2 around each): most pairs meet, hundreds of encounters.
  ASSERT_GT(one.run.encounters.size(), 400u);
  // Some results depend on the duties toward third vessels (OtherDuties),
  // which the scoring threads read through views of the peers' tracks.
  std::size_t with_duties = 0;
  for (const auto& s : Dump(one.run)) with_duties += s.find("duty to") != std::string::npos;
  EXPECT_GT(with_duties, 0u);
  const auto expected = Dump(one.run);
  for (int threads : {2, 3, 8}) {
    SCOPED_TRACE("threads = " + std::to_string(threads));
    const Outcome many = Stream(path, threads);
    ASSERT_TRUE(many.streamed);
    EXPECT_EQ(Dump(many.run), expected);
  }
}

TEST(Threads, LoadedWholeGivesTheSameResults) {
  const std::string path = WriteTraffic(TempDir());
  auto load = [&](int threads) {
    EvaluationRun run;
    run.config = EvalConfig{};
    LoadAndEvaluate({{path, Format::kTrackCsv}}, {.threads = threads}, run.config, &run);
    return Dump(run);
  };
  const auto expected = load(1);
  ASSERT_GT(expected.size(), 400u);  // results and vessels (Dump)
  EXPECT_EQ(load(2), expected);
  EXPECT_EQ(load(4), expected);
}

// Reads `path` into lines (header first).
std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

void WriteLines(const std::string& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const auto& l : lines) out << l << '\n';
}

TEST(Threads, RowsSlightlyOutOfOrderAreSortedTheSameWay) {
  const fs::path dir = TempDir();
  std::vector<std::string> lines = Lines(WriteTraffic(dir));
  // Every 499th row changes place with the row 160 later (2 s later for 80
  // vessels: within encounter.max_gap_s), so samples are inserted before
  // others while encounters are being scored.
  std::size_t swapped = 0;
  for (std::size_t i = 1; i + 160 < lines.size(); i += 499, ++swapped)
    std::swap(lines[i], lines[i + 160]);
  ASSERT_GT(swapped, 100u);
  const std::string path = (dir / "shuffled.csv").string();
  WriteLines(path, lines);
  const Outcome one = Stream(path, 1);
  ASSERT_TRUE(one.streamed);
  bool sorted_warning = false;
  for (const auto& w : one.run.warnings) sorted_warning |= w.find("out of time order") != w.npos;
  EXPECT_TRUE(sorted_warning);
  EXPECT_EQ(Dump(Stream(path, 3).run), Dump(one.run));
}

TEST(Threads, RowsFarOutOfOrderCannotStreamWithAnyThreadCount) {
  const fs::path dir = TempDir();
  std::vector<std::string> lines = Lines(WriteTraffic(dir));
  // The first data row (t = 0) moved to the end: 899 s after frames up to
  // about t = 839 s were analysed, far beyond encounter.max_gap_s = 60 s.
  std::rotate(lines.begin() + 1, lines.begin() + 2, lines.end());
  const std::string path = (dir / "late.csv").string();
  WriteLines(path, lines);
  EXPECT_FALSE(Stream(path, 1).streamed);
  EXPECT_FALSE(Stream(path, 2).streamed);
}

TEST(Threads, VesselRecordsFilledInByLaterRowsAreTheSame) {
  // Each vessel's type and name come only in a later row, and one vessel's
  // length in its last row: the reading thread must hand each change on.
  const std::string path = (TempDir() / "static.csv").string();
  std::ofstream out(path);
  out << "time,id,x,y,heading,speed,type,name,length\n";
  for (int t = 0; t <= 1200; t += 10) {
    const std::string type = t >= 300 ? "cargo" : "", name = t >= 600 ? "NORTH" : "";
    out << t << ",n," << 0 << ',' << -6000 + 10 * t << ",0,10," << type << ',' << name << ','
        << (t == 1200 ? "90" : "") << '\n';
    out << t << ",e," << 6000 - 10 * t << ",0,270,10,," << (t >= 100 ? "EAST" : "") << ",\n";
  }
  out.close();
  const Outcome one = Stream(path, 1), two = Stream(path, 2);
  ASSERT_TRUE(one.streamed);
  ASSERT_EQ(one.run.vessels.size(), 2u);
  // The reader's records (vessels are listed by id: e, n).
  EXPECT_EQ(one.run.vessels[0].info.name, "EAST");
  EXPECT_EQ(one.run.vessels[1].info.type, "cargo");
  EXPECT_EQ(one.run.vessels[1].info.length_m, 90.0);
  // A crossing at right angles, both perspectives.
  EXPECT_EQ(one.run.encounters.size(), 2u);
  EXPECT_EQ(Dump(two.run), Dump(one.run));
}

TEST(Threads, ABadRowHalfWayIsTheSameErrorWithAnyThreadCount) {
  const fs::path dir = TempDir();
  std::vector<std::string> lines = Lines(WriteTraffic(dir));
  ASSERT_GT(lines.size(), 50'001u);
  // Line 50001 of the file (lines[50000]): its speed field (the 6th) is "fast".
  std::string& bad = lines[50'000];
  std::size_t comma = 0;
  for (int k = 0; k < 5; ++k) comma = bad.find(',', comma + 1);
  bad = bad.substr(0, comma + 1) + "fast";
  const std::string path = (dir / "bad.csv").string();
  WriteLines(path, lines);
  auto error_of = [&](int threads) -> std::string {
    try {
      Stream(path, threads);
    } catch (const common::Error& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string one = error_of(1);
  EXPECT_NE(one.find("bad.csv:50001:6:"), std::string::npos) << one;
  EXPECT_NE(one.find("'speed'"), std::string::npos) << one;
  EXPECT_NE(one.find("fast"), std::string::npos) << one;
  EXPECT_EQ(error_of(2), one);
  EXPECT_EQ(error_of(4), one);
}

TEST(Threads, RealAisGivesTheSameResults) {
  const std::string dir = std::string(ROADTEST_SOURCE_DIR) + "/../shared/data/ais/kystverket";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " not present";
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".csv" && e.path().filename() != "full_shipdata.csv")
      files.push_back(e.path().string());
  ASSERT_FALSE(files.empty());
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    auto load = [&](int threads) {
      EvaluationRun run;
      run.config = EvalConfig{};
      LoadAndEvaluate({{file, Format::kAis}},
                      {.ships_path = dir + "/full_shipdata.csv", .threads = threads}, run.config,
                      &run);
      return Dump(run);
    };
    const auto expected = load(1);
    EXPECT_EQ(load(2), expected);
    EXPECT_EQ(load(3), expected);
  }
}

TEST(Threads, EngineRefusesZeroThreads) {
  EXPECT_THROW(EncounterEngine(
                   EvalConfig{}, [](EncounterResult&&) {}, EncounterEngine::Options{.threads = 0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace roadtest::evaluator::io
