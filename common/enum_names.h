// One table per enum that has names: the value <-> name mapping written once,
// with both directions derived from it, so a name can never be printed by one
// function and refused by its inverse.
//
// Example:
//   enum class Color { kRed, kBlue };
//   inline constexpr common::EnumNames<Color, 2> kColorNames{{{
//       {Color::kRed, "red"},
//       {Color::kBlue, "blue"},
//   }}};
//   kColorNames.Name(Color::kBlue);      // "blue"
//   kColorNames.FromName("red");         // Color::kRed
//   kColorNames.FromName("green");       // nullopt
//   kColorNames.List();                  // "red, blue" (for messages)
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace roadtest::common {

template <typename E>
struct EnumName {
  E value;
  const char* name;
};

template <typename E, std::size_t N>
class EnumNames {
 public:
  constexpr explicit EnumNames(std::array<EnumName<E>, N> entries) : entries_(entries) {}

  /// The name of `value`; "?" for a value the table does not list.
  constexpr const char* Name(E value) const {
    for (const auto& e : entries_)
      if (e.value == value) return e.name;
    return "?";
  }

  /// The value named exactly `name` (case-sensitive); nullopt otherwise.
  constexpr std::optional<E> FromName(std::string_view name) const {
    for (const auto& e : entries_)
      if (name == e.name) return e.value;
    return std::nullopt;
  }

  /// Every name in table order joined by `separator`, for messages that
  /// say what is accepted ("linear, quadratic").
  std::string List(std::string_view separator = ", ") const {
    std::string out;
    for (const auto& e : entries_) {
      if (!out.empty()) out += separator;
      out += e.name;
    }
    return out;
  }

  constexpr const std::array<EnumName<E>, N>& entries() const { return entries_; }

 private:
  std::array<EnumName<E>, N> entries_;
};

}  // namespace roadtest::common
