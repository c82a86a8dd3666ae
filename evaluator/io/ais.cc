// AIS CSV (MarineCadastre and Kystverket layouts) and the ship register.

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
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
using internal::Plural;
using internal::Where;

constexpr double kMpsPerKnot = 1852.0 / 3600.0;  // 0.514444...
// AIS "not available" values (ITU-R M.1371): SOG 102.3 kn, COG 360 deg,
// heading 511, latitude 91, longitude 181. Everything outside the valid range
// is treated the same way: real feeds carry decoding artefacts.
constexpr double kMaxValidSogKn = 102.2;
// Below this SOG the COG is noise (a drifting or moored vessel), so it is not
// used in place of a missing heading.
constexpr double kMinSogForCogKn = 0.5;

// Checks the file is text (input.201/202/203) before it is read.
const std::string& Sniffed(const std::string& path) {
  internal::SniffTextFile(path);
  return path;
}

// Reads a ';' or ',' separated file with a header; columns found by name.
class HeaderCsv {
 public:
  explicit HeaderCsv(const std::string& path) : path_(path), reader_(Sniffed(path)) {
    const std::string_view line = internal::ReadHeaderLine(reader_, path);
    header_ = std::string(line);
    // CR-only line ends make the whole file one line.
    if (header_.find('\r') != std::string::npos)
      throw common::Error("input.206", Where(path, reader_.line()) +
                                           ": the header holds a carriage return: are the line "
                                           "ends a CR alone? Convert them to LF or CRLF (header " +
                                           internal::Quoted(header_, 200) + ")");
    delim_ = std::count(line.begin(), line.end(), ';') > std::count(line.begin(), line.end(), ',')
                 ? ';'
                 : ',';
    if (!internal::SplitFields(line, delim_, &fields_, &scratch_)) {
      throw common::Error("input.206",
                          Where(path, reader_.line()) + ": header has an unterminated quote");
    }
    for (std::string_view f : fields_) names_.push_back(internal::Lower(f));
    header_line_ = reader_.line();
    // A column given twice would be read from its first copy only.
    for (std::size_t i = 0; i < names_.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (names_[i] == names_[j] && !names_[i].empty())
          throw common::Error("input.206", Where(path, header_line_, i + 1) +
                                               ": duplicate column '" + names_[i] +
                                               "' (also column " + std::to_string(j + 1) + ")");
  }

  std::optional<std::size_t> Find(std::string_view name) const {
    for (std::size_t i = 0; i < names_.size(); ++i) {
      if (names_[i] == name) return i;
    }
    return std::nullopt;
  }
  // The column `name`, else `also`; both are input.206.
  std::optional<std::size_t> Find(std::string_view name, std::string_view also) const {
    const auto a = Find(name), b = Find(also);
    if (a && b)
      throw common::Error("input.206", Where(path_, header_line_, *b + 1) + ": columns '" +
                                           std::string(name) + "' (column " +
                                           std::to_string(*a + 1) + ") and '" + std::string(also) +
                                           "' are the same field; give one");
    return a ? a : b;
  }
  std::size_t Require(std::string_view name, std::string_view also = {}) const {
    if (auto i = also.empty() ? Find(name) : Find(name, also)) return *i;  // both: input.206
    throw common::Error("input.205", Where(path_, header_line_) +
                                         ": header misses required column '" + std::string(name) +
                                         "'" +
                                         (also.empty() ? "" : " (or '" + std::string(also) + "')") +
                                         " (header " + ShownHeader() + ")");
  }

  // Next non-blank row split into fields(); false at end of file.
  bool Next() {
    std::string_view line;
    while (reader_.Next(&line)) {
      if (line.empty() || internal::IsBlank(line)) continue;
      if (!internal::SplitFields(line, delim_, &fields_, &scratch_)) {
        throw common::Error("input.207", Where(path_, reader_.line()) + ": unterminated quote");
      }
      if (fields_.size() != names_.size()) {
        throw common::Error("input.207",
                            Where(path_, reader_.line()) + ": row has " +
                                std::to_string(fields_.size()) + " fields, header has " +
                                std::to_string(names_.size()) + " (" + ShownHeader() + ")");
      }
      return true;
    }
    return false;
  }

  // The header for a message: at most 200 characters, control bytes as
  // \xNN, and what a header that holds none of the columns usually means.
  std::string ShownHeader() const {
    std::string shown = internal::Quoted(header_, 200);
    if (header_.find('\t') != std::string::npos)
      shown += "; it holds tabs, and fields are separated by ';' or ','";
    return shown;
  }

  std::string_view field(std::size_t i) const { return fields_[i]; }
  const std::string& name(std::size_t i) const { return names_[i]; }
  std::size_t columns() const { return names_.size(); }
  std::string At(std::size_t i) const { return Where(path_, reader_.line(), i + 1); }
  std::size_t line() const { return reader_.line(); }

  // Number, or nullopt when the field is empty. Throws 209/210.
  std::optional<double> Number(std::size_t i) const {
    double v = 0.0;
    const NumberStatus st = internal::ParseNumber(fields_[i], &v);
    if (st == NumberStatus::kEmpty) return std::nullopt;
    if (st != NumberStatus::kOk) internal::ThrowNumberError(st, At(i), names_[i], fields_[i]);
    return v;
  }

 private:
  std::string path_;
  internal::LineReader reader_;
  std::string header_;
  std::size_t header_line_ = 1;
  char delim_ = ',';
  std::vector<std::string> names_;
  std::vector<std::string_view> fields_;
  std::vector<std::string> scratch_;
};

// AIS ship-type code (ITU-R M.1371 "type of ship and cargo") -> category.
std::string AisTypeName(std::string_view recorded) {
  double v = 0.0;
  if (internal::ParseNumber(recorded, &v) != NumberStatus::kOk) {
    return recorded == "-99" ? "" : std::string(recorded);  // already a word
  }
  if (v != std::floor(v) || v <= 0.0 || v > 99.0) return "";
  const int c = static_cast<int>(v);
  switch (c) {
    case 30:
      return "fishing";
    case 31:
    case 32:
      return "towing";
    case 33:
      return "dredging";
    case 34:
      return "diving";
    case 35:
      return "military";
    case 36:
      return "sailing";
    case 37:
      return "pleasure-craft";
    case 50:
      return "pilot";
    case 51:
      return "search-and-rescue";
    case 52:
      return "tug";
    case 53:
      return "port-tender";
    case 54:
      return "anti-pollution";
    case 55:
      return "law-enforcement";
    case 58:
      return "medical-transport";
    case 59:
      return "noncombatant";
    default:
      break;
  }
  if (c >= 20 && c <= 29) return "wing-in-ground";
  if (c >= 40 && c <= 49) return "high-speed-craft";
  if (c >= 60 && c <= 69) return "passenger";
  if (c >= 70 && c <= 79) return "cargo";
  if (c >= 80 && c <= 89) return "tanker";
  if (c >= 90 && c <= 99) return "other";
  return "ais-" + std::to_string(c);
}

bool Missing(std::string_view s) { return s.empty() || s == "-99"; }

struct ShipEntry {
  std::string name, type;
  std::optional<double> length_m;
};

// full_shipdata.csv: mmsi;imo;name;callsign;length;width;type;date_min;date_max.
// Several rows per MMSI: the last non-missing value of each field wins.
// An MMSI has 9 digits, and leading zeros of its own (00 a coast station,
// 0 a group): zeros that pad it beyond 9 digits ("0257062170", an export
// of another source) are dropped, so that both spellings are one vessel.
std::string_view UnpaddedMmsi(std::string_view digits) {
  while (digits.size() > 9 && digits.front() == '0') digits.remove_prefix(1);
  return digits;
}

// An MMSI as a register may write it: "257062170.0" (a spreadsheet's
// number) is "257062170"; padded, as UnpaddedMmsi.
std::string_view RegisterMmsi(std::string_view m) {
  const std::size_t dot = m.find('.');
  if (dot == std::string_view::npos || dot == 0) return UnpaddedMmsi(m);
  for (std::size_t i = 0; i < m.size(); ++i)
    if (i != dot && (i < dot ? !std::isdigit(static_cast<unsigned char>(m[i])) : m[i] != '0'))
      return m;
  return UnpaddedMmsi(m.substr(0, dot));
}

// The register's entries of the `wanted` MMSIs; `rows`: its data rows.
std::unordered_map<std::string, ShipEntry> LoadShips(const std::string& path,
                                                     const std::set<std::string>& wanted,
                                                     std::size_t* rows) {
  HeaderCsv csv(path);
  const std::size_t c_mmsi = csv.Require("mmsi");
  const std::size_t c_name = csv.Require("name");
  const std::size_t c_length = csv.Require("length");
  const std::size_t c_type = csv.Require("type");
  std::unordered_map<std::string, ShipEntry> ships;
  *rows = 0;
  while (csv.Next()) {
    ++*rows;
    const std::string mmsi(RegisterMmsi(csv.field(c_mmsi)));
    if (wanted.count(mmsi) == 0) continue;
    ShipEntry& e = ships[mmsi];
    if (!Missing(csv.field(c_name))) {
      internal::CheckText(csv.field(c_name), csv.At(c_name), csv.name(c_name));
      e.name = std::string(csv.field(c_name));
    }
    if (!Missing(csv.field(c_type))) {
      internal::CheckText(csv.field(c_type), csv.At(c_type), csv.name(c_type));
      if (std::string t = AisTypeName(csv.field(c_type)); !t.empty()) e.type = t;
    }
    if (auto l = csv.Number(c_length); l && *l > 0.0) e.length_m = *l;
  }
  return ships;
}

struct Report {
  double t_epoch_s = 0.0;
  double lat_deg = 0.0, lon_deg = 0.0;
  double speed_kn = 0.0;  // SOG, or calc_speed when SOG is not available
  bool sog_valid = false;
  std::optional<double> cog_deg, heading_deg;
  int nav_status = -1;  // 0..14 as reported; -1 not available, undefined (15) or invalid
};

struct AisVessel {
  VesselInfo info;
  std::vector<Report> reports;
  std::size_t sog_from_calc = 0, no_speed_dropped = 0, position_dropped = 0, cog_na = 0;
  std::size_t null_position_dropped = 0;  // at exactly 0 N 0 E
  std::string padded_as;                  // the MMSI as first written with padding zeros
  std::size_t spikes_dropped = 0;         // DropPositionSpikes
  std::size_t status_invalid = 0;         // navigational status present but not 0..15
  std::string status_invalid_first;       // where the first was, and its value
  // Reports earlier than an earlier report of this vessel in the same file
  // (SortAndDedupe's count, per file: several files may come in any order).
  std::size_t out_of_order = 0;
  std::size_t file = 0;  // the file `file_max_t_s` is for, 1-based
  double file_max_t_s = 0.0;
};

// Resamples one vessel onto t = k * period inside every gap-free segment
// (intervals <= max_gap_s); a segment without a grid time keeps its raw
// samples (counted). A gap of at most bridge_gap_s is bridged later by
// interpolation (LoadOptions::bridge_max_gap_s): the reports on either side
// of it are kept as they are, off the grid, so that the gap and the straight
// line across it are those of the reports, not of the grid.
std::vector<State> Resample(const std::vector<State>& raw, double period_s, double max_gap_s,
                            double bridge_gap_s, std::size_t* off_grid) {
  std::vector<State> out;
  const double eps = 1e-9;
  auto bridged = [&](std::size_t i) {  // the gap from raw[i] to raw[i + 1] is bridged
    return i + 1 < raw.size() && raw[i + 1].t_s - raw[i].t_s <= bridge_gap_s;
  };
  for (std::size_t s = 0; s < raw.size();) {
    std::size_t e = s;
    while (e + 1 < raw.size() && raw[e + 1].t_s - raw[e].t_s <= max_gap_s) ++e;
    const double k0 = std::ceil(raw[s].t_s / period_s - eps);
    const double k1 = std::floor(raw[e].t_s / period_s + eps);
    if (k0 > k1) {
      out.insert(out.end(), raw.begin() + static_cast<std::ptrdiff_t>(s),
                 raw.begin() + static_cast<std::ptrdiff_t>(e + 1));
      *off_grid += e - s + 1;
    } else {
      if (s > 0 && bridged(s - 1) && raw[s].t_s < k0 * period_s - eps) out.push_back(raw[s]);
      std::size_t j = s;
      for (double k = k0; k <= k1; k += 1.0) {
        const double t = k * period_s + 0.0;  // + 0.0: no "-0" from ceil(-eps)
        while (j < e && raw[j + 1].t_s <= t) ++j;
        if (raw[j].t_s >= t || j == e) {  // on a report (within rounding)
          State st = raw[j];
          st.t_s = t;
          out.push_back(st);
        } else {
          out.push_back(Interpolate(raw[j], raw[j + 1], t));
        }
      }
      if (bridged(e) && raw[e].t_s > k1 * period_s + eps) out.push_back(raw[e]);
    }
    s = e + 1;
  }
  return out;
}

// A report's navigational status 0..14 (the optional column Kystverket calls
// nav_status and MarineCadastre Status; Rule 18 kinds); -1 when missing,
// undefined (15) or not an integer in 0..15 (counted in v->status_invalid).
int NavStatusOf(const HeaderCsv& csv, std::size_t col, AisVessel* v) {
  const std::string_view field = csv.field(col);
  if (Missing(field)) return -1;
  double status = -1.0;
  if (internal::ParseNumber(field, &status) != NumberStatus::kOk || status != std::floor(status) ||
      status < 0.0 || status > 15.0) {
    if (v->status_invalid++ == 0)
      v->status_invalid_first = csv.At(col) + " " + internal::Quoted(field);
    return -1;
  }
  return status < 15.0 ? static_cast<int>(status) : -1;
}

// The reports of one AIS file, appended per MMSI to `parsed` (several files
// of one data set share it: a vessel in two files is one vessel).
struct ParsedAis {
  explicit ParsedAis(double max_time_span_s) : span(max_time_span_s) {}
  internal::TimeSpan span;  // over every file of the set: they share one time base
  std::vector<AisVessel> vessels;
  std::unordered_map<std::string, std::size_t, internal::StringHash, std::equal_to<>> index;
  std::size_t files = 0;
};
// Whether (lat, lon) is a position; if not, it is counted in `v`'s drops.
bool UsablePosition(const std::optional<double>& lat, const std::optional<double>& lon,
                    AisVessel* v) {
  if (!lat || !lon || std::abs(*lat) > 90.0 || std::abs(*lon) > 180.0) {
    ++v->position_dropped;  // includes the not-available values 91 / 181
    return false;
  }
  // Exactly 0 N 0 E is what a transponder without a position fix sends.
  if (*lat == 0.0 && *lon == 0.0) {
    ++v->null_position_dropped;
    return false;
  }
  return true;
}

// Field `c` of the row, which must be digits (an MMSI): else 208/209.
std::string_view Digits(const HeaderCsv& csv, std::size_t c) {
  const std::string_view f = csv.field(c);
  if (f.empty()) internal::ThrowNumberError(NumberStatus::kEmpty, csv.At(c), csv.name(c), "");
  if (!std::all_of(f.begin(), f.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
    internal::ThrowNumberError(NumberStatus::kNotNumber, csv.At(c), csv.name(c), f);
  return f;
}

void ParseAisFile(const std::string& path, ParsedAis* parsed) {
  const std::size_t file = ++parsed->files;
  HeaderCsv csv(path);
  const std::size_t c_mmsi = csv.Require("mmsi");
  const std::size_t c_time = csv.Require("basedatetime", "date_time_utc");
  const std::size_t c_lat = csv.Require("lat", "latitude");
  const std::size_t c_lon = csv.Require("lon", "longitude");
  const std::size_t c_sog = csv.Require("sog");
  const std::size_t c_cog = csv.Require("cog");
  const std::size_t c_heading = csv.Require("heading", "true_heading");
  const auto c_calc = csv.Find("calc_speed"), c_name = csv.Find("vesselname"),
             c_type = csv.Find("vesseltype"), c_length = csv.Find("length"),
             c_status = csv.Find("nav_status", "status");

  std::vector<AisVessel>& vessels = parsed->vessels;
  auto& index = parsed->index;
  std::size_t last = 0;
  std::size_t rows = 0;
  while (csv.Next()) {
    ++rows;
    const std::string_view written = Digits(csv, c_mmsi);
    const std::string_view mmsi = UnpaddedMmsi(written);
    if (vessels.empty() || vessels[last].info.id != mmsi) {
      auto it = index.find(mmsi);
      if (it == index.end()) {
        it = index.emplace(std::string(mmsi), vessels.size()).first;
        vessels.emplace_back().info.id = std::string(mmsi);
      }
      last = it->second;
    }
    AisVessel& v = vessels[last];
    if (mmsi.size() != written.size() && v.padded_as.empty()) v.padded_as = std::string(written);

    const std::string_view time_text = csv.field(c_time);
    if (time_text.empty()) {
      internal::ThrowNumberError(NumberStatus::kEmpty, csv.At(c_time), csv.name(c_time), "");
    }
    const std::optional<double> t = internal::ParseUtcDateTime(time_text);
    if (!t) {
      throw common::Error("input.212", csv.At(c_time) + ": field '" + csv.name(c_time) +
                                           "' = " + internal::Quoted(time_text) +
                                           " is not a UTC date-time (YYYY-MM-DD hh:mm:ss or "
                                           "YYYY-MM-DDThh:mm:ss)");
    }
    parsed->span.Add(*t, path, csv.line(), c_time + 1, csv.name(c_time), time_text);
    Report r;
    r.t_epoch_s = *t;
    const std::optional<double> lat = csv.Number(c_lat), lon = csv.Number(c_lon);
    const std::optional<double> sog = csv.Number(c_sog), cog = csv.Number(c_cog),
                                heading = csv.Number(c_heading);
    // calc_speed (Kystverket: speed from positions, kn) is only a fallback for SOG.
    const double calc = c_calc ? csv.Number(*c_calc).value_or(-1.0) : -1.0;
    // Static data first: a dropped report still names its vessel.
    if (c_name && v.info.name.empty() && !Missing(csv.field(*c_name))) {
      internal::CheckText(csv.field(*c_name), csv.At(*c_name), csv.name(*c_name));
      v.info.name = std::string(csv.field(*c_name));
    }
    if (c_type && v.info.type.empty() && !Missing(csv.field(*c_type))) {
      internal::CheckText(csv.field(*c_type), csv.At(*c_type), csv.name(*c_type));
      v.info.type = AisTypeName(csv.field(*c_type));
    }
    if (c_length) {
      if (auto l = csv.Number(*c_length); l && *l > 0.0 && !v.info.length_m) v.info.length_m = *l;
    }
    if (!UsablePosition(lat, lon, &v)) continue;
    r.lat_deg = *lat;
    r.lon_deg = *lon;
    if (sog && *sog >= 0.0 && *sog <= kMaxValidSogKn) {
      r.speed_kn = *sog;
      r.sog_valid = true;
    } else if (calc >= 0.0 && calc <= kMaxValidSogKn) {
      ++v.sog_from_calc;
      r.speed_kn = calc;
    } else {
      ++v.no_speed_dropped;
      continue;
    }
    if (cog && *cog >= 0.0 && *cog < 360.0) {
      r.cog_deg = *cog;
    } else {
      ++v.cog_na;
    }
    if (heading && *heading >= 0.0 && *heading < 360.0) r.heading_deg = *heading;
    if (c_status) r.nav_status = NavStatusOf(csv, *c_status, &v);
    if (v.file != file) {
      v.file = file;
      v.file_max_t_s = r.t_epoch_s;
    } else if (r.t_epoch_s < v.file_max_t_s) {
      ++v.out_of_order;
    } else {
      v.file_max_t_s = r.t_epoch_s;
    }
    v.reports.push_back(r);
  }
  if (rows == 0) throw common::Error("input.215", path + ": no data rows after the header");
}

// Time 0 and the projection origin of a data set: its earliest report
// (first in file order on ties); nullptr when there is none.
const Report* EarliestReport(const std::vector<AisVessel>& vessels) {
  const Report* first = nullptr;
  for (const AisVessel& v : vessels) {
    for (const Report& r : v.reports) {
      if (first == nullptr || r.t_epoch_s < first->t_epoch_s) first = &r;
    }
  }
  return first;
}

// The register's non-missing values override the file's own.
void ApplyRegister(const std::unordered_map<std::string, ShipEntry>& ships,
                   internal::VesselSamples* s) {
  auto it = ships.find(s->info.id);
  if (it == ships.end()) {
    s->notes.push_back("not in the ships register");
    return;
  }
  if (!it->second.name.empty()) s->info.name = it->second.name;
  if (!it->second.type.empty()) s->info.type = it->second.type;
  if (it->second.length_m) s->info.length_m = it->second.length_m;
}

// The kind a vessel's static type implies when a report has no navigational
// status (Class B transponders send none): docs/scoring.md, "Rule 18".
std::optional<VesselKind> KindOfType(const std::string& type) {
  if (type == "sailing") return VesselKind::kSailing;
  if (type == "fishing") return VesselKind::kFishing;
  if (type == "dredging" || type == "diving") return VesselKind::kRestrictedManeuverability;
  return std::nullopt;
}

// Rule 18 kinds from the reports' navigational status, else the vessel's
// type (after the register), as time-ordered changes; a note counts the
// reports of each kind other than power-driven.
void FillKinds(const AisVessel& v, double t0, internal::VesselSamples* s) {
  const std::optional<VesselKind> by_type = KindOfType(s->info.type);
  std::vector<std::pair<double, VesselKind>> seq;
  seq.reserve(v.reports.size());
  std::array<std::size_t, 6> count{};
  std::size_t from_type = 0;
  for (const Report& r : v.reports) {
    VesselKind k = VesselKind::kPowerDriven;
    if (r.nav_status >= 0) {
      k = *KindFromAisNavStatus(r.nav_status);
    } else if (by_type) {
      k = *by_type;
      ++from_type;
    }
    ++count[static_cast<std::size_t>(k)];
    seq.emplace_back(r.t_epoch_s - t0, k);
  }
  s->kinds = internal::KindChanges(std::move(seq));
  for (std::size_t k = 1; k < count.size(); ++k) {
    if (count[k] == 0) continue;
    s->notes.push_back(std::string("Rule 18: ") + VesselKindWords(static_cast<VesselKind>(k)) +
                       " in " + Plural(count[k], "report") + " of " +
                       std::to_string(v.reports.size()));
  }
  if (from_type > 0)
    s->notes.push_back("no navigational status in " + Plural(from_type, "report") +
                       ": kind from the ship type '" + s->info.type + "'");
  if (v.status_invalid > 0)
    s->notes.push_back("navigational status not an integer in 0..15 in " +
                       Plural(v.status_invalid, "report") + " (first " + v.status_invalid_first +
                       "): taken as not available");
}

// Distance between two reports, m: equirectangular on the mean latitude,
// close enough at the ranges where a spike is told from a track.
double ApproxDistanceM(const Report& a, const Report& b) {
  const double x = common::DegToRad(std::remainder(b.lon_deg - a.lon_deg, 360.0)) *
                   std::cos(common::DegToRad(0.5 * (a.lat_deg + b.lat_deg)));
  const double y = common::DegToRad(b.lat_deg - a.lat_deg);
  return internal::kMeanEarthRadiusM * std::hypot(x, y);
}

// Drops the position spikes of one vessel's reports (a decoding error, a
// second transponder on the MMSI): in time order, a report that the vessel
// could not have reached from its previous kept report nor left for its
// next one at kMaxValidSogKn (plus kSpikeSlackM for AIS's timing and
// position noise), where those two could reach each other. The first and
// the last are judged by the two after or before them; fewer than three
// reports are kept (nothing says which is wrong). Before time 0 and the
// origin are taken, so that a spike is neither. Keeps the file order of the
// rest; returns how many were dropped.
std::size_t DropPositionSpikes(std::vector<Report>* reports) {
  constexpr double kSpikeSlackM = 500.0;
  std::vector<Report>& r = *reports;
  const std::size_t n = r.size();
  if (n < 3) return 0;
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return r[a].t_epoch_s < r[b].t_epoch_s; });
  auto reach = [&](std::size_t a, std::size_t b) {
    return ApproxDistanceM(r[a], r[b]) <=
           kSpikeSlackM + kMaxValidSogKn * kMpsPerKnot * std::abs(r[b].t_epoch_s - r[a].t_epoch_s);
  };
  std::vector<bool> spike(n, false);
  std::vector<std::size_t> kept;
  kept.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    if (kept.empty())  // the first (or every one before it was a spike)
      spike[i] = k + 2 < n && !reach(i, order[k + 1]) && reach(order[k + 1], order[k + 2]);
    else if (k + 1 < n)
      spike[i] =
          !reach(kept.back(), i) && !reach(i, order[k + 1]) && reach(kept.back(), order[k + 1]);
    else  // the last
      spike[i] =
          kept.size() >= 2 && !reach(kept.back(), i) && reach(kept[kept.size() - 2], kept.back());
    if (!spike[i]) kept.push_back(i);
  }
  std::size_t out = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!spike[i]) r[out++] = r[i];
  r.resize(out);
  return n - out;
}

