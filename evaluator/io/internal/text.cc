#include "evaluator/io/internal/text.h"

#include <sys/stat.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "common/error.h"
#include "common/number_format.h"
#include "common/utf8.h"
#include "evaluator/io/readers.h"

namespace roadtest::evaluator::io::internal {

namespace {

std::string OsError(int err) { return std::strerror(err); }

bool IsTextWhitespace(unsigned char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

using common::InvalidUtf8At;

}  // namespace

Sniff SniffTextFile(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw common::Error("input.201", path + ": cannot open file: " + OsError(errno));
  Sniff s;
  s.head.resize(kSniffBytes + 1);
  const std::size_t n = std::fread(s.head.data(), 1, s.head.size(), f.get());
  if (std::ferror(f.get()))
    throw common::Error("input.201", path + ": cannot read file: " + OsError(errno));
  s.whole_file = n <= kSniffBytes;
  s.head.resize(std::min(n, kSniffBytes));
  if (n == 0) throw common::Error("input.202", path + ": file is empty");
  for (std::size_t i = 0; i < s.head.size(); ++i) {
    const auto c = static_cast<unsigned char>(s.head[i]);
    if ((c < 0x20 && !IsTextWhitespace(c)) || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned>(c));
      throw common::Error("input.203", path + ": binary data (byte " + hex + " at offset " +
                                           std::to_string(i) + "); expected a text log");
    }
  }
  if (s.whole_file && IsBlank(s.head)) {
    throw common::Error("input.202", path + ": file is empty (only whitespace)");
  }
  return s;
}

void CheckText(std::string_view value, const std::string& where, std::string_view name) {
  for (const char ch : value) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c >= 0x20 && c != 0x7f) || c == '\t') continue;  // a tab in a name is text
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned>(c));
    throw common::Error("input.217", where + ": field '" + std::string(name) +
                                         "' contains control byte " + hex +
                                         "; expected text (binary data in the file?)");
  }
  if (const std::size_t bad = InvalidUtf8At(value); bad != std::string_view::npos) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x",
                  static_cast<unsigned>(static_cast<unsigned char>(value[bad])));
    throw common::Error("input.234", where + ": field '" + std::string(name) +
                                         "' = " + Quoted(value) + " is not valid UTF-8 (byte " +
                                         hex + " at offset " + std::to_string(bad) + ")");
  }
}

void TimeSpan::Extend(double t_s, const std::string& path, std::size_t line, std::size_t column,
                      std::string_view name, std::string_view value) {
  const End here{t_s, &path, line};
  if (lo_.path == nullptr) {  // the first time
    lo_ = hi_ = here;
    return;
  }
  const End& other = t_s < lo_.t_s ? hi_ : lo_;
  const double span = std::abs(t_s - other.t_s);
  if (!(span <= max_span_s_)) {
    const std::string where = column == 0 ? Where(path, line, name) : Where(path, line, column);
    throw common::Error("input.233",
                        where + ": field '" + std::string(name) + "' = " + Quoted(value) + " is " +
                            common::FormatNumber(span) + " s from the time at " +
                            Where(*other.path, other.line) +
                            ": one input may span at most encounter.max_time_span_s = " +
                            common::FormatNumber(max_span_s_) + " s");
  }
  if (t_s < lo_.t_s) lo_ = here;
  if (t_s > hi_.t_s) hi_ = here;
}

LineReader::LineReader(const std::string& path)
    : path_(path), file_(std::fopen(path.c_str(), "rb")) {
  if (!file_) throw common::Error("input.201", path + ": cannot open file: " + OsError(errno));
  // A small file gets a small buffer (it grows up to kBlockBytes for long
  // lines): opening a 100-byte log need not allocate 1 MiB.
  struct stat st {};
  std::size_t size = kBlockBytes;
  if (::fstat(::fileno(file_.get()), &st) == 0 && S_ISREG(st.st_mode))
    size = std::clamp(static_cast<std::size_t>(st.st_size) + 2, std::size_t{4096}, kBlockBytes);
  buf_.resize(size);
}

void LineReader::LineTooLong(std::size_t line) const {
  throw common::Error("input.232", Where(path_, line) + ": line is longer than " +
                                       std::to_string(kMaxLineBytes) +
                                       " bytes (1 MiB); expected a text log with line breaks");
}

