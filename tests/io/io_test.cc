// Tests of the log readers (evaluator/io/readers.h): the three formats on
// small hand-written fixtures (tests/data/), the real Kystverket AIS samples
// (../shared/data/ais/kystverket/, skipped when absent), and every bad-input
// path with its pinned error id and text.
//
// Reference numbers for lat/lon -> local metres (WGS84, a = 6378137 m,
// e^2 = 0.00669438): east per 0.001 deg of longitude = N cos(lat) * pi/180e3,
// north per 0.001 deg of latitude = M * pi/180e3, with
//   lat 40:    N cos = 4892708 m -> 85.394 m;  M = 6361816 m -> 111.033 m
//   lat 42.358: N cos = 4720299 m -> 82.385 m
//   lat 63.4:  N cos = 2863542 m -> 49.978 m;  M = 6386645 m -> 111.468 m
// The tangent plane departs from these arcs by < 3 mm over 200 m.
// Knots to m/s: x 1852/3600 = 0.514444.

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "evaluator/io/driver.h"
#include "evaluator/io/readers.h"

namespace roadtest::evaluator::io {
namespace {

constexpr double kKnot = 0.514444;  // m/s per knot, 6 digits (1852/3600 = 0.5144444...)

std::string DataPath(const std::string& name) {
  return std::string(ROADTEST_SOURCE_DIR) + "/tests/data/" + name;
}

std::string KystverketPath(const std::string& name) {
  return std::string(ROADTEST_SOURCE_DIR) + "/../shared/data/ais/kystverket/" + name;
}

// Writes `content` (binary-exact) to a fresh file in the test temp dir; the
// process id keeps concurrent test processes (ctest -j, two build trees) apart.
// Files written by WriteTemp, removed when the process ends.
struct TempFiles {
  std::vector<std::string> paths;
  ~TempFiles() {
    for (const auto& p : paths) std::remove(p.c_str());
  }
};
TempFiles& Written() {
  static TempFiles files;
  return files;
}

std::string WriteTemp(const std::string& name, const std::string& content) {
  const std::string path =
      ::testing::TempDir() + "roadtest_io_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  Written().paths.push_back(path);
  return path;
}

std::optional<common::Error> Catch(const std::function<void()>& f) {
  try {
    f();
  } catch (const common::Error& e) {
    return e;
  }
  return std::nullopt;
}

// Expects f() to throw roadtest::common::Error `id` with exactly `message` after the id.
void ExpectError(const std::function<void()>& f, const std::string& id,
                 const std::string& message) {
  const std::optional<common::Error> e = Catch(f);
  ASSERT_TRUE(e.has_value()) << "no roadtest::common::Error thrown; expected " << id;
  EXPECT_EQ(e->id(), "roadtest." + id);
  EXPECT_EQ(std::string(e->what()), "[roadtest." + id + "] " + message);
}

const Track& TrackOf(const LoadedLog& log, const std::string& id) {
  for (const Track& t : log.tracks) {
    if (t.info().id == id) return t;
  }
  ADD_FAILURE() << "no track " << id;
  return log.tracks.front();
}

std::vector<std::string> Ids(const LoadedLog& log) {
  std::vector<std::string> ids;
  for (const Track& t : log.tracks) ids.push_back(t.info().id);
  return ids;
}

using Notes = std::vector<std::string>;

// ---------------------------------------------------------------- formats

TEST(Format, NamesRoundTrip) {
  // Confirms the CLI names map to formats and back, and unknown names are rejected.
  EXPECT_EQ(FormatFromName("auto"), Format::kAuto);
  EXPECT_EQ(FormatFromName("csv"), Format::kTrackCsv);
  EXPECT_EQ(FormatFromName("ais"), Format::kAis);
  EXPECT_EQ(FormatFromName("alog"), Format::kAlog);
  EXPECT_EQ(FormatFromName("CSV"), std::nullopt);
  EXPECT_EQ(FormatFromName("nmea"), std::nullopt);
  for (Format f : {Format::kAuto, Format::kTrackCsv, Format::kAis, Format::kAlog}) {
    EXPECT_EQ(FormatFromName(FormatName(f)), f);
  }
}

TEST(Format, DetectsEveryFixture) {
  // Confirms sniffing the first lines picks the right reader for each layout.
  struct Case {
    std::string file;
    Format format;
  };
  for (const Case& c :
       {Case{"track_basic.csv", Format::kTrackCsv}, Case{"track_unsorted.csv", Format::kTrackCsv},
        Case{"track_latlon.csv", Format::kTrackCsv}, Case{"ais_marinecadastre.csv", Format::kAis},
        Case{"ais_kystverket_small.csv", Format::kAis}, Case{"mission.alog", Format::kAlog},
        Case{"mission_latlon.alog", Format::kAlog}}) {
    SCOPED_TRACE(c.file);
    EXPECT_EQ(DetectFormat(DataPath(c.file)), c.format);
  }
  // An alog without the '%' banner is recognised by its TIME VAR SOURCE VALUE line.
  EXPECT_EQ(DetectFormat(WriteTemp("bare.alog", "\n12.5  NAV_X  uSimMarine  3\n")), Format::kAlog);
}

TEST(Format, DetectRejectsUnknownEmptyAndBinary) {
  // Confirms DetectFormat names the file and says why it cannot choose.
  const std::string unknown = WriteTemp("unknown.txt", "hello world\nsecond line\n");
  ExpectError([&] { DetectFormat(unknown); }, "input.204",
              unknown +
                  ": unknown input format: first line 'hello world' is neither a track CSV "
                  "header (time,id,...), an AIS CSV header (MMSI,BaseDateTime,... or "
                  "mmsi;date_time_utc;...) nor a MOOS alog line");
  const std::string ships = DataPath("ais_ships.csv");  // a register, not a log
  EXPECT_EQ(Catch([&] { DetectFormat(ships); })->id(), "roadtest.input.204");
  const std::string empty = WriteTemp("detect_empty.csv", "");
  ExpectError([&] { DetectFormat(empty); }, "input.202", empty + ": file is empty");
  const std::string binary = WriteTemp("detect_binary.bin", std::string("\x89PNG\r\n\x1a\n", 8));
  ExpectError([&] { DetectFormat(binary); }, "input.203",
              binary + ": binary data (byte 0x1a at offset 6); expected a text log");
}

TEST(Format, LoadDispatchesOnDetectedFormat) {
  // Confirms Load(kAuto) gives the same tracks as the format's own loader.
  const LoadedLog a = Load(DataPath("mission.alog"), Format::kAuto, {});
  const LoadedLog b = LoadAlog(DataPath("mission.alog"), {});
  EXPECT_EQ(Ids(a), Ids(b));
  EXPECT_EQ(Ids(Load(DataPath("track_basic.csv"), Format::kTrackCsv, {})),
            (std::vector<std::string>{"own", "tgt"}));
}

// ---------------------------------------------------------------- file-level bad input

TEST(BadFile, EveryReaderRejectsMissingEmptyWhitespaceBinaryAndDirectory) {
  // Confirms the four readers share one contract for unusable files: input.201
  // (cannot open/read), 202 (empty), 203 (binary), each naming the file.
  const std::string missing = ::testing::TempDir() + "roadtest_io_does_not_exist.csv";
  const std::string empty = WriteTemp("empty.csv", "");
  const std::string blank = WriteTemp("blank.csv", "  \n\t\n\r\n");
  const std::string nul = WriteTemp("nul.csv", std::string("time,id\0,x\n", 11));
  const std::string dir = ::testing::TempDir();
  const std::vector<std::pair<std::string, std::function<void(const std::string&)>>> readers = {
      {"TrackCsvReader", [](const std::string& p) { TrackCsvReader r(p); }},
      {"LoadTrackCsv", [](const std::string& p) { LoadTrackCsv(p, {}); }},
      {"LoadAis", [](const std::string& p) { LoadAis(p, {}); }},
      {"LoadAlog", [](const std::string& p) { LoadAlog(p, {}); }},
      {"DetectFormat", [](const std::string& p) { DetectFormat(p); }},
  };
  for (const auto& [name, read] : readers) {
    SCOPED_TRACE(name);
    ExpectError([&] { read(missing); }, "input.201",
                missing + ": cannot open file: No such file or directory");
    ExpectError([&] { read(empty); }, "input.202", empty + ": file is empty");
    ExpectError([&] { read(blank); }, "input.202", blank + ": file is empty (only whitespace)");
    ExpectError([&] { read(nul); }, "input.203",
                nul + ": binary data (byte 0x00 at offset 7); expected a text log");
    ExpectError([&] { read(dir); }, "input.201", dir + ": cannot read file: Is a directory");
  }
}

// ---------------------------------------------------------------- track CSV

TEST(TrackCsv, ReadsEveryColumnOfTheBasicFixture) {
  // Confirms values pass through unchanged, optional columns become optionals,
  // quoted names keep their comma, heading/cog 360 become 0, blank lines are skipped.
  const LoadedLog log = LoadTrackCsv(DataPath("track_basic.csv"), {});
  ASSERT_EQ(Ids(log), (std::vector<std::string>{"own", "tgt"}));
  EXPECT_TRUE(log.warnings.empty());
  EXPECT_TRUE(log.vessel_notes.empty());
  EXPECT_FALSE(log.origin_lat_lon.has_value());
  EXPECT_FALSE(log.utc_start.has_value());

  const Track& own = TrackOf(log, "own");
  EXPECT_EQ(own.info().name, "Own Ship");
  EXPECT_EQ(own.info().type, "usv");
  EXPECT_EQ(own.info().length_m, 12.0);
  EXPECT_EQ(own.max_gap_s(), 60.0);
  ASSERT_EQ(own.size(), 3u);
  EXPECT_EQ(own[2].t_s, 20.0);
  EXPECT_EQ(own[2].pos_m.x(), 8.7);
  EXPECT_EQ(own[2].pos_m.y(), 99.2);
  EXPECT_EQ(own[2].heading_deg, 10.0);
  EXPECT_EQ(own[2].speed_mps, 5.5);
  EXPECT_FALSE(own[0].cog_deg.has_value());
  EXPECT_FALSE(own[0].sog_mps.has_value());

  const Track& tgt = TrackOf(log, "tgt");
  EXPECT_EQ(tgt.info().name, "Target, The");
  EXPECT_EQ(tgt.info().type, "cargo");
  EXPECT_EQ(tgt.info().length_m, 120.0);
  ASSERT_EQ(tgt.size(), 3u);
  EXPECT_EQ(tgt[0].pos_m.y(), 1000.0);
  EXPECT_EQ(tgt[0].cog_deg, 182.5);
  EXPECT_EQ(tgt[0].sog_mps, 5.2);
  EXPECT_EQ(tgt[2].pos_m.x(), -1.5);
  EXPECT_EQ(tgt[2].heading_deg, 0.0);  // written 360
  EXPECT_EQ(tgt[2].cog_deg, 0.0);      // written 360
}

TEST(TrackCsv, StreamingReaderReportsLinesAndInternsVessels) {
  // Confirms Next() yields rows in file order with their 1-based line numbers
  // (header = line 1, the blank line 7 skipped), and vessels() collects info.
  TrackCsvReader reader(DataPath("track_basic.csv"));
  EXPECT_EQ(reader.line(), 1u);
  Row row;
  std::vector<std::pair<std::string, std::size_t>> seen;
  while (reader.Next(&row)) seen.emplace_back(row.vessel_id, row.line);
  EXPECT_EQ(seen, (std::vector<std::pair<std::string, std::size_t>>{
                      {"own", 2}, {"tgt", 3}, {"own", 4}, {"tgt", 5}, {"own", 6}, {"tgt", 8}}));
  EXPECT_FALSE(reader.Next(&row));  // stays at end
  ASSERT_EQ(reader.vessels().size(), 2u);
  EXPECT_EQ(reader.vessels().at("tgt").length_m, 120.0);
  EXPECT_EQ(reader.vessels().at("own").id, "own");
}

TEST(TrackCsv, SortsUnsortedRowsDropsDuplicatesAndNotesOneSample) {
  // Confirms free column order, per-vessel sorting with a warning, duplicate
  // timestamps dropped keeping the first in file order, and the one-sample note.
  // Vessel a in file order: t = 2, 0, 1, 1. Each of the last three comes after
  // t = 2, so 3 rows are out of order. After a stable sort the two t = 1 rows
  // keep file order: x = 10 is kept, x = 99 dropped.
  const LoadedLog log = LoadTrackCsv(DataPath("track_unsorted.csv"), {});
  EXPECT_EQ(log.warnings, Notes{"3 rows out of time order, sorted"});
  const Track& a = TrackOf(log, "a");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].t_s, 0.0);
  EXPECT_EQ(a[1].pos_m.x(), 10.0);
  EXPECT_EQ(a[1].speed_mps, 1.0);
  EXPECT_EQ(a[2].pos_m.x(), 20.0);
  EXPECT_EQ(log.vessel_notes.at("a"), (Notes{"3 rows out of time order, sorted",
                                             "1 duplicate timestamp dropped (first kept)"}));
  const Track& b = TrackOf(log, "b");
  ASSERT_EQ(b.size(), 1u);  // kept, for the scoring core to ignore
  EXPECT_EQ(b[0].heading_deg, 45.0);
  EXPECT_EQ(log.vessel_notes.at("b"), Notes{"one sample: not evaluated"});
}