void AddDropNotes(const AisVessel& v, std::vector<std::string>* notes) {
  if (!v.padded_as.empty())
    notes->push_back("MMSI written " + v.padded_as +
                     " (zeros beyond its 9 digits) in one or more reports");
  if (v.position_dropped > 0)
    notes->push_back(Plural(v.position_dropped, "report") + " without a valid position dropped");
  if (v.null_position_dropped > 0)
    notes->push_back(Plural(v.null_position_dropped, "report") +
                     " at exactly 0 N 0 E (no position fix) dropped");
  if (v.spikes_dropped > 0)
    notes->push_back(Plural(v.spikes_dropped, "report") +
                     " off the vessel's track dropped (neither the report before nor the one "
                     "after is within reach at 102.2 kn: a bad position, or another transponder "
                     "on the MMSI)");
  if (v.no_speed_dropped > 0)
    notes->push_back(Plural(v.no_speed_dropped, "report") + " without SOG or calc_speed dropped");
  if (v.sog_from_calc > 0)
    notes->push_back("SOG not available in " + Plural(v.sog_from_calc, "report") +
                     ": calc_speed used");
  if (v.cog_na > 0) notes->push_back("COG not available in " + Plural(v.cog_na, "report"));
}

// The reports as states in the local frame, sorted. Heading: the true
// heading, else COG when moving, else NaN (filled by FillHeadings); counts
// in *from_cog the reports whose heading is their COG.
// The report farthest from the projection origin so far (the lowest below
// its tangent plane).
struct Farthest {
  double up_m = 0.0;
  const AisVessel* vessel = nullptr;
  const Report* report = nullptr;
};

