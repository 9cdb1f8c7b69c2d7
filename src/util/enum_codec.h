// One name table per choice: text becomes an enum once, at the key table, and consumers
// switch on the enum. An enum E opts in with a constexpr `enum_names(E)` in its own
// namespace (found by argument-dependent lookup) returning an array of {value, name}.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace sliderlab::util {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

// the enum's name table, in the order help text lists it
template <typename E>
constexpr auto enum_table() {
  return enum_names(E{});
}

template <typename E>
std::optional<E> parse_enum(std::string_view text) {
  for (const auto& entry : enum_table<E>())
    if (entry.name == text) return entry.value;
  return std::nullopt;
}

template <typename E>
std::string_view enum_name(E value) {
  for (const auto& entry : enum_table<E>())
    if (entry.value == value) return entry.name;
  return "?";
}

// "a | b | c", for help text and errors
template <typename E>
std::string enum_choices() {
  std::string choices;
  for (const auto& entry : enum_table<E>()) {
    if (!choices.empty()) choices += " | ";
    choices += entry.name;
  }
  return choices;
}

}  // namespace sliderlab::util
