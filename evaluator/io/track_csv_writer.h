// Writes our track CSV (the format TrackCsvReader reads, docs/formats-input.md):
// the one writer behind the proctor's truth logs, the evaluator service's
// observed logs and the benchmarks' synthetic traffic, with one precision rule:
// every number is the shortest decimal that reads back as the very same double
// (common::FormatExact), so a log rescored later reproduces every score.
//
// Writes are buffered; Flush() hands them to the OS and throws when the OS
// refused any of them (a full disk, an I/O error), so a truncated log is never
// mistaken for a complete one.
//
// Example:
//   TrackCsvWriter log("out/tracks/head-on-0.csv");   // header written
//   log.Row("vut", state, "usv", 5.0);
//   log.Flush();                                      // once per tick
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "evaluator/responsibility.h"
#include "evaluator/track.h"

namespace roadtest::evaluator::io {

class TrackCsvWriter {
 public:
  /// kCore: `time,id,x,y,heading,speed`. kFull adds `cog,sog,type,length,kind`
  /// (cog/sog empty when unknown, length empty when unknown, kind empty for
  /// power-driven, else its VesselKindName).
  enum class Columns { kCore, kFull };

  /// Creates (truncates) `path` and writes the header. Throws common::Error
  /// [roadtest.output.302] naming `path` when it cannot be created.
  explicit TrackCsvWriter(const std::string& path, Columns columns = Columns::kFull);
  /// Writes to an open stream it does not own (e.g. stdout); `name` is used
  /// in messages. Writes the header.
  TrackCsvWriter(std::FILE* stream, std::string name, Columns columns);
  /// Flushes what is buffered and closes an owned file; a failure here is
  /// not reported (call Close() to know).
  ~TrackCsvWriter();
  TrackCsvWriter(const TrackCsvWriter&) = delete;
  TrackCsvWriter& operator=(const TrackCsvWriter&) = delete;

  /// Appends one row: time s.t_s, position s.pos_m (m east, north), heading
  /// (deg), speed (m/s), and for kFull cog/sog (deg, m/s; empty when unset),
  /// `type`, `length_m` (m; empty when unset) and `kind` (Rule 18).
  /// Precondition: `id` and
  /// `type` hold no ',', '"', or control byte (callers validate ids; see
  /// idl::IsValidId). Throws [roadtest.output.303] when an earlier write failed.
  void Row(std::string_view id, const State& s, std::string_view type = {},
           std::optional<double> length_m = std::nullopt,
           VesselKind kind = VesselKind::kPowerDriven);

  /// Hands every buffered row to the OS. Throws common::Error
  /// [roadtest.output.303] naming the file when any write failed.
  void Flush();

  /// Flush(), then closes an owned file (checking the close too). Idempotent.
  void Close();

  const std::string& name() const { return name_; }

 private:
  void WriteOut();
  [[noreturn]] void Fail();
  std::FILE* stream_ = nullptr;
  bool owned_ = false;
  bool failed_ = false;
  int errno_ = 0;  // of the first failed write
  Columns columns_;
  std::string name_;
  std::string buffer_;
};

}  // namespace roadtest::evaluator::io
