// Track CSV: the streaming TrackCsvReader and the whole-file LoadTrackCsv.

#include <algorithm>
#include <functional>
#include <optional>
#include <string_view>
#include <unordered_map>

#include "common/error.h"
#include "evaluator/io/internal/local_frame.h"
#include "evaluator/io/internal/text.h"
#include "evaluator/io/readers.h"

namespace roadtest::evaluator::io {

namespace {

using internal::NumberStatus;
using internal::Where;

enum class Col {
  kTime,
  kId,
  kX,
  kY,
  kLat,
  kLon,
  kHeading,
  kSpeed,
  kCog,
  kSog,
  kType,
  kLength,
  kName,
  kKind
};

struct ColumnName {
  std::string_view name;
  Col col;
};
constexpr ColumnName kColumns[] = {{"time", Col::kTime},
                                   {"id", Col::kId},
                                   {"x", Col::kX},
                                   {"y", Col::kY},
                                   {"lat", Col::kLat},
                                   {"lon", Col::kLon},
                                   {"heading", Col::kHeading},
                                   {"speed", Col::kSpeed},
                                   {"cog", Col::kCog},
                                   {"sog", Col::kSog},
                                   {"type", Col::kType},
                                   {"length", Col::kLength},
                                   {"name", Col::kName},
                                   {"kind", Col::kKind}};
constexpr std::string_view kColumnList =
    "required time,id,x,y (or lat,lon),heading,speed; optional cog,sog,type,length,name,kind";

}  // namespace

struct TrackCsvReader::Impl {
  Impl(const std::string& p, double max_time_span_s) : path(p), reader(p), span(max_time_span_s) {}

  std::string path;
  internal::LineReader reader;
  internal::TimeSpan span;
  std::vector<Col> roles;          // per field
  std::vector<std::string> names;  // per field, as written in the header
  std::string header;              // for messages
  std::vector<std::string_view> fields;
  std::vector<std::string> scratch;
  std::map<std::string, VesselInfo> vessels;
  struct Interned {
    VesselInfo* info;
    std::size_t index;  // order of first appearance
  };
  std::unordered_map<std::string, Interned, internal::StringHash, std::equal_to<>> index;
  Interned last{nullptr, 0};
  bool geodetic = false;    // lat/lon columns instead of x/y
  bool has_static = false;  // type, name or length columns
  std::optional<internal::LocalFrame> frame;

  void ReadHeader();
  void ParseRow(std::string_view line, Row* row);

  // In a file sorted by time the ids repeat in the same order every time
  // step, so the vessel that followed `last` the previous time is tried
  // before the hash lookup.
  std::vector<Interned> by_index;
  std::vector<std::size_t> successor;  // by index; npos = none yet
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  // Short ids compared inline, without a memcmp call per row (docs/performance.md).
  static bool SameId(const std::string& a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < b.size(); ++i)
      if (a[i] != b[i]) return false;
    return true;
  }

  Interned Intern(std::string_view id, std::size_t field) {
    if (last.info != nullptr) {
      // The successor first: in a file sorted by time the same vessel
      // rarely comes twice in a row, and in one sorted by vessel the
      // successor of a vessel is itself.
      const std::size_t guess = successor[last.index];
      if (guess != kNone && SameId(by_index[guess].info->id, id)) return last = by_index[guess];
      if (SameId(last.info->id, id)) return last;
    }
    auto it = index.find(id);
    if (it == index.end()) {
      internal::CheckText(id, At(field), names[field]);  // once per vessel
      auto [mit, inserted] = vessels.try_emplace(std::string(id));
      mit->second.id = mit->first;
      it = index.emplace(mit->first, Interned{&mit->second, index.size()}).first;
      by_index.push_back(it->second);
      successor.push_back(kNone);
    }
    if (last.info != nullptr) successor[last.index] = it->second.index;
    last = it->second;
    return last;
  }

  std::string At(std::size_t i) const { return Where(path, reader.line(), i + 1); }