TEST(TrackCsv, ProjectsLatLonAroundTheFirstRow) {
  // Confirms lat/lon columns are projected with the first row as origin:
  // v1 moves 0.001 deg east at 63.4 N = 49.978 m; v2 is 0.001 deg north = 111.468 m.
  const LoadedLog log = LoadTrackCsv(DataPath("track_latlon.csv"), {});
  ASSERT_TRUE(log.origin_lat_lon.has_value());
  EXPECT_EQ(log.origin_lat_lon->first, 63.4);
  EXPECT_EQ(log.origin_lat_lon->second, 10.0);
  const Track& v1 = TrackOf(log, "v1");
  EXPECT_NEAR(v1[0].pos_m.x(), 0.0, 1e-9);
  EXPECT_NEAR(v1[1].pos_m.x(), 49.978, 0.01);
  EXPECT_NEAR(v1[1].pos_m.y(), 0.0, 0.01);
  const Track& v2 = TrackOf(log, "v2");
  EXPECT_NEAR(v2[0].pos_m.x(), 0.0, 0.01);
  EXPECT_NEAR(v2[0].pos_m.y(), 111.468, 0.01);
}

TEST(TrackCsv, AcceptsBomCrlfSpacesQuotesAndCase) {
  // Confirms the tolerated surface variations: UTF-8 BOM, CRLF, spaces around
  // fields and names, upper-case names, '+' signs, "" escapes inside quotes.
  const std::string path = WriteTemp("variants.csv",
                                     "\xEF\xBB\xBF Time , ID ,X,Y,Heading,Speed,Name\r\n"
                                     " 1.5 , a , +3 ,-4, 90 ,2,\"The \"\"Big\"\" One\"\r\n");
  const LoadedLog log = LoadTrackCsv(path, {});
  ASSERT_EQ(log.tracks.size(), 1u);
  const Track& a = log.tracks[0];
  EXPECT_EQ(a.info().id, "a");
  EXPECT_EQ(a.info().name, "The \"Big\" One");
  EXPECT_EQ(a[0].t_s, 1.5);
  EXPECT_EQ(a[0].pos_m.x(), 3.0);
  EXPECT_EQ(a[0].pos_m.y(), -4.0);
}

TEST(TrackCsv, TrimsSpacesAndTabsAroundUnquotedFields) {
  // Confirms the unquoted path trims a space or tab on either side of a
  // field, and leaves a field without either as it is: t = 2.5, id "b",
  // x = 7, y = -1, heading 180, speed 3.
  const std::string path = WriteTemp("tabs.csv",
                                     "time,id,x,y,heading,speed\n"
                                     "\t2.5 ,b\t, 7,-1 ,\t 180\t ,3\n");
  const LoadedLog log = LoadTrackCsv(path, {});
  ASSERT_EQ(log.tracks.size(), 1u);
  const Track& b = log.tracks[0];
  EXPECT_EQ(b.info().id, "b");
  EXPECT_EQ(b[0].t_s, 2.5);
  EXPECT_EQ(b[0].pos_m.x(), 7.0);
  EXPECT_EQ(b[0].pos_m.y(), -1.0);
  EXPECT_EQ(b[0].heading_deg, 180.0);
  EXPECT_EQ(b[0].speed_mps, 3.0);
}

TEST(TrackCsv, ReadsLongFilesAcrossBlockBoundaries) {
  // Confirms rows split across the 1 MiB read blocks are parsed whole:
  // 60000 rows of ~25 bytes = ~1.5 MiB; row k has x = k, so the sum of x over
  // the rows is 0 + 1 + ... + 59999 = 59999 * 60000 / 2 = 1799970000.
  std::string content = "time,id,x,y,heading,speed\n";
  for (int k = 0; k < 60000; ++k) {
    content +=
        std::to_string(k) + ",v" + std::to_string(k % 3) + "," + std::to_string(k) + ",0,90,1.25\n";
  }
  const std::string path = WriteTemp("long.csv", content);
  TrackCsvReader reader(path);
  Row row;
  double sum_x = 0.0;
  std::size_t rows = 0;
  while (reader.Next(&row)) {
    sum_x += row.state.pos_m.x();
    ++rows;
  }
  EXPECT_EQ(rows, 60000u);
  EXPECT_EQ(sum_x, 1799970000.0);
  EXPECT_EQ(reader.line(), 60001u);
  EXPECT_EQ(reader.vessels().size(), 3u);
}

TEST(TrackCsv, RejectsBadHeaders) {
  // Confirms every header problem names the file, line 1, the column and the header.
  struct Case {
    std::string header;
    std::string id;
    std::string message;  // after "PATH:"
  };
  const std::string known =
      "required time,id,x,y (or lat,lon),heading,speed; optional cog,sog,type,length,name,kind";
  const std::vector<Case> cases = {
      {"time,id,x,y,speed", "input.205",
       "1: header misses required column 'heading' (header 'time,id,x,y,speed'; " + known + ")"},
      {"time,id,x,heading,speed", "input.205",
       "1: header misses required column 'y' (header 'time,id,x,heading,speed'; " + known + ")"},
      {"time,id,lat,heading,speed", "input.205",
       "1: header misses required column 'lon' (header 'time,id,lat,heading,speed'; " + known +
           ")"},
      {"time,id,x,y,heading,spd", "input.206", "1:6: unknown column 'spd' (" + known + ")"},
      {"0,a,0,0,90,1", "input.206",
       "1:1: unknown column '0' (" + known + "); is the header line missing?"},
      {"time,id,x,y,heading,speed,x", "input.206", "1:7: duplicate column 'x' (also column 3)"},
      {"time,id,x,y,heading,,speed", "input.206",
       "1:6: empty column name in header 'time,id,x,y,heading,,speed'"},
      {"time,id,x,y,lat,lon,heading,speed", "input.206",
       "1: header has both x/y and lat/lon columns; give one position pair (header "
       "'time,id,x,y,lat,lon,heading,speed')"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.header);
    const std::string path = WriteTemp("bad_header.csv", c.header + "\n0,a,0,0,90,1\n");
    ExpectError([&] { TrackCsvReader r(path); }, c.id, path + ":" + c.message);
  }
}

