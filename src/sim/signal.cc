#include "sim/signal.h"

#include <cmath>
#include <numbers>

#include "util/field_error.h"

namespace sliderlab::sim {

Signal::Signal(SignalSpec spec) : spec_(spec) {
  const bool periodic = spec_.shape == SignalShape::triangle || spec_.shape == SignalShape::square;
  if (periodic && !(spec_.period > 0)) throw util::FieldError("period", "must be > 0");
}

double Signal::operator()(double t) const {
  if (spec_.shape == SignalShape::zero) return 0.0;
  const double tau = t - spec_.start;
  if (tau < 0) return spec_.offset;
  const double a = spec_.amplitude;
  switch (spec_.shape) {
    case SignalShape::step:
      return spec_.offset + a;
    case SignalShape::ramp:
      return spec_.offset + spec_.slope * tau;
    case SignalShape::triangle: {
      // phase in [0, 1): rises 0 -> A over the first quarter, falls to -A, back to 0
      const double x = tau / spec_.period - std::floor(tau / spec_.period);
      const double value = x < 0.25 ? 4 * x : (x < 0.75 ? 2 - 4 * x : 4 * x - 4);
      return spec_.offset + a * value;
    }
    case SignalShape::sine:
      return spec_.offset + a * std::sin(spec_.frequency * tau + spec_.phase);
    case SignalShape::square: {
      const double x = tau / spec_.period - std::floor(tau / spec_.period);
      return spec_.offset + (x < 0.5 ? a : -a);
    }
    case SignalShape::zero:
      break;
  }
  return 0.0;
}

}  // namespace sliderlab::sim
