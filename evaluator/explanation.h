// A record of one deduction or factor applied to a score, with the sentence
// that explains it using the measured numbers (issue: explanations).
//
// Example:
//   Penalty{"non-apparent-turn", 30.0,
//           "turned 12.0 deg to starboard at 1830 m; 30 deg is readily apparent: "
//           "non-apparent turn penalty 30.0 %"};
#pragma once

#include <algorithm>
#include <cstdarg>
#include <string>
#include <utility>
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

/// A running compliance score from R^max = 100 with its explanation list:
/// every factor and deduction is recorded as a Penalty (rules.cc, conduct.cc).
class RunningScore {
 public:
  explicit RunningScore(Penalties* out) : out_(out) {}
  double value() const { return r_; }
  /// R <- R * (1 - p), p clamped to [0, 1]; recorded as p in percent.
  void Factor(const char* id, double p, std::string why) {
    p = std::clamp(p, 0.0, 1.0);
    r_ *= 1.0 - p;
    out_->push_back({id, 100.0 * p, std::move(why)});
  }
  /// R <- R - points (Alg. 10, 11 are subtractive), floored at 0.
  void Deduct(const char* id, double points, std::string why) {
    r_ = std::max(0.0, r_ - points);
    out_->push_back({id, points, std::move(why)});
  }
  /// An explanation with no effect on the score.
  void Note(const char* id, std::string why) { out_->push_back({id, 0.0, std::move(why)}); }

 private:
  double r_ = 100.0;  // R^max
  Penalties* out_;
};

/// printf-style formatting for explanation sentences.
std::string Sentence(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace roadtest::evaluator