TEST(TrackCsv, RejectsMalformedRowsWithFileLineColumnAndValue) {
  // Confirms each malformed-row rule throws its id with "FILE:LINE:COLUMN:
  // field 'NAME' = 'VALUE' ..." (COLUMN = 1-based field index). The bad row is
  // line 3, after a good row on line 2.
  struct Case {
    std::string header, row, id, message;  // message after "PATH:"
  };
  const std::string h = "time,id,x,y,heading,speed";
  const std::string ho = "time,id,x,y,heading,speed,cog,sog,length";
  const std::string hl = "time,id,lat,lon,heading,speed";
  const std::vector<Case> cases = {
      {h, "1,a,0,0,90", "input.207", "3: row has 5 fields, header has 6 ('" + h + "')"},
      {h, "1,a,0,0,90,1,7", "input.207", "3: row has 7 fields, header has 6 ('" + h + "')"},
      {h, "1,\"a,0,0,90,1", "input.207", "3: unterminated quote"},
      {h, "1,a,0,0,90,abc", "input.209", "3:6: field 'speed' = 'abc' is not a number"},
      {h, "12:00,a,0,0,90,1", "input.209", "3:1: field 'time' = '12:00' is not a number"},
      {h, "1,a,1.2.3,0,90,1", "input.209", "3:3: field 'x' = '1.2.3' is not a number"},
      {h, "1,a,nan,0,90,1", "input.210", "3:3: field 'x' = 'nan' is not finite"},
      {h, "1,a,0,0,90,inf", "input.210", "3:6: field 'speed' = 'inf' is not finite"},
      {h, "1,a,0,1e999,90,1", "input.210", "3:4: field 'y' = '1e999' is not finite"},
      {h, "1,a,,0,90,1", "input.208", "3:3: field 'x' is empty"},
      {h, "1,,0,0,90,1", "input.208", "3:2: field 'id' is empty"},
      {h, "1,a,0,0,361,1", "input.211", "3:5: field 'heading' = '361' must be in [0, 360] deg"},
      {h, "1,a,0,0,-0.1,1", "input.211", "3:5: field 'heading' = '-0.1' must be in [0, 360] deg"},
      {h, "1,a,0,0,90,-0.5", "input.211", "3:6: field 'speed' = '-0.5' must be >= 0 m/s"},
      {ho, "1,a,0,0,90,1,400,1,5", "input.211", "3:7: field 'cog' = '400' must be in [0, 360] deg"},
      {ho, "1,a,0,0,90,1,10,-1,5", "input.211", "3:8: field 'sog' = '-1' must be >= 0 m/s"},
      {ho, "1,a,0,0,90,1,10,1,0", "input.211",
       "3:9: field 'length' = '0' must be > 0 m (leave empty when unknown)"},
      {ho, "1,a,0,0,90,1,10,1,long", "input.209", "3:9: field 'length' = 'long' is not a number"},
      {hl, "1,a,95,10,90,1", "input.211", "3:3: field 'lat' = '95' must be in [-90, 90] deg"},
      {hl, "1,a,60,-181,90,1", "input.211", "3:4: field 'lon' = '-181' must be in [-180, 180] deg"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.row);
    const std::string good = c.header == hl   ? "0,a,60,10,90,1"
                             : c.header == ho ? "0,a,0,0,90,1,,,"
                                              : "0,a,0,0,90,1";
    const std::string path = WriteTemp("bad_row.csv", c.header + "\n" + good + "\n" + c.row + "\n");
    ExpectError([&] { LoadTrackCsv(path, {}); }, c.id, path + ":" + c.message);
    // The streaming reader reports the same error on its second Next().
    TrackCsvReader reader(path);
    Row row;
    ASSERT_TRUE(reader.Next(&row));
    EXPECT_EQ(Catch([&] { reader.Next(&row); })->id(), "roadtest." + c.id);
  }
}

TEST(TrackCsv, HeaderOnlyIsNoData) {
  // Confirms a header without rows is an error for the loader (nothing to
  // evaluate) but simply end-of-file for the streaming reader.
  const std::string path = WriteTemp("header_only.csv", "time,id,x,y,heading,speed\n\n");
  TrackCsvReader reader(path);
  Row row;
  EXPECT_FALSE(reader.Next(&row));
  ExpectError([&] { LoadTrackCsv(path, {}); }, "input.215",
              path + ": no data rows after the header");
}

TEST(TrackCsv, RejectsInvalidOptions) {
  // Confirms a non-positive max_gap_s is refused before the file is read.
  LoadOptions o;
  o.max_gap_s = 0.0;
  ExpectError([&] { LoadTrackCsv(DataPath("track_basic.csv"), o); }, "input.216",
              "load options: max_gap_s = 0 must be > 0");
}

// ---------------------------------------------------------------- AIS

TEST(Ais, MarineCadastreConversionsAndResampling) {
  // Confirms the MarineCadastre layout: knots -> m/s, lat/lon around the
  // earliest report, heading 511 -> COG, COG 360 -> unknown, resampling onto
  // t = k * 10 s with linear interpolation, headings between reports.
  const LoadedLog log = LoadAis(DataPath("ais_marinecadastre.csv"), {});
  EXPECT_EQ(log.utc_start, "2023-01-01T00:00:00Z");
  ASSERT_TRUE(log.origin_lat_lon.has_value());
  EXPECT_EQ(*log.origin_lat_lon, std::make_pair(40.0, -70.001));  // 367000001 at 00:00:00
  // 367000003 only has the not-available position 91/181: dropped.
  EXPECT_EQ(Ids(log), (std::vector<std::string>{"367000001", "367000002", "367000004"}));
  EXPECT_EQ(log.warnings, (Notes{"vessel 367000003: no usable report, dropped",
                                 "1 report out of time order within a vessel, sorted"}));

  const Track& a = TrackOf(log, "367000001");
  EXPECT_EQ(a.info().name, "ALPHA ONE");
  EXPECT_EQ(a.info().type, "cargo");  // AIS type 70
  EXPECT_EQ(a.info().length_m, 180.0);
  // Raw reports after sorting and dropping the duplicate 00:00:20 reception:
  // t = 0 (10 kn, COG 90, heading 511), 20 (12.3 kn, COG 360, heading 88), 40 (12.3 kn, heading
  // 92).
  ASSERT_EQ(a.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(a[i].t_s, 10.0 * static_cast<double>(i));
  // t = 0: heading from COG 90; 10 kn * 0.514444 = 5.14444 m/s.
  EXPECT_EQ(a[0].pos_m, Vec2(0.0, 0.0));
  EXPECT_EQ(a[0].heading_deg, 90.0);
  EXPECT_NEAR(a[0].speed_mps, 10.0 * kKnot, 1e-5);
  EXPECT_EQ(a[0].cog_deg, 90.0);
  EXPECT_NEAR(a[0].sog_mps.value_or(-1), 5.14444, 1e-5);
  // t = 10, halfway: (10 + 12.3) / 2 = 11.15 kn * 0.514444 = 5.73605 m/s;
  // heading (90 + 88) / 2 = 89; x = 85.394 / 2 = 42.697 m; COG unknown at t = 20 -> none.
  EXPECT_NEAR(a[1].speed_mps, 5.73605, 1e-4);
  EXPECT_NEAR(a[1].sog_mps.value_or(-1), 5.73605, 1e-4);
  EXPECT_NEAR(a[1].heading_deg, 89.0, 1e-9);
  EXPECT_NEAR(a[1].pos_m.x(), 42.697, 0.01);
  EXPECT_FALSE(a[1].cog_deg.has_value());
  // t = 20, on the first 00:00:20 reception (the second, 99 kn, was dropped):
  // 12.3 kn * 0.514444 = 6.32766 m/s; 0.001 deg east at 40 N = 85.394 m.
  EXPECT_NEAR(a[2].speed_mps, 6.32766, 1e-4);
  EXPECT_EQ(a[2].heading_deg, 88.0);
  EXPECT_NEAR(a[2].pos_m.x(), 85.394, 0.01);
  EXPECT_NEAR(a[2].pos_m.y(), 0.0, 0.01);
  EXPECT_FALSE(a[2].cog_deg.has_value());
  EXPECT_NEAR(a[3].heading_deg, 90.0, 1e-9);   // (88 + 92) / 2
  EXPECT_NEAR(a[4].pos_m.x(), 170.788, 0.01);  // 0.002 deg east
  EXPECT_EQ(log.vessel_notes.at("367000001"),
            (Notes{"COG not available in 1 report", "1 report out of time order, sorted",
                   "1 duplicate reception dropped (same MMSI and time, first kept)",
                   "heading from COG in 1 of 4 reports"}));

  // SOG 102.3 = not available and no calc_speed column: that report is dropped,
  // the other one (t = 30, on the grid) stays as a one-sample track.
  const Track& b = TrackOf(log, "367000002");
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].t_s, 30.0);
  EXPECT_NEAR(b[0].speed_mps, 2.57222, 1e-5);  // 5 kn * 0.514444
  EXPECT_EQ(b[0].heading_deg, 181.0);
  // 0.009 deg north at 40 N: 9 * 111.033 = 999.31 m; 0.001 deg east at 40.009 N
  // is 85.394 * cos(40.009)/cos(40) ~ 85.383 m.
  EXPECT_NEAR(b[0].pos_m.y(), 999.31, 0.02);
  EXPECT_NEAR(b[0].pos_m.x(), 85.383, 0.01);
  EXPECT_EQ(b.info().type, "pleasure-craft");  // AIS type 37
  EXPECT_EQ(log.vessel_notes.at("367000002"),
            (Notes{"1 report without SOG or calc_speed dropped", "one sample: not evaluated"}));

  // Two reports 100 s apart (> max_gap_s 60): never interpolated.
  const Track& d = TrackOf(log, "367000004");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[1].t_s, 100.0);
  EXPECT_FALSE(d.At(50.0).has_value());
  EXPECT_NEAR(d[0].pos_m.y(), 555.17, 0.01);  // 0.005 deg north at 40 N
  EXPECT_EQ(d[0].speed_mps, 0.0);
  EXPECT_EQ(d[0].heading_deg, 45.0);
  EXPECT_EQ(d.info().type, "tug");  // AIS type 52
  EXPECT_EQ(log.vessel_notes.at("367000004"), Notes{"COG not available in 2 reports"});
  EXPECT_EQ(log.vessel_notes.at("367000003"), (Notes{"1 report without a valid position dropped",
                                                     "no usable report: vessel dropped"}));
}

