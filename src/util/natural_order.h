// File names in the order a reader expects: "4_2_pp.ini" before "4_10_fixed.ini".
#pragma once

#include <string>

namespace sliderlab::util {

// Runs of digits compare as numbers (leading zeros aside), the rest byte by byte; names
// equal so far order shorter first, then by their bytes, so the order is total.
bool natural_less(const std::string& a, const std::string& b);

}  // namespace sliderlab::util
