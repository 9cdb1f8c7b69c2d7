#include "util/decimal.h"

#include <charconv>

namespace sliderlab::util {

void append_shortest_decimal(std::string& text, double x) {
  // 24 characters hold the longest shortest form, "-2.2250738585072014e-308"
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  text.append(buffer, result.ptr);
}

std::string shortest_decimal(double x) {
  std::string text;
  append_shortest_decimal(text, x);
  return text;
}

}  // namespace sliderlab::util
