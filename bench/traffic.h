// Deterministic synthetic dense traffic for benchmarks (bench/) and the
// roadtest-gen-traffic tool: N vessels moving in a square sized so that the
// density is fixed, emitted one tick (1 s) at a time as track CSV rows.
//
// Same options -> the same bytes on every platform: the random numbers come
// from our own xoshiro256** seeded by SplitMix64 (no std:: distributions),
// sin/cos are our own polynomials (no libm), and every output value is
// quantised to fixed point (x, y 0.1 m; heading 0.1 deg; speed 0.01 m/s)
// before it is printed or handed out.
//
// Motion model. Each vessel starts at a uniformly random point of the square
// of side sqrt(vessels / density), with a uniformly random heading and a
// speed uniform in [4, 10] m/s that it keeps. Every 60-600 s (uniform) it
// turns 30-60 deg (uniform) to port or starboard at 2 deg/s. It bounces off
// the square's edges (mirror reflection of position and heading), so the
// traffic stays uniform and the density stays fixed; tracks stay continuous
// (no wrap-around jumps the evaluator would read as a teleport).
//
// Density. The default 0.04 vessels/km^2 gives each vessel on average
// 0.04 * pi * 5.556^2 = 3.9 neighbours within the ship preset's
// R_detect = 5556 m, i.e. a few simultaneous encounters per vessel.
//
// Example:
//   TrafficGenerator gen({.vessels = 1000, .rows = 1'000'000});
//   TrafficRow row;
//   while (gen.Next(&row)) Use(gen.id(row.vessel), row.t_s, row.x_m(), ...);
//
//   WriteTrafficCsv({.vessels = 100, .rows = 60'000, .seed = 7}, stdout);
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace roadtest::bench {

/// Options of the generator. Preconditions (checked by TrafficGenerator):
/// vessels >= 1, rows >= vessels, density_per_km2 > 0.
struct TrafficOptions {
  std::int64_t vessels = 1000;  ///< number of vessels
  std::int64_t rows =
      1'000'000;  ///< total rows; ticks = ceil(rows / vessels), the last may be partial
  double density_per_km2 = 0.04;  ///< vessels per km^2 (sets the square's side)
  std::uint64_t seed = 1;         ///< PRNG seed
};

/// One row, fixed point exactly as printed.
struct TrafficRow {
  std::int64_t t_s = 0;           ///< tick, s (starts at 0)
  std::int32_t vessel = 0;        ///< vessel index in [0, vessels)
  std::int64_t x_dm = 0;          ///< east, 0.1 m
  std::int64_t y_dm = 0;          ///< north, 0.1 m
  std::int32_t heading_ddeg = 0;  ///< degrees true x 10, [0, 3600)
  std::int32_t speed_cmps = 0;    ///< m/s x 100
  double x_m() const { return static_cast<double>(x_dm) / 10.0; }
  double y_m() const { return static_cast<double>(y_dm) / 10.0; }
  double heading_deg() const { return heading_ddeg / 10.0; }
  double speed_mps() const { return speed_cmps / 100.0; }
};

/// xoshiro256** (Blackman & Vigna 2018) seeded through SplitMix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t NextU64();
  /// Uniform in [0, 1) with 53 random bits.
  double Uniform();
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

 private:
  std::uint64_t s_[4];
};

/// sin/cos of an angle in degrees, from +, *, / only (bit-identical across
/// platforms with IEEE doubles and no FMA contraction). |error| < 1e-15.
double SinDeg(double deg);
double CosDeg(double deg);

class TrafficGenerator {
 public:
  /// Throws std::invalid_argument naming the option and value when a
  /// precondition of TrafficOptions is violated.
  explicit TrafficGenerator(const TrafficOptions& options);

  /// The next row in (time, vessel) order; false after options.rows rows.
  bool Next(TrafficRow* row);

  /// Vessel id as written in the CSV: "v" + zero-padded index, at least 5
  /// digits, so the id order equals the index order.
  const std::string& id(std::int32_t vessel) const {
    return ids_[static_cast<std::size_t>(vessel)];
  }

  /// Side of the square, m.
  double side_m() const { return side_m_; }
  std::int64_t ticks() const { return ticks_; }

 private:
  struct Vessel {
    double x_m, y_m, heading_deg, target_deg, speed_mps;
    double next_turn_s;
  };
  void Step(std::int64_t t_s);

  TrafficOptions options_;
  Rng rng_;
  double side_m_;
  std::int64_t ticks_;
  std::vector<Vessel> vessels_;
  std::vector<std::string> ids_;
  std::int64_t emitted_ = 0;
};

/// Writes the whole CSV (header `time,id,x,y,heading,speed`, rows sorted by
/// time then id) to `out`. Returns false on a write error.
bool WriteTrafficCsv(const TrafficOptions& options, std::FILE* out);

}  // namespace roadtest::bench
