// roadtest's error contract (nlohmann/json style): every error thrown at a
// loading or validation boundary carries a stable id "roadtest.<area>.<n>"
// documented in docs/errors.md, and a message that names the object, the
// field and the offending value.
//
// Example:
//   throw common::Error("config.103", "ranges_m.minimum = 2000 must be < ranges_m.preferred =
//   1852");
//   // what(): "[roadtest.config.103] ranges_m.minimum = 2000 must be < ..."
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace roadtest::common {

class Error : public std::runtime_error {
 public:
  /// `id` without the "roadtest." prefix, e.g. "config.101".
  Error(const std::string& id, const std::string& message)
      : std::runtime_error("[roadtest." + id + "] " + message), id_("roadtest." + id) {}
  const std::string& id() const { return id_; }

 private:
  std::string id_;
};

/// 1-based line and column of the byte *before* `byte` in `text` (the
/// position nlohmann::json::parse_error::byte points just past), so that
/// messages about JSON files can say FILE:LINE:COLUMN.
struct TextPosition {
  std::size_t line = 1, column = 1;
};
inline TextPosition PositionBefore(const std::string& text, std::size_t byte) {
  TextPosition p;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

}  // namespace roadtest::common
