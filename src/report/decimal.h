// Numbers as text in their shortest round-trip decimal form: read back, the same double.
#pragma once

#include <charconv>
#include <string>

namespace sliderlab::report {

inline std::string shortest_decimal(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

}  // namespace sliderlab::report
