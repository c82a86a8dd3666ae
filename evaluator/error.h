// roadtest's error contract (nlohmann/json style): every error thrown at a
// loading or validation boundary carries a stable id "roadtest.<area>.<n>"
// documented in docs/errors.md, and a message that names the object, the
// field and the offending value.
//
// Example:
//   throw Error("config.103", "ranges_m.minimum = 2000 must be < ranges_m.preferred = 1852");
//   // what(): "[roadtest.config.103] ranges_m.minimum = 2000 must be < ..."
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace roadtest {

class Error : public std::runtime_error {
 public:
  /// `id` without the "roadtest." prefix, e.g. "config.101".
  Error(const std::string& id, const std::string& message)
      : std::runtime_error("[roadtest." + id + "] " + message), id_("roadtest." + id) {}
  const std::string& id() const { return id_; }

 private:
  std::string id_;
};

/// Formats a double the way error messages and reports print it: shortest
/// round-trip form ("3", "0.2", "nan").
inline std::string FormatNumber(double v) {
  std::ostringstream os;
  os.precision(15);
  os << v;
  return os.str();
}

}  // namespace roadtest
