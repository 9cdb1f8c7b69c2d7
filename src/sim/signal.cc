#include "sim/signal.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sliderlab::sim {

Signal::Signal(SignalSpec spec) : spec_(std::move(spec)) {
  const std::string& s = spec_.shape;
  if (s == "zero")
    shape_ = Shape::zero;
  else if (s == "step")
    shape_ = Shape::step;
  else if (s == "ramp")
    shape_ = Shape::ramp;
  else if (s == "triangle")
    shape_ = Shape::triangle;
  else if (s == "sine")
    shape_ = Shape::sine;
  else if (s == "square")
    shape_ = Shape::square;
  else
    throw std::invalid_argument("signal: unknown shape '" + s + "' (" + shapes() + ")");
  if ((shape_ == Shape::triangle || shape_ == Shape::square) && !(spec_.period > 0))
    throw std::invalid_argument("period: must be > 0");
}

double Signal::operator()(double t) const {
  if (shape_ == Shape::zero) return 0.0;
  const double tau = t - spec_.start;
  if (tau < 0) return spec_.offset;
  const double a = spec_.amplitude;
  switch (shape_) {
    case Shape::step:
      return spec_.offset + a;
    case Shape::ramp:
      return spec_.offset + spec_.slope * tau;
    case Shape::triangle: {
      // phase in [0, 1): rises 0 -> A over the first quarter, falls to -A, back to 0
      const double x = tau / spec_.period - std::floor(tau / spec_.period);
      const double value = x < 0.25 ? 4 * x : (x < 0.75 ? 2 - 4 * x : 4 * x - 4);
      return spec_.offset + a * value;
    }
    case Shape::sine:
      return spec_.offset + a * std::sin(spec_.frequency * tau + spec_.phase);
    case Shape::square: {
      const double x = tau / spec_.period - std::floor(tau / spec_.period);
      return spec_.offset + (x < 0.5 ? a : -a);
    }
    case Shape::zero:
      break;
  }
  return 0.0;
}

}  // namespace sliderlab::sim
