// Strict JSON parsing for every roadtest input file (configuration, suite,
// profile): nlohmann::json's parser with two extra checks, so that a hostile
// or mistaken file cannot crash a loader or silently lose a value.
//
//   * Nesting depth: at most kMaxJsonDepth (64) arrays and objects inside one
//     another. Deeper documents are rejected while parsing, before any
//     recursive walk (dump(), our loaders) could exhaust the stack.
//   * Duplicate keys: a key repeated in one object is an error (nlohmann would
//     keep the last value without a word).
//
// Both throw JsonStrictError, which gives the 1-based line and column of the
// offending '[' / '{' or of the repeated key's closing quote, and for a
// duplicate the key's dotted path ("ranges_m.minimum", "scenarios[2].id").
// Each loader turns it into its own error id (docs/errors.md). Syntax errors
// and number overflow come out as nlohmann's own parse_error / out_of_range,
// unchanged, so the loaders' existing messages stay as they are.
//
// Example:
//   try {
//     json doc = common::ParseJsonStrict(text);
//   } catch (const common::JsonStrictError& e) {
//     throw common::Error("config.112", path + ":" + std::to_string(e.line()) + ...);
//   }
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace roadtest::common {

/// Deepest nesting of arrays and objects ParseJsonStrict accepts: "[[1]]" is 2.
inline constexpr std::size_t kMaxJsonDepth = 64;

class JsonStrictError : public std::runtime_error {
 public:
  enum class Kind {
    kTooDeep,       ///< more than max_depth nested arrays/objects
    kDuplicateKey,  ///< a key repeated in one object
  };
  JsonStrictError(Kind kind, std::size_t line, std::size_t column, std::string key_path,
                  const std::string& what)
      : std::runtime_error(what),
        kind_(kind),
        line_(line),
        column_(column),
        key_path_(std::move(key_path)) {}
  Kind kind() const { return kind_; }
  std::size_t line() const { return line_; }      ///< 1-based
  std::size_t column() const { return column_; }  ///< 1-based, in bytes
  /// kDuplicateKey: dotted path of the repeated key, e.g. "ranges_m.minimum".
  const std::string& key_path() const { return key_path_; }

 private:
  Kind kind_;
  std::size_t line_, column_;
  std::string key_path_;
};

/// Parses `text` as nlohmann::json::parse does, rejecting documents nested
/// deeper than `max_depth` and objects with a repeated key. what() of the
/// JsonStrictError is "LINE:COLUMN: JSON nested deeper than 64 arrays/objects"
/// or "LINE:COLUMN: duplicate key ranges_m.minimum". Throws
/// nlohmann::json::parse_error for a syntax error and
/// nlohmann::json::out_of_range for a number too large for a double.
nlohmann::json ParseJsonStrict(std::string_view text, std::size_t max_depth = kMaxJsonDepth);

}  // namespace roadtest::common
