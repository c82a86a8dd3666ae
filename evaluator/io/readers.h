// Log readers for post-mission analysis (`roadtest evaluate`, paper Sect. 6.4):
// turn a recorded log into one Track per vessel, in the frames and units of
// angles.h and geometry.h, ready for the scoring core.
//
// Three input formats (docs/formats-input.md has the full contract):
//   * our track CSV   header `time,id,x,y,heading,speed` (any column order;
//                     optional cog,sog,type,length,name; `lat,lon` instead of
//                     `x,y`), one observation per row, streamed by
//                     TrackCsvReader;
//   * AIS CSV         MarineCadastre (`MMSI,BaseDateTime,LAT,LON,SOG,...`) or
//                     Norwegian Kystverket (`mmsi;date_time_utc;sog;...`),
//                     resampled per vessel onto a common time grid;
//   * MOOS-IvP .alog  NODE_REPORT / NODE_REPORT_LOCAL records.
//
// Output frame and units, whatever the input: time t_s in seconds (CSV: as
// written; AIS and alog: seconds since the earliest record in the file),
// position pos_m in metres east/north of a local origin (lat/lon inputs are
// projected on the WGS84 local tangent plane at that origin, which is
// reported in LoadedLog::origin_lat_lon), heading and course in degrees true
// in [0, 360), speeds in m/s (AIS knots x 1852/3600).
//
// Errors: every problem with the input throws roadtest::common::Error with an id
// "input.2xx" (the table is in docs/formats-input.md) and a message that
// names the file, line, column and offending value, e.g.
//   [roadtest.input.209] run.csv:7:6: field 'speed' = 'abc' is not a number
// Data-quality findings that do not stop loading (sorted rows, duplicates,
// heading from COG, one-sample vessels) are reported as warnings and
// per-vessel notes instead.
//
// Example:
//   using namespace roadtest::evaluator::io;
//   LoadedLog log = Load("mission.csv", Format::kAuto, LoadOptions{});
//   for (const Track& t : log.tracks) { /* t.info().id, t.At(12.5) ... */ }
//   for (const std::string& w : log.warnings) std::cerr << w << "\n";
//
//   TrackCsvReader reader("big.csv");      // streaming, >= 2 M rows/s
//   Row row;
//   while (reader.Next(&row)) Consume(row.vessel_id, row.state);
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/enum_names.h"
#include "evaluator/track.h"

