// Unit tests of the CSV field splitter (io/internal/text.h, SplitFields):
// its one-pass path for lines without quotes, which finds the delimiters of
// 16 bytes at a time, must give exactly the fields of a plain scan, at every
// line length around the 16-byte blocks, and hand quoted lines to the RFC
// 4180 path. Expectations are written out by hand or come from a scan of a
// few lines kept in this file (Reference).
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "evaluator/io/internal/text.h"

namespace roadtest::evaluator::io {
namespace {

using internal::SplitFields;

// The fields of a quote-free line the obvious way: cut at each delimiter,
// then strip spaces and tabs from both ends of each field.
std::vector<std::string> Reference(std::string_view line, char delim) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    const auto b = cur.find_first_not_of(" \t");
    const auto e = cur.find_last_not_of(" \t");
    out.push_back(b == std::string::npos ? "" : cur.substr(b, e - b + 1));
    cur.clear();
  };
  for (char c : line) {
    if (c == delim) {
      flush();
    } else {
      cur.push_back(c);
    }
  }
  flush();
  return out;
}

std::vector<std::string> Split(std::string_view line, char delim = ',') {
  std::vector<std::string_view> fields;
  std::vector<std::string> scratch;
  EXPECT_TRUE(SplitFields(line, delim, &fields, &scratch)) << line;
  return {fields.begin(), fields.end()};
}

using Fields = std::vector<std::string>;

TEST(SplitFields, ATrackRowSplitsIntoItsTrimmedFields) {
  // 34 bytes: two 16-byte blocks and two bytes after them.
  EXPECT_EQ(Split("0,v00000,111141.7,82288.3,206.7,6.3"),
            (Fields{"0", "v00000", "111141.7", "82288.3", "206.7", "6.3"}));
  EXPECT_EQ(Split(" a ,\tb\t,,c"), (Fields{"a", "b", "", "c"}));
  EXPECT_EQ(Split(""), (Fields{""}));
  EXPECT_EQ(Split(","), (Fields{"", ""}));
  // A delimiter as the 16th and as the 17th byte (the last of the first
  // block and the first after it).
  EXPECT_EQ(Split("aaaaaaaaaaaaaaa,b"), (Fields{"aaaaaaaaaaaaaaa", "b"}));
  EXPECT_EQ(Split("aaaaaaaaaaaaaaaa,b"), (Fields{"aaaaaaaaaaaaaaaa", "b"}));
  EXPECT_EQ(Split("1;2,3;4", ';'), (Fields{"1", "2,3", "4"}));
}

TEST(SplitFields, AQuoteAnywhereTakesTheQuotedPath) {
  // The quote in the first block, after it, as the 16th byte (index 15, the
  // last of the first block) and as the 17th (the first after it): the
  // one-pass path gives up and RFC 4180 rules apply ("" is one quote, the
  // delimiter inside quotes is text).
  EXPECT_EQ(Split(R"(1,"a,b",2)"), (Fields{"1", "a,b", "2"}));
  EXPECT_EQ(Split(R"(0123456789abcdefghij,"x ""y""",z)"),
            (Fields{"0123456789abcdefghij", R"(x "y")", "z"}));
  EXPECT_EQ(Split(R"(01234567890123,"q",r)"), (Fields{"01234567890123", "q", "r"}));
  EXPECT_EQ(Split(R"(012345678901234,"q")"), (Fields{"012345678901234", "q"}));
  std::vector<std::string_view> fields;
  std::vector<std::string> scratch;
  EXPECT_FALSE(SplitFields("0123456789abcdefghij,\"open", ',', &fields, &scratch));
}

TEST(SplitFields, RandomQuoteFreeLinesGiveThePlainScansFields) {
  // Every length from 0 to 80 bytes, 40 lines each, of digits, letters,
  // delimiters, spaces and tabs.
  std::mt19937 rng(7);
  const std::string alphabet = "0123456789.-abc,,, \t;";
  for (std::size_t len = 0; len <= 80; ++len) {
    for (int k = 0; k < 40; ++k) {
      std::string line;
      for (std::size_t i = 0; i < len; ++i) line.push_back(alphabet[rng() % alphabet.size()]);
      for (char delim : {',', ';'}) {
        ASSERT_EQ(Split(line, delim), Reference(line, delim))
            << "line '" << line << "' delim " << delim;
      }
    }
  }
}

}  // namespace
}  // namespace roadtest::evaluator::io