TEST(Ais, RawReportsWhenResamplingIsOff) {
  // Confirms resample_period_s = 0 keeps the three distinct raw reports of 367000001.
  LoadOptions o;
  o.resample_period_s = 0.0;
  const LoadedLog log = LoadAis(DataPath("ais_marinecadastre.csv"), o);
  const Track& a = TrackOf(log, "367000001");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[1].t_s, 20.0);
  EXPECT_EQ(a[2].t_s, 40.0);
  EXPECT_EQ(a[2].heading_deg, 92.0);
}

TEST(Ais, ShipsRegisterOverridesStaticData) {
  // Confirms full_shipdata.csv rows (';', CRLF) override name/type/length with
  // the last non-missing value per MMSI (-99 and empty are missing), and
  // vessels absent from the register are noted.
  LoadOptions o;
  o.ships_path = DataPath("ais_ships.csv");
  const LoadedLog log = LoadAis(DataPath("ais_marinecadastre.csv"), o);
  const Track& a = TrackOf(log, "367000001");
  EXPECT_EQ(a.info().length_m, 185.0);  // register 185 (the later -99 is missing), AIS said 180
  EXPECT_EQ(a.info().name, "ALPHA ONE");
  EXPECT_EQ(a.info().type, "cargo");
  const Track& d = TrackOf(log, "367000004");
  EXPECT_EQ(d.info().name, "DELTA TUG");
  EXPECT_EQ(d.info().type, "tug");
  EXPECT_FALSE(d.info().length_m.has_value());
  EXPECT_EQ(log.vessel_notes.at("367000002").front(), "not in the ships register");
}

TEST(Ais, KystverketLayoutWithCalcSpeedFallback) {
  // Confirms the ';' Kystverket layout (leading "Unnamed: 0" column, space in
  // the time): SOG 102.3 falls back to calc_speed 13.2 kn * 0.514444 = 6.79066
  // m/s (no sog_mps: it is not a SOG), heading 511 at 12.3 kn falls back to COG 68.
  LoadOptions o;
  o.resample_period_s = 0.0;
  const LoadedLog log = LoadAis(DataPath("ais_kystverket_small.csv"), o);
  EXPECT_EQ(log.utc_start, "2020-01-01T04:19:48Z");
  ASSERT_EQ(log.tracks.size(), 1u);
  const Track& v = log.tracks[0];
  EXPECT_EQ(v.info().id, "257000001");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NEAR(v[0].speed_mps, 6.79066, 1e-4);
  EXPECT_FALSE(v[0].sog_mps.has_value());
  EXPECT_EQ(v[0].heading_deg, 71.0);
  EXPECT_EQ(v[0].cog_deg, 67.7);
  EXPECT_EQ(v[1].t_s, 10.0);
  EXPECT_EQ(v[1].heading_deg, 68.0);
  EXPECT_NEAR(v[1].speed_mps, 6.32766, 1e-4);
  // 0.00107 deg east at 63.4 N ~ 1.07 * 49.978 = 53.48 m; 0.0002 deg north ~ 22.29 m.
  EXPECT_NEAR(v[1].pos_m.x(), 53.48, 0.05);
  EXPECT_NEAR(v[1].pos_m.y(), 22.29, 0.05);
  EXPECT_EQ(log.vessel_notes.at("257000001"),
            (Notes{"SOG not available in 1 report: calc_speed used",
                   "heading from COG in 1 of 2 reports"}));
}

TEST(Ais, StationaryVesselWithoutHeadingKeepsItsReports) {
  // Confirms a moored vessel (heading 511, SOG < 0.5 kn so its COG is noise)
  // is kept with heading 0 and a note; a vessel with one heading spreads it
  // to its reports without one.
  const std::string path = WriteTemp("moored.csv",
                                     "mmsi;date_time_utc;sog;cog;true_heading;lon;lat\n"
                                     "1;2020-01-01 00:00:00;0.1;168.8;511;10.0;63.0\n"
                                     "1;2020-01-01 00:00:10;0.2;12.0;511;10.0;63.0\n"
                                     "2;2020-01-01 00:00:00;0.0;360;511;10.01;63.0\n"
                                     "2;2020-01-01 00:00:10;0.0;360;200;10.01;63.0\n");
  LoadOptions o;
  o.resample_period_s = 0.0;
  const LoadedLog log = LoadAis(path, o);
  EXPECT_EQ(TrackOf(log, "1")[1].heading_deg, 0.0);
  EXPECT_EQ(
      log.vessel_notes.at("1"),
      Notes{"no heading and no usable COG (SOG >= 0.5 kn) in any report: heading set to 0 deg"});
  EXPECT_EQ(TrackOf(log, "2")[0].heading_deg, 200.0);
  EXPECT_EQ(log.vessel_notes.at("2"),
            (Notes{"COG not available in 2 reports",
                   "no heading and no usable COG in 1 report: nearest reported heading used"}));
}

TEST(Ais, PositionSpikesAndNoFixPositionsAreDroppedWithANote) {
  // Vessel 1 runs north 0.0005 deg (55.7 m) every 10 s. Its report at 20 s
  // is 1 deg (111 km) off: neither 10 s neighbour reaches it at 102.2 kn
  // (500 m + 52.6 m/s x 10 s = 1026 m), while they reach each other (111 m in
  // 20 s), so it is dropped. Its report at 40 s is exactly 0 N 0 E (no fix).
  // Vessel 2's first and vessel 3's last report are such spikes too, judged
  // by the two reports after or before them. Vessel 4 crosses 0.9 deg (100
  // km) in an hour (27.8 m/s, within reach: 500 m + 52.6 x 3600 s) and keeps
  // it; vessel 5's two reports cannot tell which of them is wrong: both kept.
  const std::string path = WriteTemp("spikes.csv",
                                     "mmsi;date_time_utc;sog;cog;true_heading;lon;lat\n"
                                     "1;2020-01-01 00:00:00;11;0;0;10.0;63.0000\n"
                                     "1;2020-01-01 00:00:10;11;0;0;10.0;63.0005\n"
                                     "1;2020-01-01 00:00:20;11;0;0;10.0;64.0000\n"
                                     "1;2020-01-01 00:00:30;11;0;0;10.0;63.0015\n"
                                     "1;2020-01-01 00:00:40;11;0;0;0;0\n"
                                     "1;2020-01-01 00:00:50;11;0;0;10.0;63.0025\n"
                                     "2;2020-01-01 00:00:00;11;0;0;11.0;64.0000\n"
                                     "2;2020-01-01 00:00:10;11;0;0;11.0;63.0000\n"
                                     "2;2020-01-01 00:00:20;11;0;0;11.0;63.0005\n"
                                     "3;2020-01-01 00:00:00;11;0;0;12.0;63.0000\n"
                                     "3;2020-01-01 00:00:10;11;0;0;12.0;63.0005\n"
                                     "3;2020-01-01 00:00:20;11;0;0;12.0;62.0000\n"
                                     "4;2020-01-01 00:00:00;54;0;0;13.0;63.0000\n"
                                     "4;2020-01-01 01:00:00;54;0;0;13.0;63.9000\n"
                                     "4;2020-01-01 01:00:10;54;0;0;13.0;63.9025\n"
                                     "5;2020-01-01 00:00:00;11;0;0;14.0;63.0000\n"
                                     "5;2020-01-01 00:00:10;11;0;0;14.0;64.0000\n");
  LoadOptions o;
  o.resample_period_s = 0.0;
  const LoadedLog log = LoadAis(path, o);
  const std::string spike =
      "1 report off the vessel's track dropped (neither the report before nor the one after is "
      "within reach at 102.2 kn: a bad position, or another transponder on the MMSI)";
  auto times = [&](const std::string& id) {
    std::vector<double> t;
    const Track& track = TrackOf(log, id);
    for (std::size_t i = 0; i < track.size(); ++i) t.push_back(track[i].t_s);
    return t;
  };
  EXPECT_EQ(times("1"), (std::vector<double>{0, 10, 30, 50}));
  EXPECT_EQ(log.vessel_notes.at("1"),
            (Notes{"1 report at exactly 0 N 0 E (no position fix) dropped", spike}));
  EXPECT_EQ(times("2"), (std::vector<double>{10, 20}));
  EXPECT_EQ(log.vessel_notes.at("2"), Notes{spike});
  EXPECT_EQ(times("3"), (std::vector<double>{0, 10}));
  EXPECT_EQ(times("4"), (std::vector<double>{0, 3600, 3610}));
  EXPECT_EQ(log.vessel_notes.count("4"), 0u);
  EXPECT_EQ(times("5"), (std::vector<double>{0, 10}));
}

