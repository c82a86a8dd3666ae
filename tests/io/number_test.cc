// Unit tests of the strict number parser (io/internal/text.h): the fast path
// for plain decimals must give exactly std::from_chars's double, and every
// other input keeps its old status. Also TrackCsvReader's vessel indices,
// which rely on a guess of the next row's vessel that must never be wrong.
// Every expectation is computed by hand; the arithmetic is in the comment.
#include <unistd.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "evaluator/io/internal/text.h"
#include "evaluator/io/readers.h"

namespace roadtest::evaluator::io {
namespace {

using internal::NumberStatus;
using internal::ParseNumber;

// ParseNumber's value for a text it must accept.
double Parsed(std::string_view s) {
  double v = -12345.0;
  EXPECT_EQ(ParseNumber(s, &v), NumberStatus::kOk) << "'" << s << "'";
  return v;
}

// std::from_chars's value for the whole of `s` (no leading '+': from_chars has none).
double FromChars(std::string_view s) {
  double v = -12345.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(ec, std::errc()) << "'" << s << "'";
  EXPECT_EQ(ptr, s.data() + s.size()) << "'" << s << "'";
  return v;
}

std::uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }

TEST(ParseNumber, PlainDecimals) {
  // Confirms plain decimals give the double the literal denotes (correctly rounded).
  EXPECT_EQ(Parsed("0.1"), 0.1);
  EXPECT_EQ(Parsed("0"), 0.0);
  EXPECT_EQ(Parsed("42"), 42.0);
  EXPECT_EQ(Parsed("-17.5"), -17.5);
  EXPECT_EQ(Parsed(".5"), 0.5);
  EXPECT_EQ(Parsed("-.5"), -0.5);
  EXPECT_EQ(Parsed("5."), 5.0);
  EXPECT_EQ(Parsed("+7.25"), 7.25);
  EXPECT_EQ(Parsed("007.50"), 7.5);
  EXPECT_EQ(Parsed("123.456"), 123.456);
  // 15 digits: the largest the fast path takes.
  EXPECT_EQ(Parsed("999999999999999"), 999999999999999.0);
  EXPECT_EQ(Parsed("0.00000000000001"), 1e-14);  // 15 digits, 14 after the point
  EXPECT_EQ(Parsed("-1.23456789012345"), -1.23456789012345);
}

TEST(ParseNumber, NegativeZeroKeepsItsSign) {
  // Confirms "-0" and "-0.000" are -0.0 (sign bit set), as std::from_chars gives.
  for (const char* s : {"-0", "-0.0", "-0.000", "-.0", "-0."}) {
    SCOPED_TRACE(s);
    const double v = Parsed(s);
    EXPECT_EQ(v, 0.0);
    EXPECT_TRUE(std::signbit(v));
  }
  EXPECT_FALSE(std::signbit(Parsed("0.0")));
  EXPECT_FALSE(std::signbit(Parsed("+0")));
}

TEST(ParseNumber, FallbackInputs) {
  // Confirms inputs the fast path declines go to std::from_chars with the same result.
  EXPECT_EQ(Parsed("1e5"), 100000.0);
  EXPECT_EQ(Parsed("1.5E-3"), 0.0015);
  EXPECT_EQ(Parsed("-2.5e+2"), -250.0);
  // 16 digits: over the fast path's limit.
  EXPECT_EQ(Bits(Parsed("123456789012345.6")), Bits(FromChars("123456789012345.6")));
  EXPECT_EQ(Parsed("123456789012345.6"), 123456789012345.6);
  // 2^53 + 1 = 9007199254740993 is not a double: ties to even, 2^53 = 9007199254740992.
  EXPECT_EQ(Parsed("9007199254740993"), 9007199254740992.0);
  EXPECT_EQ(Parsed("0.000000000000001"), 1e-15);  // 16 digits with the leading 0
}

TEST(ParseNumber, Errors) {
  // Confirms empty and malformed text get the right status.
  double v = 0.0;
  EXPECT_EQ(ParseNumber("", &v), NumberStatus::kEmpty);
  for (const char* s : {".", "-", "+", "-.", "+.", "1.2.3", "12a", "a12", "1..2", " 1", "1 ", "--5",
                        "++5", "-+5", "+-5", "0x10", "1e", "e5", "1,5"}) {
    SCOPED_TRACE(s);
    EXPECT_EQ(ParseNumber(s, &v), NumberStatus::kNotNumber);
  }
}

TEST(ParseNumber, NonFiniteValues) {
  // Confirms NaN, infinities and overflow are kNotFinite (as text.cc documents).
  double v = 0.0;
  for (const char* s :
       {"inf", "-inf", "+inf", "INF", "infinity", "nan", "-nan", "NaN", "1e999", "-1e400"}) {
    SCOPED_TRACE(s);
    EXPECT_EQ(ParseNumber(s, &v), NumberStatus::kNotFinite);
  }
}

TEST(ParseNumber, RandomDecimalsAreBitIdenticalToFromChars) {
  // Confirms 200000 random plain decimals (1-17 digits, '.' anywhere or absent, sign none,
  // '-' or '+') parse to exactly std::from_chars's double: the fast path (<= 15 digits)
  // and the fallback (16, 17 digits) both.
  std::mt19937_64 rng(0x5eed2024u);
  auto below = [&rng](int n) { return static_cast<int>(rng() % static_cast<std::uint64_t>(n)); };
  int fast = 0, fallback = 0, mismatches = 0;
  std::string s;
  for (int iter = 0; iter < 200000; ++iter) {
    const int digits = 1 + below(17);
    const int dot = below(digits + 2) - 1;  // -1: no '.', else '.' before digit `dot`
    const int sign = below(3);              // 0 none, 1 '-', 2 '+'
    const bool extremes = below(4) == 0;    // only 0 and 9: long carries, zero runs
    s.clear();
    if (sign == 1) s += '-';
    if (sign == 2) s += '+';
    for (int d = 0; d < digits; ++d) {
      if (d == dot) s += '.';
      const int digit = extremes ? (below(2) == 0 ? 0 : 9) : below(10);
      s += static_cast<char>('0' + digit);
    }
    if (dot == digits) s += '.';
    (digits <= 15 ? fast : fallback) += 1;

    double got = -1.0;
    const NumberStatus st = ParseNumber(s, &got);
    const std::string_view plain = sign == 2 ? std::string_view(s).substr(1) : std::string_view(s);
    double want = -2.0;
    const auto [ptr, ec] = std::from_chars(plain.data(), plain.data() + plain.size(), want);
    const bool same = st == NumberStatus::kOk && ec == std::errc() &&
                      ptr == plain.data() + plain.size() && Bits(got) == Bits(want);
    if (!same && ++mismatches <= 10) {
      ADD_FAILURE() << "'" << s << "': ParseNumber " << static_cast<int>(st) << " " << std::hexfloat
                    << got << ", from_chars " << want;
    }
  }
  EXPECT_EQ(mismatches, 0);
  // Both paths were exercised: digits uniform in 1..17, so about 15/17 and 2/17.
  EXPECT_GT(fast, 150000);
  EXPECT_GT(fallback, 15000);
}

// A fresh directory under the system temp dir, removed with everything in it.
class ScratchDir {
 public:
  ScratchDir() {
    const auto base = std::filesystem::temp_directory_path();
    std::random_device rd;
    for (;;) {
      path_ = base /
              ("roadtest_number_test_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
      if (std::filesystem::create_directory(path_)) break;  // false: exists, try another name
    }
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string File(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

 private:
  std::filesystem::path path_;
};

TEST(TrackCsvReader, VesselIndexFollowsFirstAppearanceWhateverTheRowOrder) {
  // Confirms every row names the right vessel and index while the row order repeats, changes,
  // repeats one vessel, and brings new vessels (the reader's next-vessel guess is wrong then).
  // Indices by first row: a1 0, a2 1, a3 2, b 3, a10 4.
  struct Expected {
    int t_s;
    std::string id;
    std::size_t index;
  };
  const std::vector<Expected> rows = {
      {0, "a1", 0}, {0, "a2", 1},  {0, "a3", 2},   // first order
      {1, "a1", 0}, {1, "a2", 1},  {1, "a3", 2},   // same order
      {2, "a1", 0}, {2, "a2", 1},  {2, "a3", 2},   // same order
      {3, "a2", 1}, {3, "a1", 0},  {3, "a3", 2},   // changed order
      {4, "a2", 1}, {4, "a1", 0},  {4, "a3", 2},   // the new order again
      {5, "a3", 2}, {5, "b", 3},   {5, "a1", 0},   // new vessel b after a3
      {5, "a1", 0}, {5, "a2", 1},                  // a1 twice in a row
      {6, "a3", 2}, {6, "b", 3},   {6, "a10", 4},  // a3 b again, then new a10 (prefix a1)
      {6, "a1", 0}, {7, "a2", 1},  {7, "a1", 0},   // short cycles
      {7, "a2", 1}, {7, "a10", 4}, {7, "b", 3},   {7, "a3", 2},
  };
  std::string csv = "time,id,x,y,heading,speed\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    // x = row number: identifies the row in the check below.
    csv += std::to_string(rows[i].t_s) + "," + rows[i].id + "," + std::to_string(i) + ",0,90,1\n";
  }
  const ScratchDir dir;
  TrackCsvReader reader(dir.File("order.csv", csv));
  Row row;
  std::size_t n = 0;
  while (reader.Next(&row)) {
    ASSERT_LT(n, rows.size());
    SCOPED_TRACE("row " + std::to_string(n) + " (" + rows[n].id + ")");
    ASSERT_NE(row.info, nullptr);
    EXPECT_EQ(row.info->id, rows[n].id);
    EXPECT_EQ(row.vessel_id, rows[n].id);
    EXPECT_EQ(row.vessel_index, rows[n].index);
    EXPECT_EQ(row.info, &reader.vessels().at(rows[n].id));
    EXPECT_EQ(row.state.t_s, static_cast<double>(rows[n].t_s));
    EXPECT_EQ(row.state.pos_m.x(), static_cast<double>(n));
    EXPECT_EQ(row.line, n + 2);  // line 1 is the header
    ++n;
  }
  EXPECT_EQ(n, rows.size());
  EXPECT_EQ(reader.vessels().size(), 5u);
  EXPECT_EQ(reader.vessel_index("a1"), 0u);
  EXPECT_EQ(reader.vessel_index("a2"), 1u);
  EXPECT_EQ(reader.vessel_index("a3"), 2u);
  EXPECT_EQ(reader.vessel_index("b"), 3u);
  EXPECT_EQ(reader.vessel_index("a10"), 4u);
  EXPECT_THROW(reader.vessel_index("nope"), std::out_of_range);
  EXPECT_THROW(reader.vessel_index("a"), std::out_of_range);  // a prefix of known ids
}

}  // namespace
}  // namespace roadtest::evaluator::io
