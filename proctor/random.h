// Seeded pseudo-random numbers that give the same values on every platform
// (scenario families, sensor noise). SplitMix64 (Steele, Lea, Flood 2014)
// with explicit integer-to-double conversion; no std:: distributions, whose
// output differs between standard libraries.
//
// Example:
//   SplitMix64 rng(42);
//   double u = rng.Uniform(0.0, 10.0);  // the same on every machine
#pragma once

#include <cmath>
#include <cstdint>

namespace roadtest::proctor {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  /// Uniform in [0, 1): the top 53 bits as an exact binary fraction.
  double Unit() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Unit(); }

  /// Standard normal (Box-Muller on Unit(); std::log/cos/sqrt are correctly
  /// rounded enough on IEEE platforms for test noise).
  double Normal() {
    const double u1 = 1.0 - Unit();  // (0, 1]
    const double u2 = Unit();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace roadtest::proctor