TEST(Ais, ReportsFarFromTheProjectionOriginWarnAndBeyondTenPercentAreRefused) {
  // The tangent plane at the earliest report shortens ranges along the line
  // to it by 1 - cos(angle). Vessel 2, 4.5 deg of latitude north (4.5 x
  // ~111.3 km = ~501 km), is shortened by 1 - cos(4.5 deg) = 0.31 %: a
  // warning (beyond 0.1 %). 30 deg north (~3340 km): 1 - cos(30 deg) = 13.4 %,
  // beyond 10 %: input.237. 2 deg north (~222 km, 0.06 %): nothing.
  auto file = [&](const std::string& name, double lat2) {
    std::ostringstream f;
    f << "mmsi;date_time_utc;sog;cog;true_heading;lon;lat\n"
      << "1;2020-01-01 00:00:00;5;0;0;10.0;60.0\n"
      << "1;2020-01-01 00:00:10;5;0;0;10.0;60.0005\n"
      << "2;2020-01-01 00:00:10;5;0;0;10.0;" << lat2 << "\n"
      << "2;2020-01-01 00:00:20;5;0;0;10.0;" << lat2 + 0.0005 << "\n";
    return WriteTemp(name, f.str());
  };
  EXPECT_TRUE(LoadAis(file("near.csv", 62.0), LoadOptions{}).warnings.empty());
  const LoadedLog log = LoadAis(file("far.csv", 64.5), LoadOptions{});
  ASSERT_EQ(log.warnings.size(), 1u);
  const std::string& w = log.warnings[0];
  const std::string head = "vessel 2 at t = 20 s (64.5005, 10) is ";
  ASSERT_EQ(w.substr(0, head.size()), head) << w;
  const int km = std::stoi(w.substr(head.size()));
  EXPECT_GE(km, 495) << w;
  EXPECT_LE(km, 505) << w;
  EXPECT_NE(w.find(" km from the projection origin (60, 10, the earliest report), where the "
                   "tangent plane shortens ranges by up to 0.3 %; evaluate regions this far apart "
                   "as separate files for exact ranges"),
            std::string::npos)
      << w;
  const std::string too_far = file("too_far.csv", 90.0 - 0.001);
  const std::optional<common::Error> e = Catch([&] { LoadAis(too_far, LoadOptions{}); });
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->id(), "roadtest.input.237");
  EXPECT_NE(std::string(e->what()).find("(at most 10 % allowed); evaluate regions this far apart "
                                        "as separate files"),
            std::string::npos)
      << e->what();
  EXPECT_NE(std::string(e->what()).find(too_far + ": vessel 2 at t = 20 s"), std::string::npos)
      << e->what();
}

TEST(Ais, ASpikeIsNeitherTheOriginNorTooFar) {
  // The earliest report, 30 deg away (beyond the 10 % of input.237), is a
  // spike: dropped before time 0 and the origin are taken, so the file loads
  // with time 0 and origin at the next report and no extent warning.
  const std::string path = WriteTemp("far_spike.csv",
                                     "mmsi;date_time_utc;sog;cog;true_heading;lon;lat\n"
                                     "1;2020-01-01 00:00:00;11;0;0;10.0;30.0000\n"
                                     "1;2020-01-01 00:00:10;11;0;0;10.0;60.0000\n"
                                     "1;2020-01-01 00:00:20;11;0;0;10.0;60.0005\n"
                                     "1;2020-01-01 00:00:30;11;0;0;10.0;60.0010\n");
  LoadOptions o;
  o.resample_period_s = 0.0;
  const LoadedLog log = LoadAis(path, o);
  EXPECT_TRUE(log.warnings.empty());
  ASSERT_TRUE(log.origin_lat_lon.has_value());
  EXPECT_EQ(log.origin_lat_lon->first, 60.0);
  EXPECT_EQ(log.utc_start, "2020-01-01T00:00:10Z");
  EXPECT_EQ(TrackOf(log, "1").size(), 3u);
  EXPECT_EQ(TrackOf(log, "1")[0].t_s, 0.0);
}

TEST(Ais, AHeaderWithoutTheColumnsIsShownShortAndSaysWhy) {
  // Line ends of a carriage return alone make the whole file the header: it
  // was printed whole (116 KB for a real file). Now at most 200 characters,
  // CR as \x0d, and the reason; a tab-separated header says so.
  std::string rows = "mmsi;date_time_utc;sog;cog;true_heading;lon;lat";
  for (int i = 0; i < 1000; ++i) rows += "\r1;2020-01-01 00:00:00;5;0;0;10.0;60.0";
  const std::string cr = WriteTemp("cr_only.csv", rows + "\r");
  const std::optional<common::Error> e = Catch([&] { LoadAis(cr, LoadOptions{}); });
  ASSERT_TRUE(e.has_value());
  const std::string what = e->what();
  const std::string head = "[roadtest.input.206] " + cr +
                           ":1: the header holds a carriage return: are the line ends a CR alone? "
                           "Convert them to LF or CRLF (header "
                           "'mmsi;date_time_utc;sog;cog;true_heading;lon;lat\\x0d1;2020";
  EXPECT_EQ(what.rfind(head, 0), 0u) << what;
  EXPECT_LT(what.size(), 21 + cr.size() + 400) << what;
  EXPECT_EQ(what.substr(what.size() - 5), "...')");
  const std::string tab = WriteTemp(
      "tab.csv", "mmsi\tdate_time_utc\tsog\tcog\tlon\tlat\n1\t2020-01-01 00:00:00\t5\t0\t10\t60\n");
  ExpectError([&] { LoadAis(tab, LoadOptions{}); }, "input.205",
              tab +
                  ":1: header misses required column 'mmsi' (header "
                  "'mmsi\\x09date_time_utc\\x09sog\\x09cog\\x09lon\\x09lat'; it holds tabs, and "
                  "fields are separated by ';' or ',')");
}

TEST(Ais, ARegisterMmsiWrittenAsANumberMatchesAndAnEmptyRegisterWarns) {
  // A spreadsheet writes 367000001 as 367000001.0: it matched no vessel. A
  // register without rows applied nothing, silently.
  LoadOptions o;
  o.ships_path = WriteTemp("ships_float.csv",
                           "mmsi;imo;name;callsign;length;width;type\n"
                           "367000001.0;1;FLOAT ONE;X;99;10;70\n"
                           "3670.00001;1;NOT AN MMSI;X;98;10;70\n");
  const LoadedLog log = LoadAis(DataPath("ais_marinecadastre.csv"), o);
  EXPECT_EQ(TrackOf(log, "367000001").info().name, "FLOAT ONE");
  EXPECT_EQ(TrackOf(log, "367000001").info().length_m, 99.0);
  for (const std::string& w : log.warnings) EXPECT_EQ(w.find("ships register"), std::string::npos);
  o.ships_path = WriteTemp("ships_empty.csv", "mmsi;imo;name;callsign;length;width;type\n");
  const LoadedLog empty = LoadAis(DataPath("ais_marinecadastre.csv"), o);
  ASSERT_FALSE(empty.warnings.empty());
  EXPECT_EQ(empty.warnings[0], "ships register " + o.ships_path +
                                   ": no data rows, so no vessel's name, type or length from it");
}

TEST(Ais, AColumnGivenTwiceIsAnError) {
  // The first copy was read and the second ignored, silently.
  const std::string dup = WriteTemp("dup.csv",
                                    "mmsi;date_time_utc;sog;cog;true_heading;lon;lat;SOG\n"
                                    "1;2020-01-01 00:00:00;5;0;0;10.0;60.0;6\n");
  ExpectError([&] { LoadAis(dup, LoadOptions{}); }, "input.206",
              dup + ":1:8: duplicate column 'sog' (also column 3)");
  const std::string both = WriteTemp("both.csv",
                                     "mmsi;date_time_utc;sog;cog;true_heading;lon;lat;latitude\n"
                                     "1;2020-01-01 00:00:00;5;0;0;10.0;60.0;61.0\n");
  ExpectError([&] { LoadAis(both, LoadOptions{}); }, "input.206",
              both + ":1:8: columns 'lat' (column 7) and 'latitude' are the same field; give one");
}

TEST(Ais, AnMmsiPaddedBeyondNineDigitsIsTheSameVessel) {
  // 0257000001 (one source's export) and 257000001 were two vessels that met
  // at 0 m. Zeros within 9 digits are the MMSI's own (002570001, a coast
  // station's): kept.
  const std::string path = WriteTemp("padded.csv",
                                     "mmsi;date_time_utc;sog;cog;true_heading;lon;lat\n"
                                     "257000001;2020-01-01 00:00:00;5;0;0;10.0;60.0\n"
                                     "0257000001;2020-01-01 00:00:10;5;0;0;10.0;60.0005\n"
                                     "002570001;2020-01-01 00:00:00;0;0;0;10.01;60.0\n"
                                     "002570001;2020-01-01 00:00:10;0;0;0;10.01;60.0\n");
  LoadOptions o;
  o.resample_period_s = 0.0;
  o.ships_path = WriteTemp("ships_padded.csv",
                           "mmsi;imo;name;callsign;length;width;type\n"
                           "00257000001;1;PADDED;X;50;10;70\n");
  const LoadedLog log = LoadAis(path, o);
  ASSERT_EQ(log.tracks.size(), 2u);
  EXPECT_EQ(TrackOf(log, "257000001").size(), 2u);
  EXPECT_EQ(TrackOf(log, "257000001").info().name, "PADDED");
  EXPECT_EQ(log.vessel_notes.at("257000001"),
            Notes{"MMSI written 0257000001 (zeros beyond its 9 digits) in one or more reports"});
  EXPECT_EQ(TrackOf(log, "002570001").size(), 2u);
}

