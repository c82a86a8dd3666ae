// Confirms the shared vocabulary of common/: enum <-> name tables derive both
// directions from one table, numbers are formatted by their two rules
// (readable for messages, exact for data files), and SHA-256 matches the
// FIPS 180-4 test vectors.
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include "common/enum_names.h"
#include "common/error.h"
#include "common/log.h"
#include "common/number_format.h"
#include "common/sha256.h"

namespace roadtest::common {
namespace {

enum class Color { kRed, kGreen, kBlue };
constexpr EnumNames<Color, 3> kColorNames{{{
    {Color::kRed, "red"},
    {Color::kGreen, "green"},
    {Color::kBlue, "blue"},
}}};

TEST(EnumNames, NameAndFromNameAreInverses) {
  // Confirms every listed value round-trips through its name.
  for (const auto& e : kColorNames.entries()) {
    SCOPED_TRACE(e.name);
    EXPECT_EQ(kColorNames.FromName(kColorNames.Name(e.value)), e.value);
  }
  EXPECT_STREQ(kColorNames.Name(Color::kGreen), "green");
}

TEST(EnumNames, UnknownNamesAreRefusedExactly) {
  // Confirms lookup is exact: other case, padding and the empty name are refused.
  EXPECT_FALSE(kColorNames.FromName("Red"));
  EXPECT_FALSE(kColorNames.FromName("red "));
  EXPECT_FALSE(kColorNames.FromName(""));
  EXPECT_FALSE(kColorNames.FromName("purple"));
}

TEST(EnumNames, UnlistedValueIsNamedQuestionMark) {
  // Confirms a value outside the table (a cast integer) prints "?".
  EXPECT_STREQ(kColorNames.Name(static_cast<Color>(7)), "?");
}

TEST(EnumNames, ListJoinsInTableOrder) {
  // Confirms the list used in messages keeps the table's order.
  EXPECT_EQ(kColorNames.List(), "red, green, blue");
  EXPECT_EQ(kColorNames.List(" | "), "red | green | blue");
}

TEST(EnumNames, LookupsAreConstantExpressions) {
  // Confirms the tables work at compile time (no static initialisation order issue).
  static_assert(kColorNames.FromName("blue") == Color::kBlue);
  static_assert(kColorNames.Name(Color::kRed)[0] == 'r');
}

TEST(NumberFormat, FormatNumberIsReadable) {
  // Confirms messages print at most 15 significant digits and no trailing zeros.
  EXPECT_EQ(FormatNumber(3.0), "3");
  EXPECT_EQ(FormatNumber(0.2), "0.2");
  EXPECT_EQ(FormatNumber(0.1 + 0.2), "0.3");  // 0.30000000000000004 to 15 digits
  EXPECT_EQ(FormatNumber(1852.0), "1852");
  EXPECT_EQ(FormatNumber(std::nan("")), "nan");
}

TEST(NumberFormat, FormatExactRoundTrips) {
  // Confirms data files get the shortest text that parses back to the same double.
  EXPECT_EQ(FormatExact(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatExact(12.0), "12");
  EXPECT_EQ(FormatExact(-0.5), "-0.5");
  EXPECT_EQ(FormatExact(1e-7), "1e-07");
  for (double v : {0.1, 1.0 / 3.0, 2.0 / 3.0 * 1e6, -3.6739403974420595e-14, 5556.0,
                   std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min()}) {
    const std::string text = FormatExact(v);
    SCOPED_TRACE(text);
    double back = 0.0;  // from_chars: strtod reports ERANGE for subnormals
    std::from_chars(text.data(), text.data() + text.size(), back);
    EXPECT_EQ(back, v);
    EXPECT_LE(FormatExact(v).size(), kMaxExactChars);
  }
}

TEST(NumberFormat, AppendFixedIsPrintfsFixed) {
  // Confirms AppendFixed writes exactly printf's "%.*f" for 0-8 decimals: by hand for ties
  // (exact binary halves round to even, 2.675 is below its half), signs and zeros, then for
  // random values of every magnitude, values one ulp around ties, and huge values.
  auto fixed = [](double v, int d) {
    char buf[400];
    char* end = roadtest::common::AppendFixed(buf, buf + sizeof buf, v, d);
    return end ? std::string(buf, end) : std::string("(no room)");
  };
  auto printf_fixed = [](double v, int d) {
    char buf[400];
    std::snprintf(buf, sizeof buf, "%.*f", d, v);
    return std::string(buf);
  };
  EXPECT_EQ(fixed(0.125, 2), "0.12");  // exact tie: to even
  EXPECT_EQ(fixed(0.375, 2), "0.38");  // exact tie: to even
  EXPECT_EQ(fixed(2.675, 2), "2.67");  // 2.67499999999999982236431605997495353221893310546875
  EXPECT_EQ(fixed(2.5, 0), "2");       // tie to even
  EXPECT_EQ(fixed(-0.04, 1), "-0.0");  // a negative value keeps its sign
  EXPECT_EQ(fixed(-0.0, 2), "-0.00");
  EXPECT_EQ(fixed(0.05, 2), "0.05");  // leading zeros of the fraction
  EXPECT_EQ(fixed(1852.0, 0), "1852");
  EXPECT_EQ(fixed(99.96, 1), "100.0");  // the carry into a new digit
  EXPECT_EQ(fixed(12.3456, 3), "12.346");
  char tiny[3];
  EXPECT_EQ(roadtest::common::AppendFixed(tiny, tiny + sizeof tiny, 123.4, 1), nullptr);

  std::mt19937_64 rng(20261225);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int mismatches = 0;
  for (int i = 0; i < 300000 && mismatches < 10; ++i) {
    const int d = static_cast<int>(rng() % 9);
    // Magnitudes 1e-6 .. 1e14: both sides of the 2^40 limit once scaled.
    double v = std::pow(10.0, -6.0 + 20.0 * unit(rng)) * (rng() % 2 ? 1 : -1);
    if (i % 3 == 0) {  // a tie at d decimals, or one ulp beside it
      const double tie = (std::floor(v * std::pow(10.0, d)) + 0.5) / std::pow(10.0, d);
      v = i % 2 ? tie : std::nextafter(tie, (rng() % 2) ? 1e300 : -1e300);
    }
    if (fixed(v, d) != printf_fixed(v, d)) {
      ++mismatches;
      ADD_FAILURE() << std::hexfloat << v << " at " << d << ": " << fixed(v, d) << " vs "
                    << printf_fixed(v, d);
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(fixed(1e300, 1), printf_fixed(1e300, 1));  // through std::to_chars
  EXPECT_EQ(fixed(std::numeric_limits<double>::infinity(), 1),
            printf_fixed(std::numeric_limits<double>::infinity(), 1));
}

TEST(Sha256, KnownVectors) {
  // Confirms the FIPS 180-4 examples: "" and "abc".
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex(std::string("a\0b", 3)).size(), 64u);  // bytes, not a C string
  EXPECT_NE(Sha256Hex(std::string("a\0b", 3)), Sha256Hex("a"));
}

std::string ReadAll(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(Log, FileLinesCarryComponentSessionScenarioAndLevel) {
  // Confirms every line names its level, component, session and scenario,
  // that lines below the level are dropped, and that the file is appended to.
  const std::string path =
      ::testing::TempDir() + "/rt-log-" + std::to_string(::getpid()) + "/p.log";
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
  SetUpLogging({.component = "proctor", .level = "info", .file = path, .session = "s1"});
  spdlog::debug("not shown");
  spdlog::info("between scenarios");
  SetLogScenario("head-on-0");
  spdlog::warn("vessel {} missed tick {}", "vut", 12);
  SetLogScenario("");
  FlushLogs();
  const std::string text = ReadAll(path);
  EXPECT_EQ(text.find("not shown"), std::string::npos) << text;
  EXPECT_NE(text.find("] [info] [proctor session=s1] between scenarios\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("] [warning] [proctor session=s1 scenario=head-on-0] vessel vut missed tick "
                      "12\n"),
            std::string::npos)
      << text;
  // A second set-up appends (a restarted process keeps the earlier lines).
  SetUpLogging({.component = "proctor", .level = "warn", .file = path, .session = "s1"});
  spdlog::info("dropped at warn");
  spdlog::error("kept");
  FlushLogs();
  const std::string again = ReadAll(path);
  EXPECT_EQ(again.rfind(text, 0), 0u);
  EXPECT_EQ(again.find("dropped at warn"), std::string::npos);
  EXPECT_NE(again.find("] [error] [proctor session=s1] kept\n"), std::string::npos) << again;
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

TEST(Log, UnknownLevelAndUnwritableFileAreErrors) {
  // Confirms the two set-up errors name the value and the file.
  try {
    SetUpLogging({.component = "x", .level = "verbose"});
    FAIL() << "no error for level 'verbose'";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "[roadtest.usage.408] --log-level verbose must be one of trace, debug, info, "
                 "warn, error, off");
  }
  try {
    SetUpLogging({.component = "x", .file = "/proc/roadtest-no-such/x.log"});
    FAIL() << "no error for an unwritable log file";
  } catch (const Error& e) {
    EXPECT_EQ(e.id(), "roadtest.output.302");
    EXPECT_EQ(std::string(e.what()).find("/proc/roadtest-no-such/x.log: cannot write the log file"),
              std::string("[roadtest.output.302] ").size())
        << e.what();
  }
}

}  // namespace
}  // namespace roadtest::common