bool LineReader::Next(std::string_view* line) {
  for (;;) {
    const char* base = buf_.data();
    if (begin_ < end_) {
      const void* nl = std::memchr(base + begin_, '\n', end_ - begin_);
      if (nl != nullptr) {
        const auto pos = static_cast<std::size_t>(static_cast<const char*>(nl) - base);
        std::size_t len = pos - begin_;
        if (len > 0 && base[begin_ + len - 1] == '\r') --len;
        if (len > kMaxLineBytes) LineTooLong(line_ + 1);
        *line = std::string_view(base + begin_, len);
        begin_ = pos + 1;
        ++line_;
        return true;
      }
    }
    if (eof_) {
      if (begin_ >= end_) return false;
      std::size_t len = end_ - begin_;
      if (base[begin_ + len - 1] == '\r') --len;
      if (len > kMaxLineBytes) LineTooLong(line_ + 1);
      *line = std::string_view(base + begin_, len);
      begin_ = end_;
      ++line_;
      return true;
    }
    // Refill: keep the partial line. The buffer holds the longest allowed
    // line with its "\r\n"; a partial line that fills it is too long.
    if (begin_ > 0) {
      std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
      end_ -= begin_;
      begin_ = 0;
    }
    if (end_ == buf_.size()) {
      if (buf_.size() == kBlockBytes) LineTooLong(line_ + 1);
      buf_.resize(std::min(buf_.size() * 2, kBlockBytes));
      continue;  // base moved
    }
    const std::size_t n = std::fread(buf_.data() + end_, 1, buf_.size() - end_, file_.get());
    if (n == 0) {
      if (std::ferror(file_.get())) {
        throw common::Error("input.201", path_ + ": cannot read file: " + OsError(errno));
      }
      eof_ = true;
    }
    end_ += n;
  }
}

std::string_view StripBom(std::string_view s) {
  if (s.size() >= 3 && s.substr(0, 3) == "\xEF\xBB\xBF") s.remove_prefix(3);
  return s;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool IsBlank(std::string_view s) {
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return IsTextWhitespace(static_cast<unsigned char>(c)); });
}

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

namespace {
// Trim(s) without the call where there is nothing to trim (the usual field):
// a first and last byte above ' ' are neither a space nor a tab.
std::string_view TrimField(std::string_view s) {
  if (!s.empty() && static_cast<unsigned char>(s.front()) > ' ' &&
      static_cast<unsigned char>(s.back()) > ' ')
    return s;
  return Trim(s);
}
}  // namespace

namespace {

// SplitFields for a line without quotes, in one pass: the delimiters of each
// 16 bytes are found at once (SSE2, on every x86-64), the rest byte by byte.
// Returns false, with `fields` partly filled, at the first quote.
// (A find for the quote and one per field cost 419 instructions a row of the
// 10^6-row benchmark file, this 255 with the pushes and trims: callgrind,
// docs/performance.md.)
bool SplitUnquoted(std::string_view line, char delim, std::vector<std::string_view>* fields) {
  const char* const base = line.data();
  const std::size_t n = line.size();
  std::size_t start = 0, i = 0;
  auto field_to = [&](std::size_t end) {
    fields->push_back(TrimField(std::string_view(base + start, end - start)));
    start = end + 1;
  };
#if defined(__SSE2__)
  const __m128i delims = _mm_set1_epi8(delim), quotes = _mm_set1_epi8('"');
  // The 16 bytes at `from`, of which those before `i` were seen already.
  auto block = [&](std::size_t from) {
    const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(base + from));
    const unsigned seen = ~0u << (i - from);
    if ((static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(c, quotes))) & seen) != 0)
      return false;
    for (auto at = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(c, delims))) & seen;
         at != 0; at &= at - 1)
      field_to(from + static_cast<std::size_t>(std::countr_zero(at)));
    return true;
  };
  for (; i + 16 <= n; i += 16)
    if (!block(i)) return false;
  // The rest of a line of 16 bytes or more: its last 16 bytes.
  if (i < n && n >= 16) {
    if (!block(n - 16)) return false;
    i = n;
  }
#endif
  for (; i < n; ++i) {
    if (base[i] == '"') return false;
    if (base[i] == delim) field_to(i);
  }
  fields->push_back(TrimField(std::string_view(base + start, n - start)));
  return true;
}

}  // namespace

