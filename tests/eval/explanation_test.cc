// Sentence (explanation.h): the explanations' own formatter must write
// exactly what printf writes, for the conversions it handles (%%, %s, %d,
// %zu, %.0f to %.6f) and through vsnprintf for the rest, with printf's
// limit of 511 characters.
#include "evaluator/explanation.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace roadtest::evaluator {
namespace {

TEST(Sentence, WritesWhatPrintfWrites) {
  EXPECT_EQ(Sentence("turned %.1f deg to %s at %.0f m", 12.04, "starboard", 1830.5),
            "turned 12.0 deg to starboard at 1830 m");  // 1830.5: a tie, to even
  EXPECT_EQ(Sentence("slowed (%.0f %%) over %zu turns, %d vessels", 49.5, std::size_t{3}, -2),
            "slowed (50 %) over 3 turns, -2 vessels");  // 49.5: a tie, to even
  EXPECT_EQ(Sentence("x %.3f, %.2f, %.6f", 1.0 - 0.3, -0.004, 0.1), "x 0.700, -0.00, 0.100000");
  // Conversions it leaves to vsnprintf.
  EXPECT_EQ(Sentence("%.17g", 0.1), "0.10000000000000001");
  EXPECT_EQ(Sentence("\\x%02x", 7u), "\\x07");
  EXPECT_EQ(Sentence("%5.1f|%e", 2.25, 1.5), "  2.2|1.500000e+00");
  // printf's 511 characters at most.
  const std::string long_text(600, 'a');
  EXPECT_EQ(Sentence("%s tail", long_text.c_str()), std::string(511, 'a'));
  EXPECT_EQ(Sentence("%s %.1f", long_text.c_str(), 1.0).size(), 511u);
}

TEST(Sentence, RandomNumbersMatchSnprintf) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-7.0, 16.0);
  int mismatches = 0;
  for (int i = 0; i < 100000 && mismatches < 10; ++i) {
    const double v = std::pow(10.0, exponent(rng)) * (rng() % 2 ? 1.0 : -1.0);
    const auto n = static_cast<int>(rng() % 1000) - 500;
    const auto z = static_cast<std::size_t>(rng());
    char want[512];
    std::snprintf(want, sizeof want, "a %.0f b %.1f c %.2f d %.3f e %.6f f %d g %zu %%", v, v, v, v,
                  v, n, z);
    const std::string got =
        Sentence("a %.0f b %.1f c %.2f d %.3f e %.6f f %d g %zu %%", v, v, v, v, v, n, z);
    if (got != want) {
      ++mismatches;
      ADD_FAILURE() << got << "\n" << want;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(Sentence("%.1f %.1f", std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::quiet_NaN()),
            "inf -nan");
}

}  // namespace
}  // namespace roadtest::evaluator
