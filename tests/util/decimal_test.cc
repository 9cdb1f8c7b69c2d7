// The shortest round-trip formatter: every double reads back to itself, and no shorter
// decimal would (checked against printf with one significant digit fewer).
#include "util/decimal.h"

#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace sliderlab::util {
namespace {

double read_back(const std::string& text) {
  double value = std::numeric_limits<double>::quiet_NaN();
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  EXPECT_EQ(result.ptr, text.data() + text.size()) << text;
  return value;
}

// significant digits of a decimal in plain or exponent form ("-1.25e-07" -> 3)
int significant_digits(const std::string& text) {
  int digits = 0;
  bool leading = true;
  for (char c : text) {
    if (c == 'e') break;
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++digits;
  }
  // trailing zeros of an integer such as "100" are not significant
  if (text.find('e') == std::string::npos && text.find('.') == std::string::npos)
    for (auto i = text.size(); i > 0 && text[i - 1] == '0' && digits > 1; --i) --digits;
  return digits;
}

const std::vector<double> kTricky = {0.1,
                                     0.2 + 0.1,
                                     1.0 / 3.0,
                                     1e-320,  // subnormal
                                     5e-324,  // the smallest subnormal
                                     DBL_MIN,
                                     DBL_MAX,
                                     -0.0,
                                     0.0,
                                     1e23,  // halfway between two doubles in decimal
                                     9007199254740993.0,
                                     123456789012345680.0,
                                     -2.5e-7,
                                     6.283185307179586,
                                     100.0};

TEST(ShortestDecimal, KnownForms) {
  EXPECT_EQ(shortest_decimal(0.1), "0.1");
  EXPECT_EQ(shortest_decimal(1e-320), "1e-320");
  EXPECT_EQ(shortest_decimal(5e-324), "5e-324");
  EXPECT_EQ(shortest_decimal(-0.0), "-0");
  EXPECT_EQ(shortest_decimal(0.0), "0");
  EXPECT_EQ(shortest_decimal(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(shortest_decimal(0.2 + 0.1), "0.30000000000000004");
  EXPECT_EQ(shortest_decimal(1e-6), "1e-06");
}

TEST(ShortestDecimal, EveryTrickyValueReadsBackBitForBit) {
  for (double x : kTricky) {
    const std::string text = shortest_decimal(x);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(read_back(text)), std::bit_cast<std::uint64_t>(x))
        << text;
  }
}

TEST(ShortestDecimal, OneDigitFewerNoLongerRoundTrips) {
  for (double x : kTricky) {
    const std::string text = shortest_decimal(x);
    const int digits = significant_digits(text);
    if (digits <= 1) continue;  // nothing shorter to try
    char shorter[64];
    std::snprintf(shorter, sizeof shorter, "%.*e", digits - 2, x);  // digits - 1 significant
    EXPECT_NE(read_back(shorter), x) << text << " vs " << shorter;
  }
}

TEST(ShortestDecimal, AppendAddsTheSameDigits) {
  std::string row = "t=";
  append_shortest_decimal(row, 0.1);
  row += ',';
  append_shortest_decimal(row, -DBL_MIN);
  EXPECT_EQ(row, "t=0.1," + shortest_decimal(-DBL_MIN));
}

}  // namespace
}  // namespace sliderlab::util