bool SplitFields(std::string_view line, char delim, std::vector<std::string_view>* fields,
                 std::vector<std::string>* scratch) {
  fields->clear();
  if (SplitUnquoted(line, delim, fields)) return true;
  fields->clear();
  // Quoted fields. Reserving one scratch string per possible field up front
  // keeps views into `scratch` valid (no reallocation while splitting).
  scratch->clear();
  scratch->reserve(static_cast<std::size_t>(std::count(line.begin(), line.end(), delim)) + 1);
  std::size_t i = 0;
  for (;;) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i < line.size() && line[i] == '"') {
      std::string unescaped;
      bool escaped = false;
      const std::size_t start = ++i;
      for (;;) {
        if (i >= line.size()) return false;  // unterminated quote
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            escaped = true;
            unescaped.push_back('"');
            i += 2;
            continue;
          }
          break;
        }
        unescaped.push_back(line[i++]);
      }
      if (escaped) {
        scratch->push_back(std::move(unescaped));
        fields->push_back(scratch->back());
      } else {
        fields->push_back(line.substr(start, i - start));
      }
      ++i;                                              // closing quote
      while (i < line.size() && line[i] != delim) ++i;  // text after the quote is ignored
    } else {
      const std::size_t pos = line.find(delim, i);
      const std::size_t end = pos == std::string_view::npos ? line.size() : pos;
      fields->push_back(TrimField(line.substr(i, end - i)));
      i = end;
    }
    if (i >= line.size()) return true;
    ++i;  // delimiter
    if (i == line.size()) {
      fields->push_back({});
      return true;
    }
  }
}

namespace {

// Clinger's fast path for the common plain decimal ("-123.45"): with at most
// 15 significant digits the integer m and 10^k are exact doubles, so m / 10^k
// is one correctly rounded division, the same value std::from_chars returns.
// Anything else (more digits, exponents, "inf", malformed) returns false and
// goes to std::from_chars.
bool ParsePlainDecimal(const char* p, const char* end, double* v) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  const bool negative = p < end && *p == '-';
  if (negative) ++p;
  // Integer digits, then optionally '.' and fraction digits, in two tight
  // loops. m wraps on more than 19 digits, but such text is rejected below.
  std::uint64_t m = 0;
  const char* const int_start = p;
  for (; p < end && static_cast<unsigned>(*p - '0') <= 9; ++p)
    m = m * 10 + static_cast<std::uint64_t>(*p - '0');
  const auto int_digits = p - int_start;
  std::ptrdiff_t fraction = 0;
  if (p < end && *p == '.') {
    const char* const frac_start = ++p;
    for (; p < end && static_cast<unsigned>(*p - '0') <= 9; ++p)
      m = m * 10 + static_cast<std::uint64_t>(*p - '0');
    fraction = p - frac_start;
  }
  const auto digits = int_digits + fraction;
  if (p != end || digits == 0 || digits > 15) return false;
  const double r = static_cast<double>(m) / kPow10[fraction];
  *v = negative ? -r : r;
  return true;
}

}  // namespace

NumberStatus ParseNumber(std::string_view s, double* v) {
  if (s.empty()) return NumberStatus::kEmpty;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (*first == '+') {
    ++first;
    if (first != last && *first == '-') return NumberStatus::kNotNumber;  // "+-5"
  }
  if (first == last) return NumberStatus::kNotNumber;
  if (ParsePlainDecimal(first, last, v)) return NumberStatus::kOk;
  const auto [ptr, ec] = std::from_chars(first, last, *v);
  if (ptr != last) return NumberStatus::kNotNumber;
  if (ec == std::errc::result_out_of_range) return NumberStatus::kNotFinite;
  if (ec != std::errc()) return NumberStatus::kNotNumber;
  if (!std::isfinite(*v)) return NumberStatus::kNotFinite;
  return NumberStatus::kOk;
}

namespace {

bool FixedInt(std::string_view s, std::size_t pos, std::size_t width, int* out) {
  if (pos + width > s.size()) return false;
  int v = 0;
  for (std::size_t i = pos; i < pos + width; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    v = v * 10 + (s[i] - '0');
  }
  *out = v;
  return true;
}

}  // namespace

