#include "bench/traffic.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "common/error.h"
#include "common/number_format.h"
#include "evaluator/io/track_csv_writer.h"

namespace roadtest::bench {
namespace {

std::uint64_t SplitMix64(std::uint64_t* x) {
  std::uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

constexpr double kPi = 3.14159265358979323846;
constexpr double kTurnRateDps = 2.0;

// Taylor series on |x| <= pi/4 (rad), Horner from the highest term; the
// first omitted term is < 5e-17. Coefficients are (-1)^k / (2k+1)! and
// (-1)^k / (2k)!, folded exactly at compile time.
constexpr double kSin[] = {1.0,
                           -1.0 / 6.0,
                           1.0 / 120.0,
                           -1.0 / 5040.0,
                           1.0 / 362880.0,
                           -1.0 / 39916800.0,
                           1.0 / 6227020800.0,
                           -1.0 / 1307674368000.0};
constexpr double kCos[] = {1.0,
                           -1.0 / 2.0,
                           1.0 / 24.0,
                           -1.0 / 720.0,
                           1.0 / 40320.0,
                           -1.0 / 3628800.0,
                           1.0 / 479001600.0,
                           -1.0 / 87178291200.0,
                           1.0 / 20922789888000.0};

template <std::size_t N>
double Horner(const double (&c)[N], double x2) {
  double acc = c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) acc = c[k] + x2 * acc;
  return acc;
}
double SinPoly(double x) { return x * Horner(kSin, x * x); }
double CosPoly(double x) { return Horner(kCos, x * x); }

// Degrees -> [0, 360). floor and division are exact or correctly rounded.
double Wrap360(double deg) { return deg - 360.0 * std::floor(deg / 360.0); }

}  // namespace

Rng::Rng(std::uint64_t seed) {
  for (auto& s : s_) s = SplitMix64(&seed);
}

std::uint64_t Rng::NextU64() {
  const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = Rotl(s_[3], 45);
  return result;
}

double Rng::Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

double SinDeg(double deg) {
  const double d = Wrap360(deg);
  const auto q = static_cast<int>(std::floor(d / 90.0 + 0.5));  // nearest quadrant, 0..4
  const double x = (d - 90.0 * q) * (kPi / 180.0);              // |x| <= pi/4
  switch (q % 4) {
    case 0:
      return SinPoly(x);
    case 1:
      return CosPoly(x);
    case 2:
      return -SinPoly(x);
    default:
      return -CosPoly(x);
  }
}

double CosDeg(double deg) { return SinDeg(deg + 90.0); }

TrafficGenerator::TrafficGenerator(const TrafficOptions& options)
    : options_(options), rng_(options.seed) {
  if (options.vessels < 1 || options.vessels > 10'000'000)
    throw std::invalid_argument("--vessels " + std::to_string(options.vessels) +
                                " must be in [1, 10000000]");
  if (options.rows < options.vessels)
    throw std::invalid_argument("--rows " + std::to_string(options.rows) +
                                " must be >= --vessels " + std::to_string(options.vessels));
  if (!(options.density_per_km2 > 0.0) || !std::isfinite(options.density_per_km2))
    throw std::invalid_argument("--density " + common::FormatExact(options.density_per_km2) +
                                " must be > 0 vessels/km^2");
  side_m_ = std::sqrt(static_cast<double>(options.vessels) / options.density_per_km2) * 1000.0;
  ticks_ = (options.rows + options.vessels - 1) / options.vessels;
  int width = 5;
  for (std::int64_t n = options.vessels - 1; n >= 100000; n /= 10) ++width;
  vessels_.resize(static_cast<std::size_t>(options.vessels));
  ids_.resize(vessels_.size());
  for (std::size_t i = 0; i < vessels_.size(); ++i) {
    std::string digits = std::to_string(i);
    ids_[i] =
        "v" +
        std::string(static_cast<std::size_t>(width) - std::min<std::size_t>(digits.size(), width),
                    '0') +
        digits;
    Vessel& v = vessels_[i];
    v.x_m = rng_.Uniform(0.0, side_m_);
    v.y_m = rng_.Uniform(0.0, side_m_);
    v.heading_deg = v.target_deg = rng_.Uniform(0.0, 360.0);
    v.speed_mps = rng_.Uniform(4.0, 10.0);
    v.next_turn_s = std::floor(rng_.Uniform(60.0, 600.0));
  }
}

void TrafficGenerator::Step(std::int64_t t_s) {
  const double t = static_cast<double>(t_s);
  for (Vessel& v : vessels_) {
    if (t >= v.next_turn_s) {
      const double turn = rng_.Uniform(30.0, 60.0);
      v.target_deg = v.heading_deg + (rng_.NextU64() >> 63 ? turn : -turn);
      v.next_turn_s = t + std::floor(rng_.Uniform(60.0, 600.0));
    }
    const double diff = v.target_deg - v.heading_deg;
    v.heading_deg += diff > kTurnRateDps    ? kTurnRateDps
                     : diff < -kTurnRateDps ? -kTurnRateDps
                                            : diff;
    v.x_m += v.speed_mps * SinDeg(v.heading_deg);
    v.y_m += v.speed_mps * CosDeg(v.heading_deg);
    // Mirror at the edges: east component flips (h -> -h), north flips (h -> 180 - h).
    if (v.x_m < 0.0 || v.x_m > side_m_) {
      v.x_m = v.x_m < 0.0 ? -v.x_m : 2.0 * side_m_ - v.x_m;
      v.heading_deg = -v.heading_deg;
      v.target_deg = -v.target_deg;
    }
    if (v.y_m < 0.0 || v.y_m > side_m_) {
      v.y_m = v.y_m < 0.0 ? -v.y_m : 2.0 * side_m_ - v.y_m;
      v.heading_deg = 180.0 - v.heading_deg;
      v.target_deg = 180.0 - v.target_deg;
    }
    const double turns = std::floor(v.heading_deg / 360.0);
    v.heading_deg -= 360.0 * turns;
    v.target_deg -= 360.0 * turns;
  }
}

bool TrafficGenerator::Next(TrafficRow* row) {
  if (emitted_ >= options_.rows) return false;
  const std::int64_t t = emitted_ / options_.vessels;
  const auto i = static_cast<std::int32_t>(emitted_ % options_.vessels);
  if (i == 0 && t > 0) Step(t);
  ++emitted_;
  const Vessel& v = vessels_[static_cast<std::size_t>(i)];
  row->t_s = t;
  row->vessel = i;
  row->x_dm = std::llround(v.x_m * 10.0);
  row->y_dm = std::llround(v.y_m * 10.0);
  row->heading_ddeg = static_cast<std::int32_t>(std::llround(Wrap360(v.heading_deg) * 10.0));
  if (row->heading_ddeg >= 3600) row->heading_ddeg -= 3600;
  row->speed_cmps = static_cast<std::int32_t>(std::llround(v.speed_mps * 100.0));
  return true;
}

bool WriteTrafficCsv(const TrafficOptions& options, std::FILE* out) {
  TrafficGenerator gen(options);
  // The project's one track CSV writer: every value is the shortest decimal
  // of the row's fixed-point value (0.1 m, 0.1 deg, 0.01 m/s), e.g. "123.4".
  evaluator::io::TrackCsvWriter csv(out, "traffic", evaluator::io::TrackCsvWriter::Columns::kCore);
  TrafficRow row;
  try {
    while (gen.Next(&row)) {
      evaluator::State s;
      s.t_s = static_cast<double>(row.t_s);
      s.pos_m = {row.x_m(), row.y_m()};
      s.heading_deg = row.heading_deg();
      s.speed_mps = row.speed_mps();
      csv.Row(gen.id(row.vessel), s);
    }
    csv.Close();
  } catch (const common::Error&) {
    return false;
  }
  return true;
}

}  // namespace roadtest::bench