  double Number(std::size_t i) const {
    double v = 0.0;
    const NumberStatus st = internal::ParseNumber(fields[i], &v);
    if (st != NumberStatus::kOk) internal::ThrowNumberError(st, At(i), names[i], fields[i]);
    return v;
  }
  std::optional<double> OptionalNumber(std::size_t i) const {
    if (fields[i].empty()) return std::nullopt;
    return Number(i);
  }
  [[noreturn]] void OutOfRange(std::size_t i, std::string_view rule) const {
    throw common::Error("input.211", At(i) + ": field '" + names[i] + "' = " +
                                         internal::Quoted(fields[i]) + " " + std::string(rule));
  }
  double Angle(std::size_t i, double v) const {
    if (v < 0.0 || v > 360.0) OutOfRange(i, "must be in [0, 360] deg");
    return v == 360.0 ? 0.0 : v;
  }
  double Speed(std::size_t i, double v) const {
    if (v < 0.0) OutOfRange(i, "must be >= 0 m/s");
    return v;
  }
};

void TrackCsvReader::Impl::ReadHeader() {
  const std::string_view line = internal::ReadHeaderLine(reader, path);
  header = std::string(line);
  if (!internal::SplitFields(line, ',', &fields, &scratch)) {
    throw common::Error("input.206",
                        Where(path, reader.line()) + ": header has an unterminated quote");
  }
  std::optional<std::size_t> seen[std::size(kColumns)];
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string name = internal::Lower(fields[i]);
    const std::string where = Where(path, reader.line(), i + 1);
    if (name.empty())
      throw common::Error("input.206",
                          where + ": empty column name in header " + internal::Quoted(header, 200));
    std::optional<std::size_t> k;
    for (std::size_t c = 0; c < std::size(kColumns); ++c) {
      if (kColumns[c].name == name) k = c;
    }
    if (!k) {
      double ignored = 0.0;
      const bool numeric = internal::ParseNumber(name, &ignored) == NumberStatus::kOk;
      throw common::Error("input.206", where + ": unknown column " + internal::Quoted(fields[i]) +
                                           " (" + std::string(kColumnList) + ")" +
                                           (numeric ? "; is the header line missing?" : ""));
    }
    if (seen[*k]) {
      throw common::Error("input.206", where + ": duplicate column '" + name + "' (also column " +
                                           std::to_string(*seen[*k] + 1) + ")");
    }
    seen[*k] = i;
    roles.push_back(kColumns[*k].col);
    names.push_back(name);
  }
  auto has = [&](Col c) {
    for (std::size_t k = 0; k < std::size(kColumns); ++k) {
      if (kColumns[k].col == c) return seen[k].has_value();
    }
    return false;
  };
  const bool xy = has(Col::kX) || has(Col::kY);
  const bool ll = has(Col::kLat) || has(Col::kLon);
  if (xy && ll) {
    throw common::Error("input.206",
                        Where(path, reader.line()) +
                            ": header has both x/y and lat/lon columns; give one position "
                            "pair (header " +
                            internal::Quoted(header, 200) + ")");
  }
  geodetic = ll;
  has_static = has(Col::kType) || has(Col::kName) || has(Col::kLength);
  std::vector<std::string_view> required = {"time", "id"};
  if (ll) {
    required.insert(required.end(), {"lat", "lon"});
  } else {
    required.insert(required.end(), {"x", "y"});
  }
  required.insert(required.end(), {"heading", "speed"});
  for (std::string_view r : required) {
    bool found = false;
    for (const std::string& n : names) found = found || n == r;
    if (!found) {
      throw common::Error("input.205", Where(path, reader.line()) +
                                           ": header misses required column '" + std::string(r) +
                                           "' (header " + internal::Quoted(header, 200) + "; " +
                                           std::string(kColumnList) + ")");
    }
  }
}

