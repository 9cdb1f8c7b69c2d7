// Fuzzes friction::Coefficient::parse, the muparser expression in t a rig file may give.
// It may refuse a text only with std::invalid_argument; an accepted expression is evaluated
// at a few times, and a constant must be finite. Anything else is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "friction/coefficient.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sliderlab::friction::Coefficient c = sliderlab::friction::Coefficient::parse(text);
    if (c.is_constant() && !std::isfinite(c(0.0))) __builtin_trap();
    for (const double t : {0.0, 0.5, -1.0, 1e6}) static_cast<void>(c(t));
    // a copy shares the program and gives the same value
    const sliderlab::friction::Coefficient copy = c;
    const double a = c(2.0), b = copy(2.0);
    if (!(a == b || (std::isnan(a) && std::isnan(b)))) __builtin_trap();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
