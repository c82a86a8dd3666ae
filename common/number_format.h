// How roadtest writes numbers as text. Two rules, each with one owner:
//
//   * FormatNumber: messages and reports that people read ("3", "0.2",
//     "1852", "nan"): up to 15 significant digits, no trailing zeros.
//   * FormatExact: data files that are read back (track CSV logs): the
//     shortest decimal that parses back to the very same double
//     (std::to_chars), so rescoring a log reproduces every score.
//
// Example:
//   FormatNumber(0.1 + 0.2);  // "0.3"
//   FormatExact(0.1 + 0.2);   // "0.30000000000000004"
#pragma once

#include <charconv>
#include <sstream>
#include <string>

namespace roadtest::common {

/// Up to 15 significant digits, the way error messages and reports print a
/// value ("3", "0.2", "nan").
inline std::string FormatNumber(double v) {
  std::ostringstream os;
  os.precision(15);
  os << v;
  return os.str();
}

/// "1 encounter", "2 encounters", "0 encounters": a count with its noun in
/// agreement, for messages and reports.
inline std::string CountOf(long long n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

/// Longest text FormatExact can return (sign, 17 digits, point, exponent).
inline constexpr std::size_t kMaxExactChars = 32;

/// Writes the shortest round-trip decimal of `v` at `out` (at least
/// kMaxExactChars free bytes) and returns the end. "nan", "inf" for those.
inline char* AppendExact(char* out, double v) {
  return std::to_chars(out, out + kMaxExactChars, v).ptr;
}

/// The shortest decimal text that parses back to exactly `v`.
inline std::string FormatExact(double v) {
  char buf[kMaxExactChars];
  return std::string(buf, AppendExact(buf, v));
}

}  // namespace roadtest::common
