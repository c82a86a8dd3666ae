#include "reports/internal/text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace roadtest::reports::internal {

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string Measured(double v, double threshold) {
  for (int d = 1; d < 6; ++d) {
    std::string s = Fixed(v, d);
    const double shown = std::strtod(s.c_str(), nullptr);
    // The printed value must fall on the same side of the threshold as v.
    if ((v < threshold) == (shown < threshold) && (v > threshold) == (shown > threshold)) return s;
  }
  return Fixed(v, 6);
}

std::string EscapeXml(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default: {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 && c != '\t' && c != '\n' && c != '\r') break;  // not allowed in XML 1.0
        out += c;
      }
    }
  }
  return out;
}

std::string CsvField(std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(s);
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

}  // namespace roadtest::reports::internal