std::vector<State> StatesOf(const AisVessel& v, double t0, const internal::LocalFrame& frame,
                            std::size_t* from_cog, Farthest* farthest) {
  std::vector<State> states;
  for (const Report& r : v.reports) {
    State st;
    st.t_s = r.t_epoch_s - t0;
    double up_m = 0.0;
    st.pos_m = frame.ToLocal(r.lat_deg, r.lon_deg, &up_m);
    if (up_m < farthest->up_m) *farthest = {up_m, &v, &r};
    st.speed_mps = r.speed_kn * kMpsPerKnot;
    if (r.sog_valid) st.sog_mps = st.speed_mps;
    st.cog_deg = r.cog_deg;
    if (r.heading_deg) {
      st.heading_deg = *r.heading_deg;
    } else if (r.cog_deg && r.speed_kn >= kMinSogForCogKn) {
      st.heading_deg = *r.cog_deg;
      ++*from_cog;
    } else {
      st.heading_deg = std::numeric_limits<double>::quiet_NaN();
    }
    states.push_back(st);
  }
  return states;
}

// Reports without a heading take the nearest known one, the previous first;
// a vessel that never reported one gets 0 deg (noted either way).
void FillHeadings(internal::VesselSamples* s) {
  std::size_t filled = 0;
  std::optional<double> previous;
  for (State& st : s->states) {
    if (std::isnan(st.heading_deg)) {
      if (previous) {
        st.heading_deg = *previous;
        ++filled;
      }
    } else {
      previous = st.heading_deg;
    }
  }
  std::optional<double> next;
  for (auto it = s->states.rbegin(); it != s->states.rend(); ++it) {
    if (std::isnan(it->heading_deg)) {
      if (next) {
        it->heading_deg = *next;
        ++filled;
      }
    } else {
      next = it->heading_deg;
    }
  }
  if (!previous) {
    for (State& st : s->states) st.heading_deg = 0.0;
    s->notes.push_back(
        "no heading and no usable COG (SOG >= 0.5 kn) in any report: heading set "
        "to 0 deg");
  } else if (filled > 0) {
    s->notes.push_back("no heading and no usable COG in " + Plural(filled, "report") +
                       ": nearest reported heading used");
  }
}

