#include "common/json_writer.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstring>

#include "common/utf8.h"

namespace roadtest::common {
namespace {

constexpr std::size_t kBufferBytes = 1 << 16;

}  // namespace

JsonWriter::JsonWriter(std::ostream& out, int indent)
    : out_(out), indent_(indent), buf_(kBufferBytes) {}

JsonWriter::JsonWriter(std::ostream& out, int indent, ContinuingArray at)
    : JsonWriter(out, indent) {
  assert(at.depth >= 1);
  // Only the depth of the enclosing levels matters to the layout.
  levels_.assign(at.depth > 0 ? at.depth - 1 : 0, Level{.object = true, .count = 1});
  levels_.push_back({.object = false, .count = 1});
  base_depth_ = levels_.size();
}

void JsonWriter::Elements(std::string_view text, std::size_t n) {
  assert(!levels_.empty() && !levels_.back().object && levels_.back().count > 0 && !after_key_);
  Put(text);
  levels_.back().count += n;
}

JsonWriter::~JsonWriter() {
  // A stream with exceptions enabled may throw here: the error is Finish's
  // to report, and a destructor must not throw.
  try {
    if (used_ > 0) out_.write(buf_.data(), static_cast<std::streamsize>(used_));
  } catch (...) {  // NOLINT(bugprone-empty-catch): whatever the stream throws
  }
}

void JsonWriter::Flush() {
  out_.write(buf_.data(), static_cast<std::streamsize>(used_));
  used_ = 0;
}

void JsonWriter::Put(std::string_view s) {
  if (s.size() > buf_.size() - used_) {
    Flush();
    if (s.size() > buf_.size()) {
      out_.write(s.data(), static_cast<std::streamsize>(s.size()));
      return;
    }
  }
  std::memcpy(buf_.data() + used_, s.data(), s.size());
  used_ += s.size();
}

void JsonWriter::Put(char c) {
  if (used_ == buf_.size()) Flush();
  buf_[used_++] = c;
}

void JsonWriter::Newline(std::size_t depth) {
  if (indent_ < 0) return;
  Put('\n');
  static constexpr std::string_view kSpaces = "                                ";
  for (std::size_t n = depth * static_cast<std::size_t>(indent_); n > 0;) {
    const std::size_t k = std::min(n, kSpaces.size());
    Put(kSpaces.substr(0, k));
    n -= k;
  }
}

// The separator before an array element or an object's key: nothing after a
// key, a line break before the first element, ",\n" before the others.
void JsonWriter::BeforeValue() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (levels_.empty()) return;
  Level& l = levels_.back();
  assert(!l.object && "a value where a key is due");
  if (l.count++ > 0) Put(',');
  Newline(levels_.size());
}

void JsonWriter::Key(std::string_view key) {
  assert(!levels_.empty() && levels_.back().object && !after_key_);
  Level& l = levels_.back();
  assert((l.count == 0 || l.last_key < key) && "object keys must be written in ascending order");
#ifndef NDEBUG
  l.last_key.assign(key);
#endif
  if (l.count++ > 0) Put(',');
  Newline(levels_.size());
  Quoted(key);
  Put(indent_ < 0 ? ":" : ": ");
  after_key_ = true;
}

void JsonWriter::BeginObject() {
  BeforeValue();
  Put('{');
  levels_.push_back({.object = true});
}

void JsonWriter::BeginArray() {
  BeforeValue();
  Put('[');
  levels_.push_back({.object = false});
}

void JsonWriter::EndObject() {
  assert(levels_.size() > base_depth_ && levels_.back().object && !after_key_);
  const bool empty = levels_.back().count == 0;
  levels_.pop_back();
  if (!empty) Newline(levels_.size());
  Put('}');
}

void JsonWriter::EndArray() {
  assert(levels_.size() > base_depth_ && !levels_.back().object);
  const bool empty = levels_.back().count == 0;
  levels_.pop_back();
  if (!empty) Newline(levels_.size());
  Put(']');
}

