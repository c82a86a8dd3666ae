// MOOS-IvP alog: NODE_REPORT / NODE_REPORT_LOCAL records.

#include <algorithm>
#include <functional>
#include <optional>
#include <unordered_map>

#include "common/angles.h"
#include "common/error.h"
#include "common/number_format.h"
#include "evaluator/io/internal/local_frame.h"
#include "evaluator/io/internal/text.h"
#include "evaluator/io/readers.h"

namespace roadtest::evaluator::io {

namespace {

using internal::NumberStatus;
using internal::Where;

// Below this an absolute TIME cannot be a UTC epoch (1973): a simulator clock.
constexpr double kMinEpochS = 1e8;
// 10000-01-01T00:00:00Z: a later TIME is no date (FormatUtc cannot show it;
// found by fuzz_alog, TIME=1e300), so the log keeps relative time.
constexpr double kMaxEpochS = 253402300800.0;

struct NodeRecord {
  std::string name, type;
  double log_time_s = 0.0;
  std::optional<double> time_s, x, y, lat, lon, length_m;
  double spd_mps = 0.0, hdg_deg = 0.0;
  std::size_t line = 0;
};

std::string Upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return out;
}

// Splits off the next whitespace-separated token of *rest.
std::string_view Token(std::string_view* rest) {
  std::size_t i = 0;
  while (i < rest->size() && ((*rest)[i] == ' ' || (*rest)[i] == '\t')) ++i;
  std::size_t j = i;
  while (j < rest->size() && (*rest)[j] != ' ' && (*rest)[j] != '\t') ++j;
  const std::string_view tok = rest->substr(i, j - i);
  rest->remove_prefix(j);
  return tok;
}

double NumberOr(NumberStatus st, double v, const std::string& where, std::string_view key,
                std::string_view text) {
  if (st != NumberStatus::kOk) internal::ThrowNumberError(st, where, key, text);
  return v;
}

NodeRecord ParseNodeReport(const std::string& path, std::size_t line, double log_time,
                           std::string_view var, std::string_view value) {
  NodeRecord r;
  r.line = line;
  r.log_time_s = log_time;
  const std::string head = Where(path, line) + ": " + std::string(var);
  if (value.empty()) throw common::Error("input.213", head + " has no value");
  std::optional<double> spd, hdg;
  while (!value.empty()) {
    const std::size_t comma = value.find(',');
    const std::string_view part = internal::Trim(value.substr(0, comma));
    value = comma == std::string_view::npos ? std::string_view{} : value.substr(comma + 1);
    if (part.empty()) continue;
    const std::size_t eq = part.find('=');
    if (eq == std::string_view::npos) {
      throw common::Error("input.213",
                          head + " part " + internal::Quoted(part) + " is not KEY=VALUE");
    }
    const std::string key = Upper(internal::Trim(part.substr(0, eq)));
    const std::string_view text = internal::Trim(part.substr(eq + 1));
    auto number = [&]() {
      double v = 0.0;
      const NumberStatus st = internal::ParseNumber(text, &v);
      return NumberOr(st, v, Where(path, line, key), key, text);
    };
    auto out_of_range = [&](std::string_view rule) {
      throw common::Error("input.211", Where(path, line, key) + ": field '" + key + "' = " +
                                           internal::Quoted(text) + " " + std::string(rule));
    };
    if (key == "NAME") {
      internal::CheckText(text, Where(path, line, key), key);
      r.name = std::string(text);
    } else if (key == "X") {
      r.x = number();
    } else if (key == "Y") {
      r.y = number();
    } else if (key == "LAT") {
      r.lat = number();
      if (std::abs(*r.lat) > 90.0) out_of_range("must be in [-90, 90] deg");
    } else if (key == "LON") {
      r.lon = number();
      if (std::abs(*r.lon) > 180.0) out_of_range("must be in [-180, 180] deg");
    } else if (key == "SPD") {
      spd = number();
      if (*spd < 0.0) out_of_range("must be >= 0 m/s");
    } else if (key == "HDG") {
      hdg = number();
    } else if (key == "TIME") {
      r.time_s = number();
    } else if (key == "TYPE") {
      internal::CheckText(text, Where(path, line, key), key);
      r.type = std::string(text);
    } else if (key == "LENGTH") {
      r.length_m = number();
      if (*r.length_m <= 0.0) out_of_range("must be > 0 m");
    }
    // Other keys (DEP, MODE, COLOR, INDEX, YAW, ...) are not needed.
  }
  if (r.name.empty()) throw common::Error("input.213", head + " has no NAME");
  const std::string who = head + " of '" + r.name + "'";
  if (!spd) throw common::Error("input.213", who + " has no SPD");
  if (!hdg) throw common::Error("input.213", who + " has no HDG");
  if (!(r.x && r.y) && !(r.lat && r.lon)) {
    throw common::Error("input.213", who + " has no position (X,Y or LAT,LON)");
  }
  r.spd_mps = *spd;
  r.hdg_deg = common::Wrap360(*hdg);  // MOOS headings are compass degrees, any turn count
  return r;
}

// Every NODE_REPORT / NODE_REPORT_LOCAL record of the file, and the
// LOGSTART header when there is one.
std::vector<NodeRecord> ReadRecords(const std::string& path, std::optional<double>* logstart) {
  internal::LineReader reader(path);
  std::vector<NodeRecord> records;
  std::string_view line;
  while (reader.Next(&line)) {
    std::string_view rest = internal::Trim(line);
    if (rest.empty()) continue;
    if (rest.front() == '%') {
      // "%% LOGSTART   1592835932.77"
      std::string_view h = rest;
      while (!h.empty() && h.front() == '%') h.remove_prefix(1);
      if (Token(&h) == "LOGSTART") {
        const std::string_view num = Token(&h);
        double v = 0.0;
        const NumberStatus st = internal::ParseNumber(num, &v);
        *logstart = NumberOr(st, v, Where(path, reader.line(), "LOGSTART"), "LOGSTART", num);
      }
      continue;
    }
    const std::string_view time_text = Token(&rest);
    const std::string_view var = Token(&rest);
    if (var != "NODE_REPORT" && var != "NODE_REPORT_LOCAL") continue;
    Token(&rest);  // source
    double log_time = 0.0;
    const NumberStatus st = internal::ParseNumber(time_text, &log_time);
    if (st != NumberStatus::kOk) {
      internal::ThrowNumberError(st, Where(path, reader.line(), 1), "TIME", time_text);
    }
    records.push_back(ParseNodeReport(path, reader.line(), log_time, var, internal::Trim(rest)));
  }
  return records;
}

// One frame for the whole file: X/Y when every record has them, else
// LAT/LON around the first record (nullopt: X/Y). Throws input.214 when
// neither is in every record.
std::optional<internal::LocalFrame> FrameOf(const std::string& path,
                                            const std::vector<NodeRecord>& records,
                                            LoadedLog* log) {
  const NodeRecord* no_xy = nullptr;
  const NodeRecord* no_ll = nullptr;
  for (const NodeRecord& r : records) {
    if (!no_xy && !(r.x && r.y)) no_xy = &r;
    if (!no_ll && !(r.lat && r.lon)) no_ll = &r;
  }
  if (no_xy && no_ll) {
    throw common::Error("input.214", Where(path, no_xy->line) + ": NODE_REPORT of '" + no_xy->name +
                                         "' has only LAT/LON but line " +
                                         std::to_string(no_ll->line) + " ('" + no_ll->name +
                                         "') has only X/Y: the two cannot be placed in one frame");
  }
  if (!no_xy) return std::nullopt;
  log->origin_lat_lon = std::make_pair(*records.front().lat, *records.front().lon);
  return internal::LocalFrame(*records.front().lat, *records.front().lon);
}

// The time base: record TIME (UTC epoch) first, else LOGSTART + log time;
// the log's own time column when some record has neither. Returns each
// record's time, and sets log->utc_start when it is absolute.
std::vector<double> RecordTimes(const std::vector<NodeRecord>& records,
                                const std::optional<double>& logstart, LoadedLog* log) {
  bool absolute = true;
  std::size_t without_time = 0;
  for (const NodeRecord& r : records) {
    if (!r.time_s) ++without_time;
  }
  if (without_time > 0 && !logstart) {
    absolute = false;
    log->warnings.push_back(std::to_string(without_time) + " of " + std::to_string(records.size()) +
                            " NODE_REPORT records have no TIME and the log has no LOGSTART header: "
                            "the log's time column is used for every record");
  }
  std::vector<double> times;
  times.reserve(records.size());
  for (const NodeRecord& r : records) {
    times.push_back(!absolute ? r.log_time_s : r.time_s ? *r.time_s : *logstart + r.log_time_s);
  }
  const double t0 = *std::min_element(times.begin(), times.end());
  if (absolute && t0 >= kMinEpochS && t0 < kMaxEpochS) log->utc_start = internal::FormatUtc(t0);
  for (double& t : times) t -= t0;
  return times;
}

}  // namespace