namespace roadtest::evaluator::io {

/// Input format of a log. kAuto: decide with DetectFormat.
enum class Format { kAuto, kTrackCsv, kAis, kAlog };

inline constexpr common::EnumNames<Format, 4> kFormatNames{{{
    {Format::kAuto, "auto"},
    {Format::kTrackCsv, "csv"},
    {Format::kAis, "ais"},
    {Format::kAlog, "alog"},
}}};

/// "auto", "csv", "ais", "alog" -> Format; nullopt for any other name.
inline std::optional<Format> FormatFromName(std::string_view name) {
  return kFormatNames.FromName(name);
}

/// Name of a format as FormatFromName accepts it ("csv", ...).
inline const char* FormatName(Format format) { return kFormatNames.Name(format); }

/// Decides the format from the first 4 KiB of the file: a '%' header line or
/// a `TIME VAR SOURCE VALUE` line -> kAlog; a header with MMSI and
/// BaseDateTime / date_time_utc columns -> kAis; a header with time and id
/// columns -> kTrackCsv. Never returns kAuto.
/// Throws common::Error input.201 (unreadable), input.202 (empty), input.203 (binary),
/// input.204 (none of the formats), each naming the file.
Format DetectFormat(const std::string& path);

/// Default of EncounterConfig::max_time_span_s (30 days, s): the longest time
/// one input may span.
inline constexpr double kDefaultMaxTimeSpanS = 2592000.0;

/// One observation as read, before per-vessel ordering.
struct Row {
  std::string vessel_id;
  /// TrackCsvReader only: the reader's interned record of this vessel
  /// (vessels().at(vessel_id)); valid while the reader lives. Saves callers a
  /// lookup per row.
  const VesselInfo* info = nullptr;
  /// TrackCsvReader only: 0, 1, 2, ... in order of the vessel's first row.
  std::size_t vessel_index = 0;
  State state;           ///< t_s, pos_m, heading_deg, speed_mps, optional cog/sog
  std::size_t line = 0;  ///< 1-based line number in the file
  /// The `kind` column (Rule 18); power-driven when the file has none or it is empty.
  VesselKind kind = VesselKind::kPowerDriven;
};

/// Streaming reader of the track CSV.
///
/// Header (required, first non-blank line, column order free, names
/// case-insensitive): `time` (s), `id`, `x`, `y` (m east/north) or `lat`, `lon`
/// (deg WGS84), `heading` (deg true, [0, 360]), `speed` (m/s, >= 0); optional
/// `cog` (deg true, [0, 360], empty = unknown), `sog` (m/s, >= 0, empty =
/// unknown), `type`, `length` (m, > 0, empty = unknown), `name`, `kind` (what
/// the vessel is at that row under Rule 18: a VesselKind name or an AIS
/// navigational status 0-15, empty = power-driven). Separator ','.
/// Fields are trimmed; RFC 4180 quotes are honoured; blank lines are skipped.
/// lat/lon rows are projected with the first row's lat/lon as origin.
/// Headings and courses of exactly 360 are stored as 0.
///
/// Reads the file in 1 MiB blocks and parses with std::from_chars; the only
/// per-row allocation is growth of `row->vessel_id` (none when the same Row
/// is reused). Vessel ids are interned in vessels().
class TrackCsvReader {
 public:
  /// Opens the file and reads the header. Throws common::Error input.201/202/203 for
  /// an unreadable, empty or binary file, input.205 for a missing required
  /// column, input.206 for an unknown, duplicate or conflicting column.
  /// `max_time_span_s`: the rows' times may spread over at most this
  /// (EncounterConfig::max_time_span_s, s, > 0); Next throws input.233 beyond.
  explicit TrackCsvReader(const std::string& path, double max_time_span_s = kDefaultMaxTimeSpanS);
  ~TrackCsvReader();
  TrackCsvReader(const TrackCsvReader&) = delete;
  TrackCsvReader& operator=(const TrackCsvReader&) = delete;

  /// Reads the next row into *row; false at end of file. Throws common::Error for a
  /// malformed row: input.207 wrong field count, input.208 empty required
  /// field, input.209 not a number, input.210 NaN/inf, input.211 out of range
  /// (heading/cog outside [0, 360], negative speed/sog, |lat| > 90,
  /// |lon| > 180, length <= 0), input.217/234 an id, type or name that is
  /// not UTF-8 text, input.232 a line over 1 MiB, input.233 a time outside
  /// the allowed span. Message: "FILE:LINE:COLUMN: field 'NAME' =
  /// 'VALUE' ...", COLUMN being the 1-based field index.
  bool Next(Row* row);

  /// Every vessel seen so far, by id; type/length/name are the first
  /// non-empty values seen for that vessel.
  const std::map<std::string, VesselInfo>& vessels() const;

  /// Row::vessel_index of a vessel in vessels(). Throws std::out_of_range
  /// for an id not seen.
  std::size_t vessel_index(const std::string& id) const;

  /// 1-based number of the last line read (the header line after the constructor).
  std::size_t line() const;

