// Numbers as text in their shortest round-trip decimal form: read back with from_chars or
// strtod, the same double (std::to_chars without a precision, so the same digits on every
// run and toolchain that implements C++17's charconv).
//
//   0.1 -> "0.1", 1e-320 -> "1e-320", 5e-324 -> "5e-324", -0.0 -> "-0", 1.0/3 ->
//   "0.3333333333333333"
#pragma once

#include <string>

namespace sliderlab::util {

std::string shortest_decimal(double x);
// the same digits appended to text, without a temporary string (for CSV rows)
void append_shortest_decimal(std::string& text, double x);

}  // namespace sliderlab::util