// One vessel's samples, ready for BuildTracks, appended to *out with their notes.
void FillSamples(const AisVessel& v, double t0, const internal::LocalFrame& frame,
                 const LoadOptions& options, internal::VesselSamples* out, Farthest* farthest) {
  internal::VesselSamples& s = *out;
  std::size_t from_cog = 0;
  s.states = StatesOf(v, t0, frame, &from_cog, farthest);
  const std::size_t reports = s.states.size();
  // Sorted first, so that only disorder inside a file is reported (its
  // count is the same as SortAndDedupe's for a single file); a report in two
  // files is a duplicate reception, the first file's kept.
  std::stable_sort(s.states.begin(), s.states.end(),
                   [](const State& a, const State& b) { return a.t_s < b.t_s; });
  internal::OrderStats order = internal::SortAndDedupe(&s.states);
  order.out_of_order = v.out_of_order;
  internal::AddOrderNotes(order, "report", "duplicate reception",
                          " (same MMSI and time, first kept)", &s.notes);
  if (from_cog > 0) {
    s.notes.push_back("heading from COG in " + std::to_string(from_cog) + " of " +
                      Plural(reports, "report"));
  }
  FillHeadings(&s);
  if (options.resample_period_s > 0.0) {
    std::size_t off_grid = 0;
    s.states =
        Resample(s.states, options.resample_period_s, options.max_gap_s,
                 internal::BridgeGap(options.max_gap_s, options.bridge_max_gap_s), &off_grid);
    if (off_grid > 0) {
      s.notes.push_back(Plural(off_grid, "sample") + " kept off the " +
                        common::FormatNumber(options.resample_period_s) +
                        " s grid (reports between gaps > " +
                        common::FormatNumber(options.max_gap_s) + " s spanning no grid time)");
    }
  }
}

