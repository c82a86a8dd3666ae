// Internal to roadtest::io: the text plumbing every reader shares (block line
// reader, sniffing, field splitting, strict number and time parsing, error
// texts, and turning per-vessel samples into Tracks). Not part of the public
// API; include only from evaluator/io/*.cc.
#pragma once

#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "evaluator/track.h"

namespace roadtest::evaluator::io::internal {

/// First bytes of a file, checked to be text. Throws input.201 (unreadable),
/// input.202 (empty or only whitespace), input.203 (binary).
struct Sniff {
  std::string head;         ///< up to kSniffBytes bytes from the start
  bool whole_file = false;  ///< head is the entire file
};
inline constexpr std::size_t kSniffBytes = 4096;
Sniff SniffTextFile(const std::string& path);

/// Reads a file in large blocks and hands out lines without their "\n" or
/// "\r\n". A returned view is valid until the next call. Throws input.201,
/// and input.232 for a line longer than kMaxLineBytes: the buffer never
/// grows past one such line, so a file without line breaks cannot exhaust
/// memory.
class LineReader {
 public:
  static constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;  // 1 MiB, without "\r\n"
  static constexpr std::size_t kBlockBytes = kMaxLineBytes + 2;       // one longest line + "\r\n"
  explicit LineReader(const std::string& path);
  bool Next(std::string_view* line);
  std::size_t line() const { return line_; }  ///< 1-based number of the last line returned
  const std::string& path() const { return path_; }

 private:
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::string path_;
  std::unique_ptr<std::FILE, Closer> file_;
  std::vector<char> buf_;
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
  std::size_t line_ = 0;
  [[noreturn]] void LineTooLong(std::size_t line) const;
};

/// The header: the first line of `reader` that is not blank, without a UTF-8
/// byte order mark. Throws input.202 ("PATH: file is empty (no header
/// line)") when there is none. The view is valid until the next read.
std::string_view ReadHeaderLine(LineReader& reader, const std::string& path);

/// Hash for unordered maps keyed by std::string that are searched with a
/// std::string_view (heterogeneous lookup: no temporary string per lookup).
struct StringHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};

/// Removes a UTF-8 byte-order mark.
std::string_view StripBom(std::string_view s);
std::string_view Trim(std::string_view s);  ///< spaces and tabs
bool IsBlank(std::string_view s);
std::string Lower(std::string_view s);

/// Splits one CSV line on `delim` into `fields` (views into `line` or into
/// `scratch` for quoted fields with "" escapes). Fields are trimmed; RFC 4180
/// quotes are honoured. Returns false on an unterminated quote.
bool SplitFields(std::string_view line, char delim, std::vector<std::string_view>* fields,
                 std::vector<std::string>* scratch);

enum class NumberStatus { kOk, kEmpty, kNotNumber, kNotFinite };
/// Strict decimal parse of the whole of `s` (std::from_chars; a leading '+'
/// is accepted). NaN, infinities and overflow are kNotFinite.
NumberStatus ParseNumber(std::string_view s, double* v);

/// Parses "YYYY-MM-DD[T| ]hh:mm:ss[.fff][Z]" (UTC) to seconds since the Unix
/// epoch. nullopt when malformed or out of range.
std::optional<double> ParseUtcDateTime(std::string_view s);
/// ISO-8601 UTC, "2020-01-01T04:19:48Z" (milliseconds shown when non-zero).
std::string FormatUtc(double epoch_s);

/// common::Error text helpers: "FILE:LINE:COL: field 'NAME' = 'VALUE' WHAT".
std::string Where(const std::string& path, std::size_t line);
std::string Where(const std::string& path, std::size_t line, std::size_t column);
std::string Where(const std::string& path, std::size_t line, std::string_view column);
/// 'value', shortened to `max` characters ("..." ending) when longer, with
/// control bytes written \xNN.
std::string Quoted(std::string_view value, std::size_t max = 40);

/// Throws input.217 ("WHERE: field 'NAME' contains control byte 0x00; ...")
/// when a text field (vessel id, name, type) holds a byte below 0x20 other
/// than tab, or 0x7f:
/// binary data past the sniffed head of a file would otherwise reach the
/// reports as part of a vessel id. Throws input.234 when the field is not
/// valid UTF-8 (the JSON report could not hold it, and text and CSV reports
/// would carry raw bytes).
void CheckText(std::string_view value, const std::string& where, std::string_view name);
[[noreturn]] void ThrowNumberError(NumberStatus status, const std::string& where,
                                   std::string_view name, std::string_view value);

