// Text helpers shared by the dossier writers. Not part of the public API.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace roadtest::reports::internal {

/// "%.*f" of v.
std::string Fixed(double v, int decimals);

/// A measured value next to a threshold in a sentence: one decimal, more when
/// one decimal would hide which side of `threshold` the value is on
/// (79.96 against 80 prints "79.96", not "80.0").
std::string Measured(double v, double threshold);

/// Escapes &, <, >, " and ' for HTML text and attribute values; drops bytes
/// that are not allowed in XML 1.0 (control characters other than tab, LF, CR).
std::string EscapeXml(std::string_view s);

/// RFC 4180 quoting where needed.
std::string CsvField(std::string_view s);

}  // namespace roadtest::reports::internal