// The reports must lie close enough to the projection origin for the
// tangent plane to keep their ranges (docs/formats-input.md, "Projection"):
// a warning beyond kWarnShortening, input.237 beyond kMaxShortening.
void CheckExtent(const Farthest& f, const Report& origin, double t0, const std::string& path,
                 LoadedLog* log) {
  constexpr double kWarnShortening = 0.001, kMaxShortening = 0.1;
  const double shortening = internal::PlaneShortening(f.up_m);
  if (shortening <= kWarnShortening) return;
  const double km =
      std::acos(std::max(-1.0, 1.0 - shortening)) * internal::kMeanEarthRadiusM / 1000.0;
  const std::string what =
      "vessel " + f.vessel->info.id + " at t = " + common::FormatNumber(f.report->t_epoch_s - t0) +
      " s (" + common::FormatNumber(f.report->lat_deg) + ", " +
      common::FormatNumber(f.report->lon_deg) + ") is " + std::to_string(std::lround(km)) +
      " km from the projection origin (" + common::FormatNumber(origin.lat_deg) + ", " +
      common::FormatNumber(origin.lon_deg) + ", the earliest report), where the tangent plane " +
      "shortens ranges by up to " +
      common::FormatNumber(std::round(1000.0 * std::min(1.0, shortening)) / 10.0) + " %";
  if (shortening > kMaxShortening)
    throw common::Error("input.237", path + ": " + what + " (at most " +
                                         common::FormatNumber(100.0 * kMaxShortening) +
                                         " % allowed); evaluate regions this far apart as "
                                         "separate files");
  log->warnings.push_back(what + "; evaluate regions this far apart as separate files for " +
                          "exact ranges");
}

}  // namespace

