// A record of one deduction or factor applied to a score, with the sentence
// that explains it using the measured numbers (issue: explanations).
//
// Example:
//   Penalty{"non-apparent-turn", 30.0,
//           "turned 12.0 deg to starboard at 1830 m; 30 deg is readily apparent: "
//           "non-apparent turn penalty 30.0 %"};
#pragma once

#include <cstdarg>
#include <string>
#include <vector>

namespace roadtest::evaluator {

struct Penalty {
  std::string id;  ///< stable identifier, e.g. "delayed-action" (docs/scoring.md)
  /// Percent. For deductions: points or percent of the score removed (see
  /// `why`); for factors (safety, pose): the factor applied, in percent.
  double value = 0.0;
  std::string why;  ///< one sentence with the measured numbers
};

using Penalties = std::vector<Penalty>;

/// printf-style formatting for explanation sentences.
std::string Sentence(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace roadtest::evaluator
