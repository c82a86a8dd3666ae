// Confirms the shared vocabulary of common/: enum <-> name tables derive both
// directions from one table, numbers are formatted by their two rules
// (readable for messages, exact for data files), and SHA-256 matches the
// FIPS 180-4 test vectors.
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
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