LoadedLog LoadAis(const std::string& path, const LoadOptions& options) {
  return LoadAis(std::vector<std::string>{path}, options);
}

LoadedLog LoadAis(const std::vector<std::string>& paths, const LoadOptions& options) {
  internal::CheckOptions(options.resample_period_s, options.max_gap_s);
  internal::CheckBridgeGap(options.max_gap_s, options.bridge_max_gap_s);
  ParsedAis parsed(options.max_time_span_s);
  for (const std::string& path : paths) ParseAisFile(path, &parsed);
  std::vector<AisVessel>& vessels = parsed.vessels;
  std::string path;  // for messages: the file, or every file
  for (const std::string& p : paths) path += (path.empty() ? "" : ", ") + p;

  for (AisVessel& v : vessels) v.spikes_dropped = DropPositionSpikes(&v.reports);
  const Report* first = EarliestReport(vessels);
  if (first == nullptr) {
    throw common::Error(
        "input.215", path + ": no usable AIS report (every row lacks a valid position or speed)");
  }
  const double t0 = first->t_epoch_s;
  const internal::LocalFrame frame(first->lat_deg, first->lon_deg);

  LoadedLog log;
  std::unordered_map<std::string, ShipEntry> ships;
  if (!options.ships_path.empty()) {
    std::set<std::string> wanted;
    for (const AisVessel& v : vessels) wanted.insert(v.info.id);
    std::size_t rows = 0;
    ships = LoadShips(options.ships_path, wanted, &rows);
    if (rows == 0)
      log.warnings.push_back("ships register " + options.ships_path +
                             ": no data rows, so no vessel's name, type or length from it");
  }

  log.utc_start = internal::FormatUtc(t0);
  log.origin_lat_lon = std::make_pair(first->lat_deg, first->lon_deg);
  std::vector<internal::VesselSamples> samples;
  std::size_t out_of_order = 0;
  Farthest farthest;
  for (const AisVessel& v : vessels) {
    internal::VesselSamples s;
    s.info = v.info;
    if (!options.ships_path.empty()) ApplyRegister(ships, &s);
    AddDropNotes(v, &s.notes);
    if (v.reports.empty()) {
      s.notes.push_back("no usable report: vessel dropped");
      log.warnings.push_back("vessel " + v.info.id + ": no usable report, dropped");
      log.vessel_notes[v.info.id] = std::move(s.notes);
      continue;
    }
    FillSamples(v, t0, frame, options, &s, &farthest);
    FillKinds(v, t0, &s);
    out_of_order += v.out_of_order;
    samples.push_back(std::move(s));
  }
  CheckExtent(farthest, *first, t0, path, &log);
  if (out_of_order > 0) {
    log.warnings.push_back(Plural(out_of_order, "report") +
                           " out of time order within a vessel, sorted");
  }
  // The tracks interpolate across the bridged gaps (Track::At).
  internal::LoadedLogParts parts = internal::BuildTracks(
      std::move(samples), internal::BridgeGap(options.max_gap_s, options.bridge_max_gap_s));
  log.tracks = std::move(parts.tracks);
  for (auto& [id, notes] : parts.vessel_notes) log.vessel_notes[id] = std::move(notes);
  return log;
}

}  // namespace roadtest::evaluator::io