std::optional<double> ParseUtcDateTime(std::string_view s) {
  // 0123456789012345678
  // YYYY-MM-DDThh:mm:ss
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, sec = 0;
  if (s.size() < 19 || s[4] != '-' || s[7] != '-' || (s[10] != 'T' && s[10] != ' ') ||
      s[13] != ':' || s[16] != ':') {
    return std::nullopt;
  }
  if (!FixedInt(s, 0, 4, &y) || !FixedInt(s, 5, 2, &mo) || !FixedInt(s, 8, 2, &d) ||
      !FixedInt(s, 11, 2, &h) || !FixedInt(s, 14, 2, &mi) || !FixedInt(s, 17, 2, &sec)) {
    return std::nullopt;
  }
  if (h > 23 || mi > 59 || sec > 60) return std::nullopt;
  std::string_view rest = s.substr(19);
  double frac = 0.0;
  if (!rest.empty() && rest.front() == '.') {
    std::size_t n = 1;
    while (n < rest.size() && rest[n] >= '0' && rest[n] <= '9') ++n;
    if (n == 1) return std::nullopt;
    std::string digits = "0";
    digits.append(rest.substr(0, n));
    if (ParseNumber(digits, &frac) != NumberStatus::kOk) return std::nullopt;
    rest.remove_prefix(n);
  }
  if (rest == "Z") rest = {};
  if (!rest.empty()) return std::nullopt;
  using namespace std::chrono;
  const year_month_day ymd{year{y}, month{static_cast<unsigned>(mo)},
                           day{static_cast<unsigned>(d)}};
  if (!ymd.ok()) return std::nullopt;
  const auto days = sys_days{ymd}.time_since_epoch().count();
  return static_cast<double>(days) * 86400.0 + h * 3600.0 + mi * 60.0 + sec + frac;
}

std::string FormatUtc(double epoch_s) {
  using namespace std::chrono;
  const double whole = std::floor(epoch_s);
  auto ms = static_cast<long long>(std::llround((epoch_s - whole) * 1000.0));
  auto secs = static_cast<long long>(whole);
  if (ms == 1000) {
    ms = 0;
    ++secs;
  }
  const long long day_count = (secs >= 0 ? secs : secs - 86399) / 86400;
  const long long sod = secs - day_count * 86400;
  const year_month_day ymd{sys_days{days{day_count}}};
  char buf[48];
  std::snprintf(buf, sizeof buf, "%04d-%02u-%02uT%02lld:%02lld:%02lld",
                static_cast<int>(ymd.year()), static_cast<unsigned>(ymd.month()),
                static_cast<unsigned>(ymd.day()), sod / 3600, sod / 60 % 60, sod % 60);
  std::string out = buf;
  if (ms != 0) {
    std::snprintf(buf, sizeof buf, ".%03lld", ms);
    out += buf;
  }
  return out + "Z";
}

std::string Where(const std::string& path, std::size_t line) {
  return path + ":" + std::to_string(line);
}
std::string Where(const std::string& path, std::size_t line, std::size_t column) {
  return Where(path, line) + ":" + std::to_string(column);
}
std::string Where(const std::string& path, std::size_t line, std::string_view column) {
  return Where(path, line) + ":" + std::string(column);
}

std::string Quoted(std::string_view value, std::size_t max) {
  std::string out = "'";
  const bool shorten = value.size() > max;
  for (char c : shorten ? value.substr(0, max - 3) : value) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned>(u));
      out += hex;
    } else {
      out += c;
    }
  }
  if (shorten) out += "...";
  return out + "'";
}

void ThrowNumberError(NumberStatus status, const std::string& where, std::string_view name,
                      std::string_view value) {
  const std::string head = where + ": field '" + std::string(name) + "'";
  switch (status) {
    case NumberStatus::kEmpty:
      throw common::Error("input.208", head + " is empty");
    case NumberStatus::kNotFinite:
      throw common::Error("input.210", head + " = " + Quoted(value) + " is not finite");
    case NumberStatus::kNotNumber:
    case NumberStatus::kOk:
      break;
  }
  throw common::Error("input.209", head + " = " + Quoted(value) + " is not a number");
}

std::string Plural(std::size_t n, std::string_view noun) {
  return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
}