void TrackCsvReader::Impl::ParseRow(std::string_view line, Row* row) {
  if (!internal::SplitFields(line, ',', &fields, &scratch)) {
    throw common::Error("input.207", Where(path, reader.line()) + ": unterminated quote");
  }
  if (fields.size() != roles.size()) {
    throw common::Error("input.207", Where(path, reader.line()) + ": row has " +
                                         std::to_string(fields.size()) + " fields, header has " +
                                         std::to_string(roles.size()) + " (" +
                                         internal::Quoted(header, 200) + ")");
  }
  State& s = row->state;
  s = State{};
  row->line = reader.line();
  row->kind = VesselKind::kPowerDriven;
  Interned interned{nullptr, 0};
  double lat = 0.0, lon = 0.0;
  for (std::size_t i = 0; i < roles.size(); ++i) {
    switch (roles[i]) {
      case Col::kTime:
        s.t_s = Number(i);
        span.Add(s.t_s, path, reader.line(), i + 1, names[i], fields[i]);
        break;
      case Col::kId:
        if (fields[i].empty()) internal::ThrowNumberError(NumberStatus::kEmpty, At(i), "id", "");
        interned = Intern(fields[i], i);
        break;
      case Col::kX:
        s.pos_m.x() = Number(i);
        break;
      case Col::kY:
        s.pos_m.y() = Number(i);
        break;
      case Col::kLat:
        lat = Number(i);
        if (lat < -90.0 || lat > 90.0) OutOfRange(i, "must be in [-90, 90] deg");
        break;
      case Col::kLon:
        lon = Number(i);
        if (lon < -180.0 || lon > 180.0) OutOfRange(i, "must be in [-180, 180] deg");
        break;
      case Col::kHeading:
        s.heading_deg = Angle(i, Number(i));
        break;
      case Col::kSpeed:
        s.speed_mps = Speed(i, Number(i));
        break;
      case Col::kCog:
        if (auto c = OptionalNumber(i)) s.cog_deg = Angle(i, *c);
        break;
      case Col::kSog:
        if (auto g = OptionalNumber(i)) s.sog_mps = Speed(i, *g);
        break;
      case Col::kLength:
        if (auto l = OptionalNumber(i)) {
          if (*l <= 0.0) OutOfRange(i, "must be > 0 m (leave empty when unknown)");
        }
        break;
      case Col::kKind:
        // Rule 18 (responsibility.h): empty = power-driven.
        if (!fields[i].empty()) {
          const auto k = ParseVesselKind(fields[i]);
          if (!k) {
            throw common::Error("input.235",
                                At(i) + ": field '" + std::string(names[i]) +
                                    "' = " + internal::Quoted(fields[i]) +
                                    " is not a vessel kind (power-driven, sailing, fishing, "
                                    "restricted-maneuverability, not-under-command, "
                                    "constrained-by-draught, or an AIS navigational status 0-15)");
          }
          row->kind = *k;
        }
        break;
      case Col::kType:
      case Col::kName:
        break;
    }
  }
  // Static info after the id is known (columns may come before the id).
  VesselInfo* v = interned.info;
  for (std::size_t i = 0; has_static && i < roles.size(); ++i) {
    if (fields[i].empty()) continue;
    if (roles[i] == Col::kType && v->type.empty()) {
      internal::CheckText(fields[i], At(i), names[i]);
      v->type = std::string(fields[i]);
    }
    if (roles[i] == Col::kName && v->name.empty()) {
      internal::CheckText(fields[i], At(i), names[i]);
      v->name = std::string(fields[i]);
    }
    if (roles[i] == Col::kLength && !v->length_m) v->length_m = Number(i);
  }
  if (geodetic) {
    if (!frame) frame.emplace(lat, lon);
    s.pos_m = frame->ToLocal(lat, lon);
  }
  row->vessel_id.assign(v->id);
  row->info = v;
  row->vessel_index = interned.index;
}

TrackCsvReader::TrackCsvReader(const std::string& path, double max_time_span_s) {
  internal::SniffTextFile(path);  // empty / binary / unreadable, before anything else
  impl_ = std::make_unique<Impl>(path, max_time_span_s);
  impl_->ReadHeader();
}

TrackCsvReader::~TrackCsvReader() = default;

bool TrackCsvReader::Next(Row* row) {
  std::string_view line;
  while (impl_->reader.Next(&line)) {
    if (line.empty() || internal::IsBlank(line)) continue;
    impl_->ParseRow(line, row);
    return true;
  }
  return false;
}

const std::map<std::string, VesselInfo>& TrackCsvReader::vessels() const { return impl_->vessels; }