TEST(Ais, IsolatedReportsBetweenGapsAreKeptOffGrid) {
  // Confirms a gap-free stretch too short to hold a grid time (reports at 3 s
  // and 7 s with a 10 s grid) keeps its raw reports instead of vanishing.
  const std::string path = WriteTemp("isolated.csv",
                                     "mmsi,basedatetime,lat,lon,sog,cog,heading\n"
                                     "5,2020-01-01T00:00:00,60,10,5,0,0\n"
                                     "6,2020-01-01T00:00:03,60,10,5,0,0\n"
                                     "6,2020-01-01T00:00:07,60.0001,10,5,0,0\n");
  const LoadedLog log = LoadAis(path, {});
  const Track& v = TrackOf(log, "6");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].t_s, 3.0);
  EXPECT_EQ(v[1].t_s, 7.0);
  EXPECT_EQ(log.vessel_notes.at("6"),
            Notes{"2 samples kept off the 10 s grid (reports between gaps > 60 s spanning no grid "
                  "time)"});
}

TEST(Ais, RejectsBadInput) {
  // Confirms AIS rows and headers fail with file, line, column and value.
  struct Case {
    std::string name, content, id, message;  // message after "PATH:"
  };
  const std::string h = "MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading";
  const std::string good = "1,2023-01-01T00:00:00,40,-70,1,0,0";
  const std::vector<Case> cases = {
      {"missing column",
       "MMSI,BaseDateTime,LAT,LON,SOG,Heading\n1,2023-01-01T00:00:00,40,-70,1,0\n", "input.205",
       "1: header misses required column 'cog' (header 'MMSI,BaseDateTime,LAT,LON,SOG,Heading')"},
      {"missing time column", "mmsi;lat;lon;sog;cog;true_heading\n1;40;-70;1;0;0\n", "input.205",
       "1: header misses required column 'basedatetime' (or 'date_time_utc') (header "
       "'mmsi;lat;lon;sog;cog;true_heading')"},
      {"bad date", h + "\n" + good + "\n1,2023-13-01T00:00:00,40,-70,1,0,0\n", "input.212",
       "3:2: field 'basedatetime' = '2023-13-01T00:00:00' is not a UTC date-time (YYYY-MM-DD "
       "hh:mm:ss or YYYY-MM-DDThh:mm:ss)"},
      {"bad time of day", h + "\n1,2023-01-01T24:00:00,40,-70,1,0,0\n", "input.212",
       "2:2: field 'basedatetime' = '2023-01-01T24:00:00' is not a UTC date-time (YYYY-MM-DD "
       "hh:mm:ss or YYYY-MM-DDThh:mm:ss)"},
      {"sog not a number", h + "\n1,2023-01-01T00:00:00,40,-70,fast,0,0\n", "input.209",
       "2:5: field 'sog' = 'fast' is not a number"},
      {"lat NaN", h + "\n1,2023-01-01T00:00:00,NaN,-70,1,0,0\n", "input.210",
       "2:3: field 'lat' = 'NaN' is not finite"},
      {"empty mmsi", h + "\n,2023-01-01T00:00:00,40,-70,1,0,0\n", "input.208",
       "2:1: field 'mmsi' is empty"},
      {"mmsi not digits", h + "\nABC,2023-01-01T00:00:00,40,-70,1,0,0\n", "input.209",
       "2:1: field 'mmsi' = 'ABC' is not a number"},
      {"header quote", "MMSI,\"BaseDateTime,LAT,LON,SOG,COG,Heading\n" + good + "\n", "input.206",
       "1: header has an unterminated quote"},
      {"field count", h + "\n" + good + ",extra\n", "input.207",
       "2: row has 8 fields, header has 7 ('" + h + "')"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = WriteTemp("bad_ais.csv", c.content);
    ExpectError([&] { LoadAis(path, {}); }, c.id, path + ":" + c.message);
  }
  const std::string header_only = WriteTemp("ais_header_only.csv", h + "\n");
  ExpectError([&] { LoadAis(header_only, {}); }, "input.215",
              header_only + ": no data rows after the header");
  const std::string unusable =
      WriteTemp("ais_unusable.csv", h + "\n1,2023-01-01T00:00:00,91,181,1,0,0\n");
  ExpectError([&] { LoadAis(unusable, {}); }, "input.215",
              unusable + ": no usable AIS report (every row lacks a valid position or speed)");
}

TEST(Ais, RejectsBadShipsRegisterAndOptions) {
  // Confirms a ships register without a needed column names the register
  // file, and unusable resampling options are refused.
  LoadOptions o;
  o.ships_path = WriteTemp("ships_bad.csv", "mmsi;imo;name;callsign;width;type\n1;2;x;y;3;70\n");
  ExpectError([&] { LoadAis(DataPath("ais_marinecadastre.csv"), o); }, "input.205",
              o.ships_path +
                  ":1: header misses required column 'length' (header "
                  "'mmsi;imo;name;callsign;width;type')");
  LoadOptions wide;
  wide.resample_period_s = 90.0;  // > max_gap_s 60: every step would be a gap
  ExpectError([&] { LoadAis(DataPath("ais_marinecadastre.csv"), wide); }, "input.216",
              "load options: resample_period_s = 90 must be <= max_gap_s = 60 (else every "
              "resampled step is a gap)");
  LoadOptions negative;
  negative.resample_period_s = -1.0;
  ExpectError([&] { LoadAis(DataPath("ais_marinecadastre.csv"), negative); }, "input.216",
              "load options: resample_period_s = -1 must be 0 (no resampling) or >= 0.1");
  // 1e-9 s made ~10^12 samples a vessel-hour: memory ran out. 0.1 s is the
  // shortest grid; 0 keeps the reports.
  LoadOptions tiny;
  tiny.resample_period_s = 1e-9;
  ExpectError([&] { LoadAis(DataPath("ais_marinecadastre.csv"), tiny); }, "input.216",
              "load options: resample_period_s = 1e-09 must be 0 (no resampling) or >= 0.1");
  tiny.resample_period_s = 0.1;
  EXPECT_FALSE(LoadAis(DataPath("ais_marinecadastre.csv"), tiny).tracks.empty());
}

// ---------------------------------------------------------------- real Kystverket data

class Kystverket : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(KystverketPath("full_shipdata.csv"))) {
      GTEST_SKIP() << "real AIS samples not found at " << KystverketPath("");
    }
  }
};

TEST_F(Kystverket, HeadOnCase) {
  // Confirms the 5OBHP head-on extract: 5 vessels (3 moving), the first report
  // 12.3 kn * 0.514444 = 6.32766 m/s at heading 71, and register data.
  LoadOptions o;
  o.ships_path = KystverketPath("full_shipdata.csv");
  const LoadedLog log = LoadAis(KystverketPath("2020-01-01_0419_5OBHP_head-on.csv"), o);
  EXPECT_EQ(log.utc_start, "2020-01-01T04:19:48Z");
  EXPECT_EQ(*log.origin_lat_lon, std::make_pair(63.4073, 8.56886));
  ASSERT_EQ(log.tracks.size(), 5u);
  int moving = 0;
  for (const Track& t : log.tracks) {
    double max_speed = 0.0;
    for (const State& s : t.samples()) max_speed = std::max(max_speed, s.speed_mps);
    if (max_speed > 1.0) ++moving;
  }
  EXPECT_EQ(moving, 3);
  const Track& wilson = TrackOf(log, "249359000");
  EXPECT_EQ(wilson.info().name, "WILSON GOOLE");
  EXPECT_EQ(wilson.info().length_m, 88.0);
  EXPECT_EQ(wilson.info().type, "cargo");
  EXPECT_EQ(wilson[0].t_s, 0.0);
  EXPECT_EQ(wilson[0].pos_m, Vec2(0.0, 0.0));
  EXPECT_NEAR(wilson[0].speed_mps, 6.32766, 1e-4);
  EXPECT_EQ(wilson[0].heading_deg, 71.0);
  for (const Track& t : log.tracks) {
    for (std::size_t i = 1; i < t.size(); ++i) ASSERT_GT(t[i].t_s, t[i - 1].t_s) << t.info().id;
  }
}

TEST_F(Kystverket, TwoShipsOnSixtySecondGrid) {
  // Confirms the AQ5VM extract (CRLF, no "Unnamed: 0" column): 2 vessels x 20
  // reports, 60 s apart over 19 min; resampled at 10 s: 1140 / 10 + 1 = 115
  // samples each. 259299000 reports 31.2 kn at 08:29:00 (t = 420 s) = 16.0507 m/s.
  const LoadedLog log = LoadAis(KystverketPath("2021-08-01_0821_AQ5VM_two-ships-60s.csv"), {});
  EXPECT_EQ(log.utc_start, "2021-01-08T08:22:00Z");  // the data say 8 January
  ASSERT_EQ(log.tracks.size(), 2u);
  for (const Track& t : log.tracks) EXPECT_EQ(t.size(), 115u) << t.info().id;
  const Track& fast = TrackOf(log, "259299000");
  const std::optional<State> s = fast.At(420.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->speed_mps, 16.0507, 1e-3);
  EXPECT_EQ(s->heading_deg, 70.0);
  EXPECT_NEAR(fast[0].speed_mps, 0.41156, 1e-4);  // 0.8 kn
}

TEST_F(Kystverket, NineVesselCase) {
  // Confirms the E4BG1 extract: 9 vessels of which 7 exceed 0.5 m/s, and the
  // two moored ones (heading 511, SOG 0) are kept with their notes.
  const LoadedLog log = LoadAis(KystverketPath("2020-01-01_1324_E4BG1.csv"), {});
  EXPECT_EQ(log.utc_start, "2020-01-01T13:24:10Z");
  ASSERT_EQ(log.tracks.size(), 9u);
  int moving = 0;
  for (const Track& t : log.tracks) {
    double max_speed = 0.0;
    for (const State& s : t.samples()) max_speed = std::max(max_speed, s.speed_mps);
    if (max_speed > 0.5) ++moving;
  }
  EXPECT_EQ(moving, 7);
  EXPECT_EQ(log.vessel_notes.at("257921330").front(),
            "no heading and no usable COG (SOG >= 0.5 kn) in any report: heading set to 0 deg");
  // 245497000's first report: 11.7 kn * 0.514444 = 6.01900 m/s.
  EXPECT_NEAR(TrackOf(log, "245497000")[0].speed_mps, 6.01900, 1e-4);
}

