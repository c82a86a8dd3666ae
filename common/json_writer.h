// A streaming JSON writer: a document written value by value into a buffer
// that is flushed to an std::ostream as it fills, so a report of any size is
// written in bounded memory and without building a tree of nodes first.
//
// The text is byte for byte what nlohmann::json's dump(indent) prints for the
// same document when the members of every object are written in ascending
// byte order of their keys (nlohmann's objects are sorted maps): the same
// layout, the same string escapes and the same shortest round-trip numbers
// (nlohmann's own number formatter is called). Non-finite numbers are null,
// as in nlohmann. A byte sequence that is not UTF-8 is written as U+FFFD per
// byte (where nlohmann's default throws).
//
// Example:
//   JsonWriter w(out);           // indent 2
//   w.BeginObject();
//   w.Key("id");  w.String("a");
//   w.Key("r_m"); w.Number(12.5);
//   w.EndObject();
//   w.Finish();                  // everything written to `out`, or throws
//
// Not thread-safe. Misuse (a value where a key is due, an unbalanced End,
// keys out of order) is a programming error, checked by assert.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace roadtest::common {

class JsonWriter {
 public:
  /// Writes to `out`, which must outlive the writer. `indent` < 0: one line
  /// (nlohmann's dump() without indent); otherwise that many spaces a level.
  explicit JsonWriter(std::ostream& out, int indent = 2);
  ~JsonWriter();  ///< flushes what is buffered (errors are left to Finish)
  JsonWriter(const JsonWriter&) = delete;
  JsonWriter& operator=(const JsonWriter&) = delete;

  /// Where a writer of the later elements of another writer's array starts:
  /// inside an array `depth` levels deep (1: the document itself is the
  /// array; 2: a member of the top object), after at least one element.
  /// What it writes (each element with its separator) can be handed to that
  /// other writer's Elements, which lets several threads render parts of one
  /// long array.
  struct ContinuingArray {
    std::size_t depth;
  };
  JsonWriter(std::ostream& out, int indent, ContinuingArray at);
  /// Appends `text`, `n` elements written by a ContinuingArray writer of
  /// this writer's indent and depth, to the innermost array, which already
  /// holds an element.
  void Elements(std::string_view text, std::size_t n);

  void BeginObject();
  void EndObject();
  void BeginArray();
  void EndArray();
  /// The key of the next member of the innermost object.
  void Key(std::string_view key);

  void String(std::string_view s);
  void Number(double v);
  void Int(std::int64_t v);
  void UInt(std::uint64_t v);
  void Bool(bool v);
  void Null();
  void OptionalNumber(const std::optional<double>& v) { v ? Number(*v) : Null(); }
  void StringArray(const std::vector<std::string>& v);
  /// A whole nlohmann value, laid out as if written member by member.
  void Value(const nlohmann::json& j);

  int indent() const { return indent_; }
  /// How many objects and arrays are open.
  std::size_t depth() const { return levels_.size(); }

  /// Flushes the buffer; throws std::ios_base::failure when `out` failed.
  void Finish();

 private:
  struct Level {
    bool object;
    std::size_t count = 0;
    std::string last_key;  // for the ascending-order check (debug builds)
  };
  void BeforeValue();
  void Quoted(std::string_view s);
  void Newline(std::size_t depth);
  void Put(std::string_view s);
  void Put(char c);
  void Flush();

  std::ostream& out_;
  int indent_;
  bool after_key_ = false;
  std::vector<Level> levels_;
  std::size_t base_depth_ = 0;  // levels open at the start (ContinuingArray)
  std::vector<char> buf_;
  std::size_t used_ = 0;
};

}  // namespace roadtest::common