LoadedLog LoadAlog(const std::string& path, const LoadOptions& options) {
  internal::CheckOptions(0.0, options.max_gap_s);
  internal::SniffTextFile(path);
  std::optional<double> logstart;
  const std::vector<NodeRecord> records = ReadRecords(path, &logstart);
  if (records.empty()) {
    throw common::Error("input.215", path + ": no NODE_REPORT or NODE_REPORT_LOCAL records");
  }
  LoadedLog log;
  const std::optional<internal::LocalFrame> frame = FrameOf(path, records, &log);
  const std::vector<double> times = RecordTimes(records, logstart, &log);
  internal::TimeSpan span(options.max_time_span_s);
  for (std::size_t k = 0; k < records.size(); ++k) {
    const NodeRecord& r = records[k];
    span.Add(times[k], path, r.line, r.time_s ? 0 : 1, "TIME",
             common::FormatNumber(r.time_s.value_or(r.log_time_s)));
  }

  std::vector<internal::VesselSamples> vessels;
  std::unordered_map<std::string, std::size_t, internal::StringHash, std::equal_to<>> index;
  for (std::size_t k = 0; k < records.size(); ++k) {
    const NodeRecord& r = records[k];
    auto it = index.find(r.name);
    if (it == index.end()) {
      it = index.emplace(r.name, vessels.size()).first;
      VesselInfo& info = vessels.emplace_back().info;
      info.id = r.name;
      info.name = r.name;
    }
    internal::VesselSamples& v = vessels[it->second];
    if (v.info.type.empty()) v.info.type = r.type;
    if (!v.info.length_m) v.info.length_m = r.length_m;
    State s;
    s.t_s = times[k];
    s.pos_m = frame ? frame->ToLocal(*r.lat, *r.lon) : Vec2(*r.x, *r.y);
    s.heading_deg = r.hdg_deg;
    s.speed_mps = r.spd_mps;
    v.states.push_back(s);
  }
  std::size_t out_of_order = 0;
  for (internal::VesselSamples& v : vessels) {
    out_of_order += internal::SortAndDedupe(
        &v, "record", "duplicate timestamp",
        " (first kept; e.g. one report logged as NODE_REPORT and NODE_REPORT_LOCAL)");
  }
  if (out_of_order > 0) {
    log.warnings.push_back(internal::Plural(out_of_order, "record") + " out of time order, sorted");
  }
  internal::LoadedLogParts parts = internal::BuildTracks(std::move(vessels), options.max_gap_s);
  log.tracks = std::move(parts.tracks);
  log.vessel_notes = std::move(parts.vessel_notes);
  return log;
}

}  // namespace roadtest::evaluator::io