// ---------------------------------------------------------------- MOOS-IvP alog

TEST(Alog, ReadsNodeReportsInLocalFrame) {
  // Confirms NODE_REPORT and NODE_REPORT_LOCAL records are read by NAME with
  // X/Y (all records have them), record TIME as time base (t0 = 1592821533.00
  // = 2020-06-22T10:25:33Z), other variables ignored, the NODE_REPORT echo of
  // alpha's second report dropped as a duplicate, and the one-sample note.
  const LoadedLog log = LoadAlog(DataPath("mission.alog"), {});
  EXPECT_EQ(log.utc_start, "2020-06-22T10:25:33Z");
  EXPECT_FALSE(log.origin_lat_lon.has_value());
  EXPECT_TRUE(log.warnings.empty());
  ASSERT_EQ(Ids(log), (std::vector<std::string>{"alpha", "bravo", "charlie"}));
  const Track& alpha = TrackOf(log, "alpha");
  EXPECT_EQ(alpha.info().type, "kayak");
  EXPECT_EQ(alpha.info().length_m, 4.0);
  ASSERT_EQ(alpha.size(), 3u);
  EXPECT_EQ(alpha[0].t_s, 0.0);
  EXPECT_EQ(alpha[0].pos_m, Vec2(0.0, -20.0));
  EXPECT_EQ(alpha[1].t_s, 1.0);
  EXPECT_EQ(alpha[1].heading_deg, 359.0);
  EXPECT_EQ(alpha[2].speed_mps, 2.1);
  // Halfway between HDG 359 and 1 the heading is 0, not 180.
  EXPECT_NEAR(alpha.At(1.5)->heading_deg, 0.0, 1e-9);
  EXPECT_EQ(
      log.vessel_notes.at("alpha"),
      Notes{"1 duplicate timestamp dropped (first kept; e.g. one report logged as NODE_REPORT "
            "and NODE_REPORT_LOCAL)"});
  const Track& bravo = TrackOf(log, "bravo");
  ASSERT_EQ(bravo.size(), 3u);
  EXPECT_EQ(bravo[0].t_s, 0.5);  // 1592821533.50 - 1592821533.00
  EXPECT_EQ(bravo[2].pos_m, Vec2(97.0, 80.0));
  EXPECT_EQ(bravo[2].heading_deg, 270.0);
  EXPECT_EQ(bravo[2].speed_mps, 1.5);
  const Track& charlie = TrackOf(log, "charlie");
  EXPECT_EQ(charlie.size(), 1u);
  EXPECT_EQ(charlie[0].t_s, 1.25);
  EXPECT_EQ(log.vessel_notes.at("charlie"), Notes{"one sample: not evaluated"});
}

TEST(Alog, LatLonOnlyWithLogstartTimeBase) {
  // Confirms records with only LAT/LON are projected around the first record,
  // and without record TIME the time is LOGSTART + log time: t0 = 1600000000.5
  // + 0.5 = 1600000001 = 2020-09-13T12:26:41Z. HDG -270 wraps to 90. The second
  // record is 0.001 deg east at 42.358 N = 82.385 m.
  const LoadedLog log = LoadAlog(DataPath("mission_latlon.alog"), {});
  EXPECT_EQ(log.utc_start, "2020-09-13T12:26:41Z");
  EXPECT_EQ(*log.origin_lat_lon, std::make_pair(42.358, -71.087));
  ASSERT_EQ(log.tracks.size(), 1u);
  const Track& k = log.tracks[0];
  ASSERT_EQ(k.size(), 2u);
  EXPECT_EQ(k[1].t_s, 1.0);
  EXPECT_EQ(k[1].heading_deg, 90.0);
  EXPECT_NEAR(k[1].pos_m.x(), 82.385, 0.01);
  EXPECT_NEAR(k[1].pos_m.y(), 0.0, 0.01);
  EXPECT_EQ(k.info().type, "kayak");
}

TEST(Alog, FallsBackToLogTimeColumnWithWarning) {
  // Confirms a log with neither record TIME nor LOGSTART uses its time column
  // (relative, so no utc_start) and says so; junk lines of other variables
  // and unsorted records are tolerated (sorted, warned).
  const std::string path =
      WriteTemp("no_time.alog",
                "3.0  NODE_REPORT  pShare  NAME=a,X=3,Y=0,SPD=1,HDG=90\n"
                "this line is not an alog record at all\n"
                "1.0  NODE_REPORT  pShare  NAME=a,X=1,Y=0,SPD=1,HDG=90\n"
                "2.0  NODE_REPORT  pShare  NAME=a,X=2,Y=0,SPD=1,HDG=90,TIME=1592821534\n");
  const LoadedLog log = LoadAlog(path, {});
  EXPECT_FALSE(log.utc_start.has_value());
  EXPECT_EQ(log.warnings,
            (Notes{"2 of 3 NODE_REPORT records have no TIME and the log has no LOGSTART header: "
                   "the log's time column is used for every record",
                   "2 records out of time order, sorted"}));
  const Track& a = log.tracks[0];
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].t_s, 0.0);  // 1.0 - 1.0
  EXPECT_EQ(a[0].pos_m.x(), 1.0);
  EXPECT_EQ(a[2].t_s, 2.0);  // 3.0 - 1.0
}

TEST(Alog, RejectsMalformedNodeReports) {
  // Confirms each malformed record names file, line and key; column = the key
  // (or 1 for the log's time column).
  struct Case {
    std::string line, id, message;  // message after "PATH:"
  };
  const std::vector<Case> cases = {
      {"1.0 NODE_REPORT pShare X=1,Y=2,SPD=1,HDG=0", "input.213", "2: NODE_REPORT has no NAME"},
      {"1.0 NODE_REPORT pShare NAME=a,X=1,Y=2,HDG=0", "input.213",
       "2: NODE_REPORT of 'a' has no SPD"},
      {"1.0 NODE_REPORT_LOCAL pNodeReporter NAME=a,X=1,Y=2,SPD=1", "input.213",
       "2: NODE_REPORT_LOCAL of 'a' has no HDG"},
      {"1.0 NODE_REPORT pShare NAME=a,X=1,SPD=1,HDG=0", "input.213",
       "2: NODE_REPORT of 'a' has no position (X,Y or LAT,LON)"},
      {"1.0 NODE_REPORT pShare NAME=a,junk,X=1,Y=2,SPD=1,HDG=0", "input.213",
       "2: NODE_REPORT part 'junk' is not KEY=VALUE"},
      {"1.0 NODE_REPORT pShare", "input.213", "2: NODE_REPORT has no value"},
      {"1.0 NODE_REPORT pShare NAME=a,X=abc,Y=2,SPD=1,HDG=0", "input.209",
       "2:X: field 'X' = 'abc' is not a number"},
      {"1.0 NODE_REPORT pShare NAME=a,X=1,Y=2,SPD=nan,HDG=0", "input.210",
       "2:SPD: field 'SPD' = 'nan' is not finite"},
      {"1.0 NODE_REPORT pShare NAME=a,X=1,Y=2,SPD=-1,HDG=0", "input.211",
       "2:SPD: field 'SPD' = '-1' must be >= 0 m/s"},
      {"1.0 NODE_REPORT pShare NAME=a,LAT=91,LON=0,SPD=1,HDG=0", "input.211",
       "2:LAT: field 'LAT' = '91' must be in [-90, 90] deg"},
      {"1.0 NODE_REPORT pShare NAME=a,X=1,Y=2,SPD=1,HDG=", "input.208",
       "2:HDG: field 'HDG' is empty"},
      {"abc NODE_REPORT pShare NAME=a,X=1,Y=2,SPD=1,HDG=0", "input.209",
       "2:1: field 'TIME' = 'abc' is not a number"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.line);
    const std::string path = WriteTemp("bad.alog", "%% LOGSTART 1000\n" + c.line + "\n");
    ExpectError([&] { LoadAlog(path, {}); }, c.id, path + ":" + c.message);
  }
}

TEST(Alog, RejectsMixedFramesAndLogsWithoutReports) {
  // Confirms records that cannot share one frame, and a log without any node
  // report, are errors rather than silently wrong or empty results.
  const std::string mixed =
      WriteTemp("mixed.alog",
                "%% LOGSTART 1000\n"
                "1.0 NODE_REPORT pShare NAME=a,X=1,Y=2,SPD=1,HDG=0\n"
                "2.0 NODE_REPORT pShare NAME=b,LAT=42.3,LON=-71.1,SPD=1,HDG=0\n");
  ExpectError([&] { LoadAlog(mixed, {}); }, "input.214",
              mixed +
                  ":3: NODE_REPORT of 'b' has only LAT/LON but line 2 ('a') has only X/Y: the "
                  "two cannot be placed in one frame");
  const std::string none = WriteTemp("none.alog", "%% LOGSTART 1000\n1.0 NAV_X uSimMarine 3\n");
  ExpectError([&] { LoadAlog(none, {}); }, "input.215",
              none + ": no NODE_REPORT or NODE_REPORT_LOCAL records");
}

// ---------------------------------------------------------------- input limits
// Issue 12, section 5: no input can crash the readers, exhaust memory or run
// for ever; each limit is an error naming the file, line, field and value.

