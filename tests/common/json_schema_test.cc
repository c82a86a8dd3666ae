// common/json_schema.h: each implemented keyword accepts and rejects, paths
// and messages, $ref, and the keywords outside the subset refused up front.
#include "common/json_schema.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace roadtest::common {
namespace {

using nlohmann::json;

// "PATH MESSAGE" of the first violation, or "ok".
std::string Check(const json& schema, const json& doc) {
  const auto v = JsonSchema(schema).Validate(doc);
  return v ? v->path + " " + v->message : "ok";
}

TEST(JsonSchema, Types) {
  EXPECT_EQ(Check({{"type", "number"}}, 1.5), "ok");
  EXPECT_EQ(Check({{"type", "number"}}, "x"), "$ = \"x\" must be of type number");
  // 2.0 is an integer, 2.5 is not (draft 2020-12).
  EXPECT_EQ(Check({{"type", "integer"}}, 2.0), "ok");
  EXPECT_EQ(Check({{"type", "integer"}}, 2.5), "$ = 2.5 must be of type integer");
  EXPECT_EQ(Check({{"type", json::array({"string", "null"})}}, nullptr), "ok");
  EXPECT_EQ(Check({{"type", json::array({"string", "null"})}}, true),
            "$ = true must be of type string or null");
}

TEST(JsonSchema, BoundsLengthsAndEnums) {
  const json s = {{"minimum", 0}, {"maximum", 360}};
  EXPECT_EQ(Check(s, 360), "ok");
  EXPECT_EQ(Check(s, 360.5), "$ = 360.5 must be <= 360");
  EXPECT_EQ(Check(s, -1), "$ = -1 must be >= 0");
  EXPECT_EQ(Check({{"exclusiveMinimum", 0}}, 0), "$ = 0 must be > 0");
  EXPECT_EQ(Check({{"exclusiveMaximum", 1}}, 1), "$ = 1 must be < 1");
  // "né" is 2 code points (3 bytes).
  EXPECT_EQ(Check({{"maxLength", 2}}, "n\xc3\xa9"), "ok");
  EXPECT_EQ(Check({{"minLength", 3}}, "n\xc3\xa9"),
            "$ = \"n\xc3\xa9\" must have at least 3 characters");
  EXPECT_EQ(Check({{"enum", {"a", 1}}}, 1), "ok");
  EXPECT_EQ(Check({{"enum", {"a", 1}}}, "b"), "$ = \"b\" must be one of \"a\", 1");
  EXPECT_EQ(Check({{"const", 7}}, 8), "$ = 8 must be 7");
  // Bounds apply to numbers only.
  EXPECT_EQ(Check(s, "text"), "ok");
}

TEST(JsonSchema, ObjectsArraysAndPaths) {
  const json s = {
      {"type", "object"},
      {"required", {"ships"}},
      {"additionalProperties", false},
      {"properties",
       {{"ships",
         {{"type", "array"},
          {"minItems", 1},
          {"maxItems", 2},
          {"items",
           {{"type", "object"},
            {"properties", {{"lat", {{"maximum", 90}}}, {"odd key", {{"type", "string"}}}}}}}}}}}};
  EXPECT_EQ(Check(s, {{"ships", {{{"lat", 1}}}}}), "ok");
  EXPECT_EQ(Check(s, json::object()), "$ is missing the required key \"ships\"");
  EXPECT_EQ(Check(s, {{"ships", json::array()}}), "$.ships has 0 items; it must have at least 1");
  EXPECT_EQ(Check(s, {{"ships", {json::object(), json::object(), json::object()}}}),
            "$.ships has 3 items; it must have at most 2");
  EXPECT_EQ(Check(s, {{"ships", {json::object(), {{"lat", 91}}}}}),
            "$.ships[1].lat = 91 must be <= 90");
  EXPECT_EQ(Check(s, {{"ships", {{{"odd key", 1}}}}}),
            "$.ships[0][\"odd key\"] = 1 must be of type string");
  EXPECT_EQ(Check(s, {{"ships", {json::object()}}, {"extra", 1}}),
            "$.extra is not an allowed key (value 1)");
  // additionalProperties as a schema.
  EXPECT_EQ(Check({{"additionalProperties", {{"type", "number"}}}}, {{"a", 1}, {"b", "x"}}),
            "$.b = \"x\" must be of type number");
}

TEST(JsonSchema, CombinatorsAndRefs) {
  const json s = {{"$defs",
                   {{"Pos", {{"type", "number"}, {"minimum", 0}}},
                    {"Name", {{"type", "string"}}},
                    {"Loop", {{"$ref", "#/$defs/Loop"}}}}},
                  {"properties",
                   {{"a", {{"anyOf", {{{"$ref", "#/$defs/Pos"}}, {{"$ref", "#/$defs/Name"}}}}}},
                    {"b", {{"oneOf", {{{"type", "number"}}, {{"type", "integer"}}}}}},
                    {"c", {{"allOf", {{{"minimum", 1}}, {{"maximum", 2}}}}}},
                    {"d", {{"not", {{"type", "null"}}}}},
                    {"e", {{"$ref", "#/$defs/Loop"}}}}}};
  EXPECT_EQ(Check(s, {{"a", 3}}), "ok");
  EXPECT_EQ(Check(s, {{"a", "x"}}), "ok");
  EXPECT_EQ(Check(s, {{"a", -1}}),
            "$.a = -1 matches none of the 2 allowed forms (the first: $.a = -1 must be >= 0)");
  EXPECT_EQ(Check(s, {{"b", 1.5}}), "ok");
  // 1 is a number and an integer: two forms.
  EXPECT_EQ(Check(s, {{"b", 1}}), "$.b = 1 matches 2 of the 2 forms; it must match exactly one");
  EXPECT_EQ(Check(s, {{"c", 3}}), "$.c = 3 must be <= 2");
  EXPECT_EQ(Check(s, {{"d", nullptr}}), "$.d = null must not match the schema under \"not\"");
  // A $ref loop that never descends into the document ends, as a violation.
  EXPECT_EQ(Check(s, {{"e", 1}}), "$.e the schema's $ref chain is deeper than 256");
  // Boolean schemas.
  EXPECT_EQ(Check({{"properties", {{"x", false}}}}, {{"x", 1}}),
            "$.x is not allowed here (value 1)");
}

TEST(JsonSchema, KeywordsOutsideTheSubsetAreRefused) {
  for (const char* k : {"pattern", "patternProperties", "if", "uniqueItems", "multipleOf"}) {
    try {
      JsonSchema s(json{{"properties", {{"x", {{k, 1}}}}}});
      ADD_FAILURE() << k << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), std::string("JSON Schema: #/properties/x uses \"") + k +
                                           "\", which this validator does not implement");
    }
  }
  EXPECT_THROW(JsonSchema(json{{"$ref", "#/$defs/Missing"}}), std::invalid_argument);
  EXPECT_THROW(JsonSchema(json{{"$ref", "http://example.com/s.json"}}), std::invalid_argument);
  EXPECT_THROW(JsonSchema(json{{"type", "float"}}), std::invalid_argument);
  // Annotations and unknown keys are fine.
  EXPECT_NO_THROW(JsonSchema(json{{"title", "t"}, {"examples", {1}}, {"omit_default", true}}));
}

}  // namespace
}  // namespace roadtest::common
