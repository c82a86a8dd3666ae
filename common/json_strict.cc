#include "common/json_strict.h"

#include <cstddef>
#include <iterator>
#include <set>
#include <vector>

#include "common/error.h"

namespace roadtest::common {
namespace {

// A char iterator that records, in *consumed, how far the parser has read:
// nlohmann's callback is not told the position of an event, but it fires
// right after the parser has read the event's last byte.
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* p, const char** consumed) : p_(p), consumed_(consumed) {}
  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    *consumed_ = ++p_;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }
  bool operator!=(const CountingIterator& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  const char** consumed_;
};

// One open array or object, for the dotted path of a key.
struct Frame {
  bool array = false;
  std::size_t index = 0;       // array: the element being read
  std::string key;             // object: the key being read
  std::set<std::string> keys;  // object: the keys seen
};

std::string PathOf(const std::vector<Frame>& frames, std::size_t n) {
  std::string path;
  for (std::size_t i = 0; i < n; ++i) {
    if (frames[i].array) {
      path += "[" + std::to_string(frames[i].index) + "]";
    } else {
      path += (path.empty() ? "" : ".") + frames[i].key;
    }
  }
  return path;
}

}  // namespace

nlohmann::json ParseJsonStrict(std::string_view text, std::size_t max_depth) {
  using E = nlohmann::json::parse_event_t;
  const char* consumed = text.data();
  std::vector<Frame> frames;
  auto where = [&] {
    const TextPosition p =
        PositionBefore(std::string(text), static_cast<std::size_t>(consumed - text.data()));
    return std::make_pair(p.line, p.column);
  };
  auto element_done = [&frames] {
    if (!frames.empty() && frames.back().array) ++frames.back().index;
  };
  auto callback = [&](int depth, E event, nlohmann::json& parsed) {
    switch (event) {
      case E::object_start:
      case E::array_start:
        if (static_cast<std::size_t>(depth) >= max_depth) {
          const auto [line, column] = where();
          throw JsonStrictError(JsonStrictError::Kind::kTooDeep, line, column, "",
                                std::to_string(line) + ":" + std::to_string(column) +
                                    ": JSON nested deeper than " + std::to_string(max_depth) +
                                    " arrays/objects");
        }
        frames.push_back(Frame{.array = event == E::array_start});
        break;
      case E::object_end:
      case E::array_end:
        frames.pop_back();
        element_done();
        break;
      case E::key: {
        Frame& top = frames.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second) {
          const auto [line, column] = where();
          const std::string path = PathOf(frames, frames.size());
          throw JsonStrictError(
              JsonStrictError::Kind::kDuplicateKey, line, column, path,
              std::to_string(line) + ":" + std::to_string(column) + ": duplicate key " + path);
        }
        break;
      }
      case E::value:
        element_done();
        break;
    }
    return true;
  };
  return nlohmann::json::parse(CountingIterator(text.data(), &consumed),
                               CountingIterator(text.data() + text.size(), &consumed), callback);
}

}  // namespace roadtest::common