/// The time span of one input (EncounterConfig::max_time_span_s): the
/// encounter engine steps through every frame between the earliest and the
/// latest sample, so a stray time (1e18 s, a year-9999 AIS date) must stop
/// the load with input.233 rather than run for ever. Cheap per sample: only
/// a time outside the span seen so far takes the slow path.
class TimeSpan {
 public:
  explicit TimeSpan(double max_span_s) : max_span_s_(max_span_s) {}
  /// Adds a time read from `path`:`line`, field `name` (1-based `column`, or
  /// 0 to name the column by `name`) written as `value`. Throws input.233
  /// when the times seen so far spread over more than max_span_s.
  void Add(double t_s, const std::string& path, std::size_t line, std::size_t column,
           std::string_view name, std::string_view value) {
    if (t_s >= lo_.t_s && t_s <= hi_.t_s) return;
    Extend(t_s, path, line, column, name, value);
  }

 private:
  struct End {
    double t_s;
    const std::string* path = nullptr;
    std::size_t line = 0;
  };
  void Extend(double t_s, const std::string& path, std::size_t line, std::size_t column,
              std::string_view name, std::string_view value);
  double max_span_s_;
  End lo_{std::numeric_limits<double>::infinity()};
  End hi_{-std::numeric_limits<double>::infinity()};
};

/// Samples of one vessel in file order, before ordering.
struct VesselSamples {
  VesselInfo info;
  std::vector<State> states;
  std::vector<std::string> notes;
  /// Rule 18 kind changes in time order (Track::SetKindFrom); none: power-driven.
  std::vector<Track::KindChange> kinds;
};

/// Kind changes (Track::KindChange) from per-sample kinds in any order: a
/// stable sort by time, the first of equal times kept (as SortAndDedupe),
/// one change wherever the kind differs from the previous sample's.
std::vector<Track::KindChange> KindChanges(std::vector<std::pair<double, VesselKind>> samples);

/// "1 row", "3 rows".
std::string Plural(std::size_t n, std::string_view noun);

/// Counts of SortAndDedupe.
struct OrderStats {
  std::size_t out_of_order = 0;  ///< samples that came after a later one
  std::size_t duplicates = 0;    ///< samples dropped for repeating a time
};
/// Stable-sorts by time (only when needed) and drops exact duplicate times,
/// keeping the first in file order.
OrderStats SortAndDedupe(std::vector<State>* states);
/// Adds "N <unit>s out of time order, sorted" and "N <duplicate>s
/// dropped<duplicate_why>" for the non-zero counts.
void AddOrderNotes(const OrderStats& stats, std::string_view unit, std::string_view duplicate,
                   std::string_view duplicate_why, std::vector<std::string>* notes);

/// Stable-sorts `v->states` by time and drops exact duplicate times (first in
/// file order kept), adding the notes "N <unit>s out of time order, sorted"
/// and "N <duplicate>s dropped<duplicate_why>". Returns how many samples were
/// out of order (appeared after a later one).
std::size_t SortAndDedupe(VesselSamples* v, std::string_view unit, std::string_view duplicate,
                          std::string_view duplicate_why);

/// Builds the final tracks (in the given order) and per-vessel notes; adds the
/// "one sample: not evaluated" note.
struct LoadedLogParts {
  std::vector<Track> tracks;
  std::map<std::string, std::vector<std::string>> vessel_notes;
};
LoadedLogParts BuildTracks(std::vector<VesselSamples> vessels, double max_gap_s);

/// Throws input.216 unless the load options are usable (see readers.h).
void CheckOptions(double resample_period_s, double max_gap_s);

/// Throws input.216 unless bridge_max_gap_s is 0 or >= max_gap_s (finite).
void CheckBridgeGap(double max_gap_s, double bridge_max_gap_s);

/// The AIS tracks' gap limit: LoadOptions::bridge_max_gap_s, or max_gap_s
/// when that is 0 (or smaller).
inline double BridgeGap(double max_gap_s, double bridge_max_gap_s) {
  return bridge_max_gap_s > max_gap_s ? bridge_max_gap_s : max_gap_s;
}

}  // namespace roadtest::evaluator::io::internal
