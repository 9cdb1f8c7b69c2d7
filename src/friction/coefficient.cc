#include "friction/coefficient.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace sliderlab::friction {

Coefficient::Coefficient(double constant) : constant_(constant), text_(std::to_string(constant)) {}

Coefficient Coefficient::parse(const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end)
    throw std::invalid_argument("'" + text + "' is not a number");
  if (!std::isfinite(value)) throw std::invalid_argument("'" + text + "' is not finite");
  Coefficient c(value);
  c.text_ = text;
  return c;
}

}  // namespace sliderlab::friction