  /// Origin of the lat/lon projection, once the first lat/lon row is read.
  std::optional<std::pair<double, double>> origin_lat_lon() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Options of the whole-file loaders.
struct LoadOptions {
  /// AIS only: per-vessel resampling grid period, s, on the common grid
  /// t = k * period. 0 = keep the raw reports. Precondition: 0, or
  /// kMinResamplePeriodS <= period <= max_gap_s.
  double resample_period_s = 10.0;
  /// The shortest resampling period, s: AIS reports come at most every 2 s,
  /// and a shorter grid only multiplies the samples (1e-9 s exhausted memory).
  static constexpr double kMinResamplePeriodS = 0.1;
  /// Samples further apart than this are a gap (Track::max_gap_s); AIS
  /// resampling never interpolates across a gap. s, > 0.
  double max_gap_s = 60.0;
  /// AIS only: gaps up to this (s) are bridged: the reports on both sides
  /// are kept (off the resampling grid) and the tracks' gap limit
  /// (Track::max_gap_s) is this, so that Track::At interpolates linearly
  /// across them (EncounterConfig::ais_max_gap_s, docs/scoring.md "AIS
  /// gaps"). 0 = max_gap_s (no bridging); else >= max_gap_s.
  double bridge_max_gap_s = 0.0;
  /// AIS only: optional ship register in the Kystverket full_shipdata.csv
  /// layout (`mmsi;imo;name;callsign;length;width;type;date_min;date_max`).
  /// Its non-missing values override the AIS file's own name/type/length.
  std::string ships_path;
  /// The samples of one load (all files of a LoadAis set) may spread over at
  /// most this (EncounterConfig::max_time_span_s), s, > 0; beyond it the
  /// loaders throw input.233 naming the line.
  double max_time_span_s = kDefaultMaxTimeSpanS;
};

/// A whole log, loaded and checked.
struct LoadedLog {
  /// One per vessel, strictly increasing time, in order of first appearance
  /// in the file. Track::max_gap_s() = LoadOptions::max_gap_s (AIS:
  /// bridge_max_gap_s when that is larger).
  std::vector<Track> tracks;
  /// File-level warnings ("12 rows out of time order, sorted", ...).
  std::vector<std::string> warnings;
  /// Per-vessel data-quality notes by vessel id ("heading from COG in 4 of 4
  /// reports", "2 duplicate timestamps dropped (first kept)", "one sample: not
  /// evaluated", ...). Vessels without notes are absent.
  std::map<std::string, std::vector<std::string>> vessel_notes;
  /// ISO-8601 UTC of t_s = 0 when the log carries absolute time (AIS; alog
  /// with record TIME or LOGSTART), e.g. "2020-01-01T04:19:48Z".
  std::optional<std::string> utc_start;
  /// Origin (lat, lon) in degrees of the local frame when lat/lon was converted.
  std::optional<std::pair<double, double>> origin_lat_lon;
};

/// AIS CSV (MarineCadastre or Kystverket layout, columns found by header
/// name). Vessel id = MMSI. Throws common::Error input.2xx as documented in
/// docs/formats-input.md; input.216 for invalid options.
LoadedLog LoadAis(const std::string& path, const LoadOptions& options);

/// Several AIS files as one data set (a day split into hourly files, or the
/// files of several stations; layouts may differ): reports are merged per
/// MMSI, so a vessel in two files is one track, and a report received in two
/// files is a duplicate reception (dropped). Time 0 and the projection origin
/// are the earliest report of all files. Messages about the whole set name
/// every file, comma-separated.
LoadedLog LoadAis(const std::vector<std::string>& paths, const LoadOptions& options);

/// MOOS-IvP alog. Vessel id = NODE_REPORT NAME.
LoadedLog LoadAlog(const std::string& path, const LoadOptions& options);

/// Track CSV: every row via TrackCsvReader, sorted per vessel (warning "N rows
/// out of time order, sorted"), exact duplicate timestamps dropped (first
/// kept, noted). resample_period_s and ships_path are not used.
LoadedLog LoadTrackCsv(const std::string& path, const LoadOptions& options);

/// Dispatches on `format` (kAuto: DetectFormat(path)).
LoadedLog Load(const std::string& path, Format format, const LoadOptions& options);

}  // namespace roadtest::evaluator::io