constexpr std::size_t LineReader1MiB() { return std::size_t{1} << 20; }
constexpr char kTrackHeader[] = "time,id,x,y,heading,speed\n";
constexpr char kMarineCadastreHeader[] = "MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,VesselName\n";
constexpr char kKystverketHeader[] = "mmsi;date_time_utc;sog;cog;true_heading;lon;lat\n";
constexpr char kAlogHead[] = "%% LOGSTART 1000\n";

std::string LongLineMessage(const std::string& path, int line) {
  return path + ":" + std::to_string(line) +
         ": line is longer than 1048576 bytes (1 MiB); expected a text log with line breaks";
}

TEST(InputLimits, EveryReaderRejectsALineLongerThan1MiB) {
  // Confirms a line of 1 MiB + 1 bytes stops each line-based reader with
  // input.232 naming file and line, before the buffer grows past one such
  // line; a line of exactly 1 MiB is still read (and is then a bad row).
  const std::string too_long(LineReader1MiB() + 1, 'a');
  struct Case {
    std::string name, head;
    std::function<void(const std::string&)> read;
  };
  const std::vector<Case> cases = {
      {"csv", kTrackHeader, [](const std::string& p) { LoadTrackCsv(p, {}); }},
      {"cadastre", kMarineCadastreHeader, [](const std::string& p) { LoadAis(p, {}); }},
      {"kystverket", kKystverketHeader, [](const std::string& p) { LoadAis(p, {}); }},
      {"alog", kAlogHead, [](const std::string& p) { LoadAlog(p, {}); }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string body = WriteTemp("long_" + c.name, c.head + too_long + "\n");
    ExpectError([&] { c.read(body); }, "input.232", LongLineMessage(body, 2));
    const std::string no_break = WriteTemp("long_nobreak_" + c.name, c.head + too_long);
    ExpectError([&] { c.read(no_break); }, "input.232", LongLineMessage(no_break, 2));
  }
  const std::string header = WriteTemp("long_header.csv", too_long + "\n");
  ExpectError([&] { TrackCsvReader r(header); }, "input.232", LongLineMessage(header, 1));
  const std::string crlf =
      WriteTemp("long_crlf.csv", kTrackHeader + std::string(LineReader1MiB() + 1, '1') + "\r\n");
  ExpectError([&] { LoadTrackCsv(crlf, {}); }, "input.232", LongLineMessage(crlf, 2));
  const std::string exact =
      WriteTemp("exact_1mib.csv", kTrackHeader + std::string(LineReader1MiB(), '1') + "\r\n");
  ExpectError([&] { LoadTrackCsv(exact, {}); }, "input.207",
              exact + ":2: row has 1 fields, header has 6 ('time,id,x,y,heading,speed')");
}

TEST(InputLimits, TrackCsvSpanningMoreThanTheLimitIsInput233) {
  // Confirms a stray time of 1e18 s (days of frames before the limit) stops
  // streaming and whole-file loading at its row, naming the other end.
  const std::string path =
      WriteTemp("span.csv", std::string(kTrackHeader) + "0,a,0,0,0,1\n1e18,b,0,0,0,1\n");
  const std::string message =
      path + ":3:1: field 'time' = '1e18' is 1e+18 s from the time at " + path +
      ":2: one input may span at most encounter.max_time_span_s = 2592000 s";
  ExpectError([&] { LoadTrackCsv(path, {}); }, "input.233", message);
  ExpectError(
      [&] {
        TrackCsvReader r(path);
        Row row;
        while (r.Next(&row)) {
        }
      },
      "input.233", message);
  EvaluationRun run;
  run.config = Preset("ship");
  ExpectError([&] { StreamTrackCsv(path, run.config, &run); }, "input.233", message);
  // The limit is the configuration's; an earlier time extends the span too.
  const std::string early =
      WriteTemp("span_early.csv", std::string(kTrackHeader) + "50,a,0,0,0,1\n-51,a,0,0,0,1\n");
  run.config.encounter.max_time_span_s = 100;
  ExpectError([&] { StreamTrackCsv(early, run.config, &run); }, "input.233",
              early + ":3:1: field 'time' = '-51' is 101 s from the time at " + early +
                  ":2: one input may span at most encounter.max_time_span_s = 100 s");
  LoadOptions options;
  options.max_time_span_s = 101;
  EXPECT_EQ(LoadTrackCsv(early, options).tracks.size(), 1u);
}

TEST(InputLimits, AisDateInYear9999IsInput233) {
  // Confirms a year-9999 report among 2023 ones is an error, not 8,000 years
  // of resampling: both dialects, and across the files of one data set.
  const std::string cadastre =
      WriteTemp("y9999.csv", std::string(kMarineCadastreHeader) +
                                 "367000001,2023-01-01T00:00:00,40,-70,10,90,90,A\n"
                                 "367000001,9999-12-31T23:59:59,40,-70,10,90,90,A\n");
  // 9999-12-31T23:59:59 - 2023-01-01T00:00:00 = 2913538 days * 86400 s + 86399 s.
  ExpectError([&] { LoadAis(cadastre, {}); }, "input.233",
              cadastre +
                  ":3:2: field 'basedatetime' = '9999-12-31T23:59:59' is 251729769599 s from "
                  "the time at " +
                  cadastre +
                  ":2: one input may span at most encounter.max_time_span_s = 2592000 s");
  const std::string kyst =
      WriteTemp("y9999_kyst.csv", std::string(kKystverketHeader) +
                                      "257000001;9999-01-01 00:00:00;10;90;90;8.5;63.4\n");
  const std::string kyst2 =
      WriteTemp("y2020_kyst.csv", std::string(kKystverketHeader) +
                                      "257000002;2020-01-01 00:00:00;10;90;90;8.5;63.4\n");
  const std::optional<common::Error> e = Catch([&] { LoadAis({kyst, kyst2}, {}); });
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->id(), "roadtest.input.233");
  EXPECT_EQ(std::string(e->what()).rfind("[roadtest.input.233] " + kyst2 +
                                             ":2:2: field 'date_time_utc' = '2020-01-01 00:00:00' "
                                             "is ",
                                         0),
            0u)
      << e->what();
}

TEST(InputLimits, AlogSpanningMoreThanTheLimitIsInput233) {
  // Confirms the alog reader checks the span of its record times (TIME= here).
  const std::string path =
      WriteTemp("span.alog", std::string(kAlogHead) +
                                 "1.0 NODE_REPORT p NAME=a,X=1,Y=2,SPD=1,HDG=0,TIME=1000\n"
                                 "2.0 NODE_REPORT p NAME=a,X=1,Y=2,SPD=1,HDG=0,TIME=1e18\n");
  // 1e18 - 1000 rounds to 999999999999999000, shown with 15 digits.
  ExpectError([&] { LoadAlog(path, {}); }, "input.233",
              path + ":3:TIME: field 'TIME' = '1e+18' is 9.99999999999999e+17 s from the time at " +
                  path + ":2: one input may span at most encounter.max_time_span_s = 2592000 s");
}

TEST(InputLimits, AlogTimeBeyondYear9999IsNoDate) {
  // Regression (fuzz_alog, tests/fuzz/regressions/alog/): a record TIME of
  // 1e300 was formatted as a UTC date through an out-of-range integer cast
  // (undefined behaviour). Such a log keeps relative time and loads.
  const std::string path =
      WriteTemp("time1e300.alog", "1.0 NODE_REPORT p NAME=a,X=1,Y=2,SPD=1,HDG=0,TIME=1e300\n");
  const LoadedLog log = LoadAlog(path, {});
  EXPECT_FALSE(log.utc_start.has_value());
  ASSERT_EQ(log.tracks.size(), 1u);
  EXPECT_EQ(log.tracks[0].samples()[0].t_s, 0.0);
}

TEST(InputLimits, InvalidUtf8InAnIdIsInput234) {
  // Confirms ids and names that are not UTF-8 stop the load naming file,
  // line, column and field (the JSON report could not hold them: a
  // nlohmann type_error 316, internal.900, before).
  const std::string csv =
      WriteTemp("utf8.csv", std::string(kTrackHeader) + "0,caf\xc3\xa9,0,0,0,1\n0,b\xff,0,0,0,1\n");
  ExpectError([&] { LoadTrackCsv(csv, {}); }, "input.234",
              csv + ":3:2: field 'id' = 'b\xff' is not valid UTF-8 (byte 0xff at offset 1)");
  const std::string ais =
      WriteTemp("utf8_ais.csv", std::string(kMarineCadastreHeader) +
                                    "367000001,2023-01-01T00:00:00,40,-70,10,90,90,\xed\xa0\x80\n");
  ExpectError([&] { LoadAis(ais, {}); }, "input.234",
              ais +
                  ":2:8: field 'vesselname' = '\xed\xa0\x80' is not valid UTF-8 (byte 0xed at "
                  "offset 0)");
  const std::string alog =
      WriteTemp("utf8.alog",
                std::string(kAlogHead) + "1.0 NODE_REPORT p NAME=\xc0\xaf,X=1,Y=2,SPD=1,HDG=0\n");
  ExpectError(
      [&] { LoadAlog(alog, {}); }, "input.234",
      alog + ":2:NAME: field 'NAME' = '\xc0\xaf' is not valid UTF-8 (byte 0xc0 at offset 0)");
  // Truncated sequence at the end, and code points above U+10FFFF.
  for (const std::string bad : {"x\xe2\x82", "\xf4\x90\x80\x80"}) {
    const std::string p =
        WriteTemp("utf8_more.csv", std::string(kTrackHeader) + "0," + bad + ",0,0,0,1\n");
    EXPECT_EQ(Catch([&] { LoadTrackCsv(p, {}); }).value_or(common::Error("none", "")).id(),
              "roadtest.input.234");
  }
}

}  // namespace
}  // namespace roadtest::evaluator::io