OrderStats SortAndDedupe(std::vector<State>* states) {
  std::vector<State>& s = *states;
  OrderStats stats;
  for (std::size_t i = 1, max_i = 0; i < s.size(); ++i) {
    if (s[i].t_s < s[max_i].t_s) {
      ++stats.out_of_order;
    } else {
      max_i = i;
    }
  }
  if (stats.out_of_order > 0) {
    std::stable_sort(s.begin(), s.end(),
                     [](const State& a, const State& b) { return a.t_s < b.t_s; });
  }
  const auto last = std::unique(s.begin(), s.end(),
                                [](const State& a, const State& b) { return a.t_s == b.t_s; });
  stats.duplicates = static_cast<std::size_t>(s.end() - last);
  s.erase(last, s.end());
  return stats;
}

void AddOrderNotes(const OrderStats& stats, std::string_view unit, std::string_view duplicate,
                   std::string_view duplicate_why, std::vector<std::string>* notes) {
  if (stats.out_of_order > 0) {
    notes->push_back(Plural(stats.out_of_order, unit) + " out of time order, sorted");
  }
  if (stats.duplicates > 0) {
    notes->push_back(Plural(stats.duplicates, duplicate) + " dropped" + std::string(duplicate_why));
  }
}

std::size_t SortAndDedupe(VesselSamples* v, std::string_view unit, std::string_view duplicate,
                          std::string_view duplicate_why) {
  const OrderStats stats = SortAndDedupe(&v->states);
  AddOrderNotes(stats, unit, duplicate, duplicate_why, &v->notes);
  return stats.out_of_order;
}

std::vector<Track::KindChange> KindChanges(std::vector<std::pair<double, VesselKind>> samples) {
  std::stable_sort(samples.begin(), samples.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Track::KindChange> out;
  VesselKind last = VesselKind::kPowerDriven;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i > 0 && samples[i].first == samples[i - 1].first) continue;  // the first kept
    if (samples[i].second != last) out.push_back({samples[i].first, samples[i].second});
    last = samples[i].second;
  }
  return out;
}

LoadedLogParts BuildTracks(std::vector<VesselSamples> vessels, double max_gap_s) {
  LoadedLogParts out;
  out.tracks.reserve(vessels.size());
  for (VesselSamples& v : vessels) {
    Track t(std::move(v.info), max_gap_s);
    for (const State& s : v.states) t.Append(s);
    for (const Track::KindChange& k : v.kinds) t.SetKindFrom(k.t_s, k.kind);
    if (t.size() == 1) v.notes.push_back("one sample: not evaluated");
    if (!v.notes.empty()) out.vessel_notes[t.info().id] = std::move(v.notes);
    out.tracks.push_back(std::move(t));
  }
  return out;
}

void CheckBridgeGap(double max_gap_s, double bridge_max_gap_s) {
  if (bridge_max_gap_s == 0.0) return;
  if (!std::isfinite(bridge_max_gap_s) || bridge_max_gap_s < max_gap_s) {
    throw common::Error(
        "input.216", "load options: bridge_max_gap_s = " + common::FormatNumber(bridge_max_gap_s) +
                         " must be 0 or >= max_gap_s = " + common::FormatNumber(max_gap_s));
  }
}

void CheckOptions(double resample_period_s, double max_gap_s) {
  if (!std::isfinite(max_gap_s) || max_gap_s <= 0.0) {
    throw common::Error("input.216", "load options: max_gap_s = " +
                                         common::FormatNumber(max_gap_s) + " must be > 0");
  }
  if (!std::isfinite(resample_period_s) || resample_period_s < 0.0 ||
      (resample_period_s > 0.0 && resample_period_s < LoadOptions::kMinResamplePeriodS)) {
    throw common::Error("input.216", "load options: resample_period_s = " +
                                         common::FormatNumber(resample_period_s) +
                                         " must be 0 (no "
                                         "resampling) or >= " +
                                         common::FormatNumber(LoadOptions::kMinResamplePeriodS));
  }
  if (resample_period_s > max_gap_s) {
    throw common::Error(
        "input.216",
        "load options: resample_period_s = " + common::FormatNumber(resample_period_s) +
            " must be <= max_gap_s = " + common::FormatNumber(max_gap_s) +
            " (else every resampled step is a gap)");
  }
}

std::string_view ReadHeaderLine(LineReader& reader, const std::string& path) {
  std::string_view line;
  do {
    if (!reader.Next(&line))
      throw common::Error("input.202", path + ": file is empty (no header line)");
  } while (IsBlank(line));
  return StripBom(line);
}

}  // namespace roadtest::evaluator::io::internal
