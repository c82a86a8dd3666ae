// Confirms common/json_strict.h: documents nested up to kMaxJsonDepth parse,
// one level more is rejected at the offending bracket (line and column), a
// key repeated in one object is rejected with its dotted path and position,
// and syntax errors still come out as nlohmann's own parse_error.
#include "common/json_strict.h"

#include <string>

#include <gtest/gtest.h>

namespace roadtest::common {
namespace {

std::string Nested(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST(JsonStrict, AcceptsNestingUpToTheLimit) {
  EXPECT_EQ(ParseJsonStrict(Nested(kMaxJsonDepth)).dump().size(), 2 * kMaxJsonDepth);
  EXPECT_EQ(ParseJsonStrict(R"({"a": [1, {"b": 2}], "c": {"a": 3}})")["c"]["a"], 3);
}

TEST(JsonStrict, RejectsOneLevelTooDeepAtItsBracket) {
  try {
    ParseJsonStrict(Nested(kMaxJsonDepth + 1));
    FAIL() << "no error";
  } catch (const JsonStrictError& e) {
    EXPECT_EQ(e.kind(), JsonStrictError::Kind::kTooDeep);
    EXPECT_EQ(e.line(), 1u);
    EXPECT_EQ(e.column(), 65u);  // the 65th '['
    EXPECT_EQ(std::string(e.what()), "1:65: JSON nested deeper than 64 arrays/objects");
  }
}

TEST(JsonStrict, HundredThousandNestedArraysAreAnErrorNotACrash) {
  EXPECT_THROW(ParseJsonStrict(Nested(100000)), JsonStrictError);
  std::string objects;
  for (int i = 0; i < 100000; ++i) objects += "{\"a\":";
  EXPECT_THROW(ParseJsonStrict(objects), JsonStrictError);
}

TEST(JsonStrict, DuplicateKeyNamesItsPathAndPosition) {
  struct Case {
    std::string text, path;
    std::size_t line, column;
  };
  // Columns point at the repeated key's closing quote.
  const Case cases[] = {
      {"{\"a\": 1, \"a\": 2}", "a", 1, 12},
      {"{\n  \"r\": {\"m\": 1,\n        \"m\": 2}}", "r.m", 3, 11},
      {"{\"list\": [{\"k\": 1}, {\"k\": 1, \"k\": 2}]}", "list[1].k", 1, 32},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    try {
      ParseJsonStrict(c.text);
      ADD_FAILURE() << "no error";
    } catch (const JsonStrictError& e) {
      EXPECT_EQ(e.kind(), JsonStrictError::Kind::kDuplicateKey);
      EXPECT_EQ(e.key_path(), c.path);
      EXPECT_EQ(std::string(e.what()), std::to_string(c.line) + ":" + std::to_string(c.column) +
                                           ": duplicate key " + c.path);
    }
  }
}

TEST(JsonStrict, SyntaxErrorsAndOverflowStayNlohmannErrors) {
  EXPECT_THROW(ParseJsonStrict("{\"a\" 1}"), nlohmann::json::parse_error);
  EXPECT_THROW(ParseJsonStrict("[1e999]"), nlohmann::json::out_of_range);
}

}  // namespace
}  // namespace roadtest::common