void JsonWriter::String(std::string_view s) {
  BeforeValue();
  Quoted(s);
}

// `s` in quotes, escaped as nlohmann escapes without ensure_ascii.
void JsonWriter::Quoted(std::string_view s) {
  Put('"');
  std::size_t plain = 0;  // start of the run of bytes copied as they are
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const char* esc = nullptr;
    switch (c) {
      case '"':
        esc = "\\\"";
        break;
      case '\\':
        esc = "\\\\";
        break;
      case '\b':
        esc = "\\b";
        break;
      case '\f':
        esc = "\\f";
        break;
      case '\n':
        esc = "\\n";
        break;
      case '\r':
        esc = "\\r";
        break;
      case '\t':
        esc = "\\t";
        break;
      default:
        break;
    }
    if (esc == nullptr && c >= 0x20 && c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 1;
    if (esc == nullptr && c >= 0x80) {
      len = common::Utf8SequenceLength(s.substr(i));
      if (len > 0) {
        i += len;
        continue;
      }
      len = 1;
    }
    Put(s.substr(plain, i - plain));
    if (esc != nullptr) {
      Put(esc);
    } else if (c < 0x20) {
      static constexpr char kHex[] = "0123456789abcdef";
      const char u[] = {'\\', 'u', '0', '0', kHex[c >> 4], kHex[c & 0xF]};
      Put(std::string_view(u, sizeof u));
    } else {
      Put("\xEF\xBF\xBD");  // U+FFFD for a byte that is not UTF-8
    }
    i += len;
    plain = i;
  }
  Put(s.substr(plain));
  Put('"');
}

void JsonWriter::Number(double v) {
  BeforeValue();
  if (!std::isfinite(v)) {
    Put("null");
    return;
  }
  char b[64];
  // nlohmann's formatter (Grisu2, ".0" on integers, "1e-05" exponents), so
  // that the bytes equal nlohmann::json::dump's.
  char* end = nlohmann::detail::to_chars(b, b + sizeof b, v);
  Put(std::string_view(b, static_cast<std::size_t>(end - b)));
}

void JsonWriter::Int(std::int64_t v) {
  BeforeValue();
  char b[24];
  auto r = std::to_chars(b, b + sizeof b, v);
  Put(std::string_view(b, static_cast<std::size_t>(r.ptr - b)));
}

void JsonWriter::UInt(std::uint64_t v) {
  BeforeValue();
  char b[24];
  auto r = std::to_chars(b, b + sizeof b, v);
  Put(std::string_view(b, static_cast<std::size_t>(r.ptr - b)));
}

void JsonWriter::Bool(bool v) {
  BeforeValue();
  Put(v ? "true" : "false");
}

void JsonWriter::Null() {
  BeforeValue();
  Put("null");
}

void JsonWriter::StringArray(const std::vector<std::string>& v) {
  BeginArray();
  for (const auto& s : v) String(s);
  EndArray();
}

void JsonWriter::Value(const nlohmann::json& j) {
  using T = nlohmann::json::value_t;
  switch (j.type()) {
    case T::object:
      BeginObject();
      for (const auto& [k, v] : j.items()) {
        Key(k);
        Value(v);
      }
      EndObject();
      return;
    case T::array:
      BeginArray();
      for (const auto& v : j) Value(v);
      EndArray();
      return;
    case T::string:
      String(j.get_ref<const std::string&>());
      return;
    case T::boolean:
      Bool(j.get<bool>());
      return;
    case T::number_integer:
      Int(j.get<std::int64_t>());
      return;
    case T::number_unsigned:
      UInt(j.get<std::uint64_t>());
      return;
    case T::number_float:
      Number(j.get<double>());
      return;
    case T::null:
    case T::binary:
    case T::discarded:
      Null();
      return;
  }
}

void JsonWriter::Finish() {
  assert(levels_.size() == base_depth_ && !after_key_);
  Flush();
  out_.flush();
  if (!out_) throw std::ios_base::failure("the JSON output could not be written");
}

}  // namespace roadtest::common
