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
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <system_error>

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

/// Writes `v` with `decimals` digits after the point, exactly as
/// printf("%.*f", decimals, v) and std::to_chars(fixed, decimals) write it
/// (correctly rounded; "-0.0" for a negative value that rounds to zero),
/// at [out, end) and returns the end, or nullptr when it does not fit.
/// Reports write millions of such numbers: with 0-6 decimals and below
/// 2^40 once scaled, a value that is not within 2^-12 of a tie is rounded
/// as an integer (the scaled double is within 2^-13 of the exact product,
/// so it rounds to the same integer); anything else goes to std::to_chars.
inline char* AppendFixed(char* out, char* end, double v, int decimals) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6};
  if (decimals >= 0 && decimals <= 6 && std::isfinite(v)) {
    const double scaled = std::fabs(v) * kPow10[decimals];
    const double whole = std::floor(scaled);
    const double frac = scaled - whole;  // exact below 2^52
    if (scaled < 0x1p40 && std::fabs(frac - 0.5) > 0x1p-12) {
      auto n = static_cast<std::uint64_t>(whole) + (frac > 0.5 ? 1 : 0);
      char digits[24];  // least significant first; at least decimals + 1 of them
      int k = 0;
      do {
        digits[k++] = static_cast<char>('0' + n % 10);
        n /= 10;
      } while (n != 0);
      while (k <= decimals) digits[k++] = '0';
      const bool negative = std::signbit(v);
      if (end - out < (negative ? 1 : 0) + k + (decimals > 0 ? 1 : 0)) return nullptr;
      if (negative) *out++ = '-';
      for (int i = k - 1; i >= 0; --i) {
        *out++ = digits[i];
        if (i == decimals && decimals > 0) *out++ = '.';
      }
      return out;
    }
  }
  const auto r = std::to_chars(out, end, v, std::chars_format::fixed, decimals);
  return r.ec == std::errc() ? r.ptr : nullptr;
}

/// The shortest decimal text that parses back to exactly `v`.
inline std::string FormatExact(double v) {
  char buf[kMaxExactChars];
  return std::string(buf, AppendExact(buf, v));
}

}  // namespace roadtest::common