std::size_t TrackCsvReader::vessel_index(const std::string& id) const {
  auto it = impl_->index.find(id);
  if (it == impl_->index.end()) throw std::out_of_range("vessel_index: unknown id " + id);
  return it->second.index;
}

std::size_t TrackCsvReader::line() const { return impl_->reader.line(); }

std::optional<std::pair<double, double>> TrackCsvReader::origin_lat_lon() const {
  if (!impl_->frame) return std::nullopt;
  return std::make_pair(impl_->frame->lat0_deg(), impl_->frame->lon0_deg());
}

LoadedLog LoadTrackCsv(const std::string& path, const LoadOptions& options) {
  internal::CheckOptions(0.0, options.max_gap_s);
  TrackCsvReader reader(path, options.max_time_span_s);
  // Rows already in time order (the usual case) go straight into their Track;
  // a vessel falls back to collect-then-sort at its first out-of-order row.
  struct Building {
    Track track;
    bool sorted = true;
    std::vector<State> unsorted;
    std::vector<std::pair<double, VesselKind>> unsorted_kinds;  // per unsorted row
    std::size_t duplicates_in_order = 0;
  };
  std::vector<Building> vessels;
  std::unordered_map<std::string, std::size_t, internal::StringHash, std::equal_to<>> index;
  Row row;
  std::size_t last = 0;
  while (reader.Next(&row)) {
    if (vessels.empty() || vessels[last].track.info().id != row.vessel_id) {
      auto it = index.find(row.vessel_id);
      if (it == index.end()) {
        it = index.emplace(row.vessel_id, vessels.size()).first;
        vessels.push_back({Track(VesselInfo{.id = row.vessel_id}, options.max_gap_s)});
      }
      last = it->second;
    }
    Building& b = vessels[last];
    if (!b.sorted) {
      b.unsorted.push_back(row.state);
      b.unsorted_kinds.emplace_back(row.state.t_s, row.kind);
    } else if (b.track.empty() || row.state.t_s > b.track.back().t_s) {
      b.track.Append(row.state);
      b.track.SetSampleKind(row.state.t_s, row.kind);
    } else if (row.state.t_s == b.track.back().t_s) {
      ++b.duplicates_in_order;  // the first one is kept, as a stable sort would
    } else {
      b.sorted = false;
      b.unsorted.assign(b.track.samples().begin(), b.track.samples().end());
      for (const State& s : b.unsorted) b.unsorted_kinds.emplace_back(s.t_s, b.track.KindAt(s.t_s));
      b.unsorted.push_back(row.state);
      b.unsorted_kinds.emplace_back(row.state.t_s, row.kind);
      b.track = Track(b.track.info(), options.max_gap_s);
    }
  }
  if (vessels.empty()) throw common::Error("input.215", path + ": no data rows after the header");
  LoadedLog log;
  std::size_t out_of_order = 0;
  for (Building& b : vessels) {
    const std::string id = b.track.info().id;
    b.track.mutable_info() = reader.vessels().at(id);
    internal::OrderStats stats;
    if (!b.sorted) {
      stats = internal::SortAndDedupe(&b.unsorted);
      for (const State& s : b.unsorted) b.track.Append(s);
      for (const Track::KindChange& k : internal::KindChanges(std::move(b.unsorted_kinds)))
        b.track.SetKindFrom(k.t_s, k.kind);
      b.unsorted = {};
    }
    stats.duplicates += b.duplicates_in_order;
    out_of_order += stats.out_of_order;
    std::vector<std::string> notes;
    internal::AddOrderNotes(stats, "row", "duplicate timestamp", " (first kept)", &notes);
    if (b.track.size() == 1) notes.push_back("one sample: not evaluated");
    if (!notes.empty()) log.vessel_notes[id] = std::move(notes);
    log.tracks.push_back(std::move(b.track));
  }
  if (out_of_order > 0) {
    log.warnings.push_back(internal::Plural(out_of_order, "row") + " out of time order, sorted");
  }
  log.origin_lat_lon = reader.origin_lat_lon();
  return log;
}

}  // namespace roadtest::evaluator::io
