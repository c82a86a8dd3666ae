// A JSON Schema validator for the subset of draft 2020-12 that the data
// formats roadtest imports actually use (DNV's maritime-schema Traffic
// Situation, proctor/traffic_situation.h). Debian ships no C++ JSON Schema
// validator, and the subset is small; what it does not implement it refuses
// when the schema is loaded, so a schema is never half-checked in silence.
//
// Validation keywords: type (a name or a list), enum, const, minimum,
// maximum, exclusiveMinimum, exclusiveMaximum, minLength, maxLength,
// properties, required, additionalProperties (true, false or a schema),
// items (one schema), minItems, maxItems, anyOf, allOf, oneOf, not, and $ref
// to "#/$defs/NAME" or "#/definitions/NAME" of the same document.
// Annotations (title, description, examples, default, format, $schema, $id,
// $comment, readOnly, ...) are ignored, as are keys JSON Schema does not
// define (the specification says to ignore unknown keywords). Keywords of
// the specification outside the subset (pattern, patternProperties,
// if/then/else, dependentRequired, prefixItems, contains, uniqueItems,
// multipleOf, ...) make the constructor throw std::invalid_argument.
//
// "integer" accepts a number with no fractional part (1.0 is an integer, as
// the specification says).
//
// Example:
//   common::JsonSchema schema(nlohmann::json::parse(schema_text));
//   if (auto v = schema.Validate(doc))
//     throw common::Error("scenario.621", path + ": " + v->path + ": " + v->message);
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace roadtest::common {

/// The first place a document breaks its schema.
struct SchemaViolation {
  /// Where, as a JSON path from the document root: "$", "$.ownShip",
  /// "$.targetShips[1].waypoints[0].position.lat".
  std::string path;
  /// What is wrong, naming the value: "= 200 must be <= 180".
  std::string message;
};

class JsonSchema {
 public:
  /// Checks that `schema` uses only the keywords above (std::invalid_argument
  /// naming the keyword and its schema path otherwise) and that every $ref
  /// resolves.
  explicit JsonSchema(nlohmann::json schema);

  /// The first violation in document order (depth first), or nullopt when
  /// `doc` is valid.
  std::optional<SchemaViolation> Validate(const nlohmann::json& doc) const;

 private:
  std::optional<SchemaViolation> Check(const nlohmann::json& s, const nlohmann::json& v,
                                       const std::string& path, int depth) const;
  std::optional<SchemaViolation> CheckScalar(const nlohmann::json& s, const nlohmann::json& v,
                                             const std::string& path) const;
  std::optional<SchemaViolation> CheckObject(const nlohmann::json& s, const nlohmann::json& v,
                                             const std::string& path, int depth) const;
  std::optional<SchemaViolation> CheckArray(const nlohmann::json& s, const nlohmann::json& v,
                                            const std::string& path, int depth) const;
  std::optional<SchemaViolation> CheckCombinators(const nlohmann::json& s, const nlohmann::json& v,
                                                  const std::string& path, int depth) const;
  const nlohmann::json& Resolve(const std::string& ref) const;
  void Audit(const nlohmann::json& s, const std::string& where) const;

  nlohmann::json root_;
};

}  // namespace roadtest::common
